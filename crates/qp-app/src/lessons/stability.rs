//! Numerical stability: compose many small random rotations in f32 by matrices and by
//! quaternions and watch them drift from an f64 reference (the lecture: quaternions are
//! "numériquement plus stables").

use qp_core::stability::{StabilityConfig, StabilityStep, compose_random_rotations};

use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::plot::{self, Series};

/// Points drawn per curve, whatever the number of steps.
const POINTS: usize = 240;

/// State of the stability lesson.
pub struct StabilityLesson {
    steps: usize,
    max_angle_deg: f64,
    seed: u64,
    run: Option<Vec<StabilityStep>>,
    /// The steps, largest step and seed `run` was computed with.
    run_for: (usize, f64, u64),
    /// Show the repaired runs (re-orthonormalised matrix, renormalised quaternion).
    repair: bool,
}

impl Default for StabilityLesson {
    fn default() -> Self {
        Self {
            steps: 20_000,
            max_angle_deg: 3.0,
            seed: 2008,
            run: None,
            run_for: (0, 0.0, 0),
            repair: false,
        }
    }
}

/// log10 of an error, floored so exact zeros stay on the plot.
fn lg(v: f64) -> f32 {
    v.max(1e-12).log10() as f32
}

impl StabilityLesson {
    fn compute(&mut self) {
        self.run_for = (self.steps, self.max_angle_deg, self.seed);
        self.run = Some(compose_random_rotations(StabilityConfig {
            steps: self.steps.clamp(10, 200_000),
            max_angle: self.max_angle_deg.clamp(0.01, 90.0).to_radians(),
            seed: self.seed,
        }));
    }
}

/// The lecture's "plus stables numériquement", said plainly against this run's last step.
fn claim(s: &'static Strings, last: &StabilityStep) -> String {
    let ratio = last.quat_angle_error / last.matrix_angle_error.max(f64::MIN_POSITIVE);
    let text = if ratio > 1.0 {
        s.stab_claim_contradicted
    } else {
        s.stab_claim_holds
    };
    text.replace("{n}", &crate::num::whole(s, last.step as u64))
        .replace("{ratio}", &crate::num::fixed(s, ratio, 2))
}

fn series<'a>(
    run: &[StabilityStep],
    name: &'a str,
    color: egui::Color32,
    f: impl Fn(&StabilityStep) -> f64,
) -> Series<'a> {
    let stride = (run.len() / POINTS).max(1);
    Series {
        name,
        color,
        points: run
            .iter()
            .step_by(stride)
            .map(|s| [(s.step.max(1) as f32).log10(), lg(f(s))])
            .collect(),
    }
}

impl Lesson for StabilityLesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.stability_intro);
        crate::num::add(ui, s,
            crate::num::slider(s, &mut self.steps, 100..=200_000)
                .logarithmic(true)
                .text(s.stab_steps),
        );
        crate::num::add(ui, s,
            crate::num::slider(s, &mut self.max_angle_deg, 0.1..=30.0)
                .suffix("°")
                .text(s.stab_angle),
        );
        ui.horizontal_wrapped(|ui| {
            let l = ui.label(s.stab_seed);
            crate::num::add(ui, s, crate::num::drag_value(s, &mut self.seed, 0..=u64::MAX))
                .labelled_by(l.id);
        });
        // At the link's precision (f32), so that a shared link reruns this very run.
        #[allow(clippy::cast_possible_truncation, reason = "rounding to f32 is the point")]
        let step = self.max_angle_deg as f32;
        self.max_angle_deg = f64::from(step);
        // The plots always show the run of the numbers above them (as a link reopens them):
        // one seed gives one run, so there is nothing to run again by hand.
        let stale = self.run_for != (self.steps, self.max_angle_deg, self.seed);
        if self.run.is_none() || stale {
            self.compute();
        }
        // The repair: a matrix re-orthonormalised (one polar step) and a quaternion renormalised
        // after every composition; the table and the plots add their errors.
        ui.checkbox(&mut self.repair, s.stab_repair)
            .on_hover_text(s.stab_repair_hint);
        if let Some(last) = self.run.as_ref().and_then(|r| r.last()) {
            ui.separator();
            ui.strong(format!(
                "{} N = {}",
                s.stab_after,
                crate::num::whole(s, last.step as u64)
            ));
            egui::Grid::new("stab_last").striped(true).show(ui, |ui| {
                let rows = [
                    ("‖RᵀR − I‖", last.matrix_orthogonality, false),
                    (s.stab_m_reortho, last.matrix_reortho_orthogonality, true),
                    ("|‖q‖ − 1|", last.quat_norm_error, false),
                    (s.stab_q_renorm, last.quat_renorm_norm_error, true),
                    (s.stab_m_angle, last.matrix_angle_error.to_degrees(), false),
                    (s.stab_q_angle, last.quat_angle_error.to_degrees(), false),
                ];
                for (name, v, repaired) in rows {
                    if repaired && !self.repair {
                        continue;
                    }
                    ui.label(name);
                    ui.monospace(crate::num::scientific(s, v, 2));
                    ui.end_row();
                }
            });
            ui.label(s.stab_conclusion);
        }
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        // In an embed the side panel, which runs the composition, is not drawn: run it here.
        if self.run.is_none() {
            self.compute();
        }
        let Some(run) = &self.run else { return };
        egui::Frame::central_panel(ui.style())
            .fill(egui::Color32::TRANSPARENT)
            .show(ui, |ui| {
                let x1 = (run.len().max(10) as f32).log10();
                let h = (ui.available_height() / 2.0 - 40.0).max(120.0);
                let red = crate::style::palette::MATRIX_CURVE;
                let blue = crate::style::palette::QUAT_CURVE;
                let light_red = crate::style::palette::MATRIX_REPAIRED;
                let light_blue = crate::style::palette::QUAT_REPAIRED;
                let mut constraint = vec![
                    series(run, s.stab_curve_matrix, red, |s| s.matrix_orthogonality),
                    series(run, s.stab_curve_quat, blue, |s| s.quat_norm_error),
                ];
                let mut angle = vec![
                    series(run, s.stab_curve_matrix, red, |s| s.matrix_angle_error.to_degrees()),
                    series(run, s.stab_curve_quat, blue, |s| s.quat_angle_error.to_degrees()),
                ];
                if self.repair {
                    constraint.push(series(run, s.stab_curve_matrix_repaired, light_red, |s| {
                        s.matrix_reortho_orthogonality
                    }));
                    constraint.push(series(run, s.stab_curve_quat_repaired, light_blue, |s| {
                        s.quat_renorm_norm_error
                    }));
                    angle.push(series(run, s.stab_curve_quat_repaired, light_blue, |s| {
                        s.quat_renorm_angle_error.to_degrees()
                    }));
                }
                let n_axis = plot::Axis {
                    title: s.stab_steps,
                    scale: plot::Scale::Log10,
                };
                let plot_of = |label, y_title| plot::Plot {
                    label,
                    x: n_axis,
                    y: plot::Axis {
                        title: y_title,
                        scale: plot::Scale::Log10,
                    },
                    height: h,
                    x_range: (0.0, x1),
                    cursor: None,
                    y_ceiling: None,
                };
                ui.strong(s.stab_plot_constraint);
                plot::line_plot(
                    ui,
                    s,
                    &plot_of(s.stab_plot_constraint, s.stab_axis_constraint),
                    &constraint,
                );
                ui.strong(s.stab_plot_angle);
                plot::line_plot(
                    ui,
                    s,
                    &plot_of(s.stab_plot_angle, s.stab_axis_angle),
                    &angle,
                );
                ui.label(s.stab_legend);
                if let Some(last) = run.last() {
                    ui.label(claim(s, last));
                }
            });
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.flag("rep", &mut self.repair);
        let before = (self.steps, self.max_angle_deg, self.seed);
        let mut steps = self.steps as u64;
        v.uint("n", &mut steps, 100..=200_000);
        self.steps = steps as usize;
        // Stored as f32 in the link: the slider's step is far coarser than f32's precision.
        let mut step = self.max_angle_deg as f32;
        v.float("step", &mut step, 0.1..=30.0);
        if step.to_bits() != (self.max_angle_deg as f32).to_bits() {
            self.max_angle_deg = f64::from(step);
        }
        v.uint("seed", &mut self.seed, 0..=u64::MAX);
        if (self.steps, self.max_angle_deg, self.seed) != before {
            self.run = None;
        }
    }
}
