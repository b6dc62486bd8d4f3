//! The look every window shares: theme, fonts, and text sizes and colours that read on a projector.

/// The body text size (points): no text that carries meaning is smaller.
pub const BODY_SIZE: f32 = 12.5;
/// Headings (points).
pub const HEADING_SIZE: f32 = 18.0;
/// How much larger every text is with "Large text" (for projection), a share-link flag.
pub const LARGE_TEXT_SCALE: f32 = 1.35;
/// How much larger every text is on a touch screen, read at arm's length.
pub const TOUCH_TEXT_SCALE: f32 = 1.15;
/// The least height of a button, field or slider on a touch screen (points): a fingertip.
pub const TOUCH_TARGET: f32 = 36.0;
/// The name of the project's font of missing mathematical glyphs.
const MATH_FONT: &str = "qp-math";
/// egui's proportional font, subset.
const UBUNTU: &str = "Ubuntu-Light";
/// egui's monospace font, subset.
const HACK: &str = "Hack";
/// egui's own icons (`egui::special_emojis`), whole: 3 KB.
const ICONS: &str = "egui-icons";
/// Text on the dark panels: 10.7:1 against them (WCAG AAA asks 7:1 for body text).
pub const TEXT: egui::Color32 = egui::Color32::from_gray(205);
/// Weak text (disabled controls, hints): 7.1:1.
pub const WEAK_TEXT: egui::Color32 = egui::Color32::from_gray(165);
/// Text when the reader asks for more contrast (`prefers-contrast: more`): white.
pub const MORE_TEXT: egui::Color32 = egui::Color32::WHITE;
/// Weak text then: [`TEXT`]'s grey.
pub const MORE_WEAK_TEXT: egui::Color32 = TEXT;
/// The outlines of fields, buttons and separators then, 3:1 and more against the panels.
pub const MORE_LINES: egui::Color32 = egui::Color32::from_gray(150);

/// Colours by meaning, the same in every lesson. None is the red, green or blue of the world
/// axes (x, y, z), which every 3D view shows: a sphere or curve of those colours read as an axis.
pub mod palette {
    use egui::Color32;

    const fn hex(rgb: u32) -> Color32 {
        let [_, r, g, b] = rgb.to_be_bytes();
        Color32::from_rgb(r, g, b)
    }

    /// The world axes x, y, z (the renderer's colours, for what the UI paints beside them).
    pub const WORLD_AXES: [Color32; 3] = [
        hex(qp_render::WORLD_AXIS_COLOURS[0]),
        hex(qp_render::WORLD_AXIS_COLOURS[1]),
        hex(qp_render::WORLD_AXIS_COLOURS[2]),
    ];
    /// The background of every view, 3D (the renderer's) and 2D.
    pub const BACKGROUND: Color32 = hex(qp_render::BACKGROUND);
    /// The ring around the widget the keyboard is on (at least 3:1 against every panel and
    /// button fill).
    pub const FOCUS: Color32 = hex(0x8AB4FF);
    /// The rotation axis N (the 3D views, the direction gizmo, a family of rotations about N).
    pub const AXIS_N: Color32 = hex(0xFFD23F);
    /// A composed result: the one rotation a chain amounts to, the product z1·z2.
    pub const COMPOSED: Color32 = hex(0xE65AE6);
    /// A vector's image U′ = Q(0+U)Q* and the arc it sweeps.
    pub const IMAGE: Color32 = hex(0x35D0E0);
    /// "Holds", "fewer operations": a check that passed.
    pub const HOLDS: Color32 = hex(0x5AC86E);

    /// z1 and its arc (the 2D lesson).
    pub const Z1: Color32 = hex(0x50A0FF);
    /// z2 and its arc (the 2D lesson).
    pub const Z2: Color32 = hex(0xFFA03C);
    /// The 2D plane's axes.
    pub const PLANE_AXES: Color32 = Color32::from_gray(70);
    /// The unit circle of the 2D plane.
    pub const UNIT_CIRCLE: Color32 = Color32::from_gray(120);
    /// The letter F before any turn (the 2D lesson's reference).
    pub const UNTURNED: Color32 = Color32::from_gray(110);
    /// A hint written inside a 2D view.
    pub const VIEW_HINT: Color32 = Color32::from_gray(190);
    /// The cross-product term V×V′ of a product (the algebra lesson).
    pub const CROSS_TERM: Color32 = hex(0xFFA03C);
    /// A measured time's bar (the cost lesson).
    pub const TIMING_BAR: Color32 = hex(0x50A0FF);
    /// The matrix's error curve (the stability lesson).
    pub const MATRIX_CURVE: Color32 = hex(0xF05050);
    /// The quaternion's error curve (the stability lesson).
    pub const QUAT_CURVE: Color32 = hex(0x50A0FF);
    /// The matrix's error curve when repaired at every step.
    pub const MATRIX_REPAIRED: Color32 = hex(0xFFAAAA);
    /// The quaternion's error curve when renormalised at every step.
    pub const QUAT_REPAIRED: Color32 = hex(0xAAD2FF);
    /// The piecewise path through the keyframes (the interpolation lesson's spline).
    pub const PIECEWISE_PATH: Color32 = Color32::from_gray(170);
    /// The whole great circle through q0 and q1 (3-sphere).
    pub const GREAT_CIRCLE: Color32 = hex(0x5A6E96);
    /// The quaternion 1 (3-sphere).
    pub const PLUS_ONE: Color32 = Color32::WHITE;
    /// The quaternion −1 (3-sphere).
    pub const MINUS_ONE: Color32 = Color32::from_gray(150);
    /// A caption's text over its dark band in a 3D view.
    pub const CAPTION: Color32 = Color32::WHITE;

    /// Slerp, its path and its arc on the 3-sphere.
    pub const SLERP: Color32 = Color32::from_rgb(0x00, 0xD5, 0xFF);
    /// Normalised lerp.
    pub const NLERP: Color32 = Color32::from_rgb(0xFF, 0x9F, 0x1C);
    /// Unnormalised lerp.
    pub const LERP: Color32 = Color32::from_rgb(0xE0, 0x7B, 0xB5);
    /// Euler-angle lerp.
    pub const EULER_LERP: Color32 = Color32::from_rgb(0xF0, 0xE4, 0x42);
    /// Element-wise matrix lerp.
    pub const MATRIX_LERP: Color32 = Color32::from_rgb(0xB5, 0x7B, 0xFF);
    /// The start orientation q0 (3-sphere).
    pub const Q0: Color32 = Color32::from_rgb(0xE0, 0x7B, 0xB5);
    /// The end orientation q1 (3-sphere).
    pub const Q1: Color32 = Color32::from_rgb(0x2E, 0xC4, 0xB6);
    /// The moving q(t) and −q(t) (3-sphere).
    pub const Q_NOW: Color32 = Color32::from_rgb(0xFF, 0x8C, 0x28);
    /// −q(t).
    pub const MINUS_Q_NOW: Color32 = Color32::from_rgb(0xC8, 0x5A, 0xFF);
    /// The first, second and third gimbal rings of an Euler convention, in the order applied.
    pub const GIMBALS: [Color32; 3] = [
        Color32::from_rgb(0xFF, 0x9F, 0x1C),
        Color32::from_rgb(0xE0, 0x7B, 0xB5),
        Color32::from_rgb(0x2E, 0xC4, 0xB6),
    ];
}

/// egui's fonts (Ubuntu Light, Hack, its icons) subset by `build.rs` to the scripts the page
/// writes, and the project's own math font.
///
/// egui's proportional font lacks → ⁻ ‖ ′; its monospace font (Hack) has them, so it is the
/// proportional family's fallback. Neither has ᵀ, and Hack's ′ is a letter wide: the
/// project's own font (`assets/qp-math.ttf`, 760 bytes, written by `make_math_font.py`) draws
/// those two, before Hack in proportional text. The order and the icon font's scale are
/// egui's own.
#[must_use]
pub fn fonts() -> egui::FontDefinitions {
    use std::sync::Arc;
    let font = |bytes: &'static [u8]| Arc::new(egui::FontData::from_static(bytes));
    let mut fonts = egui::FontDefinitions::empty();
    fonts.font_data.insert(
        UBUNTU.to_owned(),
        font(include_bytes!(concat!(
            env!("OUT_DIR"),
            "/Ubuntu-Light.subset.ttf"
        ))),
    );
    fonts.font_data.insert(
        HACK.to_owned(),
        font(include_bytes!(concat!(
            env!("OUT_DIR"),
            "/Hack-Regular.subset.ttf"
        ))),
    );
    fonts.font_data.insert(
        ICONS.to_owned(),
        Arc::new(
            egui::FontData::from_static(include_bytes!(concat!(
                env!("OUT_DIR"),
                "/egui-icons.ttf"
            )))
            .tweak(egui::FontTweak {
                scale: 0.90,
                ..Default::default()
            }),
        ),
    );
    fonts.font_data.insert(
        MATH_FONT.to_owned(),
        font(include_bytes!("../assets/qp-math.ttf")),
    );
    let names = |list: &[&str]| list.iter().map(|&n| n.to_owned()).collect::<Vec<_>>();
    fonts.families.insert(
        egui::FontFamily::Proportional,
        names(&[UBUNTU, ICONS, MATH_FONT, HACK]),
    );
    fonts.families.insert(
        egui::FontFamily::Monospace,
        names(&[HACK, UBUNTU, ICONS, MATH_FONT]),
    );
    fonts
}

/// The theme, fonts and text style every window of the app uses (eframe's page, the native window, the tests).
pub fn setup_context(ctx: &egui::Context) {
    // One theme everywhere: the viewport is dark, and links must look the same on every machine.
    ctx.set_theme(egui::ThemePreference::Dark);
    ctx.set_fonts(fonts());
    set_text_style(ctx, false, false, false);
    // Unhinted glyphs: running the fonts' hinting programs took about half of the first
    // frame's text layout in the page (wasm), for text that looks nearly the same.
    ctx.all_styles_mut(|style| {
        style.visuals.text_options.font_hinting = false;
        // A steady caret: a blinking one repaints the page twice a second for as long as a
        // field has the focus (a phone's battery; a software GPU's whole time).
        style.visuals.text_cursor.blink = false;
    });
}

/// Text sizes and colours: every style at least the body size (egui's small text is 9 points,
/// unreadable on a projector), `large` scales them all by [`LARGE_TEXT_SCALE`]; `touch` scales
/// them by [`TOUCH_TEXT_SCALE`] too and makes every control at least [`TOUCH_TARGET`] high;
/// `more_contrast` (the reader's `prefers-contrast: more`) makes text white and outlines
/// every control.
pub fn set_text_style(ctx: &egui::Context, large: bool, touch: bool, more_contrast: bool) {
    use egui::{FontFamily, FontId, TextStyle};
    let k = if large { LARGE_TEXT_SCALE } else { 1.0 } * if touch { TOUCH_TEXT_SCALE } else { 1.0 };
    let spacing = egui::style::Spacing::default();
    ctx.all_styles_mut(|style| {
        style.spacing = spacing.clone();
        if touch {
            let s = &mut style.spacing;
            s.interact_size.y = TOUCH_TARGET;
            s.button_padding = egui::vec2(10.0, 8.0);
            s.item_spacing = egui::vec2(10.0, 8.0);
            s.icon_width = 20.0;
            s.icon_width_inner = 10.0;
            s.slider_rail_height = 10.0;
            s.combo_height = 400.0;
        }
        let body = FontId::new(BODY_SIZE * k, FontFamily::Proportional);
        style.text_styles = [
            (TextStyle::Small, body.clone()),
            (TextStyle::Body, body.clone()),
            (TextStyle::Button, body),
            (
                TextStyle::Monospace,
                FontId::new(BODY_SIZE * k, FontFamily::Monospace),
            ),
            (
                TextStyle::Heading,
                FontId::new(HEADING_SIZE * k, FontFamily::Proportional),
            ),
        ]
        .into();
        if style.visuals.dark_mode {
            let dark = egui::Visuals::dark();
            style.visuals.widgets = dark.widgets;
            style.visuals.widgets.noninteractive.fg_stroke.color = TEXT;
            style.visuals.weak_text_color = Some(WEAK_TEXT);
            if more_contrast {
                let w = &mut style.visuals.widgets;
                w.noninteractive.fg_stroke.color = MORE_TEXT;
                w.noninteractive.bg_stroke.color = MORE_LINES;
                for state in [&mut w.inactive, &mut w.hovered, &mut w.active, &mut w.open] {
                    state.fg_stroke.color = MORE_TEXT;
                    state.bg_stroke = egui::Stroke::new(state.bg_stroke.width.max(1.0), MORE_LINES);
                }
                style.visuals.weak_text_color = Some(MORE_WEAK_TEXT);
            }
        }
    });
}

/// How much larger than [`BODY_SIZE`] the page's text is now (Large text, touch): text a
/// lesson paints itself (letters in the views, view titles, the algebra table) grows by it too.
#[must_use]
pub fn text_scale(ctx: &egui::Context) -> f32 {
    let body = egui::TextStyle::Body.resolve(&ctx.global_style()).size;
    body / BODY_SIZE
}

/// The proportional font of `size` points at normal text size, scaled by [`text_scale`].
#[must_use]
pub fn view_font(ctx: &egui::Context, size: f32) -> egui::FontId {
    egui::FontId::proportional(size * text_scale(ctx))
}

/// The WCAG contrast ratio of two colours, from 1 (none) to 21 (black on white).
#[must_use]
pub fn contrast(a: egui::Color32, b: egui::Color32) -> f32 {
    let luminance = |c: egui::Color32| qp_render::colour::relative_luminance(c.r(), c.g(), c.b());
    let (la, lb) = (luminance(a), luminance(b));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn styled(large: bool) -> egui::Style {
        let ctx = egui::Context::default();
        setup_context(&ctx);
        set_text_style(&ctx, large, false, false);
        (*ctx.style_of(egui::Theme::Dark)).clone()
    }

    #[test]
    fn no_colour_of_a_meaning_looks_like_a_world_axis() {
        use palette::*;
        let axes = WORLD_AXES;
        let named = [
            SLERP,
            NLERP,
            LERP,
            EULER_LERP,
            MATRIX_LERP,
            Q0,
            Q1,
            Q_NOW,
            MINUS_Q_NOW,
        ];
        for c in named.into_iter().chain(GIMBALS) {
            for a in axes {
                let d = [(c.r(), a.r()), (c.g(), a.g()), (c.b(), a.b())]
                    .map(|(x, y)| (f32::from(x) - f32::from(y)).powi(2))
                    .iter()
                    .sum::<f32>()
                    .sqrt();
                assert!(d > 80.0, "{c:?} is {d:.0} from the axis colour {a:?}");
            }
        }
    }

    #[test]
    fn no_text_style_is_smaller_than_the_body() {
        for large in [false, true] {
            let style = styled(large);
            let body = style.text_styles[&egui::TextStyle::Body].size;
            assert!(body >= BODY_SIZE * if large { LARGE_TEXT_SCALE } else { 1.0 });
            for (name, font) in &style.text_styles {
                assert!(font.size >= body, "{name:?}: {} < {body}", font.size);
            }
        }
    }

    #[test]
    fn touch_screens_get_larger_text_and_finger_sized_controls_and_lose_them_again() {
        let ctx = egui::Context::default();
        setup_context(&ctx);
        set_text_style(&ctx, false, true, false);
        let touch = (*ctx.style_of(egui::Theme::Dark)).clone();
        assert!(touch.spacing.interact_size.y >= TOUCH_TARGET);
        let body = touch.text_styles[&egui::TextStyle::Body].size;
        assert!((body - BODY_SIZE * TOUCH_TEXT_SCALE).abs() < 1e-4, "{body}");
        set_text_style(&ctx, false, false, false);
        let mouse = (*ctx.style_of(egui::Theme::Dark)).clone();
        assert_eq!(
            mouse.spacing.interact_size,
            egui::style::Spacing::default().interact_size
        );
        assert!((mouse.text_styles[&egui::TextStyle::Body].size - BODY_SIZE).abs() < 1e-4);
    }

    /// The looks of an interactive widget, by name.
    fn widget_states(v: &egui::Visuals) -> [(&'static str, &egui::style::WidgetVisuals); 4] {
        let w = &v.widgets;
        [
            ("inactive", &w.inactive),
            ("hovered", &w.hovered),
            ("active", &w.active),
            ("open", &w.open),
        ]
    }

    #[test]
    fn text_contrast_meets_aaa_for_body_and_aa_for_everything() {
        let v = styled(false).visuals;
        let panel = v.panel_fill;
        assert!((contrast(egui::Color32::BLACK, egui::Color32::WHITE) - 21.0).abs() < 0.01);
        assert!(
            contrast(v.text_color(), panel) >= 7.0,
            "{}",
            contrast(v.text_color(), panel)
        );
        assert!(contrast(v.weak_text_color(), panel) >= 4.5);
        assert!(contrast(v.strong_text_color(), panel) >= 7.0);
        for (name, state) in widget_states(&v) {
            let c = contrast(state.fg_stroke.color, state.weak_bg_fill);
            assert!(c >= 4.5, "{name} widget text: {c}");
        }
        // The colour egui gave body text before: 5.1:1, under AAA.
        assert!(contrast(egui::Color32::from_gray(140), panel) < 7.0);
    }

    #[test]
    fn more_contrast_makes_text_white_and_outlines_every_control() {
        let ctx = egui::Context::default();
        setup_context(&ctx);
        let before = ctx.style_of(egui::Theme::Dark).visuals.clone();
        set_text_style(&ctx, false, false, true);
        let v = ctx.style_of(egui::Theme::Dark).visuals.clone();
        let panel = v.panel_fill;
        assert!(contrast(v.text_color(), panel) > contrast(before.text_color(), panel));
        assert!(contrast(v.text_color(), panel) >= 15.0);
        assert!(contrast(v.weak_text_color(), panel) >= 7.0);
        for (name, state) in widget_states(&v) {
            let c = contrast(state.fg_stroke.color, state.weak_bg_fill);
            assert!(c >= 7.0, "{name} widget text: {c}");
            // WCAG 1.4.11: a control's outline 3:1 against what is around it.
            let edge = contrast(state.bg_stroke.color, panel);
            assert!(
                state.bg_stroke.width >= 1.0 && edge >= 3.0,
                "{name} outline: {edge}"
            );
        }
        // And back: the reader's setting off, the usual colours.
        set_text_style(&ctx, false, false, false);
        assert_eq!(
            ctx.style_of(egui::Theme::Dark).visuals.text_color(),
            before.text_color()
        );
    }

    /// ARCHITECTURE.md: colours are set once, here. A lesson that writes its own colour
    /// gives it no meaning the others share.
    #[test]
    fn lessons_take_every_colour_from_the_palette() {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lessons");
        let mut found = Vec::new();
        for entry in std::fs::read_dir(&dir).expect("src/lessons") {
            let path = entry.expect("entry").path();
            let text = std::fs::read_to_string(&path).expect("source");
            let code = text.split("#[cfg(test)]").next().unwrap_or_default();
            for (n, line) in code.lines().enumerate() {
                let literal = [
                    "Color32::from_",
                    "Color32::WHITE",
                    "Color32::BLACK",
                    "Color32::YELLOW",
                    "Color32::RED",
                    "Color32::GREEN",
                    "Color32::BLUE",
                    "Color32::GRAY",
                    "Rgba::from_",
                ]
                .iter()
                .any(|c| line.contains(c));
                if literal {
                    found.push(format!("{}:{}: {}", path.display(), n + 1, line.trim()));
                }
            }
        }
        assert!(
            found.is_empty(),
            "colours outside style::palette:\n{}",
            found.join("\n")
        );
    }
}
