#!/usr/bin/env python3
"""Two small colour fonts for casteljau's colour-glyph tests (tests/integration/color_glyphs.rs),
built once with fontTools and committed in tests/fixtures/color-fonts/ (CC0: made here from
these lines).

    python3 -m pip install fonttools
    python3 tools/color_test_fonts.py tests/fixtures/color-fonts

sweep.ttf: a COLR v1 sweep gradient.
'A' is a 1000-unit square filled with a sweep gradient around (500, 500): red at 0 degrees,
blue at 90, padded. The OpenType specification (COLR, "Sweep gradients") measures the angles
counter-clockwise from the positive x axis of the design grid (y up): so the square's
top-right quarter, seen on screen, runs from red to blue, and the rest is blue.

colr0.ttf: a COLR v0 glyph 'B' of two layers from palette entries: a red square (entry 0), then
a blue square half its size in its middle (entry 1); a second palette swaps the colours.
"""
import sys

from fontTools.colorLib.builder import buildCOLR, buildCPAL
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen


def square(x0=0, x1=1000):
    pen = TTGlyphPen(None)
    pen.moveTo((x0, x0))
    pen.lineTo((x0, x1))
    pen.lineTo((x1, x1))
    pen.lineTo((x1, x0))
    pen.closePath()
    return pen.glyph()


def colr0(path):
    names = [".notdef", "B", "big", "small"]
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(names)
    fb.setupCharacterMap({ord("B"): "B"})
    fb.setupGlyf({".notdef": square(), "B": square(), "big": square(), "small": square(250, 750)})
    fb.setupHorizontalMetrics({n: (1000, 0) for n in names})
    fb.setupHorizontalHeader(ascent=1000, descent=0)
    fb.setupNameTable({"familyName": "Layers", "styleName": "Regular"})
    fb.setupOS2(sTypoAscender=1000, sTypoDescender=0, usWinAscent=1000, usWinDescent=0)
    fb.setupPost()
    fb.font["COLR"] = buildCOLR({"B": [("big", 0), ("small", 1)]}, version=0)
    fb.font["CPAL"] = buildCPAL([
        [(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)],
        [(0.0, 0.0, 1.0, 1.0), (1.0, 0.0, 0.0, 1.0)],
    ])
    fb.save(path)


out = sys.argv[1]
colr0(out + "/colr0.ttf")
fb = FontBuilder(1000, isTTF=True)
fb.setupGlyphOrder([".notdef", "A", "square"])
fb.setupCharacterMap({ord("A"): "A"})
fb.setupGlyf({".notdef": square(), "A": square(), "square": square()})
fb.setupHorizontalMetrics({n: (1000, 0) for n in [".notdef", "A", "square"]})
fb.setupHorizontalHeader(ascent=1000, descent=0)
fb.setupNameTable({"familyName": "Sweep", "styleName": "Regular"})
fb.setupOS2(sTypoAscender=1000, sTypoDescender=0, usWinAscent=1000, usWinDescent=0)
fb.setupPost()
sweep = {
    "Format": 8,
    "ColorLine": {
        "Extend": "pad",
        "ColorStop": [
            {"StopOffset": 0.0, "PaletteIndex": 0, "Alpha": 1.0},
            {"StopOffset": 1.0, "PaletteIndex": 1, "Alpha": 1.0},
        ],
    },
    "centerX": 500,
    "centerY": 500,
    "startAngle": 0.0,
    "endAngle": 90.0,
}
fb.font["COLR"] = buildCOLR({"A": {"Format": 10, "Glyph": "square", "Paint": sweep}}, version=1)
fb.font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0), (0.0, 0.0, 1.0, 1.0)]])
fb.save(out + "/sweep.ttf")
