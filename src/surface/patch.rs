//! Tensor-product Bézier patches.

use crate::curve::bezier::{de_casteljau, split_points};
use crate::curve::{bernstein_basis, classify_joint, matrix, Continuity};
use crate::geom::{AffineSpace, Point3, Vec3, VectorSpace};
use core::fmt;

/// Why a patch could not be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum SurfaceError {
    /// A degree of zero, or a control-point count that does not match the degrees.
    BadShape {
        /// Degree in u.
        m: usize,
        /// Degree in v.
        n: usize,
        /// Control points given.
        points: usize,
    },
    /// A control point is not finite; `index` is its position, row-major.
    NonFinite {
        /// Row-major index of the point.
        index: usize,
    },
    /// A parameter outside `[0, 1]` or not finite.
    ParameterOutOfDomain(f64),
    /// The operation is only defined for bicubic patches.
    NotBicubic,
}

impl fmt::Display for SurfaceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SurfaceError::BadShape { m, n, points } => {
                write!(
                    f,
                    "a {m}×{n} patch needs {} control points and degrees ≥ 1, got {points}",
                    (m + 1) * (n + 1)
                )
            }
            SurfaceError::NonFinite { index } => write!(f, "control point {index} is not finite"),
            SurfaceError::ParameterOutOfDomain(t) => write!(f, "parameter {t} is outside [0, 1]"),
            SurfaceError::NotBicubic => write!(f, "this operation needs a bicubic (3×3) patch"),
        }
    }
}

impl std::error::Error for SurfaceError {}

/// A tensor-product Bézier patch of degree `m × n`.
///
/// # Guarantees
/// Degrees are ≥ 1 and every control point is finite (for patches made by [`BezierPatch::new`];
/// derivative patches may have degree 0).
#[derive(Clone, Debug, PartialEq)]
pub struct BezierPatch<P = Point3> {
    m: usize,
    n: usize,
    pts: Vec<P>,
}

impl<P: AffineSpace> BezierPatch<P> {
    /// A patch from `(m+1)(n+1)` control points, row-major (`pts[i * (n + 1) + j] = b_ij`).
    pub fn new(m: usize, n: usize, pts: Vec<P>) -> Result<Self, SurfaceError> {
        if m == 0 || n == 0 || pts.len() != (m + 1) * (n + 1) {
            return Err(SurfaceError::BadShape {
                m,
                n,
                points: pts.len(),
            });
        }
        if let Some(index) = pts.iter().position(|p| !p.is_finite_point()) {
            return Err(SurfaceError::NonFinite { index });
        }
        Ok(BezierPatch { m, n, pts })
    }

    /// Degrees `(m, n)`.
    pub fn degrees(&self) -> (usize, usize) {
        (self.m, self.n)
    }
    /// Control point `b_ij`.
    pub fn control(&self, i: usize, j: usize) -> P {
        self.pts[i * (self.n + 1) + j]
    }
    /// All control points, row-major.
    pub fn controls(&self) -> &[P] {
        &self.pts
    }
    /// Row `i` (the points `b_i0 … b_in`, a curve in v).
    pub fn row(&self, i: usize) -> Vec<P> {
        self.pts[i * (self.n + 1)..(i + 1) * (self.n + 1)].to_vec()
    }
    /// Column `j` (the points `b_0j … b_mj`, a curve in u).
    pub fn column(&self, j: usize) -> Vec<P> {
        (0..=self.m).map(|i| self.control(i, j)).collect()
    }

    fn check(u: f64, v: f64) -> Result<(), SurfaceError> {
        for t in [u, v] {
            if !(0.0..=1.0).contains(&t) {
                return Err(SurfaceError::ParameterOutOfDomain(t));
            }
        }
        Ok(())
    }

    /// Separable de Casteljau: the `n + 1` column curves in u give, at `u`, the control points
    /// of the "moving" curve in v, evaluated at `v`.
    pub fn eval(&self, u: f64, v: f64) -> Result<P, SurfaceError> {
        Self::check(u, v)?;
        Ok(self.eval_unchecked(u, v))
    }

    pub(crate) fn eval_unchecked(&self, u: f64, v: f64) -> P {
        if let Some(b) = self.bicubic() {
            // The common case on the stack: four column cubics, then the moving cubic.
            let col = |j: usize| cubic_at([b[j], b[4 + j], b[8 + j], b[12 + j]], u);
            return cubic_at([col(0), col(1), col(2), col(3)], v);
        }
        let moving: Vec<P> = (0..=self.n)
            .map(|j| de_casteljau(&self.column(j), u))
            .collect();
        de_casteljau(&moving, v)
    }

    /// The 16 control points of a bicubic patch, row-major, or `None` for other degrees.
    #[inline]
    fn bicubic(&self) -> Option<&[P; 16]> {
        if (self.m, self.n) == (3, 3) {
            self.pts.as_slice().try_into().ok()
        } else {
            None
        }
    }

    /// The Bernstein tensor form `Σ_i Σ_j b_ij B_i^m(u) B_j^n(v)`.
    pub fn eval_bernstein(&self, u: f64, v: f64) -> Result<P, SurfaceError> {
        Self::check(u, v)?;
        let (bu, bv) = (bernstein_basis(self.m, u), bernstein_basis(self.n, v));
        let o = self.pts[0];
        let mut acc = <P::Vector as VectorSpace>::ZERO;
        for (i, wi) in bu.iter().enumerate() {
            for (j, wj) in bv.iter().enumerate() {
                acc = acc + self.control(i, j).diff(o) * (wi * wj);
            }
        }
        Ok(o.translate(acc))
    }

    /// The matrix form `[1 u u² u³] · β_Z · P · β_Zᵀ · [1 v v² v³]ᵀ` (bicubic patches only).
    pub fn eval_matrix(&self, u: f64, v: f64) -> Result<P, SurfaceError> {
        Self::check(u, v)?;
        if (self.m, self.n) != (3, 3) {
            return Err(SurfaceError::NotBicubic);
        }
        let wu = matrix::weights(&matrix::BEZIER, u);
        let wv = matrix::weights(&matrix::BEZIER, v);
        let o = self.pts[0];
        let mut acc = <P::Vector as VectorSpace>::ZERO;
        for (i, wi) in wu.iter().enumerate() {
            for (j, wj) in wv.iter().enumerate() {
                acc = acc + self.control(i, j).diff(o) * (wi * wj);
            }
        }
        Ok(o.translate(acc))
    }

    /// Evaluation by repeated subdivision at ½: the sub-patch holding `(u, v)` is kept,
    /// `levels` times, and the centre of its control mesh is returned; the mesh converges to
    /// the surface point (the error halves with each level; 48 levels reach f64 precision).
    pub fn eval_subdivision(&self, u: f64, v: f64, levels: u32) -> Result<P, SurfaceError> {
        Self::check(u, v)?;
        let (mut p, mut u, mut v) = (self.clone(), u, v);
        for _ in 0..levels {
            let [p00, p01, p10, p11] = p.subdivide();
            let (left_u, left_v) = (u < 0.5, v < 0.5);
            p = match (left_u, left_v) {
                (true, true) => p00,
                (true, false) => p01,
                (false, true) => p10,
                (false, false) => p11,
            };
            u = if left_u { 2.0 * u } else { 2.0 * u - 1.0 };
            v = if left_v { 2.0 * v } else { 2.0 * v - 1.0 };
        }
        // At the end the mesh is tiny: its bilinear corner interpolation at (u, v).
        let (m, n) = (p.m, p.n);
        let a = p.control(0, 0).lerp(p.control(0, n), v);
        let b = p.control(m, 0).lerp(p.control(m, n), v);
        Ok(a.lerp(b, u))
    }

    /// Split at `u = t`: the parts over `[0, t]` and `[t, 1]` in u.
    pub fn split_u(&self, t: f64) -> Result<(Self, Self), SurfaceError> {
        Self::check(t, 0.0)?;
        let (mut a, mut b) = (self.pts.clone(), self.pts.clone());
        for j in 0..=self.n {
            let (l, r) = split_points(&self.column(j), t);
            for i in 0..=self.m {
                a[i * (self.n + 1) + j] = l[i];
                b[i * (self.n + 1) + j] = r[i];
            }
        }
        Ok((self.with_points(a), self.with_points(b)))
    }

    /// A patch of this one's degrees with other control points.
    fn with_points(&self, pts: Vec<P>) -> Self {
        BezierPatch {
            m: self.m,
            n: self.n,
            pts,
        }
    }

    /// Split at `v = t`.
    pub fn split_v(&self, t: f64) -> Result<(Self, Self), SurfaceError> {
        Self::check(0.0, t)?;
        let (mut a, mut b) = (
            Vec::with_capacity(self.pts.len()),
            Vec::with_capacity(self.pts.len()),
        );
        for i in 0..=self.m {
            let (l, r) = split_points(&self.row(i), t);
            a.extend(l);
            b.extend(r);
        }
        Ok((self.with_points(a), self.with_points(b)))
    }

    /// The four quarters at `u = v = ½`: `[P_11, P_12, P_21, P_22]` with the first index the
    /// half in u. Computed with the subdivision matrices: rows by `H_Z1`/`H_Z2` (the halves in
    /// u), then columns (the halves in v), so `P_21 = H_Z2 · P · H_Z1ᵀ`.
    pub fn subdivide(&self) -> [Self; 4] {
        let (l_u, r_u) = matrix::subdivision_matrices(self.m, 0.5);
        let (l_v, r_v) = matrix::subdivision_matrices(self.n, 0.5);
        let apply_rows = |h: &[Vec<f64>]| -> Vec<P> {
            // New row i = Σ_k h[i][k] · row k, done column by column.
            let mut out = self.pts.clone();
            for j in 0..=self.n {
                let col = matrix::apply(h, &self.column(j));
                for i in 0..=self.m {
                    out[i * (self.n + 1) + j] = col[i];
                }
            }
            out
        };
        let apply_cols = |pts: &[P], h: &[Vec<f64>]| -> Vec<P> {
            let mut out = Vec::with_capacity(pts.len());
            for i in 0..=self.m {
                out.extend(matrix::apply(
                    h,
                    &pts[i * (self.n + 1)..(i + 1) * (self.n + 1)],
                ));
            }
            out
        };
        let (top, bottom) = (apply_rows(&l_u), apply_rows(&r_u));
        let mk = |pts: Vec<P>| BezierPatch {
            m: self.m,
            n: self.n,
            pts,
        };
        [
            mk(apply_cols(&top, &l_v)),
            mk(apply_cols(&top, &r_v)),
            mk(apply_cols(&bottom, &l_v)),
            mk(apply_cols(&bottom, &r_v)),
        ]
    }

    /// The part over `[u0, u1] × [v0, v1]`, reparameterized to `[0, 1]²`.
    pub fn subpatch(&self, u0: f64, u1: f64, v0: f64, v1: f64) -> Result<Self, SurfaceError> {
        let cut = |p: &Self, a: f64, b: f64, along_u: bool| -> Result<Self, SurfaceError> {
            let split = |p: &Self, t: f64| if along_u { p.split_u(t) } else { p.split_v(t) };
            let (_, right) = if a > 0.0 {
                split(p, a)?
            } else {
                (p.clone(), p.clone())
            };
            if b >= 1.0 {
                return Ok(right);
            }
            let s = if a < 1.0 {
                ((b - a) / (1.0 - a)).clamp(0.0, 1.0)
            } else {
                0.0
            };
            Ok(split(&right, s)?.0)
        };
        Self::check(u0, v0)?;
        Self::check(u1, v1)?;
        let p = cut(self, u0, u1, true)?;
        cut(&p, v0, v1, false)
    }

    /// The patch of `∂x/∂u`: `m (b_{i+1,j} − b_ij)`, degree `(m − 1) × n`.
    pub fn derivative_u(&self) -> BezierPatch<P::Vector> {
        let (m, n) = (self.m, self.n);
        let mut pts = Vec::with_capacity(m * (n + 1));
        for i in 0..m {
            for j in 0..=n {
                pts.push(self.control(i + 1, j).diff(self.control(i, j)) * m as f64);
            }
        }
        BezierPatch { m: m - 1, n, pts }
    }

    /// The patch of `∂x/∂v`: `n (b_{i,j+1} − b_ij)`, degree `m × (n − 1)` (zero for a patch of
    /// degree 0 in v, as derivative patches can be).
    pub fn derivative_v(&self) -> BezierPatch<P::Vector> {
        let (m, n) = (self.m, self.n);
        if n == 0 {
            return BezierPatch {
                m,
                n: 0,
                pts: vec![<P::Vector as VectorSpace>::ZERO; m + 1],
            };
        }
        let mut pts = Vec::with_capacity((m + 1) * n);
        for i in 0..=m {
            for j in 0..n {
                pts.push(self.control(i, j + 1).diff(self.control(i, j)) * n as f64);
            }
        }
        BezierPatch { m, n: n - 1, pts }
    }

    /// Apply a map to every control point (an affine map gives the transformed surface).
    pub fn map<Q: AffineSpace>(&self, f: impl Fn(P) -> Q) -> BezierPatch<Q> {
        BezierPatch {
            m: self.m,
            n: self.n,
            pts: self.pts.iter().map(|p| f(*p)).collect(),
        }
    }
}

/// de Casteljau on four points.
#[inline]
fn cubic_at<P: AffineSpace>(p: [P; 4], t: f64) -> P {
    let (a, b, c) = (p[0].lerp(p[1], t), p[1].lerp(p[2], t), p[2].lerp(p[3], t));
    let (d, e) = (a.lerp(b, t), b.lerp(c, t));
    d.lerp(e, t)
}

/// de Casteljau on three points.
#[inline]
fn quad_at<P: AffineSpace>(p: [P; 3], t: f64) -> P {
    let (a, b) = (p[0].lerp(p[1], t), p[1].lerp(p[2], t));
    a.lerp(b, t)
}

/// Evaluate a derivative patch, whose degrees may be zero.
fn eval_vec(p: &BezierPatch<Vec3>, u: f64, v: f64) -> Vec3 {
    let moving: Vec<Vec3> = (0..=p.n).map(|j| de_casteljau(&p.column(j), u)).collect();
    de_casteljau(&moving, v)
}

impl BezierPatch<Point3> {
    /// `t_u = ∂x/∂u` at `(u, v)`.
    pub fn tangent_u(&self, u: f64, v: f64) -> Vec3 {
        if let Some(b) = self.bicubic() {
            // The hodograph in u, on the stack: 3(b_{i+1,j} − b_ij), quadratic in u.
            let d = |i: usize, j: usize| (b[(i + 1) * 4 + j] - b[i * 4 + j]) * 3.0;
            let col = |j: usize| quad_at([d(0, j), d(1, j), d(2, j)], u);
            return cubic_at([col(0), col(1), col(2), col(3)], v);
        }
        eval_vec(&self.derivative_u(), u, v)
    }
    /// `t_v = ∂x/∂v` at `(u, v)`.
    pub fn tangent_v(&self, u: f64, v: f64) -> Vec3 {
        if let Some(b) = self.bicubic() {
            let d = |i: usize, j: usize| (b[i * 4 + j + 1] - b[i * 4 + j]) * 3.0;
            let col = |j: usize| cubic_at([d(0, j), d(1, j), d(2, j), d(3, j)], u);
            return quad_at([col(0), col(1), col(2)], v);
        }
        eval_vec(&self.derivative_v(), u, v)
    }

    /// The unit normal `(t_u × t_v) / |t_u × t_v|`. Where that cross product vanishes (a row or
    /// column of control points collapsed to one point, as at the teapot's lid knob and bottom
    /// centre) the normal is the limit from nearby derivatives: first `t_u × ∂t_v/∂u` or
    /// `∂t_u/∂v × t_v` (the mixed derivative stands in for the vanishing tangent), then the
    /// normal a short step towards the patch centre. Never NaN: a patch collapsed to a point
    /// everywhere has no normal and gives +z.
    pub fn normal(&self, u: f64, v: f64) -> Vec3 {
        let (u, v) = (u.clamp(0.0, 1.0), v.clamp(0.0, 1.0));
        let scale = self.extent().max(f64::MIN_POSITIVE);
        let eps = 1e-10 * scale * scale;
        let (tu, tv) = (self.tangent_u(u, v), self.tangent_v(u, v));
        let n = tu.cross(tv);
        if n.length() > eps {
            return n * (1.0 / n.length());
        }
        let duv = eval_vec(&self.derivative_u().derivative_v(), u, v);
        for c in [tu.cross(duv), duv.cross(tv)] {
            // The sign follows t_u × t_v just inside the patch.
            if c.length() > eps {
                let inside = self.normal_nearby(u, v, 1e-6);
                let c = c * (1.0 / c.length());
                return match inside {
                    Some(d) if d.dot(c) < 0.0 => -c,
                    _ => c,
                };
            }
        }
        self.normal_nearby(u, v, 1e-4)
            .or_else(|| self.normal_nearby(u, v, 1e-2))
            .unwrap_or(Vec3::new(0.0, 0.0, 1.0))
    }

    /// `t_u × t_v`, normalized, a step `h` from `(u, v)` towards the patch centre.
    fn normal_nearby(&self, u: f64, v: f64, h: f64) -> Option<Vec3> {
        let (u2, v2) = (u + (0.5 - u).signum() * h, v + (0.5 - v).signum() * h);
        self.tangent_u(u2, v2)
            .cross(self.tangent_v(u2, v2))
            .normalize()
    }

    fn extent(&self) -> f64 {
        let o = self.pts[0];
        self.pts
            .iter()
            .map(|p| (*p - o).length())
            .fold(0.0, f64::max)
    }

    /// Continuity across the boundary where this patch's `u = 1` edge meets `next`'s `u = 0`
    /// edge (same degree in v, columns matched in order): the worst over the columns of the
    /// curve joint. C0: the boundary curves are shared; G1: the control points across the
    /// boundary are collinear; C1: collinear and equally spaced (after the degree factors).
    pub fn continuity_u(&self, next: &BezierPatch, tol: f64) -> Continuity {
        if self.n != next.n {
            return Continuity::Discontinuous;
        }
        (0..=self.n)
            .map(|j| classify_joint(&self.column(j), &next.column(j), 1.0, 1.0, tol))
            .min()
            .unwrap_or(Continuity::Discontinuous)
    }

    /// Continuity across this patch's `v = 1` edge and `next`'s `v = 0` edge.
    pub fn continuity_v(&self, next: &BezierPatch, tol: f64) -> Continuity {
        if self.m != next.m {
            return Continuity::Discontinuous;
        }
        (0..=self.m)
            .map(|i| classify_joint(&self.row(i), &next.row(i), 1.0, 1.0, tol))
            .min()
            .unwrap_or(Continuity::Discontinuous)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wavy() -> BezierPatch {
        let mut pts = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                pts.push(Point3::new(
                    i as f64,
                    j as f64,
                    ((i * 7 + j * 3) % 5) as f64 * 0.3,
                ));
            }
        }
        BezierPatch::new(3, 3, pts).unwrap()
    }

    #[test]
    fn bad_patches_are_refused() {
        assert!(BezierPatch::new(3, 3, vec![Point3::ZERO; 15]).is_err());
        assert!(BezierPatch::new(0, 3, vec![Point3::ZERO; 4]).is_err());
        let mut pts = vec![Point3::ZERO; 16];
        pts[5].y = f64::NAN;
        assert_eq!(
            BezierPatch::new(3, 3, pts),
            Err(SurfaceError::NonFinite { index: 5 })
        );
        assert!(wavy().eval(1.5, 0.0).is_err());
        let quad = BezierPatch::new(2, 2, vec![Point3::ZERO; 9]).unwrap();
        assert_eq!(quad.eval_matrix(0.5, 0.5), Err(SurfaceError::NotBicubic));
    }

    #[test]
    fn tangents_match_finite_differences() {
        let p = wavy();
        let (u, v, h) = (0.3, 0.6, 1e-6);
        let fd = (p.eval(u + h, v).unwrap() - p.eval(u - h, v).unwrap()) * (0.5 / h);
        assert!((fd - p.tangent_u(u, v)).length() < 1e-5);
        let fd = (p.eval(u, v + h).unwrap() - p.eval(u, v - h).unwrap()) * (0.5 / h);
        assert!((fd - p.tangent_v(u, v)).length() < 1e-5);
        let n = p.normal(u, v);
        assert!((n.length() - 1.0).abs() < 1e-12 && n.dot(p.tangent_u(u, v)).abs() < 1e-9);
    }

    #[test]
    fn collapsed_row_has_a_finite_limit_normal() {
        // A cone-like patch: row 0 collapsed to the apex.
        let mut pts = Vec::new();
        for i in 0..4 {
            for j in 0..4 {
                let r = i as f64;
                let a = j as f64 * 0.5;
                pts.push(Point3::new(r * a.cos(), r * a.sin(), -r));
            }
        }
        let p = BezierPatch::new(3, 3, pts).unwrap();
        for v in [0.0, 0.3, 1.0] {
            let n = p.normal(0.0, v);
            assert!(n.x.is_finite() && (n.length() - 1.0).abs() < 1e-9, "{n:?}");
            let near = p.normal(1e-3, v);
            assert!(n.dot(near) > 0.99, "{n:?} vs {near:?}");
        }
        let flat = BezierPatch::new(1, 1, vec![Point3::ZERO; 4]).unwrap();
        assert_eq!(flat.normal(0.5, 0.5), Vec3::new(0.0, 0.0, 1.0));
    }
}
