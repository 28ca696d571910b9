//! The aliased road (no anti-aliasing, SVG's `shape-rendering="crispEdges"`): a pixel is
//! covered, 255, when its centre is inside the path under the fill rule, and 0 otherwise.
//!
//! Each row's centre line `y + ½` crosses the path's flattened lines at points whose windings
//! are summed from the left; a line counts when `y0 ≤ y + ½ < y1` (its top end in, its bottom
//! end out), so a vertex on the centre line is counted once, and a pixel whose centre lies on
//! an edge is inside when the edge is its left one.

use super::{FillRule, RasterError, RowSink};
use crate::geom::{Affine, Point, Rect};
use crate::path::Path;

/// One flattened line, top end first: `dir` is +1 when it ran downwards.
struct Edge {
    y0: f64,
    y1: f64,
    x0: f64,
    /// dx / dy.
    slope: f64,
    dir: i32,
}

/// Fill `path` (mapped to pixels by `transform`) into a `width × height` image, aliased.
pub(crate) fn fill_aliased(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    tolerance: f64,
    (width, height): (u32, u32),
    sink: &mut impl RowSink,
) -> Result<(), RasterError> {
    let moved = path
        .transform(transform)
        .map_err(|_| RasterError::NonFinite)?;
    let clip = Rect::new(-1.0, -1.0, width as f64 + 1.0, height as f64 + 1.0);
    let mut edges = Vec::new();
    crate::flatten::flatten_clipped(
        moved.segments(true),
        tolerance,
        Some(clip),
        |a: Point, b: Point| {
            if a.y == b.y {
                return;
            }
            let (t, u, dir) = if a.y < b.y { (a, b, 1) } else { (b, a, -1) };
            edges.push(Edge {
                y0: t.y,
                y1: u.y,
                x0: t.x,
                slope: (u.x - t.x) / (u.y - t.y),
                dir,
            });
        },
    );
    edges.sort_by(|a, b| a.y0.total_cmp(&b.y0));
    let mut next = 0;
    let mut active: Vec<usize> = Vec::new();
    let mut xs: Vec<(f64, i32)> = Vec::new();
    // The first row whose centre any edge reaches.
    let first = edges.first().map_or(height, |e| {
        (e.y0 - 0.5).ceil().clamp(0.0, height as f64) as u32
    });
    for y in first..height {
        let yc = y as f64 + 0.5;
        while next < edges.len() && edges[next].y0 <= yc {
            active.push(next);
            next += 1;
        }
        active.retain(|&i| edges[i].y1 > yc);
        if active.is_empty() {
            if next == edges.len() {
                break;
            }
            continue;
        }
        xs.clear();
        xs.extend(active.iter().map(|&i| {
            let e = &edges[i];
            (e.x0 + (yc - e.y0) * e.slope, e.dir)
        }));
        xs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut wind = 0;
        for k in 0..xs.len() {
            wind += xs[k].1;
            let inside = match rule {
                FillRule::NonZero => wind != 0,
                FillRule::EvenOdd => wind % 2 != 0,
            };
            if !inside || k + 1 == xs.len() {
                continue;
            }
            // Pixels whose centres lie in [xa, xb).
            let first_px = (xs[k].0 - 0.5).ceil().max(0.0);
            let end_px = (xs[k + 1].0 - 0.5).ceil().min(width as f64);
            if end_px > first_px {
                sink.run(y, first_px as u32, (end_px - first_px) as u32, 255);
            }
        }
    }
    Ok(())
}
