//! Exercises: the page asks, checks the student's answer and names the mistake it matches;
//! the set, its numbers and the answers live in the link.

use qp_core::exercise::{COST_FUNCTIONS, Form, Kind, MatrixCase, Mistake, Problem, Verdict};
use qp_core::{EulerSequence, Mat3, Quat, Vec3};
use qp_render::{DrawItem, OrbitCamera, Scene};

use super::common;
use crate::course::{self, Connection};
use crate::lesson::{Lesson, LessonContext, Registered as _};
use crate::scorm::{self, PassRule, Version};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::{num, viewport};

/// The most exercises a set holds.
const MAX: usize = 12;
/// The link keys of the answers, one per exercise.
const ANSWER_KEYS: [&str; MAX] = [
    "a0", "a1", "a2", "a3", "a4", "a5", "a6", "a7", "a8", "a9", "a10", "a11",
];
/// The link keys of each exercise's variant ("Other numbers" for that one alone).
const VARIANT_KEYS: [&str; MAX] = [
    "v0", "v1", "v2", "v3", "v4", "v5", "v6", "v7", "v8", "v9", "v10", "v11",
];
/// Link keys of each exercise's camera (yaw, pitch, distance), written once turned.
const CAMERA_KEYS: [&str; MAX] = [
    "c0", "c1", "c2", "c3", "c4", "c5", "c6", "c7", "c8", "c9", "c10", "c11",
];
/// How many variants an exercise has before they repeat.
const VARIANTS: u64 = 10_000;
/// How many kinds there are.
const KINDS: usize = Kind::ALL.len();
/// The letters of a pick exercise's three pictures.
const LETTERS: [&str; 3] = ["A", "B", "C"];

/// State of the exercises lesson.
pub struct ExercisesLesson {
    /// Which kinds the set draws from ([`Kind::ALL`] order; one at least).
    kinds: [bool; KINDS],
    /// How many exercises (1 to [`MAX`]).
    count: u64,
    /// The numbers' seed: the same seed gives every student the same numbers.
    seed: u64,
    /// Each exercise's variant: a teacher picks one exercise's numbers without the others'.
    variants: [u64; MAX],
    /// The numbers typed or the choice made, as the kind's [`Form`] says.
    answers: [[f32; 4]; MAX],
    /// Which answers were checked.
    checked: [bool; MAX],
    /// Which answers were revealed ("Show me").
    shown: [bool; MAX],
    /// Each exercise's camera, which its pictures share (three pictures turn together, to compare).
    cameras: [OrbitCamera; MAX],
    /// The teacher's choices for a Moodle package (not in the link: a student has no use for them).
    package: PackageChoices,
}

/// What a teacher chooses for the SCORM package.
#[derive(Clone, Copy)]
struct PackageChoices {
    version: Version,
    /// Passed once every exercise is checked (at `mastery` %), not once every one is right.
    all_tried: bool,
    /// Percent right that passes when `all_tried`.
    mastery: u64,
}

impl Default for ExercisesLesson {
    fn default() -> Self {
        Self {
            kinds: [true; KINDS],
            count: KINDS as u64,
            seed: 1,
            variants: [0; MAX],
            answers: [[0.0; 4]; MAX],
            checked: [false; MAX],
            shown: [false; MAX],
            cameras: [OrbitCamera::default(); MAX],
            package: PackageChoices {
                version: Version::Scorm12,
                all_tried: false,
                mastery: 80,
            },
        }
    }
}

fn kind_name(s: &'static Strings, kind: Kind) -> &'static str {
    match kind {
        Kind::UnitProduct => s.ex_kind_units,
        Kind::Product => s.ex_kind_product,
        Kind::AxisAngle => s.ex_kind_axis_angle,
        Kind::Compose => s.ex_kind_compose,
        Kind::Slerp => s.ex_kind_slerp,
        Kind::ReachGhost => s.ex_kind_ghost,
        Kind::PickComposition => s.ex_kind_pick_compose,
        Kind::PickSlerpPath => s.ex_kind_pick_path,
        Kind::FromMatrix => s.ex_kind_matrix,
        Kind::Euler => s.ex_kind_euler,
        Kind::IsRotation => s.ex_kind_is_rotation,
        Kind::Cost => s.ex_kind_cost,
    }
}

fn mistake_text(s: &'static Strings, mistake: Mistake) -> &'static str {
    match mistake {
        Mistake::ReversedOrder => s.ex_m_order,
        Mistake::SquareAsPlusOne => s.ex_m_square,
        Mistake::NoCrossProduct => s.ex_m_cross,
        Mistake::ComponentWise => s.ex_m_componentwise,
        Mistake::FullAngle => s.ex_m_full_angle,
        Mistake::DoubledAngle => s.ex_m_doubled_angle,
        Mistake::DegreesAsRadians => s.ex_m_degrees,
        Mistake::ScalarLast => s.ex_m_scalar_last,
        Mistake::NotNormalised => s.ex_m_not_normalised,
        Mistake::LongWay => s.ex_m_long_way,
        Mistake::HalfAngle => s.ex_m_half_angle,
        Mistake::Inverse => s.ex_m_inverse,
        Mistake::RadiansTyped => s.ex_m_radians,
        Mistake::OneTurnOnly => s.ex_m_one_turn,
        Mistake::EulerPath => s.ex_m_euler_path,
        Mistake::Transposed => s.ex_m_transposed,
        Mistake::ConventionSwapped => s.ex_m_convention,
        Mistake::Reflection => s.ex_m_reflection,
        Mistake::NotOrthonormal => s.ex_m_not_orthonormal,
        Mistake::SwappedCounts => s.ex_m_swapped_counts,
        Mistake::OtherMethod => s.ex_m_other_method,
    }
}

/// The title of the lesson that shows what a mistake got wrong.
fn lesson_of(s: &'static Strings, kind: Kind, mistake: Mistake) -> &'static str {
    match mistake {
        Mistake::ReversedOrder | Mistake::OneTurnOnly
            if matches!(kind, Kind::Compose | Kind::PickComposition) =>
        {
            s.composition_title
        }
        Mistake::ReversedOrder
        | Mistake::SquareAsPlusOne
        | Mistake::NoCrossProduct
        | Mistake::ComponentWise
        | Mistake::OneTurnOnly => s.algebra_title,
        Mistake::FullAngle
        | Mistake::DoubledAngle
        | Mistake::DegreesAsRadians
        | Mistake::HalfAngle
        | Mistake::Inverse
        | Mistake::RadiansTyped => s.rotation_title,
        Mistake::ScalarLast
        | Mistake::Transposed
        | Mistake::ConventionSwapped
        | Mistake::Reflection
        | Mistake::NotOrthonormal => s.represent_title,
        Mistake::NotNormalised | Mistake::LongWay | Mistake::EulerPath => s.interpolation_title,
        Mistake::SwappedCounts | Mistake::OtherMethod => s.cost_title,
    }
}

/// What a cost exercise asks about, in words.
fn cost_words(s: &'static Strings, function: &str) -> &'static str {
    match COST_FUNCTIONS.iter().position(|f| *f == function) {
        Some(0) => s.ex_cost_mat_mat,
        Some(1) => s.ex_cost_quat_quat,
        Some(2) => s.ex_cost_mat_vec,
        Some(3) => s.ex_cost_quat_via_mat,
        _ => s.ex_cost_axis_angle,
    }
}

/// A quaternion of whole numbers as the lecture writes one: `2 − i − j + k`, `−2i + 2j`
/// (no zero term, no coefficient 1, true minus signs).
fn fmt_whole(q: Quat<f64>) -> String {
    let mut out = String::new();
    for (v, unit) in [(q.w, ""), (q.x, "i"), (q.y, "j"), (q.z, "k")] {
        if v == 0.0 {
            continue;
        }
        out.push_str(match (out.is_empty(), v < 0.0) {
            (true, true) => "−",
            (true, false) => "",
            (false, true) => " − ",
            (false, false) => " + ",
        });
        if (v.abs() - 1.0).abs() > 1e-9 || unit.is_empty() {
            out.push_str(&v.abs().to_string());
        }
        out.push_str(unit);
    }
    if out.is_empty() { "0".to_owned() } else { out }
}

/// The symbol of a basis unit (i, j or k) from its quaternion.
fn unit_symbol(q: Quat<f64>) -> &'static str {
    if q.x != 0.0 {
        "i"
    } else if q.y != 0.0 {
        "j"
    } else {
        "k"
    }
}

fn fmt_axis(s: &Strings, n: Vec3<f64>) -> String {
    num::signed_tuple(s, n.to_array(), 3)
}

/// The words for the axis of turn `index` of a convention: "its own z axis", "its new y
/// axis" (intrinsic), "the fixed x axis" (extrinsic).
fn axis_words(s: &'static Strings, seq: EulerSequence, index: usize) -> String {
    let template = match (seq.intrinsic, index) {
        (true, 0) => s.ex_axis_own,
        (true, _) => s.ex_axis_new,
        (false, _) => s.ex_axis_fixed,
    };
    let letter = seq.axes[index].letter(false).to_string();
    template.replace("{a}", &letter)
}

/// A matrix as three rows of numbers with three decimals.
fn matrix_rows(s: &Strings, m: &Mat3<f64>) -> Vec<String> {
    (0..3)
        .map(|r| {
            let row: Vec<String> = (0..3).map(|c| format!("{:>7}", num::fixed(s, m.m[r][c], 3))).collect();
            format!("[{} ]", row.join(" "))
        })
        .collect()
}

/// The answer numbers as typed, in f64.
/// Typed numbers as the course records them: as the field shows them, `.` for the point.
fn numbers(values: &[f32]) -> Vec<String> {
    values
        .iter()
        .map(|&v| format!("{}", if v == 0.0 { 0.0 } else { v }))
        .collect()
}

fn typed(answer: [f32; 4]) -> [f64; 4] {
    answer.map(f64::from)
}

impl ExercisesLesson {
    /// The set's exercises, drawn from the seed.
    fn problems(&self) -> Vec<Problem> {
        let kinds: Vec<Kind> = Kind::ALL
            .into_iter()
            .zip(self.kinds)
            .filter_map(|(k, on)| on.then_some(k))
            .collect();
        // seed·100 + i < 10⁸: a variant moves the exercise to numbers no other one has.
        (0..self.count as usize)
            .map(|i| {
                let seed = self.seed * 100 + i as u64 + self.variants[i] * 100_000_000;
                Problem::generate(kinds[i % kinds.len()], seed)
            })
            .collect()
    }

    fn forget_answers(&mut self) {
        self.answers = [[0.0; 4]; MAX];
        self.checked = [false; MAX];
        self.shown = [false; MAX];
    }

    /// Other numbers for exercise `i` alone, its answer forgotten.
    fn next_variant(&mut self, i: usize) {
        self.variants[i] = (self.variants[i] + 1) % VARIANTS;
        self.answers[i] = [0.0; 4];
        self.checked[i] = false;
        self.shown[i] = false;
    }

    fn prompt(s: &'static Strings, p: &Problem) -> String {
        let [a, b] = p.operands;
        let deg = |d: f64| num::fixed(s, d, 0);
        match p.kind {
            Kind::UnitProduct => s
                .ex_prompt_units
                .replace("{p}", &format!("{}{}", unit_symbol(a), unit_symbol(b))),
            Kind::Product => s
                .ex_prompt_product
                .replace("{q}", &fmt_whole(a))
                .replace("{q2}", &fmt_whole(b)),
            Kind::AxisAngle => s
                .ex_prompt_axis_angle
                .replace("{deg}", &deg(p.degrees[0]))
                .replace("{n}", &fmt_axis(s, p.axes[0])),
            Kind::Compose | Kind::PickComposition => {
                let template = if p.kind == Kind::Compose {
                    s.ex_prompt_compose
                } else {
                    s.ex_prompt_pick_compose
                };
                template
                    .replace("{d1}", &deg(p.degrees[0]))
                    .replace("{n1}", &fmt_axis(s, p.axes[0]))
                    .replace("{d2}", &deg(p.degrees[1]))
                    .replace("{n2}", &fmt_axis(s, p.axes[1]))
            }
            Kind::Slerp => s
                .ex_prompt_slerp
                .replace("{d1}", &deg(p.degrees[0]))
                .replace("{d2}", &deg(p.degrees[1]))
                .replace("{n}", &fmt_axis(s, p.axes[0])),
            Kind::ReachGhost => s.ex_prompt_ghost.to_owned(),
            Kind::PickSlerpPath => s.ex_prompt_pick_path.to_owned(),
            Kind::FromMatrix => s.ex_prompt_matrix.to_owned(),
            Kind::IsRotation => s.ex_prompt_is_rotation.to_owned(),
            Kind::Euler => {
                let asked = p.given.reversed();
                let mut text = s.ex_prompt_euler.to_owned();
                for k in 0..3 {
                    let turn = s
                        .ex_turn_about
                        .replace("{deg}", &deg(p.euler_degrees[k]))
                        .replace("{axis}", &axis_words(s, p.given, k));
                    text = text
                        .replace(&format!("{{t{}}}", k + 1), &turn)
                        .replace(&format!("{{u{}}}", k + 1), &axis_words(s, asked, k));
                }
                text
            }
            Kind::Cost => s
                .ex_prompt_cost
                .replace("{what}", cost_words(s, p.cost_function))
                .replace("{lesson}", s.cost_title),
        }
    }

    /// The letter of the picture that shows the answer.
    fn right_letter(p: &Problem) -> &'static str {
        LETTERS[(p.answer()[0] as usize).clamp(1, 3) - 1]
    }

    /// The answer with the steps that lead to it.
    fn steps(s: &'static Strings, p: &Problem) -> Vec<String> {
        // Between clauses that hold numbers: a comma would read as a French decimal comma.
        let sep = s.list_separator;
        let [a, b] = p.operands;
        let quat = |q: Quat<f64>| common::format_quat(s, q.cast());
        let answer = quat(p.target());
        let picture = || s.ex_picture.replace("{p}", Self::right_letter(p));
        match p.kind {
            Kind::UnitProduct => vec![format!(
                "{}{} = {answer}",
                unit_symbol(a),
                unit_symbol(b)
            )],
            Kind::Product => {
                let (va, vb) = (a.vector(), b.vector());
                vec![
                    format!("aa′ − V·V′ = {}", num::fixed(s, a.w * b.w - va.dot(vb), 0)),
                    format!(
                        "aV′ + a′V + V×V′ = {}",
                        num::signed_tuple(s, (vb * a.w + va * b.w + va.cross(vb)).to_array(), 0)
                    ),
                    format!("Q·Q′ = {answer}"),
                ]
            }
            Kind::AxisAngle | Kind::ReachGhost => vec![
                format!(
                    "N = {}{sep}2Φ = {}°{sep}Φ = {}°",
                    fmt_axis(s, p.axes[0]),
                    num::fixed(s, p.degrees[0], 0),
                    num::fixed(s, p.degrees[0] / 2.0, 1)
                ),
                format!("Q = cos Φ + sin Φ N = {answer}"),
            ],
            Kind::Compose => vec![
                format!("Q1 = {}", quat(a)),
                format!("Q2 = {}", quat(b)),
                format!("Q2·Q1 = {answer}"),
            ],
            Kind::PickComposition => vec![
                format!("Q1 = {}{sep}Q2 = {}", quat(a), quat(b)),
                format!("Q2·Q1 = {answer} → {}", picture()),
            ],
            Kind::Slerp => vec![
                format!("q0 = {}", quat(a)),
                format!("q1 = {}", quat(b)),
                format!(
                    "{} 2Φ = {}°{sep}q = {answer}",
                    s.tag("slerp(q0, q1, 1/2)"),
                    num::fixed(s, f64::midpoint(p.degrees[0], p.degrees[1]), 1)
                ),
            ],
            Kind::PickSlerpPath => vec![format!("{} → {}", s.ex_step_path, picture())],
            // Near a half-turn the lecture's division by 4w says nothing: the answer alone.
            Kind::FromMatrix => match p.matrix.quat_by_trace(1e-3) {
                Some((w, v)) => vec![
                    format!("w = √(1 + tr R)/2 = {}", num::fixed(s, w, 3)),
                    format!(
                        "(x, y, z) = (R₃₂ − R₂₃, R₁₃ − R₃₁, R₂₁ − R₁₂)/(4w) = {}",
                        num::signed_tuple(s, [v.x, v.y, v.z], 3)
                    ),
                    format!("Q = {answer}"),
                ],
                None => vec![format!("Q = {answer}")],
            },
            Kind::Euler => {
                let [alpha, beta, gamma, _] = p.answer();
                vec![
                    s.ex_step_euler.to_owned(),
                    format!(
                        "{} (α, β, γ) = {}",
                        s.tag(&format!("{} → {}", p.given, p.given.reversed())),
                        num::signed_tuple(s, [alpha, beta, gamma], 0)
                    ),
                ]
            }
            Kind::IsRotation => {
                let yes = p.matrix_case == MatrixCase::Rotation;
                vec![
                    format!(
                        "‖RᵀR − I‖ = {}",
                        num::fixed(s, p.matrix.orthogonality_error(), 3)
                    ),
                    format!("det R = {}", num::fixed(s, p.matrix.determinant(), 3)),
                    format!("→ {}", if yes { s.ex_yes } else { s.ex_no }),
                ]
            }
            Kind::Cost => {
                let [mul, add, ..] = p.answer();
                vec![format!(
                    "{} {mul} {}, {add} {} ({})",
                    s.tag(cost_words(s, p.cost_function)),
                    s.ex_mul,
                    s.ex_add,
                    s.ex_step_counted
                )]
            }
        }
    }

    /// What the page says of a checked answer, in one line.
    fn verdict_text(s: &'static Strings, verdict: Verdict) -> String {
        match verdict {
            Verdict::Right => s.ex_right.to_owned(),
            Verdict::RightNegated => s.ex_right_negated.to_owned(),
            Verdict::Wrong(Some(m)) => format!("{} {}", s.ex_wrong, mistake_text(s, m)),
            Verdict::Wrong(None) => s.ex_wrong_plain.to_owned(),
        }
    }

    fn verdict_ui(ui: &mut egui::Ui, s: &'static Strings, kind: Kind, verdict: Verdict) {
        let good = crate::style::palette::HOLDS;
        let bad = ui.visuals().error_fg_color;
        match verdict {
            Verdict::Right | Verdict::RightNegated => {
                ui.colored_label(good, Self::verdict_text(s, verdict));
            }
            Verdict::Wrong(Some(m)) => {
                ui.colored_label(bad, Self::verdict_text(s, verdict));
                let title = lesson_of(s, kind, m);
                if ui.link(s.ex_see.replace("{lesson}", title)).clicked() {
                    crate::lesson::open_lesson(ui.ctx(), title);
                }
            }
            Verdict::Wrong(None) => {
                ui.colored_label(bad, Self::verdict_text(s, verdict));
            }
        }
    }

    /// The score and, for each checked answer, what the page said (an embed's `vals=1`).
    fn marks(&self, s: &'static Strings) -> Vec<String> {
        let problems = self.problems();
        let mut right = 0;
        let mut lines = Vec::new();
        for (i, p) in problems.iter().enumerate() {
            if !self.checked[i] {
                continue;
            }
            let verdict = p.check(typed(self.answers[i]));
            if matches!(verdict, Verdict::Right | Verdict::RightNegated) {
                right += 1;
            }
            let said = if p.kind.form().is_choice() && self.answers[i][0] == 0.0 {
                s.ex_choose_first.to_owned()
            } else {
                Self::verdict_text(s, verdict)
            };
            lines.push(format!("{}. {said}", i + 1));
        }
        let score = s
            .ex_score
            .replace("{right}", &right.to_string())
            .replace("{count}", &problems.len().to_string());
        std::iter::once(score).chain(lines).collect()
    }

    /// The fields or buttons of an answer; true when it changed.
    fn answer_ui(ui: &mut egui::Ui, s: &'static Strings, answer: &mut [f32; 4], form: Form) -> bool {
        match form {
            Form::Quat => common::number_row(ui, s, answer, &["1", "i", "j", "k"], -100.0..=100.0),
            Form::AxisDegrees => {
                let (axis, angle) = answer.split_at_mut(3);
                let mut changed =
                    common::number_row(ui, s, axis, &[s.ex_axis_x, "y", "z"], -10.0..=10.0);
                changed |=
                    common::number_row_with_speed(ui, s, angle, &["2Φ (°)"], -720.0..=720.0, 1.0);
                changed
            }
            Form::EulerDegrees => common::number_row_with_speed(
                ui,
                s,
                &mut answer[..3],
                &["α (°)", "β (°)", "γ (°)"],
                -360.0..=360.0,
                1.0,
            ),
            Form::Counts => common::count_row(ui, s, &mut answer[..2], &[s.ex_mul, s.ex_add], 200.0),
            Form::YesNo | Form::Choice => {
                let before = answer[0];
                ui.horizontal_wrapped(|ui| {
                    if form == Form::YesNo {
                        ui.radio_value(&mut answer[0], 1.0, s.ex_yes);
                        ui.radio_value(&mut answer[0], 2.0, s.ex_no);
                    } else {
                        for (k, letter) in LETTERS.into_iter().enumerate() {
                            let label = s.ex_picture.replace("{p}", letter);
                            ui.radio_value(&mut answer[0], k as f32 + 1.0, label);
                        }
                    }
                });
                answer[0].to_bits() != before.to_bits()
            }
        }
    }

    /// The scenes of an exercise's pictures (none for exercises without one).
    fn scenes(p: &Problem, answer: [f32; 4]) -> Vec<Scene> {
        let mut base = Scene::default();
        base.add_world_axes(1.7);
        let start = common::aeroplane(common::world_from_body(Quat::identity()), 0.22);
        match p.kind {
            Kind::ReachGhost | Kind::Euler => {
                let mut scene = base;
                scene
                    .items
                    .push(common::aeroplane(common::world_from_body(p.target().cast()), 0.3));
                let typed = p.typed_rotation(typed(answer));
                let now = typed.unwrap_or_else(Quat::identity).cast();
                scene.items.push(common::aeroplane(common::world_from_body(now), 1.0));
                if p.kind == Kind::ReachGhost
                    && let Ok(axis) = Vec3::new(answer[0], answer[1], answer[2]).normalize()
                {
                    common::add_axis(&mut scene, axis, crate::style::palette::AXIS_N);
                }
                vec![scene]
            }
            Kind::PickComposition => p
                .picks
                .iter()
                .map(|&pick| {
                    let mut scene = base.clone();
                    scene.items.push(start);
                    let end = p.pick_at(pick, 1.0).cast();
                    scene.items.push(common::aeroplane(common::world_from_body(end), 1.0));
                    scene
                })
                .collect(),
            Kind::PickSlerpPath => p
                .picks
                .iter()
                .map(|&pick| {
                    let mut scene = base.clone();
                    common::add_sphere_shell(&mut scene);
                    scene.items.push(start);
                    let end = common::world_from_body(p.pick_at(pick, 1.0).cast());
                    scene.items.push(common::aeroplane(end, 1.0));
                    let nose_at = |t: f64| common::nose(&common::world_from_body(p.pick_at(pick, t).cast()));
                    let path: Vec<Vec3<f32>> = (0..=64).map(|k| nose_at(f64::from(k) / 64.0)).collect();
                    let tint = common::rgba(crate::style::palette::AXIS_N);
                    scene.add_polyline(&path, 0.014, tint);
                    for k in 0..=8 {
                        scene
                            .items
                            .push(DrawItem::sphere(nose_at(f64::from(k) / 8.0), 0.045, tint, true));
                    }
                    scene
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    /// What each of `p`'s pictures shows, in words, in [`Self::scenes`]' order: where the
    /// aeroplanes point and how the nose moves, as a sighted student sees them (never which
    /// picture is right).
    fn told_pictures(s: &Strings, p: &Problem, answer: [f32; 4]) -> Vec<String> {
        let pose = |q: Quat<f64>| common::told_pose(s, q.cast());
        match p.kind {
            Kind::ReachGhost | Kind::Euler => {
                let now = p.typed_rotation(typed(answer)).unwrap_or_else(Quat::identity);
                vec![
                    s.ex_view_target
                        .replace("{target}", &pose(p.target()))
                        .replace("{now}", &pose(now)),
                ]
            }
            Kind::PickComposition => p
                .picks
                .iter()
                .zip(LETTERS)
                .map(|(&pick, letter)| {
                    s.ex_view_pick
                        .replace("{letter}", letter)
                        .replace("{pose}", &pose(p.pick_at(pick, 1.0)))
                })
                .collect(),
            Kind::PickSlerpPath => p
                .picks
                .iter()
                .zip(LETTERS)
                .map(|(&pick, letter)| {
                    let nose = |k: u32| {
                        p.pick_at(pick, f64::from(k) / 8.0)
                            .rotate_sandwich(Vec3::new(1.0, 0.0, 0.0))
                    };
                    let said = |v: Vec3<f64>| num::signed_tuple(s, v.to_array(), 2);
                    let steps: Vec<String> = (0..8)
                        .map(|k| {
                            let degrees = nose(k).angle_between(nose(k + 1)).to_degrees();
                            format!("{}°", num::fixed(s, degrees, 0))
                        })
                        .collect();
                    s.ex_view_path
                        .replace("{letter}", letter)
                        .replace("{from}", &said(nose(0)))
                        .replace("{to}", &said(nose(8)))
                        .replace("{steps}", &steps.join(", "))
                })
                .collect(),
            _ => Vec::new(),
        }
    }

    fn pictures_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>, i: usize, p: &Problem) {
        let scenes = Self::scenes(p, self.answers[i]);
        if scenes.is_empty() {
            return;
        }
        if !cx.has_renderer {
            ui.label(cx.s.no_gpu);
            return;
        }
        let spacing = ui.spacing().item_spacing.x;
        let width = ui.available_width().min(660.0);
        let three = scenes.len() == 3;
        let size = if three {
            let w = ((width - 2.0 * spacing) / 3.0).max(60.0);
            egui::vec2(w, (w * 0.9).clamp(90.0, 210.0))
        } else {
            egui::vec2(width.min(440.0), 250.0)
        };
        ui.horizontal(|ui| {
            for (j, scene) in scenes.into_iter().enumerate() {
                ui.vertical(|ui| {
                    if three {
                        ui.strong(LETTERS[j]);
                    }
                    let id = 1000 + (i * 3 + j) as u64;
                    let view = viewport::show(ui, cx.s, id, size, &mut self.cameras[i], scene);
                    let answer = self.answers[i];
                    crate::a11y::describe_view(ui, cx.s, &view, || {
                        Self::told_pictures(cx.s, p, answer)
                            .into_iter()
                            .nth(j)
                            .unwrap_or_default()
                    });
                });
            }
        });
    }

    /// The Check of exercise `i` as the course records it (none while nothing is chosen).
    fn course_record(&self, s: &'static Strings, i: usize, p: &Problem) -> Option<scorm::Checked> {
        let answer = self.answers[i];
        let form = p.kind.form();
        let kind = match form {
            Form::YesNo | Form::Choice if answer[0] == 0.0 => return None,
            // The radio buttons hold 1, 2, 3 exactly (yes, no; A, B, C).
            Form::YesNo => scorm::Answer::YesNo(answer[0] < 1.5),
            Form::Choice => scorm::Answer::Choice((1..=2).filter(|&k| answer[0] > k as f32 + 0.5).count()),
            Form::Quat | Form::AxisDegrees => scorm::Answer::Numbers(numbers(&answer)),
            Form::EulerDegrees => scorm::Answer::Numbers(numbers(&answer[..3])),
            Form::Counts => scorm::Answer::Numbers(numbers(&answer[..2])),
        };
        let verdict = p.check(typed(answer));
        let problems = self.problems();
        let right = problems
            .iter()
            .enumerate()
            .filter(|&(k, q)| {
                self.checked[k]
                    && matches!(q.check(typed(self.answers[k])), Verdict::Right | Verdict::RightNegated)
            })
            .count();
        Some(scorm::Checked {
            id: format!("ex{}-{}", i + 1, p.kind.id()),
            answer: kind,
            correct: matches!(verdict, Verdict::Right | Verdict::RightNegated),
            said: Self::verdict_text(s, verdict),
            progress: scorm::Progress {
                right,
                tried: self.checked[..problems.len()].iter().filter(|&&c| c).count(),
                total: problems.len(),
            },
        })
    }

    /// The teacher's Moodle package: version, pass rule, the button and what became of it.
    fn package_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        let heading = ui.strong(s.ex_scorm_heading);
        crate::a11y::heading(ui, &heading, 3);
        ui.horizontal_wrapped(|ui| {
            for version in Version::ALL {
                ui.radio_value(&mut self.package.version, version, version.name());
            }
        });
        ui.radio_value(&mut self.package.all_tried, false, s.ex_scorm_pass_right);
        ui.radio_value(&mut self.package.all_tried, true, s.ex_scorm_pass_tried);
        if self.package.all_tried {
            crate::num::add(
                ui,
                s,
                crate::num::slider(s, &mut self.package.mastery, 0..=100)
                    .suffix(" %")
                    .text(s.ex_scorm_mastery),
            );
        }
        if ui.button(s.ex_scorm_download).clicked() {
            let rule = if self.package.all_tried {
                PassRule::AllTried {
                    mastery: u8::try_from(self.package.mastery.min(100)).unwrap_or(100),
                }
            } else {
                PassRule::AllRight
            };
            // The set without this page's answers: every student starts it blank.
            let mut set = Self {
                kinds: self.kinds,
                count: self.count,
                seed: self.seed,
                variants: self.variants,
                ..Self::default()
            };
            let mut default = crate::link::Collector::default();
            Self::default().visit_link(&mut default);
            let mut state = crate::link::Collector::default();
            set.visit_link(&mut state);
            course::request_package(
                ui.ctx(),
                course::PackageRequest {
                    course: scorm::Course {
                        version: self.package.version,
                        rule,
                    },
                    lesson: self.id(),
                    changes: crate::link::encode_changes(&default, &state),
                },
            );
        }
        match course::package_status(ui.ctx()) {
            Some(course::PackageStatus::Making) => {
                ui.label(s.ex_scorm_making);
            }
            Some(course::PackageStatus::Saved(name)) => {
                ui.label(s.ex_scorm_saved.replace("{file}", &name));
            }
            Some(course::PackageStatus::Failed(why)) => {
                ui.colored_label(ui.visuals().error_fg_color, s.ex_scorm_failed.replace("{why}", &why));
            }
            None => {}
        }
        ui.small(s.ex_scorm_hint);
    }

    fn exercise_ui(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>, i: usize, p: &Problem) {
        let s = cx.s;
        // A group named "Exercise 3": its fields' names (1, i, j, k) repeat in every exercise.
        let group = egui::UiBuilder::new()
            .id_salt(i)
            .accessibility_role(egui::accesskit::Role::Group)
            .accessibility_label(s.ex_number.replace("{n}", &(i + 1).to_string()));
        ui.scope_builder(group, |ui| {
            ui.strong(format!("{}. {}", i + 1, Self::prompt(s, p)));
            if matches!(p.kind, Kind::FromMatrix | Kind::IsRotation) {
                for row in matrix_rows(s, &p.matrix) {
                    ui.monospace(row);
                }
            }
            self.pictures_ui(ui, cx, i, p);
            let form = p.kind.form();
            if Self::answer_ui(ui, s, &mut self.answers[i], form) {
                self.checked[i] = false;
            }
            ui.horizontal_wrapped(|ui| {
                let check = ui.button(s.ex_check);
                if check.clicked() {
                    self.checked[i] = true;
                    let verdict = if form.is_choice() && self.answers[i][0] == 0.0 {
                        s.ex_choose_first.to_owned()
                    } else {
                        Self::verdict_text(s, p.check(typed(self.answers[i])))
                    };
                    crate::a11y::announce(ui.ctx(), format!("{}. {verdict}", i + 1));
                    if let Some(checked) = self.course_record(s, i, p) {
                        course::record(ui.ctx(), checked);
                    }
                }
                if ui.button(s.ex_show).clicked() {
                    self.shown[i] = true;
                }
                if ui.small_button(s.ex_other_numbers).clicked() {
                    self.next_variant(i);
                }
            });
            if self.checked[i] {
                if form.is_choice() && self.answers[i][0] == 0.0 {
                    ui.label(s.ex_choose_first);
                } else {
                    Self::verdict_ui(ui, s, p.kind, p.check(typed(self.answers[i])));
                }
            }
            if self.shown[i] {
                for line in Self::steps(s, p) {
                    ui.monospace(line);
                }
            }
        });
        ui.separator();
    }
}

impl Lesson for ExercisesLesson {
    fn key_values(&self, s: &'static Strings) -> Vec<egui::RichText> {
        self.marks(s).into_iter().map(egui::RichText::new).collect()
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.ex_intro);
        let score = self.marks(s).swap_remove(0);
        ui.strong(score);
        let connection = course::connection(ui.ctx());
        match connection {
            Connection::Connected => {
                ui.label(s.ex_course_connected);
            }
            Connection::NotConnected => {
                ui.colored_label(ui.visuals().warn_fg_color, s.ex_course_not_connected);
            }
            Connection::None => {}
        }
        ui.separator();
        let before = (self.kinds, self.count, self.seed);
        // On a phone the sheet is a student's first sight of the lesson: the teacher's
        // choices fold away below the score.
        egui::CollapsingHeader::new(egui::RichText::new(s.ex_teacher).strong())
            .id_salt("ex_teacher")
            .default_open(!cx.phone)
            .show(ui, |ui| {
                for (k, kind) in Kind::ALL.into_iter().enumerate() {
                    if ui.checkbox(&mut self.kinds[k], kind_name(s, kind)).changed()
                        && !self.kinds.contains(&true)
                    {
                        // One kind at least: unticking the last one keeps it.
                        self.kinds[k] = true;
                    }
                }
                crate::num::add(
                    ui,
                    s,
                    crate::num::slider(s, &mut self.count, 1..=MAX as u64).text(s.ex_count),
                );
                if ui.button(s.ex_new_numbers).clicked() {
                    self.seed = (self.seed + 1) % 1_000_000;
                    self.variants = [0; MAX];
                }
                ui.small(s.ex_share_hint);
                // A student inside the course has no use for a package of it.
                if connection == Connection::None {
                    ui.separator();
                    self.package_ui(ui, s);
                }
            });
        if (self.kinds, self.count, self.seed) != before {
            self.forget_answers();
        }
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        let problems = self.problems();
        egui::ScrollArea::vertical()
            .auto_shrink([false; 2])
            .show(ui, |ui| {
                egui::Frame::NONE
                    .inner_margin(egui::Margin::same(16))
                    .show(ui, |ui| {
                        ui.heading(s.ex_title);
                        ui.label(s.ex_how);
                        ui.separator();
                        for (i, p) in problems.iter().enumerate() {
                            self.exercise_ui(ui, cx, i, p);
                        }
                    });
            });
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.growing_flags("ex", &mut self.kinds);
        if !self.kinds.contains(&true) {
            self.kinds = [true; KINDS];
        }
        v.uint("n", &mut self.count, 1..=MAX as u64);
        v.uint("seed", &mut self.seed, 0..=999_999);
        for (key, variant) in VARIANT_KEYS.into_iter().zip(&mut self.variants) {
            v.uint(key, variant, 0..=VARIANTS - 1);
        }
        for (key, answer) in ANSWER_KEYS.into_iter().zip(&mut self.answers) {
            v.floats(key, answer, -720.0..=720.0);
        }
        v.growing_flags("ck", &mut self.checked);
        v.growing_flags("sm", &mut self.shown);
        for (key, camera) in CAMERA_KEYS.into_iter().zip(&mut self.cameras) {
            crate::lesson::visit_camera(v, key, camera);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_set_cycles_through_the_kinds_ticked_and_one_seed_gives_one_set() {
        let mut lesson = ExercisesLesson::default();
        let kinds: Vec<Kind> = lesson.problems().iter().map(|p| p.kind).collect();
        assert_eq!(kinds, Kind::ALL);
        lesson.kinds = [false; KINDS];
        lesson.kinds[2] = true;
        lesson.count = 3;
        assert!(lesson.problems().iter().all(|p| p.kind == Kind::AxisAngle));
        assert_eq!(lesson.problems(), lesson.problems());
        let first = lesson.problems();
        lesson.seed += 1;
        assert_ne!(lesson.problems(), first);
        // Other numbers for the second exercise alone.
        let before = lesson.problems();
        lesson.next_variant(1);
        let after = lesson.problems();
        assert_eq!((before[0], before[2]), (after[0], after[2]));
        assert_ne!(before[1], after[1]);
    }

    #[test]
    fn whole_quaternions_are_written_as_the_lecture_writes_them() {
        assert_eq!(fmt_whole(Quat::new(1.0, -2.0, 0.0, 3.0)), "1 − 2i + 3k");
        assert_eq!(fmt_whole(Quat::new(2.0, -1.0, -1.0, 1.0)), "2 − i − j + k");
        assert_eq!(fmt_whole(Quat::new(0.0, -2.0, 2.0, 2.0)), "−2i + 2j + 2k");
        assert_eq!(fmt_whole(Quat::new(-1.0, 0.0, 0.0, 0.0)), "−1");
        assert_eq!(fmt_whole(Quat::new(0.0, 0.0, 0.0, 0.0)), "0");
    }

    #[test]
    fn every_exercise_has_words_and_steps_in_both_languages() {
        for s in [&crate::i18n::EN, &crate::i18n::FR] {
            for kind in Kind::ALL {
                for seed in 0..20 {
                    let p = Problem::generate(kind, seed);
                    let prompt = ExercisesLesson::prompt(s, &p);
                    assert!(!prompt.contains('{'), "{prompt}");
                    assert!(ExercisesLesson::steps(s, &p).iter().all(|l| !l.contains("NaN")));
                }
            }
        }
    }
}
