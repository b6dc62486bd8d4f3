//! The pictures in words: every view, plane and plot of every lesson carries a description
//! built from its state, in the page's language (what a screen reader reads for it).

use egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

fn opened(lang: Lang, link: &str) -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(lang, GpuInfo::install(&render_state));
    app.set_lesson_list(false);
    let notes = app.apply_link(link).to_vec();
    assert!(notes.is_empty(), "{link}: {notes:?}");
    let mut h = qp_tests::app_harness(app, (1000.0, 640.0), render_state);
    h.run_steps(3);
    h
}

/// Every picture's (role, name, description), in the tree's order.
fn pictures(h: &Harness<'static, PlaygroundApp>) -> Vec<(Role, String, Option<String>)> {
    [Role::Canvas, Role::Image]
        .into_iter()
        .flat_map(|role| h.query_all_by_role(role))
        .map(|n| {
            let node = n.accesskit_node();
            (
                node.role(),
                node.label().unwrap_or_default(),
                node.description(),
            )
        })
        .collect()
}

#[test]
fn every_picture_of_every_lesson_is_told_in_words() {
    let ids = opened(Lang::En, "v=1").state().lesson_ids();
    let mut failures = Vec::new();
    let mut told = 0;
    for lang in [Lang::En, Lang::Fr] {
        for id in &ids {
            let h = opened(lang, &format!("v=1&l={id}&lang={}", lang.code()));
            for (role, name, description) in pictures(&h) {
                let text = description.unwrap_or_default();
                // A template left unfilled, a number gone wrong, or nothing at all.
                if text.trim().is_empty()
                    || text.contains('{')
                    || text.contains("NaN")
                    || text.contains("inf")
                {
                    failures.push(format!("{id} ({lang:?}): {role:?} {name:?}: {text:?}"));
                } else {
                    told += 1;
                }
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // Lessons with no picture (algebra, cost) tell nothing; the others must have been seen.
    assert!(told >= 2 * 8, "only {told} pictures found");
}

fn view_description(h: &Harness<'static, PlaygroundApp>) -> String {
    h.get_by_role(Role::Canvas)
        .accesskit_node()
        .description()
        .unwrap_or_default()
}

#[test]
fn the_rotation_view_says_what_three_links_show() {
    let keys = " With the focus on the view, the arrow keys turn it, + and − zoom, 0 resets it.";
    for (link, told) in [
        (
            "v=1&l=rotate&n=0,0,1&a=90&u=1,0,0",
            "The aeroplane has turned by 90.0° about N = (+0.000, +0.000, +1.000); U = (+1.00, +0.00, +0.00) becomes U′ = (+0.000, +1.000, +0.000).",
        ),
        (
            "v=1&l=rotate&n=1,0,0&a=180&u=0,1,0",
            "The aeroplane has turned by 180.0° about N = (+1.000, +0.000, +0.000); U = (+0.00, +1.00, +0.00) becomes U′ = (+0.000, −1.000, +0.000).",
        ),
        (
            "v=1&l=rotate&n=1,1,1&a=120&u=1,0,0",
            "The aeroplane has turned by 120.0° about N = (+0.577, +0.577, +0.577); U = (+1.00, +0.00, +0.00) becomes U′ = (+0.000, +1.000, +0.000).",
        ),
    ] {
        let h = opened(Lang::En, link);
        assert_eq!(view_description(&h), format!("{told}{keys}"), "{link}");
    }
}

#[test]
fn a_composition_says_its_step_and_then_its_single_rotation() {
    let h = opened(Lang::Fr, "v=1&l=compose&lang=fr&r=1,0,0,90;0,1,0,90&t=1.5");
    let views: Vec<String> = pictures(&h).into_iter().filter_map(|p| p.2).collect();
    assert_eq!(views.len(), 2, "{views:?}");
    assert!(
        views[0].contains(
            "Étape 2 sur 2\u{a0}: R2, 90,0° autour de (+0,000\u{a0}; +1,000\u{a0}; +0,000)."
        ),
        "{views:?}"
    );
    // The reversed order applies R1 second.
    assert!(
        views[1].contains("Étape 2 sur 2\u{a0}: R1, 90,0°"),
        "{views:?}"
    );
    let h = opened(Lang::En, "v=1&l=compose&r=1,0,0,90;0,1,0,90&t=3");
    let views: Vec<String> = pictures(&h).into_iter().filter_map(|p| p.2).collect();
    // Q2·Q1 of two quarter turns about x then y: 120° about (1, 1, −1)/√3.
    assert!(
        views[0].contains("The single rotation Q2·Q1: 120.0° about (+0.577, +0.577, −0.577)"),
        "{views:?}"
    );
}

#[test]
fn the_focused_view_turns_with_the_arrow_keys_and_zooms_with_plus() {
    let mut h = opened(Lang::En, "v=1&l=rotate");
    let before = h.state_mut().link();
    // Tab until the view has the focus, as a keyboard user would.
    let mut reached = false;
    for _ in 0..80 {
        h.key_press(egui::Key::Tab);
        h.run();
        if h.get_by_role(Role::Canvas).is_focused() {
            reached = true;
            break;
        }
    }
    assert!(reached, "Tab never reached the 3D view");
    h.key_press(egui::Key::ArrowRight);
    h.run();
    h.key_press(egui::Key::Plus);
    h.run();
    let after = h.state_mut().link();
    assert_ne!(before, after, "the camera did not move");
    // The arrow turned the view, not the animation: the angle is still the lesson's own
    // (a link leaves out what is as the lesson starts).
    assert!(!after.contains("&a="), "{after}");
    assert!(
        h.get_by_role(Role::Canvas).is_focused(),
        "the arrows moved the focus away"
    );
    h.key_press(egui::Key::Num0);
    h.run();
    assert_eq!(h.state_mut().link(), before, "0 puts the camera back");
}

/// The role a control of the native tree has in the page's mirror (`qp-web`'s `a11y.rs`:
/// combo boxes and what is clickable and nothing else are buttons there), if it is one.
fn mirrored_control(node: &egui::accesskit::Node) -> Option<&'static str> {
    Some(match node.role() {
        Role::Button | Role::DefaultButton | Role::ComboBox => "button",
        Role::CheckBox => "checkbox",
        Role::RadioButton => "radio",
        Role::Slider => "slider",
        Role::SpinButton => "spinbutton",
        Role::TextInput | Role::MultilineTextInput | Role::SearchInput | Role::NumberInput => {
            "textbox"
        }
        // Text that can be selected takes clicks, and stays text.
        Role::Canvas | Role::Image | Role::ScrollBar | Role::Label | Role::Heading => {
            return None;
        }
        _ if node.supports_action(egui::accesskit::Action::Click) => "button",
        _ => return None,
    })
}

#[test]
fn the_pages_tree_has_the_controls_of_the_native_tree() {
    // The page's trees as the browser suite last saw them (tests/browser/aria, reviewed).
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("browser/aria");
    let roles = [
        "button",
        "checkbox",
        "radio",
        "slider",
        "spinbutton",
        "textbox",
    ];
    let mut compared = 0;
    let mut failures = Vec::new();
    for entry in std::fs::read_dir(&dir).expect("tests/browser/aria") {
        let path = entry.expect("entry").path();
        let Some((lesson, lang)) = path
            .file_name()
            .and_then(|n| n.to_str())
            .and_then(|n| n.strip_suffix(".yml"))
            .and_then(|n| n.split_once('.'))
        else {
            continue;
        };
        let page = std::fs::read_to_string(&path).expect("a tree");
        let count_page = |role: &str| {
            page.lines()
                .map(|l| {
                    l.trim_start()
                        .trim_start_matches("- ")
                        .trim_start_matches('\'')
                })
                .filter(|l| {
                    l.strip_prefix(role)
                        .is_some_and(|rest| rest.starts_with([' ', ':', '\n']) || rest.is_empty())
                })
                .count()
        };
        let lang = if lang == "fr" { Lang::Fr } else { Lang::En };
        let render_state = qp_tests::lavapipe_render_state();
        let mut app = PlaygroundApp::new(lang, GpuInfo::install(&render_state));
        // As the page: it saves pictures and records videos.
        app.set_export_supported(true);
        let link = format!("v=1&l={lesson}&lang={}", lang.code());
        assert!(app.apply_link(&link).is_empty(), "{link}");
        // The browser suite's window.
        let mut h = qp_tests::app_harness(app, (1280.0, 800.0), render_state);
        h.run_steps(3);
        let native: Vec<&'static str> = h
            .root()
            .query_all(egui_kittest::kittest::by())
            .filter_map(|n| mirrored_control(n.accesskit_node().data()))
            .collect();
        for role in roles {
            let (in_page, in_app) = (
                count_page(role),
                native.iter().filter(|r| **r == role).count(),
            );
            if in_page != in_app {
                failures.push(format!(
                    "{link}: {in_page} {role} in the page's tree, {in_app} natively"
                ));
            }
        }
        compared += 1;
    }
    assert!(compared >= 22, "only {compared} trees compared");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
