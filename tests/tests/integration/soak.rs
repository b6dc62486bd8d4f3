//! A long play: every animated lesson plays frame after frame (kittest, lavapipe installed;
//! the scenes are built every frame, the pictures not rendered). Every frame, each rotation
//! drawn is unit within 1e-6 (f32) and the timeline's t is within [0, end]; the process's
//! resident memory is read at the start, the middle and the end and must stay flat.
//!
//! `cargo xtask test` plays [`FRAMES_PER_LESSON`] frames per lesson; `cargo xtask soak
//! --frames N` plays N (`QP_SOAK_FRAMES`), in the lesson `QP_SOAK_LESSON` alone if set.

use qp_app::command::Command;
use qp_app::i18n::Lang;
use qp_app::{GpuInfo, PlaygroundApp};

/// Frames per lesson in the bounded run of `cargo xtask test`.
const FRAMES_PER_LESSON: usize = 2000;
/// The largest |‖q‖ − 1| allowed of a rotation drawn (f32).
const UNIT_TOLERANCE: f32 = 1e-6;
/// How much the resident memory may grow from the first reading (after a warm-up) to the last.
const MEMORY_GROWTH_MAX: u64 = 16 << 20;

/// The process's resident memory, bytes (Linux's `/proc/self/status`).
fn resident_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|status| {
            let line = status.lines().find(|l| l.starts_with("VmRSS:"))?;
            let kib: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
            Some(kib * 1024)
        })
        .unwrap_or(0)
}

#[test]
fn every_animated_lesson_plays_on_with_unit_rotations_t_in_range_and_flat_memory() {
    let frames = std::env::var("QP_SOAK_FRAMES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(FRAMES_PER_LESSON);
    let only = std::env::var("QP_SOAK_LESSON").ok();
    let alone = std::env::var("QP_SOAK_FRAMES").is_ok();
    let ids = PlaygroundApp::new(Lang::En, GpuInfo::default()).animated_lesson_ids();
    let mut failures = Vec::new();
    for id in ids {
        if only.as_deref().is_some_and(|o| o != id) {
            continue;
        }
        let render_state = qp_tests::lavapipe_render_state();
        let mut app = PlaygroundApp::new(Lang::En, GpuInfo::install(&render_state));
        assert!(app.select_lesson(id), "{id}");
        app.set_playing(true);
        let mut h = qp_tests::app_harness(app, (960.0, 600.0), render_state);
        let started = std::time::Instant::now();
        let (mut worst, mut memory, mut restarts) = (0.0_f32, Vec::new(), 0);
        let warm_up = (frames / 100).max(10);
        for frame in 0..frames {
            if !h.state().timeline().is_some_and(|t| t.playing) {
                // A lesson that does not loop stops at its end: play it again from the start.
                h.state_mut().command(Command::Seek(0.0));
                h.state_mut().command(Command::Play);
                restarts += 1;
            }
            h.step();
            let error = qp_app::lessons::take_worst_unit_error();
            worst = worst.max(error);
            // NaN fails too.
            if error.is_nan() || error > UNIT_TOLERANCE {
                failures.push(format!(
                    "{id}, frame {frame}: a rotation drawn has |‖q‖ − 1| = {error:e}"
                ));
                break;
            }
            if let Some(t) = h.state().timeline()
                && !(t.t.is_finite() && (0.0..=t.end).contains(&t.t))
            {
                failures.push(format!(
                    "{id}, frame {frame}: t = {} outside [0, {}]",
                    t.t, t.end
                ));
                break;
            }
            if frame == warm_up || frame == frames / 2 || frame + 1 == frames {
                memory.push(resident_bytes());
            }
        }
        let mib = |b: &u64| format!("{:.1}", *b as f64 / f64::from(1 << 20));
        println!(
            "soak: {id}: {frames} frames in {:.1} s, worst |‖q‖ − 1| = {worst:e}, {restarts} restarts, resident memory (MiB) at start, middle, end: {}",
            started.elapsed().as_secs_f64(),
            memory.iter().map(mib).collect::<Vec<_>>().join(", ")
        );
        // Alone in its process (the long run), the memory is the soak's; within the suite,
        // other tests' threads allocate beside it and only the figures are printed.
        if alone
            && let (Some(first), Some(last)) = (memory.first(), memory.last())
            && last.saturating_sub(*first) > MEMORY_GROWTH_MAX
        {
            failures.push(format!(
                "{id}: resident memory grew from {} to {} MiB",
                mib(first),
                mib(last)
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
