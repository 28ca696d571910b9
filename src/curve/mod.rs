//! Curve mathematics: Bézier curves of any degree, cubic Hermite, Catmull-Rom and
//! Kochanek-Bartels splines, basis matrices, subdivision and continuity of piecewise curves.
//!
//! Everything here is generic over [`AffineSpace`](crate::geom::AffineSpace), so the same code
//! interpolates 1-D values (`f64`), 2-D points ([`Point`](crate::geom::Point)) and 3-D points
//! ([`Point3`](crate::geom::Point3)). The fast segment types that paths use ([`Line`],
//! [`QuadBez`], [`CubicBez`]) are 2-D only.
//!
//! Parameters run over `[0, 1]` per segment unless a function says otherwise. Formulas follow the
//! usual lecture notation: control points `b_0 … b_n`, Bernstein polynomials
//! `B_i^n(t) = C(n,i) t^i (1−t)^(n−i)`, and the basis matrices `β_Z` (Bézier), `β_H` (Hermite) and
//! `β_CR` (Catmull-Rom) acting on `[1 u u² u³]`.
//!
//! # Example
//! ```
//! use casteljau::curve::{Bezier, CatmullRom};
//! use casteljau::geom::Point;
//!
//! // A quadratic Bézier curve: its midpoint is ¼ b₀ + ½ b₁ + ¼ b₂.
//! let b = Bezier::new(vec![Point::new(0.0, 0.0), Point::new(2.0, 4.0), Point::new(4.0, 0.0)])?;
//! assert_eq!(b.eval(0.5)?, Point::new(2.0, 2.0));
//! let (left, right) = b.split(0.5)?;
//! assert_eq!(left.points()[2], right.points()[0]);
//!
//! // A centripetal Catmull-Rom spline through four points: three cubic segments, knots spaced by
//! // the square roots of the chord lengths (4, 9 and 25 here).
//! let pts = [(0.0, 0.0), (4.0, 0.0), (4.0, 9.0), (19.0, 29.0)].map(|(x, y)| Point::new(x, y));
//! let spline = CatmullRom::centripetal().build(&pts)?;
//! assert_eq!(spline.knots, vec![0.0, 2.0, 5.0, 10.0]);
//! assert_eq!(spline.eval(5.0)?, pts[2]);
//! # Ok::<(), casteljau::curve::CurveError>(())
//! ```

mod bernstein;
pub(crate) mod bezier;
mod catmull_rom;
mod continuity;
mod cubic;
mod hermite;
mod line;
pub mod matrix;
mod piecewise;
mod quad;
mod roots;

pub use bernstein::{bernstein, bernstein_basis, binomial};
pub use bezier::Bezier;
pub use catmull_rom::{CatmullRom, EndCondition, Parameterization};
pub use continuity::{classify_joint, classify_joints, make_c1, Continuity};
pub use cubic::CubicBez;
pub use hermite::{hermite_basis, HermiteSegment, HermiteSpline};
pub use line::Line;
pub use piecewise::PiecewiseCubic;
pub use quad::QuadBez;
pub use roots::{solve_cubic, solve_quadratic};

use core::fmt;

/// Why a curve could not be built or evaluated.
#[derive(Clone, Debug, PartialEq)]
pub enum CurveError {
    /// The scheme needs more points than it was given.
    TooFewPoints {
        /// How many the scheme needs at least.
        needed: usize,
        /// How many it was given.
        got: usize,
    },
    /// A coordinate or tangent is NaN or infinite; `index` is its position in the input.
    NonFinite {
        /// Position of the offending value in its input sequence.
        index: usize,
    },
    /// A Bézier curve needs at least two control points (degree ≥ 1).
    DegreeZero,
    /// A parameter lies outside the domain where the operation has meaning.
    ParameterOutOfDomain {
        /// The parameter's name.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// Two inputs that go together have different lengths.
    LengthMismatch {
        /// What the lengths are of.
        what: &'static str,
        /// Length of the first input.
        expected: usize,
        /// Length of the second input.
        got: usize,
    },
    /// Every derivative vanishes (all control points coincide): no tangent exists.
    Degenerate,
    /// The operation is only defined for another degree.
    WrongDegree {
        /// The degree the operation needs.
        needed: usize,
        /// The curve's degree.
        got: usize,
    },
}

impl fmt::Display for CurveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CurveError::TooFewPoints { needed, got } => {
                write!(f, "too few points: needs at least {needed}, got {got}")
            }
            CurveError::NonFinite { index } => write!(f, "non-finite value at index {index}"),
            CurveError::DegreeZero => {
                write!(
                    f,
                    "a Bézier curve needs at least 2 control points (degree ≥ 1)"
                )
            }
            CurveError::ParameterOutOfDomain { name, value } => {
                write!(f, "parameter {name} = {value} is outside its domain")
            }
            CurveError::LengthMismatch {
                what,
                expected,
                got,
            } => {
                write!(f, "{what}: expected {expected} values, got {got}")
            }
            CurveError::Degenerate => {
                write!(
                    f,
                    "degenerate curve: all control points coincide, no tangent exists"
                )
            }
            CurveError::WrongDegree { needed, got } => {
                write!(
                    f,
                    "this operation needs degree {needed}, the curve has degree {got}"
                )
            }
        }
    }
}

impl std::error::Error for CurveError {}

/// Check that every value is finite, naming the first one that is not.
pub(crate) fn check_finite<P: crate::geom::AffineSpace>(pts: &[P]) -> Result<(), CurveError> {
    match pts.iter().position(|p| !p.is_finite_point()) {
        Some(index) => Err(CurveError::NonFinite { index }),
        None => Ok(()),
    }
}

/// Check that `t` is finite and inside `[0, 1]`.
pub(crate) fn check_unit(name: &'static str, t: f64) -> Result<(), CurveError> {
    if (0.0..=1.0).contains(&t) {
        Ok(())
    } else {
        Err(CurveError::ParameterOutOfDomain { name, value: t })
    }
}
