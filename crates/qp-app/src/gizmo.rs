//! A sphere gizmo to pick a direction (a rotation axis) by dragging a point on a ball.
//!
//! The ball is seen from the same orbit camera as the 3D view, so "towards me" on the
//! gizmo is "towards me" in the viewport. Dragging places the point on the front
//! hemisphere; the flip button reaches the back one.

use qp_core::Vec3;
use qp_render::OrbitCamera;

use crate::style::palette;

/// Shows the gizmo (`size` points wide) and edits `direction` (any length, treated as a direction).
///
/// Returns true when the direction changed; the result is always a unit vector then.
pub fn direction_gizmo(
    ui: &mut egui::Ui,
    label: &str,
    size: f32,
    camera: &OrbitCamera,
    direction: &mut [f32; 3],
) -> bool {
    let (rect, response) =
        ui.allocate_exact_size(egui::vec2(size, size), egui::Sense::click_and_drag());
    let owned = label.to_owned();
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Slider, true, &owned));
    let [right, up, back] = camera.view_basis();
    let center = rect.center();
    let radius = size * 0.42;
    let mut changed = false;
    if let Some(pos) = response.interact_pointer_pos()
        && (response.dragged() || response.clicked())
    {
        let sx = (pos.x - center.x) / radius;
        let sy = -(pos.y - center.y) / radius;
        let r2 = sx * sx + sy * sy;
        // Outside the disk the point slides along the rim.
        let (sx, sy, sz) = if r2 >= 1.0 {
            let r = r2.sqrt();
            (sx / r, sy / r, 0.0)
        } else {
            (sx, sy, (1.0 - r2).sqrt())
        };
        *direction = (right * sx + up * sy + back * sz).to_array();
        changed = true;
    }
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    painter.circle(
        center,
        radius,
        visuals.extreme_bg_color,
        (1.0, visuals.weak_text_color()),
    );
    let project = |w: Vec3<f32>| {
        egui::pos2(
            center.x + w.dot(right) * radius,
            center.y - w.dot(up) * radius,
        )
    };
    for ((name, c), w) in
        ["x", "y", "z"]
            .into_iter()
            .zip(palette::WORLD_AXES)
            .zip([Vec3::X, Vec3::Y, Vec3::Z])
    {
        painter.line_segment([center, project(w)], (1.5, c));
        painter.text(
            project(w),
            egui::Align2::CENTER_CENTER,
            name,
            crate::style::view_font(painter.ctx(), crate::style::BODY_SIZE),
            c,
        );
    }
    let d = Vec3::from_array(*direction);
    let len = d.length();
    if len > 1e-6 && len.is_finite() {
        let n = d / len;
        let p = project(n);
        let color = palette::AXIS_N;
        painter.line_segment([center, p], (2.0, color));
        if n.dot(back) >= 0.0 {
            painter.circle_filled(p, 5.0, color);
        } else {
            // Behind the ball: a hollow marker.
            painter.circle_stroke(p, 5.0, (2.0, color));
        }
    }
    changed
}
