//! Rasterizing one glyph.

use super::{Font, FontError, GlyphId, Outline, Verb, MAX_PX_PER_EM};
use crate::flatten::{uniform, DEFAULT_TOLERANCE, QUAD_TOLERANCE_SHARE};
use crate::geom::{Affine, Point};
use crate::raster::{fill_outline, proof_pays, LineSink, Lines, OutlineProof, Scratch};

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

impl Font {
    /// The transform from font units (y-up) to pixels (y-down) at `px_per_em`, with the pen
    /// origin at `(dx, dy)`.
    pub fn pixel_transform(&self, px_per_em: f64, dx: f64, dy: f64) -> Affine {
        let s = px_per_em / self.units_per_em().max(1) as f64;
        Affine([s, 0.0, 0.0, -s, dx, dy])
    }

    /// Rasterize a glyph at `px_per_em` with the pen origin at `(0, 0)`.
    ///
    /// The outline is decoded on the first call for a glyph and kept in the font (until its
    /// variation changes), so later calls only flatten and fill.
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
        crate::raster::with_scratch(|r| {
            self.rasterize_with(glyph, px_per_em, dx, dy, DEFAULT_TOLERANCE, r)
        })
    }

    /// [`Font::rasterize_subpixel`] into `out`, whose buffer is reused: once it has grown to
    /// the largest glyph drawn into it, rasterizing allocates nothing (for a glyph cache or an
    /// atlas that copies each bitmap out). After an error `out` is empty.
    pub fn rasterize_into(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        out: &mut GlyphBitmap,
    ) -> Result<(), FontError> {
        crate::raster::with_scratch(|r| {
            self.rasterize_with_into(glyph, px_per_em, dx, dy, DEFAULT_TOLERANCE, r, out)
        })
    }

    /// [`Font::rasterize_subpixel`] with a flattening tolerance (pixels) and a rasterizer to
    /// reuse. The tolerance bounds the chords of cubic curves, and half of it those of
    /// quadratic ones in outlines the whole-outline proof does not hold for; the quadratics of
    /// a proved outline are integrated exactly, without chords.
    pub fn rasterize_with(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        tolerance: f64,
        scratch: &mut Scratch,
    ) -> Result<GlyphBitmap, FontError> {
        let mut out = GlyphBitmap::default();
        self.rasterize_with_into(glyph, px_per_em, dx, dy, tolerance, scratch, &mut out)?;
        Ok(out)
    }

    /// [`Font::rasterize_with`] into `out`, as [`Font::rasterize_into`].
    #[allow(clippy::too_many_arguments)]
    pub fn rasterize_with_into(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        tolerance: f64,
        scratch: &mut Scratch,
        out: &mut GlyphBitmap,
    ) -> Result<(), FontError> {
        out.clear();
        // A bad size is an error even for a glyph with no outline.
        check_placement(px_per_em, dx, dy)?;
        self.with_outline(glyph, px_per_em, |o, s| {
            rasterize_outline(o, (s, s), dx, dy, tolerance, scratch, glyph.0, out)
        })
    }

    /// `f` on the outline rasterizing draws `glyph` from at `px_per_em` and its scale to
    /// pixels: with hinting, the hinted outline (in pixels already, scale 1), else the cached
    /// one (font units); nothing for a glyph with no outline.
    fn with_outline(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        f: impl FnOnce(&Outline, f64) -> Result<(), FontError>,
    ) -> Result<(), FontError> {
        if let Some((size, failures)) = self.hinted_size(px_per_em) {
            return match size.outline(self, glyph, failures)? {
                Some(o) => f(o, 1.0),
                None => Ok(()),
            };
        }
        match self.outlines.get(self, glyph)? {
            Some(o) => f(o, px_per_em / self.units_per_em().max(1) as f64),
            None => Ok(()),
        }
    }

    /// The glyph rasterized as [`Font::rasterize_subpixel`] does, with three times the
    /// resolution in x (`horizontal`) or in y: its pixels are sub-pixels, and its `left` (or
    /// `top`) is in them.
    pub(crate) fn rasterize_stretched(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        horizontal: bool,
        scratch: &mut Scratch,
    ) -> Result<GlyphBitmap, FontError> {
        check_placement(px_per_em, dx, dy)?;
        let (kx, ky) = if horizontal { (3.0, 1.0) } else { (1.0, 3.0) };
        let mut out = GlyphBitmap::default();
        self.with_outline(glyph, px_per_em, |o, s| {
            let (scale, at) = ((s * kx, s * ky), (dx * kx, dy * ky));
            rasterize_outline(
                o,
                scale,
                at.0,
                at.1,
                DEFAULT_TOLERANCE,
                scratch,
                glyph.0,
                &mut out,
            )
        })?;
        Ok(out)
    }

    /// Rasterize an outline of this font (from [`super::decode_outline`], font units) as
    /// [`Font::rasterize_with`] does; `glyph` names it in errors.
    #[allow(clippy::too_many_arguments)]
    pub fn rasterize_outline(
        &self,
        outline: &Outline,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        tolerance: f64,
        scratch: &mut Scratch,
    ) -> Result<GlyphBitmap, FontError> {
        check_placement(px_per_em, dx, dy)?;
        let s = px_per_em / self.units_per_em().max(1) as f64;
        let mut out = GlyphBitmap::default();
        rasterize_outline(
            outline,
            (s, s),
            dx,
            dy,
            tolerance,
            scratch,
            glyph.0,
            &mut out,
        )?;
        Ok(out)
    }
}

impl GlyphBitmap {
    /// Empty it (no pixels, at the origin), keeping the buffer's memory.
    fn clear(&mut self) {
        (self.left, self.top, self.width, self.height) = (0, 0, 0, 0);
        self.data.clear();
    }
}

/// `v.floor()` without a libm call (the baseline x86-64 target has no rounding instruction):
/// values of 2⁵² and over are integers already, and infinities and NaN pass through.
#[inline]
fn floor(v: f64) -> f64 {
    if v.is_nan() || v.abs() >= 4_503_599_627_370_496.0 {
        return v;
    }
    let t = v as i64 as f64;
    if t > v {
        t - 1.0
    } else {
        t
    }
}

fn check_placement(px_per_em: f64, dx: f64, dy: f64) -> Result<(), FontError> {
    if !(px_per_em.is_finite() && px_per_em > 0.0 && px_per_em <= MAX_PX_PER_EM) {
        return Err(FontError::InvalidSize(px_per_em));
    }
    if !(dx.is_finite() && dy.is_finite() && dx.abs() < 1e6 && dy.abs() < 1e6) {
        return Err(FontError::InvalidSize(dx));
    }
    Ok(())
}

/// Rasterize an outline (font units, y-up) at scale `(sx, sy)` (pixels per font unit) with the
/// pen origin at `(dx, dy)` into a tight bitmap, `out`, empty on entry (its buffer is reused; it
/// stays empty after an error).
#[allow(clippy::too_many_arguments)]
fn rasterize_outline(
    o: &Outline,
    (sx, sy): (f64, f64),
    dx: f64,
    dy: f64,
    tolerance: f64,
    scratch: &mut Scratch,
    gid: u16,
    out: &mut GlyphBitmap,
) -> Result<(), FontError> {
    if !(tolerance.is_finite() && tolerance > 0.0) {
        return Err(FontError::InvalidSize(tolerance));
    }
    if o.verbs.is_empty() {
        return Ok(());
    }
    // Pixel bounds of the control box (the outline lies inside it); y flips.
    let b = o.bounds;
    let (x0, x1) = (floor(b.0 as f64 * sx + dx), -floor(-(b.2 as f64 * sx + dx)));
    let (y0, y1) = (floor(dy - b.3 as f64 * sy), -floor(-(dy - b.1 as f64 * sy)));
    if !(x0.is_finite() && y0.is_finite() && x1.is_finite() && y1.is_finite()) {
        return Err(FontError::MalformedGlyph(gid));
    }
    let (w, h) = (x1 - x0, y1 - y0);
    if w <= 0.0 || h <= 0.0 {
        return Ok(());
    }
    if w > crate::raster::MAX_DIMENSION as f64
        || h > crate::raster::MAX_DIMENSION as f64
        || w * h > crate::raster::MAX_PIXELS as f64
    {
        return Err(FontError::TooLarge);
    }
    let (w, h) = (w as u32, h as u32);
    // Font units to bitmap pixels.
    let (ox, oy) = (dx - x0, dy - y0);
    let px = move |p: (f32, f32)| Point::new(p.0 as f64 * sx + ox, oy - p.1 as f64 * sy);
    // Chord counts at the larger scale bound the flattening error in both directions.
    let s = sx.max(sy);
    out.data.resize(w as usize * h as usize, 0);
    let data = &mut out.data[..];
    // An outline never proved (decoded without the cache): proving it costs less than the
    // per-pixel proof, and at small sizes that one gives up on most rows (two contours share
    // pixels), which then go to the row rasterizer.
    let proof;
    let (o, whole) = if !o.tried && proof_pays(w, h) {
        proof = o.proof_with(scratch.proof_pieces());
        match &proof {
            Some(p) => (&**p, true),
            None => (o, false),
        }
    } else {
        (o, o.proved)
    };
    let lines = GlyphLines {
        o,
        px,
        s,
        tolerance,
    };
    let proof = OutlineProof {
        whole,
        by_contour: o.contours_proved,
    };
    fill_outline(&lines, proof, (w, h), scratch, data);
    (out.left, out.top, out.width, out.height) = (x0 as i32, y0 as i32, w, h);
    Ok(())
}

/// An outline in font units with its map to bitmap pixels and its flattening tolerance: the
/// lines [`fill_outline`] runs into the road it chooses.
struct GlyphLines<'a, F> {
    o: &'a Outline,
    px: F,
    s: f64,
    tolerance: f64,
}

impl<F: Fn((f32, f32)) -> Point + Copy> Lines for GlyphLines<'_, F> {
    #[inline(always)]
    fn emit<S: LineSink>(&self, sink: &mut S) {
        emit(self.o, self.px, self.s, self.tolerance, sink)
    }
}

/// Flatten an outline into a sink, mapping its points with `px`, a scale by `s` at most in any
/// direction (with a flip and a move, which leave chord counts alone).
#[inline(always)]
fn emit(
    o: &Outline,
    px: impl Fn((f32, f32)) -> Point,
    s: f64,
    tolerance: f64,
    sink: &mut impl LineSink,
) {
    let mut pts = o.points.iter().copied();
    let mut next = || px(pts.next().unwrap_or_default());
    let mut cur = Point::ZERO;
    // Chord counts from the cached roots (one multiplication per curve), or from each curve's
    // own bound in pixels for an outline decoded without the cache. Quadratics that are
    // flattened take QUAD_TOLERANCE_SHARE of the tolerance.
    let quad_tolerance = tolerance * QUAD_TOLERANCE_SHARE;
    let scales = |t: f64| (uniform::root_scale(s, t), uniform::root_scale(1.0, t));
    let (quad_scales, cubic_scales) = (scales(quad_tolerance), scales(tolerance));
    let mut roots = o.roots.iter().copied();
    let mut count = |(f_units, f_px): (f64, f64), root_px: &dyn Fn() -> f64| {
        uniform::count_from_root(match roots.next() {
            Some(r) => r * f_units,
            None => root_px() * f_px,
        })
    };
    for v in &o.verbs {
        match v {
            Verb::Move => {
                cur = next();
                sink.move_to(cur);
            }
            Verb::Line => {
                cur = next();
                sink.line_to(cur);
            }
            Verb::Quad => {
                let (c, p) = (next(), next());
                let k = count(quad_scales, &|| uniform::quad_root(cur, c, p));
                sink.quad_counted(cur, c, p, k, quad_tolerance);
                cur = p;
            }
            Verb::Cubic => {
                let (c1, c2, p) = (next(), next(), next());
                let k = count(cubic_scales, &|| uniform::cubic_root(cur, c1, c2, p));
                uniform::cubic_counted([cur, c1, c2, p], k, tolerance, ToSink(sink));
                cur = p;
            }
        }
    }
}

/// A sink as the flattener's vertex target, its method inlined into the flattening loop.
struct ToSink<'a, S: LineSink>(&'a mut S);

impl<S: LineSink> uniform::LineTo for ToSink<'_, S> {
    #[inline(always)]
    fn line_to(&mut self, p: Point) {
        self.0.line_to(p)
    }
}
