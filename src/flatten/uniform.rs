//! Uniform-parameter flattening with the count given by a closed-form bound.
//!
//! The adaptive flattener in the parent module makes the fewest chords; this one makes more
//! (about 1.7× on strongly curved cubics, about the same on glyph curves), but decides how many
//! with a square root or two and steps through the vertices by forward differences, so it costs a
//! few nanoseconds per chord. The glyph and path rasterizers use it.
//!
//! # The guarantee
//! For a degree-`n` Bézier cut at `k` equal parameter steps, every point of the curve is within
//! `n(n−1)/8 · max|Δ²P| / k²` of the polyline through the cut points, where `Δ²P` are the second
//! differences of the control points (the parametric bound, as in Wang's formula). For a quadratic
//! that turns by less than a quarter turn the sharper sagitta bound of [`quad`] is used. The count
//! is the smallest `k` that keeps the bound within the tolerance, capped at
//! [`super::MAX_SEGMENTS_PER_CURVE`]. A curve needing many chords whose curvature is uneven (one
//! end's second difference over twice the other's) is first halved, up to three times, by de
//! Casteljau, where its halves need fewer chords together: each piece keeps its own bound. The
//! thresholds are where the saved chords pay for the test (`--bench flatten`).
//!
//! Vertices come from forward differences in `f64`, exact end points from the control points:
//! the accumulated rounding is below 1e-9 px for any curve inside a 65,536 px image.

use super::{MAX_SEGMENTS_PER_CURVE, MIN_TOLERANCE};
use crate::geom::Point;

/// The number of equal parameter steps that keeps a curve whose bound numerator is `m` (the
/// distance for one step) within `tolerance`.
#[inline]
fn steps(m: f64, tolerance: f64) -> usize {
    let r = m / tolerance.max(MIN_TOLERANCE);
    if r.is_nan() || r <= 1.0 {
        // One chord (NaN too).
        return 1;
    }
    let k = r.sqrt();
    if k >= MAX_SEGMENTS_PER_CURVE as f64 {
        MAX_SEGMENTS_PER_CURVE
    } else {
        // ⌈k⌉ without a libm call.
        let t = k as usize;
        t + ((t as f64) < k) as usize
    }
}

/// Where vertices go: any `FnMut(Point)`, or a type whose method the flattening loop can inline
/// (the glyph rasterizer's sink).
pub trait LineTo {
    /// The next vertex.
    fn line_to(&mut self, p: Point);
}

impl<F: FnMut(Point)> LineTo for F {
    #[inline(always)]
    fn line_to(&mut self, p: Point) {
        self(p)
    }
}

/// `√(x² + y²)` with IEEE operations only (libm's `hypot` differs between platforms and is
/// slow); overflow gives infinity, which [`steps`] caps.
#[inline]
fn len(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// The bound numerator of a quadratic (its largest chord distance for one step): `|a| / 4` with
/// `a = p0 − 2p1 + p2`, or, when the curve turns by less than a quarter turn (so no piece's arc
/// overshoots its chord, and a piece's distance is its sagitta), the sharper
/// `|a × b| / (4 min|B′|)`: a piece of parameter length `h` around `m` has sagitta
/// `h²·|a × B′(m)| / (4|B′(m)|)`, and `a × B′` is the same for every `m`.
#[inline]
fn quad_bound(p0: Point, p1: Point, p2: Point) -> f64 {
    let (ax, ay) = (p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let (e0x, e0y) = (p1.x - p0.x, p1.y - p0.y);
    let (e1x, e1y) = (p2.x - p1.x, p2.y - p1.y);
    let wang = 0.25 * len(ax, ay);
    if e0x * e1x + e0y * e1y <= 0.0 {
        return wang;
    }
    // B′(t) = b + 2at with b = 2(p1 − p0); its smallest length on [0, 1].
    let (bx, by) = (2.0 * e0x, 2.0 * e0y);
    let aa = ax * ax + ay * ay;
    let t = if aa > 0.0 {
        (-(ax * bx + ay * by) / (2.0 * aa)).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let lmin = len(bx + 2.0 * ax * t, by + 2.0 * ay * t);
    let c = (ax * by - ay * bx).abs();
    if lmin > 0.0 {
        // A hair of slack for rounding in the bound itself.
        (0.25 * c / lmin * (1.0 + 1e-9)).min(wang)
    } else {
        wang
    }
}

#[inline]
fn mid(a: Point, b: Point) -> Point {
    Point::new(0.5 * (a.x + b.x), 0.5 * (a.y + b.y))
}

/// How many times a curve may be halved to let its halves take fewer chords.
const MAX_DEPTH: u32 = 3;

/// Curves needing fewer chords than this are not worth the halving test (nor are curves of even
/// curvature, see [`cubic`]).
const SPLIT_FROM: usize = 32;

/// Chords of the quadratic `p0, p1, p2` within `tolerance`: calls `line_to` with each vertex after
/// `p0`, ending exactly at `p2`.
///
/// The curve is cut at equal parameter steps, after halving it (by de Casteljau) while its
/// halves need fewer chords together than it does: where the curvature varies, the flat half
/// then takes fewer.
#[inline]
pub fn quad(p0: Point, p1: Point, p2: Point, tolerance: f64, mut line_to: impl LineTo) {
    let k = steps(quad_bound(p0, p1, p2), tolerance);
    if k >= SPLIT_FROM {
        quad_rec(p0, p1, p2, tolerance, MAX_DEPTH, &mut line_to);
    } else {
        // The common case stays inline, with `line_to` inlined into the loop.
        quad_steps(p0, p1, p2, k, &mut line_to);
    }
}

fn quad_rec(p0: Point, p1: Point, p2: Point, tol: f64, depth: u32, line_to: &mut impl LineTo) {
    let k = steps(quad_bound(p0, p1, p2), tol);
    if k >= SPLIT_FROM && depth > 0 {
        let (a, b) = (mid(p0, p1), mid(p1, p2));
        let m = mid(a, b);
        let (kl, kr) = (
            steps(quad_bound(p0, a, m), tol),
            steps(quad_bound(m, b, p2), tol),
        );
        if kl + kr < k {
            quad_rec(p0, a, m, tol, depth - 1, line_to);
            quad_rec(m, b, p2, tol, depth - 1, line_to);
            return;
        }
    }
    quad_steps(p0, p1, p2, k, line_to);
}

/// The square root of a quadratic's bound numerator (see [`quad`]), for curves flattened many
/// times at different scales: the numerator grows linearly with a uniform scale and is unmoved by
/// translation and reflection, so a curve scaled by `s` needs [`count_from_root`]`(root · √(s /
/// tolerance))` chords, with no square root or division per curve. A hair above the exact root,
/// for rounding.
pub fn quad_root(p0: Point, p1: Point, p2: Point) -> f64 {
    quad_bound(p0, p1, p2).sqrt() * (1.0 + 1e-9)
}

/// [`quad_root`] for a cubic (Wang's bound, as in [`cubic`]).
pub fn cubic_root(p0: Point, p1: Point, p2: Point, p3: Point) -> f64 {
    let a = len(p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let b = len(p1.x - 2.0 * p2.x + p3.x, p1.y - 2.0 * p2.y + p3.y);
    (0.75 * a.max(b)).sqrt() * (1.0 + 1e-9)
}

/// The chord count for a scaled root `r = root · √(s / tolerance)` (see [`quad_root`]): `⌈r⌉`,
/// at least 1 (NaN too) and capped at [`MAX_SEGMENTS_PER_CURVE`].
#[inline]
pub fn count_from_root(r: f64) -> usize {
    if r.is_nan() || r <= 1.0 {
        1
    } else if r >= MAX_SEGMENTS_PER_CURVE as f64 {
        MAX_SEGMENTS_PER_CURVE
    } else {
        let t = r as usize;
        t + ((t as f64) < r) as usize
    }
}

/// `√(s / tolerance)` for [`count_from_root`], with the tolerance floor of [`quad`].
#[inline]
pub fn root_scale(s: f64, tolerance: f64) -> f64 {
    (s / tolerance.max(MIN_TOLERANCE)).sqrt()
}

/// [`quad`] with its chord count `k` known (from [`count_from_root`]): counts that [`quad`] would
/// try to halve take [`quad`] itself.
#[inline]
pub fn quad_counted(
    p0: Point,
    p1: Point,
    p2: Point,
    k: usize,
    tolerance: f64,
    mut line_to: impl LineTo,
) {
    if k >= SPLIT_FROM {
        quad(p0, p1, p2, tolerance, line_to);
    } else {
        quad_steps(p0, p1, p2, k, &mut line_to);
    }
}

/// [`cubic`] with its chord count `k` known, as [`quad_counted`].
#[inline]
pub fn cubic_counted(p: [Point; 4], k: usize, tolerance: f64, mut line_to: impl LineTo) {
    if k >= SPLIT_FROM {
        cubic(p[0], p[1], p[2], p[3], tolerance, line_to);
    } else {
        cubic_steps(p, k, &mut line_to);
    }
}

/// `1 / k` for the counts that are not halved, read instead of divided: a division's latency
/// would otherwise stand before every curve's first vertex. The same values as `1.0 / k as f64`.
const RECIPROCALS: [f64; SPLIT_FROM] = [
    0.0,
    1.0,
    1.0 / 2.0,
    1.0 / 3.0,
    1.0 / 4.0,
    1.0 / 5.0,
    1.0 / 6.0,
    1.0 / 7.0,
    1.0 / 8.0,
    1.0 / 9.0,
    1.0 / 10.0,
    1.0 / 11.0,
    1.0 / 12.0,
    1.0 / 13.0,
    1.0 / 14.0,
    1.0 / 15.0,
    1.0 / 16.0,
    1.0 / 17.0,
    1.0 / 18.0,
    1.0 / 19.0,
    1.0 / 20.0,
    1.0 / 21.0,
    1.0 / 22.0,
    1.0 / 23.0,
    1.0 / 24.0,
    1.0 / 25.0,
    1.0 / 26.0,
    1.0 / 27.0,
    1.0 / 28.0,
    1.0 / 29.0,
    1.0 / 30.0,
    1.0 / 31.0,
];

/// `1 / k`.
#[inline(always)]
fn reciprocal(k: usize) -> f64 {
    match RECIPROCALS.get(k) {
        Some(&h) => h,
        None => 1.0 / k as f64,
    }
}

/// `k` equal steps of a quadratic.
#[inline(always)]
fn quad_steps(p0: Point, p1: Point, p2: Point, k: usize, line_to: &mut impl LineTo) {
    // Forward differences of p(t) = a t² + b t + p0 at steps h: two additions per vertex.
    let (ax, ay) = (p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let (bx, by) = (2.0 * (p1.x - p0.x), 2.0 * (p1.y - p0.y));
    let h = reciprocal(k);
    let (ddx, ddy) = (2.0 * ax * h * h, 2.0 * ay * h * h);
    let (mut dx, mut dy) = (ax * h * h + bx * h, ay * h * h + by * h);
    let (mut x, mut y) = (p0.x, p0.y);
    for _ in 1..k {
        x += dx;
        y += dy;
        dx += ddx;
        dy += ddy;
        line_to.line_to(Point::new(x, y));
    }
    line_to.line_to(p2);
}

/// Chords of the cubic `p0, p1, p2, p3` within `tolerance`, as [`quad`] (with Wang's bound).
#[inline]
pub fn cubic(p0: Point, p1: Point, p2: Point, p3: Point, tolerance: f64, mut line_to: impl LineTo) {
    let a = (p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let b = (p1.x - 2.0 * p2.x + p3.x, p1.y - 2.0 * p2.y + p3.y);
    let (na, nb) = (len(a.0, a.1), len(b.0, b.1));
    let k = steps(0.75 * na.max(nb), tolerance);
    if k >= SPLIT_FROM {
        let c = Cubic {
            p: [p0, p1, p2, p3],
            a,
            b,
            na,
            nb,
            k,
        };
        cubic_rec(c, tolerance, MAX_DEPTH, &mut line_to);
    } else {
        cubic_steps([p0, p1, p2, p3], k, &mut line_to);
    }
}

/// A cubic with its second differences `A = p0 − 2p1 + p2`, `B = p1 − 2p2 + p3` and their
/// lengths, and the chord count they give.
#[derive(Clone, Copy)]
struct Cubic {
    p: [Point; 4],
    a: (f64, f64),
    b: (f64, f64),
    na: f64,
    nb: f64,
    k: usize,
}

fn cubic_rec(c: Cubic, tol: f64, depth: u32, line_to: &mut impl LineTo) {
    // Halves gain where the second differences differ in length, or turn far enough from one
    // another that the second derivative shrinks between the ends (|A + B| < max |A|, |B|:
    // over 120° apart for equal lengths; tried from 64 chords on, where the gain pays for the
    // trial); with A ≈ B each half needs half the chords.
    let s = (c.a.0 + c.b.0, c.a.1 + c.b.1);
    let m = c.na.max(c.nb);
    let uneven = c.na > 2.0 * c.nb
        || c.nb > 2.0 * c.na
        || (c.k >= 2 * SPLIT_FROM && s.0 * s.0 + s.1 * s.1 < m * m);
    if c.k >= SPLIT_FROM && depth > 0 && uneven {
        // The halves' second differences are A/4, (A+B)/8 and (A+B)/8, B/4 (de Casteljau at
        // ½), so their counts need one more length only.
        let ns = len(s.0, s.1);
        let count = |n0: f64, n1: f64| steps(0.75 * n0.max(n1) * (1.0 + 1e-12), tol);
        let (kl, kr) = (
            count(0.25 * c.na, 0.125 * ns),
            count(0.125 * ns, 0.25 * c.nb),
        );
        // Split only for three chords fewer or more: a split costs about as much as a few
        // chords (a flattening on its own, the flatten bench, would otherwise slow down).
        if kl + kr + 2 < c.k {
            let [p0, p1, p2, p3] = c.p;
            let (a, b, cc) = (mid(p0, p1), mid(p1, p2), mid(p2, p3));
            let (d, e) = (mid(a, b), mid(b, cc));
            let m = mid(d, e);
            let q = |v: (f64, f64), f: f64| (v.0 * f, v.1 * f);
            let left = Cubic {
                p: [p0, a, d, m],
                a: q(c.a, 0.25),
                b: q(s, 0.125),
                na: 0.25 * c.na,
                nb: 0.125 * ns,
                k: kl,
            };
            let right = Cubic {
                p: [m, e, cc, p3],
                a: q(s, 0.125),
                b: q(c.b, 0.25),
                na: 0.125 * ns,
                nb: 0.25 * c.nb,
                k: kr,
            };
            cubic_rec(left, tol, depth - 1, line_to);
            cubic_rec(right, tol, depth - 1, line_to);
            return;
        }
    }
    cubic_steps(c.p, c.k, line_to);
}

/// `k` equal steps of a cubic.
#[inline(always)]
fn cubic_steps(p: [Point; 4], k: usize, line_to: &mut impl LineTo) {
    let [p0, p1, p2, p3] = p;
    // Forward differences of p(t) = a t³ + b t² + c t + p0 at steps h: three additions per
    // vertex per axis.
    let cx = 3.0 * (p1.x - p0.x);
    let cy = 3.0 * (p1.y - p0.y);
    let bx = 3.0 * (p2.x - 2.0 * p1.x + p0.x);
    let by = 3.0 * (p2.y - 2.0 * p1.y + p0.y);
    let ax = p3.x - 3.0 * p2.x + 3.0 * p1.x - p0.x;
    let ay = p3.y - 3.0 * p2.y + 3.0 * p1.y - p0.y;
    let h = reciprocal(k);
    let (h2, h3) = (h * h, h * h * h);
    let (mut d1x, mut d1y) = (ax * h3 + bx * h2 + cx * h, ay * h3 + by * h2 + cy * h);
    let (mut d2x, mut d2y) = (6.0 * ax * h3 + 2.0 * bx * h2, 6.0 * ay * h3 + 2.0 * by * h2);
    let (d3x, d3y) = (6.0 * ax * h3, 6.0 * ay * h3);
    let (mut x, mut y) = (p0.x, p0.y);
    for _ in 1..k {
        x += d1x;
        y += d1y;
        d1x += d2x;
        d1y += d2y;
        d2x += d3x;
        d2y += d3y;
        line_to.line_to(Point::new(x, y));
    }
    line_to.line_to(p3);
}

/// Chords of a cubic, as [`cubic`], but fewer where its speed varies along it (about 0.7× on
/// random cubics, none fewer on circular arcs), for lines that cost much more than their
/// flattening downstream (the boundary of a path crossing itself: each line is searched for
/// crossings, ordered and walked round).
///
/// Wang's bound counts the whole second derivative, whose part along the curve changes its
/// speed and bends no chord. Here the curve is cut into 16 equal parameter pieces (fewer for a
/// curve of under 64 chords), each cut in equal steps by the smaller of two counts that both hold the tolerance:
/// Wang's for the piece, and one from the second derivative across the chord. For a step `h` of
/// the piece's parameter, with over the piece `N ≥ |B′ × B″|`, `Q = |B″ × B‴|` (constant),
/// `M ≥ |B″|` and `S ≤ |B′|`, a step's chord `c` satisfies `|c| ≥ h(S − hM/2)` and
/// `|B″ × c| ≤ hN + h³Q/6` (`B′` is quadratic, so its expansion about any point is exact).
/// The curve's signed distance from the chord's line vanishes at both ends and has second
/// derivative at most `F = (N + h²Q/6) / (S − hM/2)`, so it stays within `h²F/8`; and `B′ · c >
/// 0` along the step, so the curve's projection stays on the chord, whose distance that is.
/// The count is the smallest `k` with `h = 1/k` and `h²F/8 ≤ tolerance`.
///
/// The pieces' end points come from evaluating the curve (so that neighbours share them),
/// their control points from its derivatives there; the last vertex is `p3` exactly. Curves of
/// about even speed (at the ends and the middle), and those whose pieces would take no fewer
/// chords than Wang's count for the whole curve, go to [`cubic`].
pub fn cubic_fewer(
    p0: Point,
    p1: Point,
    p2: Point,
    p3: Point,
    tolerance: f64,
    mut line_to: impl LineTo,
) {
    let d2 = |u: Point, v: Point, w: Point| len(u.x - 2.0 * v.x + w.x, u.y - 2.0 * v.y + w.y);
    let k = steps(0.75 * d2(p0, p1, p2).max(d2(p1, p2, p3)), tolerance);
    // Speeds |B′| / 3 at both ends and the middle.
    let (s0, s1) = (len(p1.x - p0.x, p1.y - p0.y), len(p3.x - p2.x, p3.y - p2.y));
    let sm = 0.25 * len(p3.x + p2.x - p1.x - p0.x, p3.y + p2.y - p1.y - p0.y);
    let even = s0.max(s1).max(sm) <= UNEVEN * s0.min(s1).min(sm);
    if k < NORMAL_FROM || even {
        // Few chords, or a speed about even (a circular arc): the pieces would cost more than
        // they save.
        cubic(p0, p1, p2, p3, tolerance, line_to);
        return;
    }
    let pieces = (k / 4).min(NORMAL_PIECES);
    // B(t) = a t³ + b t² + c t + p0.
    let c = ((p1.x - p0.x) * 3.0, (p1.y - p0.y) * 3.0);
    let b = (
        (p2.x - 2.0 * p1.x + p0.x) * 3.0,
        (p2.y - 2.0 * p1.y + p0.y) * 3.0,
    );
    let a = (
        p3.x - 3.0 * p2.x + 3.0 * p1.x - p0.x,
        p3.y - 3.0 * p2.y + 3.0 * p1.y - p0.y,
    );
    let at = |t: f64| {
        Point::new(
            ((a.0 * t + b.0) * t + c.0) * t + p0.x,
            ((a.1 * t + b.1) * t + c.1) * t + p0.y,
        )
    };
    let speed = |t: f64| {
        (
            (3.0 * a.0 * t + 2.0 * b.0) * t + c.0,
            (3.0 * a.1 * t + 2.0 * b.1) * t + c.1,
        )
    };
    let h = 1.0 / pieces as f64;
    let mut counts = [0usize; NORMAL_PIECES];
    piece_counts((a, b, c), pieces, tolerance, &mut counts);
    let mut cut = [([Point::ZERO; 4], 0usize); NORMAL_PIECES];
    let mut start = p0;
    for (j, slot) in cut[..pieces].iter_mut().enumerate() {
        let (t0, t1) = (j as f64 * h, (j + 1) as f64 * h);
        let end = if j + 1 == pieces { p3 } else { at(t1) };
        let (v0, v1) = (speed(t0), speed(t1));
        let piece = [
            start,
            Point::new(start.x + v0.0 * h / 3.0, start.y + v0.1 * h / 3.0),
            Point::new(end.x - v1.0 * h / 3.0, end.y - v1.1 * h / 3.0),
            end,
        ];
        *slot = (piece, counts[j]);
        start = end;
    }
    if cut[..pieces].iter().map(|c| c.1).sum::<usize>() >= k {
        // The pieces save nothing after all.
        cubic(p0, p1, p2, p3, tolerance, line_to);
        return;
    }
    for &(piece, k) in &cut[..pieces] {
        cubic_steps(piece, k, &mut line_to);
    }
}

/// How many pieces [`cubic_fewer`] cuts a curve into (fewer for curves of under four times as
/// many chords).
const NORMAL_PIECES: usize = 16;

/// Curves needing fewer chords than this take [`cubic`] in [`cubic_fewer`].
const NORMAL_FROM: usize = 16;

/// Curves whose speed at either end and in the middle varies by less than this factor take
/// [`cubic`] in [`cubic_fewer`] (a quarter circle's varies by 1.08).
const UNEVEN: f64 = 1.5;

/// The chord counts of the `pieces` equal pieces of [`cubic_fewer`]'s cubic `B(t) = a t³ + b t²
/// + c t + p0`: for each, the smaller of Wang's count and the count from the second derivative
/// across the chord. Worked out from the curve's own derivatives at the pieces' ends and
/// middles (a piece's parameter `u` runs `H = 1/pieces` times slower: its `B′` is `H B′`, its
/// `B″` is `H² B″`), a pass at a time, so that the pieces' square roots and divisions overlap.
fn piece_counts(
    (a, b, c): ((f64, f64), (f64, f64), (f64, f64)),
    pieces: usize,
    tolerance: f64,
    out: &mut [usize; NORMAL_PIECES],
) {
    let tol = tolerance.max(MIN_TOLERANCE);
    let hh = 1.0 / pieces as f64;
    let cross = |u: (f64, f64), v: (f64, f64)| u.0 * v.1 - u.1 * v.0;
    // B′ × B″ = α t² + β t + γ (a × a = 0), its vertex, and a bound on the rounding of the
    // products (|x| + |y| is at least the length, and needs no root).
    let (al, be, ga) = (-6.0 * cross(a, b), 6.0 * cross(c, a), 2.0 * cross(c, b));
    let q = |t: f64| (al * t * t + be * t + ga).abs();
    let vertex = if al != 0.0 { -be / (2.0 * al) } else { -1.0 };
    let l1 = |v: (f64, f64)| v.0.abs() + v.1.abs();
    let (la, lb, lc) = (l1(a), l1(b), l1(c));
    let slack = 1e-12 * (la * lb + la * lc + lb * lc);
    let bq = 12.0 * cross(b, a).abs();
    // |B″| and |B′ × B″| at the pieces' ends, |B′| at their middles.
    let mut d2 = [0.0f64; NORMAL_PIECES + 1];
    let mut qe = [0.0f64; NORMAL_PIECES + 1];
    for (j, (d, e)) in d2
        .iter_mut()
        .zip(qe.iter_mut())
        .enumerate()
        .take(pieces + 1)
    {
        let t = j as f64 * hh;
        let (x, y) = (6.0 * a.0 * t + 2.0 * b.0, 6.0 * a.1 * t + 2.0 * b.1);
        *d = (x * x + y * y).sqrt();
        *e = q(t);
    }
    let mut d1 = [0.0f64; NORMAL_PIECES];
    for (j, d) in d1.iter_mut().enumerate().take(pieces) {
        let t = (j as f64 + 0.5) * hh;
        let (x, y) = (
            (3.0 * a.0 * t + 2.0 * b.0) * t + c.0,
            (3.0 * a.1 * t + 2.0 * b.1) * t + c.1,
        );
        *d = (x * x + y * y).sqrt();
    }
    let (h2, h3) = (hh * hh, hh * hh * hh);
    for j in 0..pieces {
        let (t0, t1) = (j as f64 * hh, (j + 1) as f64 * hh);
        // Over the piece, in its own parameter: M ≥ |B″| (largest at an end, as B″ is linear),
        // N ≥ |B′ × B″|, Q = |B″ × B‴|, S ≤ |B′| (its middle value less half the piece times M).
        let m = h2 * d2[j].max(d2[j + 1]) * (1.0 + 1e-9);
        let mut nq = qe[j].max(qe[j + 1]);
        if vertex > t0 && vertex < t1 {
            nq = nq.max(q(vertex));
        }
        let n = h3 * (nq * (1.0 + 1e-9) + 8.0 * slack);
        let qq = h3 * h2 * (bq * (1.0 + 1e-9) + 12.0 * slack);
        let s = hh * (d1[j] * (1.0 - 1e-9) - 1e-12 * (la + lb + lc)) - 0.5 * m;
        out[j] = normal_count(m, n, qq, s, tol);
    }
}

/// The smaller of Wang's count for a piece whose second derivative is at most `m` and the count
/// from the second derivative across the chord (see [`cubic_fewer`]): the smallest `k` with
/// `h = 1/k` and `h²(n + h²qq/6) ≤ 8 tol (s − h m/2)`.
fn normal_count(m: f64, n: f64, qq: f64, s: f64, tol: f64) -> usize {
    // Wang: M h² / 8 ≤ tol.
    let kw = steps(m / 8.0, tol);
    if !(s > 0.0 && n.is_finite() && qq.is_finite()) || kw <= 1 {
        return kw;
    }
    let fits = |k: usize| {
        let h = 1.0 / k as f64;
        let den = s - 0.5 * h * m;
        den > 0.0 && h * h * (n + h * h * qq / 6.0) <= 8.0 * tol * den
    };
    // The leading term's count, then a few steps up (the bound falls as k grows).
    let first = (n / (8.0 * tol * s)).sqrt();
    if first.is_nan() || first >= kw as f64 {
        return kw;
    }
    let mut k = (first as usize).max(1);
    for _ in 0..4 {
        if k >= kw {
            return kw;
        }
        if fits(k) {
            return k;
        }
        k += 1;
    }
    while k < kw {
        if fits(k) {
            return k;
        }
        k += k / 4 + 1;
    }
    kw
}

#[cfg(test)]
mod tests;
