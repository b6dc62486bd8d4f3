//! Rotation by a quaternion: Q = cos Φ + sin Φ N turns space by 2Φ about N.

use qp_core::{Quat, Vec3};
use qp_render::{OrbitCamera, Scene};

use super::common;
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::timeline::Timeline;
use crate::viewport;

/// State of the rotation lesson.
pub struct RotationLesson {
    /// The axis as typed (not necessarily unit).
    axis_input: [f32; 3],
    /// The last valid entry, which the link carries (a refused one stays in the fields only).
    axis_entry: [f32; 3],
    /// The last valid unit axis N.
    axis: Vec3<f32>,
    /// The rotation angle 2Φ in degrees as the timeline's time (as typed and as linked;
    /// radians are derived), over [0, 720°): the object is home at 360°, the quaternion
    /// only at 720°. Its speed is in degrees per second; a step is 15°.
    pub(super) timeline: Timeline,
    camera: OrbitCamera,
    error: Option<&'static str>,
    /// Show −Q instead of Q: the same rotation (double cover).
    negate: bool,
    /// The vector U that the sandwich Q(0+U)Q* turns into U'.
    u: [f32; 3],
    /// "Predict, then reveal": U′ hidden until predicted.
    predict: common::Prediction<3>,
}

impl Default for RotationLesson {
    fn default() -> Self {
        let axis_input = [1.0, 1.0, 1.0];
        Self {
            axis_input,
            axis_entry: axis_input,
            axis: Vec3::new(1.0, 1.0, 1.0)
                .normalize()
                .unwrap_or(Vec3::new(0.0, 0.0, 1.0)),
            timeline: Timeline {
                t: 40.0,
                ..Timeline::new(720.0, 45.0, 15.0)
            },
            camera: OrbitCamera::default(),
            error: None,
            negate: false,
            u: [0.0, 1.3, 0.5],
            predict: common::Prediction::default(),
        }
    }
}

impl RotationLesson {
    /// What the view shows, in words (not the angle while it changes every frame).
    fn told(&self, s: &Strings) -> String {
        let n = crate::num::signed_tuple(s, self.axis.to_array().map(f64::from), 3);
        if self.timeline.playing {
            return s.rot_view_playing.replace("{n}", &n);
        }
        let told = if self.predict.hides() {
            s.rot_view_told_predicting
        } else {
            s.rot_view_told
        };
        told.replace("{angle}", &format!("{}°", crate::num::fixed(s, self.timeline.t, 1)))
            .replace("{n}", &n)
            .replace("{u}", &crate::num::signed_tuple(s, self.u.map(f64::from), 2))
            .replace(
                "{image}",
                &crate::num::signed_tuple(s, self.u_image().to_array().map(f64::from), 3),
            )
    }

    /// The rotation angle 2Φ, radians.
    fn angle(&self) -> f32 {
        self.timeline.t.to_radians()
    }

    /// The lesson's quaternion cos Φ + sin Φ N with 2Φ = the angle.
    fn quat(&self) -> Quat<f32> {
        let q = Quat::from_axis_angle(self.axis, self.angle()).unwrap_or_else(|_| Quat::identity());
        if self.negate { -q } else { q }
    }

    /// U' = Q(0+U)Q*, computed with the lecture's sandwich.
    fn u_image(&self) -> Vec3<f32> {
        self.quat().rotate_sandwich(Vec3::from_array(self.u))
    }

    fn scene(&self) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        let q = self.quat();
        scene
            .items
            .push(common::aeroplane(common::world_from_body(q), 1.0));
        common::add_axis(&mut scene, self.axis, crate::style::palette::AXIS_N);
        // U (white) and its image U' (cyan), with the arc U' sweeps about N; U alone while
        // the student predicts U'.
        let u = Vec3::from_array(self.u);
        if u.length() > 1e-3 && self.predict.hides() {
            let white = [1.0, 1.0, 1.0, 1.0];
            scene
                .items
                .push(qp_render::DrawItem::arrow(Vec3::ZERO, u, u.length(), white));
        } else if u.length() > 1e-3 {
            common::add_vector_and_image(&mut scene, u, self.u_image(), u.length());
            let arc = common::swept_arc(self.axis, self.angle(), u);
            scene.add_polyline(&arc, 0.012, common::rgba(crate::style::palette::IMAGE));
        }
        scene
    }

    fn set_axis_from_input(&mut self, s: &'static Strings) {
        let [x, y, z] = self.axis_input;
        if !(x.is_finite() && y.is_finite() && z.is_finite()) {
            self.error = Some(s.err_not_finite);
            return;
        }
        match Vec3::new(x, y, z).normalize() {
            Ok(n) => {
                self.axis = n;
                self.axis_entry = self.axis_input;
                self.error = None;
            }
            Err(_) => self.error = Some(s.err_zero_axis),
        }
    }
}

impl Lesson for RotationLesson {
    fn timeline_label(&self, _s: &'static Strings) -> &'static str {
        "2Φ (°)"
    }

    fn key_values(&self, s: &'static Strings) -> Vec<egui::RichText> {
        // 2Φ = 360° and 720° draw the same aeroplane: Q tells them apart.
        vec![
            egui::RichText::new(format!(
                "2Φ = {}°, Φ = {}°",
                crate::num::fixed(s, self.timeline.t, 1),
                crate::num::fixed(s, 0.5 * self.timeline.t, 1)
            )),
            egui::RichText::new(format!("Q = {}", common::format_quat(s, self.quat()))),
        ]
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.rotation_intro);
        ui.add_space(6.0);
        let mut changed = false;
        ui.horizontal_wrapped(|ui| {
            if crate::gizmo::direction_gizmo(
                ui,
                s.axis_gizmo,
                56.0,
                &self.camera,
                &mut self.axis_input,
            ) {
                self.axis_input = self.axis_input.map(|v| (v * 1000.0).round() / 1000.0);
                changed = true;
            }
            changed |= common::axis_fields(ui, s, &mut self.axis_input);
        });
        if changed {
            self.set_axis_from_input(s);
        }
        if let Some(err) = self.error {
            ui.colored_label(ui.visuals().error_fg_color, err);
        }
        crate::num::add(ui, s,
            crate::num::slider(s, &mut self.timeline.t, 0.0..=720.0)
                .suffix("°")
                .text(s.angle),
        );
        ui.label(format!(
            "{} = {}°",
            s.half_angle,
            crate::num::fixed(s, 0.5 * self.timeline.t, 1)
        ));
        ui.checkbox(&mut self.negate, s.show_minus_q);
        let turns = self.timeline.t;
        if (turns - 360.0).abs() < 0.5 {
            ui.label(s.home_at_360);
        } else if turns < 0.5 || (turns - 720.0).abs() < 0.5 {
            ui.label(s.home_at_720);
        }
        ui.add_space(6.0);
        ui.horizontal_wrapped(|ui| {
            let label = if self.timeline.playing {
                s.pause
            } else {
                s.play
            };
            if ui.button(label).clicked() {
                self.timeline.playing = !self.timeline.playing;
            }
            crate::num::add(ui, s,
                crate::num::slider(s, &mut self.timeline.speed, 5.0..=360.0)
                    .suffix(s.speed_unit)
                    .text(s.speed),
            );
        });
        ui.add_space(6.0);
        let v = self.u_image();
        self.predict.toggle_ui(ui, s);
        if self.predict.hides() {
            ui.label(format!(
                "U = {}",
                crate::num::signed_tuple(s, self.u.map(f64::from), 2)
            ));
        } else {
            ui.label(format!(
                "U = {}, U′ = Q(0+U)Q* = {}",
                crate::num::signed_tuple(s, self.u.map(f64::from), 2),
                crate::num::signed_tuple(s, v.to_array().map(f64::from), 3)
            ));
        }
        // Q*(0+U)Q: the sandwich the other way round, the inverse rotation.
        let inverse = self
            .quat()
            .conjugate()
            .rotate_sandwich(Vec3::from_array(self.u));
        self.predict.ui(
            ui,
            s,
            "U′",
            &["U′x", "U′y", "U′z"],
            common::Answer {
                numbers: v.to_array(),
                mistakes: &[(inverse.to_array(), s.predict_inverse)],
            },
            |a, b| Vec3::from_array(a).max_abs_diff(Vec3::from_array(b)) <= 0.01,
        );
        ui.strong(if self.negate {
            s.quaternion_negated
        } else {
            s.quaternion
        });
        let q = self.quat();
        egui::Grid::new("rotation_quat")
            .num_columns(4)
            .show(ui, |ui| {
                for name in ["w", "x", "y", "z"] {
                    ui.label(name);
                }
                ui.end_row();
                for v in [q.w, q.x, q.y, q.z] {
                    ui.monospace(crate::num::signed(s, v, 4));
                }
                ui.end_row();
            });
        ui.add_space(6.0);
        legend(ui, s);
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
        let mut entry = self.axis_entry;
        v.axis("n", &mut entry, -1.0..=1.0);
        v.float("a", &mut self.timeline.t, 0.0..=720.0);
        v.flag("neg", &mut self.negate);
        v.floats("u", &mut self.u, -1.5..=1.5);
        v.flag("p", &mut self.timeline.playing);
        v.float("sp", &mut self.timeline.speed, 5.0..=360.0);
        self.timeline.t = self.timeline.t.clamp(0.0, self.timeline.end);
        crate::lesson::visit_camera(v, "c", &mut self.camera);
        self.predict.visit(v);
        // A reader or randomiser changed the entry: fields, axis and link agree again.
        if entry.map(f32::to_bits) != self.axis_entry.map(f32::to_bits)
            && let Ok(n) = Vec3::from_array(entry).normalize()
        {
            self.axis_input = entry;
            self.axis_entry = entry;
            self.axis = n;
            self.error = None;
        }
    }
}

fn legend(ui: &mut egui::Ui, s: &Strings) {
    egui::CollapsingHeader::new(s.legend)
        .default_open(true)
        .show(ui, |ui| {
            ui.label(s.legend_axes);
            ui.label(s.legend_axis_n);
            ui.label(s.legend_plane);
            ui.label(s.legend_u);
        });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::EN;

    #[test]
    fn a_zero_axis_is_refused_and_the_last_valid_axis_kept() {
        let mut lesson = RotationLesson::default();
        let before = lesson.axis;
        lesson.axis_input = [0.0, 0.0, 0.0];
        lesson.set_axis_from_input(&EN);
        assert_eq!(lesson.error, Some(EN.err_zero_axis));
        assert_eq!(lesson.axis, before);
        lesson.axis_input = [f32::NAN, 0.0, 1.0];
        lesson.set_axis_from_input(&EN);
        assert_eq!(lesson.error, Some(EN.err_not_finite));
        assert_eq!(lesson.axis, before);
        lesson.axis_input = [0.0, 0.0, 2.0];
        lesson.set_axis_from_input(&EN);
        assert_eq!(lesson.error, None);
        assert!((lesson.axis.z - 1.0).abs() < 1e-6);
    }

    #[test]
    fn a_refused_axis_never_enters_the_link_and_a_linked_zero_axis_is_noted() {
        let mut lesson = RotationLesson {
            axis_input: [0.0, 0.5, 0.0],
            ..RotationLesson::default()
        };
        lesson.set_axis_from_input(&EN);
        lesson.axis_input = [0.0, 0.0, 0.0];
        lesson.set_axis_from_input(&EN);
        let mut written = crate::link::Collector::default();
        lesson.visit_link(&mut written);
        let n = written.fields.iter().find(|(k, _)| *k == "n");
        assert_eq!(n.map(|(_, v)| v.as_str()), Some("0,0.5,0"));

        let mut read = RotationLesson::default();
        let mut reader = crate::link::Reader::parse("n=0,0,0");
        read.visit_link(&mut reader);
        assert_eq!(
            reader.notes,
            [crate::link::Note::ZeroAxis("n".to_owned())]
        );
        let fields = Vec3::from_array(read.axis_input).normalize();
        assert_eq!(fields.ok(), Some(read.axis), "the fields show the axis drawn");
    }

    #[test]
    fn the_quaternion_is_cos_phi_plus_sin_phi_n() {
        let mut lesson = RotationLesson {
            axis: Vec3::new(0.0, 0.0, 1.0),
            ..RotationLesson::default()
        };
        lesson.timeline.t = 1_f32.to_degrees();
        let q = lesson.quat();
        assert!((q.w - 0.5_f32.cos()).abs() < 1e-6);
        assert!((q.z - 0.5_f32.sin()).abs() < 1e-6);
    }
}
