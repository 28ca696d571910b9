//! Path fills: a path, under a transform, into coverage rows through the dense rasterizer.
//!
//! The image is cut into bands of whole rows, so that the dense buffers stay small whatever the
//! image size. A path whose lines only accumulate (proved, or the boundary of its inside) is
//! flattened once and, in an image of over 2¹⁹ pixels, each band of at
//! most 2¹⁷ (whose cells stay in cache) gets the lines that reach into it, moved up by its top;
//! a smaller image is one band. Otherwise each band of at most [`BAND_PIXELS`] takes the whole
//! path. Either way lines outside the band are projected onto its border by
//! [`DenseRasterizer`], which keeps the coverage inside exact, and curves whose control points
//! all lie outside the band become their chords (the region between a curve and its chord lies
//! in the hull of its control points, so no pixel of the band changes).
//!
//! Curves are flattened by [`crate::flatten::uniform`] when they are of the image's order of
//! size, and by the clipping adaptive flattener ([`crate::flatten::flatten_clipped`]) when they
//! reach far outside it, so that a huge curve refines only where it crosses the band.
//!
//! Which road a path takes: a path the whole-outline proof holds for only accumulates. Any other
//! is first filled through the boundary of its inside ([`super::boundary`]), once for all bands.
//! When that refuses (contacts other than crossings, points beyond its grid), pixels prove
//! themselves as lines arrive, or, when the proof met crossings all over or a quarter of a band's
//! rows hold unproved pixels, the row rasterizer draws the image.

use super::boundary::{self, Signed};
use super::dense::ProvedSink;
use super::road::Scratch;
use super::{BezierPiece, DenseRasterizer, FillRule, LineSink, RasterError, Rasterizer, RowSink};
use crate::curve::{CubicBez, QuadBez};
use crate::flatten::{self, uniform, QUAD_TOLERANCE_SHARE};
use crate::geom::{Affine, Point, Rect};
use crate::path::{Path, PathEl, Segment};

/// The most pixels in one band of a path fill (4 MiB of accumulation cells).
pub const BAND_PIXELS: usize = 1 << 20;

/// The most pixels in one band of a fill whose lines are kept and given again to every band
/// they reach (512 KiB of accumulation cells, which stay in cache between the lines and the
/// sweep).
const REPLAY_BAND_PIXELS: usize = 1 << 17;

/// The most pixels an image may have for a path whose lines only accumulate to go straight into
/// one band (2 MiB of cells): past it, the small bands' cache gain outweighs giving the lines
/// again to each band.
pub(super) const ONE_BAND_PIXELS: usize = 1 << 19;

/// Fill `segments` (pixel space; they bound windings 0 and 1 only, in any order, as
/// [`ProvedSink::signed_segment`] takes them) in bands of [`REPLAY_BAND_PIXELS`], each band
/// given the segments that reach into it only (binned by height first). When the bins would hold over
/// [`MAX_BINNED_PER_SEGMENT`] entries a segment (long lines over many bands), bands of
/// [`BAND_PIXELS`] look through every segment instead.
fn replay(segments: &[Signed], size: (u32, u32), sc: &mut Scratch, sink: &mut impl RowSink) {
    // Many short pieces (a path crossing itself all over): bands of many rows, looked through
    // in order, cost less than binning them (which would read them out of order).
    let most = if too_many_to_bin(segments.len(), size.0 as usize * size.1 as usize) {
        0
    } else {
        MAX_BINNED_PER_SEGMENT * segments.len() + (1 << 20)
    };
    replay_binning_at_most(segments, size, most, sc, sink)
}

/// [`replay`] with bins of at most `most` entries.
fn replay_binning_at_most(
    segments: &[Signed],
    (width, height): (u32, u32),
    most: usize,
    sc: &mut Scratch,
    sink: &mut impl RowSink,
) {
    let rows = (REPLAY_BAND_PIXELS / width as usize).clamp(1, height as usize);
    let bands = (height as usize).div_ceil(rows);
    // Each segment's bands: those its heights reach, but none it only touches at an edge (it
    // would be projected onto the band's border: no area).
    let reach = |&(a, b, _): &Signed, rows: usize, bands: usize| {
        let (lo, hi) = (a.y.min(b.y) / rows as f64, a.y.max(b.y) / rows as f64);
        // ⌊lo⌋ (negative ones go to 0 either way) and ⌈hi⌉ − 1, by truncation: no libm call
        // (and the casts saturate).
        if !(lo < bands as f64 && hi > 0.0) {
            return None;
        }
        let first = (lo as i64).max(0) as usize;
        let t = hi as i64;
        let last = ((t - i64::from(t as f64 >= hi)) as usize).min(bands - 1);
        (first <= last).then_some((first, last))
    };
    let binned = (most > 0)
        .then(|| {
            segments
                .iter()
                .filter_map(|s| reach(s, rows, bands))
                .map(|(f, l)| l - f + 1)
                .sum::<usize>()
        })
        .filter(|&entries| entries <= most);
    let Some(entries) = binned else {
        let rows = (BAND_PIXELS / width as usize).clamp(1, height as usize) as u32;
        let mut y0 = 0;
        while y0 < height {
            let bh = rows.min(height - y0);
            let (top, bottom) = (y0 as f64, (y0 + bh) as f64);
            // Lines above or below the band would be projected onto its border: no area.
            let own = segments.iter().filter(|(a, b, _)| {
                !((a.y <= top && b.y <= top) || (a.y >= bottom && b.y >= bottom))
            });
            band(&mut sc.dense, sink, (width, y0, bh), own);
            y0 += bh;
        }
        return;
    };
    let (mut starts, mut order) = (
        core::mem::take(&mut sc.band_starts),
        core::mem::take(&mut sc.band_order),
    );
    starts.clear();
    starts.resize(bands + 1, 0);
    for s in segments {
        if let Some((f, l)) = reach(s, rows, bands) {
            for c in &mut starts[f + 1..=l + 1] {
                *c += 1;
            }
        }
    }
    for i in 0..bands {
        starts[i + 1] += starts[i];
    }
    order.clear();
    order.resize(entries, 0);
    let mut at = starts.clone();
    for (i, s) in segments.iter().enumerate() {
        if let Some((f, l)) = reach(s, rows, bands) {
            for b in f..=l {
                order[at[b] as usize] = i as u32;
                at[b] += 1;
            }
        }
    }
    for b in 0..bands {
        let y0 = (b * rows) as u32;
        let own = order[starts[b] as usize..starts[b + 1] as usize]
            .iter()
            .map(|&i| &segments[i as usize]);
        band(
            &mut sc.dense,
            sink,
            (width, y0, (rows as u32).min(height - y0)),
            own,
        );
    }
    boundary::trim(&mut order);
    (sc.band_starts, sc.band_order) = (starts, order);
}

/// The segments `own` into the band of `bh` rows from row `y0` of an image `width` wide.
fn band<'a>(
    ras: &mut DenseRasterizer,
    sink: &mut impl RowSink,
    (width, y0, bh): (u32, u32, u32),
    own: impl Iterator<Item = &'a Signed>,
) {
    let top = y0 as f64;
    let mut s = ras.begin_proved(width, bh);
    for &(a, e, right) in own {
        s.signed_segment(
            Point::new(a.x, a.y - top),
            Point::new(e.x, e.y - top),
            right,
        );
    }
    s.finish_rows(&mut Band(sink, y0));
}

/// The most bands a segment may be binned into on average (4 bytes each) past 2²⁰ entries.
const MAX_BINNED_PER_SEGMENT: usize = 8;

/// A sink for one band: rows moved down by the band's top.
pub(super) struct Band<'a, S>(pub(super) &'a mut S, pub(super) u32);

impl<S: RowSink> RowSink for Band<'_, S> {
    #[inline]
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        self.0.span(y + self.1, x0, cov)
    }
    #[inline]
    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        self.0.run(y + self.1, x0, len, cov)
    }
    #[inline]
    fn run_min(&self) -> usize {
        self.0.run_min()
    }
}

/// The bounds of `path` under `t`, or `None` when it has no points or lies wholly outside the
/// `width × height` image (closed contours outside enclose no pixel); an error when a point is
/// not finite once transformed.
pub(super) fn bounds_meeting_image(
    path: &Path,
    t: &Affine,
    (width, height): (u32, u32),
) -> Result<Option<Rect>, RasterError> {
    let mut bounds: Option<Rect> = None;
    for el in path.elements() {
        let mut add = |p: Point| {
            let q = *t * p;
            bounds = Some(bounds.map_or(Rect::new(q.x, q.y, q.x, q.y), |b| b.union_point(q)));
            q.is_finite()
        };
        let finite = match *el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => add(p),
            PathEl::QuadTo(a, b) => add(a) & add(b),
            PathEl::CubicTo(a, b, c) => add(a) & add(b) & add(c),
            PathEl::Close => true,
        };
        if !finite {
            return Err(RasterError::NonFinite);
        }
    }
    Ok(bounds.filter(|b| b.x0 < width as f64 && b.x1 > 0.0 && b.y1 > 0.0 && b.y0 < height as f64))
}

/// A path whose lines only accumulate, flattened once and its lines given to each band of
/// [`REPLAY_BAND_PIXELS`] they reach ([`replay`]).
pub(super) fn flattened_once(
    path: &Path,
    t: &Affine,
    tolerance: f64,
    (width, height): (u32, u32),
    s: &mut Scratch,
    sink: &mut impl RowSink,
) {
    let mut poly = core::mem::take(&mut s.polygon);
    poly.clear();
    add_lines(path, t, tolerance, width, height, &mut poly);
    replay(poly.lines(), (width, height), s, sink);
    poly.trim();
    s.polygon = poly;
}

/// The path in bands of at most [`BAND_PIXELS`], each flattening it again: proved (lines only
/// accumulate) or with the per-pixel proof, whose band gives the rest of the image to the row
/// rasterizer when a quarter of its rows fail.
#[allow(clippy::too_many_arguments)]
pub(super) fn each_band(
    path: &Path,
    t: &Affine,
    rule: FillRule,
    tolerance: f64,
    (width, height): (u32, u32),
    bounds: Rect,
    proved: bool,
    s: &mut Scratch,
    sink: &mut impl RowSink,
) -> Result<(), RasterError> {
    let band = (BAND_PIXELS / width as usize).clamp(1, height as usize) as u32;
    let ras = &mut s.dense;
    let mut y0 = 0u32;
    while y0 < height {
        let bh = band.min(height - y0);
        if bounds.y1 > y0 as f64 && bounds.y0 < (y0 + bh) as f64 {
            let moved = Affine::translate(0.0, -(y0 as f64)) * *t;
            if proved {
                let mut p = Projected {
                    sink: ras.begin_proved(width, bh),
                    start: Point::ZERO,
                    cur: Point::ZERO,
                };
                add_lines(path, &moved, tolerance, width, bh, &mut p);
                // An open last contour closes here, its closing line projected too.
                p.close();
                p.sink.finish_rows(&mut Band(sink, y0));
            } else {
                ras.begin_with_rule(width, bh, rule);
                ras.give_up_when_many_rows_fail();
                add_lines(path, &moved, tolerance, width, bh, ras);
                // The last contour's closing line too, before the verdict: once given up,
                // the rasterizer takes no more lines.
                ras.close();
                if ras.gave_up() {
                    // Overlaps or crossings in many rows: the row rasterizer draws the rest
                    // of the image faster than pixel by pixel (and flattens the path once).
                    ras.abandon();
                    return super::road::rows_from(
                        path,
                        &moved,
                        rule,
                        tolerance,
                        (width, height),
                        y0,
                        sink,
                    );
                } else {
                    ras.finish_rows(&mut Band(sink, y0));
                }
            }
        }
        y0 += bh;
    }
    Ok(())
}

/// Fill the image through the boundary of the path's inside ([`boundary::boundary`]): exact,
/// with lines that only accumulate, in bands. `Err` when the boundary cannot be found exactly
/// (contacts other than crossings); nothing is drawn then.
pub(super) fn by_boundary(
    path: &Path,
    t: &Affine,
    rule: FillRule,
    tolerance: f64,
    (width, height): (u32, u32),
    sc: &mut Scratch,
    sink: &mut impl RowSink,
) -> Result<(), boundary::Refused> {
    if many_rays(path, t) {
        // The count the boundary makes on its lines, made on the pieces before flattening.
        return Err(boundary::Refused);
    }
    let mut poly = core::mem::take(&mut sc.polygon);
    poly.clear();
    // Each line is searched for crossings, ordered and walked round: fewer lines pay for a
    // slower flattening.
    add_lines_with(path, t, tolerance, (width, height), &mut poly);
    let found = poly.prepare().and_then(|pieces| {
        let pixels = width as usize * height as usize;
        if pixels <= ONE_BAND_PIXELS || (pixels <= BAND_PIXELS && too_many_to_bin(pieces, pixels)) {
            // One band: the pieces go straight into it, as for a proved path. Past 2¹⁹ pixels
            // the cells of one band would not stay in cache, and the pieces are kept for bands
            // of 2¹⁷, unless they are so many that bands would look through all of them anyway
            // (`replay`). The figures are in docs/performance.md.
            // Were the boundary refused after some pieces, the image is left unswept, and the
            // next one clears it.
            let mut s = sc.dense.begin_proved(width, height);
            let found = poly.prepared_into(rule, |a, b, right| s.signed_segment(a, b, right));
            if found.is_ok() {
                s.finish_rows(&mut Band(sink, 0));
            }
            return found;
        }
        poly.prepared(rule)
            .map(|segments| replay(segments, (width, height), sc, sink))
    });
    sc.polygon = poly;
    found
}

/// Whether `pieces` in an image of `pixels` are so many that binning them by band would cost
/// more than looking through all of them for each band ([`replay`]).
fn too_many_to_bin(pieces: usize, pixels: usize) -> bool {
    pieces * 16 > pixels
}

/// Whether the path's contours are so many and so level with one another (a field of small
/// shapes) that one ray each would test more than [`boundary::RAY_TESTS_PER_LINE`] pieces a
/// piece: counted on the pieces' heights under `t` against one height inside each contour,
/// the first piece's start.
fn many_rays(path: &Path, t: &Affine) -> bool {
    let els = path.elements();
    let mut seeds: Vec<f64> = els
        .iter()
        .filter_map(|e| match *e {
            PathEl::MoveTo(p) => Some((*t * p).y),
            _ => None,
        })
        .collect();
    if seeds.len() < 64 {
        return false;
    }
    seeds.sort_unstable_by(f64::total_cmp);
    // At most one piece an element: stop as soon as the count passes the bound for them all.
    let limit = boundary::RAY_TESTS_PER_LINE * els.len() + (1 << 16);
    let (mut cur, mut start) = (Point::ZERO, Point::ZERO);
    let mut tests = 0;
    for el in els {
        let mut span = |from: Point, pts: &[Point]| {
            let y = (*t * from).y;
            let (lo, hi) = pts.iter().fold((y, y), |(lo, hi), &p| {
                let v = (*t * p).y;
                (lo.min(v), hi.max(v))
            });
            tests += seeds.partition_point(|&y| y <= hi) - seeds.partition_point(|&y| y < lo);
        };
        match *el {
            PathEl::MoveTo(p) => (cur, start) = (p, p),
            PathEl::LineTo(p) => {
                span(cur, &[p]);
                cur = p;
            }
            PathEl::QuadTo(a, p) => {
                span(cur, &[a, p]);
                cur = p;
            }
            PathEl::CubicTo(a, b, p) => {
                span(cur, &[a, b, p]);
                cur = p;
            }
            PathEl::Close => {
                span(cur, &[start]);
                cur = start;
            }
        }
        if tests > limit {
            return true;
        }
    }
    false
}

/// The most pieces a path may have for [`proved`] to be tried.
const MAX_PROOF_PIECES: usize = 256;

/// Pairs of pieces found meeting (crossing, or too close to prove apart) past which a path is
/// taken to cross itself in most rows.
pub(super) const CROSSINGS: usize = 32;

/// Whether [`super::winding_is_zero_or_one`] holds for the path under `t` (then every pixel's
/// coverage is its integrated winding, under both rules, and lines only accumulate); else how
/// many pairs of pieces meet, up to `limit`. Paths of more than [`MAX_PROOF_PIECES`] pieces
/// are not tried (`Err(0)`).
pub(super) fn proved(path: &Path, t: &Affine, limit: usize) -> Result<(), usize> {
    let els = path.elements();
    if els.len()
        > MAX_PROOF_PIECES
            + 2 * els
                .iter()
                .filter(|e| matches!(e, PathEl::MoveTo(_)))
                .count()
    {
        return Err(0);
    }
    let mut contours: Vec<Vec<BezierPiece>> = Vec::new();
    let piece = |c: &mut Vec<BezierPiece>, pts: &[Point]| {
        let mut q = [(0.0, 0.0); 4];
        for (d, p) in q.iter_mut().zip(pts) {
            *d = (p.x, p.y);
        }
        c.push(BezierPiece::new(&q[..pts.len()]));
    };
    let (mut start, mut cur) = (Point::ZERO, Point::ZERO);
    let mut c = Vec::new();
    let finish = |c: &mut Vec<BezierPiece>, cur: Point, start: Point, contours: &mut Vec<_>| {
        if cur != start {
            piece(c, &[cur, start]);
        }
        if !c.is_empty() {
            contours.push(core::mem::take(c));
        }
    };
    for el in els {
        match *el {
            PathEl::MoveTo(p) => {
                finish(&mut c, cur, start, &mut contours);
                start = *t * p;
                cur = start;
            }
            PathEl::LineTo(p) => {
                let p = *t * p;
                piece(&mut c, &[cur, p]);
                cur = p;
            }
            PathEl::QuadTo(p1, p2) => {
                let (p1, p2) = (*t * p1, *t * p2);
                piece(&mut c, &[cur, p1, p2]);
                cur = p2;
            }
            PathEl::CubicTo(p1, p2, p3) => {
                let (p1, p2, p3) = (*t * p1, *t * p2, *t * p3);
                piece(&mut c, &[cur, p1, p2, p3]);
                cur = p3;
            }
            PathEl::Close => {
                finish(&mut c, cur, start, &mut contours);
                cur = start;
            }
        }
    }
    finish(&mut c, cur, start, &mut contours);
    super::proof::proved_at_once(&contours, limit)
}

/// What a path is flattened into: lines, contours closed explicitly.
pub(super) trait PathSink: LineSink {
    fn close(&mut self);
    /// True when no more lines are wanted.
    fn done(&self) -> bool {
        false
    }
}

impl PathSink for boundary::Polygon {
    fn close(&mut self) {}
}

impl PathSink for DenseRasterizer {
    #[inline]
    fn close(&mut self) {
        DenseRasterizer::close(self)
    }
    fn done(&self) -> bool {
        self.gave_up()
    }
}

/// The row rasterizer as a [`PathSink`]: each contour closed by a line back to its start.
pub(super) struct RowLines<'a> {
    pub(super) rows: &'a mut Rasterizer,
    pub(super) start: Point,
    pub(super) cur: Point,
    pub(super) open: bool,
}

impl LineSink for RowLines<'_> {
    #[inline]
    fn move_to(&mut self, p: Point) {
        self.close();
        self.rows.begin_contour();
        (self.start, self.cur, self.open) = (p, p, true);
    }
    #[inline]
    fn line_to(&mut self, p: Point) {
        self.rows.add_line(self.cur, p);
        self.cur = p;
    }
}

impl PathSink for RowLines<'_> {
    fn close(&mut self) {
        if self.open {
            self.rows.add_line(self.cur, self.start);
            (self.cur, self.open) = (self.start, false);
        }
    }
}

/// The proved sink, with lines outside the image cut and projected onto it.
struct Projected<'a> {
    sink: ProvedSink<'a>,
    start: Point,
    cur: Point,
}

impl LineSink for Projected<'_> {
    #[inline]
    fn move_to(&mut self, p: Point) {
        self.close();
        self.sink.move_to(p);
        self.start = p;
        self.cur = p;
    }
    #[inline]
    fn line_to(&mut self, p: Point) {
        self.sink.line_from(self.cur, p);
        self.cur = p;
    }
}

impl PathSink for Projected<'_> {
    #[inline]
    fn close(&mut self) {
        self.line_to(self.start);
    }
}

/// Flatten the path into `ras`, whose image is `w × h`, by the one policy of every path road:
/// curves whose control points miss the image are their chords; curves near it take equal
/// steps, cubics through [`uniform::cubic_fewer`] (Wang's count, or fewer chords where a
/// cubic's speed is uneven) and quadratics at [`QUAD_TOLERANCE_SHARE`] of the tolerance; curves
/// reaching far outside take the clipping adaptive flattener, with the same tolerances.
fn add_lines(path: &Path, t: &Affine, tolerance: f64, w: u32, h: u32, ras: &mut impl PathSink) {
    add_lines_with(path, t, tolerance, (w, h), ras)
}

/// [`add_lines`], the image's size as a pair.
pub(super) fn add_lines_with(
    path: &Path,
    t: &Affine,
    tolerance: f64,
    (w, h): (u32, u32),
    ras: &mut impl PathSink,
) {
    let quad_tolerance = tolerance * QUAD_TOLERANCE_SHARE;
    let image = Rect::new(0.0, 0.0, w as f64, h as f64);
    // Curves inside this box take the uniform flattener: their chord count is bounded by the
    // image's size.
    let near = image.inflate(w.max(h) as f64);
    let clip = image.inflate(1.0);
    // A curve whose control points all miss the image is its chord (the region between them
    // lies in their hull, outside).
    let road = |pts: &[Point]| {
        let cbox = Rect::from_points(pts.iter().copied()).unwrap_or(image);
        if !cbox.intersects(&clip) {
            Road::Chord
        } else if inside(&near, &cbox) {
            Road::Uniform
        } else {
            Road::Clipped
        }
    };
    let mut start = Point::ZERO;
    let mut cur = Point::ZERO;
    let mut open = false;
    for el in path.elements() {
        if ras.done() {
            return;
        }
        if !open && !matches!(el, PathEl::MoveTo(_) | PathEl::Close) {
            // Drawing on after a close starts a new contour at the last start.
            ras.move_to(cur);
            open = true;
        }
        match *el {
            PathEl::MoveTo(p) => {
                start = *t * p;
                cur = start;
                ras.move_to(cur);
                open = true;
            }
            PathEl::LineTo(p) => {
                cur = *t * p;
                ras.line_to(cur);
            }
            PathEl::QuadTo(p1, p2) => {
                let (p1, p2) = (*t * p1, *t * p2);
                match road(&[cur, p1, p2]) {
                    Road::Chord => ras.line_to(p2),
                    Road::Uniform => uniform::quad(cur, p1, p2, quad_tolerance, |p| ras.line_to(p)),
                    Road::Clipped => {
                        let s = Segment::Quad(QuadBez::new(cur, p1, p2));
                        clipped(s, quad_tolerance, clip, ras);
                    }
                }
                cur = p2;
            }
            PathEl::CubicTo(p1, p2, p3) => {
                let (p1, p2, p3) = (*t * p1, *t * p2, *t * p3);
                match road(&[cur, p1, p2, p3]) {
                    Road::Chord => ras.line_to(p3),
                    Road::Uniform => {
                        uniform::cubic_fewer(cur, p1, p2, p3, tolerance, |p| ras.line_to(p))
                    }
                    Road::Clipped => {
                        let s = Segment::Cubic(CubicBez::new(cur, p1, p2, p3));
                        clipped(s, tolerance, clip, ras);
                    }
                }
                cur = p3;
            }
            PathEl::Close => {
                ras.close();
                cur = start;
                open = false;
            }
        }
    }
}

/// How a curve is flattened into a band.
enum Road {
    /// Its chord alone.
    Chord,
    /// Equal steps ([`uniform`]).
    Uniform,
    /// The clipping adaptive flattener, for curves reaching far outside.
    Clipped,
}

/// Whether `b` lies inside `a`.
fn inside(a: &Rect, b: &Rect) -> bool {
    a.x0 <= b.x0 && b.x1 <= a.x1 && a.y0 <= b.y0 && b.y1 <= a.y1
}

/// A curve reaching far outside the image, flattened finely only where it is near.
#[inline(never)]
fn clipped(s: Segment, tolerance: f64, clip: Rect, ras: &mut impl PathSink) {
    flatten::flatten_clipped(core::iter::once(s), tolerance, Some(clip), |_, b| {
        ras.line_to(b)
    });
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::path::PathBuilder;
    use crate::raster::{fill_path_rows, Rasterizer};

    /// `n × n` small squares in a grid of pitch 1, or in one column when `column`.
    fn squares(n: usize, column: bool) -> Path {
        let mut b = PathBuilder::new();
        for k in 0..n * n {
            let (x, y) = if column {
                (0.0, k as f64)
            } else {
                ((k % n) as f64, (k / n) as f64)
            };
            b.move_to(x, y)
                .line_to(x + 0.5, y)
                .line_to(x + 0.5, y + 0.5)
                .line_to(x, y + 0.5)
                .close();
        }
        b.finish().unwrap()
    }

    #[test]
    fn fields_of_shapes_level_with_one_another_skip_the_boundary() {
        // 150 × 150 squares: each piece is level with some 150 contours' starts, past 16.
        assert!(many_rays(&squares(150, false), &Affine::IDENTITY));
        // The same squares in one column: each piece is level with one or two starts.
        assert!(!many_rays(&squares(150, true), &Affine::IDENTITY));
        // The column turned a quarter turn under the transform is a row: all level.
        let quarter = Affine([0.0, 1.0, -1.0, 0.0, 0.0, 0.0]);
        assert!(many_rays(&squares(150, true), &quarter));
        // Few contours are never counted.
        assert!(!many_rays(&squares(7, false), &Affine::IDENTITY));
    }

    /// The coverage of `path` through [`fill_path_rows`] and through the row rasterizer.
    fn both(path: &Path, rule: FillRule, w: u32, h: u32) -> (Vec<u8>, Vec<u8>) {
        let mut ours = vec![0u8; (w * h) as usize];
        fill_path_rows(path, &Affine::IDENTITY, rule, 0.005, w, h, |y, x0, cov| {
            let at = (y * w + x0) as usize;
            ours[at..at + cov.len()].copy_from_slice(cov);
        })
        .unwrap();
        let mut r = Rasterizer::new(w, h).unwrap();
        r.add_path(path, &Affine::IDENTITY, 0.005).unwrap();
        (ours, r.mask(rule).unwrap().data)
    }

    #[test]
    fn lines_given_again_to_each_band_miss_no_band() {
        // 700 wide: bands of 187 rows (not a divisor of the height). Corners and horizontal
        // lines exactly on band borders, lines through many bands, parts off every side.
        let (w, h) = (700u32, 900u32);
        let rows = (REPLAY_BAND_PIXELS / w as usize) as f64;
        assert!((w * h) as usize > 4 * REPLAY_BAND_PIXELS && rows.fract() == 0.0);
        let mut b = PathBuilder::new();
        b.move_to(-50.0, rows)
            .line_to(300.0, rows)
            .line_to(310.5, 3.0 * rows)
            .line_to(650.0, 2.0 * rows)
            .line_to(760.0, 4.0 * rows + 0.25)
            .line_to(120.0, 980.0)
            .close();
        // A proved shape (a circle, cubics) and a crossing one (a bow tie over the bands).
        let circle = crate::image::draw::circle_path(Point::new(350.0, 450.0), 300.0).unwrap();
        let mut tie = PathBuilder::new();
        tie.move_to(100.0, -20.0)
            .line_to(600.0, 2.0 * rows)
            .line_to(600.0, -20.0)
            .line_to(100.0, 2.0 * rows)
            .close();
        for (path, rule) in [
            (b.finish().unwrap(), FillRule::NonZero),
            (circle, FillRule::NonZero),
            (tie.finish().unwrap(), FillRule::EvenOdd),
        ] {
            let (ours, rows_) = both(&path, rule, w, h);
            let worst = ours.iter().zip(&rows_).map(|(a, b)| a.abs_diff(*b)).max();
            assert!(worst <= Some(1), "{worst:?}");
            assert!(ours.contains(&255));
        }
    }

    #[test]
    fn lines_too_many_to_bin_are_looked_through_by_every_band() {
        // The same lines binned into small bands and looked through by large ones.
        let (w, h) = (600u32, 2000u32);
        let mut poly = boundary::Polygon::default();
        let circle = crate::image::draw::circle_path(Point::new(300.0, 1000.0), 900.0).unwrap();
        add_lines(&circle, &Affine::IDENTITY, 0.005, w, h, &mut poly);
        let lines = poly.lines().to_vec();
        let fill = |most: usize| {
            let mut out = vec![0u8; (w * h) as usize];
            let mut sink = |y: u32, x0: u32, cov: &[u8]| {
                let at = (y * w + x0) as usize;
                out[at..at + cov.len()].copy_from_slice(cov);
            };
            let mut ras = Scratch::new();
            let mut rows = super::super::SpanSink(&mut sink, Vec::new());
            replay_binning_at_most(&lines, (w, h), most, &mut ras, &mut rows);
            out
        };
        let (binned, looked) = (fill(usize::MAX), fill(0));
        assert!(binned.contains(&255));
        let worst = binned
            .iter()
            .zip(&looked)
            .map(|(a, b)| a.abs_diff(*b))
            .max();
        assert!(worst <= Some(1), "{worst:?}");
    }
}
