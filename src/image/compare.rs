//! Comparing images as decoded pixels, for golden-image tests (ours and our users').
//!
//! Two images match when every channel of every pixel differs by at most `tolerance`, except for
//! at most `max_pixels` pixels. PNG bytes are never compared: encoders change, pixels don't.
//!
//! # Example
//! ```
//! use casteljau::image::compare::compare;
//! use casteljau::image::{Color, Pixmap};
//!
//! let mut expected = Pixmap::new(4, 4).unwrap();
//! expected.fill(Color::rgba(10, 20, 30, 255));
//! let mut actual = Pixmap::new(4, 4).unwrap();
//! actual.fill(Color::rgba(11, 20, 30, 255));
//! // One step of difference in every pixel: a match at tolerance 1, not at 0.
//! assert!(compare(&expected, &actual, 1, 0).unwrap().matches);
//! let strict = compare(&expected, &actual, 0, 0).unwrap();
//! assert!(!strict.matches && strict.differing == 16 && strict.max_difference == 1);
//! ```

use super::{Color, Pixmap};
use core::fmt;

/// What a comparison found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Comparison {
    /// Pixels with some channel differing by more than the tolerance.
    pub differing: usize,
    /// The largest difference of any channel (0 to 255).
    pub max_difference: u8,
    /// Where that largest difference is (the first such pixel in row order).
    pub max_at: (u32, u32),
    /// True when `differing <= max_pixels`.
    pub matches: bool,
}

impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} pixel(s) differ beyond the tolerance; largest difference {} at ({}, {})",
            self.differing, self.max_difference, self.max_at.0, self.max_at.1
        )
    }
}

/// Why two images could not be compared.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SizeMismatch {
    /// Expected size.
    pub expected: (u32, u32),
    /// Actual size.
    pub actual: (u32, u32),
}

impl fmt::Display for SizeMismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "image sizes differ: expected {}x{}, actual {}x{}",
            self.expected.0, self.expected.1, self.actual.0, self.actual.1
        )
    }
}

impl std::error::Error for SizeMismatch {}

/// Compare two images channel by channel (premultiplied RGBA as decoded).
pub fn compare(
    expected: &Pixmap,
    actual: &Pixmap,
    tolerance: u8,
    max_pixels: usize,
) -> Result<Comparison, SizeMismatch> {
    check_sizes(expected, actual)?;
    let (mut differing, mut max_difference, mut max_at) = (0usize, 0u8, (0u32, 0u32));
    for (i, (a, b)) in expected
        .data()
        .chunks_exact(4)
        .zip(actual.data().chunks_exact(4))
        .enumerate()
    {
        let d = (0..4).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0);
        if d > tolerance {
            differing += 1;
        }
        if d > max_difference {
            max_difference = d;
            max_at = (
                (i % expected.width() as usize) as u32,
                (i / expected.width() as usize) as u32,
            );
        }
    }
    Ok(Comparison {
        differing,
        max_difference,
        max_at,
        matches: differing <= max_pixels,
    })
}

fn check_sizes(e: &Pixmap, a: &Pixmap) -> Result<(), SizeMismatch> {
    if (e.width(), e.height()) != (a.width(), a.height()) {
        return Err(SizeMismatch {
            expected: (e.width(), e.height()),
            actual: (a.width(), a.height()),
        });
    }
    Ok(())
}

/// A diff picture: expected, a heat map of the differences, and actual, side by side with
/// 4-pixel gaps. In the heat map, identical pixels are black, differences within the tolerance
/// dark blue, and larger ones run from red to yellow with their size.
pub fn diff_picture(
    expected: &Pixmap,
    actual: &Pixmap,
    tolerance: u8,
) -> Result<Pixmap, SizeMismatch> {
    check_sizes(expected, actual)?;
    let (w, h) = (expected.width(), expected.height());
    let gap = 4;
    let total_w = w.saturating_mul(3).saturating_add(2 * gap);
    let mut out = Pixmap::new(total_w, h).map_err(|_| SizeMismatch {
        expected: (w, h),
        actual: (w, h),
    })?;
    out.fill(Color::rgba(128, 128, 128, 255));
    let mut data = out.data().to_vec();
    let ow = total_w as usize;
    for y in 0..h as usize {
        for x in 0..w as usize {
            let i = (y * w as usize + x) * 4;
            let (a, b) = (&expected.data()[i..i + 4], &actual.data()[i..i + 4]);
            let d = (0..4).map(|k| a[k].abs_diff(b[k])).max().unwrap_or(0);
            let heat = if d == 0 {
                [0, 0, 0, 255]
            } else if d <= tolerance {
                [0, 0, 120, 255]
            } else {
                [255, d, 0, 255]
            };
            let row = y * ow;
            data[(row + x) * 4..(row + x) * 4 + 4].copy_from_slice(&over_white(a));
            let hx = x + w as usize + gap as usize;
            data[(row + hx) * 4..(row + hx) * 4 + 4].copy_from_slice(&heat);
            let ax = x + 2 * (w as usize + gap as usize);
            data[(row + ax) * 4..(row + ax) * 4 + 4].copy_from_slice(&over_white(b));
        }
    }
    Ok(Pixmap::from_data(total_w, h, data).expect("same size"))
}

/// A premultiplied pixel composited over white, so transparent images stay readable.
fn over_white(p: &[u8]) -> [u8; 4] {
    let inv = 255 - p[3] as u32;
    [
        p[0].saturating_add(inv as u8),
        p[1].saturating_add(inv as u8),
        p[2].saturating_add(inv as u8),
        255,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_the_largest_difference_and_counts_pixels() {
        let mut a = Pixmap::new(4, 3).unwrap();
        a.fill(Color::WHITE);
        let mut data = a.data().to_vec();
        data[(2 * 4 + 3) * 4] = 200; // pixel (3, 2), red channel, differs by 55
        data[(4 + 1) * 4 + 1] = 254; // pixel (1, 1), green, differs by 1
        let b = Pixmap::from_data(4, 3, data).unwrap();
        let c = compare(&a, &b, 1, 0).unwrap();
        assert_eq!(
            c,
            Comparison {
                differing: 1,
                max_difference: 55,
                max_at: (3, 2),
                matches: false
            }
        );
        assert!(compare(&a, &b, 1, 1).unwrap().matches);
        assert!(compare(&a, &b, 55, 0).unwrap().matches);
        assert_eq!(compare(&a, &a, 0, 0).unwrap().differing, 0);
        let d = diff_picture(&a, &b, 1).unwrap();
        assert_eq!((d.width(), d.height()), (20, 3));
        assert_eq!(d.pixel(4 + 4 + 3, 2), Some([255, 55, 0, 255]));
        assert_eq!(d.pixel(4 + 4 + 1, 1), Some([0, 0, 120, 255]));
        let small = Pixmap::new(2, 2).unwrap();
        assert!(compare(&a, &small, 0, 0).is_err());
    }
}

/// The scoring rule of the SVG conformance suite (resvg's references; see
/// `tests/fixtures/svg-suite/README.md`): a picture passes when the mean, over pixels, of
/// the largest premultiplied channel difference is at most `max_mean`, and at most
/// `max_big_fraction` of the pixels differ by more than `big` in some channel. Units are
/// 1/255 of a channel. The defaults (2, 96, 0.5 %) let a different but correct anti-aliasing
/// pass and catch pictures that are wrong.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SuiteRule {
    /// The largest mean difference.
    pub max_mean: f64,
    /// The difference that counts as big.
    pub big: f64,
    /// The largest fraction of pixels with a big difference.
    pub max_big_fraction: f64,
}

impl Default for SuiteRule {
    fn default() -> Self {
        SuiteRule {
            max_mean: 2.0,
            big: 96.0,
            max_big_fraction: 0.005,
        }
    }
}

/// What [`suite_score`] found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SuiteScore {
    /// The mean of the largest premultiplied channel difference per pixel, in 1/255.
    pub mean: f64,
    /// The fraction of pixels with a difference over [`SuiteRule::big`].
    pub big_fraction: f64,
    /// Whether both are within the rule.
    pub passes: bool,
}

/// Score straight (not premultiplied) RGBA8 pixels, as PNGs decode, against a reference of
/// the same size by the suite's rule. Each pixel is premultiplied in floating point first
/// (`c · a / 255`, unrounded), so the score is the same as the suite's own script gives.
///
/// ```
/// use casteljau::image::compare::{suite_score, SuiteRule};
///
/// let reference = [0, 128, 0, 255].repeat(100);
/// let mut ours = reference.clone();
/// ours[3] = 0; // one pixel of a hundred transparent: big, and 255/100 on the mean
/// let s = suite_score(&reference, &ours, SuiteRule::default()).unwrap();
/// assert_eq!((s.mean, s.big_fraction), (2.55, 0.01));
/// assert!(!s.passes);
/// ```
///
/// Errors: slices of different lengths, or not whole pixels.
pub fn suite_score(
    expected: &[u8],
    actual: &[u8],
    rule: SuiteRule,
) -> Result<SuiteScore, SizeMismatch> {
    let n = expected.len() / 4;
    if expected.len() != actual.len() || expected.len() % 4 != 0 {
        return Err(SizeMismatch {
            expected: (n as u32, 1),
            actual: ((actual.len() / 4) as u32, 1),
        });
    }
    let premul = |p: &[u8]| {
        let a = p[3] as f64 / 255.0;
        [
            p[0] as f64 * a,
            p[1] as f64 * a,
            p[2] as f64 * a,
            p[3] as f64,
        ]
    };
    let (mut sum, mut big) = (0.0f64, 0usize);
    for (e, a) in expected.chunks_exact(4).zip(actual.chunks_exact(4)) {
        let (e, a) = (premul(e), premul(a));
        let d = (0..4).map(|k| (e[k] - a[k]).abs()).fold(0.0, f64::max);
        sum += d;
        if d > rule.big {
            big += 1;
        }
    }
    let n = n.max(1) as f64;
    let (mean, big_fraction) = (sum / n, big as f64 / n);
    Ok(SuiteScore {
        mean,
        big_fraction,
        passes: mean <= rule.max_mean && big_fraction <= rule.max_big_fraction,
    })
}
