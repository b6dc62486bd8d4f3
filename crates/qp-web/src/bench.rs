//! The page's benchmark mode (`?bench`): each animated lesson plays for 600 frames, then rests.
//!
//! For every lesson it records two times per frame in wasm: the whole frame as eframe
//! measures it (the app's pass, egui's tessellation and the wgpu calls that hand the frame
//! to the browser), and the app's pass alone (lesson logic, scene building, layout). It
//! reports their median and 99th percentile, then pauses the lesson, waits for a second
//! without a frame, and counts the repaints over the next 3 s of rest (the reactive page
//! should draw none). After each lesson the results so far go to the canvas's `data-bench`
//! attribute as JSON, which `cargo xtask bench-web` prints as they come, so a run cut short
//! still yields the lessons it finished. It also sets the performance marks
//! `qp-bench-start:<lesson>` and `qp-bench-end:<lesson>` around each lesson's measured frames,
//! so that `bench-web` can read each frame's thread CPU time from a Chrome trace (the page can
//! only read a wall clock, which also counts the time the OS gave its core to another thread).
//!
//! Before measuring, every lesson plays [`WARM_UP_FRAMES`] unmeasured frames: the page's
//! first minutes are slower (the likely cause, not verified: V8 recompiling the wasm's hot
//! functions with its optimising tier, in the background on the same two cores), and the
//! lessons measured first paid for it.

use std::time::Duration;

use qp_app::PlaygroundApp;

/// Frames measured per lesson.
const FRAMES: usize = 600;
/// The rest window starts after this long without a frame: at 1–2 frames/s under a
/// software GPU, a frame asked for while playing can still arrive well after the pause.
const SETTLE: Duration = Duration::from_secs(1);
/// A frame this close to the wake-up the benchmark asked for is that wake-up (timers are
/// not exact).
const WAKE_UP_SLACK_MS: f64 = 25.0;
/// If frames keep coming, rest is measured anyway after this long (and its count shows it).
const SETTLE_MAX: Duration = Duration::from_secs(15);
/// Rest window during which repaints are counted.
const REST: Duration = Duration::from_secs(3);
/// Frames each lesson plays, unmeasured, before the first is measured. Without a warm-up
/// the first lesson measured had the worst p99 in every run (10.9–12.5 ms), and all six
/// were faster once the page had run for a few minutes.
const WARM_UP_FRAMES: usize = 300;

enum Phase {
    /// Unmeasured frames, `frames` of them so far in the `lesson`-th lesson.
    WarmUp {
        lesson: usize,
        frames: usize,
    },
    Animate,
    Settle {
        until: f64,
        give_up: f64,
        paused_at: f64,
    },
    /// `settle_ms`: from the pause to the start of the rest window.
    Rest {
        until: f64,
        frames: u32,
        settle_ms: f64,
    },
}

/// Benchmark state, advanced once per frame.
pub struct Bench {
    /// The animated lessons, in the side panel's order.
    ids: Vec<&'static str>,
    /// The lesson being measured (an index into `ids`).
    lesson: usize,
    phase: Phase,
    frame_ms: Vec<f64>,
    app_ms: Vec<f64>,
    results: Vec<String>,
    done: bool,
    /// The accessibility mirror's work over the lesson's measured frames.
    tree_work: crate::a11y::Work,
}

fn percentile(sorted: &[f64], p: f64) -> f64 {
    let i = ((sorted.len() as f64 - 1.0) * p).round() as usize;
    sorted[i.min(sorted.len() - 1)]
}

impl Bench {
    /// Starts the warm-up with the first lesson playing.
    pub fn new(app: &mut PlaygroundApp) -> Self {
        let ids = app.animated_lesson_ids();
        app.select_lesson(ids[0]);
        app.set_playing(true);
        Self {
            ids,
            lesson: 0,
            phase: Phase::WarmUp {
                lesson: 0,
                frames: 0,
            },
            frame_ms: Vec::with_capacity(FRAMES),
            app_ms: Vec::with_capacity(FRAMES),
            results: Vec::new(),
            done: false,
            tree_work: crate::a11y::Work::default(),
        }
    }

    /// Records one frame: `app_ms` for the app's pass of this frame, `previous_frame_ms` for
    /// eframe's whole previous frame. Returns the JSON report whenever a lesson is finished.
    pub fn after_frame(
        &mut self,
        app: &mut PlaygroundApp,
        ctx: &egui::Context,
        app_ms: f64,
        previous_frame_ms: Option<f64>,
        now_ms: f64,
    ) -> Option<String> {
        if self.done {
            return None;
        }
        match &mut self.phase {
            Phase::WarmUp { lesson, frames } => {
                *frames += 1;
                if *frames >= WARM_UP_FRAMES {
                    app.set_playing(false);
                    *lesson += 1;
                    *frames = 0;
                    if let Some(&id) = self.ids.get(*lesson) {
                        app.select_lesson(id);
                        app.set_playing(true);
                    } else {
                        app.select_lesson(self.ids[0]);
                        app.set_playing(true);
                        self.phase = Phase::Animate;
                    }
                }
                ctx.request_repaint();
            }
            Phase::Animate => {
                if self.app_ms.is_empty() {
                    // Trace marks: `cargo xtask bench-web` reads the thread CPU time of the
                    // animation frames between them from a Chrome trace.
                    crate::marks::mark(&format!("qp-bench-start:{}", self.ids[self.lesson]));
                    let _ = crate::a11y::take_work();
                }
                // The first frame's predecessor belongs to the previous lesson's rest.
                if !self.app_ms.is_empty()
                    && let Some(ms) = previous_frame_ms
                {
                    self.frame_ms.push(ms);
                }
                if self.app_ms.len() < FRAMES {
                    self.app_ms.push(app_ms);
                }
                if self.frame_ms.len() >= FRAMES {
                    crate::marks::mark(&format!("qp-bench-end:{}", self.ids[self.lesson]));
                    self.tree_work = crate::a11y::take_work();
                    app.set_playing(false);
                    self.phase = Phase::Settle {
                        until: now_ms + SETTLE.as_secs_f64() * 1e3,
                        give_up: now_ms + SETTLE_MAX.as_secs_f64() * 1e3,
                        paused_at: now_ms,
                    };
                    ctx.request_repaint_after(SETTLE);
                } else {
                    ctx.request_repaint();
                }
            }
            Phase::Settle {
                until,
                give_up,
                paused_at,
            } => {
                if now_ms < *until - WAKE_UP_SLACK_MS && now_ms < *give_up {
                    // Not the benchmark's wake-up: the page is still drawing, wait on.
                    *until = now_ms + SETTLE.as_secs_f64() * 1e3;
                }
                if now_ms >= *until - WAKE_UP_SLACK_MS || now_ms >= *give_up {
                    self.phase = Phase::Rest {
                        until: now_ms + REST.as_secs_f64() * 1e3,
                        frames: 0,
                        settle_ms: now_ms - *paused_at,
                    };
                    ctx.request_repaint_after(REST);
                } else {
                    ctx.request_repaint_after(Duration::from_secs_f64(
                        (*until - now_ms).max(1.0) / 1e3,
                    ));
                }
            }
            Phase::Rest {
                until,
                frames,
                settle_ms,
            } => {
                if now_ms < *until {
                    // A repaint the benchmark did not ask for.
                    *frames += 1;
                    ctx.request_repaint_after(Duration::from_secs_f64(
                        (*until - now_ms).max(1.0) / 1e3,
                    ));
                } else {
                    let mut whole = std::mem::take(&mut self.frame_ms);
                    whole.sort_by(f64::total_cmp);
                    let mut own = std::mem::take(&mut self.app_ms);
                    own.sort_by(f64::total_cmp);
                    self.results.push(format!(
                        "{{\"lesson\":\"{}\",\"frames\":{},\"median_ms\":{:.3},\"p99_ms\":{:.3},\"max_ms\":{:.3},\"app_median_ms\":{:.3},\"app_p99_ms\":{:.3},\"paused_repaints\":{},\"settle_ms\":{:.0},\"trees\":{},\"changed_nodes\":{},\"mirror_ms\":{:.1}}}",
                        self.ids[self.lesson],
                        whole.len(),
                        percentile(&whole, 0.5),
                        percentile(&whole, 0.99),
                        whole.last().copied().unwrap_or(0.0),
                        percentile(&own, 0.5),
                        percentile(&own, 0.99),
                        frames,
                        settle_ms,
                        self.tree_work.trees,
                        self.tree_work.changed,
                        self.tree_work.ms
                    ));
                    self.lesson += 1;
                    self.done = self.lesson == self.ids.len();
                    let report = format!(
                        "{{\"done\":{},\"lessons\":[{}]}}",
                        self.done,
                        self.results.join(",")
                    );
                    if self.done {
                        return Some(report);
                    }
                    app.select_lesson(self.ids[self.lesson]);
                    app.set_playing(true);
                    self.phase = Phase::Animate;
                    ctx.request_repaint();
                    return Some(report);
                }
            }
        }
        None
    }
}
