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
