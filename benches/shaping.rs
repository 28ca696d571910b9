//! Shaping a 1,000-word paragraph (the words of `benches/text.sh`, DejaVu Sans and Cantarell):
//! harfrust, which casteljau shapes with, against rustybuzz, which it shaped with before, in
//! the same run on the same text, each as a library user calls it (a buffer filled, its
//! properties guessed, shaped with the font's default features). Also casteljau's whole
//! `text::layout` (shaping, fallback, line breaking at 800 px) for scale.

mod common;
use casteljau::font::Font;
use casteljau::text::{layout, TextOptions};
use common::*;
use criterion::Criterion;

const FONTS: [&str; 2] = ["DejaVuSans.ttf", "Cantarell-Regular.otf"];

fn harfrust_run(font: &Font, text: &str) -> usize {
    let shaper = harfrust::ShaperFont::new(font.skrifa_font());
    let mut buf = harfrust::Buffer::new();
    buf.push_str(text);
    buf.guess_segment_properties();
    harfrust::shape(&shaper, &mut buf, harfrust::ShapeOptions::new()).unwrap();
    std::hint::black_box(buf.glyph_positions()).len()
}

fn rustybuzz_run(face: &rustybuzz::Face<'_>, text: &str) -> usize {
    let mut buf = rustybuzz::UnicodeBuffer::new();
    buf.push_str(text);
    buf.guess_segment_properties();
    let out = rustybuzz::shape(face, &[], buf);
    std::hint::black_box(out.glyph_positions()).len()
}

fn layout_run(font: &Font, text: &str) -> usize {
    let opts = TextOptions {
        size: 16.0,
        wrap_width: Some(800.0),
        ..TextOptions::default()
    };
    let l = layout(std::slice::from_ref(font), text, &opts).unwrap();
    std::hint::black_box(l.glyphs).len()
}

fn bench(c: &mut Criterion) {
    let text = paragraph();
    for name in FONTS {
        let data = font_bytes(name);
        let font = Font::from_bytes(&data, 0).unwrap();
        let face = rustybuzz::Face::from_slice(&data, 0).unwrap();
        let mut g = c.benchmark_group(format!("shaping/{name}"));
        g.bench_function("harfrust", |b| b.iter(|| harfrust_run(&font, &text)));
        g.bench_function("rustybuzz", |b| b.iter(|| rustybuzz_run(&face, &text)));
        g.bench_function("casteljau layout", |b| b.iter(|| layout_run(&font, &text)));
        g.finish();
    }
}

fn summary() {
    let text = paragraph();
    println!("\nshaping summary: 1,000 words, time per paragraph; harfrust's time ÷ rustybuzz's (<1: harfrust is faster)");
    println!(
        "{:<22} | {:>9} {:>9} {:>9} | {:>8}",
        "font", "harfrust", "rustybuzz", "layout", "hr/rb"
    );
    for name in FONTS {
        let data = font_bytes(name);
        let font = Font::from_bytes(&data, 0).unwrap();
        let face = rustybuzz::Face::from_slice(&data, 0).unwrap();
        // The two shapers give the same glyphs: the same count at least.
        assert_eq!(harfrust_run(&font, &text), rustybuzz_run(&face, &text));
        let t = times_side_by_side(
            &mut [
                &mut || {
                    harfrust_run(&font, &text);
                },
                &mut || {
                    rustybuzz_run(&face, &text);
                },
                &mut || {
                    layout_run(&font, &text);
                },
            ],
            5,
            15,
        );
        println!(
            "{name:<22} | {:>9} {:>9} {:>9} | {:>8.2}",
            fmt(t[0]),
            fmt(t[1]),
            fmt(t[2]),
            t[0].as_secs_f64() / t[1].as_secs_f64()
        );
    }
}

/// The mixed paragraph of the Pango comparison (Latin, Arabic, Hebrew, Han and kana), 20 times,
/// laid out at 800 px with Noto Sans first and the fonts it lacks after it, as `--font-dir`
/// fallback gives them: the word-by-word font choice at work, beside the same length of Latin
/// in one font.
fn mixed_summary() {
    let root = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures");
    let open = |p: &str| Font::from_vec(std::fs::read(format!("{root}/{p}")).unwrap(), 0).unwrap();
    let fonts = [
        open("svg-suite/fonts/NotoSans-Regular.ttf"),
        open("text-layout/fonts/Amiri-Regular.ttf"),
        open("text-layout/fonts/MPLUS1p-Regular.ttf"),
    ];
    let mixed =
        "Hello مرحبا بالعالم — שלום עולם (2024). Price: 123.45 ₪ [שקל], 中文和日本語の文章。 "
            .repeat(20);
    let latin: String = paragraph().chars().take(mixed.chars().count()).collect();
    let opts = TextOptions {
        size: 16.0,
        wrap_width: Some(800.0),
        ..TextOptions::default()
    };
    let t = times_side_by_side(
        &mut [
            &mut || {
                std::hint::black_box(layout(&fonts, &mixed, &opts).unwrap());
            },
            &mut || {
                std::hint::black_box(layout(&fonts[..1], &latin, &opts).unwrap());
            },
        ],
        5,
        15,
    );
    println!(
        "mixed scripts, 3 fonts, {} chars | {:>9} {:>9} | {:>8.2}",
        mixed.chars().count(),
        fmt(t[0]),
        fmt(t[1]),
        t[0].as_secs_f64() / t[1].as_secs_f64()
    );
}

fn bench_all() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
}

fn main() {
    run(bench_all, || {
        summary();
        println!("layout of mixed scripts against as many Latin characters in one font (ratio: mixed ÷ Latin)");
        mixed_summary();
    });
}
