//! Glyph coverage against the exact area of the outline as casteljau decodes it, without
//! FreeType: each glyph's outline is flattened 100× finer than the default tolerance and
//! integrated exactly (see `exact.rs`). This checks the rasterizer on many glyphs; the
//! decoding, scaling and placement are checked against an independent decoder in
//! `glyph_oracle.rs`. The bounds, in every pixel at the default tolerance: 1.5/255 for
//! TrueType outlines, 2/255 for CFF and CFF2 ones.

use casteljau::flatten::flatten;
use casteljau::font::{glyph_path, Font, OutlineFormat};
use casteljau::geom::{Affine, Point};
use casteljau::path::PathEl;
use casteljau::raster::FillRule;

fn font_bytes(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/fonts/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// Largest |ours − exact| over the glyph's pixels, in 1/255.
fn max_error(font: &Font, c: char, px: f64) -> f64 {
    let g = font.glyph_id(c).unwrap();
    let bm = font.rasterize(g, px).unwrap();
    let t = Affine::translate(-bm.left as f64, -bm.top as f64) * font.pixel_transform(px, 0.0, 0.0);
    let path = glyph_path(font, g).unwrap().unwrap().transform(&t).unwrap();
    let mut polys: Vec<Vec<Point>> = Vec::new();
    flatten(&path, 1e-4, |el| match el {
        PathEl::MoveTo(p) => polys.push(vec![p]),
        PathEl::LineTo(p) => polys.last_mut().unwrap().push(p),
        _ => {}
    });
    let exact = crate::exact::coverage(
        &polys,
        FillRule::NonZero,
        bm.width as usize,
        bm.height as usize,
        512,
    );
    bm.data
        .iter()
        .zip(&exact)
        .map(|(&a, &e)| (a as f64 - 255.0 * e).abs())
        .fold(0.0, f64::max)
}

#[test]
fn glyphs_are_within_their_bound_of_the_exact_area() {
    let cases: [(&str, &str, &[f64]); 4] = [
        ("DejaVuSans.ttf", "g&#$", &[8.0, 12.0, 24.0, 48.0]),
        ("Cantarell-Regular.otf", "&%Q", &[8.0, 24.0, 48.0]),
        // Overlapping contours: '{' and '}' share edges between contours, where FreeType's
        // accumulate-and-clamp over-covers by up to 7/255 even at 16× (accuracy.py's reference).
        ("Inter-roman.var.ttf", "{}&", &[8.0, 12.0, 48.0, 100.0]),
        ("SourceSans3VF-Italic.otf", "&g", &[12.0, 48.0]),
    ];
    for (file, chars, sizes) in cases {
        let data = font_bytes(file);
        let font = Font::from_bytes(&data, 0).unwrap();
        check_font(&font, file, chars, sizes);
    }
}

#[test]
fn overlapping_strokes_in_collections_and_instances_are_exact() {
    // Noto Mono 'W' (face 0 of the collection) and bold Inter '4' overlap their strokes; these
    // are the glyphs where accuracy.py's FreeType reference reports 4 to 12.
    let ttc = font_bytes("NotoMono+Cantarell.ttc");
    let noto = Font::from_bytes(&ttc, 0).unwrap();
    check_font(&noto, "NotoMono face 0", "Ww", &[24.0, 48.0]);
    let cantarell = Font::from_bytes(&ttc, 1).unwrap();
    check_font(&cantarell, "Cantarell face 1", "&", &[24.0]);
    let inter = font_bytes("Inter-roman.var.ttf");
    let mut bold = Font::from_bytes(&inter, 0).unwrap();
    bold.set_variation("wght", 700.0).unwrap();
    check_font(&bold, "Inter wght=700", "4{}", &[8.0, 48.0, 100.0]);
    // A CFF2 instance away from the default: FreeType gives whole font units for blended
    // coordinates here ('F' x = 38 where the blend is 38.60), so accuracy.py's reference
    // differs by up to 82/255 at 200 px; against the exact area of ttf-parser's outline:
    let ss = font_bytes("SourceSans3VF-Italic.otf");
    let mut light = Font::from_bytes(&ss, 0).unwrap();
    light.set_variation("wght", 300.0).unwrap();
    check_font(&light, "Source Sans 3 wght=300", "F8@", &[12.0, 48.0]);
    // The same at wght 800 (accuracy.py: up to 81/255 on '3' at 200 px, the reference's
    // rounding again).
    let mut heavy = Font::from_bytes(&ss, 0).unwrap();
    heavy.set_variation("wght", 800.0).unwrap();
    check_font(
        &heavy,
        "Source Sans 3 wght=800",
        "3$%",
        &[12.0, 48.0, 100.0],
    );
}

/// Every glyph of `chars` at every size within the bound of its outline kind (module doc).
fn check_font(font: &Font, file: &str, chars: &str, sizes: &[f64]) {
    let bound = match font.outline_format() {
        OutlineFormat::TrueType => 1.5,
        _ => 2.0,
    };
    for c in chars.chars() {
        for &px in sizes {
            let e = max_error(font, c, px);
            assert!(
                e <= bound,
                "{file} '{c}' at {px} px: max error {e:.2}/255 (allowed {bound})"
            );
        }
    }
}

#[test]
fn proved_quadratic_glyphs_are_the_exact_area_rounded() {
    // TrueType outlines the whole-outline proof holds for have their quadratics integrated
    // exactly: every pixel is the exact area rounded to 1/255 (0.5), give or take the
    // reference's own flattening (10⁻⁴ px: under 0.05/255). With chords within the default
    // tolerance these were up to 1.7/255 (DejaVu Sans) and 2.4/255 (Noto Mono) off. The
    // sizes keep the reference exact otherwise: a unit of these 2048-unit fonts is then a
    // multiple of 1/512 px, so horizontal edges fall between its 512 sub-scanlines a pixel
    // (at other sizes it is itself up to 0.25/255 off: 0.74 was measured at 7.8125 px).
    let ttc = font_bytes("NotoMono+Cantarell.ttc");
    let dejavu = font_bytes("DejaVuSans.ttf");
    let cases = [
        (
            Font::from_bytes(&dejavu, 0).unwrap(),
            "DejaVu Sans",
            &[8.0, 24.0, 100.0][..],
        ),
        (
            Font::from_bytes(&ttc, 0).unwrap(),
            "Noto Mono",
            &[12.0, 48.0][..],
        ),
    ];
    for (font, name, sizes) in &cases {
        for &px in *sizes {
            for c in '!'..='~' {
                let e = max_error(font, c, px);
                assert!(
                    e <= 0.55,
                    "{name} '{c}' at {px} px: {e:.3}/255 off the exact area"
                );
            }
        }
    }
}
