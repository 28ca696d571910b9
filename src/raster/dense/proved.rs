//! Lines of a proved outline, straight into the accumulator.

use super::*;

/// Lines of a proved outline, straight into the accumulator.
///
/// A chord with both ends in one pixel (most chords, at fine tolerances) adds its area and cover
/// to a pending pixel held here, written out when a chord lands elsewhere: consecutive chords then
/// add to two values of the sink, not to the grid (the sink stays in memory, as the calls that
/// leave the pixel take it). Longer chords take [`Grid::line`]. The pending pixel is
/// always the current point's cell (none only while that is the row below the image), so a
/// chord's first piece adds to it without a test.
pub(crate) struct ProvedSink<'a, const MARK: bool = true> {
    pub(super) grid: &'a mut Grid,
    /// The row buffer for [`ProvedSink::finish_rows`].
    pub(super) row: &'a mut Vec<u8>,
    pub(super) start: (f32, f32),
    pub(super) cur: (f32, f32),
    /// The cell of `cur`.
    pub(super) cr: usize,
    pub(super) cc: usize,
    /// The pending pixel's row and column (`usize::MAX`: none), and its two deltas.
    pub(super) pr: usize,
    pub(super) pc: usize,
    pub(super) pa: f32,
    pub(super) pb: f32,
    /// The end of the last [`ProvedSink::segment`], as given (NaN: none, or projected).
    pub(super) last: Point,
    /// What the lines count: 1, or −1 for pieces with the inside on their left
    /// ([`ProvedSink::signed_segment`]). The pending pixel's deltas are kept in this sign:
    /// multiplied by it when written out.
    pub(super) sign: f32,
}

impl<'a, const MARK: bool> ProvedSink<'a, MARK> {
    pub(super) fn new(grid: &'a mut Grid, row: &'a mut Vec<u8>) -> ProvedSink<'a, MARK> {
        let grid_rows = grid.height;
        ProvedSink {
            grid,
            row,
            start: (0.0, 0.0),
            cur: (0.0, 0.0),
            cr: 0,
            cc: 0,
            pr: if grid_rows > 0 { 0 } else { usize::MAX },
            pc: 0,
            pa: 0.0,
            pb: 0.0,
            last: Point::new(f64::NAN, f64::NAN),
            sign: 1.0,
        }
    }

    /// Write the pending pixel out.
    #[inline(always)]
    pub(super) fn flush(&mut self) {
        if self.pr != usize::MAX {
            let g = &mut *self.grid;
            let at = self.pr * g.stride + self.pc;
            g.acc[at] += self.sign * self.pa;
            g.acc[at + 1] += self.sign * self.pb;
            if MARK {
                mark(&mut g.bits[self.pr * g.words..], self.pc, self.pc + 1);
            }
        }
    }

    /// A chord from the current point (whose cell is `(self.cr, self.cc)`) to `b`.
    #[inline(always)]
    pub(super) fn chord(&mut self, b: (f32, f32)) {
        let a = self.cur;
        let (r, c) = (self.cr, self.cc);
        self.cur = b;
        // Whether `b` is in the same cell, by comparisons (the points are clamped, never
        // negative or NaN): the same test as equal indices, without two conversions.
        let (y, x) = (fl(r), fl(c));
        if b.0 >= x && b.0 < x + 1.0 && b.1 >= y && b.1 < y + 1.0 && r < self.grid.height {
            self.add_pending(c, a, b);
        } else {
            let (rb, cb) = (idx(b.1), idx(b.0));
            (self.cr, self.cc) = (rb, cb);
            self.across(a, b, (r, c), (rb, cb));
        }
    }

    /// A chord whose ends are in different pixels, `(r, c)` and `(rb, cb)` (row, column).
    #[inline(never)]
    pub(super) fn across(
        &mut self,
        a: (f32, f32),
        b: (f32, f32),
        (r, c): (usize, usize),
        (rb, cb): (usize, usize),
    ) {
        let h = self.grid.height;
        if r == rb && r < h && (c + 1 == cb || cb + 1 == c) {
            // Across one vertical pixel edge: a piece on each side.
            let xs = fl(c.max(cb));
            let ys = a.1 + (xs - a.0) * ((b.1 - a.1) / (b.0 - a.0));
            let ys = clamp_to(ys, a.1.min(b.1), a.1.max(b.1));
            self.add_pending(c, a, (xs, ys));
            self.start_pending(r, cb, (xs, ys), b);
        } else if c == cb && (r + 1 == rb || rb + 1 == r) && r.max(rb) < h {
            // Across one horizontal pixel edge.
            let ys = fl(r.max(rb));
            let xs = a.0 + (ys - a.1) * ((b.0 - a.0) / (b.1 - a.1));
            let xs = clamp_to(xs, a.0.min(b.0), a.0.max(b.0));
            self.add_pending(c, a, (xs, ys));
            self.start_pending(rb, c, (xs, ys), b);
        } else if (c + 1 == cb || cb + 1 == c) && (r + 1 == rb || rb + 1 == r) && r.max(rb) < h {
            // Across a vertical and a horizontal edge, into a diagonal neighbour: three pieces,
            // through the column or the row neighbour, whichever edge comes first.
            let (xs, ys) = (fl(c.max(cb)), fl(r.max(rb)));
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let (tx, ty) = ((xs - a.0) / dx, (ys - a.1) / dy);
            let within = |v: f32, k: usize| clamp_to(v, fl(k), fl(k) + 1.0);
            if tx <= ty {
                let p = (xs, within(a.1 + tx * dy, r));
                let q = (within(a.0 + ty * dx, cb), ys);
                self.add_pending(c, a, p);
                self.start_pending(r, cb, p, q);
                self.start_pending(rb, cb, q, b);
            } else {
                let p = (within(a.0 + ty * dx, c), ys);
                let q = (xs, within(a.1 + tx * dy, rb));
                self.add_pending(c, a, p);
                self.start_pending(rb, c, p, q);
                self.start_pending(rb, cb, q, b);
            }
        } else if r != rb && r.abs_diff(rb) + c.abs_diff(cb) <= WALK_MAX_EDGES && r.max(rb) < h {
            // A few pixel edges, not all in one row: cut at each. (In one row the row's own
            // walk below costs less; and marked and unmarked images must take the same road
            // to the same bits, see `unmarked_small_images_match_marked_ones`.)
            self.walk(a, b, (r, c), (rb, cb));
        } else {
            self.grid
                .line::<MARK>((a.0, a.1, b.0, b.1), self.sign, |_, _, _| {});
            self.pend_at(rb, cb);
        }
    }

    /// A short chord across several pixel edges, cut at each (the nearer of the next vertical
    /// and the next horizontal edge first) into pieces inside one pixel each, accumulated
    /// through the pending pixel: `|rb − r|` row steps and `|cb − c|` column steps exactly.
    #[inline(never)]
    pub(super) fn walk(
        &mut self,
        a: (f32, f32),
        b: (f32, f32),
        (mut r, mut c): (usize, usize),
        (rb, cb): (usize, usize),
    ) {
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let (mut cols, mut rows) = (c.abs_diff(cb), r.abs_diff(rb));
        let (right, down) = (cb > c, rb > r);
        // The parameter along the chord of the next edge each way (∞ when none is crossed).
        let (ix, iy) = (1.0 / dx, 1.0 / dy);
        let edge_x = |c: usize| if right { fl(c + 1) } else { fl(c) };
        let edge_y = |r: usize| if down { fl(r + 1) } else { fl(r) };
        let within = |v: f32, k: usize| clamp_to(v, fl(k), fl(k) + 1.0);
        let mut p = a;
        let mut first = true;
        while cols + rows > 0 {
            let tx = if cols > 0 {
                (edge_x(c) - a.0) * ix
            } else {
                f32::INFINITY
            };
            let ty = if rows > 0 {
                (edge_y(r) - a.1) * iy
            } else {
                f32::INFINITY
            };
            let (q, next) = if tx <= ty {
                let q = (edge_x(c), within(a.1 + tx * dy, r));
                cols -= 1;
                (q, (r, if right { c + 1 } else { c - 1 }))
            } else {
                let q = (within(a.0 + ty * dx, c), edge_y(r));
                rows -= 1;
                (q, (if down { r + 1 } else { r - 1 }, c))
            };
            if first {
                self.add_pending(c, p, q);
                first = false;
            } else {
                self.start_pending(r, c, p, q);
            }
            p = q;
            (r, c) = next;
        }
        self.start_pending(r, c, p, b);
    }

    /// A chord piece from `a` to `b` inside the pending pixel (column `c`): the area right of it
    /// and the rest of its height.
    #[inline(always)]
    pub(super) fn add_pending(&mut self, c: usize, a: (f32, f32), b: (f32, f32)) {
        let d = b.1 - a.1;
        let xm = 0.5 * (a.0 + b.0) - fl(c);
        self.pa += d - d * xm;
        self.pb += d * xm;
    }

    /// A chord piece from `a` to `b` inside pixel `(c, r)`, which becomes the pending one.
    #[inline(always)]
    pub(super) fn start_pending(&mut self, r: usize, c: usize, a: (f32, f32), b: (f32, f32)) {
        self.flush();
        let d = b.1 - a.1;
        let xm = 0.5 * (a.0 + b.0) - fl(c);
        (self.pr, self.pc, self.pa, self.pb) = (r, c, d - d * xm, d * xm);
    }

    /// Make cell `(c, r)` the pending pixel, empty (none below the image).
    #[inline(always)]
    pub(super) fn pend_at(&mut self, r: usize, c: usize) {
        self.flush();
        self.pr = if r < self.grid.height { r } else { usize::MAX };
        (self.pc, self.pa, self.pb) = (c, 0.0, 0.0);
    }

    /// A line from `a` to `b`, not joined to the previous one (either may lie outside the
    /// image: cut and projected as [`DenseRasterizer::line_to`] does). For lines that together
    /// bound windings 0 and 1 only, in any order; no contour is closed after them.
    pub(crate) fn segment(&mut self, a: Point, b: Point) {
        let (w, h) = (self.grid.wf as f64, self.grid.hf as f64);
        let inside = |p: Point| p.x >= 0.0 && p.x <= w && p.y >= 0.0 && p.y <= h;
        // A line from the end of the last (most come so): no test or jump for `a`.
        let joined = a == self.last;
        if inside(b) && (joined || inside(a)) {
            if !joined {
                self.jump(self.grid.clamp(a));
            }
            self.chord(self.grid.clamp(b));
            self.last = b;
        } else {
            project_pieces(a, b, w, h, |p, q| {
                self.jump(p);
                self.chord(q)
            });
            self.last = Point::new(f64::NAN, f64::NAN);
        }
        // Nothing to close at the end.
        self.start = self.cur;
    }

    /// [`ProvedSink::segment`] for a boundary piece: `right` when the inside is on its right
    /// (it adds as given), else on its left (it counts negatively, as if turned round). Pieces
    /// given in their lines' own direction then join end to end whichever side they bound.
    pub(crate) fn signed_segment(&mut self, a: Point, b: Point, right: bool) {
        // ±1 from the bit, and the pending pixel's deltas into the new sign (times ±1, exact),
        // without a branch: under even-odd the sides alternate at every crossing.
        let sign = f32::from_bits(0x3f80_0000 | (u32::from(!right) << 31));
        let flip = sign * self.sign;
        (self.pa, self.pb, self.sign) = (self.pa * flip, self.pb * flip, sign);
        self.segment(a, b);
    }

    /// Move the current point to `a` (clamped) without a line.
    #[inline(always)]
    pub(super) fn jump(&mut self, a: (f32, f32)) {
        if a != self.cur {
            self.cur = a;
            (self.cr, self.cc) = (idx(a.1), idx(a.0));
            self.pend_at(self.cr, self.cc);
        }
    }

    /// Fill `poly` through the boundary of its inside (non-zero rule) and sweep into `out`, as
    /// [`ProvedSink::finish`]. Were the boundary refused after some pieces, the image is left
    /// unswept, and the next one clears it.
    pub(crate) fn finish_boundary(
        mut self,
        poly: &mut crate::raster::boundary::Polygon,
        out: &mut [u8],
    ) -> Result<(), crate::raster::boundary::Refused> {
        poly.boundary_into(FillRule::NonZero, |a, b, right| {
            self.signed_segment(a, b, right)
        })?;
        self.finish(out);
        Ok(())
    }

    /// Close the last contour and sweep into `out` (`width × height`, zero on entry).
    pub(crate) fn finish(mut self, out: &mut [u8]) {
        self.chord(self.start);
        self.flush();
        // Windings 0 and one other value: both rules give the same coverage.
        if MARK {
            self.grid.sweep(FillRule::NonZero, out, |_| true);
        } else {
            self.grid.sweep_unmarked(out);
        }
    }
}

/// Path fills: marked cells, swept row by row.
impl ProvedSink<'_, true> {
    /// [`ProvedSink::finish`] row by row into `sink` (see [`DenseRasterizer::finish_rows`]).
    pub(crate) fn finish_rows(mut self, sink: &mut impl RowSink) {
        self.chord(self.start);
        self.flush();
        self.grid
            .sweep_spans(FillRule::NonZero, self.row, |_| true, sink);
    }

    /// A line from the current point, which was `from` before clamping, to `p`, which may lie
    /// outside the image: cut and projected as [`DenseRasterizer::line_to`] does.
    pub(crate) fn line_from(&mut self, from: Point, p: Point) {
        let (w, h) = (self.grid.wf as f64, self.grid.hf as f64);
        let inside = |p: Point| p.x >= 0.0 && p.x <= w && p.y >= 0.0 && p.y <= h;
        if inside(from) && inside(p) {
            self.line_to(p);
        } else {
            project_pieces(from, p, w, h, |_, q| self.chord(q));
        }
    }
}

impl<const MARK: bool> LineSink for ProvedSink<'_, MARK> {
    #[inline]
    fn move_to(&mut self, p: Point) {
        self.chord(self.start);
        let p = self.grid.clamp(p);
        self.start = p;
        self.cur = p;
        (self.cr, self.cc) = (idx(p.1), idx(p.0));
        self.pend_at(self.cr, self.cc);
    }
    #[inline(always)]
    fn line_to(&mut self, p: Point) {
        let p = self.grid.clamp(p);
        self.chord(p);
    }
    #[inline(always)]
    fn quad_counted(&mut self, p0: Point, p1: Point, p2: Point, _k: usize, _tolerance: f64) {
        // A glyph's bitmap is its control box, so its control points lie inside the image
        // but for roundings (debug builds check it): clamped in, as `line_to` clamps vertices.
        let (w, h) = (self.grid.wf as f64, self.grid.hf as f64);
        debug_assert!([p0, p1, p2].iter().all(|p| {
            let slack = 1e-6;
            p.x >= -slack && p.x <= w + slack && p.y >= -slack && p.y <= h + slack
        }));
        let c = |p: Point| Point::new(clamp_into(p.x, w), clamp_into(p.y, h));
        self.quad_exact(c(p0), c(p1), c(p2));
    }
}
