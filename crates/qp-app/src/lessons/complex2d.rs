//! 2D: a unit complex number z = cos θ + i sin θ turns the plane by θ; z1·z2 turns by θ1 + θ2,
//! in either order. (The lecture's opening, and why 3D needs a quadruplet.)

use qp_core::{Complex, Vec2};

use crate::lesson::{Lesson, LessonContext};
use crate::i18n::Strings;
use crate::link::Visitor;
use crate::num;
use crate::timeline::Timeline;

/// An "F": asymmetric, so a turn is never mistaken for a mirror image. Polygon in unit coordinates.
const LETTER_F: [[f32; 2]; 10] = [
    [-0.15, -0.5],
    [0.05, -0.5],
    [0.05, -0.05],
    [0.3, -0.05],
    [0.3, 0.12],
    [0.05, 0.12],
    [0.05, 0.32],
    [0.4, 0.32],
    [0.4, 0.5],
    [-0.15, 0.5],
];

/// State of the 2D lesson.
pub struct ComplexLesson {
    /// arg z1, radians.
    theta1: f32,
    /// arg z2, radians.
    theta2: f32,
    /// Show z2·z1 instead of z1·z2 (the same in 2D).
    swapped: bool,
    pub(super) timeline: Timeline,
}

impl Default for ComplexLesson {
    fn default() -> Self {
        Self {
            theta1: 30_f32.to_radians(),
            theta2: 60_f32.to_radians(),
            swapped: false,
            timeline: Timeline::new(std::f32::consts::TAU, 0.8, std::f32::consts::PI / 12.0),
        }
    }
}

impl ComplexLesson {
    fn z1(&self) -> Complex<f32> {
        Complex::from_angle(self.theta1 + self.timeline.t)
    }

    fn z2(&self) -> Complex<f32> {
        Complex::from_angle(self.theta2)
    }

    fn product(&self) -> Complex<f32> {
        if self.swapped {
            self.z2() * self.z1()
        } else {
            self.z1() * self.z2()
        }
    }
}

fn fmt_c(s: &Strings, z: Complex<f32>) -> String {
    format!("{} {} i", num::signed(s, z.re, 3), num::signed(s, z.im, 3))
}

impl ComplexLesson {
    /// What the plane shows, in words.
    fn told(&self, s: &Strings) -> String {
        let name = if self.swapped { "z2·z1" } else { "z1·z2" };
        if self.timeline.playing {
            return s.complex_told_playing.replace("{product}", name);
        }
        // The argument in [0°, 360°), as the arcs from 1 draw it.
        let arg = |z: Complex<f32>| {
            let degrees = z.im.atan2(z.re).to_degrees().rem_euclid(360.0);
            format!("{}°", num::fixed(s, degrees, 1))
        };
        let (z1, z2, p) = (self.z1(), self.z2(), self.product());
        s.complex_told
            .replace("{z1}", &fmt_c(s, z1))
            .replace("{a1}", &arg(z1))
            .replace("{z2}", &fmt_c(s, z2))
            .replace("{a2}", &arg(z2))
            .replace("{product}", name)
            .replace("{p}", &fmt_c(s, p))
            .replace("{ap}", &arg(p))
    }
}

impl Lesson for ComplexLesson {
    fn side_panel(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        ui.label(s.complex_intro);
        self.timeline.ui(ui, s, s.extra_turn);
        let mut d1 = self.theta1.to_degrees();
        if crate::num::add(ui, s,
                crate::num::slider(s, &mut d1, -180.0..=180.0)
                    .suffix("°")
                    .text("arg z1"),
            )
            .changed()
        {
            self.theta1 = d1.to_radians();
        }
        let mut d2 = self.theta2.to_degrees();
        if crate::num::add(ui, s,
                crate::num::slider(s, &mut d2, -180.0..=180.0)
                    .suffix("°")
                    .text("arg z2"),
            )
            .changed()
        {
            self.theta2 = d2.to_radians();
        }
        ui.checkbox(&mut self.swapped, s.complex_swap);
        ui.separator();
        let (z1, z2, p) = (self.z1(), self.z2(), self.product());
        ui.monospace(format!("z1 = {}", fmt_c(s, z1)));
        ui.monospace(format!("z2 = {}", fmt_c(s, z2)));
        let name = if self.swapped { "z2·z1" } else { "z1·z2" };
        ui.monospace(format!("{name} = {}", fmt_c(s, p)));
        ui.label(format!(
            "arg({name}) = {}° = {}° + {}°",
            num::fixed(s, p.angle().to_degrees(), 1),
            num::fixed(s, z1.angle().to_degrees(), 1),
            num::fixed(s, z2.angle().to_degrees(), 1)
        ));
        ui.monospace(format!(
            "|z1| = {}, |z2| = {}",
            num::fixed(s, z1.norm(), 4),
            num::fixed(s, z2.norm(), 4)
        ));
        let other = if self.swapped { z1 * z2 } else { z2 * z1 };
        let diff = ((p.re - other.re).powi(2) + (p.im - other.im).powi(2)).sqrt();
        ui.label(format!(
            "|z1·z2 − z2·z1| = {}{} {}",
            num::scientific(s, diff, 1),
            s.colon,
            s.complex_commutes
        ));
        ui.separator();
        ui.label(s.complex_to_3d);
    }

    fn central(&mut self, ui: &mut egui::Ui, cx: &LessonContext<'_>) {
        let s = cx.s;
        let size = ui.available_size();
        let (rect, response) = ui.allocate_exact_size(size, crate::viewport::sense(ui));
        response
            .widget_info(|| egui::WidgetInfo::labeled(egui::Role::Canvas, true, s.complex_canvas));
        crate::a11y::describe(ui, &response, || self.told(s));
        let painter = ui.painter_at(rect);
        painter.add(crate::viewport::background(
            rect,
            crate::style::palette::BACKGROUND,
            cx.has_renderer,
        ));
        let center = rect.center();
        let scale = 0.38 * rect.width().min(rect.height());
        let to_screen = |p: [f32; 2]| egui::pos2(center.x + p[0] * scale, center.y - p[1] * scale);
        // Drag a point on the circle: the nearer of z1 and z2 follows the pointer.
        if let Some(pos) = response.interact_pointer_pos()
            && response.dragged()
        {
            let v = [(pos.x - center.x) / scale, -(pos.y - center.y) / scale];
            let angle = v[1].atan2(v[0]);
            let near = |z: Complex<f32>| (pos - to_screen([z.re, z.im])).length();
            if near(self.z1()) <= near(self.z2()) {
                self.theta1 = angle - self.timeline.t;
            } else {
                self.theta2 = angle;
            }
        }
        let grid = crate::style::palette::PLANE_AXES;
        painter.line_segment([to_screen([-1.3, 0.0]), to_screen([1.3, 0.0])], (1.0, grid));
        painter.line_segment([to_screen([0.0, -1.3]), to_screen([0.0, 1.3])], (1.0, grid));
        painter.circle_stroke(center, scale, (1.5, crate::style::palette::UNIT_CIRCLE));
        // Axis names inside the axes' ends (beside them they left the picture when exported),
        // in the weak text colour (the grid's grey is too faint to read).
        painter.text(
            to_screen([1.3, 0.0]) + egui::vec2(0.0, -4.0),
            egui::Align2::RIGHT_BOTTOM,
            "Re",
            crate::style::view_font(painter.ctx(), 14.0),
            crate::style::WEAK_TEXT,
        );
        // Left of the axis (points are named on their right), below the hint's line.
        let im_at = to_screen([0.0, 1.3]);
        painter.text(
            egui::pos2(im_at.x - 6.0, im_at.y.max(painter.clip_rect().top() + 30.0)),
            egui::Align2::RIGHT_TOP,
            "Im",
            crate::style::view_font(painter.ctx(), 14.0),
            crate::style::WEAK_TEXT,
        );
        let shape = |z: Complex<f32>, color: egui::Color32, fill: bool| {
            let pts: Vec<egui::Pos2> = LETTER_F
                .iter()
                .map(|p| {
                    let r = z.rotate(Vec2::new(p[0] * 0.7, p[1] * 0.7));
                    to_screen([r.x, r.y])
                })
                .collect();
            painter.add(egui::Shape::closed_line(pts, egui::Stroke::new(2.5, color)));
            if fill {
                // The F is not convex: fill its three bars, each a rectangle (x0, y0, x1, y1).
                for [x0, y0, x1, y1] in [
                    [-0.15, -0.5, 0.05, 0.5],
                    [0.05, -0.05, 0.3, 0.12],
                    [0.05, 0.32, 0.4, 0.5],
                ] {
                    let poly: Vec<egui::Pos2> = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
                        .iter()
                        .map(|p: &[f32; 2]| {
                            let r = z.rotate(Vec2::new(p[0] * 0.7, p[1] * 0.7));
                            to_screen([r.x, r.y])
                        })
                        .collect();
                    painter.add(egui::Shape::convex_polygon(
                        poly,
                        color.gamma_multiply(0.35),
                        egui::Stroke::NONE,
                    ));
                }
            }
        };
        shape(
            Complex::from_angle(0.0),
            crate::style::palette::UNTURNED,
            false,
        );
        let (z1, z2, p) = (self.z1(), self.z2(), self.product());
        let c1 = crate::style::palette::Z1;
        let c2 = crate::style::palette::Z2;
        let cp = crate::style::palette::COMPOSED;
        shape(z1, c1, false);
        shape(p, cp, true);
        // Arcs from 1 to z1 (blue) and from z1 on to z1·z2 (orange): the angles add.
        let arc = |from: f32, to: f32, r: f32, color: egui::Color32| {
            let pts: Vec<egui::Pos2> = (0..=40)
                .map(|i| {
                    let a = from + (to - from) * i as f32 / 40.0;
                    to_screen([r * a.cos(), r * a.sin()])
                })
                .collect();
            painter.add(egui::Shape::line(pts, egui::Stroke::new(2.0, color)));
        };
        arc(0.0, z1.angle(), 0.3, c1);
        arc(z1.angle(), z1.angle() + z2.angle(), 0.36, c2);
        for (z, color, name) in [
            (z1, c1, "z1"),
            (z2, c2, "z2"),
            (p, cp, if self.swapped { "z2·z1" } else { "z1·z2" }),
        ] {
            let q = to_screen([z.re, z.im]);
            painter.line_segment([center, q], (1.5, color));
            painter.circle_filled(q, 7.0, color);
            painter.text(
                q + egui::vec2(10.0, -10.0),
                egui::Align2::LEFT_BOTTOM,
                name,
                crate::style::view_font(painter.ctx(), 16.0),
                color,
            );
        }
        // Wrapped at the view's width: a phone is narrower than the hint.
        let hint = painter.layout(
            s.complex_canvas_hint.to_owned(),
            crate::style::view_font(painter.ctx(), 14.0),
            crate::style::palette::VIEW_HINT,
            rect.width() - 24.0,
        );
        painter.galley(
            rect.left_top() + egui::vec2(12.0, 10.0),
            hint,
            crate::style::palette::VIEW_HINT,
        );
    }

    fn visit_link(&mut self, v: &mut dyn Visitor) {
        let mut thetas = [self.theta1, self.theta2];
        v.floats("th", &mut thetas, -20.0..=20.0);
        [self.theta1, self.theta2] = thetas;
        v.flag("sw", &mut self.swapped);
        self.timeline.visit_link(v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_add_and_the_order_does_not_matter() {
        let lesson = ComplexLesson::default();
        let p = lesson.product();
        assert!((p.angle() - 90_f32.to_radians()).abs() < 1e-5);
        let q = lesson.z2() * lesson.z1();
        assert!((p.re - q.re).abs() < 1e-6 && (p.im - q.im).abs() < 1e-6);
    }
}
