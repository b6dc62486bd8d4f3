//! Sharing the current state: its link, its embed code, and on the page a picture or a
//! recording of the view.

use crate::PlaygroundApp;
use crate::i18n::Strings;

/// A file the platform layer should save for the user (the page downloads it).
pub enum Export {
    /// The 3D view as it is on screen.
    Png(egui::ColorImage),
    /// The animation, recorded for this many seconds from the screen.
    Video {
        /// Length of the recording, seconds.
        seconds: f32,
    },
}

pub(crate) type ScreenshotSlot =
    std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>;

/// The part of a screenshot inside `rect` (points), clamped to the image.
pub(crate) fn crop(
    image: &egui::ColorImage,
    rect: egui::Rect,
    pixels_per_point: f32,
) -> egui::ColorImage {
    let full = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(image.size[0] as f32, image.size[1] as f32) / pixels_per_point,
    );
    let rect = rect.intersect(full);
    if rect.is_positive() {
        image.region(&rect, Some(pixels_per_point))
    } else {
        image.clone()
    }
}

impl PlaygroundApp {
    /// The full share link of the current state.
    #[must_use]
    pub fn share_url(&mut self) -> String {
        let fragment = self.link();
        format!("{}#{fragment}", self.page_url)
    }

    /// The `<iframe>` code that shows the current state in a slide.
    #[must_use]
    pub fn embed_code(&mut self) -> String {
        let fragment = self.link();
        // Named after the lesson: a deck's frames need names a screen reader can tell apart.
        let title = self
            .page_title()
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;");
        format!(
            "<iframe src=\"{}?embed#{fragment}\" width=\"960\" height=\"540\" style=\"border:0\" allow=\"fullscreen\" title=\"{title}\"></iframe>",
            self.page_url
        )
    }
}

impl PlaygroundApp {
    /// Copy link, copy embed code, and on the page a PNG of the view or a `WebM` recording.
    pub(crate) fn share_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        let heading = ui.strong(s.share);
        crate::a11y::heading(ui, &heading, 3);
        ui.small(s.share_hint);
        let now = ui.input(|i| i.time);
        ui.horizontal_wrapped(|ui| {
            if ui.button(s.copy_link).clicked() {
                let url = self.share_url();
                ui.ctx().copy_text(url);
                self.copied_at = Some(now);
            }
            if ui.button(s.copy_embed).clicked() {
                let code = self.embed_code();
                ui.ctx().copy_text(code);
                self.copied_at = Some(now);
                self.show_embed_code = true;
            }
        });
        if let Some(at) = self.copied_at {
            if now - at < 2.0 {
                ui.small(s.copied);
                ui.ctx()
                    .request_repaint_after(std::time::Duration::from_millis(500));
            } else {
                self.copied_at = None;
            }
        }
        if self.export_supported {
            ui.horizontal_wrapped(|ui| {
                if ui.button(s.save_png).clicked() {
                    let slot = self.screenshot.clone();
                    let ctx = ui.ctx().clone();
                    ui.ctx().request_screenshot(move |image| {
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(image);
                        }
                        ctx.request_repaint();
                    });
                }
                if ui.button(s.record_video).clicked() {
                    self.lessons[self.current].set_playing(true);
                    self.export = Some(Export::Video { seconds: 4.0 });
                    self.recording_since = Some(now);
                }
            });
            if let Some(at) = self.recording_since {
                if now - at < 4.5 {
                    ui.small(s.recording);
                    ui.ctx()
                        .request_repaint_after(std::time::Duration::from_millis(250));
                } else {
                    self.recording_since = None;
                }
            }
        }
        if self.show_embed_code {
            ui.small(s.embed_options);
            let options = &mut self.embed_options;
            for (value, text) in [
                (&mut options.full_link, s.embed_full_link),
                (&mut options.fullscreen, s.embed_fullscreen),
                (&mut options.locked, s.embed_lock),
                (&mut options.strip, s.embed_strip),
                (&mut options.values, s.embed_values),
            ] {
                ui.checkbox(value, text);
            }
            let label = ui.small(s.embed_code);
            let mut code = self.embed_code();
            ui.add(
                egui::TextEdit::multiline(&mut code)
                    .font(egui::TextStyle::Monospace)
                    .desired_rows(3)
                    .desired_width(f32::INFINITY),
            )
            .labelled_by(label.id);
        }
    }
}
