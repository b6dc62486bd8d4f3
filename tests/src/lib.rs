//! Shared helpers for the integration tests: a lavapipe render state and snapshot options.
//!
//! Snapshots are compared with kittest's perceptual diff; [`SNAPSHOT_THRESHOLD`] is the
//! per-pixel colour distance above which a pixel counts as different, and
//! [`MAX_FAILED_PIXELS`] how many such pixels are tolerated. Update the golden PNGs with
//! `cargo xtask update-snapshots`.

use std::path::PathBuf;

/// Per-pixel difference tolerated by snapshot comparisons (kittest's default is 0.6).
pub const SNAPSHOT_THRESHOLD: f32 = 0.6;
/// Pixels allowed over the threshold (antialiased edges may flip between Mesa builds).
pub const MAX_FAILED_PIXELS: usize = 40;

/// Where the golden PNGs live: `tests/snapshots/` at the repository root.
#[must_use]
pub fn snapshot_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("snapshots")
}

/// Snapshot options used by every snapshot test.
#[must_use]
pub fn snapshot_options() -> egui_kittest::SnapshotOptions {
    egui_kittest::SnapshotOptions::new()
        .threshold(SNAPSHOT_THRESHOLD)
        .max_failed_pixels(MAX_FAILED_PIXELS)
        .output_path(snapshot_dir())
}

/// A wgpu render state on Mesa's lavapipe.
///
/// # Panics
/// Panics if the adapter is not llvmpipe: a real GPU or another fallback would make
/// snapshots differ for reasons that have nothing to do with the code.
#[must_use]
pub fn lavapipe_render_state() -> egui_wgpu::RenderState {
    let rs = egui_kittest::wgpu::create_render_state(
        egui_kittest::wgpu::default_wgpu_setup(),
        egui_wgpu::RendererOptions::PREDICTABLE,
    );
    let info = rs.adapter.get_info();
    assert!(
        info.name.contains("llvmpipe") && info.backend == wgpu::Backend::Vulkan,
        "expected Mesa's llvmpipe on Vulkan, got {:?} on {:?}; install mesa-vulkan-drivers",
        info.name,
        info.backend
    );
    rs
}

/// A kittest harness of `app` at `size` points, drawing on `render_state`, set up as the page is (theme, fonts).
#[must_use]
pub fn app_harness(
    app: qp_app::PlaygroundApp,
    size: (f32, f32),
    render_state: egui_wgpu::RenderState,
) -> egui_kittest::Harness<'static, qp_app::PlaygroundApp> {
    egui_kittest::Harness::builder()
        .with_size(egui::vec2(size.0, size.1))
        .with_context_setup(qp_app::setup_context)
        .renderer(egui_kittest::wgpu::WgpuTestRenderer::from_render_state(
            render_state,
        ))
        .build_ui_state(|ui, app: &mut qp_app::PlaygroundApp| app.ui(ui), app)
}

/// Drags the pointer from `from` to `to` in a few frames, as a hand does.
pub fn drag(
    h: &mut egui_kittest::Harness<'static, qp_app::PlaygroundApp>,
    from: egui::Pos2,
    to: egui::Pos2,
) {
    h.hover_at(from);
    h.run_steps(1);
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=4 {
        h.hover_at(from + (to - from) * (k as f32 / 4.0));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(1);
}

/// One frame of a finger's events as eframe's web runner sends them for one touch event
/// (a pointer event and a touch), `dt` seconds after the frame before.
fn finger(
    h: &mut egui_kittest::Harness<'static, qp_app::PlaygroundApp>,
    phase: egui::TouchPhase,
    pos: egui::Pos2,
    dt: f64,
) {
    let button = |pressed| egui::Event::PointerButton {
        pos,
        button: egui::PointerButton::Primary,
        pressed,
        modifiers: egui::Modifiers::NONE,
    };
    let mut events = match phase {
        egui::TouchPhase::Start => vec![button(true)],
        egui::TouchPhase::Move => vec![egui::Event::PointerMoved(pos)],
        egui::TouchPhase::End | egui::TouchPhase::Cancel => {
            vec![button(false), egui::Event::PointerGone]
        }
    };
    events.push(egui::Event::Touch {
        device_id: egui::TouchDeviceId(1),
        id: egui::TouchId(0),
        phase,
        pos,
        force: None,
    });
    // All in one frame, at a finger's pace (the harness's own steps are a quarter second).
    let now = h.ctx.input(|i| i.time);
    let input = h.input_mut();
    input.time = Some(now + dt);
    input.events.extend(events);
    h.step();
    h.input_mut().time = None;
}

/// A finger put down at `from`, moved to `to` in `steps` frames, and lifted.
pub fn swipe(
    h: &mut egui_kittest::Harness<'static, qp_app::PlaygroundApp>,
    from: egui::Pos2,
    to: egui::Pos2,
    steps: usize,
) {
    finger(h, egui::TouchPhase::Start, from, 0.02);
    for k in 1..=steps {
        #[expect(clippy::cast_precision_loss, reason = "a few steps")]
        let along = k as f32 / steps as f32;
        finger(h, egui::TouchPhase::Move, from + (to - from) * along, 0.02);
    }
    finger(h, egui::TouchPhase::End, to, 0.02);
    h.run_steps(2);
}

/// A finger's quick tap at `pos` (two in a row are a double tap).
pub fn tap(h: &mut egui_kittest::Harness<'static, qp_app::PlaygroundApp>, pos: egui::Pos2) {
    finger(h, egui::TouchPhase::Start, pos, 0.02);
    finger(h, egui::TouchPhase::End, pos, 0.08);
}
