//! sRGB and linear light: the one place the transfer function is written. Colours are
//! chosen as sRGB hex (as designers and browsers give them); shading and blending happen
//! in linear light.

/// One sRGB channel in 0..=1 to linear light in 0..=1 (IEC 61966-2-1).
#[must_use]
pub fn linear_from_srgb(c: f32) -> f32 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// One linear-light channel in 0..=1 back to sRGB in 0..=1.
#[must_use]
pub fn srgb_from_linear(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        c * 12.92
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}

/// An sRGB hex colour such as `0xE8553B` to opaque linear RGBA.
#[must_use]
pub fn srgb_hex(hex: u32) -> [f32; 4] {
    let [_, r, g, b] = hex.to_be_bytes();
    let channel = |u: u8| linear_from_srgb(f32::from(u) / 255.0);
    [channel(r), channel(g), channel(b), 1.0]
}

/// The relative luminance (WCAG 2) of an sRGB colour given as 8-bit channels, 0 to 1.
#[must_use]
pub fn relative_luminance(r: u8, g: u8, b: u8) -> f32 {
    let lin = |u: u8| linear_from_srgb(f32::from(u) / 255.0);
    0.2126 * lin(r) + 0.7152 * lin(g) + 0.0722 * lin(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transfer_function_round_trips_and_meets_its_ends() {
        for k in 0..=255_u8 {
            let c = f32::from(k) / 255.0;
            assert!(
                (srgb_from_linear(linear_from_srgb(c)) - c).abs() < 1e-5,
                "{k}"
            );
        }
        assert!(linear_from_srgb(0.0).abs() < 1e-9);
        assert!((linear_from_srgb(1.0) - 1.0).abs() < 1e-6);
        // Mid-grey #808080 is about 21.6 % of white's light.
        assert!((linear_from_srgb(128.0 / 255.0) - 0.2158).abs() < 1e-3);
    }

    #[test]
    fn hex_colours_and_luminance() {
        let near = |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
        assert!(near(srgb_hex(0xFFFFFF), [1.0; 4]));
        assert!(near(srgb_hex(0x000000), [0.0, 0.0, 0.0, 1.0]));
        // #FF8000: red full, green about 21.6 %, blue none.
        assert!(near(
            srgb_hex(0xFF8000),
            [1.0, linear_from_srgb(128.0 / 255.0), 0.0, 1.0]
        ));
        assert!((relative_luminance(255, 255, 255) - 1.0).abs() < 1e-6);
        assert!(relative_luminance(0, 0, 0).abs() < 1e-9);
    }
}
