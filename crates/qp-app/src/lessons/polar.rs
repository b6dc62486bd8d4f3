//! Any quaternion Q = a + V = q(cos Φ + sin Φ N): its q, Φ and N, and what it does to space.
//! Q(0+U)Q* turns U by 2Φ about N and scales it by q² (a similarity); Q(0+U)Q⁻¹ only turns.

use qp_core::{Polar, Quat, Vec3};
use qp_render::{OrbitCamera, Scene};

use super::common;
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::num;
use crate::viewport;

/// Larger than this, the similarity's aeroplane is drawn at this scale (with a note).
const MAX_DRAWN_SCALE: f32 = 3.0;

/// State of the polar-form lesson.
pub struct PolarLesson {
    /// Q as typed, (a, x, y, z): any quaternion, not only unit ones.
    q: [f32; 4],
    /// The vector U that the sandwiches act on.
    u: [f32; 3],
    /// Show U ↦ Q(0+U)Q⁻¹ (the rotation) instead of U ↦ Q(0+U)Q* (the similarity).
    inverse: bool,
    camera: OrbitCamera,
}

impl Default for PolarLesson {
    fn default() -> Self {
        // ½ + ½k: q = 1/√2, Φ = 45°, N = k: a quarter turn about z that halves lengths.
        Self {
            q: [0.5, 0.0, 0.0, 0.5],
            u: [1.3, 0.0, 0.6],
            inverse: false,
            // Farther than the other lessons: the aeroplane may be drawn up to three times larger.
            camera: OrbitCamera {
                distance: 7.0,
                ..OrbitCamera::default()
            },
        }
    }
}

fn fmt_v(s: &Strings, v: Vec3<f32>) -> String {
    num::signed_tuple(s, v.to_array().map(f64::from), 3)
}

impl PolarLesson {
    fn quat(&self) -> Quat<f32> {
        Quat::from_wxyz(self.q)
    }

    /// What the view shows, in words.
    fn told(&self, s: &Strings) -> String {
        let q = self.quat();
        let (Ok(polar), Ok(unit)) = (Polar::from_quat(q), q.normalize()) else {
            return s.polar_zero.to_owned();
        };
        let u = Vec3::from_array(self.u);
        let turned = unit.rotate_sandwich(u);
        let image = if self.inverse {
            turned
        } else {
            turned * polar.scale()
        };
        let told = match (polar.axis, self.inverse) {
            (None, _) => s
                .polar_told_real
                .replace("{scale}", &num::fixed(s, if self.inverse { 1.0 } else { polar.scale() }, 3)),
            (Some(n), true) => s.polar_told_inverse.replace("{n}", &fmt_v(s, n)),
            (Some(n), false) => s
                .polar_told
                .replace("{n}", &fmt_v(s, n))
                .replace("{scale}", &num::fixed(s, polar.scale(), 3)),
        };
        told.replace(
            "{angle}",
            &format!("{}°", num::fixed(s, polar.rotation_angle().to_degrees(), 1)),
        )
        .replace("{u}", &num::signed_tuple(s, self.u.map(f64::from), 2))
        .replace("{image}", &fmt_v(s, image))
    }

    fn scene(&self, polar: Polar<f32>) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        let q = self.quat();
        let Ok(unit) = q.normalize() else {
            return scene;
        };
        let scale = if self.inverse {
            1.0
        } else {
            polar.scale().min(MAX_DRAWN_SCALE)
        };
        let rotation = common::world_from_body(unit);
        // The similarity's aeroplane: the rotation, scaled; the pure rotation stays as a ghost.
        let m = unit.to_mat3() * scale;
        scene
            .items
            .push(common::aeroplane(common::world_from_matrix(&m), 1.0));
        if !self.inverse {
            scene.items.push(common::aeroplane(rotation, 0.22));
        }
        if let Some(n) = polar.axis {
            common::add_axis(&mut scene, n, crate::style::palette::AXIS_N);
        }
        let u = Vec3::from_array(self.u);
        if u.length() > 1e-3 {
            let turned = unit.rotate_sandwich(u);
            let image = if self.inverse { turned } else { turned * scale };
            common::add_vector_and_image(&mut scene, u, image, image.length());
            if let Some(n) = polar.axis {
                let arc = common::swept_arc(n, polar.rotation_angle(), u);
                scene.add_polyline(&arc, 0.012, common::rgba(crate::style::palette::IMAGE));
            }
            if !self.inverse {
                // From the turned U out to U′: the scaling by q².
                scene.add_polyline(
                    &[turned, image],
                    0.01,
                    common::rgba(crate::style::palette::COMPOSED),
                );
            }
        }
        scene
    }

    fn polar_ui(ui: &mut egui::Ui, s: &'static Strings, q: Quat<f32>, p: Polar<f32>) {
        let phi = p.half_angle.to_degrees();
        ui.monospace(format!("q = ‖Q‖ = {}", num::fixed(s, p.norm, 4)));
        ui.monospace(format!(
            "Φ = {}°{} cos Φ = a/q = {}{}sin Φ = ‖V‖/q = {}",
            num::fixed(s, phi, 2),
            s.colon,
            num::signed(s, q.w / p.norm, 4),
            s.list_separator,
            num::fixed(s, q.vector().length() / p.norm, 4)
        ));
        match p.axis {
            Some(n) => {
                ui.monospace(format!("N = V/‖V‖ = V/(q sin Φ) = {}", fmt_v(s, n)));
                let slide = q.vector() / p.norm;
                ui.small(
                    s.polar_slide_slip
                        .replace("{v}", &fmt_v(s, slide))
                        .replace("{len}", &num::fixed(s, slide.length(), 4)),
                );
            }
            None => {
                ui.label(s.polar_no_axis);
            }
        }
        if q.w == 0.0 && p.axis.is_some() {
            ui.label(s.polar_half_turn);
        }
        ui.monospace(format!(
            "q(cos Φ + sin Φ N) = {}",
            common::format_quat(s, p.to_quat())
        ));
    }

    fn maps_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings, p: Polar<f32>) {
        ui.strong(s.polar_u);
        common::number_row(ui, s, &mut self.u, &["x", "y", "z"], -1.5..=1.5);
        ui.radio_value(&mut self.inverse, false, s.polar_with_conjugate);
        ui.radio_value(&mut self.inverse, true, s.polar_with_inverse);
        let q = self.quat();
        let u = Vec3::from_array(self.u);
        let similar = q.rotate_sandwich(u);
        ui.monospace(format!(
            "Q(0+U)Q* = {}, ‖·‖ = {} = q²‖U‖ = {} × {}",
            fmt_v(s, similar),
            num::fixed(s, similar.length(), 4),
            num::fixed(s, p.scale(), 4),
            num::fixed(s, u.length(), 4)
        ));
        if let Ok(rotated) = q.inverse_sandwich(u) {
            ui.monospace(format!(
                "Q(0+U)Q⁻¹ = {}, ‖·‖ = ‖U‖ = {}",
                fmt_v(s, rotated),
                num::fixed(s, rotated.length(), 4)
            ));
        }
        if !self.inverse && p.scale() > MAX_DRAWN_SCALE {
            ui.small(
                s.polar_drawn_smaller
                    .replace("{max}", &num::fixed(s, MAX_DRAWN_SCALE, 0))
                    .replace("{scale}", &num::fixed(s, p.scale(), 2)),
            );
        }
    }
}

impl Lesson for PolarLesson {
    fn key_values(&self, s: &'static Strings) -> Vec<egui::RichText> {
        let Ok(p) = Polar::from_quat(self.quat()) else {
            return vec![egui::RichText::new(s.polar_zero)];
        };
        let mut lines = vec![egui::RichText::new(format!(
            "q = {}, Φ = {}°, q² = {}",
            num::fixed(s, p.norm, 3),
            num::fixed(s, p.half_angle.to_degrees(), 1),
            num::fixed(s, p.scale(), 3)
        ))];
        if let Some(n) = p.axis {
            lines.push(egui::RichText::new(format!("N = {}", fmt_v(s, n))));
        }
        lines
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.polar_intro);
        ui.strong("Q = a + V = a + xi + yj + zk");
        common::number_row(ui, s, &mut self.q, &["a", "i", "j", "k"], -10.0..=10.0);
        let q = self.quat();
        match Polar::from_quat(q) {
            Ok(p) => {
                Self::polar_ui(ui, s, q, p);
                ui.separator();
                self.maps_ui(ui, s, p);
            }
            Err(_) => {
                ui.colored_label(ui.visuals().error_fg_color, s.polar_zero);
            }
        }
        ui.separator();
        egui::CollapsingHeader::new(s.legend)
            .default_open(true)
            .show(ui, |ui| {
                ui.label(s.legend_axes);
                ui.label(s.legend_axis_n);
                ui.label(s.polar_legend);
            });
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        if !cx.has_renderer {
            ui.centered_and_justified(|ui| ui.label(cx.s.no_gpu));
            return;
        }
        let size = ui.available_size();
        let scene = Polar::from_quat(self.quat()).map_or_else(
            |_| {
                let mut scene = Scene::default();
                scene.add_world_axes(1.7);
                scene
            },
            |p| self.scene(p),
        );
        let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
        crate::a11y::describe_view(ui, cx.s, &view, || self.told(cx.s));
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.floats("q", &mut self.q, -10.0..=10.0);
        v.floats("u", &mut self.u, -1.5..=1.5);
        v.flag("inv", &mut self.inverse);
        crate::lesson::visit_camera(v, "c", &mut self.camera);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_halves_and_turns_a_quarter() {
        let lesson = PolarLesson::default();
        let p = Polar::from_quat(lesson.quat()).unwrap();
        assert!((p.scale() - 0.5).abs() < 1e-6);
        assert!((p.rotation_angle().to_degrees() - 90.0).abs() < 1e-4);
        let image = lesson.quat().rotate_sandwich(Vec3::new(1.0, 0.0, 0.0));
        assert!((image - Vec3::new(0.0, 0.5, 0.0)).length() < 1e-6, "{image:?}");
    }
}
