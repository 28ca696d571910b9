//! Colour glyphs: COLR v1 against resvg's rendering of the same glyphs (an independent
//! painter: usvg turns the paint graph into SVG gradients and clips, tiny-skia fills them),
//! and every kind of colour font (COLR, CBDT, OpenType SVG, sbix) drawn in colour at the right
//! size and place, in the library and in `text`.

use casteljau::font::{ColorFormat, ColorOptions, Font};
use casteljau::image::{Color, Pixmap};
use casteljau::text::{render, RenderStyle, TextOptions};
use std::path::Path;

fn color_font(name: &str) -> Font {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/color-fonts")
        .join(name);
    Font::from_vec(std::fs::read(p).unwrap(), 0).unwrap()
}

/// Straight RGBA of a premultiplied pixmap's pixel composited over white, in `[0, 255]`.
fn over_white(p: [u8; 4]) -> [f64; 3] {
    let a = p[3] as f64 / 255.0;
    [0, 1, 2].map(|k| p[k] as f64 + 255.0 * (1.0 - a))
}

/// The COLR v1 glyphs of Noto Color Emoji at 64 px, on white, against resvg 0.51's: the mean
/// difference of a channel, and the share of pixels off by more than 32/255 in some channel.
/// The two painters differ where the glyphs' edges are anti-aliased (tiny-skia's coverage is
/// not exact; ours is) and where clip masks meet (tiny-skia clips with an 8-bit mask of its
/// own coverage, we with the exact coverage).
#[test]
fn colr_v1_glyphs_are_resvgs() {
    let font = color_font("NotoColorEmojiCOLR.subset.ttf");
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/color-fonts/reference");
    for (name, c) in [
        ("dog", '🐶'),
        ("bee", '🐝'),
        ("moon", '🌓'),
        ("party", '🥳'),
    ] {
        let g = font.glyph_id(c).unwrap();
        assert_eq!(font.color_format(g), Some(ColorFormat::ColrV1), "{name}");
        let ours = font
            .color_glyph(g, 64.0, 0.0, 0.0, &ColorOptions::default())
            .unwrap()
            .unwrap();
        let theirs = Pixmap::load_png(dir.join(format!("colr-{name}-64.png"))).unwrap();
        // Their pen is at (16, 80).
        let (mut sum, mut far, mut n) = (0.0, 0usize, 0usize);
        for y in 0..theirs.height() {
            for x in 0..theirs.width() {
                let (ox, oy) = (
                    x as i64 - 16 - ours.left as i64,
                    y as i64 - 80 - ours.top as i64,
                );
                let o = if ox >= 0 && oy >= 0 {
                    ours.pixmap.pixel(ox as u32, oy as u32).unwrap_or([0; 4])
                } else {
                    [0; 4]
                };
                let t = theirs.pixel(x, y).unwrap();
                let (a, b) = (over_white(o), over_white(t));
                let d: Vec<f64> = (0..3).map(|k| (a[k] - b[k]).abs()).collect();
                sum += d.iter().sum::<f64>() / 3.0;
                far += d.iter().any(|&d| d > 32.0) as usize;
                n += 1;
            }
        }
        let mean = sum / n as f64;
        let share = far as f64 / n as f64;
        println!(
            "{name}: mean difference {mean:.2}/255, {:.2} % of pixels over 32/255",
            share * 100.0
        );
        assert!(mean <= COLR_MEAN, "{name}: mean {mean:.2}");
        assert!(share <= COLR_FAR_SHARE, "{name}: {:.2} %", share * 100.0);
    }
}

/// The mean channel difference allowed from resvg's rendering, of 255 (the SVG suite's rule
/// allows 2/255).
const COLR_MEAN: f64 = 1.0;
/// The share of pixels allowed to differ by more than 32/255 (the suite's rule allows 0.5 %
/// over 96/255).
const COLR_FAR_SHARE: f64 = 0.005;

/// Each kind of colour font gives a coloured glyph about an em in size, sitting on the
/// baseline, at every size asked for.
#[test]
fn every_kind_of_colour_glyph_is_coloured_and_em_sized() {
    let cases = [
        ("NotoColorEmojiCOLR.subset.ttf", '🐶', ColorFormat::ColrV1),
        ("NotoColorEmojiCBDT.subset.ttf", '😀', ColorFormat::Bitmap),
        ("TwitterColorEmoji.subset.ttf", '🦀', ColorFormat::Svg),
        ("CFF-and-SBIX.otf", 'A', ColorFormat::Bitmap),
    ];
    for (file, c, format) in cases {
        let font = color_font(file);
        let g = font.glyph_id(c).unwrap();
        assert_eq!(font.color_format(g), Some(format), "{file}");
        for px in [16.0, 48.0, 130.0] {
            let cg = font
                .color_glyph(g, px, 0.0, 0.0, &ColorOptions::default())
                .unwrap()
                .unwrap_or_else(|| panic!("{file} {px}"));
            let (w, h) = (cg.pixmap.width() as f64, cg.pixmap.height() as f64);
            let label = format!("{file} at {px} px: {w} × {h} at ({}, {})", cg.left, cg.top);
            // About an em: emoji fill most of it, and none is wider than an em and a half.
            assert!(w >= 0.5 * px && w <= 1.5 * px + 2.0, "{label}");
            assert!(h >= 0.5 * px && h <= 1.5 * px + 2.0, "{label}");
            // Above the baseline for the most part, not below it by more than a descender.
            assert!(cg.top < 0 && (cg.top as f64) > -1.2 * px - 2.0, "{label}");
            assert!(cg.top as f64 + h < 0.4 * px + 2.0, "{label}");
            // In colour: some opaque pixel whose channels differ.
            let colored = cg
                .pixmap
                .data()
                .chunks(4)
                .any(|p| p[3] == 255 && (p[0].abs_diff(p[1]) > 40 || p[1].abs_diff(p[2]) > 40));
            assert!(colored, "{label}: no coloured pixel");
        }
    }
}

/// A CBDT strike is 109 px per em: asked for 109 px, the image is the strike's PNG as it is,
/// pixel for pixel (Mitchell–Netravali filtering at scale 1 leaves pixels alone), placed by the
/// strike's metrics. fontTools reads them as width 136, height 128, BearingX 0, BearingY 101:
/// the image's top-left corner 101 px above the pen.
#[test]
fn a_bitmap_glyph_at_its_strikes_size_is_its_png() {
    use skrifa::font::glyph::bitmap::Pixels;
    let font = color_font("NotoColorEmojiCBDT.subset.ttf");
    let g = font.glyph_id('😀').unwrap();
    let cg = font
        .color_glyph(g, 109.0, 0.0, 0.0, &ColorOptions::default())
        .unwrap()
        .unwrap();
    assert_eq!((cg.left, cg.top), (0, -101));
    assert_eq!((cg.pixmap.width(), cg.pixmap.height()), (136, 128));
    let strikes = font.skrifa_font().bitmap_strikes();
    let b = strikes
        .select_bitmap(skrifa::GlyphId::new(g.0 as u32), Some(109.0))
        .unwrap();
    let Pixels::Png(png) = b.pixels() else {
        panic!("a PNG strike")
    };
    let image = Pixmap::decode_png(png).unwrap();
    assert_eq!(cg.pixmap.data(), image.data());
}

/// `text` with a colour font: the emoji are drawn in colour beside black Latin text, and the
/// text colour fills palette entry 0xFFFF.
#[test]
fn text_draws_emoji_in_colour_beside_plain_text() {
    let fonts = [
        Font::default_font(),
        color_font("NotoColorEmojiCOLR.subset.ttf"),
    ];
    let opts = TextOptions {
        size: 48.0,
        ..TextOptions::default()
    };
    let (img, layout) = render(&fonts, "Hi 🐶", &opts, &RenderStyle::default()).unwrap();
    assert!(layout.missing.is_empty());
    let emoji_font = layout.glyphs.iter().filter(|g| g.font == 1).count();
    assert_eq!(emoji_font, 1);
    let colored = img
        .data()
        .chunks(4)
        .filter(|p| p[0].abs_diff(p[2]) > 60)
        .count();
    assert!(colored > 200, "{colored} coloured pixels");
    // The Latin text stays black on white: its pixels are grey.
    let h_column = (16..40)
        .flat_map(|y| (16..30).map(move |x| (x, y)))
        .map(|(x, y)| img.pixel(x, y).unwrap());
    assert!(h_column.clone().any(|p| p[0] < 30));
    assert!(h_column.into_iter().all(|p| p[0] == p[1] && p[1] == p[2]));
}

fn malformed(name: &str) -> Font {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/malformed-fonts")
        .join(name);
    Font::from_vec(std::fs::read(p).unwrap(), 0).unwrap()
}

/// A COLR v1 glyph whose paint is itself (`tools/malformed_fonts.py`): an error, and text
/// draws the glyph's outline instead, counting one failure.
#[test]
fn a_colr_paint_graph_with_a_cycle_is_an_error_regression() {
    let font = malformed("colr-cycle.ttf");
    let a = font.glyph_id('A').unwrap();
    assert_eq!(font.color_format(a), Some(ColorFormat::ColrV1));
    assert!(font
        .color_glyph(a, 32.0, 0.0, 0.0, &ColorOptions::default())
        .is_err());
    let plain = font.rasterize(a, 32.0).unwrap();
    let (img, _) = render(
        std::slice::from_ref(&font),
        "A",
        &TextOptions {
            size: 32.0,
            ..TextOptions::default()
        },
        &RenderStyle::default(),
    )
    .unwrap();
    assert_eq!(font.color_failures(), 1);
    // The outline, a square, drawn in the text colour: its inside is black.
    let ink = img.data().chunks(4).filter(|p| p[..3] == [0, 0, 0]).count();
    assert!(ink > (plain.width * plain.height / 2) as usize, "{ink}");
}

/// 255 layers of 255 of 255 (16.6 million paints, `tools/malformed_fonts.py`): read-fonts stops
/// the traversal at its node limit and our painter at [`casteljau::font::MAX_PAINT_OPERATIONS`],
/// so the call ends (an error), instead of painting for minutes.
#[test]
fn a_colr_glyph_of_millions_of_layers_is_refused_regression() {
    let font = malformed("colr-layers.ttf");
    let a = font.glyph_id('A').unwrap();
    assert!(font
        .color_glyph(a, 32.0, 0.0, 0.0, &ColorOptions::default())
        .is_err());
}

/// A CBDT strike whose PNG's image data is overwritten: an error; text draws nothing for the
/// glyph (the font has no outlines) and counts one failure.
#[test]
fn a_corrupt_png_strike_is_an_error_regression() {
    let font = malformed("cbdt-corrupt.ttf");
    let g = font.glyph_id('😀').unwrap();
    assert_eq!(font.color_format(g), Some(ColorFormat::Bitmap));
    assert!(font
        .color_glyph(g, 48.0, 0.0, 0.0, &ColorOptions::default())
        .is_err());
    let opts = TextOptions {
        size: 48.0,
        ..TextOptions::default()
    };
    let style = RenderStyle {
        background: Color::WHITE,
        ..RenderStyle::default()
    };
    let (img, _) = render(std::slice::from_ref(&font), "😀", &opts, &style).unwrap();
    assert_eq!(font.color_failures(), 1);
    assert!(img.data().chunks(4).all(|p| p == [255, 255, 255, 255]));
}

/// A sweep gradient's direction, from the OpenType specification: `tools/color_test_fonts.py` fills
/// a square with a sweep around its centre from red at 0° to blue at 90°, padded, the angles
/// counter-clockwise on the design grid (y up). On screen (y down), the top-right quarter
/// runs from red (just above the +x axis) to blue (the +y axis, straight up); everything
/// else, the bottom-right quarter included, is blue.
#[test]
fn a_sweep_gradient_turns_counter_clockwise_on_the_design_grid() {
    let font = color_font("sweep.ttf");
    let a = font.glyph_id('A').unwrap();
    let g = font
        .color_glyph(a, 100.0, 0.0, 0.0, &ColorOptions::default())
        .unwrap()
        .unwrap();
    assert_eq!(
        (g.left, g.top, g.pixmap.width(), g.pixmap.height()),
        (0, -100, 100, 100)
    );
    // Pixel (x, y) of the image; the centre is at (50, 50).
    let at = |x: u32, y: u32| g.pixmap.pixel(x, y).unwrap();
    // Up and to the right at 45°: half way, purple.
    let p = at(85, 14);
    assert!(p[0].abs_diff(p[2]) < 40 && p[0] > 90, "{p:?}");
    // Just above the +x axis: nearly red.
    let p = at(95, 48);
    assert!(p[0] > 230 && p[2] < 25, "{p:?}");
    // Down and to the right, and to the left: past the end, blue.
    for (x, y) in [(85, 85), (10, 50), (50, 90)] {
        assert_eq!(at(x, y), [0, 0, 255, 255], "({x}, {y})");
    }
}

/// COLR v0 (`tools/color_test_fonts.py`): 'B' is a red square with a blue one half its size on
/// top, from palette entries 0 and 1; the font's second palette swaps them.
#[test]
fn colr_v0_layers_paint_in_order_with_the_palette_chosen() {
    let font = color_font("colr0.ttf");
    let b = font.glyph_id('B').unwrap();
    assert_eq!(font.color_format(b), Some(ColorFormat::ColrV0));
    assert_eq!(font.palette_count(), 2);
    for (palette, outer, inner) in [
        (0, [255, 0, 0, 255], [0, 0, 255, 255]),
        (1, [0, 0, 255, 255], [255, 0, 0, 255]),
    ] {
        let options = ColorOptions {
            palette,
            ..ColorOptions::default()
        };
        let g = font
            .color_glyph(b, 100.0, 0.0, 0.0, &options)
            .unwrap()
            .unwrap();
        assert_eq!(
            (g.left, g.top, g.pixmap.width(), g.pixmap.height()),
            (0, -100, 100, 100)
        );
        assert_eq!(g.pixmap.pixel(10, 10), Some(outer), "palette {palette}");
        assert_eq!(g.pixmap.pixel(50, 50), Some(inner), "palette {palette}");
        // The inner square's edge at 25 px is exact: pixel 24 outer, 25 inner.
        assert_eq!(g.pixmap.pixel(24, 50), Some(outer));
        assert_eq!(g.pixmap.pixel(25, 50), Some(inner));
    }
}
