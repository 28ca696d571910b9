//! Exact fills of self-intersecting polygons through their boundary.
//!
//! Under either fill rule, the filled set of a polygon is bounded by the parts of its lines
//! where the rule's inside and outside meet. Cut every line at its crossings with the others:
//! along each piece the winding numbers on its two sides are constant, `w` on its left and
//! `w + 1` on its right (left: where `(b − a) × (p − a) > 0` for the piece `a → b`, pixel
//! space, y down), and `w` changes only where the line crosses another, by ±1. Keeping the
//! pieces whose two sides the rule puts apart, each counted so that the inside is on its right
//! (one with the inside on its left negatively, as if turned round), gives a boundary of
//! windings 0 and 1 only: accumulating those pieces (area and cover per cell, as every fill
//! here) then gives every pixel's exact coverage under either rule, with no pixel computed on
//! its own.
//!
//! The topology is decided exactly. The points are put on a grid of `2⁻ᵏ` pixels, `2ᵏ` the
//! largest power of two (from 2⁴ to 2²⁴) that keeps every coordinate times it under 2²² (so
//! `k = 14` for a 250 px image, and each point moves by less than `2⁻ᵏ` px); there orientation
//! tests are exact in integers. A contact that is not a proper crossing (an end point on
//! another line, lines along one another, a line straight back along the previous one: points
//! shared by two contours, as fonts and icons have) fails the first try. The second moves every
//! point by up to [`JITTER`] grid steps on each axis, each its own way (a fixed hash of its
//! number), which parts such contacts into crossings or gaps; a contact that survives that makes
//! [`boundary`] refuse the polygon, and the caller draws it another way. So does a contour whose
//! crossings do not sum to zero around it, which exact tests cannot give, as a last check.
//!
//! Crossings are found by chains monotone in x and y (two lines of one chain never meet): for
//! each pair of chains whose boxes overlap, runs of lines are halved until their boxes (those
//! of their end points) miss or single lines are left. Past [`MANY_LINES`] lines (paths
//! crossing themselves all over, where chains overlap widely), pairs come from tiles of the
//! lines' own boxes instead.
//!
//! The winding on one side of one line per contour comes from a ray cast; along the contour it
//! then carries over from line to line (the side left of two consecutive lines is one region
//! near their common point, when no other line passes through it) and changes at crossings.

use super::{FillRule, LineSink};
use crate::geom::Point;

/// A flattened polygon (pixel space, y down), collected as a [`LineSink`], and the boundary of
/// its inside. Kept by the dense rasterizer so that its buffers are reused.
#[derive(Clone, Debug, Default)]
pub(crate) struct Polygon {
    pts: Vec<Point>,
    /// The first point of each contour.
    starts: Vec<usize>,
    segments: Vec<Signed>,
    scratch: Scratch,
    /// The grid step of a boundary [`Polygon::prepare`]d and not yet given out.
    back: Option<f64>,
}

impl Polygon {
    /// Forget every contour.
    pub(crate) fn clear(&mut self) {
        self.pts.clear();
        self.starts.clear();
    }

    /// Give back buffers left large by a much larger polygon than this one.
    pub(crate) fn trim(&mut self) {
        trim(&mut self.pts);
        trim(&mut self.segments);
    }

    /// The polygon's own lines, each contour closed, as pieces for a sink that takes lines in
    /// any order ([`crate::raster::dense::ProvedSink::signed_segment`]), each counted as given.
    pub(crate) fn lines(&mut self) -> &[Signed] {
        let Polygon {
            pts,
            starts,
            segments,
            ..
        } = self;
        segments.clear();
        for (k, &s) in starts.iter().enumerate() {
            let e = starts.get(k + 1).copied().unwrap_or(pts.len());
            let c = &pts[s..e];
            segments.extend(c.windows(2).map(|w| (w[0], w[1], true)));
            if let (Some(&first), Some(&last)) = (c.first(), c.last()) {
                if first != last {
                    segments.push((last, first, true));
                }
            }
        }
        &self.segments
    }

    /// The pieces of the boundary of the polygon's inside under `rule` into `emit`, piece by
    /// piece, each with the side the inside is on ([`boundary`]). A refusal comes before the
    /// first piece, but for a contour with no ray to start from (every sloped line crossed at
    /// its midpoint) or whose crossings do not add up (which exact tests cannot give).
    pub(crate) fn boundary_into(
        &mut self,
        rule: FillRule,
        emit: impl FnMut(Point, Point, bool),
    ) -> Result<(), Refused> {
        self.starts.push(self.pts.len());
        let found = boundary(&self.pts, &self.starts, rule, &mut self.scratch, emit);
        self.starts.pop();
        self.scratch.trim();
        trim(&mut self.pts);
        found
    }

    /// [`Polygon::boundary_into`] in two steps: this one ([`prepare`]) the same for every fill
    /// rule, then [`Polygon::prepared_into`] or [`Polygon::prepared`]. How many pieces there
    /// may be at most (the lines and their crossings), for the caller to choose how to take
    /// them.
    pub(crate) fn prepare(&mut self) -> Result<usize, Refused> {
        self.starts.push(self.pts.len());
        let found = prepare(&self.pts, &self.starts, &mut self.scratch);
        self.starts.pop();
        // Nothing to give out after a refusal (and its buffers given back, as
        // [`Polygon::prepared_into`] gives them back after the pieces).
        self.back = None;
        match found {
            Ok(back) => {
                self.back = back;
                Ok(self.scratch.q.len() + self.scratch.hits.len())
            }
            Err(refused) => {
                self.scratch.trim();
                trim(&mut self.pts);
                Err(refused)
            }
        }
    }

    /// The pieces into `emit`, after [`Polygon::prepare`] (as [`Polygon::boundary_into`]).
    pub(crate) fn prepared_into(
        &mut self,
        rule: FillRule,
        emit: impl FnMut(Point, Point, bool),
    ) -> Result<(), Refused> {
        let found = match self.back.take() {
            Some(back) => emit_boundary(rule, &mut self.scratch, back, emit),
            None => Ok(()),
        };
        self.scratch.trim();
        trim(&mut self.pts);
        found
    }

    /// The pieces, kept, after [`Polygon::prepare`].
    pub(crate) fn prepared(&mut self, rule: FillRule) -> Result<&[Signed], Refused> {
        let mut segments = core::mem::take(&mut self.segments);
        segments.clear();
        let found = self.prepared_into(rule, |a, b, right| segments.push((a, b, right)));
        trim(&mut segments);
        self.segments = segments;
        found.map(|()| &self.segments[..])
    }
}

impl LineSink for Polygon {
    #[inline]
    fn move_to(&mut self, p: Point) {
        self.starts.push(self.pts.len());
        self.pts.push(p);
    }
    #[inline]
    fn line_to(&mut self, p: Point) {
        if self.starts.is_empty() {
            self.starts.push(0);
        }
        self.pts.push(p);
    }
}

/// Why [`boundary`] refused a polygon: the caller draws it another way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Refused;

/// A boundary piece `(a, b, right)`: from `a` to `b`, `right` when the inside is on its right
/// (see [`boundary`]).
pub(crate) type Signed = (Point, Point, bool);

/// A point on the integer grid, coordinates times `2 · 2ᵏ` (even, so midpoints are points too).
type P = (i64, i64);

/// Twice the signed area of `a b c`, exactly.
#[inline(always)]
fn orient(a: P, b: P, c: P) -> i64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// The box `[x0, y0, x1, y1]` of the points `a` and `b`.
#[inline(always)]
fn span(a: P, b: P) -> [i64; 4] {
    [a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1)]
}

/// Whether two boxes `[x0, y0, x1, y1]` meet (touching counts).
#[inline(always)]
fn meet(a: &[i64; 4], b: &[i64; 4]) -> bool {
    a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3]
}

/// The boundary pieces of the polygon whose contours are `pts[starts[i]..starts[i + 1]]`
/// (pixel space, y down, each contour closed implicitly), under `rule`: `emit(a, b, right)` gets
/// each piece in its line's direction, in order round each contour (consecutive pieces join),
/// with `right` true when the inside is on its right (its natural accumulation adds the
/// inside), false when on its left (it adds the inside counted negatively, as if turned round).
/// `Err(Refused)` for contacts other than proper crossings that the second try (points moved by
/// up to [`JITTER`] grid steps) does not part, or points too far out for the grid.
pub(crate) fn boundary(
    pts: &[Point],
    starts: &[usize],
    rule: FillRule,
    scratch: &mut Scratch,
    emit: impl FnMut(Point, Point, bool),
) -> Result<(), Refused> {
    match prepare(pts, starts, scratch)? {
        Some(back) => emit_boundary(rule, scratch, back, emit),
        None => Ok(()),
    }
}

/// The first part of [`boundary`], which every fill rule shares: the points on the grid, the
/// crossings found and ordered along each line, the rays cast. The grid step in pixels, or
/// `None` when no contour is left (nothing to draw).
fn prepare(pts: &[Point], starts: &[usize], scratch: &mut Scratch) -> Result<Option<f64>, Refused> {
    let back = scratch.quantize(pts, starts, 0)?;
    if scratch.contours.is_empty() {
        return Ok(None);
    }
    if scratch.too_many_ray_tests(RAY_TESTS_PER_LINE * scratch.q.len() + (1 << 16)) {
        // Many contours level with one another (a field of small shapes): one ray each would
        // cost more than drawing the pixels they share one by one.
        return Err(Refused);
    }
    let touches = scratch.turns_back().is_err()
        || match scratch.crossings(back) {
            Ok(()) => false,
            // Crossings beyond count: moving the points by a few grid steps would not make
            // them fewer, and the second try would find them all again.
            Err(Refused) if scratch.hits.len() >= MAX_HITS => return Err(Refused),
            Err(Refused) => true,
        };
    if touches {
        // Contacts other than crossings (points shared by two contours, lines along one
        // another): once more with every point moved by up to JITTER grid steps, each its own
        // way, which parts them (almost always; else the refusal stands).
        scratch.quantize(pts, starts, JITTER)?;
        if scratch.contours.is_empty() {
            return Ok(None);
        }
        // The points moved: the midpoints the rays start from too.
        scratch.levels();
        scratch.turns_back()?;
        scratch.crossings(back)?;
    }
    scratch.order_crossings();
    scratch.seeds()?;
    Ok(Some(back))
}

/// The second part of [`boundary`], after [`prepare`] (grid step `back`): the pieces under
/// `rule`, walking round each contour.
fn emit_boundary(
    rule: FillRule,
    scratch: &mut Scratch,
    back: f64,
    mut emit: impl FnMut(Point, Point, bool),
) -> Result<(), Refused> {
    let fill = |w: i64| match rule {
        FillRule::NonZero => w != 0,
        FillRule::EvenOdd => w & 1 != 0,
    };
    let Scratch {
        q,
        contours,
        first_hit,
        along,
        seeds,
        ..
    } = scratch;
    let unit = |p: P| Point::new(p.0 as f64 * back, p.1 as f64 * back);
    let on = |i: usize| &along[first_hit[i] as usize..first_hit[i + 1] as usize];
    // Each contour: the winding left of one line from a ray cast, then around.
    for (&(first, last), &seed) in contours.iter().zip(seeds.iter()) {
        let (first, last) = (first as usize, last as usize);
        let Some((s, w_ray)) = seed else {
            // Horizontal lines only: no area.
            continue;
        };
        // The ray sees the side left of the midpoint in x: the line's left for a line going
        // down, its right for one going up.
        let mut w = if q[s + 1].1 > q[s].1 {
            w_ray
        } else {
            w_ray - 1
        };
        for h in on(s) {
            if h.0 < 0.5 {
                w -= h.1 as i64;
            }
        }
        let start = w;
        // Every piece in its line's direction, with the side the inside is on: consecutive
        // ones join end to end, whichever side they bound (a sink then needs no jump between
        // them).
        let mut piece = |a: Point, b: Point, w: i64| {
            let (left, right) = (fill(w), fill(w + 1));
            if left != right {
                emit(a, b, right);
            }
        };
        for l in (s..last).chain(first..s) {
            let mut from = unit(q[l]);
            for h in on(l) {
                piece(from, h.2, w);
                from = h.2;
                w += h.1 as i64;
            }
            piece(from, unit(q[l + 1]), w);
        }
        if w != start {
            return Err(Refused);
        }
    }
    Ok(())
}

/// Lines `first..end` of contour `contour`, monotone in x and in y: the box of a run of them
/// is that of its end points.
#[derive(Clone, Copy, Debug)]
struct Chain {
    first: u32,
    end: u32,
    contour: u32,
}

/// Whether lines `i` and `j` are neighbours (`contour`: the lines of theirs when they are of
/// one contour).
#[inline(always)]
fn neighbours(i: usize, j: usize, contour: Option<(u32, u32)>) -> bool {
    i.abs_diff(j) == 1
        || contour.is_some_and(|(f, l)| {
            let (f, l) = (f as usize, l as usize - 1);
            (i == f && j == l) || (i == l && j == f)
        })
}

/// The most lines a polygon may have (about 200 bytes of buffers each); the row rasterizer
/// takes larger ones.
const MAX_LINES: usize = 1 << 21;

/// The most crossings a polygon may have, twice over (32 bytes each, and as much again to order
/// them): 2¹⁹ crossings, 64 MB. Past them the row rasterizer, whose memory grows with the width
/// only, draws the polygon.
const MAX_HITS: usize = 1 << 20;

/// How many grid steps a point may move, on each axis, in the second try of a polygon whose
/// contours meet other than by crossing (with truncation, under `4 · 2⁻ᵏ` px in all).
const JITTER: i64 = 3;

/// Past this many lines, crossings are found from tiles of the lines' boxes rather than by
/// halving chains: cheaper when crossings are everywhere.
const MANY_LINES: usize = 4096;

/// Tiles over boxes, for [`overlapping_pairs`]: their starts in `order`, and the boxes in each.
#[derive(Clone, Debug, Default)]
struct Tiles {
    starts: Vec<u32>,
    fill_at: Vec<u32>,
    order: Vec<Entry>,
    /// Each box's tiles, `[x0, y0, x1, y1]`.
    ranges: Vec<[u32; 4]>,
    /// Pairs of positions in `order` (or the boxes) to test, gathered.
    pairs: Vec<(u32, u32)>,
}

/// Every pair `i < j` of boxes that overlap and are of different groups (`group(i)`), once
/// each: all pairs for a few boxes, else from tiles (of a power of two on each side, about one
/// per box), each pair in the first tile both boxes cover. The pairs are gathered without a
/// branch each (which box pairs overlap no branch predicts) and go to `f` in chunks of about
/// [`PAIRS_CHUNK`], `f(entries, pairs)`, as positions `(a, b)` in `entries`, so that `f` can
/// test them in one long loop too.
fn overlapping_pairs(
    boxes: &mut [Entry],
    t: &mut Tiles,
    mut f: impl FnMut(&[Entry], &[(u32, u32)]) -> Result<(), Refused>,
) -> Result<(), Refused> {
    let n = boxes.len();
    if n <= 64 {
        return all_pairs(boxes, &mut t.pairs, f);
    }
    let (mut lo, mut hi) = ((i32::MAX, i32::MAX), (i32::MIN, i32::MIN));
    for e in boxes.iter() {
        let b = &e.bx;
        lo = (lo.0.min(b[0]), lo.1.min(b[1]));
        hi = (hi.0.max(b[2]), hi.1.max(b[3]));
    }
    let side = ((n as f64).sqrt().ceil() as i32).clamp(1, 4096);
    let shift = |extent: i32| {
        let mut s = 0;
        while (extent >> s) >= side {
            s += 1;
        }
        s
    };
    let (sx, sy) = (shift(hi.0 - lo.0), shift(hi.1 - lo.1));
    let cols = ((hi.0 - lo.0) >> sx) as usize + 1;
    let rows = ((hi.1 - lo.1) >> sy) as usize + 1;
    let Tiles {
        starts,
        fill_at,
        order,
        ranges,
        pairs,
    } = t;
    ranges.clear();
    for e in boxes.iter_mut() {
        let b = &e.bx;
        let r = [
            ((b[0] - lo.0) >> sx) as u32,
            ((b[1] - lo.1) >> sy) as u32,
            ((b[2] - lo.0) >> sx) as u32,
            ((b[3] - lo.1) >> sy) as u32,
        ];
        e.first = [r[0] as u16, r[1] as u16];
        ranges.push(r);
    }
    // Long lines cover many tiles: past 2²¹ entries and a few a box, memory and time would grow
    // with lines times tiles (a star of thousands of points), and the caller draws the polygon
    // another way.
    let entries: usize = ranges
        .iter()
        .map(|r| (r[2] - r[0] + 1) as usize * (r[3] - r[1] + 1) as usize)
        .sum();
    if entries > MAX_ENTRIES_PER_BOX * n + (1 << 21) {
        return Err(Refused);
    }
    starts.clear();
    starts.resize(cols * rows + 1, 0);
    for r in ranges.iter() {
        for ty in r[1] as usize..=r[3] as usize {
            let row = ty * cols + 1;
            for c in &mut starts[row + r[0] as usize..=row + r[2] as usize] {
                *c += 1;
            }
        }
    }
    // The pairs the tiles would visit: past all pairs once (large boxes, each pair met in many
    // tiles), all pairs it is; past MAX_VISITS either way, another road.
    let visits: u64 = starts
        .iter()
        .map(|&k| k as u64 * (k as u64).saturating_sub(1) / 2)
        .sum();
    let every = n as u64 * (n as u64 - 1) / 2;
    if visits.min(every) > MAX_VISITS {
        return Err(Refused);
    }
    if every <= visits {
        return all_pairs(boxes, pairs, f);
    }
    for i in 1..starts.len() {
        starts[i] += starts[i - 1];
    }
    // Each tile's entries in a row of their own: the pair loop then reads memory in order.
    // Every slot is filled below, once.
    unzeroed(order, starts[cols * rows] as usize);
    fill_at.clear();
    fill_at.extend_from_slice(starts);
    for (r, &e) in ranges.iter().zip(boxes.iter()) {
        for ty in r[1] as usize..=r[3] as usize {
            let row = ty * cols;
            for c in &mut fill_at[row + r[0] as usize..=row + r[2] as usize] {
                order[*c as usize] = e;
                *c += 1;
            }
        }
    }
    // Room for a chunk and the pairs of one box after it.
    let longest = starts.windows(2).map(|s| s[1] - s[0]).max().unwrap_or(0) as usize;
    unzeroed(pairs, PAIRS_CHUNK + longest);
    let mut w = 0;
    for ty in 0..rows {
        for tx in 0..cols {
            let at = ty * cols + tx;
            let (s0, s1) = (starts[at] as usize, starts[at + 1] as usize);
            let (tx, ty) = (tx as u16, ty as u16);
            // Of different groups, tested in the first tile both cover only, boxes
            // overlapping.
            let keep = |a: &Entry, b: &Entry| {
                (a.group != b.group)
                    & (a.first[0].max(b.first[0]) == tx)
                    & (a.first[1].max(b.first[1]) == ty)
                    & a.meets(b)
            };
            for k in s0..s1 {
                let a = &order[k];
                for (m, b) in order[k + 1..s1].iter().enumerate() {
                    pairs[w] = (k as u32, (k + 1 + m) as u32);
                    w += usize::from(keep(a, b));
                }
                if w >= PAIRS_CHUNK {
                    f(order, &pairs[..w])?;
                    w = 0;
                }
            }
        }
    }
    f(order, &pairs[..w])
}

/// [`overlapping_pairs`] over all pairs of boxes.
fn all_pairs(
    boxes: &[Entry],
    pairs: &mut Vec<(u32, u32)>,
    mut f: impl FnMut(&[Entry], &[(u32, u32)]) -> Result<(), Refused>,
) -> Result<(), Refused> {
    // Every pair of a few boxes, or a chunk and one box's.
    let n = boxes.len();
    unzeroed(pairs, (n * n.saturating_sub(1) / 2).min(PAIRS_CHUNK + n));
    let mut w = 0;
    for (k, a) in boxes.iter().enumerate() {
        for (m, b) in boxes[k + 1..].iter().enumerate() {
            pairs[w] = (k as u32, (k + 1 + m) as u32);
            w += usize::from((a.group != b.group) & a.meets(b));
        }
        if w >= PAIRS_CHUNK {
            f(boxes, &pairs[..w])?;
            w = 0;
        }
    }
    f(boxes, &pairs[..w])
}

/// Make `v` `n` long without clearing what it holds (zeroing megabytes per fill costs): its
/// users write every entry before they read it.
fn unzeroed<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        v.resize(n, T::default());
    } else {
        v.truncate(n);
    }
}

/// About how many pairs [`overlapping_pairs`] gives its test at a time (and holds).
const PAIRS_CHUNK: usize = 4096;

/// The most pairs of boxes [`overlapping_pairs`] may look at (about 0.1 s).
const MAX_VISITS: u64 = 1 << 26;

/// The most tiles a box of [`overlapping_pairs`] may cover on average, past 2²¹ entries in all
/// (32 bytes each).
const MAX_ENTRIES_PER_BOX: usize = 4;

/// A box for [`overlapping_pairs`], on the grid (under 2²³, so in `i32`), with what its user
/// needs to test a pair without reading elsewhere: 32 bytes, two to a cache line.
#[derive(Clone, Copy, Debug, Default)]
struct Entry {
    bx: [i32; 4],
    /// The first tile the box covers, `[x, y]` (set by [`overlapping_pairs`]; at most 4,096
    /// tiles a side).
    first: [u16; 2],
    /// Boxes of one group are not paired.
    group: u32,
    /// The box's number (under [`MAX_LINES`]) in the low 30 bits; for a line's box, which
    /// corners are its ends in the top two (bit 30: it runs towards lower x; bit 31: lower y).
    id_tag: u32,
    /// A line's neighbour through its contour's start, else `u32::MAX`.
    partner: u32,
}

/// The bits of [`Entry::id_tag`] holding the number.
const ID_BITS: u32 = (1 << 30) - 1;

impl Entry {
    fn new(bx: [i64; 4], id: u32, group: u32) -> Entry {
        debug_assert!(id <= ID_BITS);
        Entry {
            bx: bx.map(|v| v as i32),
            first: [0; 2],
            group,
            id_tag: id,
            partner: u32::MAX,
        }
    }

    #[inline(always)]
    fn id(&self) -> u32 {
        self.id_tag & ID_BITS
    }

    /// Whether the boxes overlap (without a branch).
    #[inline(always)]
    fn meets(&self, o: &Entry) -> bool {
        let (p, q) = (&self.bx, &o.bx);
        (p[0] <= q[2]) & (q[0] <= p[2]) & (p[1] <= q[3]) & (q[1] <= p[3])
    }

    /// A line's end points.
    #[inline(always)]
    fn ends(&self) -> (P, P) {
        let b = self.bx.map(i64::from);
        let (fx, fy) = (self.id_tag & 1 << 30 != 0, self.id_tag & 1 << 31 != 0);
        let a = (if fx { b[2] } else { b[0] }, if fy { b[3] } else { b[1] });
        let e = (if fx { b[0] } else { b[2] }, if fy { b[1] } else { b[3] });
        (a, e)
    }
}

/// Buffers of [`boundary`], kept between fills.
#[derive(Clone, Debug, Default)]
pub(crate) struct Scratch {
    /// The points on the grid, each contour closed by its first point again: line `k` runs
    /// from `q[k]` to `q[k + 1]`.
    q: Vec<P>,
    /// Each contour's lines, `first..last` (`q[last]` is `q[first]`).
    contours: Vec<(u32, u32)>,
    chains: Vec<Chain>,
    boxes: Vec<Entry>,
    tiles: Tiles,
    fill_at: Vec<u32>,
    stack: Vec<(u32, u32, u32, u32)>,
    /// `(line, t, change of the winding beside the line, point)` per crossing and line.
    hits: Vec<(u32, f64, i8, Point)>,
    first_hit: Vec<u32>,
    along: Vec<(f64, i8, Point)>,
    /// Per contour: the line the walk starts from and the winding left of its midpoint.
    seeds: Vec<Option<(usize, i64)>>,
    /// The midpoints of the seeds' lines, by height, with their line and contour.
    level: Vec<(P, u32, u32)>,
    /// The pairs of lines of one chunk of [`overlapping_pairs`] that meet.
    meeting: Vec<(u32, u32)>,
    /// [`MANY_LINES`] unless set (by tests, to take either road).
    many_lines: Option<usize>,
}

/// Give back the memory of a buffer over four times larger than its use and a million entries.
pub(crate) fn trim<T>(v: &mut Vec<T>) {
    if v.capacity() > 4 * v.len() && v.capacity() > 1 << 20 {
        v.shrink_to_fit();
    }
}

impl Scratch {
    /// Give back buffers left large by a much larger polygon than the last one.
    fn trim(&mut self) {
        trim(&mut self.q);
        trim(&mut self.chains);
        trim(&mut self.boxes);
        trim(&mut self.tiles.starts);
        trim(&mut self.tiles.fill_at);
        trim(&mut self.tiles.order);
        trim(&mut self.tiles.ranges);
        trim(&mut self.tiles.pairs);
        trim(&mut self.fill_at);
        trim(&mut self.hits);
        trim(&mut self.first_hit);
        trim(&mut self.along);
        trim(&mut self.meeting);
    }

    /// Put the contours on the grid, repeated points dropped; the factor back to pixels.
    #[inline(never)]
    /// With `jitter`, each point then moves by up to that many grid steps on each axis, by a
    /// fixed function of its number.
    fn quantize(&mut self, pts: &[Point], starts: &[usize], jitter: i64) -> Result<f64, Refused> {
        if pts.len() > MAX_LINES {
            return Err(Refused);
        }
        // The largest power of two keeping every coordinate under 2²² (twice it under 2²³;
        // orientation terms then stay under 2⁵⁰).
        let (mut big, mut finite) = (0.0f64, true);
        for p in pts {
            finite &= p.x.is_finite() & p.y.is_finite();
            let v = p.x.abs().max(p.y.abs());
            if v > big {
                big = v;
            }
        }
        let limit = (1u64 << 22) as f64;
        if !finite || big * 16.0 >= limit {
            return Err(Refused);
        }
        let mut scale = 16.0;
        while scale < (1 << 24) as f64 && big * scale * 2.0 < limit {
            scale *= 2.0;
        }
        // Truncation puts each point within one step of the grid: any fixed rule will do.
        let grid = |p: Point| -> P { (2 * (p.x * scale) as i64, 2 * (p.y * scale) as i64) };
        let Scratch { q, contours, .. } = self;
        q.clear();
        q.reserve(pts.len() + starts.len());
        contours.clear();
        // A point's own move: splitmix64 of its number, into `-jitter ..= jitter` twice.
        let shake = |i: usize| -> P {
            if jitter == 0 {
                return (0, 0);
            }
            let mut z = (i as u64).wrapping_add(0x9e37_79b9_7f4a_7c15);
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^= z >> 31;
            let span = 2 * jitter as u64 + 1;
            let (a, b) = ((z & 0xffff_ffff) % span, (z >> 32) % span);
            (2 * (a as i64 - jitter), 2 * (b as i64 - jitter))
        };
        for w in starts.windows(2) {
            let first = q.len();
            let mut prev = None;
            for (i, &p) in pts[w[0]..w[1]].iter().enumerate() {
                let g = grid(p);
                if prev != Some(g) {
                    prev = Some(g);
                    let d = shake(w[0] + i);
                    let g = (g.0 + d.0, g.1 + d.1);
                    if q.len() == first || q[q.len() - 1] != g {
                        q.push(g);
                    }
                }
            }
            while q.len() > first + 1 && q[q.len() - 1] == q[first] {
                q.pop();
            }
            // A contour along one line (two points, there and back, included) winds nowhere:
            // dropped, as its lines would lie along one another.
            let flat = |q: &[P]| q.iter().all(|&c| orient(q[0], q[1], c) == 0);
            if q.len() - first < 3 || flat(&q[first..]) {
                q.truncate(first);
                continue;
            }
            let last = q.len();
            q.push(q[first]);
            contours.push((first as u32, last as u32));
        }
        Ok(0.5 / scale)
    }

    /// Refuse a line straight back along the previous one (they overlap).
    fn turns_back(&self) -> Result<(), Refused> {
        let q = &self.q;
        for &(first, last) in &self.contours {
            let (first, last) = (first as usize, last as usize);
            for k in first..last {
                let c = q[if k + 2 > last { first + 1 } else { k + 2 }];
                let (a, b) = (q[k], q[k + 1]);
                if orient(a, b, c) == 0 && (b.0 - a.0) * (c.0 - b.0) + (b.1 - a.1) * (c.1 - b.1) < 0
                {
                    return Err(Refused);
                }
            }
        }
        Ok(())
    }

    /// Cut the contours' lines into chains monotone in x and in y (not across a contour's
    /// end, so that a chain's lines are numbered in a row).
    fn chains(&mut self) {
        let Scratch {
            q,
            contours,
            chains,
            ..
        } = self;
        chains.clear();
        for (ci, &(first, last)) in contours.iter().enumerate() {
            let (mut k, last) = (first as usize, last as usize);
            while k < last {
                let sign = |k: usize| {
                    (
                        (q[k + 1].0 - q[k].0).signum(),
                        (q[k + 1].1 - q[k].1).signum(),
                    )
                };
                let (mut sx, mut sy) = sign(k);
                let mut e = k + 1;
                while e < last {
                    let (dx, dy) = sign(e);
                    if dx * sx < 0 || dy * sy < 0 {
                        break;
                    }
                    sx = if sx == 0 { dx } else { sx };
                    sy = if sy == 0 { dy } else { sy };
                    e += 1;
                }
                chains.push(Chain {
                    first: k as u32,
                    end: e as u32,
                    contour: ci as u32,
                });
                k = e;
            }
        }
    }

    /// Every crossing of two lines into `hits`.
    ///
    /// Up to [`MANY_LINES`] lines, by chains: no two lines of one chain meet (but neighbours,
    /// at their common point); for each pair of chains whose boxes overlap, runs of lines are
    /// halved until their boxes miss or single lines are left. More lines (paths crossing
    /// themselves all over), by tiles of the lines' own boxes.
    #[inline(never)]
    fn crossings(&mut self, back: f64) -> Result<(), Refused> {
        self.hits.clear();
        if self.q.len() > self.many_lines.unwrap_or(MANY_LINES) {
            return self.crossings_of_lines(back);
        }
        self.chains();
        let Scratch {
            q,
            contours,
            chains,
            boxes,
            tiles,
            stack,
            hits,
            ..
        } = self;
        boxes.clear();
        boxes.extend(chains.iter().enumerate().map(|(k, c)| {
            Entry::new(
                span(q[c.first as usize], q[c.end as usize]),
                k as u32,
                k as u32,
            )
        }));
        let mut test = |a: &Entry, b: &Entry| -> Result<(), Refused> {
            let (ca, cb) = (&chains[a.id() as usize], &chains[b.id() as usize]);
            stack.clear();
            // Chains that follow one another meet at their common point, however far apart
            // they are otherwise: the two lines there are tested apart from the rest.
            let (f, l) = contours[ca.contour as usize];
            let run = |s: &mut Vec<_>, a0: u32, a1: u32, b0: u32, b1: u32| {
                if a0 < a1 && b0 < b1 {
                    s.push((a0, a1, b0, b1));
                }
            };
            if ca.contour != cb.contour {
                run(stack, ca.first, ca.end, cb.first, cb.end);
            } else if ca.end == cb.first || (cb.first == f && ca.end == l) {
                // `a`'s last line, then `b`'s first.
                run(stack, ca.first, ca.end - 1, cb.first, cb.end);
                run(stack, ca.end - 1, ca.end, cb.first + 1, cb.end);
            } else if cb.end == ca.first || (ca.first == f && cb.end == l) {
                run(stack, ca.first, ca.end, cb.first, cb.end - 1);
                run(stack, ca.first + 1, ca.end, cb.end - 1, cb.end);
            } else {
                run(stack, ca.first, ca.end, cb.first, cb.end);
            }
            while let Some((a0, a1, b0, b1)) = stack.pop() {
                let (a0, a1, b0, b1) = (a0 as usize, a1 as usize, b0 as usize, b1 as usize);
                if !meet(&span(q[a0], q[a1]), &span(q[b0], q[b1])) {
                    continue;
                }
                let (la, lb) = (a1 - a0, b1 - b0);
                if la == 1 && lb == 1 {
                    let c = (ca.contour == cb.contour).then(|| contours[ca.contour as usize]);
                    if !neighbours(a0, b0, c) {
                        cross((q[a0], q[a1]), (q[b0], q[b1]), a0, b0, back, hits)?;
                    }
                } else if la >= lb {
                    let m = ((a0 + a1) / 2) as u32;
                    stack.push((a0 as u32, m, b0 as u32, b1 as u32));
                    stack.push((m, a1 as u32, b0 as u32, b1 as u32));
                } else {
                    let m = ((b0 + b1) / 2) as u32;
                    stack.push((a0 as u32, a1 as u32, b0 as u32, m));
                    stack.push((a0 as u32, a1 as u32, m, b1 as u32));
                }
            }
            Ok(())
        };
        overlapping_pairs(boxes, tiles, |e, pairs| {
            for &(a, b) in pairs {
                test(&e[a as usize], &e[b as usize])?;
            }
            Ok(())
        })
    }

    /// [`Scratch::crossings`] by tiles of the lines' boxes (lines of one chain not tested).
    /// Each tile entry carries its line's end points, so that the tests read memory in order.
    fn crossings_of_lines(&mut self, back: f64) -> Result<(), Refused> {
        self.chains();
        let Scratch {
            q,
            contours,
            chains,
            boxes,
            tiles,
            hits,
            meeting,
            ..
        } = self;
        boxes.clear();
        for (c, chain) in chains.iter().enumerate() {
            let (first, last) = contours[chain.contour as usize];
            for k in chain.first as usize..chain.end as usize {
                let (a, b) = (q[k], q[k + 1]);
                let mut e = Entry::new(span(a, b), k as u32, c as u32);
                e.id_tag |= u32::from(a.0 > b.0) << 30 | u32::from(a.1 > b.1) << 31;
                // The neighbour through the contour's start.
                e.partner = if k == first as usize {
                    last - 1
                } else if k + 1 == last as usize {
                    first
                } else {
                    u32::MAX
                };
                boxes.push(e);
            }
        }
        overlapping_pairs(boxes, tiles, |e, pairs| {
            // The pairs that meet or touch, without a branch each (a third or so of them
            // cross, which no branch predicts), then each of those through `cross`.
            unzeroed(meeting, pairs.len());
            let mut n = 0;
            for &(k, m) in pairs {
                let (a, b) = (&e[k as usize], &e[m as usize]);
                let ((a0, a1), (b0, b1)) = (a.ends(), b.ends());
                // Neighbours meet at their common point only (checked before).
                let near = (a.id().abs_diff(b.id()) == 1) | (a.partner == b.id());
                let (o1, o2) = (orient(a0, a1, b0), orient(a0, a1, b1));
                let (o3, o4) = (orient(b0, b1, a0), orient(b0, b1, a1));
                let apart = ((o1 > 0) & (o2 > 0))
                    | ((o1 < 0) & (o2 < 0))
                    | ((o3 > 0) & (o4 > 0))
                    | ((o3 < 0) & (o4 < 0));
                meeting[n] = (k, m);
                n += usize::from(!near & !apart);
            }
            for &(k, m) in &meeting[..n] {
                let (a, b) = (&e[k as usize], &e[m as usize]);
                cross(
                    a.ends(),
                    b.ends(),
                    a.id() as usize,
                    b.id() as usize,
                    back,
                    hits,
                )?;
            }
            Ok(())
        })
    }

    /// The crossings along each line, in order: `along[first_hit[i]..first_hit[i + 1]]`.
    #[inline(never)]
    fn order_crossings(&mut self) {
        let Scratch {
            q,
            hits,
            first_hit,
            fill_at,
            along,
            ..
        } = self;
        let n = q.len();
        first_hit.clear();
        first_hit.resize(n + 1, 0);
        for h in hits.iter() {
            first_hit[h.0 as usize + 1] += 1;
        }
        for i in 0..n {
            first_hit[i + 1] += first_hit[i];
        }
        fill_at.clear();
        fill_at.extend_from_slice(&first_hit[..n]);
        // Every slot is filled below, once.
        unzeroed(along, hits.len());
        for h in hits.iter() {
            let at = &mut fill_at[h.0 as usize];
            along[*at as usize] = (h.1, h.2, h.3);
            *at += 1;
        }
        for i in 0..n {
            let on = &mut along[first_hit[i] as usize..first_hit[i + 1] as usize];
            if on.len() > 1 {
                // t is in (0, 1): its bits order as its values.
                on.sort_unstable_by_key(|h| h.0.to_bits());
            }
        }
    }
}

/// Test lines `a` (number `i`) and `b` (number `j`), not neighbours: a proper crossing goes
/// into `hits` for both, as `(line, t, change of the winding beside the line there, point)`;
/// any other contact refuses.
#[inline(always)]
fn cross(
    (a0, a1): (P, P),
    (b0, b1): (P, P),
    i: usize,
    j: usize,
    back: f64,
    hits: &mut Vec<(u32, f64, i8, Point)>,
) -> Result<(), Refused> {
    let o1 = orient(a0, a1, b0);
    let o2 = orient(a0, a1, b1);
    if (o1 > 0 && o2 > 0) || (o1 < 0 && o2 < 0) {
        return Ok(());
    }
    let o3 = orient(b0, b1, a0);
    let o4 = orient(b0, b1, a1);
    if (o3 > 0 && o4 > 0) || (o3 < 0 && o4 < 0) {
        return Ok(());
    }
    if o1 == 0 && o2 == 0 {
        // Along one line: they meet when their extents overlap.
        let (lo_a, hi_a) = (a0.min(a1), a0.max(a1));
        let (lo_b, hi_b) = (b0.min(b1), b0.max(b1));
        if lo_a <= hi_b && lo_b <= hi_a {
            return Err(Refused);
        }
        return Ok(());
    }
    if o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0 {
        // An end point on the other line, inside it (the straddle tests passed).
        return Err(Refused);
    }
    let ta = o3 as f64 / (o3 - o4) as f64;
    let tb = o1 as f64 / (o1 - o2) as f64;
    let (x, y) = (a0.0 as f64, a0.1 as f64);
    let p = Point::new(
        (x + (a1.0 as f64 - x) * ta) * back,
        (y + (a1.1 as f64 - y) * ta) * back,
    );
    // Along `a`, the winding beside it changes by the sign of `d_a × d_b` (= o3 − o4).
    let d = if o3 > o4 { 1i8 } else { -1 };
    if hits.len() >= MAX_HITS {
        // Crossings beyond count (and memory): the row rasterizer takes them row by row.
        return Err(Refused);
    }
    hits.push((i as u32, ta, d, p));
    hits.push((j as u32, tb, -d, p));
    Ok(())
}

impl Scratch {
    /// Per contour, a sloped line and the winding just left (in x) of its midpoint, by rays to
    /// the left cast all at once (`None` for a contour of horizontal lines only): each line is
    /// tested against the midpoints level with it only (sorted by height), so that many small
    /// contours cost little. A midpoint on another line takes the contour's next sloped line
    /// (one ray of its own); a contour with none left, or more than [`MAX_RAY_TESTS`] tests in
    /// all, refuses.
    /// The seeds and midpoints come from [`Scratch::levels`], which must see the final grid.
    fn seeds(&mut self) -> Result<(), Refused> {
        let Scratch {
            q,
            contours,
            seeds,
            level,
            ..
        } = self;
        let mut tests = 0usize;
        let mut lost = false;
        for &(first, last) in contours.iter() {
            for e in first as usize..last as usize {
                let (e0, e1) = (q[e], q[e + 1]);
                let (lo, hi) = (e0.1.min(e1.1), e0.1.max(e1.1));
                let from = level.partition_point(|&(m, ..)| m.1 < lo);
                for &(m, s, c) in level[from..].iter().take_while(|&&(m, ..)| m.1 <= hi) {
                    tests += 1;
                    let Some((_, w)) = &mut seeds[c as usize] else {
                        continue;
                    };
                    if e == s as usize {
                        continue;
                    }
                    match ray_step(e0, e1, m) {
                        Some(d) => *w += d,
                        None => {
                            seeds[c as usize] = None;
                            lost = true;
                        }
                    }
                }
            }
            if tests > MAX_RAY_TESTS {
                return Err(Refused);
            }
        }
        if lost {
            // A midpoint on another line: the contour's other sloped lines, one ray each.
            for (c, &(first, last)) in contours.iter().enumerate() {
                let (first, last) = (first as usize, last as usize);
                if seeds[c].is_some() || (first..last).all(|s| q[s].1 == q[s + 1].1) {
                    continue;
                }
                let found = (first..last)
                    .filter(|&s| q[s].1 != q[s + 1].1)
                    .find_map(|s| ray(q, contours, s).map(|w| (s, w)));
                seeds[c] = Some(found.ok_or(Refused)?);
                tests += q.len() * (last - first);
                if tests > MAX_RAY_TESTS {
                    return Err(Refused);
                }
            }
        }
        Ok(())
    }

    /// Each contour's first sloped line (`seeds`, windings 0) and the midpoints of those lines
    /// by height (`level`).
    fn levels(&mut self) {
        let Scratch {
            q,
            contours,
            seeds,
            level,
            ..
        } = self;
        seeds.clear();
        level.clear();
        for (c, &(first, last)) in contours.iter().enumerate() {
            let s = (first as usize..last as usize).find(|&s| q[s].1 != q[s + 1].1);
            seeds.push(s.map(|s| (s, 0)));
            if let Some(s) = s {
                let m = ((q[s].0 + q[s + 1].0) / 2, (q[s].1 + q[s + 1].1) / 2);
                level.push((m, s as u32, c as u32));
            }
        }
        level.sort_unstable_by_key(|&(m, ..)| m.1);
    }

    /// Whether [`Scratch::seeds`] would take more than `limit` line-and-midpoint tests: at once
    /// when every line against every midpoint is within it (a few contours), else counted by
    /// two binary searches a line.
    fn too_many_ray_tests(&mut self, limit: usize) -> bool {
        self.levels();
        let (q, level) = (&self.q, &self.level);
        if level.len().saturating_mul(q.len()) <= limit {
            return false;
        }
        let mut tests = 0;
        for &(first, last) in &self.contours {
            for e in first as usize..last as usize {
                let (lo, hi) = (q[e].1.min(q[e + 1].1), q[e].1.max(q[e + 1].1));
                tests += level.partition_point(|&(m, ..)| m.1 <= hi)
                    - level.partition_point(|&(m, ..)| m.1 < lo);
            }
        }
        tests > limit
    }
}

/// What line `e0 → e1` adds to the winding just left (in x) of `m` seen by a ray to the left (a
/// line counts when the ray's height is in `[min y, max y)` of it); `None` when `m` lies on it.
#[inline(always)]
fn ray_step(e0: P, e1: P, m: P) -> Option<i64> {
    if (e0.1 < m.1 && e1.1 < m.1) || (e0.1 > m.1 && e1.1 > m.1) {
        return Some(0);
    }
    let o = orient(e0, e1, m);
    if o == 0 && meet(&span(e0, e1), &[m.0, m.1, m.0, m.1]) {
        return None;
    }
    Some(if e0.1 <= m.1 && m.1 < e1.1 {
        // Going down: `m` is right of it when `o < 0`.
        i64::from(o < 0)
    } else if e1.1 <= m.1 && m.1 < e0.1 {
        -i64::from(o > 0)
    } else {
        0
    })
}

/// The most line-and-midpoint tests the ray casts may take, those of contours whose first
/// midpoint lies on another line included (each casts a ray of its own); past them the
/// polygon is drawn another way.
const MAX_RAY_TESTS: usize = 1 << 26;

/// The most ray tests a polygon may need per line (plus 2¹⁶), counted before anything else:
/// past them (many small contours side by side) the per-pixel road is cheaper.
pub(crate) const RAY_TESTS_PER_LINE: usize = 16;

/// The winding just left (in x) of line `s`'s midpoint, by a ray to the left (a line counts
/// when the ray's height is in `[min y, max y)` of it); `None` when the midpoint lies on another
/// line.
fn ray(q: &[P], contours: &[(u32, u32)], s: usize) -> Option<i64> {
    let (a, b) = (q[s], q[s + 1]);
    let m = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
    let mut w = 0i64;
    for &(first, last) in contours {
        for e in (first as usize..last as usize).filter(|&e| e != s) {
            w += ray_step(q[e], q[e + 1], m)?;
        }
    }
    Some(w)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{DenseRasterizer, Rasterizer, SpanSink};
    use proptest::prelude::*;

    #[test]
    fn a_boundary_prepared_first_gives_the_same_pieces_and_counts_them_at_most() {
        // A star {7/3} (crossings everywhere), two overlapping squares, a polygon that gives
        // no piece (along one line), under both rules; reusing the polygon between them.
        let star: Vec<Point> = (0..7)
            .map(|i| {
                let a = (i * 3 % 7) as f64 / 7.0 * std::f64::consts::TAU;
                Point::new(20.0 + 15.0 * a.cos(), 20.0 + 15.0 * a.sin())
            })
            .collect();
        let square = |x: f64, y: f64| {
            [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)]
                .map(|(a, b)| Point::new(x + a, y + b))
        };
        let cases: [Vec<Vec<Point>>; 3] = [
            vec![star],
            vec![square(2.0, 2.0).to_vec(), square(7.0, 6.0).to_vec()],
            vec![vec![Point::new(1.0, 1.0), Point::new(5.0, 1.0)]],
        ];
        let mut poly = Polygon::default();
        for polys in &cases {
            for rule in [FillRule::NonZero, FillRule::EvenOdd] {
                let fill = |poly: &mut Polygon| {
                    poly.clear();
                    for c in polys {
                        poly.move_to(c[0]);
                        c[1..].iter().for_each(|&p| poly.line_to(p));
                    }
                };
                fill(&mut poly);
                let mut whole = Vec::new();
                poly.boundary_into(rule, |a, b, r| whole.push((a, b, r)))
                    .unwrap();
                fill(&mut poly);
                let at_most = poly.prepare().unwrap();
                let kept = poly.prepared(rule).unwrap().to_vec();
                fill(&mut poly);
                poly.prepare().unwrap();
                let mut given = Vec::new();
                poly.prepared_into(rule, |a, b, r| given.push((a, b, r)))
                    .unwrap();
                assert_eq!(kept, whole, "{rule:?}");
                assert_eq!(given, whole, "{rule:?}");
                assert!(whole.len() <= at_most, "{} > {at_most}", whole.len());
            }
        }
        // The star's 7 lines cross 14 times: both lines of each crossing are cut there.
        let mut poly = Polygon::default();
        poly.move_to(cases[0][0][0]);
        cases[0][0][1..].iter().for_each(|&p| poly.line_to(p));
        assert_eq!(poly.prepare().unwrap(), 7 + 1 + 2 * 14);
        // Under even-odd every one of the 7 + 2 · 14 pieces bounds the inside, on either side:
        // given in their lines' direction, each starts where the one before it ends.
        let mut pieces = Vec::new();
        poly.prepared_into(FillRule::EvenOdd, |a, b, r| pieces.push((a, b, r)))
            .unwrap();
        assert_eq!(pieces.len(), 7 + 2 * 14);
        assert!(pieces.iter().any(|p| p.2) && pieces.iter().any(|p| !p.2));
        for (k, w) in pieces.windows(2).enumerate() {
            assert_eq!(w[0].1, w[1].0, "piece {} joins the one before it", k + 1);
        }
    }

    /// Polygons filled through their boundary, into a `w × h` mask.
    fn by_boundary(
        polys: &[Vec<Point>],
        rule: FillRule,
        w: u32,
        h: u32,
    ) -> Result<Vec<u8>, Refused> {
        by_boundary_with(polys, rule, w, h, None)
    }

    /// [`by_boundary`], finding crossings from tiles of lines past `many_lines` lines.
    fn by_boundary_with(
        polys: &[Vec<Point>],
        rule: FillRule,
        w: u32,
        h: u32,
        many_lines: Option<usize>,
    ) -> Result<Vec<u8>, Refused> {
        let mut pts = Vec::new();
        let mut starts = vec![0];
        for p in polys {
            pts.extend_from_slice(p);
            starts.push(pts.len());
        }
        let mut ras = DenseRasterizer::new();
        let mut out = vec![0u8; (w * h) as usize];
        let mut s = ras.begin_proved(w, h);
        let mut scratch = Scratch {
            many_lines,
            ..Scratch::default()
        };
        boundary(&pts, &starts, rule, &mut scratch, |a, b, right| {
            s.signed_segment(a, b, right)
        })?;
        s.finish_rows(&mut SpanSink(
            |y: u32, x0: u32, cov: &[u8]| {
                let at = (y * w + x0) as usize;
                out[at..at + cov.len()].copy_from_slice(cov);
            },
            Vec::new(),
        ));
        Ok(out)
    }

    /// The same polygons through the row rasterizer (exact by strips, other code).
    fn by_rows(polys: &[Vec<Point>], rule: FillRule, w: u32, h: u32) -> Vec<u8> {
        let mut r = Rasterizer::new(w, h).unwrap();
        for p in polys {
            r.begin_contour();
            for (i, &a) in p.iter().enumerate() {
                r.add_line(a, p[(i + 1) % p.len()]);
            }
        }
        r.to_mask(rule).unwrap().data
    }

    fn largest_difference(a: &[u8], b: &[u8]) -> u8 {
        a.iter()
            .zip(b)
            .map(|(&x, &y)| x.abs_diff(y))
            .max()
            .unwrap_or(0)
    }

    fn star(n: usize, k: usize, c: f64, r: f64) -> Vec<Point> {
        (0..n)
            .map(|i| {
                let a = (i * k % n) as f64 * std::f64::consts::TAU / n as f64;
                Point::new(c + r * a.cos(), c + r * a.sin())
            })
            .collect()
    }

    #[test]
    fn star_polygons_match_the_row_rasterizer() {
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            for (n, k) in [(5, 2), (7, 3), (64, 27)] {
                let p = vec![star(n, k, 40.0, 36.0)];
                let got = by_boundary(&p, rule, 80, 80).unwrap();
                let want = by_rows(&p, rule, 80, 80);
                assert!(largest_difference(&got, &want) <= 1, "{{{n}/{k}}} {rule:?}");
            }
        }
    }

    #[test]
    fn many_lines_take_the_tiles_and_match_the_row_rasterizer() {
        // A spiral of 6,000 points wound five times, closed by a chord through it: past
        // MANY_LINES, with crossings on every turn.
        let p: Vec<Point> = (0..6000)
            .map(|i| {
                let t = i as f64 / 6000.0;
                let a = t * 5.0 * std::f64::consts::TAU;
                let r = 4.0 + 30.0 * t;
                Point::new(40.0 + r * a.cos(), 40.0 + r * 0.8 * a.sin())
            })
            .collect();
        assert!(p.len() > MANY_LINES);
        let p = vec![p];
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let want = by_rows(&p, rule, 80, 80);
            for road in [None, Some(usize::MAX)] {
                let got = by_boundary_with(&p, rule, 80, 80, road).unwrap();
                assert!(largest_difference(&got, &want) <= 1, "{rule:?} {road:?}");
            }
        }
    }

    #[test]
    fn many_small_contours_cast_their_rays_together() {
        // 2,048 contours: two overlapping squares in each cell of a 32 × 32 grid (crossings in
        // every cell). One ray per contour over every line would be 2,048 × 8,192 tests.
        let sq = |x: f64, y: f64, r: f64| {
            vec![
                Point::new(x - r, y - r),
                Point::new(x + r, y - r * 0.9),
                Point::new(x + r * 0.9, y + r),
                Point::new(x - r, y + r * 0.95),
            ]
        };
        let mut polys = Vec::new();
        for i in 0..32 {
            for j in 0..32 {
                let (x, y) = (2.0 * i as f64 + 1.0, 2.0 * j as f64 + 1.0);
                polys.push(sq(x - 0.2, y - 0.15, 0.6));
                polys.push(sq(x + 0.25, y + 0.2, 0.55));
            }
        }
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = by_boundary(&polys, rule, 64, 64).unwrap();
            assert!(
                largest_difference(&got, &by_rows(&polys, rule, 64, 64)) <= 1,
                "{rule:?}"
            );
        }
    }

    #[test]
    fn fields_of_small_contours_are_left_to_the_pixels() {
        // 128 × 128 small squares: each line is level with some 128 midpoints, past
        // RAY_TESTS_PER_LINE, so the boundary is not tried (pixel by pixel costs less).
        let polys: Vec<Vec<Point>> = (0..128 * 128)
            .map(|k| {
                let (x, y) = ((k % 128) as f64 * 0.5, (k / 128) as f64 * 0.5);
                vec![
                    Point::new(x, y),
                    Point::new(x + 0.3, y + 0.01),
                    Point::new(x + 0.31, y + 0.3),
                    Point::new(x - 0.01, y + 0.31),
                ]
            })
            .collect();
        assert_eq!(by_boundary(&polys, FillRule::NonZero, 64, 64), Err(Refused));
    }

    #[test]
    fn contours_stacked_in_one_band_of_heights_are_refused() {
        // 12,000 tall thin triangles side by side: every sloped line is level with every
        // midpoint, 24,000 × 12,000 tests, past RAY_TESTS_PER_LINE and MAX_RAY_TESTS.
        let polys: Vec<Vec<Point>> = (0..12_000)
            .map(|i| {
                let x = i as f64 * 0.005;
                vec![
                    Point::new(x, 0.0),
                    Point::new(x + 0.004, 0.0),
                    Point::new(x + 0.002, 60.0),
                ]
            })
            .collect();
        const { assert!(24_000 * 12_000 > MAX_RAY_TESTS) };
        assert_eq!(by_boundary(&polys, FillRule::NonZero, 64, 64), Err(Refused));
    }

    #[test]
    fn long_lines_over_many_tiles_are_refused() {
        // A square spiral of 8,000 lines, turned 45°: the boxes of its long lines are squares
        // over much of the tiles, 3.6 million entries in all (4,200 lines give 0.56 million,
        // under the limit), though the spiral crosses itself only where it closes.
        let (mut x, mut y) = (0.0f64, 0.0f64);
        let mut p = vec![];
        for k in 0..8000 {
            let l = 0.1 * (k + 1) as f64;
            match k % 4 {
                0 => x += l,
                1 => y += l,
                2 => x -= l,
                _ => y -= l,
            }
            let r = std::f64::consts::FRAC_1_SQRT_2;
            p.push(Point::new(500.0 + r * (x - y), 500.0 + r * (x + y)));
        }
        let p = vec![p];
        assert!(p[0].len() > MANY_LINES);
        assert_eq!(by_boundary(&p, FillRule::NonZero, 8, 8), Err(Refused));
    }

    #[test]
    fn crossings_beyond_count_are_refused() {
        // A star {n/k} has n(k − 1) crossings: {1027/513} 525,824, over MAX_HITS / 2 = 524,288;
        // {1025/512} 523,775, under it.
        const { assert!(1027 * 512 > MAX_HITS / 2 && 1025 * 511 < MAX_HITS / 2) };
        let over = vec![star(1027, 513, 500.0, 480.0)];
        assert_eq!(by_boundary(&over, FillRule::EvenOdd, 8, 8), Err(Refused));
        // Refused at once: not tried a second time with its points moved, which cannot make
        // the crossings fewer (the points are left where the first try put them).
        let (pts, starts) = (&over[0], [0, over[0].len()]);
        let mut scratch = Scratch::default();
        let refused = boundary(pts, &starts, FillRule::EvenOdd, &mut scratch, |_, _, _| {});
        assert_eq!(refused, Err(Refused));
        let first_try = scratch.q.clone();
        scratch.quantize(pts, &starts, 0).unwrap();
        assert_eq!(first_try, scratch.q);
        scratch.quantize(pts, &starts, JITTER).unwrap();
        assert_ne!(first_try, scratch.q);
        let under = vec![star(1025, 512, 500.0, 480.0)];
        assert!(by_boundary(&under, FillRule::EvenOdd, 8, 8).is_ok());
    }

    #[test]
    fn pentagram_centre_follows_the_rule() {
        // The centre of {5/2} has winding 2: inside under non-zero, outside under even-odd.
        let p = vec![star(5, 2, 20.0, 18.0)];
        let nz = by_boundary(&p, FillRule::NonZero, 40, 40).unwrap();
        let eo = by_boundary(&p, FillRule::EvenOdd, 40, 40).unwrap();
        assert_eq!((nz[20 * 40 + 20], eo[20 * 40 + 20]), (255, 0));
    }

    #[test]
    fn bow_tie_area_is_two_triangles() {
        // (0,0) → (8,8) → (8,0) → (0,8): two triangles of area 16 each.
        let p = vec![vec![
            Point::new(0.0, 0.0),
            Point::new(8.0, 8.0),
            Point::new(8.0, 0.0),
            Point::new(0.0, 8.0),
        ]];
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = by_boundary(&p, rule, 8, 8).unwrap();
            let area: f64 = got.iter().map(|&v| v as f64 / 255.0).sum();
            assert!((area - 32.0).abs() < 0.1, "{area}");
            // The pixel at the crossing holds the two triangles' tips: half of it.
            assert_eq!(got[3 * 8 + 4], 128);
        }
    }

    #[test]
    fn nested_contours_take_their_windings_from_the_ray() {
        // Same orientation: a hole under even-odd only; opposite: a hole under both.
        let square = |a: f64, b: f64, ccw: bool| {
            let mut s = vec![
                Point::new(a, a),
                Point::new(b, a),
                Point::new(b, b),
                Point::new(a, b),
            ];
            if ccw {
                s.reverse();
            }
            s
        };
        for ccw in [false, true] {
            let p = vec![square(1.5, 18.5, false), square(6.25, 13.75, ccw)];
            for rule in [FillRule::NonZero, FillRule::EvenOdd] {
                let got = by_boundary(&p, rule, 20, 20).unwrap();
                assert_eq!(got, by_rows(&p, rule, 20, 20), "{ccw} {rule:?}");
                let hole = rule == FillRule::EvenOdd || ccw;
                assert_eq!(got[10 * 20 + 10], if hole { 0 } else { 255 });
            }
        }
    }

    /// Contours that meet other than by crossing: a vertex of one triangle on a line of the
    /// other; two squares sharing part of a line; a line straight back along the previous one.
    fn contacts() -> Vec<Vec<Vec<Point>>> {
        let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        vec![
            vec![
                p(&[(1.0, 1.0), (9.0, 1.0), (5.0, 5.0)]),
                p(&[(5.0, 5.0), (9.0, 9.0), (1.0, 9.0)]),
            ],
            vec![
                p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
                p(&[(5.0, 2.0), (9.0, 2.0), (9.0, 4.0), (5.0, 4.0)]),
            ],
            vec![p(&[(1.0, 1.0), (8.0, 1.0), (4.0, 1.0), (4.0, 8.0)])],
        ]
    }

    #[test]
    fn contacts_other_than_crossings_are_found_on_the_grid() {
        for polys in contacts() {
            let mut pts = Vec::new();
            let mut starts = vec![0];
            for p in &polys {
                pts.extend_from_slice(p);
                starts.push(pts.len());
            }
            // By chains, and by tiles of lines.
            for many_lines in [None, Some(0)] {
                let mut s = Scratch {
                    many_lines,
                    ..Scratch::default()
                };
                let back = s.quantize(&pts, &starts, 0).unwrap();
                let found = s.turns_back().and_then(|()| s.crossings(back));
                assert_eq!(found, Err(Refused), "{polys:?} {many_lines:?}");
            }
        }
    }

    #[test]
    fn thousands_of_crossings_in_many_chunks_match_the_row_rasterizer() {
        // A Lissajous figure of 12,000 points (frequencies 47 and 53): 2·47·53 − 47 − 53 =
        // 4,882 self-crossings, more than a chunk of pairs, so the pairs reach the test in
        // several chunks on either road.
        let p: Vec<Point> = (0..12000)
            .map(|i| {
                let t = i as f64 / 12000.0 * std::f64::consts::TAU;
                Point::new(
                    40.0 + 36.0 * (47.0 * t).sin(),
                    40.0 + 36.0 * (53.0 * t + 0.3).sin(),
                )
            })
            .collect();
        let starts = [0, p.len()];
        for many_lines in [None, Some(usize::MAX)] {
            let mut s = Scratch {
                many_lines,
                ..Scratch::default()
            };
            let back = s.quantize(&p, &starts, 0).unwrap();
            s.crossings(back).unwrap();
            // Two hits a crossing.
            let crossings = s.hits.len() / 2;
            assert_eq!(crossings, 4882, "{many_lines:?}");
            assert!(crossings > PAIRS_CHUNK);
            let p = vec![p.clone()];
            for rule in [FillRule::NonZero, FillRule::EvenOdd] {
                let want = by_rows(&p, rule, 80, 80);
                let got = by_boundary_with(&p, rule, 80, 80, many_lines).unwrap();
                assert!(
                    largest_difference(&got, &want) <= 1,
                    "{rule:?} {many_lines:?}"
                );
            }
        }
    }

    #[test]
    fn contacts_are_parted_by_moving_the_points() {
        // The second try moves each point by a few grid steps: the contacts become crossings
        // or gaps, and the coverage stays that of the shape.
        for polys in contacts() {
            for rule in [FillRule::NonZero, FillRule::EvenOdd] {
                let got = by_boundary(&polys, rule, 10, 10).unwrap();
                let d = largest_difference(&got, &by_rows(&polys, rule, 10, 10));
                assert!(d <= 1, "{polys:?} {rule:?}: {d}");
            }
        }
    }

    #[test]
    fn grid_snapped_polygons_are_almost_never_refused() {
        // Quarter-pixel points, shared all over: the second try parts nearly all.
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |n: u64| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state % n
        };
        let mut refused = 0;
        for _ in 0..200 {
            let polys: Vec<Vec<Point>> = (0..1 + next(3))
                .map(|_| {
                    (0..3 + next(12))
                        .map(|_| Point::new(next(48) as f64 * 0.25, next(48) as f64 * 0.25))
                        .collect()
                })
                .collect();
            match by_boundary(&polys, FillRule::NonZero, 12, 12) {
                Ok(got) => {
                    let d = largest_difference(&got, &by_rows(&polys, FillRule::NonZero, 12, 12));
                    assert!(d <= 1, "{polys:?}: {d}");
                }
                Err(Refused) => refused += 1,
            }
        }
        assert!(refused <= 4, "{refused} of 200 refused");
    }

    /// A triangle, then a square every one of whose sloped lines is crossed at its midpoint
    /// (where the ray would start), by two thin bars.
    fn square_crossed_at_its_midpoints() -> Vec<Vec<Point>> {
        let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        vec![
            p(&[(7.0, 7.0), (9.5, 7.5), (8.0, 9.5)]),
            p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
            p(&[(3.0, 0.5), (3.0, 6.0), (3.5, 6.0), (3.5, 0.5)]),
            p(&[(0.5, 3.0), (6.0, 3.0), (6.0, 3.5), (0.5, 3.5)]),
        ]
    }

    #[test]
    fn a_contour_with_no_ray_to_start_from_is_refused() {
        let polys = square_crossed_at_its_midpoints();
        assert_eq!(by_boundary(&polys, FillRule::NonZero, 10, 10), Err(Refused));
    }

    #[test]
    fn contours_along_one_line_are_dropped() {
        // A line there and back, and three points on one line, across a triangle: they wind
        // nowhere, so the triangle alone is drawn (not refused for their overlapping lines).
        let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        let triangle = p(&[(1.0, 1.0), (9.0, 2.0), (3.0, 9.0)]);
        let polys = vec![
            triangle.clone(),
            p(&[(0.5, 5.0), (9.5, 5.5)]),
            p(&[(5.0, 0.5), (5.5, 5.5), (6.0, 10.5)]),
        ];
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = by_boundary(&polys, rule, 10, 10).unwrap();
            let want = by_rows(std::slice::from_ref(&triangle), rule, 10, 10);
            assert!(largest_difference(&got, &want) <= 1, "{rule:?}");
        }
    }

    #[test]
    fn points_off_the_grid_are_refused() {
        let far = vec![vec![
            Point::new(0.0, 0.0),
            Point::new(1e7, 3.0),
            Point::new(2.0, 5.0),
        ]];
        assert_eq!(by_boundary(&far, FillRule::NonZero, 10, 10), Err(Refused));
        let nan = vec![vec![
            Point::new(0.0, 0.0),
            Point::new(f64::NAN, 3.0),
            Point::new(2.0, 5.0),
        ]];
        assert_eq!(by_boundary(&nan, FillRule::NonZero, 10, 10), Err(Refused));
    }

    fn polygon(range: f64, len: std::ops::Range<usize>) -> impl Strategy<Value = Vec<Point>> {
        proptest::collection::vec(
            (-0.2 * range..1.2 * range, -0.2 * range..1.2 * range)
                .prop_map(|(x, y)| Point::new(x, y)),
            len,
        )
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Random polygons, several crossing contours, parts outside the image: never refused
        /// (no contacts but crossings, almost surely) and within 1/255 of the row rasterizer.
        #[test]
        fn random_polygons_match_the_row_rasterizer(
            polys in proptest::collection::vec(polygon(24.0, 3..30), 1..4),
            evenodd in any::<bool>(),
            by_lines in any::<bool>(),
        ) {
            let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
            let got = by_boundary_with(&polys, rule, 24, 24, by_lines.then_some(0));
            prop_assert!(got.is_ok());
            let d = largest_difference(&got.unwrap(), &by_rows(&polys, rule, 24, 24));
            prop_assert!(d <= 1, "{}", d);
        }

        /// Points on a quarter-pixel grid: shared points, edges along one line, horizontal
        /// edges. Refused or within 1/255.
        #[test]
        fn grid_snapped_polygons_are_refused_or_match(
            polys in proptest::collection::vec(
                proptest::collection::vec((0i32..48, 0i32..48), 3..16), 1..3),
            evenodd in any::<bool>(),
            by_lines in any::<bool>(),
        ) {
            let polys: Vec<Vec<Point>> = polys
                .iter()
                .map(|p| p.iter().map(|&(x, y)| Point::new(x as f64 * 0.25, y as f64 * 0.25)).collect())
                .collect();
            let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
            if let Ok(got) = by_boundary_with(&polys, rule, 12, 12, by_lines.then_some(0)) {
                let d = largest_difference(&got, &by_rows(&polys, rule, 12, 12));
                prop_assert!(d <= 1, "{}", d);
            }
        }
    }
}
