//! LCD sub-pixel rendering, opt-in: a glyph's exact coverage at three times the resolution
//! across the stripes of the display's sub-pixels, then FreeType's default 5-tap FIR filter
//! (`FT_LCD_FILTER_DEFAULT`, weights 8, 77, 86, 77, 8 of 256), giving one coverage per colour
//! channel.
//!
//! The filter is FreeType's to the bit: each sub-pixel is `Σ wₖ · c₍ᵢ₊ₖ₋₂₎ >> 8` over the
//! exact coverages `c`, so on the same outline the two agree within the rounding of their
//! coverages (FreeType's are not exact; `tests/integration/hinting_lcd.rs` measures the gap).

use super::{Font, FontError, GlyphId};

/// The order of a display's sub-pixels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Subpixel {
    /// Red, green, blue, left to right (most monitors).
    Rgb,
    /// Blue, green, red, left to right.
    Bgr,
    /// Red, green, blue, top to bottom (a monitor turned on its side).
    Vrgb,
    /// Blue, green, red, top to bottom.
    Vbgr,
}

impl Subpixel {
    /// Whether the stripes run across x (the sub-pixels side by side in a row).
    pub fn is_horizontal(self) -> bool {
        matches!(self, Subpixel::Rgb | Subpixel::Bgr)
    }
}

/// FreeType's default LCD filter weights (`FT_LCD_FILTER_DEFAULT`), of 256.
pub const LCD_FILTER: [u32; 5] = [0x08, 0x4D, 0x56, 0x4D, 0x08];

/// A glyph's sub-pixel coverage: three linear 8-bit coverages per pixel, red, green, blue
/// (whatever the display's order), positioned as a [`super::GlyphBitmap`] is (y-down, relative
/// to the pen origin).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LcdBitmap {
    /// x of the bitmap's left edge relative to the origin, pixels.
    pub left: i32,
    /// y of the bitmap's top edge relative to the origin, pixels, y-down.
    pub top: i32,
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// `width × height` pixels, row-major, each red, green, blue.
    pub data: Vec<[u8; 3]>,
}

impl Font {
    /// The coverage [`Font::rasterize_lcd`] filters: the glyph's exact coverage at three times
    /// the resolution across the stripes of `order` (its pixels are sub-pixels, and its
    /// `left`, or `top` for vertical stripes, is in them).
    pub fn rasterize_lcd_coverage(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        order: Subpixel,
    ) -> Result<super::GlyphBitmap, FontError> {
        crate::raster::with_scratch(|r| {
            self.rasterize_stretched(glyph, px_per_em, dx, dy, order.is_horizontal(), r)
        })
    }

    /// Rasterize a glyph for an LCD display whose sub-pixels are in `order`, with the pen
    /// origin moved by `(dx, dy)` (pixels, y-down), as [`Font::rasterize_subpixel`] does.
    ///
    /// ```
    /// use casteljau::font::{Font, Subpixel};
    ///
    /// let font = Font::default_font();
    /// let l = font.glyph_id('l').unwrap();
    /// let lcd = font.rasterize_lcd(l, 16.0, 0.0, 0.0, Subpixel::Rgb)?;
    /// // The filter spreads the stem over its neighbours: the channels of an edge pixel differ.
    /// assert!(lcd.data.iter().any(|p| p[0] != p[2]));
    /// assert_eq!(lcd.data.len(), (lcd.width * lcd.height) as usize);
    /// # Ok::<(), casteljau::font::FontError>(())
    /// ```
    pub fn rasterize_lcd(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        order: Subpixel,
    ) -> Result<LcdBitmap, FontError> {
        let h = order.is_horizontal();
        let fine = self.rasterize_lcd_coverage(glyph, px_per_em, dx, dy, order)?;
        if fine.width == 0 || fine.height == 0 {
            return Ok(LcdBitmap::default());
        }
        // Sub-pixel positions across the stripes, first and past the last, filter spread
        // included (two either side), then rounded out to whole pixels.
        let (start, len) = if h {
            (fine.left as i64, fine.width as i64)
        } else {
            (fine.top as i64, fine.height as i64)
        };
        let p0 = (start - 2).div_euclid(3);
        let p1 = (start + len + 2 + 2).div_euclid(3);
        debug_assert!(3 * p1 >= start + len + 2);
        let pixels = (p1 - p0) as usize;
        let (width, height) = if h {
            (pixels, fine.height as usize)
        } else {
            (fine.width as usize, pixels)
        };
        let mut data = vec![[0u8; 3]; width * height];
        // One line of sub-pixels across the stripes, from sub-pixel 3·p0 on, filtered.
        let lines = if h { fine.height } else { fine.width } as usize;
        let (mut line, mut filtered) = (vec![0u8; 3 * pixels], vec![0u8; 3 * pixels]);
        let off = (start - 3 * p0) as usize;
        for k in 0..lines {
            for (i, v) in line[off..off + len as usize].iter_mut().enumerate() {
                *v = if h {
                    fine.data[k * fine.width as usize + i]
                } else {
                    fine.data[i * fine.width as usize + k]
                };
            }
            filter_into(&line, &mut filtered);
            for p in 0..pixels {
                let mut rgb = [filtered[3 * p], filtered[3 * p + 1], filtered[3 * p + 2]];
                if matches!(order, Subpixel::Bgr | Subpixel::Vbgr) {
                    rgb.reverse();
                }
                data[if h { k * width + p } else { p * width + k }] = rgb;
            }
        }
        let (left, top) = if h {
            (p0 as i32, fine.top)
        } else {
            (fine.left, p0 as i32)
        };
        Ok(LcdBitmap {
            left,
            top,
            width: width as u32,
            height: height as u32,
            data,
        })
    }
}

/// FreeType's LCD filter on one line of sub-pixel coverages, as `FT_Bitmap`'s filter runs on a
/// padded bitmap: each output is `Σ wₖ · c₍ᵢ₊ₖ₋₂₎ >> 8` (clamped to 255), with coverage 0 past
/// either end. The line should have two sub-pixels of room on either side of the ink.
///
/// ```
/// use casteljau::font::lcd_filter;
///
/// // One full sub-pixel spreads over five, as the weights 8, 77, 86, 77, 8 of 256 say.
/// assert_eq!(lcd_filter(&[0, 0, 255, 0, 0]), [7, 76, 85, 76, 7]);
/// // A solid run stays solid inside.
/// assert_eq!(lcd_filter(&[0, 0, 255, 255, 255, 255, 255, 0, 0])[4], 255);
/// ```
pub fn lcd_filter(line: &[u8]) -> Vec<u8> {
    let mut out = vec![0; line.len()];
    filter_into(line, &mut out);
    out
}

fn filter_into(line: &[u8], out: &mut [u8]) {
    let n = line.len() as i64;
    for (j, o) in out.iter_mut().enumerate() {
        let sum: u32 = (0..5)
            .map(|t| {
                let i = j as i64 + t as i64 - 2;
                if (0..n).contains(&i) {
                    LCD_FILTER[t] * line[i as usize] as u32
                } else {
                    0
                }
            })
            .sum();
        *o = (sum >> 8).min(255) as u8;
    }
}
