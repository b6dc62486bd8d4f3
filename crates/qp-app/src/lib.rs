//! Quaternion Playground: the egui app.
//!
//! The app owns the lessons and the shared chrome (lesson list, language, backend,
//! help). It runs unchanged as a native window (`main.rs`), in the browser (the
//! `qp-web` crate) and inside kittest for snapshot tests.

pub mod a11y;
mod app_api;
mod chrome;
pub mod command;
pub mod course;
mod embed;
pub mod gizmo;
mod gpu;
pub mod i18n;
pub mod layout;
pub mod lesson;
pub mod lessons;
pub mod link;
pub mod num;
pub mod pace;
pub mod plot;
pub mod scorm;
mod share;
mod shortcuts;
pub mod snippets;
pub mod style;
pub mod timeline;
pub mod touch;
pub mod viewport;

pub use gpu::{BackendWhy, GpuInfo, is_software_adapter};
pub use share::Export;
pub use style::setup_context;

use command::Command;
use egui::accesskit::Role;
use i18n::Lang;
pub use layout::Layout;
use lesson::{Lesson, LessonContext};
use share::{ScreenshotSlot, crop};
use shortcuts::shortcuts;

/// The reader's arrangement of the page, outside the lesson's state and the link.
#[allow(
    clippy::struct_excessive_bools,
    reason = "independent switches of the chrome"
)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ViewSettings {
    /// The phone's controls sheet is open.
    pub sheet_open: bool,
    /// The compact layout's side panel is folded away.
    pub panel_folded: bool,
    /// The help window is open.
    pub help_open: bool,
    /// The share section shows the embed code.
    pub show_embed_code: bool,
    /// The screen is a touch screen.
    pub touch: bool,
}

/// The whole app state.
#[allow(
    clippy::struct_excessive_bools,
    reason = "independent switches of the chrome"
)]
pub struct PlaygroundApp {
    lang: Lang,
    /// The lesson on screen and whether it played, last frame (to say when that changes).
    lesson_playing: Option<(usize, bool)>,
    lessons: Vec<Box<dyn Lesson>>,
    current: usize,
    gpu: GpuInfo,
    help_open: bool,
    /// Each lesson's default link fields, to write only what changed.
    defaults: Vec<link::Collector>,
    /// Embed mode (`?embed`): the viewport alone, for slides.
    embed: bool,
    /// The page's address without query or fragment, for "copy link" and the iframe code.
    page_url: String,
    /// What the last link could not read, until the user closes the notice.
    link_notes: Vec<link::Note>,
    /// Whether the embed code is shown in the share section.
    show_embed_code: bool,
    /// When something was last copied (seconds of egui time), for the "copied" note.
    copied_at: Option<f64>,
    /// Whether the last frame's lesson was animating.
    moving: bool,
    /// Whether the platform can save files (the page can; kittest and native cannot).
    export_supported: bool,
    /// Filled by the screenshot callback, emptied into `export`.
    screenshot: ScreenshotSlot,
    /// A file waiting for the platform layer.
    export: Option<Export>,
    /// Where the central view was drawn last frame (points), to crop screenshots.
    central_rect: egui::Rect,
    /// When a recording started (seconds of egui time).
    recording_since: Option<f64>,
    /// The lesson a link opened and that link's fragment: what Reset returns to.
    opened: Option<(usize, String)>,
    /// Whether the embed shows its "open in the full playground" link (not in rendered files).
    open_full_link: bool,
    /// The embed's corner links' width last frame (points), which the strip leaves them.
    corner_width: f32,
    /// How an embed shows the lesson (from the link).
    embed_options: link::EmbedOptions,
    /// Whether the platform is full screen (`None`: it cannot be, e.g. a frame without
    /// `allow="fullscreen"`).
    fullscreen: Option<bool>,
    /// The reader pressed the full-screen button (for the platform layer).
    fullscreen_request: bool,
    /// Every text larger, for projection (link flag `big=1`).
    large_text: bool,
    /// Lower the 3D views' quality on a software adapter (the page and the native app; the
    /// tests draw at full quality unless they ask).
    adaptive_quality: bool,
    /// The reader's (or the link's `fast`) choice of quality: `Some(true)` reduced,
    /// `Some(false)` full, `None` as the adapter suggests.
    quality_choice: Option<bool>,
    /// The link's choice of graphics interface (`gpu`), kept in the links the page writes.
    gpu_choice: Option<link::GpuApi>,
    /// The time between animated frames, which overrules the adapter's name (see [`pace`]).
    pace: pace::Pace,
    /// The host (eframe) clears the window to [`PlaygroundApp::clear_color`] before each frame,
    /// so the window's background needs no fill of its own.
    host_clears: bool,
    /// The 3D pictures are drawn (left out for the benchmarks' floor, the page's `?no3d`).
    draw_scenes: bool,
    /// The text size and touch sizes last given to egui's style (`None`: not yet).
    text_style_applied: Option<(bool, bool, bool)>,
    /// Whether the side panel lists the lessons (a lesson's own snapshot leaves the list out).
    lesson_list: bool,
    /// How the window was divided last frame.
    layout: Layout,
    /// Where the side panel or the phone's controls sheet was drawn last frame (points).
    panel_rect: egui::Rect,
    /// Whether the phone's controls sheet is open.
    sheet_open: bool,
    /// Whether the compact layout's side panel is folded away.
    panel_folded: bool,
    /// Whether the screen is a touch screen (the platform says; a first touch says too).
    touch: bool,
    /// Whether the reader's system asks for reduced motion (`prefers-reduced-motion`).
    reduced_motion: bool,
    /// `prefers-contrast: more` (see [`Self::set_more_contrast`]).
    more_contrast: bool,
    /// Whether a playing link was held paused for reduced motion, until the reader plays it.
    motion_held: bool,
    /// The window and the focused widget last frame: when either changes (an on-screen
    /// keyboard opens, a field is tapped), the focused field is scrolled into view.
    last_screen: egui::Rect,
    last_focus: Option<egui::Id>,
    /// The lesson whose controls the phone's sheet showed last (another one starts at the top).
    sheet_lesson: Option<usize>,
    /// Whether the window changed size last frame with a field focused.
    scroll_after_resize: bool,
}

impl PlaygroundApp {
    /// A new app in `lang`, drawing with the GPU described by `gpu`.
    #[must_use]
    pub fn new(lang: Lang, gpu: GpuInfo) -> Self {
        let mut lessons = lessons::registry();
        // The list follows the lecture, but the page opens on its heart: rotation by Q.
        let current = lessons.iter().position(|l| l.id() == "rotate").unwrap_or(0);
        let defaults = lessons
            .iter_mut()
            .map(|l| {
                let mut c = link::Collector::default();
                l.visit_link(&mut c);
                c
            })
            .collect();
        Self {
            lang,
            lesson_playing: None,
            lessons,
            current,
            gpu,
            help_open: false,
            defaults,
            embed: false,
            page_url: "http://127.0.0.1:8080/".to_owned(),
            link_notes: Vec::new(),
            show_embed_code: false,
            copied_at: None,
            moving: false,
            export_supported: false,
            screenshot: ScreenshotSlot::default(),
            export: None,
            central_rect: egui::Rect::NOTHING,
            recording_since: None,
            opened: None,
            open_full_link: true,
            corner_width: 0.0,
            embed_options: link::EmbedOptions::default(),
            fullscreen: None,
            fullscreen_request: false,
            large_text: false,
            adaptive_quality: false,
            quality_choice: None,
            gpu_choice: None,
            pace: pace::Pace::default(),
            host_clears: false,
            draw_scenes: true,
            text_style_applied: None,
            lesson_list: true,
            layout: Layout::Desktop,
            panel_rect: egui::Rect::NOTHING,
            sheet_open: true,
            panel_folded: false,
            touch: false,
            reduced_motion: false,
            more_contrast: false,
            motion_held: false,
            last_screen: egui::Rect::NOTHING,
            last_focus: None,
            sheet_lesson: None,
            scroll_after_resize: false,
        }
    }

    /// Draws one frame of the whole app into `ui`.
    pub fn ui(&mut self, ui: &mut egui::Ui) {
        self.frame_ui(ui);
        a11y::focus_ring(ui.ctx());
        // Said when the lesson on screen starts or stops playing (not on a switch of lesson).
        let playing = self.timeline().is_some_and(|t| t.playing);
        if let Some((lesson, was)) = self.lesson_playing.replace((self.current, playing))
            && lesson == self.current
            && was != playing
        {
            let s = self.lang.strings();
            a11y::announce(ui.ctx(), if playing { s.now_playing } else { s.now_paused });
        }
    }

    fn frame_ui(&mut self, ui: &mut egui::Ui) {
        let s = self.lang.strings();
        viewport::set_reduced(ui.ctx(), self.reduced_quality());
        viewport::set_scenes_drawn(ui.ctx(), self.draw_scenes);
        let mut keys = shortcuts(ui.ctx());
        // A locked embed shows what was prepared: only Space (play, pause) still acts.
        let locked = self.embed && self.embed_options.locked;
        if locked {
            keys = shortcuts::Shortcuts {
                toggle_play: keys.toggle_play,
                ..shortcuts::Shortcuts::default()
            };
        }
        viewport::set_locked(ui.ctx(), locked);
        touch::begin_frame(ui.ctx());
        for (presses, command) in [
            (keys.reset, Command::Reset),
            (keys.toggle_play, Command::TogglePlay),
            (keys.step_forward, Command::Step(1)),
            (keys.step_back, Command::Step(-1)),
        ] {
            for _ in 0..presses {
                self.command(command);
            }
        }
        self.touch |= ui.input(egui::InputState::has_touch_screen);
        let text_style = (self.large_text, self.touch, self.more_contrast);
        if self.text_style_applied != Some(text_style) {
            style::set_text_style(ui.ctx(), self.large_text, self.touch, self.more_contrast);
            self.text_style_applied = Some(text_style);
            ui.ctx().request_repaint();
        }
        let screen = ui.ctx().content_rect();
        let focus = ui.ctx().memory(egui::Memory::focused);
        // A phone's keyboard takes the lower half of the screen: when it opens (the window
        // shrinks) or another field takes the focus, the focused field brings itself into
        // what is left of its own scroll area (see `keep_focused_in_view`).
        if screen != self.last_screen && focus.is_some() {
            self.scroll_after_resize = true;
            ui.ctx().request_repaint();
        }
        let scroll_focused = focus.is_some()
            && (focus != self.last_focus || std::mem::take(&mut self.scroll_after_resize));
        set_keep_focused_in_view(ui.ctx(), scroll_focused);
        (self.last_screen, self.last_focus) = (screen, focus);
        // Clamp dt: after a background tab or a breakpoint, jump at most one frame's worth.
        let dt = ui.input(|i| i.stable_dt).min(0.1);
        let cx = LessonContext {
            s,
            has_renderer: self.gpu.backend.is_some(),
            dt,
            keys,
            phone: !self.embed && Layout::for_window(ui.max_rect().size()) == Layout::Phone,
            _marker: std::marker::PhantomData,
        };
        let moving = self.lessons[self.current].tick(&cx);
        self.moving = moving;
        if self.adaptive_quality && self.quality_choice.is_none() {
            let time = ui.input(|i| i.time);
            let animating = moving && self.draw_scenes && cx.has_renderer;
            if self
                .pace
                .frame(time, animating, self.gpu.software)
                .is_some()
            {
                ui.ctx().request_repaint();
            }
        }
        let shot = self.screenshot.lock().ok().and_then(|mut s| s.take());
        if let Some(image) = shot {
            self.export = Some(Export::Png(crop(
                &image,
                self.central_rect,
                ui.ctx().pixels_per_point(),
            )));
        }
        // The window's background in one flat fill, unless the host's clear already drew
        // it; panels draw no fill of their own.
        if !(self.host_clears && self.clear_color(ui.visuals()).is_some()) {
            ui.painter().add(viewport::background(
                ui.max_rect(),
                ui.visuals().panel_fill,
                cx.has_renderer,
            ));
        }
        if self.embed {
            self.embed_ui(ui, &cx);
            self.open_requested_lesson(ui.ctx());
            if moving {
                ui.ctx().request_repaint();
            }
            return;
        }

        let window = ui.max_rect().size();
        self.layout = Layout::for_window(window);
        match self.layout {
            Layout::Phone => self.phone_ui(ui, &cx, window),
            Layout::Compact if self.panel_folded => {
                self.panel_rect = egui::Rect::NOTHING;
                self.central_ui(ui, &cx);
                let label = s.panel_show;
                egui::Area::new(egui::Id::unique("unfold_panel"))
                    .anchor(egui::Align2::LEFT_BOTTOM, [8.0, -8.0])
                    .show(ui.ctx(), |ui| {
                        if ui.button(label).clicked() {
                            self.panel_folded = false;
                        }
                    });
            }
            layout => {
                let width = layout.side_panel_width(window.x);
                let panel = egui::Panel::left("side_panel")
                    .frame(egui::Frame::side_top_panel(ui.style()).fill(egui::Color32::TRANSPARENT))
                    .exact_size(width)
                    .resizable(false)
                    .show(ui, |ui| {
                        let rect = ui.max_rect();
                        a11y::landmark(ui, Role::Region, Some(s.controls_region), rect);
                        egui::ScrollArea::vertical().show(ui, |ui| {
                            let title = ui.heading(s.app_title);
                            a11y::heading(ui, &title, 1);
                            if layout == Layout::Compact && ui.button(s.panel_hide).clicked() {
                                self.panel_folded = true;
                            }
                            self.settings_ui(ui, s);
                            ui.separator();
                            if layout == Layout::Compact && self.lesson_list {
                                // Folded, so that a short screen shows the lesson's controls; the title wraps
                                // below (a header does not).
                                egui::CollapsingHeader::new(s.lessons)
                                    .id_salt("compact_lessons")
                                    .default_open(false)
                                    .show(ui, |ui| self.lesson_list_ui(ui, s));
                                let title = ui.strong(self.lessons[self.current].title(s));
                                a11y::heading(ui, &title, 2);
                            } else {
                                self.lesson_list_ui(ui, s);
                                if self.lesson_list {
                                    a11y::unseen_heading(
                                        ui,
                                        self.lessons[self.current].title(s),
                                        2,
                                    );
                                }
                            }
                            ui.separator();
                            self.controls_ui(ui, &cx);
                        });
                    });
                self.panel_rect = panel.response.rect;
                self.central_ui(ui, &cx);
            }
        }
        self.notes_ui(ui.ctx(), s);
        if self.help_open {
            let mut open = true;
            egui::Window::new(s.help_title)
                .open(&mut open)
                .collapsible(false)
                .resizable(false)
                .show(ui.ctx(), |ui| {
                    for line in [
                        s.help_space,
                        s.help_arrows,
                        s.help_reset,
                        s.help_drag,
                        s.help_wheel,
                        s.help_double_click,
                        s.view_keys,
                        s.help_touch,
                    ] {
                        ui.label(line);
                    }
                });
            self.help_open = open;
        }
        self.open_requested_lesson(ui.ctx());
        // Reactive mode: repaint continuously only while something moves.
        if moving {
            ui.ctx().request_repaint();
        }
    }

    /// Opens the lesson a lesson asked for: here, or from an embed in a new tab of the full
    /// page (the embed keeps what its slide shows).
    fn open_requested_lesson(&mut self, ctx: &egui::Context) {
        let Some(title) = lesson::take_open_lesson(ctx) else {
            return;
        };
        let Some(id) = self
            .lessons
            .iter()
            .find(|l| l.title(self.lang.strings()) == title)
            .map(|l| l.id())
        else {
            return;
        };
        if self.embed {
            let url = format!("{}#{}", self.page_url, link::lesson_fragment(id, self.lang));
            ctx.open_url(egui::OpenUrl::new_tab(url));
        } else if self.select_lesson(id) {
            ctx.request_repaint();
        }
    }
}

impl eframe::App for PlaygroundApp {
    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        PlaygroundApp::ui(self, ui);
    }

    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        PlaygroundApp::clear_color(self, visuals).unwrap_or_else(|| {
            egui::Color32::from_rgba_unmultiplied(12, 12, 12, 180).to_normalized_gamma_f32()
        })
    }
}

/// Builds the app from eframe's creation context (native and web).
#[must_use]
pub fn create(cc: &eframe::CreationContext<'_>, lang: Lang) -> PlaygroundApp {
    setup_context(&cc.egui_ctx);
    let gpu = cc
        .wgpu_render_state
        .as_ref()
        .map(GpuInfo::install)
        .unwrap_or_default();
    let mut app = PlaygroundApp::new(lang, gpu);
    app.set_adaptive_quality(true);
    app.set_host_clears(true);
    app
}

fn keep_focused_in_view_id() -> egui::Id {
    egui::Id::unique("qp_keep_focused_in_view")
}

/// Asks the focused field to bring itself into view this frame (or not).
fn set_keep_focused_in_view(ctx: &egui::Context, on: bool) {
    ctx.data_mut(|d| d.insert_temp(keep_focused_in_view_id(), on));
}

/// Called by every text field after it is added: when the page asked for it this frame and
/// the field has the focus, it scrolls the scroll area that holds it (egui gives a request
/// to the innermost one around the asking widget) just enough that it is inside; a field
/// already in view moves nothing.
pub(crate) fn keep_focused_in_view(ui: &egui::Ui, response: &egui::Response) {
    let asked = ui.data(|d| d.get_temp::<bool>(keep_focused_in_view_id()));
    if asked == Some(true) && response.has_focus() {
        set_keep_focused_in_view(ui.ctx(), false);
        ui.scroll_to_rect_animation(response.rect, None, egui::style::ScrollAnimation::none());
    }
}
