//! Exact coverage where several boundary pieces share pixels in a row.

use super::accumulate::{accumulate, Piece};
use super::FillRule;

/// True when raw accumulation is exact for this cluster: one piece, two pieces joined at a
/// vertex, or a y-monotone run of consecutive edges of one contour. Each of these is one simple
/// chain, which separates exactly two adjacent winding numbers, and for two adjacent winding
/// numbers the integrated winding maps exactly to coverage under either rule.
pub(super) fn is_simple_chain(cluster: &[Piece]) -> bool {
    match cluster {
        [_] => true,
        [a, b] => a.contour == b.contour && a.index.abs_diff(b.index) <= 1,
        _ => {
            let c = cluster[0].contour;
            if cluster.iter().any(|p| p.contour != c) {
                return false;
            }
            // Non-horizontal pieces all in one direction: the chain is monotone in y.
            let mut dirs = cluster.iter().map(|p| p.dir).filter(|d| *d != 0.0);
            let d = dirs.next().unwrap_or(0.0);
            if dirs.any(|e| e != d) {
                return false;
            }
            let mut idx: Vec<u32> = cluster.iter().map(|p| p.index).collect();
            idx.sort_unstable();
            idx.windows(2).all(|w| w[1] == w[0] + 1)
        }
    }
}

/// Buffers reused across clusters and rows.
#[derive(Clone, Debug, Default)]
pub(super) struct Scratch {
    lines: Vec<L>,
    ys: Vec<f64>,
    acc: Vec<f32>,
    order: Vec<(f64, f64, f64, i32)>,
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

/// Exact coverage of columns `c0 ..= c1` for a cluster, given the pieces `left` of the row that
/// lie wholly left of it: the row is cut into sub-strips at every end point and crossing, the
/// winding entering each strip from the left is summed from `left`, the pieces of the strip are
/// ordered, and only the pieces where the rule's inside changes are integrated. Appends
/// `c1 − c0 + 1` values in `[0, 1]` to `out`.
#[allow(clippy::too_many_arguments)]
pub(super) fn cluster_coverage(
    cluster: &[Piece],
    left: &[Piece],
    rule: FillRule,
    c0: usize,
    c1: usize,
    out: &mut Vec<f32>,
    scratch: &mut Scratch,
) {
    let Scratch { lines, ys, acc, order } = scratch;
    lines.clear();
    lines.extend(cluster.iter().map(|p| {
        let (xa, ya, xb, yb) = (p.xa as f64, p.ya as f64, p.xb as f64, p.yb as f64);
        L { xa, ya, xb, yb, k: (xb - xa) / (yb - ya), w: p.dir as i32 }
    }));
    ys.clear();
    ys.push(0.0);
    ys.push(1.0);
    for l in lines.iter() {
        ys.push(l.ya);
        ys.push(l.yb);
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

    let n = c1 - c0 + 1;
    acc.clear();
    acc.resize(n + 2, 0.0);
    let w = (n + 1) as f32;
    for s in ys.windows(2) {
        let (s0, s1) = (s[0], s[1]);
        if s1 - s0 <= 1e-12 {
            continue;
        }
        order.clear();
        for l in lines.iter() {
            if l.ya <= s0 && l.yb >= s1 {
                order.push((l.x(s0), l.x(s1), 0.0, l.w));
            }
        }
        for o in order.iter_mut() {
            o.2 = o.0 + o.1;
        }
        order.sort_unstable_by(|a, b| a.2.total_cmp(&b.2).then(a.3.cmp(&b.3)));
        let mid = 0.5 * (s0 + s1);
        let mut wn: i32 = left
            .iter()
            .filter(|p| p.dir != 0.0 && (p.ya as f64) <= mid && (p.yb as f64) > mid)
            .map(|p| p.dir as i32)
            .sum();
        let mut was = inside(wn, rule);
        if was {
            // Inside from the cluster's left boundary on.
            accumulate(acc, &Piece::local(0.0, s0 as f32, 0.0, s1 as f32, 1.0, w));
        }
        for &(xs0, xs1, _, dw) in order.iter() {
            wn += dw;
            let now = inside(wn, rule);
            if now != was {
                let sign = if now { 1.0 } else { -1.0 };
                let p = Piece::local(
                    (xs0 - c0 as f64) as f32,
                    s0 as f32,
                    (xs1 - c0 as f64) as f32,
                    s1 as f32,
                    sign,
                    w,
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
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_pieces_in_one_pixel() {
        // An X inside pixel 0: "\" going down (+1) and "/" going down (+1). Windings left to
        // right: 0, 1, 2 in the middle band... under even-odd the region between is odd.
        let a = Piece { contour: 0, index: 0, ..Piece::local(0.0, 0.0, 1.0, 1.0, 1.0, 4.0) };
        let b = Piece { contour: 1, index: 5, ..Piece::local(1.0, 0.0, 0.0, 1.0, 1.0, 4.0) };
        let mut out = Vec::new();
        cluster_coverage(&[a, b], &[], FillRule::NonZero, 0, 1, &mut out, &mut Scratch::default());
        // Right of both lines is winding 2 (inside), between them winding 1 (inside), left 0.
        // Inside area of pixel 0 = everything right of the leftmost line = 1 − 1/4 = 0.75.
        assert!((out[0] - 0.75).abs() < 1e-6, "{out:?}");
        let mut out = Vec::new();
        cluster_coverage(&[a, b], &[], FillRule::EvenOdd, 0, 1, &mut out, &mut Scratch::default());
        // Odd only between the lines: top and bottom triangles, 0.5 in all.
        assert!((out[0] - 0.5).abs() < 1e-6, "{out:?}");
    }
}
