//! Memory and operation cost: the lecture's tables, produced by running the core's generic
//! code with a counting scalar, and a benchmark timed in the user's own browser.

use std::hint::black_box;

use qp_core::cost::{self, CostGroup, CostRow, Representation, Standing};
use qp_core::{Mat3, Quat, Vec3};

use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;

/// Operations per timed batch: large enough to dwarf the timer's resolution, small enough for one frame.
const BATCH: usize = 200_000;

/// One timed result, nanoseconds per operation.
#[derive(Clone, Debug)]
struct Timing {
    name: &'static str,
    /// The core function timed, as the cost table names it.
    function: &'static str,
    ns: f64,
}

/// The pairs of timings the page compares with their operation counts: composition, rotation.
const COMPARED: [(&str, &str); 2] = [
    (cost::MAT3_MUL_MAT3, cost::QUAT_MUL_QUAT),
    (cost::QUAT_MUL_VEC3, cost::MAT3_MUL_VEC3),
];

/// State of the cost lesson.
#[derive(Default)]
pub struct CostLesson {
    rows: Option<Vec<CostRow>>,
    timings: Vec<Timing>,
}

fn time_per_op(mut f: impl FnMut(usize)) -> f64 {
    // Warm up, then time the best of three batches: the least disturbed by the rest of the page.
    f(1000);
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let start = web_time::Instant::now();
        f(BATCH);
        best = best.min(start.elapsed().as_secs_f64());
    }
    best * 1e9 / BATCH as f64
}

fn run_benchmark(s: &'static Strings) -> Vec<Timing> {
    let q1 = Quat::from_axis_angle(Vec3::new(0.3_f32, -0.5, 0.8), 0.9)
        .unwrap_or_else(|_| Quat::identity());
    let q2 = Quat::from_axis_angle(Vec3::new(-0.2_f32, 0.7, 0.1), 0.4)
        .unwrap_or_else(|_| Quat::identity());
    let (m1, m2) = (q1.to_mat3(), q2.to_mat3());
    let v = Vec3::new(0.4_f32, -1.2, 0.7);
    let compose_m = time_per_op(|n| {
        let mut m: Mat3<f32> = m1;
        for _ in 0..n {
            m = black_box(m2) * m;
        }
        black_box(m);
    });
    let compose_q = time_per_op(|n| {
        let mut q = q1;
        for _ in 0..n {
            q = black_box(q2) * q;
        }
        black_box(q);
    });
    let rotate_m = time_per_op(|n| {
        let mut u = v;
        for _ in 0..n {
            u = black_box(m1).mul_vec3(u);
        }
        black_box(u);
    });
    let rotate_q = time_per_op(|n| {
        let mut u = v;
        for _ in 0..n {
            u = black_box(q1).mul_vec3(u);
        }
        black_box(u);
    });
    vec![
        Timing {
            name: s.bench_compose_m,
            function: COMPARED[0].0,
            ns: compose_m,
        },
        Timing {
            name: s.bench_compose_q,
            function: COMPARED[0].1,
            ns: compose_q,
        },
        Timing {
            name: s.bench_rotate_m,
            function: COMPARED[1].1,
            ns: rotate_m,
        },
        Timing {
            name: s.bench_rotate_q,
            function: COMPARED[1].0,
            ns: rotate_q,
        },
    ]
}

/// The core writes formulas with subscript letters that the page's fonts lack: spell them in
/// plain letters (R₂ᵢₖ → R₂ik) instead of drawing missing glyphs; subscript digits stay.
fn plain_math(formula: &str) -> String {
    let mut out = String::with_capacity(formula.len());
    for c in formula.chars() {
        match c {
            'ᵢ' => out.push('i'),
            'ⱼ' => out.push('j'),
            'ₖ' => out.push('k'),
            'ₓ' => out.push('x'),
            _ => out.push(c),
        }
    }
    out
}

fn group_title(s: &'static Strings, g: CostGroup) -> &'static str {
    match g {
        CostGroup::Composition => s.cost_composition,
        CostGroup::RotateVector => s.cost_rotation,
        CostGroup::Conversion => s.cost_conversion,
    }
}

impl Lesson for CostLesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.cost_intro);
        ui.separator();
        ui.strong(s.memory_title);
        let name = |row: &cost::MemoryRow| match row.representation {
            Representation::Matrix => s.mem_matrix,
            Representation::Quaternion => s.mem_quat,
            Representation::AxisAngle => s.mem_axis_angle,
            Representation::RotationVector => s.mem_rotvec,
        };
        let body = egui::TextStyle::Body.resolve(ui.style()).size;
        if ui.available_width() < NARROW_MEMORY * body {
            for row in cost::memory_table() {
                ui.label(format!(
                    "{} {}{} {}, {}{} {}",
                    s.tag(name(&row)),
                    s.measured,
                    s.colon,
                    row.numbers,
                    s.lecture,
                    s.colon,
                    row.lecture
                ));
            }
        } else {
            egui::Grid::new("memory").striped(true).show(ui, |ui| {
                ui.label("");
                ui.label(s.measured);
                ui.label(s.lecture);
                ui.end_row();
                for row in cost::memory_table() {
                    ui.label(name(&row));
                    ui.monospace(row.numbers.to_string());
                    ui.monospace(row.lecture.to_string());
                    ui.end_row();
                }
            });
        }
        ui.small(s.memory_note);
        ui.separator();
        if ui.button(s.run_benchmark).clicked() {
            self.timings = run_benchmark(s);
        }
        ui.small(s.benchmark_hint);
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        if self.rows.is_none() {
            self.rows = Some(cost::cost_table());
        }
        let rows = self.rows.as_deref().unwrap_or_default();
        egui::Frame::central_panel(ui.style())
            .fill(egui::Color32::TRANSPARENT)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    for group in [
                        CostGroup::Composition,
                        CostGroup::RotateVector,
                        CostGroup::Conversion,
                    ] {
                        ui.heading(group_title(s, group));
                        if ui.available_width() < NARROW_TABLE {
                            for r in rows.iter().filter(|r| r.group == group) {
                                row_card(ui, s, r, rows);
                            }
                        } else {
                        egui::Grid::new(format!("cost_{group:?}"))
                                .striped(true)
                                .show(ui, |ui| {
                                    for h in [
                                        s.col_code,
                                        "×",
                                        "+ −",
                                        "sin cos",
                                        "÷ sqrt",
                                        s.col_total,
                                        s.lecture,
                                    ] {
                                        ui.strong(h);
                                    }
                                    ui.end_row();
                                    for r in rows.iter().filter(|r| r.group == group) {
                                        let c = r.counts;
                                        ui.monospace(r.function);
                                        ui.monospace(c.mul.to_string());
                                        ui.monospace(c.add.to_string());
                                        ui.monospace(c.trig.to_string());
                                        ui.monospace((c.div + c.sqrt).to_string());
                                        ui.monospace(c.total().to_string());
                                        verdict(ui, s, r, rows);
                                        ui.end_row();
                                    }
                                });
                        }
                        // Formulas under the table, one a line, wrapping at the panel's edge:
                        // as a grid column they ran past it.
                        ui.strong(s.col_formula);
                        for r in rows.iter().filter(|r| r.group == group) {
                            ui.horizontal_wrapped(|ui| {
                                ui.monospace(s.tag(r.function));
                                ui.label(plain_math(r.formula));
                            });
                        }
                        ui.add_space(8.0);
                    }
                    let many = cost::rotate_many_cost(1000);
                    ui.label(format!(
                        "{} {} ×{} {} ×{}{} + −  ({})",
                        s.tag(s.many_vectors),
                        crate::num::whole(s, 1000_u64),
                        s.colon,
                        crate::num::whole(s, many.mul),
                        s.list_separator,
                        crate::num::whole(s, many.add),
                        s.many_vectors_formula
                    ));
                    ui.separator();
                    timings_ui(&self.timings, rows, ui, s);
                });
            });
    }

    fn visit_link(&mut self, _v: &mut dyn Visitor) {
        // The tables are computed and the timings measured: a link has nothing to carry.
    }
}

/// Below this width (in body text sizes) the memory table is one line per representation:
/// its longest name and two columns need about 24 of them.
const NARROW_MEMORY: f32 = 24.0;

/// Below this width (points) the tables become one card per function: seven columns do not
/// fit a phone.
const NARROW_TABLE: f32 = 620.0;

/// One function's counts as a few wrapping lines, for a narrow screen.
fn row_card(ui: &mut egui::Ui, s: &'static Strings, r: &CostRow, rows: &[CostRow]) {
    let c = r.counts;
    ui.monospace(r.function);
    ui.horizontal_wrapped(|ui| {
        for (what, n) in [
            ("×", c.mul),
            ("+ −", c.add),
            ("sin cos", c.trig),
            ("÷ sqrt", c.div + c.sqrt),
            (s.col_total, c.total()),
        ] {
            ui.label(format!("{what} {n}"));
        }
        verdict(ui, s, r, rows);
    });
    ui.add_space(4.0);
}

/// The row against the lecture's count: the same, the lecture's different figure, or (an
/// extra row) how it stands against the lecture's nearest row.
fn verdict(ui: &mut egui::Ui, s: &'static Strings, r: &CostRow, rows: &[CostRow]) {
    match r.lecture {
        Some(l) if r.matches_lecture() => {
            ui.colored_label(
                crate::style::palette::HOLDS,
                format!("{} ({})", s.same_as_lecture, l.mul + l.add + l.trig),
            );
        }
        Some(l) => {
            ui.colored_label(
                ui.visuals().error_fg_color,
                format!("{} {}", s.lecture_says, l.mul + l.add + l.trig),
            );
        }
        None => standing_label(ui, s, r, rows),
    }
}

/// What an extra row is against the lecture: fewer, more or as many operations, or no lecture row.
fn standing_label(ui: &mut egui::Ui, s: &'static Strings, row: &CostRow, rows: &[CostRow]) {
    let total = |f: &str| {
        rows.iter()
            .find(|r| r.function == f)
            .map_or(0, |r| r.counts.total())
    };
    let n = row.counts.total().to_string();
    let (text, than) = match row.standing(rows) {
        Standing::Fewer { than, .. } => (s.standing_fewer, Some(than)),
        Standing::More { than, .. } => (s.standing_more, Some(than)),
        Standing::AsMany { than } => (s.standing_as_many, Some(than)),
        Standing::Lecture { .. } | Standing::NoLectureRow => (s.standing_none, None),
    };
    let text = text
        .replace("{n}", &n)
        .replace("{lecture}", &than.map_or(0, total).to_string());
    let label = ui.label(text);
    if let Some(than) = than {
        label.on_hover_text(s.standing_against.replace("{row}", than));
    }
}

fn timings_ui(timings: &[Timing], rows: &[CostRow], ui: &mut egui::Ui, s: &'static Strings) {
    {
        ui.heading(s.benchmark_title);
        if timings.is_empty() {
            ui.label(s.benchmark_not_run);
            return;
        }
        let max = timings.iter().map(|t| t.ns).fold(0.0, f64::max).max(1e-9);
        for t in timings {
            ui.horizontal_wrapped(|ui| {
                let room = ui.available_width();
                ui.add_sized([260.0_f32.min(room), 18.0], egui::Label::new(t.name));
                let w = (t.ns / max) as f32 * 300.0_f32.min(room - 90.0);
                let (rect, _) =
                    ui.allocate_exact_size(egui::vec2(w.max(1.0), 14.0), egui::Sense::hover());
                ui.painter()
                    .rect_filled(rect, 2.0, crate::style::palette::TIMING_BAR);
                ui.monospace(format!("{} ns", crate::num::fixed(s, t.ns, 2)));
            });
        }
        for ((slower, faster), what) in COMPARED.into_iter().zip([s.ratio_compose, s.ratio_rotate])
        {
            if let Some(line) = ratio_line(timings, rows, slower, faster, s) {
                ui.label(format!("{} {line}", s.tag(what)));
            }
        }
        ui.label(s.why_times_differ);
    }
}

/// "measured (operations a / b = r)" for two timed functions, the operation totals from the counted table.
fn ratio_line(
    timings: &[Timing],
    rows: &[CostRow],
    slower: &str,
    faster: &str,
    s: &Strings,
) -> Option<String> {
    let time = |f: &str| timings.iter().find(|t| t.function == f).map(|t| t.ns);
    let ops = |f: &str| cost::counts_of(rows, f).map(|c| c.total());
    let (a, b) = (ops(slower)?, ops(faster)?);
    let measured = time(slower)? / time(faster)?.max(1e-12);
    let counted = a as f64 / b as f64;
    Some(format!(
        "{} ({} {a} / {b} = {})",
        crate::num::fixed(s, measured, 2),
        s.op_ratio,
        crate::num::fixed(s, counted, 2)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_compared_ratios_are_the_counted_ones() {
        let rows = cost::cost_table();
        let timings: Vec<Timing> = [
            ("Mat3 * Mat3", 3.0),
            ("Quat * Quat", 2.0),
            ("Mat3::mul_vec3", 1.0),
            ("Quat::mul_vec3", 2.0),
        ]
        .into_iter()
        .map(|(function, ns)| Timing {
            name: "",
            function,
            ns,
        })
        .collect();
        let s = crate::i18n::Lang::En.strings();
        // The lecture's counts: 27 + 18 = 45 against 16 + 12 = 28 for a composition.
        let compose = ratio_line(&timings, &rows, COMPARED[0].0, COMPARED[0].1, s).unwrap();
        assert_eq!(compose, format!("1.50 ({} 45 / 28 = 1.61)", s.op_ratio));
        let rotate = ratio_line(&timings, &rows, COMPARED[1].0, COMPARED[1].1, s).unwrap();
        let (q, m) = (
            cost::counts_of(&rows, "Quat::mul_vec3").unwrap().total(),
            cost::counts_of(&rows, "Mat3::mul_vec3").unwrap().total(),
        );
        assert_eq!(m, 15);
        assert!(
            rotate.starts_with("2.00 (") && rotate.contains(&format!("{q} / 15 =")),
            "{rotate}"
        );
    }

    #[test]
    fn formulas_are_spelled_in_characters_the_fonts_have() {
        assert_eq!(
            plain_math("(R₂R₁)ᵢⱼ = Σₖ R₂ᵢₖ R₁ₖⱼ"),
            "(R₂R₁)ij = Σk R₂ik R₁kj"
        );
        assert_eq!(plain_math("N Nᵀ, aa′, R₂ᵢₖ"), "N Nᵀ, aa′, R₂ik");
    }

    #[test]
    fn the_table_shown_is_the_counted_one() {
        // The lesson shows cost_table() itself: every lecture row must match what was counted.
        let rows = cost::cost_table();
        let lecture_rows: Vec<_> = rows.iter().filter(|r| r.lecture.is_some()).collect();
        assert_eq!(lecture_rows.len(), 6);
        assert!(lecture_rows.iter().all(|r| r.matches_lecture()));
    }
}
