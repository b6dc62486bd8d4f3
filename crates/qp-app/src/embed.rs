//! An embedded lesson (`?embed`): the view alone, the strip that plays it, the corner's
//! buttons and the values it overlays.

use crate::PlaygroundApp;
use crate::command::Command;
use crate::i18n::Strings;
use crate::lesson::LessonContext;

impl PlaygroundApp {
    /// Embed mode: the lesson's view fills the frame, with what the link's embed options ask
    /// for: the strip below it, the key values over it, the full-screen button and the link
    /// to the full page in its corner.
    pub(crate) fn embed_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        let options = self.embed_options;
        let strip = options.strip && self.lessons[self.current].timeline().is_some();
        if strip {
            let frame = egui::Frame::side_top_panel(ui.style())
                .fill(ui.visuals().panel_fill)
                .inner_margin(egui::Margin::symmetric(8, 4));
            egui::Panel::bottom("embed_strip")
                .frame(frame)
                .resizable(false)
                .show(ui, |ui| {
                    ui.horizontal_wrapped(|ui| self.strip_ui(ui, s));
                });
        }
        self.central_ui(ui, cx);
        let picture = self.central_rect;
        if options.values {
            let lines = self.lessons[self.current].key_values(s);
            if !lines.is_empty() {
                let fill = ui.visuals().panel_fill.gamma_multiply(0.85);
                // Bottom left: the views' captions are top left, the corner's links bottom
                // right, and the aeroplane in the middle.
                egui::Area::new(egui::Id::unique("embed_values"))
                    .pivot(egui::Align2::LEFT_BOTTOM)
                    .fixed_pos(picture.left_bottom() + egui::vec2(8.0, -8.0))
                    .interactable(false)
                    .show(ui.ctx(), |ui| {
                        ui.set_max_width(picture.width() - 16.0);
                        egui::Frame::NONE
                            .fill(fill)
                            .corner_radius(4.0)
                            .inner_margin(egui::Margin::symmetric(8, 4))
                            .show(ui, |ui| {
                                // A small frame keeps most of its picture.
                                if picture.width() < 720.0 || picture.height() < 400.0 {
                                    ui.style_mut().override_text_style =
                                        Some(egui::TextStyle::Small);
                                }
                                for line in lines {
                                    ui.add(egui::Label::new(line).wrap());
                                }
                            });
                    });
            }
        }
        if self.motion_held && !self.is_playing() {
            egui::Area::new(egui::Id::unique("embed_motion_note"))
                .anchor(egui::Align2::CENTER_BOTTOM, [0.0, -30.0])
                .show(ui.ctx(), |ui| {
                    egui::Frame::popup(ui.style()).show(ui, |ui| {
                        ui.label(s.reduced_motion_paused);
                    });
                });
        }
        if !strip {
            egui::Area::new(egui::Id::unique("embed_corner"))
                .pivot(egui::Align2::RIGHT_BOTTOM)
                .fixed_pos(picture.right_bottom() + egui::vec2(-8.0, -6.0))
                .show(ui.ctx(), |ui| {
                    ui.horizontal(|ui| {
                        self.corner_ui(ui, s);
                    });
                });
        }
        self.notes_ui(ui.ctx(), s);
    }

    /// The embed's strip: play/pause, a step back and forward, and t.
    pub(crate) fn strip_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        let Some(timeline) = self.lessons[self.current].timeline() else {
            return;
        };
        let play = if timeline.playing { s.pause } else { s.play };
        if ui.button(play).clicked() {
            self.command(Command::TogglePlay);
        }
        if ui
            .button(s.step_back)
            .on_hover_text(s.step_back_hint)
            .clicked()
        {
            self.command(Command::Step(-1));
        }
        if ui
            .button(s.step_forward)
            .on_hover_text(s.step_forward_hint)
            .clicked()
        {
            self.command(Command::Step(1));
        }
        // The slider with its value and name (about 130 points) and the corner's links (as
        // wide as last frame) on the buttons' row; in a narrow frame, the links stay on the
        // buttons' row and the slider takes a row of its own, so nothing wraps under it.
        // (A wrapping row's available width is the whole row's: measure from the cursor.)
        let left = |ui: &egui::Ui| ui.max_rect().right() - ui.cursor().min.x;
        let one_row = left(ui) - self.corner_width >= 280.0;
        if !one_row {
            self.measured_corner_ui(ui, s);
            ui.end_row();
        }
        let label = self.lessons[self.current].timeline_label(s);
        let corner = if one_row { self.corner_width } else { 0.0 };
        if let Some(timeline) = self.lessons[self.current].timeline_mut() {
            ui.spacing_mut().slider_width = (left(ui) - 130.0 - corner).clamp(60.0, 480.0);
            let end = timeline.end;
            crate::num::add(
                ui,
                s,
                crate::num::slider(s, &mut timeline.t, 0.0..=end)
                    .text(label)
                    .max_decimals(2),
            );
        }
        if one_row {
            self.measured_corner_ui(ui, s);
        }
    }

    /// [`Self::corner_ui`], keeping its width for the next frame's strip.
    pub(crate) fn measured_corner_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        let width = self
            .corner_ui(ui, s)
            .map_or(0.0, |r| r.width() + ui.spacing().item_spacing.x);
        if (width - self.corner_width).abs() > 0.5 {
            self.corner_width = width;
            ui.ctx().request_repaint();
        }
    }

    /// The full-screen button and the link to the full page, where the embed shows them.
    /// Returns the rectangle they take, if any.
    pub(crate) fn corner_ui(
        &mut self,
        ui: &mut egui::Ui,
        s: &'static Strings,
    ) -> Option<egui::Rect> {
        let mut taken: Option<egui::Rect> = None;
        if self.embed_options.fullscreen
            && let Some(on) = self.fullscreen
        {
            let label = if on {
                s.fullscreen_exit
            } else {
                s.fullscreen_enter
            };
            let button = ui.button(label);
            if button.clicked() {
                self.fullscreen_request = true;
            }
            taken = Some(button.rect);
        }
        if self.open_full_link && self.embed_options.full_link {
            let full = self.share_url();
            let link = ui
                .add(egui::Hyperlink::from_label_and_url(s.open_full, full).open_in_new_tab(true));
            taken = Some(taken.map_or(link.rect, |r| r.union(link.rect)));
        }
        taken
    }
}
