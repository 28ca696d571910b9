//! Zeroed pixel buffers, and huge pages for the rows a large fill covers.
//!
//! A fresh buffer of many megabytes comes from the kernel as untouched zero pages, and the
//! first write to each 4 KiB page faults. For a 4096 × 4096 pixmap (64 MiB) those 16,384
//! faults, not the drawing, are most of a fill's time. With the `huge-pages` feature (on by
//! default), a fill whose shape spans rows worth [`ADVISE_FROM`] bytes or more first advises
//! those rows to the kernel as wanting transparent huge pages (`madvise(MADV_HUGEPAGE)`,
//! Linux), so that their untouched pages fault in 2 MiB at a time. Pages already in stay as
//! they are. (Pixmaps under 32 MiB come from memory glibc reuses, and are written row by row as
//! their first fill reaches them: see `image::Pixmap`. They are not advised.)
//!
//! The advice changes where the pages come from, never what they hold: the bytes, and so every
//! picture, are the same with the feature off, where this crate has no `unsafe` at all. Its
//! cost: a huge page is zeroed whole at its first write, so a fill that writes a few pixels in
//! each 2 MiB of the rows it spans (scattered dots over a large box) zeroes them all, as an
//! eagerly zeroed buffer would have been. That is why small shapes (glyphs and the like drawn
//! into a large canvas) are never advised, and why nothing writes uncovered pixels.
//!
//! This is the only module with `unsafe` code.
#![cfg_attr(all(feature = "huge-pages", target_os = "linux"), allow(unsafe_code))]

use crate::geom::{Affine, Point, Rect};
use crate::path::{Path, PathEl};
use crate::raster::RasterError;
use std::collections::TryReserveError;

/// A huge page on x86-64 and AArch64 Linux (4 KiB base pages): buffers advised start and end
/// on these.
#[cfg_attr(
    not(all(feature = "huge-pages", target_os = "linux")),
    allow(dead_code)
)]
const HUGE: usize = 1 << 21;

/// Rows holding fewer bytes than this are not advised: at most one whole huge page would fit
/// in them.
#[cfg_attr(
    not(all(feature = "huge-pages", target_os = "linux")),
    allow(dead_code)
)]
pub(crate) const ADVISE_FROM: usize = 2 * HUGE;

/// Buffers of this many bytes and more are best zeroed when made: glibc maps them afresh from
/// the system (32 MiB is the ceiling of its mmap threshold on 64-bit), whose zero pages cost
/// nothing until written. Smaller ones come from memory it reuses, which `calloc` zeroes
/// whole: better written row by row as a fill reaches them.
pub(crate) const ZERO_AHEAD_FROM: usize = 32 << 20;

/// Memory for a fill's `width × height` image of `len` bytes: `len` zero bytes from
/// [`ZERO_AHEAD_FROM`] on, else none yet but room for them, for the fill to grow row by row
/// with [`grow_to`] as it reaches the rows. An error, not an abort, when it cannot be had.
pub(crate) fn for_fill(len: usize, (width, height): (u32, u32)) -> Result<Vec<u8>, RasterError> {
    let too_large = |_| RasterError::too_large(width, height);
    if len >= ZERO_AHEAD_FROM {
        return zeroed(len).map_err(too_large);
    }
    let mut room = Vec::new();
    room.try_reserve_exact(len).map_err(too_large)?;
    Ok(room)
}

/// Images from this many bytes on, larger than a core's cache, have their new pixels appended
/// as a fill gives them (each byte stored once, not zeroed first). Smaller ones stay in cache,
/// where a row zeroed at once and then written in place costs less than appending span by
/// span. The figures are in docs/performance.md.
pub(crate) const APPEND_FROM: usize = 1 << 21;

/// Before a write at byte `start` of a row ending at byte `row_end`: grow `v` with zeros to
/// `start` when `append`ing ([`APPEND_FROM`]), else to `row_end`.
#[inline]
pub(crate) fn reach(v: &mut Vec<u8>, start: usize, row_end: usize, append: bool) {
    grow_to(v, if append { start } else { row_end });
}

/// Write `bytes` at `start` of `v`, which reaches at least to `start`: over what `v` holds,
/// then appended.
#[inline]
pub(crate) fn put(v: &mut Vec<u8>, start: usize, bytes: &[u8]) {
    let have = v.len().min(start + bytes.len());
    let (old, new) = bytes.split_at(have - start);
    v[start..have].copy_from_slice(old);
    v.extend_from_slice(new);
}

/// Grow `v` with zeros to `end` bytes, if it is shorter.
#[inline]
pub(crate) fn grow_to(v: &mut Vec<u8>, end: usize) {
    if v.len() < end {
        v.resize(end, 0);
    }
}

/// `len` zero bytes; an error, not an abort, when the memory cannot be had.
pub(crate) fn zeroed(len: usize) -> Result<Vec<u8>, TryReserveError> {
    // Probe that the memory can be had, then take it zeroed: the system hands out zero pages
    // without writing them.
    Vec::<u8>::new().try_reserve_exact(len)?;
    Ok(vec![0u8; len])
}

/// The box of a path's control points mapped by `t` (a box holding every pixel its fill can
/// cover), `None` for a path without points.
pub(crate) fn control_box(path: &Path, t: &Affine) -> Option<Rect> {
    let mut b: Option<Rect> = None;
    for el in path.elements() {
        let pts: &[Point] = match el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => core::slice::from_ref(p),
            PathEl::QuadTo(c, p) => &[*c, *p],
            PathEl::CubicTo(c1, c2, p) => &[*c1, *c2, *p],
            PathEl::Close => &[],
        };
        for &p in pts {
            let q = *t * p;
            b = Some(b.map_or(Rect::from_point(q), |b| b.union_point(q)));
        }
    }
    b
}

/// Before a fill whose pixels lie in the box `b` goes into `buf`, a `width × height` image
/// of `bpp` bytes a pixel: when the box, clipped to the image, holds [`ADVISE_FROM`] bytes or
/// more, advise the rows it spans as wanting huge pages (see the module's documentation).
pub(crate) fn advise_for_fill(
    buf: &mut [u8],
    (width, height, bpp): (u32, u32, usize),
    b: Option<Rect>,
) {
    if buf.len() < ADVISE_FROM {
        return;
    }
    let Some(b) = b else { return };
    let clip = |v: f64, hi: u32| v.clamp(0.0, hi as f64);
    let (x0, x1) = (clip(b.x0, width), clip(b.x1, width));
    let (y0, y1) = (clip(b.y0, height).floor(), clip(b.y1, height).ceil());
    // NaN fails the test and advises nothing.
    if (x1 - x0) * (y1 - y0) * bpp as f64 >= ADVISE_FROM as f64 {
        advise_rows(buf, width as usize * bpp, y0 as usize, y1 as usize);
    }
}

/// Advise rows `y0..y1` (clamped to the buffer) of a buffer of `row_bytes`-byte rows as wanting
/// huge pages, when they hold [`ADVISE_FROM`] bytes or more.
pub(crate) fn advise_rows(buf: &mut [u8], row_bytes: usize, y0: usize, y1: usize) {
    let (a, b) = (y0.saturating_mul(row_bytes), y1.saturating_mul(row_bytes));
    let (a, b) = (a.min(buf.len()), b.min(buf.len()));
    if b > a && b - a >= ADVISE_FROM {
        advise_huge(&mut buf[a..b]);
    }
}

/// Advise the whole huge pages inside `buf` as wanting transparent huge pages. A hint: its
/// failure (an old kernel, huge pages turned off) changes nothing.
#[cfg(all(feature = "huge-pages", target_os = "linux"))]
fn advise_huge(buf: &mut [u8]) {
    const MADV_HUGEPAGE: core::ffi::c_int = 14;
    extern "C" {
        /// `int madvise(void *addr, size_t length, int advice)`, from the C library that the
        /// standard library links on Linux.
        fn madvise(
            addr: *mut core::ffi::c_void,
            length: usize,
            advice: core::ffi::c_int,
        ) -> core::ffi::c_int;
    }
    if buf.len() < ADVISE_FROM {
        return;
    }
    let start = buf.as_mut_ptr() as usize;
    // Whole huge pages only: the range starts on a page boundary, as madvise requires.
    let (lo, hi) = (
        start.next_multiple_of(HUGE),
        (start + buf.len()) & !(HUGE - 1),
    );
    if hi > lo {
        // SAFETY: `[lo, hi)` lies inside `buf` (`start ≤ lo < hi ≤ start + buf.len()`), which
        // this function borrows mutably, so no other reference sees those bytes during the
        // call, and `lo` is page-aligned. MADV_HUGEPAGE is advice about the pages' backing
        // only: the kernel keeps their contents (it is not MADV_DONTNEED or MADV_FREE, which
        // may discard them), and it reads or writes no memory of the caller's. The signature
        // above is madvise's in Linux's C library; its result is ignored, as any failure leaves
        // the buffer as it was.
        unsafe {
            madvise(lo as *mut core::ffi::c_void, hi - lo, MADV_HUGEPAGE);
        }
    }
}

/// Without the `huge-pages` feature, or off Linux: nothing to advise.
#[cfg(not(all(feature = "huge-pages", target_os = "linux")))]
fn advise_huge(_buf: &mut [u8]) {}

/// Field `field` (in kB) of the mapping of this process that holds `addr`, from
/// /proc/self/smaps (Linux): `Rss`, `AnonHugePages`. `None` where there is no such file.
#[cfg(test)]
pub(crate) fn smaps_kb(addr: usize, field: &str) -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/smaps").ok()?;
    let mut inside = false;
    for l in s.lines() {
        let range = l.split(' ').next().and_then(|r| r.split_once('-'));
        let bounds = range.and_then(|(a, b)| {
            Some((
                usize::from_str_radix(a, 16).ok()?,
                usize::from_str_radix(b, 16).ok()?,
            ))
        });
        if let Some((a, b)) = bounds {
            inside = a <= addr && addr < b;
        } else if inside {
            if let Some(v) = l.strip_prefix(field).and_then(|v| v.strip_prefix(':')) {
                return v.trim().trim_end_matches("kB").trim().parse().ok();
            }
        }
    }
    None
}

/// The bytes behind a pixmap: written (zeroed first when read before any fill), or, for a new
/// pixmap under [`ZERO_AHEAD_FROM`], only reserved, so that its first fill writes each row as it
/// reaches it (zeros in cache just before they are drawn on). `OnceLock` and `Mutex` rather
/// than their single-thread kin, so that a pixmap is `Sync` as a plain buffer is.
#[derive(Debug, Default)]
pub(crate) struct LazyBytes {
    /// The bytes, once written or read.
    data: std::sync::OnceLock<Vec<u8>>,
    /// Until then, the reserved memory (empty once taken).
    room: std::sync::Mutex<Vec<u8>>,
    /// How many bytes there are.
    len: usize,
}

impl LazyBytes {
    /// `len` zero bytes for an image of `width × height`: zeroed ahead when large (and advised
    /// for huge pages), else only reserved.
    pub(crate) fn zeroed(len: usize, size: (u32, u32)) -> Result<LazyBytes, RasterError> {
        let room = for_fill(len, size)?;
        if room.len() == len {
            return Ok(LazyBytes::from_vec(room));
        }
        Ok(LazyBytes {
            data: std::sync::OnceLock::new(),
            room: std::sync::Mutex::new(room),
            len,
        })
    }

    /// Bytes already written.
    pub(crate) fn from_vec(data: Vec<u8>) -> LazyBytes {
        let len = data.len();
        LazyBytes {
            data: std::sync::OnceLock::from(data),
            room: Default::default(),
            len,
        }
    }

    /// The reserved memory of bytes not yet written (empty once taken).
    fn take_room(&self) -> Vec<u8> {
        // A panic elsewhere cannot leave the memory half-made: take it either way.
        let mut room = self.room.lock().unwrap_or_else(|e| e.into_inner());
        core::mem::take(&mut *room)
    }

    /// The bytes, zeroed first if none were written yet.
    pub(crate) fn get(&self) -> &[u8] {
        self.data.get_or_init(|| {
            let mut v = self.take_room();
            v.resize(self.len, 0);
            v
        })
    }

    /// The bytes to write, zeroed first if none were written yet.
    pub(crate) fn get_mut(&mut self) -> &mut Vec<u8> {
        self.get();
        self.data.get_mut().expect("set by get")
    }

    /// The bytes if any were written or read, without zeroing anything.
    pub(crate) fn written(&self) -> Option<&[u8]> {
        self.data.get().map(|v| &v[..])
    }

    /// The memory for a fill that writes the bytes itself: the bytes written so far, or the
    /// reserved memory (empty, `true`: every pixel is zero). Give it back with
    /// [`LazyBytes::put`].
    pub(crate) fn take(&mut self) -> (Vec<u8>, bool) {
        match self.data.take() {
            Some(v) => (v, false),
            None => (self.take_room(), true),
        }
    }

    /// The bytes a fill wrote (grown to the full length with zeros).
    pub(crate) fn put(&mut self, mut v: Vec<u8>) {
        v.resize(self.len, 0);
        let _ = self.data.set(v);
    }
}

impl Clone for LazyBytes {
    fn clone(&self) -> LazyBytes {
        LazyBytes::from_vec(self.get().to_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn advising_huge_pages_keeps_the_bytes() {
        // Written first, then advised: advice that discarded pages (MADV_DONTNEED would give
        // zeros back) fails here. Lengths around the thresholds, at odd offsets.
        for len in [0, 1, 4095, ADVISE_FROM - 1, ADVISE_FROM, 3 * HUGE + 12_345] {
            let mut v: Vec<u8> = (0..len + 7).map(|i| (i * 131 % 251) as u8).collect();
            let before = v.clone();
            advise_huge(&mut v[7..]);
            assert!(v == before, "{len} bytes changed");
        }
    }

    #[test]
    fn zeroed_buffers_are_zero_at_every_size() {
        for len in [0, 1, ADVISE_FROM - 1, ADVISE_FROM, 5 * HUGE + 3] {
            let mut v = zeroed(len).unwrap();
            assert_eq!(v.len(), len);
            assert!(v.iter().all(|&b| b == 0), "{len}");
            // Advised rows as well, whole or in part, past the end too.
            advise_rows(&mut v, 4096, 3, usize::MAX);
            assert!(v.iter().all(|&b| b == 0), "{len}");
        }
    }

    /// The kernel's count `name` in /proc/vmstat.
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn vmstat(name: &str) -> Option<u64> {
        let s = std::fs::read_to_string("/proc/vmstat").ok()?;
        s.lines()
            .find_map(|l| l.strip_prefix(name)?.strip_prefix(' ')?.parse().ok())
    }

    /// Whether transparent huge pages are on for advised memory here; when not, says on
    /// stderr that `test` skips its check (written past the test harness's capture, so that
    /// the skip shows in every run's output).
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn huge_pages_here(test: &str) -> bool {
        const SETTING: &str = "/sys/kernel/mm/transparent_hugepage/enabled";
        let thp = std::fs::read_to_string(SETTING);
        if thp
            .as_ref()
            .is_ok_and(|s| s.contains("[madvise]") || s.contains("[always]"))
        {
            return true;
        }
        let why = match &thp {
            Ok(s) => format!("{SETTING} is \"{}\"", s.trim()),
            Err(e) => format!("{SETTING}: {e}"),
        };
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "skipped: {test}: transparent huge pages are off for advised memory ({why})"
        );
        false
    }

    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn huge_kb_at(addr: usize) -> Option<u64> {
        smaps_kb(addr, "AnonHugePages")
    }

    #[test]
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn large_buffers_fault_in_huge_pages_where_the_kernel_has_them() {
        if !huge_pages_here("large_buffers_fault_in_huge_pages_where_the_kernel_has_them") {
            return;
        }
        let fallbacks = vmstat("thp_fault_fallback");
        // Over 32 MiB, which glibc always maps afresh (smaller buffers may reuse memory other
        // tests freed, whose pages are in already); rows of 16 KiB, as a 4096 px pixmap's.
        let mut v = zeroed(20 * HUGE).unwrap();
        advise_rows(&mut v, 1 << 14, 0, (20 * HUGE) >> 14);
        // Touch every page, as a fill does.
        for i in (0..v.len()).step_by(4096) {
            v[i] = 1;
        }
        let kb = huge_kb_at(v.as_ptr() as usize + 10 * HUGE).expect("the buffer's mapping");
        // The kernel may have tried and failed (fragmented memory): its fallback count shows.
        let tried_and_failed = vmstat("thp_fault_fallback") > fallbacks;
        assert!(
            kb >= 16 * (HUGE as u64 / 1024) || tried_and_failed,
            "40 MiB advised and touched, {kb} kB of it in huge pages"
        );
        assert_eq!(v.iter().map(|&b| b as usize).sum::<usize>(), v.len() / 4096);
    }

    #[test]
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn only_fills_of_large_shapes_are_advised() {
        if !huge_pages_here("only_fills_of_large_shapes_are_advised") {
            return;
        }
        // A 40 MiB mask (4096 × 10240, one byte a pixel), every page touched after the advice.
        let (w, h) = (4096u32, 10_240u32);
        let huge_after = |d: &str| {
            let fallbacks = vmstat("thp_fault_fallback");
            let mut v = zeroed(w as usize * h as usize).unwrap();
            let p = Path::from_svg(d).unwrap();
            advise_for_fill(&mut v, (w, h, 1), control_box(&p, &Affine::IDENTITY));
            for i in (0..v.len()).step_by(4096) {
                v[i] = 1;
            }
            let kb = huge_kb_at(v.as_ptr() as usize + v.len() / 2).expect("the mapping");
            (kb, vmstat("thp_fault_fallback") > fallbacks)
        };
        // A glyph-sized square, and a tall thin line (a small box): not advised.
        assert_eq!(huge_after("M 10 10 H 50 V 50 H 10 Z").0, 0);
        assert_eq!(huge_after("M 2000 0 H 2001 V 10240 H 2000 Z").0, 0);
        // A shape over most of the mask (a control point outside it too): advised.
        let (kb, failed) = huge_after("M -500 100 C 5000 0 4000 9000 100 10000 Z");
        assert!(kb >= 8 * (HUGE as u64 / 1024) || failed, "{kb} kB");
    }

    #[test]
    fn zeroed_refuses_what_cannot_be_had() {
        assert!(zeroed(usize::MAX / 2).is_err());
    }
}
