//! Building paths.

use super::{Path, PathEl, PathError};
use crate::geom::Point;

/// Builds a [`Path`] element by element; [`PathBuilder::finish`] checks the guarantees.
///
/// The methods chain and never fail; the first problem is remembered and returned by `finish`.
#[derive(Clone, Debug, Default)]
pub struct PathBuilder {
    els: Vec<PathEl>,
    error: Option<PathError>,
    has_move: bool,
}

impl PathBuilder {
    /// An empty builder.
    pub fn new() -> Self {
        Self::default()
    }

    /// Append any element.
    pub fn push(&mut self, el: PathEl) -> &mut Self {
        let index = self.els.len();
        let finite = match el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => p.is_finite(),
            PathEl::QuadTo(a, p) => a.is_finite() && p.is_finite(),
            PathEl::CubicTo(a, b, p) => a.is_finite() && b.is_finite() && p.is_finite(),
            PathEl::Close => true,
        };
        if self.error.is_none() {
            if !finite {
                self.error = Some(PathError::NonFinite { element: index });
            } else if !self.has_move && !matches!(el, PathEl::MoveTo(_)) {
                self.error = Some(PathError::NoMoveTo { element: index });
            }
        }
        if matches!(el, PathEl::MoveTo(_)) {
            self.has_move = true;
        }
        self.els.push(el);
        self
    }

    /// Start a contour.
    pub fn move_to(&mut self, x: f64, y: f64) -> &mut Self {
        self.push(PathEl::MoveTo(Point::new(x, y)))
    }
    /// A line.
    pub fn line_to(&mut self, x: f64, y: f64) -> &mut Self {
        self.push(PathEl::LineTo(Point::new(x, y)))
    }
    /// A quadratic Bézier.
    pub fn quad_to(&mut self, x1: f64, y1: f64, x: f64, y: f64) -> &mut Self {
        self.push(PathEl::QuadTo(Point::new(x1, y1), Point::new(x, y)))
    }
    /// A cubic Bézier.
    pub fn cubic_to(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, x: f64, y: f64) -> &mut Self {
        self.push(PathEl::CubicTo(
            Point::new(x1, y1),
            Point::new(x2, y2),
            Point::new(x, y),
        ))
    }
    /// Close the contour.
    pub fn close(&mut self) -> &mut Self {
        self.push(PathEl::Close)
    }

    /// The path, or the first problem met.
    pub fn finish(&mut self) -> Result<Path, PathError> {
        if let Some(e) = self.error.take() {
            self.els.clear();
            self.has_move = false;
            return Err(e);
        }
        self.has_move = false;
        Ok(Path {
            els: core::mem::take(&mut self.els),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_non_finite_and_missing_move() {
        let mut b = PathBuilder::new();
        b.move_to(0.0, 0.0).line_to(f64::NAN, 1.0);
        assert_eq!(b.finish(), Err(PathError::NonFinite { element: 1 }));
        let mut b = PathBuilder::new();
        b.line_to(1.0, 1.0);
        assert_eq!(b.finish(), Err(PathError::NoMoveTo { element: 0 }));
        let mut b = PathBuilder::new();
        b.move_to(0.0, 0.0)
            .cubic_to(0.0, f64::INFINITY, 1.0, 1.0, 2.0, 2.0);
        assert_eq!(b.finish(), Err(PathError::NonFinite { element: 1 }));
    }
}
