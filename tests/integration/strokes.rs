//! Strokes against an independent exact computation of the stroke region.
//!
//! The region of a polyline stroked with butt, square or round caps and miter, miter-clip,
//! bevel or round joins is, by SVG's definition, a union of convex pieces: a rectangle per
//! segment, the join's triangle, quadrilateral, pentagon or disc sector on the outside of each
//! corner, and the cap's half square or half disc past each end. The oracle here holds each
//! piece as half-planes and at most one disc, written from that definition (not from the
//! stroker's construction), and integrates the length of the union's cross-section along
//! each pixel column by adaptive Simpson quadrature, cut at every vertex and disc edge, to
//! 10⁻⁷ px² a pixel. A circle stroked is an annulus, held as the difference of two discs.
//!
//! Bounds, in 1/255 of coverage:
//! - polygonal joins and caps: 1 (the outline is the exact polygon: only the rounding);
//! - round joins and caps, and curves: 3 (cubic arcs within 1/4 of the stroke tolerance,
//!   flattened at the fill tolerance of 0.005 px, with the ribbon within 0.005 px).

use casteljau::geom::{Affine, Point, Vec2};
use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};
use casteljau::{Color, FillRule, Paint, Path, PathBuilder, Pixmap};
use proptest::prelude::*;

/// One convex piece: `a·p ≤ c` for each half-plane `(a, c)`, and inside the disc if any.
#[derive(Clone, Debug)]
struct Piece {
    planes: Vec<(Vec2, f64)>,
    disc: Option<(Point, f64)>,
}

/// The oracle's region: convex pieces and annuli `(centre, inner, outer)`, in path units,
/// seen through a transform to pixels.
#[derive(Clone, Debug, Default)]
struct Region {
    pieces: Vec<Piece>,
    annuli: Vec<(Point, f64, f64)>,
}

fn hp(a: Vec2, p: Point) -> (Vec2, f64) {
    // a·x ≤ a·p
    (a, a.x * p.x + a.y * p.y)
}

/// The convex polygon `pts` (either orientation) as half-planes.
fn polygon(pts: &[Point]) -> Piece {
    let mut area = 0.0;
    for i in 0..pts.len() {
        let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
        area += p.x * q.y - q.x * p.y;
    }
    if area.abs() < 1e-12 {
        // Nothing: a half-plane no point is in.
        return Piece {
            planes: vec![(Vec2::new(0.0, 0.0), -1.0)],
            disc: None,
        };
    }
    let s = area.signum();
    let planes = (0..pts.len())
        .map(|i| {
            let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
            let e = q - p;
            // Outward normal of a counter-clockwise (positive area) polygon: (e.y, −e.x).
            hp(Vec2::new(e.y, -e.x) * s, p)
        })
        .collect();
    Piece { planes, disc: None }
}

/// The interval of `t` with `u0 + t·v` inside the piece.
fn interval(pc: &Piece, u0: Point, v: Vec2) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for &(a, c) in &pc.planes {
        // a·u0 + t a·v ≤ c
        let av = a.dot(v);
        let rest = c - (a.x * u0.x + a.y * u0.y);
        if av.abs() < 1e-300 {
            if rest < 0.0 {
                return None;
            }
        } else if av > 0.0 {
            hi = hi.min(rest / av);
        } else {
            lo = lo.max(rest / av);
        }
    }
    if let Some((c, r)) = pc.disc {
        let (a, b) = disc_interval(c, r, u0, v)?;
        lo = lo.max(a);
        hi = hi.min(b);
    }
    (lo < hi).then_some((lo, hi))
}

fn disc_interval(c: Point, r: f64, u0: Point, v: Vec2) -> Option<(f64, f64)> {
    // |u0 − c + t v|² ≤ r²
    let w = u0 - c;
    let (a, b, cc) = (v.dot(v), 2.0 * w.dot(v), w.dot(w) - r * r);
    let disc = b * b - 4.0 * a * cc;
    if disc <= 0.0 {
        return None;
    }
    let s = disc.sqrt();
    Some(((-b - s) / (2.0 * a), (-b + s) / (2.0 * a)))
}

impl Region {
    /// The union's cross-section along the device column `x`, as disjoint intervals of `y`.
    fn column(&self, inv: &Affine, x: f64, out: &mut Vec<(f64, f64)>) {
        out.clear();
        // Device (x, y) ↦ user u0 + y·v.
        let u0 = *inv * Point::new(x, 0.0);
        let v = inv.apply_vec(Vec2::new(0.0, 1.0));
        for pc in &self.pieces {
            if let Some(i) = interval(pc, u0, v) {
                out.push(i);
            }
        }
        for &(c, r0, r1) in &self.annuli {
            if let Some((a, b)) = disc_interval(c, r1, u0, v) {
                match disc_interval(c, r0, u0, v) {
                    Some((p, q)) if r0 > 0.0 => {
                        if p > a {
                            out.push((a, p));
                        }
                        if b > q {
                            out.push((q, b));
                        }
                    }
                    _ => out.push((a, b)),
                }
            }
        }
        out.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut merged: Vec<(f64, f64)> = Vec::with_capacity(out.len());
        for &(a, b) in out.iter() {
            match merged.last_mut() {
                Some(l) if a <= l.1 => l.1 = l.1.max(b),
                _ => merged.push((a, b)),
            }
        }
        *out = merged;
    }

    /// Lengths of the cross-section at `x` within each row `0..h`.
    fn lengths(&self, inv: &Affine, x: f64, h: usize, buf: &mut Vec<(f64, f64)>) -> Vec<f64> {
        self.column(inv, x, buf);
        let mut l = vec![0.0; h];
        for &(a, b) in buf.iter() {
            let (a, b) = (a.max(0.0), b.min(h as f64));
            if a >= b {
                continue;
            }
            let (j0, j1) = (a.floor() as usize, (b.ceil() as usize).min(h));
            for (j, lj) in l.iter_mut().enumerate().take(j1).skip(j0) {
                let (y0, y1) = (a.max(j as f64), b.min(j as f64 + 1.0));
                if y1 > y0 {
                    *lj += y1 - y0;
                }
            }
        }
        l
    }

    /// Exact coverage of every pixel of a `w × h` image, the region mapped to pixels by `t`.
    fn coverage(&self, t: &Affine, w: usize, h: usize) -> Vec<f64> {
        let inv = t.inverse().unwrap();
        // Breaks: the device x of every vertex and every disc's left and right edges.
        let mut breaks: Vec<f64> = Vec::new();
        let mut pts: Vec<Point> = Vec::new();
        for pc in &self.pieces {
            vertices(pc, &mut pts);
            if let Some((c, r)) = pc.disc {
                ellipse_x(t, c, r, &mut breaks);
            }
        }
        for &(c, r0, r1) in &self.annuli {
            ellipse_x(t, c, r0, &mut breaks);
            ellipse_x(t, c, r1, &mut breaks);
        }
        breaks.extend(pts.iter().map(|&p| (*t * p).x));
        let mut cov = vec![0.0; w * h];
        let mut buf = Vec::new();
        for i in 0..w {
            let (x0, x1) = (i as f64, i as f64 + 1.0);
            let mut cuts: Vec<f64> = breaks
                .iter()
                .copied()
                .filter(|&b| b > x0 && b < x1)
                .collect();
            cuts.push(x0);
            cuts.push(x1);
            cuts.sort_by(f64::total_cmp);
            for c in cuts.windows(2) {
                let (a, b) = (c[0], c[1]);
                if b - a < 1e-12 {
                    continue;
                }
                let fa = self.lengths(&inv, a, h, &mut buf);
                let fb = self.lengths(&inv, b, h, &mut buf);
                let fm = self.lengths(&inv, 0.5 * (a + b), h, &mut buf);
                let area = self.simpson(&inv, h, (a, b), (&fa, &fm, &fb), 0, &mut buf);
                for j in 0..h {
                    cov[j * w + i] += area[j];
                }
            }
        }
        cov
    }

    #[allow(clippy::too_many_arguments)]
    fn simpson(
        &self,
        inv: &Affine,
        h: usize,
        (a, b): (f64, f64),
        (fa, fm, fb): (&[f64], &[f64], &[f64]),
        depth: u32,
        buf: &mut Vec<(f64, f64)>,
    ) -> Vec<f64> {
        let m = 0.5 * (a + b);
        let (l, r) = (0.5 * (a + m), 0.5 * (m + b));
        let fl = self.lengths(inv, l, h, buf);
        let fr = self.lengths(inv, r, h, buf);
        let whole: Vec<f64> = (0..h)
            .map(|j| (b - a) / 6.0 * (fa[j] + 4.0 * fm[j] + fb[j]))
            .collect();
        let halves: Vec<f64> = (0..h)
            .map(|j| {
                (m - a) / 6.0 * (fa[j] + 4.0 * fl[j] + fm[j])
                    + (b - m) / 6.0 * (fm[j] + 4.0 * fr[j] + fb[j])
            })
            .collect();
        let err = (0..h)
            .map(|j| (whole[j] - halves[j]).abs())
            .fold(0.0, f64::max);
        if err < 1e-7 * (b - a).max(1e-3) || depth > 40 || b - a < 1e-9 {
            return (0..h)
                .map(|j| halves[j] + (halves[j] - whole[j]) / 15.0)
                .collect();
        }
        let mut left = self.simpson(inv, h, (a, m), (fa, &fl, fm), depth + 1, buf);
        let right = self.simpson(inv, h, (m, b), (fm, &fr, fb), depth + 1, buf);
        for j in 0..h {
            left[j] += right[j];
        }
        left
    }
}

/// A convex piece's vertices (pairwise crossings of its boundary lines that satisfy all).
fn vertices(pc: &Piece, out: &mut Vec<Point>) {
    for (i, &(a, c)) in pc.planes.iter().enumerate() {
        for &(b, d) in &pc.planes[i + 1..] {
            let det = a.x * b.y - a.y * b.x;
            if det.abs() < 1e-12 {
                continue;
            }
            let p = Point::new((c * b.y - a.y * d) / det, (a.x * d - c * b.x) / det);
            if pc
                .planes
                .iter()
                .all(|&(e, f)| e.x * p.x + e.y * p.y <= f + 1e-9)
            {
                out.push(p);
            }
        }
    }
    // Where the disc meets each boundary line.
    if let Some((c, r)) = pc.disc {
        for &(a, k) in &pc.planes {
            let len = a.length();
            let (n, dist) = (a / len, (k - (a.x * c.x + a.y * c.y)) / len);
            if dist.abs() < r {
                let half = (r * r - dist * dist).sqrt();
                let foot = c + n * dist;
                let along = Vec2::new(-n.y, n.x) * half;
                out.push(foot + along);
                out.push(foot - along);
            }
        }
    }
}

/// The left and right extremes of the ellipse a circle becomes under `t`.
fn ellipse_x(t: &Affine, c: Point, r: f64, out: &mut Vec<f64>) {
    let [a, _, cc, ..] = t.coeffs();
    let half = r * (a * a + cc * cc).sqrt();
    let x = (*t * c).x;
    out.push(x - half);
    out.push(x + half);
}

/// The SVG stroke region of a polyline.
fn polyline_region(pts: &[Point], closed: bool, s: &Stroke) -> Region {
    let h = s.width / 2.0;
    let mut r = Region::default();
    let n = pts.len();
    let seg_count = if closed { n } else { n - 1 };
    let seg = |i: usize| (pts[i], pts[(i + 1) % n]);
    let dir = |i: usize| {
        let (p, q) = seg(i);
        (q - p).normalize().unwrap()
    };
    for i in 0..seg_count {
        let (p, q) = seg(i);
        let d = dir(i);
        let nrm = Vec2::new(-d.y, d.x);
        r.pieces.push(Piece {
            planes: vec![
                hp(-d, p),
                hp(d, q),
                hp(nrm, p + nrm * h),
                hp(-nrm, p - nrm * h),
            ],
            disc: None,
        });
    }
    let joins: Vec<usize> = if closed {
        (0..n).collect()
    } else {
        (1..n - 1).collect()
    };
    for v in joins {
        let (d0, d1) = (dir((v + seg_count - 1) % seg_count), dir(v % seg_count));
        let p = pts[v];
        let cross = d0.x * d1.y - d0.y * d1.x;
        if cross.abs() < 1e-12 && d0.dot(d1) > 0.0 {
            continue;
        }
        let sgn = if cross > 0.0 { -1.0 } else { 1.0 };
        let (u0, u1) = (Vec2::new(-d0.y, d0.x) * sgn, Vec2::new(-d1.y, d1.x) * sgn);
        let (o0, o1) = (p + u0 * h, p + u1 * h);
        // The wedge past both segments' ends at the corner.
        let wedge = vec![hp(-d0, p), hp(d1, p)];
        match s.line_join {
            LineJoin::Bevel => r.pieces.push(polygon(&[p, o0, o1])),
            LineJoin::Round => r.pieces.push(Piece {
                planes: wedge,
                disc: Some((p, h)),
            }),
            LineJoin::Miter | LineJoin::MiterClip => {
                // The miter: where the outer edges' lines meet.
                let m = (u0 + u1).normalize().unwrap_or(d0);
                let cos_half = ((1.0 + d0.dot(d1)) / 2.0).sqrt();
                if cos_half * s.miter_limit >= 1.0 {
                    r.pieces.push(polygon(&[p, o0, p + m * (h / cos_half), o1]));
                } else if s.line_join == LineJoin::Miter {
                    r.pieces.push(polygon(&[p, o0, o1]));
                } else {
                    // The wedge between the outer edges' lines, cut at limit·h on the bisector.
                    let mut planes = wedge;
                    planes.push(hp(m, p + m * (s.miter_limit * h)));
                    planes.push(hp(u0, o0));
                    planes.push(hp(u1, o1));
                    r.pieces.push(Piece { planes, disc: None });
                }
            }
        }
    }
    if !closed {
        for (p, e) in [(pts[0], -dir(0)), (pts[n - 1], dir(n - 2))] {
            let nrm = Vec2::new(-e.y, e.x);
            match s.line_cap {
                LineCap::Butt => {}
                LineCap::Square => r.pieces.push(Piece {
                    planes: vec![
                        hp(-e, p),
                        hp(e, p + e * h),
                        hp(nrm, p + nrm * h),
                        hp(-nrm, p - nrm * h),
                    ],
                    disc: None,
                }),
                LineCap::Round => r.pieces.push(Piece {
                    planes: vec![hp(-e, p)],
                    disc: Some((p, h)),
                }),
            }
        }
    }
    r
}

fn polyline_path(pts: &[Point], closed: bool) -> Path {
    let mut b = PathBuilder::new();
    b.move_to(pts[0].x, pts[0].y);
    for p in &pts[1..] {
        b.line_to(p.x, p.y);
    }
    if closed {
        b.close();
    }
    b.finish().unwrap()
}

/// Our stroke's coverage: black on transparent, alpha.
fn ours(path: &Path, s: &Stroke, t: &Affine, w: u32, h: u32) -> Vec<u8> {
    let mut p = Pixmap::new(w, h).unwrap();
    p.stroke_path(path, &Paint::solid(Color::BLACK), s, t, None)
        .unwrap();
    p.data().chunks_exact(4).map(|px| px[3]).collect()
}

/// The largest difference from the oracle, in 1/255, and where.
fn worst(ours: &[u8], exact: &[f64], w: usize) -> (f64, usize, usize) {
    let mut m = (0.0, 0, 0);
    for (i, (&a, &e)) in ours.iter().zip(exact).enumerate() {
        let d = (a as f64 - e * 255.0).abs();
        if d > m.0 {
            m = (d, i % w, i / w);
        }
    }
    m
}

const W: u32 = 72;

fn polylines() -> Vec<(Vec<Point>, bool)> {
    let p = |x: f64, y: f64| Point::new(x, y);
    vec![
        // Sharp, right and shallow turns both ways.
        (
            vec![
                p(8.3, 60.0),
                p(20.0, 12.5),
                p(30.0, 58.0),
                p(45.7, 40.2),
                p(63.0, 44.0),
            ],
            false,
        ),
        // A reversal (180°) and a near-reversal.
        (vec![p(10.0, 20.0), p(50.0, 20.0), p(20.0, 20.0)], false),
        (vec![p(12.0, 30.0), p(58.0, 34.0), p(14.0, 40.0)], false),
        // A closed polygon: joins at every corner, the start's too.
        (
            vec![p(15.0, 15.0), p(55.0, 22.0), p(40.5, 58.25), p(20.0, 45.0)],
            true,
        ),
    ]
}

fn styles(width: f64) -> Vec<Stroke> {
    let mut v = Vec::new();
    for cap in [LineCap::Butt, LineCap::Square, LineCap::Round] {
        for join in [
            LineJoin::Miter,
            LineJoin::MiterClip,
            LineJoin::Bevel,
            LineJoin::Round,
        ] {
            v.push(Stroke {
                width,
                line_cap: cap,
                line_join: join,
                miter_limit: 2.5,
                dash: None,
            });
        }
    }
    v
}

fn bound(s: &Stroke) -> f64 {
    if s.line_cap == LineCap::Round || s.line_join == LineJoin::Round {
        3.0
    } else {
        1.0
    }
}

#[test]
fn polylines_with_every_join_and_cap_match_the_exact_region() {
    let mut report = Vec::new();
    for (pts, closed) in polylines() {
        let path = polyline_path(&pts, closed);
        for width in [1.3, 7.0] {
            for s in styles(width) {
                let exact = polyline_region(&pts, closed, &s).coverage(
                    &Affine::IDENTITY,
                    W as usize,
                    W as usize,
                );
                let got = ours(&path, &s, &Affine::IDENTITY, W, W);
                let (d, x, y) = worst(&got, &exact, W as usize);
                report.push((bound(&s), d));
                assert!(
                    d <= bound(&s),
                    "{pts:?} closed {closed}, {s:?}: {d:.2}/255 off at ({x}, {y})"
                );
            }
        }
    }
    for b in [1.0, 3.0] {
        let max = report
            .iter()
            .filter(|r| r.0 == b)
            .map(|r| r.1)
            .fold(0.0, f64::max);
        eprintln!("polylines, bound {b}: worst {max:.3}/255");
    }
}

#[test]
fn an_uneven_scale_gives_an_elliptical_pen() {
    // Stroked in path units, then stretched 3 × 1 and turned: the pen becomes an ellipse.
    let (pts, closed) = polylines().remove(0);
    let pts: Vec<Point> = pts
        .iter()
        .map(|p| Point::new(p.x / 3.0, p.y / 2.0))
        .collect();
    let path = polyline_path(&pts, closed);
    let t = Affine::translate(4.0, 6.0) * Affine::rotate(0.1) * Affine::scale(3.0, 1.0);
    for s in styles(4.0) {
        let exact = polyline_region(&pts, closed, &s).coverage(&t, W as usize, W as usize);
        let got = ours(&path, &s, &t, W, W);
        let (d, x, y) = worst(&got, &exact, W as usize);
        assert!(d <= bound(&s), "{s:?}: {d:.2}/255 off at ({x}, {y})");
    }
}

/// A circle of radius `r` as 16 cubic arcs (each off the circle by under 10⁻⁷ of `r`).
fn circle(c: Point, r: f64) -> Path {
    let n = 16;
    let step = std::f64::consts::TAU / n as f64;
    let k = 4.0 / 3.0 * (step / 4.0).tan() * r;
    let at = |a: f64| {
        (
            c + Vec2::new(a.cos(), a.sin()) * r,
            Vec2::new(-a.sin(), a.cos()),
        )
    };
    let mut b = PathBuilder::new();
    b.move_to(c.x + r, c.y);
    for i in 0..n {
        let (p, t) = at(step * i as f64);
        let (q, u) = at(step * (i + 1) as f64);
        let (c1, c2) = (p + t * k, q - u * k);
        b.cubic_to(c1.x, c1.y, c2.x, c2.y, q.x, q.y);
    }
    b.close();
    b.finish().unwrap()
}

/// Stroke a circle of radius `r` `width` wide and check it against its annulus (a disc where
/// `r` is under half the width), within 3/255.
fn check_circle_stroke(r: f64, width: f64) {
    let c = Point::new(36.2, 35.7);
    let s = Stroke {
        width,
        ..Stroke::default()
    };
    let got = ours(&circle(c, r), &s, &Affine::IDENTITY, W, W);
    let region = Region {
        pieces: vec![],
        annuli: vec![(c, (r - width / 2.0).max(0.0), r + width / 2.0)],
    };
    let exact = region.coverage(&Affine::IDENTITY, W as usize, W as usize);
    let (d, x, y) = worst(&got, &exact, W as usize);
    eprintln!("circle r {r} width {width}: worst {d:.3}/255");
    assert!(
        d <= 3.0,
        "r {r}, width {width}: {d:.2}/255 off at ({x}, {y})"
    );
}

#[test]
fn circles_stroke_to_annuli_and_tight_ones_to_discs() {
    // Radius 30 at widths 2 and 12; radius 4 at width 20, where the radius of curvature is
    // under half the width and the stroke is a disc of radius 14.
    for (r, width) in [(30.0, 2.0), (30.0, 12.0), (4.0, 20.0), (11.3, 23.0)] {
        check_circle_stroke(r, width);
    }
}

/// A rounded rectangle `x0 y0 x1 y1` with corners of radius `r` (each a quarter circle as 4
/// cubic arcs, off the circle by under 10⁻⁸ of `r`), going clockwise on screen (y down), and
/// its SVG stroke region at half-width `h ≥ r`, as the union of its normal segments: a rectangle
/// across each side, and at each corner of centre `c` the sector of radius `r + h` on the
/// corner's side of `c` with, where `r < h`, the opposite sector of radius `h − r` (the
/// normals pass through `c` and on).
fn rounded_rect(x0: f64, y0: f64, x1: f64, y1: f64, r: f64, h: f64) -> (Path, Region) {
    let p = Point::new;
    // Corners: centre, and the quarter turn's start direction (clockwise on screen).
    let corners = [
        (p(x1 - r, y0 + r), -std::f64::consts::FRAC_PI_2),
        (p(x1 - r, y1 - r), 0.0),
        (p(x0 + r, y1 - r), std::f64::consts::FRAC_PI_2),
        (p(x0 + r, y0 + r), std::f64::consts::PI),
    ];
    let n = 4;
    let step = std::f64::consts::FRAC_PI_2 / n as f64;
    let k = 4.0 / 3.0 * (step / 4.0).tan() * r;
    let dir = |a: f64| Vec2::new(a.cos(), a.sin());
    let mut b = PathBuilder::new();
    b.move_to(x0 + r, y0);
    let mut region = Region::default();
    for (i, &(c, a0)) in corners.iter().enumerate() {
        let start = c + dir(a0) * r;
        b.line_to(start.x, start.y);
        for j in 0..n {
            let (a, e) = (a0 + step * j as f64, a0 + step * (j + 1) as f64);
            let (q0, q1) = (c + dir(a) * r, c + dir(e) * r);
            let (c1, c2) = (
                q0 + dir(a + std::f64::consts::FRAC_PI_2) * k,
                q1 - dir(e + std::f64::consts::FRAC_PI_2) * k,
            );
            b.cubic_to(c1.x, c1.y, c2.x, c2.y, q1.x, q1.y);
        }
        // The side from this corner's end to the next corner's start.
        let end = c + dir(a0 + std::f64::consts::FRAC_PI_2) * r;
        let (nc, na) = corners[(i + 1) % 4];
        let next = nc + dir(na) * r;
        let u = dir(a0 + std::f64::consts::FRAC_PI_2) * h;
        region
            .pieces
            .push(polygon(&[end + u, next + u, next - u, end - u]));
        // The corner's sectors: between the directions a0 and a0 + π/2 from c.
        let (u0, u1) = (dir(a0), dir(a0 + std::f64::consts::FRAC_PI_2));
        let wedge = |s: f64| {
            vec![
                hp(Vec2::new(-u0.y, u0.x) * -s, c),
                hp(Vec2::new(u1.y, -u1.x) * -s, c),
            ]
        };
        region.pieces.push(Piece {
            planes: wedge(1.0),
            disc: Some((c, r + h)),
        });
        if r < h {
            region.pieces.push(Piece {
                planes: wedge(-1.0),
                disc: Some((c, h - r)),
            });
        }
    }
    b.close();
    (b.finish().unwrap(), region)
}

#[test]
fn rounded_rectangles_with_corners_tighter_than_the_pen_match_the_exact_region() {
    // The icon case (a corner radius under half the width: every corner's normals cross at its
    // centre and go on past it), at radii from a tenth of the pen to 10⁻⁹ either side of half
    // the width, under the identity and a turned, stretched transform.
    let turned = Affine([1.1, 0.4, -0.3, 0.9, 8.0, -6.0]);
    for (r, width) in [
        (3.56, 18.75),
        (1.0, 20.0),
        (5.0, 10.0 - 2e-9),
        (5.0, 10.0 + 2e-9),
        (5.0, 10.0),
    ] {
        for t in [Affine::IDENTITY, turned] {
            let s = Stroke {
                width,
                ..Stroke::default()
            };
            let (path, region) = rounded_rect(20.3, 21.1, 52.7, 47.4, r, width / 2.0);
            let got = ours(&path, &s, &t, W, W);
            let exact = region.coverage(&t, W as usize, W as usize);
            let (d, x, y) = worst(&got, &exact, W as usize);
            eprintln!("rounded rectangle r {r} width {width}: worst {d:.3}/255");
            assert!(
                d <= 3.0,
                "r {r}, width {width}, {t:?}: {d:.2}/255 off at ({x}, {y})"
            );
        }
    }
}

#[test]
fn circles_whose_radius_is_within_a_billionth_of_half_the_width_are_exact() {
    // Normals that cross just inside, just beyond or at the inner offset: a disc, or an annulus
    // whose hole is 10⁻⁹ wide.
    for (r, width) in [
        (7.0, 14.0 - 2e-9),
        (7.0, 14.0 + 2e-9),
        (7.0, 14.0),
        (12.5, 25.0 + 1e-9),
    ] {
        check_circle_stroke(r, width);
    }
}

#[test]
fn a_dashed_line_covers_exactly_its_dashes() {
    // Dashes 5, gaps 3 (an odd array repeats: 5 3 2 5 3 2 …) with an offset of −1.5, along a
    // horizontal line from x = 3 to x = 69, 4 wide, butt caps: rectangles.
    let path = Path::from_svg("M 3 36 H 69").unwrap();
    for (array, offset) in [(vec![5.0, 3.0], -1.5), (vec![5.0, 3.0, 2.0], 4.25)] {
        let s = Stroke {
            width: 4.0,
            dash: StrokeDash::new(&array, offset).unwrap(),
            ..Stroke::default()
        };
        let pattern = s.dash.as_ref().unwrap().array().to_vec();
        let period: f64 = pattern.iter().sum();
        // Walk the pattern from the offset: where each dash lies along the line.
        let mut region = Region::default();
        let mut at = -(offset.rem_euclid(period));
        let mut k = 0;
        while at < 66.0 {
            let len = pattern[k % pattern.len()];
            if k % 2 == 0 {
                let (a, b) = ((3.0 + at).max(3.0), (3.0 + at + len).min(69.0));
                if b > a {
                    region.pieces.push(polygon(&[
                        Point::new(a, 34.0),
                        Point::new(b, 34.0),
                        Point::new(b, 38.0),
                        Point::new(a, 38.0),
                    ]));
                }
            }
            at += len;
            k += 1;
        }
        let exact = region.coverage(&Affine::IDENTITY, W as usize, W as usize);
        let got = ours(&path, &s, &Affine::IDENTITY, W, W);
        let (d, x, y) = worst(&got, &exact, W as usize);
        assert!(d <= 1.0, "{array:?} {offset}: {d:.2}/255 off at ({x}, {y})");
    }
}

#[test]
fn zero_length_subpaths_are_dots_and_squares() {
    // `M p Z` and `M p L p`: a disc with round caps, an axis-aligned square with square caps,
    // nothing with butt caps.
    let path = Path::from_svg("M 20.5 20.25 Z M 50 50 L 50 50").unwrap();
    for cap in [LineCap::Round, LineCap::Square, LineCap::Butt] {
        let s = Stroke {
            width: 10.0,
            line_cap: cap,
            ..Stroke::default()
        };
        let mut region = Region::default();
        for c in [Point::new(20.5, 20.25), Point::new(50.0, 50.0)] {
            match cap {
                LineCap::Round => region.pieces.push(Piece {
                    planes: vec![],
                    disc: Some((c, 5.0)),
                }),
                LineCap::Square => region.pieces.push(polygon(&[
                    Point::new(c.x - 5.0, c.y - 5.0),
                    Point::new(c.x + 5.0, c.y - 5.0),
                    Point::new(c.x + 5.0, c.y + 5.0),
                    Point::new(c.x - 5.0, c.y + 5.0),
                ])),
                LineCap::Butt => {}
            }
        }
        let exact = region.coverage(&Affine::IDENTITY, W as usize, W as usize);
        let got = ours(&path, &s, &Affine::IDENTITY, W, W);
        let (d, x, y) = worst(&got, &exact, W as usize);
        assert!(d <= 3.0, "{cap:?}: {d:.2}/255 off at ({x}, {y})");
    }
}

/// The band `x0 ..= x1` × `y ± h` with the discs of radius `h` about `(x, y)` for each `x` of
/// `discs`: a horizontal line's stroke with round ends or sweeps there.
fn band_with_discs(x0: f64, x1: f64, y: f64, h: f64, discs: &[f64]) -> Region {
    let mut pieces = vec![polygon(&[
        Point::new(x0, y - h),
        Point::new(x1, y - h),
        Point::new(x1, y + h),
        Point::new(x0, y + h),
    ])];
    pieces.extend(discs.iter().map(|&x| Piece {
        planes: vec![],
        disc: Some((Point::new(x, y), h)),
    }));
    Region {
        pieces,
        annuli: vec![],
    }
}

#[test]
fn a_cusp_sweeps_a_disc() {
    // The cubic (10, 36) (62, 36) (10, 36) (62, 36)... has a cusp where its direction turns
    // round: `M 16 36 C 56 36 16 36 56 36` runs right, back and right again along one line,
    // turning at t = ½ (x = 36) — every point within 6 of the segment 16..56 is inside
    // (round caps: the stadium).
    let path = Path::from_svg("M 16 36 C 66 36 6 36 56 36").unwrap();
    let s = Stroke {
        width: 12.0,
        line_cap: LineCap::Round,
        ..Stroke::default()
    };
    // The curve's x runs 16 → 36.9… → 35.1… → 56 (two cusps of the direction along one
    // line); its stroke is the stadium about the x it reaches: [16, 56] here.
    let region = band_with_discs(16.0, 56.0, 36.0, 6.0, &[16.0, 56.0]);
    let exact = region.coverage(&Affine::IDENTITY, W as usize, W as usize);
    let got = ours(&path, &s, &Affine::IDENTITY, W, W);
    let (d, x, y) = worst(&got, &exact, W as usize);
    assert!(d <= 3.0, "{d:.2}/255 off at ({x}, {y})");
}

#[test]
fn a_tiny_loop_sweeps_a_disc() {
    // A line ending in a loop of size `e` at (36, 36), where the direction turns three
    // quarters round within a tiny stretch (the Inkscape offset paths of icon themes have
    // such wiggles): with a round join into it the normals there take every direction, so
    // the stroke is the rectangle along the line with the disc of radius 6 about the loop,
    // whose right half nothing else covers, to within `e` (under 0.3/255 a pixel).
    for e in [1e-5, 1e-4, 1e-3] {
        let path = Path::from_svg(&format!(
            "M 10 36 L 36 36 C {} {} {} {} 36 36",
            36.0 + e,
            36.0 - e,
            36.0 - e,
            36.0 - e
        ))
        .unwrap();
        let s = Stroke {
            width: 12.0,
            line_join: LineJoin::Round,
            ..Stroke::default()
        };
        let region = band_with_discs(10.0, 36.0, 36.0, 6.0, &[36.0]);
        let exact = region.coverage(&Affine::IDENTITY, W as usize, W as usize);
        let got = ours(&path, &s, &Affine::IDENTITY, W, W);
        let (d, x, y) = worst(&got, &exact, W as usize);
        eprintln!("loop of size {e}: worst {d:.3}/255");
        assert!(d <= 3.0, "loop of size {e}: {d:.2}/255 off at ({x}, {y})");
    }
}

#[test]
fn a_hairline_is_one_device_pixel_wide() {
    // Width 0 under a 10× scale: still 1 px wide, centred on the line y = 20.5 (row 20 full).
    let path = Path::from_svg("M 1 2.05 H 6").unwrap();
    let s = Stroke {
        width: 0.0,
        ..Stroke::default()
    };
    let got = ours(&path, &s, &Affine::scale(10.0, 10.0), W, W);
    for x in 11..59 {
        assert_eq!(got[20 * W as usize + x], 255, "x {x}");
        assert_eq!(got[19 * W as usize + x], 0);
        assert_eq!(got[21 * W as usize + x], 0);
    }
}

#[test]
fn bad_strokes_are_errors_and_wide_ones_are_clipped() {
    use casteljau::stroke::StrokeError;
    let path = Path::from_svg("M 10 10 C 40 0 60 80 20 60").unwrap();
    let mut p = Pixmap::new(64, 64).unwrap();
    let paint = Paint::default();
    let id = Affine::IDENTITY;
    for width in [f64::NAN, f64::INFINITY, -1.0] {
        let s = Stroke {
            width,
            ..Stroke::default()
        };
        assert!(p.stroke_path(&path, &paint, &s, &id, None).is_err());
        assert!(path.stroke(&s, 1.0).is_err());
    }
    let s = Stroke {
        miter_limit: 0.5,
        ..Stroke::default()
    };
    assert!(matches!(
        p.stroke_path(&path, &paint, &s, &id, None),
        Err(StrokeError::MiterLimit(_))
    ));
    // Dash values.
    assert!(StrokeDash::new(&[1.0, f64::NAN], 0.0).is_err());
    assert!(StrokeDash::new(&[1.0, 2.0], f64::INFINITY).is_err());
    assert!(matches!(
        StrokeDash::new(&vec![1.0; 1_000_000], 0.0),
        Err(StrokeError::DashArrayTooLong(1_000_000))
    ));
    // Dashes of 10⁻⁹ along 10⁶: refused before any is made, as finer than 1/16 px; dashes of
    // 0.05 along it, as more than the most.
    let long = Path::from_svg("M 0 0 H 1000000").unwrap();
    let s = Stroke {
        dash: StrokeDash::new(&[1e-9, 1e-9], 0.0).unwrap(),
        ..Stroke::default()
    };
    assert_eq!(
        p.stroke_path(&long, &paint, &s, &id, None),
        Err(StrokeError::DashesTooFine)
    );
    let s = Stroke {
        dash: StrokeDash::new(&[0.05, 0.05], 0.0).unwrap(),
        ..Stroke::default()
    };
    assert_eq!(
        p.stroke_path(&long, &paint, &s, &id, None),
        Err(StrokeError::TooManyDashes)
    );
    // A transform that is not finite; a mask of the wrong size.
    let s = Stroke::default();
    assert!(p
        .stroke_path(&path, &paint, &s, &Affine::scale(f64::NAN, 1.0), None)
        .is_err());
    let small = casteljau::Mask::new(8, 8).unwrap();
    assert!(p.stroke_path(&path, &paint, &s, &id, Some(&small)).is_err());
    // Width 10⁹, round joins and caps, on a curve: clipped to the image, every pixel inside.
    let s = Stroke {
        width: 1e9,
        line_join: LineJoin::Round,
        line_cap: LineCap::Round,
        ..Stroke::default()
    };
    p.stroke_path(&path, &paint, &s, &id, None).unwrap();
    assert!(p.data().chunks_exact(4).all(|px| px[3] == 255));
}

fn random_polyline() -> impl Strategy<Value = (Vec<Point>, bool)> {
    (
        prop::collection::vec((6.0f64..66.0, 6.0f64..66.0), 3..7),
        any::<bool>(),
    )
        .prop_map(|(pts, closed)| {
            let mut v: Vec<Point> = Vec::new();
            for (x, y) in pts {
                let p = Point::new(x, y);
                if v.last().map_or(true, |q| q.distance(p) > 1.0) {
                    v.push(p);
                }
            }
            (v, closed)
        })
        .prop_filter("two distinct points at least", |(v, closed)| {
            v.len() >= if *closed { 3 } else { 2 }
                && (!*closed || v[0].distance(v[v.len() - 1]) > 1.0)
        })
}

proptest! {
    #![proptest_config(crate::proptest_config(12, "proptest-regressions/integration/strokes.txt"))]

    /// Random polylines, open or closed, in random styles and widths, against the oracle.
    #[test]
    fn random_polylines_match_the_exact_region(
        (pts, closed) in random_polyline(),
        width in 0.5f64..12.0,
        style in 0usize..12,
    ) {
        let s = Stroke { width, ..styles(width)[style].clone() };
        let path = polyline_path(&pts, closed);
        let exact = polyline_region(&pts, closed, &s).coverage(&Affine::IDENTITY, W as usize, W as usize);
        let got = ours(&path, &s, &Affine::IDENTITY, W, W);
        let (d, x, y) = worst(&got, &exact, W as usize);
        prop_assert!(d <= bound(&s), "{:?}: {:.2}/255 off at ({}, {})", s, d, x, y);
    }
}

#[test]
fn a_self_crossing_stroke_is_not_hollowed_where_its_pieces_overlap() {
    // The outline's pieces all wind counter-clockwise: non-zero gives their union, with no
    // hole where pieces of opposite turn would cancel.
    let path = Path::from_svg("M 10 10 L 60 60 L 60 10 L 10 60 Z").unwrap();
    let s = Stroke {
        width: 9.0,
        line_join: LineJoin::Round,
        ..Stroke::default()
    };
    let outline = path.stroke(&s, 1.0).unwrap();
    let m = casteljau::fill_mask(&outline, &Affine::IDENTITY, FillRule::NonZero, W, W).unwrap();
    // The crossing at (35, 35) is inside.
    assert_eq!(m.get(35, 35), 255);
    let pts: Vec<Point> = [(10.0, 10.0), (60.0, 60.0), (60.0, 10.0), (10.0, 60.0)]
        .iter()
        .map(|&(x, y)| Point::new(x, y))
        .collect();
    let exact = polyline_region(&pts, true, &s).coverage(&Affine::IDENTITY, W as usize, W as usize);
    let (d, x, y) = worst(&m.data, &exact, W as usize);
    assert!(d <= 3.0, "{d:.2}/255 off at ({x}, {y})");
}

/// Found by `dev/random_strokes` (cases 23 and 41): dashing a curve whose control points reach
/// 10³⁰⁰ panicked inside kurbo's arc-length solver (a shift past 64 bits). Such segments are
/// refused before dashing.
#[test]
fn dashing_a_curve_with_huge_control_points_is_an_error_regression() {
    use casteljau::stroke::StrokeError;
    let path = Path::from_svg("M 10 10 C 137772.7 3.4e38 -1e300 1e30 148.7 0").unwrap();
    let s = Stroke {
        width: 1.0,
        dash: StrokeDash::new(&[7.0, 7.0], 1e20).unwrap(),
        ..Stroke::default()
    };
    assert_eq!(path.stroke(&s, 1.0), Err(StrokeError::DashedSegmentTooLong));
    let mut px = Pixmap::new(20, 20).unwrap();
    let t = Affine::scale(0.01, 0.01);
    assert!(px
        .stroke_path(&path, &Paint::default(), &s, &t, None)
        .is_err());
}

/// Found by `dev/random_strokes` (case 27): a width of 10³⁰⁰ made joins of 4,096 cubic arcs
/// each and took a minute. Widths past `MAX_WIDTH` (10¹⁵) are refused.
#[test]
fn a_width_past_the_largest_is_an_error_regression() {
    use casteljau::stroke::StrokeError;
    let path =
        Path::from_svg("M 10 10 h 98.5 M 89 463622.1 V 288.523 S 154.866 -10 0 189").unwrap();
    let s = Stroke {
        width: 1e300,
        line_join: LineJoin::MiterClip,
        miter_limit: 1e6,
        dash: StrokeDash::new(&[1e30, 1.0], 2.5).unwrap(),
        ..Stroke::default()
    };
    assert_eq!(path.stroke(&s, 1.0), Err(StrokeError::Width(1e300)));
    // The largest accepted, round: bounded arcs, the image covered where it should be.
    let s = Stroke {
        width: casteljau::stroke::MAX_WIDTH,
        line_join: LineJoin::Round,
        line_cap: LineCap::Round,
        ..Stroke::default()
    };
    let mut px = Pixmap::new(16, 16).unwrap();
    px.stroke_path(&path, &Paint::default(), &s, &Affine::IDENTITY, None)
        .unwrap();
    assert!(px.data().chunks_exact(4).all(|p| p[3] == 255));
}

/// Found by `dev/random_strokes` (case 2438 of its second generator): a 40 px wide line dashed
/// every 0.002 px (75,895 dashes, each 0.001 px long) took 11 s in release: its exact coverage
/// is a uniform grey, at the square of the density. Patterns finer than 1/16 device pixel are
/// refused; at 1/16 the same line takes milliseconds, and is exactly half covered.
#[test]
fn a_dash_pattern_finer_than_a_sixteenth_of_a_pixel_is_an_error_regression() {
    use casteljau::stroke::StrokeError;
    let path = Path::from_svg("M 10 10 H 161.791").unwrap();
    let stroke = |period: f64| Stroke {
        width: 40.0,
        line_join: LineJoin::MiterClip,
        miter_limit: 1e6,
        dash: StrokeDash::new(&[period / 2.0, period / 2.0], 0.0).unwrap(),
        ..Stroke::default()
    };
    let mut px = Pixmap::new(108, 65).unwrap();
    assert_eq!(
        px.stroke_path(
            &path,
            &Paint::default(),
            &stroke(0.002),
            &Affine::IDENTITY,
            None
        ),
        Err(StrokeError::DashesTooFine)
    );
    // The period is in device pixels: the same pattern drawn 32 times larger is drawn.
    px.stroke_path(
        &path,
        &Paint::default(),
        &stroke(1.0 / 16.0),
        &Affine::IDENTITY,
        None,
    )
    .unwrap();
    assert_eq!(px.pixel(50, 10).unwrap()[3], 128);
    // 0.064 px a period: 15.6 of them a pixel, about half covered.
    let small = Path::from_svg("M 0.3 0.3 H 5").unwrap();
    let mut px = Pixmap::new(108, 65).unwrap();
    px.stroke_path(
        &small,
        &Paint::default(),
        &stroke(0.002),
        &Affine::scale(32.0, 32.0),
        None,
    )
    .unwrap();
    assert!(px.pixel(50, 10).unwrap()[3].abs_diff(128) <= 5);
}

/// Found by `dev/random_strokes` (case 3413): a pen 10⁹ wide along curves reaching 10³⁰, under a
/// transform that flattens y, took 131 s in release. Its outline's pieces lie mostly left of
/// the image, and the per-pixel proof gave each chain wholly left of a pixel as a vertical
/// piece on the pixel's left edge: 81,893 in one pixel, whose pairs the exact cell tested for
/// crossings. Pieces on a cell's edge now change the winding entering it instead (0.8 s for
/// the whole case in release). Through the empty clip of the case, nothing is drawn.
#[test]
fn a_wide_pen_along_huge_curves_is_drawn_in_bounded_time_regression() {
    let path = Path::from_svg(
        "M 10 10 A 137.999862 228 75.213 1 0 1225059.5999999999 181 \
         l 168.42857142857144 31.14285714285714 v 1e-300 \
         c 14.5 1e30 -3 146.85714285714286 65.14285714285714 1e30 \
         q 3.4e38 -46 147.5 263.126 S 1e30 1e-300 92.5 1e30 m 1e30 921296.7999999999",
    )
    .unwrap();
    let stroke = Stroke {
        width: 1e9,
        line_cap: LineCap::Square,
        line_join: LineJoin::MiterClip,
        miter_limit: 1.0,
        dash: None,
    };
    let t = Affine([3.0, 0.0, 0.0, -0.2, 0.0, 100.0]);
    let paint = Paint::solid(Color::rgba(10, 20, 30, 200));
    let mut px = Pixmap::new(105, 185).unwrap();
    let empty = casteljau::raster::Mask::new(105, 185).unwrap();
    px.stroke_path(&path, &paint, &stroke, &t, Some(&empty))
        .unwrap();
    assert!(px.data().iter().all(|&b| b == 0));
    let mut px = Pixmap::new(105, 185).unwrap();
    px.stroke_path(&path, &paint, &stroke, &t, None).unwrap();
}
