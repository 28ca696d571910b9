//! Per-cell signed area and cover accumulation for one scanline.

/// A line piece inside one pixel row, in row-local y (`0 ≤ ya < yb ≤ 1`) and pixel x.
#[derive(Clone, Copy, Debug)]
pub(in crate::raster) struct Piece {
    /// x where the piece meets `ya`.
    pub xa: f32,
    /// Top of the piece, row-local.
    pub ya: f32,
    /// x where the piece meets `yb`.
    pub xb: f32,
    /// Bottom of the piece, row-local.
    pub yb: f32,
    /// +1 downwards, −1 upwards, 0 for a horizontal edge (no area, but it separates windings).
    pub dir: f32,
    /// First column touched.
    pub cmin: u32,
    /// Last column touched.
    pub cmax: u32,
    /// Contour the edge belongs to.
    pub contour: u32,
    /// Position of the edge along its contour.
    pub index: u32,
}

impl Piece {
    /// The part of edge `(x0, y0) → (x1, y1)` (with `y0 < y1`, x within `[0, w]`) inside the row
    /// `[top, top + 1]`, or `None` when it has no height there.
    #[inline]
    pub fn of_edge(
        x0: f32,
        y0: f32,
        x1: f32,
        y1: f32,
        dir: f32,
        top: f32,
        w: f32,
    ) -> Option<Piece> {
        if dir == 0.0 {
            // A horizontal edge: a zero-height piece inside the row, or nothing.
            return (y0 > top && y0 < top + 1.0)
                .then(|| Piece::local(x0, y0 - top, x1, y0 - top, 0.0, w));
        }
        let ya = y0.max(top);
        let yb = y1.min(top + 1.0);
        if yb <= ya {
            return None;
        }
        let k = (x1 - x0) / (y1 - y0);
        let at = |y: f32| {
            if y == y0 {
                x0
            } else if y == y1 {
                x1
            } else {
                (x0 + (y - y0) * k).clamp(x0.min(x1), x0.max(x1))
            }
        };
        let (xa, xb) = (at(ya), at(yb));
        Some(Piece::local(xa, ya - top, xb, yb - top, dir, w))
    }

    /// A piece from row-local coordinates.
    #[inline]
    pub fn local(xa: f32, ya: f32, xb: f32, yb: f32, dir: f32, w: f32) -> Piece {
        // Non-negative after the clamp, so truncation is floor (and needs no libm call).
        let cmin = xa.min(xb).clamp(0.0, w) as u32;
        let cmax = xa.max(xb).clamp(0.0, w) as u32;
        Piece {
            xa,
            ya,
            xb,
            yb,
            dir,
            cmin,
            cmax,
            contour: 0,
            index: 0,
        }
    }
}

/// Add a piece's exact area to the cells it crosses: `acc[c]` gets the signed area right of the
/// piece inside cell `c`, `acc[c + 1]` the rest of the piece's height, so that the prefix sum of
/// `acc` is the winding number integrated over each pixel. `acc` must have `cmax + 2` cells.
#[inline]
pub(in crate::raster) fn accumulate(acc: &mut [f32], p: &Piece) {
    let dy = (p.yb - p.ya) * p.dir;
    let (xl, xr) = if p.xa <= p.xb {
        (p.xa, p.xb)
    } else {
        (p.xb, p.xa)
    };
    let (c0, c1) = (p.cmin as usize, p.cmax as usize);
    if c0 == c1 {
        let xm = 0.5 * (xl + xr) - c0 as f32;
        acc[c0] += dy * (1.0 - xm);
        acc[c0 + 1] += dy * xm;
        return;
    }
    let inv = dy / (xr - xl);
    let mut x = xl;
    for c in c0..=c1 {
        let xe = ((c + 1) as f32).min(xr);
        let d = (xe - x) * inv;
        let xm = 0.5 * (x + xe) - c as f32;
        acc[c] += d * (1.0 - xm);
        acc[c + 1] += d * xm;
        x = xe;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prefix(acc: &[f32]) -> Vec<f32> {
        let mut s = 0.0;
        acc.iter()
            .map(|v| {
                s += v;
                s
            })
            .collect()
    }

    #[test]
    fn vertical_piece_splits_its_cell() {
        let mut acc = vec![0.0; 6];
        accumulate(&mut acc, &Piece::local(1.25, 0.0, 1.25, 1.0, 1.0, 4.0));
        let p = prefix(&acc);
        assert_eq!(&p[..4], &[0.0, 0.75, 1.0, 1.0]);
    }

    #[test]
    fn diagonal_piece_has_triangle_areas() {
        // From (0, 0) to (2, 1), downwards. Right of it: 0.25 of pixel 0 (a triangle), 0.75 of
        // pixel 1 (a half strip plus a triangle), all of pixel 2.
        let mut acc = vec![0.0; 6];
        accumulate(&mut acc, &Piece::local(0.0, 0.0, 2.0, 1.0, 1.0, 4.0));
        let p = prefix(&acc);
        for (got, want) in p.iter().zip([0.25, 0.75, 1.0, 1.0]) {
            assert!((got - want).abs() < 1e-6, "{p:?}");
        }
    }
}
