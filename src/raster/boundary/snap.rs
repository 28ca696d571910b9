//! Putting the points on the integer grid, where orientation tests are exact.

use super::*;

impl Buffers {
    /// Put the contours on the grid, repeated points dropped; the factor back to pixels.
    #[inline(never)]
    /// With `jitter`, each point then moves by up to that many grid steps on each axis, by a
    /// fixed function of its number.
    pub(super) fn quantize(
        &mut self,
        pts: &[Point],
        starts: &[usize],
        jitter: i64,
    ) -> Result<f64, Refused> {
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
        let grid = |p: Point| -> GridPoint { (2 * (p.x * scale) as i64, 2 * (p.y * scale) as i64) };
        let Buffers { q, contours, .. } = self;
        q.clear();
        q.reserve(pts.len() + starts.len());
        contours.clear();
        // A point's own move: splitmix64 of its number, into `-jitter ..= jitter` twice.
        let shake = |i: usize| -> GridPoint {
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
            let flat = |q: &[GridPoint]| q.iter().all(|&c| orient(q[0], q[1], c) == 0);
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
    pub(super) fn turns_back(&self) -> Result<(), Refused> {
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
}
