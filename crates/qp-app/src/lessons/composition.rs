//! Composition: applying R1 (Q1) then R2 (Q2) is the single rotation Q2·Q1 — and order matters.

use qp_core::{Quat, Vec3};
use qp_render::{OrbitCamera, Scene};

use super::common::{self, AxisAngleInput, format_quat};
use crate::command::Command;
use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::timeline::Timeline;
use crate::viewport;

const MAX_CHAIN: usize = 6;

/// Presets: (name, chain of (axis, degrees)).
/// A rotation as (axis, degrees).
type Turn = ([f32; 3], f32);

fn presets(s: &'static Strings) -> [(&'static str, Vec<Turn>); 4] {
    [
        (
            s.preset_x_then_y,
            vec![([1.0, 0.0, 0.0], 90.0), ([0.0, 1.0, 0.0], 90.0)],
        ),
        (
            s.preset_x_then_z,
            vec![([1.0, 0.0, 0.0], 90.0), ([0.0, 0.0, 1.0], 90.0)],
        ),
        (
            s.preset_half_turns,
            vec![([1.0, 0.0, 0.0], 180.0), ([0.0, 1.0, 0.0], 180.0)],
        ),
        (
            s.preset_three,
            vec![
                ([0.0, 0.0, 1.0], 90.0),
                ([1.0, 0.0, 0.0], 90.0),
                ([0.0, 1.0, 0.0], -45.0),
            ],
        ),
    ]
}

/// State of the composition lesson.
pub struct CompositionLesson {
    chain: Vec<AxisAngleInput>,
    pub(super) timeline: Timeline,
    /// The first view's camera, shared by both views unless `unlinked`.
    cameras: [OrbitCamera; 2],
    /// Each view has its own camera (off by default: side-by-side views compare best from one viewpoint).
    unlinked: bool,
    /// Which views are drawn: the chain as set, and reversed (at least one; a slide may
    /// show one alone).
    views: [bool; 2],
    /// "Predict, then reveal": Q2·Q1 and its single rotation hidden until predicted.
    predict: common::Prediction<4>,
    /// The phase last seen, so that a new one is announced while playing.
    phase_seen: Option<usize>,
}

impl Default for CompositionLesson {
    fn default() -> Self {
        let chain = vec![
            AxisAngleInput::new([1.0, 0.0, 0.0], 90.0),
            AxisAngleInput::new([0.0, 1.0, 0.0], 90.0),
        ];
        let end = chain.len() as f32 + 1.0;
        Self {
            chain,
            // A step is one phase: from one rotation's start to the next.
            timeline: Timeline::new(end, 0.6, 1.0),
            cameras: [OrbitCamera::default(); 2],
            unlinked: false,
            views: [true; 2],
            predict: common::Prediction::default(),
            phase_seen: None,
        }
    }
}

/// The product Qn ⋯ Q2·Q1 of a chain applied first to last (the lecture: "R1 puis R2 → Q2Q1").
fn product(chain: &[Quat<f32>]) -> Quat<f32> {
    chain.iter().fold(Quat::identity(), |acc, &q| q * acc)
}

impl CompositionLesson {
    fn quats(&self) -> Vec<Quat<f32>> {
        self.chain.iter().map(|r| r.quat).collect()
    }

    /// Orientation at time `t` when the chain is applied in `order` (indices into the chain),
    /// and the axis currently turning about.
    fn orientation_at(&self, order: &[usize], t: f32) -> (Quat<f32>, Vec3<f32>, bool) {
        let n = order.len();
        let phase = (t.floor() as usize).min(n);
        let f = (t - phase as f32).clamp(0.0, 1.0);
        if phase < n {
            let done: Vec<Quat<f32>> = order[..phase].iter().map(|&i| self.chain[i].quat).collect();
            let current = &self.chain[order[phase]];
            (
                current.partial(f) * product(&done),
                current.unit_axis(),
                false,
            )
        } else {
            // The last phase replays the whole chain as one rotation about its own axis.
            let total = product(
                &order
                    .iter()
                    .map(|&i| self.chain[i].quat)
                    .collect::<Vec<_>>(),
            );
            let aa = total.to_axis_angle();
            let q =
                Quat::from_axis_angle(aa.axis, f * aa.angle).unwrap_or_else(|_| Quat::identity());
            (q, aa.axis, true)
        }
    }

    fn scene(&self, order: &[usize], t: f32) -> Scene {
        let mut scene = Scene::default();
        scene.add_world_axes(1.7);
        common::add_sphere_shell(&mut scene);
        // The nose's path up to now, phase by phase.
        let samples = 48 * (order.len() + 1);
        let path: Vec<Vec3<f32>> = (0..=samples)
            .map(|i| i as f32 / samples as f32 * t)
            .map(|u| common::nose(&common::world_from_body(self.orientation_at(order, u).0)))
            .collect();
        scene.add_polyline(&path, 0.015, [1.0, 0.85, 0.3, 1.0]);
        let (q, axis, single) = self.orientation_at(order, t);
        let end = product(
            &order
                .iter()
                .map(|&i| self.chain[i].quat)
                .collect::<Vec<_>>(),
        );
        let hidden = self.predict.hides();
        if !hidden {
            scene
                .items
                .push(common::aeroplane(common::world_from_body(end), 0.22));
        }
        let m = common::world_from_body(q);
        scene.items.push(common::aeroplane(m, 1.0));
        scene.add_body_axes(&m, 1.3);
        let colour = if single {
            crate::style::palette::COMPOSED
        } else {
            crate::style::palette::AXIS_N
        };
        if !(single && hidden) {
            common::add_axis(&mut scene, axis, colour);
        }
        scene
    }

    fn rebuild_timeline(&mut self) {
        self.timeline.end = self.chain.len() as f32 + 1.0;
        self.timeline.t = self.timeline.t.min(self.timeline.end);
    }

    /// The phases of the timeline by name (R1, R2, …, then the single rotation), the current one
    /// highlighted; a click goes to the start of a phase.
    fn phases_ui(&mut self, ui: &mut egui::Ui, s: &'static Strings) {
        let n = self.chain.len();
        let phase = (self.timeline.t.floor() as usize).min(n);
        ui.horizontal_wrapped(|ui| {
            ui.label(s.tag(s.phases));
            for k in 0..=n {
                let name = if k < n {
                    format!("R{}", k + 1)
                } else {
                    format!("{} {}", s.single_rotation, Self::names(n))
                };
                if ui.selectable_label(k == phase, name).clicked() {
                    self.timeline.command(Command::Seek(k as f32));
                }
            }
        });
        if phase < n {
            ui.label(format!("{} R{}", s.tag(s.now_applying), phase + 1));
        } else {
            ui.label(s.now_single);
        }
    }

    /// What a view of the chain applied in `order` shows, in words, after its `caption`
    /// (`names`: the product as the view writes it).
    fn told(&self, s: &Strings, order: &[usize], caption: &str, names: &str) -> String {
        if self.timeline.playing {
            return format!("{caption}. {}", s.compose_told_playing);
        }
        let phase = (self.timeline.t.floor() as usize).min(order.len());
        format!("{caption}. {}", self.told_phase(s, order, phase, names))
    }

    /// Phase `phase` of the chain applied in `order`, in words.
    fn told_phase(&self, s: &Strings, order: &[usize], phase: usize, names: &str) -> String {
        let n = order.len();
        if let Some(&r) = order.get(phase) {
            return s
                .compose_step
                .replace("{k}", &(phase + 1).to_string())
                .replace("{n}", &n.to_string())
                .replace("{r}", &(r + 1).to_string())
                .replace("{turn}", &common::told_turn(s, self.chain[r].quat));
        }
        if self.predict.hides() {
            return s.compose_single_hidden.replace("{names}", names);
        }
        let total = product(&order.iter().map(|&i| self.chain[i].quat).collect::<Vec<_>>());
        s.compose_single_told
            .replace("{names}", names)
            .replace("{turn}", &common::told_turn(s, total))
    }

    /// Announces each new phase while playing, as the phase strip shows it to the eye.
    fn announce_phase(&mut self, ctx: &egui::Context, s: &Strings) {
        let n = self.chain.len();
        let phase = (self.timeline.t.floor() as usize).min(n);
        if self.timeline.playing && self.phase_seen.is_some_and(|seen| seen != phase) {
            let forward: Vec<usize> = (0..n).collect();
            crate::a11y::announce(ctx, self.told_phase(s, &forward, phase, &Self::names(n)));
        }
        self.phase_seen = Some(phase);
    }

    fn names(n: usize) -> String {
        (1..=n)
            .rev()
            .map(|i| format!("Q{i}"))
            .collect::<Vec<_>>()
            .join("·")
    }
}

impl Lesson for CompositionLesson {
    fn timeline_label(&self, s: &'static Strings) -> &'static str {
        s.phase
    }

    fn key_values(&self, s: &'static Strings) -> Vec<egui::RichText> {
        let n = self.chain.len();
        let total = product(&self.quats());
        let single = total.to_axis_angle();
        if self.predict.hides() {
            return vec![egui::RichText::new(format!(
                "t = {}",
                crate::num::fixed(s, self.timeline.t, 2)
            ))];
        }
        vec![
            egui::RichText::new(format!(
                "{} = {}",
                Self::names(n),
                common::format_quat(s, total)
            )),
            egui::RichText::new(format!(
                "= {}° {} N = {}",
                crate::num::fixed(s, single.angle.to_degrees(), 1),
                s.about,
                crate::num::signed_tuple(s, single.axis.to_array().map(f64::from), 3)
            )),
            egui::RichText::new(format!("t = {}", crate::num::fixed(s, self.timeline.t, 2))),
        ]
    }

    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.composition_intro);
        ui.horizontal_wrapped(|ui| {
            let label = ui.label(s.presets);
            egui::ComboBox::from_id_salt("composition_presets")
                .selected_text(s.choose)
                .show_ui(ui, |ui| {
                    for (name, chain) in presets(s) {
                        if ui.selectable_label(false, name).clicked() {
                            self.chain = chain
                                .iter()
                                .map(|&(a, d)| AxisAngleInput::new(a, d))
                                .collect();
                            self.timeline.t = 0.0;
                        }
                    }
                })
                .response
                .labelled_by(label.id);
        });
        for i in 0..self.chain.len() {
            ui.strong(format!("R{} (Q{})", i + 1, i + 1));
            self.chain[i].ui(ui, s, &format!("r{i}"), &self.cameras[0]);
        }
        ui.horizontal_wrapped(|ui| {
            if ui
                .add_enabled(
                    self.chain.len() < MAX_CHAIN,
                    egui::Button::new(s.add_rotation),
                )
                .clicked()
            {
                self.chain.push(AxisAngleInput::new([0.0, 0.0, 1.0], 45.0));
            }
            if ui
                .add_enabled(self.chain.len() > 2, egui::Button::new(s.remove_rotation))
                .clicked()
            {
                self.chain.pop();
            }
            if ui.button(s.swap_order).clicked() {
                self.chain.reverse();
            }
        });
        self.rebuild_timeline();
        ui.separator();
        self.timeline.ui(ui, s, s.phase);
        self.phases_ui(ui, s);
        let mut linked = !self.unlinked;
        if ui.checkbox(&mut linked, s.link_cameras).changed() {
            self.unlinked = !linked;
            // Unlinking starts the second view where the first one is; linking forgets it.
            self.cameras[1] = if linked {
                OrbitCamera::default()
            } else {
                self.cameras[0]
            };
        }
        ui.horizontal_wrapped(|ui| {
            ui.label(s.tag(s.compose_views));
            for (k, name) in [s.order_as_set, s.order_reversed].into_iter().enumerate() {
                if ui.checkbox(&mut self.views[k], name).changed() && !self.views.contains(&true) {
                    // One view at least: hiding the last one shows the other.
                    self.views[1 - k] = true;
                }
            }
        });
        self.predict.toggle_ui(ui, s);
        ui.separator();
        let qs = self.quats();
        let forward = product(&qs);
        let n = qs.len();
        let mut reversed_qs = qs.clone();
        reversed_qs.reverse();
        let backward = product(&reversed_qs);
        self.predict.ui(
            ui,
            s,
            &Self::names(n),
            &["1", "i", "j", "k"],
            common::Answer {
                numbers: forward.to_wxyz(),
                mistakes: &[(backward.to_wxyz(), s.predict_other_order)],
            },
            common::same_rotation_numbers,
        );
        if self.predict.hides() {
            legend(ui, s);
            return;
        }
        let matrix = qs
            .iter()
            .fold(qp_core::Mat3::identity(), |acc, q| q.to_mat3() * acc);
        let reversed_name: String = (1..=n)
            .map(|i| format!("Q{i}"))
            .collect::<Vec<_>>()
            .join("·");
        ui.monospace(format!("{} = {}", Self::names(n), format_quat(s, forward)));
        ui.monospace(format!("{reversed_name} = {}", format_quat(s, backward)));
        let matrix_name: String = (1..=n)
            .rev()
            .map(|i| format!("M{i}"))
            .collect::<Vec<_>>()
            .join("·");
        ui.monospace(format!(
            "{matrix_name} = ±{}",
            format_quat(s, matrix.to_quat().canonical())
        ));
        ui.small(s.from_matrices);
        let aa = forward.to_axis_angle();
        ui.label(format!(
            "{} {}° {} {}",
            s.tag(s.single_rotation),
            crate::num::fixed(s, aa.angle.to_degrees(), 1),
            s.about,
            crate::num::signed_tuple(s, aa.axis.to_array().map(f64::from), 3)
        ));
        let same = forward.same_rotation(backward, 1e-4);
        ui.label(if same { s.order_same } else { s.order_differs });
        ui.label(s.matrix_sign_note);
        legend(ui, s);
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        self.announce_phase(ui.ctx(), cx.s);
        if !cx.has_renderer {
            ui.centered_and_justified(|ui| ui.label(cx.s.no_gpu));
            return;
        }
        let n = self.chain.len();
        let forward: Vec<usize> = (0..n).collect();
        let backward: Vec<usize> = (0..n).rev().collect();
        let t = self.timeline.t;
        let size = ui.available_size();
        let wide = size.x > size.y;
        let half = if self.views != [true; 2] {
            size
        } else if wide {
            egui::vec2(size.x / 2.0, size.y)
        } else {
            egui::vec2(size.x, size.y / 2.0)
        };
        let caption_forward = format!("{} = {}", cx.s.order_as_set, Self::names(n));
        let names_backward = (1..=n)
            .map(|i| format!("Q{i}"))
            .collect::<Vec<_>>()
            .join("·");
        let caption_backward = format!("{} = {names_backward}", cx.s.order_reversed);
        let layout = if wide {
            egui::Layout::left_to_right(egui::Align::Min)
        } else {
            egui::Layout::top_down(egui::Align::Min)
        };
        let band = viewport::caption_band(ui, half.x, &[&caption_forward, &caption_backward]);
        ui.with_layout(layout, |ui| {
            ui.spacing_mut().item_spacing = egui::Vec2::ZERO;
            let views = [
                (forward, caption_forward, Self::names(n)),
                (backward, caption_backward, names_backward),
            ];
            for (k, (order, caption, names)) in views
                .into_iter()
                .enumerate()
                .filter(|(k, _)| self.views[*k])
            {
                let scene = self.scene(&order, t);
                let camera = if self.unlinked { k } else { 0 };
                // Each view in a column of its own: the caption's band above the picture.
                let view = ui
                    .allocate_ui_with_layout(half, egui::Layout::top_down(egui::Align::Min), |ui| {
                        viewport::View::new(cx.s, k as u64, half)
                            .caption(&caption, crate::style::palette::CAPTION, band)
                            .show(ui, &mut self.cameras[camera], scene)
                    })
                    .inner;
                crate::a11y::describe_view(ui, cx.s, &view, || {
                    self.told(cx.s, &order, &caption, &names)
                });
            }
        });
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        common::visit_turns(v, "r", &mut self.chain, 2..=MAX_CHAIN);
        // The timeline holds one phase per rotation plus the single rotation at the end.
        self.timeline.end = self.chain.len() as f32 + 1.0;
        self.timeline.t = self.timeline.t.min(self.timeline.end);
        self.timeline.visit_link(v);
        v.flag("uc", &mut self.unlinked);
        v.flags("vw", &mut self.views);
        if !self.views.contains(&true) {
            self.views = [true; 2];
        }
        let [c1, c2] = &mut self.cameras;
        crate::lesson::visit_camera(v, "c", c1);
        crate::lesson::visit_camera(v, "c2", c2);
        // Links from before the cameras were linked carry c2: they keep their two viewpoints.
        if self.cameras[1] != OrbitCamera::default() {
            self.unlinked = true;
        }
        self.predict.visit(v);
    }
}

fn legend(ui: &mut egui::Ui, s: &'static Strings) {
    egui::CollapsingHeader::new(s.legend)
        .default_open(true)
        .show(ui, |ui| {
            for line in [
                s.legend_axes,
                s.compose_legend_axis,
                s.compose_legend_ghost,
                s.compose_legend_path,
                s.legend_plane,
            ] {
                ui.label(line);
            }
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_chain_ends_where_the_single_rotation_ends() {
        let lesson = CompositionLesson::default();
        let order = [0, 1];
        let (chained, _, _) = lesson.orientation_at(&order, 1.9999);
        let (single, _, _) = lesson.orientation_at(&order, 3.0);
        assert!(
            chained.same_rotation(single, 1e-3),
            "{chained:?} vs {single:?}"
        );
    }
}
