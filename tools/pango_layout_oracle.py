#!/usr/bin/env python3
"""Pango's layouts and pictures of mixed-script paragraphs, for casteljau's text-layout tests:
a peer's answers (Pango 1.50 with HarfBuzz and fontconfig), generated once and committed
(tests/fixtures/text-layout/pango.txt and pango/*.png), never at test time.

    apt-get install python3-gi gir1.2-pango-1.0 python3-gi-cairo
    /usr/bin/python3 tools/pango_layout_oracle.py tests/fixtures/text-layout

Fontconfig is given only the committed fonts (tests/fixtures/svg-suite/fonts and
tests/fixtures/text-layout/fonts), so Pango's fallback chooses among the same faces casteljau's
`--no-system-fonts --font-dir` does.

pango.txt has one block per case:

    case NAME PX WIDTH ALIGN TEXT-AS-HEX-UTF-8
    line START END BASELINE
    glyph FAMILY GLYPH-ID CLUSTER X Y ADVANCE

lines in order, each line's glyphs in visual order (left to right); START, END and CLUSTER are
UTF-8 byte offsets, BASELINE, X, Y and ADVANCE pixels from the layout's top left, y down (x and
y are the pen position plus the glyph's offsets). GLYPH-ID -1 is Pango's empty glyph, which replaces the space
a wrapped line ends with. ALIGN is Pango's: left is the paragraph's start with
auto-dir, as casteljau's `start`. pango/NAME.png is the case drawn by cairo at 16 px padding,
black on white, grey anti-aliasing, no hinting; at 4x, then 4x4 blocks averaged, since cairo
1.16 puts glyphs on whole pixels.
"""
import json
import os
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
FONT_DIRS = [
    os.path.join(ROOT, "tests/fixtures/svg-suite/fonts"),
    os.path.join(ROOT, "tests/fixtures/text-layout/fonts"),
]
conf = tempfile.NamedTemporaryFile("w", suffix=".conf", delete=False)
conf.write(
    '<?xml version="1.0"?>\n<!DOCTYPE fontconfig SYSTEM "fonts.dtd">\n<fontconfig>\n'
    + "".join(f"  <dir>{d}</dir>\n" for d in FONT_DIRS)
    + f"  <cachedir>{tempfile.mkdtemp()}</cachedir>\n</fontconfig>\n"
)
conf.close()
os.environ["FONTCONFIG_FILE"] = conf.name

import cairo  # noqa: E402
import gi  # noqa: E402

gi.require_version("Pango", "1.0")
gi.require_version("PangoCairo", "1.0")
from gi.repository import Pango, PangoCairo  # noqa: E402

MIXED = "Hello مرحبا بالعالم — שלום עולם (2024). Price: 123.45 ₪ [שקל], 中文和日本語の文章。"
RTL = "שלום עולם, hello world (123) مَرْحَبًا بِالْعَالَم! ספרים 42 טובים."
CASES = [
    ("mixed-left", 32, 600, "left", MIXED),
    ("mixed-center", 32, 600, "center", MIXED),
    ("mixed-right", 32, 600, "right", MIXED),
    ("rtl-start", 28, 400, "left", RTL),
    ("rtl-end", 28, 400, "right", RTL),
    ("cjk-wrap", 24, 300, "left", "日本語の文章は、スペースなしで折り返す必要があります。中国語の文も同じで、空白がありません。"),
]
PAD = 16
S = 4  # the pictures' supersampling


def byte_offsets(text):
    """Pango's byte index (UTF-8) is already casteljau's."""
    return text.encode("utf-8")


def layout_for(ctx, px, width, align, text):
    layout = Pango.Layout.new(ctx)
    desc = Pango.FontDescription.from_string("Noto Sans")
    desc.set_absolute_size(px * Pango.SCALE)
    layout.set_font_description(desc)
    layout.set_width(width * Pango.SCALE)
    layout.set_wrap(Pango.WrapMode.WORD_CHAR)
    layout.set_alignment(
        {"left": Pango.Alignment.LEFT, "center": Pango.Alignment.CENTER, "right": Pango.Alignment.RIGHT}[align]
    )
    layout.set_text(text, -1)
    return layout


def context():
    fm = PangoCairo.FontMap.new()
    ctx = fm.create_context()
    opts = cairo.FontOptions()
    opts.set_hint_style(cairo.HINT_STYLE_NONE)
    opts.set_hint_metrics(cairo.HINT_METRICS_OFF)
    opts.set_antialias(cairo.ANTIALIAS_GRAY)
    PangoCairo.context_set_font_options(ctx, opts)
    PangoCairo.context_set_resolution(ctx, 72)
    ctx.set_round_glyph_positions(False)
    return ctx


def main(out_dir):
    ctx = context()
    os.makedirs(os.path.join(out_dir, "pango"), exist_ok=True)
    lines_out = [f"# Pango {Pango.version_string()}, written by tools/pango_layout_oracle.py"]
    for name, px, width, align, text in CASES:
        layout = layout_for(ctx, px, width, align, text)
        lines_out.append(f"case {name} {px} {width} {align} {text.encode('utf-8').hex()}")
        # Glyph clusters and offsets from Pango's own serialization (gi cannot read
        # log_clusters); run positions and baselines from the layout's iterator.
        flags = Pango.LayoutSerializeFlags.OUTPUT
        data = json.loads(layout.serialize(flags).get_data().decode("utf-8"))
        serial_lines = data["output"]["lines"]
        it = layout.get_iter()
        k = 0
        while True:
            line = it.get_line_readonly()
            baseline = it.get_baseline() / Pango.SCALE
            lines_out.append(f"line {line.start_index} {line.start_index + line.length} {baseline:.4f}")
            runs = iter(serial_lines[k]["runs"])
            k += 1
            while True:
                run = it.get_run_readonly()
                if run is None:
                    break
                x = it.get_run_extents()[1].x
                family = run.item.analysis.font.describe().get_family()
                srun = next(runs)
                assert srun["offset"] == run.item.offset
                for info in srun["glyphs"]:
                    g = info["glyph"]
                    if g == Pango.GLYPH_EMPTY:
                        g = -1  # the space a wrapped line ends with, hung: no glyph
                    elif g & Pango.GLYPH_UNKNOWN_FLAG:
                        g = 0
                    gx = (x + info.get("x-offset", 0)) / Pango.SCALE
                    gy = baseline + (srun["y-offset"] + info.get("y-offset", 0)) / Pango.SCALE
                    lines_out.append(
                        f"glyph {family.replace(' ', '_')} {g} {srun['offset'] + info['log-cluster']} "
                        f"{gx:.4f} {gy:.4f} {info['width'] / Pango.SCALE:.4f}"
                    )
                    x += info["width"]
                if not it.next_run():
                    break
            if not it.next_line():
                break
        # The picture. Cairo 1.16 puts glyphs on whole pixels, so the case is drawn at 4x
        # (the same lines, asserted) and each 4x4 block averaged: glyphs placed within 1/8 px.
        _, logical = layout.get_pixel_extents()
        w, h = width + 2 * PAD, logical.height + 2 * PAD
        big = layout_for(ctx, px * S, width * S, align, text)
        starts = lambda lay: [l.start_index for l in lay.get_lines_readonly()]
        assert starts(big) == starts(layout), name
        surface = cairo.ImageSurface(cairo.FORMAT_RGB24, w * S, h * S)
        cr = cairo.Context(surface)
        cr.set_source_rgb(1, 1, 1)
        cr.paint()
        cr.set_source_rgb(0, 0, 0)
        cr.move_to(PAD * S, PAD * S)
        PangoCairo.update_context(cr, ctx)
        PangoCairo.show_layout(cr, big)
        surface.flush()
        data, stride = surface.get_data(), surface.get_stride()
        small = cairo.ImageSurface(cairo.FORMAT_RGB24, w, h)
        out, ostride = small.get_data(), small.get_stride()
        for y in range(h):
            rows = [data[(y * S + j) * stride:(y * S + j + 1) * stride] for j in range(S)]
            for x in range(w):
                for ch in range(3):
                    total = sum(r[(x * S + i) * 4 + ch] for r in rows for i in range(S))
                    out[y * ostride + x * 4 + ch] = (total + S * S // 2) // (S * S)
        small.mark_dirty()
        small.write_to_png(os.path.join(out_dir, "pango", f"{name}.png"))
    with open(os.path.join(out_dir, "pango.txt"), "w") as f:
        f.write("\n".join(lines_out) + "\n")


if __name__ == "__main__":
    main(sys.argv[1])
