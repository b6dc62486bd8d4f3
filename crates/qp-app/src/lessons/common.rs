//! Pieces shared by lessons: axis–angle inputs, quaternion display, scene helpers.

use qp_core::{Mat3, Quat, Vec3};
use qp_render::{DrawItem, Mat4, Scene, Shape};

use crate::i18n::Strings;

/// The aeroplane's nose tip in body coordinates (traced on the sphere).
pub const NOSE: Vec3<f32> = Vec3::new(1.18, 0.0, 0.0);

/// An axis and an angle as the user types them, with the last valid quaternion.
#[derive(Clone, Debug, PartialEq)]
pub struct AxisAngleInput {
    /// The axis as typed (not necessarily unit).
    pub axis: [f32; 3],
    /// The angle, degrees.
    pub degrees: f32,
    /// The last valid rotation.
    pub quat: Quat<f32>,
    /// The axis and angle of the last valid entry: what is drawn, and what a link carries.
    pub valid: ([f32; 3], f32),
    /// Why the current entry is refused, if it is.
    pub error: Option<&'static str>,
}

impl AxisAngleInput {
    /// A valid input; a zero axis falls back to the identity.
    #[must_use]
    pub fn new(axis: [f32; 3], degrees: f32) -> Self {
        let quat = Quat::from_axis_angle(Vec3::from_array(axis), degrees.to_radians())
            .unwrap_or_else(|_| Quat::identity());
        Self {
            axis,
            degrees,
            quat,
            valid: (axis, degrees),
            error: None,
        }
    }

    /// Re-validates after an edit: a zero or non-finite axis keeps the previous rotation.
    pub fn revalidate(&mut self, s: &'static Strings) {
        let axis = Vec3::from_array(self.axis);
        if !(axis.is_finite() && self.degrees.is_finite()) {
            self.error = Some(s.err_not_finite);
            return;
        }
        match Quat::from_axis_angle(axis, self.degrees.to_radians()) {
            Ok(q) => {
                self.quat = q;
                self.valid = (self.axis, self.degrees);
                self.error = None;
            }
            Err(_) => self.error = Some(s.err_zero_axis),
        }
    }

    /// The unit axis of the last valid rotation (z for the identity).
    #[must_use]
    pub fn unit_axis(&self) -> Vec3<f32> {
        Vec3::from_array(self.valid.0)
            .normalize()
            .unwrap_or(Vec3::Z)
    }

    /// The rotation by `fraction` of this angle about the same axis.
    #[must_use]
    pub fn partial(&self, fraction: f32) -> Quat<f32> {
        Quat::from_axis_angle(self.unit_axis(), fraction * self.valid.1.to_radians())
            .unwrap_or_else(|_| Quat::identity())
    }

    /// Axis fields and angle slider; returns true when the rotation changed.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        s: &'static Strings,
        id: &str,
        camera: &qp_render::OrbitCamera,
    ) -> bool {
        let mut changed = false;
        ui.push_id(id, |ui| {
            ui.horizontal_wrapped(|ui| {
                if crate::gizmo::direction_gizmo(ui, s.axis_gizmo, 44.0, camera, &mut self.axis) {
                    self.axis = self.axis.map(|v| (v * 1000.0).round() / 1000.0);
                    changed = true;
                }
                changed |= axis_fields(ui, s, &mut self.axis);
            });
            changed |= crate::num::add(
                ui,
                s,
                crate::num::slider(s, &mut self.degrees, -360.0..=360.0)
                    .suffix("°")
                    .text(s.angle_short),
            )
            .changed();
        });
        if changed {
            self.revalidate(s);
        }
        if let Some(err) = self.error {
            ui.colored_label(ui.visuals().error_fg_color, err);
        }
        changed
    }
}

/// "Axis N", then its x, y and z fields (−1 to 1, three decimals); returns true when one changed.
pub fn axis_fields(ui: &mut egui::Ui, s: &'static Strings, axis: &mut [f32; 3]) -> bool {
    let mut changed = false;
    let axis_label = ui.label(s.axis);
    for (value, name) in axis.iter_mut().zip([s.axis_x, s.axis_y, s.axis_z]) {
        let label = ui.label(name);
        let field = crate::num::add(
            ui,
            s,
            crate::num::drag_value(s, value, -1.0..=1.0)
                .speed(0.01)
                .max_decimals(3),
        )
        // Named "Axis N x": the row's name, then the field's.
        .labelled_by(axis_label.id)
        .labelled_by(label.id);
        changed |= field.changed();
    }
    changed
}

/// `(w, x, y, z)` with four decimals, the format every lesson prints quaternions in.
#[must_use]
pub fn format_quat(s: &Strings, q: Quat<f32>) -> String {
    crate::num::signed_tuple(s, q.to_wxyz().map(f64::from), 4)
}

/// A rotation in words, « 90,0° autour de (+1,000 ; +0,000 ; +0,000) » (the identity has
/// no axis: it is said about z).
#[must_use]
pub fn told_turn(s: &Strings, q: Quat<f32>) -> String {
    let aa = q.to_axis_angle();
    s.told_turn
        .replace(
            "{angle}",
            &format!("{}°", crate::num::fixed(s, aa.angle.to_degrees(), 1)),
        )
        .replace(
            "{axis}",
            &crate::num::signed_tuple(s, aa.axis.to_array().map(f64::from), 3),
        )
}

/// Where the aeroplane turned by `q` points: its nose (+x) and its fin (+z), in words.
#[must_use]
pub fn told_pose(s: &Strings, q: Quat<f32>) -> String {
    let said = |v: Vec3<f32>| crate::num::signed_tuple(s, v.to_array().map(f64::from), 2);
    s.told_pose
        .replace("{nose}", &said(q.rotate_sandwich(Vec3::new(1.0, 0.0, 0.0))))
        .replace("{fin}", &said(q.rotate_sandwich(Vec3::new(0.0, 0.0, 1.0))))
}

/// The largest |‖q‖ − 1| of the rotations drawn since [`take_worst_unit_error`] last read it,
/// as f32 bits (for non-negative floats their order is the bits' order; NaN is above all).
static WORST_UNIT_ERROR: std::sync::atomic::AtomicU32 = std::sync::atomic::AtomicU32::new(0);

/// The largest |‖q‖ − 1| of every rotation turned into a transform by [`world_from_body`]
/// since the last call, and starts again from 0 (the soak test reads it; NaN if one was NaN).
#[must_use]
pub fn take_worst_unit_error() -> f32 {
    f32::from_bits(WORST_UNIT_ERROR.swap(0, std::sync::atomic::Ordering::Relaxed))
}

/// The transform of a unit quaternion's rotation as a GPU matrix.
#[must_use]
pub fn world_from_body(q: Quat<f32>) -> Mat4 {
    let error = (q.norm() - 1.0).abs();
    WORST_UNIT_ERROR.fetch_max(error.to_bits(), std::sync::atomic::Ordering::Relaxed);
    Mat4::from_linear_translation(&q.to_mat3(), Vec3::ZERO)
}

/// The transform of any 3×3 matrix (possibly not a rotation) as a GPU matrix.
#[must_use]
pub fn world_from_matrix(m: &Mat3<f32>) -> Mat4 {
    Mat4::from_linear_translation(m, Vec3::ZERO)
}

/// The aeroplane drawn with `world_from_body`, with an opacity (1 = solid, less = ghost).
#[must_use]
pub fn aeroplane(world_from_body: Mat4, alpha: f32) -> DrawItem {
    DrawItem {
        shape: Shape::Aeroplane,
        world_from_body,
        tint: [1.0, 1.0, 1.0, alpha],
        lit: true,
    }
}

/// An aeroplane tinted towards `color` (for overlaid methods), with an opacity.
#[must_use]
pub fn tinted_aeroplane(world_from_body: Mat4, color: egui::Color32, alpha: f32) -> DrawItem {
    let c = egui::Rgba::from(color);
    DrawItem {
        shape: Shape::Aeroplane,
        world_from_body,
        tint: [
            0.35 + 0.65 * c.r(),
            0.35 + 0.65 * c.g(),
            0.35 + 0.65 * c.b(),
            alpha,
        ],
        lit: true,
    }
}

/// Linear RGBA of an egui colour, for draw items.
#[must_use]
pub fn rgba(color: egui::Color32) -> [f32; 4] {
    let c = egui::Rgba::from(color);
    [c.r(), c.g(), c.b(), 1.0]
}

/// A rotation axis through the origin, drawn as a long arrow.
///
/// A third thicker than the world axes: when N lies along one of them, the two coincide and
/// would z-fight in stripes; the thicker one covers the other instead.
pub fn add_axis(scene: &mut Scene, axis: Vec3<f32>, color: egui::Color32) {
    let mut item = DrawItem::arrow(axis * -1.6, axis, 3.2, rgba(color));
    for col in 0..2 {
        for row in 0..3 {
            item.world_from_body.cols[col][row] *= 1.35;
        }
    }
    scene.items.push(item);
}

/// Points of the arc swept by `u` turning by `angle` radians about the unit `axis`, one every 5°.
///
/// Sampled by angle, not by a fixed count: two full turns stay as smooth as a quarter turn.
#[must_use]
pub fn swept_arc(axis: Vec3<f32>, angle: f32, u: Vec3<f32>) -> Vec<Vec3<f32>> {
    let steps = ((angle.abs() / 5_f32.to_radians()).ceil() as usize).max(8);
    (0..=steps)
        .map(|i| {
            let f = i as f32 / steps as f32;
            let q = Quat::from_axis_angle(axis, f * angle).unwrap_or_else(|_| Quat::identity());
            q.mul_vec3(u)
        })
        .collect()
}

/// The faint unit-sphere shell (radius of the nose) that traces are drawn on.
pub fn add_sphere_shell(scene: &mut Scene) {
    scene.items.push(DrawItem::sphere(
        Vec3::ZERO,
        NOSE.x,
        [0.55, 0.6, 0.7, 0.12],
        true,
    ));
}

/// The nose of the aeroplane after `world_from_body`.
#[must_use]
pub fn nose(world_from_body: &Mat4) -> Vec3<f32> {
    world_from_body.transform_point(NOSE)
}

/// A list of axis–angle entries as a link stores it; entries are rebuilt (and revalidated) from the link's values.
pub fn visit_turns(
    v: &mut dyn crate::link::Visitor,
    key: &'static str,
    inputs: &mut Vec<AxisAngleInput>,
    len: std::ops::RangeInclusive<usize>,
) {
    // A refused entry (a zero axis) stays in its fields; the link carries what is drawn.
    let mut turns: Vec<crate::link::Turn> = inputs.iter().map(|r| r.valid).collect();
    let before = turns.clone();
    v.turns(key, &mut turns, len, -360.0..=360.0);
    if turns != before {
        *inputs = turns
            .into_iter()
            .map(|(axis, degrees)| AxisAngleInput::new(axis, degrees))
            .collect();
    }
}

/// One axis–angle entry as a link stores it.
pub fn visit_turn(v: &mut dyn crate::link::Visitor, key: &'static str, input: &mut AxisAngleInput) {
    let mut list = vec![input.clone()];
    visit_turns(v, key, &mut list, 1..=1);
    if let Some(one) = list.pop() {
        *input = one;
    }
}

/// A row of labelled number fields (labels such as `["1", "i", "j", "k"]`), each in `range`,
/// a drag moving by 0.02 a point (which also sets the two decimals shown); true when one
/// changed. The browser tests find the first field of each label by it.
pub fn number_row(
    ui: &mut egui::Ui,
    s: &Strings,
    values: &mut [f32],
    labels: &[&'static str],
    range: std::ops::RangeInclusive<f32>,
) -> bool {
    number_row_with_speed(ui, s, values, labels, range, 0.02)
}

/// [`number_row`] with a drag moving by `speed` a point (degrees move faster).
pub fn number_row_with_speed(
    ui: &mut egui::Ui,
    s: &Strings,
    values: &mut [f32],
    labels: &[&'static str],
    range: std::ops::RangeInclusive<f32>,
    speed: f64,
) -> bool {
    fields_row(ui, s, values, labels, range, speed, 3)
}

/// A row of fields of whole numbers from 0 to `max` (operation counts), written without decimals.
pub fn count_row(
    ui: &mut egui::Ui,
    s: &Strings,
    values: &mut [f32],
    labels: &[&'static str],
    max: f32,
) -> bool {
    fields_row(ui, s, values, labels, 0.0..=max, 0.2, 0)
}

fn fields_row(
    ui: &mut egui::Ui,
    s: &Strings,
    values: &mut [f32],
    labels: &[&'static str],
    range: std::ops::RangeInclusive<f32>,
    speed: f64,
    max_decimals: usize,
) -> bool {
    let mut changed = false;
    ui.horizontal_wrapped(|ui| {
        for (x, label) in values.iter_mut().zip(labels) {
            let l = ui.label(*label);
            let field = crate::num::add(
                ui,
                s,
                crate::num::drag_value(s, x, range.clone())
                    .speed(speed)
                    .max_decimals(max_decimals),
            )
            .labelled_by(l.id);
            changed |= field.changed();
        }
    });
    changed
}

/// The vector U (white) and its image (cyan) as arrows from the origin, the image
/// `image_length` long (a rotation passes U's own length: where the two arrows meet, as at
/// 360°, they are the same shape and the picture does not depend on rounding).
pub fn add_vector_and_image(scene: &mut Scene, u: Vec3<f32>, image: Vec3<f32>, image_length: f32) {
    scene.items.push(DrawItem::arrow(
        Vec3::ZERO,
        u,
        u.length(),
        [1.0, 1.0, 1.0, 1.0],
    ));
    scene.items.push(DrawItem::arrow(
        Vec3::ZERO,
        image,
        image_length,
        rgba(crate::style::palette::IMAGE),
    ));
}

/// "Predict, then reveal" (link key `pr`): a lesson hides one answer until the student has
/// typed a prediction and pressed Reveal, then shows the two side by side.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prediction<const N: usize> {
    /// The lesson asks for a prediction.
    pub on: bool,
    /// The numbers predicted.
    pub guess: [f32; N],
    /// The answer is shown.
    pub revealed: bool,
}

/// What a prediction is compared with: the answer's numbers, and the numbers each classic
/// mistake gives with the sentence that names it.
#[derive(Clone, Copy)]
pub struct Answer<'a, const N: usize> {
    /// The answer.
    pub numbers: [f32; N],
    /// A classic mistake's numbers and its name, in the order they are tried.
    pub mistakes: &'a [([f32; N], &'static str)],
}

impl<const N: usize> Default for Prediction<N> {
    fn default() -> Self {
        Self {
            on: false,
            guess: [0.0; N],
            revealed: false,
        }
    }
}

impl<const N: usize> Prediction<N> {
    /// Whether the lesson must hide its answer now.
    #[must_use]
    pub fn hides(&self) -> bool {
        self.on && !self.revealed
    }

    /// The teacher's switch; turning it on (or off) forgets the prediction.
    pub fn toggle_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        if ui.checkbox(&mut self.on, s.predict_toggle).changed() {
            self.guess = [0.0; N];
            self.revealed = false;
        }
    }

    /// While hidden: the fields for the prediction of `what` and Reveal. Once revealed: the
    /// prediction beside `answer`, whether they agree (`agree`), the named mistake of the
    /// first of `mistakes` (numbers a classic mistake gives, and what it is) it agrees with
    /// otherwise, and Predict again.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        s: &'static Strings,
        what: &str,
        labels: &[&'static str],
        answer: Answer<'_, N>,
        agree: impl Fn([f32; N], [f32; N]) -> bool,
    ) {
        let Answer {
            numbers: answer,
            mistakes,
        } = answer;
        if !self.on {
            return;
        }
        let tuple = |v: [f32; N]| crate::num::signed_tuple(s, v.map(f64::from), 3);
        if self.revealed {
            ui.monospace(format!(
                "{} {what} = {}",
                s.tag(s.predict_yours),
                tuple(self.guess)
            ));
            ui.monospace(format!(
                "{} {what} = {}",
                s.tag(s.predict_page),
                tuple(answer)
            ));
            if agree(self.guess, answer) {
                ui.colored_label(crate::style::palette::HOLDS, s.predict_right);
            } else {
                let named = mistakes
                    .iter()
                    .find(|(numbers, _)| agree(self.guess, *numbers))
                    .map_or(s.predict_wrong, |(_, text)| *text);
                ui.colored_label(ui.visuals().error_fg_color, named);
            }
            if ui.button(s.predict_again).clicked() {
                self.revealed = false;
            }
        } else {
            ui.strong(s.predict_first.replace("{what}", what));
            number_row(ui, s, &mut self.guess, labels, -10.0..=10.0);
            if ui.button(s.reveal).clicked() {
                self.revealed = true;
            }
        }
    }

    /// The prediction as a link stores it: `pr` (on), `pg` (the numbers), `rv` (revealed).
    pub fn visit(&mut self, v: &mut dyn crate::link::Visitor) {
        v.flag("pr", &mut self.on);
        v.floats("pg", &mut self.guess, -10.0..=10.0);
        v.flag("rv", &mut self.revealed);
    }
}

/// Whether two quaternions' numbers agree to 0.01 in every component, either sign (the same
/// rotation).
#[must_use]
pub fn same_rotation_numbers(a: [f32; 4], b: [f32; 4]) -> bool {
    Quat::from_wxyz(a).same_rotation(Quat::from_wxyz(b), 0.01)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_refused_axis_stays_in_its_fields_and_the_link_carries_the_last_valid_entry() {
        let s = &crate::i18n::EN;
        let mut input = AxisAngleInput::new([1.0, 0.0, 0.0], 60.0);
        input.axis = [0.0, -0.0, 0.0];
        input.degrees = 90.0;
        input.revalidate(s);
        assert_eq!(input.error, Some(s.err_zero_axis));
        assert_eq!(input.unit_axis(), Vec3::X);
        let mut written = crate::link::Collector::default();
        visit_turn(&mut written, "a", &mut input);
        assert_eq!(written.fields, [("a", "1,0,0,60".to_owned())]);
        assert_eq!(
            input.axis.map(f32::to_bits),
            [0.0_f32, -0.0, 0.0].map(f32::to_bits),
            "the fields keep what was typed"
        );
    }

    #[test]
    fn a_rotation_axis_along_a_world_axis_covers_it_instead_of_z_fighting() {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        add_axis(&mut scene, Vec3::Z, egui::Color32::YELLOW);
        let radius = |item: &DrawItem| item.world_from_body.linear_col(0).length();
        let (world_z, n) = (&scene.items[2], &scene.items[3]);
        assert!(
            radius(n) > 1.3 * radius(world_z),
            "{} vs {}",
            radius(n),
            radius(world_z)
        );
    }

    #[test]
    fn a_swept_arc_is_as_smooth_at_720_degrees_as_at_90() {
        let u = Vec3::new(1.0, 0.2, 0.0);
        for degrees in [90.0_f32, 360.0, 720.0] {
            let arc = swept_arc(Vec3::Z, degrees.to_radians(), u);
            let widest = arc
                .windows(2)
                .map(|w| w[0].angle_between(w[1]))
                .fold(0.0_f32, f32::max);
            assert!(widest <= 5.01_f32.to_radians(), "{degrees}°: {widest}");
        }
    }
}
