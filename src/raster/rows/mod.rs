//! The row rasterizer: the exact reference and the fallback of every other road. Lines are
//! clipped to the image, sorted by row, and each row's pieces accumulated; where pieces of
//! different contours or crossing lines share pixels, the row is cut into clusters whose
//! coverage is computed exactly ([`clusters`]). Memory grows with the width and the number of
//! lines, never with the image's area.

pub(super) mod accumulate;
pub(super) mod clusters;

use super::clip;
use super::{coverage, to_u8, FillRule, RasterError, RowSink, MAX_DIMENSION};
use crate::geom::{Affine, Point};
use crate::path::Path;
use accumulate::{accumulate, Piece};
use clusters as exact;

/// An edge after clipping, in pixel units, `y0 < y1`.
#[derive(Clone, Copy, Debug)]
struct Edge {
    x0: f32,
    y0: f32,
    x1: f32,
    y1: f32,
    /// +1 when the original line ran downwards (y increasing), −1 when upwards.
    dir: f32,
    contour: u32,
    index: u32,
}

/// A rasterizer for one image size. Add lines or paths, then [`Rasterizer::rasterize`].
///
/// Lines are in pixel space, y-down. Every contour is filled as if closed.
#[derive(Clone, Debug)]
pub struct Rasterizer {
    width: u32,
    height: u32,
    edges: Vec<Edge>,
    contour: u32,
    index: u32,
    // Per-row scratch, reused.
    acc: Vec<f32>,
    pieces: Vec<Piece>,
    exact: exact::ClusterBuffers,
    safe: exact::SafeBuffers,
    breaks: Vec<(f64, i32)>,
    added: Vec<(f64, i32)>,
    counts: Vec<usize>,
    sorted: Vec<Edge>,
    rows: RowBuffers,
}

/// Buffers of [`Rasterizer::rasterize`], reused across calls.
#[derive(Clone, Debug, Default)]
struct RowBuffers {
    /// One row of coverage.
    out: Vec<u8>,
    /// Exact coverage of the clusters that needed it, and where it goes.
    exact_vals: Vec<f32>,
    overrides: Vec<(usize, usize, usize)>,
    /// Column ranges the clusters wrote to, in order: the only cells with non-zero deltas.
    touched: Vec<(usize, usize)>,
    /// Edges crossing the current row.
    active: Vec<usize>,
    /// Runs of one coverage value in the current row, given out as runs: `(from, to, value)`.
    runs: Vec<(usize, usize, u8)>,
}

/// A [`RowSink`] from a callback taking spans: runs are written out into a buffer first.
pub(crate) struct SpanSink<F>(pub(crate) F, pub(crate) Vec<u8>);

impl<F: FnMut(u32, u32, &[u8])> RowSink for SpanSink<F> {
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        (self.0)(y, x0, cov)
    }
    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        self.1.clear();
        self.1.resize(len as usize, cov);
        (self.0)(y, x0, &self.1)
    }
}

impl Rasterizer {
    /// A rasterizer for a `width × height` image. Only per-row buffers are allocated.
    pub fn new(width: u32, height: u32) -> Result<Self, RasterError> {
        if width == 0 || height == 0 {
            return Err(RasterError::ZeroSize);
        }
        if width > MAX_DIMENSION || height > MAX_DIMENSION {
            return Err(RasterError::too_large(width, height));
        }
        Ok(Rasterizer {
            width,
            height,
            edges: Vec::new(),
            contour: 0,
            index: 0,
            acc: vec![0.0; width as usize + 3],
            pieces: Vec::new(),
            exact: exact::ClusterBuffers::default(),
            safe: exact::SafeBuffers::default(),
            breaks: Vec::new(),
            added: Vec::new(),
            counts: Vec::new(),
            sorted: Vec::new(),
            rows: RowBuffers::default(),
        })
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Forget every edge, keeping the buffers.
    pub fn reset(&mut self) {
        self.edges.clear();
        self.contour = 0;
        self.index = 0;
    }

    /// Start a new contour: the next line is not joined to the previous one.
    pub fn begin_contour(&mut self) {
        self.contour = self.contour.wrapping_add(1);
        self.index = self.index.wrapping_add(2);
    }

    /// Add a line in pixel space; it joins the previous line of the same contour. Non-finite
    /// lines are skipped.
    pub fn add_line(&mut self, p0: Point, p1: Point) {
        let index = self.index;
        self.index = self.index.wrapping_add(1);
        let (w, h) = (self.width as f64, self.height as f64);
        let contour = self.contour;
        if p0.y == p1.y {
            // Horizontal lines add no area, but they take part in clustering (they split the
            // winding within a row), so the ones inside the image are kept with no direction.
            if p0.y > 0.0 && p0.y < h && p0.is_finite() && p1.is_finite() {
                let (x0, x1) = (p0.x.clamp(0.0, w), p1.x.clamp(0.0, w));
                if x0 != x1 {
                    let (x0, y0) = (x0 as f32, p0.y as f32);
                    self.edges.push(Edge {
                        x0,
                        y0,
                        x1: x1 as f32,
                        y1: y0,
                        dir: 0.0,
                        contour,
                        index,
                    });
                }
            }
            return;
        }
        let edges = &mut self.edges;
        clip::clip_line(p0, p1, w, h, |a, b| {
            let (dir, a, b) = if a.y < b.y { (1.0, a, b) } else { (-1.0, b, a) };
            edges.push(Edge {
                x0: a.x as f32,
                y0: a.y as f32,
                x1: b.x as f32,
                y1: b.y as f32,
                dir,
                contour,
                index,
            });
        });
    }

    /// Add a path under a transform (path units to pixels), flattened to `tolerance` pixels.
    /// Open contours are closed.
    pub fn add_path(
        &mut self,
        path: &Path,
        transform: &Affine,
        tolerance: f64,
    ) -> Result<(), RasterError> {
        if !transform.is_finite() || !tolerance.is_finite() {
            return Err(RasterError::NonFinite);
        }
        // The flattening every path road shares (`bands::add_lines_with`), so that the road a
        // path takes does not change its chords.
        let size = (self.width, self.height);
        let mut lines = super::bands::RowLines {
            rows: self,
            start: Point::ZERO,
            cur: Point::ZERO,
            open: false,
        };
        super::bands::add_lines_with(path, transform, tolerance, size, &mut lines);
        super::bands::PathSink::close(&mut lines);
        Ok(())
    }

    /// Rasterize every edge added so far. `row(y, x0, coverage)` is called once per row that
    /// has any coverage, in increasing `y`, with the coverage of pixels `x0 .. x0 + len`; pixels
    /// of the row outside that span are 0.
    pub fn rasterize(&mut self, rule: FillRule, row: impl FnMut(u32, u32, &[u8])) {
        self.rasterize_rows(rule, None, &mut SpanSink(row, Vec::new()), false);
    }

    /// [`Rasterizer::rasterize`] into a [`RowSink`]: a row may come as several spans and runs
    /// (long stretches of one value), in order, each pixel at most once.
    pub fn rasterize_into(&mut self, rule: FillRule, sink: &mut impl RowSink) {
        self.rasterize_rows(rule, None, sink, true);
    }

    /// [`Rasterizer::rasterize_into`] for the rows `y` with `rows[y]` only (all rows for
    /// `None`); with `use_runs` false, each row is one span.
    ///
    /// One function of some 200 lines: the row loop keeps its active edges, clusters, break
    /// points and run buffers in the rasterizer's fields, borrowed once; cut into functions, each
    /// would take most of them again as arguments.
    pub(crate) fn rasterize_rows(
        &mut self,
        rule: FillRule,
        rows_wanted: Option<&[bool]>,
        sink: &mut impl RowSink,
        use_runs: bool,
    ) {
        if self.edges.is_empty() {
            return;
        }
        self.bucket_edges_by_row();
        let w = self.width as usize;
        // Per-row buffers, kept in the rasterizer between calls (no allocation per glyph).
        let mut rows = core::mem::take(&mut self.rows);
        rows.out.clear();
        rows.out.resize(w, 0);
        rows.active.clear();
        let RowBuffers {
            out,
            exact_vals,
            overrides,
            touched,
            active,
            runs,
        } = &mut rows;
        let mut next = 0usize;
        let first_row = self.edges[0].y0.floor().max(0.0) as u32;
        let mut y = first_row;
        while y < self.height {
            let (top, bottom) = (y as f32, y as f32 + 1.0);
            while next < self.edges.len() && self.edges[next].y0 < bottom {
                active.push(next);
                next += 1;
            }
            active.retain(|&i| {
                self.edges[i].y1 > top || (self.edges[i].dir == 0.0 && self.edges[i].y0 > top)
            });
            if active.is_empty() {
                if next >= self.edges.len() {
                    break;
                }
                // Jump to the next edge's first row.
                y = (self.edges[next].y0.floor() as u32).max(y + 1);
                continue;
            }
            if rows_wanted.is_some_and(|r| !r.get(y as usize).copied().unwrap_or(false)) {
                y += 1;
                continue;
            }
            // Pieces of the active edges inside this row.
            self.pieces.clear();
            for &i in active.iter() {
                let e = &self.edges[i];
                if let Some(p) = Piece::of_edge(e.x0, e.y0, e.x1, e.y1, e.dir, top, w as f32) {
                    self.pieces.push(Piece {
                        contour: e.contour,
                        index: e.index,
                        ..p
                    });
                }
            }
            if self.pieces.is_empty() {
                y += 1;
                continue;
            }
            // By column, then position along the contour, as one integer key. Pieces with equal
            // keys (the parts of one clipped line) keep an order fixed by the input, so the
            // result is the same on every run.
            self.pieces
                .sort_unstable_by_key(|p| ((p.cmin as u64) << 32) | p.index as u64);
            // Cluster pieces that share columns; accumulate every piece raw, and compute exact
            // coverage for clusters where raw accumulation could be wrong.
            exact_vals.clear();
            overrides.clear();
            let mut i = 0;
            let (mut span0, mut span1) = (usize::MAX, 0usize);
            touched.clear();
            // The winding entering the next cluster, as sorted break points in y, built lazily
            // from the pieces before `built` when a cluster needs it.
            self.breaks.clear();
            let mut built = 0usize;
            while i < self.pieces.len() {
                let mut j = i + 1;
                let mut cmax = self.pieces[i].cmax;
                while j < self.pieces.len() && self.pieces[j].cmin <= cmax {
                    cmax = cmax.max(self.pieces[j].cmax);
                    j += 1;
                }
                let cluster = &self.pieces[i..j];
                let c0 = cluster[0].cmin as usize;
                span0 = span0.min(c0);
                span1 = span1.max(cmax as usize + 1);
                // Accumulation writes cells c0 ..= cmax + 1.
                match touched.last_mut() {
                    Some(t) if c0 <= t.1 => t.1 = t.1.max(cmax as usize + 2),
                    _ => touched.push((c0, cmax as usize + 2)),
                }
                for p in cluster {
                    if p.dir != 0.0 {
                        accumulate(&mut self.acc, p);
                    }
                }
                let exact_needed = match exact::quick_verdict(cluster) {
                    Some(safe) => !safe,
                    None => {
                        built =
                            add_breaks(&self.pieces, built, i, &mut self.breaks, &mut self.added);
                        !exact::raw_is_exact(cluster, &self.breaks, rule, &mut self.safe)
                    }
                };
                if exact_needed {
                    built = add_breaks(&self.pieces, built, i, &mut self.breaks, &mut self.added);
                    let start = exact_vals.len();
                    exact::cluster_coverage(
                        cluster,
                        &self.breaks,
                        rule,
                        c0,
                        cmax as usize,
                        exact_vals,
                        &mut self.exact,
                    );
                    overrides.push((c0, cmax as usize + 1, start));
                }
                i = j;
            }
            // Sweep: prefix sums over the touched span, constant after it.
            let span1 = span1.min(w);
            // Prefix sums over the touched ranges only; between them the sum is constant, so the
            // coverage is one value filled across the gap.
            let mut sum = 0.0f32;
            let mut pos = span0;
            runs.clear();
            // A stretch of one value: a run when long, else written into the row.
            let run_min = sink.run_min().max(1);
            let mut gap = |out: &mut [u8], a: usize, b: usize, v: u8| {
                if use_runs && b - a >= run_min {
                    runs.push((a, b, v));
                } else {
                    out[a..b].fill(v);
                }
            };
            for &(a, b) in touched.iter() {
                let (a, b) = (a.min(span1), b.min(span1));
                if a > pos {
                    gap(out, pos, a, to_u8(coverage(sum, rule)));
                }
                let cells = self.acc[a..b].iter_mut().zip(&mut out[a..b]);
                // One loop per rule, so the rule is not matched per pixel.
                match rule {
                    FillRule::NonZero => {
                        for (c, o) in cells {
                            sum += *c;
                            *c = 0.0;
                            *o = to_u8(sum.abs().min(1.0));
                        }
                    }
                    FillRule::EvenOdd => {
                        for (c, o) in cells {
                            sum += *c;
                            *c = 0.0;
                            *o = to_u8(coverage(sum, FillRule::EvenOdd));
                        }
                    }
                }
                pos = pos.max(b);
            }
            if span1 > pos {
                gap(out, pos, span1, to_u8(coverage(sum, rule)));
            }
            for &(a, b, off) in overrides.iter() {
                for x in a..b.min(w) {
                    out[x] = to_u8(exact_vals[off + x - a]);
                }
            }
            // Cells past the span can only be non-zero up to the last touched range.
            let tend = touched
                .last()
                .map_or(span1, |t| t.1)
                .clamp(span1, self.acc.len());
            for v in self.acc[span1..tend].iter_mut() {
                sum += *v;
                *v = 0.0;
            }
            let tail = to_u8(coverage(sum, rule));
            let end = if tail == 0 { span1 } else { w };
            if end > span1 {
                gap(out, span1, end, tail);
            }
            // The row, in order: spans of the buffer between the runs (overrides lie inside the
            // touched ranges, never in a run).
            let mut at = span0;
            for &(a, b, v) in runs.iter() {
                if a > at {
                    sink.span(y, at as u32, &out[at..a]);
                }
                if v != 0 {
                    sink.run(y, a as u32, (b - a) as u32, v);
                }
                at = b;
            }
            if end > at {
                sink.span(y, at as u32, &out[at..end]);
            }
            y += 1;
        }
        self.rows = rows;
        self.reset();
    }

    /// Order the edges by the row they start in (a counting sort, stable, O(edges + rows)):
    /// the row walk needs no finer order than that.
    fn bucket_edges_by_row(&mut self) {
        let h = self.height as usize;
        let row = |e: &Edge| (e.y0.max(0.0) as usize).min(h);
        self.counts.clear();
        self.counts.resize(h + 2, 0);
        for e in &self.edges {
            self.counts[row(e) + 1] += 1;
        }
        for i in 1..self.counts.len() {
            self.counts[i] += self.counts[i - 1];
        }
        self.sorted.clear();
        self.sorted.resize(self.edges.len(), self.edges[0]);
        for e in &self.edges {
            let r = row(e);
            self.sorted[self.counts[r]] = *e;
            self.counts[r] += 1;
        }
        core::mem::swap(&mut self.edges, &mut self.sorted);
    }

    /// Rasterize into a new mask of the rasterizer's size.
    #[cfg(test)]
    pub fn mask(&mut self, rule: FillRule) -> Result<super::Mask, RasterError> {
        let mut m = super::Mask::new(self.width, self.height)?;
        let w = self.width as usize;
        self.rasterize(rule, |y, x0, cov| {
            let o = y as usize * w + x0 as usize;
            m.data[o..o + cov.len()].copy_from_slice(cov);
        });
        Ok(m)
    }
}

/// Merge the winding changes of `pieces[from..to]` into the sorted break points; returns `to`.
fn add_breaks(
    pieces: &[Piece],
    from: usize,
    to: usize,
    breaks: &mut Vec<(f64, i32)>,
    added: &mut Vec<(f64, i32)>,
) -> usize {
    if from < to {
        added.clear();
        for p in pieces[from..to].iter().filter(|p| p.dir != 0.0) {
            added.push((p.ya as f64, p.dir as i32));
            added.push((p.yb as f64, -(p.dir as i32)));
        }
        exact::merge_breaks(breaks, added);
    }
    to.max(from)
}
