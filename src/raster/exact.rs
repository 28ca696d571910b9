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
pub(super) fn raw_is_exact(
    cluster: &[Piece],
    breaks: &[(f64, i32)],
    rule: FillRule,
    sc: &mut SafeScratch,
) -> bool {
    if let Some(known) = quick_verdict(cluster) {
        return known;
    }
    // Runs of consecutive same-direction pieces (horizontal pieces join any run).
    let SafeScratch {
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
pub(super) fn quick_verdict(cluster: &[Piece]) -> Option<bool> {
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
pub(super) struct SafeScratch {
    runs: Vec<Run>,
    order: Vec<usize>,
    ys: Vec<f32>,
    ev: Vec<(f32, bool, f32)>,
}

/// A run of consecutive pieces of one contour going one way.
#[derive(Clone, Copy, Debug)]
pub(super) struct Run {
    contour: u32,
    last: u32,
    dir: f32,
    xmin: f32,
    xmax: f32,
    ya: f32,
    yb: f32,
}

/// Merge unsorted break points `added` into the sorted `breaks` (`added` is sorted in place).
pub(super) fn merge_breaks(breaks: &mut Vec<(f64, i32)>, added: &mut [(f64, i32)]) {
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
pub(super) struct Scratch {
    lines: Vec<L>,
    ys: Vec<f64>,
    order: Vec<(f64, f64, f64, i32)>,
    breaks: Vec<(f64, i32)>,
    added: Vec<(f64, i32)>,
    acc: Vec<f32>,
    active: Vec<usize>,
}

/// A piece in f64: `x(y) = xa + (y − ya)·k`.
#[derive(Clone, Copy, Debug)]
struct L {
    xa: f64,
    ya: f64,
    xb: f64,
    yb: f64,
    k: f64,
    w: i32,
}

impl L {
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
#[allow(clippy::too_many_arguments)]
pub(super) fn cluster_coverage(
    cluster: &[Piece],
    entering: &[(f64, i32)],
    rule: FillRule,
    c0: usize,
    c1: usize,
    out: &mut Vec<f32>,
    scratch: &mut Scratch,
) {
    let Scratch {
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
            let k = (xb - xa) / (yb - ya);
            // The y-range where the piece is inside [xl, xr].
            let (mut lo, mut hi) = (ya, yb);
            if xa != xb {
                let (t0, t1) = (ya + (xl - xa) / k, ya + (xr - xa) / k);
                lo = lo.max(t0.min(t1));
                hi = hi.min(t0.max(t1));
            }
            if hi <= lo {
                continue;
            }
            let l = L {
                xa,
                ya,
                xb,
                yb,
                k,
                w: p.dir as i32,
            };
            let (x0, x1) = (l.x(lo).clamp(xl, xr), l.x(hi).clamp(xl, xr));
            let kk = if hi > lo { (x1 - x0) / (hi - lo) } else { 0.0 };
            lines.push(L {
                xa: x0,
                ya: lo,
                xb: x1,
                yb: hi,
                k: kk,
                w: l.w,
            });
            ys.push(lo);
            ys.push(hi);
        }
        for &(y, _) in breaks.iter() {
            if y > 0.0 && y < 1.0 {
                ys.push(y);
            }
        }
        for i in 0..lines.len() {
            for j in i + 1..lines.len() {
                let (a, b) = (&lines[i], &lines[j]);
                let (lo, hi) = (a.ya.max(b.ya), a.yb.min(b.yb));
                if hi <= lo {
                    continue;
                }
                let (dl, dh) = (a.x(lo) - b.x(lo), a.x(hi) - b.x(hi));
                if (dl < 0.0 && dh > 0.0) || (dl > 0.0 && dh < 0.0) {
                    ys.push(lo + (hi - lo) * (dl / (dl - dh)));
                }
            }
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
        // The winding entering the next column adds this column's pieces.
        added.clear();
        for l in lines.iter() {
            added.push((l.ya, l.w));
            added.push((l.yb, -l.w));
        }
        merge_breaks(breaks, added);
        g0 = g1 + 1;
    }
}

/// Clusters up to this many pieces are computed in one sweep over all their columns; larger
/// ones a column at a time (bounded work per column).
const SMALL_CLUSTER: usize = 24;

#[cfg(test)]
mod tests {
    use super::*;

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
            &mut Scratch::default(),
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
            &mut Scratch::default(),
        );
        // Odd only between the lines: top and bottom triangles, 0.5 in all.
        assert!((out[0] - 0.5).abs() < 1e-6, "{out:?}");
    }
}
