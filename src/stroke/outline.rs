//! The stroker: a path's stroke region as pieces that each wind once counter-clockwise.
//!
//! Each subpath is cut into pieces along which the direction turns little (lines as they are,
//! curves by de Casteljau halving), and each piece becomes the quadrilateral between the
//! normal segments at its two ends: the normals of the curve itself there (its one-sided
//! tangents, from the piece's control points), so the quadrilaterals of a curve tile its
//! stroke without gaps, and their outer edges are chords of the curve's offsets. A piece is
//! cut until its curve lies within `tol / 2` of its chord and its direction turns by an angle
//! `θ` with `h · (1 − cos θ/2) ≤ tol / 2`, which puts the offsets within `tol` of the edges.
//! Quadrilaterals of one orientation in a row are one ribbon contour; one whose normals cross
//! (radius of curvature under `h`, on the inside of the turn) is its two triangles, each turned
//! counter-clockwise, so the crossing sweep is covered once and never cancelled.
//!
//! Joins, caps and the discs of zero-length subpaths are convex pieces; round ones are cubic
//! arcs within `tol / 4` of the circle. Where the direction jumps inside a curve (a cusp, or a
//! piece too small to cut), the normals sweep both sides round the point.

use super::{LineCap, LineJoin, Stroke, StrokeError};
use crate::curve::CubicBez;
use crate::geom::{Point, Vec2};
use crate::path::{Path, PathBuilder, PathEl};

/// The most elements (lines and cubic arcs) one outline holds: some 120 MB.
pub const MAX_PIECES: usize = 1 << 21;

/// The deepest halving of one curve.
const MAX_DEPTH: u32 = 16;

/// The largest turn of one piece, in radians, however thin the pen.
const MAX_TURN: f64 = core::f64::consts::FRAC_PI_8;

/// A path segment as the stroker sees it: a line, or a cubic (quadratics raised exactly).
#[derive(Clone, Copy)]
enum Seg {
    Line(Point, Point),
    Cubic(CubicBez),
}

/// The left normal of a unit direction (y-down: to the right of the direction on screen).
#[inline]
fn normal(d: Vec2) -> Vec2 {
    Vec2::new(-d.y, d.x)
}

/// Signed area (shoelace, times 2) of a polygon.
fn area2(pts: &[Point]) -> f64 {
    let mut a = 0.0;
    for i in 0..pts.len() {
        let (p, q) = (pts[i], pts[(i + 1) % pts.len()]);
        a += p.x * q.y - q.x * p.y;
    }
    a
}

/// Where segments `a0 a1` and `b0 b1` cross, strictly inside both.
fn crossing(a0: Point, a1: Point, b0: Point, b1: Point) -> Option<Point> {
    let (r, s) = (a1 - a0, b1 - b0);
    let den = r.cross(s);
    if den == 0.0 {
        return None;
    }
    let t = (b0 - a0).cross(s) / den;
    let u = (b0 - a0).cross(r) / den;
    (t > 0.0 && t < 1.0 && u > 0.0 && u < 1.0).then(|| a0 + r * t)
}

/// One step of a contour, from the point the step before ended at.
#[derive(Clone, Copy, Debug)]
enum El {
    Line(Point),
    Cubic(Point, Point, Point),
}

impl El {
    fn end(self) -> Point {
        match self {
            El::Line(p) | El::Cubic(_, _, p) => p,
        }
    }
}

/// The points of a contour from `start` through `els`, control points too (whose polygon has
/// the contour's orientation, for the arcs of at most a quarter turn made here).
fn hull(start: Point, els: &[El], out: &mut Vec<Point>) {
    out.clear();
    out.push(start);
    for e in els {
        match *e {
            El::Line(p) => out.push(p),
            El::Cubic(a, b, p) => out.extend([a, b, p]),
        }
    }
}

/// `els` from `start` traversed backwards: the steps from their end back to `start`.
fn reversed(start: Point, els: &[El]) -> Vec<El> {
    let mut out = Vec::with_capacity(els.len());
    for i in (0..els.len()).rev() {
        let to = if i == 0 { start } else { els[i - 1].end() };
        out.push(match els[i] {
            El::Line(_) => El::Line(to),
            El::Cubic(a, b, _) => El::Cubic(b, a, to),
        });
    }
    out
}

/// The ribbon being built: the contour of the pieces merged so far, which all turn one way.
///
/// Pieces sharing an edge add up: a quadrilateral's end edge `a → b` is the next one's start
/// edge `b → a` reversed, and a join or cap meets the ribbon along a normal segment through
/// its pivot `p`, so the sum of their boundaries is one contour (the left points forward, a
/// cap, the right points backward, a cap) whose winding number is the sum of theirs: 1 or
/// more on their union, 0 elsewhere, when they all turn the same way.
#[derive(Default)]
struct Ribbon {
    /// The left side (`p + n·h`) from its start, forward.
    a0: Point,
    left: Vec<El>,
    /// The right side (`p − n·h`) from its start, forward (traversed backward).
    b0: Point,
    right: Vec<El>,
    /// The end cap, from the last left point to the last right point.
    end_cap: Vec<El>,
    /// The start cap, from the first right point to the first left point.
    start_cap: Vec<El>,
    /// The orientation every piece shares (the sign of its shoelace area), 0 when empty.
    sign: f64,
}

impl Ribbon {
    fn ends(&self) -> Option<(Point, Point)> {
        (self.sign != 0.0).then(|| {
            (
                self.left.last().map_or(self.a0, |e| e.end()),
                self.right.last().map_or(self.b0, |e| e.end()),
            )
        })
    }
}

/// The outline being built.
struct Outline<'a> {
    b: PathBuilder,
    stroke: &'a Stroke,
    /// Half the width.
    h: f64,
    tol: f64,
    /// Lengths under this are points.
    eps: f64,
    pieces: usize,
    /// The device image's corners in path units, when known.
    image: Option<[Point; 4]>,
    ribbon: Ribbon,
    /// The start cap of the subpath, until its first quadrilateral takes it: the end point
    /// and the direction out of the path there.
    pending_cap: Option<(Point, Vec2)>,
    /// The run of quadrilaterals with crossing normals being built.
    tight: Tight,
    /// The sweep round a point being built, if any.
    pivot: Option<Pivot>,
    /// Scratch for orientations.
    pts: Vec<Point>,
    /// The largest turn of a piece whose offsets stay within `tol` of its quadrilateral's
    /// edges: `2 acos(1 − tol / 2h)`.
    turn_limit: f64,
}

/// The stroke outline of `path` with half-width `h`, within `tol` (path units).
pub(super) fn outline(
    path: &Path,
    stroke: &Stroke,
    h: f64,
    tol: f64,
    image: Option<[Point; 4]>,
) -> Result<Path, StrokeError> {
    let mut o = Outline {
        b: PathBuilder::new(),
        stroke,
        h,
        tol,
        eps: tol * 1e-3,
        pieces: 0,
        image,
        ribbon: Ribbon::default(),
        tight: Tight::default(),
        pivot: None,
        pending_cap: None,
        pts: Vec::new(),
        turn_limit: {
            let x = 1.0 - 0.5 * tol / h;
            if x <= -1.0 {
                f64::INFINITY
            } else {
                2.0 * x.acos()
            }
        },
    };
    let mut segs: Vec<Seg> = Vec::new();
    let (mut start, mut cur) = (Point::ZERO, Point::ZERO);
    let mut started = false;
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => {
                if started {
                    o.subpath(&segs, start, false)?;
                }
                segs.clear();
                (start, cur, started) = (p, p, true);
            }
            PathEl::LineTo(p) => {
                segs.push(Seg::Line(cur, p));
                cur = p;
            }
            PathEl::QuadTo(a, p) => {
                let q = crate::curve::QuadBez::new(cur, a, p);
                segs.push(Seg::Cubic(q.to_cubic()));
                cur = p;
            }
            PathEl::CubicTo(a, c, p) => {
                segs.push(Seg::Cubic(CubicBez::new(cur, a, c, p)));
                cur = p;
            }
            PathEl::Close => {
                if cur != start {
                    segs.push(Seg::Line(cur, start));
                }
                if segs.is_empty() {
                    // `M p Z`: a zero-length subpath, drawn as a dot by the caps.
                    segs.push(Seg::Line(start, start));
                }
                o.subpath(&segs, start, true)?;
                segs.clear();
                cur = start;
                started = false;
            }
        }
    }
    if started {
        o.subpath(&segs, start, false)?;
    }
    Ok(o.b.finish()?)
}

impl Outline<'_> {
    fn count(&mut self, elements: usize) -> Result<(), StrokeError> {
        self.pieces += elements;
        if self.pieces > MAX_PIECES {
            return Err(StrokeError::TooComplex);
        }
        Ok(())
    }

    /// The orientation of the contour from `start` through `els`: the sign of its hull's
    /// shoelace area, 0 when it has none to speak of.
    fn sign_of(&mut self, start: Point, els: &[El]) -> f64 {
        let mut pts = core::mem::take(&mut self.pts);
        hull(start, els, &mut pts);
        let a = area2(&pts);
        self.pts = pts;
        if a.abs() <= self.eps * self.eps {
            0.0
        } else {
            a.signum()
        }
    }

    /// Emit a closed contour on its own from `start` through `els` (`sign` its orientation),
    /// turned counter-clockwise, its elements counted.
    fn contour(&mut self, start: Point, els: &[El], sign: f64) -> Result<(), StrokeError> {
        if sign == 0.0 || els.is_empty() {
            return Ok(());
        }
        self.count(els.len() + 2)?;
        self.emit(start, els, sign);
        Ok(())
    }

    /// Emit a closed contour whose elements were counted as they came (a ribbon's).
    fn emit(&mut self, start: Point, els: &[El], sign: f64) {
        if sign == 0.0 || els.is_empty() {
            return;
        }
        let rev;
        let (start, els) = if sign < 0.0 {
            rev = reversed(start, els);
            (els[els.len() - 1].end(), &rev[..])
        } else {
            (start, els)
        };
        self.b.move_to(start.x, start.y);
        for e in els {
            match *e {
                El::Line(p) => self.b.line_to(p.x, p.y),
                El::Cubic(a, c, p) => self.b.cubic_to(a.x, a.y, c.x, c.y, p.x, p.y),
            };
        }
        self.b.close();
    }

    /// Emit a piece on its own, turned counter-clockwise.
    fn piece(&mut self, start: Point, els: &[El]) -> Result<(), StrokeError> {
        let sign = self.sign_of(start, els);
        self.contour(start, els, sign)
    }

    /// Emit a closed polygon on its own.
    fn polygon(&mut self, pts: &[Point]) -> Result<(), StrokeError> {
        let els: Vec<El> = pts[1..].iter().map(|&p| El::Line(p)).collect();
        self.piece(pts[0], &els)
    }

    /// The arc of radius `h` about `c` from direction `u` (a unit vector) through `sweep`
    /// (radians, either sign, at most 2π in size), as cubics within `tol / 4` of the circle.
    fn arc(&self, c: Point, u: Vec2, sweep: f64) -> Vec<El> {
        // The standard cubic arc is off the circle by 2.7·10⁻⁴ of the radius over a quarter
        // turn, and by the sixth power of the angle below that.
        let r = self.h;
        let quarter = core::f64::consts::FRAC_PI_2;
        let most = quarter * ((0.25 * self.tol) / (2.7e-4 * r)).powf(1.0 / 6.0).min(1.0);
        let n = (sweep.abs() / most).ceil().clamp(1.0, 4096.0) as usize;
        let step = sweep / n as f64;
        let k = 4.0 / 3.0 * (step / 4.0).tan() * r;
        let a0 = u.y.atan2(u.x);
        let at = |a: f64| {
            let (s, cs) = a.sin_cos();
            (c + Vec2::new(cs, s) * r, Vec2::new(-s, cs))
        };
        (0..n)
            .map(|i| {
                let (p, t) = at(a0 + step * i as f64);
                let (q, tq) = at(a0 + step * (i + 1) as f64);
                El::Cubic(p + t * k, q - tq * k, q)
            })
            .collect()
    }

    /// Emit the sector of radius `h` about `c` from direction `u` through `sweep`, on its own.
    fn sector(&mut self, c: Point, u: Vec2, sweep: f64) -> Result<(), StrokeError> {
        if sweep.abs() * self.h <= self.eps {
            return Ok(());
        }
        let mut els = vec![El::Line(c + u * self.h)];
        els.extend(self.arc(c, u, sweep));
        let sign = sweep.signum();
        self.contour(c, &els, sign)
    }

    /// End the ribbon being built and emit the start cap still waiting for one.
    fn flush(&mut self) -> Result<(), StrokeError> {
        self.flush_ribbon()?;
        if let Some((p, e)) = self.pending_cap.take() {
            let els = self.cap_els(p, e);
            self.piece(p + normal(e) * self.h, &els)?;
        }
        Ok(())
    }

    /// End the ribbon being built: emit it (two rings when it closed on itself); and the run
    /// of quadrilaterals with crossing normals or the sweep round a point, if one is being
    /// built instead.
    fn flush_ribbon(&mut self) -> Result<(), StrokeError> {
        self.flush_tight()?;
        self.flush_pivot()?;
        let r = core::mem::take(&mut self.ribbon);
        let Some((a1, b1)) = r.ends() else {
            return Ok(());
        };
        if r.end_cap.is_empty() && a1 == r.a0 && b1 == r.b0 {
            // A closed subpath in one ribbon: its outer and inner rings, the seam between them
            // (the first normal segment, crossed both ways) left out.
            self.emit(r.a0, &r.left, r.sign);
            let back = reversed(r.b0, &r.right);
            self.emit(b1, &back, r.sign);
            return Ok(());
        }
        // Left forward, the end cap (or the normal segment across), right backward, the start
        // cap (or the segment across, which closes the contour).
        let mut els = r.left;
        if r.end_cap.is_empty() {
            els.push(El::Line(b1));
        } else {
            els.extend(r.end_cap);
        }
        els.extend(reversed(r.b0, &r.right));
        els.extend(r.start_cap);
        self.emit(r.a0, &els, r.sign);
        Ok(())
    }

    /// The quadrilateral between the normal segments at `p0` (direction `d0`) and `p1`
    /// (direction `d1`): merged into the ribbon when it goes on from its end and turns its
    /// way; its two triangles on their own when the normals cross.
    fn quad(&mut self, p0: Point, d0: Vec2, p1: Point, d1: Vec2) -> Result<(), StrokeError> {
        if self.pivot_takes(p0, p1, d0, d1) {
            return Ok(());
        }
        let (n0, n1) = (normal(d0) * self.h, normal(d1) * self.h);
        let (a0, b0, a1, b1) = (p0 + n0, p0 - n0, p1 + n1, p1 - n1);
        if let Some(x) = crossing(a0, b0, a1, b1) {
            // The normals cross: the sweep is two triangles meeting at the crossing, added to
            // the run of such triangles.
            return self.tight_quad(a0, b0, a1, b1, x);
        }
        if let Some(y) = crossing(a0, a1, b0, b1) {
            self.flush()?;
            self.polygon(&[a0, y, b0])?;
            return self.polygon(&[y, a1, b1]);
        }
        let sign = self.sign_of(a0, &[El::Line(a1), El::Line(b1), El::Line(b0)]);
        if sign == 0.0 {
            return Ok(());
        }
        if self.ribbon.ends() != Some((a0, b0)) || self.ribbon.sign != sign {
            self.flush_ribbon()?;
            self.ribbon = Ribbon {
                a0,
                b0,
                sign,
                ..Ribbon::default()
            };
            let mut start_cap = None;
            if let Some((p, e)) = self.pending_cap.take() {
                // The subpath's start cap, from the right start point to the left one.
                let els = self.cap_els(p, e);
                if self.sign_of(b0, &els) == sign || self.stroke.line_cap == LineCap::Butt {
                    self.count(els.len())?;
                    start_cap = Some(els);
                } else {
                    self.piece(b0, &els)?;
                }
            }
            // Without a cap, the segment across from the right start to the left one.
            self.ribbon.start_cap = start_cap.unwrap_or_else(|| vec![El::Line(a0)]);
        }
        self.ribbon.left.push(El::Line(a1));
        self.ribbon.right.push(El::Line(b1));
        // Counted as they come, not at the end: a ribbon may be long.
        self.count(2)
    }

    /// A quadrilateral whose normal segments `a0 b0` and `a1 b1` cross at `x`: its outer
    /// triangle `a0 a1 x` and inner one `x b1 b0` added to the run being built, when they go
    /// on from its end and wind as its triangles do; else the run is emitted and a new one
    /// begun.
    fn tight_quad(
        &mut self,
        a0: Point,
        b0: Point,
        a1: Point,
        b1: Point,
        x: Point,
    ) -> Result<(), StrokeError> {
        let outer = self.sign_of(a0, &[El::Line(a1), El::Line(x)]);
        let inner = self.sign_of(x, &[El::Line(b1), El::Line(b0)]);
        if outer == 0.0 || inner == 0.0 {
            // A sliver: on its own (a triangle of no area is left out).
            self.flush()?;
            self.polygon(&[a0, a1, x])?;
            return self.polygon(&[x, b1, b0]);
        }
        let t = &self.tight;
        let goes_on = t.outer.last() == Some(&a0)
            && t.inner.last() == Some(&b0)
            && (t.outer_sign, t.inner_sign) == (outer, inner);
        if !goes_on {
            self.flush()?;
            self.tight = Tight {
                outer: vec![a0],
                inner: vec![b0],
                evolute: Vec::new(),
                outer_sign: outer,
                inner_sign: inner,
            };
        }
        self.tight.outer.push(a1);
        self.tight.inner.push(b1);
        self.tight.evolute.push(x);
        self.count(3)
    }

    /// Emit the run of quadrilaterals with crossing normals being built, as two polygons.
    ///
    /// The run's outer triangles `aᵢ aᵢ₊₁ xᵢ` (`xᵢ` where normals `i` and `i + 1` cross) all
    /// wind one way, and consecutive ones meet along normal `i + 1`, on which `xᵢ` and `xᵢ₊₁`
    /// both lie: as 1-chains, their edges `aᵢ₊₁ → xᵢ` and `xᵢ₊₁ → aᵢ₊₁` add up to `xᵢ₊₁ → xᵢ`.
    /// So the sum of their boundaries is the one polygon `a₀ … aₙ xₙ₋₁ … x₀`, whose winding
    /// number is the sum of theirs at every point, and whose non-zero fill is their union;
    /// likewise the inner triangles `xᵢ bᵢ₊₁ bᵢ` sum to `x₀ … xₙ₋₁ bₙ … b₀`. The chain of
    /// crossings (the evolute of the offset, a point for a circular arc) is then simplified
    /// within a tenth of the tolerance, which moves the region by no more: instead of
    /// hundreds of triangles meeting in one pixel, a tight arc is two polygons with a few
    /// edges there.
    fn flush_tight(&mut self) -> Result<(), StrokeError> {
        let t = core::mem::take(&mut self.tight);
        if t.evolute.is_empty() {
            return Ok(());
        }
        let mut evolute = Vec::with_capacity(t.evolute.len());
        simplify(&t.evolute, 0.1 * self.tol, &mut evolute);
        // The outer polygon: the outer chain forward, the crossings backward.
        let mut els: Vec<El> = t.outer[1..].iter().map(|&p| El::Line(p)).collect();
        els.extend(evolute.iter().rev().map(|&p| El::Line(p)));
        self.emit(t.outer[0], &els, t.outer_sign);
        // The inner polygon: the crossings forward, the inner chain backward.
        els.clear();
        els.extend(evolute[1..].iter().map(|&p| El::Line(p)));
        els.extend(t.inner.iter().rev().map(|&p| El::Line(p)));
        self.emit(evolute[0], &els, t.inner_sign);
        Ok(())
    }

    /// A cap's steps at end point `p` facing `e` (a unit vector out of the path): from
    /// `p + n·h` round the outside to `p − n·h` (`n` the normal of `e`), or straight across
    /// for a butt cap.
    fn cap_els(&self, p: Point, e: Vec2) -> Vec<El> {
        let n = normal(e) * self.h;
        match self.stroke.line_cap {
            LineCap::Butt => vec![El::Line(p - n)],
            LineCap::Square => {
                let f = e * self.h;
                vec![El::Line(p + n + f), El::Line(p - n + f), El::Line(p - n)]
            }
            LineCap::Round => self.arc(p, normal(e), -core::f64::consts::PI),
        }
    }

    /// The join the stroke asks for at corner `p`, coming in along `d0` and leaving along
    /// `d1` (unit vectors): merged into the ribbon when it turns its way; false when the turn
    /// is too small to draw one.
    fn join(&mut self, p: Point, d0: Vec2, d1: Vec2) -> Result<bool, StrokeError> {
        let (cross, dot) = (d0.cross(d1), d0.dot(d1));
        if cross.abs() * self.h <= self.eps && dot > 0.0 {
            return Ok(false);
        }
        let h = self.h;
        // The outer side: away from the turn (either side when the path turns right round).
        let s = if cross > 0.0 { -1.0 } else { 1.0 };
        let (u0, u1) = (normal(d0) * s, normal(d1) * s);
        let (o0, o1) = (p + u0 * h, p + u1 * h);
        let m = (u0 + u1).normalize().unwrap_or(d0);
        let cos_half = ((1.0 + dot) * 0.5).max(0.0).sqrt();
        // From the outer point of the segment in to that of the segment out.
        let els = match self.stroke.line_join {
            LineJoin::Bevel => vec![El::Line(o1)],
            LineJoin::Round => self.arc(p, u0, 2.0 * u0.cross(m).atan2(u0.dot(m))),
            LineJoin::Miter | LineJoin::MiterClip => {
                let limit = self.stroke.miter_limit;
                if cos_half * limit >= 1.0 {
                    vec![El::Line(p + m * (h / cos_half)), El::Line(o1)]
                } else if self.stroke.line_join == LineJoin::Miter {
                    vec![El::Line(o1)]
                } else {
                    // Cut across the bisector at `limit · h` from the corner.
                    let reach = limit * h;
                    let c0 = o0 + d0 * ((reach - (o0 - p).dot(m)) / d0.dot(m).max(1e-300));
                    let c1 = o1 - d1 * ((reach - (o1 - p).dot(m)) / (-d1).dot(m).max(1e-300));
                    vec![El::Line(c0), El::Line(c1), El::Line(o1)]
                }
            }
        };
        // The join as a piece: from the pivot out to `o0`, round to `o1`, back to the pivot.
        let mut piece = vec![El::Line(o0)];
        piece.extend(els.iter().copied());
        let sign = self.sign_of(p, &piece);
        let (ia, ib) = (p + normal(d0) * h, p - normal(d0) * h);
        let (oa, ob) = (p + normal(d1) * h, p - normal(d1) * h);
        // On the left side the join runs forward; on the right, backward (the right side is
        // traversed from its end), which turns it the other way.
        let side_sign = if s > 0.0 { sign } else { -sign };
        if sign != 0.0 && self.ribbon.ends() == Some((ia, ib)) && self.ribbon.sign == side_sign {
            self.count(els.len() + 2)?;
            if s > 0.0 {
                self.ribbon.left.extend(els);
                self.ribbon.right.extend([El::Line(p), El::Line(ob)]);
            } else {
                self.ribbon.right.extend(els);
                self.ribbon.left.extend([El::Line(p), El::Line(oa)]);
            }
            return Ok(true);
        }
        self.flush()?;
        self.contour(p, &piece, sign)?;
        Ok(true)
    }

    /// Where the direction jumps inside a curve: the normals sweep round `p` on both sides;
    /// false when the jump is too small to draw.
    fn sweep(&mut self, p: Point, d0: Vec2, d1: Vec2) -> Result<bool, StrokeError> {
        let (cross, dot) = (d0.cross(d1), d0.dot(d1));
        if cross.abs() * self.h <= self.eps && dot > 0.0 {
            return Ok(false);
        }
        if !self.pivot_takes(p, p, d0, d1) {
            self.flush()?;
            let mut pivot = Pivot {
                p,
                n0: normal(d0),
                dir: d0,
                turned: 0.0,
                lo: 0.0,
                hi: 0.0,
            };
            pivot.turn(d1);
            self.pivot = Some(pivot);
        }
        Ok(true)
    }

    /// Whether the sweep round a point being built takes the piece from `p0` (direction `d0`)
    /// to `p1` (direction `d1`): when both ends lie within a tenth of the tolerance of its
    /// point. Near a cusp the direction turns round within a tiny stretch of the curve, in
    /// many sweeps and pieces; their normal segments lie within that distance of those at
    /// the one point with the same directions, which the sweep's sectors hold.
    fn pivot_takes(&mut self, p0: Point, p1: Point, d0: Vec2, d1: Vec2) -> bool {
        let near = 0.1 * self.tol;
        match &mut self.pivot {
            Some(pv) if pv.p.distance(p0) <= near && pv.p.distance(p1) <= near => {
                pv.turn(d0);
                pv.turn(d1);
                true
            }
            _ => false,
        }
    }

    /// Emit the sweep round a point being built: the sectors of radius `h` on both sides of
    /// the point through the angles its normals reached, a disc when those span half a turn.
    fn flush_pivot(&mut self) -> Result<(), StrokeError> {
        let Some(pv) = self.pivot.take() else {
            return Ok(());
        };
        let range = pv.hi - pv.lo;
        let u = crate::geom::Affine::rotate(pv.lo).apply_vec(pv.n0);
        if range >= core::f64::consts::PI {
            return self.sector(pv.p, u, core::f64::consts::TAU);
        }
        self.sector(pv.p, u, range)?;
        self.sector(pv.p, -u, range)
    }

    /// The end cap at `p`, facing `e` (a unit vector out of the path): merged into the
    /// ribbon when it turns its way.
    fn cap(&mut self, p: Point, e: Vec2) -> Result<(), StrokeError> {
        let n = normal(e) * self.h;
        let els = self.cap_els(p, e);
        if self.stroke.line_cap != LineCap::Butt {
            let sign = self.sign_of(p + n, &els);
            if self.ribbon.ends() == Some((p + n, p - n)) && self.ribbon.sign == sign {
                self.count(els.len())?;
                self.ribbon.end_cap = els;
            } else {
                self.flush()?;
                self.contour(p + n, &els, sign)?;
            }
        }
        self.flush()
    }

    /// A subpath of zero length at `p`: a disc or a square (along the x axis) of side `2h`,
    /// or nothing.
    fn dot(&mut self, p: Point) -> Result<(), StrokeError> {
        match self.stroke.line_cap {
            LineCap::Butt => Ok(()),
            LineCap::Round => self.sector(p, Vec2::new(1.0, 0.0), core::f64::consts::TAU),
            LineCap::Square => {
                let h = self.h;
                self.polygon(&[
                    Point::new(p.x - h, p.y - h),
                    Point::new(p.x + h, p.y - h),
                    Point::new(p.x + h, p.y + h),
                    Point::new(p.x - h, p.y + h),
                ])
            }
        }
    }

    /// The direction out of a piece's start: its first control point away from the start.
    fn start_dir(&self, pts: &[Point]) -> Option<Vec2> {
        pts[1..]
            .iter()
            .map(|&q| q - pts[0])
            .find(|v| v.length_squared() > self.eps * self.eps)
            .and_then(Vec2::normalize)
    }

    /// The direction into a piece's end.
    fn end_dir(&self, pts: &[Point]) -> Option<Vec2> {
        let last = pts[pts.len() - 1];
        pts[..pts.len() - 1]
            .iter()
            .rev()
            .map(|&q| last - q)
            .find(|v| v.length_squared() > self.eps * self.eps)
            .and_then(Vec2::normalize)
    }

    /// One subpath: its segments (of a closed subpath, ending at `start`).
    fn subpath(&mut self, segs: &[Seg], start: Point, closed: bool) -> Result<(), StrokeError> {
        // Directions in and out of each segment that has length.
        let dirs: Vec<(Seg, Vec2, Vec2)> = segs
            .iter()
            .filter_map(|s| {
                let pts: Vec<Point> = match *s {
                    Seg::Line(a, b) => vec![a, b],
                    Seg::Cubic(c) => vec![c.p0, c.p1, c.p2, c.p3],
                };
                Some((*s, self.start_dir(&pts)?, self.end_dir(&pts)?))
            })
            .collect();
        if dirs.is_empty() {
            // Zero length: a dot, when the subpath has a segment at all.
            return if segs.is_empty() {
                Ok(())
            } else {
                self.dot(start)
            };
        }
        let (first, d_first, _) = dirs[0];
        let (last, _, d_last) = dirs[dirs.len() - 1];
        if !closed {
            // Taken by the first ribbon, whose start it closes.
            self.pending_cap = Some((ends(first).0, -d_first));
        }
        let mut cur: Option<Vec2> = None;
        for &(s, d0, d1) in &dirs {
            let (p0, _) = ends(s);
            // Where no join is drawn the stroke goes on along the direction it reached (the
            // same, within `eps / h`), so the ribbon goes on too.
            let mut d = d0;
            if let Some(l) = cur {
                if !self.join(p0, l, d0)? {
                    d = l;
                }
            }
            match s {
                Seg::Line(a, b) => self.quad(a, d, b, d1)?,
                Seg::Cubic(c) => self.cubic(c, 0, &mut d)?,
            }
            cur = Some(d1);
        }
        if closed {
            self.join(ends(first).0, d_last, d_first)?;
            self.flush()
        } else {
            self.cap(ends(last).1, d_last)
        }
    }

    /// Whether the offsets of `c` may be left rough: the outer edges of its quadrilateral
    /// lie beyond every corner of the device image.
    fn beyond_image(&self, c: &CubicBez) -> bool {
        let Some(corners) = self.image else {
            return false;
        };
        let size = c.p0.distance(c.p1) + c.p1.distance(c.p2) + c.p2.distance(c.p3);
        let far = corners.iter().map(|q| q.distance(c.p0)).fold(0.0, f64::max);
        self.h * (MAX_TURN * 0.5).cos() > far + size + self.tol
    }

    /// Whether the piece's control points lie more than `h` beyond one edge of the device
    /// image (whose corners are known in path units), so that its normal segments do too.
    fn outside_image(&self, c: &CubicBez) -> bool {
        let Some(q) = self.image else {
            return false;
        };
        // The image's orientation in path units: its edges' outer sides.
        let turn = (q[1] - q[0]).cross(q[2] - q[1]);
        if turn == 0.0 || !turn.is_finite() {
            return false;
        }
        (0..4).any(|i| {
            let (a, b) = (q[i], q[(i + 1) % 4]);
            let e = b - a;
            let len = e.length();
            if len == 0.0 || !len.is_finite() {
                return false;
            }
            // Positive outside: on the side away from the image's turn.
            let out = |p: Point| -e.cross(p - a) * turn.signum() / len;
            [c.p0, c.p1, c.p2, c.p3]
                .iter()
                .all(|&p| out(p) > self.h + self.tol)
        })
    }

    /// A cubic's pieces, halved until flat enough; `cur` is the direction the stroke has
    /// reached.
    fn cubic(&mut self, c: CubicBez, depth: u32, cur: &mut Vec2) -> Result<(), StrokeError> {
        // The control polygon's length in the L¹ norm, at least its Euclidean length.
        let l1 = |v: Vec2| v.x.abs() + v.y.abs();
        let size = l1(c.p1 - c.p0) + l1(c.p2 - c.p1) + l1(c.p3 - c.p2);
        let pts = [c.p0, c.p1, c.p2, c.p3];
        let legs = [c.p1 - c.p0, c.p2 - c.p1, c.p3 - c.p2];
        let eps2 = self.eps * self.eps;
        if size <= self.eps || legs.iter().all(|v| v.length_squared() <= eps2) {
            // Too small to cut or to measure the turn of (under 3 `eps` long): a point where
            // the direction turns as its control polygon's legs do, the ribbon carried across
            // it. Leg by leg, each the short way, the sweep follows a loop of any turn.
            if size > self.eps {
                self.quad(c.p0, *cur, c.p3, *cur)?;
            }
            for v in legs {
                if let Some(d) = v.normalize() {
                    self.sweep(c.p3, *cur, d)?;
                    *cur = d;
                }
            }
            return Ok(());
        }
        if depth < MAX_DEPTH && !self.flat_enough(&c) {
            let (l, r) = c.split(0.5);
            self.cubic(l, depth + 1, cur)?;
            return self.cubic(r, depth + 1, cur);
        }
        let (Some(d0), Some(d1)) = (self.start_dir(&pts), self.end_dir(&pts)) else {
            // A point: nothing to sweep along.
            return Ok(());
        };
        let d0 = if self.sweep(c.p0, *cur, d0)? {
            d0
        } else {
            *cur
        };
        self.quad(c.p0, d0, c.p3, d1)?;
        *cur = d1;
        Ok(())
    }

    /// Whether a piece is within `tol / 2` of its chord and turns little enough for its
    /// offsets to be within `tol` of the quadrilateral's edges: by an angle `θ` with `h · (1 −
    /// cos θ/2) ≤ tol / 2`. The directions along a piece lie in the cone of its control
    /// polygon's legs, which turn by at most the sum of the tangents of the angles between
    /// them (each under a right angle).
    fn flat_enough(&self, c: &CubicBez) -> bool {
        if self.outside_image(c) {
            // Every point of its quadrilateral lies beyond one edge of the image, in a half-plane
            // no pixel is in: however coarse, the pieces' union there changes no pixel's winding.
            return true;
        }
        let chord = c.p3 - c.p0;
        let len2 = chord.length_squared();
        let (half, eps2) = (0.5 * self.tol, self.eps * self.eps);
        if len2 > eps2 {
            let m = (c.p1 - c.p0)
                .cross(chord)
                .abs()
                .max((c.p2 - c.p0).cross(chord).abs());
            if m * m > half * half * len2 {
                return false;
            }
        } else if (c.p1 - c.p0)
            .length_squared()
            .max((c.p2 - c.p0).length_squared())
            > half * half
        {
            return false;
        }
        let legs = [c.p1 - c.p0, c.p2 - c.p1, c.p3 - c.p2];
        let mut turn = 0.0;
        let mut prev: Option<Vec2> = None;
        for v in legs {
            // A leg of no length has no direction; a short one has, and may turn a loop.
            if v.length_squared() == 0.0 {
                continue;
            }
            if let Some(p) = prev {
                let d = p.dot(v);
                if d <= 0.0 {
                    return false;
                }
                turn += p.cross(v).abs() / d;
            }
            prev = Some(v);
        }
        if turn > MAX_TURN {
            return false;
        }
        turn <= self.turn_limit || self.beyond_image(c)
    }
}

/// The normals sweeping round a point, as [`Outline::flush_pivot`] emits them.
struct Pivot {
    /// The point.
    p: Point,
    /// The normal at the start of the sweep.
    n0: Vec2,
    /// The direction reached.
    dir: Vec2,
    /// The angle turned from the start (radians, either sign), and the least and greatest it
    /// has been: the normals have had every direction between.
    turned: f64,
    lo: f64,
    hi: f64,
}

impl Pivot {
    /// Turn from the direction reached to `d` (a unit vector), the short way.
    fn turn(&mut self, d: Vec2) {
        self.turned += self.dir.cross(d).atan2(self.dir.dot(d));
        self.lo = self.lo.min(self.turned);
        self.hi = self.hi.max(self.turned);
        self.dir = d;
    }
}

/// A run of quadrilaterals whose normal segments cross, as [`Outline::flush_tight`] sums
/// them.
#[derive(Default)]
struct Tight {
    /// The outer ends of the normal segments, `a₀ … aₙ`.
    outer: Vec<Point>,
    /// The inner ends, `b₀ … bₙ`.
    inner: Vec<Point>,
    /// Where consecutive normal segments cross, `x₀ … xₙ₋₁`.
    evolute: Vec<Point>,
    /// The orientation of every outer triangle `aᵢ aᵢ₊₁ xᵢ`.
    outer_sign: f64,
    /// The orientation of every inner triangle `xᵢ bᵢ₊₁ bᵢ`.
    inner_sign: f64,
}

/// `pts` simplified within `tol` (Douglas and Peucker): its first and last points and those
/// that lie farther than `tol` from the chord of the stretch they stand in, into `out`. Every
/// point left out lies within `tol` of the simplified polyline, and so the polyline within
/// `tol` of the points.
fn simplify(pts: &[Point], tol: f64, out: &mut Vec<Point>) {
    out.clear();
    let n = pts.len();
    out.push(pts[0]);
    if n == 1 {
        return;
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0usize, n - 1)];
    while let Some((i, j)) = stack.pop() {
        if j <= i + 1 {
            continue;
        }
        let (a, b) = (pts[i], pts[j]);
        let d = b - a;
        let len2 = d.length_squared();
        // The distance from the chord (the segment, not its line).
        let far = |p: Point| {
            let t = if len2 > 0.0 {
                ((p - a).dot(d) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            p.distance(a + d * t)
        };
        let (mut worst, mut at) = (0.0, i);
        for (k, &p) in pts.iter().enumerate().take(j).skip(i + 1) {
            let e = far(p);
            if e > worst {
                (worst, at) = (e, k);
            }
        }
        if worst > tol {
            keep[at] = true;
            stack.extend([(i, at), (at, j)]);
        }
    }
    out.extend(
        pts[1..]
            .iter()
            .zip(&keep[1..])
            .filter(|(_, &k)| k)
            .map(|(&p, _)| p),
    );
}

/// A segment's end points.
fn ends(s: Seg) -> (Point, Point) {
    match s {
        Seg::Line(a, b) => (a, b),
        Seg::Cubic(c) => (c.p0, c.p3),
    }
}
