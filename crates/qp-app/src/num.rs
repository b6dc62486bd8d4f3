//! Numbers as the page prints them: a fixed number of decimals, never a negative zero, never NaN.

/// `x` with `decimals` decimals and a sign only when negative; a value that rounds to zero is `0.000`, not `-0.000`.
#[must_use]
pub fn fixed(x: impl Into<f64>, decimals: usize) -> String {
    format_number(x.into(), decimals, false)
}

/// `x` with `decimals` decimals and always a sign (`+0.500`, `−0.500`); zero is `+0.000`.
#[must_use]
pub fn signed(x: impl Into<f64>, decimals: usize) -> String {
    format_number(x.into(), decimals, true)
}

/// `(x, y, z)` with `decimals` decimals, each signed.
#[must_use]
pub fn signed_tuple<const N: usize>(xs: [f64; N], decimals: usize) -> String {
    let parts: Vec<String> = xs.iter().map(|&x| signed(x, decimals)).collect();
    format!("({})", parts.join(", "))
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

/// A drag value that writes its number as egui does, but never as a negative zero (`-0.00`).
pub fn drag_value<Num: egui::emath::Numeric>(value: &mut Num) -> egui::DragValue<'_> {
    egui::DragValue::new(value).custom_formatter(|v, decimals| {
        let text = egui::emath::format_with_decimals_in_range(v, decimals);
        if has_negative_zero(&text) {
            text.trim_start_matches('-').to_owned()
        } else {
            text
        }
    })
}

/// Whether `text` holds a negative zero such as `-0`, `−0.000` or `-0.0e0`.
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_has_no_sign_and_negatives_a_true_minus() {
        assert_eq!(fixed(-0.0_f64, 3), "0.000");
        assert_eq!(fixed(-0.0001_f32, 3), "0.000");
        assert_eq!(signed(-0.00004_f64, 4), "+0.0000");
        assert_eq!(signed(-0.5_f64, 3), "−0.500");
        assert_eq!(signed(0.5_f32, 1), "+0.5");
        assert_eq!(fixed(f64::NAN, 2), "—");
        assert_eq!(signed_tuple([-0.0, 1.0, -2.0], 1), "(+0.0, +1.0, −2.0)");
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
