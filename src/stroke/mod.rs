//! Strokes: the region a pen of some width covers as it moves along a path, as an outline to
//! fill.
//!
//! The region is the one SVG defines: the union of the path's normal segments (each point of
//! the path with the segment of length `width` across it, perpendicular to the path there),
//! the joins between segments on the outside of each turn, and the caps at the ends of open
//! subpaths. Where a curve turns faster than the pen is wide (its radius of curvature under
//! `width / 2`) the normal segments cross on the inside of the turn and the region is still
//! their union; at a cusp, where the direction turns round, the normal segments sweep a disc.
//!
//! [`Path::stroke`] gives the outline in the path's own units, made of pieces that each wind
//! once counter-clockwise (positive shoelace area): ribbons of quadrilaterals between the
//! normals of the flattened path, and the joins and caps. The non-zero fill of the pieces is
//! their union, which casteljau's fill computes exactly where they overlap (at every inner
//! join and on every tight curve). The outline lies within the tolerance of the true region
//! (see [`Path::stroke`]); docs/strokes.md has the measurements and the choice of stroker.
//!
//! Dashes are kurbo's ([`kurbo::dash`]): the dashed path is stroked like any other.
//!
//! # Example
//! ```
//! use casteljau::stroke::{LineCap, Stroke};
//! use casteljau::{Path, Pixmap, Paint, FillRule, Affine};
//!
//! // A 20 px line, 4 px wide, with square caps: 28 × 4 px.
//! let line = Path::from_svg("M 10 10 H 30").unwrap();
//! let stroke = Stroke { width: 4.0, line_cap: LineCap::Square, ..Stroke::default() };
//! let outline = line.stroke(&stroke, 1.0).unwrap();
//! let b = outline.bounds().unwrap();
//! assert_eq!((b.x0, b.y0, b.x1, b.y1), (8.0, 8.0, 32.0, 12.0));
//!
//! let mut pixmap = Pixmap::new(40, 20).unwrap();
//! pixmap.stroke_path(&line, &Paint::default(), &stroke, &Affine::IDENTITY, None).unwrap();
//! assert_eq!(pixmap.pixel(20, 9), Some([0, 0, 0, 255]));
//! assert_eq!(pixmap.pixel(20, 12), Some([0, 0, 0, 0]));
//! ```

mod dash;
mod outline;

#[cfg(test)]
mod tests;

use crate::geom::Point;
use crate::path::{Path, PathError};
use core::fmt;

pub use dash::{MAX_DASHED_SEGMENT, MAX_DASHES, MAX_DASH_ARRAY, MIN_DASH_PERIOD};

/// The widest stroke accepted, in the path's units: past it the pen's square overflows.
pub const MAX_WIDTH: f64 = 1e15;
pub use outline::MAX_PIECES;

/// The stroke outline's tolerance in device pixels at resolution scale 1: the outline lies
/// within this distance of the true stroke region, before the fill flattens its round joins
/// and caps (cubic arcs) at the fill's own tolerance.
pub const STROKE_TOLERANCE: f64 = 0.005;

/// How an open subpath ends.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LineCap {
    /// Square at the end point (SVG `butt`).
    #[default]
    Butt,
    /// A half disc of diameter `width` beyond the end point.
    Round,
    /// A half square of side `width` beyond the end point.
    Square,
}

/// How two segments meet at a corner, on the outside of the turn.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum LineJoin {
    /// The outer edges extended until they meet; a bevel where the miter would be longer
    /// than `miter_limit × width / 2` from the corner.
    #[default]
    Miter,
    /// As [`LineJoin::Miter`], but a miter over the limit is cut off at `miter_limit × width
    /// / 2` from the corner, across its bisector (SVG 2's `miter-clip`), not bevelled.
    MiterClip,
    /// A circular arc of radius `width / 2` about the corner.
    Round,
    /// The triangle between the corner and the two outer corners.
    Bevel,
}

/// A dash pattern: lengths of dashes and gaps, in the path's units, along the path's length.
#[derive(Clone, Debug, PartialEq)]
pub struct StrokeDash {
    /// Dash, gap, dash, gap, …: of even length (an odd array given to [`StrokeDash::new`] is
    /// repeated once, as SVG says).
    array: Vec<f64>,
    /// How far into the pattern the path starts.
    offset: f64,
}

impl StrokeDash {
    /// A dash pattern, or `Ok(None)` for no dashes (an empty array, one whose lengths sum to
    /// zero, or one with a negative length, as SVG says). An odd array is repeated to make
    /// it even. The offset may have any sign: a positive offset starts the path that far into
    /// the pattern.
    ///
    /// Errors: a length or the offset that is not finite; an array longer than
    /// [`MAX_DASH_ARRAY`].
    ///
    /// ```
    /// use casteljau::stroke::StrokeDash;
    ///
    /// let dash = StrokeDash::new(&[4.0, 2.0, 1.0], -3.0).unwrap().unwrap();
    /// assert_eq!(dash.array(), &[4.0, 2.0, 1.0, 4.0, 2.0, 1.0]);
    /// assert!(StrokeDash::new(&[0.0, 0.0], 0.0).unwrap().is_none());
    /// assert!(StrokeDash::new(&[1.0, -1.0], 0.0).unwrap().is_none());
    /// assert!(StrokeDash::new(&[f64::NAN], 0.0).is_err());
    /// ```
    pub fn new(array: &[f64], offset: f64) -> Result<Option<StrokeDash>, StrokeError> {
        if array.len() > MAX_DASH_ARRAY {
            return Err(StrokeError::DashArrayTooLong(array.len()));
        }
        if !offset.is_finite() || array.iter().any(|v| !v.is_finite()) {
            return Err(StrokeError::NonFinite("dash"));
        }
        let sum: f64 = array.iter().sum();
        if array.is_empty() || array.iter().any(|&v| v < 0.0) || sum <= 0.0 || !sum.is_finite() {
            return Ok(None);
        }
        let mut array = array.to_vec();
        if array.len() % 2 == 1 {
            array.extend_from_within(..);
        }
        Ok(Some(StrokeDash { array, offset }))
    }

    /// The dash and gap lengths (even in number).
    pub fn array(&self) -> &[f64] {
        &self.array
    }

    /// The offset into the pattern at the start of each subpath.
    pub fn offset(&self) -> f64 {
        self.offset
    }
}

/// How a path is stroked.
#[derive(Clone, Debug, PartialEq)]
pub struct Stroke {
    /// The pen's width in the path's units, from 0 to [`MAX_WIDTH`]; 0 is a hairline, one
    /// device pixel wide. Default: 1.
    pub width: f64,
    /// The ends of open subpaths. Default: [`LineCap::Butt`].
    pub line_cap: LineCap,
    /// The corners. Default: [`LineJoin::Miter`].
    pub line_join: LineJoin,
    /// The longest miter, as a multiple of half the width, at least 1. Default: 4 (SVG's).
    pub miter_limit: f64,
    /// The dash pattern, if any. Default: none.
    pub dash: Option<StrokeDash>,
}

impl Default for Stroke {
    fn default() -> Self {
        Stroke {
            width: 1.0,
            line_cap: LineCap::Butt,
            line_join: LineJoin::Miter,
            miter_limit: 4.0,
            dash: None,
        }
    }
}

impl Stroke {
    /// Check the numbers: a finite width of at least 0 and a finite miter limit of at least 1.
    pub(crate) fn check(&self) -> Result<(), StrokeError> {
        if !(0.0..=MAX_WIDTH).contains(&self.width) {
            return Err(StrokeError::Width(self.width));
        }
        if !self.miter_limit.is_finite() || self.miter_limit < 1.0 {
            return Err(StrokeError::MiterLimit(self.miter_limit));
        }
        Ok(())
    }
}

/// Why a stroke could not be made.
#[derive(Clone, Debug, PartialEq)]
pub enum StrokeError {
    /// A dash length, dash offset or scale that is NaN or infinite.
    NonFinite(&'static str),
    /// A width that is NaN, negative or over [`MAX_WIDTH`].
    Width(f64),
    /// A segment to dash whose control points span more than [`MAX_DASHED_SEGMENT`].
    DashedSegmentTooLong,
    /// A dash pattern whose period is under [`MIN_DASH_PERIOD`] device pixels.
    DashesTooFine,
    /// A miter limit under 1 or not finite.
    MiterLimit(f64),
    /// A dash array longer than [`MAX_DASH_ARRAY`].
    DashArrayTooLong(usize),
    /// The dashes would be more than [`MAX_DASHES`].
    TooManyDashes,
    /// The outline would have more than [`MAX_PIECES`] pieces.
    TooComplex,
    /// A coordinate overflowed.
    Path(PathError),
    /// The fill of the outline failed (a transform that is not finite, a mask of the wrong
    /// size).
    Raster(crate::raster::RasterError),
}

impl fmt::Display for StrokeError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            StrokeError::NonFinite(what) => write!(f, "stroke {what} must be a finite number"),
            StrokeError::Width(w) => write!(
                f,
                "stroke width {w} must be a number from 0 to {MAX_WIDTH:e}"
            ),
            StrokeError::DashesTooFine => write!(
                f,
                "the dash pattern repeats in under {MIN_DASH_PERIOD} px (it would be a grey line)"
            ),
            StrokeError::DashedSegmentTooLong => write!(
                f,
                "a segment to dash is longer than {MAX_DASHED_SEGMENT:e} (its control points)"
            ),
            StrokeError::MiterLimit(v) => {
                write!(f, "miter limit {v} must be a finite number of at least 1")
            }
            StrokeError::DashArrayTooLong(n) => write!(
                f,
                "dash array of {n} lengths is longer than the {MAX_DASH_ARRAY} allowed"
            ),
            StrokeError::TooManyDashes => {
                write!(f, "the dash pattern makes more than {MAX_DASHES} dashes")
            }
            StrokeError::TooComplex => write!(
                f,
                "the stroke outline would have more than {MAX_PIECES} pieces"
            ),
            StrokeError::Path(e) => e.fmt(f),
            StrokeError::Raster(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for StrokeError {}

impl From<PathError> for StrokeError {
    fn from(e: PathError) -> Self {
        StrokeError::Path(e)
    }
}

impl From<crate::raster::RasterError> for StrokeError {
    fn from(e: crate::raster::RasterError) -> Self {
        StrokeError::Raster(e)
    }
}

impl Path {
    /// The outline of this path's stroke, in the path's units, to fill under the non-zero
    /// rule: pieces that each wind once counter-clockwise, whose union is the stroke region
    /// (see the [module docs](crate::stroke)).
    ///
    /// `resolution_scale` is how many device pixels one path unit becomes (a transform's
    /// [`max_scale`](crate::Affine::max_scale)): the outline lies within
    /// [`STROKE_TOLERANCE`]` / resolution_scale` path units of the true region, before its
    /// round joins and caps (cubic arcs within a quarter of that) are flattened. A width of 0
    /// (a hairline) is stroked 1 path unit wide here; [`crate::Pixmap::stroke_path`] makes it
    /// one device pixel.
    ///
    /// Errors: a width over [`MAX_WIDTH`], a dash or scale that is not finite, a miter limit
    /// under 1, more than [`MAX_DASHES`] dashes or [`MAX_PIECES`] elements, a dashed segment
    /// longer than [`MAX_DASHED_SEGMENT`], a dash pattern repeating in under
    /// [`MIN_DASH_PERIOD`] device pixels.
    ///
    /// ```
    /// use casteljau::stroke::{LineJoin, Stroke};
    /// use casteljau::Path;
    ///
    /// // A right angle, 2 units wide: the miter reaches the outer corner (11, -1).
    /// let corner = Path::from_svg("M 0 0 H 10 V 10").unwrap();
    /// let stroke = Stroke { width: 2.0, line_join: LineJoin::Miter, ..Stroke::default() };
    /// let b = corner.stroke(&stroke, 1.0).unwrap().bounds().unwrap();
    /// assert_eq!((b.x0, b.y0, b.x1, b.y1), (0.0, -1.0, 11.0, 10.0));
    /// ```
    pub fn stroke(&self, stroke: &Stroke, resolution_scale: f64) -> Result<Path, StrokeError> {
        self.stroke_within(stroke, resolution_scale, None)
    }

    /// The dashes of this path as [`Stroke::dash`] makes them (this path when there is no
    /// dash pattern), open subpaths to stroke; `resolution_scale` as for [`Path::stroke`].
    ///
    /// Errors: as [`Path::stroke`]'s for dashes.
    pub fn stroke_dashes(
        &self,
        stroke: &Stroke,
        resolution_scale: f64,
    ) -> Result<Path, StrokeError> {
        match &stroke.dash {
            Some(d) => dash::dash(self, d, resolution_scale),
            None => Ok(self.clone()),
        }
    }

    /// [`Path::stroke`], with the device image's corners in path units when known: pieces
    /// whose outer edges lie beyond every corner need not follow the offset curves closely
    /// (how a stroke of width 10⁹ stays a few pieces).
    pub(crate) fn stroke_within(
        &self,
        stroke: &Stroke,
        resolution_scale: f64,
        image: Option<[Point; 4]>,
    ) -> Result<Path, StrokeError> {
        stroke.check()?;
        if !resolution_scale.is_finite() || resolution_scale <= 0.0 {
            return Err(StrokeError::NonFinite("resolution scale"));
        }
        let tol = (STROKE_TOLERANCE / resolution_scale).max(crate::flatten::MIN_TOLERANCE);
        let width = if stroke.width == 0.0 {
            1.0
        } else {
            stroke.width
        };
        let dashed;
        let path = match &stroke.dash {
            Some(_) => {
                dashed = self.stroke_dashes(stroke, resolution_scale)?;
                &dashed
            }
            None => self,
        };
        outline::outline(path, stroke, width * 0.5, tol, image)
    }
}
