"""Writes qp-math.ttf: the few glyphs egui's bundled fonts lack (or draw too wide), drawn here as polygons.

Run from this folder with fontTools installed (`pip install fonttools`):
    python3 make_math_font.py
"""
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen

EM = 1000
ASCENT, DESCENT = 800, -200


def polygons(shapes, width):
    """A glyph made of closed polygons (lists of (x, y) points, clockwise), in font units."""
    pen = TTGlyphPen(None)
    for points in shapes:
        pen.moveTo(points[0])
        for p in points[1:]:
            pen.lineTo(p)
        pen.closePath()
    return pen.glyph(), width


def boxes(rects, width):
    """A glyph made of axis-aligned rectangles (x0, y0, x1, y1), in font units."""
    return polygons([[(x0, y0), (x0, y1), (x1, y1), (x1, y0)] for x0, y0, x1, y1 in rects], width)


# Superscript capital T (U+1D40, as in Rᵀ): a bar and a stem, raised to the cap height.
# Prime (U+2032, as in Q′): a slanted wedge as narrow as a letter's apostrophe (the
# monospace font's prime is as wide as a letter, which leaves a gap after Q in text).
GLYPHS = {
    ".notdef": boxes([(50, 0, 450, 60), (50, 640, 450, 700), (50, 0, 110, 700), (390, 0, 450, 700)], 500),
    "uni1D40": boxes([(50, 640, 430, 700), (210, 330, 270, 640)], 480),
    "uni2032": polygons([[(40, 430), (130, 720), (210, 720), (90, 430)]], 230),
}
CMAP = {0x1D40: "uni1D40", 0x2032: "uni2032"}

fb = FontBuilder(EM, isTTF=True)
fb.setupGlyphOrder(list(GLYPHS))
fb.setupCharacterMap(CMAP)
fb.setupGlyf({name: glyph for name, (glyph, _) in GLYPHS.items()})
fb.setupHorizontalMetrics({name: (width, 0) for name, (_, width) in GLYPHS.items()})
fb.setupHorizontalHeader(ascent=ASCENT, descent=DESCENT)
fb.setupNameTable({"familyName": "QP Math", "styleName": "Regular"})
fb.setupOS2(sTypoAscender=ASCENT, sTypoDescender=DESCENT, usWinAscent=ASCENT, usWinDescent=-DESCENT)
fb.setupPost()
fb.save("qp-math.ttf")
