//! Continuity of piecewise Bézier curves.

use super::{Bezier, PiecewiseCubic};
use crate::geom::{AffineSpace, VectorSpace};

/// How smoothly two consecutive segments join, from worst to best. Each level implies the ones
/// before it except that a C1 joint with a zero derivative is not G1 (no tangent direction).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Continuity {
    /// The segments do not meet.
    Discontinuous,
    /// They meet: `a_n = b_0`.
    C0,
    /// They meet with the same tangent direction: `a_n − a_{n−1}` and `b_1 − b_0` point the same
    /// way.
    G1,
    /// They meet with the same first derivative: `n (a_n − a_{n−1}) = m (b_1 − b_0)` (in the
    /// parameter the segments are given in).
    C1,
    /// They also have the same second derivative:
    /// `n(n−1)(a_n − 2a_{n−1} + a_{n−2}) = m(m−1)(b_2 − 2b_1 + b_0)`.
    C2,
}

impl core::fmt::Display for Continuity {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(match self {
            Continuity::Discontinuous => "discontinuous",
            Continuity::C0 => "C0",
            Continuity::G1 => "G1",
            Continuity::C1 => "C1",
            Continuity::C2 => "C2",
        })
    }
}

/// Classify the joint between segment `a` (ending) and `b` (starting), with control points of
/// any degrees ≥ 1. `ha` and `hb` are the parameter lengths the segments stand for (1.0 for
/// both unless the spline has non-uniform knots): derivatives are divided by them.
/// `tol` is relative: values agree when they differ by at most `tol · max(1, |x|, |y|)`.
pub fn classify_joint<P: AffineSpace>(a: &[P], b: &[P], ha: f64, hb: f64, tol: f64) -> Continuity {
    let (n, m) = (a.len() - 1, b.len() - 1);
    let close = |x: P::Vector, y: P::Vector| {
        let s = 1.0f64.max(x.length()).max(y.length());
        (x - y).length() <= tol * s
    };
    if !close(a[n].diff(b[0]), P::Vector::ZERO) {
        return Continuity::Discontinuous;
    }
    if n == 0 || m == 0 {
        return Continuity::C0;
    }
    let da = a[n].diff(a[n - 1]) * (n as f64 / ha);
    let db = b[1].diff(b[0]) * (m as f64 / hb);
    let (la, lb) = (da.length(), db.length());
    let g1 = la > 0.0 && lb > 0.0 && da.dot(db) >= (1.0 - tol) * la * lb;
    if !close(da, db) {
        return if g1 { Continuity::G1 } else { Continuity::C0 };
    }
    if n < 2 || m < 2 {
        return Continuity::C1;
    }
    let sa = (a[n].diff(a[n - 1]) - a[n - 1].diff(a[n - 2])) * ((n * (n - 1)) as f64 / (ha * ha));
    let sb = (b[2].diff(b[1]) - b[1].diff(b[0])) * ((m * (m - 1)) as f64 / (hb * hb));
    if close(sa, sb) {
        Continuity::C2
    } else {
        Continuity::C1
    }
}

/// Classify every joint of a chain of Bézier segments (unit parameter length each).
pub fn classify_joints<P: AffineSpace>(segments: &[Bezier<P>], tol: f64) -> Vec<Continuity> {
    segments
        .windows(2)
        .map(|w| classify_joint(w[0].points(), w[1].points(), 1.0, 1.0, tol))
        .collect()
}

impl<P: AffineSpace> PiecewiseCubic<P> {
    /// The continuity of each joint in the spline's own parameter (derivatives divided by the
    /// knot spacing of each segment; segments of zero knot length count as length 1).
    pub fn continuity(&self, tol: f64) -> Vec<Continuity> {
        let h = |i: usize| {
            let d = self.knots[i + 1] - self.knots[i];
            if d > 0.0 {
                d
            } else {
                1.0
            }
        };
        (0..self.segments.len().saturating_sub(1))
            .map(|i| {
                classify_joint(
                    &self.segments[i],
                    &self.segments[i + 1],
                    h(i),
                    h(i + 1),
                    tol,
                )
            })
            .collect()
    }
}

/// Make a chain C1 by moving each joint: with degrees `n` and `m` on either side, the joint
/// becomes `a_n = b_0 = (n a_{n−1} + m b_1) / (n + m)`, which is `½(a_{n−1} + b_1)` for equal
/// degrees. The control points beside the joints stay; a chain of one segment is unchanged.
pub fn make_c1<P: AffineSpace>(segments: &mut [Bezier<P>]) {
    for i in 1..segments.len() {
        let (n, m) = (segments[i - 1].degree(), segments[i].degree());
        let a = segments[i - 1].points()[n - 1];
        let b = segments[i].points()[1];
        let joint = a.lerp(b, m as f64 / (n + m) as f64);
        segments[i - 1].set_point(n, joint);
        segments[i].set_point(0, joint);
    }
}
