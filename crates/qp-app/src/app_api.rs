//! What a host (the web page, the native window, the tests) asks of the app: its settings,
//! its link, its lessons and its animation.

use crate::command::Command;
use crate::i18n::Lang;
use crate::{BackendWhy, Export, GpuInfo, Layout, PlaygroundApp, ViewSettings};
use crate::{lessons, link, pace, timeline};

impl PlaygroundApp {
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
}
