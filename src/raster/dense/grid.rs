//! The accumulation grid and its sweeps.

use super::*;

/// The accumulation buffers: signed area and cover per cell, rows of `width + 2` cells, and one
/// bit per cell that any line wrote to. Both are all zero between images: the sweep clears what
/// it reads, so nothing is cleared per image.
#[derive(Clone, Debug, Default)]
pub(super) struct Grid {
    pub(super) width: usize,
    pub(super) height: usize,
    pub(super) stride: usize,
    pub(super) words: usize,
    pub(super) acc: Vec<f32>,
    pub(super) bits: Vec<u64>,
    pub(super) wf: f32,
    pub(super) hf: f32,
    /// Set between `reset` and the sweep: an image left unfinished leaves cells to clear.
    pub(super) dirty: bool,
}

impl Grid {
    pub(super) fn reset(&mut self, width: u32, height: u32) {
        if self.dirty {
            self.clear();
        }
        self.dirty = true;
        let (w, h) = (width as usize, height as usize);
        self.width = w;
        self.height = h;
        self.stride = w + 2;
        self.words = (w + 2).div_ceil(64);
        self.wf = w as f32;
        self.hf = h as f32;
        // Growing only: the existing cells are zero already. Buffers left large by one big image
        // are given back when a much smaller one comes.
        let cells = self.stride * h;
        fit(&mut self.acc, cells);
        fit(&mut self.bits, self.words * h);
    }

    /// Zero everything (after a fallback, which does not sweep).
    pub(super) fn clear(&mut self) {
        self.dirty = false;
        self.acc.fill(0.0);
        self.bits.fill(0);
    }

    /// A point clamped into the image; NaN becomes 0.
    #[inline(always)]
    pub(super) fn clamp(&self, p: Point) -> (f32, f32) {
        clamp_point(p, self.wf, self.hf)
    }

    /// Accumulate a line (inside the image), counted `sign` times (1, or −1 for a line counted
    /// as if turned round); `row(r, xa, xb)` sees each row it crosses.
    ///
    /// With `MARK` the cells written are marked in `bits` (a sweep visits those only); without,
    /// the image is swept cell by cell ([`Grid::sweep_unmarked`]), which costs less for small
    /// images.
    #[inline(always)]
    pub(super) fn line<const MARK: bool>(
        &mut self,
        (x0, y0, x1, y1): (f32, f32, f32, f32),
        sign: f32,
        mut row: impl FnMut(usize, f32, f32),
    ) {
        if y0 == y1 {
            return;
        }
        let (dir, x0, y0, x1, y1) = if y0 < y1 {
            (sign, x0, y0, x1, y1)
        } else {
            (-sign, x1, y1, x0, y0)
        };
        let r0 = idx(y0);
        let r1 = ceil_idx(y1).min(self.height);
        if r0 + 1 >= r1 {
            // Within one row: the common case for short chords.
            self.cells::<MARK>(r0, x0, x1, (y1 - y0) * dir);
            row(r0, x0, x1);
            return;
        }
        if x0 == x1 {
            // Vertical (stems): one column and one split between its two cells in every row,
            // the values the general walk below would compute, without it.
            let c = idx(x0);
            let xm = x0 - fl(c);
            let (stride, words) = (self.stride, self.words);
            let mut put = |g: &mut Grid, r: usize, d: f32| {
                let at = r * stride + c;
                g.acc[at] += d - d * xm;
                g.acc[at + 1] += d * xm;
                if MARK {
                    mark(&mut g.bits[r * words..], c, c + 1);
                }
                row(r, x0, x0);
            };
            put(self, r0, (fl(r0 + 1) - y0) * dir);
            for r in r0 + 1..r1 - 1 {
                put(self, r, dir);
            }
            put(self, r1 - 1, (y1 - fl(r1 - 1)) * dir);
            return;
        }
        let k = (x1 - x0) / (y1 - y0);
        let (lo, hi) = if x0 < x1 { (x0, x1) } else { (x1, x0) };
        // The first row's part, whole rows, then the last row's part.
        let mut yb = fl(r0 + 1);
        let mut xa = x0;
        let mut xb = clamp_to(x0 + (yb - y0) * k, lo, hi);
        self.cells::<MARK>(r0, xa, xb, (yb - y0) * dir);
        row(r0, xa, xb);
        for r in r0 + 1..r1 - 1 {
            xa = xb;
            yb += 1.0;
            xb = clamp_to(x0 + (yb - y0) * k, lo, hi);
            self.cells::<MARK>(r, xa, xb, dir);
            row(r, xa, xb);
        }
        let r = r1 - 1;
        self.cells::<MARK>(r, xb, x1, (y1 - fl(r)) * dir);
        row(r, xb, x1);
    }

    /// Add the signed area and cover of a line piece crossing row `r` (from x `xa` to `xb`,
    /// signed height `d`): cell `c` gets the area right of the piece inside it, cell `c + 1` the
    /// rest, so that the row's prefix sum is the integrated winding. As in font-rs.
    #[inline(always)]
    pub(super) fn cells<const MARK: bool>(&mut self, r: usize, xa: f32, xb: f32, d: f32) {
        let (xl, xr) = if xa <= xb { (xa, xb) } else { (xb, xa) };
        let c0 = idx(xl);
        let c1 = ceil_idx(xr).max(c0);
        let acc = &mut self.acc[r * self.stride..(r + 1) * self.stride];
        if c1 <= c0 + 1 {
            // One cell (or a vertical line on a cell edge).
            let xm = 0.5 * (xl + xr) - fl(c0);
            acc[c0] += d - d * xm;
            acc[c0 + 1] += d * xm;
            if MARK {
                mark(&mut self.bits[r * self.words..], c0, c0 + 1);
            }
            return;
        }
        // A triangle in the first cell, trapezoids between, the complement in the last.
        let s = 1.0 / (xr - xl);
        let f0 = xl - fl(c0);
        let a0 = 0.5 * s * (1.0 - f0) * (1.0 - f0);
        let f1 = xr - fl(c1) + 1.0;
        let am = 0.5 * s * f1 * f1;
        acc[c0] += d * a0;
        if c1 == c0 + 2 {
            acc[c0 + 1] += d * (1.0 - a0 - am);
        } else {
            let a1 = s * (1.5 - f0);
            acc[c0 + 1] += d * (a1 - a0);
            for v in &mut acc[c0 + 2..c1 - 1] {
                *v += d * s;
            }
            let a2 = a1 + fl(c1 - c0 - 3) * s;
            acc[c1 - 1] += d * (1.0 - a2 - am);
        }
        acc[c1] += d * am;
        if MARK {
            mark(&mut self.bits[r * self.words..], c0, c1);
        }
    }

    /// Prefix sums over the written cells of each row into `out` (row-major `width × height`,
    /// zero on entry) under `rule`. Clears what it reads.
    /// Rows `r` where `wanted(r)` fails are only cleared.
    pub(super) fn sweep(&mut self, rule: FillRule, out: &mut [u8], wanted: impl Fn(usize) -> bool) {
        match rule {
            FillRule::NonZero => self.sweep_into(out, nonzero_u8, wanted),
            FillRule::EvenOdd => self.sweep_into(out, evenodd_u8, wanted),
        }
    }

    #[inline(always)]
    pub(super) fn sweep_into(
        &mut self,
        out: &mut [u8],
        cov: impl Fn(f32) -> u8 + Copy,
        wanted: impl Fn(usize) -> bool,
    ) {
        let w = self.width;
        for r in 0..self.height {
            if wanted(r) {
                self.sweep_row(r, &mut out[r * w..(r + 1) * w], cov);
            } else {
                self.clear_row(r);
            }
        }
        // Clean only now: a sweep cut short leaves the rest to clear on the next reset.
        self.dirty = false;
    }

    /// Prefix sums over every cell into `out` (row-major `width × height`) under the non-zero
    /// rule, for an image whose cells were not marked. Clears every cell.
    pub(super) fn sweep_unmarked(&mut self, out: &mut [u8]) {
        let (w, stride) = (self.width, self.stride);
        for (row, o) in self
            .acc
            .chunks_exact_mut(stride)
            .take(self.height)
            .zip(out.chunks_exact_mut(w))
        {
            prefix_row(&mut row[..w], o, nonzero_u8);
            row[w] = 0.0;
            row[w + 1] = 0.0;
        }
        self.dirty = false;
    }

    /// Zero the written cells of row `r`.
    pub(super) fn clear_row(&mut self, r: usize) {
        let (stride, words) = (self.stride, self.words);
        let acc = &mut self.acc[r * stride..(r + 1) * stride];
        for (k, word) in self.bits[r * words..(r + 1) * words].iter_mut().enumerate() {
            let mut b = *word;
            *word = 0;
            while b != 0 {
                acc[k * 64 + b.trailing_zeros() as usize] = 0.0;
                b &= b - 1;
            }
        }
    }

    /// The sweep one row at a time, into `sink`, for the rows `r` where `wanted(r)` holds.
    /// Runs of one value of at least [`RowSink::run_min`] pixels go out as runs, the rest as
    /// spans through `buf`. Every row is cleared.
    pub(super) fn sweep_spans(
        &mut self,
        rule: FillRule,
        buf: &mut Vec<u8>,
        wanted: impl Fn(usize) -> bool,
        sink: &mut impl RowSink,
    ) {
        match rule {
            FillRule::NonZero => self.spans_with(buf, wanted, sink, nonzero_u8),
            FillRule::EvenOdd => self.spans_with(buf, wanted, sink, evenodd_u8),
        }
    }

    #[inline(always)]
    pub(super) fn spans_with(
        &mut self,
        buf: &mut Vec<u8>,
        wanted: impl Fn(usize) -> bool,
        sink: &mut impl RowSink,
        cov: impl Fn(f32) -> u8,
    ) {
        let (w, stride, words) = (self.width, self.stride, self.words);
        let run_min = sink.run_min().max(1);
        buf.clear();
        buf.resize(w, 0);
        for r in 0..self.height {
            if !wanted(r) {
                self.clear_row(r);
                continue;
            }
            let acc = &mut self.acc[r * stride..(r + 1) * stride];
            let bits = &mut self.bits[r * words..(r + 1) * words];
            let y = r as u32;
            let mut sum = 0.0f32;
            // Pixels before `x` are done; `buf[from..x]` is the part not yet given out.
            let mut x = 0usize;
            let mut from = usize::MAX;
            for (k, word) in bits.iter_mut().enumerate() {
                let mut b = *word;
                *word = 0;
                while b != 0 {
                    let c = k * 64 + b.trailing_zeros() as usize;
                    b &= b - 1;
                    if c >= w {
                        // Past the last column: nothing visible.
                        acc[c] = 0.0;
                        continue;
                    }
                    let before = sum;
                    sum += acc[c];
                    acc[c] = 0.0;
                    if from == usize::MAX {
                        from = c;
                    } else if c > x {
                        // Pixels `x .. c` hold one value.
                        let v = cov(before);
                        if c - x >= run_min {
                            sink.span(y, from as u32, &buf[from..x]);
                            if v != 0 {
                                sink.run(y, x as u32, (c - x) as u32, v);
                            }
                            from = c;
                        } else {
                            buf[x..c].fill(v);
                        }
                    }
                    buf[c] = cov(sum);
                    x = c + 1;
                }
            }
            if from == usize::MAX {
                continue;
            }
            let v = cov(sum);
            if v == 0 || x == w {
                sink.span(y, from as u32, &buf[from..x]);
            } else if w - x >= run_min {
                sink.span(y, from as u32, &buf[from..x]);
                sink.run(y, x as u32, (w - x) as u32, v);
            } else {
                buf[x..w].fill(v);
                sink.span(y, from as u32, &buf[from..w]);
            }
        }
        // Clean only now: a sink that panics leaves the rows after it to the next reset.
        self.dirty = false;
    }

    /// Prefix sums over the blocks of 8 cells of row `r` that hold a written cell, into `o`
    /// (zero on entry); the runs between hold one value and are filled. Clears the cells it
    /// reads.
    #[inline(always)]
    pub(super) fn sweep_row(&mut self, r: usize, o: &mut [u8], cov: impl Fn(f32) -> u8 + Copy) {
        let (w, stride, words) = (self.width, self.stride, self.words);
        let acc = &mut self.acc[r * stride..(r + 1) * stride];
        let bits = &mut self.bits[r * words..(r + 1) * words];
        let mut sum = 0.0f32;
        // By the 8 cells of each byte of marks, as [`prefix_row`] cuts the row (unmarked cells
        // hold zero, so the sums are the same bits): the groups with a mark are summed as
        // blocks, the cells between hold the running value.
        let mut x = 0usize;
        let hold = |o: &mut [u8], from: usize, to: usize, v: u8| {
            if v != 0 && from < to {
                o[from..to].fill(v);
            }
        };
        for (k, word) in bits.iter_mut().enumerate() {
            let mut b = core::mem::take(word);
            while b != 0 {
                let j = b.trailing_zeros() as usize / 8;
                b &= !(0xff << (8 * j));
                let s0 = k * 64 + 8 * j;
                hold(o, x, s0.min(w), cov(sum));
                if s0 + 8 <= w {
                    let c: &mut [f32; 8] = (&mut acc[s0..s0 + 8]).try_into().unwrap();
                    let o: &mut [u8; 8] = (&mut o[s0..s0 + 8]).try_into().unwrap();
                    sum = prefix8(c, o, sum, cov);
                } else {
                    for c in s0..(s0 + 8).min(stride) {
                        sum += acc[c];
                        acc[c] = 0.0;
                        if c < w {
                            o[c] = cov(sum);
                        }
                    }
                }
                x = s0 + 8;
            }
        }
        hold(o, x, w, cov(sum));
    }
}

/// The running sum of `acc` through `cov` into `o` (as long), `acc` cleared. By blocks of 8
/// cells: each block's own sums first, which do not wait for the running sum, then the running
/// sum added to each (one dependent addition per block instead of one per cell).
#[inline(always)]
pub(super) fn prefix_row(acc: &mut [f32], o: &mut [u8], cov: impl Fn(f32) -> u8 + Copy) {
    let mut sum = 0.0f32;
    let mut cells = acc.chunks_exact_mut(8);
    let mut outs = o.chunks_exact_mut(8);
    for (c, o) in (&mut cells).zip(&mut outs) {
        sum = prefix8(c.try_into().unwrap(), o.try_into().unwrap(), sum, cov);
    }
    for (c, o) in cells.into_remainder().iter_mut().zip(outs.into_remainder()) {
        sum += *c;
        *c = 0.0;
        *o = cov(sum);
    }
}

/// One block of [`prefix_row`]: the running sum `sum` on entry, returned on exit.
#[inline(always)]
pub(super) fn prefix8(c: &mut [f32; 8], o: &mut [u8; 8], sum: f32, cov: impl Fn(f32) -> u8) -> f32 {
    // A tree of sums, three additions deep instead of seven.
    let a = *c;
    *c = [0.0; 8];
    let (s01, s23, s45, s67) = (a[0] + a[1], a[2] + a[3], a[4] + a[5], a[6] + a[7]);
    let (s03, s47) = (s01 + s23, s45 + s67);
    let p = [
        a[0],
        s01,
        s01 + a[2],
        s03,
        s03 + a[4],
        s03 + s45,
        s03 + (s45 + a[6]),
        s03 + s47,
    ];
    for (o, p) in o.iter_mut().zip(p) {
        *o = cov(sum + p);
    }
    sum + p[7]
}

/// Coverage of an integrated winding under the non-zero rule, 8 bits (`to_u8` of a value in
/// `[0, 1]` already).
#[inline(always)]
pub(super) fn nonzero_u8(s: f32) -> u8 {
    // Rounded by adding 2²³, where f32 steps are whole (ties to even: a hair from `+ 0.5` and
    // a cut at exact halves only): no conversion, so the sweep vectorizes.
    (s.abs().min(1.0) * 255.0 + 8_388_608.0).to_bits() as u8
}

/// Coverage of an integrated winding under the even-odd rule, 8 bits.
#[inline(always)]
pub(super) fn evenodd_u8(s: f32) -> u8 {
    to_u8(coverage(s, FillRule::EvenOdd))
}

/// Make a buffer of zeros at least `n` long: grown with zeros, or cut back (and its memory
/// returned) when it is over four times `n` and over 2²¹ entries (a picture's many fills,
/// large and small in turn, keep the buffer of a band of a 1024² image, 2²⁰ cells, rather than
/// free it and fault it in again at each large one). The entries kept are zero already (every user clears what it
/// wrote).
pub(super) fn fit<T: Copy + Default>(v: &mut Vec<T>, n: usize) {
    if v.len() < n {
        v.resize(n, T::default());
    } else if v.len() > 4 * n && v.len() > 1 << 21 {
        v.truncate(n);
        v.shrink_to_fit();
    }
}

/// A point in `f32`, clamped into `[0, w] × [0, h]`; NaN becomes 0.
#[inline(always)]
pub(in crate::raster) fn clamp_point(p: Point, w: f32, h: f32) -> (f32, f32) {
    (clamp_into(p.x as f32, w), clamp_into(p.y as f32, h))
}

/// `v` limited to `[0, hi]`, NaN to 0. Comparisons, not `max`/`min`, compile to single
/// instructions; NaN fails both `>` tests and takes the last branch.
#[inline(always)]
pub(super) fn clamp_into<T: PartialOrd + Default>(v: T, hi: T) -> T {
    if v > hi {
        hi
    } else if v > T::default() {
        v
    } else {
        T::default()
    }
}

/// `v` limited to `lo ..= hi` (plain comparisons: the values are never NaN).
#[inline(always)]
pub(super) fn clamp_to(v: f32, lo: f32, hi: f32) -> f32 {
    if v < lo {
        lo
    } else if v > hi {
        hi
    } else {
        v
    }
}

/// `v as usize` for `0 ≤ v < 2³¹` (through `i32`, which converts in fewer instructions).
#[inline(always)]
pub(super) fn idx(v: f32) -> usize {
    v as i32 as usize
}

/// A cell index as `f32`, through `u32`, which converts in one instruction (`usize` needs a
/// branch on the top bit). The same value: indices stay below 2³¹.
#[inline(always)]
pub(super) fn fl(i: usize) -> f32 {
    i as u32 as f32
}

/// `⌈v⌉` for `0 ≤ v < 2³¹`, without a libm call.
#[inline(always)]
pub(super) fn ceil_idx(v: f32) -> usize {
    let t = v as i32;
    (t + ((t as f32) < v) as i32) as usize
}

/// Set bits `c0 ..= c1` of a row's bit set.
#[inline(always)]
pub(super) fn mark(bits: &mut [u64], c0: usize, c1: usize) {
    let (w0, w1) = (c0 / 64, c1 / 64);
    let lo = !0u64 << (c0 % 64);
    let hi = !0u64 >> (63 - c1 % 64);
    if w0 == w1 {
        bits[w0] |= lo & hi;
    } else {
        bits[w0] |= lo;
        for b in &mut bits[w0 + 1..w1] {
            *b = !0;
        }
        bits[w1] |= hi;
    }
}
