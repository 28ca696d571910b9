//! Exact-area anti-aliased fills.
//!
//! # What it computes
//! For each pixel `[x, x+1] × [y, y+1]` (y-down), the area of the part of the pixel inside the
//! shape, under the non-zero or even-odd rule, as linear 8-bit coverage (`round(255 · area)`),
//! for overlapping and self-intersecting outlines too. Curves are flattened first
//! ([`crate::flatten`]), so for paths with curves the result is exact for the polyline, which is
//! within the tolerance of the curve; the quadratics of proved glyphs are integrated exactly.
//!
//! # The public API
//! - [`fill_mask`] and [`fill_mask_with_tolerance`]: a path into a [`Mask`] of coverage;
//!   [`crate::image::Pixmap::fill_path`] composites the same coverage into a pixmap.
//! - [`Scratch`]: the buffers every fill reuses, for callers that rasterize many glyphs.
//! - [`winding_is_zero_or_one`]: the proof the fills run once per outline, for users who analyse
//!   outlines of [`BezierPiece`]s.
//!
//! # How
//! Several roads compute the same coverage at different costs: accumulation of area and cover
//! into a dense buffer when the outline is proved to have windings 0 and 1 only; the boundary of
//! the inside, with crossings found exactly on an integer grid, when it overlaps itself; a proof
//! pixel by pixel with the unproved pixels computed on their own; and a scanline rasterizer with
//! exact clusters, whose memory grows with the width only. One module (`raster/road.rs`) decides
//! which runs; `docs/rasterizer.md` has the table, the conditions and the tests that prove each
//! exact.
//!
//! # Robustness
//! Every coordinate is clipped in `f64` before it becomes a cell index: paths partly or wholly
//! outside the image, coordinates of 1e30, slivers and zero-area paths cannot write out of bounds
//! or loop. Output is deterministic: the same input gives the same bytes on every run and
//! platform (no FMA contraction, no platform-dependent paths).
//!
//! # Example
//! ```
//! use casteljau::geom::Affine;
//! use casteljau::path::Path;
//! use casteljau::raster::{fill_mask, FillRule};
//!
//! // A triangle covering half of a 4 × 4 image: the pixels along its diagonal are half covered,
//! // the others full or empty, exactly.
//! let tri = Path::from_svg("M 0 0 L 4 0 L 4 4 Z").unwrap();
//! let mask = fill_mask(&tri, &Affine::IDENTITY, FillRule::NonZero, 4, 4).unwrap();
//! assert_eq!(mask.get(3, 0), 255);
//! assert_eq!(mask.get(2, 2), 128); // round(255 × ½)
//! assert_eq!(mask.get(0, 3), 0);
//! // Two overlapping squares count once under the non-zero rule and cancel under even-odd.
//! let two = Path::from_svg("M 0 0 H 4 V 4 H 0 Z M 0 0 H 4 V 4 H 0 Z").unwrap();
//! let nonzero = fill_mask(&two, &Affine::IDENTITY, FillRule::NonZero, 4, 4).unwrap();
//! let evenodd = fill_mask(&two, &Affine::IDENTITY, FillRule::EvenOdd, 4, 4).unwrap();
//! assert!(nonzero.data.iter().all(|&c| c == 255));
//! assert!(evenodd.data.iter().all(|&c| c == 0));
//! ```

mod aliased;
mod bands;
mod boundary;
mod clip;
mod dense;
pub(crate) mod memory;
mod proof;
mod recorded;
mod road;
mod rows;
#[cfg(test)]
mod tests;
mod unproved;

use crate::flatten::DEFAULT_TOLERANCE;
use crate::geom::Affine;
use crate::path::Path;
#[cfg(test)]
pub(crate) use bands::BAND_PIXELS;
use core::fmt;
pub(crate) use dense::LineSink;
#[cfg(test)]
pub(crate) use dense::DENSE_MAX_PIXELS;
pub(crate) use dense::RUN_MIN;
pub(crate) use dense::{DenseRasterizer, RowSink};
pub(crate) use proof::refine_until_proved;
#[cfg(test)]
pub(crate) use proof::split_half;
pub use proof::{winding_is_zero_or_one, BezierPiece};
pub(crate) use recorded::Recorded;
#[cfg(test)]
pub(crate) use road::fill_contours;
#[cfg(test)]
pub(crate) use road::fill_path_into;
pub use road::Scratch;
pub(crate) use road::{fill_outline, proof_pays, with_scratch, Lines, OutlineProof};
pub(crate) use road::{fill_path_painted, fill_path_rows};
pub(crate) use rows::Rasterizer;
pub(crate) use rows::SpanSink;

/// How winding numbers map to inside and outside.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FillRule {
    /// Inside where the winding number is not zero.
    #[default]
    NonZero,
    /// Inside where the winding number is odd.
    EvenOdd,
}

/// Why a raster could not be made.
#[derive(Clone, Debug, PartialEq)]
pub enum RasterError {
    /// Width or height is zero.
    ZeroSize,
    /// The size is too large to allocate (over [`MAX_DIMENSION`] on a side, or the buffer would
    /// overflow `usize` or [`MAX_PIXELS`]).
    TooLarge {
        /// Requested width.
        width: u64,
        /// Requested height.
        height: u64,
    },
    /// A transform or tolerance is not finite, or a point is not once transformed (it
    /// overflows).
    NonFinite,
    /// A mask's size is not the image's.
    MaskSize {
        /// The image's width and height.
        expected: (u32, u32),
        /// The mask's.
        got: (u32, u32),
    },
    /// A pixel buffer's length does not match its size.
    WrongLength {
        /// Bytes needed.
        expected: u64,
        /// Bytes given.
        got: u64,
    },
}

impl fmt::Display for RasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RasterError::ZeroSize => write!(f, "image size must be at least 1×1"),
            RasterError::TooLarge { width, height } => {
                write!(f, "image size {width}×{height} is too large to allocate")
            }
            RasterError::WrongLength { expected, got } => {
                write!(
                    f,
                    "pixel data of {got} bytes for an image that needs {expected}"
                )
            }
            RasterError::MaskSize { expected, got } => write!(
                f,
                "a mask of {}×{} for an image of {}×{}",
                got.0, got.1, expected.0, expected.1
            ),
            RasterError::NonFinite => write!(
                f,
                "transform or tolerance is not finite, or a point overflows under the transform"
            ),
        }
    }
}

impl std::error::Error for RasterError {}

impl RasterError {
    /// [`RasterError::TooLarge`] for a `width × height` image.
    pub(crate) fn too_large(width: u32, height: u32) -> RasterError {
        RasterError::TooLarge {
            width: width as u64,
            height: height as u64,
        }
    }
}

/// The largest width or height accepted.
pub const MAX_DIMENSION: u32 = 1 << 16;
/// The largest pixel count accepted for a whole image (a 1 GiB RGBA pixmap).
pub const MAX_PIXELS: u64 = 1 << 28;

/// Check a size for a whole-image buffer.
pub fn check_size(width: u32, height: u32) -> Result<(), RasterError> {
    if width == 0 || height == 0 {
        return Err(RasterError::ZeroSize);
    }
    if width > MAX_DIMENSION
        || height > MAX_DIMENSION
        || (width as u64) * (height as u64) > MAX_PIXELS
    {
        return Err(RasterError::too_large(width, height));
    }
    Ok(())
}

/// An 8-bit coverage mask, row-major, `width × height`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Mask {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Coverage, 0 = outside, 255 = fully inside.
    pub data: Vec<u8>,
}

impl Mask {
    /// An empty (all-zero) mask; errors for zero or too-large sizes.
    pub fn new(width: u32, height: u32) -> Result<Mask, RasterError> {
        check_size(width, height)?;
        let data = memory::zeroed(width as usize * height as usize)
            .map_err(|_| RasterError::too_large(width, height))?;
        Ok(Mask {
            width,
            height,
            data,
        })
    }
    /// Coverage at a pixel, or 0 outside.
    pub fn get(&self, x: u32, y: u32) -> u8 {
        if x < self.width && y < self.height {
            self.data[y as usize * self.width as usize + x as usize]
        } else {
            0
        }
    }
    /// The mask of a path (mapped to pixels by `transform`): the exact area of the path in
    /// each pixel when `anti_alias`, else 255 where a pixel's centre is inside.
    ///
    /// ```
    /// use casteljau::{Affine, FillRule, Mask, Path};
    ///
    /// let half = Path::from_svg("M 0 0 H 2.5 V 4 H 0 Z").unwrap();
    /// let m = Mask::from_path(4, 4, &half, FillRule::NonZero, true, &Affine::IDENTITY).unwrap();
    /// assert_eq!((m.get(1, 1), m.get(2, 1), m.get(3, 1)), (255, 128, 0));
    /// let crisp = Mask::from_path(4, 4, &half, FillRule::NonZero, false, &Affine::IDENTITY)
    ///     .unwrap();
    /// assert_eq!((crisp.get(1, 1), crisp.get(2, 1), crisp.get(3, 1)), (255, 0, 0));
    /// ```
    pub fn from_path(
        width: u32,
        height: u32,
        path: &Path,
        rule: FillRule,
        anti_alias: bool,
        transform: &Affine,
    ) -> Result<Mask, RasterError> {
        if anti_alias {
            return fill_mask(path, transform, rule, width, height);
        }
        let mut m = Mask::new(width, height)?;
        let w = width as usize;
        fill_path_painted(
            path,
            transform,
            rule,
            DEFAULT_TOLERANCE,
            false,
            width,
            height,
            &mut SpanSink(
                |y: u32, x0: u32, cov: &[u8]| {
                    let o = y as usize * w + x0 as usize;
                    m.data[o..o + cov.len()].copy_from_slice(cov);
                },
                Vec::new(),
            ),
        )?;
        Ok(m)
    }

    /// The mask of a pixmap: its alpha, or its luminance (SVG's `mask-type: luminance`,
    /// `0.2125 R + 0.7154 G + 0.0721 B` of the premultiplied sRGB-encoded values, which is
    /// the straight colour's luminance times alpha).
    ///
    /// ```
    /// use casteljau::{Color, Mask, MaskType, Pixmap};
    ///
    /// let mut px = Pixmap::new(1, 1).unwrap();
    /// px.fill(Color::rgba(255, 255, 255, 128));
    /// assert_eq!(Mask::from_pixmap(&px, MaskType::Alpha).data, [128]);
    /// // White at half alpha: luminance 1 times alpha ½.
    /// assert_eq!(Mask::from_pixmap(&px, MaskType::Luminance).data, [128]);
    /// ```
    pub fn from_pixmap(pixmap: &crate::image::Pixmap, kind: MaskType) -> Mask {
        let data = pixmap
            .data()
            .chunks_exact(4)
            .map(|p| match kind {
                MaskType::Alpha => p[3],
                MaskType::Luminance => {
                    let l = 0.2125 * p[0] as f32 + 0.7154 * p[1] as f32 + 0.0721 * p[2] as f32;
                    (l + 0.5).min(255.0) as u8
                }
            })
            .collect();
        Mask {
            width: pixmap.width(),
            height: pixmap.height(),
            data,
        }
    }

    /// Intersect with another mask of the same size: each value becomes the product of the
    /// two, `a · b / 255` rounded.
    ///
    /// ```
    /// use casteljau::Mask;
    ///
    /// let mut a = Mask::new(2, 1).unwrap();
    /// a.data.copy_from_slice(&[255, 128]);
    /// let mut b = a.clone();
    /// b.data.copy_from_slice(&[64, 128]);
    /// a.intersect(&b).unwrap();
    /// assert_eq!(a.data, [64, 64]);
    /// assert!(a.intersect(&Mask::new(1, 1).unwrap()).is_err());
    /// ```
    pub fn intersect(&mut self, other: &Mask) -> Result<(), RasterError> {
        self.check_size(other.width, other.height)?;
        for (a, &b) in self.data.iter_mut().zip(&other.data) {
            *a = crate::image::div255(*a as u32 * b as u32);
        }
        Ok(())
    }

    /// Unite with another mask of the same size: each value becomes `a + b − a · b / 255`
    /// rounded, the coverage of either (a clip path of several shapes).
    ///
    /// ```
    /// use casteljau::Mask;
    ///
    /// let mut a = Mask::new(2, 1).unwrap();
    /// a.data.copy_from_slice(&[255, 128]);
    /// let mut b = a.clone();
    /// b.data.copy_from_slice(&[64, 128]);
    /// a.union(&b).unwrap();
    /// assert_eq!(a.data, [255, 192]);
    /// assert!(a.union(&Mask::new(1, 1).unwrap()).is_err());
    /// ```
    pub fn union(&mut self, other: &Mask) -> Result<(), RasterError> {
        self.check_size(other.width, other.height)?;
        for (a, &b) in self.data.iter_mut().zip(&other.data) {
            let (x, y) = (*a as u32, b as u32);
            *a = (x + y - crate::image::div255(x * y) as u32) as u8;
        }
        Ok(())
    }

    /// An error unless this mask is `width × height`.
    pub(crate) fn check_size(&self, width: u32, height: u32) -> Result<(), RasterError> {
        if (self.width, self.height) != (width, height) {
            return Err(RasterError::MaskSize {
                expected: (self.width, self.height),
                got: (width, height),
            });
        }
        Ok(())
    }
}

/// Which values of a pixmap a mask is made of.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum MaskType {
    /// Alpha.
    #[default]
    Alpha,
    /// Luminance times alpha.
    Luminance,
}

/// Coverage of an accumulated winding integral under a fill rule.
#[inline]
fn coverage(sum: f32, rule: FillRule) -> f32 {
    match rule {
        FillRule::NonZero => sum.abs().min(1.0),
        FillRule::EvenOdd => {
            // `|sum| mod 2` without libm's fmod (a truncation is exact for these magnitudes).
            let a = sum.abs();
            let v = a - 2.0 * ((a * 0.5) as i32 as f32);
            if v > 1.0 {
                2.0 - v
            } else {
                v
            }
        }
    }
}

#[inline]
fn to_u8(c: f32) -> u8 {
    (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8
}

/// Fill a path into a new coverage mask of the given size, at [`DEFAULT_TOLERANCE`].
pub fn fill_mask(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    width: u32,
    height: u32,
) -> Result<Mask, RasterError> {
    fill_mask_with_tolerance(path, transform, rule, width, height, DEFAULT_TOLERANCE)
}

/// Fill a path into a new coverage mask, flattening to `tolerance` pixels.
pub fn fill_mask_with_tolerance(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    width: u32,
    height: u32,
    tolerance: f64,
) -> Result<Mask, RasterError> {
    check_size(width, height)?;
    let (w, len) = (width as usize, width as usize * height as usize);
    // Zeroed ahead (and advised for huge pages) when large, else grown row by row or span by
    // span as the fill reaches them.
    let mut data = memory::for_fill(len, (width, height))?;
    memory::advise_for_fill(
        &mut data,
        (width, height, 1),
        memory::control_box(path, transform),
    );
    let append = len >= memory::APPEND_FROM;
    fill_path_rows(
        path,
        transform,
        rule,
        tolerance,
        width,
        height,
        |y, x0, cov| {
            let o = y as usize * w + x0 as usize;
            memory::reach(&mut data, o, (y as usize + 1) * w, append);
            memory::put(&mut data, o, cov);
        },
    )?;
    data.resize(len, 0);
    Ok(Mask {
        width,
        height,
        data,
    })
}
