//! Quadratic Bézier segments (TrueType outlines).

use super::{solve_quadratic, CubicBez};
use crate::geom::{Affine, Point, Rect, Vec2};

/// A quadratic Bézier segment `(1−t)² p0 + 2t(1−t) p1 + t² p2`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct QuadBez {
    /// Start point.
    pub p0: Point,
    /// Control point.
    pub p1: Point,
    /// End point.
    pub p2: Point,
}

impl QuadBez {
    /// A segment from its control points.
    pub const fn new(p0: Point, p1: Point, p2: Point) -> Self {
        QuadBez { p0, p1, p2 }
    }
    /// The point at `t`, by de Casteljau.
    #[inline]
    pub fn eval(&self, t: f64) -> Point {
        let a = self.p0.lerp(self.p1, t);
        let b = self.p1.lerp(self.p2, t);
        a.lerp(b, t)
    }
    /// The derivative at `t`: `2[(1−t)(p1 − p0) + t(p2 − p1)]`.
    pub fn deriv(&self, t: f64) -> Vec2 {
        ((self.p1 - self.p0) * (1.0 - t) + (self.p2 - self.p1) * t) * 2.0
    }
    /// Split at `t` by de Casteljau.
    pub fn split(&self, t: f64) -> (QuadBez, QuadBez) {
        let a = self.p0.lerp(self.p1, t);
        let b = self.p1.lerp(self.p2, t);
        let m = a.lerp(b, t);
        (QuadBez::new(self.p0, a, m), QuadBez::new(m, b, self.p2))
    }
    /// The part over `[t0, t1]`, reparameterized to `[0, 1]`.
    pub fn subsegment(&self, t0: f64, t1: f64) -> QuadBez {
        let p0 = self.eval(t0);
        let p2 = self.eval(t1);
        // The control point is where the end tangents meet: p0 + (t1 − t0)/2 · b'(t0).
        let p1 = p0 + self.deriv(t0) * (0.5 * (t1 - t0));
        QuadBez::new(p0, p1, p2)
    }
    /// The exact cubic with the same curve (degree elevation).
    pub fn to_cubic(&self) -> CubicBez {
        CubicBez::new(
            self.p0,
            self.p0.lerp(self.p1, 2.0 / 3.0),
            self.p2.lerp(self.p1, 2.0 / 3.0),
            self.p2,
        )
    }
    /// The tight bounding box.
    pub fn bounding_box(&self) -> Rect {
        let mut r = Rect::from_point(self.p0).union_point(self.p2);
        for t in self.extrema() {
            r = r.union_point(self.eval(t));
        }
        r
    }
    /// Parameters in `(0, 1)` where x or y has an extremum.
    pub fn extrema(&self) -> Vec<f64> {
        let a = self.p1 - self.p0;
        let b = self.p2 - self.p1;
        let mut out = Vec::new();
        for (ca, cb) in [(a.x, b.x), (a.y, b.y)] {
            // b'(t)/2 = a + t (b − a)
            for t in solve_quadratic(ca, cb - ca, 0.0) {
                if t > 0.0 && t < 1.0 {
                    out.push(t);
                }
            }
        }
        out
    }
    /// The segment transformed.
    pub fn transform(&self, a: &Affine) -> QuadBez {
        QuadBez::new(*a * self.p0, *a * self.p1, *a * self.p2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn subsegment_and_split_agree() {
        let q = QuadBez::new(
            Point::new(0.0, 0.0),
            Point::new(5.0, 10.0),
            Point::new(10.0, 0.0),
        );
        let (l, r) = q.split(0.3);
        let s = q.subsegment(0.0, 0.3);
        assert!((s.p1 - l.p1).length() < 1e-12);
        assert!((q.subsegment(0.3, 1.0).p1 - r.p1).length() < 1e-12);
        assert!((q.bounding_box().y1 - 5.0).abs() < 1e-12);
    }

    #[test]
    fn elevation_is_exact() {
        let q = QuadBez::new(
            Point::new(0.0, 0.0),
            Point::new(5.0, 10.0),
            Point::new(10.0, 3.0),
        );
        let c = q.to_cubic();
        for i in 0..=8 {
            let t = i as f64 / 8.0;
            assert!((q.eval(t) - c.eval(t)).length() < 1e-12);
        }
    }
}
