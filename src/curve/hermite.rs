//! Cubic Hermite interpolation.

use super::{check_finite, matrix, CurveError, PiecewiseCubic};
use crate::geom::{AffineSpace, VectorSpace};

/// The cubic Hermite basis functions at `u`:
/// `H0 = 2u³ − 3u² + 1`, `H1 = −2u³ + 3u²`, `H2 = u³ − 2u² + u`, `H3 = u³ − u²`,
/// weighting `p0`, `p1`, `d0`, `d1` (the columns of `β_H`).
pub fn hermite_basis(u: f64) -> [f64; 4] {
    matrix::weights(&matrix::HERMITE, u)
}

/// A cubic Hermite segment: `x(u) = H0 p0 + H1 p1 + H2 d0 + H3 d1`, `u ∈ [0, 1]`, with
/// `x(0) = p0`, `x(1) = p1`, `x'(0) = d0`, `x'(1) = d1`.
///
/// ```
/// use casteljau::curve::HermiteSegment;
/// use casteljau::geom::{Point, Vec2};
///
/// let h = HermiteSegment::new(Point::new(0.0, 0.0), Point::new(4.0, 0.0),
///                             Vec2::new(0.0, 8.0), Vec2::new(0.0, -8.0))?;
/// // At ½ the basis is [½, ½, ⅛, −⅛].
/// assert_eq!(h.eval(0.5), Point::new(2.0, 2.0));
/// // The same curve as Bézier control points: b₁ = p₀ + d₀/3, b₂ = p₁ − d₁/3.
/// assert_eq!(h.to_bezier()[1], Point::new(0.0, 8.0 / 3.0));
/// # Ok::<(), casteljau::curve::CurveError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HermiteSegment<P: AffineSpace> {
    /// Start point.
    pub p0: P,
    /// End point.
    pub p1: P,
    /// Derivative at the start, in the segment's parameter `u`.
    pub d0: P::Vector,
    /// Derivative at the end, in the segment's parameter `u`.
    pub d1: P::Vector,
}

impl<P: AffineSpace> HermiteSegment<P> {
    /// A segment from its end points and end derivatives.
    pub fn new(p0: P, p1: P, d0: P::Vector, d1: P::Vector) -> Result<Self, CurveError> {
        check_finite(&[p0, p1])?;
        if !d0.is_finite() {
            return Err(CurveError::NonFinite { index: 2 });
        }
        if !d1.is_finite() {
            return Err(CurveError::NonFinite { index: 3 });
        }
        Ok(HermiteSegment { p0, p1, d0, d1 })
    }

    /// The point at `u`.
    pub fn eval(&self, u: f64) -> P {
        let [_, h1, h2, h3] = hermite_basis(u);
        // H0 + H1 = 1, so H0 p0 + H1 p1 = p0 + H1 (p1 − p0).
        self.p0
            .translate(self.p1.diff(self.p0) * h1 + self.d0 * h2 + self.d1 * h3)
    }

    /// The derivative at `u`.
    pub fn deriv(&self, u: f64) -> P::Vector {
        let u2 = u * u;
        let dh1 = -6.0 * u2 + 6.0 * u;
        let dh2 = 3.0 * u2 - 4.0 * u + 1.0;
        let dh3 = 3.0 * u2 - 2.0 * u;
        self.p1.diff(self.p0) * dh1 + self.d0 * dh2 + self.d1 * dh3
    }

    /// The same curve as cubic Bézier control points: `b0 = p0`, `b1 = p0 + d0/3`,
    /// `b2 = p1 − d1/3`, `b3 = p1`.
    pub fn to_bezier(&self) -> [P; 4] {
        [
            self.p0,
            self.p0.translate(self.d0 * (1.0 / 3.0)),
            self.p1.translate(self.d1 * (-1.0 / 3.0)),
            self.p1,
        ]
    }
}

/// A piecewise cubic Hermite spline through `points[i]` with derivatives `derivatives[i]`;
/// segment `i` runs over the global parameter `s ∈ [i, i + 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct HermiteSpline<P: AffineSpace> {
    segments: Vec<HermiteSegment<P>>,
}

impl<P: AffineSpace> HermiteSpline<P> {
    /// A spline through the points with the given derivatives (one per point).
    ///
    /// Errors: fewer than two points, a length mismatch, or a non-finite value.
    pub fn new(points: &[P], derivatives: &[P::Vector]) -> Result<Self, CurveError> {
        if points.len() < 2 {
            return Err(CurveError::TooFewPoints {
                needed: 2,
                got: points.len(),
            });
        }
        if derivatives.len() != points.len() {
            return Err(CurveError::LengthMismatch {
                what: "derivatives",
                expected: points.len(),
                got: derivatives.len(),
            });
        }
        check_finite(points)?;
        if let Some(i) = derivatives.iter().position(|d| !d.is_finite()) {
            return Err(CurveError::NonFinite { index: i });
        }
        let segments = (0..points.len() - 1)
            .map(|i| HermiteSegment {
                p0: points[i],
                p1: points[i + 1],
                d0: derivatives[i],
                d1: derivatives[i + 1],
            })
            .collect();
        Ok(HermiteSpline { segments })
    }

    /// The segments.
    pub fn segments(&self) -> &[HermiteSegment<P>] {
        &self.segments
    }

    /// The point at global parameter `s ∈ [0, n − 1]`.
    pub fn eval(&self, s: f64) -> Result<P, CurveError> {
        let n = self.segments.len() as f64;
        if !(0.0..=n).contains(&s) {
            return Err(CurveError::ParameterOutOfDomain {
                name: "s",
                value: s,
            });
        }
        let i = (s.floor() as usize).min(self.segments.len() - 1);
        Ok(self.segments[i].eval(s - i as f64))
    }

    /// The spline as piecewise cubic Bézier segments.
    pub fn to_bezier(&self) -> PiecewiseCubic<P> {
        let knots = (0..=self.segments.len()).map(|i| i as f64).collect();
        PiecewiseCubic::new(self.segments.iter().map(|s| s.to_bezier()).collect(), knots)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::{Point, Vec2};

    #[test]
    fn basis_at_ends() {
        assert_eq!(hermite_basis(0.0), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(hermite_basis(1.0), [0.0, 1.0, 0.0, 0.0]);
        let [h0, h1, h2, h3] = hermite_basis(0.5);
        assert_eq!((h0, h1, h2, h3), (0.5, 0.5, 0.125, -0.125));
    }

    #[test]
    fn segment_interpolates_points_and_derivatives() {
        let s = HermiteSegment::new(
            Point::new(0.0, 0.0),
            Point::new(4.0, 1.0),
            Vec2::new(3.0, 3.0),
            Vec2::new(1.0, -2.0),
        )
        .unwrap();
        assert_eq!(s.eval(0.0), Point::new(0.0, 0.0));
        assert!((s.eval(1.0) - Point::new(4.0, 1.0)).length() < 1e-12);
        assert!((s.deriv(0.0) - Vec2::new(3.0, 3.0)).length() < 1e-12);
        assert!((s.deriv(1.0) - Vec2::new(1.0, -2.0)).length() < 1e-12);
        let b = super::super::CubicBez::new(
            s.to_bezier()[0],
            s.to_bezier()[1],
            s.to_bezier()[2],
            s.to_bezier()[3],
        );
        for i in 0..=10 {
            let u = i as f64 / 10.0;
            assert!((b.eval(u) - s.eval(u)).length() < 1e-12);
        }
    }

    #[test]
    fn one_dimensional_values() {
        let sp = HermiteSpline::new(&[0.0, 1.0, 0.0], &[0.0, 0.0, 0.0]).unwrap();
        assert_eq!(sp.eval(1.0).unwrap(), 1.0);
        assert_eq!(sp.eval(0.5).unwrap(), 0.5);
        assert!(sp.eval(2.5).is_err());
        assert!(HermiteSpline::new(&[0.0, 1.0], &[0.0]).is_err());
        assert!(HermiteSpline::new(&[0.0, f64::INFINITY], &[0.0, 0.0]).is_err());
    }
}
