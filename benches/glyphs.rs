//! Glyph rasterization against fontdue, ab_glyph, zeno and tiny-skia, in the same run on the
//! same glyphs: the printable ASCII glyphs of DejaVu Sans and Cantarell at 8, 12, 24, 48, 100
//! and 200 px.
//!
//! - warm: fontdue's `Font::rasterize` (its outlines are flattened once at load); casteljau's
//!   `Font::rasterize` (outlines decoded and proved once, on first use, and kept in the font);
//!   ab_glyph's `outline_glyph` + `draw`; zeno and tiny-skia fill pre-built paths.
//! - cold: casteljau (`decode_outline` + `rasterize_outline`, no cache), ab_glyph (as above: it
//!   decodes every time) and zeno (outline decoded through casteljau every time).
//! - decode: the outlines alone, casteljau's `decode_outline` (skrifa / read-fonts) against
//!   ttf-parser's `outline_glyph` (the decoder casteljau used before), into the same collector
//!   of verbs and points.

mod common;
use casteljau::flatten::DEFAULT_TOLERANCE;
use casteljau::font::{decode_outline, glyph_path, Font};
use casteljau::path::PathEl;
use casteljau::raster::Scratch;
use common::*;
use criterion::{criterion_group, BenchmarkId, Criterion};
use std::time::Duration;

const SIZES: [f32; 6] = [8.0, 12.0, 24.0, 48.0, 100.0, 200.0];
const FONTS: [&str; 2] = ["DejaVuSans.ttf", "Cantarell-Regular.otf"];

struct Peers {
    data: Vec<u8>,
    fontdue: fontdue::Font,
    chars: Vec<char>,
}

fn peers(name: &str) -> Peers {
    let data = font_bytes(name);
    let fontdue =
        fontdue::Font::from_bytes(data.as_slice(), fontdue::FontSettings::default()).unwrap();
    Peers {
        data,
        fontdue,
        chars: ASCII.collect(),
    }
}

fn ours(f: &Font, chars: &[char], px: f32) -> usize {
    let mut n = 0;
    for &c in chars {
        let g = f.glyph_id(c).unwrap();
        let b = f.rasterize(g, px as f64).unwrap();
        n += std::hint::black_box(b.data).len();
    }
    n
}

/// Cold: the outline decoded from the font for every glyph, no cache.
fn ours_cold(f: &Font, chars: &[char], px: f32, r: &mut Scratch) -> usize {
    let mut n = 0;
    for &c in chars {
        let g = f.glyph_id(c).unwrap();
        let o = decode_outline(f, g).unwrap().unwrap();
        let b = f
            .rasterize_outline(&o, g, px as f64, 0.0, 0.0, DEFAULT_TOLERANCE, r)
            .unwrap();
        n += std::hint::black_box(b.data).len();
    }
    n
}

/// Decoding only: every glyph's outline, no cache.
fn ours_decode(f: &Font, chars: &[char]) -> usize {
    chars
        .iter()
        .map(|&c| {
            let o = decode_outline(f, f.glyph_id(c).unwrap()).unwrap().unwrap();
            std::hint::black_box(o.points).len()
        })
        .sum()
}

/// ttf-parser's outlines into verbs and points, as `decode_outline` collects them.
#[derive(Default)]
struct Collect {
    verbs: Vec<u8>,
    points: Vec<(f32, f32)>,
}

impl ttf_parser::OutlineBuilder for Collect {
    fn move_to(&mut self, x: f32, y: f32) {
        self.verbs.push(0);
        self.points.push((x, y));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.verbs.push(1);
        self.points.push((x, y));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.verbs.push(2);
        self.points.extend([(x1, y1), (x, y)]);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.verbs.push(3);
        self.points.extend([(x1, y1), (x2, y2), (x, y)]);
    }
    fn close(&mut self) {}
}

fn ttf_parser_decode(f: &ttf_parser::Face<'_>, chars: &[char]) -> usize {
    chars
        .iter()
        .map(|&c| {
            let mut o = Collect {
                verbs: Vec::with_capacity(48),
                points: Vec::with_capacity(96),
            };
            f.outline_glyph(f.glyph_index(c).unwrap(), &mut o);
            std::hint::black_box(o.points).len()
        })
        .sum()
}

/// Cold zeno: the outline decoded from the font (through casteljau) for every glyph.
fn zeno_cold(f: &Font, chars: &[char], px: f32) -> usize {
    let t = f.pixel_transform(px as f64, 0.0, 0.0);
    let mut n = 0;
    for &c in chars {
        let g = f.glyph_id(c).unwrap();
        let p = glyph_path(f, g).unwrap().unwrap().transform(&t).unwrap();
        n += std::hint::black_box(zeno::Mask::new(&zeno_commands(&p)).render().0).len();
    }
    n
}

fn fontdue_run(f: &fontdue::Font, chars: &[char], px: f32) -> usize {
    chars
        .iter()
        .map(|&c| std::hint::black_box(f.rasterize(c, px).1).len())
        .sum()
}

fn ab_glyph_run(f: &ab_glyph::FontRef<'_>, chars: &[char], px: f32) -> usize {
    use ab_glyph::Font as _;
    let mut n = 0;
    for &c in chars {
        let g = f.glyph_id(c).with_scale(px);
        if let Some(o) = f.outline_glyph(g) {
            let b = o.px_bounds();
            let (w, h) = (b.width() as usize, b.height() as usize);
            let mut buf = vec![0u8; w * h];
            o.draw(|x, y, v| {
                let i = y as usize * w + x as usize;
                if i < buf.len() {
                    buf[i] = (v * 255.0) as u8;
                }
            });
            n += std::hint::black_box(buf).len();
        }
    }
    n
}

/// Our outline in pixels (y-down) as zeno commands and a tiny-skia path.
fn outlines(f: &Font, chars: &[char], px: f32) -> (Vec<Vec<zeno::Command>>, Vec<tiny_skia::Path>) {
    let (mut z, mut t) = (Vec::new(), Vec::new());
    for &c in chars {
        let g = f.glyph_id(c).unwrap();
        let Ok(Some(p)) = glyph_path(f, g) else {
            continue;
        };
        let p = p
            .transform(&f.pixel_transform(px as f64, 0.0, 0.0))
            .unwrap();
        z.push(zeno_commands(&p));
        if let Some(tp) = skia_path(&p) {
            t.push(tp);
        }
    }
    (z, t)
}

fn zeno_commands(p: &casteljau::path::Path) -> Vec<zeno::Command> {
    let v = |q: casteljau::geom::Point| zeno::Vector::new(q.x as f32, q.y as f32);
    p.elements()
        .iter()
        .map(|e| match *e {
            PathEl::MoveTo(a) => zeno::Command::MoveTo(v(a)),
            PathEl::LineTo(a) => zeno::Command::LineTo(v(a)),
            PathEl::QuadTo(a, b) => zeno::Command::QuadTo(v(a), v(b)),
            PathEl::CubicTo(a, b, c) => zeno::Command::CurveTo(v(a), v(b), v(c)),
            PathEl::Close => zeno::Command::Close,
        })
        .collect()
}

fn zeno_run(paths: &[Vec<zeno::Command>]) -> usize {
    paths
        .iter()
        .map(|p| std::hint::black_box(zeno::Mask::new(p).render().0).len())
        .sum()
}

fn skia_run(paths: &[tiny_skia::Path]) -> usize {
    let mut n = 0;
    for p in paths {
        let b = p.bounds();
        let (x0, y0) = (b.left().floor(), b.top().floor());
        let (w, h) = (
            (b.right().ceil() - x0) as u32,
            (b.bottom().ceil() - y0) as u32,
        );
        let Some(mut m) = tiny_skia::Mask::new(w.max(1), h.max(1)) else {
            continue;
        };
        m.fill_path(
            p,
            tiny_skia::FillRule::Winding,
            true,
            tiny_skia::Transform::from_translate(-x0, -y0),
        );
        n += std::hint::black_box(m.data()).len();
    }
    n
}

fn bench(c: &mut Criterion) {
    for name in FONTS {
        let p = peers(name);
        let font = Font::from_bytes(&p.data, 0).unwrap();
        let ab = ab_glyph::FontRef::try_from_slice(&p.data).unwrap();
        let mut g = c.benchmark_group(format!("glyphs-warm/{name}"));
        for px in SIZES {
            let (z, t) = outlines(&font, &p.chars, px);
            g.bench_with_input(BenchmarkId::new("casteljau", px), &px, |b, &px| {
                b.iter(|| ours(&font, &p.chars, px))
            });
            g.bench_with_input(BenchmarkId::new("fontdue", px), &px, |b, &px| {
                b.iter(|| fontdue_run(&p.fontdue, &p.chars, px))
            });
            g.bench_with_input(BenchmarkId::new("ab_glyph", px), &px, |b, &px| {
                b.iter(|| ab_glyph_run(&ab, &p.chars, px))
            });
            g.bench_with_input(BenchmarkId::new("zeno", px), &px, |b, _| {
                b.iter(|| zeno_run(&z))
            });
            g.bench_with_input(BenchmarkId::new("tiny-skia", px), &px, |b, _| {
                b.iter(|| skia_run(&t))
            });
        }
        g.finish();
        let mut g = c.benchmark_group(format!("glyphs-cold/{name}"));
        let mut r = Scratch::new();
        for px in SIZES {
            g.bench_with_input(BenchmarkId::new("casteljau", px), &px, |b, &px| {
                b.iter(|| ours_cold(&font, &p.chars, px, &mut r))
            });
            g.bench_with_input(BenchmarkId::new("ab_glyph", px), &px, |b, &px| {
                b.iter(|| ab_glyph_run(&ab, &p.chars, px))
            });
            g.bench_with_input(BenchmarkId::new("zeno", px), &px, |b, &px| {
                b.iter(|| zeno_cold(&font, &p.chars, px))
            });
        }
        g.finish();
    }
}

/// Time per glyph of each of `fs`, one run over `n` glyphs each (median of 9 rounds in which
/// each runs `iters` times in turn, see [`times_side_by_side`]).
fn per_glyph_side_by_side(n: u32, iters: u32, fs: &mut [&mut dyn FnMut()]) -> Vec<Duration> {
    times_side_by_side(fs, iters, 9)
        .into_iter()
        .map(|d| d / n)
        .collect()
}

fn summary() {
    println!("\nglyph summary: time per glyph (printable ASCII), and fontdue's time ÷ ours (>1: ours is faster)");
    println!(
        "{:<22} {:>5} | {:>9} {:>9} {:>9} {:>9} {:>9} | {:>8}",
        "font", "px", "ours", "fontdue", "ab_glyph", "zeno", "tiny-skia", "fd/ours"
    );
    for name in FONTS {
        let p = peers(name);
        let font = Font::from_bytes(&p.data, 0).unwrap();
        let ab = ab_glyph::FontRef::try_from_slice(&p.data).unwrap();
        let n = p.chars.len() as u32;
        for px in SIZES {
            let (z, t) = outlines(&font, &p.chars, px);
            let iters = if px > 60.0 { 3 } else { 20 };
            let r = per_glyph_side_by_side(
                n,
                iters,
                &mut [
                    &mut || {
                        std::hint::black_box(ours(&font, &p.chars, px));
                    },
                    &mut || {
                        std::hint::black_box(fontdue_run(&p.fontdue, &p.chars, px));
                    },
                    &mut || {
                        std::hint::black_box(ab_glyph_run(&ab, &p.chars, px));
                    },
                    &mut || {
                        std::hint::black_box(zeno_run(&z));
                    },
                    &mut || {
                        std::hint::black_box(skia_run(&t));
                    },
                ],
            );
            let (o, fd, ab_t, ze, sk) = (r[0], r[1], r[2], r[3], r[4]);
            println!(
                "{name:<22} {px:>5} | {:>9} {:>9} {:>9} {:>9} {:>9} | {:>8.2}",
                fmt(o),
                fmt(fd),
                fmt(ab_t),
                fmt(ze),
                fmt(sk),
                fd.as_secs_f64() / o.as_secs_f64()
            );
        }
    }
    println!(
        "\ncold glyph summary: outline decoded every time; peer's time ÷ ours (>1: ours is faster)"
    );
    println!(
        "{:<22} {:>5} | {:>9} {:>9} {:>9} | {:>8} {:>8}",
        "font", "px", "ours", "ab_glyph", "zeno", "ab/ours", "zeno/ours"
    );
    for name in FONTS {
        let p = peers(name);
        let font = Font::from_bytes(&p.data, 0).unwrap();
        let ab = ab_glyph::FontRef::try_from_slice(&p.data).unwrap();
        let n = p.chars.len() as u32;
        let mut r = Scratch::new();
        for px in SIZES {
            let iters = if px > 60.0 { 3 } else { 20 };
            let t = per_glyph_side_by_side(
                n,
                iters,
                &mut [
                    &mut || {
                        std::hint::black_box(ours_cold(&font, &p.chars, px, &mut r));
                    },
                    &mut || {
                        std::hint::black_box(ab_glyph_run(&ab, &p.chars, px));
                    },
                    &mut || {
                        std::hint::black_box(zeno_cold(&font, &p.chars, px));
                    },
                ],
            );
            let (o, ab_t, ze) = (t[0], t[1], t[2]);
            println!(
                "{name:<22} {px:>5} | {:>9} {:>9} {:>9} | {:>8.2} {:>8.2}",
                fmt(o),
                fmt(ab_t),
                fmt(ze),
                ab_t.as_secs_f64() / o.as_secs_f64(),
                ze.as_secs_f64() / o.as_secs_f64()
            );
        }
    }
    println!("\ndecode summary: outline decoding alone, per glyph; ttf-parser's time ÷ ours (>1: ours is faster)");
    println!(
        "{:<22} {:>5} | {:>9} {:>10} | {:>8}",
        "font", "px", "ours", "ttf-parser", "ttf/ours"
    );
    for name in FONTS {
        let p = peers(name);
        let font = Font::from_bytes(&p.data, 0).unwrap();
        let face = ttf_parser::Face::parse(&p.data, 0).unwrap();
        let t = per_glyph_side_by_side(
            p.chars.len() as u32,
            20,
            &mut [
                &mut || {
                    std::hint::black_box(ours_decode(&font, &p.chars));
                },
                &mut || {
                    std::hint::black_box(ttf_parser_decode(&face, &p.chars));
                },
            ],
        );
        println!(
            "{name:<22} {:>5} | {:>9} {:>10} | {:>8.2}",
            "-",
            fmt(t[0]),
            fmt(t[1]),
            t[1].as_secs_f64() / t[0].as_secs_f64()
        );
    }
}

criterion_group!(benches, bench);

fn main() {
    run(benches, summary);
}
