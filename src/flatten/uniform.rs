//! Uniform-parameter flattening with the count given by a closed-form bound.
//!
//! The adaptive flattener in the parent module makes the fewest chords; this one makes a few
//! more, but decides how many with one square root and evaluates each vertex directly, so it costs
//! a few nanoseconds per chord. The glyph rasterizer uses it, where curves are small and many.
//!
//! # The guarantee
//! For a degree-`n` Bézier cut at `k` equal parameter steps, every point of the curve is within
//! `n(n−1)/8 · max|Δ²P| / k²` of the polyline through the cut points, where `Δ²P` are the second
//! differences of the control points (the parametric bound, as in Wang's formula). For a quadratic
//! the chord's largest distance is exactly `|Δ²P| / (4k²)` (the midpoint of a parabola's arc is a
//! quarter of the control polygon's second difference from its chord), which is the bound used.
//! The count is the smallest `k` that keeps the bound within the tolerance, capped at
//! [`super::MAX_SEGMENTS_PER_CURVE`].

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
    let k = r.sqrt().ceil();
    if k >= MAX_SEGMENTS_PER_CURVE as f64 {
        MAX_SEGMENTS_PER_CURVE
    } else {
        k as usize
    }
}

/// `√(x² + y²)` with IEEE operations only (libm's `hypot` differs between platforms and is
/// slow); overflow gives infinity, which [`steps`] caps.
#[inline]
fn len(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// Chords of the quadratic `p0, p1, p2` within `tolerance`: calls `line_to` with each vertex after
/// `p0`, ending exactly at `p2`.
#[inline]
pub fn quad(p0: Point, p1: Point, p2: Point, tolerance: f64, mut line_to: impl FnMut(Point)) {
    let (ax, ay) = (p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let k = steps(0.25 * len(ax, ay), tolerance);
    let (bx, by) = (2.0 * (p1.x - p0.x), 2.0 * (p1.y - p0.y));
    let dt = 1.0 / k as f64;
    for i in 1..k {
        let t = i as f64 * dt;
        line_to(Point::new(
            (ax * t + bx) * t + p0.x,
            (ay * t + by) * t + p0.y,
        ));
    }
    line_to(p2);
}

/// Chords of the cubic `p0, p1, p2, p3` within `tolerance`, as [`quad`].
#[inline]
pub fn cubic(
    p0: Point,
    p1: Point,
    p2: Point,
    p3: Point,
    tolerance: f64,
    mut line_to: impl FnMut(Point),
) {
    let d0 = len(p0.x - 2.0 * p1.x + p2.x, p0.y - 2.0 * p1.y + p2.y);
    let d1 = len(p1.x - 2.0 * p2.x + p3.x, p1.y - 2.0 * p2.y + p3.y);
    let k = steps(0.75 * d0.max(d1), tolerance);
    // Power basis: p(t) = ((a t + b) t + c) t + p0.
    let cx = 3.0 * (p1.x - p0.x);
    let cy = 3.0 * (p1.y - p0.y);
    let bx = 3.0 * (p2.x - 2.0 * p1.x + p0.x);
    let by = 3.0 * (p2.y - 2.0 * p1.y + p0.y);
    let ax = p3.x - 3.0 * p2.x + 3.0 * p1.x - p0.x;
    let ay = p3.y - 3.0 * p2.y + 3.0 * p1.y - p0.y;
    let dt = 1.0 / k as f64;
    for i in 1..k {
        let t = i as f64 * dt;
        line_to(Point::new(
            ((ax * t + bx) * t + cx) * t + p0.x,
            ((ay * t + by) * t + cy) * t + p0.y,
        ));
    }
    line_to(p3);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::curve::{CubicBez, QuadBez};
    use crate::flatten::distance_to_polyline;

    fn check(pts: &[Point], eval: impl Fn(f64) -> Point, tol: f64) {
        for i in 0..=2000 {
            let p = eval(i as f64 / 2000.0);
            let d = distance_to_polyline(p, pts);
            assert!(d <= tol * (1.0 + 1e-9), "distance {d} > {tol}");
        }
    }

    #[test]
    fn quad_stays_within_tolerance() {
        let q = QuadBez::new(
            Point::new(0.0, 0.0),
            Point::new(50.0, 90.0),
            Point::new(100.0, 0.0),
        );
        for tol in [0.5, 0.05, 0.005] {
            let mut pts = vec![q.p0];
            quad(q.p0, q.p1, q.p2, tol, |p| pts.push(p));
            assert_eq!(*pts.last().unwrap(), q.p2);
            check(&pts, |t| q.eval(t), tol);
            // The count is the smallest the bound allows: one step fewer breaks the bound.
            let k = pts.len() - 1;
            let bound = 0.25 * 180.0 / ((k - 1) * (k - 1)) as f64;
            assert!(bound > tol);
        }
    }

    #[test]
    fn cubic_with_a_loop_stays_within_tolerance() {
        let c = CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(120.0, 80.0),
            Point::new(-20.0, 80.0),
            Point::new(100.0, 0.0),
        );
        for tol in [0.5, 0.05, 0.005] {
            let mut pts = vec![c.p0];
            cubic(c.p0, c.p1, c.p2, c.p3, tol, |p| pts.push(p));
            assert_eq!(*pts.last().unwrap(), c.p3);
            check(&pts, |t| c.eval(t), tol);
        }
    }

    #[test]
    fn degenerate_and_hostile_curves_are_bounded() {
        let p = Point::new(1.0, 1.0);
        let mut n = 0;
        quad(p, p, p, 0.01, |_| n += 1);
        assert_eq!(n, 1);
        let mut n = 0;
        let far = Point::new(1e300, -1e300);
        cubic(p, far, Point::new(-1e300, 1e300), p, 0.01, |_| n += 1);
        assert!(n <= MAX_SEGMENTS_PER_CURVE);
        let mut n = 0;
        quad(p, Point::new(f64::NAN, 0.0), p, 0.01, |_| n += 1);
        assert_eq!(n, 1);
    }
}
