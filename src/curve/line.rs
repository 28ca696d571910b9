//! Line segments.

use crate::geom::{Affine, Point, Rect};

/// A line segment from `p0` to `p1`, parameterized `p(t) = (1−t) p0 + t p1`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Line {
    /// Start point.
    pub p0: Point,
    /// End point.
    pub p1: Point,
}

impl Line {
    /// A segment from its end points.
    pub const fn new(p0: Point, p1: Point) -> Self {
        Line { p0, p1 }
    }
    /// The point at `t`.
    #[inline]
    pub fn eval(&self, t: f64) -> Point {
        self.p0.lerp(self.p1, t)
    }
    /// Length.
    pub fn length(&self) -> f64 {
        self.p0.distance(self.p1)
    }
    /// Bounding box.
    pub fn bounding_box(&self) -> Rect {
        Rect::from_point(self.p0).union_point(self.p1)
    }
    /// Distance from `p` to the closest point of the segment.
    pub fn distance_to(&self, p: Point) -> f64 {
        let d = self.p1 - self.p0;
        let l2 = d.length_squared();
        let t = if l2 > 0.0 {
            ((p - self.p0).dot(d) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        p.distance(self.eval(t))
    }
    /// The segment transformed.
    pub fn transform(&self, a: &Affine) -> Line {
        Line::new(*a * self.p0, *a * self.p1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_clamps_to_ends() {
        let l = Line::new(Point::ZERO, Point::new(10.0, 0.0));
        assert_eq!(l.distance_to(Point::new(5.0, 3.0)), 3.0);
        assert_eq!(l.distance_to(Point::new(13.0, 4.0)), 5.0);
        assert_eq!(
            Line::new(Point::ZERO, Point::ZERO).distance_to(Point::new(3.0, 4.0)),
            5.0
        );
    }
}
