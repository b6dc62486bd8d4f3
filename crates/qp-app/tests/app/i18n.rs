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
        // The id argument of `AxisAngleInput::ui` and of the representations' number rows.
        ".ui(ui, s, ",
        "number_fields(ui, ",
        // A lesson's link id on its registry line (`rotation::RotationLesson: "rotate", …`).
        "Lesson:",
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
const NOTATION: [&str; 9] = [
    "arg", "det", "sin", "cos", "sqrt", "ZYX", "rad", "RᵀR", "slerp",
];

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
        // The last word before `: "`: fields that are not text (a bool) come before it.
        let key = key
            .rsplit([',', ' ', '\n'])
            .find(|k| !k.is_empty())
            .unwrap_or_default()
            .to_owned();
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

/// `(field, text)` pairs of a language with `\u{…}` escapes decoded (the Debug form writes some).
fn decoded_fields(debug: &str) -> Vec<(String, String)> {
    fields(debug)
        .into_iter()
        .map(|(k, v)| {
            let mut out = String::new();
            let mut rest = v.as_str();
            // `fields` dropped the backslash of `\u{a0}`: what is left is `u{a0}`.
            while let Some(i) = rest.find("u{") {
                let (head, tail) = rest.split_at(i);
                out.push_str(head);
                let decoded = tail[2..].split_once('}').and_then(|(hex, after)| {
                    u32::from_str_radix(hex, 16)
                        .ok()
                        .and_then(char::from_u32)
                        .map(|c| (c, after))
                });
                if let Some((c, after)) = decoded {
                    out.push(c);
                    rest = after;
                } else {
                    out.push_str("u{");
                    rest = &tail[2..];
                }
            }
            out.push_str(rest);
            (k, out)
        })
        .collect()
}

/// French typography: a no-break space before `:` `;` `?` `!`, and « » instead of ASCII quotes.
fn french_typography_errors(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut errors = Vec::new();
    for (i, &c) in chars.iter().enumerate() {
        if matches!(c, ':' | ';' | '?' | '!') {
            let before = i.checked_sub(1).map(|j| chars[j]);
            if !matches!(before, Some('\u{a0}' | '\u{202f}')) {
                errors.push(format!("no no-break space before {c:?} in {text:?}"));
            }
        }
        if c == '"' {
            errors.push(format!("ASCII quote in {text:?}"));
        }
    }
    errors
}

#[test]
fn french_texts_follow_french_typography() {
    let fr = decoded_fields(&format!("{:?}", qp_app::i18n::FR));
    assert!(fr.len() > 100);
    let errors: Vec<String> = fr
        .iter()
        .flat_map(|(key, text)| {
            french_typography_errors(text)
                .into_iter()
                .map(move |e| format!("{key}: {e}"))
        })
        .collect();
    assert!(errors.is_empty(), "{}", errors.join("\n"));
    // The checker itself.
    assert_eq!(french_typography_errors("Moteur graphique: x").len(), 1);
    assert_eq!(french_typography_errors("Moteur graphique : x").len(), 1);
    assert!(french_typography_errors("Moteur graphique\u{a0}: x ; y").len() == 1);
    assert!(french_typography_errors("« a »\u{a0}!").is_empty());
    assert_eq!(french_typography_errors("\"a\"").len(), 2);
}

/// A colon written after a placeholder (`"{}: …"`) in code: in French it needs its space,
/// so labels go through `Strings::tag` or `Strings::colon` instead.
fn colon_after_placeholder(text: &str) -> bool {
    let mut depth = 0_i32;
    let mut prev = ' ';
    for c in text.chars() {
        match c {
            '{' => depth += 1,
            '}' => depth -= 1,
            ':' if depth == 0 && prev == '}' => return true,
            _ => {}
        }
        prev = c;
    }
    false
}

#[test]
fn no_code_glues_a_colon_to_a_translated_label() {
    let src_dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files: Vec<_> = std::fs::read_dir(src_dir.join("lessons"))
        .expect("lessons folder")
        .map(|e| e.expect("entry").path())
        .collect();
    files.extend(["lib.rs", "link.rs", "plot.rs"].map(|f| src_dir.join(f)));
    let mut found = Vec::new();
    for path in files {
        let src = std::fs::read_to_string(&path).expect("source");
        let src = src.split("#[cfg(test)]").next().unwrap_or_default();
        for (line, text, _) in literals(src) {
            if colon_after_placeholder(&text) {
                found.push(format!("{}:{line}: {text:?}", path.display()));
            }
        }
    }
    assert!(found.is_empty(), "use Strings::tag:\n{}", found.join("\n"));
    assert!(colon_after_placeholder("{}: {v}"));
    assert!(colon_after_placeholder("{diff:.1e}: {}"));
    assert!(!colon_after_placeholder("{} {:.2} ({} 45 / 28 = {:.2})"));
}

#[test]
fn every_character_of_both_languages_and_of_the_code_has_a_glyph_in_the_subset_fonts() {
    let ctx = egui::Context::default();
    qp_app::setup_context(&ctx);
    // One pass installs the fonts; its texture upload has nowhere to go here.
    ctx.run_ui(egui::RawInput::default(), |_| {})
        .textures_delta
        .clear();
    let mut texts: Vec<String> = [
        format!("{:?}", qp_app::i18n::EN),
        format!("{:?}", qp_app::i18n::FR),
    ]
    .iter()
    .flat_map(|debug| decoded_fields(debug).into_iter().map(|(_, t)| t))
    .collect();
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files: Vec<_> = std::fs::read_dir(src.join("lessons"))
        .expect("lessons folder")
        .chain(std::fs::read_dir(&src).expect("src folder"))
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "rs"))
        .collect();
    files.sort();
    for file in files {
        let code = std::fs::read_to_string(&file).expect("source");
        let code = code.split("#[cfg(test)]").next().unwrap_or_default();
        texts.extend(literals(code).into_iter().map(|(_, t, _)| t));
    }
    let mut missing = std::collections::BTreeSet::new();
    for family in [egui::FontFamily::Proportional, egui::FontFamily::Monospace] {
        let font = egui::FontId::new(12.0, family);
        for c in texts.iter().flat_map(|t| t.chars()) {
            if !c.is_control() && !ctx.fonts_mut(|f| f.has_glyph(&font, c)) {
                missing.insert(format!("{c} U+{:04X} ({:?})", u32::from(c), font.family));
            }
        }
    }
    assert!(missing.is_empty(), "no glyph for {missing:?}");
}
