//! Phones, tablets and desktops: each layout chosen from the window, the picture large, the
//! controls reachable, with snapshots of three lessons in every layout.

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable as _;
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, Layout, PlaygroundApp};

/// The screens the page is made for (CSS pixels, which egui's points are on the page).
pub const SCREENS: [(&str, (f32, f32), bool); 4] = [
    ("phone", (390.0, 844.0), true),
    ("phone_landscape", (844.0, 390.0), true),
    ("tablet", (768.0, 1024.0), true),
    ("desktop", (1280.0, 800.0), false),
];

fn harness(id: &str, size: (f32, f32), touch: bool) -> Harness<'static, PlaygroundApp> {
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    app.set_touch_screen(touch);
    assert!(app.select_lesson(id), "{id}");
    let mut h = qp_tests::app_harness(app, size, render_state);
    h.run_steps(3);
    h
}

#[test]
fn three_lessons_in_every_layout() {
    let mut failures = Vec::new();
    for id in ["rotate", "interpolate", "complex"] {
        for (name, size, touch) in SCREENS {
            // Without the list of lessons, as every snapshot: a new lesson changes no PNG.
            let render_state = qp_tests::lavapipe_render_state();
            let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
            app.set_touch_screen(touch);
            app.set_lesson_list(false);
            assert!(app.select_lesson(id), "{id}");
            let mut h = qp_tests::app_harness(app, size, render_state);
            h.run_steps(3);
            if let Err(e) =
                h.try_snapshot_options(format!("{id}_{name}"), &qp_tests::snapshot_options())
            {
                failures.push(format!("{id} {name}: {e}"));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn on_every_screen_the_picture_takes_at_least_half_and_every_control_stays_reachable() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut found = Vec::new();
    for (name, size, touch) in SCREENS {
        let expected = Layout::for_window(egui::vec2(size.0, size.1));
        for id in &ids {
            let h = harness(id, size, touch);
            let app = h.state();
            assert_eq!(app.layout(), expected, "{name}");
            let (panel, picture) = app.regions();
            let share = picture.area() / (size.0 * size.1);
            if share < 0.5 {
                found.push(format!(
                    "{id} {name}: the picture is {:.0} % of the screen",
                    share * 100.0
                ));
            }
            if expected != Layout::Desktop {
                // The views keep most of the width beside a panel, all of it above a sheet.
                let width = picture.width() / size.0;
                if width < 0.55 {
                    found.push(format!(
                        "{id} {name}: the picture is {:.0} % wide",
                        width * 100.0
                    ));
                }
            }
            if panel.max.x > size.0 + 0.5 || picture.max.x > size.0 + 0.5 {
                found.push(format!("{id} {name}: a region runs past the right edge"));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

fn press(h: &mut Harness<'static, PlaygroundApp>, label: &str) {
    h.get_by_label(label).click();
    h.run_steps(3);
}

#[test]
fn the_phone_sheet_opens_and_closes_and_the_menu_changes_lesson() {
    let s = Lang::En.strings();
    let mut h = harness("rotate", (390.0, 844.0), true);
    let open = h.state().regions().1;
    press(&mut h, s.controls_hide);
    let closed = h.state().regions().1;
    assert!(
        closed.height() > open.height() + 200.0,
        "{open:?} → {closed:?}"
    );
    assert!(
        h.query_by_label(s.reset).is_none(),
        "the closed sheet still shows its controls"
    );
    press(&mut h, s.controls_show);
    assert_eq!(h.state().regions().1, open);
    assert!(h.query_by_label(s.reset).is_some());
    press(&mut h, s.menu);
    let title = h.state().lesson_title("compose").expect("compose");
    press(&mut h, title);
    assert_eq!(h.state().current_lesson(), "compose");
    assert!(
        h.query_by_label(s.help).is_none(),
        "the menu stayed open after a choice"
    );
}

#[test]
fn the_compact_panel_folds_away_and_comes_back() {
    let s = Lang::En.strings();
    let mut h = harness("rotate", (768.0, 1024.0), true);
    let beside = h.state().regions().1;
    press(&mut h, s.panel_hide);
    let folded = h.state().regions().1;
    assert!(
        folded.width() > beside.width() + 250.0,
        "{beside:?} → {folded:?}"
    );
    press(&mut h, s.panel_show);
    assert_eq!(h.state().regions().1, beside);
}

/// Every lesson on every screen as PNGs in `$QP_SHOTS` (default `target/devices`), for a
/// person to look at: `cargo test -p qp-tests --test integration -- --ignored devices::pictures`.
#[test]
#[ignore = "writes pictures for a person to look at"]
fn pictures_of_every_lesson_on_every_screen() {
    let dir = std::env::var("QP_SHOTS").unwrap_or_else(|_| "target/devices".to_owned());
    std::fs::create_dir_all(&dir).expect("shots dir");
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    for (name, size, touch) in SCREENS {
        for id in &ids {
            let mut h = harness(id, size, touch);
            let image = h.render().expect("render");
            image.save(format!("{dir}/{id}_{name}.png")).expect("save");
        }
    }
}

#[test]
fn with_reduced_motion_a_playing_link_opens_paused_with_a_note_until_play() {
    let s = Lang::En.strings();
    let render_state = qp_tests::lavapipe_render_state();
    let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    app.set_reduced_motion(true);
    assert!(app.apply_link("v=1&l=rotate&p=1").is_empty());
    let mut h = qp_tests::app_harness(app, (1280.0, 800.0), render_state);
    h.run_steps(2);
    assert!(!h.state().is_playing());
    assert!(h.query_by_label(s.reduced_motion_paused).is_some());
    h.get_by_label(s.play).click();
    h.run_steps(2);
    assert!(h.state().is_playing());
    assert!(h.query_by_label(s.reduced_motion_paused).is_none());
    // Without the preference the same link plays at once.
    let render_state = qp_tests::lavapipe_render_state();
    let mut plain = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
    assert!(plain.apply_link("v=1&l=rotate&p=1").is_empty());
    let mut h = qp_tests::app_harness(plain, (1280.0, 800.0), render_state);
    h.run_steps(2);
    assert!(h.state().is_playing());
    assert!(h.query_by_label(s.reduced_motion_paused).is_none());
}

#[test]
fn every_lesson_survives_a_window_of_almost_nothing_full_page_and_embedded_while_playing() {
    // A slide hides its frame (display: none): the canvas shrinks to nothing, the app runs on.
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    for id in &ids {
        for embed in [false, true] {
            for size in [(1.0, 1.0), (17.0, 9.0), (60.0, 40.0)] {
                let render_state = qp_tests::lavapipe_render_state();
                let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
                app.set_embed(embed);
                assert!(app.select_lesson(id));
                app.set_playing(true);
                let mut h = qp_tests::app_harness(app, size, render_state);
                h.run_steps(3);
            }
        }
    }
}

#[test]
fn a_focused_field_stays_in_view_when_the_on_screen_keyboard_takes_half_the_phone() {
    use egui_kittest::kittest::{NodeT as _, by};
    let mut h = harness("represent", (390.0, 844.0), true);
    // The lowest field of the sheet, below what it shows: it is scrolled to when focused.
    let lowest = |h: &Harness<'static, PlaygroundApp>| {
        h.query_all(by().role(egui::Role::TextInput))
            .filter_map(|n| {
                n.accesskit_node()
                    .bounding_box()
                    .map(|b| (b.y0, n.accesskit_node().id()))
            })
            .max_by(|a, b| a.0.total_cmp(&b.0))
            .map(|(_, id)| id)
            .expect("a text field")
    };
    let id = lowest(&h);
    let field = |h: &Harness<'static, PlaygroundApp>| {
        let node = h
            .query_all(by())
            .find(|n| n.accesskit_node().id() == id)
            .expect("the field");
        node.accesskit_node().bounding_box().expect("bounds")
    };
    assert!(
        field(&h).y0 > 844.0,
        "the field was already in view: {:?}",
        field(&h)
    );
    h.query_all(by())
        .find(|n| n.accesskit_node().id() == id)
        .expect("the field")
        .focus();
    h.run_steps(4);
    // The keyboard opens: the page (interactive-widget=resizes-content) loses its lower half.
    h.set_size(egui::vec2(390.0, 420.0));
    h.run_steps(6);
    let (panel, _) = h.state().regions();
    let b = field(&h);
    assert!(
        b.y0 >= f64::from(panel.min.y) && b.y1 <= f64::from(panel.max.y) && b.y1 <= 420.0,
        "the field {b:?} is outside the sheet {panel:?}"
    );
}

#[test]
fn in_every_lesson_the_lowest_field_of_each_scroll_area_stays_in_view_and_focused_under_the_keyboard()
 {
    use egui_kittest::kittest::{NodeT as _, by};
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let fields = |h: &Harness<'static, PlaygroundApp>| -> Vec<(String, f64)> {
        h.query_all(by())
            .filter(|n| {
                matches!(
                    n.accesskit_node().role(),
                    egui::Role::TextInput | egui::Role::SpinButton
                )
            })
            .filter_map(|n| {
                let node = n.accesskit_node();
                node.bounding_box()
                    .map(|b| (format!("{:?}", node.id()), b.y0))
            })
            .collect()
    };
    let mut tried = 0;
    let mut failures = Vec::new();
    for id in &ids {
        // The picture's fields are those still there with the sheet closed.
        let mut closed = harness(id, (390.0, 844.0), true);
        closed.state_mut().set_sheet_open(false);
        closed.run_steps(3);
        let in_picture: Vec<String> = fields(&closed).into_iter().map(|(k, _)| k).collect();
        drop(closed);
        let h = harness(id, (390.0, 844.0), true);
        let all = fields(&h);
        drop(h);
        let lowest = |picture: bool| {
            all.iter()
                .filter(|(k, _)| in_picture.contains(k) == picture)
                .max_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(k, _)| k.clone())
        };
        for (picture, field) in [(false, lowest(false)), (true, lowest(true))] {
            let Some(field) = field else { continue };
            tried += 1;
            let mut h = harness(id, (390.0, 844.0), true);
            let find = |h: &Harness<'static, PlaygroundApp>| {
                h.query_all(by())
                    .find(|n| format!("{:?}", n.accesskit_node().id()) == field)
                    .map(|n| (n.accesskit_node().bounding_box(), n.is_focused()))
            };
            h.query_all(by())
                .find(|n| format!("{:?}", n.accesskit_node().id()) == field)
                .expect("the field")
                .focus();
            h.run_steps(4);
            // The keyboard takes 40 % of the window (interactive-widget=resizes-content).
            h.set_size(egui::vec2(390.0, 506.0));
            h.run_steps(6);
            let (panel, central) = h.state().regions();
            let region = if picture { central } else { panel };
            match find(&h) {
                Some((Some(b), true))
                    if b.y0 >= f64::from(region.min.y) - 1.0
                        && b.y1 <= f64::from(region.max.y) + 1.0 => {}
                other => failures.push(format!(
                    "{id} ({}): {other:?} outside {region:?} or not focused",
                    if picture { "picture" } else { "sheet" }
                )),
            }
        }
    }
    assert!(tried >= 10, "only {tried} fields tried");
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn on_a_phone_each_lesson_s_controls_start_at_the_top_and_the_exercises_come_first() {
    use egui_kittest::kittest::NodeT as _;
    let s = Lang::En.strings();
    let mut h = harness("rotate", (390.0, 844.0), true);
    // Scrolled to the foot of the rotation lesson's controls.
    h.get_by_label(s.reset).scroll_to_me();
    h.run();
    let intro_y = |h: &Harness<'static, PlaygroundApp>, text: &str| {
        h.get_by_label(text)
            .accesskit_node()
            .bounding_box()
            .map_or(f64::MAX, |b| b.y0)
    };
    assert!(intro_y(&h, s.rotation_intro) < f64::from(h.state().regions().0.min.y));
    h.state_mut().select_lesson("compose");
    h.run_steps(3);
    let sheet = h.state().regions().0;
    let y = intro_y(&h, s.composition_intro);
    assert!(
        y >= f64::from(sheet.min.y) && y < f64::from(sheet.max.y),
        "the next lesson's introduction at {y} is outside the sheet {sheet:?}"
    );
    // The exercises: the teacher's choices folded on a phone, open on a desktop.
    let kind = Lang::En.strings().ex_kind_units;
    let phone = harness("exercises", (390.0, 844.0), true);
    assert!(
        phone.query_by_label(kind).is_none(),
        "the teacher's checkboxes show first"
    );
    let desktop = harness("exercises", (1280.0, 800.0), false);
    assert!(desktop.query_by_label(kind).is_some());
}

/// The number fields' (and pictures') rectangles by accessibility id, in tree order.
fn rects_of(h: &Harness<'static, PlaygroundApp>, role: egui::Role) -> Vec<(String, egui::Rect)> {
    use egui_kittest::kittest::{NodeT as _, by};
    h.query_all(by())
        .filter(|n| n.accesskit_node().role() == role)
        .filter_map(|n| {
            let node = n.accesskit_node();
            node.bounding_box().map(|b| {
                #[expect(clippy::cast_possible_truncation, reason = "screen coordinates")]
                let rect = egui::Rect::from_min_max(
                    egui::pos2(b.x0 as f32, b.y0 as f32),
                    egui::pos2(b.x1 as f32, b.y1 as f32),
                );
                (format!("{:?}", node.id()), rect)
            })
        })
        .collect()
}

#[test]
fn on_a_phone_a_swipe_that_starts_on_a_number_field_scrolls_the_sheet_and_changes_no_value() {
    let mut h = harness("rotate", (390.0, 844.0), true);
    // An axis inside its fields' range −1…1, so that a drag either way would change it.
    assert!(
        h.state_mut()
            .apply_link("v=1&l=rotate&n=0.3,0.4,0.5")
            .is_empty()
    );
    h.run_steps(3);
    let before = h.state_mut().link();
    let sheet = h.state().regions().0;
    let (id, rect) = rects_of(&h, egui::Role::SpinButton)
        .into_iter()
        .find(|(_, r)| sheet.contains_rect(*r) && r.min.y < sheet.max.y - 150.0)
        .expect("a number field in the sheet");
    qp_tests::swipe(
        &mut h,
        rect.center(),
        rect.center() - egui::vec2(4.0, 150.0),
        8,
    );
    assert_eq!(
        h.state_mut().link(),
        before,
        "a vertical swipe changed the state"
    );
    let now = rects_of(&h, egui::Role::SpinButton)
        .into_iter()
        .find(|(k, _)| *k == id)
        .map(|(_, r)| r);
    assert!(
        now.is_none_or(|r| r.min.y < rect.min.y - 60.0),
        "the sheet did not scroll with the finger: {rect:?} then {now:?}"
    );
    // Sideways, the same finger changes the value, as a mouse does (a field clear of the
    // sheet's own button at its top).
    let (_, rect) = rects_of(&h, egui::Role::SpinButton)
        .into_iter()
        .find(|(_, r)| sheet.contains_rect(*r) && r.min.y > sheet.min.y + 60.0)
        .expect("a number field in the sheet");
    qp_tests::swipe(
        &mut h,
        rect.center(),
        rect.center() + egui::vec2(80.0, 3.0),
        8,
    );
    assert_ne!(
        h.state_mut().link(),
        before,
        "a sideways drag changed nothing"
    );
}

#[test]
fn on_a_phone_a_picture_in_the_exercise_list_scrolls_with_a_swipe_and_turns_after_a_tap() {
    let mut h = harness("exercises", (390.0, 844.0), true);
    let central = h.state().regions().1;
    // The first exercise with a picture, brought up into the list's view.
    let s = Lang::En.strings();
    h.get_all_by_label(s.viewport)
        .next()
        .expect("an exercise with a picture")
        .scroll_to_me();
    h.run_steps(3);
    let (id, start) = rects_of(&h, egui::Role::Canvas)
        .into_iter()
        .find(|(_, r)| central.contains_rect(*r))
        .expect("a picture in the exercises");
    let canvas = |h: &Harness<'static, PlaygroundApp>| {
        rects_of(h, egui::Role::Canvas)
            .into_iter()
            .find_map(|(k, r)| (k == id).then_some(r))
            .expect("the picture")
    };
    h.run_steps(2);
    // A first tap beside the pictures tells the page it has a touch screen.
    qp_tests::tap(&mut h, egui::pos2(central.center().x, central.min.y + 4.0));
    let picture = |h: &mut Harness<'static, PlaygroundApp>, at: egui::Rect| {
        let image = h.render().expect("render");
        let ppp = h.ctx.pixels_per_point();
        #[expect(
            clippy::cast_possible_truncation,
            clippy::cast_sign_loss,
            reason = "pixels"
        )]
        image::imageops::crop_imm(
            &image,
            (at.min.x * ppp) as u32,
            (at.min.y * ppp) as u32,
            (at.width() * ppp) as u32,
            (at.height() * ppp) as u32,
        )
        .to_image()
    };
    let first = picture(&mut h, start);
    qp_tests::swipe(
        &mut h,
        start.center(),
        start.center() - egui::vec2(3.0, 120.0),
        8,
    );
    let up = canvas(&h);
    assert!(
        up.min.y < start.min.y - 60.0,
        "the list did not scroll: {start:?} then {up:?}"
    );
    qp_tests::swipe(&mut h, up.center(), up.center() + egui::vec2(3.0, 120.0), 8);
    let back = canvas(&h);
    assert!(
        (back.min.y - start.min.y).abs() < 2.0,
        "{start:?} then {back:?}"
    );
    assert!(
        first == picture(&mut h, back),
        "a swipe to scroll turned the picture"
    );
    // A tap hands the picture the finger: now it turns.
    qp_tests::tap(&mut h, back.center());
    qp_tests::swipe(
        &mut h,
        back.center(),
        back.center() + egui::vec2(100.0, 4.0),
        8,
    );
    let after = canvas(&h);
    assert!(
        (after.min.y - back.min.y).abs() < 2.0,
        "the list moved under the finger"
    );
    assert!(
        first != picture(&mut h, after),
        "after a tap, a drag did not turn the picture"
    );
}

#[test]
fn on_a_phone_one_finger_turns_the_main_picture_and_a_double_tap_resets_its_camera() {
    let mut h = harness("rotate", (390.0, 844.0), true);
    let before = h.state_mut().link();
    let view = h.state().regions().1.center();
    qp_tests::swipe(&mut h, view, view + egui::vec2(90.0, 20.0), 8);
    let turned = h.state_mut().link();
    assert_ne!(turned, before, "one finger did not turn the picture");
    qp_tests::tap(&mut h, view);
    qp_tests::tap(&mut h, view);
    h.run_steps(2);
    assert_eq!(
        h.state_mut().link(),
        before,
        "a double tap did not reset the camera"
    );
}

/// Presses Tab until the control named `label` has the focus (at most `n` presses).
fn tab_to(h: &mut Harness<'static, PlaygroundApp>, label: &str, n: usize) {
    for _ in 0..n {
        if h.query_by_label(label).is_some_and(|c| c.is_focused()) {
            return;
        }
        h.key_press(egui::Key::Tab);
        h.run();
    }
    panic!("Tab never reached {label:?}");
}

/// Presses Enter on the focused control and lets the page settle.
fn enter(h: &mut Harness<'static, PlaygroundApp>) {
    h.key_press(egui::Key::Enter);
    h.run_steps(3);
}

#[test]
fn the_phone_menu_and_sheet_open_and_close_from_the_keyboard() {
    let s = Lang::En.strings();
    let mut h = harness("rotate", (390.0, 844.0), false);
    // The menu: Tab to it, Enter opens it, Escape closes it and the lesson is unchanged.
    tab_to(&mut h, s.menu, 5);
    enter(&mut h);
    assert!(
        h.query_by_label(s.help).is_some(),
        "Enter did not open the menu"
    );
    h.key_press(egui::Key::Escape);
    h.run_steps(3);
    assert!(
        h.query_by_label(s.help).is_none(),
        "Escape did not close the menu"
    );
    // A lesson chosen from the menu by the keyboard alone.
    tab_to(&mut h, s.menu, 5);
    enter(&mut h);
    let title = h.state().lesson_title("compose").expect("compose");
    tab_to(&mut h, title, 40);
    enter(&mut h);
    assert_eq!(h.state().current_lesson(), "compose");
    // The sheet: its toggle takes Enter, closing it and opening it again.
    tab_to(&mut h, s.controls_hide, 40);
    enter(&mut h);
    assert!(
        h.query_by_label(s.reset).is_none(),
        "Enter did not close the sheet"
    );
    tab_to(&mut h, s.controls_show, 40);
    enter(&mut h);
    assert!(
        h.query_by_label(s.reset).is_some(),
        "Enter did not open the sheet"
    );
}
