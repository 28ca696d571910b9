//! Flattening: curves to polylines under a strict flatness bound.
//!
//! # The guarantee
//! `tolerance` is the largest distance allowed between a curve and its polyline, in the units of
//! the path (pixels, after any transform, when called from the rasterizer). It holds for every
//! point of every segment in both directions (a symmetric Hausdorff bound), not on average: each
//! emitted chord's error is measured exactly (or bounded from above), never estimated.
//!
//! # How
//! Adaptive de Casteljau subdivision: the remaining part of the curve is split by de Casteljau at
//! a parameter step chosen from the error of the previous piece (error shrinks with the square of
//! the step), the piece is kept when its measured error is within the bound, and the step is
//! shortened when it is not. This places vertices where the curve bends, and makes chords whose
//! error is close to the bound, so fewer segments are needed than with fixed halving.
//!
//! The error of a piece against its chord:
//! - when every control point projects onto the chord between its end points, the curve does too
//!   (convex hull property), so its distance to the chord is its perpendicular distance, whose
//!   maximum is computed exactly (`h/2` for a quadratic whose control point is at height `h`; the
//!   extremum of `3t(1−t)((1−t)h₁ + t h₂)` for a cubic);
//! - otherwise (overshoot, loops, cusps) the parametric bound `|b(t) − ℓ(t)| ≤ n(n−1)/8 ·
//!   max|Δ²b_i|`, where `ℓ` is the chord parameterized linearly.
//!
//! [`uniform`] flattens by equal parameter steps instead, their number from a closed-form bound
//! under the same guarantee: more chords on strongly curved cubics, far less work per chord. The
//! glyph and path rasterizers use it (path fills keep the adaptive one, with clipping, for curves
//! reaching far outside the image).
//!
//! # Limits
//! At most [`MAX_SEGMENTS_PER_CURVE`] chords per curve and a bounded number of retries per chord,
//! so no curve, however hostile, can drive the subdivision deep; a curve that would need more
//! (over ~10¹⁰ px long at 0.25 px) gets its last chords with a larger error. The rasterizer clips
//! first (see [`flatten_clipped`]), so huge curves only refine where they cross the image.
//!
//! # Example
//! ```
//! use casteljau::flatten::flatten;
//! use casteljau::path::{Path, PathEl};
//!
//! // A quarter circle of radius 100 as one cubic, flattened within 0.01 units.
//! let path = Path::from_svg("M 100 0 C 100 55.23 55.23 100 0 100")?;
//! let mut points = Vec::new();
//! flatten(&path, 0.01, |el| match el {
//!     PathEl::MoveTo(p) | PathEl::LineTo(p) => points.push(p),
//!     _ => unreachable!("flatten gives lines only"),
//! });
//! assert!(points.len() > 10);
//! // Every vertex lies on the curve, so within the tolerance of the circle's own ~0.03 error.
//! assert!(points.iter().all(|p| (p.to_vec2().length() - 100.0).abs() < 0.05));
//! # Ok::<(), casteljau::path::PathError>(())
//! ```

pub mod uniform;

use crate::curve::{CubicBez, Line, QuadBez};
use crate::geom::{Point, Rect};
use crate::path::{Path, PathEl, Segment};

/// The share of the tolerance that bounds the chords of a quadratic, on every road that
/// flattens one (the proved road integrates a glyph's quadratics exactly instead). A chord
/// within `t` of its parabola leaves at most `⅔ · t` px² between them per pixel of arc, so at
/// half the default tolerance a TrueType glyph stays under 1/255 of the exact area before
/// rounding (`tests/integration/glyph_oracle.rs`), and a path's quadratics alike.
pub const QUAD_TOLERANCE_SHARE: f64 = 0.5;

/// The default tolerance for filling, in pixels: chosen so that glyph coverage stays within
/// 3/255 of the exact area in every pixel (see the README's accuracy table).
pub const DEFAULT_TOLERANCE: f64 = 0.005;

/// The most chords one curve is cut into.
pub const MAX_SEGMENTS_PER_CURVE: usize = 1 << 16;

/// Smallest tolerance accepted; smaller requests are raised to this.
pub const MIN_TOLERANCE: f64 = 1e-6;

/// Flatten a path into `MoveTo`, `LineTo` and `Close` elements, kurbo-style, with no
/// intermediate buffer. Open contours stay open.
pub fn flatten(path: &Path, tolerance: f64, mut callback: impl FnMut(PathEl)) {
    let tol = tolerance.max(MIN_TOLERANCE);
    let mut cur = Point::ZERO;
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                cur = p;
                callback(PathEl::MoveTo(p));
            }
            PathEl::LineTo(p) => {
                cur = p;
                callback(PathEl::LineTo(p));
            }
            PathEl::QuadTo(p1, p) => {
                flatten_quad(&QuadBez::new(cur, p1, p), tol, |q| {
                    callback(PathEl::LineTo(q))
                });
                cur = p;
            }
            PathEl::CubicTo(p1, p2, p) => {
                flatten_cubic(&CubicBez::new(cur, p1, p2, p), tol, |q| {
                    callback(PathEl::LineTo(q))
                });
                cur = p;
            }
            PathEl::Close => callback(PathEl::Close),
        }
    }
}

/// Flatten one quadratic: `callback` receives each vertex after the start, ending with `p2`.
pub fn flatten_quad(q: &QuadBez, tolerance: f64, callback: impl FnMut(Point)) {
    adaptive(*q, tolerance.max(MIN_TOLERANCE), None, callback);
}

/// Flatten one cubic: `callback` receives each vertex after the start, ending with `p3`.
pub fn flatten_cubic(c: &CubicBez, tolerance: f64, callback: impl FnMut(Point)) {
    adaptive(*c, tolerance.max(MIN_TOLERANCE), None, callback);
}

/// Flatten segments into lines `(from, to)` for filling. A piece of a curve whose control
/// points all lie outside `clip` is replaced by its chord: the region between the piece and its
/// chord lies in the control points' convex hull, outside `clip`, and both share end points, so
/// the coverage and winding of every point inside `clip` are unchanged.
pub fn flatten_clipped(
    segments: impl Iterator<Item = Segment>,
    tolerance: f64,
    clip: Option<Rect>,
    mut line: impl FnMut(Point, Point),
) {
    let tol = tolerance.max(MIN_TOLERANCE);
    for s in segments {
        match s {
            Segment::Line(l) => line(l.p0, l.p1),
            Segment::Quad(q) => {
                let mut prev = q.p0;
                adaptive(q, tol, clip, |p| {
                    line(prev, p);
                    prev = p;
                });
            }
            Segment::Cubic(c) => {
                let mut prev = c.p0;
                adaptive(c, tol, clip, |p| {
                    line(prev, p);
                    prev = p;
                });
            }
        }
    }
}

/// What the adaptive flattener needs of a curve.
trait Flattenable: Copy {
    fn end(&self) -> Point;
    fn split(&self, t: f64) -> (Self, Self);
    /// Upper bound (exact where the doc above says) on the distance to the chord.
    fn chord_error(&self) -> f64;
    fn control_box(&self) -> Rect;
}

impl Flattenable for QuadBez {
    fn end(&self) -> Point {
        self.p2
    }
    fn split(&self, t: f64) -> (Self, Self) {
        QuadBez::split(self, t)
    }
    #[inline]
    fn chord_error(&self) -> f64 {
        let chord = self.p2 - self.p0;
        let l2 = chord.length_squared();
        let v = self.p1 - self.p0;
        if l2 > 0.0 {
            let proj = v.dot(chord);
            if proj >= 0.0 && proj <= l2 {
                // Perpendicular height of p1 over the chord, halved.
                return 0.5 * v.cross(chord).abs() / l2.sqrt();
            }
        }
        0.25 * length(self.p0.to_vec2() - self.p1.to_vec2() * 2.0 + self.p2.to_vec2())
    }
    fn control_box(&self) -> Rect {
        Rect::from_point(self.p0)
            .union_point(self.p1)
            .union_point(self.p2)
    }
}

impl Flattenable for CubicBez {
    fn end(&self) -> Point {
        self.p3
    }
    fn split(&self, t: f64) -> (Self, Self) {
        CubicBez::split(self, t)
    }
    #[inline]
    fn chord_error(&self) -> f64 {
        let chord = self.p3 - self.p0;
        let l2 = chord.length_squared();
        let v1 = self.p1 - self.p0;
        let v2 = self.p2 - self.p0;
        if l2 > 0.0 {
            let (j1, j2) = (v1.dot(chord), v2.dot(chord));
            if j1 >= 0.0 && j1 <= l2 && j2 >= 0.0 && j2 <= l2 {
                let inv = 1.0 / l2.sqrt();
                let (h1, h2) = (v1.cross(chord) * inv, v2.cross(chord) * inv);
                return cubic_height(h1, h2);
            }
        }
        let a = self.p0.to_vec2() - self.p1.to_vec2() * 2.0 + self.p2.to_vec2();
        let b = self.p1.to_vec2() - self.p2.to_vec2() * 2.0 + self.p3.to_vec2();
        0.75 * length(a).max(length(b))
    }
    fn control_box(&self) -> Rect {
        Rect::from_point(self.p0)
            .union_point(self.p1)
            .union_point(self.p2)
            .union_point(self.p3)
    }
}

/// `|v|` by IEEE operations only, scaled so that the squares neither overflow nor underflow:
/// `f64::hypot` is libm's, which may round differently from one platform to another, and a
/// chord's error decides where the flattener cuts (so which pixels it draws).
fn length(v: crate::geom::Vec2) -> f64 {
    let m = v.x.abs().max(v.y.abs());
    if m == 0.0 || m.is_infinite() {
        return m;
    }
    let (x, y) = (v.x / m, v.y / m);
    m * (x * x + y * y).sqrt()
}

/// `max_{t∈[0,1]} |3t(1−t)((1−t) h1 + t h2)|`.
#[inline]
fn cubic_height(h1: f64, h2: f64) -> f64 {
    let f = |t: f64| (3.0 * t * (1.0 - t) * ((1.0 - t) * h1 + t * h2)).abs();
    if h1 == h2 {
        return 0.75 * h1.abs();
    }
    // f'(t)/3 = h1 + t(2h2 − 4h1) + t²(3h1 − 3h2)
    let (a, b, c) = (h1, 2.0 * h2 - 4.0 * h1, 3.0 * (h1 - h2));
    let mut m: f64 = 0.0;
    let disc = b * b - 4.0 * a * c;
    if disc >= 0.0 {
        let sq = disc.sqrt();
        for t in [(-b + sq) / (2.0 * c), (-b - sq) / (2.0 * c)] {
            if (0.0..=1.0).contains(&t) {
                m = m.max(f(t));
            }
        }
    }
    m
}

/// The greedy adaptive flattener shared by quadratics and cubics.
fn adaptive<C: Flattenable>(curve: C, tol: f64, clip: Option<Rect>, mut emit: impl FnMut(Point)) {
    let outside = |c: &C| clip.is_some_and(|r| !r.intersects(&c.control_box()));
    let err = curve.chord_error();
    if err <= tol || outside(&curve) || !err.is_finite() {
        emit(curve.end());
        return;
    }
    // Error shrinks about as the square of the parameter step.
    let mut step = (0.9 * (tol / err).sqrt()).min(1.0);
    let mut rest = curve;
    let mut t0 = 0.0f64;
    let mut count = 0usize;
    while t0 < 1.0 {
        count += 1;
        let remaining = 1.0 - t0;
        if step >= remaining || count >= MAX_SEGMENTS_PER_CURVE {
            // Try the whole remainder.
            let e = rest.chord_error();
            if e <= tol || outside(&rest) || count >= MAX_SEGMENTS_PER_CURVE {
                emit(curve.end());
                return;
            }
            step = remaining * (0.9 * (tol / e).sqrt()).min(0.5);
        }
        let mut s = step / remaining;
        let mut tries = 0;
        loop {
            let (piece, after) = rest.split(s);
            let e = piece.chord_error();
            tries += 1;
            if e <= tol || outside(&piece) || tries >= 24 {
                emit(piece.end());
                t0 += s * remaining;
                rest = after;
                // Grow the next step from this one's slack, at most doubling.
                let grow = if e > 0.0 {
                    (0.95 * (tol / e).sqrt()).min(2.0)
                } else {
                    2.0
                };
                step = (s * remaining * grow).max(f64::EPSILON);
                break;
            }
            s *= (0.9 * (tol / e).sqrt()).clamp(0.1, 0.9);
        }
    }
    emit(curve.end());
}

/// The distance from `p` to the polyline `pts` (for tests and tools).
pub fn distance_to_polyline(p: Point, pts: &[Point]) -> f64 {
    if pts.len() == 1 {
        return p.distance(pts[0]);
    }
    pts.windows(2)
        .map(|w| Line::new(w[0], w[1]).distance_to(p))
        .fold(f64::INFINITY, f64::min)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_quad(q: &QuadBez, tol: f64) -> Vec<Point> {
        let mut v = vec![q.p0];
        flatten_quad(q, tol, |p| v.push(p));
        v
    }

    #[test]
    fn straight_curve_is_one_segment() {
        let q = QuadBez::new(
            Point::new(0.0, 0.0),
            Point::new(5.0, 0.0),
            Point::new(10.0, 0.0),
        );
        assert_eq!(poly_quad(&q, 0.1).len(), 2);
    }

    #[test]
    fn overshooting_collinear_quad_is_followed() {
        // The curve runs out to x = 13.33 and back to 10: the chord alone is 3.33 off.
        let q = QuadBez::new(
            Point::new(0.0, 0.0),
            Point::new(20.0, 0.0),
            Point::new(10.0, 0.0),
        );
        let v = poly_quad(&q, 0.1);
        let maxx = v.iter().map(|p| p.x).fold(0.0, f64::max);
        assert!(maxx > 13.2, "{v:?}");
        for i in 0..=1000 {
            let p = q.eval(i as f64 / 1000.0);
            assert!(distance_to_polyline(p, &v) <= 0.1 + 1e-9);
        }
    }

    #[test]
    fn lengths_take_no_libm_and_survive_extremes() {
        let v = |x: f64, y: f64| crate::geom::Vec2::new(x, y);
        assert_eq!(length(v(3.0, 4.0)), 5.0);
        assert_eq!(length(v(0.0, 0.0)), 0.0);
        assert_eq!(length(v(-2.0, 0.0)), 2.0);
        // Squares of these would overflow or underflow.
        assert!((length(v(3e200, 4e200)) / 5e200 - 1.0).abs() < 1e-15);
        assert!((length(v(3e-200, 4e-200)) / 5e-200 - 1.0).abs() < 1e-15);
        assert_eq!(length(v(f64::INFINITY, f64::NAN)), f64::INFINITY);
        assert!(length(v(f64::NAN, 1.0)).is_nan());
        for (x, y) in [(1.0, 1e-8), (0.1, 0.7), (123.456, -78.9), (1e-3, 1e3)] {
            let got = length(v(x, y));
            assert!(
                (got - x.hypot(y)).abs() <= 2.0 * f64::EPSILON * got,
                "{x} {y}"
            );
        }
    }

    #[test]
    fn cubic_height_matches_sampling() {
        for (h1, h2) in [(1.0, 1.0), (1.0, -1.0), (2.0, 0.5), (-3.0, 0.0), (0.0, 0.0)] {
            let best = (0..=10000)
                .map(|i| {
                    let t = i as f64 / 10000.0;
                    (3.0 * t * (1.0 - t) * ((1.0 - t) * h1 + t * h2)).abs()
                })
                .fold(0.0, f64::max);
            assert!((cubic_height(h1, h2) - best).abs() < 1e-6, "{h1} {h2}");
        }
    }

    #[test]
    fn hostile_curve_terminates() {
        let c = CubicBez::new(
            Point::new(-1e30, 0.0),
            Point::new(1e30, 1e30),
            Point::new(-1e30, 1e30),
            Point::new(1e30, 0.0),
        );
        let mut n = 0;
        flatten_cubic(&c, 0.25, |_| n += 1);
        assert!(n <= MAX_SEGMENTS_PER_CURVE + 1);
    }
}
