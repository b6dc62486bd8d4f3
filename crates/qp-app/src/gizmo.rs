//! A sphere gizmo to pick a direction (a rotation axis) by dragging a point on a ball.
//!
//! The ball is seen from the same orbit camera as the 3D view, so "towards me" on the
//! gizmo is "towards me" in the viewport. Dragging places the point on the front
//! hemisphere; the flip button reaches the back one.

use qp_render::OrbitCamera;

/// The camera's right, up and towards-viewer unit vectors (z is up in the world).
fn basis(camera: &OrbitCamera) -> ([f32; 3], [f32; 3], [f32; 3]) {
    let e = camera.eye();
    let len = (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt().max(1e-6);
    let back = [e[0] / len, e[1] / len, e[2] / len];
    // right = forward × up, with forward = −back and up = +z.
    let r = [-back[1], back[0], 0.0];
    let rl = (r[0] * r[0] + r[1] * r[1]).sqrt().max(1e-6);
    let right = [r[0] / rl, r[1] / rl, 0.0];
    // up = right × forward.
    let f = [-back[0], -back[1], -back[2]];
    let up = [
        right[1] * f[2] - right[2] * f[1],
        right[2] * f[0] - right[0] * f[2],
        right[0] * f[1] - right[1] * f[0],
    ];
    (right, up, back)
}

fn dot(a: [f32; 3], b: [f32; 3]) -> f32 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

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
    let (right, up, back) = basis(camera);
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
        *direction = [0, 1, 2].map(|i| sx * right[i] + sy * up[i] + sz * back[i]);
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
    let project = |w: [f32; 3]| {
        egui::pos2(
            center.x + dot(w, right) * radius,
            center.y - dot(w, up) * radius,
        )
    };
    for (i, (name, color)) in [
        ("x", (229, 72, 77)),
        ("y", (70, 167, 88)),
        ("z", (62, 123, 250)),
    ]
    .into_iter()
    .enumerate()
    {
        let mut w = [0.0; 3];
        w[i] = 1.0;
        let c = egui::Color32::from_rgb(color.0, color.1, color.2);
        painter.line_segment([center, project(w)], (1.5, c));
        painter.text(
            project(w),
            egui::Align2::CENTER_CENTER,
            name,
            egui::FontId::proportional(crate::style::BODY_SIZE),
            c,
        );
    }
    let len = dot(*direction, *direction).sqrt();
    if len > 1e-6 && len.is_finite() {
        let n = direction.map(|v| v / len);
        let p = project(n);
        let color = egui::Color32::from_rgb(255, 210, 63);
        painter.line_segment([center, p], (2.0, color));
        if dot(n, back) >= 0.0 {
            painter.circle_filled(p, 5.0, color);
        } else {
            // Behind the ball: a hollow marker.
            painter.circle_stroke(p, 5.0, (2.0, color));
        }
    }
    changed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_basis_is_orthonormal_and_right_handed() {
        let (r, u, b) = basis(&OrbitCamera::default());
        for v in [r, u, b] {
            assert!((dot(v, v) - 1.0).abs() < 1e-5);
        }
        assert!(dot(r, u).abs() < 1e-5 && dot(r, b).abs() < 1e-5 && dot(u, b).abs() < 1e-5);
        // right × up = back (towards the viewer).
        let c = [
            r[1] * u[2] - r[2] * u[1],
            r[2] * u[0] - r[0] * u[2],
            r[0] * u[1] - r[1] * u[0],
        ];
        assert!(dot(c, b) > 0.999);
    }
}
