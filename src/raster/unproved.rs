//! Exact coverage of single pixels: the ones the dense rasterizer's per-pixel proof leaves open
//! (where contours overlap or edges cross).
//!
//! # How
//! Inside one row, the winding number at a point is the signed count of the row's line pieces
//! left of it. The pieces are grouped into chains: runs of consecutive lines of one contour that
//! go one way in y (so a chain crosses each height of the row at most once). A chain that spans
//! the whole height of the row and lies wholly left of a pixel adds the same number to every
//! point of the pixel; one wholly right of it adds nothing. Every other chain that could matter
//! (it reaches into the pixel's columns, or it ends inside the row left of the pixel) is taken
//! into the pixel: its pieces are clipped to the pixel's columns, the parts left of the pixel
//! projected onto its left edge.
//!
//! With those pieces the winding inside the pixel is `F + r(p)`: `r` counts the pieces left of
//! `p`, `F` is the one number the other chains add. The dense pass already gives the winding
//! integrated over the pixel, `v = F + ∫ r`, so `F = v − ∫ r`, rounded (the rounding error of
//! `v` is far below ½; a value not within ¼ of an integer refuses the pixel). The pixel is then
//! cut into strips at every end point and crossing of its pieces; inside a strip the pieces are
//! ordered by x, and the area where the fill rule says inside is summed exactly.

use super::FillRule;

/// A line's part inside a row, in pixel space: `ya < yb` for a moving piece (`dir` ±1 is the
/// line's direction in y), `ya == yb` for a horizontal one (`dir` 0).
#[derive(Clone, Copy, Debug)]
struct RowPiece {
    xa: f64,
    ya: f64,
    xb: f64,
    yb: f64,
    dir: i32,
}

/// A run of consecutive pieces of one contour going one way in y.
#[derive(Clone, Copy, Debug)]
struct RowChain {
    /// Its pieces, `pieces[start..end]`.
    start: usize,
    end: usize,
    dir: i32,
    xmin: f64,
    xmax: f64,
    ymin: f64,
    ymax: f64,
}

/// Buffers for one row's chains and one pixel's pieces, reused.
#[derive(Clone, Debug, Default)]
pub(super) struct Local {
    row: f64,
    pieces: Vec<RowPiece>,
    chains: Vec<RowChain>,
    /// The moving chains that span the row's height, by `xmin`; those from `next` on have not
    /// reached the pixels so far; `active` holds the ones that reach the current pixel.
    full: Vec<u32>,
    next: usize,
    active: Vec<u32>,
    /// The moving chains that end inside the row, by `xmin`.
    partial: Vec<u32>,
    /// A pixel's pieces, in its own coordinates (`[0, 1]²`), `ya < yb`.
    px: Vec<RowPiece>,
    slopes: Vec<f64>,
    ys: Vec<f64>,
    order: Vec<(f64, i32)>,
}

impl Local {
    /// Take row `r`: `ids` are the (ascending) indices into `lines` (`[x0, y0, x1, y1]`) of the
    /// lines that meet the row, `first_of_contour(i)` whether line `i` starts a contour.
    pub(super) fn set_row(
        &mut self,
        r: usize,
        ids: &[u32],
        lines: &[[f32; 4]],
        first_of_contour: impl Fn(u32) -> bool,
    ) {
        self.row = r as f64;
        self.pieces.clear();
        self.chains.clear();
        let (top, bottom) = (r as f64, r as f64 + 1.0);
        let mut prev = u32::MAX;
        for &i in ids {
            let l = lines[i as usize];
            let (x0, y0, x1, y1) = (l[0] as f64, l[1] as f64, l[2] as f64, l[3] as f64);
            let piece = if y0 == y1 {
                if y0 <= top || y0 >= bottom {
                    continue;
                }
                RowPiece {
                    xa: x0,
                    ya: y0,
                    xb: x1,
                    yb: y0,
                    dir: 0,
                }
            } else {
                let (dir, xa, ya, xb, yb) = if y0 < y1 {
                    (1, x0, y0, x1, y1)
                } else {
                    (-1, x1, y1, x0, y0)
                };
                let (ta, tb) = (ya.max(top), yb.min(bottom));
                if tb <= ta {
                    continue;
                }
                let x_at = |y: f64| {
                    if y == ya {
                        xa
                    } else if y == yb {
                        xb
                    } else {
                        (xa + (y - ya) * ((xb - xa) / (yb - ya))).clamp(xa.min(xb), xa.max(xb))
                    }
                };
                RowPiece {
                    xa: x_at(ta),
                    ya: ta,
                    xb: x_at(tb),
                    yb: tb,
                    dir,
                }
            };
            let (lo, hi) = (piece.xa.min(piece.xb), piece.xa.max(piece.xb));
            let joins = prev != u32::MAX && i == prev + 1 && !first_of_contour(i);
            prev = i;
            self.pieces.push(piece);
            let n = self.pieces.len();
            if let Some(c) = self.chains.last_mut().filter(|c| {
                joins && c.end + 1 == n && (piece.dir == 0 || c.dir == 0 || c.dir == piece.dir)
            }) {
                c.end = n;
                if c.dir == 0 {
                    c.dir = piece.dir;
                }
                c.xmin = c.xmin.min(lo);
                c.xmax = c.xmax.max(hi);
                c.ymin = c.ymin.min(piece.ya);
                c.ymax = c.ymax.max(piece.yb);
                continue;
            }
            self.chains.push(RowChain {
                start: n - 1,
                end: n,
                dir: piece.dir,
                xmin: lo,
                xmax: hi,
                ymin: piece.ya,
                ymax: piece.yb,
            });
        }
        self.index_chains();
    }

    /// Sort the row's chains for [`Local::pixel`].
    fn index_chains(&mut self) {
        let (top, chains) = (self.row, &self.chains);
        self.full.clear();
        self.partial.clear();
        self.active.clear();
        self.next = 0;
        for (k, ch) in chains.iter().enumerate().filter(|(_, ch)| ch.dir != 0) {
            if ch.ymin <= top && ch.ymax >= top + 1.0 {
                self.full.push(k as u32);
            } else {
                self.partial.push(k as u32);
            }
        }
        let by_xmin = |a: &u32, b: &u32| {
            chains[*a as usize]
                .xmin
                .total_cmp(&chains[*b as usize].xmin)
        };
        self.full.sort_unstable_by(by_xmin);
        self.partial.sort_unstable_by(by_xmin);
    }

    /// The exact coverage of pixel `c` of the row, whose integrated winding from the dense
    /// pass is `v`; `None` when `v` does not agree with the pieces (the caller then draws the
    /// row another way). Pixels of one row must come in increasing `c`.
    pub(super) fn pixel(&mut self, c: usize, v: f32, rule: FillRule) -> Option<f32> {
        let (x0, top) = (c as f64, self.row);
        self.px.clear();
        let chains = &self.chains;
        // Chains spanning the row matter where they reach the pixel's columns; the others
        // wherever they are left of its right edge.
        while self.next < self.full.len() && chains[self.full[self.next] as usize].xmin <= x0 + 1.0
        {
            self.active.push(self.full[self.next]);
            self.next += 1;
        }
        self.active.retain(|&k| chains[k as usize].xmax >= x0);
        let partial = self
            .partial
            .iter()
            .take_while(|&&k| chains[k as usize].xmin <= x0 + 1.0);
        for &k in self.active.iter().chain(partial) {
            let ch = &chains[k as usize];
            if ch.xmax <= x0 {
                // Wholly left: the chain crosses each height of its span once, left of every
                // point of the pixel, so it acts as one vertical piece on the left edge.
                self.px.push(RowPiece {
                    xa: 0.0,
                    ya: ch.ymin - top,
                    xb: 0.0,
                    yb: ch.ymax - top,
                    dir: ch.dir,
                });
                continue;
            }
            for p in &self.pieces[ch.start..ch.end] {
                if p.dir != 0 {
                    clip_to_pixel(p, x0, top, &mut self.px);
                }
            }
        }
        // The winding the other chains add, from the integrated winding.
        let rel: f64 = self
            .px
            .iter()
            .map(|p| p.dir as f64 * (p.yb - p.ya) * (1.0 - 0.5 * (p.xa + p.xb)))
            .sum();
        let f = v as f64 - rel;
        let base = f.round();
        if (f - base).abs() > 0.25 {
            return None;
        }
        Some(self.area(base as i32, rule) as f32)
    }

    /// The area of the pixel where `base` plus the pieces to the left is inside.
    fn area(&mut self, base: i32, rule: FillRule) -> f64 {
        if self.px.len() > super::rows::clusters::CELL_LINES {
            // Many pieces: their crossings may number the square of them, and the strips
            // below would take the cube; cells instead (`exact::cell_area`).
            let lines: Vec<_> = self
                .px
                .iter()
                .map(|p| super::rows::clusters::CellLine::new(p.xa, p.ya, p.xb, p.yb, p.dir))
                .collect();
            let entering = [(f64::NEG_INFINITY, base)];
            let area =
                super::rows::clusters::cell_area(&lines, &entering, rule, (0.0, 1.0, 0.0, 1.0), 0);
            return area.clamp(0.0, 1.0);
        }
        let inside = |w: i32| match rule {
            FillRule::NonZero => w != 0,
            FillRule::EvenOdd => w & 1 != 0,
        };
        // Slopes once: x(y) = xa + (y − ya)·k.
        self.slopes.clear();
        for p in &self.px {
            self.slopes.push((p.xb - p.xa) / (p.yb - p.ya));
        }
        let (px, k) = (&self.px, &self.slopes);
        let x = |i: usize, y: f64| {
            let p = &px[i];
            (p.xa + (y - p.ya) * k[i]).clamp(p.xa.min(p.xb), p.xa.max(p.xb))
        };
        self.ys.clear();
        self.ys.push(0.0);
        self.ys.push(1.0);
        for (i, a) in px.iter().enumerate() {
            self.ys.push(a.ya);
            self.ys.push(a.yb);
            if a.xa == 0.0 && a.xb == 0.0 {
                // On the left edge: nothing crosses it inside the pixel.
                continue;
            }
            for (j, b) in px.iter().enumerate().skip(i + 1) {
                let (lo, hi) = (a.ya.max(b.ya), a.yb.min(b.yb));
                if hi <= lo || (b.xa == 0.0 && b.xb == 0.0) {
                    continue;
                }
                let (d0, d1) = (x(i, lo) - x(j, lo), x(i, hi) - x(j, hi));
                if (d0 < 0.0 && d1 > 0.0) || (d0 > 0.0 && d1 < 0.0) {
                    self.ys.push(lo + (hi - lo) * (d0 / (d0 - d1)));
                }
            }
        }
        self.ys.sort_unstable_by(f64::total_cmp);
        let mut area = 0.0;
        let order = &mut self.order;
        for w in self.ys.windows(2) {
            let (y0, y1) = (w[0], w[1]);
            if y1 <= y0 {
                continue;
            }
            let mid = 0.5 * (y0 + y1);
            // The pieces spanning the strip, ordered by x (insertion: there are few).
            order.clear();
            for (i, p) in px.iter().enumerate() {
                if p.ya < mid && p.yb > mid {
                    let e = (x(i, mid), p.dir);
                    let mut at = order.len();
                    order.push(e);
                    while at > 0 && order[at - 1].0 > e.0 {
                        order[at] = order[at - 1];
                        at -= 1;
                    }
                    order[at] = e;
                }
            }
            let (mut w, mut prev, mut run) = (base, 0.0, 0.0);
            for &(x, d) in order.iter() {
                if inside(w) {
                    run += x - prev;
                }
                w += d;
                prev = x;
            }
            if inside(w) {
                run += 1.0 - prev;
            }
            area += run * (y1 - y0);
        }
        area.clamp(0.0, 1.0)
    }
}

/// Piece `p` (row coordinates) in the coordinates of the pixel with left edge `x0` and top
/// `top`: cut where it crosses the pixel's left and right edges; parts left of the pixel become
/// vertical on its left edge, parts right of it go (they add nothing inside).
fn clip_to_pixel(p: &RowPiece, x0: f64, top: f64, out: &mut Vec<RowPiece>) {
    let (xa, xb) = (p.xa - x0, p.xb - x0);
    let (ya, yb) = (p.ya - top, p.yb - top);
    let mut ts = [0.0, 1.0, 1.0, 1.0];
    let mut n = 1;
    for e in [0.0, 1.0] {
        if (xa < e && xb > e) || (xa > e && xb < e) {
            ts[n] = (e - xa) / (xb - xa);
            n += 1;
        }
    }
    ts[n] = 1.0;
    if n == 3 && ts[1] > ts[2] {
        ts.swap(1, 2);
    }
    let at = |t: f64| {
        if t == 0.0 {
            (xa, ya)
        } else if t == 1.0 {
            (xb, yb)
        } else {
            (xa + (xb - xa) * t, ya + (yb - ya) * t)
        }
    };
    let mut a = at(0.0);
    for &t in &ts[1..=n] {
        let b = at(t);
        let mid = 0.5 * (a.0 + b.0);
        if b.1 > a.1 && mid <= 1.0 {
            let (xa, xb) = if mid < 0.0 {
                (0.0, 0.0)
            } else {
                (a.0.clamp(0.0, 1.0), b.0.clamp(0.0, 1.0))
            };
            if let Some(q) = out.last_mut().filter(|q| {
                // Left of the pixel, following on from the last piece: one piece.
                xa == 0.0 && xb == 0.0 && q.xa == 0.0 && q.xb == 0.0 && q.dir == p.dir
            }) {
                if q.yb == a.1 {
                    q.yb = b.1;
                    a = b;
                    continue;
                }
                if q.ya == b.1 {
                    q.ya = a.1;
                    a = b;
                    continue;
                }
            }
            out.push(RowPiece {
                xa,
                ya: a.1,
                xb,
                yb: b.1,
                dir: p.dir,
            });
        }
        a = b;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Pixel `c`'s coverage for closed polygons in row 0, given its integrated winding `v`
    /// (worked out by hand in each test).
    fn cover(polys: &[&[(f32, f32)]], c: usize, v: f32, rule: FillRule) -> Option<f32> {
        let mut lines = vec![[0.0f32; 4]];
        let mut firsts = Vec::new();
        for p in polys {
            firsts.push(lines.len() as u32);
            for k in 0..p.len() {
                let (a, b) = (p[k], p[(k + 1) % p.len()]);
                lines.push([a.0, a.1, b.0, b.1]);
            }
        }
        let ids: Vec<u32> = (1..lines.len() as u32).collect();
        let mut l = Local::default();
        l.set_row(0, &ids, &lines, |i| firsts.contains(&i));
        l.pixel(c, v, rule)
    }

    const UPPER_LEFT: &[(f32, f32)] = &[(0.0, 0.0), (1.0, 0.0), (0.0, 1.0)];
    const LOWER_RIGHT: &[(f32, f32)] = &[(1.0, 1.0), (0.0, 1.0), (1.0, 0.0)];
    const SQUARE: &[(f32, f32)] = &[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)];
    const INNER: &[(f32, f32)] = &[(0.25, 0.25), (0.75, 0.25), (0.75, 0.75), (0.25, 0.75)];

    #[test]
    fn two_triangles_sharing_a_side_cover_the_pixel() {
        // Both have winding −1 (the left edge going up, and the shared diagonal): v = −1.
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = cover(&[UPPER_LEFT, LOWER_RIGHT], 0, -1.0, rule).unwrap();
            assert!((got - 1.0).abs() < 1e-6, "{rule:?}: {got}");
        }
    }

    #[test]
    fn nested_squares_of_one_orientation() {
        // Winding −1 in the square, −2 in the inner quarter: v = −1.25.
        let nz = cover(&[SQUARE, INNER], 0, -1.25, FillRule::NonZero).unwrap();
        let eo = cover(&[SQUARE, INNER], 0, -1.25, FillRule::EvenOdd).unwrap();
        assert!((nz - 1.0).abs() < 1e-6, "{nz}");
        assert!((eo - 0.75).abs() < 1e-6, "{eo}");
    }

    #[test]
    fn a_square_wholly_left_adds_its_winding() {
        // The square's right side at x = 1 lies on pixel 1's left edge: pixel 1 is outside
        // the square but in its winding's reach only through that side, which adds nothing
        // to the points right of it after the left side takes it away. v = 0: coverage 0.
        let got = cover(&[SQUARE, INNER], 1, 0.0, FillRule::NonZero).unwrap();
        assert!(got.abs() < 1e-6, "{got}");
    }

    #[test]
    fn an_integral_that_disagrees_is_refused() {
        assert!(cover(&[SQUARE, INNER], 0, -1.75, FillRule::NonZero).is_none());
    }
}
