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

mod crossings;
mod snap;
#[cfg(test)]
mod tests;
mod windings;

use super::{FillRule, LineSink};
use crate::geom::Point;
use crossings::*;
pub(crate) use windings::RAY_TESTS_PER_LINE;
use windings::*;

/// A flattened polygon (pixel space, y down), collected as a [`LineSink`], and the boundary of
/// its inside. Kept by the dense rasterizer so that its buffers are reused.
#[derive(Clone, Debug, Default)]
pub(crate) struct Polygon {
    pts: Vec<Point>,
    /// The first point of each contour.
    starts: Vec<usize>,
    segments: Vec<Signed>,
    scratch: Buffers,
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
type GridPoint = (i64, i64);

/// Twice the signed area of `a b c`, exactly.
#[inline(always)]
fn orient(a: GridPoint, b: GridPoint, c: GridPoint) -> i64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// The box `[x0, y0, x1, y1]` of the points `a` and `b`.
#[inline(always)]
fn span(a: GridPoint, b: GridPoint) -> [i64; 4] {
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
    scratch: &mut Buffers,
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
fn prepare(pts: &[Point], starts: &[usize], scratch: &mut Buffers) -> Result<Option<f64>, Refused> {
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

/// Lines `first..end` of contour `contour`, monotone in x and in y: the box of a run of them
/// is that of its end points.
#[derive(Clone, Copy, Debug)]
struct MonotoneRun {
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

/// Buffers of [`boundary`], kept between fills.
#[derive(Clone, Debug, Default)]
pub(crate) struct Buffers {
    /// The points on the grid, each contour closed by its first point again: line `k` runs
    /// from `q[k]` to `q[k + 1]`.
    q: Vec<GridPoint>,
    /// Each contour's lines, `first..last` (`q[last]` is `q[first]`).
    contours: Vec<(u32, u32)>,
    chains: Vec<MonotoneRun>,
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
    level: Vec<(GridPoint, u32, u32)>,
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

impl Buffers {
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
}
