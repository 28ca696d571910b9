//! Paths: sequences of move, line, quadratic, cubic and close elements, in any coordinate
//! system the caller chooses (image paths are y-down pixels).
//!
//! # Example
//! ```
//! use casteljau::path::{Path, PathBuilder, PathEl};
//! use casteljau::geom::Point;
//!
//! // SVG path data in, absolute elements out (relative commands, arcs and smooth curves are
//! // resolved: an arc becomes cubics).
//! let p = Path::from_svg("M 10 10 h 20 v 20 z")?;
//! assert_eq!(p.elements()[1], PathEl::LineTo(Point::new(30.0, 10.0)));
//! assert_eq!(p.to_svg(), "M10 10 L30 10 L30 30 Z");
//!
//! // The same triangle from the builder.
//! let mut b = PathBuilder::new();
//! b.move_to(10.0, 10.0).line_to(30.0, 10.0).line_to(30.0, 30.0).close();
//! assert_eq!(b.finish()?, p);
//! # Ok::<(), casteljau::path::PathError>(())
//! ```

mod builder;
mod svg;

pub use builder::PathBuilder;
pub(crate) use svg::svg_arc;
pub use svg::SvgError;

use crate::curve::{CubicBez, Line, QuadBez};
use crate::geom::{Affine, Point, Rect};
use core::fmt;

/// One element of a path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PathEl {
    /// Start a new contour at the point.
    MoveTo(Point),
    /// A straight line to the point.
    LineTo(Point),
    /// A quadratic Bézier with one control point, to the last point.
    QuadTo(Point, Point),
    /// A cubic Bézier with two control points, to the last point.
    CubicTo(Point, Point, Point),
    /// Close the contour with a line back to its start.
    Close,
}

/// A drawable segment of a path: what [`Path::segments`] yields.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Segment {
    /// A line.
    Line(Line),
    /// A quadratic.
    Quad(QuadBez),
    /// A cubic.
    Cubic(CubicBez),
}

/// Why a path could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum PathError {
    /// A coordinate is NaN or infinite; `element` is the index of the element that holds it.
    NonFinite {
        /// Index of the offending element.
        element: usize,
    },
    /// A drawing element came before any move-to.
    NoMoveTo {
        /// Index of the offending element.
        element: usize,
    },
    /// SVG path data could not be parsed.
    Svg(SvgError),
}

impl fmt::Display for PathError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PathError::NonFinite { element } => {
                write!(f, "path element {element} has a non-finite coordinate")
            }
            PathError::NoMoveTo { element } => {
                write!(f, "path element {element} draws before any move-to")
            }
            PathError::Svg(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for PathError {}

/// A path.
///
/// # Guarantees
/// - Every coordinate is finite.
/// - A non-empty path starts with [`PathEl::MoveTo`].
/// - Contours are implicitly closed when filled: filling treats every contour as closed.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Path {
    els: Vec<PathEl>,
}

impl Path {
    /// The empty path.
    pub const fn new() -> Self {
        Path { els: Vec::new() }
    }

    /// A path from elements, checked for the guarantees.
    pub fn from_elements(els: Vec<PathEl>) -> Result<Path, PathError> {
        let mut b = PathBuilder::new();
        for el in els {
            b.push(el);
        }
        b.finish()
    }

    /// Parse SVG path data (the `d` attribute): every command, absolute and relative,
    /// implicit repeats, smooth curves, and elliptical arcs (converted to cubics).
    pub fn from_svg(d: &str) -> Result<Path, PathError> {
        svg::parse(d)
    }

    /// Write as SVG path data with absolute commands.
    pub fn to_svg(&self) -> String {
        svg::write(self)
    }

    /// The elements.
    pub fn elements(&self) -> &[PathEl] {
        &self.els
    }

    /// True when there are no elements.
    pub fn is_empty(&self) -> bool {
        self.els.is_empty()
    }

    /// The path transformed by `a`.
    ///
    /// Errors: [`PathError::NonFinite`] when the transform overflows a coordinate.
    pub fn transform(&self, a: &Affine) -> Result<Path, PathError> {
        let els = self
            .els
            .iter()
            .map(|el| match *el {
                PathEl::MoveTo(p) => PathEl::MoveTo(*a * p),
                PathEl::LineTo(p) => PathEl::LineTo(*a * p),
                PathEl::QuadTo(p1, p) => PathEl::QuadTo(*a * p1, *a * p),
                PathEl::CubicTo(p1, p2, p) => PathEl::CubicTo(*a * p1, *a * p2, *a * p),
                PathEl::Close => PathEl::Close,
            })
            .collect();
        Path::from_elements(els)
    }

    /// The segments of every contour, with each contour closed by a line back to its start
    /// when its last point is elsewhere (filling closes contours; pass `close_open = false` to
    /// close only contours that end with [`PathEl::Close`]).
    pub fn segments(&self, close_open: bool) -> Segments<'_> {
        Segments {
            els: self.els.iter(),
            start: Point::ZERO,
            cur: Point::ZERO,
            pending: None,
            close_open,
            open: false,
        }
    }

    /// The tight bounding box of the curves (not of the control points), or `None` when empty.
    pub fn bounds(&self) -> Option<Rect> {
        let mut r: Option<Rect> = None;
        let mut add = |b: Rect| r = Some(r.map_or(b, |r| r.union(b)));
        for el in &self.els {
            if let PathEl::MoveTo(p) = el {
                add(Rect::from_point(*p));
            }
        }
        for s in self.segments(false) {
            add(match s {
                Segment::Line(l) => l.bounding_box(),
                Segment::Quad(q) => q.bounding_box(),
                Segment::Cubic(c) => c.bounding_box(),
            });
        }
        r
    }

    /// The bounding box of every point and control point, or `None` when empty.
    pub fn control_bounds(&self) -> Option<Rect> {
        Rect::from_points(self.els.iter().flat_map(|el| {
            let v: [Option<Point>; 3] = match *el {
                PathEl::MoveTo(p) | PathEl::LineTo(p) => [Some(p), None, None],
                PathEl::QuadTo(a, p) => [Some(a), Some(p), None],
                PathEl::CubicTo(a, b, p) => [Some(a), Some(b), Some(p)],
                PathEl::Close => [None, None, None],
            };
            v.into_iter().flatten()
        }))
    }
}

/// Iterator over a path's segments, see [`Path::segments`].
pub struct Segments<'a> {
    els: core::slice::Iter<'a, PathEl>,
    start: Point,
    cur: Point,
    pending: Option<PathEl>,
    close_open: bool,
    open: bool,
}

impl Iterator for Segments<'_> {
    type Item = Segment;
    fn next(&mut self) -> Option<Segment> {
        loop {
            let el = match self.pending.take() {
                Some(el) => el,
                None => match self.els.next() {
                    Some(el) => *el,
                    None => {
                        // End of path: close the last contour if asked.
                        if self.close_open && self.open && self.cur != self.start {
                            self.open = false;
                            return Some(Segment::Line(Line::new(self.cur, self.start)));
                        }
                        return None;
                    }
                },
            };
            match el {
                PathEl::MoveTo(p) => {
                    if self.close_open && self.open && self.cur != self.start {
                        self.pending = Some(el);
                        self.open = false;
                        return Some(Segment::Line(Line::new(self.cur, self.start)));
                    }
                    self.start = p;
                    self.cur = p;
                    self.open = false;
                }
                PathEl::LineTo(p) => {
                    let s = Line::new(self.cur, p);
                    self.cur = p;
                    self.open = true;
                    return Some(Segment::Line(s));
                }
                PathEl::QuadTo(p1, p) => {
                    let s = QuadBez::new(self.cur, p1, p);
                    self.cur = p;
                    self.open = true;
                    return Some(Segment::Quad(s));
                }
                PathEl::CubicTo(p1, p2, p) => {
                    let s = CubicBez::new(self.cur, p1, p2, p);
                    self.cur = p;
                    self.open = true;
                    return Some(Segment::Cubic(s));
                }
                PathEl::Close => {
                    self.open = false;
                    if self.cur != self.start {
                        let s = Line::new(self.cur, self.start);
                        self.cur = self.start;
                        return Some(Segment::Line(s));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn open_contours_close_when_asked() {
        let mut b = PathBuilder::new();
        b.move_to(0.0, 0.0).line_to(10.0, 0.0).line_to(10.0, 10.0);
        b.move_to(20.0, 0.0)
            .line_to(30.0, 0.0)
            .line_to(30.0, 10.0)
            .close();
        let p = b.finish().unwrap();
        assert_eq!(p.segments(false).count(), 5);
        let closed: Vec<Segment> = p.segments(true).collect();
        assert_eq!(closed.len(), 6);
        assert_eq!(
            closed[2],
            Segment::Line(Line::new(Point::new(10.0, 10.0), Point::ZERO))
        );
    }

    #[test]
    fn bounds_are_tight() {
        let mut b = PathBuilder::new();
        b.move_to(0.0, 0.0).quad_to(5.0, 10.0, 10.0, 0.0);
        let p = b.finish().unwrap();
        let r = p.bounds().unwrap();
        assert_eq!((r.x0, r.x1, r.y0, r.y1), (0.0, 10.0, 0.0, 5.0));
        assert_eq!(p.control_bounds().unwrap().y1, 10.0);
    }

    #[test]
    fn transform_overflow_is_an_error() {
        let mut b = PathBuilder::new();
        b.move_to(1e300, 0.0).line_to(0.0, 1.0);
        let p = b.finish().unwrap();
        assert!(p.transform(&Affine::scale(1e300, 1.0)).is_err());
    }
}
