#!/usr/bin/env python3
"""FreeType's bitmaps for casteljau's hinting and LCD tests: an independent renderer's output,
generated once and committed (tests/fixtures/freetype/), never at test time.

    python3 -m pip install freetype-py      # bundles FreeType (2.13.2 when this was run)
    python3 tools/freetype_reference.py tests/fixtures/freetype

Writes hinting.txt: for DejaVu Sans, Noto Sans (TrueType) and Cantarell (CFF), the glyphs of TEXT at 9-16 px in three
FreeType modes, one line per bitmap, tab-separated: font, px, character, mode, bitmap_left, bitmap_top
(y-up), width (bytes per row: three per pixel in LCD mode), the rows as hex, comma-separated,
and the outline's points as FreeType loaded them (26.6, y-up, space-separated x,y):
  - "full-normal": FT_LOAD_DEFAULT (the font's TrueType instructions, target normal);
  - "full-light": FT_LOAD_TARGET_LIGHT (the font's instructions in light mode, vertical only);
  - "auto-light": FT_LOAD_FORCE_AUTOHINT | FT_LOAD_TARGET_LIGHT (the automatic hinter).
(lcd.txt comes from tools/freetype_lcd.c: freetype-py's FreeType renders "Harmony" LCD, with
no FIR filter.)
"""
import os
import sys

import freetype

FONTS = {
    "DejaVuSans": "fonts/DejaVuSans.ttf",
    "NotoSans": "tests/fixtures/svg-suite/fonts/NotoSans-Regular.ttf",
    "Cantarell": "fonts/Cantarell-Regular.otf",
}
TEXT = "HIlnmoaesx0E"
SIZES = range(9, 17)
MODES = {
    "full-normal": freetype.FT_LOAD_DEFAULT,
    "full-light": freetype.FT_LOAD_TARGET_LIGHT,
    "auto-light": freetype.FT_LOAD_FORCE_AUTOHINT | freetype.FT_LOAD_TARGET_LIGHT,
}


def bitmap(face, flags, render_mode=None):
    face.load_char(face_char, flags)
    g = face.glyph
    # The hinted outline, before rendering: 26.6 points, y-up, pen at the origin.
    points = " ".join(f"{x},{y}" for x, y in g.outline.points)
    if render_mode is not None:
        g.render(render_mode)
    b = g.bitmap
    rows = []
    for y in range(b.rows):
        rows.append(bytes(b.buffer[y * b.pitch: y * b.pitch + b.width]).hex())
    return {"left": g.bitmap_left, "top": g.bitmap_top, "width": b.width, "rows": rows,
            "points": points}


def main():
    out_dir = sys.argv[1]
    root = os.path.join(os.path.dirname(__file__), "..")
    hinting = []
    global face_char
    for name, path in FONTS.items():
        face = freetype.Face(os.path.join(root, path))
        for px in SIZES:
            face.set_pixel_sizes(0, px)
            for c in TEXT:
                face_char = c
                for mode, flags in MODES.items():
                    entry = {"font": name, "px": px, "char": c, "mode": mode}
                    entry.update(bitmap(face, flags | freetype.FT_LOAD_RENDER))
                    hinting.append(entry)
    version = ".".join(map(str, freetype.version()))
    for file, entries in (("hinting.txt", hinting),):
        with open(os.path.join(out_dir, file), "w") as f:
            f.write(f"# FreeType {version}, written by tools/freetype_reference.py\n")
            for e in entries:
                f.write("\t".join(str(e[k]) for k in ("font", "px", "char", "mode", "left", "top", "width")))
                f.write("\t" + ",".join(e["rows"]) + "\t" + e["points"] + "\n")


if __name__ == "__main__":
    main()
