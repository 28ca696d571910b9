#!/usr/bin/env python3
"""A COLR v1 font with one sweep gradient, for casteljau's test of the sweep's direction
(tests/integration/color_glyphs.rs), built once with fontTools and committed as
tests/fixtures/color-fonts/sweep.ttf (CC0: made here from these lines).

    python3 -m pip install fonttools
    python3 tools/sweep_font.py tests/fixtures/color-fonts/sweep.ttf

'A' is a 1000-unit square filled with a sweep gradient around (500, 500): red at 0 degrees,
blue at 90, padded. The OpenType specification (COLR, "Sweep gradients") measures the angles
counter-clockwise from the positive x axis of the design grid (y up): so the square's
top-right quarter, seen on screen, runs from red to blue, and the rest is blue.
"""
import sys

from fontTools.colorLib.builder import buildCOLR, buildCPAL
from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen


def square():
    pen = TTGlyphPen(None)
    pen.moveTo((0, 0))
    pen.lineTo((0, 1000))
    pen.lineTo((1000, 1000))
    pen.lineTo((1000, 0))
    pen.closePath()
    return pen.glyph()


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
fb.save(sys.argv[1])
