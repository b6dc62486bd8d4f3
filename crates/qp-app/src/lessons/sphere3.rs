//! The 3-sphere: unit quaternions drawn in 3D by stereographic projection.
//!
//! Unit quaternions w² + x² + y² + z² = 1 form a 3-sphere in 4D. Projecting from a pole P
//! onto the 3-space orthogonal to it keeps circles circles: the slerp path (an arc of a
//! great circle) is an arc of a circle, and the rotations about one axis,
//! cos(θ/2) + sin(θ/2) N, trace a great circle through 1 and −1.

use qp_core::{Path, Quat, Vec3, interp};
use qp_render::{DrawItem, OrbitCamera, Scene};

use super::common::{self, AxisAngleInput, format_quat};
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::style::palette;
use crate::timeline::Timeline;
use crate::viewport;

/// Points farther than this from the origin are not drawn (the pole itself goes to infinity).
const FAR: f32 = 7.0;

/// State of the 3-sphere lesson.
pub struct Sphere3Lesson {
    start: AxisAngleInput,
    end: AxisAngleInput,
    /// Project from −k (1 and −1 are then both visible) instead of from −1 (1 at the origin).
    from_minus_k: bool,
    pub(super) timeline: Timeline,
    camera: OrbitCamera,
}

impl Default for Sphere3Lesson {
    fn default() -> Self {
        Self {
            start: AxisAngleInput::new([1.0, 0.0, 0.0], 60.0),
            end: AxisAngleInput::new([0.0, 1.0, 1.0], 150.0),
            from_minus_k: true,
            timeline: Timeline::new(1.0, 0.25, 0.05),
            camera: OrbitCamera {
                distance: 5.5,
                ..OrbitCamera::default()
            },
        }
    }
}

impl Sphere3Lesson {
    /// Stereographic projection of a unit quaternion from the chosen pole; `None` near the pole.
    fn project(&self, q: Quat<f32>) -> Option<Vec3<f32>> {
        let p = if self.from_minus_k {
            q.stereographic_from_minus_k(1e-4)
        } else {
            q.stereographic(1e-4)
        };
        p.filter(|p| p.length() < FAR)
    }

    /// A curve on S³, projected, cut where it runs off to infinity.
    fn add_curve(
        &self,
        scene: &mut Scene,
        points: impl Iterator<Item = Quat<f32>>,
        r: f32,
        color: egui::Color32,
    ) {
        let mut run: Vec<Vec3<f32>> = Vec::new();
        for q in points {
            if let Some(p) = self.project(q) {
                run.push(p);
            } else if run.len() > 1 {
                scene.add_polyline(&run, r, common::rgba(color));
                run.clear();
            } else {
                run.clear();
            }
        }
        if run.len() > 1 {
            scene.add_polyline(&run, r, common::rgba(color));
        }
    }

    fn current(&self) -> Quat<f32> {
        let (a, b) = (self.start.quat.cast::<f64>(), self.end.quat.cast::<f64>());
        interp::slerp(a, b, f64::from(self.timeline.t), Path::Shortest).cast()
    }

    /// What the view shows, in words.
    fn told(&self, s: &Strings) -> String {
        let pole = if self.from_minus_k { "−k" } else { "−1" };
        if self.timeline.playing {
            return s.sphere3_told_playing.replace("{pole}", pole);
        }
        s.sphere3_told
            .replace("{pole}", pole)
            .replace("{q}", &format_quat(s, self.current()))
            .replace("{t}", &crate::num::fixed(s, self.timeline.t, 2))
            .replace("{q0}", &format_quat(s, self.start.quat))
            .replace("{q1}", &format_quat(s, self.end.quat))
    }

    fn scene(&self) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.2);
        // The unit sphere: the quaternions with z = 0 (from −k) or w = 0, the half-turns (from −1).
        common::add_sphere_shell(&mut scene);
        let one = Quat::identity();
        let q0 = self.start.quat;
        let q1 = self.end.quat;
        // The great circle of rotations about q0's axis, through 1 and −1 (θ from 0 to 4π).
        let about = interp::rotations_about(self.start.unit_axis());
        let family = (0..=400).map(|i| about.at(i as f32 / 400.0 * std::f32::consts::TAU));
        self.add_curve(&mut scene, family, 0.012, palette::AXIS_N);
        // The whole great circle through q0 and q1 (dim), and the slerp arc (bright).
        let (a, b) = (q0.cast::<f64>(), q1.cast::<f64>());
        let b = if a.dot(b) < 0.0 { -b } else { b };
        if let Some(circle) = interp::GreatCircle::through(a, b, 1e-6) {
            let whole = (0..=400)
                .map(|i| circle.at(f64::from(i) / 400.0 * std::f64::consts::TAU).cast());
            self.add_curve(
                &mut scene,
                whole,
                0.008,
                palette::GREAT_CIRCLE,
            );
        }
        let arc =
            (0..=100).map(|i| interp::slerp(a, b, f64::from(i) / 100.0, Path::Shortest).cast());
        self.add_curve(&mut scene, arc, 0.022, palette::SLERP);
        let q = self.current();
        for (point, color, r) in [
            (one, palette::PLUS_ONE, 0.07),
            (-one, palette::MINUS_ONE, 0.07),
            (q0, palette::Q0, 0.08),
            (q1, palette::Q1, 0.08),
            (q, palette::Q_NOW, 0.11),
            (-q, palette::MINUS_Q_NOW, 0.11),
        ] {
            if let Some(p) = self.project(point) {
                scene
                    .items
                    .push(DrawItem::sphere(p, r, common::rgba(color), true));
            }
        }
        scene
    }
}

impl Lesson for Sphere3Lesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.sphere3_intro);
        ui.add_space(4.0);
        ui.radio_value(&mut self.from_minus_k, true, s.pole_minus_k);
        ui.radio_value(&mut self.from_minus_k, false, s.pole_minus_one);
        ui.separator();
        ui.strong(s.start_orientation);
        self.start.ui(ui, s, "s3_start", &self.camera);
        ui.strong(s.end_orientation);
        self.end.ui(ui, s, "s3_end", &self.camera);
        self.timeline.ui(ui, s, "t");
        let q = self.current();
        ui.monospace(format!("q(t) = {}", format_quat(s, q)));
        ui.monospace(format!("-q(t) = {}", format_quat(s, -q)));
        ui.separator();
        for line in [
            s.sphere3_legend_points,
            s.sphere3_legend_arc,
            s.sphere3_legend_family,
            s.sphere3_legend_minus,
            s.sphere3_legend_sphere,
        ] {
            ui.small(line);
        }
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        if !cx.has_renderer {
            ui.centered_and_justified(|ui| ui.label(cx.s.no_gpu));
            return;
        }
        let size = ui.available_size();
        let scene = self.scene();
        let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
        crate::a11y::describe_view(ui, cx.s, &view, || self.told(cx.s));
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        common::visit_turn(v, "a", &mut self.start);
        common::visit_turn(v, "b", &mut self.end);
        v.flag("pk", &mut self.from_minus_k);
        self.timeline.visit_link(v);
        crate::lesson::visit_camera(v, "c", &mut self.camera);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_about_one_axis_project_to_a_circle_through_1_and_minus_1() {
        let lesson = Sphere3Lesson::default();
        let n = lesson.start.unit_axis();
        // From −k, with the axis x: the points (cos h, sin h, 0) — the unit circle.
        for i in 0..50 {
            let h = i as f32 / 50.0 * std::f32::consts::TAU;
            let q = Quat::new(h.cos(), h.sin() * n[0], h.sin() * n[1], h.sin() * n[2]);
            let p = lesson.project(q).expect("finite");
            assert!((p.length() - 1.0).abs() < 1e-5 && p.z.abs() < 1e-6, "{p:?}");
        }
        assert_eq!(lesson.project(Quat::identity()), Some(Vec3::X));
    }

    #[test]
    fn from_minus_one_the_identity_is_the_origin_and_half_turns_the_unit_sphere() {
        let lesson = Sphere3Lesson {
            from_minus_k: false,
            ..Sphere3Lesson::default()
        };
        assert_eq!(lesson.project(Quat::identity()), Some(Vec3::ZERO));
        assert_eq!(lesson.project(-Quat::identity()), None);
        let half = Quat::new(0.0, 0.6, 0.0, 0.8);
        let p = lesson.project(half).expect("finite");
        assert!((p.length() - 1.0).abs() < 1e-6 && p.y == 0.0, "{p:?}");
    }
}
