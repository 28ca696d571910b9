//! Finding where lines cross: chains halved, or tiles of line boxes, and the exact test.

use super::*;

/// Tiles over boxes, for [`overlapping_pairs`]: their starts in `order`, and the boxes in each.
#[derive(Clone, Debug, Default)]
pub(super) struct Tiles {
    pub(super) starts: Vec<u32>,
    pub(super) fill_at: Vec<u32>,
    pub(super) order: Vec<Entry>,
    /// Each box's tiles, `[x0, y0, x1, y1]`.
    pub(super) ranges: Vec<[u32; 4]>,
    /// Pairs of positions in `order` (or the boxes) to test, gathered.
    pub(super) pairs: Vec<(u32, u32)>,
}

/// Every pair `i < j` of boxes that overlap and are of different groups (`group(i)`), once
/// each: all pairs for a few boxes, else from tiles (of a power of two on each side, about one
/// per box), each pair in the first tile both boxes cover. The pairs are gathered without a
/// branch each (which box pairs overlap no branch predicts) and go to `f` in chunks of about
/// [`PAIRS_CHUNK`], `f(entries, pairs)`, as positions `(a, b)` in `entries`, so that `f` can
/// test them in one long loop too.
///
/// Long (some 130 lines) because the tiles' counting, filling and visiting share their buffers
/// and bounds, and the visit is one branch-free loop.
pub(super) fn overlapping_pairs(
    boxes: &mut [Entry],
    t: &mut Tiles,
    mut f: impl FnMut(&[Entry], &[(u32, u32)]) -> Result<(), Refused>,
) -> Result<(), Refused> {
    let n = boxes.len();
    if n <= 64 {
        return all_pairs(boxes, &mut t.pairs, f);
    }
    let (mut lo, mut hi) = ((i32::MAX, i32::MAX), (i32::MIN, i32::MIN));
    for e in boxes.iter() {
        let b = &e.bx;
        lo = (lo.0.min(b[0]), lo.1.min(b[1]));
        hi = (hi.0.max(b[2]), hi.1.max(b[3]));
    }
    let side = ((n as f64).sqrt().ceil() as i32).clamp(1, 4096);
    let shift = |extent: i32| {
        let mut s = 0;
        while (extent >> s) >= side {
            s += 1;
        }
        s
    };
    let (sx, sy) = (shift(hi.0 - lo.0), shift(hi.1 - lo.1));
    let cols = ((hi.0 - lo.0) >> sx) as usize + 1;
    let rows = ((hi.1 - lo.1) >> sy) as usize + 1;
    let Tiles {
        starts,
        fill_at,
        order,
        ranges,
        pairs,
    } = t;
    ranges.clear();
    for e in boxes.iter_mut() {
        let b = &e.bx;
        let r = [
            ((b[0] - lo.0) >> sx) as u32,
            ((b[1] - lo.1) >> sy) as u32,
            ((b[2] - lo.0) >> sx) as u32,
            ((b[3] - lo.1) >> sy) as u32,
        ];
        e.first = [r[0] as u16, r[1] as u16];
        ranges.push(r);
    }
    // Long lines cover many tiles: past 2²¹ entries and a few a box, memory and time would grow
    // with lines times tiles (a star of thousands of points), and the caller draws the polygon
    // another way.
    let entries: usize = ranges
        .iter()
        .map(|r| (r[2] - r[0] + 1) as usize * (r[3] - r[1] + 1) as usize)
        .sum();
    if entries > MAX_ENTRIES_PER_BOX * n + (1 << 21) {
        return Err(Refused);
    }
    starts.clear();
    starts.resize(cols * rows + 1, 0);
    for r in ranges.iter() {
        for ty in r[1] as usize..=r[3] as usize {
            let row = ty * cols + 1;
            for c in &mut starts[row + r[0] as usize..=row + r[2] as usize] {
                *c += 1;
            }
        }
    }
    // The pairs the tiles would visit: past all pairs once (large boxes, each pair met in many
    // tiles), all pairs it is; past MAX_VISITS either way, another road.
    let visits: u64 = starts
        .iter()
        .map(|&k| k as u64 * (k as u64).saturating_sub(1) / 2)
        .sum();
    let every = n as u64 * (n as u64 - 1) / 2;
    if visits.min(every) > MAX_VISITS {
        return Err(Refused);
    }
    if every <= visits {
        return all_pairs(boxes, pairs, f);
    }
    for i in 1..starts.len() {
        starts[i] += starts[i - 1];
    }
    // Each tile's entries in a row of their own: the pair loop then reads memory in order.
    // Every slot is filled below, once.
    unzeroed(order, starts[cols * rows] as usize);
    fill_at.clear();
    fill_at.extend_from_slice(starts);
    for (r, &e) in ranges.iter().zip(boxes.iter()) {
        for ty in r[1] as usize..=r[3] as usize {
            let row = ty * cols;
            for c in &mut fill_at[row + r[0] as usize..=row + r[2] as usize] {
                order[*c as usize] = e;
                *c += 1;
            }
        }
    }
    // Room for a chunk and the pairs of one box after it.
    let longest = starts.windows(2).map(|s| s[1] - s[0]).max().unwrap_or(0) as usize;
    unzeroed(pairs, PAIRS_CHUNK + longest);
    let mut w = 0;
    for ty in 0..rows {
        for tx in 0..cols {
            let at = ty * cols + tx;
            let (s0, s1) = (starts[at] as usize, starts[at + 1] as usize);
            let (tx, ty) = (tx as u16, ty as u16);
            // Of different groups, tested in the first tile both cover only, boxes
            // overlapping.
            let keep = |a: &Entry, b: &Entry| {
                (a.group != b.group)
                    & (a.first[0].max(b.first[0]) == tx)
                    & (a.first[1].max(b.first[1]) == ty)
                    & a.meets(b)
            };
            for k in s0..s1 {
                let a = &order[k];
                for (m, b) in order[k + 1..s1].iter().enumerate() {
                    pairs[w] = (k as u32, (k + 1 + m) as u32);
                    w += usize::from(keep(a, b));
                }
                if w >= PAIRS_CHUNK {
                    f(order, &pairs[..w])?;
                    w = 0;
                }
            }
        }
    }
    f(order, &pairs[..w])
}

/// [`overlapping_pairs`] over all pairs of boxes.
pub(super) fn all_pairs(
    boxes: &[Entry],
    pairs: &mut Vec<(u32, u32)>,
    mut f: impl FnMut(&[Entry], &[(u32, u32)]) -> Result<(), Refused>,
) -> Result<(), Refused> {
    // Every pair of a few boxes, or a chunk and one box's.
    let n = boxes.len();
    unzeroed(pairs, (n * n.saturating_sub(1) / 2).min(PAIRS_CHUNK + n));
    let mut w = 0;
    for (k, a) in boxes.iter().enumerate() {
        for (m, b) in boxes[k + 1..].iter().enumerate() {
            pairs[w] = (k as u32, (k + 1 + m) as u32);
            w += usize::from((a.group != b.group) & a.meets(b));
        }
        if w >= PAIRS_CHUNK {
            f(boxes, &pairs[..w])?;
            w = 0;
        }
    }
    f(boxes, &pairs[..w])
}

/// Make `v` `n` long without clearing what it holds (zeroing megabytes per fill costs): its
/// users write every entry before they read it.
pub(super) fn unzeroed<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        v.resize(n, T::default());
    } else {
        v.truncate(n);
    }
}

/// About how many pairs [`overlapping_pairs`] gives its test at a time (and holds).
pub(super) const PAIRS_CHUNK: usize = 4096;

/// The most pairs of boxes [`overlapping_pairs`] may look at (about 0.1 s).
pub(super) const MAX_VISITS: u64 = 1 << 26;

/// The most tiles a box of [`overlapping_pairs`] may cover on average, past 2²¹ entries in all
/// (32 bytes each).
pub(super) const MAX_ENTRIES_PER_BOX: usize = 4;

/// A box for [`overlapping_pairs`], on the grid (under 2²³, so in `i32`), with what its user
/// needs to test a pair without reading elsewhere: 32 bytes, two to a cache line.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Entry {
    pub(super) bx: [i32; 4],
    /// The first tile the box covers, `[x, y]` (set by [`overlapping_pairs`]; at most 4,096
    /// tiles a side).
    pub(super) first: [u16; 2],
    /// Boxes of one group are not paired.
    pub(super) group: u32,
    /// The box's number (under [`MAX_LINES`]) in the low 30 bits; for a line's box, which
    /// corners are its ends in the top two (bit 30: it runs towards lower x; bit 31: lower y).
    pub(super) id_tag: u32,
    /// A line's neighbour through its contour's start, else `u32::MAX`.
    pub(super) partner: u32,
}

/// The bits of [`Entry::id_tag`] holding the number.
pub(super) const ID_BITS: u32 = (1 << 30) - 1;

impl Entry {
    pub(super) fn new(bx: [i64; 4], id: u32, group: u32) -> Entry {
        debug_assert!(id <= ID_BITS);
        Entry {
            bx: bx.map(|v| v as i32),
            first: [0; 2],
            group,
            id_tag: id,
            partner: u32::MAX,
        }
    }

    #[inline(always)]
    pub(super) fn id(&self) -> u32 {
        self.id_tag & ID_BITS
    }

    /// Whether the boxes overlap (without a branch).
    #[inline(always)]
    pub(super) fn meets(&self, o: &Entry) -> bool {
        let (p, q) = (&self.bx, &o.bx);
        (p[0] <= q[2]) & (q[0] <= p[2]) & (p[1] <= q[3]) & (q[1] <= p[3])
    }

    /// A line's end points.
    #[inline(always)]
    pub(super) fn ends(&self) -> (GridPoint, GridPoint) {
        let b = self.bx.map(i64::from);
        let (fx, fy) = (self.id_tag & 1 << 30 != 0, self.id_tag & 1 << 31 != 0);
        let a = (if fx { b[2] } else { b[0] }, if fy { b[3] } else { b[1] });
        let e = (if fx { b[0] } else { b[2] }, if fy { b[1] } else { b[3] });
        (a, e)
    }
}

impl Buffers {
    /// Cut the contours' lines into chains monotone in x and in y (not across a contour's
    /// end, so that a chain's lines are numbered in a row).
    pub(super) fn chains(&mut self) {
        let Buffers {
            q,
            contours,
            chains,
            ..
        } = self;
        chains.clear();
        for (ci, &(first, last)) in contours.iter().enumerate() {
            let (mut k, last) = (first as usize, last as usize);
            while k < last {
                let sign = |k: usize| {
                    (
                        (q[k + 1].0 - q[k].0).signum(),
                        (q[k + 1].1 - q[k].1).signum(),
                    )
                };
                let (mut sx, mut sy) = sign(k);
                let mut e = k + 1;
                while e < last {
                    let (dx, dy) = sign(e);
                    if dx * sx < 0 || dy * sy < 0 {
                        break;
                    }
                    sx = if sx == 0 { dx } else { sx };
                    sy = if sy == 0 { dy } else { sy };
                    e += 1;
                }
                chains.push(MonotoneRun {
                    first: k as u32,
                    end: e as u32,
                    contour: ci as u32,
                });
                k = e;
            }
        }
    }

    /// Every crossing of two lines into `hits`.
    ///
    /// Up to [`MANY_LINES`] lines, by chains: no two lines of one chain meet (but neighbours,
    /// at their common point); for each pair of chains whose boxes overlap, runs of lines are
    /// halved until their boxes miss or single lines are left. More lines (paths crossing
    /// themselves all over), by tiles of the lines' own boxes.
    #[inline(never)]
    pub(super) fn crossings(&mut self, back: f64) -> Result<(), Refused> {
        self.hits.clear();
        if self.q.len() > self.many_lines.unwrap_or(MANY_LINES) {
            return self.crossings_of_lines(back);
        }
        self.chains();
        let Buffers {
            q,
            contours,
            chains,
            boxes,
            tiles,
            stack,
            hits,
            ..
        } = self;
        boxes.clear();
        boxes.extend(chains.iter().enumerate().map(|(k, c)| {
            Entry::new(
                span(q[c.first as usize], q[c.end as usize]),
                k as u32,
                k as u32,
            )
        }));
        let mut test = |a: &Entry, b: &Entry| -> Result<(), Refused> {
            let (ca, cb) = (&chains[a.id() as usize], &chains[b.id() as usize]);
            stack.clear();
            // Chains that follow one another meet at their common point, however far apart
            // they are otherwise: the two lines there are tested apart from the rest.
            let (f, l) = contours[ca.contour as usize];
            let run = |s: &mut Vec<_>, a0: u32, a1: u32, b0: u32, b1: u32| {
                if a0 < a1 && b0 < b1 {
                    s.push((a0, a1, b0, b1));
                }
            };
            if ca.contour != cb.contour {
                run(stack, ca.first, ca.end, cb.first, cb.end);
            } else if ca.end == cb.first || (cb.first == f && ca.end == l) {
                // `a`'s last line, then `b`'s first.
                run(stack, ca.first, ca.end - 1, cb.first, cb.end);
                run(stack, ca.end - 1, ca.end, cb.first + 1, cb.end);
            } else if cb.end == ca.first || (ca.first == f && cb.end == l) {
                run(stack, ca.first, ca.end, cb.first, cb.end - 1);
                run(stack, ca.first + 1, ca.end, cb.end - 1, cb.end);
            } else {
                run(stack, ca.first, ca.end, cb.first, cb.end);
            }
            while let Some((a0, a1, b0, b1)) = stack.pop() {
                let (a0, a1, b0, b1) = (a0 as usize, a1 as usize, b0 as usize, b1 as usize);
                if !meet(&span(q[a0], q[a1]), &span(q[b0], q[b1])) {
                    continue;
                }
                let (la, lb) = (a1 - a0, b1 - b0);
                if la == 1 && lb == 1 {
                    let c = (ca.contour == cb.contour).then(|| contours[ca.contour as usize]);
                    if !neighbours(a0, b0, c) {
                        cross((q[a0], q[a1]), (q[b0], q[b1]), a0, b0, back, hits)?;
                    }
                } else if la >= lb {
                    let m = ((a0 + a1) / 2) as u32;
                    stack.push((a0 as u32, m, b0 as u32, b1 as u32));
                    stack.push((m, a1 as u32, b0 as u32, b1 as u32));
                } else {
                    let m = ((b0 + b1) / 2) as u32;
                    stack.push((a0 as u32, a1 as u32, b0 as u32, m));
                    stack.push((a0 as u32, a1 as u32, m, b1 as u32));
                }
            }
            Ok(())
        };
        overlapping_pairs(boxes, tiles, |e, pairs| {
            for &(a, b) in pairs {
                test(&e[a as usize], &e[b as usize])?;
            }
            Ok(())
        })
    }

    /// [`Buffers::crossings`] by tiles of the lines' boxes (lines of one chain not tested).
    /// Each tile entry carries its line's end points, so that the tests read memory in order.
    pub(super) fn crossings_of_lines(&mut self, back: f64) -> Result<(), Refused> {
        self.chains();
        let Buffers {
            q,
            contours,
            chains,
            boxes,
            tiles,
            hits,
            meeting,
            ..
        } = self;
        boxes.clear();
        for (c, chain) in chains.iter().enumerate() {
            let (first, last) = contours[chain.contour as usize];
            for k in chain.first as usize..chain.end as usize {
                let (a, b) = (q[k], q[k + 1]);
                let mut e = Entry::new(span(a, b), k as u32, c as u32);
                e.id_tag |= u32::from(a.0 > b.0) << 30 | u32::from(a.1 > b.1) << 31;
                // The neighbour through the contour's start.
                e.partner = if k == first as usize {
                    last - 1
                } else if k + 1 == last as usize {
                    first
                } else {
                    u32::MAX
                };
                boxes.push(e);
            }
        }
        overlapping_pairs(boxes, tiles, |e, pairs| {
            // The pairs that meet or touch, without a branch each (a third or so of them
            // cross, which no branch predicts), then each of those through `cross`.
            unzeroed(meeting, pairs.len());
            let mut n = 0;
            for &(k, m) in pairs {
                let (a, b) = (&e[k as usize], &e[m as usize]);
                let ((a0, a1), (b0, b1)) = (a.ends(), b.ends());
                // Neighbours meet at their common point only (checked before).
                let near = (a.id().abs_diff(b.id()) == 1) | (a.partner == b.id());
                let (o1, o2) = (orient(a0, a1, b0), orient(a0, a1, b1));
                let (o3, o4) = (orient(b0, b1, a0), orient(b0, b1, a1));
                let apart = ((o1 > 0) & (o2 > 0))
                    | ((o1 < 0) & (o2 < 0))
                    | ((o3 > 0) & (o4 > 0))
                    | ((o3 < 0) & (o4 < 0));
                meeting[n] = (k, m);
                n += usize::from(!near & !apart);
            }
            for &(k, m) in &meeting[..n] {
                let (a, b) = (&e[k as usize], &e[m as usize]);
                cross(
                    a.ends(),
                    b.ends(),
                    a.id() as usize,
                    b.id() as usize,
                    back,
                    hits,
                )?;
            }
            Ok(())
        })
    }

    /// The crossings along each line, in order: `along[first_hit[i]..first_hit[i + 1]]`.
    #[inline(never)]
    pub(super) fn order_crossings(&mut self) {
        let Buffers {
            q,
            hits,
            first_hit,
            fill_at,
            along,
            ..
        } = self;
        let n = q.len();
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
        // Every slot is filled below, once.
        unzeroed(along, hits.len());
        for h in hits.iter() {
            let at = &mut fill_at[h.0 as usize];
            along[*at as usize] = (h.1, h.2, h.3);
            *at += 1;
        }
        for i in 0..n {
            let on = &mut along[first_hit[i] as usize..first_hit[i + 1] as usize];
            if on.len() > 1 {
                // t is in (0, 1): its bits order as its values.
                on.sort_unstable_by_key(|h| h.0.to_bits());
            }
        }
    }
}

/// Test lines `a` (number `i`) and `b` (number `j`), not neighbours: a proper crossing goes
/// into `hits` for both, as `(line, t, change of the winding beside the line there, point)`;
/// any other contact refuses.
#[inline(always)]
pub(super) fn cross(
    (a0, a1): (GridPoint, GridPoint),
    (b0, b1): (GridPoint, GridPoint),
    i: usize,
    j: usize,
    back: f64,
    hits: &mut Vec<(u32, f64, i8, Point)>,
) -> Result<(), Refused> {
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
        // Along one line: they meet when their extents overlap.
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
    let (x, y) = (a0.0 as f64, a0.1 as f64);
    let p = Point::new(
        (x + (a1.0 as f64 - x) * ta) * back,
        (y + (a1.1 as f64 - y) * ta) * back,
    );
    // Along `a`, the winding beside it changes by the sign of `d_a × d_b` (= o3 − o4).
    let d = if o3 > o4 { 1i8 } else { -1 };
    if hits.len() >= MAX_HITS {
        // Crossings beyond count (and memory): the row rasterizer takes them row by row.
        return Err(Refused);
    }
    hits.push((i as u32, ta, d, p));
    hits.push((j as u32, tb, -d, p));
    Ok(())
}
