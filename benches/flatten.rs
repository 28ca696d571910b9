//! Flattening: segment counts and time against lyon_geom on the same curves, at tolerance 0.25
//! and 0.05 px. Curves: every quadratic and cubic of the printable ASCII glyphs of DejaVu Sans
//! and Cantarell at 48 px, plus 2,000 random cubics in a 256 px square.

mod common;
use casteljau::curve::{CubicBez, QuadBez};
use casteljau::flatten::{distance_to_polyline, flatten_cubic, flatten_quad, uniform};
use casteljau::font::{glyph_path, Font};
use casteljau::geom::Point;
use casteljau::path::Segment;
use common::*;
use criterion::{criterion_group, Criterion};
use lyon_geom::{point, CubicBezierSegment, QuadraticBezierSegment};

struct Corpus {
    quads: Vec<QuadBez>,
    cubics: Vec<CubicBez>,
}

fn corpus() -> Corpus {
    let (mut quads, mut cubics) = (Vec::new(), Vec::new());
    for name in ["DejaVuSans.ttf", "Cantarell-Regular.otf"] {
        let data = font_bytes(name);
        let f = Font::from_bytes(&data, 0).unwrap();
        let t = f.pixel_transform(48.0, 0.0, 0.0);
        for c in ASCII {
            let Some(g) = f.glyph_id(c) else { continue };
            let Ok(Some(p)) = glyph_path(&f, g) else {
                continue;
            };
            for s in p.transform(&t).unwrap().segments(true) {
                match s {
                    Segment::Quad(q) => quads.push(q),
                    Segment::Cubic(c) => cubics.push(c),
                    Segment::Line(_) => {}
                }
            }
        }
    }
    let mut r = Rng(0x9E37_79B9_7F4A_7C15);
    let mut p = || Point::new(256.0 * r.next(), 256.0 * r.next());
    for _ in 0..2000 {
        cubics.push(CubicBez::new(p(), p(), p(), p()));
    }
    Corpus { quads, cubics }
}

fn lq(q: &QuadBez) -> QuadraticBezierSegment<f64> {
    QuadraticBezierSegment {
        from: point(q.p0.x, q.p0.y),
        ctrl: point(q.p1.x, q.p1.y),
        to: point(q.p2.x, q.p2.y),
    }
}
fn lc(c: &CubicBez) -> CubicBezierSegment<f64> {
    CubicBezierSegment {
        from: point(c.p0.x, c.p0.y),
        ctrl1: point(c.p1.x, c.p1.y),
        ctrl2: point(c.p2.x, c.p2.y),
        to: point(c.p3.x, c.p3.y),
    }
}

// Both callbacks consume every point, so neither flattener can be reduced to a count.
fn ours(c: &Corpus, tol: f64) -> usize {
    let mut n = 0;
    let mut sink = |p: Point| {
        std::hint::black_box(p);
        n += 1;
    };
    for q in &c.quads {
        flatten_quad(q, tol, &mut sink);
    }
    for k in &c.cubics {
        flatten_cubic(k, tol, &mut sink);
    }
    n
}

/// Counts the vertices it is given (a type of its own, so that the flattening loops inline it).
struct Count(usize);

impl uniform::LineTo for &mut Count {
    #[inline(always)]
    fn line_to(&mut self, p: Point) {
        std::hint::black_box(p);
        self.0 += 1;
    }
}

/// A cubic flattener of `uniform`'s shape.
type CubicFlattener = fn(Point, Point, Point, Point, f64, &mut Count);

/// The quadratics through `uniform::quad`, the cubics through `cubic`.
fn ours_uniform_with(c: &Corpus, tol: f64, cubic: CubicFlattener) -> usize {
    let mut n = Count(0);
    for q in &c.quads {
        uniform::quad(q.p0, q.p1, q.p2, tol, &mut n);
    }
    for k in &c.cubics {
        cubic(k.p0, k.p1, k.p2, k.p3, tol, &mut n);
    }
    n.0
}

/// The uniform flattener the glyph rasterizer uses (closed-form counts, direct evaluation).
fn ours_uniform(c: &Corpus, tol: f64) -> usize {
    ours_uniform_with(c, tol, |p0, p1, p2, p3, tol, n| {
        uniform::cubic(p0, p1, p2, p3, tol, n)
    })
}

/// [`ours_uniform`] with the cubics through `uniform::cubic_fewer` (the boundary road's).
fn ours_fewer(c: &Corpus, tol: f64) -> usize {
    ours_uniform_with(c, tol, |p0, p1, p2, p3, tol, n| {
        uniform::cubic_fewer(p0, p1, p2, p3, tol, n)
    })
}

fn lyon(c: &Corpus, tol: f64) -> usize {
    let mut n = 0;
    let mut sink = |s: &lyon_geom::LineSegment<f64>| {
        std::hint::black_box(s.to);
        n += 1;
    };
    for q in &c.quads {
        lq(q).for_each_flattened(tol, &mut sink);
    }
    for k in &c.cubics {
        lc(k).for_each_flattened(tol, &mut sink);
    }
    n
}

/// Largest distance from densely sampled curve points to each polyline (curve → polyline):
/// adaptive, lyon, uniform.
fn max_errors(c: &Corpus, tol: f64) -> (f64, f64, f64, f64) {
    type Fill<'a> = &'a dyn Fn(&mut Vec<Point>);
    let mut worst = [0.0f64; 4];
    // One curve: its four polylines, each starting at `p0`, against the curve.
    let mut check = |eval: &dyn Fn(f64) -> Point, p0: Point, fill: [Fill; 4]| {
        for (w, f) in worst.iter_mut().zip(fill) {
            let mut poly = vec![p0];
            f(&mut poly);
            let e = (0..=400)
                .map(|i| distance_to_polyline(eval(i as f64 / 400.0), &poly))
                .fold(0.0, f64::max);
            *w = w.max(e);
        }
    };
    let to = |s: &lyon_geom::LineSegment<f64>| Point::new(s.to.x, s.to.y);
    for k in c.cubics.iter().step_by(7) {
        check(
            &|t| k.eval(t),
            k.p0,
            [
                &|v| flatten_cubic(k, tol, |p| v.push(p)),
                &|v| lc(k).for_each_flattened(tol, &mut |s| v.push(to(s))),
                &|v| uniform::cubic(k.p0, k.p1, k.p2, k.p3, tol, |p| v.push(p)),
                &|v| uniform::cubic_fewer(k.p0, k.p1, k.p2, k.p3, tol, |p| v.push(p)),
            ],
        );
    }
    for q in c.quads.iter().step_by(3) {
        check(
            &|t| q.eval(t),
            q.p0,
            [
                &|v| flatten_quad(q, tol, |p| v.push(p)),
                &|v| lq(q).for_each_flattened(tol, &mut |s| v.push(to(s))),
                &|v| uniform::quad(q.p0, q.p1, q.p2, tol, |p| v.push(p)),
                &|v| uniform::quad(q.p0, q.p1, q.p2, tol, |p| v.push(p)),
            ],
        );
    }
    (worst[0], worst[1], worst[2], worst[3])
}

fn bench(cr: &mut Criterion) {
    let c = corpus();
    for tol in [0.25, 0.05] {
        let mut g = cr.benchmark_group(format!("flatten/tol{tol}"));
        g.bench_function("casteljau", |b| b.iter(|| ours(&c, tol)));
        g.bench_function("casteljau-uniform", |b| b.iter(|| ours_uniform(&c, tol)));
        g.bench_function("lyon", |b| b.iter(|| lyon(&c, tol)));
        g.finish();
    }
}

fn summary() {
    let c = corpus();
    println!(
        "\nflattening summary: {} quadratics, {} cubics",
        c.quads.len(),
        c.cubics.len()
    );
    println!(
        "{:>6} {:>9} | {:>9} {:>9} {:>6} | {:>10} {:>10} {:>6} | {:>8} {:>8}",
        "tol",
        "ours",
        "segs ours",
        "segs lyon",
        "ratio",
        "time ours",
        "time lyon",
        "ratio",
        "err ours",
        "err lyon"
    );
    for tol in [0.25, 0.05] {
        let sl = lyon(&c, tol);
        let (eo, el, eu, ef) = max_errors(&c, tol);
        type Flattener = fn(&Corpus, f64) -> usize;
        let methods: [(&str, Flattener, f64); 3] = [
            ("adaptive", ours, eo),
            ("uniform", ours_uniform, eu),
            ("fewer", ours_fewer, ef),
        ];
        for (name, f, e) in methods {
            let so = f(&c, tol);
            // Each against lyon in the same rounds.
            let r = times_side_by_side(
                &mut [
                    &mut || {
                        std::hint::black_box(f(&c, tol));
                    },
                    &mut || {
                        std::hint::black_box(lyon(&c, tol));
                    },
                ],
                5,
                11,
            );
            let (to, tl) = (r[0], r[1]);
            println!(
                "{tol:>6} {name:>9} | {so:>9} {sl:>9} {:>6.3} | {:>10} {:>10} {:>6.2} | {e:>8.4} {el:>8.4}",
                so as f64 / sl as f64,
                fmt(to),
                fmt(tl),
                to.as_secs_f64() / tl.as_secs_f64()
            );
        }
    }
}

criterion_group!(benches, bench);

fn main() {
    run(benches, summary);
}
