//! A small line plot drawn with egui's painter (no plotting dependency, to keep the page small).

/// One named curve.
pub struct Series<'a> {
    /// Legend name.
    pub name: &'a str,
    /// Line colour.
    pub color: egui::Color32,
    /// Points (x, y); non-finite points are skipped.
    pub points: Vec<[f32; 2]>,
}

/// How an axis writes its values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scale<'a> {
    /// Values as they are, with this unit after each tick label (`°`, or nothing).
    Linear(&'a str),
    /// The data are log₁₀ of the values: ticks at whole powers of ten, written `10⁻³`.
    Log10,
}

/// One axis: its title (what is plotted, with its unit) and its scale.
#[derive(Clone, Copy, Debug)]
pub struct Axis<'a> {
    /// The axis title, drawn beside the axis.
    pub title: &'a str,
    /// How tick labels are written.
    pub scale: Scale<'a>,
}

/// A plot: the two axes, the height (points), the x range, a vertical cursor and an optional
/// ceiling for y (curves that go higher leave through the top edge).
pub struct Plot<'a> {
    /// Names the plot for screen readers.
    pub label: &'a str,
    /// The horizontal axis.
    pub x: Axis<'a>,
    /// The vertical axis.
    pub y: Axis<'a>,
    /// Height in points, titles and tick labels included.
    pub height: f32,
    /// The x range shown.
    pub x_range: (f32, f32),
    /// Where the vertical cursor is drawn (x units), if anywhere.
    pub cursor: Option<f32>,
    /// Largest y shown; `None` fits every finite point.
    pub y_ceiling: Option<f32>,
}

/// About five or six round tick values covering `[lo, hi]` (steps of 1, 2 or 5 × 10ᵏ; whole numbers on a log scale).
#[must_use]
pub fn ticks(lo: f32, hi: f32, scale: Scale<'_>) -> Vec<f32> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo {
        return Vec::new();
    }
    let raw = (hi - lo) / 5.0;
    let magnitude = 10_f32.powf(raw.log10().floor());
    let mut step = [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * magnitude)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * magnitude);
    if matches!(scale, Scale::Log10) {
        step = step.max(1.0).round();
    }
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f32 * step).collect()
}

/// A value of `scale` in words: a log scale's value as the number itself (`2,5 × 10⁻⁴`).
fn value_words(s: &crate::i18n::Strings, value: f32, scale: Scale<'_>) -> String {
    match scale {
        Scale::Linear(unit) => format!("{}{unit}", crate::num::fixed(s, value, 1)),
        Scale::Log10 => crate::num::scientific(s, 10_f64.powf(f64::from(value)), 1),
    }
}

/// The plot in words: its x range, each curve's first, last and largest finite value, and
/// the cursor.
fn told(s: &crate::i18n::Strings, plot: &Plot<'_>, series: &[Series<'_>]) -> String {
    let mut told = s
        .plot_told
        .replace("{x}", plot.x.title)
        .replace("{from}", &value_words(s, plot.x_range.0, plot.x.scale))
        .replace("{to}", &value_words(s, plot.x_range.1, plot.x.scale));
    for curve in series {
        let mut finite = curve.points.iter().map(|p| p[1]).filter(|y| y.is_finite());
        let Some(first) = finite.next() else {
            continue;
        };
        let (last, max) = finite.fold((first, first), |(_, max), y| (y, max.max(y)));
        let y = |v| value_words(s, v, plot.y.scale);
        told.push(' ');
        told.push_str(
            &s.plot_told_series
                .replace("{name}", curve.name)
                .replace("{first}", &y(first))
                .replace("{last}", &y(last))
                .replace("{max}", &y(max)),
        );
    }
    if let Some(x) = plot.cursor {
        told.push(' ');
        told.push_str(
            &s.plot_told_cursor
                .replace("{x}", &value_words(s, x, plot.x.scale)),
        );
    }
    told
}

/// A tick value as its label: `10⁻³` on a log scale, else the number with its unit.
#[must_use]
pub fn tick_label(s: &crate::i18n::Strings, value: f32, scale: Scale<'_>) -> String {
    match scale {
        Scale::Linear(unit) => {
            let decimals = usize::from(value.fract().abs() >= 1e-4);
            format!("{}{unit}", crate::num::fixed(s, value, decimals))
        }
        Scale::Log10 => {
            let exponent = value.round() as i32;
            let digits: String = exponent
                .abs()
                .to_string()
                .chars()
                .map(|d| match d {
                    '0' => '⁰',
                    '1' => '¹',
                    '2' => '²',
                    '3' => '³',
                    '4' => '⁴',
                    '5' => '⁵',
                    '6' => '⁶',
                    '7' => '⁷',
                    '8' => '⁸',
                    _ => '⁹',
                })
                .collect();
            format!("10{}{digits}", if exponent < 0 { "⁻" } else { "" })
        }
    }
}

/// Draws `series` in `plot`, with tick labels and titles on both axes.
pub fn line_plot(
    ui: &mut egui::Ui,
    s: &crate::i18n::Strings,
    plot: &Plot<'_>,
    series: &[Series<'_>],
) {
    let width = ui.available_width().max(160.0);
    let (rect, response) =
        ui.allocate_exact_size(egui::vec2(width, plot.height), egui::Sense::hover());
    let label_owned = plot.label.to_owned();
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, &label_owned));
    crate::a11y::describe(ui, &response, || told(s, plot, series));
    let painter = ui.painter_at(rect);
    let visuals = ui.visuals();
    let text_color = visuals.text_color();
    let font = egui::TextStyle::Body.resolve(ui.style());
    painter.rect_filled(rect, 4.0, visuals.extreme_bg_color);
    let (x0, x1) = plot.x_range;
    let (mut lo, mut hi) = (0.0_f32, 0.0_f32);
    let mut first = true;
    for p in series.iter().flat_map(|s| s.points.iter()) {
        if p[1].is_finite() {
            if first && matches!(plot.y.scale, Scale::Log10) {
                (lo, hi) = (p[1], p[1]);
            }
            first = false;
            lo = lo.min(p[1]);
            hi = hi.max(p[1]);
        }
    }
    if let Some(ceiling) = plot.y_ceiling {
        hi = hi.min(ceiling);
    }
    if hi - lo < 1e-6 {
        hi = lo + 1.0;
    }
    let pad = (hi - lo) * 0.08;
    let (lo, hi) = (lo - pad, hi + pad);
    let row = font.size * 1.35;
    // Room for the y tick labels on the left, the y title on top, x ticks and title below.
    let inner = egui::Rect::from_min_max(
        rect.min + egui::vec2(font.size * 4.2, row + 4.0),
        rect.max - egui::vec2(10.0, 2.0 * row + 2.0),
    );
    let to_screen = |x: f32, y: f32| {
        egui::pos2(
            inner.left() + (x - x0) / (x1 - x0) * inner.width(),
            inner.bottom() - (y - lo) / (hi - lo) * inner.height(),
        )
    };
    let grid = visuals.weak_text_color().gamma_multiply(0.35);
    for y in ticks(lo, hi, plot.y.scale) {
        let at = to_screen(x0, y);
        painter.line_segment([at, egui::pos2(inner.right(), at.y)], (1.0, grid));
        painter.text(
            egui::pos2(inner.left() - 4.0, at.y),
            egui::Align2::RIGHT_CENTER,
            tick_label(s, y, plot.y.scale),
            font.clone(),
            text_color,
        );
    }
    for x in ticks(x0, x1, plot.x.scale) {
        let at = to_screen(x, lo);
        painter.line_segment([egui::pos2(at.x, inner.top()), at], (1.0, grid));
        painter.text(
            egui::pos2(at.x, inner.bottom() + 2.0),
            egui::Align2::CENTER_TOP,
            tick_label(s, x, plot.x.scale),
            font.clone(),
            text_color,
        );
    }
    painter.text(
        egui::pos2(inner.center().x, rect.bottom() - 2.0),
        egui::Align2::CENTER_BOTTOM,
        plot.x.title,
        font.clone(),
        text_color,
    );
    painter.text(
        egui::pos2(rect.left() + 6.0, rect.top() + 2.0),
        egui::Align2::LEFT_TOP,
        plot.y.title,
        font,
        text_color,
    );
    painter.rect_stroke(
        inner,
        0.0,
        (1.0, visuals.weak_text_color()),
        egui::StrokeKind::Inside,
    );
    // Curves are clipped to the plotting area: above a ceiling they leave through the top.
    let curves = painter.with_clip_rect(inner);
    for s in series {
        let pts: Vec<egui::Pos2> = s
            .points
            .iter()
            .filter(|p| p[0].is_finite() && p[1].is_finite())
            .map(|p| to_screen(p[0], p[1]))
            .collect();
        curves.add(egui::Shape::line(pts, egui::Stroke::new(1.8, s.color)));
    }
    if let Some(cursor) = plot.cursor {
        let cx = to_screen(cursor.clamp(x0, x1), 0.0).x;
        curves.line_segment(
            [egui::pos2(cx, inner.top()), egui::pos2(cx, inner.bottom())],
            (1.0, visuals.strong_text_color()),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_round_and_inside_the_range() {
        let close = |a: Vec<f32>, b: &[f32]| {
            a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-5)
        };
        assert!(close(
            ticks(0.0, 1.0, Scale::Linear("")),
            &[0.0, 0.2, 0.4, 0.6, 0.8, 1.0]
        ));
        assert!(close(
            ticks(-5.0, 170.0, Scale::Linear("°")),
            &[0.0, 50.0, 100.0, 150.0]
        ));
        assert_eq!(ticks(-7.3, -1.2, Scale::Log10), [-6.0, -4.0, -2.0]);
        assert_eq!(ticks(0.0, 3.0, Scale::Log10), [0.0, 1.0, 2.0, 3.0]);
        assert!(ticks(1.0, 1.0, Scale::Log10).is_empty());
        assert!(ticks(f32::NAN, 1.0, Scale::Log10).is_empty());
    }

    #[test]
    fn tick_labels_write_powers_of_ten() {
        use crate::i18n::{EN, FR};
        assert_eq!(tick_label(&FR, 0.4, Scale::Linear("")), "0,4");
        assert_eq!(tick_label(&EN, -7.0, Scale::Log10), "10⁻⁷");
        assert_eq!(tick_label(&EN, 3.0, Scale::Log10), "10³");
        assert_eq!(tick_label(&EN, 0.0, Scale::Log10), "10⁰");
        assert_eq!(tick_label(&EN, -0.0, Scale::Linear("°")), "0°");
        assert_eq!(tick_label(&EN, 0.4, Scale::Linear("")), "0.4");
    }
}
