//! The page's chrome around a lesson: the settings, the lesson list, the side panel or
//! phone sheet that holds the lesson's controls, the central views, reset and the link's
//! notes.

use egui::accesskit::Role;

use crate::command::Command;
use crate::i18n::{Lang, Strings};
use crate::lesson::LessonContext;
use crate::{Layout, PlaygroundApp};
use crate::{a11y, num};

impl PlaygroundApp {
    /// Language, help and text size: the page's settings, the same in every lesson.
    pub(crate) fn settings_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.language);
            egui::ComboBox::from_id_salt("language")
                .selected_text(self.lang.native_name())
                .show_ui(ui, |ui| {
                    for lang in Lang::ALL {
                        ui.selectable_value(&mut self.lang, lang, lang.native_name());
                    }
                })
                .response
                .labelled_by(label.id);
            if ui.button(s.help).clicked() {
                self.help_open = !self.help_open;
            }
            ui.checkbox(&mut self.large_text, s.large_text)
                .on_hover_text(s.large_text_hint);
        });
    }

    /// The list of lessons (or, in a lesson's own snapshot, its title alone).
    pub(crate) fn lesson_list_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        if self.lesson_list {
            let heading = ui.strong(s.lessons);
            a11y::heading(ui, &heading, 2);
            for (i, lesson) in self.lessons.iter().enumerate() {
                ui.selectable_value(&mut self.current, i, lesson.title(s));
            }
        } else {
            let title = ui.strong(self.lessons[self.current].title(s));
            a11y::heading(ui, &title, 2);
        }
    }

    /// The lesson's controls, Reset, Share and the GPU line: the side panel below the list,
    /// the sheet on a phone.
    pub(crate) fn controls_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        if self.motion_held {
            if self.is_playing() {
                self.motion_held = false;
            } else {
                ui.label(egui::RichText::new(s.reduced_motion_paused).strong());
            }
        }
        self.lessons[self.current].side_panel(ui, cx);
        ui.separator();
        self.reset_ui(ui, s);
        ui.separator();
        self.share_ui(ui, s);
        ui.separator();
        match &self.gpu.backend {
            Some(backend) => {
                ui.label(format!("{} {backend}", s.tag(s.backend)));
                if let Some(why) = self.backend_why_text() {
                    ui.small(why);
                }
                // WebGPU does not name its adapter to pages.
                if !self.gpu.adapter.is_empty() {
                    ui.small(&self.gpu.adapter);
                }
                let reduced = self.reduced_quality();
                let msaa = if reduced { 1 } else { self.gpu.msaa };
                ui.small(format!("{} {msaa}×", s.tag(s.msaa)));
                let verdict = self
                    .pace
                    .verdict()
                    .filter(|_| self.adaptive_quality && self.quality_choice.is_none());
                let value = match (reduced, verdict) {
                    (false, Some(v)) => s
                        .quality_full_fast
                        .replace("{ms}", &num::fixed(s, v.median_ms(), 0)),
                    (true, Some(v)) => s
                        .quality_reduced_slow
                        .replace("{ms}", &num::fixed(s, v.median_ms(), 0)),
                    (false, None) => s.quality_full.to_owned(),
                    (true, None) if self.gpu.software && self.quality_choice.is_none() => {
                        s.quality_reduced_software.to_owned()
                    }
                    (true, None) => s.quality_reduced.to_owned(),
                };
                ui.small(format!("{} {value}", s.tag(s.quality)));
                let mut chosen = reduced;
                if ui.checkbox(&mut chosen, s.quality_toggle).changed() {
                    self.quality_choice = Some(chosen);
                }
            }
            None => {
                ui.colored_label(ui.visuals().error_fg_color, s.no_gpu);
            }
        }
    }

    /// The lesson's picture in what is left of the window.
    pub(crate) fn central_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                self.central_rect = ui.max_rect();
                a11y::landmark(ui, Role::Main, None, self.central_rect);
                self.lessons[self.current].central(ui, cx);
            });
    }

    /// A phone held upright: a bar with the menu and the lesson's title, the picture, and the
    /// controls in a sheet below it that opens and closes.
    pub(crate) fn phone_ui(
        &mut self,
        ui: &mut egui::Ui,
        cx: &LessonContext<'_>,
        window: egui::Vec2,
    ) {
        let s = cx.s;
        let margin = egui::Margin::symmetric(8, 6);
        let bar = egui::Frame::side_top_panel(ui.style())
            .fill(egui::Color32::TRANSPARENT)
            .inner_margin(margin);
        egui::Panel::top("phone_bar").frame(bar).show(ui, |ui| {
            ui.horizontal(|ui| {
                ui.menu_button(s.menu, |ui| {
                    ui.set_max_width(window.x - 40.0);
                    self.settings_ui(ui, s);
                    ui.separator();
                    let before = self.current;
                    self.lesson_list_ui(ui, s);
                    if self.current != before {
                        ui.close();
                    }
                });
                let title = ui.add(
                    egui::Label::new(
                        egui::RichText::new(self.lessons[self.current].title(s)).strong(),
                    )
                    .wrap(),
                );
                a11y::heading(ui, &title, 2);
            });
        });
        let toggle = if self.sheet_open {
            s.controls_hide
        } else {
            s.controls_show
        };
        let open_height = (window.y * Layout::SHEET_SHARE).round();
        let sheet = egui::Panel::bottom("controls_sheet")
            .frame(bar)
            .resizable(false);
        let sheet = if self.sheet_open {
            sheet.exact_size(open_height)
        } else {
            sheet
        };
        let panel = sheet.show(ui, |ui| {
            a11y::landmark(ui, Role::Region, Some(s.controls_region), ui.max_rect());
            let full = egui::Button::new(toggle).min_size(egui::vec2(ui.available_width(), 0.0));
            let response = ui.add(full);
            if response.clicked() {
                self.sheet_open = !self.sheet_open;
            }
            if self.sheet_open {
                // Each lesson's controls start at the top, its introduction first.
                let mut area = egui::ScrollArea::vertical();
                if self.sheet_lesson != Some(self.current) {
                    self.sheet_lesson = Some(self.current);
                    area = area.vertical_scroll_offset(0.0);
                }
                area.show(ui, |ui| {
                    self.controls_ui(ui, cx);
                });
            }
        });
        self.panel_rect = panel.response.rect;
        self.central_ui(ui, cx);
    }

    /// Reset (R: the opened link, else the defaults) and the lesson's defaults.
    ///
    /// The same two buttons whether or not a link opened the lesson, so a link's reader sees
    /// the author's picture.
    pub(crate) fn reset_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        ui.horizontal_wrapped(|ui| {
            if ui.button(s.reset).on_hover_text(s.help_reset).clicked() {
                self.command(Command::Reset);
            }
            if ui.button(s.reset_defaults).clicked() {
                self.reset_to_defaults();
            }
        });
    }

    /// The notice listing what a link could not read.
    pub(crate) fn notes_ui(&mut self, ctx: &egui::Context, s: &'static Strings) {
        if self.link_notes.is_empty() {
            return;
        }
        let mut close = false;
        // No title bar (egui cuts a title wider than the window's content: the title is the
        // first line instead, wrapping), and at the bottom right, clear of the side panel, of
        // the views' captions (top left of each view) and of the embed's link below it.
        egui::Window::new(s.link_notes_title)
            .id(egui::Id::unique("link_notes"))
            .title_bar(false)
            .anchor(egui::Align2::RIGHT_BOTTOM, [-12.0, -32.0])
            .max_width(420.0_f32.min(ctx.content_rect().width() - 40.0))
            .collapsible(false)
            .resizable(false)
            .show(ctx, |ui| {
                ui.strong(s.link_notes_title);
                // At most a handful: a garbled link must not fill the screen.
                for note in self.link_notes.iter().take(6) {
                    ui.label(note.text(s));
                }
                if self.link_notes.len() > 6 {
                    ui.label(format!("(+{})", self.link_notes.len() - 6));
                }
                ui.label(s.link_notes_rest);
                if ui.button(s.dismiss).clicked() {
                    close = true;
                }
            });
        if close {
            self.close_link_notes();
        }
    }
}
