//! 2-D affine transforms.

use super::{Point, Vec2};
use core::ops::Mul;

/// A 2-D affine transform `[a c e; b d f; 0 0 1]`, the same order as SVG's `matrix(a b c d e f)`:
/// `x' = a·x + c·y + e`, `y' = b·x + d·y + f`. Angles are in radians.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Affine(pub [f64; 6]);

impl Affine {
    /// The identity.
    pub const IDENTITY: Affine = Affine([1.0, 0.0, 0.0, 1.0, 0.0, 0.0]);
    /// A translation.
    pub const fn translate(dx: f64, dy: f64) -> Affine {
        Affine([1.0, 0.0, 0.0, 1.0, dx, dy])
    }
    /// A scale about the origin.
    pub const fn scale(sx: f64, sy: f64) -> Affine {
        Affine([sx, 0.0, 0.0, sy, 0.0, 0.0])
    }
    /// A rotation about the origin by `radians` (counter-clockwise in a y-up frame, clockwise on
    /// a y-down screen).
    pub fn rotate(radians: f64) -> Affine {
        let (s, c) = radians.sin_cos();
        Affine([c, s, -s, c, 0.0, 0.0])
    }
    /// The six coefficients `[a, b, c, d, e, f]`.
    pub const fn coeffs(&self) -> [f64; 6] {
        self.0
    }
    /// Apply to a vector (no translation).
    #[inline]
    pub fn apply_vec(&self, v: Vec2) -> Vec2 {
        let [a, b, c, d, _, _] = self.0;
        Vec2::new(a * v.x + c * v.y, b * v.x + d * v.y)
    }
    /// The determinant of the linear part.
    pub fn determinant(&self) -> f64 {
        let [a, b, c, d, _, _] = self.0;
        a * d - b * c
    }
    /// The inverse, or `None` when singular or non-finite.
    pub fn inverse(&self) -> Option<Affine> {
        let [a, b, c, d, e, f] = self.0;
        let det = self.determinant();
        if det == 0.0 || !det.is_finite() {
            return None;
        }
        let i = 1.0 / det;
        let inv = Affine([
            d * i,
            -b * i,
            -c * i,
            a * i,
            (c * f - d * e) * i,
            (b * e - a * f) * i,
        ]);
        inv.is_finite().then_some(inv)
    }
    /// True when every coefficient is finite.
    pub fn is_finite(&self) -> bool {
        self.0.iter().all(|v| v.is_finite())
    }
    /// The largest factor by which this transform can stretch a length.
    pub fn max_scale(&self) -> f64 {
        let [a, b, c, d, _, _] = self.0;
        // Largest singular value of [[a, c], [b, d]].
        let s1 = a * a + b * b + c * c + d * d;
        let det = a * d - b * c;
        let disc = (s1 * s1 - 4.0 * det * det).max(0.0).sqrt();
        (0.5 * (s1 + disc)).sqrt()
    }
}

impl Default for Affine {
    fn default() -> Self {
        Affine::IDENTITY
    }
}

impl Mul<Point> for Affine {
    type Output = Point;
    #[inline]
    fn mul(self, p: Point) -> Point {
        let [a, b, c, d, e, f] = self.0;
        Point::new(a * p.x + c * p.y + e, b * p.x + d * p.y + f)
    }
}

impl Mul for Affine {
    type Output = Affine;
    /// `(self * other) * p == self * (other * p)`.
    fn mul(self, o: Affine) -> Affine {
        let [a, b, c, d, e, f] = self.0;
        let [a2, b2, c2, d2, e2, f2] = o.0;
        Affine([
            a * a2 + c * b2,
            b * a2 + d * b2,
            a * c2 + c * d2,
            b * c2 + d * d2,
            a * e2 + c * f2 + e,
            b * e2 + d * f2 + f,
        ])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compose_applies_right_first() {
        let t = Affine::translate(10.0, 0.0) * Affine::scale(2.0, 2.0);
        assert_eq!(t * Point::new(1.0, 1.0), Point::new(12.0, 2.0));
    }

    #[test]
    fn inverse_round_trips() {
        let t = Affine([2.0, 0.5, -0.3, 1.5, 4.0, -7.0]);
        let p = Point::new(3.0, -2.0);
        let q = t.inverse().unwrap() * (t * p);
        assert!((q - p).length() < 1e-12);
        assert!(Affine::scale(0.0, 1.0).inverse().is_none());
    }

    #[test]
    fn max_scale_of_rotation_scale() {
        let t = Affine::rotate(0.7) * Affine::scale(3.0, 0.5);
        assert!((t.max_scale() - 3.0).abs() < 1e-12);
    }
}
