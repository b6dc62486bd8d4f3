//! Text that a reader cannot read whole: labels cut at the edge of their panel or window, in
//! every lesson, both languages, on every screen the page is made for (phones, a tablet, a
//! laptop) and in the slide embed.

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

#[test]
fn no_text_is_cut_at_the_edge_of_its_panel_and_no_embed_is_blank_in_any_lesson_or_language() {
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).lesson_ids();
    let mut found = Vec::new();
    let screens = super::devices::SCREENS
        .map(|(_, size, touch)| (size, false, touch))
        .into_iter()
        .chain([((960.0, 540.0), true, false), ((390.0, 844.0), true, true)]);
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
                for text in clipped_texts(&h, egui::vec2(size.0, size.1), embed) {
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
    assert!(
        found.is_empty(),
        "{} cut texts or blank embeds:\n{}",
        found.len(),
        found.join("\n")
    );
}
