//! Geometry values: points, vectors, affine transforms and rectangles.
//!
//! # Float type
//! Geometry and curve mathematics use `f64`. Curve algebra (de Casteljau, Bernstein and matrix
//! evaluation, subdivision matrices, Catmull-Rom knot spacing) loses several bits per operation, and
//! users call it directly with coordinates in font units, pixels or scene units of any magnitude;
//! `f64` keeps the three evaluation forms within a relative 1e-9 of each other. The rasterizer's
//! per-cell accumulation is `f32` (see [`crate::raster`]): its values are bounded by the image size.
//!
//! # Conventions
//! Points are plain coordinates with no built-in orientation. Paths, images and glyph bitmaps in
//! this crate are y-down pixels unless a function says otherwise (fonts are y-up font units until
//! [`crate::font`] converts them).
//!
//! Points and vectors are distinct types: point − point is a vector, point + vector is a point.
//! The traits [`VectorSpace`] and [`AffineSpace`] let curves interpolate 1-D values (`f64`), 2-D
//! points ([`Point`]) and 3-D points ([`Point3`]) with the same code.
//!
//! # Example
//! ```
//! use casteljau::geom::{Affine, Point, Vec2};
//!
//! let p = Point::new(1.0, 2.0);
//! let v: Vec2 = Point::new(4.0, 6.0) - p; // point − point is a vector
//! assert_eq!(v.length(), 5.0);
//! // Transforms compose right to left, in SVG's matrix order: scale first, then translate.
//! let t = Affine::translate(10.0, 0.0) * Affine::scale(2.0, 2.0);
//! assert_eq!(t * p, Point::new(12.0, 4.0));
//! assert_eq!(t.inverse().unwrap() * Point::new(12.0, 4.0), p);
//! ```

mod affine;
mod point;
mod point3;
mod rect;

pub use affine::Affine;
pub use point::{Point, Vec2};
pub use point3::{Point3, Vec3};
pub use rect::Rect;

use core::ops::{Add, Mul, Neg, Sub};

/// A real vector space: what derivatives, tangents and differences of points live in.
pub trait VectorSpace:
    Copy
    + core::fmt::Debug
    + PartialEq
    + Add<Output = Self>
    + Sub<Output = Self>
    + Neg<Output = Self>
    + Mul<f64, Output = Self>
{
    /// The zero vector.
    const ZERO: Self;
    /// The Euclidean inner product.
    fn dot(self, other: Self) -> f64;
    /// The Euclidean length.
    fn length(self) -> f64 {
        self.dot(self).sqrt()
    }
    /// True when every component is finite.
    fn is_finite(self) -> bool;
}

/// An affine space over a [`VectorSpace`]: the control points of curves.
///
/// Only affine combinations (weights summing to one) of points make sense; every evaluation in
/// [`crate::curve`] is written as one, which is why curves are affine-invariant.
pub trait AffineSpace: Copy + core::fmt::Debug + PartialEq {
    /// The vectors between points of this space.
    type Vector: VectorSpace + AffineSpace<Vector = Self::Vector>;
    /// `self − origin`.
    fn diff(self, origin: Self) -> Self::Vector;
    /// `self + v`.
    fn translate(self, v: Self::Vector) -> Self;
    /// True when every coordinate is finite.
    fn is_finite_point(self) -> bool;
    /// Linear interpolation `(1 − t)·self + t·other`.
    #[inline]
    fn lerp(self, other: Self, t: f64) -> Self {
        self.translate(other.diff(self) * t)
    }
    /// Euclidean distance between two points.
    #[inline]
    fn distance(self, other: Self) -> f64 {
        self.diff(other).length()
    }
}

impl VectorSpace for f64 {
    const ZERO: Self = 0.0;
    #[inline]
    fn dot(self, other: Self) -> f64 {
        self * other
    }
    #[inline]
    fn length(self) -> f64 {
        self.abs()
    }
    #[inline]
    fn is_finite(self) -> bool {
        f64::is_finite(self)
    }
}

impl AffineSpace for f64 {
    type Vector = f64;
    #[inline]
    fn diff(self, origin: Self) -> f64 {
        self - origin
    }
    #[inline]
    fn translate(self, v: f64) -> Self {
        self + v
    }
    #[inline]
    fn is_finite_point(self) -> bool {
        self.is_finite()
    }
}

macro_rules! vector_as_affine {
    ($t:ty) => {
        impl AffineSpace for $t {
            type Vector = $t;
            #[inline]
            fn diff(self, origin: Self) -> $t {
                self - origin
            }
            #[inline]
            fn translate(self, v: $t) -> Self {
                self + v
            }
            #[inline]
            fn is_finite_point(self) -> bool {
                VectorSpace::is_finite(self)
            }
        }
    };
}
vector_as_affine!(Vec2);
vector_as_affine!(Vec3);
