//! Piecewise cubic Bézier curves: what splines produce.

use super::bezier::de_casteljau;
use super::CurveError;
use crate::geom::AffineSpace;

/// A chain of cubic Bézier segments, segment `i` joining `segments[i][3]` to
/// `segments[i + 1][0]`, with the knot values of the spline's own parameter: segment `i` covers
/// `[knots[i], knots[i + 1]]` (each segment's local `u ∈ [0, 1]` maps linearly onto it).
#[derive(Clone, Debug, PartialEq)]
pub struct PiecewiseCubic<P> {
    /// Control points of each segment.
    pub segments: Vec<[P; 4]>,
    /// `segments.len() + 1` non-decreasing knot values.
    pub knots: Vec<f64>,
}

impl<P: AffineSpace> PiecewiseCubic<P> {
    /// A chain from segments and knots.
    pub fn new(segments: Vec<[P; 4]>, knots: Vec<f64>) -> Self {
        debug_assert_eq!(knots.len(), segments.len() + 1);
        PiecewiseCubic { segments, knots }
    }

    /// The point at local parameter `u ∈ [0, 1]` of segment `i`.
    pub fn eval_segment(&self, i: usize, u: f64) -> Result<P, CurveError> {
        let seg = self
            .segments
            .get(i)
            .ok_or(CurveError::ParameterOutOfDomain {
                name: "segment",
                value: i as f64,
            })?;
        super::check_unit("u", u)?;
        Ok(de_casteljau(seg, u))
    }

    /// The point at the spline parameter `s ∈ [knots[0], knots[n]]`.
    pub fn eval(&self, s: f64) -> Result<P, CurveError> {
        let (first, last) = (self.knots[0], self.knots[self.knots.len() - 1]);
        if !(first..=last).contains(&s) {
            return Err(CurveError::ParameterOutOfDomain {
                name: "s",
                value: s,
            });
        }
        let i = self
            .knots
            .partition_point(|k| *k <= s)
            .saturating_sub(1)
            .min(self.segments.len() - 1);
        let (k0, k1) = (self.knots[i], self.knots[i + 1]);
        let u = if k1 > k0 {
            ((s - k0) / (k1 - k0)).clamp(0.0, 1.0)
        } else {
            0.0
        };
        Ok(de_casteljau(&self.segments[i], u))
    }
}
