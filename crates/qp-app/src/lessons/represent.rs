//! One rotation, every representation: quaternion, matrix, axis–angle, rotation vector and
//! Euler angles in the 24 conventions, converted live; gimbal lock; copy as code.
//!
//! The lecture's memory table (matrix 9, quaternion 4, axis–angle 4, rotation vector 3)
//! is here as editable numbers: each group is a way of writing the same rotation.

use std::f64::consts::TAU;

use qp_core::euler::{EulerAngles, EulerSequence};
use qp_core::{AxisAngle, Mat3, Quat, RotationError, RotationVector, Vec3};
use qp_render::{OrbitCamera, Scene};

use super::common;
use crate::command::Command;
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::{EN, FR, Strings};
use crate::link::Visitor;
use crate::snippets::{self, Library};
use crate::timeline::Timeline;
use crate::viewport;

/// The representations, in the order the panel shows them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Group {
    Quat,
    Matrix,
    AxisAngle,
    RotVec,
    Euler,
}

/// Text as typed in each field (so a wrong entry stays on screen with its message).
#[derive(Clone, Debug, Default, PartialEq)]
struct Fields {
    quat: [String; 4],
    matrix: [String; 9],
    axis: [String; 3],
    angle: String,
    rotvec: [String; 3],
    euler: [String; 3],
}

/// Why a group's entry is refused, and the repair it offers.
#[derive(Clone, Debug, PartialEq)]
struct Refusal {
    group: Group,
    message: String,
    /// "Normalise" / "orthonormalise": the rotation the repair gives.
    repair: Option<Quat<f64>>,
}

/// State of the representations lesson.
pub struct RepresentLesson {
    /// The rotation every group shows: unit, (w, x, y, z).
    q: [f64; 4],
    /// Index into [`EulerSequence::all`].
    seq: u64,
    /// Angles in degrees (else radians).
    degrees: bool,
    /// Quaternion fields in (x, y, z, w) order (else (w, x, y, z)).
    xyzw: bool,
    fields: Fields,
    refusal: Option<Refusal>,
    library: usize,
    /// The gimbal-lock demonstration: angle 1 swings on [0, 1], angle 3 on [1, 2].
    pub(super) timeline: Timeline,
    camera: OrbitCamera,
    /// The values the fields were last written from (to refresh them only on a change).
    shown: ([f64; 4], u64, bool, bool),
    /// The fields write numbers with a decimal comma (the page is in French).
    decimal_comma: bool,
}

impl Default for RepresentLesson {
    fn default() -> Self {
        // Yaw, pitch, roll (intrinsic ZYX): the convention most students meet first.
        let seq = EulerSequence::all()
            .iter()
            .position(|q| *q == EulerSequence::ZYX)
            .unwrap_or(0) as u64;
        let q = Quat::from_euler(
            sequence(seq),
            [
                30_f64.to_radians(),
                20_f64.to_radians(),
                10_f64.to_radians(),
            ],
        );
        let mut lesson = Self {
            q: [q.w, q.x, q.y, q.z],
            seq,
            degrees: true,
            xyzw: false,
            fields: Fields::default(),
            refusal: None,
            library: 0,
            timeline: Timeline::new(2.0, 0.4, 0.1),
            camera: OrbitCamera::default(),
            shown: ([0.0; 4], u64::MAX, false, false),
            decimal_comma: false,
        };
        lesson.refresh(None);
        lesson
    }
}

/// The largest Euler angle (in the unit shown) taken as typed; the link carries up to this.
const EULER_MAX: f64 = 1e6;

fn sequence(i: u64) -> EulerSequence {
    let all = EulerSequence::all();
    all[(i as usize).min(all.len() - 1)]
}

/// A number as the fields show it: six decimals, no trailing zeros, never "-0", a true minus
/// sign; `comma`: 0,5 and thin spaces between digit groups (French).
fn show(comma: bool, v: f64) -> String {
    // The notation the fields were written in: French is the language with a decimal comma.
    let notation = if comma { &FR } else { &EN };
    crate::num::localised(notation, &snippets::trimmed(v, 6)).replacen('-', "−", 1)
}

/// Reads typed numbers; the message says which one and why.
fn parse<const N: usize>(texts: &[String], s: &Strings) -> Result<[f64; N], String> {
    let mut out = [0.0; N];
    for (i, t) in texts.iter().take(N).enumerate() {
        match crate::num::parse(t) {
            Some(v) if v.is_finite() => out[i] = v,
            Some(_) => return Err(s.err_not_finite.to_owned()),
            None => {
                return Err(format!(
                    "{} {}",
                    s.tag(s.err_not_a_number),
                    s.quote(&crate::link::printable(t.trim()))
                ));
            }
        }
    }
    Ok(out)
}

fn error_text(e: &RotationError, s: &Strings) -> String {
    match e {
        RotationError::NonFinite => s.err_not_finite.to_owned(),
        RotationError::ZeroVector | RotationError::ZeroNorm => s.err_zero_axis.to_owned(),
        RotationError::NotARotation {
            orthogonality_error,
            determinant,
        } => format!(
            "{} (‖RᵀR − I‖ = {}, det = {})",
            s.err_not_rotation,
            crate::num::scientific(s, *orthogonality_error, 2),
            crate::num::fixed(s, *determinant, 4)
        ),
        other => other.to_string(),
    }
}

impl RepresentLesson {
    fn quat(&self) -> Quat<f64> {
        let [w, x, y, z] = self.q;
        Quat::new(w, x, y, z)
    }

    fn set_quat(&mut self, q: Quat<f64>) {
        let q = q.normalize().unwrap_or_else(|_| Quat::identity());
        self.q = [q.w, q.x, q.y, q.z];
    }

    fn unit(&self) -> f64 {
        if self.degrees {
            1_f64.to_radians()
        } else {
            1.0
        }
    }

    /// Rewrites every group's fields from the rotation, except `keep` (the one being typed in).
    fn refresh(&mut self, keep: Option<Group>) {
        let comma = self.decimal_comma;
        let show = |v: f64| show(comma, v);
        let q = self.quat();
        let u = self.unit();
        let f = &mut self.fields;
        if keep != Some(Group::Quat) {
            let values = if self.xyzw {
                [q.x, q.y, q.z, q.w]
            } else {
                [q.w, q.x, q.y, q.z]
            };
            f.quat = values.map(show);
        }
        if keep != Some(Group::Matrix) {
            let m = q.to_mat3().m;
            f.matrix = std::array::from_fn(|i| show(m[i / 3][i % 3]));
        }
        if keep != Some(Group::AxisAngle) {
            let aa = q.to_axis_angle();
            f.axis = [aa.axis.x, aa.axis.y, aa.axis.z].map(show);
            f.angle = show(aa.angle / u);
        }
        if keep != Some(Group::RotVec) {
            let v = RotationVector::from_quat(q).v;
            f.rotvec = [v.x, v.y, v.z].map(|c| show(c / u));
        }
        if keep != Some(Group::Euler) {
            let e = q.to_euler(sequence(self.seq));
            f.euler = e.angles.map(|a| show(a / u));
        }
        self.shown = (self.q, self.seq, self.degrees, self.xyzw);
    }

    /// Reads the group just edited; on success the rotation and every other group follow.
    fn edited(&mut self, group: Group, s: &Strings) {
        match self.read(group, s) {
            Ok(q) => {
                self.set_quat(q);
                self.refusal = None;
                self.refresh(Some(group));
            }
            Err((message, repair)) => {
                self.refusal = Some(Refusal {
                    group,
                    message,
                    repair,
                });
            }
        }
    }

    #[allow(clippy::type_complexity, reason = "a message and an optional repair")]
    fn read(&self, group: Group, s: &Strings) -> Result<Quat<f64>, (String, Option<Quat<f64>>)> {
        let no_repair = |m: String| (m, None);
        let u = self.unit();
        match group {
            Group::Quat => {
                let v = parse::<4>(&self.fields.quat, s).map_err(no_repair)?;
                let q = if self.xyzw {
                    Quat::new(v[3], v[0], v[1], v[2])
                } else {
                    Quat::new(v[0], v[1], v[2], v[3])
                };
                let norm = q.norm();
                if (norm - 1.0).abs() > 1e-4 {
                    let repair = q.normalize().ok();
                    return Err((
                        format!(
                            "{} (‖Q‖ = {})",
                            s.err_not_unit,
                            crate::num::fixed(s, norm, 6)
                        ),
                        repair,
                    ));
                }
                Ok(q)
            }
            Group::Matrix => {
                let v = parse::<9>(&self.fields.matrix, s).map_err(no_repair)?;
                let m =
                    Mat3::from_rows([[v[0], v[1], v[2]], [v[3], v[4], v[5]], [v[6], v[7], v[8]]]);
                match m.check_rotation(1e-4) {
                    Ok(()) => Ok(m.to_quat()),
                    Err(e) => {
                        let repair = m
                            .orthonormalize()
                            .ok()
                            .filter(|r| r.determinant() > 0.0)
                            .map(|r| r.to_quat());
                        Err((error_text(&e, s), repair))
                    }
                }
            }
            Group::AxisAngle => {
                let n = parse::<3>(&self.fields.axis, s).map_err(no_repair)?;
                let [a] =
                    parse::<1>(std::slice::from_ref(&self.fields.angle), s).map_err(no_repair)?;
                AxisAngle::new(Vec3::new(n[0], n[1], n[2]), a * u)
                    .map(|aa| aa.to_quat())
                    .map_err(|e| no_repair(error_text(&e, s)))
            }
            Group::RotVec => {
                let v = parse::<3>(&self.fields.rotvec, s).map_err(no_repair)?;
                Ok(RotationVector::new(Vec3::new(v[0], v[1], v[2]) * u).to_quat())
            }
            Group::Euler => {
                let a = self.typed_euler(s).map_err(no_repair)?;
                Ok(Quat::from_euler(sequence(self.seq), a.map(|x| x * u)))
            }
        }
    }

    /// The Euler angles typed, in the unit shown; one beyond ±[`EULER_MAX`] is reduced to
    /// the same angle within one turn (far out, a product with the unit would lose the turn).
    fn typed_euler(&self, s: &Strings) -> Result<[f64; 3], String> {
        let turn = if self.degrees { 360.0 } else { TAU };
        parse::<3>(&self.fields.euler, s).map(|a| {
            a.map(|x| {
                // +0: "-0" draws as 0, and the link never carries it.
                if x.abs() <= EULER_MAX {
                    return x + 0.0;
                }
                let r = x.rem_euclid(turn);
                if r > turn / 2.0 { r - turn } else { r + 0.0 }
            })
        })
    }

    /// The Euler angles shown (radians): the fields while they are valid, else the rotation's.
    fn euler_angles(&self, s: &Strings) -> EulerAngles<f64> {
        let seq = sequence(self.seq);
        match self.typed_euler(s) {
            Ok(a) => EulerAngles {
                seq,
                angles: a.map(|x| x * self.unit()),
                gimbal_lock: false,
            },
            Err(_) => self.quat().to_euler(seq),
        }
    }

    /// Writes `angles` (unit shown) into the Euler fields as the shortest text of each f64,
    /// so that they read back the same angles to the last digit.
    fn set_euler_text(&mut self, angles: [f64; 3]) {
        let notation = if self.decimal_comma { &FR } else { &EN };
        // Every digit, as the link holds it, in the fields' notation.
        self.fields.euler = angles
            .map(|a| crate::num::localised(notation, &format!("{}", a + 0.0)).replacen('-', "−", 1));
    }

    /// The Euler angles typed (unit shown) where they are another triple than the rotation's
    /// own (the other solution, one in gimbal lock, a turn more): the rings drawn follow them,
    /// so the link carries them (`e`; absent, or 0,0,0, is the rotation's own).
    fn other_euler(&self, s: &Strings) -> Option<[f64; 3]> {
        let typed = self.typed_euler(s).ok()?;
        // The rotation's own, as the fields show it (what a link without `e` opens on).
        let u = self.unit();
        let own = self
            .quat()
            .to_euler(sequence(self.seq))
            .angles
            .map(|a| show(self.decimal_comma, a / u));
        let own = parse::<3>(&own, s).ok()?;
        let bits = |a: [f64; 3]| a.map(f64::to_bits);
        (bits(typed) != bits(own)).then_some(typed)
    }

    /// The angles drawn: during the demonstration, angle 1 then angle 3 swing by 40°.
    fn drawn_angles(&self, s: &Strings) -> [f64; 3] {
        let mut a = self.euler_angles(s).angles;
        let t = f64::from(self.timeline.t);
        let swing = 40_f64.to_radians();
        if self.timeline.playing || t > 0.0 {
            if t < 1.0 {
                a[0] += swing * (std::f64::consts::PI * t).sin();
            } else {
                a[2] += swing * (std::f64::consts::PI * (t - 1.0)).sin();
            }
        }
        a
    }

    /// What the view shows, in words: the angles drawn, where the aeroplane points, and
    /// whether the gimbals are locked.
    fn told(&self, s: &Strings) -> String {
        if self.timeline.playing {
            let moving = if self.timeline.t < 1.0 {
                s.gimbal_moving_first
            } else {
                s.gimbal_moving_third
            };
            return format!("{} {moving}", s.tag(s.now_playing));
        }
        let seq = sequence(self.seq);
        let angles = self.drawn_angles(s);
        let q = Quat::from_euler(seq, angles).cast::<f32>();
        let degrees = angles.map(f64::to_degrees);
        let mut told = s
            .represent_told
            .replace("{seq}", &seq.to_string())
            .replace("{angles}", &{
                let each = degrees.map(|d| format!("{}°", crate::num::signed(s, d, 1)));
                format!("({})", each.join(s.list_separator))
            })
            .replace("{pose}", &common::told_pose(s, q));
        if seq.gimbal_lock_closeness(angles[1]) > 0.995 {
            told.push(' ');
            told.push_str(s.gimbal_locked);
        }
        told
    }

    fn scene(&self, s: &Strings) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.9);
        let seq = sequence(self.seq);
        let angles = self.drawn_angles(s);
        let q = Quat::from_euler(seq, angles);
        scene
            .items
            .push(common::aeroplane(common::world_from_body(q.cast()), 1.0));
        // The gimbals as an intrinsic chain: ring k turns about its axis carried by rings 0..k.
        let (axes, angles) = if seq.intrinsic {
            (seq.axes, angles)
        } else {
            let r = seq.reversed();
            (r.axes, [angles[2], angles[1], angles[0]])
        };
        let mut carried = Quat::<f64>::identity();
        for (k, (axis, angle)) in axes.iter().zip(angles).enumerate() {
            let e = axis.unit();
            let d = carried.mul_vec3(e);
            let radius = 1.75 - 0.2 * k as f64;
            // Coloured by their place in the sequence, not by axis: red, green and blue are the world's.
            let color = crate::style::palette::GIMBALS[k];
            scene.add_polyline(&ring(d, carried, radius), 0.022, common::rgba(color));
            common::add_axis(&mut scene, d.cast(), color);
            let turn = Quat::from_axis_angle(e, angle).unwrap_or_else(|_| Quat::identity());
            carried *= turn;
        }
        scene
    }
}

/// A circle of `radius` about direction `d`, turning with `frame` (so it shows the gimbal's angle).
fn ring(d: Vec3<f64>, frame: Quat<f64>, radius: f64) -> Vec<Vec3<f32>> {
    let helper = if d.x.abs() < 0.9 {
        Vec3::new(1.0, 0.0, 0.0)
    } else {
        Vec3::new(0.0, 1.0, 0.0)
    };
    let u = frame.mul_vec3(helper);
    let u = (u - d * d.dot(u))
        .normalize()
        .unwrap_or(Vec3::new(0.0, 0.0, 1.0));
    let v = d.cross(u);
    (0..=72)
        .map(|i| {
            let a = f64::from(i) / 72.0 * std::f64::consts::TAU;
            ((u * a.cos() + v * a.sin()) * radius).cast()
        })
        .collect()
}

/// Rows of named number fields, the names above the fields: the row's whole width goes to
/// the fields, so a value such as −0.123456 shows whole; where the panel is too narrow for
/// all of them side by side (a tablet, large text), they take two rows or more.
fn number_fields(ui: &mut egui::Ui, id: &str, texts: &mut [String], names: &[&str]) -> bool {
    let mut changed = false;
    let n = texts.len().max(1);
    let gap = ui.spacing().item_spacing.x;
    let body = egui::TextStyle::Body.resolve(ui.style()).size;
    // Nine characters ("−0.123456") and the field's margins.
    let least = 5.8 * body;
    let room = ui.available_width();
    let fit = ((room + gap) / (least + gap)).floor() as usize;
    // As many rows as needed, filled evenly (two and two, not three and one).
    let rows = n.div_ceil(fit.clamp(1, n));
    let per_row = n.div_ceil(rows);
    let each = ((room - per_row as f32 * 2.0 * gap) / per_row as f32).max(least);
    egui::Grid::new(id).show(ui, |ui| {
        for (texts, names) in texts.chunks_mut(per_row).zip(names.chunks(per_row)) {
            let labels: Vec<egui::Response> =
                names.iter().map(|name| ui.label(*name)).collect();
            ui.end_row();
            for (text, label) in texts.iter_mut().zip(labels) {
                let height = ui.spacing().interact_size.y;
                let field = ui
                    .add_sized([each, height], egui::TextEdit::singleline(text))
                    .labelled_by(label.id);
                crate::keep_focused_in_view(ui, &field);
                changed |= field.changed();
            }
            ui.end_row();
        }
    });
    changed
}

impl Lesson for RepresentLesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        if self.decimal_comma != s.decimal_comma {
            // Another triple than the rotation's own stays typed (its rings are drawn).
            let other = self.other_euler(s);
            self.decimal_comma = s.decimal_comma;
            self.refresh(None);
            if let Some(other) = other {
                self.set_euler_text(other);
            }
        }
        ui.label(s.represent_intro);
        ui.horizontal_wrapped(|ui| {
            let mut changed = ui
                .radio_value(&mut self.degrees, true, s.unit_degrees)
                .changed();
            changed |= ui
                .radio_value(&mut self.degrees, false, s.unit_radians)
                .changed();
            if changed {
                self.refresh(None);
            }
        });
        let mut edited = None;
        let names = |xyzw: bool| {
            if xyzw {
                ["x", "y", "z", "w"]
            } else {
                ["w", "x", "y", "z"]
            }
        };

        ui.separator();
        ui.horizontal_wrapped(|ui| {
            ui.strong(s.quaternion);
            if ui.checkbox(&mut self.xyzw, s.order_xyzw).changed() {
                self.refresh(None);
            }
        });
        if number_fields(ui, "quat_fields", &mut self.fields.quat, &names(self.xyzw)) {
            edited = Some(Group::Quat);
        }
        self.refusal_ui(ui, s, Group::Quat);

        ui.strong(s.matrix_title);
        for r in 0..3 {
            ui.horizontal_wrapped(|ui| {
                let label = ui.small(format!("{} {}", s.row, r + 1));
                let gap = ui.spacing().item_spacing.x;
                let each = ((ui.available_width() - 3.0 * 3.0 * gap) / 3.0).max(78.0);
                for c in 0..3 {
                    let text = &mut self.fields.matrix[3 * r + c];
                    let field = ui
                        .add(egui::TextEdit::singleline(text).desired_width(each))
                        .labelled_by(label.id);
                    crate::keep_focused_in_view(ui, &field);
                    if field.changed() {
                        edited = Some(Group::Matrix);
                    }
                }
            });
        }
        self.refusal_ui(ui, s, Group::Matrix);

        ui.strong(s.axis_angle_title);
        let axis_names = [s.axis_x, s.axis_y, s.axis_z];
        if number_fields(ui, "axis_fields", &mut self.fields.axis, &axis_names) {
            edited = Some(Group::AxisAngle);
        }
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.angle_short);
            let field = ui
                .add(egui::TextEdit::singleline(&mut self.fields.angle).desired_width(80.0))
                .labelled_by(label.id);
            crate::keep_focused_in_view(ui, &field);
            if field.changed() {
                edited = Some(Group::AxisAngle);
            }
            ui.label(if self.degrees { "°" } else { "rad" });
        });
        self.refusal_ui(ui, s, Group::AxisAngle);

        ui.strong(s.rotation_vector_title);
        let rotvec_id: &str = "rotvec_fields";
        if number_fields(ui, rotvec_id, &mut self.fields.rotvec, &["x", "y", "z"]) {
            edited = Some(Group::RotVec);
        }
        self.refusal_ui(ui, s, Group::RotVec);

        ui.separator();
        ui.strong(s.euler_title);
        let seq = sequence(self.seq);
        let describe = |q: EulerSequence| {
            format!(
                "{q} — {}",
                if q.intrinsic {
                    s.intrinsic
                } else {
                    s.extrinsic
                }
            )
        };
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.convention);
            // The box shows the sequence alone; what it means is written below, wrapping.
            egui::ComboBox::from_id_salt("represent_sequence")
                .selected_text(seq.to_string())
                .show_ui(ui, |ui| {
                    for (i, q) in EulerSequence::all().into_iter().enumerate() {
                        ui.selectable_value(&mut self.seq, i as u64, describe(q));
                    }
                })
                .response
                .labelled_by(label.id);
        });
        ui.label(if seq.intrinsic {
            s.intrinsic
        } else {
            s.extrinsic
        });
        if self.seq != self.shown.1 {
            self.refresh(None);
        }
        let frame = if seq.intrinsic {
            s.about_moving
        } else {
            s.about_fixed
        };
        for (k, ordinal) in [s.first, s.second, s.third].into_iter().enumerate() {
            ui.horizontal_wrapped(|ui| {
                let label = ui.label(format!(
                    "{ordinal} {} {}",
                    seq.axes[k].letter(seq.intrinsic),
                    frame
                ));
                let field = ui
                    .add(egui::TextEdit::singleline(&mut self.fields.euler[k]).desired_width(80.0))
                    .labelled_by(label.id);
                crate::keep_focused_in_view(ui, &field);
                if field.changed() {
                    edited = Some(Group::Euler);
                }
            });
        }
        self.refusal_ui(ui, s, Group::Euler);
        let angles = self.euler_angles(s).angles;
        let closeness = seq.gimbal_lock_closeness(angles[1]);
        if closeness > 0.995 {
            ui.colored_label(ui.visuals().warn_fg_color, s.gimbal_locked);
        } else {
            ui.small(s.gimbal_hint);
        }
        ui.horizontal_wrapped(|ui| {
            if ui.button(s.gimbal_demo).clicked() {
                // Put the middle angle at its singular value, then swing angle 1, then angle 3.
                let middle: f64 = seq.singular_middle_angle();
                let u = self.unit();
                self.fields.euler[1] = show(self.decimal_comma, middle / u);
                self.edited(Group::Euler, s);
                self.timeline.t = 0.0;
                self.timeline.playing = true;
                self.timeline.looping = true;
            }
            if self.timeline.playing && ui.button(s.pause).clicked() {
                self.timeline.command(Command::Pause);
                self.timeline.t = 0.0;
            }
        });
        if self.timeline.playing {
            ui.label(if self.timeline.t < 1.0 {
                s.gimbal_moving_first
            } else {
                s.gimbal_moving_third
            });
            // The fields keep the starting rotation; the numbers of what is drawn follow here.
            let drawn = self.drawn_angles(s);
            let u = self.unit();
            let q = Quat::from_euler(seq, drawn);
            ui.label(format!(
                "{} {}, {}, {} · Q = {}",
                s.tag(s.gimbal_drawn),
                show(self.decimal_comma, drawn[0] / u),
                show(self.decimal_comma, drawn[1] / u),
                show(self.decimal_comma, drawn[2] / u),
                crate::num::signed_tuple(s, q.to_wxyz(), 4)
            ));
        }
        if let Some(group) = edited {
            self.edited(group, s);
        }

        ui.separator();
        let code_heading = ui.strong(s.copy_as_code);
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.library);
            egui::ComboBox::from_id_salt("represent_library")
                .selected_text(Library::ALL[self.library.min(4)].name())
                .show_ui(ui, |ui| {
                    for (i, lib) in Library::ALL.into_iter().enumerate() {
                        ui.selectable_value(&mut self.library, i, lib.name());
                    }
                })
                .response
                .labelled_by(label.id);
        });
        let q = self.quat();
        let mut code = snippets::snippet(s, Library::ALL[self.library.min(4)], [q.w, q.x, q.y, q.z]);
        if ui.button(s.copy_code).clicked() {
            ui.ctx().copy_text(code.clone());
        }
        ui.add(
            egui::TextEdit::multiline(&mut code)
                .font(egui::TextStyle::Monospace)
                .desired_rows(3)
                .desired_width(f32::INFINITY),
        )
        .labelled_by(code_heading.id);
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        if !cx.has_renderer {
            ui.centered_and_justified(|ui| ui.label(cx.s.no_gpu));
            return;
        }
        let size = ui.available_size();
        let scene = self.scene(cx.s);
        let view = viewport::show(ui, cx.s, 0, size, &mut self.camera, scene);
        crate::a11y::describe_view(ui, cx.s, &view, || self.told(cx.s));
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        // To the last digit: the lesson converts in f64, and a shared link must give back
        // the same numbers.
        v.unit_quat_f64("q", &mut self.q);
        v.uint("seq", &mut self.seq, 0..=23);
        v.flag("deg", &mut self.degrees);
        v.flag("xyzw", &mut self.xyzw);
        self.timeline.visit_link(v);
        crate::lesson::visit_camera(v, "c", &mut self.camera);
        let s = if self.decimal_comma { &FR } else { &EN };
        let before = self.other_euler(s).unwrap_or_default();
        let mut other = before;
        v.floats_f64("e", &mut other, -EULER_MAX..=EULER_MAX);
        let bits = |a: [f64; 3]| a.map(f64::to_bits);
        // Fields follow a loaded link; writing a link leaves the user's typing alone.
        if self.shown != (self.q, self.seq, self.degrees, self.xyzw) {
            self.refusal = None;
            self.refresh(None);
        }
        if bits(other) != bits(before) && bits(other) != bits([0.0; 3]) {
            self.set_euler_text(other);
            self.refusal = None;
            self.edited(Group::Euler, s);
        }
    }
}

impl RepresentLesson {
    /// The refusal message under `group`, with its repair button.
    fn refusal_ui(&mut self, ui: &mut egui::Ui, s: &Strings, group: Group) {
        let Some(r) = self.refusal.as_ref().filter(|r| r.group == group) else {
            return;
        };
        ui.colored_label(ui.visuals().error_fg_color, &r.message);
        ui.small(s.nothing_changed);
        if let Some(q) = r.repair {
            let label = if group == Group::Matrix {
                s.orthonormalise
            } else {
                s.normalise
            };
            if ui.button(label).clicked() {
                self.set_quat(q);
                self.refusal = None;
                self.refresh(None);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::EN;

    fn lesson() -> RepresentLesson {
        RepresentLesson::default()
    }

    #[test]
    fn a_valid_edit_moves_every_other_group() {
        let mut l = lesson();
        l.fields.axis = ["0".into(), "0".into(), "1".into()];
        l.fields.angle = "90".into();
        l.edited(Group::AxisAngle, &EN);
        assert!(l.refusal.is_none());
        assert_eq!(
            l.fields.quat,
            ["0.707107", "0", "0", "0.707107"].map(String::from)
        );
        assert_eq!(l.fields.matrix[1], "−1");
        assert_eq!(l.fields.rotvec, ["0", "0", "90"].map(String::from));
    }

    #[test]
    fn invalid_entries_change_nothing_and_offer_the_repair() {
        let mut l = lesson();
        let before = (l.q, l.fields.matrix.clone());
        l.fields.quat = ["1".into(), "1".into(), "0".into(), "0".into()];
        l.edited(Group::Quat, &EN);
        let r = l.refusal.clone().expect("refused");
        assert!(r.message.contains("1.414214"), "{}", r.message);
        assert_eq!(l.q.map(f64::to_bits), before.0.map(f64::to_bits));
        assert_eq!(l.fields.matrix, before.1);
        let fixed = r.repair.expect("normalise");
        assert!((fixed.w - std::f64::consts::FRAC_1_SQRT_2).abs() < 1e-12);
        for bad in ["abc", "NaN", "inf", ""] {
            l.fields.euler[0] = bad.into();
            l.edited(Group::Euler, &EN);
            assert!(
                l.refusal.as_ref().is_some_and(|r| r.repair.is_none()),
                "{bad}"
            );
            assert_eq!(l.q.map(f64::to_bits), before.0.map(f64::to_bits));
        }
        l.fields.matrix = ["1", "0.1", "0", "0", "1", "0", "0", "0", "1"].map(String::from);
        l.edited(Group::Matrix, &EN);
        let r = l.refusal.clone().expect("not a rotation");
        assert!(
            r.repair.is_some() && r.message.contains("det"),
            "{}",
            r.message
        );
        l.fields.matrix = ["1", "0", "0", "0", "1", "0", "0", "0", "-1"].map(String::from);
        l.edited(Group::Matrix, &EN);
        // A reflection is refused (det −1); Gram–Schmidt keeps its first two columns.
        let r = l.refusal.clone().expect("a reflection");
        assert!(r.message.contains("det = −1.0000"), "{}", r.message);
        assert!(
            r.repair
                .is_some_and(|q| q.same_rotation(Quat::identity(), 1e-12))
        );
        assert_eq!(l.q.map(f64::to_bits), before.0.map(f64::to_bits));
    }

    #[test]
    fn every_convention_reads_back_the_same_rotation_for_random_rotations() {
        let mut rng = qp_core::rng::SplitMix64::new(11);
        for _ in 0..200 {
            let mut l = lesson();
            let axis = rng.unit_vec3();
            let q = Quat::from_axis_angle(axis, rng.uniform(-3.1, 3.1)).expect("unit axis");
            l.set_quat(q);
            for degrees in [true, false] {
                l.degrees = degrees;
                for i in 0..24 {
                    l.seq = i;
                    l.refresh(None);
                    // The six printed decimals are what a user would copy.
                    l.edited(Group::Euler, &EN);
                    assert!(l.refusal.is_none());
                    assert!(l.quat().same_rotation(q, 1e-5), "{} {q:?}", sequence(i));
                    l.set_quat(q);
                }
            }
            for group in [Group::Quat, Group::Matrix, Group::AxisAngle, Group::RotVec] {
                l.refresh(None);
                l.edited(group, &EN);
                assert!(l.refusal.is_none(), "{group:?}: {:?}", l.refusal);
                assert!(l.quat().same_rotation(q, 1e-5), "{group:?}");
                l.set_quat(q);
            }
        }
    }

    #[test]
    fn the_demonstration_puts_the_middle_angle_at_the_lock() {
        for i in [0_u64, 1, 6] {
            let mut l = lesson();
            l.seq = i;
            l.refresh(None);
            let seq = sequence(i);
            let middle = if seq.is_tait_bryan() { 90_f64 } else { 0.0 };
            l.fields.euler[1] = show(false, middle);
            l.edited(Group::Euler, &EN);
            let a = l.euler_angles(&EN).angles;
            assert!(seq.gimbal_lock_closeness(a[1]) > 0.999, "{seq}");
        }
    }

    /// The link of `l`, and a fresh lesson that read it.
    fn reopened(l: &mut RepresentLesson) -> (String, RepresentLesson) {
        let mut written = crate::link::Collector::default();
        l.visit_link(&mut written);
        let text: Vec<String> = written.fields.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let text = text.join("&");
        let mut reader = crate::link::Reader::parse(&text);
        let mut again = lesson();
        again.visit_link(&mut reader);
        reader.finish();
        assert!(reader.notes.is_empty(), "{text}: {:?}", reader.notes);
        (text, again)
    }

    #[test]
    fn another_euler_triple_than_the_rotations_own_is_drawn_again_from_the_link() {
        // In gimbal lock (the demonstration), the other solution, a turn more, far out (taken
        // within a turn), more digits than the fields show: the rings follow the typed angles,
        // which the rotation alone does not give back. `None`: the lesson's sequence, ZYX.
        for (seq, typed) in [
            (None, ["35", "90", "-20"]),
            (None, ["200", "100", "-170"]),
            (Some(6_u64), ["10", "-30", "400"]),
            (None, ["1e308", "10", "-1e300"]),
            (None, ["-0.562327", "-14306819000", "0.166161"]),
            (None, ["30.0000001", "20", "10"]),
        ] {
            for comma in [false, true] {
                let mut l = lesson();
                l.decimal_comma = comma;
                l.seq = seq.unwrap_or(l.seq);
                l.refresh(None);
                l.fields.euler = typed.map(String::from);
                l.edited(Group::Euler, &EN);
                assert!(l.refusal.is_none(), "{typed:?}");
                let drawn = l.drawn_angles(&EN);
                let (text, mut again) = reopened(&mut l);
                let redrawn = again.drawn_angles(&EN);
                assert_eq!(redrawn.map(f64::to_bits), drawn.map(f64::to_bits), "{text}");
                assert_eq!(again.q.map(f64::to_bits), l.q.map(f64::to_bits), "{text}");
                assert_eq!(reopened(&mut again).0, text);
            }
        }
        // The rotation's own triple (as the fields show it) is not written again.
        let mut l = lesson();
        l.fields.euler = ["12.5", "-40", "3"].map(String::from);
        l.edited(Group::Euler, &EN);
        let (text, _) = reopened(&mut l);
        assert!(text.contains("e=0,0,0"), "{text}");
    }
}
