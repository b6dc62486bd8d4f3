//! Exercises: the page asks, checks the student's quaternion and names the mistake it
//! matches; the set, its numbers and the answers live in the link.

use qp_core::exercise::{Kind, Mistake, Problem, Verdict};
use qp_core::{Quat, Vec3};

use super::common;
use super::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::num;

/// The most exercises a set holds.
const MAX: usize = 6;
/// The link keys of the answers, one per exercise.
const ANSWER_KEYS: [&str; MAX] = ["a0", "a1", "a2", "a3", "a4", "a5"];

/// State of the exercises lesson.
pub struct ExercisesLesson {
    /// Which kinds the set draws from ([`Kind::ALL`] order; one at least).
    kinds: [bool; 5],
    /// How many exercises (1 to [`MAX`]).
    count: u64,
    /// The numbers' seed: the same seed gives every student the same numbers.
    seed: u64,
    /// The quaternions typed, (w, x, y, z).
    answers: [[f32; 4]; MAX],
    /// Which answers were checked.
    checked: [bool; MAX],
    /// Which answers were revealed ("Show me").
    shown: [bool; MAX],
}

impl Default for ExercisesLesson {
    fn default() -> Self {
        Self {
            kinds: [true; 5],
            count: 5,
            seed: 1,
            answers: [[0.0; 4]; MAX],
            checked: [false; MAX],
            shown: [false; MAX],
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
    }
}

/// The title of the lesson that shows what a mistake got wrong.
fn lesson_of(s: &'static Strings, kind: Kind, mistake: Mistake) -> &'static str {
    match mistake {
        Mistake::ReversedOrder if kind == Kind::Compose => s.composition_title,
        Mistake::ReversedOrder
        | Mistake::SquareAsPlusOne
        | Mistake::NoCrossProduct
        | Mistake::ComponentWise => s.algebra_title,
        Mistake::FullAngle | Mistake::DoubledAngle | Mistake::DegreesAsRadians => {
            s.rotation_title
        }
        Mistake::ScalarLast => s.represent_title,
        Mistake::NotNormalised | Mistake::LongWay => s.interpolation_title,
    }
}

/// `a + bi + cj + dk` with whole numbers, as a prompt writes Q.
fn fmt_whole(q: Quat<f64>) -> String {
    let mut out = format!("{}", q.w);
    for (v, unit) in [(q.x, "i"), (q.y, "j"), (q.z, "k")] {
        out.push_str(if v < 0.0 { " − " } else { " + " });
        out.push_str(&v.abs().to_string());
        out.push_str(unit);
    }
    out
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

impl ExercisesLesson {
    /// The set's exercises, drawn from the seed.
    fn problems(&self) -> Vec<Problem> {
        let kinds: Vec<Kind> = Kind::ALL
            .into_iter()
            .zip(self.kinds)
            .filter_map(|(k, on)| on.then_some(k))
            .collect();
        (0..self.count as usize)
            .map(|i| Problem::generate(kinds[i % kinds.len()], self.seed * 100 + i as u64))
            .collect()
    }

    fn forget_answers(&mut self) {
        self.answers = [[0.0; 4]; MAX];
        self.checked = [false; MAX];
        self.shown = [false; MAX];
    }

    fn prompt(s: &'static Strings, p: &Problem) -> String {
        let [a, b] = p.operands;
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
                .replace("{deg}", &num::fixed(s, p.degrees[0], 0))
                .replace("{n}", &fmt_axis(s, p.axes[0])),
            Kind::Compose => s
                .ex_prompt_compose
                .replace("{d1}", &num::fixed(s, p.degrees[0], 0))
                .replace("{n1}", &fmt_axis(s, p.axes[0]))
                .replace("{d2}", &num::fixed(s, p.degrees[1], 0))
                .replace("{n2}", &fmt_axis(s, p.axes[1])),
            Kind::Slerp => s
                .ex_prompt_slerp
                .replace("{d1}", &num::fixed(s, p.degrees[0], 0))
                .replace("{d2}", &num::fixed(s, p.degrees[1], 0))
                .replace("{n}", &fmt_axis(s, p.axes[0])),
        }
    }

    /// The answer with the steps that lead to it.
    fn steps(s: &'static Strings, p: &Problem) -> Vec<String> {
        let [a, b] = p.operands;
        let answer = common::format_quat(s, p.answer().cast());
        match p.kind {
            Kind::UnitProduct => vec![format!(
                "{}{} = {answer}",
                unit_symbol(a),
                unit_symbol(b)
            )],
            Kind::Product => {
                let (va, vb) = (a.vector(), b.vector());
                vec![
                    format!(
                        "aa′ − V·V′ = {}",
                        num::fixed(s, a.w * b.w - va.dot(vb), 0)
                    ),
                    format!(
                        "aV′ + a′V + V×V′ = {}",
                        num::signed_tuple(s, (vb * a.w + va * b.w + va.cross(vb)).to_array(), 0)
                    ),
                    format!("Q·Q′ = {answer}"),
                ]
            }
            Kind::AxisAngle => vec![
                format!(
                    "Φ = θ/2 = {}°",
                    num::fixed(s, p.degrees[0] / 2.0, 1)
                ),
                format!("Q = cos Φ + sin Φ N = {answer}"),
            ],
            Kind::Compose => vec![
                format!("Q1 = {}", common::format_quat(s, a.cast())),
                format!("Q2 = {}", common::format_quat(s, b.cast())),
                format!("Q2·Q1 = {answer}"),
            ],
            Kind::Slerp => vec![
                format!("q0 = {}", common::format_quat(s, a.cast())),
                format!("q1 = {}", common::format_quat(s, b.cast())),
                format!(
                    "slerp(q0, q1, 1/2): 2Φ = {}°, q = {answer}",
                    num::fixed(s, f64::midpoint(p.degrees[0], p.degrees[1]), 1)
                ),
            ],
        }
    }

    fn verdict_ui(ui: &mut egui::Ui, s: &'static Strings, kind: Kind, verdict: Verdict) {
        let good = crate::style::palette::HOLDS;
        let bad = ui.visuals().error_fg_color;
        match verdict {
            Verdict::Right => {
                ui.colored_label(good, s.ex_right);
            }
            Verdict::RightNegated => {
                ui.colored_label(good, s.ex_right_negated);
            }
            Verdict::Wrong(Some(m)) => {
                ui.colored_label(bad, format!("{} {}", s.ex_wrong, mistake_text(s, m)));
                let title = lesson_of(s, kind, m);
                if ui.link(s.ex_see.replace("{lesson}", title)).clicked()
                    && let Some(id) = super::id_of_title(s, title)
                {
                    super::open_lesson(ui.ctx(), id);
                }
            }
            Verdict::Wrong(None) => {
                ui.colored_label(bad, s.ex_wrong_plain);
            }
        }
    }

    fn exercise_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings, i: usize, p: &Problem) {
        ui.push_id(i, |ui| {
            ui.strong(format!("{}. {}", i + 1, Self::prompt(s, p)));
            if common::number_row(ui, s, &mut self.answers[i], &["1", "i", "j", "k"], -100.0..=100.0)
            {
                self.checked[i] = false;
            }
            ui.horizontal_wrapped(|ui| {
                if ui.button(s.ex_check).clicked() {
                    self.checked[i] = true;
                }
                if ui.button(s.ex_show).clicked() {
                    self.shown[i] = true;
                }
            });
            if self.checked[i] {
                let typed = Quat::from_wxyz(self.answers[i]).cast::<f64>();
                Self::verdict_ui(ui, s, p.kind, p.check(typed));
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
    fn id(&self) -> &'static str {
        "exercises"
    }

    fn title(&self, s: &'static Strings) -> &'static str {
        s.ex_title
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.ex_intro);
        let problems = self.problems();
        let right = problems
            .iter()
            .enumerate()
            .filter(|(i, p)| {
                self.checked[*i]
                    && matches!(
                        p.check(Quat::from_wxyz(self.answers[*i]).cast()),
                        Verdict::Right | Verdict::RightNegated
                    )
            })
            .count();
        ui.strong(
            s.ex_score
                .replace("{right}", &right.to_string())
                .replace("{count}", &problems.len().to_string()),
        );
        ui.separator();
        ui.strong(s.ex_teacher);
        let before = (self.kinds, self.count, self.seed);
        for (k, kind) in Kind::ALL.into_iter().enumerate() {
            if ui.checkbox(&mut self.kinds[k], kind_name(s, kind)).changed()
                && !self.kinds.contains(&true)
            {
                // One kind at least: unticking the last one keeps it.
                self.kinds[k] = true;
            }
        }
        ui.add(num::slider(s, &mut self.count, 1..=MAX as u64).text(s.ex_count));
        if ui.button(s.ex_new_numbers).clicked() {
            self.seed = (self.seed + 1) % 1_000_000;
        }
        if (self.kinds, self.count, self.seed) != before {
            self.forget_answers();
        }
        ui.small(s.ex_share_hint);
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
                            self.exercise_ui(ui, s, i, p);
                        }
                    });
            });
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.flags("ex", &mut self.kinds);
        if !self.kinds.contains(&true) {
            self.kinds = [true; 5];
        }
        v.uint("n", &mut self.count, 1..=MAX as u64);
        v.uint("seed", &mut self.seed, 0..=999_999);
        for (key, answer) in ANSWER_KEYS.into_iter().zip(&mut self.answers) {
            v.floats(key, answer, -100.0..=100.0);
        }
        v.flags("ck", &mut self.checked);
        v.flags("sm", &mut self.shown);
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
        lesson.kinds = [false, false, true, false, false];
        lesson.count = 3;
        assert!(lesson.problems().iter().all(|p| p.kind == Kind::AxisAngle));
        assert_eq!(lesson.problems(), lesson.problems());
        let first = lesson.problems();
        lesson.seed += 1;
        assert_ne!(lesson.problems(), first);
    }

    #[test]
    fn whole_quaternions_are_written_as_the_lecture_writes_them() {
        assert_eq!(fmt_whole(Quat::new(1.0, -2.0, 0.0, 3.0)), "1 − 2i + 0j + 3k");
    }
}
