//! Paints: what colour a fill or stroke gives each pixel it covers, and how that colour
//! combines with the pixel already there.
//!
//! A [`Paint`] holds a [`Shader`] (a solid colour, a gradient or a pattern), a [`BlendMode`],
//! the space colours blend in ([`BlendSpace`]: sRGB-encoded values by default, as browsers,
//! SVG and tiny-skia blend; linear light when asked) and whether edges are anti-aliased.
//!
//! Every pixel is computed as `d' = d + c · (B(s, d) − d)`: `s` is the shader's colour at the
//! pixel's centre, `d` the pixel, `B` the blend mode, and `c` the coverage (the exact area of
//! the shape in the pixel, times a clip mask's value there). Colours are premultiplied
//! throughout and no colour ends over its alpha.
//!
//! # Example
//! ```
//! use casteljau::paint::{BlendMode, Paint};
//! use casteljau::{Affine, Color, FillRule, Path, Pixmap};
//!
//! let mut pixmap = Pixmap::new(10, 10).unwrap();
//! pixmap.fill(Color::rgba(128, 128, 128, 255));
//! let square = Path::from_svg("M 0 0 H 10 V 10 H 0 Z").unwrap();
//! let paint = Paint { blend_mode: BlendMode::Screen, ..Paint::solid(Color::rgba(128, 0, 0, 255)) };
//! pixmap.fill_path(&square, &paint, FillRule::NonZero, &Affine::IDENTITY, None).unwrap();
//! // Screen: 1 − (1 − ½)(1 − ½) = ¾ in red, grey elsewhere.
//! assert_eq!(pixmap.pixel(5, 5), Some([192, 128, 128, 255]));
//! ```

mod blend;
mod shader;

#[cfg(test)]
mod tests;

pub use crate::image::BlendSpace;
pub use blend::BlendMode;
#[cfg(test)]
pub(crate) use shader::encode_f32;
pub use shader::{
    ColorInterpolation, FilterQuality, Gradient, GradientStop, LinearGradient, Pattern,
    RadialGradient, Shader, SpreadMode, SweepGradient,
};

use crate::image::Color;
use core::fmt;

/// How a fill or stroke is painted.
#[derive(Clone, Debug, PartialEq)]
pub struct Paint<'a> {
    /// The colours. Default: opaque black.
    pub shader: Shader<'a>,
    /// How they combine with the pixels under them. Default: source-over.
    pub blend_mode: BlendMode,
    /// The space they blend in. Default: [`BlendSpace::Srgb`], on the encoded values.
    pub blend: BlendSpace,
    /// Whether edges are anti-aliased (the exact area of the shape in each pixel). Without,
    /// a pixel is covered when its centre is inside (SVG's `shape-rendering="crispEdges"`).
    /// Default: true.
    pub anti_alias: bool,
    /// Flattening tolerance in pixels. Default: [`crate::flatten::DEFAULT_TOLERANCE`].
    pub tolerance: f64,
}

impl Default for Paint<'_> {
    fn default() -> Self {
        Paint::solid(Color::BLACK)
    }
}

impl Paint<'_> {
    /// A paint of one colour, with the other defaults.
    pub fn solid(color: Color) -> Paint<'static> {
        Paint {
            shader: Shader::Solid(color),
            blend_mode: BlendMode::SourceOver,
            blend: BlendSpace::Srgb,
            anti_alias: true,
            tolerance: crate::flatten::DEFAULT_TOLERANCE,
        }
    }

    /// A paint of a shader, with the other defaults.
    pub fn shader(shader: Shader<'_>) -> Paint<'_> {
        Paint {
            shader,
            ..Paint::solid(Color::BLACK)
        }
    }

    /// Whether this is the plain case: one colour, source-over, anti-aliased.
    pub(crate) fn solid_over(&self) -> Option<Color> {
        match self.shader {
            Shader::Solid(c) if self.blend_mode == BlendMode::SourceOver && self.anti_alias => {
                Some(c)
            }
            _ => None,
        }
    }
}

/// How [`crate::Pixmap::draw_pixmap`] draws an image (or a layer) onto a pixmap.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PixmapPaint {
    /// Multiplies the image's alpha, in `[0, 1]`. Default: 1.
    pub opacity: f32,
    /// Default: source-over.
    pub blend_mode: BlendMode,
    /// The sampling where the transform is not a whole-pixel translation. Default: bilinear.
    pub quality: FilterQuality,
    /// The space colours blend in. Default: sRGB-encoded.
    pub blend: BlendSpace,
}

impl Default for PixmapPaint {
    fn default() -> Self {
        PixmapPaint {
            opacity: 1.0,
            blend_mode: BlendMode::SourceOver,
            quality: FilterQuality::Bilinear,
            blend: BlendSpace::Srgb,
        }
    }
}

/// Why a paint could not be made or used.
#[derive(Clone, Debug, PartialEq)]
pub enum PaintError {
    /// A coordinate, radius, offset or opacity that is NaN or infinite.
    NonFinite(&'static str),
    /// A gradient without stops.
    NoStops,
}

impl fmt::Display for PaintError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PaintError::NonFinite(what) => write!(f, "{what} must be a finite number"),
            PaintError::NoStops => write!(f, "a gradient needs at least one stop"),
        }
    }
}

impl std::error::Error for PaintError {}
