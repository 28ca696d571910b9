//! The exact quadratics of proved outlines: each monotone arc integrated through the pixel
//! edges it crosses, without chords.

use super::*;

/// An arc's crossings are solved for first and merged when it crosses from `MERGE_FROM` pixel
/// edges, and fewer than `MERGE_EDGES` each way ([`ProvedSink::monotone_quad`]); otherwise each
/// is solved for once the one before it is crossed (docs/performance.md has the figures).
pub(super) const MERGE_FROM: usize = 3;
pub(super) const MERGE_EDGES: usize = 33;

impl<const MARK: bool> ProvedSink<'_, MARK> {
    /// The quadratic from the current point `p0` through `p1` to `p2`, all three inside the
    /// image, accumulated exactly, without chords: cut where it turns in x or y into monotone
    /// pieces, each walked through the pixels it crosses (the parameter of each pixel edge
    /// crossed solved for), and each pixel given the exact area and cover of the arc inside it.
    #[inline(never)]
    pub(super) fn quad_exact(&mut self, p0: Point, p1: Point, p2: Point) {
        // Most curves of a font are monotone already (their control points at the extrema).
        let monotone = |a: f64, b: f64, c: f64| (b - a) * (c - b) >= 0.0;
        if monotone(p0.x, p1.x, p2.x) && monotone(p0.y, p1.y, p2.y) {
            self.monotone_quad(p0, p1, p2);
            return;
        }
        // Where x′ and y′ vanish inside (0, 1).
        let turn = |a: f64, b: f64, c: f64| {
            let den = a - 2.0 * b + c;
            let t = (a - b) / den;
            if den != 0.0 && t > 0.0 && t < 1.0 {
                t
            } else {
                2.0
            }
        };
        let (tx, ty) = (turn(p0.x, p1.x, p2.x), turn(p0.y, p1.y, p2.y));
        let (t1, t2) = (tx.min(ty), tx.max(ty));
        let split = |q0: Point, q1: Point, q2: Point, t: f64| {
            let a = q0.lerp(q1, t);
            let b = q1.lerp(q2, t);
            let m = a.lerp(b, t);
            ((q0, a, m), (m, b, q2))
        };
        if t1 < 1.0 {
            let (first, rest) = split(p0, p1, p2, t1);
            self.monotone_quad(first.0, first.1, first.2);
            if t2 < 1.0 && t2 > t1 {
                let u = (t2 - t1) / (1.0 - t1);
                let (second, third) = split(rest.0, rest.1, rest.2, u);
                self.monotone_quad(second.0, second.1, second.2);
                self.monotone_quad(third.0, third.1, third.2);
            } else {
                self.monotone_quad(rest.0, rest.1, rest.2);
            }
        } else {
            self.monotone_quad(p0, p1, p2);
        }
    }

    /// A quadratic monotone in x and y from the current point to `q2`, into the pixels it
    /// crosses (see [`ProvedSink::quad_exact`]).
    #[inline(always)]
    pub(super) fn monotone_quad(&mut self, q0: Point, q1: Point, q2: Point) {
        let b = (q2.x as f32, q2.y as f32);
        let (r0, c0) = (self.cr, self.cc);
        let (rb, cb) = (idx(b.1), idx(b.0));
        self.cur = b;
        (self.cr, self.cc) = (rb, cb);
        // x(t) = ax t² + bx t + q0.x, likewise y; both relative to q0.
        let (ax, bx) = (q0.x - 2.0 * q1.x + q2.x, 2.0 * (q1.x - q0.x));
        let (ay, by) = (q0.y - 2.0 * q1.y + q2.y, 2.0 * (q1.y - q0.y));
        // ∫ (x − q0.x) dy from 0 to t.
        let g = |t: f64| {
            t * t * (t * (0.5 * ax * ay * t + (ax * by + 2.0 * bx * ay) / 3.0) + 0.5 * bx * by)
        };
        let yat = |t: f64| (ay * t + by) * t;
        // The parameter where the coordinate a t² + b t reaches e (monotone: one root in
        // [0, 1], taken without cancellation).
        let root = |a: f64, b: f64, e: f64| {
            let s = if a + b >= 0.0 { 1.0 } else { -1.0 };
            let d = (b * b + 4.0 * a * e).max(0.0);
            let den = b + s * d.sqrt();
            if den != 0.0 {
                2.0 * e / den
            } else {
                0.0
            }
        };
        let (mut cols, mut rows) = (c0.abs_diff(cb), r0.abs_diff(rb));
        let (right, down) = (cb > c0, rb > r0);
        let (mut r, mut c) = (r0, c0);
        let mut first = true;
        // The parameters of the next vertical and horizontal pixel edges crossed (∞: none
        // left), each solved for again only once crossed.
        let col_edge = |c: usize, cols: usize| {
            if cols == 0 {
                return f64::INFINITY;
            }
            let e = if right { (c + 1) as f64 } else { c as f64 };
            root(ax, bx, e - q0.x)
        };
        let row_edge = |r: usize, rows: usize| {
            if rows == 0 {
                return f64::INFINITY;
            }
            let e = if down { (r + 1) as f64 } else { r as f64 };
            root(ay, by, e - q0.y)
        };
        // The piece from the last cut (its parameter, height and integral in `at`) to the
        // next edge's parameter `tn`, inside cell (r, c), kept in order along the curve (the
        // edges' parameters are rounded); the new cut's values returned.
        #[inline(always)]
        fn cut<const M: bool>(
            sink: &mut ProvedSink<'_, M>,
            first: bool,
            (r, c): (usize, usize),
            (tn, x0): (f64, f64),
            at: (f64, f64, f64),
            arc: (impl Fn(f64) -> f64, impl Fn(f64) -> f64),
        ) -> (f64, f64, f64) {
            let tn = tn.max(at.0).min(1.0);
            let (yn, gn) = (arc.0(tn), arc.1(tn));
            let d = yn - at.1;
            sink.arc_piece(first, (r, c), d, (gn - at.2) + (x0 - c as f64) * d);
            (tn, yn, gn)
        }
        let mut at = (0.0f64, 0.0f64, 0.0f64);
        if cols + rows >= MERGE_FROM && cols < MERGE_EDGES && rows < MERGE_EDGES {
            // Every crossing solved for first (none waits for another), then the two sorted
            // lists merged, the step chosen without a branch: its choice then only moves
            // indices, and no prediction is needed to go on.
            let (mut tx, mut ty) = ([f64::INFINITY; MERGE_EDGES], [f64::INFINITY; MERGE_EDGES]);
            for (k, v) in tx[..cols].iter_mut().enumerate() {
                let e = if right { c0 + 1 + k } else { c0 - k };
                *v = root(ax, bx, e as f64 - q0.x);
            }
            for (k, v) in ty[..rows].iter_mut().enumerate() {
                let e = if down { r0 + 1 + k } else { r0 - k };
                *v = root(ay, by, e as f64 - q0.y);
            }
            let (dc, dr) = (
                if right { 1 } else { usize::MAX },
                if down { 1 } else { usize::MAX },
            );
            let (mut i, mut j) = (0, 0);
            for _ in 0..cols + rows {
                let (a, b) = (tx[i], ty[j]);
                let col_step = a <= b;
                at = cut(self, first, (r, c), (a.min(b), q0.x), at, (yat, g));
                first = false;
                let (sc, sr) = (usize::from(col_step), usize::from(!col_step));
                (i, j) = (i + sc, j + sr);
                c = c.wrapping_add(dc & sc.wrapping_neg());
                r = r.wrapping_add(dr & sr.wrapping_neg());
            }
        } else {
            let (mut tcx, mut tcy) = (col_edge(c, cols), row_edge(r, rows));
            while cols + rows > 0 {
                let col_step = tcx <= tcy;
                at = cut(self, first, (r, c), (tcx.min(tcy), q0.x), at, (yat, g));
                first = false;
                if col_step {
                    cols -= 1;
                    c = if right { c + 1 } else { c - 1 };
                    tcx = col_edge(c, cols);
                } else {
                    rows -= 1;
                    r = if down { r + 1 } else { r - 1 };
                    tcy = row_edge(r, rows);
                }
            }
        }
        let d = q2.y - q0.y - at.1;
        self.arc_piece(first, (r, c), d, (g(1.0) - at.2) + (q0.x - c as f64) * d);
    }

    /// A piece of an arc inside cell `(r, c)`, of height `d` and with `dxm` = ∫ (x − c) dy
    /// along it: added to the pending pixel when `first` (the cell is the current point's),
    /// else the cell's own pixel, which becomes the pending one (none below the image).
    #[inline(always)]
    pub(super) fn arc_piece(&mut self, first: bool, (r, c): (usize, usize), d: f64, dxm: f64) {
        if first {
            self.pa += (d - dxm) as f32;
            self.pb += dxm as f32;
        } else {
            self.flush();
            self.pr = if r < self.grid.height { r } else { usize::MAX };
            (self.pc, self.pa, self.pb) = (c, (d - dxm) as f32, dxm as f32);
        }
    }
}
