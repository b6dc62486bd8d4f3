//! Share links in the app, rendered on lavapipe: a link restores the exact picture, and the
//! share buttons give the link and the iframe code of what is shown.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use qp_app::i18n::Lang;
use qp_app::link::Randomizer;
use qp_app::{GpuInfo, PlaygroundApp};

fn harness(
    app: PlaygroundApp,
    render_state: egui_wgpu::RenderState,
) -> Harness<'static, PlaygroundApp> {
    // Tall enough that the share buttons at the panel's foot are on screen.
    let mut h = qp_tests::app_harness(app, (1000.0, 900.0), render_state);
    h.run();
    h
}

/// How many pixels of two pictures of one size differ at all.
fn pixels_differ(a: &image::RgbaImage, b: &image::RgbaImage) -> usize {
    a.pixels().zip(b.pixels()).filter(|(p, q)| p != q).count()
}

fn app(render_state: &egui_wgpu::RenderState) -> PlaygroundApp {
    PlaygroundApp::new(Lang::En, GpuInfo::install(render_state))
}

#[test]
fn a_link_restores_a_pixel_identical_picture_for_random_states_of_every_lesson() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    for (i, id) in ids.into_iter().enumerate() {
        let rs = qp_tests::lavapipe_render_state();
        let mut a = app(&rs);
        a.select_lesson(id);
        a.visit_current(&mut Randomizer::new(100 + i as u64));
        // Freeze time: a playing link plays on, and the two pictures would be of different instants.
        a.set_playing(false);
        let link = a.link();
        let mut ha = harness(a, rs);
        let picture_a = ha.render().expect("render");

        let rs = qp_tests::lavapipe_render_state();
        let mut b = app(&rs);
        assert!(b.apply_link(&link).is_empty(), "{id}: {link}");
        let mut hb = harness(b, rs);
        let picture_b = hb.render().expect("render");
        let differ = pixels_differ(&picture_a, &picture_b);
        assert_eq!(differ, 0, "{id}: {differ} pixels differ for {link}");
    }
}

fn copied(h: &Harness<'_, PlaygroundApp>) -> Option<String> {
    h.output()
        .platform_output
        .commands
        .iter()
        .find_map(|c| match c {
            egui::OutputCommand::CopyText(text) => Some(text.clone()),
            _ => None,
        })
}

#[test]
fn copy_link_and_copy_embed_code_give_the_current_state() {
    let rs = qp_tests::lavapipe_render_state();
    let mut a = app(&rs);
    a.set_page_url("https://example.org/qp/");
    a.apply_link("v=1&l=rotate&a=90&n=0,0,1");
    let mut h = harness(a, rs);
    h.get_by_label("Copy link").click();
    let mut link = None;
    for _ in 0..3 {
        h.step();
        link = link.or_else(|| copied(&h));
    }
    assert_eq!(
        link.as_deref(),
        Some("https://example.org/qp/#v=1&l=rotate&lang=en&n=0,0,1&a=90")
    );
    h.get_by_label("Copy embed code").click();
    let mut code = None;
    for _ in 0..3 {
        h.step();
        code = code.or_else(|| copied(&h));
    }
    let code = code.expect("nothing copied");
    assert!(
        code.starts_with(
            "<iframe src=\"https://example.org/qp/?embed#v=1&l=rotate&lang=en&n=0,0,1&a=90\""
        ),
        "{code}"
    );
}

#[test]
fn a_reopened_link_looks_the_same_whatever_lessons_were_visited_before() {
    // The composition lesson in French, then the widest panel (representations), then again.
    let link = "v=1&l=compose&lang=fr&r=0,0,1,90;1,0,0,45&t=1.5";
    let rs = qp_tests::lavapipe_render_state();
    let mut a = app(&rs);
    assert!(a.apply_link(link).is_empty());
    let mut h = qp_tests::app_harness(a, (1280.0, 800.0), rs);
    h.run_steps(3);
    let first = h.render().expect("render");
    for other in ["represent", "cost", "algebra"] {
        assert!(
            h.state_mut()
                .apply_link(&format!("v=1&l={other}&lang=fr"))
                .is_empty()
        );
        h.run_steps(3);
    }
    assert!(h.state_mut().apply_link(link).is_empty());
    h.run_steps(3);
    let again = h.render().expect("render");
    let differ = pixels_differ(&first, &again);
    assert_eq!(
        differ, 0,
        "{differ} pixels differ after visiting other lessons"
    );
}
