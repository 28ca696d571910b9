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

/// The most pieces (ribbon quadrilaterals, triangles, joins and caps) one outline holds.
pub const MAX_PIECES: usize = 1 << 22;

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
    /// The ribbon being built: its left and right edges' points, and its orientation.
    left: Vec<Point>,
    right: Vec<Point>,
    sign: f64,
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
        left: Vec::new(),
        right: Vec::new(),
        sign: 0.0,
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
    fn count(&mut self) -> Result<(), StrokeError> {
        self.pieces += 1;
        if self.pieces > MAX_PIECES {
            return Err(StrokeError::TooComplex);
        }
        Ok(())
    }

    /// Emit a closed polygon, turned counter-clockwise.
    fn polygon(&mut self, pts: &[Point]) -> Result<(), StrokeError> {
        let a = area2(pts);
        if a.abs() <= self.eps * self.eps || pts.len() < 3 {
            return Ok(());
        }
        self.count()?;
        let n = pts.len();
        for i in 0..n {
            let p = if a > 0.0 { pts[i] } else { pts[n - 1 - i] };
            if i == 0 {
                self.b.move_to(p.x, p.y);
            } else {
                self.b.line_to(p.x, p.y);
            }
        }
        self.b.close();
        Ok(())
    }

    /// Emit the sector of the circle of radius `h` about `c` from direction `u` (a unit
    /// vector) through the angle `sweep` (radians, either sign, at most 2π in size), turned
    /// counter-clockwise.
    fn sector(&mut self, c: Point, u: Vec2, sweep: f64) -> Result<(), StrokeError> {
        if sweep.abs() * self.h <= self.eps {
            return Ok(());
        }
        self.count()?;
        let (u, sweep) = if sweep < 0.0 {
            let (s, k) = sweep.sin_cos();
            (Vec2::new(u.x * k - u.y * s, u.x * s + u.y * k), -sweep)
        } else {
            (u, sweep)
        };
        // The standard cubic arc is off the circle by 2.7·10⁻⁴ of the radius over a quarter
        // turn, and by the sixth power of the angle below that.
        let r = self.h;
        let quarter = core::f64::consts::FRAC_PI_2;
        let most = quarter * ((0.25 * self.tol) / (2.7e-4 * r)).powf(1.0 / 6.0).min(1.0);
        let n = (sweep / most).ceil().clamp(1.0, 4096.0) as usize;
        let step = sweep / n as f64;
        let k = 4.0 / 3.0 * (step / 4.0).tan() * r;
        let a0 = u.y.atan2(u.x);
        let at = |a: f64| {
            let (s, cs) = a.sin_cos();
            (c + Vec2::new(cs, s) * r, Vec2::new(-s, cs))
        };
        self.b.move_to(c.x, c.y);
        let (p0, _) = at(a0);
        self.b.line_to(p0.x, p0.y);
        for i in 0..n {
            let (p, t) = at(a0 + step * i as f64);
            let (q, tq) = at(a0 + step * (i + 1) as f64);
            let (c1, c2) = (p + t * k, q - tq * k);
            self.b.cubic_to(c1.x, c1.y, c2.x, c2.y, q.x, q.y);
        }
        self.b.close();
        Ok(())
    }

    /// End the ribbon being built.
    fn flush(&mut self) -> Result<(), StrokeError> {
        if self.left.len() >= 2 {
            let mut pts = core::mem::take(&mut self.left);
            pts.extend(self.right.iter().rev());
            self.polygon(&pts)?;
            self.left = pts;
        }
        self.left.clear();
        self.right.clear();
        Ok(())
    }

    /// The quadrilateral between the normal segments at `p0` (direction `d0`) and `p1`
    /// (direction `d1`).
    fn quad(&mut self, p0: Point, d0: Vec2, p1: Point, d1: Vec2) -> Result<(), StrokeError> {
        let (n0, n1) = (normal(d0) * self.h, normal(d1) * self.h);
        let (a0, b0, a1, b1) = (p0 + n0, p0 - n0, p1 + n1, p1 - n1);
        if let Some(x) = crossing(a0, b0, a1, b1) {
            // The normals cross: the sweep is two triangles meeting at the crossing.
            self.flush()?;
            self.polygon(&[a0, a1, x])?;
            return self.polygon(&[x, b1, b0]);
        }
        if let Some(y) = crossing(a0, a1, b0, b1) {
            self.flush()?;
            self.polygon(&[a0, y, b0])?;
            return self.polygon(&[y, a1, b1]);
        }
        let sign = area2(&[a0, a1, b1, b0]).signum();
        let follows = self.left.last() == Some(&a0) && self.right.last() == Some(&b0);
        if !(follows && sign == self.sign) {
            self.flush()?;
            self.left.push(a0);
            self.right.push(b0);
            self.sign = sign;
        }
        self.left.push(a1);
        self.right.push(b1);
        self.count()
    }

    /// The join the stroke asks for at corner `p`, coming in along `d0` and leaving along
    /// `d1` (unit vectors); false when the turn is too small to draw one.
    fn join(&mut self, p: Point, d0: Vec2, d1: Vec2) -> Result<bool, StrokeError> {
        let (cross, dot) = (d0.cross(d1), d0.dot(d1));
        if cross.abs() * self.h <= self.eps && dot > 0.0 {
            return Ok(false);
        }
        self.flush()?;
        let h = self.h;
        // The outer side: away from the turn (either side when the path turns right round).
        let s = if cross > 0.0 { -1.0 } else { 1.0 };
        let (u0, u1) = (normal(d0) * s, normal(d1) * s);
        let (o0, o1) = (p + u0 * h, p + u1 * h);
        let m = (u0 + u1).normalize().unwrap_or(d0);
        let cos_half = ((1.0 + dot) * 0.5).max(0.0).sqrt();
        match self.stroke.line_join {
            LineJoin::Bevel => self.polygon(&[p, o0, o1])?,
            LineJoin::Round => self.sector(p, u0, 2.0 * u0.cross(m).atan2(u0.dot(m)))?,
            LineJoin::Miter | LineJoin::MiterClip => {
                let limit = self.stroke.miter_limit;
                if cos_half * limit >= 1.0 {
                    let tip = p + m * (h / cos_half);
                    self.polygon(&[p, o0, tip, o1])?
                } else if self.stroke.line_join == LineJoin::Miter {
                    self.polygon(&[p, o0, o1])?
                } else {
                    // Cut across the bisector at `limit · h` from the corner.
                    let reach = limit * h;
                    let c0 = o0 + d0 * ((reach - (o0 - p).dot(m)) / d0.dot(m).max(1e-300));
                    let c1 = o1 - d1 * ((reach - (o1 - p).dot(m)) / (-d1).dot(m).max(1e-300));
                    self.polygon(&[p, o0, c0, c1, o1])?
                }
            }
        }
        Ok(true)
    }

    /// Where the direction jumps inside a curve: the normals sweep round `p` on both sides;
    /// false when the jump is too small to draw.
    fn sweep(&mut self, p: Point, d0: Vec2, d1: Vec2) -> Result<bool, StrokeError> {
        let (cross, dot) = (d0.cross(d1), d0.dot(d1));
        if cross.abs() * self.h <= self.eps && dot > 0.0 {
            return Ok(false);
        }
        self.flush()?;
        let turn = cross.atan2(dot);
        let n0 = normal(d0);
        self.sector(p, n0, turn)?;
        self.sector(p, -n0, turn)?;
        Ok(true)
    }

    /// The cap at an open end `p`, facing `e` (a unit vector pointing out of the path).
    fn cap(&mut self, p: Point, e: Vec2) -> Result<(), StrokeError> {
        self.flush()?;
        let n = normal(e) * self.h;
        match self.stroke.line_cap {
            LineCap::Butt => Ok(()),
            LineCap::Square => {
                let f = e * self.h;
                self.polygon(&[p + n, p + n + f, p - n + f, p - n])
            }
            LineCap::Round => self.sector(p, normal(e), -core::f64::consts::PI),
        }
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
            .find(|v| v.length() > self.eps)
            .and_then(Vec2::normalize)
    }

    /// The direction into a piece's end.
    fn end_dir(&self, pts: &[Point]) -> Option<Vec2> {
        let last = pts[pts.len() - 1];
        pts[..pts.len() - 1]
            .iter()
            .rev()
            .map(|&q| last - q)
            .find(|v| v.length() > self.eps)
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
        let (first, d_first, _) = dirs[0];
        let (last, _, d_last) = dirs[dirs.len() - 1];
        if closed {
            self.join(ends(first).0, d_last, d_first)?;
            self.flush()
        } else {
            self.cap(ends(first).0, -d_first)?;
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

    /// A cubic's pieces, halved until flat enough; `cur` is the direction the stroke has
    /// reached.
    fn cubic(&mut self, c: CubicBez, depth: u32, cur: &mut Vec2) -> Result<(), StrokeError> {
        let pts = [c.p0, c.p1, c.p2, c.p3];
        let size = c.p0.distance(c.p1) + c.p1.distance(c.p2) + c.p2.distance(c.p3);
        let (Some(d0), Some(d1)) = (self.start_dir(&pts), self.end_dir(&pts)) else {
            // A point: nothing to sweep along.
            return Ok(());
        };
        if size <= self.eps {
            // Too small to cut: the direction jumps here.
            self.sweep(c.p0, *cur, d1)?;
            *cur = d1;
            return Ok(());
        }
        if depth < MAX_DEPTH && !self.flat_enough(&c) {
            let (l, r) = c.split(0.5);
            self.cubic(l, depth + 1, cur)?;
            return self.cubic(r, depth + 1, cur);
        }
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
    /// offsets to be within `tol` of the quadrilateral's edges.
    fn flat_enough(&self, c: &CubicBez) -> bool {
        let chord = c.p3 - c.p0;
        let len = chord.length();
        let dist = if len > self.eps {
            ((c.p1 - c.p0).cross(chord).abs()).max((c.p2 - c.p0).cross(chord).abs()) / len
        } else {
            c.p0.distance(c.p1).max(c.p0.distance(c.p2))
        };
        if dist > 0.5 * self.tol {
            return false;
        }
        // The directions along the piece lie in the cone of its control polygon's legs.
        let legs = [c.p1 - c.p0, c.p2 - c.p1, c.p3 - c.p2];
        let mut turn = 0.0;
        let mut prev: Option<Vec2> = None;
        for v in legs {
            if v.length() <= self.eps {
                continue;
            }
            if let Some(p) = prev {
                turn += p.cross(v).atan2(p.dot(v)).abs();
            }
            prev = Some(v);
        }
        if turn > MAX_TURN {
            return false;
        }
        self.h * (1.0 - (0.5 * turn).cos()) <= 0.5 * self.tol || self.beyond_image(c)
    }
}

/// A segment's end points.
fn ends(s: Seg) -> (Point, Point) {
    match s {
        Seg::Line(a, b) => (a, b),
        Seg::Cubic(c) => (c.p0, c.p3),
    }
}
