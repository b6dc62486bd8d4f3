//! Numbers as the page prints and reads them: a fixed number of decimals, the language's
//! decimal separator (0.5 in English, 0,5 in French), never a negative zero, never NaN.

use crate::i18n::Strings;

/// `x` with `decimals` decimals and a sign only when negative; a value that rounds to zero is `0.000`, not `-0.000`.
#[must_use]
pub fn fixed(s: &Strings, x: impl Into<f64>, decimals: usize) -> String {
    localise(s, &format_number(x.into(), decimals, false))
}

/// `x` with `decimals` decimals and always a sign (`+0.500`, `−0.500`); zero is `+0.000`.
#[must_use]
pub fn signed(s: &Strings, x: impl Into<f64>, decimals: usize) -> String {
    localise(s, &format_number(x.into(), decimals, true))
}

/// `(x, y, z)` with `decimals` decimals, each signed, separated as the language separates
/// numbers that have decimals (`, ` in English, ` ; ` in French, where the comma is taken).
#[must_use]
pub fn signed_tuple<const N: usize>(s: &Strings, xs: [f64; N], decimals: usize) -> String {
    let parts: Vec<String> = xs.iter().map(|&x| signed(s, x, decimals)).collect();
    format!("({})", parts.join(s.list_separator))
}

/// `x` in scientific notation with `decimals` decimals (`1.64e-5`, `1,64e-5`), never a negative zero.
#[must_use]
pub fn scientific(s: &Strings, x: impl Into<f64>, decimals: usize) -> String {
    let x: f64 = x.into();
    if !x.is_finite() {
        return "—".to_owned();
    }
    let text = format!("{:.decimals$e}", x + 0.0);
    localise(s, &text)
}

/// Reads a typed number in either notation (`0.5` or `0,5`), with `−` or `-`; `None` if it is not one.
#[must_use]
pub fn parse(text: &str) -> Option<f64> {
    let t = text.trim().replace('−', "-");
    // One comma and no point: a decimal comma. Anything else is left to Rust's parser.
    let t = if t.matches(',').count() == 1 && !t.contains('.') {
        t.replace(',', ".")
    } else {
        t
    };
    t.parse::<f64>().ok()
}

fn localise(s: &Strings, text: &str) -> String {
    if s.decimal_comma {
        text.replace('.', ",")
    } else {
        text.to_owned()
    }
}

fn format_number(x: f64, decimals: usize, plus: bool) -> String {
    if !x.is_finite() {
        // A value that should never reach the screen: a dash instead of NaN or inf.
        return "—".to_owned();
    }
    let text = format!("{x:.decimals$}");
    // Rounded to zero (including -0.0 itself): print the zero without its sign.
    let text = if text
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.')
    {
        text.trim_start_matches('-').to_owned()
    } else {
        text
    };
    match text.strip_prefix('-') {
        Some(rest) => format!("−{rest}"),
        None if plus => format!("+{text}"),
        None => text,
    }
}

/// A widget's number as egui writes it (its decimals for the range), localised, without a negative zero.
fn widget_number(s: &Strings, v: f64, decimals: std::ops::RangeInclusive<usize>) -> String {
    let text = egui::emath::format_with_decimals_in_range(v, decimals);
    let text = if has_negative_zero(&text) {
        text.trim_start_matches('-').to_owned()
    } else {
        text
    };
    localise(s, &text)
}

/// A drag value that writes its number as egui does, in the language's notation and never as
/// a negative zero (`-0.00`), and reads back either notation.
pub fn drag_value<'a, Num: egui::emath::Numeric>(
    s: &'a Strings,
    value: &'a mut Num,
) -> egui::DragValue<'a> {
    egui::DragValue::new(value)
        .custom_formatter(move |v, decimals| widget_number(s, v, decimals))
        .custom_parser(parse)
}

/// A slider whose number is written and read in the language's notation (see [`drag_value`]).
pub fn slider<'a, Num: egui::emath::Numeric>(
    s: &'a Strings,
    value: &'a mut Num,
    range: std::ops::RangeInclusive<Num>,
) -> egui::Slider<'a> {
    egui::Slider::new(value, range)
        .custom_formatter(move |v, decimals| widget_number(s, v, decimals))
        .custom_parser(parse)
}

/// Whether `text` holds a negative zero such as `-0`, `−0.000` or `-0,0`.
#[must_use]
pub fn has_negative_zero(text: &str) -> bool {
    let chars: Vec<char> = text.chars().collect();
    chars.iter().enumerate().any(|(i, &c)| {
        if c != '-' && c != '−' {
            return false;
        }
        let digits: String = chars[i + 1..]
            .iter()
            .take_while(|d| d.is_ascii_digit() || **d == '.' || **d == ',')
            .collect();
        let mantissa = digits.trim_end_matches(['.', ',']);
        !mantissa.is_empty()
            && mantissa.starts_with('0')
            && mantissa.chars().all(|d| d == '0' || d == '.' || d == ',')
    })
}

/// Whether `text` writes a number with a decimal point (`0.5`): wrong on a French page.
#[must_use]
pub fn has_decimal_point(text: &str) -> bool {
    let chars: Vec<char> = text.chars().collect();
    chars
        .windows(3)
        .any(|w| w[0].is_ascii_digit() && w[1] == '.' && w[2].is_ascii_digit())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::i18n::{EN, FR};

    #[test]
    fn zero_has_no_sign_and_negatives_a_true_minus() {
        assert_eq!(fixed(&EN, -0.0_f64, 3), "0.000");
        assert_eq!(fixed(&EN, -0.0001_f32, 3), "0.000");
        assert_eq!(signed(&EN, -0.00004_f64, 4), "+0.0000");
        assert_eq!(signed(&EN, -0.5_f64, 3), "−0.500");
        assert_eq!(signed(&EN, 0.5_f32, 1), "+0.5");
        assert_eq!(fixed(&EN, f64::NAN, 2), "—");
        assert_eq!(
            signed_tuple(&EN, [-0.0, 1.0, -2.0], 1),
            "(+0.0, +1.0, −2.0)"
        );
        assert_eq!(scientific(&EN, -0.0, 2), "0.00e0");
    }

    #[test]
    fn french_writes_a_decimal_comma_and_reads_both() {
        assert_eq!(fixed(&FR, 0.5_f64, 2), "0,50");
        assert_eq!(signed_tuple(&FR, [0.5, -1.25], 2), "(+0,50\u{a0}; −1,25)");
        assert_eq!(scientific(&FR, 1.64e-5, 2), "1,64e-5");
        assert_eq!(parse("0,5"), Some(0.5));
        assert_eq!(parse(" −1.25 "), Some(-1.25));
        assert_eq!(parse("1,2,3"), None);
        assert_eq!(parse("abc"), None);
        assert!(has_decimal_point("x = 0.5") && !has_decimal_point("0,5 v=1 Q."));
    }

    #[test]
    fn negative_zeros_are_found() {
        for bad in ["-0", "x = −0.000", "(-0.0, 1)", "-0,000 i"] {
            assert!(has_negative_zero(bad), "{bad}");
        }
        for good in ["-0.5", "−0.001", "0.000", "Q−1", "a − b", "−10", "R2-1"] {
            assert!(!has_negative_zero(good), "{good}");
        }
    }
}
