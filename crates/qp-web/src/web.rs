//! Browser glue: start eframe on the page's canvas and report frames, backend and panics to the page.

use qp_app::PlaygroundApp;
use qp_app::command::Command;

use crate::bench::Bench;
use crate::marks::mark;
use crate::soak::Soak;
use qp_app::i18n::Lang;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// Pushes of history entries closer than this are merged (typing a number is one change).
const MERGE_MS: f64 = 1000.0;
/// While an animation plays, the address is refreshed at most this often.
const PLAYING_REFRESH_MS: f64 = 500.0;

/// Keeps the address bar's fragment equal to the app's state.
///
/// A drag replaces the current entry after its first change, a discrete change
/// (a click, a typed value) pushes a new one, and an animation only refreshes the
/// current entry now and then: back and forward then step through the user's edits.
#[derive(Default)]
struct History {
    last: String,
    last_write_ms: f64,
    in_gesture: bool,
}

impl History {
    fn write(&mut self, fragment: &str, push: bool, now: f64) {
        let Some(history) = web_sys::window().and_then(|w| w.history().ok()) else {
            return;
        };
        let url = format!("#{fragment}");
        // Keep the page's query (e.g. `?embed`): only the fragment is state.
        let result = if push {
            history.push_state_with_url(&JsValue::NULL, "", Some(&url))
        } else {
            history.replace_state_with_url(&JsValue::NULL, "", Some(&url))
        };
        if let Err(e) = result {
            log::warn!("cannot update the address: {e:?}");
        }
        fragment.clone_into(&mut self.last);
        self.last_write_ms = now;
    }

    fn after_frame(&mut self, fragment: &str, pointer_down: bool, playing: bool, now: f64) {
        if !pointer_down {
            self.in_gesture = false;
        }
        if fragment == self.last {
            return;
        }
        if playing && !pointer_down {
            if now - self.last_write_ms >= PLAYING_REFRESH_MS {
                self.write(fragment, false, now);
            }
            return;
        }
        let push = if pointer_down {
            // The first change of a drag starts a new entry; the rest of the drag replaces it.
            !std::mem::replace(&mut self.in_gesture, true)
        } else {
            now - self.last_write_ms >= MERGE_MS
        };
        self.write(fragment, push, now);
    }
}

/// A state waits this long without a change before its still picture is taken.
const STILL_SETTLE_MS: f64 = 300.0;
/// While an animation plays, the still picture is renewed at most this often.
const STILL_PLAYING_MS: f64 = 2000.0;

/// What a framed playground prints: a still picture of its last settled frame in the page's
/// `#qp-still` canvas, which the print style shows instead of the live canvas (a printed
/// WebGL or WebGPU canvas is blank). It is taken ahead of time, since printing cannot wait
/// for a frame.
#[derive(Default)]
struct Still {
    /// The link of the state last pictured, or being pictured.
    pictured: String,
    /// The link seen last frame and when it last changed (ms).
    seen: String,
    changed_ms: f64,
    taken_ms: f64,
    requested: bool,
    /// Filled by egui's screenshot callback.
    image: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
    /// How many stills were drawn (`data-stills` on the body, for the print test).
    drawn: u64,
}

impl Still {
    fn after_frame(&mut self, ctx: &egui::Context, fragment: &str, playing: bool, now: f64) {
        let image = self.image.lock().ok().and_then(|mut i| i.take());
        if let Some(image) = image {
            self.requested = false;
            match draw_still(&image) {
                Ok(()) => {
                    self.drawn += 1;
                    if let Some(body) = web_sys::window()
                        .and_then(|w| w.document())
                        .and_then(|d| d.body())
                    {
                        let _ = body.set_attribute("data-stills", &self.drawn.to_string());
                    }
                }
                Err(e) => log::warn!("cannot keep a still picture for printing: {e:?}"),
            }
        }
        if fragment != self.seen {
            fragment.clone_into(&mut self.seen);
            self.changed_ms = now;
        }
        // The picture is read back from the GPU and handed over at the start of a frame once
        // it is there: frames are asked for until it is, or given up on for this state (the
        // next change tries again) after a while.
        if self.requested {
            if now - self.taken_ms < STILL_PLAYING_MS {
                ctx.request_repaint_after(std::time::Duration::from_millis(100));
                return;
            }
            self.requested = false;
        }
        // A frame its slide hides (display: none) has no picture to keep: the last one stays.
        let screen = ctx.content_rect();
        if fragment == self.pictured || screen.width() < 16.0 || screen.height() < 16.0 {
            return;
        }
        let due = if playing {
            self.taken_ms + STILL_PLAYING_MS
        } else {
            self.changed_ms + STILL_SETTLE_MS
        };
        if now < due {
            ctx.request_repaint_after(std::time::Duration::from_millis((due - now) as u64 + 1));
            return;
        }
        self.requested = true;
        self.taken_ms = now;
        fragment.clone_into(&mut self.pictured);
        let slot = self.image.clone();
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = slot.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
        ctx.request_repaint_after(std::time::Duration::from_millis(100));
    }
}

/// Draws `image` into the page's `#qp-still` canvas.
fn draw_still(image: &egui::ColorImage) -> Result<(), JsValue> {
    let canvas: web_sys::HtmlCanvasElement = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?
        .get_element_by_id("qp-still")
        .ok_or("the page has no #qp-still canvas")?
        .dyn_into()?;
    paint_into(&canvas, image)
}

/// Paints `image` into a 2D `canvas`, sized to it.
fn paint_into(
    canvas: &web_sys::HtmlCanvasElement,
    image: &egui::ColorImage,
) -> Result<(), JsValue> {
    let [w, h] = image.size.map(|n| n as u32);
    if canvas.width() != w || canvas.height() != h {
        canvas.set_width(w);
        canvas.set_height(h);
    }
    let context: web_sys::CanvasRenderingContext2d = canvas
        .get_context("2d")?
        .ok_or("no 2D context")?
        .dyn_into()?;
    let bytes: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(egui::Color32::to_srgba_unmultiplied)
        .collect();
    let data =
        web_sys::ImageData::new_with_u8_clamped_array_and_sh(wasm_bindgen::Clamped(&bytes), w, h)?;
    context.put_image_data(&data, 0.0, 0.0)
}

/// Whether the page is shown inside another page's frame.
fn in_a_frame() -> bool {
    web_sys::window().is_some_and(|w| {
        let parent =
            js_sys::Reflect::get(&w, &JsValue::from_str("parent")).unwrap_or(JsValue::NULL);
        !js_sys::Object::is(&parent, &w)
    })
}

/// Whether the page can go full screen (`None`: not here) and whether it is.
fn fullscreen_state() -> Option<bool> {
    let document = web_sys::window()?.document()?;
    document
        .fullscreen_enabled()
        .then(|| document.fullscreen_element().is_some())
}

/// Enters or leaves full screen (the reader's click lets the page ask).
fn toggle_fullscreen() {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if document.fullscreen_element().is_some() {
        document.exit_fullscreen();
    } else if let Some(root) = document.document_element()
        && let Err(e) = root.request_fullscreen()
    {
        log::warn!("cannot go full screen: {e:?}");
    }
}

/// Wraps the app to tell the page shell how many frames were drawn and with which backend.
///
/// The page's tests wait for `data-frames` on the canvas: eframe paints right after
/// `ui` returns, in the same animation frame, so a script that reads the attribute
/// afterwards sees a painted canvas.
struct WebApp {
    inner: PlaygroundApp,
    canvas: web_sys::HtmlCanvasElement,
    frames: u64,
    /// `?panic-test`: panic on purpose at this frame, so the tests see the panic screen
    /// (`?panic-test=start`: before the first frame; `=start-once`: the same, but not on the
    /// loader's second start, which then draws).
    panic_test: Option<u64>,
    bench: Option<Bench>,
    /// `?soak=N`: the long play of every animated lesson.
    soak: Option<Soak>,
    history: History,
    ctx: egui::Context,
    /// The lesson and language last written to the canvas's `data-lesson` (tests switch
    /// lessons by link and read it), the document's title and `<html lang>`.
    lesson_shown: (&'static str, Lang),
    /// The CSS size the canvas is capped at last (see `fit_the_gpu`).
    canvas_cap: String,
    /// A framed playground's still picture for printing (none on a page of its own).
    still: Option<Still>,
    /// Whether the start went well (see [`StartCheck`]).
    start_check: StartCheck,
    /// The WebGPU device, destroyed when the app stops: the browser would otherwise keep it
    /// until its garbage collector runs, and a page of many embeds would run out of them.
    webgpu_device: Option<eframe::wgpu::Device>,
}

/// Whether touches are the host page's: an embed in a longer page on a touch screen lets a
/// finger scroll the page until the reader taps the view (set from `web/loader.js`).
static TOUCH_GATED: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

fn touch_gated() -> bool {
    TOUCH_GATED.load(std::sync::atomic::Ordering::Relaxed)
}

/// The pointer and touch events a gated embed leaves to the page.
fn is_pointer_event(event: &egui::Event) -> bool {
    matches!(
        event,
        egui::Event::Touch { .. }
            | egui::Event::PointerButton { .. }
            | egui::Event::PointerMoved(_)
            | egui::Event::PointerGone
            | egui::Event::Zoom(_)
            | egui::Event::MouseWheel { .. }
    )
}

/// The frame at which `?panic-test` panics: the second, after the page has started and drawn.
const PANIC_TEST_FRAME: u64 = 1;

/// `{"label": [x, y, width, height], …}` in CSS pixels of the full-window canvas (egui points).
/// The document speaks `lang` (a screen reader picks its voice by it) and its title names
/// the lesson, for tabs and history.
fn name_the_page(lang: Lang, title: &str) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let Some(html) = document.document_element() {
        let _ = html.set_attribute("lang", lang.code());
    }
    document.set_title(title);
}

/// Whether the page matches a CSS media query (false where the browser cannot say).
fn media_matches(query: &str) -> bool {
    web_sys::window()
        .and_then(|w| w.match_media(query).ok().flatten())
        .is_some_and(|m| m.matches())
}

fn now_ms() -> f64 {
    web_sys::window()
        .and_then(|w| w.performance())
        .map_or(0.0, |p| p.now())
}

impl eframe::App for WebApp {
    // The app's own clear colour: the window's background is the clear (no fill of its own).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        eframe::App::clear_color(&self.inner, visuals)
    }

    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        if touch_gated() {
            raw_input.events.retain(|e| !is_pointer_event(e));
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        assert!(
            self.panic_test != Some(self.frames),
            "deliberate panic asked for by ?panic-test (it checks the page's panic screen)"
        );
        let first = self.frames == 0;
        if first {
            mark("qp-first-ui");
            // On WebGL2 the GPU process then compiles our pipelines while this first pass
            // runs (measured: the first frame ~100 ms sooner in headless Chromium). Not on
            // WebGPU, where the same warm-up made the first frame later.
            if let Some(render_state) = frame.wgpu_render_state()
                && render_state.adapter.get_info().backend == eframe::wgpu::Backend::Gl
            {
                qp_app::viewport::warm_up(render_state);
            }
        } else if self.frames == 1 {
            mark("qp-second-ui");
            // eframe's CPU time of the first frame: the app's pass, tessellation, wgpu calls.
            if let Some(seconds) = frame.info().cpu_usage {
                let _ = self.canvas.set_attribute(
                    "data-first-frame-cpu-ms",
                    &format!("{:.1}", f64::from(seconds) * 1e3),
                );
            }
        }
        if self.inner.embed() {
            self.inner.set_fullscreen(fullscreen_state());
        }
        if let Some(render_state) = frame.wgpu_render_state() {
            self.fit_the_gpu(render_state.device.limits().max_texture_dimension_2d);
        }
        let start = now_ms();
        self.inner.ui(ui);
        if let Some(said) = qp_app::a11y::take_announcement(ui.ctx()) {
            crate::a11y::say(&said);
        }
        let end = now_ms();
        if first {
            mark("qp-first-ui-end");
            // From the second frame on, egui may lay a frame out twice when sizes change
            // (no one-frame jitter); the first frame is drawn at once, see `start`.
            ui.ctx().options_mut(|o| {
                o.max_passes = std::num::NonZeroUsize::new(2).unwrap_or(o.max_passes);
            });
        }
        self.frames += 1;
        // Failing to set an attribute only affects tests, never the user.
        let _ = self
            .canvas
            .set_attribute("data-frames", &self.frames.to_string());
        let view = Some(self.inner.regions().1);
        self.start_check
            .after_frame(ui.ctx(), &self.canvas, self.frames, view);
        let lesson = self.inner.current_lesson();
        let lang = self.inner.lang();
        if (lesson, lang) != self.lesson_shown {
            let _ = self.canvas.set_attribute("data-lesson", lesson);
            self.lesson_shown = (lesson, lang);
            name_the_page(lang, &self.inner.page_title());
        }
        let layout = match self.inner.layout() {
            qp_app::Layout::Desktop => "desktop",
            qp_app::Layout::Compact => "compact",
            qp_app::Layout::Phone => "phone",
        };
        if self.canvas.get_attribute("data-layout").as_deref() != Some(layout) {
            let _ = self.canvas.set_attribute("data-layout", layout);
        }
        if let Some(bench) = &mut self.bench
            && let Some(report) = bench.after_frame(
                &mut self.inner,
                ui.ctx(),
                end - start,
                frame.info().cpu_usage.map(|s| f64::from(s) * 1e3),
                end,
            )
        {
            let _ = self.canvas.set_attribute("data-bench", &report);
        }
        if let Some(soak) = &mut self.soak
            && let Some(report) = soak.after_frame(&mut self.inner, ui.ctx(), end)
        {
            let _ = self.canvas.set_attribute("data-soak", &report);
        }
        match self.inner.take_export() {
            Some(qp_app::Export::Png(image)) => {
                if let Err(e) = save_png(&image) {
                    log::warn!("cannot save the picture: {e:?}");
                }
            }
            Some(qp_app::Export::Video { seconds }) => record_video(seconds),
            None => {}
        }
        let checks = qp_app::course::take_checks(&self.ctx);
        if !checks.is_empty() {
            crate::course::report(&self.inner.link(), &checks);
        }
        if let Some(request) = qp_app::course::take_package_request(&self.ctx) {
            let lang = self.inner.lang();
            crate::course::make_package(
                request.package(lang),
                self.ctx.clone(),
                lang.strings().ex_scorm_no_page,
            );
        }
        if self.inner.take_fullscreen_request() {
            toggle_fullscreen();
        }
        // The benchmark and the soak drive lessons themselves; their states are not worth a link.
        if self.bench.is_none() && self.soak.is_none() {
            let fragment = self.inner.link();
            let pointer_down = ui.input(|i| i.pointer.any_down());
            let playing = self.inner.is_playing();
            self.history
                .after_frame(&fragment, pointer_down, playing, end);
            if let Some(still) = &mut self.still {
                still.after_frame(ui.ctx(), &fragment, playing, end);
            }
        }
    }

    fn as_any_mut(&mut self) -> Option<&mut dyn std::any::Any> {
        Some(self)
    }
}

/// `?bare`: the same bundle starting eframe with one label and nothing of ours (no side
/// panel, no 3D renderer), so `cargo xtask bench-web` can tell eframe's, wgpu's and the
/// browser's share of the first frame from the playground's.
struct BareApp {
    frames: u64,
    canvas: web_sys::HtmlCanvasElement,
}

impl eframe::App for BareApp {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        match self.frames {
            0 => mark("qp-first-ui"),
            1 => {
                mark("qp-second-ui");
                if let Some(seconds) = frame.info().cpu_usage {
                    let _ = self.canvas.set_attribute(
                        "data-first-frame-cpu-ms",
                        &format!("{:.1}", f64::from(seconds) * 1e3),
                    );
                }
            }
            _ => {}
        }
        ui.label("eframe + wgpu, one label: the floor that bench-web measures.");
        if self.frames == 0 {
            mark("qp-first-ui-end");
        }
        self.frames += 1;
        let _ = self
            .canvas
            .set_attribute("data-frames", &self.frames.to_string());
    }
}

/// Downloads `image` as a PNG file (the browser encodes it through a 2D canvas).
fn save_png(image: &egui::ColorImage) -> Result<(), JsValue> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or("no document")?;
    let canvas: web_sys::HtmlCanvasElement = document.create_element("canvas")?.dyn_into()?;
    paint_into(&canvas, image)?;
    let url = canvas.to_data_url_with_type("image/png")?;
    let link: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    link.set_href(&url);
    link.set_download("quaternion-playground.png");
    link.click();
    Ok(())
}

/// Asks the page shell to record the canvas (its `qpRecordVideo`, a `MediaRecorder`).
fn record_video(seconds: f32) {
    let record = web_sys::window()
        .and_then(|w| js_sys::Reflect::get(&w, &JsValue::from_str("qpRecordVideo")).ok())
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok());
    match record {
        Some(f) => {
            if let Err(e) = f.call1(&JsValue::NULL, &JsValue::from_f64(f64::from(seconds))) {
                log::warn!("cannot record: {e:?}");
            }
        }
        None => log::warn!("this page shell cannot record video"),
    }
}

/// The page's address without query or fragment.
fn page_url() -> String {
    web_sys::window().map_or_else(String::new, |w| {
        let l = w.location();
        format!(
            "{}{}",
            l.origin().unwrap_or_default(),
            l.pathname().unwrap_or_default()
        )
    })
}

fn current_fragment() -> String {
    web_sys::window()
        .and_then(|w| w.location().hash().ok())
        .unwrap_or_default()
}

/// The value of `name` in the page's query (`?soak=1000` gives `"1000"`, `?embed` gives `""`).
fn query_value(name: &str) -> Option<String> {
    let query = web_sys::window()?.location().search().ok()?;
    query.trim_start_matches('?').split('&').find_map(|kv| {
        let rest = kv.strip_prefix(name)?;
        if rest.is_empty() {
            Some(String::new())
        } else {
            rest.strip_prefix('=').map(str::to_owned)
        }
    })
}

impl WebApp {
    /// Keeps the canvas's backing within the GPU's largest texture (a tall embed, a portrait
    /// 4K screen at ×3 go past 8 192 pixels, and the surface cannot be made): its CSS size is
    /// capped at the largest that fits at this pixel ratio, and a backing already too large
    /// (the browser sized it before this frame) is brought within it for this frame's paint.
    fn fit_the_gpu(&mut self, max_side: u32) {
        let ratio = web_sys::window()
            .map_or(1.0, |w| w.device_pixel_ratio())
            .max(0.25);
        let css = (f64::from(max_side) / ratio).floor() - 1.0;
        let cap = format!("{css}px");
        if self.canvas_cap != cap {
            let style = self.canvas.style();
            let _ = style.set_property("max-width", &cap);
            let _ = style.set_property("max-height", &cap);
            self.canvas_cap = cap;
        }
        if self.canvas.width() > max_side {
            self.canvas.set_width(max_side);
        }
        if self.canvas.height() > max_side {
            self.canvas.set_height(max_side);
        }
    }
}

/// The frame `?panic-test` asks to panic at, if any.
fn panic_test_frame() -> Option<u64> {
    let second_start = || {
        web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.body())
            .and_then(|b| b.get_attribute("data-restarted-at-start"))
            .is_some()
    };
    match query_value("panic-test")?.as_str() {
        "start-once" if second_start() => None,
        "start" | "start-once" => Some(0),
        _ => Some(PANIC_TEST_FRAME),
    }
}

/// How far a wheel scrolls per line, in points: Firefox tells a notch in lines (to a page
/// that asks, as eframe does) and counts 19 pixels a line when it tells pixels. Measured
/// under Xvfb with a real notch: Firefox 6 lines (114 px), Chromium 120 px, `WebKitGTK`
/// 83 px; egui's 8 points a line made Firefox's notch zoom less than half as far.
const POINTS_PER_WHEEL_LINE: f32 = 19.0;

/// Whether the page's query holds the flag `name` (e.g. `?embed`, `?bench`).
fn query_flag(name: &str) -> bool {
    query_value(name).is_some()
}

/// The handle the page's JavaScript holds on the running app.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic hook and the logger; call once, then [`Self::start`].
    #[wasm_bindgen(constructor)]
    #[allow(
        clippy::new_without_default,
        reason = "wasm-bindgen constructors cannot be Default"
    )]
    #[must_use]
    pub fn new() -> Self {
        // Logging goes to the browser console; a second init (page reload in tests) is harmless.
        let _ = eframe::WebLogger::init(log::LevelFilter::Info);
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the app on `canvas`, in the language of the BCP 47 tag `lang` (e.g. `navigator.language`).
    ///
    /// `webgpu_failed` says how WebGPU failed at this page's start, when it did: the app
    /// then starts on WebGL2 and its side panel says why.
    ///
    /// # Errors
    /// Rejects with a readable message when no graphics backend can be created.
    pub async fn start(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        lang: String,
        webgpu_failed: Option<String>,
    ) -> Result<(), JsValue> {
        let lang = Lang::from_tag(&lang);
        let canvas_for_app = canvas.clone();
        let (backends, why) = choose_backends(webgpu_failed);
        let mut setup = eframe::egui_wgpu::WgpuSetupCreateNew::without_display_handle();
        setup.instance_descriptor.backends = backends;
        self.runner
            .start(
                canvas,
                eframe::WebOptions {
                    // Gated, the browser keeps a finger's scroll for the page.
                    should_prevent_default: Box::new(|e| !(touch_gated() && is_pointer_event(e))),
                    wgpu_options: eframe::egui_wgpu::WgpuConfiguration {
                        wgpu_setup: setup.into(),
                        ..Default::default()
                    },
                    ..eframe::WebOptions::default()
                },
                Box::new(move |cc| {
                    // The first frame in one layout pass: it is the one the visitor waits
                    // for, and any size egui learns in it is used by the next frame at once.
                    cc.egui_ctx.options_mut(|o| {
                        o.max_passes = std::num::NonZeroUsize::MIN;
                        o.input_options.line_scroll_speed = POINTS_PER_WHEEL_LINE;
                    });
                    if query_flag("bare") {
                        return Ok(Box::new(BareApp {
                            frames: 0,
                            canvas: canvas_for_app,
                        }) as Box<dyn eframe::App>);
                    }
                    let mut app = qp_app::create(cc, lang);
                    // `?noa11y`: the same page without its accessibility tree, the floor
                    // that the benchmark mode measures the tree's cost against.
                    if !query_flag("noa11y") {
                        crate::a11y::install(&cc.egui_ctx, &canvas_for_app);
                    }
                    let on_webgpu = app.gpu_info().backend.as_deref() == Some("WebGPU");
                    // Chosen for Safari or by the link only matters where WebGPU was there to refuse.
                    if why.is_some() && !(on_webgpu || has_webgpu()) {
                        app.set_backend_why(None);
                    } else {
                        app.set_backend_why(why);
                    }
                    if let Some(backend) = qp_app_backend(&app) {
                        let _ = canvas_for_app.set_attribute("data-backend", &backend);
                    }
                    if let Some(why) = app.backend_why_text() {
                        let _ = canvas_for_app.set_attribute("data-backend-why", &why);
                    }
                    let device = cc.wgpu_render_state.as_ref().map(|r| r.device.clone());
                    if let Some(device) = &device {
                        report_device_loss(device, &canvas_for_app);
                    }
                    // The registry, for tests that visit every lesson by link.
                    let _ =
                        canvas_for_app.set_attribute("data-lessons", &app.lesson_ids().join(","));
                    let _ = canvas_for_app.set_attribute(
                        "data-animated-lessons",
                        &app.animated_lesson_ids().join(","),
                    );
                    app.set_embed(query_flag("embed"));
                    // Before the link is read: a link that plays opens paused for reduced motion.
                    app.set_touch_screen(media_matches("(pointer: coarse)"));
                    app.set_reduced_motion(media_matches("(prefers-reduced-motion: reduce)"));
                    app.set_more_contrast(media_matches("(prefers-contrast: more)"));
                    app.set_export_supported(true);
                    app.set_page_url(&page_url());
                    // A package's page: the course's run-time, and the attempt it left off.
                    let (connection, resume) = crate::course::connect();
                    qp_app::course::set_connection(&cc.egui_ctx, connection);
                    let mut fragment = current_fragment();
                    if fragment.trim_start_matches('#').is_empty() {
                        // A launch without a link: the attempt left off, else the package's set.
                        fragment = resume
                            .or_else(|| crate::course::page_meta("qp-start"))
                            .unwrap_or_default();
                    }
                    for note in app.apply_link(&fragment) {
                        log::warn!("share link: {note:?}");
                    }
                    let bench = query_flag("bench").then(|| Bench::new(&mut app));
                    // The floor of the frame-rate benchmarks: the same page without its 3D views.
                    app.set_draw_scenes(!query_flag("no3d"));
                    let soak = query_value("soak")
                        .and_then(|n| n.parse().ok())
                        .map(|frames| {
                            Soak::new(&mut app, frames, query_value("lesson").as_deref())
                        });
                    let mut history = History::default();
                    if bench.is_none() && soak.is_none() {
                        // The first entry gets the canonical link, so back returns to it.
                        let link = app.link();
                        history.write(&link, false, now_ms());
                    }
                    let mut web_app = WebApp {
                        inner: app,
                        canvas: canvas_for_app,
                        frames: 0,
                        panic_test: panic_test_frame(),
                        bench,
                        soak,
                        history,
                        ctx: cc.egui_ctx.clone(),
                        lesson_shown: ("", lang),
                        canvas_cap: String::new(),
                        still: (query_flag("embed") || in_a_frame()).then(Still::default),
                        start_check: StartCheck::new(on_webgpu),
                        webgpu_device: device.filter(|_| on_webgpu),
                    };
                    // Before the first frame, so that the browser sizes the canvas within it.
                    if let Some(render_state) = cc.wgpu_render_state.as_ref() {
                        web_app.fit_the_gpu(render_state.device.limits().max_texture_dimension_2d);
                    }
                    Ok(Box::new(web_app))
                }),
            )
            .await
    }

    /// True once the app has panicked (the page then shows an error instead of a frozen canvas).
    #[wasm_bindgen(js_name = hasPanicked)]
    #[must_use]
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app panicked.
    #[wasm_bindgen(js_name = panicMessage)]
    #[must_use]
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// Restores the state of a link fragment (back/forward, an edited address, a host page).
    ///
    /// Returns what could not be read, one note per line (empty: all of it was read).
    #[wasm_bindgen(js_name = applyLink)]
    #[must_use]
    pub fn apply_link(&self, fragment: &str) -> String {
        self.with_app(|app| {
            let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
            if fragment == app.history.last {
                return String::new();
            }
            let s = app.inner.lang().strings();
            let notes: Vec<String> = app
                .inner
                .apply_link(fragment)
                .iter()
                .map(|n| n.text(s))
                .collect();
            let link = app.inner.link();
            app.history.write(&link, false, now_ms());
            notes.join("\n")
        })
        .unwrap_or_default()
    }

    /// The current state's link fragment (without `#`).
    #[must_use]
    pub fn link(&self) -> String {
        self.with_app(|app| app.inner.link()).unwrap_or_default()
    }

    /// The few values the lesson shows (an embed's `vals=1`), one per line: a test hook.
    #[wasm_bindgen(js_name = keyValues)]
    #[must_use]
    pub fn key_values(&self) -> String {
        self.with_app(|app| app.inner.key_value_lines().join("\n"))
            .unwrap_or_default()
    }

    /// Gives a finger's touches to the host page (`true`: it scrolls) or to the view.
    #[wasm_bindgen(js_name = setTouchGated)]
    pub fn set_touch_gated(&self, gated: bool) {
        TOUCH_GATED.store(gated, std::sync::atomic::Ordering::Relaxed);
    }

    /// Whether the lesson was animating in the last frame.
    #[wasm_bindgen(js_name = isPlaying)]
    #[must_use]
    pub fn is_playing(&self) -> bool {
        self.with_app(|app| app.inner.is_playing()).unwrap_or(false)
    }

    /// Whether a text field has the keyboard (then every key is typing, none is relayed).
    #[wasm_bindgen(js_name = wantsKeyboard)]
    #[must_use]
    pub fn wants_keyboard(&self) -> bool {
        self.with_app(|app| app.ctx.egui_wants_keyboard_input())
            .unwrap_or(false)
    }

    /// Starts the animation.
    pub fn play(&self) {
        self.command(Command::Play);
    }

    /// Pauses the animation.
    pub fn pause(&self) {
        self.command(Command::Pause);
    }

    /// Goes to time `t` of the lesson's timeline (for the rotation lesson: the angle in degrees).
    pub fn seek(&self, t: f64) {
        self.command(Command::Seek(t as f32));
    }

    /// Moves `n` steps (negative: back).
    pub fn step(&self, n: i32) {
        self.command(Command::Step(n));
    }

    /// Back to the lesson's starting state.
    pub fn reset(&self) {
        self.command(Command::Reset);
    }

    fn command(&self, command: Command) {
        let _ = self.with_app(|app| app.inner.command(command));
    }

    /// Runs `f` on the app (if it runs and is not busy drawing), then asks for a frame.
    fn with_app<R>(&self, f: impl FnOnce(&mut WebApp) -> R) -> Option<R> {
        let mut app = self.runner.app_mut::<WebApp>()?;
        let result = f(&mut app);
        app.ctx.request_repaint();
        Some(result)
    }

    /// Stops the app and releases the canvas and the GPU device.
    pub fn destroy(&self) {
        let device = self
            .runner
            .app_mut::<WebApp>()
            .and_then(|mut app| app.webgpu_device.take());
        if let Some(device) = device {
            device.destroy();
        }
        crate::a11y::remove();
        self.runner.destroy();
    }
}

/// The backends to start with, and why when the page, the link or a failure chose.
fn choose_backends(
    webgpu_failed: Option<String>,
) -> (eframe::wgpu::Backends, Option<qp_app::BackendWhy>) {
    use eframe::wgpu::Backends;
    use qp_app::{BackendWhy, link::GpuApi};
    let webgpu_or_webgl2 = Backends::BROWSER_WEBGPU | Backends::GL;
    if let Some(failure) = webgpu_failed {
        return (Backends::GL, Some(BackendWhy::FellBack(failure)));
    }
    match GpuApi::asked_by(&current_fragment()) {
        Some(GpuApi::WebGl2) => (Backends::GL, Some(BackendWhy::Chosen(GpuApi::WebGl2))),
        Some(GpuApi::WebGpu) => (webgpu_or_webgl2, Some(BackendWhy::Chosen(GpuApi::WebGpu))),
        None if is_webkit() => (Backends::GL, Some(BackendWhy::WebKit)),
        None => (webgpu_or_webgl2, None),
    }
}

/// Whether the browser is Safari's engine: every browser on an iPhone or an iPad, Safari on
/// a Mac, `WebKitGTK`. Its user agent says `AppleWebKit/`; Chromium's says it too, with
/// `Chrome/` (Chrome on iOS, `CriOS/`, is Safari's engine).
fn is_webkit() -> bool {
    let agent = web_sys::window()
        .and_then(|w| w.navigator().user_agent().ok())
        .unwrap_or_default();
    agent.contains("AppleWebKit/") && !agent.contains("Chrome/") && !agent.contains("Chromium/")
}

/// Whether the browser offers WebGPU to the page (`navigator.gpu`).
fn has_webgpu() -> bool {
    web_sys::window().is_some_and(|w| {
        js_sys::Reflect::get(&w.navigator(), &JsValue::from_str("gpu"))
            .is_ok_and(|gpu| !gpu.is_undefined() && !gpu.is_null())
    })
}

/// Sends `name` to the page's loader as an event on `canvas`, with `detail` as its text.
fn tell_the_page(canvas: &web_sys::HtmlCanvasElement, name: &str, detail: &str) {
    let init = web_sys::CustomEventInit::new();
    init.set_detail(&JsValue::from_str(detail));
    match web_sys::CustomEvent::new_with_event_init_dict(name, &init) {
        Ok(event) => {
            let _ = canvas.dispatch_event(&event);
        }
        Err(e) => log::warn!("cannot tell the page {name}: {e:?}"),
    }
}

/// A lost device (a GPU reset, a driver update) is told to the page, which starts the app
/// again on a fresh canvas (`web/loader.js`).
fn report_device_loss(device: &eframe::wgpu::Device, canvas: &web_sys::HtmlCanvasElement) {
    let canvas = canvas.clone();
    device.set_device_lost_callback(move |reason, message| {
        tell_the_page(&canvas, "qp-gpu-lost", &format!("{reason:?}: {message}"));
    });
}

/// How dark a pixel may be and still count as black, on a 0–255 scale (the views'
/// background, `qp_render::BACKGROUND`, is far lighter).
const BLACK_AT_MOST: u8 = 8;

/// Watches the start on WebGPU: some Safari versions draw the 3D views black with no error
/// (rerun-io/rerun#12788). The first picture of the central view is read back; a view that
/// is nearly all black is told to the page (`qp-webgpu-failed`), which starts again on
/// WebGL2. `data-started` on the canvas says the start went well (on WebGL2, from the first
/// frame): a stop after that is no longer a failed start.
struct StartCheck {
    state: CheckState,
    image: std::sync::Arc<std::sync::Mutex<Option<std::sync::Arc<egui::ColorImage>>>>,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum CheckState {
    /// WebGPU: waiting for a frame that draws the central view.
    Waiting,
    /// Its picture is being read back from the GPU.
    Reading(egui::Rect),
    /// On WebGL2: waiting for the first frame.
    FirstFrame,
    Done,
}

/// A frame that draws the view, after the first few (the first frames show the loader's
/// colours while the pipelines compile).
const CHECK_FROM_FRAME: u64 = 3;

impl StartCheck {
    fn new(on_webgpu: bool) -> Self {
        Self {
            state: if on_webgpu {
                CheckState::Waiting
            } else {
                CheckState::FirstFrame
            },
            image: std::sync::Arc::default(),
        }
    }

    fn after_frame(
        &mut self,
        ctx: &egui::Context,
        canvas: &web_sys::HtmlCanvasElement,
        frames: u64,
        view: Option<egui::Rect>,
    ) {
        match self.state {
            CheckState::Done => {}
            // The first frame's pass ran (eframe paints it next).
            CheckState::FirstFrame => self.started(canvas),
            CheckState::Waiting => match view {
                Some(rect) if frames >= CHECK_FROM_FRAME => {
                    self.state = CheckState::Reading(rect);
                    let slot = self.image.clone();
                    let repaint = ctx.clone();
                    ctx.request_screenshot(move |image| {
                        if let Ok(mut s) = slot.lock() {
                            *s = Some(image);
                        }
                        repaint.request_repaint();
                    });
                }
                // A lesson without a 3D view here (`?no3d` shows none): nothing to check.
                None if frames >= CHECK_FROM_FRAME => self.started(canvas),
                _ => ctx.request_repaint(),
            },
            CheckState::Reading(rect) => {
                let image = self.image.lock().ok().and_then(|mut i| i.take());
                let Some(image) = image else {
                    ctx.request_repaint_after(std::time::Duration::from_millis(50));
                    return;
                };
                let black = black_share(&image, rect, ctx.pixels_per_point());
                if black > 0.9 {
                    self.state = CheckState::Done;
                    tell_the_page(
                        canvas,
                        "qp-webgpu-failed",
                        &format!("{:.0} % of the first 3D picture black", black * 100.0),
                    );
                } else {
                    self.started(canvas);
                }
            }
        }
    }

    fn started(&mut self, canvas: &web_sys::HtmlCanvasElement) {
        self.state = CheckState::Done;
        let _ = canvas.set_attribute("data-started", "1");
    }
}

/// The share of the pixels of `rect` (points; `ppp` pixels per point) in `image` that are black.
fn black_share(image: &egui::ColorImage, rect: egui::Rect, ppp: f32) -> f32 {
    let [w, h] = image.size;
    let px = |v: f32, max: usize| ((v * ppp).round().max(0.0) as usize).min(max);
    let (x0, x1) = (px(rect.min.x, w), px(rect.max.x, w));
    let (y0, y1) = (px(rect.min.y, h), px(rect.max.y, h));
    let mut black = 0_usize;
    let mut all = 0_usize;
    for y in y0..y1 {
        for c in &image.pixels[y * w + x0..y * w + x1] {
            all += 1;
            if c.r().max(c.g()).max(c.b()) <= BLACK_AT_MOST {
                black += 1;
            }
        }
    }
    if all == 0 {
        0.0
    } else {
        black as f32 / all as f32
    }
}

fn qp_app_backend(app: &PlaygroundApp) -> Option<String> {
    app.gpu_info().backend.clone()
}
