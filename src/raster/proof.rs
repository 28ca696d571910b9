//! A proof, once per outline, that raw accumulation is exact for every flattening of it.
//!
//! Accumulated winding maps exactly to coverage wherever the winding numbers of the fill are `0`
//! and one other value `s = ±1`. [`winding_is_zero_or_one`] proves that for a whole outline of
//! Bézier pieces, for any polyline whose chords lie within each piece's convex hull (every
//! flattening does: chords join points of the curve):
//!
//! 1. each piece turns by less than a half turn (its control polygon's directions fit in an arc
//!    under 180°), so it is monotone along a direction and any such polyline of it is simple;
//! 2. the convex hulls of pieces that do not follow one another are disjoint, with a margin; two
//!    pieces that follow one another meet only at their shared end point, their hulls lying on
//!    the two sides of a line through it. So no two chords of different pieces cross, and the
//!    contours stay simple and disjoint at every tolerance;
//! 3. every contour `k` has a clear orientation `o_k` (the sign of its exact area), and the
//!    winding `P_k` of the other contours around its first point (on control polygons: the point
//!    is outside their hulls, so any flattening gives the same number) satisfies
//!    `{P_k, P_k + o_k} ⊆ {0, s}`. Inside a contour's boundary the winding is then `P_k + o_k`
//!    and outside it `P_k`, for every contour: the fill only ever has `0` and `s`.
//!
//! Only sums, products, comparisons and one division per direction are used, so the verdict is
//! the same on every platform. Hostile outlines fail the proof and take the checked path; an
//! outline of more than [`MAX_PIECES`] pieces is not tried (the pair test could be quadratic).

use super::dense::{grow_arc, sector};

/// A Bézier piece of an outline: 2 (line), 3 (quadratic) or 4 (cubic) control points.
#[derive(Clone, Copy, Debug)]
pub struct BezierPiece {
    /// Control points; the first `n` are used.
    pub pts: [(f64, f64); 4],
    /// How many control points.
    pub n: usize,
}

impl BezierPiece {
    /// The piece with control points `pts` (2 to 4 of them).
    pub fn new(pts: &[(f64, f64)]) -> BezierPiece {
        let mut a = [(0.0, 0.0); 4];
        a[..pts.len()].copy_from_slice(pts);
        BezierPiece {
            pts: a,
            n: pts.len(),
        }
    }
}

/// The most pieces an outline may have (after splitting) for the proof to be tried.
pub const MAX_PIECES: usize = 4096;

/// Outlines of up to this many pieces compare every pair of boxes (branch-free) instead of
/// sorting them by x first; at most 255, as positions are bytes.
const ALL_PAIRS_MAX: usize = 64;

/// Hull points closer than this to another hull, relative to the outline's size, fail the proof:
/// room for the rounding of the pixel coordinates.
const MARGIN: f64 = 1e-5;

/// True when every flattening of the outline (contours of pieces, each contour closed, its last
/// piece ending where its first begins) has winding numbers `0` and one other value only.
///
/// Such an outline fills alike under both rules, and its coverage is exact by accumulation
/// alone; this is the proof the glyph and path rasterizers run once per outline. False means
/// "not proved" (contours that overlap, cross, or come too close to tell), not "overlapping".
///
/// ```
/// use casteljau::raster::{winding_is_zero_or_one, BezierPiece};
///
/// let square = |x: f64| {
///     let c = [(x, 0.0), (x + 4.0, 0.0), (x + 4.0, 4.0), (x, 4.0), (x, 0.0)];
///     c.windows(2).map(|w| BezierPiece::new(&[w[0], w[1]])).collect::<Vec<_>>()
/// };
/// // Two squares apart: windings 0 and 1.
/// assert!(winding_is_zero_or_one(&[square(0.0), square(10.0)]));
/// // Two squares overlapping: winding 2 where they meet.
/// assert!(!winding_is_zero_or_one(&[square(0.0), square(2.0)]));
/// ```
pub fn winding_is_zero_or_one(contours: &[Vec<BezierPiece>]) -> bool {
    let mut split = Vec::new();
    pieces_apart(contours, &mut split).is_some_and(|largest| nesting_with(contours, largest))
}

/// [`winding_is_zero_or_one`] without splitting, for paths (where a failure is more often a
/// crossing than two close curves): `Ok(())` when it holds, else `Err(n)` with `n` the pairs of
/// pieces found too close (counting stops at `limit`).
pub(crate) fn proved_at_once(contours: &[Vec<BezierPiece>], limit: usize) -> Result<(), usize> {
    let mut split = Vec::new();
    let Some(largest) = pieces_apart_until(contours, &mut split, limit, None) else {
        return Err(split.len() / 2);
    };
    if nesting_with(contours, largest) {
        Ok(())
    } else {
        Err(0)
    }
}

/// [`winding_is_zero_or_one`], splitting (at `t = ½`, by de Casteljau) the pieces that stop the
/// proof, for at most `rounds` rounds: hulls shrink quadratically with splitting, so curves that
/// pass close to each other (two sides of a thin stroke) separate. On success the contours hold
/// the split pieces, the same curves.
pub fn refine_until_proved(contours: &mut [Vec<BezierPiece>], rounds: usize) -> bool {
    let mut split = Vec::new();
    // After the first round only pairs with a new half in them are tested again: a pair of
    // pieces that passed still passes (the margin only shrinks with the outline's box).
    let mut fresh: Vec<Vec<bool>> = Vec::new();
    for round in 0..=rounds {
        split.clear();
        let known = (round > 0).then_some(&fresh[..]);
        if let Some(largest) = pieces_apart_until(contours, &mut split, usize::MAX, known) {
            return nesting_with(contours, largest);
        }
        if round == rounds || split.is_empty() {
            break;
        }
        split.sort_unstable();
        split.dedup();
        fresh.clear();
        fresh.extend(contours.iter().map(|c| vec![false; c.len()]));
        // Split from the back so that indices stay valid.
        for &(k, i) in split.iter().rev() {
            let (a, b) = split_half(&contours[k][i]);
            contours[k][i] = a;
            contours[k].insert(i + 1, b);
            fresh[k][i] = true;
            fresh[k].insert(i + 1, true);
        }
    }
    false
}

/// The halves of a piece at `t = ½`.
pub(crate) fn split_half(p: &BezierPiece) -> (BezierPiece, BezierPiece) {
    let mid = |a: (f64, f64), b: (f64, f64)| (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
    let q = &p.pts;
    let mk = BezierPiece::new;
    match p.n {
        2 => {
            let m = mid(q[0], q[1]);
            (mk(&[q[0], m]), mk(&[m, q[1]]))
        }
        3 => {
            let (a, b) = (mid(q[0], q[1]), mid(q[1], q[2]));
            let m = mid(a, b);
            (mk(&[q[0], a, m]), mk(&[m, b, q[2]]))
        }
        _ => {
            let (a, b, c) = (mid(q[0], q[1]), mid(q[1], q[2]), mid(q[2], q[3]));
            let (d, e) = (mid(a, b), mid(b, c));
            let m = mid(d, e);
            (mk(&[q[0], a, d, m]), mk(&[m, e, c, q[3]]))
        }
    }
}

/// Steps 1 and 2: every piece turns under a half turn, and hulls are apart. Pieces that stop the
/// proof go to `split` as `(contour, index)`; `None` when there are any, or when the outline
/// cannot be proved by splitting, else the largest side of a piece's box (for step 3's margin,
/// [`nesting_with`]).
fn pieces_apart(contours: &[Vec<BezierPiece>], split: &mut Vec<(usize, usize)>) -> Option<f64> {
    pieces_apart_until(contours, split, usize::MAX, None)
}

/// [`pieces_apart`], returning once `limit` pairs of pieces have failed. With `fresh`, only the
/// pieces marked there are tested (their turn, and every pair they are in): the others passed
/// before.
///
/// Long (some 130 lines) because both ways of gathering pairs (every pair for a glyph's few
/// pieces, the x order for many) feed the same pair test and the same split list.
fn pieces_apart_until(
    contours: &[Vec<BezierPiece>],
    split: &mut Vec<(usize, usize)>,
    limit: usize,
    fresh: Option<&[Vec<bool>]>,
) -> Option<f64> {
    let is_fresh = |k: usize, i: usize| fresh.map_or(true, |f| f[k][i]);
    if contours.iter().map(Vec::len).sum::<usize>() > MAX_PIECES {
        // Pairs could take quadratic time: not worth proving.
        return None;
    }
    let mut all: Vec<(usize, usize, Bbox)> =
        Vec::with_capacity(contours.iter().map(Vec::len).sum());
    let (mut lo, mut hi) = ((f64::MAX, f64::MAX), (f64::MIN, f64::MIN));
    let mut largest = 0.0f64;
    for (k, c) in contours.iter().enumerate() {
        if c.len() < 3 {
            // Two pieces meet at both ends; one piece closes on itself.
            split.extend((0..c.len()).map(|i| (k, i)));
            continue;
        }
        for (i, p) in c.iter().enumerate() {
            if p.n < 2 || p.n > 4 {
                return None;
            }
            if is_fresh(k, i) && !turns_under_half(p) {
                split.push((k, i));
            }
            let b = Bbox::of(p);
            lo = (lo.0.min(b.x0), lo.1.min(b.y0));
            hi = (hi.0.max(b.x1), hi.1.max(b.y1));
            largest = largest.max((b.x1 - b.x0).max(b.y1 - b.y0));
            all.push((k, i, b));
        }
    }
    let size = (hi.0 - lo.0).max(hi.1 - lo.1);
    if !(size.is_finite() && size > 0.0) {
        return None;
    }
    let margin = MARGIN * size;
    let few = all.len() <= ALL_PAIRS_MAX;
    if !few {
        // Sorted by left edge, so that only boxes overlapping in x are compared.
        all.sort_unstable_by(|a, b| a.2.x0.total_cmp(&b.2.x0));
    }
    // The pair at positions `a`, `b` of `all`, whose boxes overlap: false once `limit` pairs
    // have failed.
    let test = |a: usize, b: usize, split: &mut Vec<(usize, usize)>| -> bool {
        let ((ka, ia, _), (kb, ib, _)) = (all[a], all[b]);
        if !is_fresh(ka, ia) && !is_fresh(kb, ib) {
            return true;
        }
        let (pa, pb) = (&contours[ka][ia], &contours[kb][ib]);
        let n = contours[ka].len();
        // `j` follows `i` round the contour (no division: `i < n`).
        let follows = |i: usize, j: usize| if i + 1 == n { j == 0 } else { j == i + 1 };
        let ok = if ka == kb && follows(ib, ia) {
            meet_at_end(pb, pa)
        } else if ka == kb && follows(ia, ib) {
            meet_at_end(pa, pb)
        } else {
            separated(pa, pb, margin)
        };
        if !ok {
            split.extend([(ka, ia), (kb, ib)]);
        }
        split.len() < limit.saturating_mul(2)
    };
    let apart_in_y = |a: &Bbox, b: &Bbox| (b.y0 > a.y1 + margin) | (a.y0 > b.y1 + margin);
    // The pairs whose boxes overlap are gathered without a branch for each pair looked at
    // (which ones overlap no branch predicts) and tested a chunk at a time: a small buffer, as
    // it is zeroed on each call (one for every pair of 64 pieces would be 4 KiB).
    let mut gathered = Gathered {
        pairs: [(0, 0); Gathered::CHUNK],
        w: 0,
    };
    let test_all = |pairs: &[(u16, u16)], split: &mut Vec<(usize, usize)>| {
        pairs.iter().all(|&(a, b)| test(a.into(), b.into(), split))
    };
    if few {
        // A glyph's few pieces: every pair's boxes compared, one piece's box against those of
        // all the pieces after it into a mask (a loop the compiler vectorizes, two boxes at a
        // time), whose set bits are the pairs kept, rather than a pair buffer written for
        // every pair looked at.
        let n = all.len();
        let (mut lo, mut hi) = ([[0.0; ALL_PAIRS_MAX]; 2], [[0.0; ALL_PAIRS_MAX]; 2]);
        for (i, e) in all.iter().enumerate() {
            (lo[0][i], lo[1][i]) = (e.2.x0, e.2.y0);
            (hi[0][i], hi[1][i]) = (e.2.x1 + margin, e.2.y1 + margin);
        }
        for a in 0..n {
            let (ax0, ay0, ax1, ay1) = (lo[0][a], lo[1][a], hi[0][a], hi[1][a]);
            let mut near = 0u64;
            for b in a + 1..n {
                let apart =
                    (lo[0][b] > ax1) | (ax0 > hi[0][b]) | (lo[1][b] > ay1) | (ay0 > hi[1][b]);
                near |= u64::from(!apart) << b;
            }
            while near != 0 {
                let b = near.trailing_zeros() as usize;
                near &= near - 1;
                if gathered.put(a, b, true) && !test_all(gathered.take(), split) {
                    return None;
                }
            }
        }
    } else {
        // Boxes overlapping in x, from the sorted order; of those, the pairs overlapping in y
        // too.
        for a in 0..all.len() {
            let ba = all[a].2;
            for (b, eb) in all.iter().enumerate().skip(a + 1) {
                let bb = &eb.2;
                if bb.x0 > ba.x1 + margin {
                    break;
                }
                if gathered.put(a, b, !apart_in_y(&ba, bb)) && !test_all(gathered.take(), split) {
                    return None;
                }
            }
        }
    }
    if !test_all(gathered.take(), split) {
        return None;
    }
    split.is_empty().then_some(largest)
}

/// Pairs of positions (under [`MAX_PIECES`]) gathered for [`pieces_apart_until`]'s tests.
struct Gathered {
    pairs: [(u16, u16); Gathered::CHUNK],
    w: usize,
}

impl Gathered {
    const CHUNK: usize = 128;

    /// Write the pair `(a, b)`, kept when `keep` (the next write goes over it otherwise):
    /// whether the buffer is full.
    #[inline(always)]
    fn put(&mut self, a: usize, b: usize, keep: bool) -> bool {
        self.pairs[self.w] = (a as u16, b as u16);
        self.w += usize::from(keep);
        self.w == Self::CHUNK
    }

    /// The pairs kept since the last take.
    #[inline(always)]
    fn take(&mut self) -> &[(u16, u16)] {
        let w = core::mem::take(&mut self.w);
        &self.pairs[..w]
    }
}

/// Step 3: orientations and nesting give windings `0` and `s` only.
#[cfg(test)]
fn nesting_is_zero_or_one(contours: &[Vec<BezierPiece>]) -> bool {
    let largest = contours
        .iter()
        .flatten()
        .map(|p| {
            let b = Bbox::of(p);
            (b.x1 - b.x0).max(b.y1 - b.y0)
        })
        .fold(0.0, f64::max);
    nesting_with(contours, largest)
}

/// [`nesting_is_zero_or_one`] given the largest side of a piece's box (which step 2 finds).
fn nesting_with(contours: &[Vec<BezierPiece>], largest: f64) -> bool {
    let margin = MARGIN * largest;
    let mut sign = 0i32;
    for (k, c) in contours.iter().enumerate() {
        let area: f64 = c.iter().map(piece_area).sum();
        if area.is_nan() || area.abs() <= margin * margin {
            return false;
        }
        let o = if area > 0.0 { 1 } else { -1 };
        let v = c[0].pts[0];
        let p: i32 = contours
            .iter()
            .enumerate()
            .filter(|&(j, _)| j != k)
            .map(|(_, d)| polygon_winding(d, v))
            .sum();
        // {p, p + o} must be {0, s}.
        let s = match (p, p + o) {
            (0, s) | (s, 0) => s,
            _ => return false,
        };
        if sign != 0 && s != sign {
            return false;
        }
        sign = s;
    }
    sign != 0
}

#[derive(Clone, Copy, Debug)]
struct Bbox {
    x0: f64,
    y0: f64,
    x1: f64,
    y1: f64,
}

impl Bbox {
    fn of(p: &BezierPiece) -> Bbox {
        let mut b = Bbox {
            x0: p.pts[0].0,
            y0: p.pts[0].1,
            x1: p.pts[0].0,
            y1: p.pts[0].1,
        };
        for q in &p.pts[1..p.n] {
            b.x0 = b.x0.min(q.0);
            b.y0 = b.y0.min(q.1);
            b.x1 = b.x1.max(q.0);
            b.y1 = b.y1.max(q.1);
        }
        b
    }
}

/// The control polygon's directions fit in an arc under a half turn (so the curve's tangents do
/// too: the hodograph is a combination of them with non-negative weights).
fn turns_under_half(p: &BezierPiece) -> bool {
    let mut arc = None;
    for w in p.pts[..p.n].windows(2) {
        let (dx, dy) = (w[1].0 - w[0].0, w[1].1 - w[0].1);
        if dx == 0.0 && dy == 0.0 {
            continue;
        }
        let s = sector(dx as f32, dy as f32);
        arc = match arc {
            None => Some((s, s)),
            Some((lo, hi)) => match grow_arc(lo, hi, s) {
                Some(a) => Some(a),
                None => return false,
            },
        };
    }
    arc.is_some()
}

#[inline]
fn cross(a: (f64, f64), b: (f64, f64)) -> f64 {
    a.0 * b.1 - a.1 * b.0
}

/// Whether the convex hulls of two pieces are apart by more than `margin`: some axis (normal to
/// a line through two control points of either) separates their projections.
fn separated(a: &BezierPiece, b: &BezierPiece, margin: f64) -> bool {
    let pa = &a.pts[..a.n];
    let pb = &b.pts[..b.n];
    for pts in [pa, pb] {
        for i in 0..pts.len() {
            for j in i + 1..pts.len() {
                let (dx, dy) = (pts[j].0 - pts[i].0, pts[j].1 - pts[i].1);
                let len2 = dx * dx + dy * dy;
                if len2.is_nan() || len2 <= 0.0 {
                    continue;
                }
                // Projections on the unnormalized normal (−dy, dx) are `len` times the true
                // ones: a gap `g` there is apart by more than `margin` when `g > 0` and
                // `g² > margin² · len²` (no square root or division).
                let proj = |q: &(f64, f64)| q.0 * -dy + q.1 * dx;
                let (amin, amax) = min_max(pa.iter().map(proj));
                let (bmin, bmax) = min_max(pb.iter().map(proj));
                let gap = (bmin - amax).max(amin - bmax);
                if gap > 0.0 && gap * gap > margin * margin * len2 {
                    return true;
                }
            }
        }
    }
    false
}

fn min_max(it: impl Iterator<Item = f64>) -> (f64, f64) {
    it.fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)))
}

/// Piece `a` ends where `b` starts, at `j`; true when their hulls meet only there: some line
/// through `j` (square to the tangent into `j` or out of it, or halfway between those, or along
/// a hull edge at `j` turned a hair either way) has every other point of `a` strictly on one
/// side and every other point of `b` strictly on the other, by an angle.
fn meet_at_end(a: &BezierPiece, b: &BezierPiece) -> bool {
    if b.pts[0] != a.pts[a.n - 1] {
        return false;
    }
    // Each pair of piece sizes its own code, with the points in arrays of their own length.
    match (a.n, b.n) {
        (2, 2) => meet::<1, 1>(a, b),
        (2, 3) => meet::<1, 2>(a, b),
        (2, 4) => meet::<1, 3>(a, b),
        (3, 2) => meet::<2, 1>(a, b),
        (3, 3) => meet::<2, 2>(a, b),
        (3, 4) => meet::<2, 3>(a, b),
        (4, 2) => meet::<3, 1>(a, b),
        (4, 3) => meet::<3, 2>(a, b),
        (4, 4) => meet::<3, 3>(a, b),
        _ => false,
    }
}

/// [`meet_at_end`] for pieces of `NA + 1` and `NB + 1` control points.
#[inline(always)]
fn meet<const NA: usize, const NB: usize>(a: &BezierPiece, b: &BezierPiece) -> bool {
    let j = a.pts[NA];
    let ra: [(f64, f64); NA] = core::array::from_fn(|k| (a.pts[k].0 - j.0, a.pts[k].1 - j.1));
    let rb: [(f64, f64); NB] =
        core::array::from_fn(|k| (b.pts[k + 1].0 - j.0, b.pts[k + 1].1 - j.1));
    // 1 when every point is strictly left of d, −1 when every one is strictly right, by a small
    // angle (|d × q| over 1e-6 |d| |q|, compared squared: no square roots); else 0.
    let side = |d: (f64, f64), pts: &[(f64, f64)]| -> i32 {
        let dl2 = d.0 * d.0 + d.1 * d.1;
        let mut side = 0;
        for &q in pts {
            let c = cross(d, q);
            if c * c <= 1e-12 * dl2 * (q.0 * q.0 + q.1 * q.1) {
                return 0;
            }
            let s = if c > 0.0 { 1 } else { -1 };
            if side == -s {
                return 0;
            }
            side = s;
        }
        side
    };
    // Most joints of an outline are smooth, or nearly, with each piece turning well under a
    // quarter turn: the line through `j` square to the tangent there (into `j` along `a`, or
    // out of it along `b`) has `a` behind it and `b` ahead. Tried first, without a branch per
    // point: whether `pts` are all strictly left of `d` (or all right), by the angle of `side`
    // (a point at `j` is on no side, as there).
    let all_on = |d: (f64, f64), pts: &[(f64, f64)], left: bool| -> bool {
        let k = 1e-12 * (d.0 * d.0 + d.1 * d.1);
        let mut ok = true;
        for &q in pts {
            let c = cross(d, q);
            ok &= ((c > 0.0) == left) & (c * c > k * (q.0 * q.0 + q.1 * q.1));
        }
        ok
    };
    // Along (−t.y, t.x): `d × q = −(t · q)`, so points behind `j` are on its left.
    let square_to = |t: (f64, f64)| {
        let d = (-t.1, t.0);
        all_on(d, &ra, true) & all_on(d, &rb, false)
    };
    let (t_in, t_out) = ((-ra[NA - 1].0, -ra[NA - 1].1), rb[0]);
    // And halfway between them, for corners.
    let unit = |t: (f64, f64)| {
        let l = (t.0 * t.0 + t.1 * t.1).sqrt();
        (t.0 / l, t.1 / l)
    };
    let halfway = || {
        let (u, v) = (unit(t_in), unit(t_out));
        (u.0 + v.0, u.1 + v.1)
    };
    if square_to(t_in) || square_to(t_out) || square_to(halfway()) {
        return true;
    }
    // The tangents at the joint first: `a`'s last control point and `b`'s first.
    for &d in ra.iter().rev().chain(rb.iter()) {
        if d == (0.0, 0.0) {
            continue;
        }
        // The line through j along d: a on one side, b on the other; the points on d itself
        // are the edge, so test a rotated copy a hair to each side instead.
        for d in [rotate(d, 1e-4), rotate(d, -1e-4)] {
            let sa = side(d, &ra);
            if sa != 0 && side(d, &rb) == -sa {
                return true;
            }
        }
    }
    false
}

/// `d` turned by a small angle `t` (radians), from its Taylor terms (no libm).
fn rotate(d: (f64, f64), t: f64) -> (f64, f64) {
    let (c, s) = (1.0 - 0.5 * t * t, t);
    (d.0 * c - d.1 * s, d.0 * s + d.1 * c)
}

/// Exact signed area contribution `½∮(x dy − y dx)` of a piece.
fn piece_area(p: &BezierPiece) -> f64 {
    let q = &p.pts;
    match p.n {
        2 => 0.5 * cross(q[0], q[1]),
        3 => (2.0 * cross(q[0], q[1]) + 2.0 * cross(q[1], q[2]) + cross(q[0], q[2])) / 6.0,
        _ => {
            (6.0 * cross(q[0], q[1])
                + 3.0 * cross(q[0], q[2])
                + cross(q[0], q[3])
                + 3.0 * cross(q[1], q[2])
                + 3.0 * cross(q[1], q[3])
                + 6.0 * cross(q[2], q[3]))
                / 20.0
        }
    }
}

/// Winding number of a contour's control polygon around `v` (crossings of the ray to `+x`,
/// half-open in y).
fn polygon_winding(c: &[BezierPiece], v: (f64, f64)) -> i32 {
    let mut w = 0;
    for p in c {
        for e in p.pts[..p.n].windows(2) {
            let (a, b) = (e[0], e[1]);
            if (a.1 <= v.1) != (b.1 <= v.1) {
                let side = cross((b.0 - a.0, b.1 - a.1), (v.0 - a.0, v.1 - a.1));
                if b.1 > a.1 && side > 0.0 {
                    w += 1;
                } else if b.1 <= a.1 && side < 0.0 {
                    w -= 1;
                }
            }
        }
    }
    w
}

#[cfg(test)]
mod tests;
