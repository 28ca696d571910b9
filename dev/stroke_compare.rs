//! The two stroker crates the drawing-API issue names, measured on the same inputs before one
//! is chosen: kurbo's `stroke` and tiny-skia-path's (a port of Skia's). For each input and
//! width: the outline's segment count, the time to stroke (best of 20), and its error against
//! the true stroke region of the input curve, pixels:
//!
//! - `out`: the largest distance by which a point of the outline lies outside the region, i.e.
//!   `max(d(p, C) − w/2)` over the outline flattened within 10⁻⁴ px, `C` the input curve
//!   flattened within 10⁻⁵ px (round joins and caps, so the region is every point within `w/2`
//!   of `C`);
//! - `in`: the largest distance from a point of the region's boundary (the curve's two offset
//!   points at each of its samples, where no other part of the curve is nearer) to the outline.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin stroke_compare` (`KURBO_TOL=T`
//! sets kurbo's tolerance, 0.01 px by default; `SKIA_SCALE=S` tiny-skia's resolution scale, 1 by
//! default, which divides its tolerance).

use kurbo::{BezPath, PathEl, Point, Shape};
use std::time::Instant;

/// Point–segment distance.
fn dist(p: Point, a: Point, b: Point) -> f64 {
    let (ab, ap) = (b - a, p - a);
    let l2 = ab.hypot2();
    let t = if l2 > 0.0 {
        (ap.dot(ab) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (a + ab * t - p).hypot()
}

/// Segments in cells of `cell` px, for nearest-distance queries up to about that far.
struct Grid {
    cell: f64,
    cells: std::collections::HashMap<(i64, i64), Vec<(Point, Point)>>,
}

impl Grid {
    fn new(segs: &[(Point, Point)], cell: f64) -> Grid {
        let mut cells: std::collections::HashMap<_, Vec<_>> = Default::default();
        for &(a, b) in segs {
            let (x0, x1) = (
                (a.x.min(b.x) / cell).floor() as i64,
                (a.x.max(b.x) / cell).floor() as i64,
            );
            let (y0, y1) = (
                (a.y.min(b.y) / cell).floor() as i64,
                (a.y.max(b.y) / cell).floor() as i64,
            );
            for x in x0..=x1 {
                for y in y0..=y1 {
                    cells.entry((x, y)).or_default().push((a, b));
                }
            }
        }
        Grid { cell, cells }
    }
    /// The distance from `p` to the nearest segment, when one is within `cell` (else `cell`).
    fn nearest(&self, p: Point) -> f64 {
        let (cx, cy) = (
            (p.x / self.cell).floor() as i64,
            (p.y / self.cell).floor() as i64,
        );
        let mut best = self.cell;
        for x in cx - 1..=cx + 1 {
            for y in cy - 1..=cy + 1 {
                for &(a, b) in self.cells.get(&(x, y)).map(|v| &v[..]).unwrap_or(&[]) {
                    best = best.min(dist(p, a, b));
                }
            }
        }
        best
    }
}

/// The path flattened within `tol`, as segments (open subpaths closed, as a fill closes them).
fn segments(path: &BezPath, tol: f64) -> Vec<(Point, Point)> {
    let (mut out, mut start, mut cur) = (Vec::new(), Point::ZERO, Point::ZERO);
    kurbo::flatten(path.iter(), tol, |el| match el {
        PathEl::MoveTo(p) => {
            if cur != start {
                out.push((cur, start));
            }
            (start, cur) = (p, p);
        }
        PathEl::LineTo(p) => {
            out.push((cur, p));
            cur = p;
        }
        PathEl::ClosePath => {
            out.push((cur, start));
            cur = start;
        }
        _ => {}
    });
    if cur != start {
        out.push((cur, start));
    }
    out
}

fn errors(input: &BezPath, outline: &BezPath, w: f64) -> (f64, f64) {
    let centre = segments(input, 1e-5);
    let cgrid = Grid::new(&centre, w);
    let outer = segments(outline, 1e-4);
    let ogrid = Grid::new(&outer, w);
    let mut out = 0.0f64;
    for &(a, b) in &outer {
        for k in 0..4 {
            let p = a.lerp(b, k as f64 / 4.0);
            out = out.max(cgrid.nearest(p) - w / 2.0);
        }
    }
    let mut inside = 0.0f64;
    for &(a, b) in centre.iter().step_by(7) {
        let d = b - a;
        if d.hypot() == 0.0 {
            continue;
        }
        let n = kurbo::Vec2::new(-d.y, d.x) / d.hypot() * (w / 2.0);
        let m = a.midpoint(b);
        for q in [m + n, m - n] {
            if cgrid.nearest(q) >= w / 2.0 - 1e-7 {
                inside = inside.max(ogrid.nearest(q));
            }
        }
    }
    (out, inside)
}

fn count(path: &BezPath) -> usize {
    path.elements()
        .iter()
        .filter(|e| !matches!(e, PathEl::MoveTo(_) | PathEl::ClosePath))
        .count()
}

fn to_skia(p: &BezPath) -> tiny_skia::Path {
    let mut b = tiny_skia::PathBuilder::new();
    for el in p.elements() {
        let f = |p: Point| (p.x as f32, p.y as f32);
        match *el {
            PathEl::MoveTo(p) => b.move_to(f(p).0, f(p).1),
            PathEl::LineTo(p) => b.line_to(f(p).0, f(p).1),
            PathEl::QuadTo(c, p) => b.quad_to(f(c).0, f(c).1, f(p).0, f(p).1),
            PathEl::CurveTo(c1, c2, p) => {
                b.cubic_to(f(c1).0, f(c1).1, f(c2).0, f(c2).1, f(p).0, f(p).1)
            }
            PathEl::ClosePath => b.close(),
        }
    }
    b.finish().expect("a path")
}

fn from_skia(p: &tiny_skia::Path) -> BezPath {
    let mut b = BezPath::new();
    let pt = |p: tiny_skia::Point| Point::new(p.x as f64, p.y as f64);
    for s in p.segments() {
        match s {
            tiny_skia::PathSegment::MoveTo(p) => b.move_to(pt(p)),
            tiny_skia::PathSegment::LineTo(p) => b.line_to(pt(p)),
            tiny_skia::PathSegment::QuadTo(c, p) => b.quad_to(pt(c), pt(p)),
            tiny_skia::PathSegment::CubicTo(c1, c2, p) => b.curve_to(pt(c1), pt(c2), pt(p)),
            tiny_skia::PathSegment::Close => b.close_path(),
        }
    }
    b
}

fn best_of<T>(n: usize, mut f: impl FnMut() -> T) -> (T, f64) {
    let mut best = f64::INFINITY;
    let mut last = f();
    for _ in 0..n {
        let t = Instant::now();
        last = f();
        best = best.min(t.elapsed().as_secs_f64());
    }
    (last, best)
}

/// casteljau's path of a kurbo path, and back.
fn to_ours(p: &BezPath) -> casteljau::path::Path {
    use casteljau::path::PathEl as E;
    let q = |p: Point| casteljau::geom::Point::new(p.x, p.y);
    let els = p
        .elements()
        .iter()
        .map(|e| match *e {
            PathEl::MoveTo(a) => E::MoveTo(q(a)),
            PathEl::LineTo(a) => E::LineTo(q(a)),
            PathEl::QuadTo(a, b) => E::QuadTo(q(a), q(b)),
            PathEl::CurveTo(a, b, c) => E::CubicTo(q(a), q(b), q(c)),
            PathEl::ClosePath => E::Close,
        })
        .collect();
    casteljau::path::Path::from_elements(els).unwrap()
}

fn from_ours(p: &casteljau::path::Path) -> BezPath {
    use casteljau::path::PathEl as E;
    let k = |p: casteljau::geom::Point| Point::new(p.x, p.y);
    let mut b = BezPath::new();
    for e in p.elements() {
        match *e {
            E::MoveTo(a) => b.move_to(k(a)),
            E::LineTo(a) => b.line_to(k(a)),
            E::QuadTo(a, c) => b.quad_to(k(a), k(c)),
            E::CubicTo(a, c, d) => b.curve_to(k(a), k(c), k(d)),
            E::Close => b.close_path(),
        }
    }
    b
}

fn main() {
    // Inputs in pixels: a circle of radius 400, 200 random cubics (the paths bench's kind), a
    // 1,000-segment random polyline, and a cubic whose curvature radius drops under w/2.
    let mut next = {
        let mut s = 0x2545_F491_4F6C_DD1Du64;
        move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    };
    let circle = kurbo::Circle::new((512.0, 512.0), 400.0).to_path(1e-9);
    let mut cubics = BezPath::new();
    let mut r = || {
        Point::new(
            1024.0 * (0.05 + 0.9 * next()),
            1024.0 * (0.05 + 0.9 * next()),
        )
    };
    cubics.move_to(r());
    for _ in 0..200 {
        cubics.curve_to(r(), r(), r());
    }
    let mut poly = BezPath::new();
    poly.move_to(r());
    for _ in 0..1000 {
        poly.line_to(r());
    }
    let mut tight = BezPath::new();
    tight.move_to((100.0, 500.0));
    tight.curve_to((900.0, 100.0), (100.0, 100.0), (900.0, 500.0));
    // The error search looks at the segments near each point: wide strokes of long crossing
    // inputs would take minutes, so those run at 3 px only.
    let cases: [(&str, &BezPath, &[f64]); 4] = [
        ("circle r=400", &circle, &[3.0, 40.0]),
        ("200 random cubics", &cubics, &[3.0]),
        ("1,000-segment polyline", &poly, &[3.0]),
        ("cubic with a tight turn", &tight, &[3.0, 40.0, 200.0]),
    ];
    let tol: f64 = std::env::var("KURBO_TOL")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.01);
    let scale: f32 = std::env::var("SKIA_SCALE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1.0);
    println!("kurbo's tolerance {tol} px; tiny-skia's resolution scale {scale}");
    println!(
        "{:<26} {:>5} | {:>8} {:>9} {:>8} {:>8} | {:>8} {:>9} {:>8} {:>8} | {:>8} {:>9} {:>8} {:>8}",
        "input", "w", "kurbo n", "time", "out", "in", "skia n", "time", "out", "in", "ours n", "time", "out", "in"
    );
    for (name, input, widths) in cases {
        for &w in widths {
            let style = kurbo::Stroke::new(w)
                .with_join(kurbo::Join::Round)
                .with_caps(kurbo::Cap::Round);
            let opts = kurbo::StrokeOpts::default();
            // kurbo's tolerance is the outline's; 0.01 px is the bound (`KURBO_TOL`).
            let (k, kt) = best_of(20, || kurbo::stroke(input.iter(), &style, &opts, tol));
            let ts = tiny_skia::Stroke {
                width: w as f32,
                line_cap: tiny_skia::LineCap::Round,
                line_join: tiny_skia::LineJoin::Round,
                ..Default::default()
            };
            let sp = to_skia(input);
            let (s, st) = best_of(20, || sp.stroke(&ts, scale).expect("a stroke"));
            let s = from_skia(&s);
            // casteljau's stroker at its default (0.005 px at resolution scale 1).
            let ours_in = to_ours(input);
            let stroke = casteljau::stroke::Stroke {
                width: w,
                line_cap: casteljau::stroke::LineCap::Round,
                line_join: casteljau::stroke::LineJoin::Round,
                ..Default::default()
            };
            let (o, ot) = best_of(20, || ours_in.stroke(&stroke, 1.0).unwrap());
            let o = from_ours(&o);
            let (ko, ki) = errors(input, &k, w);
            let (so, si) = errors(input, &s, w);
            let (oo, oi) = errors(input, &o, w);
            println!(
                "{name:<26} {w:>5} | {:>8} {:>7.0}µs {ko:>8.4} {ki:>8.4} | {:>8} {:>7.0}µs {so:>8.4} {si:>8.4} | {:>8} {:>7.0}µs {oo:>8.4} {oi:>8.4}",
                count(&k),
                kt * 1e6,
                count(&s),
                st * 1e6,
                count(&o),
                ot * 1e6
            );
        }
    }
}
