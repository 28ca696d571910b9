//! Fonts through the library: formats, collections, variations, metrics and bad fonts.

use casteljau::font::{Font, FontError, OutlineFormat};

fn read(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/fonts/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

/// A copy of a font whose `glyf`, `loca`, `CFF ` and `CFF2` table tags are renamed, which is
/// what a bitmap-only font looks like to an outline reader.
pub fn without_outlines(data: &[u8]) -> Vec<u8> {
    let mut d = data.to_vec();
    let n = u16::from_be_bytes([d[4], d[5]]) as usize;
    for i in 0..n {
        let o = 12 + 16 * i;
        let tag = &mut d[o..o + 4];
        if [b"glyf", b"loca", b"CFF ", b"CFF2"]
            .iter()
            .any(|t| tag == *t)
        {
            tag[0] = b'X';
        }
    }
    d
}

#[test]
fn formats_are_recognised() {
    let cases = [
        ("DejaVuSans.ttf", 0, OutlineFormat::TrueType),
        ("Cantarell-Regular.otf", 0, OutlineFormat::Cff),
        ("SourceSans3VF-Italic.otf", 0, OutlineFormat::Cff2),
        ("NotoMono+Cantarell.ttc", 0, OutlineFormat::TrueType),
        ("NotoMono+Cantarell.ttc", 1, OutlineFormat::Cff),
    ];
    for (f, i, fmt) in cases {
        let d = read(f);
        let font = Font::from_bytes(&d, i).unwrap();
        assert_eq!(font.outline_format(), fmt, "{f} {i}");
        let g = font.glyph_id('a').unwrap();
        let bm = font.rasterize(g, 48.0).unwrap();
        assert!(
            bm.width > 5 && bm.height > 5 && bm.data.contains(&255),
            "{f} {i}"
        );
        // 'a' sits on the baseline: its bitmap ends just below the origin.
        assert!(
            bm.top < 0 && bm.top + bm.height as i32 >= 0 && bm.top + (bm.height as i32) <= 2,
            "{f}: {} {}",
            bm.top,
            bm.height
        );
    }
}

#[test]
fn bad_fonts_are_errors_not_panics() {
    let d = read("DejaVuSans.ttf");
    assert!(matches!(
        Font::from_bytes(b"nope", 0),
        Err(FontError::Parse(_))
    ));
    assert_eq!(
        Font::from_bytes(&without_outlines(&d), 0).unwrap_err(),
        FontError::NoOutlines
    );
    let ttc = read("NotoMono+Cantarell.ttc");
    assert_eq!(
        Font::from_bytes(&ttc, 2).unwrap_err(),
        FontError::FaceIndexOutOfRange { index: 2, count: 2 }
    );
    let f = Font::from_bytes(&d, 0).unwrap();
    let g = f.glyph_id('a').unwrap();
    assert!(f.rasterize(g, f64::NAN).is_err());
    assert!(f.rasterize(g, -3.0).is_err());
    assert!(f.rasterize(g, 1e9).is_err());
    assert!(f.glyph_id('\u{10FFFD}').is_none());
}

#[test]
fn truncated_fonts_never_panic() {
    // Every glyph of every truncation either rasterizes or errors.
    for name in [
        "DejaVuSans.ttf",
        "Cantarell-Regular.otf",
        "SourceSans3VF-Italic.otf",
    ] {
        let d = read(name);
        for k in 1..40 {
            let cut = &d[..d.len() * k / 40];
            let Ok(f) = Font::from_bytes(cut, 0) else {
                continue;
            };
            for c in ['a', 'g', '&', 'W', 'é'] {
                if let Some(g) = f.glyph_id(c) {
                    let _ = f.rasterize(g, 16.0);
                }
            }
        }
    }
}

#[test]
fn variations_change_outlines_and_are_checked() {
    let d = read("Inter-roman.var.ttf");
    let mut f = Font::from_bytes(&d, 0).unwrap();
    let g = f.glyph_id('l').unwrap();
    let light = f.rasterize(g, 48.0).unwrap();
    f.set_variation("wght", 900.0).unwrap();
    let heavy = f.rasterize(g, 48.0).unwrap();
    let ink = |b: &casteljau::font::GlyphBitmap| b.data.iter().map(|&v| v as u64).sum::<u64>();
    assert!(
        ink(&heavy) > ink(&light) * 3 / 2,
        "{} vs {}",
        ink(&heavy),
        ink(&light)
    );
    assert!(f.advance(g) > 0.0);
    assert_eq!(
        f.set_variation("wdth", 80.0),
        Err(FontError::UnknownAxis("wdth".into()))
    );
    f.set_named_instance("Thin").unwrap();
    assert!(ink(&f.rasterize(g, 48.0).unwrap()) < ink(&light));
    assert!(f.set_named_instance("Ultra").is_err());
    let dv = read("DejaVuSans.ttf");
    let mut plain = Font::from_bytes(&dv, 0).unwrap();
    assert_eq!(
        plain.set_variation("wght", 700.0),
        Err(FontError::NotVariable)
    );
    // CFF2 blend.
    let s = read("SourceSans3VF-Italic.otf");
    let mut f = Font::from_bytes(&s, 0).unwrap();
    let g = f.glyph_id('o').unwrap();
    let a = ink(&f.rasterize(g, 48.0).unwrap());
    f.set_variations_str("wght=900").unwrap();
    assert!(ink(&f.rasterize(g, 48.0).unwrap()) > a * 5 / 4);
}

#[test]
fn metrics_and_subpixel_offsets() {
    let d = read("DejaVuSans.ttf");
    let f = Font::from_bytes(&d, 0).unwrap();
    assert_eq!(f.units_per_em(), 2048);
    assert!(f.ascender() > 0 && f.descender() < 0);
    let g = f.glyph_id('I').unwrap();
    let a = f.rasterize(g, 32.0).unwrap();
    let b = f.rasterize_subpixel(g, 32.0, 0.5, 0.0).unwrap();
    assert_ne!(a.data, b.data);
    let sum = |v: &[u8]| v.iter().map(|&x| x as i64).sum::<i64>();
    assert!((sum(&a.data) - sum(&b.data)).abs() <= 2 * a.height as i64);
}

#[test]
fn rasterizing_into_a_bitmap_reuses_it_and_draws_the_same() {
    let d = read("Cantarell-Regular.otf");
    let f = Font::from_bytes(&d, 0).unwrap();
    let mut out = casteljau::font::GlyphBitmap::default();
    // The largest glyph first: every later one fits in its buffer.
    let big = f.glyph_id('W').unwrap();
    f.rasterize_into(big, 64.0, 0.25, 0.0, &mut out).unwrap();
    assert_eq!(out, f.rasterize_subpixel(big, 64.0, 0.25, 0.0).unwrap());
    let (at, room) = (out.data.as_ptr(), out.data.capacity());
    for (c, px) in [
        ('a', 12.0),
        ('W', 40.0),
        (' ', 24.0),
        ('.', 8.0),
        ('g', 63.0),
    ] {
        let g = f.glyph_id(c).unwrap();
        f.rasterize_into(g, px, 0.25, 0.0, &mut out).unwrap();
        assert_eq!(
            out,
            f.rasterize_subpixel(g, px, 0.25, 0.0).unwrap(),
            "{c} {px}"
        );
        assert_eq!(
            (out.data.as_ptr(), out.data.capacity()),
            (at, room),
            "{c} {px}"
        );
        // The space has no pixels.
        assert_eq!(out.data.is_empty(), c == ' ', "{c} {px}");
    }
    // A bad size is an error and leaves the bitmap empty, its buffer kept.
    f.rasterize_into(big, 64.0, 0.0, 0.0, &mut out).unwrap();
    assert!(f.rasterize_into(big, f64::NAN, 0.0, 0.0, &mut out).is_err());
    assert_eq!(out, casteljau::font::GlyphBitmap::default());
    assert_eq!(out.data.capacity(), room);
}

#[test]
fn warm_glyphs_allocate_their_bitmap_only_and_nothing_into_a_reused_one() {
    let chars: Vec<char> = ('!'..='~').collect();
    for file in ["DejaVuSans.ttf", "Cantarell-Regular.otf"] {
        let d = read(file);
        let f = Font::from_bytes(&d, 0).unwrap();
        let ids: Vec<_> = chars.iter().map(|&c| f.glyph_id(c).unwrap()).collect();
        let sizes = [8.0, 24.0, 100.0, 200.0];
        let mut out = casteljau::font::GlyphBitmap::default();
        // Warm: the outlines decoded and proved, the buffers grown.
        for &px in &sizes {
            for &g in &ids {
                f.rasterize_into(g, px, 0.0, 0.0, &mut out).unwrap();
            }
        }
        let into = allocation_counter::measure(|| {
            for &px in &sizes {
                for &g in &ids {
                    f.rasterize_into(g, px, 0.0, 0.0, &mut out).unwrap();
                }
            }
        });
        assert_eq!(into.count_total, 0, "{file}");
        let mut drawn = 0;
        let own = allocation_counter::measure(|| {
            for &px in &sizes {
                for &g in &ids {
                    drawn += usize::from(!f.rasterize(g, px).unwrap().data.is_empty());
                }
            }
        });
        assert_eq!(own.count_total, drawn as u64, "{file}");
    }
}

/// A copy of a font with one byte changed. The ones below came from mutating tables (one to
/// eight random bytes of one table, then every glyph rasterized and a line laid out), each
/// cut down to the one byte that alone does it.
pub fn patched(name: &str, at: usize, byte: u8) -> Vec<u8> {
    let mut d = read(name);
    d[at] = byte;
    d
}

/// ttf-parser's CFF2 interpreter pops an empty argument stack on these and indexes past it (a
/// panic in release builds too): a subroutine of the acute accents broken, and the charstring
/// of `ậ`. The panic is caught; those glyphs are malformed, in every instance, and the others
/// still draw. (The caught panics' messages show in the test's output.)
#[test]
fn cff2_charstrings_popping_an_empty_stack_are_malformed_glyphs_regression() {
    use casteljau::font::glyph_path;
    use casteljau::text::{render, RenderError, RenderStyle, TextOptions};
    for (at, byte, chars) in [(148_083, 100, "ĆÓŚÚÝŹĺ"), (68_676, 0, "ậ")] {
        let d = patched("SourceSans3VF-Italic.otf", at, byte);
        let whole = read("SourceSans3VF-Italic.otf");
        let (mut f, mut w) = (
            Font::from_bytes(&d, 0).unwrap(),
            Font::from_bytes(&whole, 0).unwrap(),
        );
        for wght in [None, Some(900.0)] {
            if let Some(v) = wght {
                f.set_variation("wght", v).unwrap();
                w.set_variation("wght", v).unwrap();
            }
            for c in chars.chars() {
                let g = f.glyph_id(c).unwrap();
                assert_eq!(
                    f.rasterize(g, 24.0),
                    Err(FontError::MalformedGlyph(g.0)),
                    "{c}"
                );
                assert_eq!(glyph_path(&f, g), Err(FontError::MalformedGlyph(g.0)));
                assert_eq!(f.glyph_bounds(g), None, "{c}");
                assert!(
                    f.advance(g) > 0.0,
                    "{c}: the metrics are not in the charstring"
                );
            }
            let o = f.glyph_id('o').unwrap();
            assert_eq!(f.rasterize(o, 24.0).unwrap(), w.rasterize(o, 24.0).unwrap());
        }
        let opts = TextOptions {
            size: 20.0,
            ..TextOptions::default()
        };
        let text = format!("to {chars}");
        let drawn = render(&[f], &text, &opts, &RenderStyle::default());
        assert!(
            matches!(drawn, Err(RenderError::Font(FontError::MalformedGlyph(_)))),
            "{text}: {:?}",
            drawn.err()
        );
    }
}

/// One byte of Cantarell's `GSUB` changed leaves a chained-context lookup without a coverage.
/// rustybuzz unwrapped the missing coverage and panicked when it applied that lookup (laying
/// out "i W"), and the panic was caught as a shaping error. harfrust checks the offset and
/// skips the broken subtable, as HarfBuzz does: the text lays out, with the glyphs and
/// positions of the unbroken font, and no panic reaches anything.
#[test]
fn a_chained_context_lookup_missing_a_coverage_is_skipped_regression() {
    use casteljau::text::{layout, TextOptions};
    let d = patched("Cantarell-Regular.otf", 96_203, 255);
    let broken = [Font::from_bytes(&d, 0).unwrap()];
    let whole = [Font::from_bytes(&read("Cantarell-Regular.otf"), 0).unwrap()];
    let opts = TextOptions::default();
    for text in ["i W", "Hello"] {
        let got = layout(&broken, text, &opts).unwrap();
        assert_eq!(got, layout(&whole, text, &opts).unwrap(), "{text}");
    }
}

/// One byte of Source Sans 3's `avar` changed makes a segment map whose values add past
/// `i16`: ttf-parser's mapping overflowed (a panic where overflow is checked, a wrapped
/// coordinate in release builds). skrifa maps it in wider arithmetic: setting the weight
/// works in every build and glyphs draw. The map sends 900 to −2.0, the value the broken map
/// holds, outside every region of the font, so the glyphs are the default's.
#[test]
fn a_malformed_avar_map_is_an_error_not_an_overflow_regression() {
    let d = patched("SourceSans3VF-Italic.otf", 44_026, 0);
    let mut f = Font::from_bytes(&d, 0).unwrap();
    f.set_variation("wght", 900.0).unwrap();
    let c = f.skrifa_font().normalized_coords();
    assert_eq!(c.iter().map(|c| c.to_bits()).collect::<Vec<_>>(), [-32_768]);
    let default = Font::from_bytes(&d, 0).unwrap();
    for c in ['o', 'W'] {
        let g = f.glyph_id(c).unwrap();
        let b = f.rasterize(g, 24.0).unwrap();
        assert!(b.data.iter().any(|&v| v > 0), "{c}");
        assert_eq!(b, default.rasterize(g, 24.0).unwrap(), "{c}");
    }
}
