//! The RGBA8 premultiplied pixmap.

use super::color::{div255, linear_to_srgb, srgb_to_linear, Color};
use crate::geom::Affine;
use crate::path::Path;
use crate::raster::memory::LazyBytes;
use crate::raster::{check_size, fill_path_into, FillRule, Mask, RasterError, RowSink};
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

/// How a fill is drawn.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    /// The colour. Default: opaque black.
    pub color: Color,
    /// The fill rule. Default: non-zero.
    pub fill_rule: FillRule,
    /// The compositing space. Default: [`BlendSpace::Srgb`].
    pub blend: BlendSpace,
    /// Flattening tolerance in pixels. Default: [`crate::flatten::DEFAULT_TOLERANCE`].
    pub tolerance: f64,
}

impl Default for Paint {
    fn default() -> Self {
        Paint {
            color: Color::BLACK,
            fill_rule: FillRule::NonZero,
            blend: BlendSpace::Srgb,
            tolerance: crate::flatten::DEFAULT_TOLERANCE,
        }
    }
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

    /// Fill a path (in path units, mapped to pixels by `transform`) with the paint's colour,
    /// fill rule, compositing space and flattening tolerance. Every pixel gets the exact area of
    /// the (flattened) shape inside it as coverage.
    ///
    /// ```
    /// use casteljau::{Affine, Color, FillRule, Paint, Path, Pixmap};
    ///
    /// // A 10 × 10 square in path units, scaled 2× onto a 40 × 40 pixmap and moved right.
    /// let square = Path::from_svg("M 0 0 h 10 v 10 h -10 Z").unwrap();
    /// let mut pixmap = Pixmap::new(40, 40).unwrap();
    /// let paint = Paint { color: Color::BLACK, fill_rule: FillRule::EvenOdd, ..Paint::default() };
    /// let t = Affine::translate(10.5, 0.0) * Affine::scale(2.0, 2.0);
    /// pixmap.fill_path(&square, &paint, &t).unwrap();
    /// assert_eq!(pixmap.pixel(20, 10), Some([0, 0, 0, 255]));
    /// // The left edge at x = 10.5 covers half of column 10: alpha round(255 × ½).
    /// assert_eq!(pixmap.pixel(10, 10), Some([0, 0, 0, 128]));
    /// assert_eq!(pixmap.pixel(5, 10), Some([0, 0, 0, 0]));
    /// ```
    pub fn fill_path(
        &mut self,
        path: &Path,
        paint: &Paint,
        transform: &Affine,
    ) -> Result<(), RasterError> {
        let (w, h) = (self.width, self.height);
        let len = w as usize * h as usize * 4;
        // Nothing written yet: the rows are zeroed as the fill reaches them (the compositor
        // grows the buffer to each row it is given), the rest after it.
        let (mut data, zero) = self.data.take();
        // Huge pages for the rows of a large shape (see `raster::memory`): the same bytes.
        crate::raster::memory::advise_for_fill(&mut data, (w, h, 4), path, transform);
        let mut sink = Compositor {
            zero,
            data: &mut data,
            width: w as usize,
            color: paint.color,
            blend: paint.blend,
            pattern: Vec::new(),
            append: len >= crate::raster::memory::APPEND_FROM,
            len,
        };
        let done = fill_path_into(
            path,
            transform,
            paint.fill_rule,
            paint.tolerance,
            w,
            h,
            &mut sink,
        );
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
            let cov = &data[m0..m0 + (x1 - x0) as usize];
            let o = ((y * w + x0) * 4) as usize;
            composite_span(&mut px[o..o + cov.len() * 4], cov, color, blend);
        }
    }

    /// Straight-alpha RGBA bytes (what PNG stores).
    pub fn to_straight_rgba(&self) -> Vec<u8> {
        let mut out = self.bytes().to_vec();
        for px in out.chunks_exact_mut(4) {
            let a = px[3] as u32;
            if a != 0 && a != 255 {
                for c in &mut px[..3] {
                    *c = ((*c as u32 * 255 + a / 2) / a).min(255) as u8;
                }
            }
        }
        out
    }

    /// Encode as PNG (8-bit RGBA).
    pub fn encode_png(&self) -> Result<Vec<u8>, ImageError> {
        let mut out = Vec::new();
        self.write_png(&mut out)?;
        Ok(out)
    }

    /// Encode as PNG (8-bit RGBA) into a writer. An opaque image is encoded from its own bytes
    /// (premultiplied and straight alpha agree there); others through a straight-alpha copy.
    pub fn write_png(&self, w: impl std::io::Write) -> Result<(), ImageError> {
        use image::ImageEncoder;
        let opaque = self.bytes().chunks_exact(4).all(|px| px[3] == 255);
        let straight;
        let bytes = if opaque {
            self.bytes()
        } else {
            straight = self.to_straight_rgba();
            &straight
        };
        image::codecs::png::PngEncoder::new(w)
            .write_image(
                bytes,
                self.width,
                self.height,
                image::ExtendedColorType::Rgba8,
            )
            .map_err(|e| ImageError::Codec(e.to_string()))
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
        for px in data.chunks_exact_mut(4) {
            let a = px[3] as u32;
            for c in &mut px[..3] {
                *c = div255(*c as u32 * a);
            }
        }
        Ok(Pixmap::from_data(w, h, data)?)
    }

    /// Read a PNG file.
    pub fn load_png(path: impl AsRef<std::path::Path>) -> Result<Pixmap, ImageError> {
        Pixmap::decode_png(&std::fs::read(path).map_err(ImageError::Io)?)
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
            blend1(
                &mut v,
                cov as u16,
                self.color.premultiplied().map(u16::from),
            );
            fill_pixels(&mut self.data[r], v);
            return;
        }
        let c = [cov; 64];
        for p in self.data[r].chunks_mut(256) {
            composite_span(p, &c, self.color, self.blend);
        }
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
    let src16 = color.premultiplied().map(u16::from);
    v.reserve(cov.len() * 4);
    let mut blocks = cov.chunks_exact(16);
    for c in &mut blocks {
        let mut b = [0u8; 64];
        blend16(&mut b, c.try_into().unwrap(), src16);
        v.extend_from_slice(&b);
    }
    for &c in blocks.remainder() {
        let mut p = [0u8; 4];
        blend1(&mut p, c as u16, src16);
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

/// `x / 255` rounded, for `x` ≤ 255 · 255, in 16 bits (no step overflows: `x + 128` is at
/// most 65,152 and the rounding term at most 254), as [`div255`].
#[inline(always)]
fn div255_16(x: u16) -> u16 {
    let x = x + 128;
    (x + (x >> 8)) >> 8
}

/// Source-over of premultiplied `src` through 16 coverages onto 16 pixels, in 16-bit lanes
/// that vectorize on any x86-64 (no branch per pixel).
#[inline(always)]
fn blend16(p: &mut [u8; 64], c: &[u8; 16], src: [u16; 4]) {
    let mut out = *p;
    for (o, &cv) in out.chunks_exact_mut(4).zip(c) {
        blend1(o, cv as u16, src);
    }
    *p = out;
}

/// [`blend16`] for one pixel `p` (4 bytes), coverage `cv`.
#[inline(always)]
fn blend1(p: &mut [u8], cv: u16, src: [u16; 4]) {
    let inv = 255 - div255_16(src[3] * cv);
    for k in 0..4 {
        p[k] = (div255_16(src[k] * cv) + div255_16(p[k] as u16 * inv)) as u8;
    }
}

/// Source-over in sRGB, by blocks of 16 pixels; with `ZERO`, onto pixels known to be zero
/// (transparent), which are then not read (each block blended onto zeros on the stack; a
/// block of coverage 0 stays zero, unwritten): the same bytes either way.
#[inline(always)]
fn composite_srgb<const ZERO: bool>(px: &mut [u8], cov: &[u8], color: Color) {
    let src = color.premultiplied();
    let opaque = src[3] == 255;
    let src16 = src.map(u16::from);
    let n = cov.len().min(px.len() / 4);
    let whole = n / 16 * 16;
    let (px, tail) = px[..n * 4].split_at_mut(whole * 4);
    for (p, c) in px.chunks_exact_mut(64).zip(cov.chunks_exact(16)) {
        if c.iter().all(|&v| v == 0) {
            continue;
        }
        if opaque && c.iter().all(|&v| v == 255) {
            fill_pixels(p, src);
            continue;
        }
        let p: &mut [u8; 64] = p.try_into().unwrap();
        if ZERO {
            let mut b = [0u8; 64];
            blend16(&mut b, c.try_into().unwrap(), src16);
            *p = b;
        } else {
            blend16(p, c.try_into().unwrap(), src16);
        }
    }
    // The last pixels one by one, as in a block. Uncovered ones are not written: a write, even
    // of the same bytes, makes the system back a fresh page (2 MiB of them, zeroed, where the
    // pixmap has huge pages).
    for (p, &c) in tail.chunks_exact_mut(4).zip(&cov[whole..n]) {
        if c != 0 {
            if ZERO {
                let mut b = [0u8; 4];
                blend1(&mut b, c as u16, src16);
                p.copy_from_slice(&b);
            } else {
                blend1(p, c as u16, src16);
            }
        }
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
                    // Straight destination colour in linear light.
                    let dl = if p[3] == 0 {
                        0.0
                    } else {
                        srgb_to_linear(
                            ((p[k] as u32 * 255 + p[3] as u32 / 2) / p[3] as u32).min(255) as u8,
                        )
                    };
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
mod tests {
    use super::*;
    use crate::path::PathBuilder;

    /// The same image made a new pixmap (its rows written as the fill reaches them) and from
    /// given zeros (written in place).
    fn fresh_and_given(w: u32, h: u32) -> (Pixmap, Pixmap) {
        let fresh = Pixmap::new(w, h).unwrap();
        assert!(fresh.data.written().is_none(), "{w} × {h} is made lazily");
        let given = Pixmap::from_data(w, h, vec![0; w as usize * h as usize * 4]).unwrap();
        (fresh, given)
    }

    #[test]
    fn pixmaps_can_be_shared_between_threads() {
        fn shared<T: Send + Sync>() {}
        shared::<Pixmap>();
        // A new pixmap read from two threads at once: one of them zeroes it, both see zeros.
        let p = Pixmap::new(64, 64).unwrap();
        std::thread::scope(|s| {
            let a = s.spawn(|| p.data().iter().all(|&b| b == 0));
            let b = s.spawn(|| p.data().len());
            assert!(a.join().unwrap());
            assert_eq!(b.join().unwrap(), 64 * 64 * 4);
        });
    }

    #[test]
    fn a_new_pixmap_reads_as_zeros_however_it_is_read() {
        let (a, b) = fresh_and_given(37, 11);
        assert_eq!(a.pixel(36, 10), Some([0; 4]));
        assert!(
            a.data.written().is_none(),
            "a pixel read alone zeroes nothing"
        );
        assert_eq!(a.clone(), b);
        assert_eq!(a.data(), b.data());
        assert_eq!(a.to_straight_rgba(), b.to_straight_rgba());
        let (c, _) = fresh_and_given(5, 5);
        assert_eq!(
            c.encode_png().unwrap(),
            Pixmap::new(5, 5).unwrap().encode_png().unwrap()
        );
    }

    #[test]
    fn a_new_pixmap_fills_as_a_zeroed_one_on_every_road() {
        // A shape in the middle rows only (rows above and below are zeroed after), one that
        // crosses itself (the boundary road), a many-pointed star under even-odd, a path
        // wholly outside, and one with a point not finite (an error, nothing drawn).
        let star: String = (0..24)
            .map(|k| {
                let a = (k * 11 % 24) as f64 * std::f64::consts::TAU / 24.0;
                let c = if k == 0 { 'M' } else { 'L' };
                format!("{c} {} {} ", 150.0 + 140.0 * a.cos(), 90.0 + 80.0 * a.sin())
            })
            .collect();
        let cases = [
            ("M 40 60 C 200 20 260 160 40 120 Z", FillRule::NonZero),
            (
                "M 10 10 L 290 170 L 290 10 L 10 170 Z M 100 5 L 200 175 L 60 90 Z",
                FillRule::NonZero,
            ),
            (star.as_str(), FillRule::EvenOdd),
            ("M -50 -50 L -10 -50 L -10 -10 Z", FillRule::NonZero),
        ];
        // Opaque (runs copied), translucent (runs blended) and in linear light; in an image
        // whose rows are zeroed as reached and in one past `memory::APPEND_FROM`, whose new pixels
        // are appended; each filled a second time over the first, shifted (in place).
        let paints = [Color::rgba(20, 60, 200, 255), Color::rgba(200, 40, 10, 140)]
            .into_iter()
            .flat_map(|color| {
                [BlendSpace::Srgb, BlendSpace::Linear].map(|blend| Paint {
                    color,
                    blend,
                    ..Paint::default()
                })
            });
        for paint in paints {
            for (k, (d, rule)) in [1.0, 4.0].into_iter().flat_map(|k| cases.map(|c| (k, c))) {
                let (w, h) = ((300.0 * k) as u32, (180.0 * k) as u32);
                assert_eq!(
                    w as usize * h as usize * 4 >= crate::raster::memory::APPEND_FROM,
                    k > 1.0
                );
                let (mut a, mut b) = fresh_and_given(w, h);
                let p = Path::from_svg(d).unwrap();
                let paint = Paint {
                    fill_rule: rule,
                    ..paint
                };
                for t in [
                    Affine::scale(k, k),
                    Affine::translate(7.5, -3.25) * Affine::scale(k, k),
                ] {
                    a.fill_path(&p, &paint, &t).unwrap();
                    b.fill_path(&p, &paint, &t).unwrap();
                    assert_eq!(a.data().len(), w as usize * h as usize * 4);
                    assert!(a.data() == b.data(), "{d} at {w} × {h}, {paint:?}");
                }
            }
        }
        let (mut a, b) = fresh_and_given(30, 20);
        let p = Path::from_svg("M 1 1 L 20 1 L 20 20 Z").unwrap();
        assert!(a
            .fill_path(&p, &Paint::default(), &Affine::scale(f64::NAN, 1.0))
            .is_err());
        assert_eq!(a, b);
    }

    #[test]
    fn a_new_pixmap_filled_with_a_colour_is_that_colour_throughout() {
        for (w, h) in [(1, 1), (7, 3), (64, 9)] {
            let (mut a, mut b) = fresh_and_given(w, h);
            let c = Color::rgba(9, 80, 200, 200);
            a.fill(c);
            b.fill(c);
            assert_eq!(a, b, "{w} × {h}");
        }
    }

    #[test]
    fn fill_sets_every_pixel_to_the_premultiplied_colour() {
        // Sizes with and without a tail past the 64-byte blocks, and one of 4 MiB (advised).
        let c = Color::rgba(200, 100, 50, 128);
        for (w, h) in [(1, 1), (5, 3), (33, 7), (1024, 1024)] {
            let mut p = Pixmap::new(w, h).unwrap();
            p.fill(c);
            let v = c.premultiplied();
            assert!(p.data().chunks_exact(4).all(|px| px == v), "{w} × {h}");
        }
    }

    #[test]
    fn a_small_fill_writes_only_the_pages_it_covers() {
        // A 4 × 4 square in a fresh 4096 × 4096 pixmap (64 MiB, mapped afresh): the pages the
        // fill writes are the only ones backed. Each band writing an uncovered pixel (what the
        // last pixels of a span once did) would back 128 pages and more. Tried three times:
        // the kernel may merge another thread's new memory into the same mapping meanwhile.
        let p = crate::path::Path::from_svg("M 2000 2000 h 4 v 4 h -4 Z").unwrap();
        let mut grew = Vec::new();
        for _ in 0..3 {
            let mut px = Pixmap::new(4096, 4096).unwrap();
            let mid = px.data().as_ptr() as usize + px.data().len() / 2;
            let Some(before) = crate::raster::memory::smaps_kb(mid, "Rss") else {
                return;
            };
            px.fill_path(&p, &Paint::default(), &Affine::IDENTITY)
                .unwrap();
            let after = crate::raster::memory::smaps_kb(mid, "Rss").unwrap();
            assert!(px.pixel(2001, 2001).unwrap()[3] == 255);
            if after.saturating_sub(before) <= 64 {
                return;
            }
            grew.push(after - before);
        }
        panic!("the mapping grew by {grew:?} kB");
    }

    #[test]
    fn zero_and_huge_sizes_are_refused() {
        assert_eq!(Pixmap::new(0, 10), Err(RasterError::ZeroSize));
        assert!(matches!(
            Pixmap::new(100_000, 100_000),
            Err(RasterError::TooLarge { .. })
        ));
        assert!(matches!(
            Pixmap::new(u32::MAX, u32::MAX),
            Err(RasterError::TooLarge { .. })
        ));
    }

    #[test]
    fn pixel_data_of_the_wrong_length_is_refused_as_such() {
        assert_eq!(
            Pixmap::from_data(2, 2, vec![0; 15]),
            Err(RasterError::WrongLength {
                expected: 16,
                got: 15
            })
        );
        assert!(Pixmap::from_data(2, 2, vec![0; 16]).is_ok());
        assert_eq!(Pixmap::from_data(0, 2, vec![]), Err(RasterError::ZeroSize));
    }

    #[test]
    fn half_covered_pixel_blends() {
        let mut p = Pixmap::new(2, 1).unwrap();
        p.fill(Color::WHITE);
        let mut b = PathBuilder::new();
        b.move_to(0.0, 0.0)
            .line_to(0.5, 0.0)
            .line_to(0.5, 1.0)
            .line_to(0.0, 1.0)
            .close();
        let path = b.finish().unwrap();
        p.fill_path(&path, &Paint::default(), &Affine::IDENTITY)
            .unwrap();
        assert_eq!(p.pixel(0, 0), Some([127, 127, 127, 255]));
        assert_eq!(p.pixel(1, 0), Some([255, 255, 255, 255]));
        let mut q = Pixmap::new(1, 1).unwrap();
        q.fill(Color::WHITE);
        let paint = Paint {
            blend: BlendSpace::Linear,
            ..Paint::default()
        };
        q.fill_path(&path, &paint, &Affine::IDENTITY).unwrap();
        // Coverage 128/255 of black over white leaves 1 − 128/255 = 0.49804 of the light;
        // encoded: 1.055 · 0.49804^(1/2.4) − 0.055 = 0.73405 → 187.2 → 187.
        assert_eq!(q.pixel(0, 0), Some([187, 187, 187, 255]));
    }

    #[test]
    fn png_round_trip() {
        let mut p = Pixmap::new(3, 2).unwrap();
        p.fill(Color::rgba(10, 200, 30, 255));
        let q = Pixmap::decode_png(&p.encode_png().unwrap()).unwrap();
        assert_eq!(p, q);
        assert!(Pixmap::decode_png(b"not a png").is_err());
    }

    /// Source-over through coverage, channel by channel in `f64`: what the 16-bit lanes must
    /// give, bit for bit.
    fn over(src: [u8; 4], c: u8, d: [u8; 4]) -> [u8; 4] {
        let r = |x: f64| (x / 255.0).round();
        let s = src.map(|v| r(v as f64 * c as f64));
        let inv = 255.0 - s[3];
        [0, 1, 2, 3].map(|k| (s[k] + r(d[k] as f64 * inv)).min(255.0) as u8)
    }

    #[test]
    fn lane_blend_is_the_blend_of_each_channel() {
        // Every coverage, over pixels with channels above their alpha too (bytes of a user's
        // buffer), one pixel at a time and in spans of whole blocks and a tail.
        let dests = [
            [0, 0, 0, 0],
            [255, 255, 255, 255],
            [255, 255, 255, 0],
            [1, 128, 254, 200],
            [200, 17, 90, 90],
            [0, 0, 0, 255],
        ];
        for src in [
            [20, 60, 200, 255],
            [255, 255, 255, 255],
            [128, 0, 77, 128],
            [9, 250, 3, 11],
            [0, 0, 0, 0],
        ] {
            for c in 0..=255u8 {
                for d in dests {
                    let color = Color::rgba(src[0], src[1], src[2], src[3]);
                    let mut px = d;
                    composite_span(&mut px, &[c], color, BlendSpace::Srgb);
                    let pre = color.premultiplied();
                    let want = if c == 0 { d } else { over(pre, c, d) };
                    assert_eq!(px, want, "src {src:?} c {c} over {d:?}");
                }
            }
        }
        // Spans of 16 + 16 + 16 + 5 pixels: a block of mixed coverage, one clear, one full,
        // and a tail, over the pixels above in turn.
        let covs: Vec<u8> = (0..53)
            .map(|k| match k {
                0..=15 => (k * 37 % 256) as u8,
                16..=31 => 0,
                32..=47 => 255,
                _ => (k * 91 % 256) as u8,
            })
            .collect();
        for src in [[20, 60, 200, 255], [128, 0, 77, 128]] {
            let color = Color::rgba(src[0], src[1], src[2], src[3]);
            let pre = color.premultiplied();
            let mut px: Vec<u8> = (0..53).flat_map(|k| dests[k % dests.len()]).collect();
            let want: Vec<u8> = (0..53)
                .flat_map(|k| {
                    let d = dests[k % dests.len()];
                    if covs[k] == 0 {
                        d
                    } else {
                        over(pre, covs[k], d)
                    }
                })
                .collect();
            composite_span(&mut px, &covs, color, BlendSpace::Srgb);
            assert_eq!(px, want, "src {src:?}");
        }
    }
}
