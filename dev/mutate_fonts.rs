//! Robustness: mutated fonts through the library, to find what panics on malformed tables.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin mutate_fonts -- FONT FIRST COUNT [TABLES]` makes mutants
//! `FIRST .. FIRST + COUNT` of `FONT` (one face; for a collection, its first): each changes one
//! to eight random bytes of one table (of `TABLES`, comma-separated, or of the outline, metric,
//! mapping, layout, hinting and colour tables), then rasterizes every glyph (up to 400) at 8,
//! 33 and 150 px, after setting `wght=900` when the font is variable, draws the first 100
//! hinted (the font's instructions, 12 px) and as LCD coverage, draws every colour glyph at
//! 33 px, and renders a line of text. A mutant taking over 5 s is reported as `SLOW`. A panic is
//! reported as `PANIC mutant N at FILE:LINE: MESSAGE`, with `ESCAPED mutant N` when it got past
//! the library (those caught inside it, which it turns into errors, are reported too, unless
//! `QUIET` is set). `DUMP=1` prints each mutant's bytes as `patch OFFSET BYTE (was B) in TABLE`.
//! `FONT file` runs an already mutated file once and exits with status 3 if anything panicked.
//!
//! Build it without `--release` (`cargo build --manifest-path dev/Cargo.toml --bin
//! mutate_fonts`) to find arithmetic overflows too.
use casteljau::font::{ColorOptions, Font, GlyphId, HintTarget, Hinting, Subpixel};
use casteljau::text::{render, FontDatabase, FontRequest, RenderStyle, TextOptions};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The table records of the face at `at` (an offset table): tag, offset, length.
fn tables(d: &[u8], at: usize) -> Vec<([u8; 4], usize, usize)> {
    let be32 = |o: usize| u32::from_be_bytes([d[o], d[o + 1], d[o + 2], d[o + 3]]) as usize;
    let n = u16::from_be_bytes([d[at + 4], d[at + 5]]) as usize;
    (0..n)
        .map(|i| {
            let r = at + 12 + 16 * i;
            (
                [d[r], d[r + 1], d[r + 2], d[r + 3]],
                be32(r + 8),
                be32(r + 12),
            )
        })
        .filter(|&(_, off, len)| off + len <= d.len())
        .collect()
}

const TABLES: &[&str] = &[
    "glyf", "loca", "CFF", "CFF2", "gvar", "hmtx", "hhea", "cmap", "GSUB", "GPOS", "GDEF", "maxp",
    "head", "fvar", "avar", "HVAR", "fpgm", "prep", "cvt", "COLR", "CPAL", "CBDT", "CBLC", "sbix",
    "SVG",
];

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).expect("a font file");
    let file = a.get(2).is_some_and(|s| s == "file");
    let (first, count): (u64, u64) = if file {
        (0, 1)
    } else {
        (a[2].parse().expect("FIRST"), a[3].parse().expect("COUNT"))
    };
    let face = if data.starts_with(b"ttcf") {
        u32::from_be_bytes([data[12], data[13], data[14], data[15]]) as usize
    } else {
        0
    };
    let chosen: Vec<String> = match a.get(4) {
        Some(t) if !file => t.split(',').map(String::from).collect(),
        _ => TABLES.iter().map(|s| s.to_string()).collect(),
    };
    let targets: Vec<_> = tables(&data, face)
        .into_iter()
        .filter(|(tag, _, len)| {
            let name = String::from_utf8_lossy(tag).trim().to_string();
            *len > 0 && chosen.contains(&name)
        })
        .collect();
    static MUTANT: AtomicU64 = AtomicU64::new(0);
    static HIT: AtomicBool = AtomicBool::new(false);
    let quiet = std::env::var_os("QUIET").is_some();
    std::panic::set_hook(Box::new(move |info| {
        HIT.store(true, Ordering::Relaxed);
        if !quiet {
            let message = info
                .payload()
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| info.payload().downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            let at = info.location().map(|l| l.to_string()).unwrap_or_default();
            let n = MUTANT.load(Ordering::Relaxed);
            println!("PANIC mutant {n} at {at}: {message}");
        }
    }));
    let dump = std::env::var_os("DUMP").is_some();
    for n in first..first + count {
        MUTANT.store(n, Ordering::Relaxed);
        // xorshift64 from the mutant's number.
        let mut x = n.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut rnd = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let mut d = data.clone();
        if !file && !targets.is_empty() {
            let (tag, off, len) = targets[(rnd() % targets.len() as u64) as usize];
            for _ in 0..1 + rnd() % 8 {
                let at = off + (rnd() % len as u64) as usize;
                d[at] = match rnd() % 4 {
                    0 => rnd() as u8,
                    1 => d[at] ^ (1 << (rnd() % 8)),
                    2 => 0xff,
                    _ => 0,
                };
                if dump {
                    let t = String::from_utf8_lossy(&tag);
                    println!("patch {at} {} (was {}) in {t}", d[at], data[at]);
                }
            }
        }
        let started = std::time::Instant::now();
        let run = std::panic::catch_unwind(|| {
            let Ok(mut f) = Font::from_bytes(&d, 0) else {
                return;
            };
            if !f.axes().is_empty() {
                let _ = f.set_variations_str("wght=900");
            }
            for g in 0..f.glyph_count().min(400) {
                for px in [8.0, 33.0, 150.0] {
                    let _ = f.rasterize(GlyphId(g), px);
                }
                if f.color_format(GlyphId(g)).is_some() {
                    let _ = f.color_glyph(GlyphId(g), 33.0, 0.0, 0.0, &ColorOptions::default());
                }
            }
            let mut hinted = f.clone();
            hinted.set_hinting(Hinting::Full, HintTarget::Normal);
            for g in 0..f.glyph_count().min(100) {
                let _ = hinted.rasterize(GlyphId(g), 12.0);
                let _ = f.rasterize_lcd(GlyphId(g), 12.0, 0.0, 0.0, Subpixel::Rgb);
            }
            let opts = TextOptions {
                size: 20.0,
                ..TextOptions::default()
            };
            let text = "Hello, mutant! ffi i W — 0123 &@ g ÓẬ";
            let _ = render(&[f], text, &opts, &RenderStyle::default());
            // The mutant as a font database's only face: found by family, and as fallback for
            // text the embedded font lacks, then laid out after it.
            let mut db = FontDatabase::new();
            db.load_font_data(d.clone());
            for family in db.families() {
                let _ = db.query(
                    &family,
                    &FontRequest {
                        weight: 700,
                        ..FontRequest::default()
                    },
                );
            }
            let first = [Font::default_font()];
            let mixed = "Hello 中文 ሰላም ᏣᎳᎩ ⓐ 𝔸 ✓";
            let mut fonts = first.to_vec();
            fonts.extend(
                db.fallback(mixed, &first, &FontRequest::default())
                    .into_iter()
                    .map(|f| f.font),
            );
            let _ = render(&fonts, mixed, &opts, &RenderStyle::default());
        });
        if run.is_err() {
            println!("ESCAPED mutant {n}");
        }
        let took = started.elapsed();
        if took.as_secs_f64() > 5.0 {
            println!("SLOW mutant {n}: {took:.1?}");
        }
    }
    if file && HIT.load(Ordering::Relaxed) {
        std::process::exit(3);
    }
}
