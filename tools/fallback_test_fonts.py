#!/usr/bin/env python3
"""Small fonts for casteljau's fallback-order tests (src/text/font_lookup.rs tests), built once
with fontTools and committed in tests/fixtures/fallback-fonts/ (CC0: made here from these
lines).

    python3 -m pip install fonttools
    python3 tools/fallback_test_fonts.py tests/fixtures/fallback-fonts

Each font has the same few characters, drawn as squares: '中' and '日' (Han), 'א' (Hebrew) and
'a'; so that fallback must choose among them by the later keys of its order: the region of
the Han faces (JP, SC), the words of the family (Sans, Serif), weight and style. One font
("Fallback Hebrew") has only 'א' and 'ב', for coverage. Two have emoji: "Fallback Emoji
Partial" one of each sequence, "Fallback Emoji" all of them, for grapheme clusters kept in one
font.
"""
import os
import sys

from fontTools.fontBuilder import FontBuilder
from fontTools.pens.ttGlyphPen import TTGlyphPen

FONTS = [
    # file, family, subfamily, weight, italic, characters
    ("FallbackSansCJKJP.ttf", "Fallback Sans CJK JP", "Regular", 400, False, "中日אa"),
    ("FallbackSansCJKSC.ttf", "Fallback Sans CJK SC", "Regular", 400, False, "中日אa"),
    ("FallbackSerifCJKJP.ttf", "Fallback Serif CJK JP", "Regular", 400, False, "中日אa"),
    ("FallbackSansCJKJP-Bold.ttf", "Fallback Sans CJK JP", "Bold", 700, False, "中日אa"),
    ("FallbackSansCJKJP-Italic.ttf", "Fallback Sans CJK JP", "Italic", 400, True, "中日אa"),
    ("FallbackHebrew.ttf", "Fallback Hebrew", "Regular", 400, False, "אב"),
    # One emoji of the family sequence 👨‍👩‍👧 and one of the flag 🇫🇷, and all of both.
    ("FallbackEmojiPartial.ttf", "Fallback Emoji Partial", "Regular", 400, False, "\U0001F468\U0001F1EB"),
    ("FallbackEmoji.ttf", "Fallback Emoji", "Regular", 400, False, "\U0001F468\u200D\U0001F469\U0001F467\U0001F1EB\U0001F1F7"),
]


def square(size):
    pen = TTGlyphPen(None)
    pen.moveTo((0, 0))
    pen.lineTo((0, size))
    pen.lineTo((size, size))
    pen.lineTo((size, 0))
    pen.closePath()
    return pen.glyph()


def build(path, family, sub, weight, italic, chars):
    names = [".notdef"] + [f"u{ord(c):04X}" for c in chars]
    fb = FontBuilder(1000, isTTF=True)
    fb.setupGlyphOrder(names)
    fb.setupCharacterMap({ord(c): f"u{ord(c):04X}" for c in chars})
    fb.setupGlyf({n: square(500 + 50 * i) for i, n in enumerate(names)})
    fb.setupHorizontalMetrics({n: (800, 0) for n in names})
    fb.setupHorizontalHeader(ascent=800, descent=-200)
    fb.setupNameTable({"familyName": family, "styleName": sub, "psName": (family + "-" + sub).replace(" ", "")})
    fs_selection = 0x01 if italic else (0x20 if weight >= 700 else 0x40)
    fb.setupOS2(usWeightClass=weight, fsSelection=fs_selection, sTypoAscender=800, sTypoDescender=-200)
    fb.setupPost(italicAngle=-12 if italic else 0)
    fb.font["head"].macStyle = (0x01 if weight >= 700 else 0) | (0x02 if italic else 0)
    fb.save(path)


if __name__ == "__main__":
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    for f in FONTS:
        build(os.path.join(out, f[0]), *f[1:])
