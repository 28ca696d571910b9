//! The general compositor: any shader, any blend mode, either blend space, through a clip
//! mask. (One colour, source-over, no clip, goes through the pixmap's own faster compositor,
//! to the same pixels within rounding.)

use super::color::{div255, linear_to_srgb, srgb_to_linear};
use crate::geom::Affine;
use crate::paint::{BlendMode, BlendSpace, Shader};
use crate::raster::{Mask, RowSink};

/// Coverage composited onto premultiplied sRGB pixels: `d + c · (B(s, d) − d)`.
pub(crate) struct Painter<'a, 'p> {
    /// The pixmap's bytes from row `top` on.
    pub px: &'a mut [u8],
    pub top: u32,
    pub width: usize,
    pub shader: &'a Shader<'p>,
    /// Device pixels to the shader's space.
    pub inv: Affine,
    pub mode: BlendMode,
    pub space: BlendSpace,
    pub clip: Option<&'a Mask>,
    /// The shader's colours for the span being drawn.
    pub src: Vec<[f32; 4]>,
}

/// sRGB decoding of an encoded value in `[0, 1]`, in f32.
#[inline]
pub(crate) fn decode_f32(v: f32) -> f32 {
    if v <= 0.040_45 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// A premultiplied sRGB-encoded colour in `[0, 1]` brought into linear light, premultiplied.
#[inline]
pub(crate) fn to_linear(c: [f32; 4]) -> [f32; 4] {
    let a = c[3];
    if a <= 0.0 {
        return [0.0; 4];
    }
    let f = |v: f32| decode_f32((v / a).min(1.0)) * a;
    [f(c[0]), f(c[1]), f(c[2]), a]
}

/// A stored pixel in `[0, 1]`, in the blend space.
#[inline(always)]
fn load(p: &[u8], space: BlendSpace) -> [f32; 4] {
    match space {
        BlendSpace::Srgb => [p[0], p[1], p[2], p[3]].map(|v| v as f32 * (1.0 / 255.0)),
        BlendSpace::Linear => {
            let a = p[3] as u32;
            if a == 0 {
                return [0.0; 4];
            }
            let af = a as f32 / 255.0;
            let f = |c: u8| srgb_to_linear(((c as u32 * 255 + a / 2) / a).min(255) as u8) * af;
            [f(p[0]), f(p[1]), f(p[2]), af]
        }
    }
}

/// Store a premultiplied colour of the blend space, rounded, no channel over alpha.
#[inline(always)]
fn store(p: &mut [u8], c: [f32; 4], space: BlendSpace) {
    let a = (c[3].clamp(0.0, 1.0) * 255.0 + 0.5) as u8;
    match space {
        BlendSpace::Srgb => {
            for k in 0..3 {
                p[k] = ((c[k].max(0.0) * 255.0 + 0.5) as u32).min(a as u32) as u8;
            }
        }
        BlendSpace::Linear => {
            if a == 0 {
                p[..3].fill(0);
            } else {
                let af = c[3];
                for k in 0..3 {
                    let enc = linear_to_srgb((c[k] / af).clamp(0.0, 1.0)) as u32;
                    p[k] = div255(enc * a as u32);
                }
            }
        }
    }
    p[3] = a;
}

impl<'a, 'p> Painter<'a, 'p> {
    /// A painter of `paint` onto `px`, the bytes of a pixmap `width` pixels wide from row `top`
    /// on, whose device pixels map to the shader's space by `inv`.
    pub(crate) fn new(
        px: &'a mut [u8],
        top: u32,
        width: usize,
        paint: &'a crate::paint::Paint<'p>,
        inv: Affine,
        clip: Option<&'a Mask>,
    ) -> Self {
        Painter {
            px,
            top,
            width,
            shader: &paint.shader,
            inv,
            mode: paint.blend_mode,
            space: paint.blend,
            clip,
            src: Vec::new(),
        }
    }
}

impl Painter<'_, '_> {
    /// Composite pixels `x0 .. x0 + n` of row `y`, pixel `i` with coverage `cov(i)`.
    #[inline]
    fn paint(&mut self, y: u32, x0: u32, n: usize, cov: impl Fn(usize) -> u8) {
        self.src.resize(n, [0.0; 4]);
        self.shader.shade_row(&self.inv, y, x0, &mut self.src);
        if self.space == BlendSpace::Linear {
            for s in &mut self.src {
                *s = to_linear(*s);
            }
        }
        let row = (y - self.top) as usize * self.width;
        let clip_row = y as usize * self.width;
        let clip = self.clip;
        // Pixel `i`'s coverage times the clip's value there, in `[0, 1]`; `None` for 0.
        let cover = |i: usize| {
            let m = clip.map_or(255, |m| m.data[clip_row + x0 as usize + i]) as u32;
            let c = cov(i) as u32 * m;
            (c != 0).then(|| c as f32 * (1.0 / 65025.0))
        };
        if self.mode == BlendMode::SourceOver && self.space == BlendSpace::Srgb {
            // Source-over on the encoded values: `s·c + d·(1 − αs·c)`, the formula of the
            // general road below, without its steps.
            for i in 0..n {
                let Some(cf) = cover(i) else {
                    continue;
                };
                let s = self.src[i];
                let o = (row + x0 as usize + i) * 4;
                let p = &mut self.px[o..o + 4];
                if cf == 1.0 && s[3] == 1.0 {
                    store(p, s, BlendSpace::Srgb);
                    continue;
                }
                let k = 1.0 - s[3] * cf;
                let mut out = [0.0f32; 4];
                for j in 0..4 {
                    out[j] = s[j] * cf + p[j] as f32 * (1.0 / 255.0) * k;
                }
                store(p, out, BlendSpace::Srgb);
            }
            return;
        }
        for i in 0..n {
            let Some(cf) = cover(i) else {
                continue;
            };
            let o = (row + x0 as usize + i) * 4;
            let p = &mut self.px[o..o + 4];
            let d = load(p, self.space);
            let r = self.mode.blend(self.src[i], d);
            let out = [0, 1, 2, 3].map(|k| d[k] + (r[k] - d[k]) * cf);
            store(p, out, self.space);
        }
    }
}

impl RowSink for Painter<'_, '_> {
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        self.paint(y, x0, cov.len(), |i| cov[i]);
    }

    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        self.paint(y, x0, len as usize, |_| cov);
    }
}

/// `encode_f32` is the inverse of [`decode_f32`].
#[cfg(test)]
#[test]
fn transfer_functions_invert() {
    use crate::paint::encode_f32;
    for i in 0..=1000 {
        let v = i as f32 / 1000.0;
        assert!((encode_f32(decode_f32(v)) - v).abs() < 1e-5, "{v}");
    }
}
