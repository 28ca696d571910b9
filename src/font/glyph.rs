//! Rasterizing one glyph.

use super::{glyph_path, Font, FontError, GlyphId, MAX_PX_PER_EM};
use crate::flatten::DEFAULT_TOLERANCE;
use crate::geom::Affine;
use crate::path::Path;
use crate::raster::{FillRule, Rasterizer};

/// A glyph's coverage bitmap, positioned relative to the pen origin (y-down).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct GlyphBitmap {
    /// x of the bitmap's left edge relative to the origin, pixels.
    pub left: i32,
    /// y of the bitmap's top edge relative to the origin, pixels, y-down (negative above the
    /// baseline).
    pub top: i32,
    /// Width in pixels (0 for an empty glyph).
    pub width: u32,
    /// Height in pixels (0 for an empty glyph).
    pub height: u32,
    /// Linear 8-bit coverage, row-major, `width × height`.
    pub data: Vec<u8>,
}

impl<'a> Font<'a> {
    /// The transform from font units (y-up) to pixels (y-down) at `px_per_em`, with the pen
    /// origin at `(dx, dy)`.
    pub fn pixel_transform(&self, px_per_em: f64, dx: f64, dy: f64) -> Affine {
        let s = px_per_em / self.units_per_em().max(1) as f64;
        Affine([s, 0.0, 0.0, -s, dx, dy])
    }

    /// Rasterize a glyph at `px_per_em` with the pen origin at `(0, 0)`.
    pub fn rasterize(&self, glyph: GlyphId, px_per_em: f64) -> Result<GlyphBitmap, FontError> {
        self.rasterize_subpixel(glyph, px_per_em, 0.0, 0.0)
    }

    /// Rasterize a glyph with the pen origin moved by a sub-pixel offset `(dx, dy)` (pixels,
    /// y-down, usually in `[0, 1)`), for text positioned between pixels.
    pub fn rasterize_subpixel(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
    ) -> Result<GlyphBitmap, FontError> {
        let mut r = None;
        self.rasterize_with(glyph, px_per_em, dx, dy, DEFAULT_TOLERANCE, &mut r)
    }

    /// [`Font::rasterize_subpixel`] with a flattening tolerance and a reusable rasterizer.
    pub fn rasterize_with(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        tolerance: f64,
        scratch: &mut Option<Rasterizer>,
    ) -> Result<GlyphBitmap, FontError> {
        if !(px_per_em.is_finite() && px_per_em > 0.0 && px_per_em <= MAX_PX_PER_EM) {
            return Err(FontError::InvalidSize(px_per_em));
        }
        if !(dx.is_finite() && dy.is_finite() && dx.abs() < 1e6 && dy.abs() < 1e6) {
            return Err(FontError::InvalidSize(dx));
        }
        let Some(path) = glyph_path(self, glyph)? else {
            return Ok(GlyphBitmap::default());
        };
        rasterize_path(
            &path,
            &self.pixel_transform(px_per_em, dx, dy),
            tolerance,
            scratch,
            glyph.0,
        )
    }
}

/// Rasterize a glyph outline (font units) under a font-to-pixel transform into a tight bitmap.
pub(crate) fn rasterize_path(
    path: &Path,
    t: &Affine,
    tolerance: f64,
    scratch: &mut Option<Rasterizer>,
    gid: u16,
) -> Result<GlyphBitmap, FontError> {
    let Some(b) = path.control_bounds() else {
        return Ok(GlyphBitmap::default());
    };
    // Pixel bounds of the transformed control box (the outline lies inside it).
    let corners = [(b.x0, b.y0), (b.x1, b.y0), (b.x0, b.y1), (b.x1, b.y1)]
        .map(|(x, y)| *t * crate::geom::Point::new(x, y));
    let r = crate::geom::Rect::from_points(corners).ok_or(FontError::MalformedGlyph(gid))?;
    let (x0, y0, x1, y1) = (r.x0.floor(), r.y0.floor(), r.x1.ceil(), r.y1.ceil());
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
        return Err(FontError::MalformedGlyph(gid));
    }
    let (w, h) = (x1 - x0, y1 - y0);
    if w <= 0.0 || h <= 0.0 {
        return Ok(GlyphBitmap::default());
    }
    if w > crate::raster::MAX_DIMENSION as f64
        || h > crate::raster::MAX_DIMENSION as f64
        || w * h > crate::raster::MAX_PIXELS as f64
    {
        return Err(FontError::TooLarge);
    }
    let (w, h) = (w as u32, h as u32);
    let shift = Affine::translate(-x0, -y0) * *t;
    let ras = match scratch {
        Some(r) if r.width() == w && r.height() == h => r,
        _ => scratch.insert(Rasterizer::new(w, h).map_err(|_| FontError::TooLarge)?),
    };
    ras.reset();
    ras.add_path(path, &shift, tolerance)
        .map_err(|_| FontError::MalformedGlyph(gid))?;
    let mut data = vec![0u8; w as usize * h as usize];
    ras.rasterize(FillRule::NonZero, |y, xs, cov| {
        let o = y as usize * w as usize + xs as usize;
        data[o..o + cov.len()].copy_from_slice(cov);
    });
    Ok(GlyphBitmap {
        left: x0 as i32,
        top: y0 as i32,
        width: w,
        height: h,
        data,
    })
}
