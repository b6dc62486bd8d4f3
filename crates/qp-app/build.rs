//! Subsets the fonts egui bundles (Ubuntu Light, Hack) to the scripts the playground writes,
//! so the page downloads a fraction of them, and copies egui's small icon font beside them. The subsets are written to `OUT_DIR` and
//! included by `style::setup_context`; the full fonts never enter the binary.

use std::path::PathBuf;

/// The characters the page's text uses, by Unicode block: Latin-1 and French's œ and Ÿ, the
/// Greek letters, modifier letters (ᵏ, ᵢ), punctuation, sub- and superscripts, arrows,
/// mathematical operators and geometric shapes.
/// `qp-app`'s tests check every character of both languages' strings against the subsets.
const BLOCKS: [(u32, u32); 15] = [
    (0x0020, 0x007E),
    (0x00A0, 0x00FF),
    (0x0152, 0x0153),
    (0x0178, 0x0178),
    (0x0391, 0x03C9),
    (0x03D1, 0x03D1),
    (0x03D5, 0x03D5),
    (0x1D2C, 0x1D6A),
    (0x2000, 0x206F),
    (0x2070, 0x209F),
    (0x2190, 0x21FF),
    (0x2200, 0x22FF),
    (0x25A0, 0x25FF),
    (0x27C0, 0x27EF),
    (0x2C60, 0x2C7F),
];

/// Tables no renderer of the page reads: device metrics for GDI (`hdmx`, `VDMX`, `LTSH`),
/// ttfautohint's parameters (`TTFA`) and an obsolete signature (`DSIG`).
const UNREAD_TABLES: [&[u8; 4]; 5] = [b"hdmx", b"VDMX", b"LTSH", b"TTFA", b"DSIG"];

/// `full` with only the glyphs of [`BLOCKS`]; shaping (GSUB, GPOS) is kept, so the subset
/// lays text out as the full font does. Hinting is dropped: the app draws text unhinted
/// (`style::setup_context`), and its programs cost bytes.
fn subset(full: &[u8]) -> Result<Vec<u8>, String> {
    use fontcull_klippa::{DEFAULT_LAYOUT_FEATURES, Plan, SubsetFlags, subset_font};
    use fontcull_read_fonts::collections::IntSet;
    use fontcull_skrifa::{FontRef, GlyphId, Tag};
    use fontcull_write_fonts::types::NameId;
    let font = FontRef::new(full).map_err(|e| format!("{e:?}"))?;
    let unicodes: IntSet<u32> = BLOCKS.iter().flat_map(|&(a, b)| a..=b).collect();
    let drop_tables: IntSet<Tag> = UNREAD_TABLES.iter().map(|t| Tag::new(t)).collect();
    let features: IntSet<Tag> = DEFAULT_LAYOUT_FEATURES.iter().copied().collect();
    let plan = Plan::new(
        &IntSet::<GlyphId>::empty(),
        &unicodes,
        &font,
        SubsetFlags::SUBSET_FLAGS_NO_HINTING,
        &drop_tables,
        &IntSet::<Tag>::all(),
        &features,
        &IntSet::<NameId>::empty(),
        &IntSet::<u16>::empty(),
    );
    subset_font(&font, &plan).map_err(|e| format!("{e:?}"))
}

fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    let out = PathBuf::from(std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"));
    for (name, full) in [
        ("Ubuntu-Light", epaint_default_fonts::UBUNTU_LIGHT),
        ("Hack-Regular", epaint_default_fonts::HACK_REGULAR),
    ] {
        let subset = subset(full).unwrap_or_else(|e| panic!("subsetting {name}: {e}"));
        std::fs::write(out.join(format!("{name}.subset.ttf")), subset)
            .unwrap_or_else(|e| panic!("writing the {name} subset: {e}"));
    }
    std::fs::write(out.join("egui-icons.ttf"), epaint_default_fonts::EGUI_ICONS)
        .unwrap_or_else(|e| panic!("writing egui's icons: {e}"));
}
