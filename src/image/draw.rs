//! Drawing helpers for diagrams: thin polylines, dots and polygons, all as filled paths
//! through the same rasterizer.

use super::{Color, Paint, Pixmap};
use crate::geom::{Affine, Point};
use crate::path::{Path, PathBuilder, PathError};
use crate::raster::RasterError;

/// A path covering a polyline stroked with `width` (butt ends; each segment is a quad, joined by
/// the non-zero rule so overlaps are not drawn twice).
pub fn polyline_path(pts: &[Point], width: f64) -> Option<Path> {
    let mut b = PathBuilder::new();
    let h = 0.5 * width;
    let mut any = false;
    for w in pts.windows(2) {
        let d = w[1] - w[0];
        let Some(u) = d.normalize() else { continue };
        let n = crate::geom::Vec2::new(-u.y, u.x) * h;
        let e = u * h;
        let (a, c) = (w[0] - e, w[1] + e);
        // Consistent orientation so the union fills under non-zero.
        b.move_to((a + n).x, (a + n).y)
            .line_to((c + n).x, (c + n).y)
            .line_to((c - n).x, (c - n).y)
            .line_to((a - n).x, (a - n).y)
            .close();
        any = true;
    }
    if !any {
        return None;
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
            &Paint {
                color,
                ..Paint::default()
            },
            &Affine::IDENTITY,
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
