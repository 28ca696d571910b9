//! Windings: rays cast for each contour's seed, carried along the contour, and the pieces
//! where the rule's inside meets its outside.

use super::*;

/// The second part of [`boundary`], after [`prepare`] (grid step `back`): the pieces under
/// `rule`, walking round each contour.
pub(super) fn emit_boundary(
    rule: FillRule,
    scratch: &mut Buffers,
    back: f64,
    mut emit: impl FnMut(Point, Point, bool),
) -> Result<(), Refused> {
    let fill = |w: i64| match rule {
        FillRule::NonZero => w != 0,
        FillRule::EvenOdd => w & 1 != 0,
    };
    let Buffers {
        q,
        contours,
        first_hit,
        along,
        seeds,
        ..
    } = scratch;
    let unit = |p: GridPoint| Point::new(p.0 as f64 * back, p.1 as f64 * back);
    let on = |i: usize| &along[first_hit[i] as usize..first_hit[i + 1] as usize];
    // Each contour: the winding left of one line from a ray cast, then around.
    for (&(first, last), &seed) in contours.iter().zip(seeds.iter()) {
        let (first, last) = (first as usize, last as usize);
        let Some((s, w_ray)) = seed else {
            // Horizontal lines only: no area.
            continue;
        };
        // The ray sees the side left of the midpoint in x: the line's left for a line going
        // down, its right for one going up.
        let mut w = if q[s + 1].1 > q[s].1 {
            w_ray
        } else {
            w_ray - 1
        };
        for h in on(s) {
            if h.0 < 0.5 {
                w -= h.1 as i64;
            }
        }
        let start = w;
        // Every piece in its line's direction, with the side the inside is on: consecutive
        // ones join end to end, whichever side they bound (a sink then needs no jump between
        // them).
        let mut piece = |a: Point, b: Point, w: i64| {
            let (left, right) = (fill(w), fill(w + 1));
            if left != right {
                emit(a, b, right);
            }
        };
        for l in (s..last).chain(first..s) {
            let mut from = unit(q[l]);
            for h in on(l) {
                piece(from, h.2, w);
                from = h.2;
                w += h.1 as i64;
            }
            piece(from, unit(q[l + 1]), w);
        }
        if w != start {
            return Err(Refused);
        }
    }
    Ok(())
}

impl Buffers {
    /// Per contour, a sloped line and the winding just left (in x) of its midpoint, by rays to
    /// the left cast all at once (`None` for a contour of horizontal lines only): each line is
    /// tested against the midpoints level with it only (sorted by height), so that many small
    /// contours cost little. A midpoint on another line takes the contour's next sloped line
    /// (one ray of its own); a contour with none left, or more than [`MAX_RAY_TESTS`] tests in
    /// all, refuses.
    /// The seeds and midpoints come from [`Buffers::levels`], which must see the final grid.
    pub(super) fn seeds(&mut self) -> Result<(), Refused> {
        let Buffers {
            q,
            contours,
            seeds,
            level,
            ..
        } = self;
        let mut tests = 0usize;
        let mut lost = false;
        for &(first, last) in contours.iter() {
            for e in first as usize..last as usize {
                let (e0, e1) = (q[e], q[e + 1]);
                let (lo, hi) = (e0.1.min(e1.1), e0.1.max(e1.1));
                let from = level.partition_point(|&(m, ..)| m.1 < lo);
                for &(m, s, c) in level[from..].iter().take_while(|&&(m, ..)| m.1 <= hi) {
                    tests += 1;
                    let Some((_, w)) = &mut seeds[c as usize] else {
                        continue;
                    };
                    if e == s as usize {
                        continue;
                    }
                    match ray_step(e0, e1, m) {
                        Some(d) => *w += d,
                        None => {
                            seeds[c as usize] = None;
                            lost = true;
                        }
                    }
                }
            }
            if tests > MAX_RAY_TESTS {
                return Err(Refused);
            }
        }
        if lost {
            // A midpoint on another line: the contour's other sloped lines, one ray each.
            for (c, &(first, last)) in contours.iter().enumerate() {
                let (first, last) = (first as usize, last as usize);
                if seeds[c].is_some() || (first..last).all(|s| q[s].1 == q[s + 1].1) {
                    continue;
                }
                let found = (first..last)
                    .filter(|&s| q[s].1 != q[s + 1].1)
                    .find_map(|s| ray(q, contours, s).map(|w| (s, w)));
                seeds[c] = Some(found.ok_or(Refused)?);
                tests += q.len() * (last - first);
                if tests > MAX_RAY_TESTS {
                    return Err(Refused);
                }
            }
        }
        Ok(())
    }

    /// Each contour's first sloped line (`seeds`, windings 0) and the midpoints of those lines
    /// by height (`level`).
    pub(super) fn levels(&mut self) {
        let Buffers {
            q,
            contours,
            seeds,
            level,
            ..
        } = self;
        seeds.clear();
        level.clear();
        for (c, &(first, last)) in contours.iter().enumerate() {
            let s = (first as usize..last as usize).find(|&s| q[s].1 != q[s + 1].1);
            seeds.push(s.map(|s| (s, 0)));
            if let Some(s) = s {
                let m = ((q[s].0 + q[s + 1].0) / 2, (q[s].1 + q[s + 1].1) / 2);
                level.push((m, s as u32, c as u32));
            }
        }
        level.sort_unstable_by_key(|&(m, ..)| m.1);
    }

    /// Whether [`Buffers::seeds`] would take more than `limit` line-and-midpoint tests: at once
    /// when every line against every midpoint is within it (a few contours), else counted by
    /// two binary searches a line.
    pub(super) fn too_many_ray_tests(&mut self, limit: usize) -> bool {
        self.levels();
        let (q, level) = (&self.q, &self.level);
        if level.len().saturating_mul(q.len()) <= limit {
            return false;
        }
        let mut tests = 0;
        for &(first, last) in &self.contours {
            for e in first as usize..last as usize {
                let (lo, hi) = (q[e].1.min(q[e + 1].1), q[e].1.max(q[e + 1].1));
                tests += level.partition_point(|&(m, ..)| m.1 <= hi)
                    - level.partition_point(|&(m, ..)| m.1 < lo);
            }
        }
        tests > limit
    }
}

/// What line `e0 → e1` adds to the winding just left (in x) of `m` seen by a ray to the left (a
/// line counts when the ray's height is in `[min y, max y)` of it); `None` when `m` lies on it.
#[inline(always)]
pub(super) fn ray_step(e0: GridPoint, e1: GridPoint, m: GridPoint) -> Option<i64> {
    if (e0.1 < m.1 && e1.1 < m.1) || (e0.1 > m.1 && e1.1 > m.1) {
        return Some(0);
    }
    let o = orient(e0, e1, m);
    if o == 0 && meet(&span(e0, e1), &[m.0, m.1, m.0, m.1]) {
        return None;
    }
    Some(if e0.1 <= m.1 && m.1 < e1.1 {
        // Going down: `m` is right of it when `o < 0`.
        i64::from(o < 0)
    } else if e1.1 <= m.1 && m.1 < e0.1 {
        -i64::from(o > 0)
    } else {
        0
    })
}

/// The most line-and-midpoint tests the ray casts may take, those of contours whose first
/// midpoint lies on another line included (each casts a ray of its own); past them the
/// polygon is drawn another way.
pub(super) const MAX_RAY_TESTS: usize = 1 << 26;

/// The most ray tests a polygon may need per line (plus 2¹⁶), counted before anything else:
/// past them (many small contours side by side) the per-pixel road is cheaper.
pub(crate) const RAY_TESTS_PER_LINE: usize = 16;

/// The winding just left (in x) of line `s`'s midpoint, by a ray to the left (a line counts
/// when the ray's height is in `[min y, max y)` of it); `None` when the midpoint lies on another
/// line.
pub(super) fn ray(q: &[GridPoint], contours: &[(u32, u32)], s: usize) -> Option<i64> {
    let (a, b) = (q[s], q[s + 1]);
    let m = ((a.0 + b.0) / 2, (a.1 + b.1) / 2);
    let mut w = 0i64;
    for &(first, last) in contours {
        for e in (first as usize..last as usize).filter(|&e| e != s) {
            w += ray_step(q[e], q[e + 1], m)?;
        }
    }
    Some(w)
}
