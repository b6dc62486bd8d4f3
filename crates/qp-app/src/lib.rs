//! Quaternion Playground: the egui app.
//!
//! The app owns the lessons and the shared chrome (lesson list, language, backend,
//! help). It runs unchanged as a native window (`main.rs`), in the browser (the
//! `qp-web` crate) and inside kittest for snapshot tests.

pub mod a11y;
pub mod command;
pub mod gizmo;
pub mod i18n;
pub mod layout;
pub mod lesson;
pub mod lessons;
pub mod link;
pub mod num;
pub mod pace;
pub mod plot;
mod share;
mod shortcuts;
pub mod snippets;
pub mod style;
pub mod timeline;
pub mod touch;
pub mod viewport;

pub use share::Export;
pub use style::setup_context;

use command::Command;
use egui::accesskit::Role;
use i18n::{Lang, Strings};
pub use layout::Layout;
use lesson::{Lesson, LessonContext};
use share::{ScreenshotSlot, crop};
use shortcuts::shortcuts;

/// What the app knows about the GPU it draws with.
#[derive(Clone, Debug, Default)]
pub struct GpuInfo {
    /// The wgpu backend, e.g. "Vulkan", "WebGPU" or "WebGL2"; `None` when there is no GPU renderer.
    pub backend: Option<String>,
    /// The adapter's name, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
    pub adapter: String,
    /// MSAA sample count of the 3D viewport at full quality.
    pub msaa: u32,
    /// The adapter draws in software (a CPU device, `SwiftShader`, llvmpipe…): the app
    /// lowers the 3D views' quality unless told otherwise.
    pub software: bool,
    /// The window's target stores gamma-encoded colours (not an sRGB format), so a clear
    /// colour in egui's colour space is drawn as is.
    pub gamma_target: bool,
    /// Why the page draws with this backend, when it did not simply take the browser's
    /// first (the side panel says it under the backend).
    pub why: Option<BackendWhy>,
}

/// Why the page draws with the backend it has.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum BackendWhy {
    /// The link's `gpu` asked for it.
    Chosen(link::GpuApi),
    /// WebGL2, chosen by the page in Safari's engine.
    WebKit,
    /// WebGL2, after WebGPU failed at start in the way the text says.
    FellBack(String),
}

/// Whether an adapter draws in software, from what it says of itself.
#[must_use]
pub fn is_software_adapter(info: &wgpu::AdapterInfo) -> bool {
    let name = info.name.to_lowercase();
    info.device_type == wgpu::DeviceType::Cpu
        || [
            "swiftshader",
            "llvmpipe",
            "lavapipe",
            "softpipe",
            "basic render",
        ]
        .iter()
        .any(|s| name.contains(s))
}

impl GpuInfo {
    /// Installs the 3D renderer into `render_state` and describes it.
    #[must_use]
    pub fn install(render_state: &egui_wgpu::RenderState) -> Self {
        viewport::install_renderer(render_state);
        let info = render_state.adapter.get_info();
        let backend = match info.backend {
            wgpu::Backend::BrowserWebGpu => "WebGPU".to_owned(),
            wgpu::Backend::Gl if cfg!(target_arch = "wasm32") => "WebGL2".to_owned(),
            wgpu::Backend::Gl => "OpenGL".to_owned(),
            other => format!("{other:?}"),
        };
        let msaa = render_state
            .renderer
            .read()
            .callback_resources
            .get::<qp_render::ViewportRenderer>()
            .map_or(1, qp_render::ViewportRenderer::sample_count);
        Self {
            backend: Some(backend),
            software: is_software_adapter(&info),
            adapter: info.name,
            msaa,
            gamma_target: !render_state.target_format.is_srgb(),
            why: None,
        }
    }
}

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

    /// Embed mode: the lesson's view alone, with a link to the full page.
    pub fn set_embed(&mut self, embed: bool) {
        self.embed = embed;
    }

    /// Whether the side panel lists the lessons (on by default). Without it the panel shows
    /// the current lesson's controls only: what a picture of one lesson needs, and no more.
    pub fn set_lesson_list(&mut self, shown: bool) {
        self.lesson_list = shown;
    }

    /// Whether the embed shows its link to the full page (frames rendered to a file leave it out).
    pub fn set_open_full_link(&mut self, shown: bool) {
        self.open_full_link = shown;
    }

    /// How an embed shows the lesson (a link's `full`, `fs`, `lock`, `strip`, `vals`).
    #[must_use]
    pub fn embed_options(&self) -> link::EmbedOptions {
        self.embed_options
    }

    /// Sets how an embed shows the lesson (the share section's options do too).
    pub fn set_embed_options(&mut self, options: link::EmbedOptions) {
        self.embed_options = options;
    }

    /// Whether the platform is full screen now; `None` where it cannot go full screen
    /// (then the embed shows no full-screen button).
    pub fn set_fullscreen(&mut self, state: Option<bool>) {
        self.fullscreen = state;
    }

    /// Whether the reader pressed the full-screen button since the last call (taken once).
    pub fn take_fullscreen_request(&mut self) -> bool {
        std::mem::take(&mut self.fullscreen_request)
    }

    /// Whether the screen is a touch screen: larger text and finger-sized controls.
    pub fn set_touch_screen(&mut self, touch: bool) {
        self.touch = touch;
    }

    /// Whether the reader's system asks for reduced motion: a link that plays opens paused,
    /// with a note, until the reader presses Play.
    pub fn set_reduced_motion(&mut self, reduced: bool) {
        self.reduced_motion = reduced;
    }

    /// The reader asks for more contrast (the browser's `prefers-contrast: more`): white
    /// text and outlined controls.
    pub fn set_more_contrast(&mut self, more: bool) {
        self.more_contrast = more;
    }

    /// How the window was divided in the last frame.
    #[must_use]
    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// Where the side panel (or the phone's controls sheet) and the picture were drawn in the
    /// last frame, in points.
    #[must_use]
    pub fn regions(&self) -> (egui::Rect, egui::Rect) {
        (self.panel_rect, self.central_rect)
    }

    /// How the reader has arranged the page, which a link does not carry.
    #[must_use]
    pub fn view_settings(&self) -> ViewSettings {
        ViewSettings {
            sheet_open: self.sheet_open,
            panel_folded: self.panel_folded,
            help_open: self.help_open,
            show_embed_code: self.show_embed_code,
            touch: self.touch,
        }
    }

    /// Arranges the page as another reader had it (a test compares two pages so arranged).
    pub fn set_view_settings(&mut self, v: ViewSettings) {
        self.sheet_open = v.sheet_open;
        self.panel_folded = v.panel_folded;
        self.help_open = v.help_open;
        self.show_embed_code = v.show_embed_code;
        self.touch = v.touch;
    }

    /// Opens or closes the phone's controls sheet.
    pub fn set_sheet_open(&mut self, open: bool) {
        self.sheet_open = open;
    }

    /// Whether the app is in embed mode.
    #[must_use]
    pub fn embed(&self) -> bool {
        self.embed
    }

    /// The page's address (without query or fragment) that links are built on.
    pub fn set_page_url(&mut self, url: &str) {
        url.clone_into(&mut self.page_url);
    }

    /// The id of the lesson shown.
    #[must_use]
    pub fn current_lesson(&self) -> &'static str {
        self.lessons[self.current].id()
    }

    /// The few values the current lesson shows (an embed's `vals=1`), one line each: for
    /// tests and host pages that read them.
    #[must_use]
    pub fn key_value_lines(&self) -> Vec<String> {
        let s = self.lang.strings();
        self.lessons[self.current]
            .key_values(s)
            .iter()
            .map(|line| line.text().to_owned())
            .collect()
    }

    /// Draws the 3D pictures of the views, or leaves them out (their labels and the rest of
    /// the page stay): the floor of the page's frame-rate benchmarks.
    pub fn set_draw_scenes(&mut self, on: bool) {
        self.draw_scenes = on;
    }

    /// Says whether the host clears the window to [`Self::clear_color`] before each frame
    /// (eframe does; a test harness clears to transparent), which spares the window's
    /// background fill: on a software rasteriser a window-sized fill is a cost of its own.
    pub fn set_host_clears(&mut self, on: bool) {
        self.host_clears = on;
    }

    /// The colour the host should clear the window to: the panels' background, when the
    /// window's target takes it as is (gamma-encoded); else eframe's default.
    #[must_use]
    pub fn clear_color(&self, visuals: &egui::Visuals) -> Option<[f32; 4]> {
        (self.gpu.gamma_target && self.gpu.backend.is_some())
            .then(|| visuals.panel_fill.to_normalized_gamma_f32())
    }

    /// Chooses the 3D views' quality by itself: reduced when the adapter draws in software
    /// (see [`GpuInfo`]), then as the animated frames' pace says (see [`pace`]).
    pub fn set_adaptive_quality(&mut self, on: bool) {
        self.adaptive_quality = on;
    }

    /// Whether the 3D views are drawn with reduced quality (no MSAA, half resolution, coarse meshes).
    #[must_use]
    pub fn reduced_quality(&self) -> bool {
        self.quality_choice.unwrap_or_else(|| {
            self.adaptive_quality
                && self
                    .pace
                    .verdict()
                    .map_or(self.gpu.software, pace::Verdict::reduced)
        })
    }

    /// The share-link fragment of the current state (without `#`); see [`link`].
    #[must_use]
    pub fn link(&mut self) -> String {
        let lesson = &mut self.lessons[self.current];
        let mut state = link::Collector::default();
        lesson.visit_link(&mut state);
        let envelope = link::Envelope {
            lesson: lesson.id(),
            lang: self.lang,
            large_text: self.large_text,
            embed: self.embed_options,
            reduced_quality: self.quality_choice,
            gpu: self.gpu_choice,
        };
        link::write(&envelope, &self.defaults[self.current], &state)
    }

    /// Restores the state a link fragment describes; returns what could not be read.
    ///
    /// The lesson named by the link starts from its defaults, then takes every valid value
    /// from the link; other lessons keep their state. An empty fragment changes nothing.
    pub fn apply_link(&mut self, fragment: &str) -> &[link::Note] {
        let mut reader = link::Reader::parse(fragment);
        if !reader.is_empty() {
            let envelope = reader.take_envelope(|id| self.lessons.iter().any(|l| l.id() == id));
            if let Some(large) = envelope.large_text {
                self.large_text = large;
            }
            if let Some(choice) = envelope.reduced_quality {
                self.quality_choice = choice;
            }
            if let Some(choice) = envelope.gpu {
                self.gpu_choice = choice;
            }
            if let Some(lang) = envelope.lang {
                self.lang = lang;
            }
            reader.take_embed_options(&mut self.embed_options);
            let target = match envelope.lesson {
                link::LinkLesson::Unnamed => Some(self.current),
                link::LinkLesson::Named(id) => self.lessons.iter().position(|l| l.id() == id),
                link::LinkLesson::Unknown => None,
            };
            if let Some(i) = target {
                self.opened = Some((i, fragment.to_owned()));
                self.current = i;
                let id = self.lessons[i].id();
                if let Some(fresh) = lessons::registry().into_iter().find(|l| l.id() == id) {
                    self.lessons[i] = fresh;
                }
                self.lessons[i].visit_link(&mut reader);
                reader.finish();
                if self.reduced_motion && self.lessons[i].timeline().is_some_and(|t| t.playing) {
                    self.lessons[i].set_playing(false);
                    self.motion_held = true;
                }
            }
        }
        self.link_notes = reader.notes;
        &self.link_notes
    }

    /// Visits the current lesson's link state (tests use it to randomise and compare states).
    pub fn visit_current(&mut self, v: &mut dyn link::Visitor) {
        self.lessons[self.current].visit_link(v);
    }

    /// What the last link could not read (empty once the user closed the notice).
    #[must_use]
    pub fn link_notes(&self) -> &[link::Note] {
        &self.link_notes
    }

    /// Closes the notice of what the last link could not read (its OK button).
    pub fn close_link_notes(&mut self) {
        self.link_notes.clear();
    }

    /// Obeys a command from the keyboard or the host page (play, pause, seek, step, reset).
    ///
    /// Reset returns to the link the current lesson was opened with (what a slide shows),
    /// or to the lesson's defaults when no link opened it; see [`Self::reset_to_defaults`].
    pub fn command(&mut self, command: Command) {
        if command != Command::Reset {
            self.lessons[self.current].command(command);
            return;
        }
        match self.opened.clone() {
            Some((i, fragment)) if i == self.current => {
                // The notice of a bad link was read once; language and text size are the reader's.
                let (notes, lang, large) = (
                    std::mem::take(&mut self.link_notes),
                    self.lang,
                    self.large_text,
                );
                self.apply_link(&fragment);
                (self.link_notes, self.lang, self.large_text) = (notes, lang, large);
            }
            _ => self.reset_to_defaults(),
        }
    }

    /// Replaces the current lesson's state by its defaults (the full page's "Lesson defaults").
    pub fn reset_to_defaults(&mut self) {
        let id = self.lessons[self.current].id();
        if let Some(fresh) = lessons::registry().into_iter().find(|l| l.id() == id) {
            self.lessons[self.current] = fresh;
        }
    }

    /// Whether Reset returns to an opened link rather than to the lesson's defaults.
    #[must_use]
    pub fn resets_to_link(&self) -> bool {
        self.opened
            .as_ref()
            .is_some_and(|(i, _)| *i == self.current)
    }

    /// The GPU the app draws with.
    #[must_use]
    pub fn gpu_info(&self) -> &GpuInfo {
        &self.gpu
    }

    /// Says why the page draws with its backend (the side panel shows it under the backend).
    pub fn set_backend_why(&mut self, why: Option<BackendWhy>) {
        self.gpu.why = why;
    }

    /// The text the side panel shows under the backend, if any.
    #[must_use]
    pub fn backend_why_text(&self) -> Option<String> {
        let s = self.lang.strings();
        Some(match self.gpu.why.as_ref()? {
            BackendWhy::Chosen(api) => s.backend_chosen.replace("{api}", api.code()),
            BackendWhy::WebKit => s.backend_webkit.to_owned(),
            BackendWhy::FellBack(why) => s.backend_fell_back.replace("{why}", why),
        })
    }

    /// The ids of every registered lesson, in panel order.
    #[must_use]
    pub fn lesson_ids(&self) -> Vec<&'static str> {
        self.lessons.iter().map(|l| l.id()).collect()
    }

    /// The title of the lesson with this id, in the current language.
    #[must_use]
    pub fn lesson_title(&self, id: &str) -> Option<&'static str> {
        let s = self.lang.strings();
        self.lessons
            .iter()
            .find(|l| l.id() == id)
            .map(|l| l.title(s))
    }

    /// The page's title: the lesson's, then the app's (« Composition Q2·Q1 — Quaternion
    /// Playground »), for the browser's tab and history and an embed's `<iframe title>`.
    #[must_use]
    pub fn page_title(&self) -> String {
        let app = self.lang.strings().app_title;
        match self.lesson_title(self.current_lesson()) {
            Some(lesson) => format!("{lesson} — {app}"),
            None => app.to_owned(),
        }
    }

    /// The ids of the lessons that have an animation.
    #[must_use]
    pub fn animated_lesson_ids(&self) -> Vec<&'static str> {
        self.lessons
            .iter()
            .filter(|l| l.animates())
            .map(|l| l.id())
            .collect()
    }

    /// Switches to the lesson with this id; false (and no change) if there is none.
    pub fn select_lesson(&mut self, id: &str) -> bool {
        match self.lessons.iter().position(|l| l.id() == id) {
            Some(i) => {
                self.current = i;
                true
            }
            None => false,
        }
    }

    /// Offers the PNG and video buttons (the platform will act on [`Self::take_export`]).
    pub fn set_export_supported(&mut self, supported: bool) {
        self.export_supported = supported;
    }

    /// A file the user asked for, if any (taken once).
    pub fn take_export(&mut self) -> Option<Export> {
        self.export.take()
    }

    /// Whether the current lesson was animating at the last frame.
    #[must_use]
    pub fn is_playing(&self) -> bool {
        self.moving
    }

    /// The current lesson's timeline, if it has one.
    #[must_use]
    pub fn timeline(&self) -> Option<&timeline::Timeline> {
        self.lessons[self.current].timeline()
    }

    /// Starts or stops the current lesson's animation.
    pub fn set_playing(&mut self, playing: bool) {
        self.lessons[self.current].set_playing(playing);
    }

    /// The language in use.
    #[must_use]
    pub fn lang(&self) -> Lang {
        self.lang
    }

    /// Switches the language, as the side panel's menu does (the lesson's state stays).
    pub fn set_lang(&mut self, lang: Lang) {
        self.lang = lang;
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
            let url = format!(
                "{}#v={}&l={id}&lang={}",
                self.page_url,
                link::VERSION,
                self.lang.code()
            );
            ctx.open_url(egui::OpenUrl::new_tab(url));
        } else if self.select_lesson(id) {
            ctx.request_repaint();
        }
    }
}

impl PlaygroundApp {
    /// Language, help and text size: the page's settings, the same in every lesson.
    fn settings_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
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
    fn lesson_list_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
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
    fn controls_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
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
    fn central_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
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
    fn phone_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>, window: egui::Vec2) {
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

    /// Embed mode: the lesson's view fills the frame, with what the link's embed options ask
    /// for: the strip below it, the key values over it, the full-screen button and the link
    /// to the full page in its corner.
    fn embed_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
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
        egui::CentralPanel::default()
            .frame(egui::Frame::NONE)
            .show(ui, |ui| {
                self.central_rect = ui.max_rect();
                a11y::landmark(ui, Role::Main, None, self.central_rect);
                self.lessons[self.current].central(ui, cx);
            });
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
    fn strip_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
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
    fn measured_corner_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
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
    fn corner_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) -> Option<egui::Rect> {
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

    /// Reset (R: the opened link, else the defaults) and the lesson's defaults.
    ///
    /// The same two buttons whether or not a link opened the lesson, so a link's reader sees
    /// the author's picture.
    fn reset_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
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
    fn notes_ui(&mut self, ctx: &egui::Context, s: &'static Strings) {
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
