#!/usr/bin/env python3
"""Malformed colour and hinting fonts for casteljau's bad-input tests, built once with fontTools
and committed (tests/fixtures/malformed-fonts/, CC0: they are made here, from nothing but these
lines and, for the corrupt strike, resvg's CBDT subset of Noto Color Emoji, Apache 2.0).

    python3 -m pip install fonttools
    python3 tools/malformed_fonts.py tests/fixtures/malformed-fonts

- colr-cycle.ttf: 'A' is a COLR v1 glyph whose paint is PaintColrGlyph('A'): a cycle.
- colr-layers.ttf: 'A' paints 255 layers, each the colour glyph 'B', which paints 255 layers of
  'C', which paints 255 layers of a square: 16.6 million paints.
- cbdt-corrupt.ttf: the CBDT subset with its PNG's image data overwritten.
- hint-loop.ttf: 'A' has instructions that jump back to themselves forever, and 'B' has
  instructions that push 255 values onto a stack of 8 (FreeType and skrifa allow 32 more).
- fvar-crossed.ttf: a variable font (family "Crossed Axis") whose `wght` axis has its minimum
  above its maximum (16484 and 900, as a mutant of Inter had): choosing its weight by family
  panicked.
"""
import os
import sys

from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen
from fontTools.ttLib import TTFont
from fontTools.ttLib.tables import ttProgram
from fontTools.colorLib.builder import buildCOLR, buildCPAL


def square(size=800, x=100):
    pen = TTGlyphPen(None)
    pen.moveTo((x, 0))
    pen.lineTo((x, size))
    pen.lineTo((x + size, size))
    pen.lineTo((x + size, 0))
    pen.closePath()
    return pen.glyph()


def base_font(names):
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder([".notdef"] + names)
    fb.setupCharacterMap({ord(n): n for n in names if len(n) == 1})
    glyphs = {".notdef": square(500)}
    for n in names:
        glyphs[n] = square()
    fb.setupGlyf(glyphs)
    fb.setupHorizontalMetrics({n: (1000, 100) for n in [".notdef"] + names})
    fb.setupHorizontalHeader(ascent=900, descent=-100)
    fb.setupNameTable({"familyName": "Malformed", "styleName": "Regular"})
    fb.setupOS2(sTypoAscender=900, sTypoDescender=-100, usWinAscent=900, usWinDescent=100)
    fb.setupPost()
    return fb


def colr_cycle(path):
    fb = base_font(["A", "square"])
    fb.font["COLR"] = buildCOLR({"A": {"Format": 11, "Glyph": "A"}}, version=1)
    fb.font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0)]])
    fb.save(path)


def colr_layers(path):
    fb = base_font(["A", "B", "C", "square"])
    leaf = {"Format": 10, "Glyph": "square", "Paint": {"Format": 2, "PaletteIndex": 0, "Alpha": 0.01}}
    paints = {
        "A": {"Format": 1, "Layers": [{"Format": 11, "Glyph": "B"}] * 255},
        "B": {"Format": 1, "Layers": [{"Format": 11, "Glyph": "C"}] * 255},
        "C": {"Format": 1, "Layers": [leaf] * 255},
    }
    fb.font["COLR"] = buildCOLR(paints, version=1)
    fb.font["CPAL"] = buildCPAL([[(1.0, 0.0, 0.0, 1.0)]])
    fb.save(path)


def cbdt_corrupt(src, path):
    data = bytearray(open(src, "rb").read())
    at = data.find(b"IDAT")
    assert at > 0
    for i in range(at + 8, at + 200):
        data[i] = 0xA5
    open(path, "wb").write(data)


def hint_loop(path):
    fb = base_font(["A", "B"])
    font = fb.font
    font["maxp"].maxStackElements = 8
    font["maxp"].maxSizeOfInstructions = 300
    loop = ttProgram.Program()
    # PUSHW[] -3, JMPR[]: jump back to the push, forever.
    loop.fromBytecode(bytes([0xB8, 0xFF, 0xFD, 0x1C]))
    font["glyf"]["A"].program = loop
    over = ttProgram.Program()
    # NPUSHB[] 255 values onto a stack of eight (FreeType allows 32 more).
    over.fromBytecode(bytes([0x40, 255] + [1] * 255))
    font["glyf"]["B"].program = over
    font["fpgm"] = __import__("fontTools.ttLib", fromlist=["newTable"]).newTable("fpgm")
    font["fpgm"].program = ttProgram.Program()
    font["fpgm"].program.fromBytecode(b"")
    font["prep"] = __import__("fontTools.ttLib", fromlist=["newTable"]).newTable("prep")
    font["prep"].program = ttProgram.Program()
    font["prep"].program.fromBytecode(bytes([0xB0, 0x01]))  # PUSHB[] 1: something to run
    font.save(path)


def fvar_crossed(path):
    from fontTools.ttLib.tables._f_v_a_r import Axis, table__f_v_a_r

    fb = base_font(["A"])
    fb.setupNameTable({"familyName": "Crossed Axis", "styleName": "Regular", "psName": "CrossedAxis-Regular"})
    fvar = table__f_v_a_r()
    axis = Axis()
    axis.axisTag, axis.minValue, axis.defaultValue, axis.maxValue = "wght", 16484.0, 400.0, 900.0
    axis.axisNameID = fb.font["name"].addName("Weight")
    fvar.axes = [axis]
    fvar.instances = []
    fb.font["fvar"] = fvar
    fb.save(path)


def main():
    out = sys.argv[1]
    here = os.path.dirname(__file__)
    colr_cycle(os.path.join(out, "colr-cycle.ttf"))
    colr_layers(os.path.join(out, "colr-layers.ttf"))
    cbdt_corrupt(os.path.join(here, "../tests/fixtures/color-fonts/NotoColorEmojiCBDT.subset.ttf"),
                 os.path.join(out, "cbdt-corrupt.ttf"))
    hint_loop(os.path.join(out, "hint-loop.ttf"))
    fvar_crossed(os.path.join(out, "fvar-crossed.ttf"))


if __name__ == "__main__":
    main()
