//! Bézier surfaces: tensor-product patches of any degree over 3-D points, their evaluation
//! (four ways), tangents and normals, subdivision, continuity across boundaries, adaptive
//! tessellation, and a renderer that draws them through the crate's rasterizer.
//!
//! # Conventions
//! A patch of degree `m × n` has control points `b_ij`, `i = 0..=m` along `u` (rows) and
//! `j = 0..=n` along `v` (columns), and `x(u, v) = Σ_i Σ_j b_ij B_i^m(u) B_j^n(v)` over
//! `(u, v) ∈ [0, 1]²`. World space is right-handed and z-up (as the Utah teapot's data).
//!
//! # Example
//! ```
//! use casteljau::geom::{AffineSpace, Point3};
//! use casteljau::surface::BezierPatch;
//!
//! // A bilinear patch (degree 1 × 1): a saddle over the unit square.
//! let saddle = BezierPatch::new(1, 1, vec![
//!     Point3::new(0.0, 0.0, 0.0), Point3::new(0.0, 1.0, 1.0),
//!     Point3::new(1.0, 0.0, 1.0), Point3::new(1.0, 1.0, 0.0),
//! ])?;
//! assert_eq!(saddle.eval(0.5, 0.5)?, Point3::new(0.5, 0.5, 0.5));
//! // The four evaluations agree.
//! let (a, b) = (saddle.eval(0.25, 0.75)?, saddle.eval_bernstein(0.25, 0.75)?);
//! assert!(a.distance(b) < 1e-12);
//! # Ok::<(), casteljau::surface::SurfaceError>(())
//! ```

mod bpt;
mod camera;
mod patch;
pub mod render;
mod tessellate;

pub use bpt::{parse_bpt, BptError};
pub use patch::{BezierPatch, SurfaceError};
pub use tessellate::{tessellate, Mesh};
