//! The module graph of a crate, read from its sources (`crate::`, `super::` and `self::`
//! paths), and the cycles in it: the layers ARCHITECTURE.md describes hold inside a crate
//! only if no module reaches back to one that reaches it.
//!
//! A module's own file and its child modules' files are separate nodes; a parent that
//! declares a child (`mod x;`) does not depend on it for that. The check runs as a test of
//! this crate, so `cargo test --workspace` (and CI) fails on a new cycle.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Module path (`lessons::common`, the root is empty) → the modules its code names.
pub type Graph = BTreeMap<String, BTreeSet<String>>;

/// Reads every `.rs` file under `src` (a crate's `src/`) into its module graph.
///
/// # Errors
/// When a directory or a file cannot be read.
pub fn graph(src: &Path) -> Result<Graph, String> {
    let mut files = Vec::new();
    collect(src, src, &mut files)?;
    let modules: BTreeSet<String> = files.iter().map(|(m, _)| m.clone()).collect();
    let texts: Vec<(String, String)> = files
        .iter()
        .map(|(m, text)| (m.clone(), strip_comments(text)))
        .collect();
    Ok(graph_of(&texts, &modules))
}

/// The graph of modules given as (module path, text without comments and tests).
fn graph_of(texts: &[(String, String)], modules: &BTreeSet<String>) -> Graph {
    // `pub use scene::Shape;` in the root: `crate::Shape` is the scene's.
    let mut reexports = BTreeMap::new();
    for (module, text) in texts {
        let kids = children(module, modules);
        for line in text
            .lines()
            .filter(|l| l.trim_start().starts_with("pub use "))
        {
            let line = line.trim_start().trim_start_matches("pub use ");
            for path in paths(&format!("self::{line}"), &kids) {
                if let (Some(name), Some((target, _))) =
                    (path.last(), resolve(module, &path, modules))
                    && target != *module
                {
                    reexports.insert((module.clone(), name.clone()), target);
                }
            }
        }
    }
    let mut out = Graph::new();
    for (module, text) in texts {
        let mut uses = BTreeSet::new();
        for path in paths(text, &children(module, modules)) {
            if let Some((target, next)) = resolve(module, &path, modules) {
                let target = next
                    .and_then(|n| reexports.get(&(target.clone(), n)))
                    .cloned()
                    .unwrap_or(target);
                if target != *module {
                    uses.insert(target);
                }
            }
        }
        out.insert(module.clone(), uses);
    }
    out
}

fn collect(root: &Path, dir: &Path, out: &mut Vec<(String, String)>) -> Result<(), String> {
    let entries = std::fs::read_dir(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            collect(root, &path, out)?;
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text =
                std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
            let rel = path.strip_prefix(root).unwrap_or(&path).with_extension("");
            let mut parts: Vec<String> = rel
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect();
            if matches!(
                parts.last().map(String::as_str),
                Some("mod" | "lib" | "main")
            ) {
                parts.pop();
            }
            out.push((parts.join("::"), text));
        }
    }
    Ok(())
}

/// The text without `//` comments (doc comments name paths that are not dependencies) and
/// without its tests (from the first `#[cfg(test)]` on: a test module's `super::` is the
/// file itself, and tests may reach anywhere).
fn strip_comments(text: &str) -> String {
    text.lines()
        .take_while(|l| l.trim() != "#[cfg(test)]")
        .map(|l| l.find("//").map_or(l, |i| &l[..i]))
        .collect::<Vec<_>>()
        .join("\n")
}

/// The names of `module`'s child modules.
fn children(module: &str, modules: &BTreeSet<String>) -> Vec<String> {
    modules
        .iter()
        .filter_map(|m| {
            let rest = if module.is_empty() {
                m.as_str()
            } else {
                m.strip_prefix(module)?.strip_prefix("::")?
            };
            (!rest.is_empty() && !rest.contains("::")).then(|| rest.to_owned())
        })
        .collect()
}

/// Every path that starts with `crate::`, `super::`, `self::` or a child module's name
/// (`lessons::x` in the module that declares `lessons`), with `{…}` groups expanded
/// (`crate::a::{b, c::d}` gives `crate::a::b` and `crate::a::c::d`).
fn paths(text: &str, children: &[String]) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let starts = ["crate", "super", "self"]
        .into_iter()
        .map(|h| (format!("{h}::"), vec![h.to_owned()]))
        .chain(
            children
                .iter()
                .map(|c| (format!("{c}::"), vec!["self".to_owned(), c.clone()])),
        );
    for (start, head) in starts {
        let mut from = 0;
        while let Some(i) = text[from..].find(&start) {
            let at = from + i;
            from = at + start.len();
            // A whole path: not the tail of `my_crate::` or of `other::lessons::`.
            if at > 0 && (bytes[at - 1].is_ascii_alphanumeric() || bytes[at - 1] == b'_') {
                continue;
            }
            if text[..at].ends_with("::") && head.len() == 2 {
                continue;
            }
            // `super::super::x` is read once, from its first `super`.
            if start == "super::" && text[..at].ends_with("super::") {
                continue;
            }
            expand(&text[from..], head.clone(), &mut out);
        }
    }
    out
}

/// Reads the path after `prefix::` at the start of `rest` into `out`.
fn expand(rest: &str, prefix: Vec<String>, out: &mut Vec<Vec<String>>) {
    let mut path = prefix;
    let mut rest = rest.trim_start();
    loop {
        if let Some(group) = rest.strip_prefix('{') {
            for item in split_group(group) {
                expand(item, path.clone(), out);
            }
            return;
        }
        let end = rest
            .find(|c: char| !(c.is_alphanumeric() || c == '_'))
            .unwrap_or(rest.len());
        if end == 0 {
            break;
        }
        path.push(rest[..end].to_owned());
        rest = &rest[end..];
        match rest.strip_prefix("::") {
            Some(r) => rest = r.trim_start(),
            None => break,
        }
    }
    out.push(path);
}

/// The top-level, comma-separated items of a `{…}` group whose `{` is already read.
fn split_group(group: &str) -> Vec<&str> {
    let mut items = Vec::new();
    let mut depth = 0_usize;
    let mut start = 0;
    for (i, c) in group.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => {
                items.push(&group[start..i]);
                return items;
            }
            '}' => depth -= 1,
            ',' if depth == 0 => {
                items.push(&group[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    items
}

/// The deepest module of `modules` a path names, seen from `module`, and the path's next
/// segment after it (an item, or a name the module re-exports).
fn resolve(
    module: &str,
    path: &[String],
    modules: &BTreeSet<String>,
) -> Option<(String, Option<String>)> {
    let mut at: Vec<&str> = if module.is_empty() {
        Vec::new()
    } else {
        module.split("::").collect()
    };
    let mut rest = path;
    match rest.first().map(String::as_str) {
        Some("crate") => {
            at.clear();
            rest = &rest[1..];
        }
        Some("self") => rest = &rest[1..],
        Some("super") => {
            while rest.first().map(String::as_str) == Some("super") {
                at.pop()?;
                rest = &rest[1..];
            }
        }
        _ => return None,
    }
    let mut used = 0;
    for segment in rest {
        at.push(segment);
        if modules.contains(&at.join("::")) {
            used += 1;
        } else {
            at.pop();
            break;
        }
    }
    Some((at.join("::"), rest.get(used).cloned()))
}

/// The cycles of `graph`, each once, as the modules around it (Tarjan's strongly connected
/// components of more than one module).
#[must_use]
pub fn cycles(graph: &Graph) -> Vec<Vec<String>> {
    struct State<'g> {
        graph: &'g Graph,
        index: BTreeMap<&'g str, usize>,
        low: BTreeMap<&'g str, usize>,
        stack: Vec<&'g str>,
        on_stack: BTreeSet<&'g str>,
        out: Vec<Vec<String>>,
    }
    fn visit<'g>(s: &mut State<'g>, v: &'g str) {
        let n = s.index.len();
        s.index.insert(v, n);
        s.low.insert(v, n);
        s.stack.push(v);
        s.on_stack.insert(v);
        for w in s.graph.get(v).into_iter().flatten() {
            let w = w.as_str();
            if !s.graph.contains_key(w) {
                continue;
            }
            if !s.index.contains_key(w) {
                visit(s, w);
                let low = s.low[v].min(s.low[w]);
                s.low.insert(v, low);
            } else if s.on_stack.contains(w) {
                let low = s.low[v].min(s.index[w]);
                s.low.insert(v, low);
            }
        }
        if s.low[v] == s.index[v] {
            let mut component = Vec::new();
            while let Some(w) = s.stack.pop() {
                s.on_stack.remove(w);
                component.push(w.to_owned());
                if w == v {
                    break;
                }
            }
            if component.len() > 1 {
                component.sort();
                s.out.push(component);
            }
        }
    }
    let mut s = State {
        graph,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on_stack: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in graph.keys() {
        if !s.index.contains_key(v.as_str()) {
            visit(&mut s, v);
        }
    }
    s.out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn graph_of(files: &[(&str, &str)]) -> Graph {
        let modules: BTreeSet<String> = files.iter().map(|(m, _)| (*m).to_owned()).collect();
        let texts: Vec<(String, String)> = files
            .iter()
            .map(|(m, t)| ((*m).to_owned(), strip_comments(t)))
            .collect();
        super::graph_of(&texts, &modules)
    }

    #[test]
    fn reads_groups_super_and_items_of_modules() {
        let g = graph_of(&[
            ("", "mod a; mod b; use crate::a::{X, c::Y}; b::f();"),
            ("a", "use super::b::Z; // crate::root_only"),
            (
                "a::c",
                "fn f() { super::super::b::g(); self::h(); x::a::f(); }",
            ),
            ("b", "use crate::Thing; let s = my_crate::a::X;"),
        ]);
        assert_eq!(g["a"], BTreeSet::from(["b".to_owned()]));
        assert_eq!(g["a::c"], BTreeSet::from(["b".to_owned()]));
        assert_eq!(g["b"], BTreeSet::from([String::new()]));
        assert_eq!(
            g[""],
            BTreeSet::from(["a".to_owned(), "a::c".to_owned(), "b".to_owned()])
        );
        // Through the root and `b`, all four modules are one knot.
        assert_eq!(cycles(&g).len(), 1);
        assert_eq!(cycles(&g)[0].len(), 4);
    }

    #[test]
    fn a_name_the_root_re_exports_is_its_module_s() {
        let g = graph_of(&[
            ("", "mod a;\nmod b;\npub use b::{Shape, other::X};"),
            ("a", "fn f(s: crate::Shape) {}"),
            ("b", ""),
        ]);
        assert_eq!(g["a"], BTreeSet::from(["b".to_owned()]));
        assert!(cycles(&g).is_empty());
    }

    #[test]
    fn a_chain_has_no_cycle() {
        let g = graph_of(&[
            ("", "use crate::a::f;"),
            ("a", "use crate::b::g;"),
            ("b", ""),
        ]);
        assert!(cycles(&g).is_empty());
    }

    /// The app's and the renderer's modules form no cycle (ARCHITECTURE.md's layers).
    #[test]
    fn no_module_cycle_in_the_app_or_the_renderer() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
        let mut found = Vec::new();
        for krate in ["qp-app", "qp-render", "qp-web"] {
            let g = graph(&root.join("crates").join(krate).join("src")).expect("sources");
            if std::env::var_os("QP_MODULES").is_some() {
                eprintln!("{krate}: {g:#?}");
            }
            for cycle in cycles(&g) {
                let named: Vec<_> = cycle
                    .iter()
                    .map(|m| if m.is_empty() { "(root)" } else { m.as_str() })
                    .collect();
                found.push(format!("{krate}: {}", named.join(" ↔ ")));
            }
        }
        assert!(found.is_empty(), "module cycles:\n{}", found.join("\n"));
    }
}
