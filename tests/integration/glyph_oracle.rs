//! Glyph bitmaps against an independent oracle: the exact per-pixel area of each glyph's
//! outline as fontTools decodes it, unioned under the nonzero rule by Clipper and integrated
//! exactly (`tools/exact_oracle.py`), stored in `tests/fixtures/glyph-oracle/` by
//! `tools/glyph_oracle_fixture.py`. Nothing of casteljau's (outline decoding, variation
//! normalisation, scaling, placement, bounds, flattening) is in the expected values.
//!
//! Conventions, as the fixture's: pixels, y down, pen origin at (0, 0), pixel `(i, j)` is
//! `[i, i+1] × [j, j+1]`; a fixture pixel is `round(65535 · area)`.
//!
//! Bounds, in 1/255 of full coverage against the exact area rounded to 8 bits: 1 for TrueType
//! (quadratics are integrated exactly; 1 allows a rounding tie), 2 for CFF and CFF2 (cubics
//! are flattened within the default tolerance).

use casteljau::font::{Font, GlyphBitmap};

const FIXTURE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/glyph-oracle");

/// One row of `manifest.tsv`.
struct Case {
    png: String,
    font: String,
    face: u32,
    var: String,
    ch: char,
    px: f64,
    kind: String,
    glyph_id: u16,
    /// The oracle's box, `(x0, y0, x1, y1)`, pixels.
    bounds: (i32, i32, i32, i32),
    /// Total area, px².
    area: f64,
}

fn cases() -> Vec<Case> {
    let text = std::fs::read_to_string(format!("{FIXTURE}/manifest.tsv")).unwrap();
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            assert_eq!(f.len(), 13, "manifest row {l:?}");
            let cp = u32::from_str_radix(f[4].trim_start_matches("U+"), 16).unwrap();
            let int = |s: &str| s.parse::<i32>().unwrap();
            Case {
                png: f[0].to_string(),
                font: f[1].to_string(),
                face: f[2].parse().unwrap(),
                var: if f[3] == "-" {
                    String::new()
                } else {
                    f[3].to_string()
                },
                ch: char::from_u32(cp).unwrap(),
                px: f[5].parse().unwrap(),
                kind: f[6].to_string(),
                glyph_id: f[7].parse().unwrap(),
                bounds: (int(f[8]), int(f[9]), int(f[10]), int(f[11])),
                area: f[12].parse().unwrap(),
            }
        })
        .collect()
}

/// The oracle's exact coverage, 8-bit rounded, over its box.
fn oracle_coverage(case: &Case) -> Vec<u8> {
    let img = image::open(format!("{FIXTURE}/{}", case.png))
        .unwrap()
        .into_luma16();
    let (x0, y0, x1, y1) = case.bounds;
    assert_eq!(
        (img.width() as i32, img.height() as i32),
        (x1 - x0, y1 - y0),
        "{}",
        case.png
    );
    img.pixels()
        .map(|p| (p.0[0] as f64 / 65535.0 * 255.0).round() as u8)
        .collect()
}

/// What casteljau draws for the case, through the public font API.
fn casteljau_bitmap(case: &Case) -> GlyphBitmap {
    let data = std::fs::read(format!(
        "{}/fonts/{}",
        env!("CARGO_MANIFEST_DIR"),
        case.font
    ))
    .unwrap();
    let mut font = Font::from_bytes(&data, case.face).unwrap();
    font.set_variations_str(&case.var).unwrap();
    let g = font
        .glyph_id(case.ch)
        .unwrap_or_else(|| panic!("{}: no glyph", case.png));
    assert_eq!(g.0, case.glyph_id, "{}: glyph id (cmap)", case.png);
    font.rasterize(g, case.px).unwrap()
}

/// The largest |ours − oracle| over the union of both boxes (each is zero outside its own box),
/// and where it is.
fn max_difference(case: &Case, exact: &[u8], bm: &GlyphBitmap) -> (u8, (i32, i32)) {
    let (x0, y0, x1, y1) = case.bounds;
    let (bx0, by0) = (bm.left, bm.top);
    let (bx1, by1) = (bx0 + bm.width as i32, by0 + bm.height as i32);
    let at = |data: &[u8], (l, t, r, b): (i32, i32, i32, i32), x: i32, y: i32| -> u8 {
        if x < l || x >= r || y < t || y >= b {
            0
        } else {
            data[((y - t) * (r - l) + (x - l)) as usize]
        }
    };
    let mut worst = (0, (x0, y0));
    for y in y0.min(by0)..y1.max(by1) {
        for x in x0.min(bx0)..x1.max(bx1) {
            let e = at(exact, case.bounds, x, y);
            let ours = at(&bm.data, (bx0, by0, bx1, by1), x, y);
            let d = e.abs_diff(ours);
            if d > worst.0 {
                worst = (d, (x, y));
            }
        }
    }
    worst
}

#[test]
fn glyphs_match_the_independent_exact_area_oracle() {
    let cases = cases();
    assert!(cases.len() >= 40, "{} fixture glyphs", cases.len());
    let mut failures = Vec::new();
    for case in &cases {
        let exact = oracle_coverage(case);
        let bm = casteljau_bitmap(case);
        // Every fixture glyph has contours and ink: an empty bitmap is wrong, not exact.
        let ink = bm.data.iter().map(|&v| v as f64).sum::<f64>() / 255.0;
        assert!(
            bm.width > 0 && bm.height > 0 && ink > 0.0,
            "{}: no ink ({}×{})",
            case.png,
            bm.width,
            bm.height
        );
        let bound = if case.kind == "glyf" { 1 } else { 2 };
        let (d, (x, y)) = max_difference(case, &exact, &bm);
        println!(
            "{:<58} {:>4} ours at ({:>4},{:>4}) {:>3}×{:<3}  max {d}/255 at ({x},{y})  ink {:.4} of {:.4} px²",
            case.png, case.kind, bm.left, bm.top, bm.width, bm.height, ink, case.area
        );
        if d > bound {
            failures.push(format!(
                "{}: {d}/255 at ({x}, {y}) (allowed {bound})",
                case.png
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
