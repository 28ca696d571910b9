//! Exact coverage where several boundary pieces share pixels in a row.

use super::accumulate::{accumulate, Piece};
use super::FillRule;

/// True when raw accumulation is exact for this cluster: when every pixel it touches holds at
/// most two adjacent winding numbers, or only non-zero ones of one sign (non-zero rule), the
/// integrated winding maps exactly to coverage.
///
/// Proved without the exact sweep, from bounds: the cluster's pieces are merged into runs of
/// consecutive edges of one contour going one way (each a y-monotone chain, crossing any
/// horizontal line at most once), and the row is cut into slabs at every run end and every
/// change of the entering winding (`breaks`, sorted `(y, change)` points). Within a slab, a run
/// that starts left of `x` may have been crossed, one that ends left of `x` has been, which
/// bounds the winding at every `x`. When the bounds leave room for a bad pixel, the caller
/// computes the cluster exactly.
pub(in crate::raster) fn raw_is_exact(
    cluster: &[Piece],
    breaks: &[(f64, i32)],
    rule: FillRule,
    sc: &mut SafeBuffers,
) -> bool {
    if let Some(known) = quick_verdict(cluster) {
        return known;
    }
    // Runs of consecutive same-direction pieces (horizontal pieces join any run).
    let SafeBuffers {
        runs,
        order,
        ys,
        ev,
    } = sc;
    runs.clear();
    order.clear();
    order.extend(0..cluster.len());
    order.sort_unstable_by_key(|&i| ((cluster[i].contour as u64) << 32) | cluster[i].index as u64);
    for p in order.iter().map(|&i| &cluster[i]) {
        let (lo, hi) = (p.xa.min(p.xb), p.xa.max(p.xb));
        if let Some(r) = runs.last_mut() {
            let joined = r.contour == p.contour && p.index.wrapping_sub(r.last) <= 1;
            if joined && (p.dir == 0.0 || r.dir == 0.0 || p.dir == r.dir) {
                if r.dir == 0.0 {
                    r.dir = p.dir;
                }
                r.last = p.index;
                r.xmin = r.xmin.min(lo);
                r.xmax = r.xmax.max(hi);
                r.ya = r.ya.min(p.ya);
                r.yb = r.yb.max(p.yb);
                continue;
            }
        }
        runs.push(Run {
            contour: p.contour,
            last: p.index,
            dir: p.dir,
            xmin: lo,
            xmax: hi,
            ya: p.ya,
            yb: p.yb,
        });
    }
    runs.retain(|r| r.dir != 0.0);
    let moving = &*runs;
    if moving.len() <= 1 {
        return true;
    }
    // Horizontal slabs cut at every run end and every change of the winding entering from the
    // left: inside a slab each run spans it fully or not at all, and the entering winding is
    // one number. The windings of all slabs together must pass the rule's test, as a pixel
    // spans the whole row.
    ys.clear();
    ys.extend([0.0, 1.0]);
    for r in moving {
        ys.extend([r.ya, r.yb]);
    }
    ys.extend(
        breaks
            .iter()
            .map(|b| b.0 as f32)
            .filter(|y| *y > 0.0 && *y < 1.0),
    );
    ys.sort_unstable_by(f32::total_cmp);
    ys.dedup();
    let (mut lo, mut hi) = (i32::MAX, i32::MIN);
    let (mut bi, mut wl) = (0usize, 0i32);
    for w in ys.windows(2) {
        if w[1] <= w[0] {
            continue;
        }
        let mid = 0.5 * (w[0] + w[1]);
        while bi < breaks.len() && breaks[bi].0 as f32 <= mid {
            wl += breaks[bi].1;
            bi += 1;
        }
        ev.clear();
        for r in moving.iter().filter(|r| r.ya <= mid && r.yb > mid) {
            ev.push((r.xmin, true, r.dir));
            ev.push((r.xmax, false, r.dir));
        }
        ev.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
        // Between events: a run that has opened may be crossed; one that has closed has been.
        let (mut up_open, mut down_open, mut up_done, mut down_done) = (0i32, 0i32, 0i32, 0i32);
        lo = lo.min(wl);
        hi = hi.max(wl);
        let mut k = 0;
        while k < ev.len() {
            let x = ev[k].0;
            while k < ev.len() && ev[k].0 == x {
                match (ev[k].1, ev[k].2 > 0.0) {
                    (true, true) => up_open += 1,
                    (true, false) => down_open += 1,
                    (false, true) => up_done += 1,
                    (false, false) => down_done += 1,
                }
                k += 1;
            }
            hi = hi.max(wl + up_open - down_done);
            lo = lo.min(wl - down_open + up_done);
        }
    }
    match rule {
        FillRule::NonZero => (lo >= 0 && hi <= 1) || (lo >= -1 && hi <= 0) || lo >= 1 || hi <= -1,
        FillRule::EvenOdd => hi - lo <= 1,
    }
}

/// The verdict of [`raw_is_exact`] where it needs no winding from the left: one piece, or two
/// joined at a vertex (exact), or a cluster too large to be worth proving (not proved).
pub(in crate::raster) fn quick_verdict(cluster: &[Piece]) -> Option<bool> {
    match cluster {
        [_] => Some(true),
        [a, b] if a.contour == b.contour && a.index.abs_diff(b.index) <= 1 => Some(true),
        _ if cluster.len() > MAX_PROVED => Some(false),
        _ => None,
    }
}

/// The largest cluster [`raw_is_exact`] tries to prove safe.
const MAX_PROVED: usize = 48;

/// Buffers for [`raw_is_exact`], reused across clusters and rows.
#[derive(Clone, Debug, Default)]
pub(in crate::raster) struct SafeBuffers {
    runs: Vec<Run>,
    order: Vec<usize>,
    ys: Vec<f32>,
    ev: Vec<(f32, bool, f32)>,
}

/// A run of consecutive pieces of one contour going one way.
#[derive(Clone, Copy, Debug)]
pub(in crate::raster) struct Run {
    contour: u32,
    last: u32,
    dir: f32,
    xmin: f32,
    xmax: f32,
    ya: f32,
    yb: f32,
}

/// Merge unsorted break points `added` into the sorted `breaks` (`added` is sorted in place).
pub(in crate::raster) fn merge_breaks(breaks: &mut Vec<(f64, i32)>, added: &mut [(f64, i32)]) {
    if added.is_empty() {
        return;
    }
    added.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let old_len = breaks.len();
    breaks.extend_from_slice(added);
    // Merge the two sorted halves in place from the back.
    let (mut i, mut j, mut k) = (old_len, added.len(), breaks.len());
    while j > 0 {
        k -= 1;
        if i > 0 && breaks[i - 1].0 > added[j - 1].0 {
            breaks[k] = breaks[i - 1];
            i -= 1;
        } else {
            breaks[k] = added[j - 1];
            j -= 1;
        }
    }
    // Changes at one y add up; those that cancel go. A piece crossing several columns leaves a
    // -w and a +w at the same y on each column edge it crosses (computed by the same
    // expression, so equal), which would otherwise pile up and cut every later column into
    // as many strips.
    let mut out = 0;
    for r in 0..breaks.len() {
        let b = breaks[r];
        if out > 0 && breaks[out - 1].0 == b.0 {
            breaks[out - 1].1 += b.1;
            if breaks[out - 1].1 == 0 {
                out -= 1;
            }
        } else {
            breaks[out] = b;
            out += 1;
        }
    }
    breaks.truncate(out);
}

/// Buffers reused across clusters and rows.
#[derive(Clone, Debug, Default)]
pub(in crate::raster) struct ClusterBuffers {
    lines: Vec<CellLine>,
    ys: Vec<f64>,
    order: Vec<(f64, f64, f64, i32)>,
    breaks: Vec<(f64, i32)>,
    added: Vec<(f64, i32)>,
    acc: Vec<f32>,
    active: Vec<usize>,
}

/// A piece in f64: `x(y) = xa + (y − ya)·k`, with `ya < yb`; `w` is the change of the winding
/// from its left to its right.
#[derive(Clone, Copy, Debug)]
pub(in crate::raster) struct CellLine {
    xa: f64,
    ya: f64,
    xb: f64,
    yb: f64,
    k: f64,
    w: i32,
}

impl CellLine {
    /// The piece from `(xa, ya)` to `(xb, yb)`, `ya < yb`.
    pub(in crate::raster) fn new(xa: f64, ya: f64, xb: f64, yb: f64, w: i32) -> CellLine {
        let k = (xb - xa) / (yb - ya);
        CellLine {
            xa,
            ya,
            xb,
            yb,
            k,
            w,
        }
    }

    /// The height where `b` crosses this piece from one side to the other, if it does.
    fn crossing(&self, b: &CellLine) -> Option<f64> {
        let (lo, hi) = (self.ya.max(b.ya), self.yb.min(b.yb));
        if hi <= lo {
            return None;
        }
        let (dl, dh) = (self.x(lo) - b.x(lo), self.x(hi) - b.x(hi));
        ((dl < 0.0 && dh > 0.0) || (dl > 0.0 && dh < 0.0))
            .then(|| lo + (hi - lo) * (dl / (dl - dh)))
    }

    fn x(&self, y: f64) -> f64 {
        (self.xa + (y - self.ya) * self.k).clamp(self.xa.min(self.xb), self.xa.max(self.xb))
    }
}

#[inline]
fn inside(w: i32, rule: FillRule) -> bool {
    match rule {
        FillRule::NonZero => w != 0,
        FillRule::EvenOdd => w & 1 != 0,
    }
}

/// Exact coverage of columns `c0 ..= c1` for a cluster, given the winding entering it from the
/// left as sorted break points `(y, change)`. Appends `c1 − c0 + 1` values in `[0, 1]` to `out`.
///
/// Column by column: the cluster's pieces are clipped to the column; the row is cut into
/// sub-strips at every end point, crossing and change of the winding entering from the left;
/// in each sub-strip the pieces are ordered and only those where the rule's inside changes are
/// integrated. The winding entering a column is a step function of y, carried from column to
/// column as sorted break points, so the work grows with the pieces of each column, not with
/// the square of the whole row's pieces.
///
/// Long (some 140 lines) because the column loop carries the entering winding and the
/// sub-strips' state from one column to the next; its steps are the comments inside.
#[allow(clippy::too_many_arguments)]
pub(in crate::raster) fn cluster_coverage(
    cluster: &[Piece],
    entering: &[(f64, i32)],
    rule: FillRule,
    c0: usize,
    c1: usize,
    out: &mut Vec<f32>,
    scratch: &mut ClusterBuffers,
) {
    let ClusterBuffers {
        lines,
        ys,
        order,
        breaks,
        added,
        acc,
        active,
    } = scratch;
    breaks.clear();
    breaks.extend_from_slice(entering);
    // A small cluster is one group of columns; a large one goes a column at a time.
    let group = if cluster.len() <= SMALL_CLUSTER {
        c1 - c0 + 1
    } else {
        1
    };
    let mut g0 = c0;
    // The pieces touching the current columns, in cluster order (the cluster is sorted by
    // first column): added as their first column comes, dropped after their last.
    active.clear();
    let mut next = 0;
    while g0 <= c1 {
        let g1 = (g0 + group - 1).min(c1);
        let (xl, xr) = (g0 as f64, g1 as f64 + 1.0);
        while next < cluster.len() && cluster[next].cmin as usize <= g1 {
            active.push(next);
            next += 1;
        }
        active.retain(|&i| cluster[i].cmax as usize >= g0);
        // The pieces clipped to this group of columns.
        lines.clear();
        ys.clear();
        ys.extend([0.0, 1.0]);
        for p in active.iter().map(|&i| &cluster[i]) {
            let (xa, ya, xb, yb) = (p.xa as f64, p.ya as f64, p.xb as f64, p.yb as f64);
            if p.dir == 0.0 {
                ys.push(ya);
                continue;
            }
            // The part of the piece inside [xl, xr].
            let whole = (xl, xr, f64::NEG_INFINITY, f64::INFINITY);
            let Some(l) = clip(&CellLine::new(xa, ya, xb, yb, p.dir as i32), whole) else {
                continue;
            };
            ys.extend([l.ya, l.yb]);
            lines.push(l);
        }
        if group == 1 && lines.len() > CELL_LINES {
            // Many pieces in one pixel: their crossings may number the square of them, and
            // strips at every one each sorting every piece would take the cube. Cut the pixel
            // into cells instead, each with few crossings (see `cell_area`).
            let area = cell_area(lines, breaks, rule, (xl, xr, 0.0, 1.0), 0);
            out.push((area as f32).clamp(0.0, 1.0));
            carry(lines, breaks, added);
            g0 = g1 + 1;
            continue;
        }
        for &(y, _) in breaks.iter() {
            if y > 0.0 && y < 1.0 {
                ys.push(y);
            }
        }
        for (i, a) in lines.iter().enumerate() {
            ys.extend(lines[i + 1..].iter().filter_map(|b| a.crossing(b)));
        }
        ys.sort_unstable_by(f64::total_cmp);
        ys.dedup();
        let n = g1 - g0 + 1;
        acc.clear();
        acc.resize(n + 2, 0.0);
        let width = (n + 1) as f32;
        // Walk the strips in y order with the break points, so the entering winding is known.
        let (mut bi, mut wl) = (0usize, 0i32);
        for s in ys.windows(2) {
            let (s0, s1) = (s[0], s[1]);
            let mid = 0.5 * (s0 + s1);
            while bi < breaks.len() && breaks[bi].0 <= mid {
                wl += breaks[bi].1;
                bi += 1;
            }
            if s1 - s0 <= 1e-12 {
                continue;
            }
            order.clear();
            for l in lines.iter() {
                if l.ya <= s0 && l.yb >= s1 {
                    let (a, b) = (l.x(s0), l.x(s1));
                    order.push((a, b, a + b, l.w));
                }
            }
            order.sort_unstable_by(|a, b| a.2.total_cmp(&b.2).then(a.3.cmp(&b.3)));
            let mut wn = wl;
            let mut was = inside(wn, rule);
            if was {
                // Inside from the column's left edge on.
                accumulate(
                    acc,
                    &Piece::local(0.0, s0 as f32, 0.0, s1 as f32, 1.0, width),
                );
            }
            for &(xs0, xs1, _, dw) in order.iter() {
                wn += dw;
                let now = inside(wn, rule);
                if now != was {
                    let sign = if now { 1.0 } else { -1.0 };
                    let p = Piece::local(
                        (xs0 - xl) as f32,
                        s0 as f32,
                        (xs1 - xl) as f32,
                        s1 as f32,
                        sign,
                        width,
                    );
                    accumulate(acc, &p);
                    was = now;
                }
            }
        }
        let mut sum = 0.0f32;
        for v in acc.iter().take(n) {
            sum += v;
            out.push(sum.clamp(0.0, 1.0));
        }
        carry(lines, breaks, added);
        g0 = g1 + 1;
    }
}

/// The winding entering the columns right of `lines` (sorted break points, `breaks`): theirs
/// plus each piece's change over its span (`added` is scratch).
fn carry(lines: &[CellLine], breaks: &mut Vec<(f64, i32)>, added: &mut Vec<(f64, i32)>) {
    added.clear();
    added.extend(lines.iter().flat_map(|l| [(l.ya, l.w), (l.yb, -l.w)]));
    merge_breaks(breaks, added);
}

/// Clusters up to this many pieces are computed in one sweep over all their columns; larger
/// ones a column at a time (bounded work per column).
const SMALL_CLUSTER: usize = 24;

/// A column with more pieces than this inside is computed by [`cell_area`].
pub(in crate::raster) const CELL_LINES: usize = 32;

/// A cell whose pieces cross more often than this plus twice their number is cut in two:
/// its strips would then be many more than the pieces' ends. (Pieces that do not cross, or
/// cross at one point only, as where many triangles of a mesh meet, are not parted by
/// cutting: cells of them take strips.)
const CELL_CROSSINGS: usize = 64;

/// Cells are cut at most this many times (a cell of the last level is 2⁻¹² of a pixel a side).
const CELL_DEPTH: u32 = 24;

/// The part of piece `l` inside the cell `x0 ..= x1` × `y0 ..= y1`, if any (a vertical piece
/// is inside or not as a whole).
fn clip(l: &CellLine, (x0, x1, y0, y1): (f64, f64, f64, f64)) -> Option<CellLine> {
    let (mut lo, mut hi) = (l.ya.max(y0), l.yb.min(y1));
    if l.xa != l.xb {
        let (t0, t1) = (l.ya + (x0 - l.xa) / l.k, l.ya + (x1 - l.xa) / l.k);
        lo = lo.max(t0.min(t1));
        hi = hi.min(t0.max(t1));
    } else if l.xa < x0 || l.xa > x1 {
        return None;
    }
    if hi <= lo {
        return None;
    }
    let (xa, xb) = (l.x(lo).clamp(x0, x1), l.x(hi).clamp(x0, x1));
    let k = (xb - xa) / (hi - lo);
    Some(CellLine {
        xa,
        ya: lo,
        xb,
        yb: hi,
        k,
        w: l.w,
    })
}

/// The exact area inside the fill within the cell `x0 ..= x1` × `y0 ..= y1` of a pixel, given
/// the pieces inside it (`lines`, each within the cell) and the winding entering its left edge
/// as sorted break points (`entering`, the whole step function: the winding at `y` is the sum
/// of the changes at or above it).
///
/// A cell with few crossings for its pieces takes strips, as [`cluster_coverage`] does: cut at
/// every end, crossing and break, each strip's pieces ordered and the trapezoids between those
/// where the rule's inside changes summed. Others are cut in two, across x and y in turn; the right half
/// enters with the left half's pieces added to its winding. The cost then grows with the
/// crossings near each other rather than with the cube of the pieces (3,000 long lines inside
/// 10 × 10 pixels took 4.8 s, inside one pixel 350 s).
pub(in crate::raster) fn cell_area(
    lines: &[CellLine],
    entering: &[(f64, i32)],
    rule: FillRule,
    cell: (f64, f64, f64, f64),
    depth: u32,
) -> f64 {
    let (x0, x1, y0, y1) = cell;
    let on_edge = |l: &CellLine| l.xa == l.xb && (l.xa == x0 || l.xa == x1);
    if lines.iter().any(on_edge) {
        // Vertical pieces on the cell's edges (chains wholly left of a pixel are given as such,
        // 81,893 of them in one pixel of `dev/random_strokes` case 3413, whose pairs took
        // 131 s): on its left edge a piece changes the winding entering the cell over its span,
        // exactly; on its right edge it covers none of the cell.
        let mut entering = entering.to_vec();
        let mut added: Vec<(f64, i32)> = lines
            .iter()
            .filter(|l| on_edge(l) && l.xa == x0)
            .flat_map(|l| [(l.ya, l.w), (l.yb, -l.w)])
            .collect();
        merge_breaks(&mut entering, &mut added);
        let inner: Vec<CellLine> = lines.iter().filter(|l| !on_edge(l)).copied().collect();
        return cell_area(&inner, &entering, rule, cell, depth);
    }
    let mut ys: Vec<f64> = vec![y0, y1];
    for l in lines {
        ys.extend([l.ya, l.yb]);
    }
    for &(y, _) in entering {
        if y > y0 && y < y1 {
            ys.push(y);
        }
    }
    let (mut too_many, mut crossings) = (false, 0usize);
    'pairs: for (i, a) in lines.iter().enumerate() {
        for b in &lines[i + 1..] {
            if let Some(y) = a.crossing(b) {
                ys.push(y);
                crossings += 1;
                if depth < CELL_DEPTH && crossings > CELL_CROSSINGS + 2 * lines.len() {
                    too_many = true;
                    break 'pairs;
                }
            }
        }
    }
    if too_many {
        let mut halves = [Vec::new(), Vec::new()];
        if depth % 2 == 0 {
            let xm = 0.5 * (x0 + x1);
            let (left, right) = ((x0, xm, y0, y1), (xm, x1, y0, y1));
            halves[0].extend(lines.iter().filter_map(|l| clip(l, left)));
            halves[1].extend(lines.iter().filter_map(|l| clip(l, right)));
            // The right half's entering winding: the left half's pieces added.
            let mut right_entering = entering.to_vec();
            carry(&halves[0], &mut right_entering, &mut Vec::new());
            return cell_area(&halves[0], entering, rule, left, depth + 1)
                + cell_area(&halves[1], &right_entering, rule, right, depth + 1);
        }
        let ym = 0.5 * (y0 + y1);
        let (top, bottom) = ((x0, x1, y0, ym), (x0, x1, ym, y1));
        halves[0].extend(lines.iter().filter_map(|l| clip(l, top)));
        halves[1].extend(lines.iter().filter_map(|l| clip(l, bottom)));
        return cell_area(&halves[0], entering, rule, top, depth + 1)
            + cell_area(&halves[1], entering, rule, bottom, depth + 1);
    }
    ys.sort_unstable_by(f64::total_cmp);
    ys.dedup();
    let mut area = 0.0;
    let (mut bi, mut wl) = (0usize, 0i32);
    let mut order: Vec<(f64, f64, i32)> = Vec::with_capacity(lines.len());
    for s in ys.windows(2) {
        let (s0, s1) = (s[0].max(y0), s[1].min(y1));
        let mid = 0.5 * (s0 + s1);
        while bi < entering.len() && entering[bi].0 <= mid {
            wl += entering[bi].1;
            bi += 1;
        }
        if s1 - s0 <= 1e-12 {
            continue;
        }
        order.clear();
        for l in lines {
            if l.ya <= s0 && l.yb >= s1 {
                // The piece's mean x over the strip: the strip's trapezoids need no more.
                order.push((0.5 * (l.x(s0) + l.x(s1)), l.x(mid), l.w));
            }
        }
        order.sort_unstable_by(|a, b| a.1.total_cmp(&b.1).then(a.2.cmp(&b.2)));
        let (mut wn, mut from) = (wl, inside(wl, rule).then_some(x0));
        for &(mean, _, dw) in order.iter() {
            wn += dw;
            match (from, inside(wn, rule)) {
                (Some(x), false) => {
                    area += (mean - x) * (s1 - s0);
                    from = None;
                }
                (None, true) => from = Some(mean),
                _ => {}
            }
        }
        if let Some(x) = from {
            area += (x1 - x) * (s1 - s0);
        }
    }
    area
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Uniform numbers in `[0, 1)` from a seed (xorshift).
    fn xorshift(mut x: u64) -> impl FnMut() -> f64 {
        move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            (x >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    #[test]
    fn cells_give_the_area_strips_give() {
        // Random pieces across one pixel (many crossing each other), with windings entering
        // from the left: cut into cells (as many pieces make it) or by strips alone (a cell
        // at the last depth is not cut), the same area to rounding.
        let mut rnd = xorshift(0x2545_f491_4f6c_dd1d);
        for n in [40, 120, 400] {
            for rule in [FillRule::NonZero, FillRule::EvenOdd] {
                let lines: Vec<CellLine> = (0..n)
                    .map(|_| {
                        let (ya, yb) = (rnd() * 0.5, 0.5 + rnd() * 0.5);
                        let w = if rnd() < 0.5 { 1 } else { -1 };
                        CellLine::new(rnd(), ya, rnd(), yb, w)
                    })
                    .collect();
                let entering = [(f64::NEG_INFINITY, 1), (0.3, -1), (0.6, 2)];
                let cells = cell_area(&lines, &entering, rule, (0.0, 1.0, 0.0, 1.0), 0);
                let strips = cell_area(&lines, &entering, rule, (0.0, 1.0, 0.0, 1.0), CELL_DEPTH);
                assert!(
                    (cells - strips).abs() < 1e-9,
                    "{n} {rule:?}: {cells} {strips}"
                );
                assert!(cells > 0.05 && cells < 0.999, "{n} {rule:?}: {cells}");
            }
        }
    }

    #[test]
    fn pieces_on_a_cells_edges_count_as_pieces_just_inside_them() {
        // Many vertical pieces on the left and right edges of a pixel with random ones across
        // it: folded into the entering winding (left) or left out (right), the area is the one
        // the strips give with each edge piece moved 10⁻¹² inside the pixel.
        let mut rnd = xorshift(0x9e37_79b9_7f4a_7c15);
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let (mut on, mut inside) = (Vec::new(), Vec::new());
            for i in 0..300 {
                let (ya, yb) = (rnd() * 0.5, 0.5 + rnd() * 0.5);
                let w = if rnd() < 0.5 { 1 } else { -1 };
                if i % 10 == 0 {
                    let l = CellLine::new(rnd(), ya, rnd(), yb, w);
                    on.push(l);
                    inside.push(l);
                } else {
                    let (x, moved) = if i % 2 == 0 {
                        (0.0, 1e-12)
                    } else {
                        (1.0, 1.0 - 1e-12)
                    };
                    on.push(CellLine::new(x, ya, x, yb, w));
                    inside.push(CellLine::new(moved, ya, moved, yb, w));
                }
            }
            let entering = [(f64::NEG_INFINITY, 1)];
            let cell = (0.0, 1.0, 0.0, 1.0);
            let folded = cell_area(&on, &entering, rule, cell, 0);
            let strips = cell_area(&inside, &entering, rule, cell, CELL_DEPTH);
            assert!(
                (folded - strips).abs() < 1e-9,
                "{rule:?}: {folded} {strips}"
            );
            assert!(folded > 0.01 && folded < 0.99, "{rule:?}: {folded}");
        }
    }

    #[test]
    fn crossing_pieces_in_one_pixel() {
        // An X inside pixel 0: "\" going down (+1) and "/" going down (+1). Windings left to
        // right: 0, 1, 2 in the middle band... under even-odd the region between is odd.
        let a = Piece {
            contour: 0,
            index: 0,
            ..Piece::local(0.0, 0.0, 1.0, 1.0, 1.0, 4.0)
        };
        let b = Piece {
            contour: 1,
            index: 5,
            ..Piece::local(1.0, 0.0, 0.0, 1.0, 1.0, 4.0)
        };
        let mut out = Vec::new();
        cluster_coverage(
            &[a, b],
            &[],
            FillRule::NonZero,
            0,
            1,
            &mut out,
            &mut ClusterBuffers::default(),
        );
        // Right of both lines is winding 2 (inside), between them winding 1 (inside), left 0.
        // Inside area of pixel 0 = everything right of the leftmost line = 1 − 1/4 = 0.75.
        assert!((out[0] - 0.75).abs() < 1e-6, "{out:?}");
        let mut out = Vec::new();
        cluster_coverage(
            &[a, b],
            &[],
            FillRule::EvenOdd,
            0,
            1,
            &mut out,
            &mut ClusterBuffers::default(),
        );
        // Odd only between the lines: top and bottom triangles, 0.5 in all.
        assert!((out[0] - 0.5).abs() < 1e-6, "{out:?}");
    }
}
