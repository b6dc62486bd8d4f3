//! Lesson behaviour through kittest's AccessKit queries, and snapshots at meaningful states.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};
use qp_core::{Quat, Vec3};

fn harness(lesson: &str) -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let gpu = GpuInfo::install(&render_state);
    let mut app = PlaygroundApp::new(Lang::En, gpu);
    assert!(app.select_lesson(lesson), "no lesson {lesson}");
    // Snapshots of one lesson leave the list of lessons out (a new lesson changes none of them).
    app.set_lesson_list(false);
    let mut h = qp_tests::app_harness(app, (1000.0, 640.0), render_state);
    h.run();
    h
}

/// The lessons print quaternions as `(w, x, y, z)` with four decimals.
fn printed(q: Quat<f32>) -> String {
    qp_app::num::signed_tuple(&qp_app::i18n::EN, q.to_wxyz().map(f64::from), 4)
}

fn step_right(h: &mut Harness<'static, PlaygroundApp>, n: usize) {
    for _ in 0..n {
        h.key_press(egui::Key::ArrowRight);
        h.run();
    }
}

fn viewport_pixels_changed(a: &image::RgbaImage, b: &image::RgbaImage, x0: u32) -> usize {
    let mut n = 0;
    for y in 0..a.height() {
        for x in x0..a.width() {
            let (p, q) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
            if p.iter().zip(q).any(|(u, v)| u.abs_diff(v) > 2) {
                n += 1;
            }
        }
    }
    n
}

#[test]
fn composition_shows_the_cores_q2_q1_for_the_preset() {
    let h = harness("compose");
    let q1 = Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 90_f32.to_radians()).unwrap();
    let q2 = Quat::from_axis_angle(Vec3::new(0.0, 1.0, 0.0), 90_f32.to_radians()).unwrap();
    let _ = h.get_by_label(&format!("Q2·Q1 = {}", printed(q2 * q1)));
    let _ = h.get_by_label(&format!("Q1·Q2 = {}", printed(q1 * q2)));
    let _ =
        h.get_by_label("The two orders give different rotations: the product does not commute.");
}

#[test]
fn swapping_the_order_shows_q1_q2() {
    let mut h = harness("compose");
    let q1 = Quat::from_axis_angle(Vec3::new(1.0, 0.0, 0.0), 90_f32.to_radians()).unwrap();
    let q2 = Quat::from_axis_angle(Vec3::new(0.0, 1.0, 0.0), 90_f32.to_radians()).unwrap();
    h.get_by_label("Swap order").click();
    h.run();
    // R1 is now 90° about y: the product the lesson shows as Q2·Q1 is the old Q1·Q2.
    let _ = h.get_by_label(&format!("Q2·Q1 = {}", printed(q1 * q2)));
    assert!(
        h.query_by_label(&format!("Q2·Q1 = {}", printed(q2 * q1)))
            .is_none()
    );
}

#[test]
fn minus_q_draws_the_same_picture() {
    let mut h = harness("rotate");
    let before = h.render().expect("render");
    let q_text = |h: &Harness<'static, PlaygroundApp>, s: &str| h.query_by_label(s).is_some();
    assert!(q_text(&h, "+0.9397"));
    h.get_by_label("Show −Q (the same rotation)").click();
    h.run();
    // The numbers changed sign, and the heading names −Q…
    assert!(q_text(&h, "−0.9397"));
    assert!(q_text(&h, qp_app::i18n::EN.quaternion_negated));
    assert!(!q_text(&h, qp_app::i18n::EN.quaternion));
    let after = h.render().expect("render");
    // …but the viewport (right of the side panel) is pixel-identical.
    let panel = qp_app::Layout::Desktop.side_panel_width(1000.0) as u32;
    let changed = viewport_pixels_changed(&before, &after, panel);
    assert_eq!(changed, 0, "−Q must draw exactly the same rotation");
}

#[test]
fn composition_at_the_end_of_r1() {
    let mut h = harness("compose");
    // A step is one phase: one step ends R1.
    step_right(&mut h, 1);
    let _ = h.get_by_label("Now applying: R2");
    h.snapshot_options("compose_end_of_r1", &qp_tests::snapshot_options());
}

#[test]
fn interpolation_at_half_way() {
    let mut h = harness("interpolate");
    step_right(&mut h, 10);
    h.snapshot_options("interpolate_t_half", &qp_tests::snapshot_options());
}

#[test]
fn interpolation_keyframes() {
    let mut h = harness("interpolate");
    h.get_by_label("Keyframes (squad)").click();
    h.run();
    step_right(&mut h, 7);
    h.snapshot_options("interpolate_squad", &qp_tests::snapshot_options());
}

#[test]
fn play_moves_every_lesson_that_animates_and_space_is_play() {
    let registry = harness("rotate").state().animated_lesson_ids();
    for id in harness("rotate").state().lesson_ids() {
        let mut h = harness(id);
        let before = h.render().expect("render");
        if !registry.contains(&id) {
            // Calculators and tables: Space changes nothing.
            h.key_press(egui::Key::Space);
            h.run_steps(15);
            assert!(!h.state().is_playing(), "{id} does not animate but plays");
            continue;
        }
        h.key_press(egui::Key::Space);
        h.run_steps(15);
        assert!(h.state().is_playing(), "{id}: Space did not play");
        let after = h.render().expect("render");
        let changed = viewport_pixels_changed(
            &before,
            &after,
            qp_app::Layout::Desktop.side_panel_width(1000.0) as u32,
        );
        assert!(changed > 300, "{id}: play changed only {changed} pixels");
    }
    assert!(
        registry.len() >= 4,
        "only {} lessons animate",
        registry.len()
    );
}

#[test]
fn the_stability_repair_button_shows_the_repaired_errors() {
    let s = &qp_app::i18n::EN;
    let mut h = harness("stability");
    assert!(h.query_by_label(s.stab_m_reortho).is_none());
    h.get_by_label(s.stab_repair).click();
    h.run();
    assert!(h.query_by_label(s.stab_m_reortho).is_some());
    assert!(h.query_by_label(s.stab_q_renorm).is_some());
    // The lecture's claim, said against this run (its quaternion angle error is the larger).
    let claim = s
        .stab_claim_contradicted
        .split("{n}")
        .next()
        .unwrap_or_default();
    assert!(h.query_by_label_contains(claim).is_some());
}

#[test]
fn every_key_press_counts_even_when_one_slow_frame_holds_several() {
    // A slow device can deliver "Space (play) … Space (pause)" to a single frame.
    // (kittest's `key_press` gives each event its own frame, so the events go in by hand.)
    fn presses_in_one_frame(h: &mut Harness<'static, PlaygroundApp>, key: egui::Key, n: usize) {
        for _ in 0..n {
            for pressed in [true, false] {
                h.input_mut().events.push(egui::Event::Key {
                    key,
                    physical_key: None,
                    pressed,
                    repeat: false,
                    modifiers: egui::Modifiers::NONE,
                });
            }
        }
        h.step();
    }
    let mut h = harness("compose");
    presses_in_one_frame(&mut h, egui::Key::Space, 2);
    assert!(
        !h.state().is_playing(),
        "two presses in one frame must leave it paused"
    );
    presses_in_one_frame(&mut h, egui::Key::Space, 1);
    assert!(h.state().is_playing(), "one press plays");
    presses_in_one_frame(&mut h, egui::Key::Space, 3);
    assert!(!h.state().is_playing(), "three presses pause");

    // Three arrow presses in one frame step as far as three frames with one press each.
    let mut one_frame = harness("compose");
    presses_in_one_frame(&mut one_frame, egui::Key::ArrowRight, 3);
    let mut three_frames = harness("compose");
    step_right(&mut three_frames, 3);
    let stepped = one_frame.state_mut().link();
    assert_eq!(stepped, three_frames.state_mut().link());
    assert_ne!(stepped, harness("compose").state_mut().link());
}

/// Every text the AccessKit tree exposes: labels and values of every node, with its role.
fn all_texts(h: &Harness<'static, PlaygroundApp>) -> Vec<(egui::Role, String)> {
    h.query_all(egui_kittest::kittest::by())
        .flat_map(|n| {
            use egui_kittest::kittest::NodeT as _;
            let node = n.accesskit_node();
            // A line of a text field speaks for its field (a code editor's lines are code).
            let role = match node.role() {
                egui::Role::TextRun => n
                    .parent()
                    .map_or(egui::Role::TextRun, |p| p.accesskit_node().role()),
                role => role,
            };
            [node.label(), node.value()]
                .into_iter()
                .flatten()
                .map(move |t| (role, t))
        })
        .collect()
}

/// The text without the names of standards ("SCORM 1.2", "SCORM 2004"): their numbers are
/// names, written alike in every language.
fn standard_names_left_out(text: &str) -> String {
    text.replace("SCORM 1.2", "SCORM")
        .replace("SCORM 2004", "SCORM")
}

/// A French text that writes a number with a decimal point; code, links and tables of code are not prose.
fn french_decimal_point(role: egui::Role, text: &str) -> bool {
    let text = &standard_names_left_out(text);
    let code = role == egui::Role::MultilineTextInput
        || ["v=1", "http", "::", "from_", "<iframe", "LLVM"]
            .iter()
            .any(|c| text.contains(c))
        || text.trim_end().ends_with(");");
    !code && qp_app::num::has_decimal_point(text)
}

/// Typography the page's composed texts break (`lang` is the page's language): a hyphen for
/// a minus sign, `1.6e-5` for 1.6 × 10⁻⁵, and in French a colon without its no-break space
/// and whole numbers of four digits or more without their thin spaces. Code and links are
/// not prose.
fn typography_errors(lang: Lang, role: egui::Role, text: &str) -> Vec<String> {
    let text = &standard_names_left_out(text);
    let code = role == egui::Role::MultilineTextInput
        || ["v=1", "http", "::", "from_", "<iframe", "LLVM", "//", "#"]
            .iter()
            .any(|c| text.contains(c))
        || text.trim_end().ends_with(");");
    if code {
        return Vec::new();
    }
    let chars: Vec<char> = text.chars().collect();
    let mut errors = Vec::new();
    let at = |i: usize| chars.get(i).copied().unwrap_or(' ');
    for (i, &c) in chars.iter().enumerate() {
        let before = if i == 0 { ' ' } else { at(i - 1) };
        if c == '-' && at(i + 1).is_ascii_digit() && matches!(before, ' ' | '(' | '=' | '[') {
            errors.push(format!("hyphen for a minus in {text:?}"));
        }
        if before.is_ascii_digit()
            && matches!(c, 'e' | 'E')
            && (at(i + 1).is_ascii_digit()
                || (matches!(at(i + 1), '-' | '+') && at(i + 2).is_ascii_digit()))
        {
            errors.push(format!("e notation in {text:?}"));
        }
        if lang == Lang::Fr && c == ':' && !matches!(before, '\u{a0}' | '\u{202f}') {
            errors.push(format!("no no-break space before ':' in {text:?}"));
        }
    }
    if lang == Lang::Fr {
        // A run of four digits or more that is not the decimals of a number.
        let mut run = 0;
        for (i, &c) in chars.iter().enumerate() {
            if c.is_ascii_digit() {
                run += 1;
                continue;
            }
            let start = i - run;
            let decimals = start > 0 && at(start - 1) == ',';
            if run >= 4 && !decimals {
                errors.push(format!("{run} digits without a thin space in {text:?}"));
            }
            run = 0;
        }
        let start = chars.len() - run;
        if run >= 4 && !(start > 0 && at(start - 1) == ',') {
            errors.push(format!("{run} digits without a thin space in {text:?}"));
        }
    }
    errors
}

#[test]
fn the_typography_checker_finds_what_it_should() {
    let label = egui::Role::Label;
    let fr = |t| typography_errors(Lang::Fr, label, t).len();
    assert_eq!(fr("Φ = 45,00°: cos Φ"), 1);
    assert_eq!(fr("Φ = 45,00°\u{a0}: cos Φ"), 0);
    assert_eq!(fr("Q′ = -1 + 2i"), 1);
    assert_eq!(fr("1,64e-5 et 0,0e0"), 2);
    assert_eq!(fr("Après N = 20000"), 1);
    assert_eq!(fr("SCORM 1.2 ou SCORM 2004, 2004 fois"), 1);
    assert_eq!(fr("Après N = 20\u{202f}000, 1,00001"), 0);
    assert_eq!(
        typography_errors(Lang::En, label, "N: x = 20000, 3e-5").len(),
        1
    );
    assert_eq!(fr("v=1&l=rotate: -1"), 0);
}

#[test]
fn no_label_shows_a_negative_zero_nan_infinity_or_a_french_decimal_point_in_random_states() {
    use qp_app::link::Randomizer;
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut bad = Vec::new();
    for lang in Lang::ALL {
        for (n, id) in ids.iter().enumerate() {
            let mut h = harness(id);
            for seed in 0..8 {
                let link = {
                    let app = h.state_mut();
                    app.visit_current(&mut Randomizer::new(seed * 97 + n as u64));
                    app.set_playing(false);
                    let link = app
                        .link()
                        .replace("lang=en", &format!("lang={}", lang.code()));
                    assert!(app.apply_link(&link).is_empty(), "{link}");
                    link
                };
                h.run_steps(3);
                for (role, text) in all_texts(&h) {
                    let not_a_number = text
                        .split(|c: char| !c.is_alphanumeric())
                        .any(|w| w == "NaN" || w == "inf");
                    let point = lang == Lang::Fr && french_decimal_point(role, &text);
                    if qp_app::num::has_negative_zero(&text) || not_a_number || point {
                        bad.push(format!("{link}: {text:?}"));
                    }
                    for e in typography_errors(lang, role, &text) {
                        bad.push(format!("{link}: {e}"));
                    }
                }
            }
        }
    }
    // The lesson's defaults too, where exact zeros are most common (axes, identities).
    for id in &ids {
        let h = harness(id);
        for (_, text) in all_texts(&h) {
            if qp_app::num::has_negative_zero(&text) {
                bad.push(format!("{id} (defaults): {text:?}"));
            }
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

#[test]
fn rendering_several_frames_of_a_paused_link_plays_it_without_the_page_link() {
    let link = "v=1&l=compose&t=0.5";
    let frames = qp_render_link::render_link(link, (320, 200), true, 3, 10, true).expect("render");
    assert!(
        frames[0].1.iter().any(|n| n.contains("p=1")),
        "{:?}",
        frames[0].1
    );
    assert_ne!(
        frames[0].0, frames[2].0,
        "the frames of a paused link did not move"
    );
    // One frame is a still: no note, no animation.
    let still = qp_render_link::render_link(link, (320, 200), true, 1, 10, true).expect("render");
    assert!(still[0].1.is_empty());
    // The "open in the full playground" link is in the page's picture, not in a file's.
    let page = qp_render_link::render_link(link, (320, 200), true, 1, 10, false).expect("render");
    let changed = viewport_pixels_changed(&page[0].0, &still[0].0, 0);
    assert!(
        changed > 50,
        "only {changed} pixels differ without the page link"
    );
}

#[test]
fn a_rendered_link_is_the_picture_the_app_draws_in_the_tests() {
    // render-link steps the app itself, without the test harness: the two must agree
    // (three passes each: the harness's first one runs when it is built).
    for link in [
        "v=1&l=rotate&a=90",
        "v=1&l=interpolate&t=0.5",
        "v=1&l=algebra&lang=fr",
    ] {
        let rendered = qp_render_link::render_link(link, (900, 560), false, 1, 25, false)
            .expect("render")
            .remove(0)
            .0;
        // kittest running the app as eframe does on the page (full-window root, no margin).
        let rs = qp_tests::lavapipe_render_state();
        let mut h = Harness::builder()
            .with_size(egui::vec2(900.0, 560.0))
            .with_step_dt(1.0 / 25.0)
            .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(rs))
            .build_eframe(|cc| {
                let mut app = qp_app::create(cc, Lang::En);
                // The render command draws at full quality, even on lavapipe.
                app.set_adaptive_quality(false);
                // kittest clears the window to transparent, not to the app's clear colour.
                app.set_host_clears(false);
                assert!(app.apply_link(link).is_empty(), "{link}");
                app
            });
        h.step();
        h.step();
        let drawn = h.render().expect("render");
        assert_eq!(rendered.dimensions(), drawn.dimensions(), "{link}");
        let changed = viewport_pixels_changed(&rendered, &drawn, 0);
        if changed > 40 {
            let dir = std::env::temp_dir();
            let _ = rendered.save(dir.join("qp-render-link.png"));
            let _ = drawn.save(dir.join("qp-harness.png"));
        }
        assert!(
            changed <= 40,
            "{link}: {changed} pixels differ between render-link and the test harness"
        );
    }
}

#[test]
fn the_composition_views_share_one_camera_unless_unlinked() {
    let s = &qp_app::i18n::EN;
    // Tall, so the checkbox at the foot of the panel is on screen.
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    assert!(app.select_lesson("compose"));
    let mut h = qp_tests::app_harness(app, (1000.0, 1400.0), render_state);
    h.run();
    let views: Vec<egui::Rect> = h.get_all_by_label(s.viewport).map(|n| n.rect()).collect();
    assert_eq!(views.len(), 2);
    // Orbiting the second view turns the one camera: the link has `c` and no `c2`.
    let c = views[1].center();
    qp_tests::drag(&mut h, c, c + egui::vec2(80.0, 0.0));
    let link = h.state_mut().link();
    assert!(link.contains("&c=") && !link.contains("c2="), "{link}");
    // Unlinked, the second view has a camera of its own.
    h.get_by_label(s.link_cameras).click();
    h.run_steps(2);
    qp_tests::drag(&mut h, c, c + egui::vec2(0.0, 60.0));
    let link = h.state_mut().link();
    assert!(link.contains("uc=1") && link.contains("c2="), "{link}");
    // A link from before the cameras were linked (it has c2) keeps its two viewpoints.
    let mut old = harness("compose");
    assert!(
        old.state_mut()
            .apply_link("v=1&l=compose&c2=1,0.3,6")
            .is_empty()
    );
    let link = old.state_mut().link();
    assert!(
        link.contains("uc=1") && link.contains("c2=1,0.3,6"),
        "{link}"
    );
}

/// Every label whose text contains `part` (AccessKit keeps a label's text as its value).
fn texts_with(h: &Harness<'static, PlaygroundApp>, part: &str) -> Vec<String> {
    use egui_kittest::kittest::{NodeT as _, by};
    h.query_all(by().label_contains(part))
        .filter_map(|n| n.accesskit_node().value())
        .collect()
}

#[test]
fn any_quaternion_shows_its_q_phi_and_n_and_scales_space_by_q_squared() {
    let s = &qp_app::i18n::EN;
    let mut h = harness("polar");
    // Q = 2k: q = 2, Φ = 90°, N = k; Q(0+U)Q* turns U = x by 180° about z and scales it by 4.
    assert!(
        h.state_mut()
            .apply_link("v=1&l=polar&q=0,0,0,2&u=1,0,0")
            .is_empty()
    );
    h.run_steps(2);
    assert_eq!(texts_with(&h, "q = ‖Q‖ = 2.0000").len(), 1);
    assert_eq!(texts_with(&h, "Φ = 90.00°").len(), 1);
    assert_eq!(
        texts_with(&h, "N = V/‖V‖ = V/(q sin Φ) = (+0.000, +0.000, +1.000)").len(),
        1
    );
    let similar = texts_with(&h, "Q(0+U)Q* = ");
    assert!(
        similar[0].starts_with("Q(0+U)Q* = (−4.000, +0.000, +0.000)"),
        "{similar:?}"
    );
    assert!(
        similar[0].contains("= q²‖U‖ = 4.0000 × 1.0000"),
        "{similar:?}"
    );
    let rotated = texts_with(&h, "Q(0+U)Q⁻¹ = ");
    assert!(
        rotated[0].starts_with("Q(0+U)Q⁻¹ = (−1.000, +0.000, +0.000)"),
        "{rotated:?}"
    );
    // The slide's N = V/q = (0, 0, 1) has length sin Φ = 1 here; at Φ = 45° it is not unit.
    assert!(h.state_mut().apply_link("v=1&l=polar&q=1,0,0,1").is_empty());
    h.run_steps(2);
    assert_eq!(texts_with(&h, "its length is sin Φ = 0.7071").len(), 1);
    // A real Q has no axis; Q = 0 is refused with a message, and nothing else breaks.
    assert!(
        h.state_mut()
            .apply_link("v=1&l=polar&q=-3,0,0,0")
            .is_empty()
    );
    h.run_steps(2);
    assert!(h.query_by_label(s.polar_no_axis).is_some());
    assert_eq!(texts_with(&h, "Φ = 180.00°").len(), 1);
    assert!(h.state_mut().apply_link("v=1&l=polar&q=0,0,0,0").is_empty());
    h.run_steps(2);
    assert!(h.query_by_label(s.polar_zero).is_some());
    assert!(texts_with(&h, "q = ‖Q‖").is_empty());
}

#[test]
fn an_exercise_names_the_mistake_and_the_attempt_travels_in_the_link() {
    use qp_core::exercise::{Kind, Problem};
    let s = &qp_app::i18n::EN;
    let fmt = |q: [f64; 4]| q.map(|c| format!("{c:.4}")).join(",");
    // A set of one "R1 then R2" (kinds 00010, seed 5): its numbers are the core's.
    let p = Problem::generate(Kind::Compose, 5 * 100);
    let [q1, q2] = p.operands;
    let mut h = harness("exercises");
    let attempt = format!(
        "v=1&l=exercises&ex=00010&n=1&seed=5&a0={}&ck=100000",
        fmt((q1 * q2).to_wxyz())
    );
    assert!(h.state_mut().apply_link(&attempt).is_empty(), "{attempt}");
    h.run_steps(2);
    let said = texts_with(&h, s.ex_m_order);
    assert_eq!(said, [format!("{} {}", s.ex_wrong, s.ex_m_order)]);
    assert_eq!(texts_with(&h, "Right so far: 0 of 1").len(), 1);
    // The hint's link opens the lesson that shows the mistake.
    let see = s.ex_see.replace("{lesson}", s.composition_title);
    h.get_by_label(&see).click();
    h.run_steps(2);
    assert_eq!(h.state().current_lesson(), "compose");
    assert!(h.state_mut().select_lesson("exercises"));
    // −Q2·Q1 is the same rotation: right, and said so.
    let attempt = format!(
        "v=1&l=exercises&ex=00010&n=1&seed=5&a0={}&ck=100000",
        fmt((-(q2 * q1)).to_wxyz())
    );
    assert!(h.state_mut().apply_link(&attempt).is_empty());
    h.run_steps(2);
    assert!(h.query_by_label(s.ex_right_negated).is_some());
    assert_eq!(texts_with(&h, "Right so far: 1 of 1").len(), 1);
    // Show me: the steps, ending with Q2·Q1; and the reveal is in the link too.
    h.get_by_label(s.ex_show).click();
    h.run_steps(2);
    assert_eq!(texts_with(&h, "Q2·Q1 = ").len(), 1);
    assert!(h.state_mut().link().contains("&sm=100000"));
    // New numbers: another set, the answers forgotten.
    h.get_by_label(s.ex_new_numbers).click();
    h.run_steps(2);
    let link = h.state_mut().link();
    assert!(
        link.contains("seed=6") && !link.contains("a0=") && !link.contains("ck="),
        "{link}"
    );
}

/// Types `answer` into an exercise's fields, or clicks its choice, as a student would.
fn answer_exercise(
    h: &mut Harness<'static, PlaygroundApp>,
    kind: qp_core::exercise::Kind,
    answer: [f64; 4],
) {
    use qp_core::exercise::Form;
    let s = &qp_app::i18n::EN;
    let labels: &[&str] = match kind.form() {
        Form::Quat => &["1", "i", "j", "k"],
        Form::AxisDegrees => &["N: x", "y", "z", "2Φ (°)"],
        Form::EulerDegrees => &["α (°)", "β (°)", "γ (°)"],
        Form::Counts => &[s.ex_mul, s.ex_add],
        Form::YesNo => {
            let label = if answer[0] < 1.5 { s.ex_yes } else { s.ex_no };
            h.get_by_label(label).click();
            h.run_steps(2);
            return;
        }
        Form::Choice => {
            let letter = ["A", "B", "C"][(answer[0] as usize).clamp(1, 3) - 1];
            h.get_by_label(&s.ex_picture.replace("{p}", letter)).click();
            h.run_steps(2);
            return;
        }
    };
    let values = answer.map(|v| v as f32);
    type_fields(h, labels, &values[..labels.len()]);
}

#[test]
fn one_exercise_of_each_kind_solved_by_typing_is_right_after_its_first_named_mistake() {
    use qp_core::exercise::{Kind, Problem, Verdict};
    let s = &qp_app::i18n::EN;
    for (k, kind) in Kind::ALL.into_iter().enumerate() {
        let flags: String = (0..Kind::ALL.len())
            .map(|i| if i == k { '1' } else { '0' })
            .collect();
        let mut h = harness("exercises");
        let link = format!("v=1&l=exercises&ex={flags}&n=1&seed=7");
        assert!(h.state_mut().apply_link(&link).is_empty(), "{link}");
        h.run_steps(2);
        let problem = Problem::generate(kind, 700);
        // A mistake first: the page names it (the first one this problem tells apart).
        let named = problem
            .mistaken_answers()
            .into_iter()
            .find(|&(m, w)| problem.check(w) == Verdict::Wrong(Some(m)));
        if let Some((mistake, wrong)) = named {
            answer_exercise(&mut h, kind, wrong);
            h.get_by_label(s.ex_check).click();
            h.run_steps(2);
            // Named: a sentence after "Not this one.", and a link to the lesson showing it.
            let named_said: Vec<String> = texts_with(&h, s.ex_wrong)
                .into_iter()
                .filter(|t| t != s.ex_wrong_plain)
                .collect();
            let see = s.ex_see.split("{lesson}").next().unwrap_or_default();
            let links = {
                use egui_kittest::kittest::by;
                h.query_all(by().label_contains(see)).count()
            };
            assert!(
                named_said.len() == 1 && links == 1,
                "{kind:?}: {mistake:?} typed {wrong:?} gave {named_said:?}, link {}",
                h.state_mut().link()
            );
        }
        let answer = problem.answer();
        answer_exercise(&mut h, kind, answer);
        h.get_by_label(s.ex_check).click();
        h.run_steps(2);
        assert!(
            h.query_by_label(s.ex_right).is_some(),
            "{kind:?}: typed {answer:?}, link {}",
            h.state_mut().link()
        );
    }
}

#[test]
fn an_attempt_in_french_with_a_wrong_answer_and_its_hint() {
    use qp_core::exercise::{Kind, Problem};
    let fmt = |q: [f64; 4]| q.map(|c| format!("{c:.4}")).join(",");
    let (first, second) = (
        Problem::generate(Kind::Compose, 500),
        Problem::generate(Kind::Compose, 501),
    );
    let [q1, q2] = first.operands;
    let mut h = harness("exercises");
    let attempt = format!(
        "v=1&l=exercises&lang=fr&ex=00010&n=2&seed=5&a0={}&a1={}&ck=110000",
        fmt((q1 * q2).to_wxyz()),
        fmt(second.answer())
    );
    assert!(h.state_mut().apply_link(&attempt).is_empty(), "{attempt}");
    h.run_steps(3);
    let fr = &qp_app::i18n::FR;
    assert_eq!(texts_with(&h, fr.ex_m_order).len(), 1);
    assert!(h.query_by_label(fr.ex_right).is_some());
    h.snapshot_options("exercises_attempt_fr", &qp_tests::snapshot_options());
}

/// Types numbers into the labelled fields of the side panel.
fn type_fields(h: &mut Harness<'static, PlaygroundApp>, labels: &[&str], values: &[f32]) {
    for (label, value) in labels.iter().zip(values) {
        h.get_by_label(label).focus();
        h.run();
        h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
        h.run();
        h.get_by_label(label).type_text(&format!("{value:.4}"));
        h.run();
        h.key_press(egui::Key::Enter);
        h.run();
    }
}

#[test]
fn predict_then_reveal_hides_q2_q1_until_a_prediction_is_typed() {
    let s = &qp_app::i18n::EN;
    let mut h = harness("compose");
    // The default chain: 90° about x, then 90° about y: Q2·Q1 = (1/2)(1 + i + j − k).
    assert!(h.state_mut().apply_link("v=1&l=compose&pr=1").is_empty());
    h.run_steps(2);
    assert!(
        texts_with(&h, "Q2·Q1 = ").is_empty(),
        "Q2·Q1 shown before the prediction"
    );
    assert!(texts_with(&h, s.tag(s.single_rotation).as_str()).is_empty());
    assert_eq!(texts_with(&h, "Predict Q2·Q1 first").len(), 1);
    // A wrong prediction first, the order swapped (Q1·Q2 = (1/2)(1 + i + j + k)).
    type_fields(&mut h, &["1", "i", "j", "k"], &[0.5, 0.5, 0.5, 0.5]);
    h.get_by_label(s.reveal).click();
    h.run_steps(2);
    assert!(h.query_by_label(s.predict_other_order).is_some());
    assert_eq!(
        texts_with(&h, "The page: Q2·Q1 = (+0.500, +0.500, +0.500, −0.500)").len(),
        1
    );
    assert!(
        h.state_mut()
            .link()
            .contains("&pr=1&pg=0.5,0.5,0.5,0.5&rv=1")
    );
    // The named mistake takes two lines: the button is below the panel's fold.
    h.get_by_label(s.predict_again).scroll_to_me();
    h.run();
    h.get_by_label(s.predict_again).click();
    h.run_steps(2);
    type_fields(&mut h, &["k"], &[-0.5]);
    h.get_by_label(s.reveal).click();
    h.run_steps(2);
    assert!(h.query_by_label(s.predict_right).is_some());
    assert_eq!(
        texts_with(&h, "Q2·Q1 = ").len(),
        3,
        "the prediction, the answer, the values"
    );
    h.snapshot_options("compose_predicted", &qp_tests::snapshot_options());
}

#[test]
fn predict_then_reveal_hides_u_prime_and_slerp_half_way() {
    let s = &qp_app::i18n::EN;
    let mut h = harness("rotate");
    // 180° about z: U = (0, 1.3, 0.5) becomes (0, −1.3, 0.5).
    assert!(
        h.state_mut()
            .apply_link("v=1&l=rotate&n=0,0,1&a=180&pr=1")
            .is_empty()
    );
    h.run_steps(2);
    assert!(texts_with(&h, "U′ = Q(0+U)Q*").is_empty());
    type_fields(&mut h, &["U′x", "U′y", "U′z"], &[0.0, -1.3, 0.5]);
    h.get_by_label(s.reveal).click();
    h.run_steps(2);
    assert!(h.query_by_label(s.predict_right).is_some());
    assert_eq!(texts_with(&h, "U′ = Q(0+U)Q*").len(), 1);
    // Interpolation: from the identity to 90° about z, slerp half-way is 45° about z.
    let mut h = harness("interpolate");
    assert!(
        h.state_mut()
            .apply_link("v=1&l=interpolate&a=0,0,1,0&b=0,0,1,90&pr=1")
            .is_empty()
    );
    h.run_steps(2);
    assert_eq!(texts_with(&h, "Predict slerp q(1/2) first").len(), 1);
    let (c, sn) = (22.5_f32.to_radians().cos(), 22.5_f32.to_radians().sin());
    type_fields(&mut h, &["1", "i", "j", "k"], &[c, 0.0, 0.0, sn]);
    h.get_by_label(s.reveal).click();
    h.run_steps(2);
    assert!(h.query_by_label(s.predict_right).is_some());
}

/// A lesson, its state in the link, a prediction, and what the page says of it.
type PredictionCase = (
    &'static str,
    &'static str,
    [f32; 4],
    fn(&qp_app::i18n::Strings) -> &'static str,
);

#[test]
fn a_prediction_that_is_a_classic_mistake_is_named_in_both_languages() {
    let (c, sn) = (22.5_f32.to_radians().cos(), 22.5_f32.to_radians().sin());
    let (w45, z45) = (45_f32.to_radians().cos(), 45_f32.to_radians().sin());
    let long = (1.0 - w45).hypot(z45);
    let cases: [PredictionCase; 6] = [
        // Default chain: Q1·Q2 = (1/2)(1 + i + j + k) is the other order; Q2·Q1 ends in −k.
        ("compose", "", [0.5, 0.5, 0.5, 0.5], |s| {
            s.predict_other_order
        }),
        ("compose", "", [0.5, 0.5, -0.5, 0.5], |s| s.predict_wrong),
        // 90° about z turns U = (0, 1.3, 0.5) into (−1.3, 0, 0.5); (1.3, 0, 0.5) is Q*(0+U)Q.
        ("rotate", "&n=0,0,1&a=90", [1.3, 0.0, 0.5, 0.0], |s| {
            s.predict_inverse
        }),
        // From 1 to 90° about z: slerp half-way is (cos 22.5°, 0, 0, sin 22.5°).
        (
            "interpolate",
            "&a=0,0,1,0&b=0,0,1,90",
            [c, 0.0, 0.0, sn],
            |s| s.predict_right,
        ),
        (
            "interpolate",
            "&a=0,0,1,0&b=0,0,1,90",
            [0.5 * (1.0 + w45), 0.0, 0.0, 0.5 * z45],
            |s| s.predict_not_normalised,
        ),
        (
            "interpolate",
            "&a=0,0,1,0&b=0,0,1,90",
            [(1.0 - w45) / long, 0.0, 0.0, -z45 / long],
            |s| s.predict_other_path,
        ),
    ];
    for (lang, s) in [("en", &qp_app::i18n::EN), ("fr", &qp_app::i18n::FR)] {
        for (lesson, state, guess, said) in cases {
            let mut h = harness(lesson);
            let n = if lesson == "rotate" { 3 } else { 4 };
            let pg: Vec<String> = guess[..n].iter().map(f32::to_string).collect();
            let link = format!(
                "v=1&l={lesson}&lang={lang}{state}&pr=1&pg={}&rv=1",
                pg.join(",")
            );
            assert!(h.state_mut().apply_link(&link).is_empty(), "{link}");
            h.run_steps(2);
            assert!(
                h.query_by_label(said(s)).is_some(),
                "{link}: expected {:?}",
                said(s)
            );
        }
    }
}

/// `text` as a JSON string.
fn json_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if u32::from(c) < 0x20 => {
                use std::fmt::Write as _;
                let _ = write!(out, "\\u{:04x}", u32::from(c));
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

/// The exercise the browser suite answers in Chromium (`tests/browser/exercise.json`): its
/// link, the numbers of a mistake and of the answer, and what this native page says of
/// each. The browser must say the same; `UPDATE_SNAPSHOTS=1` rewrites the file.
#[test]
fn the_browser_exercise_is_what_the_native_page_says() {
    use qp_core::exercise::{Kind, Problem};
    let p = Problem::generate(Kind::Compose, 5 * 100);
    let [q1, q2] = p.operands;
    let link = "v=1&l=exercises&ex=00010&n=1&seed=5";
    let numbers = |q: [f64; 4]| q.map(|c| format!("{c:.4}"));
    let mistake = numbers((q1 * q2).to_wxyz());
    let answer = numbers(p.answer());
    let says = |typed: &[String; 4]| {
        let mut h = harness("exercises");
        let attempt = format!("{link}&a0={}&ck=1", typed.join(","));
        assert!(h.state_mut().apply_link(&attempt).is_empty(), "{attempt}");
        h.run_steps(2);
        h.state().key_value_lines()
    };
    let list = |items: &[String]| {
        let quoted: Vec<String> = items.iter().map(|t| json_string(t)).collect();
        format!("[{}]", quoted.join(", "))
    };
    let (mistake_says, answer_says) = (says(&mistake), says(&answer));
    assert!(
        mistake_says[1].contains(qp_app::i18n::EN.ex_m_order),
        "{mistake_says:?}"
    );
    assert_eq!(answer_says[0], "Right so far: 1 of 1");
    let json = format!(
        "{{\n  \"link\": {},\n  \"mistake\": {},\n  \"mistake_says\": {},\n  \"answer\": {},\n  \"answer_says\": {}\n}}\n",
        json_string(link),
        list(&mistake),
        list(&mistake_says),
        list(&answer),
        list(&answer_says)
    );
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("browser/exercise.json");
    if std::env::var_os("UPDATE_SNAPSHOTS").is_some() {
        std::fs::write(&path, &json).expect("write the fixture");
    }
    let stored = std::fs::read_to_string(&path).unwrap_or_default();
    assert_eq!(
        stored,
        json,
        "run with UPDATE_SNAPSHOTS=1 to rewrite {}",
        path.display()
    );
}

#[test]
fn the_host_clears_to_the_panels_colour_only_on_a_target_that_takes_it_as_is() {
    let visuals = egui::Visuals::dark();
    let gpu = |gamma_target| GpuInfo {
        backend: Some("WebGL2".to_owned()),
        gamma_target,
        ..GpuInfo::default()
    };
    let app = PlaygroundApp::new(Lang::En, gpu(true));
    assert_eq!(
        app.clear_color(&visuals),
        Some(visuals.panel_fill.to_normalized_gamma_f32())
    );
    // An sRGB target would encode the colour again; without a GPU nothing clears.
    assert_eq!(
        PlaygroundApp::new(Lang::En, gpu(false)).clear_color(&visuals),
        None
    );
    assert_eq!(
        PlaygroundApp::new(Lang::En, GpuInfo::default()).clear_color(&visuals),
        None
    );
}

#[test]
fn every_view_of_a_lesson_is_drawn_in_one_pass_into_one_image() {
    let drawn = |rs: &egui_wgpu::RenderState| {
        let renderer = rs.renderer.read();
        let r = renderer
            .callback_resources
            .get::<qp_render::ViewportRenderer>()
            .expect("the renderer");
        (r.views_drawn(), r.atlas_size().expect("an image"))
    };
    for (lesson, views) in [("rotate", 1), ("compose", 2), ("interpolate", 5)] {
        let render_state = qp_tests::lavapipe_render_state();
        let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
        assert!(app.select_lesson(lesson));
        let mut h = qp_tests::app_harness(app, (1000.0, 640.0), render_state.clone());
        h.run_steps(2);
        h.render().expect("a frame");
        let (n, [w, h]) = drawn(&render_state);
        assert_eq!(n, views, "{lesson}: views drawn by the last flush");
        // The image holds the views (which share the window) and little more.
        assert!(w * h <= 1000 * 640, "{lesson}: image {w}x{h}");
    }
}

#[test]
fn software_rendering_lowers_the_quality_which_the_reader_and_the_link_can_override() {
    let s = &qp_app::i18n::EN;
    let render_state = qp_tests::lavapipe_render_state();
    let gpu = GpuInfo::install(&render_state);
    assert!(
        gpu.software,
        "lavapipe is a software adapter: {}",
        gpu.adapter
    );
    let samples = |rs: &egui_wgpu::RenderState| {
        rs.renderer
            .read()
            .callback_resources
            .get::<qp_render::ViewportRenderer>()
            .map(qp_render::ViewportRenderer::sample_count)
    };
    let mut app = PlaygroundApp::new(Lang::En, gpu);
    assert!(app.select_lesson("rotate"));
    app.set_lesson_list(false);
    app.set_adaptive_quality(true);
    // Tall enough for the side panel's last lines, where the quality is.
    let mut h = qp_tests::app_harness(app, (1000.0, 1100.0), render_state.clone());
    h.run_steps(2);
    let said = format!("{} {}", s.tag(s.quality), s.quality_reduced_software);
    assert_eq!(texts_with(&h, &said).len(), 1);
    assert!(
        !h.state_mut().link().contains("fast="),
        "automatic: not in the link"
    );
    // The renderer sees the choice when the harness draws.
    h.snapshot_options("rotate_reduced_quality", &qp_tests::snapshot_options());
    assert_eq!(samples(&render_state), Some(1), "no MSAA");
    // The reader asks for full quality: MSAA is back, and the link says so.
    h.get_by_label(s.quality_toggle).click();
    h.run_steps(2);
    h.render().expect("a frame");
    assert_eq!(samples(&render_state), Some(4));
    assert!(h.state_mut().link().contains("&fast=0"));
    assert!(h.state_mut().apply_link("v=1&l=rotate&fast=1").is_empty());
    h.run_steps(2);
    assert!(h.state().reduced_quality());
    h.render().expect("a frame");
    assert_eq!(samples(&render_state), Some(1));
}

/// The rotate lesson, playing, with automatic quality, in a harness whose frames are `dt` apart.
fn paced(gpu_software: bool, dt: f32) -> (Harness<'static, PlaygroundApp>, egui_wgpu::RenderState) {
    let render_state = qp_tests::lavapipe_render_state();
    let mut gpu = GpuInfo::install(&render_state);
    // As WebKit names every adapter "Apple GPU", a software one too.
    gpu.software = gpu_software;
    let mut app = PlaygroundApp::new(Lang::En, gpu);
    assert!(app.select_lesson("rotate"));
    app.set_lesson_list(false);
    app.set_adaptive_quality(true);
    app.set_playing(true);
    let h = Harness::builder()
        .with_size(egui::vec2(1000.0, 1100.0))
        .with_step_dt(dt)
        .with_context_setup(qp_app::setup_context)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(
            render_state.clone(),
        ))
        .build_ui_state(|ui, app: &mut PlaygroundApp| app.ui(ui), app);
    (h, render_state)
}

#[test]
fn slow_frames_lower_the_quality_of_an_adapter_named_as_hardware_and_the_panel_says_why() {
    let s = &qp_app::i18n::EN;
    let (mut h, render_state) = paced(false, 0.050);
    h.run_steps(30);
    assert!(
        !h.state().reduced_quality(),
        "1.5 s of play is not yet judged"
    );
    assert_eq!(
        texts_with(&h, &format!("{} {}", s.tag(s.quality), s.quality_full)).len(),
        1
    );
    h.run_steps(15);
    assert!(h.state().reduced_quality(), "frames 50 ms apart for 2 s");
    let said = s.quality_reduced_slow.replace("{ms}", "50");
    assert_eq!(
        texts_with(&h, &format!("{} {said}", s.tag(s.quality))).len(),
        1
    );
    h.render().expect("a frame");
    let samples = render_state
        .renderer
        .read()
        .callback_resources
        .get::<qp_render::ViewportRenderer>()
        .map(qp_render::ViewportRenderer::sample_count);
    assert_eq!(samples, Some(1), "no MSAA");
    assert!(
        !h.state_mut().link().contains("fast="),
        "automatic: not in the link"
    );
    // The link's choice still decides.
    assert!(
        h.state_mut()
            .apply_link("v=1&l=rotate&p=1&fast=0")
            .is_empty()
    );
    h.run_steps(45);
    assert!(!h.state().reduced_quality());
    assert_eq!(
        texts_with(&h, &format!("{} {}", s.tag(s.quality), s.quality_full)).len(),
        1
    );
}

#[test]
fn fast_frames_raise_a_quality_slow_frames_lowered_and_a_software_adapter_s_name_is_trusted() {
    let s = &qp_app::i18n::EN;
    let (mut h, _render_state) = paced(false, 0.050);
    h.run_steps(45);
    assert!(h.state().reduced_quality(), "frames 50 ms apart for 2 s");
    // Then frames 10 ms apart (the window made smaller, say): full again, and why.
    for k in 0..260 {
        h.input_mut().time = Some(3.0 + f64::from(k) * 0.010);
        h.step();
    }
    assert!(!h.state().reduced_quality(), "frames 10 ms apart for 2 s");
    let said = s.quality_full_fast.replace("{ms}", "10");
    assert_eq!(
        texts_with(&h, &format!("{} {said}", s.tag(s.quality))).len(),
        1
    );
    // lavapipe says it draws in software: fast frames change nothing there.
    let (mut h, _render_state) = paced(true, 1.0 / 60.0);
    h.run_steps(150);
    assert!(h.state().reduced_quality());
    let said = format!("{} {}", s.tag(s.quality), s.quality_reduced_software);
    assert_eq!(texts_with(&h, &said).len(), 1);
}

/// The sizes (points, rounded to 0.01) of every text painted in the last frame, widgets' and
/// the lessons' own (letters in the views, view titles), found in the shapes themselves.
fn painted_text_sizes(h: &Harness<'static, PlaygroundApp>) -> std::collections::BTreeSet<u32> {
    fn collect(shape: &egui::Shape, out: &mut std::collections::BTreeSet<u32>) {
        match shape {
            egui::Shape::Text(text) => {
                for section in &text.galley.job.sections {
                    out.insert((section.format.font_id.size * 100.0).round() as u32);
                }
            }
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| collect(s, out)),
            _ => {}
        }
    }
    let mut sizes = std::collections::BTreeSet::new();
    for clipped in &h.output().shapes {
        collect(&clipped.shape, &mut sizes);
    }
    sizes
}

#[test]
fn large_text_makes_every_text_larger_by_its_factor_in_the_views_too() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let k = qp_app::style::LARGE_TEXT_SCALE;
    for id in &ids {
        let mut sizes = Vec::new();
        for big in ["0", "1"] {
            let mut h = harness(id);
            let link = format!("v=1&l={id}&big={big}");
            assert!(h.state_mut().apply_link(&link).is_empty(), "{link}");
            h.state_mut().set_playing(false);
            h.run_steps(3);
            sizes.push(painted_text_sizes(&h));
        }
        let expected: std::collections::BTreeSet<u32> = sizes[0]
            .iter()
            .map(|&n| (n as f32 * k).round() as u32)
            .collect();
        // Rounding: a size × 1.35 may land a hundredth away.
        let near = |a: u32, b: u32| a.abs_diff(b) <= 2;
        let missing: Vec<f32> = sizes[1]
            .iter()
            .filter(|&&n| !expected.iter().any(|&e| near(e, n)))
            .map(|&n| n as f32 / 100.0)
            .collect();
        assert!(
            missing.is_empty() && sizes[0].len() == sizes[1].len(),
            "{id}: normal {:?}, large {:?}: not × {k}: {missing:?}",
            sizes[0],
            sizes[1]
        );
    }
}

/// Replaces the text of the field named `label` by `text` (nothing: erased) and presses Enter.
fn retype(h: &mut Harness<'static, PlaygroundApp>, label: &str, text: &str) {
    h.get_by_label(label).focus();
    h.run();
    h.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    h.run();
    if text.is_empty() {
        h.key_press(egui::Key::Backspace);
    } else {
        h.get_by_label(label).type_text(text);
    }
    h.run();
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
}

#[test]
fn a_typed_entry_that_is_refused_or_clamped_says_so_and_changes_nothing_else() {
    for (lang, s) in [("en", &qp_app::i18n::EN), ("fr", &qp_app::i18n::FR)] {
        let mut h = harness("exercises");
        // One exercise: a quaternion to type, its fields named 1, i, j, k, from −100 to 100.
        let link = format!("v=1&l=exercises&lang={lang}&ex=100000000000&n=1&a0=0.5,0,0,0");
        assert!(h.state_mut().apply_link(&link).is_empty(), "{link}");
        h.run_steps(2);
        let link_before = h.state_mut().link();
        let clamped = s.typed_clamped.split("{typed}").nth(1).unwrap_or_default();
        let clamped = clamped.split("{to}").next().unwrap_or_default().to_owned();
        for typed in ["NaN", "inf", "abc", ""] {
            retype(&mut h, "1", typed);
            let said = if typed.is_empty() {
                s.typed_empty
            } else {
                s.typed_refused
            };
            assert!(
                h.query_by_label(said).is_some(),
                "{lang} {typed:?}: no notice"
            );
            assert_eq!(
                h.state_mut().link(),
                link_before,
                "{lang} {typed:?} changed the state"
            );
        }
        retype(&mut h, "1", "1e308");
        let notices = texts_with(&h, &clamped);
        assert_eq!(notices.len(), 1, "{lang}: {notices:?}");
        assert!(notices[0].ends_with("100."), "{lang}: {notices:?}");
        assert!(
            h.state_mut().link().contains("a0=100,0,0,0"),
            "{}",
            h.state_mut().link()
        );
        // A valid entry takes the notice away.
        retype(&mut h, "1", "2");
        assert!(
            texts_with(&h, &clamped).is_empty(),
            "{lang}: the notice stayed"
        );
    }
}

#[test]
fn the_side_panel_says_why_the_page_draws_with_its_backend_and_links_keep_the_link_s_choice() {
    let s = &qp_app::i18n::EN;
    let (mut h, _render_state) = paced(false, 0.050);
    h.run_steps(2);
    assert!(
        texts_with(&h, "WebGPU failed at start").is_empty(),
        "nothing to say"
    );
    h.state_mut()
        .set_backend_why(Some(qp_app::BackendWhy::FellBack("device lost".to_owned())));
    h.run_steps(2);
    let said = s.backend_fell_back.replace("{why}", "device lost");
    assert_eq!(texts_with(&h, &said).len(), 1, "{said}");
    h.state_mut()
        .set_backend_why(Some(qp_app::BackendWhy::Chosen(
            qp_app::link::GpuApi::WebGl2,
        )));
    h.run_steps(2);
    assert_eq!(texts_with(&h, "chosen by the link (gpu=webgl2)").len(), 1);
    assert!(!h.state_mut().link().contains("gpu="), "absent: automatic");
    assert!(
        h.state_mut()
            .apply_link("v=1&l=rotate&gpu=webgl2")
            .is_empty()
    );
    assert!(h.state_mut().link().contains("&gpu=webgl2"));
    let notes = h.state_mut().apply_link("v=1&l=rotate&gpu=metal").to_vec();
    assert_eq!(notes, [qp_app::link::Note::Unreadable("gpu".to_owned())]);
    assert!(
        h.state_mut().link().contains("&gpu=webgl2"),
        "a refused value changes nothing"
    );
}
