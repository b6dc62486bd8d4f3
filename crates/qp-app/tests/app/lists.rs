//! The lists of lessons written outside the registry (docs, scripts) name exactly the
//! registry's lessons: a lesson added or renamed fails here until they say so too.

use std::path::Path;

use qp_app::i18n::EN;
use qp_app::lessons::registry;

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

fn read(path: &str) -> String {
    std::fs::read_to_string(root().join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn ids() -> Vec<&'static str> {
    registry().iter().map(|l| l.id()).collect()
}

#[test]
fn the_readme_lists_every_lesson_in_the_registrys_order() {
    let readme = read("README.md");
    let section = readme
        .split("## Lessons\n")
        .nth(1)
        .and_then(|rest| rest.split("\n## ").next())
        .expect("README has a Lessons section");
    let named: Vec<&str> = section
        .lines()
        .filter_map(|l| l.strip_prefix("- **"))
        .filter_map(|l| l.split("**").next())
        .collect();
    let titles: Vec<&str> = registry().iter().map(|l| l.title(&EN)).collect();
    assert_eq!(
        named.len(),
        titles.len(),
        "README lists {named:?}, the registry {titles:?}"
    );
    for (name, title) in named.iter().zip(&titles) {
        assert!(
            title.starts_with(name),
            "README's {name:?} where the registry has {title:?}"
        );
    }
}

/// The keys a row of the link-key table names: its backticked words, `v0`…`v11` spelled out.
fn keys_of_row(row: &str) -> std::collections::BTreeSet<String> {
    let words: Vec<&str> = row.split('`').skip(1).step_by(2).collect();
    let key = |w: &str| {
        let mut chars = w.chars();
        chars.next().is_some_and(|c| c.is_ascii_lowercase())
            && chars.all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
    };
    let mut keys = std::collections::BTreeSet::new();
    for (i, w) in words.iter().enumerate() {
        if !key(w) {
            continue;
        }
        // `v0`…`v11`: a range, its first and last written.
        let ranged = row.contains(&format!("`{w}`…`"));
        if let (true, Some(last)) = (ranged, words.get(i + 1)) {
            let stem = w.trim_end_matches(|c: char| c.is_ascii_digit());
            let from: usize = w[stem.len()..].parse().unwrap_or(0);
            let to: usize = last[stem.len().min(last.len())..].parse().unwrap_or(from);
            keys.extend((from..=to).map(|k| format!("{stem}{k}")));
        } else {
            keys.insert((*w).to_owned());
        }
    }
    keys
}

#[test]
fn the_link_key_table_names_every_lesson_and_exactly_its_keys() {
    let doc = read("docs/testing.md");
    let section = doc
        .split("## The link format\n")
        .nth(1)
        .and_then(|rest| rest.split("\n## ").next())
        .expect("docs/testing.md has a section on the link format");
    let mut rows = std::collections::BTreeMap::new();
    for line in section.lines() {
        if let Some(rest) = line.strip_prefix("| `")
            && let Some((id, keys)) = rest.split_once("` |")
        {
            rows.insert(id.to_owned(), keys_of_row(keys));
        }
    }
    let mut ids = ids();
    ids.sort_unstable();
    assert_eq!(
        rows.keys().map(String::as_str).collect::<Vec<_>>(),
        ids,
        "docs/testing.md's link-key table against the registry"
    );
    for mut lesson in registry() {
        let mut visited = qp_app::link::Collector::default();
        lesson.visit_link(&mut visited);
        let keys: std::collections::BTreeSet<String> = visited
            .fields
            .iter()
            .map(|(k, _)| (*k).to_owned())
            .collect();
        assert_eq!(
            rows[lesson.id()],
            keys,
            "docs/testing.md's keys of {} against its visit_link",
            lesson.id()
        );
    }
}

#[test]
fn the_webkit_loads_visit_every_lesson() {
    let script = read("tests/browser/loads.mjs");
    let list = script
        .split("process.env.QP_LESSONS || \"")
        .nth(1)
        .and_then(|rest| rest.split('"').next())
        .expect("loads.mjs's default list of lessons");
    let listed: Vec<&str> = list.split(',').collect();
    assert_eq!(
        listed,
        ids(),
        "tests/browser/loads.mjs against the registry"
    );
}
