//! Drawing helpers for diagrams: thin polylines, dots and polygons, all as filled paths
//! through the same rasterizer.
//!
//! # Example
//! ```
//! use casteljau::geom::Point;
//! use casteljau::image::{Color, Pixmap};
//!
//! let mut pixmap = Pixmap::new(32, 32).unwrap();
//! pixmap.fill(Color::WHITE);
//! pixmap.dot(Point::new(16.0, 16.0), 4.0, Color::BLACK).unwrap();
//! assert_eq!(pixmap.pixel(16, 16), Some([0, 0, 0, 255]));
//! assert_eq!(pixmap.pixel(2, 2), Some([255, 255, 255, 255]));
//! ```

use super::{Color, Paint, Pixmap};
use crate::geom::{Affine, Point};
use crate::path::{Path, PathBuilder, PathError};
use crate::raster::RasterError;

/// A polyline's points closer than this (pixels) to the last point kept are dropped: the
/// stroke moves by less than that, and a curve projected into a point (a degenerate surface's
/// wireframe) gives one square, not a square per sample turned every which way, all crossing
/// in one pixel.
const SHORTEST_SEGMENT: f64 = 1.0 / 256.0;

/// A path covering a polyline stroked with `width` (square ends: each segment is a rectangle
/// reaching `width / 2` past both its ends, joined by the non-zero rule so overlaps are not
/// drawn twice). Points within 1/256 px of the last one kept are skipped; a
/// polyline whose points all lie that close to the first is one square of side `width`,
/// turned as its first step, and one whose points are all equal is nothing (`None`).
pub fn polyline_path(pts: &[Point], width: f64) -> Option<Path> {
    let mut b = PathBuilder::new();
    let h = 0.5 * width;
    let mut quad = |p: Point, q: Point, u: crate::geom::Vec2| {
        let n = crate::geom::Vec2::new(-u.y, u.x) * h;
        let e = u * h;
        let (a, c) = (p - e, q + e);
        // Consistent orientation so the union fills under non-zero.
        b.move_to((a + n).x, (a + n).y)
            .line_to((c + n).x, (c + n).y)
            .line_to((c - n).x, (c - n).y)
            .line_to((a - n).x, (a - n).y)
            .close();
    };
    let (mut kept, mut first_step, mut any) = (None::<Point>, None, false);
    for &p in pts {
        let Some(q) = kept else {
            kept = Some(p);
            continue;
        };
        let d = p - q;
        let Some(u) = d.normalize() else { continue };
        first_step.get_or_insert(u);
        if d.length() >= SHORTEST_SEGMENT {
            quad(q, p, u);
            (kept, any) = (Some(p), true);
        }
    }
    if !any {
        quad(kept?, kept?, first_step?);
    }
    b.finish().ok()
}

/// A circle of radius `r` as four cubics (maximum radial error 0.027 % of `r`); an error for a
/// centre or radius that is not finite (or overflows).
pub fn circle_path(c: Point, r: f64) -> Result<Path, PathError> {
    const K: f64 = 0.552_284_749_830_793_4;
    let k = K * r;
    let mut b = PathBuilder::new();
    b.move_to(c.x + r, c.y)
        .cubic_to(c.x + r, c.y + k, c.x + k, c.y + r, c.x, c.y + r)
        .cubic_to(c.x - k, c.y + r, c.x - r, c.y + k, c.x - r, c.y)
        .cubic_to(c.x - r, c.y - k, c.x - k, c.y - r, c.x, c.y - r)
        .cubic_to(c.x + k, c.y - r, c.x + r, c.y - k, c.x + r, c.y)
        .close();
    b.finish()
}

/// A closed polygon path, or `None` for fewer than three points.
pub fn polygon_path(pts: &[Point]) -> Option<Path> {
    if pts.len() < 3 {
        return None;
    }
    let mut b = PathBuilder::new();
    b.move_to(pts[0].x, pts[0].y);
    for p in &pts[1..] {
        b.line_to(p.x, p.y);
    }
    b.close();
    b.finish().ok()
}

impl Pixmap {
    /// Fill a path in a colour with default paint settings.
    pub fn fill_simple(&mut self, path: &Path, color: Color) -> Result<(), RasterError> {
        self.fill_path(
            path,
            &Paint::solid(color),
            crate::raster::FillRule::NonZero,
            &Affine::IDENTITY,
            None,
        )
    }
    /// Stroke a polyline thinly.
    pub fn stroke_polyline(
        &mut self,
        pts: &[Point],
        width: f64,
        color: Color,
    ) -> Result<(), RasterError> {
        match polyline_path(pts, width) {
            Some(p) => self.fill_simple(&p, color),
            None => Ok(()),
        }
    }
    /// Draw a filled dot.
    pub fn dot(&mut self, c: Point, r: f64, color: Color) -> Result<(), RasterError> {
        let circle = circle_path(c, r).map_err(|_| RasterError::NonFinite)?;
        self.fill_simple(&circle, color)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::PathEl;

    /// The contours of a path, as their corner points.
    fn squares(p: &Path) -> Vec<Vec<Point>> {
        let mut out: Vec<Vec<Point>> = Vec::new();
        for el in p.elements() {
            match *el {
                PathEl::MoveTo(q) => out.push(vec![q]),
                PathEl::LineTo(q) => out.last_mut().unwrap().push(q),
                _ => {}
            }
        }
        out
    }

    /// Twice the signed area of a polygon.
    fn area2(pts: &[Point]) -> f64 {
        (0..pts.len())
            .map(|k| pts[k].to_vec2().cross(pts[(k + 1) % pts.len()].to_vec2()))
            .sum()
    }

    /// A curve projected into a point (the wireframe of a surface whose control points all lie
    /// within 10⁻⁹ of one another): its 64 steps, 10⁻⁹ px each and turned every which way,
    /// were 64 squares crossing in one pixel; now one.
    #[test]
    fn a_polyline_inside_a_point_is_one_square_regression() {
        let c = Point::new(5.0, 5.0);
        let pts: Vec<Point> = (0..65)
            .map(|k| {
                let a = k as f64 * 2.4;
                c + crate::geom::Vec2::new(a.cos(), a.sin()) * 1e-9
            })
            .collect();
        let p = polyline_path(&pts, 1.1).unwrap();
        let s = squares(&p);
        assert_eq!(s.len(), 1);
        assert!((area2(&s[0]).abs() - 2.0 * 1.21).abs() < 1e-9);
        for q in &s[0] {
            assert!(
                ((*q - c).length() - 1.1 / 2f64.sqrt()).abs() < 1e-8,
                "{q:?}"
            );
        }
        // All points equal: nothing, as before.
        assert!(polyline_path(&[c; 5], 1.1).is_none());
    }

    #[test]
    fn steps_shorter_than_the_shortest_segment_are_skipped() {
        let a = Point::new(1.0, 1.0);
        let pts = [
            a,
            Point::new(1.001, 1.0),
            Point::new(3.0, 1.0),
            Point::new(3.0, 1.002),
            Point::new(3.0, 4.0),
        ];
        let s = squares(&polyline_path(&pts, 1.0).unwrap());
        // Two rectangles, (1, 1)–(3, 1) and (3, 1)–(3, 4), each half a width past its ends.
        assert_eq!(s.len(), 2);
        assert!((area2(&s[0]).abs() - 2.0 * 3.0).abs() < 1e-9);
        assert!((area2(&s[1]).abs() - 2.0 * 4.0).abs() < 1e-9);
        // A step of exactly the shortest segment is kept.
        let at = [a, Point::new(1.0 + SHORTEST_SEGMENT, 1.0)];
        assert_eq!(squares(&polyline_path(&at, 1.0).unwrap()).len(), 1);
        let under = [a, Point::new(1.0 + 0.99 * SHORTEST_SEGMENT, 1.0), a];
        assert_eq!(squares(&polyline_path(&under, 1.0).unwrap()).len(), 1);
    }
}
