//! The page's soak mode (`?soak=N`, optionally `&lesson=ID`): every animated lesson (or the one
//! named) plays N frames, one after the other, each frame asked for at once.
//!
//! Every frame, each rotation drawn must be unit within [`UNIT_TOLERANCE`] and the timeline's
//! t finite and within [0, end]; a lesson that stops at its end starts again. The wasm
//! memory's size and the JS heap in use are read after a warm-up, at the middle and at the
//! end. The figures so far go to the canvas's `data-soak` attribute as JSON at each reading,
//! which the browser suite and `cargo xtask soak` read.

use qp_app::PlaygroundApp;
use qp_app::command::Command;
use wasm_bindgen::JsCast as _;

/// The largest |‖q‖ − 1| allowed of a rotation drawn (f32), as in the native soak.
const UNIT_TOLERANCE: f32 = 1e-6;

/// One lesson's figures.
struct Played {
    id: &'static str,
    frames: usize,
    worst: f32,
    restarts: u32,
    /// `(wasm memory bytes, JS heap bytes in use)` at each reading.
    memory: Vec<(f64, f64)>,
    started_ms: f64,
    ms: f64,
    failure: Option<String>,
}

/// Soak state, advanced once per frame.
pub struct Soak {
    ids: Vec<&'static str>,
    frames: usize,
    played: Vec<Played>,
    done: bool,
    /// Whether the final report was given (an unknown `lesson` ends the soak before any frame).
    reported: bool,
}

/// The wasm memory's size and the JS heap in use, bytes (0 where the browser does not say:
/// `performance.memory` is Chromium's). The heap is collected first where the browser lets
/// the page do it (Chromium's `--js-flags=--expose-gc`), so that garbage is not read as growth.
fn memory_now() -> (f64, f64) {
    if let Some(gc) = web_sys::window()
        .and_then(|w| js_sys::Reflect::get(&w, &"gc".into()).ok())
        .and_then(|f| f.dyn_into::<js_sys::Function>().ok())
    {
        let _ = gc.call0(&wasm_bindgen::JsValue::UNDEFINED);
    }
    let wasm = wasm_bindgen::memory()
        .dyn_into::<js_sys::WebAssembly::Memory>()
        .ok()
        .and_then(|m| m.buffer().dyn_into::<js_sys::ArrayBuffer>().ok())
        .map_or(0.0, |b| f64::from(b.byte_length()));
    let heap = web_sys::window()
        .and_then(|w| w.performance())
        .and_then(|p| js_sys::Reflect::get(&p, &"memory".into()).ok())
        .and_then(|m| js_sys::Reflect::get(&m, &"usedJSHeapSize".into()).ok())
        .and_then(|v| v.as_f64())
        .unwrap_or(0.0);
    (wasm, heap)
}

impl Soak {
    /// Starts the first lesson playing; `only` keeps the lesson of that id alone.
    pub fn new(app: &mut PlaygroundApp, frames: usize, only: Option<&str>) -> Self {
        let mut ids = app.animated_lesson_ids();
        if let Some(only) = only {
            ids.retain(|id| *id == only);
        }
        let mut soak = Self {
            ids,
            frames: frames.max(2),
            played: Vec::new(),
            done: false,
            reported: false,
        };
        soak.start_next(app, 0.0);
        soak
    }

    fn start_next(&mut self, app: &mut PlaygroundApp, now_ms: f64) {
        let Some(&id) = self.ids.get(self.played.len()) else {
            self.done = true;
            return;
        };
        app.select_lesson(id);
        app.command(Command::Seek(0.0));
        app.set_playing(true);
        let _ = qp_app::lessons::take_worst_unit_error();
        self.played.push(Played {
            id,
            frames: 0,
            worst: 0.0,
            restarts: 0,
            memory: Vec::new(),
            started_ms: now_ms,
            ms: 0.0,
            failure: None,
        });
    }

    /// Checks the frame just built; returns the JSON report at each memory reading.
    pub fn after_frame(
        &mut self,
        app: &mut PlaygroundApp,
        ctx: &egui::Context,
        now_ms: f64,
    ) -> Option<String> {
        if self.done {
            return (!std::mem::replace(&mut self.reported, true)).then(|| self.report());
        }
        ctx.request_repaint();
        let frames = self.frames;
        let lesson = self.played.last_mut()?;
        let error = qp_app::lessons::take_worst_unit_error();
        lesson.worst = lesson.worst.max(error);
        // NaN fails too.
        if error.is_nan() || error > UNIT_TOLERANCE {
            lesson.failure = Some(format!(
                "frame {}: a rotation drawn has |‖q‖ − 1| = {error:e}",
                lesson.frames
            ));
        }
        if let Some(t) = app.timeline() {
            if !(t.t.is_finite() && (0.0..=t.end).contains(&t.t)) {
                lesson.failure = Some(format!(
                    "frame {}: t = {} outside [0, {}]",
                    lesson.frames, t.t, t.end
                ));
            }
            if !t.playing {
                // A lesson that does not loop stops at its end: play it again from the start.
                app.command(Command::Seek(0.0));
                app.command(Command::Play);
                lesson.restarts += 1;
            }
        }
        lesson.frames += 1;
        let warm_up = (frames / 100).max(10).min(frames / 2);
        let reading = [warm_up, frames / 2, frames].contains(&lesson.frames);
        if reading {
            lesson.memory.push(memory_now());
        }
        lesson.ms = now_ms - lesson.started_ms;
        let finished = lesson.failure.is_some() || lesson.frames >= frames;
        if finished {
            self.start_next(app, now_ms);
            self.reported = self.done;
        }
        (reading || finished).then(|| self.report())
    }

    fn report(&self) -> String {
        let lessons: Vec<String> = self
            .played
            .iter()
            .map(|p| {
                let memory: Vec<String> = p
                    .memory
                    .iter()
                    .map(|(wasm, heap)| format!("[{wasm},{heap}]"))
                    .collect();
                let failure = p.failure.as_deref().map_or_else(
                    || "null".to_owned(),
                    |f| format!("\"{}\"", f.replace('"', "'")),
                );
                format!(
                    "{{\"lesson\":\"{}\",\"frames\":{},\"ms\":{:.0},\"worst_unit_error\":{:e},\"restarts\":{},\"memory\":[{}],\"failure\":{failure}}}",
                    p.id,
                    p.frames,
                    p.ms,
                    p.worst,
                    p.restarts,
                    memory.join(",")
                )
            })
            .collect();
        format!(
            "{{\"done\":{},\"frames_per_lesson\":{},\"lessons\":[{}]}}",
            self.done,
            self.frames,
            lessons.join(",")
        )
    }
}
