//! Axis-aligned rectangles.

use super::Point;

/// An axis-aligned rectangle `[x0, x1] × [y0, y1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// Left edge.
    pub x0: f64,
    /// Top edge (y-down) or bottom edge (y-up).
    pub y0: f64,
    /// Right edge.
    pub x1: f64,
    /// Bottom edge (y-down) or top edge (y-up).
    pub y1: f64,
}

impl Rect {
    /// A rectangle from its edges; the caller keeps `x0 <= x1`, `y0 <= y1`.
    #[inline]
    pub const fn new(x0: f64, y0: f64, x1: f64, y1: f64) -> Self {
        Rect { x0, y0, x1, y1 }
    }
    /// The degenerate rectangle around one point.
    #[inline]
    pub const fn from_point(p: Point) -> Self {
        Rect::new(p.x, p.y, p.x, p.y)
    }
    /// The four corners, clockwise on a y-down screen from the top-left:
    /// `(x0, y0), (x1, y0), (x1, y1), (x0, y1)`.
    ///
    /// ```
    /// use casteljau::{Point, Rect};
    ///
    /// let r = Rect::new(1.0, 2.0, 3.0, 4.0);
    /// assert_eq!(r.corners()[2], Point::new(3.0, 4.0));
    /// assert_eq!(Rect::from_points(r.corners()), Some(r));
    /// ```
    pub fn corners(&self) -> [Point; 4] {
        [
            Point::new(self.x0, self.y0),
            Point::new(self.x1, self.y0),
            Point::new(self.x1, self.y1),
            Point::new(self.x0, self.y1),
        ]
    }
    /// The smallest rectangle holding every point, or `None` for no points.
    pub fn from_points(pts: impl IntoIterator<Item = Point>) -> Option<Rect> {
        let mut it = pts.into_iter();
        let first = it.next()?;
        Some(it.fold(Rect::from_point(first), Rect::union_point))
    }
    /// Grow to include a point.
    #[inline]
    pub fn union_point(self, p: Point) -> Rect {
        Rect::new(
            self.x0.min(p.x),
            self.y0.min(p.y),
            self.x1.max(p.x),
            self.y1.max(p.y),
        )
    }
    /// The smallest rectangle holding both.
    #[inline]
    pub fn union(self, o: Rect) -> Rect {
        Rect::new(
            self.x0.min(o.x0),
            self.y0.min(o.y0),
            self.x1.max(o.x1),
            self.y1.max(o.y1),
        )
    }
    /// Width.
    #[inline]
    pub fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    /// Height.
    #[inline]
    pub fn height(&self) -> f64 {
        self.y1 - self.y0
    }
    /// True when the closed rectangles share a point.
    #[inline]
    pub fn intersects(&self, o: &Rect) -> bool {
        self.x0 <= o.x1 && o.x0 <= self.x1 && self.y0 <= o.y1 && o.y0 <= self.y1
    }
    /// True when the point lies in the closed rectangle.
    #[inline]
    pub fn contains(&self, p: Point) -> bool {
        p.x >= self.x0 && p.x <= self.x1 && p.y >= self.y0 && p.y <= self.y1
    }
    /// Grow by `d` on every side.
    #[inline]
    pub fn inflate(self, d: f64) -> Rect {
        Rect::new(self.x0 - d, self.y0 - d, self.x1 + d, self.y1 + d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn from_points_bounds_all() {
        let r = Rect::from_points([
            Point::new(1.0, 5.0),
            Point::new(-2.0, 3.0),
            Point::new(0.0, 9.0),
        ])
        .unwrap();
        assert_eq!(r, Rect::new(-2.0, 3.0, 1.0, 9.0));
        assert!(Rect::from_points([]).is_none());
    }
}
