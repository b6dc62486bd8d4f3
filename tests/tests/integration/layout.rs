//! Text that a reader cannot read whole: labels cut at the edge of their panel or window, in
//! every lesson, both languages, on every screen the page is made for (phones, a tablet, a
//! laptop, the narrowest window and the browser zoom WCAG asks for) and in the slide embed.

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

/// Labels (and buttons) whose text runs past the right edge of the side panel or the window.
fn clipped_texts(
    h: &Harness<'static, PlaygroundApp>,
    window: egui::Vec2,
    embed: bool,
) -> Vec<String> {
    let panel = if embed {
        egui::Rect::NOTHING
    } else {
        h.state().regions().0
    };
    let mut out = Vec::new();
    for node in h.query_all(egui_kittest::kittest::by()) {
        let n = node.accesskit_node();
        let role = n.role();
        let field = matches!(
            role,
            egui::Role::TextInput
                | egui::Role::ComboBox
                | egui::Role::SpinButton
                | egui::Role::Slider
                | egui::Role::RadioButton
        );
        if !field
            && !matches!(
                role,
                egui::Role::Label | egui::Role::Button | egui::Role::CheckBox
            )
        {
            continue;
        }
        let Some(bounds) = n.bounding_box() else {
            continue;
        };
        let text = n.value().or_else(|| n.label()).unwrap_or_default();
        if text.trim().is_empty() && !field {
            continue;
        }
        let text = format!("{role:?} {text}");
        // Which container holds it: the side panel (or sheet) or the central area.
        let at = egui::pos2(bounds.x0 as f32 + 1.0, bounds.y0 as f32 + 1.0);
        let right = if panel.contains(at) {
            panel.max.x
        } else {
            window.x
        };
        // A label scrolled out of view vertically is fine; one cut sideways is not.
        if bounds.x1 as f32 > right + 1.0 && (bounds.y0 as f32) < window.y {
            out.push(format!(
                "{text:?} ends at x = {:.0}, past {right:.0}",
                bounds.x1
            ));
        }
    }
    out
}

/// Pairs of controls on screen in the same container whose rectangles overlap (neither
/// holding the other): a control drawn over another cannot be read or pressed. Controls of
/// different containers are left out: a scroll area's content runs on under its neighbours,
/// clipped, and accessibility bounds are not clipped.
/// Also returns how many pairs it compared, so that the test can tell it compared some.
fn overlapping_controls(
    h: &Harness<'static, PlaygroundApp>,
    window: egui::Vec2,
) -> (Vec<String>, usize) {
    use egui::Role;
    const CONTROLS: [Role; 9] = [
        Role::Button,
        Role::CheckBox,
        Role::RadioButton,
        Role::Slider,
        Role::SpinButton,
        Role::TextInput,
        Role::ComboBox,
        Role::Link,
        Role::Tab,
    ];
    let screen = egui::Rect::from_min_size(egui::Pos2::ZERO, window);
    let shown: Vec<(String, egui::Rect, String)> = h
        .query_all(egui_kittest::kittest::by())
        .filter_map(|node| {
            let n = node.accesskit_node();
            if !CONTROLS.contains(&n.role()) {
                return None;
            }
            let b = n.bounding_box()?;
            #[expect(clippy::cast_possible_truncation, reason = "screen coordinates")]
            let rect = egui::Rect::from_min_max(
                egui::pos2(b.x0 as f32, b.y0 as f32),
                egui::pos2(b.x1 as f32, b.y1 as f32),
            );
            // Scrolled out of view, a control is clipped, not overlapping.
            screen.contains_rect(rect).then(|| {
                (
                    format!("{:?} {:?}", n.role(), n.label().unwrap_or_default()),
                    rect,
                    format!("{:?}", n.parent_id()),
                )
            })
        })
        .collect();
    let mut out = Vec::new();
    let mut compared = 0;
    for (i, (a_name, a, a_in)) in shown.iter().enumerate() {
        for (b_name, b, _) in shown[i + 1..].iter().filter(|(_, _, b_in)| b_in == a_in) {
            compared += 1;
            let both = a.intersect(*b);
            let nested = a.contains_rect(*b) || b.contains_rect(*a);
            // More than a pixel's sliver: egui's frames may touch.
            if !nested && both.width() > 1.0 && both.height() > 1.0 {
                out.push(format!("{a_name} overlaps {b_name} ({a:?}, {b:?})"));
            }
        }
    }
    (out, compared)
}

#[test]
fn no_text_is_cut_at_the_edge_of_its_panel_no_controls_overlap_and_no_embed_is_blank_in_any_lesson_or_language()
 {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut found = Vec::new();
    let mut pairs = 0;
    let screens = super::devices::SCREENS
        .map(|(_, size, touch)| (size, false, touch))
        .into_iter()
        .chain([((960.0, 540.0), true, false), ((390.0, 844.0), true, true)])
        // WCAG 1.4.10 and 1.4.4: 320 CSS pixels wide, and a 1280×800 window at 200 % zoom.
        .chain([
            ((320.0, 640.0), false, false),
            ((640.0, 400.0), false, false),
        ]);
    for (size, embed, touch) in screens {
        for lang in Lang::ALL {
            for id in &ids {
                let rs = qp_tests::lavapipe_render_state();
                let mut app = PlaygroundApp::new(lang, GpuInfo::install(&rs));
                app.set_embed(embed);
                app.set_touch_screen(touch);
                assert!(app.select_lesson(id));
                let mut h = qp_tests::app_harness(app, size, rs);
                h.run_steps(3);
                let window = egui::vec2(size.0, size.1);
                let (overlapping, compared) = overlapping_controls(&h, window);
                pairs += compared;
                for text in clipped_texts(&h, window, embed)
                    .into_iter()
                    .chain(overlapping)
                {
                    found.push(format!(
                        "{id} {} {}×{}: {text}",
                        lang.code(),
                        size.0,
                        size.1
                    ));
                }
                if embed {
                    // The view alone must show something: an empty frame in a slide is a bug.
                    let picture = h.render().expect("render");
                    // Inside the harness's margin: the share of the commonest colour.
                    let mut counts = std::collections::HashMap::new();
                    let (w, h) = picture.dimensions();
                    for y in 12..h - 12 {
                        for x in 12..w - 12 {
                            *counts.entry(picture.get_pixel(x, y).0).or_insert(0_usize) += 1;
                        }
                    }
                    let total = ((w - 24) * (h - 24)) as usize;
                    let background = counts.values().copied().max().unwrap_or(0);
                    if background * 100 > total * 99 {
                        found.push(format!("{id} {} embed: the view is blank", lang.code()));
                    }
                }
            }
        }
    }
    // Controls side by side in one container (a row of fields, a list of lessons) were compared.
    assert!(pairs > 1000, "only {pairs} pairs of controls compared");
    assert!(
        found.is_empty(),
        "{} cut texts, overlapping controls or blank embeds:\n{}",
        found.len(),
        found.join("\n")
    );
}

/// Every node's rectangle by its AccessKit id, text runs left out (a field's own text).
fn rects(
    h: &Harness<'static, PlaygroundApp>,
) -> std::collections::HashMap<String, ([i32; 4], String)> {
    h.query_all(egui_kittest::kittest::by())
        .filter_map(|node| {
            let n = node.accesskit_node();
            if n.role() == egui::Role::TextRun {
                return None;
            }
            let b = n.bounding_box()?;
            let r = [b.x0, b.y0, b.x1, b.y1].map(|v| v.round() as i32);
            let what = format!(
                "{:?} {:?}",
                n.role(),
                n.label().or_else(|| n.value()).unwrap_or_default()
            );
            Some((format!("{:?}", n.id()), (r, what)))
        })
        .collect()
}

#[test]
fn clicking_a_field_in_view_or_pressing_enter_in_it_moves_no_other_widget() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut moved = Vec::new();
    let mut clicks = 0;
    for (size, touch) in [((1280.0, 800.0), false), ((390.0, 844.0), true)] {
        for id in &ids {
            let open = |sheet_open: bool| {
                let rs = qp_tests::lavapipe_render_state();
                let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&rs));
                app.set_touch_screen(touch);
                app.set_sheet_open(sheet_open);
                assert!(app.select_lesson(id));
                let mut h = qp_tests::app_harness(app, size, rs);
                h.run_steps(3);
                h
            };
            // AccessKit's bounds are not clipped by scroll areas: a field is in view when it
            // lies inside the region it belongs to. On a phone the picture's fields are those
            // still there with the sheet closed.
            let fields_of = |h: &Harness<'static, PlaygroundApp>| -> Vec<(String, egui::Rect)> {
                h.query_all(egui_kittest::kittest::by())
                    .filter_map(|node| {
                        let n = node.accesskit_node();
                        if !matches!(n.role(), egui::Role::SpinButton | egui::Role::TextInput) {
                            return None;
                        }
                        let b = n.bounding_box()?;
                        let rect = egui::Rect::from_min_max(
                            egui::pos2(b.x0 as f32, b.y0 as f32),
                            egui::pos2(b.x1 as f32, b.y1 as f32),
                        );
                        Some((format!("{:?}", n.id()), rect))
                    })
                    .collect()
            };
            let h = open(true);
            let (panel, central) = h.state().regions();
            let in_picture: Vec<String> = if touch {
                fields_of(&open(false))
                    .into_iter()
                    .map(|(k, _)| k)
                    .collect()
            } else {
                Vec::new()
            };
            let fields: Vec<(String, egui::Rect)> = fields_of(&h)
                .into_iter()
                .filter(|(k, rect)| {
                    let region = if in_picture.contains(k) || !panel.contains(rect.center()) {
                        central
                    } else {
                        panel
                    };
                    // Clear of the regions' edges, where a field is partly out of view.
                    region.shrink(24.0).contains_rect(*rect)
                })
                .collect();
            drop(h);
            // The first, a middle and the last field in view.
            let picks: std::collections::BTreeSet<usize> =
                [0, fields.len() / 2, fields.len().saturating_sub(1)]
                    .into_iter()
                    .filter(|&i| i < fields.len())
                    .collect();
            for i in picks {
                clicks += 1;
                let (field, rect) = &fields[i];
                let mut h = open(true);
                let before = rects(&h);
                h.event(egui::Event::PointerMoved(rect.center()));
                for pressed in [true, false] {
                    h.event(egui::Event::PointerButton {
                        pos: rect.center(),
                        button: egui::PointerButton::Primary,
                        pressed,
                        modifiers: egui::Modifiers::default(),
                    });
                }
                h.run_steps(3);
                let clicked = rects(&h);
                h.key_press(egui::Key::Enter);
                h.run_steps(3);
                let entered = rects(&h);
                for (when, after) in [("click", &clicked), ("Enter", &entered)] {
                    let shifted: Vec<String> = before
                        .iter()
                        .filter(|(k, r)| *k != field && after.get(*k).is_some_and(|a| a.0 != r.0))
                        .map(|(k, r)| format!("{} {:?} -> {:?}", r.1, r.0, after[k].0))
                        .collect();
                    if !shifted.is_empty() {
                        moved.push(format!(
                            "{id} {}×{} field {i} ({rect:?}), after {when}: {} widgets moved: {:?}",
                            size.0,
                            size.1,
                            shifted.len(),
                            &shifted[..shifted.len().min(3)]
                        ));
                    }
                }
            }
        }
    }
    assert!(clicks >= 30, "only {clicks} fields in view were clicked");
    assert!(moved.is_empty(), "{}", moved.join("\n"));
}

/// Every text painted in the last frame: (its text, its rectangle, the rectangle it is clipped to).
fn painted_texts(h: &Harness<'static, PlaygroundApp>) -> Vec<(String, egui::Rect, egui::Rect)> {
    fn collect(
        shape: &egui::Shape,
        clip: egui::Rect,
        out: &mut Vec<(String, egui::Rect, egui::Rect)>,
    ) {
        match shape {
            egui::Shape::Text(text) => {
                let rect = text.galley.rect.translate(text.pos.to_vec2());
                out.push((text.galley.text().to_owned(), rect, clip));
            }
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| collect(s, clip, out)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    for clipped in &h.output().shapes {
        collect(&clipped.shape, clipped.clip_rect, &mut out);
    }
    out
}

#[test]
fn in_small_embeds_the_views_axis_letters_are_where_their_arrows_end_inside_the_view_and_clear_of_its_caption()
 {
    let mut found = Vec::new();
    let mut letters_seen = 0;
    // The page, a slide's frames, and the smallest embed that still shows the views side by side.
    for (size, embed) in [
        ((1280.0, 800.0), false),
        ((1280.0, 720.0), true),
        ((960.0, 540.0), true),
        ((620.0, 400.0), true),
        ((520.0, 380.0), true),
    ] {
        for lang in Lang::ALL {
            let rs = qp_tests::lavapipe_render_state();
            let mut app = PlaygroundApp::new(lang, GpuInfo::install(&rs));
            app.set_embed(embed);
            assert!(app.apply_link("v=1&l=interpolate&t=0.5").is_empty());
            let mut h = qp_tests::app_harness(app, size, rs);
            h.run_steps(3);
            let s = lang.strings();
            let names = [s.m_slerp, s.m_nlerp, s.m_lerp, s.m_euler, s.m_matrix];
            let captions: Vec<egui::Rect> = h
                .query_all(egui_kittest::kittest::by())
                .filter(|n| {
                    n.accesskit_node().role() == egui::Role::Label
                        && n.accesskit_node()
                            .value()
                            .is_some_and(|v| names.contains(&v.as_str()))
                })
                .map(|n| n.rect())
                .collect();
            let at = format!(
                "{} {}×{}{}",
                lang.code(),
                size.0,
                size.1,
                if embed { " embed" } else { "" }
            );
            if captions.len() != names.len() {
                found.push(format!(
                    "{at}: {} view captions, not {}",
                    captions.len(),
                    names.len()
                ));
                continue;
            }
            for (text, rect, clip) in view_letters(&h, size) {
                letters_seen += 1;
                if let Some(problem) = held_letter(&text, rect, clip) {
                    found.push(format!("{at}: {problem}"));
                }
                if let Some(caption) = captions.iter().find(|c| c.intersects(rect)) {
                    found.push(format!(
                        "{at}: {text:?} at {rect:?} is on a caption at {caption:?}"
                    ));
                }
            }
        }
    }
    assert!(
        letters_seen >= 5 * 3 * 2 * 5,
        "only {letters_seen} axis letters painted"
    );
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The axis letters of the views in sight (not the side panel's small orientation pictures,
/// not a view scrolled out of the window): (letter, its rectangle, its view's).
fn view_letters(
    h: &Harness<'static, PlaygroundApp>,
    window: (f32, f32),
) -> Vec<(String, egui::Rect, egui::Rect)> {
    let window = egui::Rect::from_min_size(egui::Pos2::ZERO, egui::vec2(window.0, window.1));
    painted_texts(h)
        .into_iter()
        .filter(|(text, _, clip)| {
            matches!(text.as_str(), "x" | "y" | "z")
                && clip.width() >= 100.0
                && clip.height() >= 60.0
                && window.contains_rect(*clip)
        })
        .collect()
}

/// A letter held 10 points inside an edge of its view stands for an arrow that ends outside.
fn held_letter(text: &str, rect: egui::Rect, clip: egui::Rect) -> Option<String> {
    let c = rect.center();
    let held = c.x - clip.min.x <= 10.5
        || clip.max.x - c.x <= 10.5
        || c.y - clip.min.y <= 10.5
        || clip.max.y - c.y <= 10.5;
    (held || !clip.contains_rect(rect))
        .then(|| format!("{text:?} at {rect:?} is held at or past the edge of its view {clip:?}"))
}

#[test]
fn in_every_lesson_s_embed_down_to_320x200_the_axis_letters_are_where_their_arrows_end() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let (mut found, mut seen) = (Vec::new(), 0);
    for size in [(620.0, 400.0), (480.0, 300.0), (320.0, 200.0)] {
        for id in &ids {
            let rs = qp_tests::lavapipe_render_state();
            let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&rs));
            app.set_embed(true);
            assert!(app.select_lesson(id));
            let mut h = qp_tests::app_harness(app, size, rs);
            h.run_steps(3);
            for (text, rect, clip) in view_letters(&h, size) {
                seen += 1;
                if let Some(problem) = held_letter(&text, rect, clip) {
                    found.push(format!("{id} {}×{}: {problem}", size.0, size.1));
                }
            }
        }
    }
    assert!(seen >= 3 * 6 * 3, "only {seen} axis letters in sight");
    assert!(found.is_empty(), "{}", found.join("\n"));
}
