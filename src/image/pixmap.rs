//! The RGBA8 premultiplied pixmap.

use super::color::{div255, linear_to_srgb, srgb_to_linear, Color};
use super::painter::Painter;
use crate::geom::{Affine, Rect};
use crate::paint::{Paint, PixmapPaint};
use crate::path::Path;
use crate::raster::memory::LazyBytes;
use crate::raster::{
    check_size, fill_path_painted, FillRule, Mask, RasterError, Recorded, RowSink,
};
use crate::stroke::{Stroke, StrokeError};
use core::fmt;

/// Where source-over compositing happens.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BlendSpace {
    /// On the sRGB-encoded values (what browsers and tiny-skia do for paths).
    #[default]
    Srgb,
    /// In linear light: colours are decoded, blended by coverage, and encoded again.
    Linear,
}

/// Why an image operation failed.
#[derive(Debug)]
pub enum ImageError {
    /// The size is zero or too large.
    Raster(RasterError),
    /// Reading or writing the file failed.
    Io(std::io::Error),
    /// PNG encoding or decoding failed (a file that is not a PNG, or a corrupt one).
    Codec(String),
}

impl fmt::Display for ImageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ImageError::Raster(e) => e.fmt(f),
            ImageError::Io(e) => e.fmt(f),
            ImageError::Codec(e) => write!(f, "PNG: {e}"),
        }
    }
}

impl std::error::Error for ImageError {}

impl From<RasterError> for ImageError {
    fn from(e: RasterError) -> Self {
        ImageError::Raster(e)
    }
}

/// An RGBA8 image, premultiplied, sRGB-encoded, row-major, top row first.
///
/// A new pixmap is transparent. Its memory is written when first needed: a first fill writes
/// each row as it reaches it, rather than zeroing the whole buffer ahead.
#[derive(Clone)]
pub struct Pixmap {
    width: u32,
    height: u32,
    /// The pixels (see [`LazyBytes`] for when they are written).
    data: LazyBytes,
}

impl PartialEq for Pixmap {
    fn eq(&self, o: &Pixmap) -> bool {
        (self.width, self.height) == (o.width, o.height) && self.bytes() == o.bytes()
    }
}

impl Eq for Pixmap {}

impl fmt::Debug for Pixmap {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Pixmap")
            .field("width", &self.width)
            .field("height", &self.height)
            .field("data", &self.bytes())
            .finish()
    }
}

impl Pixmap {
    /// A transparent pixmap. Errors for a zero size or one too large to allocate.
    pub fn new(width: u32, height: u32) -> Result<Pixmap, RasterError> {
        check_size(width, height)?;
        let len = (width as usize)
            .checked_mul(height as usize)
            .and_then(|n| n.checked_mul(4));
        let len = len.ok_or(RasterError::too_large(width, height))?;
        Ok(Pixmap {
            width,
            height,
            data: LazyBytes::zeroed(len, (width, height))?,
        })
    }

    /// A pixmap holding `data` (of the right length).
    fn with(width: u32, height: u32, data: Vec<u8>) -> Pixmap {
        Pixmap {
            width,
            height,
            data: LazyBytes::from_vec(data),
        }
    }

    /// The bytes, zeroed first if none were written yet.
    fn bytes(&self) -> &[u8] {
        self.data.get()
    }

    /// The bytes to write, zeroed first if none were written yet.
    fn bytes_mut(&mut self) -> &mut Vec<u8> {
        self.data.get_mut()
    }

    /// A pixmap from premultiplied RGBA data.
    pub fn from_data(width: u32, height: u32, data: Vec<u8>) -> Result<Pixmap, RasterError> {
        check_size(width, height)?;
        let expected = width as u64 * height as u64 * 4;
        if data.len() as u64 != expected {
            return Err(RasterError::WrongLength {
                expected,
                got: data.len() as u64,
            });
        }
        Ok(Pixmap::with(width, height, data))
    }

    /// Width.
    pub fn width(&self) -> u32 {
        self.width
    }
    /// Height.
    pub fn height(&self) -> u32 {
        self.height
    }
    /// The premultiplied RGBA bytes.
    pub fn data(&self) -> &[u8] {
        self.bytes()
    }
    /// The premultiplied RGBA of one pixel.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.width || y >= self.height {
            return None;
        }
        // Nothing written yet: transparent, without zeroing the rest.
        let Some(d) = self.data.written() else {
            return Some([0; 4]);
        };
        let o = (y as usize * self.width as usize + x as usize) * 4;
        Some([d[o], d[o + 1], d[o + 2], d[o + 3]])
    }

    /// Fill every pixel with a colour (replacing, not blending).
    pub fn fill(&mut self, c: Color) {
        let (rows, row) = (self.height as usize, self.width as usize * 4);
        if self.data.written().is_none() {
            // Nothing written yet: the colour goes straight into the memory, not over zeros.
            let (mut v, _) = self.data.take();
            extend_from(&mut v, &pattern(c.premultiplied(), row / 4), rows * row);
            self.data.put(v);
            return;
        }
        let data = self.bytes_mut();
        // Every row is written: huge pages for them all (see `raster::memory`).
        crate::raster::memory::advise_rows(data, row, 0, rows);
        fill_from(data, &pattern(c.premultiplied(), row / 4));
    }

    /// Fill a path (in path units, mapped to pixels by `transform`) with a paint, under a
    /// fill rule, through an optional clip mask of the pixmap's size. Every pixel gets the
    /// exact area of the (flattened) shape inside it as coverage, times the mask's value
    /// there (or 255 where its centre is inside, when the paint is not anti-aliased).
    ///
    /// ```
    /// use casteljau::{Affine, Color, FillRule, Paint, Path, Pixmap};
    ///
    /// // A 10 × 10 square in path units, scaled 2× onto a 40 × 40 pixmap and moved right.
    /// let square = Path::from_svg("M 0 0 h 10 v 10 h -10 Z").unwrap();
    /// let mut pixmap = Pixmap::new(40, 40).unwrap();
    /// let t = Affine::translate(10.5, 0.0) * Affine::scale(2.0, 2.0);
    /// pixmap.fill_path(&square, &Paint::default(), FillRule::EvenOdd, &t, None).unwrap();
    /// assert_eq!(pixmap.pixel(20, 10), Some([0, 0, 0, 255]));
    /// // The left edge at x = 10.5 covers half of column 10: alpha round(255 × ½).
    /// assert_eq!(pixmap.pixel(10, 10), Some([0, 0, 0, 128]));
    /// assert_eq!(pixmap.pixel(5, 10), Some([0, 0, 0, 0]));
    /// ```
    ///
    /// Errors: a transform or tolerance that is not finite; a mask of another size.
    pub fn fill_path(
        &mut self,
        path: &Path,
        paint: &Paint,
        rule: FillRule,
        transform: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), RasterError> {
        self.fill_shaded(path, paint, rule, transform, transform, clip)
    }

    /// [`Pixmap::fill_path`] with the shader mapped to pixels by its own transform (a
    /// hairline's outline is in pixels, its paint in the path's units).
    fn fill_shaded(
        &mut self,
        path: &Path,
        paint: &Paint,
        rule: FillRule,
        transform: &Affine,
        shader_to_device: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), RasterError> {
        let source = Coverage {
            path,
            rule,
            transform,
        };
        self.composite(source, paint, shader_to_device, clip)
    }

    /// Composite a fill's coverage with a paint, through an optional clip: the fast
    /// compositor for one colour source-over, the painter for the rest.
    fn composite(
        &mut self,
        source: Coverage<'_>,
        paint: &Paint,
        shader_to_device: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), RasterError> {
        let (w, h) = (self.width, self.height);
        let Some(plan) = Plan::of(paint, shader_to_device, clip, (w, h))? else {
            return Ok(());
        };
        match plan {
            Plan::Solid(color) => self.fill_solid(source, color, paint, (w, h)),
            Plan::Painted(_) if source.shared_pays((w, h)) => {
                // Shading costs far more than rasterizing: rasterized here, painted on
                // every core.
                let mut coverage = Recorded::new();
                source.give(paint, (w, h), &mut coverage)?;
                self.composite_rows(&[(&coverage, &plan, paint)], clip);
                Ok(())
            }
            Plan::Painted(inv) => {
                let px = self.data.get_mut();
                let mut painter = Painter::new(px, 0, w as usize, paint, inv, clip);
                source.give(paint, (w, h), &mut painter)
            }
        }
    }

    /// The coverage a [`Pixmap::fill_path`] onto a `width × height` pixmap would composite,
    /// rasterized without the pixmap (on another thread, say), with its paint, for
    /// [`Pixmap::composite_recorded`] to composite later: the same pixels as the fill.
    /// `None` when the paint paints nothing.
    pub(crate) fn record_fill<'p>(
        size: (u32, u32),
        path: &Path,
        paint: Paint<'p>,
        rule: FillRule,
        transform: &Affine,
    ) -> Result<Option<RecordedFill<'p>>, RasterError> {
        RecordedFill::new(size, path, paint, rule, transform, transform)
    }

    /// The coverage a [`Pixmap::stroke_path`] would composite, as [`Pixmap::record_fill`]
    /// gives a fill's.
    pub(crate) fn record_stroke<'p>(
        size: (u32, u32),
        path: &Path,
        paint: Paint<'p>,
        stroke: &Stroke,
        transform: &Affine,
    ) -> Result<Option<RecordedFill<'p>>, StrokeError> {
        let Some((outline, to_device)) = stroke_outline(size, path, stroke, transform)? else {
            return Ok(None);
        };
        let r = RecordedFill::new(
            size,
            &outline,
            paint,
            FillRule::NonZero,
            &to_device,
            transform,
        );
        Ok(r?)
    }

    /// Composite fills recorded for a pixmap of this size, in order: the same pixels as
    /// compositing each in turn, the rows shared among the threads of the current rayon pool
    /// (each pixel's value depends on its own fills only, in their order).
    pub(crate) fn composite_recorded(&mut self, fills: &[&RecordedFill<'_>]) {
        let fills: Vec<_> = fills
            .iter()
            .map(|f| (&f.coverage, &f.plan, &f.paint))
            .collect();
        self.composite_rows(&fills, None);
    }

    /// Composite recorded coverage in order, each with its plan and paint, through an
    /// optional clip, the rows shared among the threads of the current rayon pool.
    fn composite_rows(&mut self, fills: &[(&Recorded, &Plan, &Paint)], clip: Option<&Mask>) {
        use rayon::prelude::*;
        let (w, h) = (self.width as usize, self.height as usize);
        if fills.is_empty() {
            return;
        }
        // The rows the fills cover, in bands enough for each thread to take several (how
        // they are cut changes no pixel).
        let Some((y0, y1)) = fills
            .iter()
            .filter_map(|f| f.0.rows())
            .reduce(|a, b| (a.0.min(b.0), a.1.max(b.1)))
        else {
            return;
        };
        let (y0, y1) = (y0 as usize, (y1 as usize).min(h));
        let rows = (y1 - y0).div_ceil(8 * rayon::current_num_threads()).max(4);
        let px = &mut self.data.get_mut()[y0 * w * 4..y1 * w * 4];
        px.par_chunks_mut(rows * w * 4)
            .enumerate()
            .for_each(|(band, px)| {
                let top = (y0 + band * rows) as u32;
                let bottom = top + (px.len() / (w * 4)) as u32;
                for &(coverage, plan, paint) in fills {
                    match *plan {
                        Plan::Solid(color) => {
                            let mut sink = OntoRows {
                                px: &mut *px,
                                top,
                                width: w,
                                color,
                                blend: paint.blend,
                            };
                            coverage.replay_rows(top..bottom, &mut sink);
                        }
                        Plan::Painted(inv) => {
                            let mut painter = Painter::new(px, top, w, paint, inv, clip);
                            coverage.replay_rows(top..bottom, &mut painter);
                        }
                    }
                }
            });
    }

    /// Stroke a path: fill its stroke outline ([`Path::stroke`], made in path units, so a
    /// transform that stretches unevenly gives an elliptical pen, as SVG says) with a paint,
    /// through an optional clip mask. A width of 0 is a hairline one device pixel wide.
    ///
    /// ```
    /// use casteljau::stroke::{LineCap, Stroke};
    /// use casteljau::{Affine, Color, Paint, Path, Pixmap};
    ///
    /// let mut pixmap = Pixmap::new(20, 20).unwrap();
    /// let line = Path::from_svg("M 2 10 H 18").unwrap();
    /// let stroke = Stroke { width: 2.0, line_cap: LineCap::Round, ..Stroke::default() };
    /// pixmap.stroke_path(&line, &Paint::solid(Color::WHITE), &stroke, &Affine::IDENTITY, None)
    ///     .unwrap();
    /// assert_eq!(pixmap.pixel(10, 9), Some([255, 255, 255, 255]));
    /// assert_eq!(pixmap.pixel(10, 8), Some([0, 0, 0, 0]));
    /// ```
    ///
    /// Errors: as [`Path::stroke`] and [`Pixmap::fill_path`].
    pub fn stroke_path(
        &mut self,
        path: &Path,
        paint: &Paint,
        stroke: &Stroke,
        transform: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), StrokeError> {
        let Some((outline, to_device)) =
            stroke_outline((self.width, self.height), path, stroke, transform)?
        else {
            return Ok(());
        };
        Ok(self.fill_shaded(
            &outline,
            paint,
            FillRule::NonZero,
            &to_device,
            transform,
            clip,
        )?)
    }

    /// Fill a rectangle (in path units, mapped to pixels by `transform`).
    ///
    /// ```
    /// use casteljau::{Affine, Color, Paint, Pixmap, Rect};
    ///
    /// let mut pixmap = Pixmap::new(4, 4).unwrap();
    /// let r = Rect::new(1.0, 1.0, 3.0, 2.5);
    /// pixmap.fill_rect(r, &Paint::solid(Color::BLACK), &Affine::IDENTITY, None).unwrap();
    /// assert_eq!(pixmap.pixel(1, 1), Some([0, 0, 0, 255]));
    /// assert_eq!(pixmap.pixel(1, 2), Some([0, 0, 0, 128]));
    /// ```
    ///
    /// Errors: as [`Pixmap::fill_path`], and for a rectangle that is not finite.
    pub fn fill_rect(
        &mut self,
        rect: Rect,
        paint: &Paint,
        transform: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), RasterError> {
        let path =
            crate::image::draw::polygon_path(&rect.corners()).ok_or(RasterError::NonFinite)?;
        self.fill_path(&path, paint, FillRule::NonZero, transform, clip)
    }

    /// Draw a pixmap (an image, or a layer drawn on its own) whose top-left corner is at
    /// `(x, y)` in path units, mapped to pixels by `transform`: its pixels sampled as
    /// `paint.quality` says, times `paint.opacity`, blended by `paint.blend_mode`, through an
    /// optional clip mask. The image's edges are the exact area of its transformed rectangle;
    /// at whole-pixel translations each pixel is the image's own.
    ///
    /// A layer is a transparent pixmap drawn into, then drawn with this: SVG's group
    /// `opacity`, `mix-blend-mode` and `mask` (a mask made with [`Mask::from_pixmap`]).
    ///
    /// ```
    /// use casteljau::paint::{BlendMode, PixmapPaint};
    /// use casteljau::{Affine, Color, Pixmap};
    ///
    /// let mut layer = Pixmap::new(2, 2).unwrap();
    /// layer.fill(Color::rgba(255, 0, 0, 255));
    /// let mut pixmap = Pixmap::new(4, 4).unwrap();
    /// pixmap.fill(Color::WHITE);
    /// let paint = PixmapPaint { opacity: 0.5, blend_mode: BlendMode::Multiply, ..PixmapPaint::default() };
    /// pixmap.draw_pixmap(1, 1, &layer, &paint, &Affine::IDENTITY, None).unwrap();
    /// // Red multiplied onto white, at half opacity: (255, 128, 128).
    /// assert_eq!(pixmap.pixel(1, 1), Some([255, 128, 128, 255]));
    /// assert_eq!(pixmap.pixel(0, 0), Some([255, 255, 255, 255]));
    /// ```
    ///
    /// Errors: as [`Pixmap::fill_path`], and for an opacity that is not finite.
    pub fn draw_pixmap(
        &mut self,
        x: i32,
        y: i32,
        pixmap: &Pixmap,
        paint: &PixmapPaint,
        transform: &Affine,
        clip: Option<&Mask>,
    ) -> Result<(), RasterError> {
        let at = Affine::translate(x as f64, y as f64);
        let quality = match *transform * at {
            Affine([1.0, 0.0, 0.0, 1.0, e, f]) if e.fract() == 0.0 && f.fract() == 0.0 => {
                crate::paint::FilterQuality::Nearest
            }
            _ => paint.quality,
        };
        let shader = crate::paint::Pattern::new(
            pixmap,
            crate::paint::SpreadMode::Pad,
            quality,
            paint.opacity,
            at,
        )
        .map_err(|_| RasterError::NonFinite)?;
        let fill = Paint {
            shader,
            blend_mode: paint.blend_mode,
            blend: paint.blend,
            ..Paint::default()
        };
        let r = Rect::new(
            x as f64,
            y as f64,
            x as f64 + pixmap.width as f64,
            y as f64 + pixmap.height as f64,
        );
        self.fill_rect(r, &fill, transform, clip)
    }

    /// Multiply every pixel by a mask of the same size (`value / 255`): how a layer is masked
    /// before it is drawn.
    ///
    /// Errors: a mask of another size.
    pub fn apply_mask(&mut self, mask: &Mask) -> Result<(), RasterError> {
        mask.check_size(self.width, self.height)?;
        for (p, &m) in self.bytes_mut().chunks_exact_mut(4).zip(&mask.data) {
            for c in p {
                *c = div255(*c as u32 * m as u32);
            }
        }
        Ok(())
    }

    /// Composite coverage in one colour, source-over, anti-aliased: the fast compositor.
    fn fill_solid(
        &mut self,
        source: Coverage<'_>,
        color: Color,
        paint: &Paint,
        (w, h): (u32, u32),
    ) -> Result<(), RasterError> {
        let len = w as usize * h as usize * 4;
        // Nothing written yet: the rows are zeroed as the fill reaches them (the compositor
        // grows the buffer to each row it is given), the rest after it.
        let (mut data, zero) = self.data.take();
        // Huge pages for the rows of a large shape (see `raster::memory`): the same bytes.
        let bounds = crate::raster::memory::control_box(source.path, source.transform);
        crate::raster::memory::advise_for_fill(&mut data, (w, h, 4), bounds);
        let mut sink = Compositor {
            zero,
            data: &mut data,
            width: w as usize,
            color,
            blend: paint.blend,
            pattern: Vec::new(),
            append: len >= crate::raster::memory::APPEND_FROM,
            len,
        };
        let done = source.give(paint, (w, h), &mut sink);
        self.data.put(data);
        done
    }

    /// Composite a coverage mask whose top-left pixel lands at `(left, top)` (which may be
    /// partly or wholly outside; the outside part is skipped).
    pub fn draw_mask(&mut self, mask: &Mask, left: i64, top: i64, color: Color, blend: BlendSpace) {
        self.draw_coverage(&mask.data, mask.width, mask.height, left, top, color, blend);
    }

    /// Composite `mw × mh` coverage values (row-major) whose top-left pixel lands at
    /// `(left, top)`; the part outside the pixmap is skipped.
    #[allow(clippy::too_many_arguments)]
    pub fn draw_coverage(
        &mut self,
        data: &[u8],
        mw: u32,
        mh: u32,
        left: i64,
        top: i64,
        color: Color,
        blend: BlendSpace,
    ) {
        self.clipped_rows(data, mw, mh, left, top, |px, cov| {
            composite_span(px, cov, color, blend)
        });
    }

    /// `f` on each row of `mw × mh` values (row-major) placed with their top-left at `(left,
    /// top)`, clipped to the pixmap: the row's pixels' bytes and the values over them.
    fn clipped_rows<T>(
        &mut self,
        data: &[T],
        mw: u32,
        mh: u32,
        left: i64,
        top: i64,
        mut f: impl FnMut(&mut [u8], &[T]),
    ) {
        let (w, h) = (self.width as i64, self.height as i64);
        let x0 = left.max(0);
        let x1 = (left + mw as i64).min(w);
        if x1 <= x0 || data.len() < mw as usize * mh as usize {
            return;
        }
        let px = self.bytes_mut();
        for my in 0..mh as i64 {
            let y = top + my;
            if y < 0 || y >= h {
                continue;
            }
            let m0 = (my * mw as i64 + (x0 - left)) as usize;
            let values = &data[m0..m0 + (x1 - x0) as usize];
            let o = ((y * w + x0) * 4) as usize;
            f(&mut px[o..o + values.len() * 4], values);
        }
    }

    /// Composite `color` through a sub-pixel coverage (three linear coverages per pixel, red,
    /// green, blue: [`crate::font::LcdBitmap`]'s), each channel through its own, with the
    /// top-left at `(left, top)`. The alpha takes the largest of the three. In
    /// [`BlendSpace::Srgb`] the channels mix as encoded, in [`BlendSpace::Linear`] in linear
    /// light.
    ///
    /// ```
    /// use casteljau::image::{BlendSpace, Color, Pixmap};
    ///
    /// let mut p = Pixmap::new(1, 1)?;
    /// p.fill(Color::WHITE);
    /// // Black through red fully covered, green half, blue not at all.
    /// p.draw_lcd_coverage(&[[255, 128, 0]], 1, 1, 0, 0, Color::BLACK, BlendSpace::Srgb);
    /// assert_eq!(p.pixel(0, 0), Some([0, 127, 255, 255]));
    /// # Ok::<(), casteljau::raster::RasterError>(())
    /// ```
    #[allow(clippy::too_many_arguments)] // the same inputs as draw_coverage's
    pub fn draw_lcd_coverage(
        &mut self,
        data: &[[u8; 3]],
        mw: u32,
        mh: u32,
        left: i64,
        top: i64,
        color: Color,
        blend: BlendSpace,
    ) {
        let ca = color.a as f32 / 255.0;
        let src = [color.r, color.g, color.b];
        self.clipped_rows(data, mw, mh, left, top, |row, cov| {
            for (p, &c) in row.chunks_exact_mut(4).zip(cov) {
                if c == [0, 0, 0] {
                    continue;
                }
                let da = p[3] as f32 / 255.0;
                let a_max = ca * c.iter().copied().max().unwrap_or(0) as f32 / 255.0;
                let oa = a_max + da * (1.0 - a_max);
                let mut out = [0u8; 4];
                for k in 0..3 {
                    let a = ca * c[k] as f32 / 255.0;
                    let v = match blend {
                        // Premultiplied encoded values.
                        BlendSpace::Srgb => {
                            src[k] as f32 / 255.0 * a + p[k] as f32 / 255.0 * (1.0 - a)
                        }
                        BlendSpace::Linear => {
                            let dl = straight_linear(p, k);
                            let l = (srgb_to_linear(src[k]) * a + dl * da * (1.0 - a))
                                / oa.max(f32::MIN_POSITIVE);
                            linear_to_srgb(l.min(1.0)) as f32 / 255.0 * oa
                        }
                    };
                    out[k] = (v.min(oa) * 255.0 + 0.5) as u8;
                }
                out[3] = (oa * 255.0 + 0.5) as u8;
                p.copy_from_slice(&out);
            }
        });
    }

    /// Straight-alpha RGBA bytes (what PNG stores).
    pub fn to_straight_rgba(&self) -> Vec<u8> {
        let mut out = self.bytes().to_vec();
        unpremultiply(&mut out);
        out
    }

    /// Encode as PNG (8-bit RGBA).
    pub fn encode_png(&self) -> Result<Vec<u8>, ImageError> {
        let mut out = Vec::new();
        self.write_png(&mut out)?;
        Ok(out)
    }

    /// Encode as PNG (8-bit RGBA, straight alpha) into a writer, a row at a time: the
    /// memory it takes beyond the pixmap is one row and the encoder's window, whatever the
    /// image's size.
    pub fn write_png(&self, w: impl std::io::Write) -> Result<(), ImageError> {
        let codec = |e: png::EncodingError| ImageError::Codec(e.to_string());
        let mut enc = png::Encoder::new(w, self.width, self.height);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        // fdeflate: several times faster than zlib levels, files within some 10 % of them.
        enc.set_compression(png::Compression::Fast);
        let mut writer = enc.write_header().map_err(codec)?;
        let mut stream = writer.stream_writer().map_err(codec)?;
        let stride = self.width as usize * 4;
        let mut row = vec![0u8; stride];
        for src in self.bytes().chunks_exact(stride) {
            row.copy_from_slice(src);
            unpremultiply(&mut row);
            std::io::Write::write_all(&mut stream, &row).map_err(ImageError::Io)?;
        }
        stream.finish().map_err(codec)
    }

    /// Write a PNG file, streaming the encoder's output to it.
    pub fn save_png(&self, path: impl AsRef<std::path::Path>) -> Result<(), ImageError> {
        let f = std::fs::File::create(path).map_err(ImageError::Io)?;
        let mut w = std::io::BufWriter::new(f);
        self.write_png(&mut w)?;
        std::io::Write::flush(&mut w).map_err(ImageError::Io)
    }

    /// Decode a PNG (any colour type; converted to RGBA8 and premultiplied).
    pub fn decode_png(bytes: &[u8]) -> Result<Pixmap, ImageError> {
        let img = image::load_from_memory_with_format(bytes, image::ImageFormat::Png)
            .map_err(|e| ImageError::Codec(e.to_string()))?
            .to_rgba8();
        let (w, h) = img.dimensions();
        let mut data = img.into_raw();
        premultiply(&mut data);
        Ok(Pixmap::from_data(w, h, data)?)
    }

    /// Read a PNG file.
    pub fn load_png(path: impl AsRef<std::path::Path>) -> Result<Pixmap, ImageError> {
        Pixmap::decode_png(&std::fs::read(path).map_err(ImageError::Io)?)
    }
}

/// Straight RGBA8 to premultiplied, in place: each colour channel times alpha over 255,
/// rounded.
pub(crate) fn premultiply(px: &mut [u8]) {
    for px in px.chunks_exact_mut(4) {
        let a = px[3] as u32;
        for c in &mut px[..3] {
            *c = div255(*c as u32 * a);
        }
    }
}

/// Premultiplied RGBA8 to straight, in place: each colour channel times 255 over alpha,
/// rounded.
fn unpremultiply(px: &mut [u8]) {
    for px in px.chunks_exact_mut(4) {
        let a = px[3] as u32;
        if a != 0 && a != 255 {
            for c in &mut px[..3] {
                *c = ((*c as u32 * 255 + a / 2) / a).min(255) as u8;
            }
        }
    }
}

impl Mask {
    /// Encode as an 8-bit grayscale PNG (the coverage values as they are, linear).
    pub fn encode_png(&self) -> Result<Vec<u8>, ImageError> {
        let img = image::GrayImage::from_raw(self.width, self.height, self.data.clone())
            .ok_or_else(|| ImageError::Codec("buffer size".into()))?;
        let mut out = std::io::Cursor::new(Vec::new());
        img.write_to(&mut out, image::ImageFormat::Png)
            .map_err(|e| ImageError::Codec(e.to_string()))?;
        Ok(out.into_inner())
    }
}

/// One fill's coverage, rasterized ahead for a pixmap of a given size, with the paint it is
/// to be composited with ([`Pixmap::record_fill`], [`Pixmap::record_stroke`]).
pub(crate) struct RecordedFill<'p> {
    coverage: Recorded,
    plan: Plan,
    paint: Paint<'p>,
}

impl<'p> RecordedFill<'p> {
    fn new(
        size: (u32, u32),
        path: &Path,
        paint: Paint<'p>,
        rule: FillRule,
        transform: &Affine,
        shader_to_device: &Affine,
    ) -> Result<Option<RecordedFill<'p>>, RasterError> {
        let Some(plan) = Plan::of(&paint, shader_to_device, None, size)? else {
            return Ok(None);
        };
        let mut coverage = Recorded::new();
        let source = Coverage {
            path,
            rule,
            transform,
        };
        source.give(&paint, size, &mut coverage)?;
        Ok(Some(RecordedFill {
            coverage,
            plan,
            paint,
        }))
    }
}

/// Coverage in one colour, source-over, onto rows `top ..` of a pixmap whose pixels are all
/// there (the part of [`Compositor`] that writes over pixels written before: the same
/// bytes).
struct OntoRows<'a> {
    px: &'a mut [u8],
    top: u32,
    width: usize,
    color: Color,
    blend: BlendSpace,
}

impl OntoRows<'_> {
    fn pixels(&mut self, y: u32, x0: u32, len: usize) -> &mut [u8] {
        let o = ((y - self.top) as usize * self.width + x0 as usize) * 4;
        &mut self.px[o..o + len * 4]
    }
}

impl RowSink for OntoRows<'_> {
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        let (color, blend) = (self.color, self.blend);
        composite_span(self.pixels(y, x0, cov.len()), cov, color, blend);
    }

    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        let (color, blend) = (self.color, self.blend);
        composite_run(self.pixels(y, x0, len as usize), cov, color, blend);
    }
}

/// One coverage value composited onto pixels written before, in one colour.
fn composite_run(px: &mut [u8], cov: u8, color: Color, blend: BlendSpace) {
    if cov == 255 && blend == BlendSpace::Srgb && color.a == 255 {
        // Opaque over everything: the colour itself.
        fill_pixels(px, color.premultiplied());
        return;
    }
    let c = [cov; 64];
    for p in px.chunks_mut(256) {
        composite_span(p, &c, color, blend);
    }
}

/// A path to rasterize: the coverage a fill composites.
#[derive(Clone, Copy)]
struct Coverage<'a> {
    path: &'a Path,
    rule: FillRule,
    transform: &'a Affine,
}

thread_local! {
    /// Whether fills made on this thread may share their painting among the threads of the
    /// current rayon pool (see [`shared`]).
    static SHARED: core::cell::Cell<bool> = const { core::cell::Cell::new(false) };
}

/// Run `f` with the fills it makes on this thread sharing the painting of large shaded
/// fills among the threads of the current rayon pool (the same pixels: each thread paints
/// its own rows). What `svg::render` draws with; the drawing API on its own keeps to the
/// calling thread.
pub(crate) fn shared<R>(f: impl FnOnce() -> R) -> R {
    /// Puts the flag back as it was, however `f` ends.
    struct Restore(bool);
    impl Drop for Restore {
        fn drop(&mut self) {
            SHARED.set(self.0);
        }
    }
    let _restore = Restore(SHARED.replace(true));
    f()
}

/// The pixels of a fill's box from which a fill through a shader is painted on every core
/// (a 128 × 128 box; chosen, not tuned: smaller fills are left to the thread that made them).
const SHARED_FROM: f64 = 16384.0;

impl Coverage<'_> {
    /// Whether this fill's painting is shared among the threads of the current pool: inside
    /// [`shared`], more than one thread, and a box (clipped to the `w × h` image) of
    /// [`SHARED_FROM`] pixels or more.
    fn shared_pays(self, (w, h): (u32, u32)) -> bool {
        SHARED.get()
            && rayon::current_num_threads() > 1
            && crate::raster::memory::control_box(self.path, self.transform).is_some_and(|b| {
                let x = b.x1.min(w as f64) - b.x0.max(0.0);
                let y = b.y1.min(h as f64) - b.y0.max(0.0);
                x > 0.0 && y > 0.0 && x * y >= SHARED_FROM
            })
    }

    /// Give the coverage to `sink`, as `paint` has it rasterized (its tolerance, and
    /// anti-aliased or not) in a `w × h` image.
    fn give(
        self,
        paint: &Paint,
        (w, h): (u32, u32),
        sink: &mut impl RowSink,
    ) -> Result<(), RasterError> {
        fill_path_painted(
            self.path,
            self.transform,
            self.rule,
            paint.tolerance,
            paint.anti_alias,
            w,
            h,
            sink,
        )
    }
}

/// How a paint composites: in one colour by the fast compositor, or through a shader seen
/// from device pixels.
enum Plan {
    Solid(Color),
    Painted(Affine),
}

impl Plan {
    /// The plan for `paint`, whose shader is mapped to pixels by `shader_to_device`, through
    /// `clip` onto a `w × h` pixmap: `None` when it paints nothing (a shader squashed flat).
    ///
    /// Errors: a clip of another size, a transform that is not finite.
    fn of(
        paint: &Paint,
        shader_to_device: &Affine,
        clip: Option<&Mask>,
        (w, h): (u32, u32),
    ) -> Result<Option<Plan>, RasterError> {
        if let Some(m) = clip {
            m.check_size(w, h)?;
        }
        if !shader_to_device.is_finite() {
            return Err(RasterError::NonFinite);
        }
        Ok(match paint.solid_over() {
            Some(color) if clip.is_none() => Some(Plan::Solid(color)),
            _ => paint
                .shader
                .device_to_local(shader_to_device)
                .map(Plan::Painted),
        })
    }
}

/// A stroke's outline onto a `w × h` pixmap (cut to what can show there) and the transform
/// that maps it to pixels; `None` when the transform squashes the pen to nothing.
fn stroke_outline(
    (w, h): (u32, u32),
    path: &Path,
    stroke: &Stroke,
    transform: &Affine,
) -> Result<Option<(Path, Affine)>, StrokeError> {
    stroke.check()?;
    if !transform.is_finite() {
        return Err(StrokeError::Raster(RasterError::NonFinite));
    }
    let corners = Rect::new(0.0, 0.0, w as f64, h as f64).corners();
    if stroke.width == 0.0 {
        // A hairline: the (dashed) path moved to pixels, stroked 1 px wide there.
        let dashed = match &stroke.dash {
            Some(_) => path.stroke_dashes(stroke, transform.max_scale())?,
            None => path.clone(),
        };
        let hair = Stroke {
            width: 1.0,
            dash: None,
            ..stroke.clone()
        };
        let outline = dashed
            .transform(transform)?
            .stroke_within(&hair, 1.0, Some(corners))?;
        return Ok(Some((outline, Affine::IDENTITY)));
    }
    let scale = transform.max_scale();
    if scale == 0.0 {
        return Ok(None);
    }
    let image = transform.inverse().map(|inv| corners.map(|p| inv * p));
    let outline = path.stroke_within(stroke, scale, image)?;
    Ok(Some((outline, *transform)))
}

/// Coverage composited onto a pixmap's pixels as it comes.
struct Compositor<'a> {
    /// The pixels, as far as written: a pixel given beyond them grows them (with zeros) to it.
    data: &'a mut Vec<u8>,
    width: usize,
    color: Color,
    blend: BlendSpace,
    /// The opaque colour's [`pattern`], made at the first run that needs it.
    pattern: Vec<u8>,
    /// Whether pixels beyond those written are appended as they come, rather than zeroed a
    /// row at a time and then written: see [`crate::raster::memory::APPEND_FROM`].
    append: bool,
    /// The whole image's bytes.
    len: usize,
    /// Whether every pixel is zero before the fill (a new pixmap's rows, grown as the fill
    /// reaches them): each pixel is given once at most, so each is composited onto zero.
    zero: bool,
}

impl Compositor<'_> {
    /// The byte range of pixels `x0 .. x0 + len` of row `y`, the pixels written so far grown
    /// with zeros to its start (appending) or to the row's end.
    #[inline]
    fn reach(&mut self, y: u32, x0: u32, len: usize) -> core::ops::Range<usize> {
        let row = self.width * 4;
        let o = y as usize * row + x0 as usize * 4;
        crate::raster::memory::reach(self.data, o, o - x0 as usize * 4 + row, self.append);
        o..o + len * 4
    }
}

/// The shortest run a [`Compositor`] that appends takes as a run: below it, appending the
/// run's pixels with the span around it (blocks composited onto zeros on the stack) costs less
/// than a call to copy them on their own. Written in place (over pixels already there, or a
/// pixmap zeroed ahead), a span's pixels are each blended, and the default of 16 stays. The
/// figures are in docs/performance.md.
const APPENDED_RUN_MIN: usize = 64;

impl RowSink for Compositor<'_> {
    #[inline]
    fn run_min(&self) -> usize {
        // Rows still to come are appended unless the pixels are all there (zeroed ahead, or
        // filled before).
        if self.append && self.data.len() < self.len {
            APPENDED_RUN_MIN
        } else {
            crate::raster::RUN_MIN
        }
    }

    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        let r = self.reach(y, x0, cov.len());
        // Over the pixels written so far (zeros of a new pixmap, or pixels already there),
        // then appended (see `extend_composited`).
        let have = self.data.len().min(r.end);
        let (old, new) = cov.split_at((have - r.start) / 4);
        let px = &mut self.data[r.start..have];
        if self.zero && self.blend == BlendSpace::Srgb {
            composite_srgb::<true>(px, old, self.color);
        } else {
            composite_span(px, old, self.color, self.blend);
        }
        if !new.is_empty() {
            extend_composited(self.data, new, self.color, self.blend);
        }
    }

    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        let r = self.reach(y, x0, len as usize);
        if cov == 255 && self.blend == BlendSpace::Srgb && self.color.a == 255 {
            // Opaque over everything: the same bytes as the blend, at memory speed, and
            // appended where the pixels are not written yet (not zeroed first).
            if self.pattern.is_empty() {
                self.pattern = pattern(self.color.premultiplied(), self.width);
            }
            let have = self.data.len().min(r.end);
            fill_from(&mut self.data[r.start..have], &self.pattern);
            extend_from(self.data, &self.pattern, r.end - have);
            return;
        }
        crate::raster::memory::grow_to(self.data, r.end);
        if self.zero && self.blend == BlendSpace::Srgb {
            // One value over zeros: one pixel blended, the rest copies of it.
            let mut v = [0u8; 4];
            let src = self.color.premultiplied().map(u16::from);
            if src[3] == 255 {
                blend1::<true>(&mut v, cov as u16, src);
            } else {
                blend1::<false>(&mut v, cov as u16, src);
            }
            fill_pixels(&mut self.data[r], v);
            return;
        }
        composite_run(&mut self.data[r], cov, self.color, self.blend);
    }
}

/// `n` pixels of value `p`, but at most 1,024 (and at least one), for runs of it to be copied
/// from: the system's `memcpy` stores with the widest registers the machine has, where a loop
/// of ours may only use 16 bytes.
fn pattern(p: [u8; 4], n: usize) -> Vec<u8> {
    p.repeat(n.clamp(1, 1024))
}

/// Append the pixels [`composite_span`] makes of zeros with coverage `cov`: in sRGB each
/// block composited onto zeros on the stack, whose reads the compiler folds away (the same
/// bytes, without the loads right after the zeroing stores that would wait for them).
fn extend_composited(v: &mut Vec<u8>, cov: &[u8], color: Color, blend: BlendSpace) {
    let start = v.len();
    if blend != BlendSpace::Srgb {
        v.resize(start + cov.len() * 4, 0);
        composite_span(&mut v[start..], cov, color, blend);
        return;
    }
    if color.premultiplied()[3] == 255 {
        extend_blocks::<true>(v, cov, color)
    } else {
        extend_blocks::<false>(v, cov, color)
    }
}

/// [`extend_composited`] in sRGB, for an opaque colour or not.
#[inline(always)]
fn extend_blocks<const OPAQUE: bool>(v: &mut Vec<u8>, cov: &[u8], color: Color) {
    let src16 = color.premultiplied().map(u16::from);
    v.reserve(cov.len() * 4);
    let mut blocks = cov.chunks_exact(16);
    for c in &mut blocks {
        let mut b = [0u8; 64];
        blend16::<OPAQUE>(&mut b, c.try_into().unwrap(), src16);
        v.extend_from_slice(&b);
    }
    for &c in blocks.remainder() {
        let mut p = [0u8; 4];
        blend1::<OPAQUE>(&mut p, c as u16, src16);
        v.extend_from_slice(&p);
    }
}

/// Fill `px` with copies of `pattern` (whose length is a multiple of 4, as is that of `px`).
fn fill_from(px: &mut [u8], pattern: &[u8]) {
    for c in px.chunks_mut(pattern.len()) {
        c.copy_from_slice(&pattern[..c.len()]);
    }
}

/// Append `n` bytes of copies of `pattern` to `v`.
fn extend_from(v: &mut Vec<u8>, pattern: &[u8], mut n: usize) {
    v.reserve(n);
    while n > 0 {
        let k = n.min(pattern.len());
        v.extend_from_slice(&pattern[..k]);
        n -= k;
    }
}

/// Fill RGBA pixels with one value: 64-byte blocks stored from one pattern (stores only, no
/// reads of the destination), then the rest pixel by pixel.
fn fill_pixels(px: &mut [u8], v: [u8; 4]) {
    let mut block = [0u8; 64];
    for p in block.chunks_exact_mut(4) {
        p.copy_from_slice(&v);
    }
    let mut blocks = px.chunks_exact_mut(64);
    for b in &mut blocks {
        b.copy_from_slice(&block);
    }
    for p in blocks.into_remainder().chunks_exact_mut(4) {
        p.copy_from_slice(&v);
    }
}

/// Source-over of premultiplied `src` through 16 coverages onto 16 pixels ([`blend1`] each),
/// with `OPAQUE` for an opaque colour: in 16-bit lanes that vectorize on any x86-64 (no branch
/// per pixel).
#[inline(always)]
fn blend16<const OPAQUE: bool>(p: &mut [u8; 64], c: &[u8; 16], src: [u16; 4]) {
    let mut out = *p;
    for (o, &cv) in out.chunks_exact_mut(4).zip(c) {
        blend1::<OPAQUE>(o, cv as u16, src);
    }
    *p = out;
}

/// `x / 255` rounded, for `x` ≤ 255 · 255, in 16 bits (no step overflows: `x + 128` is at
/// most 65,153 and the rounding term at most 254), as [`div255`].
#[inline(always)]
fn div255_16(x: u16) -> u16 {
    let x = x + 128;
    (x + (x >> 8)) >> 8
}

/// Source-over for one pixel `p` (4 bytes), coverage `cv`: `s·c + p·(1 − αs·c)` with `c =
/// cv / 255`, within 1/255 of the exact source-over of the premultiplied colour. An opaque
/// colour (`OPAQUE`) as `div255(s·cv) + div255(p·(255 − cv))`: two roundings of at most ½, in
/// 16 bits. A translucent one rounded once, `(255·s·cv + p·(65025 − αs·cv)) / 65025` (at most
/// 33,162,750: 32 bits), half of the 1/255 from the colour's own rounding; as the opaque
/// formula, with `255 − αs·cv/255` rounded too, it would reach 1.5/255.
#[inline(always)]
fn blend1<const OPAQUE: bool>(p: &mut [u8], cv: u16, src: [u16; 4]) {
    if OPAQUE {
        let inv = 255 - cv;
        for k in 0..4 {
            p[k] = (div255_16(src[k] * cv) + div255_16(p[k] as u16 * inv)) as u8;
        }
        return;
    }
    let cv = cv as u32;
    let inv = 65025 - src[3] as u32 * cv;
    for k in 0..4 {
        let x = 255 * src[k] as u32 * cv + p[k] as u32 * inv;
        p[k] = ((x + 32512) / 65025) as u8;
    }
}

/// Source-over in sRGB, by blocks of 16 pixels; with `ZERO`, onto pixels known to be zero
/// (transparent), which are then not read (each block blended onto zeros on the stack; a
/// block of coverage 0 stays zero, unwritten): the same bytes either way.
#[inline(always)]
fn composite_srgb<const ZERO: bool>(px: &mut [u8], cov: &[u8], color: Color) {
    if color.premultiplied()[3] == 255 {
        composite_blocks::<ZERO, true>(px, cov, color)
    } else {
        composite_blocks::<ZERO, false>(px, cov, color)
    }
}

/// [`composite_srgb`] for an opaque colour or not.
#[inline(always)]
fn composite_blocks<const ZERO: bool, const OPAQUE: bool>(px: &mut [u8], cov: &[u8], color: Color) {
    let src = color.premultiplied();
    let src16 = src.map(u16::from);
    let n = cov.len().min(px.len() / 4);
    let whole = n / 16 * 16;
    let (px, tail) = px[..n * 4].split_at_mut(whole * 4);
    for (p, c) in px.chunks_exact_mut(64).zip(cov.chunks_exact(16)) {
        if c.iter().all(|&v| v == 0) {
            continue;
        }
        if OPAQUE && c.iter().all(|&v| v == 255) {
            fill_pixels(p, src);
            continue;
        }
        let p: &mut [u8; 64] = p.try_into().unwrap();
        if ZERO {
            let mut b = [0u8; 64];
            blend16::<OPAQUE>(&mut b, c.try_into().unwrap(), src16);
            *p = b;
        } else {
            blend16::<OPAQUE>(p, c.try_into().unwrap(), src16);
        }
    }
    // The last pixels one by one, as in a block. Uncovered ones are not written: a write, even
    // of the same bytes, makes the system back a fresh page (2 MiB of them, zeroed, where the
    // pixmap has huge pages).
    for (p, &c) in tail.chunks_exact_mut(4).zip(&cov[whole..n]) {
        if c != 0 {
            if ZERO {
                let mut b = [0u8; 4];
                blend1::<OPAQUE>(&mut b, c as u16, src16);
                p.copy_from_slice(&b);
            } else {
                blend1::<OPAQUE>(p, c as u16, src16);
            }
        }
    }
}

/// Channel `k` of a premultiplied pixel, straight (un-premultiplied) and in linear light.
fn straight_linear(p: &[u8], k: usize) -> f32 {
    if p[3] == 0 {
        0.0
    } else {
        srgb_to_linear(((p[k] as u32 * 255 + p[3] as u32 / 2) / p[3] as u32).min(255) as u8)
    }
}

/// Source-over of a solid colour through coverage onto premultiplied pixels.
fn composite_span(px: &mut [u8], cov: &[u8], color: Color, blend: BlendSpace) {
    match blend {
        BlendSpace::Srgb => composite_srgb::<false>(px, cov, color),
        BlendSpace::Linear => {
            let sl = [
                srgb_to_linear(color.r),
                srgb_to_linear(color.g),
                srgb_to_linear(color.b),
            ];
            let ca = color.a as f32 / 255.0;
            for (p, &c) in px.chunks_exact_mut(4).zip(cov) {
                if c == 0 {
                    continue;
                }
                let a = ca * (c as f32 / 255.0);
                let da = p[3] as f32 / 255.0;
                let oa = a + da * (1.0 - a);
                if oa <= 0.0 {
                    continue;
                }
                let mut out = [0u8; 4];
                for k in 0..3 {
                    let dl = straight_linear(p, k);
                    let l = (sl[k] * a + dl * da * (1.0 - a)) / oa;
                    let enc = linear_to_srgb(l) as u32;
                    out[k] = div255(enc * (oa * 255.0 + 0.5) as u32);
                }
                out[3] = (oa * 255.0 + 0.5) as u8;
                p.copy_from_slice(&out);
            }
        }
    }
}

#[cfg(test)]
mod tests;
