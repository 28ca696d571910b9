//! Cubic Bézier segments (CFF outlines, SVG paths).

use super::{matrix, solve_quadratic};
use crate::geom::{Affine, Point, Rect, Vec2};

/// A cubic Bézier segment `Σ_i B_i^3(t) p_i`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CubicBez {
    /// Start point.
    pub p0: Point,
    /// First control point.
    pub p1: Point,
    /// Second control point.
    pub p2: Point,
    /// End point.
    pub p3: Point,
}

impl CubicBez {
    /// A segment from its control points.
    pub const fn new(p0: Point, p1: Point, p2: Point, p3: Point) -> Self {
        CubicBez { p0, p1, p2, p3 }
    }
    /// The control points as an array.
    pub const fn points(&self) -> [Point; 4] {
        [self.p0, self.p1, self.p2, self.p3]
    }
    /// The point at `t`, by de Casteljau.
    #[inline]
    pub fn eval(&self, t: f64) -> Point {
        let a = self.p0.lerp(self.p1, t);
        let b = self.p1.lerp(self.p2, t);
        let c = self.p2.lerp(self.p3, t);
        let d = a.lerp(b, t);
        let e = b.lerp(c, t);
        d.lerp(e, t)
    }
    /// The point at `t` by the matrix form `[1 u u² u³] · β_Z · P`.
    pub fn eval_matrix(&self, t: f64) -> Point {
        matrix::eval_points(&matrix::BEZIER, &self.points(), t)
    }
    /// The derivative at `t`.
    pub fn deriv(&self, t: f64) -> Vec2 {
        let a = self.p1 - self.p0;
        let b = self.p2 - self.p1;
        let c = self.p3 - self.p2;
        let s = 1.0 - t;
        (a * (s * s) + b * (2.0 * s * t) + c * (t * t)) * 3.0
    }
    /// Split at `t` by de Casteljau.
    pub fn split(&self, t: f64) -> (CubicBez, CubicBez) {
        let a = self.p0.lerp(self.p1, t);
        let b = self.p1.lerp(self.p2, t);
        let c = self.p2.lerp(self.p3, t);
        let d = a.lerp(b, t);
        let e = b.lerp(c, t);
        let m = d.lerp(e, t);
        (
            CubicBez::new(self.p0, a, d, m),
            CubicBez::new(m, e, c, self.p3),
        )
    }
    /// The part over `[t0, t1]`, reparameterized to `[0, 1]` (end points and scaled tangents).
    pub fn subsegment(&self, t0: f64, t1: f64) -> CubicBez {
        let p0 = self.eval(t0);
        let p3 = self.eval(t1);
        let s = (t1 - t0) / 3.0;
        // Second-order term needs the tangent at both ends; these are exact for a cubic.
        let p1 = p0 + self.deriv(t0) * s;
        let p2 = p3 - self.deriv(t1) * s;
        CubicBez::new(p0, p1, p2, p3)
    }
    /// Parameters in `(0, 1)` where x or y has an extremum.
    pub fn extrema(&self) -> Vec<f64> {
        let a = self.p1 - self.p0;
        let b = self.p2 - self.p1;
        let c = self.p3 - self.p2;
        let mut out = Vec::new();
        for (ca, cb, cc) in [(a.x, b.x, c.x), (a.y, b.y, c.y)] {
            // b'(t)/3 = a(1−t)² + 2b t(1−t) + c t² = a + 2(b − a) t + (a − 2b + c) t²
            for t in solve_quadratic(ca, 2.0 * (cb - ca), ca - 2.0 * cb + cc) {
                if t > 0.0 && t < 1.0 {
                    out.push(t);
                }
            }
        }
        out
    }
    /// The tight bounding box.
    pub fn bounding_box(&self) -> Rect {
        let mut r = Rect::from_point(self.p0).union_point(self.p3);
        for t in self.extrema() {
            r = r.union_point(self.eval(t));
        }
        r
    }
    /// The segment transformed.
    pub fn transform(&self, a: &Affine) -> CubicBez {
        CubicBez::new(*a * self.p0, *a * self.p1, *a * self.p2, *a * self.p3)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrix_and_de_casteljau_agree() {
        let c = CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(1.0, 3.0),
            Point::new(4.0, -2.0),
            Point::new(5.0, 1.0),
        );
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            assert!((c.eval(t) - c.eval_matrix(t)).length() < 1e-12);
        }
        let s = c.subsegment(0.25, 0.75);
        assert!((s.eval(0.5) - c.eval(0.5)).length() < 1e-12);
        let (l, _) = c.split(0.25);
        assert!((c.subsegment(0.0, 0.25).p2 - l.p2).length() < 1e-12);
    }
}
