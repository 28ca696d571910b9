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
//! exact coverage on its own from the lines of its row ([`super::unproved`]), using the integrated
//! winding the dense pass computed for it. A row that [`super::unproved`] refuses (which the
//! rounding of ordinary inputs never causes) is drawn again by the row rasterizer.
//!
//! # Limits
//! Memory is `width × height` cells: images over [`DENSE_MAX_PIXELS`] go to the row rasterizer
//! whole, and path fills ([`super::fill_path_rows`]) cut larger images into bands.

pub(super) mod grid;
mod proved;
mod quad;
#[cfg(test)]
mod tests;

use super::clip::project_pieces;
use super::unproved::Local;
use super::{coverage, to_u8, FillRule, Rasterizer};
use grid::*;
pub(crate) use proved::ProvedSink;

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
    /// Rows an unproved pixel of which [`super::unproved`] refused: the row rasterizer draws them.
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
}

impl DenseRasterizer {
    /// An empty rasterizer; [`DenseRasterizer::begin`] sets the size.
    #[cfg(test)]
    pub fn new() -> DenseRasterizer {
        DenseRasterizer::default()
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

    /// Pixel `cell` is unproved: its coverage is computed on its own ([`super::unproved`]).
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
        self.clear_states();
        self.redo.clear();
        self.redo.resize(self.height, false);
        if self.rows_only {
            self.proved = false;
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
