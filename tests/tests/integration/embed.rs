//! The embed's options (`full`, `fs`, `lock`, `strip`, `vals`, and composition's `vw`): a
//! snapshot of each, and what each one lets a reader do, driven by labels.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _, by};
use qp_app::i18n::{EN, Lang};
use qp_app::{GpuInfo, PlaygroundApp};

/// An embed of `link` in a slide's 960×540 frame; `fullscreen` as the platform says.
fn embed(link: &str, fullscreen: Option<bool>) -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    app.set_embed(true);
    app.set_fullscreen(fullscreen);
    let notes = app.apply_link(link).to_vec();
    assert!(notes.is_empty(), "{link}: {notes:?}");
    let mut h = qp_tests::app_harness(app, (960.0, 540.0), render_state);
    h.run_steps(3);
    h
}

/// The text of every label that starts with `prefix` (AccessKit keeps a label's text as its value).
fn labels_starting(h: &Harness<'static, PlaygroundApp>, prefix: &str) -> Vec<String> {
    h.query_all(by().label_contains(prefix))
        .filter_map(|n| n.accesskit_node().value())
        .filter(|l| l.starts_with(prefix))
        .collect()
}

#[test]
fn each_embed_option_in_its_snapshot() {
    let options = qp_tests::snapshot_options();
    let mut failures = Vec::new();
    for (name, link, fullscreen) in [
        // 360°: the aeroplane is home, and only the values say Q = −1.
        (
            "embed_rotate_values_strip",
            "v=1&l=rotate&a=360&vals=1&strip=1",
            Some(false),
        ),
        (
            "embed_compose_one_view_values",
            "v=1&l=compose&vw=10&t=1.5&vals=1",
            Some(false),
        ),
        (
            "embed_interpolate_values",
            "v=1&l=interpolate&t=0.5&vals=1&fs=0",
            Some(false),
        ),
        (
            "embed_rotate_locked_bare",
            "v=1&l=rotate&lock=1&full=0&fs=0",
            Some(false),
        ),
    ] {
        let mut h = embed(link, fullscreen);
        if let Err(e) = h.try_snapshot_options(name, &options) {
            failures.push(format!("{name}: {e}"));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn the_values_tell_360_from_720_and_name_the_product() {
    let h = embed("v=1&l=rotate&a=360&vals=1", None);
    let q = labels_starting(&h, "Q = ");
    assert_eq!(q.len(), 1, "{q:?}");
    assert!(q[0].contains("1.0000"), "{q:?}");
    assert!(
        q[0].starts_with("Q = (-1.0000") || q[0].starts_with("Q = (−1.0000"),
        "{q:?}"
    );
    let h = embed("v=1&l=rotate&a=720&vals=1", None);
    let q = labels_starting(&h, "Q = ");
    assert!(q[0].starts_with("Q = (+1.0000"), "{q:?}");
    // Composition: the product in the lecture's order, Q2·Q1 for "R1 then R2".
    let h = embed("v=1&l=compose&vals=1", None);
    assert_eq!(labels_starting(&h, "Q2·Q1 = ").len(), 1);
    // Interpolation: t and one q(t) per method shown.
    let h = embed("v=1&l=interpolate&t=0.25&m=11000&vals=1", None);
    assert_eq!(labels_starting(&h, "t = 0.250").len(), 1);
    assert_eq!(h.query_all(by().label_contains("q(t) = ")).count(), 2);
    // Off by default.
    let h = embed("v=1&l=rotate&a=360", None);
    assert!(labels_starting(&h, "Q = ").is_empty());
}

#[test]
fn a_locked_embed_ignores_drags_and_keys_but_still_plays() {
    let mut free = embed("v=1&l=rotate", None);
    let centre = free.get_by_label(EN.viewport).rect().center();
    qp_tests::drag(&mut free, centre, centre + egui::vec2(120.0, 40.0));
    assert!(
        free.state_mut().link().contains("&c="),
        "an unlocked view orbits"
    );

    let link = "v=1&l=rotate&lang=en&lock=1&a=90";
    let mut h = embed(link, None);
    let centre = h.get_by_label(EN.viewport).rect().center();
    qp_tests::drag(&mut h, centre, centre + egui::vec2(120.0, 40.0));
    h.hover_at(centre);
    h.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Point,
        delta: egui::vec2(0.0, -200.0),
        modifiers: egui::Modifiers::NONE,
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
    });
    h.run_steps(2);
    for key in [egui::Key::R, egui::Key::ArrowRight, egui::Key::ArrowLeft] {
        h.key_press(key);
        h.run_steps(1);
    }
    assert_eq!(
        h.state_mut().link(),
        link,
        "a locked view stays as prepared"
    );
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(h.state().is_playing(), "Space still plays");
}

#[test]
fn the_strip_plays_steps_and_scrubs() {
    let mut h = embed("v=1&l=compose&strip=1", None);
    h.get_by_label(EN.play).click();
    h.run_steps(3);
    assert!(h.state().is_playing());
    h.get_by_label(EN.pause).click();
    h.run_steps(2);
    assert!(!h.state().is_playing());
    h.get_by_label(EN.step_forward).click();
    h.run_steps(2);
    let link = h.state_mut().link();
    assert!(link.contains("&t=1&") || link.ends_with("&t=1"), "{link}");
    // The scrubber is a slider holding t.
    let slider = h.get_by_role(egui::Role::Slider);
    assert_eq!(slider.accesskit_node().numeric_value(), Some(1.0));
    // No strip where there is nothing to play, and none unless asked for.
    let h = embed("v=1&l=algebra&strip=1", None);
    assert!(h.query_by_label(EN.play).is_none());
    let h = embed("v=1&l=compose", None);
    assert!(h.query_by_label(EN.play).is_none());
}

#[test]
fn the_full_screen_button_and_the_full_page_link_show_where_asked_and_possible() {
    let mut h = embed("v=1&l=rotate", Some(false));
    assert!(h.query_by_label(EN.open_full).is_some());
    h.get_by_label(EN.fullscreen_enter).click();
    h.run_steps(1);
    assert!(h.state_mut().take_fullscreen_request());
    assert!(!h.state_mut().take_fullscreen_request(), "taken once");
    h.state_mut().set_fullscreen(Some(true));
    h.run_steps(2);
    assert!(h.query_by_label(EN.fullscreen_exit).is_some());
    // A frame that may not go full screen shows no button; `fs=0` and `full=0` hide them.
    let h = embed("v=1&l=rotate", None);
    assert!(h.query_by_label(EN.fullscreen_enter).is_none());
    let h = embed("v=1&l=rotate&fs=0&full=0", Some(false));
    assert!(h.query_by_label(EN.fullscreen_enter).is_none());
    assert!(h.query_by_label(EN.open_full).is_none());
}

#[test]
fn the_composition_shows_one_view_when_asked() {
    for (link, views) in [
        ("v=1&l=compose", 2),
        ("v=1&l=compose&vw=10", 1),
        ("v=1&l=compose&vw=01", 1),
    ] {
        let h = embed(link, None);
        assert_eq!(h.get_all_by_label(EN.viewport).count(), views, "{link}");
    }
    // "00" names no view: both are shown, and the link reads without a note.
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    assert!(app.apply_link("v=1&l=compose&vw=00").is_empty());
    assert_eq!(app.link(), "v=1&l=compose&lang=en");
}

#[test]
fn the_share_section_writes_the_embed_options_into_the_embed_code() {
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    app.set_lesson_list(false);
    app.set_page_url("https://example.org/qp/");
    let mut h = qp_tests::app_harness(app, (1000.0, 1200.0), render_state);
    h.run();
    h.get_by_label("Copy embed code").click();
    h.run_steps(2);
    assert!(h.query_by_label(EN.copied).is_some());
    // Until the "copied" note goes, which moves the options up.
    for _ in 0..400 {
        if h.query_by_label(EN.copied).is_none() {
            break;
        }
        h.run_steps(5);
    }
    for option in [EN.embed_lock, EN.embed_values, EN.embed_full_link] {
        h.get_by_label(option).click();
        h.run_steps(2);
    }
    let code = h.state_mut().embed_code();
    assert!(
        code.contains("?embed#v=1&l=rotate&lang=en&full=0&lock=1&vals=1\""),
        "{code}"
    );
    assert!(
        code.contains("title=\"Rotation by a quaternion — Quaternion Playground\""),
        "the frame is named after its lesson: {code}"
    );
    // The embed opened from that code shows what was chosen.
    let fragment = code
        .split_once('#')
        .and_then(|(_, rest)| rest.split_once('"'))
        .map(|(f, _)| f.to_owned())
        .unwrap_or_default();
    let h = embed(&fragment, Some(false));
    assert!(h.query_by_label(EN.open_full).is_none());
    assert_eq!(labels_starting(&h, "Q = ").len(), 1);
}

#[test]
fn in_a_slide_s_frame_the_strip_keeps_the_full_page_link_on_its_row() {
    let bottom = |h: &Harness<'static, PlaygroundApp>, label: &str| {
        h.get_by_label(label)
            .accesskit_node()
            .bounding_box()
            .map(|b| (b.y0, b.y1))
            .expect(label)
    };
    let mut failures = Vec::new();
    // The frames of the example decks and of a slide at half and full HD.
    for size in [
        (640.0, 360.0),
        (960.0, 540.0),
        (1280.0, 720.0),
        (480.0, 270.0),
    ] {
        for lang in [Lang::En, Lang::Fr] {
            let s = lang.strings();
            let render_state = qp_tests::lavapipe_render_state();
            let mut app = PlaygroundApp::new(lang, GpuInfo::install(&render_state));
            app.set_embed(true);
            app.set_fullscreen(Some(false));
            let link = format!("v=1&l=rotate&lang={}&strip=1", lang.code());
            assert!(app.apply_link(&link).is_empty());
            let mut h = qp_tests::app_harness(app, size, render_state);
            h.run_steps(3);
            let play = bottom(&h, s.play);
            let full = bottom(&h, s.open_full);
            let screen = bottom(&h, s.fullscreen_enter);
            if size == (640.0, 360.0)
                && lang == Lang::Fr
                && let Err(e) = h.try_snapshot_options(
                    "embed_rotate_strip_fr_640",
                    &qp_tests::snapshot_options(),
                )
            {
                failures.push(e.to_string());
            }
            if full.0 > play.1 || screen.0 > play.1 || full.1 > f64::from(size.1) {
                failures.push(format!(
                    "{size:?} {lang:?}: Play {play:?}, Full screen {screen:?}, the full page {full:?}"
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
