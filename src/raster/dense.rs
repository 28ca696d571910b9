//! Dense accumulation (glyphs, and path fills in bands of rows), with a per-pixel proof that it
//! is exact.
//!
//! # What it computes
//! The same coverage as [`super::Rasterizer`], under the non-zero or the even-odd rule: the area
//! of each pixel inside the polyline, linear, 8 bits. Lines are in pixel space, y-down. A line
//! leaving `[0, width] × [0, height]` is cut where it crosses the border and each piece outside
//! is projected onto it (see `project_pieces`), which leaves the coverage inside unchanged.
//!
//! # How
//! Lines go straight into a `width × height` buffer of signed area and cover, as in font-rs; one
//! prefix sum per row then gives the winding number integrated over each pixel. There are no
//! per-row edge lists, sorts or clusters.
//!
//! A proved glyph's quadratics go in without chords ([`ProvedSink::quad_exact`]): each is cut
//! where it turns in x or y, and each monotone piece walks through the pixel edges it crosses,
//! the parameter of each crossing solved for in closed form, each pixel getting the piece's
//! exact height and `∫ (x − column) dy`, the polynomial's integral. The accumulated values are
//! then those of the curve itself, to `f64` and then `f32` rounding. (Cubics keep their chords:
//! solving a cubic for every crossing, by Newton's steps, made Cantarell's glyphs 1.6–2.5× slower.)
//!
//! Integrated winding maps exactly to coverage in a pixel whose winding numbers are two
//! consecutive integers, under either rule. Two ways to know that, cheapest first:
//!
//! - for a whole outline, once: [`super::winding_is_zero_or_one`] proves that every flattening
//!   of it has windings 0 and one other value only (the glyph outline cache does this, and path
//!   fills for paths of up to 256 pieces). Lines then only accumulate;
//! - per pixel, as lines arrive ([`DenseRasterizer::begin`]): the winding numbers in a pixel are
//!   two consecutive integers when every part of the outline inside the (open) pixel belongs to
//!   one chain of consecutive lines of one contour that is monotone along some direction. A
//!   straight path between two points of the pixel crosses such a chain alternately from either
//!   side, so their windings differ by at most one. A chain is monotone while its directions fit
//!   in an arc under a half turn, or all go weakly one way along an axis. Every pixel a line
//!   touches records its chain so far (last line, direction arc, shared axes); a line of another
//!   contour, or one that would end the monotony, makes the pixel unproved. A chain may leave the
//!   pixel and come back (the lines in between join it), and may run through the contour's
//!   start (its last lines and its first ones form one chain).
//!
//! An unproved pixel (contours overlapping in it, edges crossing, a chain turning round) gets its
//! exact coverage on its own from the lines of its row ([`super::local`]), using the integrated
//! winding the dense pass computed for it. A row that [`super::local`] refuses (which the
//! rounding of ordinary inputs never causes) is drawn again by the row rasterizer.
//!
//! # Limits
//! Memory is `width × height` cells: images over [`DENSE_MAX_PIXELS`] go to the row rasterizer
//! whole, and path fills ([`super::fill_path_rows`]) cut larger images into bands.

use super::local::Local;
use super::{coverage, to_u8, BezierPiece, FillRule, Rasterizer};

/// Where swept coverage goes, row by row (linear 8-bit coverage; pixels not given are 0).
pub trait RowSink {
    /// Coverage `cov` for pixels `x0 .. x0 + cov.len()` of row `y`.
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]);
    /// Coverage `cov` (not 0) for each of pixels `x0 .. x0 + len` of row `y`.
    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8);
    /// The shortest stretch of one coverage value that is given as a run; shorter ones are
    /// written into the spans around them. A sink whose runs cost more than that many pixels
    /// of a span asks for longer ones (default 16).
    #[inline]
    fn run_min(&self) -> usize {
        RUN_MIN
    }
}

/// Runs of one coverage value at least this long are given to a [`RowSink`] as runs, unless
/// it asks otherwise ([`RowSink::run_min`]).
pub(crate) const RUN_MIN: usize = 16;

/// Something lines go into: the dense rasterizer, tracked or proved.
pub(crate) trait LineSink {
    /// Start a contour at `p` (closing the previous one).
    fn move_to(&mut self, p: Point);
    /// A line from the current point to `p`.
    fn line_to(&mut self, p: Point);
    /// The quadratic from the current point `p0` through `p1` to `p2`, flattened into `k`
    /// chords as [`uniform::quad_counted`] gives them.
    #[inline(always)]
    fn quad_counted(&mut self, p0: Point, p1: Point, p2: Point, k: usize, tolerance: f64) {
        uniform::quad_counted(p0, p1, p2, k, tolerance, |p| self.line_to(p));
    }
}
use crate::flatten::uniform;
use crate::geom::Point;

/// Per-pixel state: the last line's index in the low 32 bits, then the chain's direction arc
/// (first and last sector, counter-clockwise), then two flags.
const INDEX_MASK: u64 = 0xffff_ffff;
const LO_SHIFT: u32 = 32;
const HI_SHIFT: u32 = 40;
const HEAD: u64 = 1 << 48;
const WRAP: u64 = 1 << 49;
const AXES_SHIFT: u32 = 50;
const ARC_SHIFT: u32 = 54;
/// Set once the pixel is unproved (it is then in `bad_cells`).
const FAILED: u64 = 1 << 63;

/// Axis directions a line goes along weakly, one bit each: a chain whose lines share one is
/// weakly monotone along that axis, which allows exact half turns (a U of three sides).
const DX_POS: u8 = 1;
const DX_NEG: u8 = 2;
const DY_POS: u8 = 4;
const DY_NEG: u8 = 8;

#[inline]
fn axes(dx: f32, dy: f32) -> u8 {
    (if dx >= 0.0 { DX_POS } else { 0 })
        | (if dx <= 0.0 { DX_NEG } else { 0 })
        | (if dy >= 0.0 { DY_POS } else { 0 })
        | (if dy <= 0.0 { DY_NEG } else { 0 })
}

/// Directions are quantized to 256 sectors of a pseudo-angle that is exact on the axes and
/// opposite for opposite directions (the half turn is 128 sectors). A chain whose directions lie
/// in at most this many consecutive sectors turns by less than a half turn (with room for
/// rounding at the sector boundaries), so it is monotone along the arc's bisector.
const MAX_ARC: u32 = 126;

/// The most lines a chain may run outside a pixel before coming back (a bound on the work per
/// pixel, not needed for the proof).
const MAX_GAP: u32 = 256;

/// How far into a contour a pixel's first line may be for its chain to start at the contour's
/// first line (so that it can join the contour's last lines).
const MAX_HEAD: u32 = 16;

/// The sector of a direction, `0..256`, counter-clockwise in y-down pixel space from `+x`.
#[inline]
pub(super) fn sector(dx: f32, dy: f32) -> u8 {
    let p = dy / (dx.abs() + dy.abs());
    let a = if dx >= 0.0 {
        if dy >= 0.0 {
            p
        } else {
            4.0 + p
        }
    } else {
        2.0 - p
    };
    ((a * 64.0) as u32 & 255) as u8
}

/// The arc `lo ..= hi` grown to hold sector `s`, or `None` when it would reach a half turn.
#[inline]
pub(super) fn grow_arc(lo: u8, hi: u8, s: u8) -> Option<(u8, u8)> {
    let len = hi.wrapping_sub(lo) as u32;
    if (s.wrapping_sub(lo) as u32) <= len {
        return Some((lo, hi));
    }
    // Extend on the nearer side.
    let up = s.wrapping_sub(lo) as u32; // new arc lo ..= s
    let down = hi.wrapping_sub(s) as u32; // new arc s ..= hi
    let (arc, lo, hi) = if up <= down {
        (up, lo, s)
    } else {
        (down, s, hi)
    };
    (arc < MAX_ARC).then_some((lo, hi))
}

/// What a chain of lines has in common: a direction arc under a half turn (when `arc`), and the
/// axes every line goes along weakly. The chain is monotone while either holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct Chain {
    lo: u8,
    hi: u8,
    axes: u8,
    arc: bool,
}

impl Chain {
    /// The chain of one line of direction `d` (sector in the low byte, axes in the high one).
    #[inline]
    fn of(d: u16) -> Chain {
        let s = d as u8;
        Chain {
            lo: s,
            hi: s,
            axes: (d >> 8) as u8,
            arc: true,
        }
    }

    /// The chain with one more line, or `None` when it is no longer monotone.
    #[inline]
    fn with(self, d: u16) -> Option<Chain> {
        let axes = self.axes & (d >> 8) as u8;
        let (lo, hi, arc) = match self.arc.then(|| grow_arc(self.lo, self.hi, d as u8)) {
            Some(Some((lo, hi))) => (lo, hi, true),
            _ => (self.lo, self.hi, false),
        };
        (arc || axes != 0).then_some(Chain { lo, hi, axes, arc })
    }

    #[inline]
    fn pack(self, i: u32, flags: u64) -> u64 {
        i as u64
            | (self.lo as u64) << LO_SHIFT
            | (self.hi as u64) << HI_SHIFT
            | (self.axes as u64) << AXES_SHIFT
            | (self.arc as u64) << ARC_SHIFT
            | flags
    }

    #[inline]
    fn unpack(s: u64) -> Chain {
        Chain {
            lo: (s >> LO_SHIFT) as u8,
            hi: (s >> HI_SHIFT) as u8,
            axes: (s >> AXES_SHIFT) as u8 & 15,
            arc: (s >> ARC_SHIFT) & 1 != 0,
        }
    }
}

/// The accumulation buffers: signed area and cover per cell, rows of `width + 2` cells, and one
/// bit per cell that any line wrote to. Both are all zero between images: the sweep clears what
/// it reads, so nothing is cleared per image.
#[derive(Clone, Debug, Default)]
struct Grid {
    width: usize,
    height: usize,
    stride: usize,
    words: usize,
    acc: Vec<f32>,
    bits: Vec<u64>,
    wf: f32,
    hf: f32,
    /// Set between `reset` and the sweep: an image left unfinished leaves cells to clear.
    dirty: bool,
}

impl Grid {
    fn reset(&mut self, width: u32, height: u32) {
        if self.dirty {
            self.clear();
        }
        self.dirty = true;
        let (w, h) = (width as usize, height as usize);
        self.width = w;
        self.height = h;
        self.stride = w + 2;
        self.words = (w + 2).div_ceil(64);
        self.wf = w as f32;
        self.hf = h as f32;
        // Growing only: the existing cells are zero already. Buffers left large by one big image
        // are given back when a much smaller one comes.
        let cells = self.stride * h;
        fit(&mut self.acc, cells);
        fit(&mut self.bits, self.words * h);
    }

    /// Zero everything (after a fallback, which does not sweep).
    fn clear(&mut self) {
        self.dirty = false;
        self.acc.fill(0.0);
        self.bits.fill(0);
    }

    /// A point clamped into the image; NaN becomes 0.
    #[inline(always)]
    fn clamp(&self, p: Point) -> (f32, f32) {
        clamp_point(p, self.wf, self.hf)
    }

    /// Accumulate a line (inside the image), counted `sign` times (1, or −1 for a line counted
    /// as if turned round); `row(r, xa, xb)` sees each row it crosses.
    ///
    /// With `MARK` the cells written are marked in `bits` (a sweep visits those only); without,
    /// the image is swept cell by cell ([`Grid::sweep_unmarked`]), which costs less for small
    /// images.
    #[inline(always)]
    fn line<const MARK: bool>(
        &mut self,
        (x0, y0, x1, y1): (f32, f32, f32, f32),
        sign: f32,
        mut row: impl FnMut(usize, f32, f32),
    ) {
        if y0 == y1 {
            return;
        }
        let (dir, x0, y0, x1, y1) = if y0 < y1 {
            (sign, x0, y0, x1, y1)
        } else {
            (-sign, x1, y1, x0, y0)
        };
        let r0 = idx(y0);
        let r1 = ceil_idx(y1).min(self.height);
        if r0 + 1 >= r1 {
            // Within one row: the common case for short chords.
            self.cells::<MARK>(r0, x0, x1, (y1 - y0) * dir);
            row(r0, x0, x1);
            return;
        }
        if x0 == x1 {
            // Vertical (stems): one column and one split between its two cells in every row,
            // the values the general walk below would compute, without it.
            let c = idx(x0);
            let xm = x0 - fl(c);
            let (stride, words) = (self.stride, self.words);
            let mut put = |g: &mut Grid, r: usize, d: f32| {
                let at = r * stride + c;
                g.acc[at] += d - d * xm;
                g.acc[at + 1] += d * xm;
                if MARK {
                    mark(&mut g.bits[r * words..], c, c + 1);
                }
                row(r, x0, x0);
            };
            put(self, r0, (fl(r0 + 1) - y0) * dir);
            for r in r0 + 1..r1 - 1 {
                put(self, r, dir);
            }
            put(self, r1 - 1, (y1 - fl(r1 - 1)) * dir);
            return;
        }
        let k = (x1 - x0) / (y1 - y0);
        let (lo, hi) = if x0 < x1 { (x0, x1) } else { (x1, x0) };
        // The first row's part, whole rows, then the last row's part.
        let mut yb = fl(r0 + 1);
        let mut xa = x0;
        let mut xb = clamp_to(x0 + (yb - y0) * k, lo, hi);
        self.cells::<MARK>(r0, xa, xb, (yb - y0) * dir);
        row(r0, xa, xb);
        for r in r0 + 1..r1 - 1 {
            xa = xb;
            yb += 1.0;
            xb = clamp_to(x0 + (yb - y0) * k, lo, hi);
            self.cells::<MARK>(r, xa, xb, dir);
            row(r, xa, xb);
        }
        let r = r1 - 1;
        self.cells::<MARK>(r, xb, x1, (y1 - fl(r)) * dir);
        row(r, xb, x1);
    }

    /// Add the signed area and cover of a line piece crossing row `r` (from x `xa` to `xb`,
    /// signed height `d`): cell `c` gets the area right of the piece inside it, cell `c + 1` the
    /// rest, so that the row's prefix sum is the integrated winding. As in font-rs.
    #[inline(always)]
    fn cells<const MARK: bool>(&mut self, r: usize, xa: f32, xb: f32, d: f32) {
        let (xl, xr) = if xa <= xb { (xa, xb) } else { (xb, xa) };
        let c0 = idx(xl);
        let c1 = ceil_idx(xr).max(c0);
        let acc = &mut self.acc[r * self.stride..(r + 1) * self.stride];
        if c1 <= c0 + 1 {
            // One cell (or a vertical line on a cell edge).
            let xm = 0.5 * (xl + xr) - fl(c0);
            acc[c0] += d - d * xm;
            acc[c0 + 1] += d * xm;
            if MARK {
                mark(&mut self.bits[r * self.words..], c0, c0 + 1);
            }
            return;
        }
        // A triangle in the first cell, trapezoids between, the complement in the last.
        let s = 1.0 / (xr - xl);
        let f0 = xl - fl(c0);
        let a0 = 0.5 * s * (1.0 - f0) * (1.0 - f0);
        let f1 = xr - fl(c1) + 1.0;
        let am = 0.5 * s * f1 * f1;
        acc[c0] += d * a0;
        if c1 == c0 + 2 {
            acc[c0 + 1] += d * (1.0 - a0 - am);
        } else {
            let a1 = s * (1.5 - f0);
            acc[c0 + 1] += d * (a1 - a0);
            for v in &mut acc[c0 + 2..c1 - 1] {
                *v += d * s;
            }
            let a2 = a1 + fl(c1 - c0 - 3) * s;
            acc[c1 - 1] += d * (1.0 - a2 - am);
        }
        acc[c1] += d * am;
        if MARK {
            mark(&mut self.bits[r * self.words..], c0, c1);
        }
    }

    /// Prefix sums over the written cells of each row into `out` (row-major `width × height`,
    /// zero on entry) under `rule`. Clears what it reads.
    /// Rows `r` where `wanted(r)` fails are only cleared.
    fn sweep(&mut self, rule: FillRule, out: &mut [u8], wanted: impl Fn(usize) -> bool) {
        match rule {
            FillRule::NonZero => self.sweep_into(out, nonzero_u8, wanted),
            FillRule::EvenOdd => self.sweep_into(out, evenodd_u8, wanted),
        }
    }

    #[inline(always)]
    fn sweep_into(
        &mut self,
        out: &mut [u8],
        cov: impl Fn(f32) -> u8 + Copy,
        wanted: impl Fn(usize) -> bool,
    ) {
        let w = self.width;
        for r in 0..self.height {
            if wanted(r) {
                self.sweep_row(r, &mut out[r * w..(r + 1) * w], cov);
            } else {
                self.clear_row(r);
            }
        }
        // Clean only now: a sweep cut short leaves the rest to clear on the next reset.
        self.dirty = false;
    }

    /// Prefix sums over every cell into `out` (row-major `width × height`) under the non-zero
    /// rule, for an image whose cells were not marked. Clears every cell.
    fn sweep_unmarked(&mut self, out: &mut [u8]) {
        let (w, stride) = (self.width, self.stride);
        for (row, o) in self
            .acc
            .chunks_exact_mut(stride)
            .take(self.height)
            .zip(out.chunks_exact_mut(w))
        {
            prefix_row(&mut row[..w], o, nonzero_u8);
            row[w] = 0.0;
            row[w + 1] = 0.0;
        }
        self.dirty = false;
    }

    /// Zero the written cells of row `r`.
    fn clear_row(&mut self, r: usize) {
        let (stride, words) = (self.stride, self.words);
        let acc = &mut self.acc[r * stride..(r + 1) * stride];
        for (k, word) in self.bits[r * words..(r + 1) * words].iter_mut().enumerate() {
            let mut b = *word;
            *word = 0;
            while b != 0 {
                acc[k * 64 + b.trailing_zeros() as usize] = 0.0;
                b &= b - 1;
            }
        }
    }

    /// The sweep one row at a time, into `sink`, for the rows `r` where `wanted(r)` holds.
    /// Runs of one value of at least [`RowSink::run_min`] pixels go out as runs, the rest as
    /// spans through `buf`. Every row is cleared.
    fn sweep_spans(
        &mut self,
        rule: FillRule,
        buf: &mut Vec<u8>,
        wanted: impl Fn(usize) -> bool,
        sink: &mut impl RowSink,
    ) {
        match rule {
            FillRule::NonZero => self.spans_with(buf, wanted, sink, nonzero_u8),
            FillRule::EvenOdd => self.spans_with(buf, wanted, sink, evenodd_u8),
        }
    }

    #[inline(always)]
    fn spans_with(
        &mut self,
        buf: &mut Vec<u8>,
        wanted: impl Fn(usize) -> bool,
        sink: &mut impl RowSink,
        cov: impl Fn(f32) -> u8,
    ) {
        let (w, stride, words) = (self.width, self.stride, self.words);
        let run_min = sink.run_min().max(1);
        buf.clear();
        buf.resize(w, 0);
        for r in 0..self.height {
            if !wanted(r) {
                self.clear_row(r);
                continue;
            }
            let acc = &mut self.acc[r * stride..(r + 1) * stride];
            let bits = &mut self.bits[r * words..(r + 1) * words];
            let y = r as u32;
            let mut sum = 0.0f32;
            // Pixels before `x` are done; `buf[from..x]` is the part not yet given out.
            let mut x = 0usize;
            let mut from = usize::MAX;
            for (k, word) in bits.iter_mut().enumerate() {
                let mut b = *word;
                *word = 0;
                while b != 0 {
                    let c = k * 64 + b.trailing_zeros() as usize;
                    b &= b - 1;
                    if c >= w {
                        // Past the last column: nothing visible.
                        acc[c] = 0.0;
                        continue;
                    }
                    let before = sum;
                    sum += acc[c];
                    acc[c] = 0.0;
                    if from == usize::MAX {
                        from = c;
                    } else if c > x {
                        // Pixels `x .. c` hold one value.
                        let v = cov(before);
                        if c - x >= run_min {
                            sink.span(y, from as u32, &buf[from..x]);
                            if v != 0 {
                                sink.run(y, x as u32, (c - x) as u32, v);
                            }
                            from = c;
                        } else {
                            buf[x..c].fill(v);
                        }
                    }
                    buf[c] = cov(sum);
                    x = c + 1;
                }
            }
            if from == usize::MAX {
                continue;
            }
            let v = cov(sum);
            if v == 0 || x == w {
                sink.span(y, from as u32, &buf[from..x]);
            } else if w - x >= run_min {
                sink.span(y, from as u32, &buf[from..x]);
                sink.run(y, x as u32, (w - x) as u32, v);
            } else {
                buf[x..w].fill(v);
                sink.span(y, from as u32, &buf[from..w]);
            }
        }
        // Clean only now: a sink that panics leaves the rows after it to the next reset.
        self.dirty = false;
    }

    /// Prefix sums over the blocks of 8 cells of row `r` that hold a written cell, into `o`
    /// (zero on entry); the runs between hold one value and are filled. Clears the cells it
    /// reads.
    #[inline(always)]
    fn sweep_row(&mut self, r: usize, o: &mut [u8], cov: impl Fn(f32) -> u8 + Copy) {
        let (w, stride, words) = (self.width, self.stride, self.words);
        let acc = &mut self.acc[r * stride..(r + 1) * stride];
        let bits = &mut self.bits[r * words..(r + 1) * words];
        let mut sum = 0.0f32;
        // By the 8 cells of each byte of marks, as [`prefix_row`] cuts the row (unmarked cells
        // hold zero, so the sums are the same bits): the groups with a mark are summed as
        // blocks, the cells between hold the running value.
        let mut x = 0usize;
        let hold = |o: &mut [u8], from: usize, to: usize, v: u8| {
            if v != 0 && from < to {
                o[from..to].fill(v);
            }
        };
        for (k, word) in bits.iter_mut().enumerate() {
            let mut b = core::mem::take(word);
            while b != 0 {
                let j = b.trailing_zeros() as usize / 8;
                b &= !(0xff << (8 * j));
                let s0 = k * 64 + 8 * j;
                hold(o, x, s0.min(w), cov(sum));
                if s0 + 8 <= w {
                    let c: &mut [f32; 8] = (&mut acc[s0..s0 + 8]).try_into().unwrap();
                    let o: &mut [u8; 8] = (&mut o[s0..s0 + 8]).try_into().unwrap();
                    sum = prefix8(c, o, sum, cov);
                } else {
                    for c in s0..(s0 + 8).min(stride) {
                        sum += acc[c];
                        acc[c] = 0.0;
                        if c < w {
                            o[c] = cov(sum);
                        }
                    }
                }
                x = s0 + 8;
            }
        }
        hold(o, x, w, cov(sum));
    }
}

/// The running sum of `acc` through `cov` into `o` (as long), `acc` cleared. By blocks of 8
/// cells: each block's own sums first, which do not wait for the running sum, then the running
/// sum added to each (one dependent addition per block instead of one per cell).
#[inline(always)]
fn prefix_row(acc: &mut [f32], o: &mut [u8], cov: impl Fn(f32) -> u8 + Copy) {
    let mut sum = 0.0f32;
    let mut cells = acc.chunks_exact_mut(8);
    let mut outs = o.chunks_exact_mut(8);
    for (c, o) in (&mut cells).zip(&mut outs) {
        sum = prefix8(c.try_into().unwrap(), o.try_into().unwrap(), sum, cov);
    }
    for (c, o) in cells.into_remainder().iter_mut().zip(outs.into_remainder()) {
        sum += *c;
        *c = 0.0;
        *o = cov(sum);
    }
}

/// One block of [`prefix_row`]: the running sum `sum` on entry, returned on exit.
#[inline(always)]
fn prefix8(c: &mut [f32; 8], o: &mut [u8; 8], sum: f32, cov: impl Fn(f32) -> u8) -> f32 {
    // A tree of sums, three additions deep instead of seven.
    let a = *c;
    *c = [0.0; 8];
    let (s01, s23, s45, s67) = (a[0] + a[1], a[2] + a[3], a[4] + a[5], a[6] + a[7]);
    let (s03, s47) = (s01 + s23, s45 + s67);
    let p = [
        a[0],
        s01,
        s01 + a[2],
        s03,
        s03 + a[4],
        s03 + s45,
        s03 + (s45 + a[6]),
        s03 + s47,
    ];
    for (o, p) in o.iter_mut().zip(p) {
        *o = cov(sum + p);
    }
    sum + p[7]
}

/// Coverage of an integrated winding under the non-zero rule, 8 bits (`to_u8` of a value in
/// `[0, 1]` already).
#[inline(always)]
fn nonzero_u8(s: f32) -> u8 {
    // Rounded by adding 2²³, where f32 steps are whole (ties to even: a hair from `+ 0.5` and
    // a cut at exact halves only): no conversion, so the sweep vectorizes.
    (s.abs().min(1.0) * 255.0 + 8_388_608.0).to_bits() as u8
}

/// Coverage of an integrated winding under the even-odd rule, 8 bits.
#[inline(always)]
fn evenodd_u8(s: f32) -> u8 {
    to_u8(coverage(s, FillRule::EvenOdd))
}

/// Make a buffer of zeros at least `n` long: grown with zeros, or cut back (and its memory
/// returned) when it is over four times `n` and over a million entries. The entries kept are
/// zero already (every user clears what it wrote).
fn fit<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        v.resize(n, T::default());
    } else if v.len() > 4 * n && v.len() > 1 << 20 {
        v.truncate(n);
        v.shrink_to_fit();
    }
}

/// A point in `f32`, clamped into `[0, w] × [0, h]`; NaN becomes 0.
#[inline(always)]
fn clamp_point(p: Point, w: f32, h: f32) -> (f32, f32) {
    (clamp_into(p.x as f32, w), clamp_into(p.y as f32, h))
}

/// `v` limited to `[0, hi]`, NaN to 0. Comparisons, not `max`/`min`, compile to single
/// instructions; NaN fails both `>` tests and takes the last branch.
#[inline(always)]
fn clamp_into<T: PartialOrd + Default>(v: T, hi: T) -> T {
    if v > hi {
        hi
    } else if v > T::default() {
        v
    } else {
        T::default()
    }
}

/// `v` limited to `lo ..= hi` (plain comparisons: the values are never NaN).
#[inline(always)]
fn clamp_to(v: f32, lo: f32, hi: f32) -> f32 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

/// `v as usize` for `0 ≤ v < 2³¹` (through `i32`, which converts in fewer instructions).
#[inline(always)]
fn idx(v: f32) -> usize {
    v as i32 as usize
}

/// A cell index as `f32`, through `u32`, which converts in one instruction (`usize` needs a
/// branch on the top bit). The same value: indices stay below 2³¹.
#[inline(always)]
fn fl(i: usize) -> f32 {
    i as u32 as f32
}

/// `⌈v⌉` for `0 ≤ v < 2³¹`, without a libm call.
#[inline(always)]
fn ceil_idx(v: f32) -> usize {
    let t = v as i32;
    (t + ((t as f32) < v) as i32) as usize
}

/// Set bits `c0 ..= c1` of a row's bit set.
#[inline(always)]
fn mark(bits: &mut [u64], c0: usize, c1: usize) {
    let (w0, w1) = (c0 / 64, c1 / 64);
    let lo = !0u64 << (c0 % 64);
    let hi = !0u64 >> (63 - c1 % 64);
    if w0 == w1 {
        bits[w0] |= lo & hi;
    } else {
        bits[w0] |= lo;
        for b in &mut bits[w0 + 1..w1] {
            *b = !0;
        }
        bits[w1] |= hi;
    }
}

/// The most pixel edges a chord may cross to be cut at each ([`ProvedSink::walk`]); longer ones
/// are accumulated row by row.
const WALK_MAX_EDGES: usize = 6;

/// The most pixels a proved image may have to be swept cell by cell instead of marking the cells
/// it writes.
const UNMARKED_MAX_PIXELS: usize = 1 << 13;

/// The most pixels an image may have for dense buffers (16 MiB of accumulation cells); larger
/// images go to the row rasterizer, whose memory grows with the width only.
pub const DENSE_MAX_PIXELS: usize = 1 << 22;

/// Whether a `width × height` image takes the dense buffers.
pub(crate) fn dense_fits(width: u32, height: u32) -> bool {
    (width as usize).saturating_mul(height as usize) <= DENSE_MAX_PIXELS
}

/// A rasterizer for images up to [`DENSE_MAX_PIXELS`], under either fill rule. Reuse it: its
/// buffers are kept (and given back when a much smaller image follows a large one).
#[derive(Clone, Debug, Default)]
pub struct DenseRasterizer {
    grid: Grid,
    /// Per pixel: 0 when no line touched it; else the last line's index, the chain's direction
    /// arc, [`HEAD`] when the chain began with the contour's first line and [`WRAP`] once it ran
    /// through the contour's start (by contour: the number of the contour in it); [`FAILED`]
    /// once unproved.
    state: Vec<u64>,
    /// Per line (index 0 unused): its direction's sector, and its axes in the high byte (for
    /// chains; not kept by contour).
    dirs: Vec<u16>,
    /// Every line (index 0 unused), for the unproved pixels and the row rasterizer.
    lines: Vec<[f32; 4]>,
    /// Index of the first line of each contour.
    contours: Vec<u32>,
    /// Pixels whose chain runs through the current contour's start.
    wraps: Vec<usize>,
    /// Pixels with a state, to clear at the end.
    touched: Vec<u32>,
    /// Rows holding an unproved pixel.
    bad_rows: Vec<bool>,
    /// The unproved pixels.
    bad_cells: Vec<u32>,
    /// How many rows hold unproved pixels, and past how many the image is given up.
    bad_count: usize,
    give_up_at: usize,
    gave_up: bool,
    /// Rows an unproved pixel of which [`super::local`] refused: the row rasterizer draws them.
    redo: Vec<bool>,
    /// The lines meeting each unproved row: `row_ids[row_start[r]..row_start[r + 1]]`.
    row_start: Vec<u32>,
    row_ids: Vec<u32>,
    local: Local,
    /// The image size.
    width: usize,
    height: usize,
    /// Too large for dense buffers: every row goes to the row rasterizer.
    rows_only: bool,
    cstart: u32,
    proved: bool,
    /// The contour's start and the current point, as given (before clipping).
    start: Point,
    cur: Point,
    open: bool,
    rule: FillRule,
    /// Each contour is proved alone: pixels only record which contour is in them.
    by_contour: bool,
    fallback: Option<Rasterizer>,
    /// The row buffer of [`DenseRasterizer::finish_rows`].
    row: Vec<u8>,
    last_proved: bool,
    /// Buffers of fills through the boundary of the inside ([`super::boundary`]).
    pub(crate) polygon: super::boundary::Polygon,
    /// The pieces of outlines proved on the spot (decoded without the font's cache), per
    /// contour.
    pub(crate) pieces: Vec<Vec<BezierPiece>>,
    /// Path fills given again to each band: where each band's segments start in
    /// `band_order`, and their numbers.
    pub(crate) band_starts: Vec<u32>,
    pub(crate) band_order: Vec<u32>,
}

impl DenseRasterizer {
    /// An empty rasterizer; [`DenseRasterizer::begin`] sets the size.
    pub fn new() -> DenseRasterizer {
        DenseRasterizer::default()
    }

    /// Whether every pixel of the last image was proved by the dense pass (false when some were
    /// computed one by one, or drawn by the row rasterizer).
    pub fn last_proved(&self) -> bool {
        self.last_proved
    }

    /// Start an image of `width × height` under the non-zero rule, forgetting every line. The
    /// caller checks the size.
    pub fn begin(&mut self, width: u32, height: u32) {
        self.begin_with_rule(width, height, FillRule::NonZero)
    }

    /// Start an image of `width × height` under a fill rule, forgetting every line. The caller
    /// checks the size.
    pub fn begin_with_rule(&mut self, width: u32, height: u32, rule: FillRule) {
        self.rule = rule;
        self.by_contour = false;
        self.rows_only = !dense_fits(width, height);
        if !self.rows_only {
            self.grid.reset(width, height);
        }
        // The states are zero between images (finish clears the ones it set), so only growth
        // costs.
        self.clear_states();
        if !self.rows_only {
            fit(&mut self.state, width as usize * height as usize);
        }
        self.dirs.clear();
        self.dirs.push(0);
        self.lines.clear();
        self.lines.push([0.0; 4]);
        self.contours.clear();
        self.wraps.clear();
        self.cstart = 1;
        self.proved = true;
        self.bad_rows.clear();
        self.bad_rows.resize(height as usize, false);
        self.bad_cells.clear();
        self.bad_count = 0;
        self.give_up_at = usize::MAX;
        self.gave_up = false;
        self.width = width as usize;
        self.height = height as usize;
        self.open = false;
    }

    /// Start an image (non-zero rule) of an outline each contour of which alone fills with
    /// windings 0 and one other value ([`super::winding_is_zero_or_one`] on the contour): a pixel
    /// that one contour alone touches holds two consecutive windings, so only the pixels two
    /// contours share are computed on their own.
    pub(crate) fn begin_by_contour(&mut self, width: u32, height: u32) {
        self.begin(width, height);
        self.by_contour = true;
    }

    /// Give the image up (see [`DenseRasterizer::gave_up`]) once over a quarter of its rows
    /// hold unproved pixels: for callers that have a cheaper way to draw such images.
    pub(crate) fn give_up_when_many_rows_fail(&mut self) {
        self.give_up_at = self.height / 4;
    }

    /// Whether the image was given up: lines are no longer taken, and the caller must draw it
    /// another way and call [`DenseRasterizer::abandon`] (so it must close the last contour
    /// itself before asking: the closing line can give the image up too).
    pub(crate) fn gave_up(&self) -> bool {
        self.gave_up
    }

    /// Drop the image, leaving the buffers clear for the next one.
    pub(crate) fn abandon(&mut self) {
        self.clear_states();
        if !self.rows_only {
            for r in 0..self.height {
                self.grid.clear_row(r);
            }
            self.grid.dirty = false;
        }
        self.open = false;
    }

    /// Start an image for an outline that [`super::winding_is_zero_or_one`] proved: no pixel
    /// needs its own proof, so lines only accumulate. Finish with [`ProvedSink::finish`].
    pub(crate) fn begin_proved(&mut self, width: u32, height: u32) -> ProvedSink<'_> {
        self.proved_sink(width, height)
    }

    /// [`DenseRasterizer::begin_proved`] for an image of at most [`UNMARKED_MAX_PIXELS`] pixels
    /// (else `None`): written cells are not marked, and the sweep visits every cell.
    pub(crate) fn begin_proved_small(
        &mut self,
        width: u32,
        height: u32,
    ) -> Option<ProvedSink<'_, false>> {
        if width as usize * height as usize > UNMARKED_MAX_PIXELS {
            return None;
        }
        Some(self.proved_sink(width, height))
    }

    /// A proved sink over the grid, reset to `width × height`.
    fn proved_sink<const MARK: bool>(&mut self, width: u32, height: u32) -> ProvedSink<'_, MARK> {
        self.grid.reset(width, height);
        self.last_proved = true;
        ProvedSink::new(&mut self.grid, &mut self.row)
    }

    /// Start a contour at `p` (closing the previous one).
    pub fn move_to(&mut self, p: Point) {
        self.close();
        self.start = p;
        self.cur = p;
        self.cstart = self.lines.len() as u32;
        self.contours.push(self.cstart);
        self.open = true;
    }

    /// A line from the current point to `p`.
    #[inline]
    pub fn line_to(&mut self, p: Point) {
        let a = self.cur;
        self.cur = p;
        self.segment(a, p);
    }

    /// The line `a → b`: inside the image as it is; otherwise cut where it crosses the image's
    /// border and each piece projected onto the image (see [`project_pieces`]). Lines with a
    /// non-finite end are skipped.
    #[inline(always)]
    fn segment(&mut self, a: Point, b: Point) {
        let (w, h) = (self.width as f64, self.height as f64);
        let inside = |p: Point| p.x >= 0.0 && p.x <= w && p.y >= 0.0 && p.y <= h;
        if inside(a) && inside(b) {
            let (a, b) = (self.clamp(a), self.clamp(b));
            self.line(a.0, a.1, b.0, b.1);
        } else {
            self.outside(a, b);
        }
    }

    #[inline(never)]
    fn outside(&mut self, a: Point, b: Point) {
        let (w, h) = (self.width as f64, self.height as f64);
        project_pieces(a, b, w, h, |p, q| self.line(p.0, p.1, q.0, q.1));
    }

    /// Close the current contour with a line back to its start.
    pub fn close(&mut self) {
        if !self.open {
            return;
        }
        let (a, b) = (self.cur, self.start);
        self.segment(a, b);
        self.open = false;
        // Chains through the start must reach the contour's last line.
        let last = self.lines.len() as u32 - 1;
        for k in 0..self.wraps.len() {
            let s = self.state[self.wraps[k]];
            let from = (s & INDEX_MASK) as u32 + 1;
            if self.extend(Chain::unpack(s), from, last + 1).is_none() {
                self.fail(self.wraps[k]);
            }
        }
        self.wraps.clear();
    }

    /// The chain grown by lines `from .. to`.
    #[inline]
    fn extend(&self, mut c: Chain, from: u32, to: u32) -> Option<Chain> {
        if to - from > MAX_GAP {
            return None;
        }
        for &d in &self.dirs[from as usize..to as usize] {
            c = c.with(d)?;
        }
        Some(c)
    }

    /// A point clamped into the image (the grid's size is not set for row-only images).
    #[inline]
    fn clamp(&self, p: Point) -> (f32, f32) {
        clamp_point(p, self.width as f32, self.height as f32)
    }

    /// Zero the pixel states that were set.
    fn clear_states(&mut self) {
        for &c in &self.touched {
            self.state[c as usize] = 0;
        }
        self.touched.clear();
    }

    /// The chain of the current contour's lines from its first up to `i`.
    #[inline]
    fn head_chain(&self, i: u32) -> Option<Chain> {
        let first = self.dirs[self.cstart as usize];
        self.extend(Chain::of(first), self.cstart + 1, i + 1)
    }

    /// Record that line `i` (direction `d`) touches pixel `cell`.
    #[inline]
    fn touch(&mut self, cell: usize, i: u32, d: u16) {
        let s = self.state[cell];
        if self.by_contour {
            // The pixel's state is the number of the one contour in it.
            let id = self.contours.len() as u64;
            if s == 0 {
                self.state[cell] = id;
                self.touched.push(cell as u32);
            } else if s != id && s & FAILED == 0 {
                self.fail(cell);
            }
            return;
        }
        if s == 0 {
            // A chain that can be taken back to the contour's first line may later run into
            // the contour's last lines.
            let head = i - self.cstart <= MAX_HEAD && self.head_chain(i).is_some();
            self.state[cell] = Chain::of(d).pack(i, if head { HEAD } else { 0 });
            self.touched.push(cell as u32);
            return;
        }
        if s & FAILED != 0 {
            return;
        }
        let b = (s & INDEX_MASK) as u32;
        let mut flags = s & (HEAD | WRAP);
        if b < self.cstart {
            // Another contour was here.
            self.fail(cell);
            return;
        }
        let c = Chain::unpack(s);
        let grown = if i == b + 1 {
            c.with(d)
        } else {
            // The chain left the pixel and came back: the lines between join it.
            match self.extend(c, b + 1, i + 1) {
                Some(c) => Some(c),
                None if flags == HEAD => {
                    // The chain from the contour's first line to here, and one that will run
                    // into it from the contour's last lines.
                    flags |= WRAP;
                    self.wraps.push(cell);
                    self.head_chain(b).and_then(|h| h.with(d))
                }
                None => None,
            }
        };
        match grown {
            Some(c) => self.state[cell] = c.pack(i, flags),
            None => self.fail(cell),
        }
    }

    /// Pixel `cell` is unproved: its coverage is computed on its own ([`super::local`]).
    #[cold]
    fn fail(&mut self, cell: usize) {
        self.proved = false;
        if self.state[cell] & FAILED == 0 {
            self.state[cell] |= FAILED;
            self.bad_cells.push(cell as u32);
        }
        // Not the grid's width: the grid is moved out while lines walk it.
        let r = cell / self.width;
        if !self.bad_rows[r] {
            self.bad_rows[r] = true;
            self.bad_count += 1;
            self.gave_up |= self.bad_count > self.give_up_at;
        }
    }

    /// Mark the pixels of row `r` whose open interior the span `xl ..= xr` touches.
    #[inline]
    fn touch_span(&mut self, w: usize, r: usize, xl: f32, xr: f32, i: u32, d: u16) {
        let c0 = idx(xl);
        let c1 = if xr > xl {
            ceil_idx(xr).min(w)
        } else if xl == fl(c0) {
            // On a pixel boundary: inside no pixel.
            return;
        } else {
            c0 + 1
        };
        for c in r * w + c0..r * w + c1 {
            self.touch(c, i, d);
        }
    }

    fn line(&mut self, x0: f32, y0: f32, x1: f32, y1: f32) {
        let (dx, dy) = (x1 - x0, y1 - y0);
        if (dx == 0.0 && dy == 0.0) || self.gave_up {
            return;
        }
        let i = self.lines.len() as u32;
        self.lines.push([x0, y0, x1, y1]);
        // Directions only matter to chains (not when pixels record their contour).
        let d = if self.by_contour {
            0
        } else {
            let d = sector(dx, dy) as u16 | (axes(dx, dy) as u16) << 8;
            self.dirs.push(d);
            d
        };
        if self.rows_only {
            return;
        }
        if dy == 0.0 {
            // No area, but it divides the pixels it runs through.
            let r = idx(y0);
            if y0 != fl(r) && r < self.grid.height {
                self.touch_span(self.grid.width, r, x0.min(x1), x0.max(x1), i, d);
            }
            return;
        }
        // The grid is moved out while its rows call back into the pixel states.
        let mut grid = core::mem::take(&mut self.grid);
        let w = grid.width;
        grid.line::<true>((x0, y0, x1, y1), 1.0, |r, xa, xb| {
            self.touch_span(w, r, xa.min(xb), xa.max(xb), i, d)
        });
        self.grid = grid;
    }

    /// Finish: close the open contour and write the coverage of every pixel into `out`
    /// (`width × height`, row-major, zero on entry). Exact either way; returns true when the
    /// dense proof held for every pixel, false when some pixels were computed one by one (or,
    /// for an image too large for dense buffers, the row rasterizer drew it).
    pub fn finish(&mut self, out: &mut [u8]) -> bool {
        let (w, h) = (self.width, self.height);
        assert!(out.len() >= w * h, "output buffer too small");
        self.finish_lines();
        if !self.rows_only {
            if !self.proved {
                self.exact_rows(|r, cov| out[r * w..(r + 1) * w].copy_from_slice(cov));
            }
            let bad = &self.bad_rows;
            self.grid.sweep(self.rule, out, |r| !bad[r]);
        }
        if self.redo.contains(&true) {
            self.draw_exact(&mut super::SpanSink(
                |y: u32, x0: u32, cov: &[u8]| {
                    let o = y as usize * w + x0 as usize;
                    out[o..o + cov.len()].copy_from_slice(cov);
                },
                Vec::new(),
            ));
        }
        self.proved
    }

    /// [`DenseRasterizer::finish`] row by row into `sink`, in no fixed order of rows (each pixel
    /// is given at most once). Needs no `width × height` output.
    pub fn finish_rows(&mut self, sink: &mut impl RowSink) -> bool {
        self.finish_lines();
        if !self.rows_only {
            if !self.proved {
                self.exact_rows(|r, cov| sink.span(r as u32, 0, cov));
            }
            let mut buf = core::mem::take(&mut self.row);
            let bad = &self.bad_rows;
            self.grid
                .sweep_spans(self.rule, &mut buf, |r| !bad[r], sink);
            self.row = buf;
        }
        if self.redo.contains(&true) {
            self.draw_exact(sink);
        }
        self.proved
    }

    /// Close the open contour and settle the proof.
    fn finish_lines(&mut self) {
        self.close();
        self.last_proved = self.proved;
        self.clear_states();
        self.redo.clear();
        self.redo.resize(self.height, false);
        if self.rows_only {
            self.proved = false;
            self.last_proved = false;
            self.redo.fill(true);
        }
    }

    /// The rows holding unproved pixels, whole: `emit(r, coverage)` for each one whose pixels
    /// [`Local`] could all compute (the others are marked in `redo`). Reads the grid without
    /// clearing it.
    fn exact_rows(&mut self, mut emit: impl FnMut(usize, &[u8])) {
        let (w, h) = (self.width, self.height);
        // The lines meeting each unproved row, by a counting sort (ascending within a row).
        let rows = |l: &[f32; 4]| {
            let (lo, hi) = (l[1].min(l[3]), l[1].max(l[3]));
            let r0 = idx(lo).min(h - 1);
            (r0, ceil_idx(hi).clamp(r0 + 1, h))
        };
        // Counts go one slot late, so that filling moves each row's cursor onto the next
        // row's start and leaves `row_start[r]..row_start[r + 1]` as row `r`'s range.
        self.row_start.clear();
        self.row_start.resize(h + 2, 0);
        for l in &self.lines[1..] {
            let (r0, r1) = rows(l);
            for r in r0..r1 {
                self.row_start[r + 2] += self.bad_rows[r] as u32;
            }
        }
        for r in 0..h {
            self.row_start[r + 2] += self.row_start[r + 1];
        }
        self.row_ids.clear();
        self.row_ids.resize(self.row_start[h + 1] as usize, 0);
        for (i, l) in self.lines.iter().enumerate().skip(1) {
            let (r0, r1) = rows(l);
            for (r, bad) in self.bad_rows[r0..r1].iter().enumerate() {
                if *bad {
                    let at = &mut self.row_start[r0 + r + 1];
                    self.row_ids[*at as usize] = i as u32;
                    *at += 1;
                }
            }
        }
        self.bad_cells.sort_unstable();
        let mut cov_row = core::mem::take(&mut self.row);
        cov_row.clear();
        cov_row.resize(w, 0);
        let cov = |s: f32, rule| to_u8(coverage(s, rule));
        let mut k = 0;
        while k < self.bad_cells.len() {
            let r = self.bad_cells[k] as usize / w;
            let ids = &self.row_ids[self.row_start[r] as usize..self.row_start[r + 1] as usize];
            let contours = &self.contours;
            self.local
                .set_row(r, ids, &self.lines, |i| contours.binary_search(&i).is_ok());
            let acc = &self.grid.acc[r * self.grid.stride..];
            let mut sum = 0.0f32;
            let mut refused = false;
            for (c, o) in cov_row.iter_mut().enumerate() {
                sum += acc[c];
                if k < self.bad_cells.len() && self.bad_cells[k] as usize == r * w + c {
                    k += 1;
                    match self.local.pixel(c, sum, self.rule) {
                        Some(a) => *o = to_u8(a),
                        None => refused = true,
                    }
                } else {
                    *o = cov(sum, self.rule);
                }
            }
            if refused {
                self.redo[r] = true;
            } else {
                emit(r, &cov_row);
            }
        }
        self.row = cov_row;
    }

    /// Draw the unproved rows with the exact row rasterizer.
    fn draw_exact(&mut self, row: &mut impl RowSink) {
        let (w, h) = (self.width as u32, self.height as u32);
        let ras = match &mut self.fallback {
            Some(r) if r.width() == w && r.height() == h => r,
            slot => slot.insert(Rasterizer::new(w, h).expect("size checked by the caller")),
        };
        ras.reset();
        let n = self.lines.len() as u32;
        for (k, &first) in self.contours.iter().enumerate() {
            let end = self.contours.get(k + 1).copied().unwrap_or(n);
            ras.begin_contour();
            for l in &self.lines[first as usize..end as usize] {
                let p = |x: f32, y: f32| Point::new(x as f64, y as f64);
                ras.add_line(p(l[0], l[1]), p(l[2], l[3]));
            }
        }
        ras.rasterize_rows(self.rule, Some(&self.redo[..]), row, true);
    }
}

/// Cut the line `a → b` where it crosses the lines `x = 0`, `x = w`, `y = 0` and `y = h`, and
/// project each piece onto `[0, w] × [0, h]` (in `f32`): a piece left of the image becomes
/// vertical on `x = 0` (it still changes the winding of every pixel to its right), one right of
/// it vertical on `x = w` (past the last column), one above or below horizontal on the border
/// (no area). Coverage inside the image is unchanged, and the pieces join end to end, so chains
/// through the image stay chains. Lines with a non-finite end give nothing.
///
/// The cuts are found so that each piece stays on its side of the border whatever the size of
/// the coordinates: first where the line enters and leaves the band `0 ≤ y ≤ h` (those points'
/// y exact, their x from the nearer end), then, inside the band, where it crosses `x = 0` and
/// `x = w` (those points' x exact, y from the nearer end), in the order the line meets them.
/// Each cut lies on its border line exactly, so a line whose ends are 10³⁰ px away cannot
/// send a piece through the image by rounding.
fn project_pieces(
    a: Point,
    b: Point,
    w: f64,
    h: f64,
    mut piece: impl FnMut((f32, f32), (f32, f32)),
) {
    if !(a.is_finite() && b.is_finite()) {
        return;
    }
    let (wf, hf) = (w as f32, h as f32);
    let (ya, yb) = (a.y.clamp(0.0, h), b.y.clamp(0.0, h));
    if ya == yb {
        // Wholly above or below the band, or level: one piece along the border or level.
        piece(clamp_point(a, wf, hf), clamp_point(b, wf, hf));
        return;
    }
    // Where the line is inside the band.
    let x_at = |y: f64| Point::new(other_at((a.y, a.x), (b.y, b.x), y), y);
    let (p, q) = (x_at(ya), x_at(yb));
    let mut pts = [Point::ZERO; 6];
    pts[0] = a;
    pts[1] = p;
    let mut n = 2;
    let edges = if p.x <= q.x { [0.0, w] } else { [w, 0.0] };
    for e in edges {
        if (p.x < e && e < q.x) || (q.x < e && e < p.x) {
            let y = other_at((p.x, p.y), (q.x, q.y), e);
            // Monotone along the line, as the line is.
            let prev = pts[n - 1].y;
            let y = if q.y >= prev {
                y.clamp(prev, q.y)
            } else {
                y.clamp(q.y, prev)
            };
            pts[n] = Point::new(e, y);
            n += 1;
        }
    }
    pts[n] = q;
    pts[n + 1] = b;
    let mut from = clamp_point(pts[0], wf, hf);
    for &pt in &pts[1..n + 2] {
        let to = clamp_point(pt, wf, hf);
        piece(from, to);
        from = to;
    }
}

/// On the line through `u` and `v`, given as `(c, o)` pairs, the `o` where `c` has the value
/// `at` (between theirs), interpolated from the nearer of the two and kept within their `o`
/// range; halved terms keep every step finite for finite input.
fn other_at(u: (f64, f64), v: (f64, f64), at: f64) -> f64 {
    if at == u.0 {
        return u.1;
    }
    if at == v.0 {
        return v.1;
    }
    let (near, far) = if (at - u.0).abs() <= (at - v.0).abs() {
        (u, v)
    } else {
        (v, u)
    };
    let t = (at * 0.5 - near.0 * 0.5) / (far.0 * 0.5 - near.0 * 0.5);
    let o = near.1 + (far.1 * 0.5 - near.1 * 0.5) * t * 2.0;
    o.clamp(u.1.min(v.1), u.1.max(v.1))
}

impl LineSink for DenseRasterizer {
    #[inline]
    fn move_to(&mut self, p: Point) {
        DenseRasterizer::move_to(self, p)
    }
    #[inline]
    fn line_to(&mut self, p: Point) {
        DenseRasterizer::line_to(self, p)
    }
}

/// An arc's crossings are solved for first and merged when it crosses from `MERGE_FROM` pixel
/// edges, and fewer than `MERGE_EDGES` each way ([`ProvedSink::monotone_quad`]); otherwise each
/// is solved for once the one before it is crossed. Measured, DejaVu Sans's warm glyphs: the
/// same time at 8 px, 2 % less at 24 px, 6–9 % at 48 px, 12 % at 100 px and 9 % at 200 px.
const MERGE_FROM: usize = 3;
const MERGE_EDGES: usize = 33;

/// Lines of a proved outline, straight into the accumulator.
///
/// A chord with both ends in one pixel (most chords, at fine tolerances) adds its area and cover
/// to a pending pixel held here, written out when a chord lands elsewhere: consecutive chords then
/// add to two values of the sink, not to the grid (the sink stays in memory, as the calls that
/// leave the pixel take it). Longer chords take [`Grid::line`]. The pending pixel is
/// always the current point's cell (none only while that is the row below the image), so a
/// chord's first piece adds to it without a test.
pub(crate) struct ProvedSink<'a, const MARK: bool = true> {
    grid: &'a mut Grid,
    /// The row buffer for [`ProvedSink::finish_rows`].
    row: &'a mut Vec<u8>,
    start: (f32, f32),
    cur: (f32, f32),
    /// The cell of `cur`.
    cr: usize,
    cc: usize,
    /// The pending pixel's row and column (`usize::MAX`: none), and its two deltas.
    pr: usize,
    pc: usize,
    pa: f32,
    pb: f32,
    /// The end of the last [`ProvedSink::segment`], as given (NaN: none, or projected).
    last: Point,
    /// What the lines count: 1, or −1 for pieces with the inside on their left
    /// ([`ProvedSink::signed_segment`]). The pending pixel's deltas are kept in this sign:
    /// multiplied by it when written out.
    sign: f32,
}

impl<'a, const MARK: bool> ProvedSink<'a, MARK> {
    fn new(grid: &'a mut Grid, row: &'a mut Vec<u8>) -> ProvedSink<'a, MARK> {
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
    fn flush(&mut self) {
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
    fn chord(&mut self, b: (f32, f32)) {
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
    fn across(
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
    fn walk(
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
    fn add_pending(&mut self, c: usize, a: (f32, f32), b: (f32, f32)) {
        let d = b.1 - a.1;
        let xm = 0.5 * (a.0 + b.0) - fl(c);
        self.pa += d - d * xm;
        self.pb += d * xm;
    }

    /// A chord piece from `a` to `b` inside pixel `(c, r)`, which becomes the pending one.
    #[inline(always)]
    fn start_pending(&mut self, r: usize, c: usize, a: (f32, f32), b: (f32, f32)) {
        self.flush();
        let d = b.1 - a.1;
        let xm = 0.5 * (a.0 + b.0) - fl(c);
        (self.pr, self.pc, self.pa, self.pb) = (r, c, d - d * xm, d * xm);
    }

    /// Make cell `(c, r)` the pending pixel, empty (none below the image).
    #[inline(always)]
    fn pend_at(&mut self, r: usize, c: usize) {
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

    /// The quadratic from the current point `p0` through `p1` to `p2`, all three inside the
    /// image, accumulated exactly, without chords: cut where it turns in x or y into monotone
    /// pieces, each walked through the pixels it crosses (the parameter of each pixel edge
    /// crossed solved for), and each pixel given the exact area and cover of the arc inside it.
    #[inline(never)]
    fn quad_exact(&mut self, p0: Point, p1: Point, p2: Point) {
        // Most curves of a font are monotone already (their control points at the extrema).
        let monotone = |a: f64, b: f64, c: f64| (b - a) * (c - b) >= 0.0;
        if monotone(p0.x, p1.x, p2.x) && monotone(p0.y, p1.y, p2.y) {
            self.monotone_quad(p0, p1, p2);
            return;
        }
        // Where x′ and y′ vanish inside (0, 1).
        let turn = |a: f64, b: f64, c: f64| {
            let den = a - 2.0 * b + c;
            let t = (a - b) / den;
            if den != 0.0 && t > 0.0 && t < 1.0 {
                t
            } else {
                2.0
            }
        };
        let (tx, ty) = (turn(p0.x, p1.x, p2.x), turn(p0.y, p1.y, p2.y));
        let (t1, t2) = (tx.min(ty), tx.max(ty));
        let split = |q0: Point, q1: Point, q2: Point, t: f64| {
            let a = q0.lerp(q1, t);
            let b = q1.lerp(q2, t);
            let m = a.lerp(b, t);
            ((q0, a, m), (m, b, q2))
        };
        if t1 < 1.0 {
            let (first, rest) = split(p0, p1, p2, t1);
            self.monotone_quad(first.0, first.1, first.2);
            if t2 < 1.0 && t2 > t1 {
                let u = (t2 - t1) / (1.0 - t1);
                let (second, third) = split(rest.0, rest.1, rest.2, u);
                self.monotone_quad(second.0, second.1, second.2);
                self.monotone_quad(third.0, third.1, third.2);
            } else {
                self.monotone_quad(rest.0, rest.1, rest.2);
            }
        } else {
            self.monotone_quad(p0, p1, p2);
        }
    }

    /// A quadratic monotone in x and y from the current point to `q2`, into the pixels it
    /// crosses (see [`ProvedSink::quad_exact`]).
    #[inline(always)]
    fn monotone_quad(&mut self, q0: Point, q1: Point, q2: Point) {
        let b = (q2.x as f32, q2.y as f32);
        let (r0, c0) = (self.cr, self.cc);
        let (rb, cb) = (idx(b.1), idx(b.0));
        self.cur = b;
        (self.cr, self.cc) = (rb, cb);
        // x(t) = ax t² + bx t + q0.x, likewise y; both relative to q0.
        let (ax, bx) = (q0.x - 2.0 * q1.x + q2.x, 2.0 * (q1.x - q0.x));
        let (ay, by) = (q0.y - 2.0 * q1.y + q2.y, 2.0 * (q1.y - q0.y));
        // ∫ (x − q0.x) dy from 0 to t.
        let g = |t: f64| {
            t * t * (t * (0.5 * ax * ay * t + (ax * by + 2.0 * bx * ay) / 3.0) + 0.5 * bx * by)
        };
        let yat = |t: f64| (ay * t + by) * t;
        // The parameter where the coordinate a t² + b t reaches e (monotone: one root in
        // [0, 1], taken without cancellation).
        let root = |a: f64, b: f64, e: f64| {
            let s = if a + b >= 0.0 { 1.0 } else { -1.0 };
            let d = (b * b + 4.0 * a * e).max(0.0);
            let den = b + s * d.sqrt();
            if den != 0.0 {
                2.0 * e / den
            } else {
                0.0
            }
        };
        let (mut cols, mut rows) = (c0.abs_diff(cb), r0.abs_diff(rb));
        let (right, down) = (cb > c0, rb > r0);
        let (mut r, mut c) = (r0, c0);
        let mut first = true;
        // The parameters of the next vertical and horizontal pixel edges crossed (∞: none
        // left), each solved for again only once crossed.
        let col_edge = |c: usize, cols: usize| {
            if cols == 0 {
                return f64::INFINITY;
            }
            let e = if right { (c + 1) as f64 } else { c as f64 };
            root(ax, bx, e - q0.x)
        };
        let row_edge = |r: usize, rows: usize| {
            if rows == 0 {
                return f64::INFINITY;
            }
            let e = if down { (r + 1) as f64 } else { r as f64 };
            root(ay, by, e - q0.y)
        };
        // The piece from the last cut (its parameter, height and integral in `at`) to the
        // next edge's parameter `tn`, inside cell (r, c), kept in order along the curve (the
        // edges' parameters are rounded); the new cut's values returned.
        #[inline(always)]
        fn cut<const M: bool>(
            sink: &mut ProvedSink<'_, M>,
            first: bool,
            (r, c): (usize, usize),
            (tn, x0): (f64, f64),
            at: (f64, f64, f64),
            arc: (impl Fn(f64) -> f64, impl Fn(f64) -> f64),
        ) -> (f64, f64, f64) {
            let tn = tn.max(at.0).min(1.0);
            let (yn, gn) = (arc.0(tn), arc.1(tn));
            let d = yn - at.1;
            sink.arc_piece(first, (r, c), d, (gn - at.2) + (x0 - c as f64) * d);
            (tn, yn, gn)
        }
        let mut at = (0.0f64, 0.0f64, 0.0f64);
        if cols + rows >= MERGE_FROM && cols < MERGE_EDGES && rows < MERGE_EDGES {
            // Every crossing solved for first (none waits for another), then the two sorted
            // lists merged, the step chosen without a branch: its choice then only moves
            // indices, and no prediction is needed to go on.
            let (mut tx, mut ty) = ([f64::INFINITY; MERGE_EDGES], [f64::INFINITY; MERGE_EDGES]);
            for (k, v) in tx[..cols].iter_mut().enumerate() {
                let e = if right { c0 + 1 + k } else { c0 - k };
                *v = root(ax, bx, e as f64 - q0.x);
            }
            for (k, v) in ty[..rows].iter_mut().enumerate() {
                let e = if down { r0 + 1 + k } else { r0 - k };
                *v = root(ay, by, e as f64 - q0.y);
            }
            let (dc, dr) = (
                if right { 1 } else { usize::MAX },
                if down { 1 } else { usize::MAX },
            );
            let (mut i, mut j) = (0, 0);
            for _ in 0..cols + rows {
                let (a, b) = (tx[i], ty[j]);
                let col_step = a <= b;
                at = cut(self, first, (r, c), (a.min(b), q0.x), at, (yat, g));
                first = false;
                let (sc, sr) = (usize::from(col_step), usize::from(!col_step));
                (i, j) = (i + sc, j + sr);
                c = c.wrapping_add(dc & sc.wrapping_neg());
                r = r.wrapping_add(dr & sr.wrapping_neg());
            }
        } else {
            let (mut tcx, mut tcy) = (col_edge(c, cols), row_edge(r, rows));
            while cols + rows > 0 {
                let col_step = tcx <= tcy;
                at = cut(self, first, (r, c), (tcx.min(tcy), q0.x), at, (yat, g));
                first = false;
                if col_step {
                    cols -= 1;
                    c = if right { c + 1 } else { c - 1 };
                    tcx = col_edge(c, cols);
                } else {
                    rows -= 1;
                    r = if down { r + 1 } else { r - 1 };
                    tcy = row_edge(r, rows);
                }
            }
        }
        let d = q2.y - q0.y - at.1;
        self.arc_piece(first, (r, c), d, (g(1.0) - at.2) + (q0.x - c as f64) * d);
    }

    /// A piece of an arc inside cell `(r, c)`, of height `d` and with `dxm` = ∫ (x − c) dy
    /// along it: added to the pending pixel when `first` (the cell is the current point's),
    /// else the cell's own pixel, which becomes the pending one (none below the image).
    #[inline(always)]
    fn arc_piece(&mut self, first: bool, (r, c): (usize, usize), d: f64, dxm: f64) {
        if first {
            self.pa += (d - dxm) as f32;
            self.pb += dxm as f32;
        } else {
            self.flush();
            self.pr = if r < self.grid.height { r } else { usize::MAX };
            (self.pc, self.pa, self.pb) = (c, (d - dxm) as f32, dxm as f32);
        }
    }

    /// Move the current point to `a` (clamped) without a line.
    #[inline(always)]
    fn jump(&mut self, a: (f32, f32)) {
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
        poly: &mut super::boundary::Polygon,
        out: &mut [u8],
    ) -> Result<(), super::boundary::Refused> {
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

/// Fill closed contours of Bézier pieces (pixel space, y-down, inside `[0, w] × [0, h]`) under
/// the non-zero rule into a `w × h` mask with the dense rasterizer, flattening to `tolerance`
/// pixels. The contours are first put through [`super::refine_until_proved`]: when the
/// whole-outline proof holds (the second value returned) lines only accumulate; otherwise each
/// pixel proves itself or the row rasterizer draws the image. Exact either way.
pub fn fill_contours(
    contours: &[Vec<BezierPiece>],
    width: u32,
    height: u32,
    tolerance: f64,
    ras: &mut DenseRasterizer,
) -> Result<(super::Mask, bool), super::RasterError> {
    let mut mask = super::Mask::new(width, height)?;
    let mut refined = contours.to_vec();
    let proved = dense_fits(width, height) && super::refine_until_proved(&mut refined, 4);
    let emit = |sink: &mut dyn FnMut(bool, Point)| {
        for c in &refined {
            let Some(first) = c.first() else { continue };
            sink(true, Point::new(first.pts[0].0, first.pts[0].1));
            for p in c {
                let q = |i: usize| Point::new(p.pts[i].0, p.pts[i].1);
                match p.n {
                    2 => sink(false, q(1)),
                    3 => crate::flatten::uniform::quad(q(0), q(1), q(2), tolerance, |v| {
                        sink(false, v)
                    }),
                    _ => crate::flatten::uniform::cubic(q(0), q(1), q(2), q(3), tolerance, |v| {
                        sink(false, v)
                    }),
                }
            }
        }
    };
    if proved {
        let mut s = ras.begin_proved(width, height);
        emit(&mut |m, p| if m { s.move_to(p) } else { s.line_to(p) });
        s.finish(&mut mask.data);
    } else {
        ras.begin(width, height);
        emit(&mut |m, p| if m { ras.move_to(p) } else { ras.line_to(p) });
        ras.finish(&mut mask.data);
    }
    Ok((mask, proved))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coverage_bytes_are_rounded_to_nearest() {
        // Every float step near each byte's boundaries, and a sweep through [-2, 2] (NaN
        // counts as full, as `min` takes the number).
        let mut vs: Vec<f32> = (0..=400_000).map(|k| k as f32 / 100_000.0 - 2.0).collect();
        for b in 0..=255 {
            let t = (b as f32 + 0.5) / 255.0;
            let mut v = t;
            for _ in 0..8 {
                vs.push(v);
                v = f32::from_bits(v.to_bits() - 1);
            }
        }
        for v in vs {
            let exact = (v.abs().min(1.0) as f64) * 255.0;
            let got = nonzero_u8(v) as f64;
            let off = (got - exact).abs();
            assert!(off <= 0.5 + 1e-4, "{v}: {got} for {exact}");
        }
        assert_eq!(nonzero_u8(f32::NAN), 255);
        assert_eq!(nonzero_u8(-0.0), 0);
        assert_eq!(nonzero_u8(7.0), 255);
    }

    #[test]
    fn blocks_of_the_sweep_sum_like_the_running_sum() {
        // A row of 8 × 5 + 3 cells through `prefix_row` gives the coverage of the plain running
        // sum (within a rounding), and leaves the cells zero.
        let mut acc: Vec<f32> = (0..43)
            .map(|k| ((k * 37 % 11) as f32 - 5.0) / 13.0)
            .collect();
        let mut sum = 0.0f64;
        let want: Vec<u8> = acc
            .iter()
            .map(|&c| {
                sum += c as f64;
                (sum.abs().min(1.0) * 255.0).round() as u8
            })
            .collect();
        let mut out = vec![0u8; 43];
        prefix_row(&mut acc, &mut out, nonzero_u8);
        assert!(acc.iter().all(|&c| c == 0.0));
        for (k, (&a, &b)) in out.iter().zip(&want).enumerate() {
            assert!(a.abs_diff(b) <= 1, "cell {k}: {a} against {b}");
        }
        assert!(out.iter().zip(&want).filter(|(a, b)| a != b).count() <= 2);
    }

    /// Draw closed polygons with the dense rasterizer (tracked) and with the row rasterizer.
    fn both(polys: &[&[(f64, f64)]], w: u32, h: u32) -> (Vec<u8>, Vec<u8>, bool) {
        both_in(polys, w, h, false)
    }

    /// [`both`], the dense pass by contour when `by_contour`.
    fn both_in(
        polys: &[&[(f64, f64)]],
        w: u32,
        h: u32,
        by_contour: bool,
    ) -> (Vec<u8>, Vec<u8>, bool) {
        let mut d = DenseRasterizer::new();
        if by_contour {
            d.begin_by_contour(w, h);
        } else {
            d.begin(w, h);
        }
        let mut r = Rasterizer::new(w, h).unwrap();
        for poly in polys {
            let p = |i: usize| Point::new(poly[i % poly.len()].0, poly[i % poly.len()].1);
            d.move_to(p(0));
            r.begin_contour();
            for i in 1..=poly.len() {
                d.line_to(p(i));
                r.add_line(p(i - 1), p(i));
            }
        }
        let mut dense = vec![0; (w * h) as usize];
        let proved = d.finish(&mut dense);
        let exact = r.to_mask(FillRule::NonZero).unwrap().data;
        (dense, exact, proved)
    }

    #[test]
    fn a_simple_polygon_is_proved_and_matches_the_row_rasterizer() {
        let tri: &[(f64, f64)] = &[(1.2, 0.7), (9.6, 2.3), (4.1, 8.9)];
        let (dense, exact, proved) = both(&[tri], 11, 10);
        assert!(proved);
        for (a, b) in dense.iter().zip(&exact) {
            assert!((*a as i32 - *b as i32).abs() <= 1, "{dense:?} vs {exact:?}");
        }
        assert!(dense.contains(&255) && dense.iter().any(|&v| v > 0 && v < 255));
    }

    #[test]
    fn a_refused_pixel_sends_its_row_to_the_row_rasterizer() {
        // Two bars overlapping in column 2 (as below); the integrated winding of the unproved
        // pixel is then spoilt by ½, which the single-pixel computation must refuse: its row is
        // drawn by the row rasterizer, and the image is still exact.
        let a: &[(f64, f64)] = &[(0.5, 0.0), (2.6, 0.0), (2.6, 4.0), (0.5, 4.0)];
        let b: &[(f64, f64)] = &[(2.2, 0.0), (4.5, 0.0), (4.5, 4.0), (2.2, 4.0)];
        let (_, exact, _) = both(&[a, b], 5, 4);
        let mut d = DenseRasterizer::new();
        d.begin(5, 4);
        for poly in [a, b] {
            d.move_to(Point::new(poly[0].0, poly[0].1));
            for q in &poly[1..] {
                d.line_to(Point::new(q.0, q.1));
            }
        }
        d.close();
        assert!(d.bad_cells.contains(&2), "pixel (2, 0) is unproved");
        // Cell 2 of row 0 adds to pixel 2's sum and not to pixel 1's.
        d.grid.acc[2] += 0.5;
        d.grid.acc[3] -= 0.5;
        let mut out = vec![0u8; 20];
        assert!(!d.finish(&mut out));
        assert!(d.redo[0], "row 0 was refused");
        assert_eq!(out, exact);
    }

    #[test]
    fn two_contours_in_one_pixel_fall_back_and_stay_exact() {
        // Two thin bars of the same orientation overlapping in column 2: winding 2 there, where
        // raw accumulation over-covers.
        let a: &[(f64, f64)] = &[(0.5, 0.0), (2.6, 0.0), (2.6, 4.0), (0.5, 4.0)];
        let b: &[(f64, f64)] = &[(2.2, 0.0), (4.5, 0.0), (4.5, 4.0), (2.2, 4.0)];
        let (dense, exact, proved) = both(&[a, b], 5, 4);
        assert!(!proved);
        assert_eq!(dense, exact);
        // Column 2 is covered from 2.0 to 3.0... by the union: [2.0, 2.6] ∪ [2.2, 3.0] = all.
        assert_eq!(dense[2], 255);
    }

    #[test]
    fn by_contour_overlapping_polygons_stay_exact() {
        // Two convex polygons (each proved alone) turning opposite ways and overlapping, and a
        // triangle inside the first: windings from −1 to 2 where contours share pixels.
        let a: &[(f64, f64)] = &[(0.6, 0.4), (8.3, 1.1), (7.2, 7.7), (1.1, 6.2)];
        let b: &[(f64, f64)] = &[(4.4, 2.9), (3.3, 9.6), (10.6, 8.8), (11.2, 3.1)];
        let c: &[(f64, f64)] = &[(2.2, 2.5), (4.9, 2.7), (3.1, 5.3)];
        let (dense, exact, proved) = both_in(&[a, b, c], 12, 11, true);
        assert!(!proved, "the shared pixels are computed on their own");
        let off = dense.iter().zip(&exact).map(|(x, y)| x.abs_diff(*y)).max();
        assert!(off <= Some(1), "off by {off:?}");
        // Inside the first alone: covered. Inside both, which turn opposite ways: winding 0.
        assert_eq!(dense[12 + 1], 255);
        assert_eq!(dense[5 * 12 + 6], 0);
    }

    #[test]
    fn a_bow_tie_falls_back_and_stays_exact() {
        // Crossing inside pixel (1, 1) or so, not on a pixel corner (where each pixel would hold
        // one side only, and raw accumulation is exact).
        let bow: &[(f64, f64)] = &[(0.3, 0.1), (3.7, 3.9), (3.8, 0.2), (0.2, 3.6)];
        let (dense, exact, proved) = both(&[bow], 4, 4);
        assert!(!proved);
        assert_eq!(dense, exact);
        // Raw accumulation would be wrong here: the two lobes have opposite windings.
        let corner: &[(f64, f64)] = &[(0.0, 0.0), (4.0, 4.0), (4.0, 0.0), (0.0, 4.0)];
        let (dense, exact, proved) = both(&[corner], 4, 4);
        assert!(
            proved,
            "a crossing on a pixel corner leaves one side per pixel"
        );
        for (a, b) in dense.iter().zip(&exact) {
            assert!((*a as i32 - *b as i32).abs() <= 1);
        }
    }

    #[test]
    fn a_sharp_turn_inside_one_pixel_is_proved_by_the_arc() {
        // A spike whose two sides meet at a sharp angle inside pixel (5, 2), not along an axis.
        let spike: &[(f64, f64)] = &[(0.5, 0.5), (5.5, 2.5), (0.5, 3.0)];
        let (dense, exact, proved) = both(&[spike], 7, 4);
        assert!(proved);
        for (a, b) in dense.iter().zip(&exact) {
            assert!((*a as i32 - *b as i32).abs() <= 1);
        }
    }

    #[test]
    fn bottom_edge_horizontal_chord_regression() {
        // A chord lying on the image's bottom edge has both ends in "row h", which does not
        // exist: the short-chord path indexed past the buffers.
        let mut d = DenseRasterizer::new();
        let mut sink = d.begin_proved(3, 2);
        sink.move_to(Point::new(0.0, 0.0));
        sink.line_to(Point::new(2.5, 0.0));
        sink.line_to(Point::new(2.5, 2.0));
        sink.line_to(Point::new(2.2, 2.0));
        sink.line_to(Point::new(0.0, 2.0));
        let mut out = vec![0; 6];
        sink.finish(&mut out);
        assert_eq!(out, [255, 255, 128, 255, 255, 128]);
    }

    #[test]
    fn buffers_from_a_larger_image_leave_no_trace() {
        let big: &[(f64, f64)] = &[(0.3, 0.2), (40.0, 3.0), (20.0, 30.0)];
        let small: &[(f64, f64)] = &[(0.5, 0.5), (3.5, 1.0), (1.0, 3.5)];
        let mut d = DenseRasterizer::new();
        let mut draw = |poly: &[(f64, f64)], w: u32, h: u32| {
            let mut sink = d.begin_proved(w, h);
            sink.move_to(Point::new(poly[0].0, poly[0].1));
            for q in &poly[1..] {
                sink.line_to(Point::new(q.0, q.1));
            }
            let mut out = vec![0; (w * h) as usize];
            sink.finish(&mut out);
            out
        };
        let fresh = draw(small, 4, 4);
        draw(big, 41, 31);
        assert_eq!(draw(small, 4, 4), fresh);
    }

    /// A closed polygon into a proved sink, swept into a new buffer.
    fn proved_into<const M: bool>(
        mut sink: ProvedSink<'_, M>,
        poly: &[(f64, f64)],
        n: usize,
    ) -> Vec<u8> {
        sink.move_to(Point::new(poly[0].0, poly[0].1));
        for q in &poly[1..] {
            sink.line_to(Point::new(q.0, q.1));
        }
        let mut out = vec![0; n];
        sink.finish(&mut out);
        out
    }

    /// A contour of lines (`Err` points) and quadratics (`Ok((control, end))`) from `start`.
    type Contour = (
        (f64, f64),
        Vec<Result<((f64, f64), (f64, f64)), (f64, f64)>>,
    );

    /// `contours` through a proved sink's exact quadratics, and through the row rasterizer with
    /// each quadratic cut into chords within 10⁻⁵ px.
    fn exact_and_fine<const M: bool>(
        mut sink: ProvedSink<'_, M>,
        contours: &[Contour],
        (w, h): (u32, u32),
    ) -> (Vec<u8>, Vec<u8>) {
        let pt = |p: (f64, f64)| Point::new(p.0, p.1);
        let mut r = Rasterizer::new(w, h).unwrap();
        for (start, els) in contours {
            sink.move_to(pt(*start));
            r.begin_contour();
            let mut cur = pt(*start);
            for el in els {
                match *el {
                    Err(p) => {
                        sink.line_to(pt(p));
                        r.add_line(cur, pt(p));
                        cur = pt(p);
                    }
                    Ok((c, p)) => {
                        sink.quad_counted(cur, pt(c), pt(p), 0, 0.005);
                        uniform::quad(cur, pt(c), pt(p), 1e-5, |q| {
                            r.add_line(cur, q);
                            cur = q;
                        });
                    }
                }
            }
            r.add_line(cur, pt(*start));
        }
        let mut out = vec![0; (w * h) as usize];
        sink.finish(&mut out);
        (out, r.to_mask(FillRule::NonZero).unwrap().data)
    }

    #[test]
    fn quadratics_are_integrated_exactly_in_every_pixel() {
        let q = |c: (f64, f64), p: (f64, f64)| Ok((c, p));
        let cases: Vec<(&str, Vec<Contour>)> = vec![
            // A lens of two strongly bent arcs, each monotone.
            (
                "lens",
                vec![(
                    (2.3, 3.1),
                    vec![q((19.0, 2.0), (18.7, 15.4)), q((3.0, 16.0), (2.3, 3.1))],
                )],
            ),
            // An arc turning in x and in y, closed by a line.
            (
                "turning",
                vec![((3.2, 3.7), vec![q((20.5, 0.5), (5.6, 17.3))])],
            ),
            // Points a rounding outside the image.
            (
                "rounding",
                vec![(
                    (-1e-9, 3.7),
                    vec![
                        q((10.0, -1e-9), (21.0 + 1e-9, 21.0 + 1e-12)),
                        Err((3.0, 21.0)),
                    ],
                )],
            ),
            // Control points on an end point, ends on pixel corners, tangent to pixel edges.
            (
                "corners",
                vec![(
                    (4.0, 4.0),
                    vec![
                        q((4.0, 4.0), (12.0, 5.5)),
                        q((16.0, 8.0), (16.0, 16.0)),
                        q((4.0, 16.0), (4.0, 16.0)),
                    ],
                )],
            ),
            // Along the image's borders, and a spike out and back along a line.
            (
                "borders",
                vec![(
                    (0.0, 0.0),
                    vec![
                        q((14.0, 0.0), (20.0, 0.0)),
                        q((20.0, 9.0), (20.0, 20.0)),
                        Err((10.0, 20.0)),
                        q((10.0, 2.0), (10.0, 12.0)),
                        q((0.0, 20.0), (0.0, 0.0)),
                    ],
                )],
            ),
            // Arcs inside one pixel, and one across a single edge.
            (
                "tiny",
                vec![
                    (
                        (7.1, 7.2),
                        vec![q((7.9, 7.1), (7.8, 7.9)), q((7.2, 7.95), (7.1, 7.2))],
                    ),
                    (
                        (11.2, 9.4),
                        vec![q((12.6, 9.1), (12.5, 9.8)), Err((11.3, 9.9))],
                    ),
                ],
            ),
        ];
        let (w, h) = (21u32, 21u32);
        let mut d = DenseRasterizer::new();
        // An arc across more columns than are merged at once, in a wide image.
        let wide: Vec<Contour> = vec![((1.3, 9.7), vec![q((40.0, 0.2), (78.6, 10.9))])];
        let sized = cases.iter().map(|(n, c)| (*n, c, (w, h)));
        for (name, contours, (w, h)) in sized.chain([("wide", &wide, (80, 12))]) {
            let (marked, fine) = exact_and_fine(d.begin_proved(w, h), contours, (w, h));
            let (unmarked, _) =
                exact_and_fine(d.begin_proved_small(w, h).unwrap(), contours, (w, h));
            assert_eq!(marked, unmarked, "{name}");
            assert!(marked.iter().any(|&v| v > 0 && v < 255), "{name}");
            for (k, (a, b)) in marked.iter().zip(&fine).enumerate() {
                assert!(a.abs_diff(*b) <= 1, "{name}: pixel {k}: {a} against {b}");
            }
        }
    }

    /// Found by `unmarked_small_images_match_marked_ones`: a chord in one row across 3 to 6
    /// pixel edges was cut at each in a marked image but walked as a row in an unmarked one,
    /// and one pixel of this triangle came out 198 in the first and 197 in the second.
    #[test]
    fn a_chord_along_one_row_is_cut_alike_marked_or_not() {
        let (w, h) = (46u32, 44u32);
        let poly = on_circle(
            &[
                1.832_806_313_393_875_2,
                3.907_727_457_810_823,
                1.066_465_969_043_099_8,
            ],
            (
                0.133_263_733_700_383_25,
                0.263_597_111_570_238_63,
                0.095_383_354_603_901_95,
            ),
            (w, h),
        );
        let n = (w * h) as usize;
        let mut d = DenseRasterizer::new();
        let marked = proved_into(d.begin_proved(w, h), &poly, n);
        let unmarked = proved_into(d.begin_proved_small(w, h).unwrap(), &poly, n);
        assert!(marked.iter().any(|&v| v > 0 && v < 255));
        assert_eq!(unmarked, marked);
    }

    /// The convex polygon of the points at `angles` (in order) on the circle of centre
    /// `(fx · w, fy · h)` and radius `fr · max(w, h)`.
    fn on_circle(
        angles: &[f64],
        (fx, fy, fr): (f64, f64, f64),
        (w, h): (u32, u32),
    ) -> Vec<(f64, f64)> {
        let mut a = angles.to_vec();
        a.sort_by(f64::total_cmp);
        let (cx, cy, rad) = (fx * w as f64, fy * h as f64, fr * w.max(h) as f64);
        a.iter()
            .map(|t| (cx + rad * t.cos(), cy + rad * t.sin()))
            .collect()
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig::with_cases(500))]

        /// Small images swept cell by cell (no marks) match the marked sweep bit for bit, on
        /// convex polygons (proved) of any size up to the limit, drawn in turn with larger
        /// images and abandoned ones in between.
        #[test]
        fn unmarked_small_images_match_marked_ones(
            (w, h) in (1u32..70, 1u32..70),
            angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..40),
            (fx, fy, fr) in (0.0f64..1.0, 0.0f64..1.0, 0.05f64..0.7),
            abandon in proptest::bool::ANY,
        ) {
            let poly = on_circle(&angles, (fx, fy, fr), (w, h));
            let n = (w * h) as usize;
            let mut d = DenseRasterizer::new();
            let marked = proved_into(d.begin_proved(w, h), &poly, n);
            match d.begin_proved_small(w, h) {
                None => proptest::prop_assert!(n > UNMARKED_MAX_PIXELS),
                Some(sink) => {
                    let unmarked = proved_into(sink, &poly, n);
                    proptest::prop_assert_eq!(&unmarked, &marked);
                    // A larger marked image after it, and a small one after that and after an
                    // abandoned one: none sees a trace of the others.
                    let (bw, bh) = (w + 30, h + 30);
                    let big = proved_into(d.begin_proved(bw, bh), &poly, (bw * bh) as usize);
                    let mut e = DenseRasterizer::new();
                    let fresh = proved_into(e.begin_proved(bw, bh), &poly, (bw * bh) as usize);
                    proptest::prop_assert_eq!(big, fresh);
                    if abandon {
                        let mut s = d.begin_proved_small(w, h).unwrap();
                        s.move_to(Point::new(0.5, 0.5));
                        s.line_to(Point::new(w as f64, h as f64 * 0.5));
                    }
                    let again = proved_into(d.begin_proved_small(w, h).unwrap(), &poly, n);
                    proptest::prop_assert_eq!(&again, &marked);
                }
            }
        }
    }

    #[test]
    fn an_unfinished_image_leaves_no_trace() {
        let tri: &[(f64, f64)] = &[(1.2, 0.7), (9.6, 2.3), (4.1, 8.9)];
        let (fresh, _, _) = both(&[tri], 11, 10);
        let mut d = DenseRasterizer::new();
        // Started and abandoned, tracked and proved.
        d.begin(11, 10);
        d.move_to(Point::new(0.5, 0.5));
        d.line_to(Point::new(7.5, 3.5));
        d.line_to(Point::new(2.5, 9.0));
        let mut s = d.begin_proved(11, 10);
        s.move_to(Point::new(3.5, 0.5));
        s.line_to(Point::new(9.5, 8.5));
        d.begin(11, 10);
        d.move_to(Point::new(tri[0].0, tri[0].1));
        d.line_to(Point::new(tri[1].0, tri[1].1));
        d.line_to(Point::new(tri[2].0, tri[2].1));
        let mut out = vec![0; 110];
        d.finish(&mut out);
        assert_eq!(out, fresh);
    }

    #[test]
    fn buffers_of_a_big_image_are_given_back() {
        let mut d = DenseRasterizer::new();
        let tri = |d: &mut DenseRasterizer, s: f64, w: u32| {
            d.begin(w, w);
            d.move_to(Point::new(0.2 * s, 0.1 * s));
            d.line_to(Point::new(0.9 * s, 0.4 * s));
            d.line_to(Point::new(0.3 * s, 0.95 * s));
            let mut out = vec![0; (w * w) as usize];
            d.finish(&mut out);
            out
        };
        let fresh = tri(&mut DenseRasterizer::new(), 10.0, 10);
        tri(&mut d, 1100.0, 1100);
        assert!(d.state.capacity() > 1 << 20);
        assert_eq!(tri(&mut d, 10.0, 10), fresh);
        assert!(d.state.capacity() < 1 << 20 && d.grid.acc.capacity() < 1 << 20);
    }

    #[test]
    fn arcs_grow_on_the_near_side_and_stop_before_a_half_turn() {
        assert_eq!(grow_arc(10, 20, 15), Some((10, 20)));
        assert_eq!(grow_arc(10, 20, 30), Some((10, 30)));
        assert_eq!(grow_arc(10, 20, 250), Some((250, 20)));
        assert_eq!(grow_arc(0, 100, 130), None);
        // Opposite directions are exactly a half turn apart.
        assert_eq!(sector(1.0, 0.0), 0);
        assert_eq!(sector(-1.0, 0.0), 128);
        assert_eq!(sector(0.0, 1.0), 64);
        assert_eq!(sector(0.0, -1.0), 192);
        assert_eq!(sector(1.0, 1.0).wrapping_add(128), sector(-1.0, -1.0));
    }
}
