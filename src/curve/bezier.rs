//! Bézier curves of any degree over any affine space.

use super::roots::bernstein_roots;
use super::{bernstein_basis, check_finite, check_unit, matrix, CurveError};
use crate::geom::{AffineSpace, Point, Point3, Rect, VectorSpace};

/// A Bézier curve `b(t) = Σ_i B_i^n(t) b_i`, `t ∈ [0, 1]`, of degree `n = points.len() − 1`.
///
/// # Guarantees
/// - Every control point is finite.
/// - A curve built with [`Bezier::new`] has degree ≥ 1. Hodographs ([`Bezier::derivative`]) may
///   have degree 0: the derivative of a line is one constant vector.
#[derive(Clone, Debug, PartialEq)]
pub struct Bezier<P> {
    points: Vec<P>,
}

impl<P: AffineSpace> Bezier<P> {
    /// A curve from its control points `b_0 … b_n`.
    ///
    /// Errors: [`CurveError::DegreeZero`] for fewer than two points, [`CurveError::NonFinite`]
    /// for a NaN or infinite coordinate.
    pub fn new(points: Vec<P>) -> Result<Self, CurveError> {
        if points.len() < 2 {
            return Err(CurveError::DegreeZero);
        }
        check_finite(&points)?;
        Ok(Bezier { points })
    }

    /// The control points.
    pub fn points(&self) -> &[P] {
        &self.points
    }

    /// Replace control point `i` (crate-internal: callers keep the points finite).
    pub(crate) fn set_point(&mut self, i: usize, p: P) {
        self.points[i] = p;
    }

    /// The degree `n`.
    pub fn degree(&self) -> usize {
        self.points.len() - 1
    }

    /// Evaluate by the de Casteljau algorithm: repeated linear interpolation
    /// `b_i^r = (1−t) b_i^{r−1} + t b_{i+1}^{r−1}`. Numerically the most stable form.
    ///
    /// `t` outside `[0, 1]` extrapolates the polynomial; a non-finite `t` is an error.
    pub fn eval(&self, t: f64) -> Result<P, CurveError> {
        check_param(t)?;
        Ok(de_casteljau(&self.points, t))
    }

    /// Evaluate by the Bernstein form `Σ_i C(n,i) t^i (1−t)^(n−i) b_i`.
    pub fn eval_bernstein(&self, t: f64) -> Result<P, CurveError> {
        check_param(t)?;
        let w = bernstein_basis(self.degree(), t);
        Ok(combine(&self.points, &w))
    }

    /// Evaluate a cubic by the matrix form `[1 u u² u³] · β_Z · P`.
    ///
    /// Errors: [`CurveError::WrongDegree`] unless the degree is 3.
    pub fn eval_matrix(&self, t: f64) -> Result<P, CurveError> {
        check_param(t)?;
        let g: &[P; 4] =
            self.points
                .as_slice()
                .try_into()
                .map_err(|_| CurveError::WrongDegree {
                    needed: 3,
                    got: self.degree(),
                })?;
        Ok(matrix::eval_points(&matrix::BEZIER, g, t))
    }

    /// The hodograph `b'(t) = n Σ_i B_i^{n−1}(t) (b_{i+1} − b_i)`: a curve of degree `n − 1`
    /// over the vectors. The derivative of a degree-0 curve is the zero vector.
    pub fn derivative(&self) -> Bezier<P::Vector> {
        let n = self.points.len() - 1;
        if n == 0 {
            return Bezier {
                points: vec![<P::Vector as VectorSpace>::ZERO],
            };
        }
        let points = self
            .points
            .windows(2)
            .map(|w| w[1].diff(w[0]) * n as f64)
            .collect();
        Bezier { points }
    }

    /// The `k`-th derivative (`k ≥ 1`) as a curve of degree `max(n − k, 0)`; zero for `k > n`.
    ///
    /// Errors: [`CurveError::ParameterOutOfDomain`] for `k = 0`.
    pub fn nth_derivative(&self, k: usize) -> Result<Bezier<P::Vector>, CurveError> {
        if k == 0 {
            return Err(CurveError::ParameterOutOfDomain {
                name: "k",
                value: 0.0,
            });
        }
        let mut d = self.derivative();
        for _ in 1..k {
            d = d.derivative();
        }
        Ok(d)
    }

    /// The end tangents `b'(0) = n (b_1 − b_0)` and `b'(1) = n (b_n − b_{n−1})`.
    pub fn end_derivatives(&self) -> (P::Vector, P::Vector) {
        let n = self.points.len() - 1;
        let k = n as f64;
        (
            self.points[1].diff(self.points[0]) * k,
            self.points[n].diff(self.points[n - 1]) * k,
        )
    }

    /// The unit tangent at `t`. Where `b'(t)` vanishes (a cusp, or coincident control points at
    /// an end) the direction is the limit, taken from the first derivative that does not
    /// vanish.
    ///
    /// Errors: [`CurveError::Degenerate`] when all control points coincide.
    pub fn unit_tangent(&self, t: f64) -> Result<P::Vector, CurveError> {
        check_param(t)?;
        let mut d = self.derivative();
        let scale = self.control_extent().max(f64::MIN_POSITIVE);
        for _ in 0..self.degree() {
            let v = de_casteljau(&d.points, t);
            let len = v.length();
            if len > 1e-12 * scale {
                return Ok(v * (1.0 / len));
            }
            d = d.derivative();
        }
        Err(CurveError::Degenerate)
    }

    /// Split at `t ∈ [0, 1]` by de Casteljau: the left and right parts, each of the same degree.
    pub fn split(&self, t: f64) -> Result<(Bezier<P>, Bezier<P>), CurveError> {
        check_unit("t", t)?;
        let (l, r) = split_points(&self.points, t);
        Ok((Bezier { points: l }, Bezier { points: r }))
    }

    /// The two halves by the subdivision matrices (`H_Z1 · B`, `H_Z2 · B` for cubics; the
    /// degree-`n` analogues otherwise).
    pub fn subdivide_matrix(&self) -> (Bezier<P>, Bezier<P>) {
        let (l, r) = matrix::subdivision_matrices(self.degree(), 0.5);
        (
            Bezier {
                points: matrix::apply(&l, &self.points),
            },
            Bezier {
                points: matrix::apply(&r, &self.points),
            },
        )
    }

    /// The part of the curve over `[t0, t1] ⊆ [0, 1]`, reparameterized to `[0, 1]`.
    pub fn subsegment(&self, t0: f64, t1: f64) -> Result<Bezier<P>, CurveError> {
        check_unit("t0", t0)?;
        check_unit("t1", t1)?;
        if t1 < t0 {
            return Err(CurveError::ParameterOutOfDomain {
                name: "t1",
                value: t1,
            });
        }
        let (_, right) = split_points(&self.points, t0);
        if t0 >= 1.0 {
            return Ok(Bezier {
                points: vec![self.points[self.degree()]; self.points.len()],
            });
        }
        let s = (t1 - t0) / (1.0 - t0);
        let (left, _) = split_points(&right, s.clamp(0.0, 1.0));
        Ok(Bezier { points: left })
    }

    /// Degree elevation: the same curve with `n + 2` control points,
    /// `b'_i = (i/(n+1)) b_{i−1} + (1 − i/(n+1)) b_i`.
    pub fn elevate(&self) -> Bezier<P> {
        let n = self.degree();
        let m = (n + 1) as f64;
        let mut pts = Vec::with_capacity(n + 2);
        pts.push(self.points[0]);
        for i in 1..=n {
            let a = i as f64 / m;
            pts.push(self.points[i].lerp(self.points[i - 1], a));
        }
        pts.push(self.points[n]);
        Bezier { points: pts }
    }

    /// Largest distance of any control point from `b_0`: a size for relative tolerances.
    fn control_extent(&self) -> f64 {
        let o = self.points[0];
        self.points
            .iter()
            .map(|p| p.diff(o).length())
            .fold(0.0, f64::max)
    }
}

impl Bezier<Point> {
    /// The tight axis-aligned bounding box: the end points plus the curve at every root in
    /// `(0, 1)` of the derivative's x and y components.
    pub fn bounding_box(&self) -> Rect {
        let xs: Vec<f64> = self.points.iter().map(|p| p.x).collect();
        let ys: Vec<f64> = self.points.iter().map(|p| p.y).collect();
        let (x0, x1) = component_range(&xs);
        let (y0, y1) = component_range(&ys);
        Rect::new(x0, y0, x1, y1)
    }

    /// The convex hull of the control points, counter-clockwise in a y-up frame (Andrew's
    /// monotone chain). Collinear points on the hull's edges are left out.
    pub fn convex_hull(&self) -> Vec<Point> {
        convex_hull(&self.points)
    }
}

impl Bezier<Point3> {
    /// The tight axis-aligned bounding box as (minimum corner, maximum corner).
    pub fn bounding_box(&self) -> (Point3, Point3) {
        let get = |f: fn(&Point3) -> f64| -> (f64, f64) {
            let c: Vec<f64> = self.points.iter().map(f).collect();
            component_range(&c)
        };
        let (x0, x1) = get(|p| p.x);
        let (y0, y1) = get(|p| p.y);
        let (z0, z1) = get(|p| p.z);
        (Point3::new(x0, y0, z0), Point3::new(x1, y1, z1))
    }
}

impl Bezier<f64> {
    /// The exact range of a 1-D curve over `[0, 1]`.
    pub fn range(&self) -> (f64, f64) {
        component_range(&self.points)
    }
}

/// The range over `t ∈ [0, 1]` of the 1-D Bézier polynomial with control values `c`.
pub(crate) fn component_range(c: &[f64]) -> (f64, f64) {
    let n = c.len() - 1;
    let (mut lo, mut hi) = (c[0].min(c[n]), c[0].max(c[n]));
    if n >= 2 {
        let d: Vec<f64> = c.windows(2).map(|w| w[1] - w[0]).collect();
        for t in bernstein_roots(&d) {
            if t > 0.0 && t < 1.0 {
                let v = de_casteljau(c, t);
                lo = lo.min(v);
                hi = hi.max(v);
            }
        }
    }
    (lo, hi)
}

fn check_param(t: f64) -> Result<(), CurveError> {
    if t.is_finite() {
        Ok(())
    } else {
        Err(CurveError::ParameterOutOfDomain {
            name: "t",
            value: t,
        })
    }
}

/// de Casteljau evaluation of control points.
pub(crate) fn de_casteljau<P: AffineSpace>(pts: &[P], t: f64) -> P {
    let mut w: Vec<P> = pts.to_vec();
    let n = w.len();
    for r in 1..n {
        for i in 0..n - r {
            w[i] = w[i].lerp(w[i + 1], t);
        }
    }
    w[0]
}

/// de Casteljau split: left and right control points.
pub(crate) fn split_points<P: AffineSpace>(pts: &[P], t: f64) -> (Vec<P>, Vec<P>) {
    let n = pts.len();
    let mut w = pts.to_vec();
    let mut left = Vec::with_capacity(n);
    let mut right = vec![pts[0]; n];
    for k in 0..n {
        left.push(w[0]);
        right[n - 1 - k] = w[n - 1 - k];
        for i in 0..n - 1 - k {
            w[i] = w[i].lerp(w[i + 1], t);
        }
    }
    (left, right)
}

/// `Σ w_i p_i` for weights summing to one, as `p_0 + Σ w_i (p_i − p_0)`.
pub(crate) fn combine<P: AffineSpace>(pts: &[P], w: &[f64]) -> P {
    let o = pts[0];
    let mut v = <P::Vector as VectorSpace>::ZERO;
    for (p, wi) in pts.iter().zip(w).skip(1) {
        v = v + p.diff(o) * *wi;
    }
    o.translate(v)
}

/// Convex hull by Andrew's monotone chain.
pub(crate) fn convex_hull(pts: &[Point]) -> Vec<Point> {
    let mut p: Vec<Point> = pts.to_vec();
    p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    p.dedup();
    if p.len() < 3 {
        return p;
    }
    let cross = |o: Point, a: Point, b: Point| (a - o).cross(b - o);
    let chain = |it: &mut dyn Iterator<Item = Point>| {
        let mut h: Vec<Point> = Vec::new();
        for q in it {
            while h.len() >= 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
        h
    };
    let mut hull = chain(&mut p.iter().copied());
    hull.extend(chain(&mut p.iter().rev().copied()));
    hull
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cubic() -> Bezier<Point> {
        Bezier::new(vec![
            Point::new(0.0, 0.0),
            Point::new(1.0, 2.0),
            Point::new(3.0, 2.0),
            Point::new(4.0, 0.0),
        ])
        .unwrap()
    }

    #[test]
    fn rejects_bad_input() {
        assert_eq!(Bezier::new(vec![Point::ZERO]), Err(CurveError::DegreeZero));
        assert_eq!(
            Bezier::new(vec![Point::ZERO, Point::new(f64::NAN, 0.0)]),
            Err(CurveError::NonFinite { index: 1 })
        );
        assert!(cubic().eval(f64::NAN).is_err());
        assert!(cubic().split(1.5).is_err());
        let quad = Bezier::new(vec![0.0, 1.0, 0.0]).unwrap();
        assert_eq!(
            quad.eval_matrix(0.5),
            Err(CurveError::WrongDegree { needed: 3, got: 2 })
        );
    }

    #[test]
    fn end_tangent_property() {
        let c = cubic();
        let (d0, d1) = c.end_derivatives();
        let h = c.derivative();
        assert_eq!(de_casteljau(h.points(), 0.0), d0);
        assert_eq!(d0, (Point::new(1.0, 2.0) - Point::ZERO) * 3.0);
        assert_eq!(de_casteljau(h.points(), 1.0), d1);
    }

    #[test]
    fn tangent_at_coincident_end_uses_second_derivative() {
        let c = Bezier::new(vec![
            Point::new(0.0, 0.0),
            Point::new(0.0, 0.0),
            Point::new(1.0, 1.0),
            Point::new(2.0, 0.0),
        ])
        .unwrap();
        let t = c.unit_tangent(0.0).unwrap();
        assert!((t.x - t.y).abs() < 1e-12 && t.x > 0.0);
        let flat = Bezier::new(vec![Point::ZERO; 4]).unwrap();
        assert_eq!(flat.unit_tangent(0.5), Err(CurveError::Degenerate));
    }

    #[test]
    fn bounding_box_is_tight() {
        let b = cubic().bounding_box();
        assert_eq!((b.x0, b.x1, b.y0), (0.0, 4.0, 0.0));
        assert!((b.y1 - 1.5).abs() < 1e-12, "{b:?}");
    }

    #[test]
    fn hull_of_square_with_interior_point() {
        let h = convex_hull(&[
            Point::new(0.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.5, 0.5),
            Point::new(1.0, 1.0),
            Point::new(0.0, 1.0),
        ]);
        assert_eq!(h.len(), 4);
    }

    #[test]
    fn elevation_keeps_the_curve() {
        let c = cubic();
        let e = c.elevate();
        assert_eq!(e.degree(), 4);
        for i in 0..=10 {
            let t = i as f64 / 10.0;
            assert!((c.eval(t).unwrap() - e.eval(t).unwrap()).length() < 1e-12);
        }
    }

    #[test]
    fn subsegment_matches_evaluation() {
        let c = cubic();
        let s = c.subsegment(0.2, 0.7).unwrap();
        let p = s.eval(0.5).unwrap();
        assert!((p - c.eval(0.45).unwrap()).length() < 1e-12);
    }
}
