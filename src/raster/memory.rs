//! Zeroed pixel buffers (masks and pixmaps), backed by huge pages where the system has them.
//!
//! A fresh buffer of many megabytes comes from the kernel as untouched zero pages, and the
//! first write to each 4 KiB page faults. For a 4096 × 4096 pixmap (64 MiB) those 16,384
//! faults, not the drawing, are most of a fill's time. With the `huge-pages` feature (on by
//! default) such a buffer is advised to the kernel as wanting transparent huge pages
//! (`madvise(MADV_HUGEPAGE)`, Linux), so it faults 2 MiB at a time. The advice changes where the
//! pages come from, never what they hold: the bytes, and so every picture, are the same with
//! the feature off, where this crate has no `unsafe` at all.
//!
//! This is the only module with `unsafe` code.
#![cfg_attr(all(feature = "huge-pages", target_os = "linux"), allow(unsafe_code))]

use std::collections::TryReserveError;

/// A huge page on x86-64 and AArch64 Linux (4 KiB base pages): buffers advised start and end
/// on these.
#[cfg_attr(
    not(all(feature = "huge-pages", target_os = "linux")),
    allow(dead_code)
)]
const HUGE: usize = 1 << 21;

/// Buffers under this many bytes are not advised: at most one whole huge page would fit in
/// them, and glibc serves them from memory it reuses.
#[cfg_attr(
    not(all(feature = "huge-pages", target_os = "linux")),
    allow(dead_code)
)]
pub(crate) const ADVISE_FROM: usize = 2 * HUGE;

/// `len` zero bytes; an error, not an abort, when the memory cannot be had. Large buffers are
/// advised as wanting huge pages (see the module's documentation) before anything touches them.
pub(crate) fn zeroed(len: usize) -> Result<Vec<u8>, TryReserveError> {
    // Probe that the memory can be had, then take it zeroed: the system hands out zero pages
    // without writing them.
    Vec::<u8>::new().try_reserve_exact(len)?;
    let mut data = vec![0u8; len];
    advise_huge(&mut data);
    Ok(data)
}

/// Advise the whole huge pages inside `buf` as wanting transparent huge pages. A hint: its
/// failure (an old kernel, huge pages turned off) changes nothing.
#[cfg(all(feature = "huge-pages", target_os = "linux"))]
pub(crate) fn advise_huge(buf: &mut [u8]) {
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
pub(crate) fn advise_huge(_buf: &mut [u8]) {}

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
            let v = zeroed(len).unwrap();
            assert_eq!(v.len(), len);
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

    /// The kilobytes of huge pages backing the mapping of this process that holds `addr`
    /// (/proc/self/smaps).
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn huge_kb_at(addr: usize) -> Option<u64> {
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
                if let Some(v) = l.strip_prefix("AnonHugePages:") {
                    return v.trim().trim_end_matches("kB").trim().parse().ok();
                }
            }
        }
        None
    }

    #[test]
    #[cfg(all(feature = "huge-pages", target_os = "linux"))]
    fn large_buffers_fault_in_huge_pages_where_the_kernel_has_them() {
        // Only where transparent huge pages are on for advised memory.
        let thp = std::fs::read_to_string("/sys/kernel/mm/transparent_hugepage/enabled");
        if !thp.is_ok_and(|s| s.contains("[madvise]") || s.contains("[always]")) {
            eprintln!("transparent huge pages are off here: nothing to check");
            return;
        }
        let fallbacks = vmstat("thp_fault_fallback");
        // Over 32 MiB, which glibc always maps afresh (smaller buffers may reuse memory other
        // tests freed, whose pages are in already).
        let mut v = zeroed(20 * HUGE).unwrap();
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
    fn zeroed_refuses_what_cannot_be_had() {
        assert!(zeroed(usize::MAX / 2).is_err());
    }
}
