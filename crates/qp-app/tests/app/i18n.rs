//! Every user-facing string lives in the translation tables, in both languages.

use std::path::Path;

/// String literals of Rust source (comments skipped), with their line numbers.
fn literals(src: &str) -> Vec<(usize, String, String)> {
    let mut out = Vec::new();
    for (n, line) in src.lines().enumerate() {
        let code = line.trim_start();
        if code.starts_with("//") || code.starts_with("#[") {
            continue;
        }
        let mut chars = line.char_indices().peekable();
        while let Some((i, c)) = chars.next() {
            match c {
                '/' if chars.peek().is_some_and(|(_, d)| *d == '/') => break,
                // A char literal such as '"' must not open a string.
                '\'' => {
                    let rest = &line[i + 1..];
                    if let Some(end) = rest.find('\'').filter(|&e| e <= 4) {
                        for _ in 0..=end {
                            chars.next();
                        }
                    }
                }
                '"' => {
                    let mut s = String::new();
                    while let Some((_, d)) = chars.next() {
                        match d {
                            '\\' => {
                                chars.next();
                            }
                            '"' => break,
                            _ => s.push(d),
                        }
                    }
                    out.push((n + 1, s, line[..i].to_owned()));
                }
                _ => {}
            }
        }
    }
    out
}

/// Literals with words that are still not prose to translate, and why.
const NOT_PROSE: [(&str, &str); 6] = [
    ("key{i}", "an egui id of a keyframe's widgets"),
    ("cost_{group:?}", "an egui id of a cost table"),
    (
        "matrix",
        "a plot series' id (the legend is the translated stab_legend)",
    ),
    (
        "quat",
        "a plot series' id (the legend is the translated stab_legend)",
    ),
    ("matrix+polar", "a plot series' id"),
    ("quat+renorm", "a plot series' id"),
];

/// Whether a literal is not prose: ids, link keys, formats, notation.
fn allowed(text: &str, before: &str) -> bool {
    // Identifiers for egui state and link keys are not shown.
    let id_contexts = [
        "from_id_salt(",
        "Id::unique(",
        "id_salt(",
        "Grid::new(",
        "v.float(",
        "v.floats(",
        "v.flag(",
        "v.flags(",
        "v.uint(",
        "visit_turn(v, ",
        "visit_turns(v, ",
        "visit_camera(v, ",
        "id: &str = ",
        // The id argument of `AxisAngleInput::ui`.
        ".ui(ui, s, ",
    ];
    if id_contexts
        .iter()
        .any(|c| before.trim_end().ends_with(c.trim_end()))
    {
        return true;
    }
    // A lesson's id is returned alone on its line.
    if before.trim().is_empty()
        && !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_ascii_lowercase() || c.is_ascii_digit())
    {
        return true;
    }
    if NOT_PROSE.iter().any(|(t, _)| *t == text) {
        return true;
    }
    // Formats and notation: no word of three or more letters outside `{…}` placeholders,
    // except the lecture's function names.
    let mut depth = 0;
    let mut outside = String::new();
    for c in text.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            c if depth == 0 => outside.push(c),
            _ => {}
        }
    }
    outside
        .split(|c: char| !c.is_alphabetic())
        .all(|w| w.chars().count() < 3 || NOTATION.contains(&w))
}

/// Function names of the lecture's formulas, the same in both languages.
const NOTATION: [&str; 7] = ["arg", "det", "sin", "cos", "sqrt", "ZYX", "rad"];

#[test]
fn no_lesson_file_holds_a_literal_ui_string() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lessons");
    let mut found = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("lessons folder") {
        let path = entry.expect("entry").path();
        let src = std::fs::read_to_string(&path).expect("source");
        // Unit tests at the end of a file may use any text.
        let src = src.split("#[cfg(test)]").next().unwrap_or_default();
        for (line, text, before) in literals(src) {
            if !allowed(&text, &before) {
                found.push(format!("{}:{line}: {text:?}", path.display()));
            }
        }
    }
    assert!(
        found.is_empty(),
        "move these into i18n.rs:\n{}",
        found.join("\n")
    );
}

#[test]
fn the_scanner_finds_prose_and_lets_notation_through() {
    assert!(allowed("matrix", "series(run, "));
    let src = "ui.label(\"Hello there\"); // \"comment\"\nlet c = '\"'; ui.label(format!(\"{} = {:.1}°\", a));\nui.label(\"w\");";
    let lits = literals(src);
    let texts: Vec<&str> = lits.iter().map(|(_, t, _)| t.as_str()).collect();
    assert_eq!(texts, ["Hello there", "{} = {:.1}°", "w"]);
    assert!(!allowed("Hello there", "ui.label("));
    assert!(allowed("{} = {:.1}°", "ui.label(format!("));
    assert!(allowed("rotate", "        "));
    assert!(allowed("r", "common::visit_turns(v, "));
}

/// `(field, text)` pairs of a language, read from its Debug form.
fn fields(debug: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = debug.split_once('{').map_or("", |(_, r)| r);
    while let Some((key, after)) = rest.split_once(": \"") {
        let key = key.trim_start_matches([',', ' ', '\n']).trim().to_owned();
        let mut value = String::new();
        let mut chars = after.char_indices();
        let mut end = after.len();
        while let Some((i, c)) = chars.next() {
            match c {
                '\\' => {
                    if let Some((_, d)) = chars.next() {
                        value.push(d);
                    }
                }
                '"' => {
                    end = i + 1;
                    break;
                }
                _ => value.push(c),
            }
        }
        out.push((key, value));
        rest = &after[end..];
    }
    out
}

#[test]
fn every_key_has_a_text_in_both_languages() {
    let en = fields(&format!("{:?}", qp_app::i18n::EN));
    let fr = fields(&format!("{:?}", qp_app::i18n::FR));
    assert!(en.len() > 100, "only {} keys read", en.len());
    let keys = |v: &[(String, String)]| v.iter().map(|(k, _)| k.clone()).collect::<Vec<_>>();
    assert_eq!(keys(&en), keys(&fr));
    for ((key, e), (_, f)) in en.iter().zip(&fr) {
        assert!(
            !e.trim().is_empty() && !f.trim().is_empty(),
            "{key} is empty"
        );
    }
    // French is a translation, not a copy: most texts differ (names and notation may not).
    let same = en.iter().zip(&fr).filter(|((_, e), (_, f))| e == f).count();
    assert!(
        same * 5 < en.len(),
        "{same} of {} texts are identical in both languages",
        en.len()
    );
}
