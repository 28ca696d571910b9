#!/usr/bin/env python3
"""Writes tests/fixtures/glyph-oracle/: the exact per-pixel area of about 40 glyphs, computed
without casteljau (fontTools outlines, a Clipper nonzero union, exact per-pixel areas; see
exact_oracle.py beside this file), for tests/integration/glyph_oracle.rs.

Conventions: pixels, y down, pen origin at (0, 0); pixel (i, j) is [i, i+1] x [j, j+1]. Each glyph
is one 16-bit grayscale PNG over the box (x0, y0)-(x1, y1) of the union, a pixel's value being
round(65535 * area) (area in [0, 1]: 1.5e-5 of a pixel, 0.004/255, per step), and one row of
manifest.tsv.

Set-up: python3 -m pip install fonttools pyclipper numpy pillow
Command (from the repository's root; about two minutes):
    python3 tools/exact_oracle.py --selftest && python3 tools/glyph_oracle_fixture.py
"""
import importlib.util, os, sys

import numpy as np
from PIL import Image

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, 'tests', 'fixtures', 'glyph-oracle')
spec = importlib.util.spec_from_file_location('exact_oracle', os.path.join(ROOT, 'tools', 'exact_oracle.py'))
oracle = importlib.util.module_from_spec(spec)
spec.loader.exec_module(oracle)

# (font file, face, variation, characters, pixels per em): TrueType and CFF, CFF2, variable
# instances, both faces of the collection, overlapping contours ('{', '}', 'W', Inter's '4' at
# wght 700), and sizes from 8 to 200 px, one of them fractional.
CASES = [
    ('DejaVuSans.ttf', 0, '', 'g', 8), ('DejaVuSans.ttf', 0, '', '&', 12),
    ('DejaVuSans.ttf', 0, '', 'e', 13.5), ('DejaVuSans.ttf', 0, '', '@', 24),
    ('DejaVuSans.ttf', 0, '', 'Q', 48), ('DejaVuSans.ttf', 0, '', 'ß', 100),
    ('DejaVuSans.ttf', 0, '', '%', 200),
    ('Cantarell-Regular.otf', 0, '', '&', 8), ('Cantarell-Regular.otf', 0, '', '@', 12),
    ('Cantarell-Regular.otf', 0, '', 'Q', 24), ('Cantarell-Regular.otf', 0, '', 'g', 48),
    ('Cantarell-Regular.otf', 0, '', '%', 100), ('Cantarell-Regular.otf', 0, '', 'R', 200),
    ('Inter-roman.var.ttf', 0, '', '{', 12), ('Inter-roman.var.ttf', 0, '', '}', 48),
    ('Inter-roman.var.ttf', 0, '', '&', 100), ('Inter-roman.var.ttf', 0, 'wght=700', '4', 8),
    ('Inter-roman.var.ttf', 0, 'wght=700', '4', 48), ('Inter-roman.var.ttf', 0, 'wght=700', '{', 100),
    ('Inter-roman.var.ttf', 0, 'wght=300', 'a', 24),
    ('SourceSans3VF-Italic.otf', 0, '', '&', 12), ('SourceSans3VF-Italic.otf', 0, '', 'g', 48),
    ('SourceSans3VF-Italic.otf', 0, 'wght=300', 'F', 48), ('SourceSans3VF-Italic.otf', 0, 'wght=300', '8', 12),
    ('SourceSans3VF-Italic.otf', 0, 'wght=300', '@', 100), ('SourceSans3VF-Italic.otf', 0, 'wght=800', '3', 200),
    ('SourceSans3VF-Italic.otf', 0, 'wght=800', '$', 24), ('SourceSans3VF-Italic.otf', 0, 'wght=800', '%', 48),
    ('NotoMono+Cantarell.ttc', 0, '', 'M', 8), ('NotoMono+Cantarell.ttc', 0, '', 'W', 24),
    ('NotoMono+Cantarell.ttc', 0, '', 'w', 48), ('NotoMono+Cantarell.ttc', 0, '', '@', 200),
    ('NotoMono+Cantarell.ttc', 1, '', 'e', 12), ('NotoMono+Cantarell.ttc', 1, '', '&', 24),
    ('NotoMono+Cantarell.ttc', 1, '', 'B', 100),
    ('DejaVuSans.ttf', 0, '', 'W', 16), ('Inter-roman.var.ttf', 0, 'wght=900', 'R', 16),
    ('Cantarell-Regular.otf', 0, '', 'a', 9), ('SourceSans3VF-Italic.otf', 0, 'wght=200', 'k', 30),
    ('NotoMono+Cantarell.ttc', 0, '', '&', 150),
]


def main():
    os.makedirs(OUT, exist_ok=True)
    rows = ['# file\tfont\tface\tvar\tcodepoint\tpx\tkind\tglyph_id\tx0\ty0\tx1\ty1\tarea']
    sources = {}
    for font, face, var, ch, px in CASES:
        key = (font, face, var)
        if key not in sources:
            sources[key] = oracle.FontSource(os.path.join(ROOT, 'fonts', font), face, var or None)
        src = sources[key]
        name = src.glyph_name(ch)
        contours, _ = src.contours(name, px)
        ex = oracle.exact_coverage(contours)
        if ex.get('selfchk', 0) > 2e-5:
            sys.exit(f'{font} {ch!r} {px}: the two area methods differ by {ex["selfchk"]}')
        x0, y0, x1, y1 = ex['box']
        area = np.clip(ex['area'], 0.0, 1.0)
        stem = f"{os.path.splitext(font)[0]}-f{face}-{var.replace('=', '') or 'default'}-U{ord(ch):04X}-{px:g}px"
        Image.fromarray(np.round(area * 65535).astype(np.uint16)).save(os.path.join(OUT, stem + '.png'), optimize=True)
        rows.append('\t'.join(str(v) for v in (stem + '.png', font, face, var or '-', f'U+{ord(ch):04X}', f'{px:g}',
                                                src.kind, src.glyph_id(name), x0, y0, x1, y1, f"{ex['total']:.6f}")))
        print(rows[-1], flush=True)
    with open(os.path.join(OUT, 'manifest.tsv'), 'w') as f:
        f.write('\n'.join(rows) + '\n')


if __name__ == '__main__':
    main()
