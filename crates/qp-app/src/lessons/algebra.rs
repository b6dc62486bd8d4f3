//! Quaternion algebra as the lecture writes it: the i, j, k table, the product in
//! scalar/vector form, conjugate, norm, inverse, and the identities, checked on your numbers.

use qp_core::{Quat, UNIT_TABLE, Unit, Vec3};

use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::num;

/// State of the algebra lesson.
pub struct AlgebraLesson {
    q: [f32; 4],
    q2: [f32; 4],
    cell: (usize, usize),
}

impl Default for AlgebraLesson {
    fn default() -> Self {
        Self {
            q: [1.0, 2.0, -1.0, 0.5],
            q2: [0.5, -1.0, 1.0, 2.0],
            cell: (1, 2),
        }
    }
}

fn quat(v: [f32; 4]) -> Quat<f32> {
    Quat::from_wxyz(v)
}

fn fmt_q(s: &Strings, q: Quat<f32>) -> String {
    format!(
        "{} {}i {}j {}k",
        num::signed(s, q.w, 3),
        num::signed(s, q.x, 3),
        num::signed(s, q.y, 3),
        num::signed(s, q.z, 3)
    )
}

fn fmt_v(s: &Strings, v: Vec3<f32>) -> String {
    num::signed_tuple(s, v.to_array().map(f64::from), 3)
}

fn signed(sign: i8, u: Unit) -> String {
    format!("{}{}", if sign < 0 { "−" } else { "" }, u.symbol())
}

/// Why a cell of the table holds what it holds, from i² = j² = k² = ijk = −1.
fn why(s: &'static Strings, r: usize, c: usize) -> String {
    let (ur, uc) = (Unit::ALL[r], Unit::ALL[c]);
    if r == 0 || c == 0 {
        return s.why_one.to_owned();
    }
    if r == c {
        return format!("{}² = −1 ({})", ur.symbol(), s.why_square);
    }
    let (sign, u) = UNIT_TABLE[r][c];
    let (a, b, w) = (ur.symbol(), uc.symbol(), u.symbol());
    let template = if sign > 0 {
        s.why_cyclic
    } else {
        s.why_anticyclic
    };
    // In the anticyclic case the cell is ba and {ab} its cyclic reverse.
    let (first, second) = if sign > 0 { (a, b) } else { (b, a) };
    template
        .replace("{abc}", &format!("{a}{b}{w}"))
        .replace("{ab}", &format!("{first}{second}"))
        .replace("{ba}", &format!("{second}{first}"))
        .replace("{a}", first)
        .replace("{b}", second)
        .replace("{c}", w)
}

/// One identity of the lecture, both sides, and whether they agree to 1e-4.
/// Below this width (points) the identities are listed one after another, not as a grid.
const NARROW_GRID: f32 = 560.0;

/// "holds", or "fails" with the largest difference of the two sides.
fn verdict(ui: &mut egui::Ui, s: &'static Strings, left: Quat<f32>, right: Quat<f32>) {
    let d = (left - right).max_abs();
    if d <= 1e-4 * left.max_abs().max(1.0) {
        ui.colored_label(crate::style::palette::HOLDS, s.holds);
    } else {
        ui.colored_label(
            ui.visuals().error_fg_color,
            format!("{} ({})", s.fails, num::scientific(s, d, 1)),
        );
    }
}

impl Lesson for AlgebraLesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.algebra_intro);
        for (name, v) in [
            ("Q = a + bi + cj + dk", &mut self.q),
            ("Q′ = a′ + b′i + c′j + d′k", &mut self.q2),
        ] {
            ui.strong(name);
            super::common::number_row(ui, s, v, &["1", "i", "j", "k"], -10.0..=10.0);
        }
        ui.separator();
        let q = quat(self.q);
        ui.monospace(format!("Q* = {}", fmt_q(s, q.conjugate())));
        ui.monospace(format!(
            "‖Q‖² = QQ* = a² + V² = {}",
            num::fixed(s, q.norm_squared(), 4)
        ));
        ui.monospace(format!("‖Q‖ = {}", num::fixed(s, q.norm(), 4)));
        match q.inverse() {
            Ok(inv) => ui.monospace(format!("Q⁻¹ = Q*/‖Q‖² = {}", fmt_q(s, inv))),
            Err(e) => {
                ui.colored_label(ui.visuals().error_fg_color, format!("{} {e}", s.tag("Q⁻¹")))
            }
        };
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        egui::Frame::central_panel(ui.style())
            .fill(egui::Color32::TRANSPARENT)
            .show(ui, |ui| {
                let k = crate::style::text_scale(ui.ctx());
                egui::ScrollArea::vertical().show(ui, |ui| {
                    ui.heading(s.table_title);
                    ui.label(s.table_hint);
                    egui::Grid::new("unit_table")
                        .spacing([6.0, 6.0])
                        .show(ui, |ui| {
                            // The headings as large as the cells: read from the back of a room.
                            let heading = |ui: &mut egui::Ui, text: &str| {
                                ui.vertical_centered(|ui| {
                                    ui.label(egui::RichText::new(text).strong().size(18.0 * k));
                                });
                            };
                            heading(ui, "·");
                            for u in Unit::ALL {
                                heading(ui, u.symbol());
                            }
                            ui.end_row();
                            for (r, row) in UNIT_TABLE.iter().enumerate() {
                                // Centred on its row, as the cells are.
                                ui.horizontal_centered(|ui| {
                                    let text = egui::RichText::new(Unit::ALL[r].symbol());
                                    ui.label(text.strong().size(18.0 * k));
                                });
                                for (c, &(sign, u)) in row.iter().enumerate() {
                                    let text =
                                        egui::RichText::new(signed(sign, u)).monospace().size(18.0 * k);
                                    let label = format!(
                                        "{}·{}",
                                        Unit::ALL[r].symbol(),
                                        Unit::ALL[c].symbol()
                                    );
                                    let b = ui
                                        .add_sized(
                                            [44.0 * k, 32.0 * k],
                                            egui::Button::selectable(self.cell == (r, c), text),
                                        )
                                        .on_hover_text(&label);
                                    if b.clicked() {
                                        self.cell = (r, c);
                                    }
                                }
                                ui.end_row();
                            }
                        });
                    let (r, c) = self.cell;
                    let (sign, u) = UNIT_TABLE[r][c];
                    ui.label(
                        egui::RichText::new(format!(
                            "{}·{} = {}   {}",
                            Unit::ALL[r].symbol(),
                            Unit::ALL[c].symbol(),
                            signed(sign, u),
                            why(s, r, c)
                        ))
                        .size(16.0 * k),
                    );
                    ui.separator();
                    self.product_steps(ui, s);
                    ui.separator();
                    self.identities(ui, s);
                });
            });
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        v.floats("q", &mut self.q, -10.0..=10.0);
        v.floats("q2", &mut self.q2, -10.0..=10.0);
        let mut cell = (self.cell.0 * 4 + self.cell.1) as u64;
        v.uint("cell", &mut cell, 0..=15);
        self.cell = ((cell / 4) as usize, (cell % 4) as usize);
    }
}

impl AlgebraLesson {
    fn product_steps(&self, ui: &mut egui::Ui, s: &'static Strings) {
        let (q, q2) = (quat(self.q), quat(self.q2));
        let (a, a2) = (q.w, q2.w);
        let (v, v2) = (q.vector(), q2.vector());
        ui.heading(s.product_title);
        ui.label(s.product_hint);
        ui.monospace(format!(
            "Q  = a + V   = {} + {}",
            num::signed(s, a, 3),
            fmt_v(s, v)
        ));
        ui.monospace(format!(
            "Q′ = a′ + V′ = {} + {}",
            num::signed(s, a2, 3),
            fmt_v(s, v2)
        ));
        ui.monospace(format!(
            "{} aa′ − V·V′ = {} − ({}) = {}",
            s.tag(s.scalar_part),
            num::signed(s, a * a2, 3),
            num::signed(s, v.dot(v2), 3),
            num::signed(s, a * a2 - v.dot(v2), 3)
        ));
        ui.monospace(format!("{} aV′ + a′V + V×V′", s.tag(s.vector_part)));
        ui.monospace(format!("    aV′  = {}", fmt_v(s, v2 * a)));
        ui.monospace(format!("    a′V  = {}", fmt_v(s, v * a2)));
        let cross = egui::RichText::new(format!(
            "    V×V′ = {}   ← {}",
            fmt_v(s, v.cross(v2)),
            s.cross_note
        ))
        .monospace()
        .color(crate::style::palette::CROSS_TERM);
        ui.label(cross);
        let p = q * q2;
        let p_vs = q.mul_scalar_vector_form(q2);
        ui.monospace(format!("Q·Q′ = {}", fmt_q(s, p)));
        ui.monospace(format!("({}) = {}", s.scalar_vector_form, fmt_q(s, p_vs)));
        ui.monospace(format!("Q′·Q = {}", fmt_q(s, q2 * q)));
        let diff = p - q2 * q;
        ui.monospace(format!(
            "Q·Q′ − Q′·Q = {}  = 2 V×V′ = {}",
            fmt_q(s, diff),
            fmt_v(s, v.cross(v2) * 2.0)
        ));
    }

    fn identities(&self, ui: &mut egui::Ui, s: &'static Strings) {
        let (q, q2) = (quat(self.q), quat(self.q2));
        let inverse = match ((q * q2).inverse(), q.inverse(), q2.inverse()) {
            (Ok(l), Ok(qi), Ok(q2i)) => Some((l, q2i * qi)),
            _ => None,
        };
        let rows = [
            ("Q** = Q", Some((q.conjugate().conjugate(), q))),
            (
                "(Q+Q′)* = Q*+Q′*",
                Some(((q + q2).conjugate(), q.conjugate() + q2.conjugate())),
            ),
            (
                "(Q·Q′)* = Q′*·Q*",
                Some(((q * q2).conjugate(), q2.conjugate() * q.conjugate())),
            ),
            ("(Q·Q′)⁻¹ = Q′⁻¹·Q⁻¹", inverse),
            (
                "Q·Q* = ‖Q‖²",
                Some((q * q.conjugate(), Quat::new(q.norm_squared(), 0.0, 0.0, 0.0))),
            ),
        ];
        ui.heading(s.identities_title);
        if ui.available_width() < NARROW_GRID {
            // One identity after another, its sides on their own lines: a phone or a tablet's
            // central view is narrower than the four columns.
            for (name, sides) in rows {
                ui.monospace(name);
                match sides {
                    Some((left, right)) => {
                        ui.monospace(format!("{} {}", s.tag(s.left_side), fmt_q(s, left)));
                        ui.monospace(format!("{} {}", s.tag(s.right_side), fmt_q(s, right)));
                        verdict(ui, s, left, right);
                    }
                    None => {
                        ui.colored_label(ui.visuals().error_fg_color, s.no_inverse);
                    }
                }
                ui.add_space(6.0);
            }
            return;
        }
        egui::Grid::new("identities").striped(true).show(ui, |ui| {
            ui.strong(s.identity);
            ui.strong(s.left_side);
            ui.strong(s.right_side);
            ui.strong("");
            ui.end_row();
            for (name, sides) in rows {
                ui.monospace(name);
                match sides {
                    Some((left, right)) => {
                        ui.monospace(fmt_q(s, left));
                        ui.monospace(fmt_q(s, right));
                        verdict(ui, s, left, right);
                    }
                    None => {
                        ui.colored_label(ui.visuals().error_fg_color, s.no_inverse);
                    }
                }
                ui.end_row();
            }
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::EN;

    #[test]
    fn the_table_explanations_follow_the_table() {
        use crate::i18n::FR;
        let cyclic = [(1, 2), (2, 3), (3, 1)];
        for s in [&EN, &FR] {
            for (r, row) in UNIT_TABLE.iter().enumerate().skip(1) {
                for c in (1..4).filter(|&c| c != r) {
                    let text = why(s, r, c);
                    let (sign, u) = row[c];
                    let (a, b, w) = (Unit::ALL[r].symbol(), Unit::ALL[c].symbol(), u.symbol());
                    assert!(!text.contains('{'), "{text}");
                    if cyclic.contains(&(r, c)) {
                        assert!(sign > 0);
                        assert!(
                            text.starts_with(s.why_cyclic.split(" (").next().unwrap()),
                            "{text}"
                        );
                        assert!(text.contains(&format!("{a}{b}{w} = −1")), "{text}");
                        assert!(text.ends_with(&format!("{a}{b} = {w}.")), "{text}");
                    } else {
                        assert!(sign < 0);
                        assert!(
                            text.starts_with(s.why_anticyclic.split(" (").next().unwrap()),
                            "{text}"
                        );
                        // ba·ab = b·a²·b, so ba = (ab)⁻¹ = −c.
                        assert!(
                            text.contains(&format!("{a}{b}·{b}{a} = {a}·{b}²·{a}")),
                            "{text}"
                        );
                        assert!(
                            text.ends_with(&format!("{a}{b} = ({b}{a})⁻¹ = {w}⁻¹ = −{w}.")),
                            "{text}"
                        );
                    }
                }
            }
            assert_eq!(why(s, 0, 2), s.why_one);
            assert_eq!(why(s, 2, 0), s.why_one);
            for d in 1..4 {
                assert!(why(s, d, d).starts_with(&format!("{}² = −1", Unit::ALL[d].symbol())));
            }
        }
        assert!(why(&EN, 2, 1).starts_with("anticyclic order"));
        assert!(why(&FR, 2, 1).starts_with("ordre anticyclique"));
        assert!(why(&EN, 1, 2).starts_with("cyclic order"));
    }
}
