//! Exact fills of self-intersecting polygons through their boundary.
//!
//! Under either fill rule, the filled set of a polygon is bounded by the parts of its edges
//! where the rule's inside and outside differ on the two sides. Cut every edge at its crossings
//! with the others: along each piece the winding numbers on its two sides are constant, `w` on
//! its left and `w + 1` on its right (left and right of its direction, y down), and `w` changes
//! only where the edge crosses another, by ±1. Keeping the pieces whose sides the rule puts on
//! different sides of the boundary, turned so that the inside is on their right, gives a
//! boundary of windings 0 and 1 only: accumulating those pieces (area and cover per cell, as
//! every fill here) then gives every pixel's exact coverage, with no pixel computed on its own.
//!
//! The topology is decided exactly: the points are put on a grid of `2⁻ᵏ` pixels (`k` as large
//! as keeps them under 2²³; 2⁻¹⁵ px for a 256 px image), where orientation tests are exact in
//! integers. Any contact that is not a proper crossing (an end point on another edge, edges
//! along one line, an edge back along the previous one) makes [`boundary`] refuse the polygon,
//! and the caller takes the row rasterizer. So does a contour whose crossings do not sum to
//! zero around it, which exact tests cannot give, as a last check.
//!
//! The winding on one side of one edge per contour comes from a ray cast; along the contour it
//! then carries over from edge to edge (the side left of two consecutive edges is one region
//! near their common point, when no other edge passes through it) and changes at crossings.

use super::FillRule;
use crate::geom::Point;

/// Why [`boundary`] refused a polygon: the caller draws it another way.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct Refused;

/// A point on the integer grid, coordinates times `2 · 2ᵏ` (even, so midpoints are points too).
type P = (i64, i64);

/// Twice the signed area of `a b c`, exactly.
#[inline(always)]
fn orient(a: P, b: P, c: P) -> i64 {
    (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0)
}

/// The boundary pieces of the polygon whose contours are `pts[starts[i]..starts[i + 1]]`
/// (pixel space, y down, each contour closed implicitly), under `rule`: `emit(a, b)` gets each
/// piece, turned so that the inside is on its right (its natural accumulation adds the inside).
/// `Err(Refused)` for contacts other than proper crossings, or points too far out for the grid.
pub(crate) fn boundary(
    pts: &[Point],
    starts: &[usize],
    rule: FillRule,
    scratch: &mut Scratch,
    mut emit: impl FnMut(Point, Point),
) -> Result<(), Refused> {
    let Scratch {
        q,
        lines,
        next,
        boxes,
        ranges,
        tiles,
        fill_at,
        order,
        hits,
        first_hit,
        along,
    } = scratch;
    // The grid: the largest power of two keeping every coordinate under 2²³ (orientation terms
    // then stay under 2⁵⁰).
    let mut big = 0.0f64;
    for p in pts {
        if !p.is_finite() {
            return Err(Refused);
        }
        big = big.max(p.x.abs()).max(p.y.abs());
    }
    let mut k = 0i32;
    while k < 24 && big * f64::powi(2.0, k + 1) < (1 << 22) as f64 {
        k += 1;
    }
    if big * f64::powi(2.0, k) >= (1 << 22) as f64 || k < 4 {
        return Err(Refused);
    }
    let scale = f64::powi(2.0, k);
    let back = 0.5 / scale;
    let grid = |p: Point| -> P {
        (
            2 * (p.x * scale).round() as i64,
            2 * (p.y * scale).round() as i64,
        )
    };
    let unit = |p: P| Point::new(p.0 as f64 * back, p.1 as f64 * back);

    // Contours on the grid, repeated points dropped; lines `i → next[i]`.
    q.clear();
    lines.clear();
    next.clear();
    for (ci, w) in starts.windows(2).enumerate() {
        let first = q.len();
        for &p in &pts[w[0]..w[1]] {
            let g = grid(p);
            if q.len() > first && q[q.len() - 1] == g {
                continue;
            }
            q.push(g);
        }
        while q.len() > first + 1 && q[q.len() - 1] == q[first] {
            q.pop();
        }
        let n = q.len() - first;
        if n < 2 {
            q.truncate(first);
            continue;
        }
        for i in 0..n {
            lines.push((first + i, first + (i + 1) % n, ci as u32));
            next.push(if i + 1 == n {
                lines.len() - n
            } else {
                lines.len()
            });
        }
    }
    let n = lines.len();
    if n == 0 {
        return Ok(());
    }
    // An edge straight back along the previous one overlaps it.
    for (i, &(a, b, _)) in lines.iter().enumerate() {
        let c = q[lines[next[i]].1];
        let (a, b) = (q[a], q[b]);
        if orient(a, b, c) == 0 && (b.0 - a.0) * (c.0 - b.0) + (b.1 - a.1) * (c.1 - b.1) < 0 {
            return Err(Refused);
        }
    }

    // Candidate pairs from tiles of the lines' boxes; a pair is tested in the first tile both
    // boxes cover.
    boxes.clear();
    let (mut lo, mut hi) = ((i64::MAX, i64::MAX), (i64::MIN, i64::MIN));
    for &(a, b, _) in lines.iter() {
        let (a, b) = (q[a], q[b]);
        let bx = (a.0.min(b.0), a.1.min(b.1), a.0.max(b.0), a.1.max(b.1));
        lo = (lo.0.min(bx.0), lo.1.min(bx.1));
        hi = (hi.0.max(bx.2), hi.1.max(bx.3));
        boxes.push(bx);
    }
    // Tiles of a power of two on each side, about one per line.
    let side = ((n as f64).sqrt().ceil() as i64).clamp(1, 1024);
    let shift = |span: i64| {
        let mut s = 0;
        while (span >> s) >= side {
            s += 1;
        }
        s
    };
    let (sx, sy) = (shift(hi.0 - lo.0), shift(hi.1 - lo.1));
    let cols = ((hi.0 - lo.0) >> sx) as usize + 1;
    let rows = ((hi.1 - lo.1) >> sy) as usize + 1;
    ranges.clear();
    ranges.extend(boxes.iter().map(|b| {
        [
            ((b.0 - lo.0) >> sx) as u32,
            ((b.1 - lo.1) >> sy) as u32,
            ((b.2 - lo.0) >> sx) as u32,
            ((b.3 - lo.1) >> sy) as u32,
        ]
    }));
    tiles.clear();
    tiles.resize(cols * rows + 1, 0);
    for r in ranges.iter() {
        for ty in r[1] as usize..=r[3] as usize {
            for t in &mut tiles[ty * cols + r[0] as usize + 1..=ty * cols + r[2] as usize + 1] {
                *t += 1;
            }
        }
    }
    for i in 1..tiles.len() {
        tiles[i] += tiles[i - 1];
    }
    order.clear();
    order.resize(tiles[cols * rows] as usize, 0);
    fill_at.clear();
    fill_at.extend_from_slice(tiles);
    for (i, r) in ranges.iter().enumerate() {
        for ty in r[1] as usize..=r[3] as usize {
            for t in &mut fill_at[ty * cols + r[0] as usize..=ty * cols + r[2] as usize] {
                order[*t as usize] = i as u32;
                *t += 1;
            }
        }
    }
    hits.clear();
    for ty in 0..rows {
        for tx in 0..cols {
            let t = ty * cols + tx;
            let here = &order[tiles[t] as usize..tiles[t + 1] as usize];
            for (k, &i) in here.iter().enumerate() {
                let (i, bi, ri) = (i as usize, boxes[i as usize], ranges[i as usize]);
                for &j in &here[k + 1..] {
                    let (j, bj) = (j as usize, boxes[j as usize]);
                    if bi.0 > bj.2 || bj.0 > bi.2 || bi.1 > bj.3 || bj.1 > bi.3 {
                        continue;
                    }
                    let rj = ranges[j];
                    if ri[0].max(rj[0]) as usize != tx || ri[1].max(rj[1]) as usize != ty {
                        continue;
                    }
                    if next[i] == j || next[j] == i {
                        // Neighbours meet at their common point only (checked above).
                        continue;
                    }
                    cross(q, lines, i, j, hits, &unit)?;
                }
            }
        }
    }

    // Crossings along each line, in order: counted out by line, then sorted along each.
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
    along.clear();
    along.resize(hits.len(), (0.0, 0, Point::ZERO));
    for h in hits.iter() {
        let at = &mut fill_at[h.0 as usize];
        along[*at as usize] = (h.1, h.2, h.3);
        *at += 1;
    }
    for i in 0..n {
        let on = &mut along[first_hit[i] as usize..first_hit[i + 1] as usize];
        if on.len() > 1 {
            on.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        }
    }
    let on = |i: usize| &along[first_hit[i] as usize..first_hit[i + 1] as usize];

    let fill = |w: i64| match rule {
        FillRule::NonZero => w != 0,
        FillRule::EvenOdd => w & 1 != 0,
    };
    // Each contour: the winding left of one line from a ray cast, then around.
    let mut i = 0;
    while i < n {
        let contour = lines[i].2;
        let mut end = i;
        while end < n && lines[end].2 == contour {
            end += 1;
        }
        let seed = (i..end)
            .filter(|&s| q[lines[s].0].1 != q[lines[s].1].1)
            .find_map(|s| ray(q, lines, s).map(|w| (s, w)));
        let Some((s, w_ray)) = seed else {
            // Horizontal lines only, or every midpoint on another line.
            if (i..end).all(|s| q[lines[s].0].1 == q[lines[s].1].1) {
                i = end;
                continue;
            }
            return Err(Refused);
        };
        let (a, b) = (q[lines[s].0], q[lines[s].1]);
        // The ray sees the side left of the midpoint in x: the line's left for a line going
        // down, its right for one going up.
        let mut w = if b.1 > a.1 { w_ray } else { w_ray - 1 };
        for h in on(s) {
            if h.0 < 0.5 {
                w -= h.1 as i64;
            }
        }
        let start = w;
        let mut l = s;
        loop {
            let (a, b) = (unit(q[lines[l].0]), unit(q[lines[l].1]));
            let mut from = a;
            for h in on(l) {
                piece(from, h.2, w, fill, &mut emit);
                from = h.2;
                w += h.1 as i64;
            }
            piece(from, b, w, fill, &mut emit);
            l = next[l];
            if l == s {
                break;
            }
        }
        if w != start {
            return Err(Refused);
        }
        i = end;
    }
    Ok(())
}

/// A piece from `a` to `b` with winding `w` on its left and `w + 1` on its right, when it
/// bounds the inside.
#[inline(always)]
fn piece(
    a: Point,
    b: Point,
    w: i64,
    fill: impl Fn(i64) -> bool,
    emit: &mut impl FnMut(Point, Point),
) {
    match (fill(w), fill(w + 1)) {
        (false, true) => emit(a, b),
        (true, false) => emit(b, a),
        _ => {}
    }
}

/// Test lines `i` and `j` (not neighbours): a proper crossing goes into `hits` for both, as
/// `(line, t, change of the winding beside the line there, point)`; any other contact refuses.
#[inline(always)]
fn cross(
    q: &[P],
    lines: &[(usize, usize, u32)],
    i: usize,
    j: usize,
    hits: &mut Vec<(u32, f64, i8, Point)>,
    unit: &impl Fn(P) -> Point,
) -> Result<(), Refused> {
    let (a0, a1) = (q[lines[i].0], q[lines[i].1]);
    let (b0, b1) = (q[lines[j].0], q[lines[j].1]);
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
        // Along one line: they meet when their extents overlap (boxes do, tested by the caller
        // with the same values).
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
    let (pa, pb) = (unit(a0), unit(a1));
    let p = Point::new(pa.x + (pb.x - pa.x) * ta, pa.y + (pb.y - pa.y) * ta);
    // Along `i`, the winding beside it changes by the sign of `d_i × d_j` (= o3 − o4).
    let d = if o3 > o4 { 1i8 } else { -1 };
    hits.push((i as u32, ta, d, p));
    hits.push((j as u32, tb, -d, p));
    Ok(())
}

/// The winding just left (in x) of line `s`'s midpoint, by a ray to the left (an edge counts
/// when the ray's height is in `[min y, max y)` of it); `None` when the midpoint lies on another
/// line.
fn ray(q: &[P], lines: &[(usize, usize, u32)], s: usize) -> Option<i64> {
    let (a, b) = (q[lines[s].0], q[lines[s].1]);
    let m = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
    let mut w = 0i64;
    for (e, &(e0, e1, _)) in lines.iter().enumerate() {
        if e == s {
            continue;
        }
        let (e0, e1) = (q[e0], q[e1]);
        let o = orient(e0, e1, m);
        if o == 0
            && m.0 >= e0.0.min(e1.0)
            && m.0 <= e0.0.max(e1.0)
            && m.1 >= e0.1.min(e1.1)
            && m.1 <= e0.1.max(e1.1)
        {
            return None;
        }
        if e0.1 <= m.1 && m.1 < e1.1 {
            // Going down: `m` is right of it when `o < 0`.
            if o < 0 {
                w += 1;
            }
        } else if e1.1 <= m.1 && m.1 < e0.1 && o > 0 {
            w -= 1;
        }
    }
    Some(w)
}

/// Buffers of [`boundary`], kept between fills.
#[derive(Clone, Debug, Default)]
pub(crate) struct Scratch {
    q: Vec<P>,
    lines: Vec<(usize, usize, u32)>,
    next: Vec<usize>,
    boxes: Vec<(i64, i64, i64, i64)>,
    ranges: Vec<[u32; 4]>,
    tiles: Vec<u32>,
    fill_at: Vec<u32>,
    order: Vec<u32>,
    hits: Vec<(u32, f64, i8, Point)>,
    first_hit: Vec<u32>,
    along: Vec<(f64, i8, Point)>,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::{DenseRasterizer, Rasterizer, SpanSink};
    use proptest::prelude::*;

    /// Polygons filled through their boundary, into a `w × h` mask.
    fn by_boundary(
        polys: &[Vec<Point>],
        rule: FillRule,
        w: u32,
        h: u32,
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
        let mut scratch = Scratch::default();
        boundary(&pts, &starts, rule, &mut scratch, |a, b| s.segment(a, b))?;
        s.finish_segments(&mut SpanSink(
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

    #[test]
    fn contacts_other_than_crossings_are_refused() {
        let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        // A vertex of one triangle on an edge of the other.
        let touching = vec![
            p(&[(1.0, 1.0), (9.0, 1.0), (5.0, 5.0)]),
            p(&[(5.0, 5.0), (9.0, 9.0), (1.0, 9.0)]),
        ];
        // Two squares sharing part of an edge.
        let along = vec![
            p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
            p(&[(5.0, 2.0), (9.0, 2.0), (9.0, 4.0), (5.0, 4.0)]),
        ];
        // An edge straight back along the previous one.
        let spike = vec![p(&[(1.0, 1.0), (8.0, 1.0), (4.0, 1.0), (4.0, 8.0)])];
        // A line, there and back.
        let line = vec![p(&[(1.0, 1.0), (8.0, 8.0)])];
        for polys in [touching, along, spike, line] {
            assert_eq!(by_boundary(&polys, FillRule::NonZero, 10, 10), Err(Refused));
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
        ) {
            let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
            let got = by_boundary(&polys, rule, 24, 24);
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
        ) {
            let polys: Vec<Vec<Point>> = polys
                .iter()
                .map(|p| p.iter().map(|&(x, y)| Point::new(x as f64 * 0.25, y as f64 * 0.25)).collect())
                .collect();
            let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
            if let Ok(got) = by_boundary(&polys, rule, 12, 12) {
                let d = largest_difference(&got, &by_rows(&polys, rule, 12, 12));
                prop_assert!(d <= 1, "{}", d);
            }
        }
    }
}
