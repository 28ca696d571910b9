//! # casteljau
//!
//! Turns vector outlines into anti-aliased pixels: TrueType (quadratic) and CFF/CFF2 (cubic)
//! glyph outlines and SVG-style paths become piecewise Bézier paths, are flattened under a
//! strict flatness bound (closed-form equal steps into the rasterizer; adaptive de Casteljau
//! subdivision for curves reaching far outside the image and for callers who want the fewest
//! segments), and are filled with exact-area anti-aliased coverage: by a dense accumulator
//! that is exact by proof (per outline, or per pixel, with the unproved pixels computed one
//! by one), or, for paths that cross themselves in many rows, by a scanline rasterizer. The
//! quadratic curves of a glyph the proof holds for are not flattened: each is integrated
//! exactly into the pixels it crosses, so those pixels are the exact area of the outline,
//! rounded.
//!
//! The data flows through the modules in this order:
//! [`font`] → outline → [`path`] → [`flatten`] → [`raster`] → [`image`], with the curve
//! mathematics in [`curve`] and the geometry values in [`geom`].
//!
//! ## Features
//! - Bézier curves of any degree, cubic Hermite, Catmull-Rom (uniform, centripetal, chordal),
//!   Kochanek-Bartels, continuity of piecewise curves ([`curve`]); Bézier patches and the
//!   Utah teapot ([`surface`]).
//! - Paths with SVG data in and out ([`path`]); flattening under a strict bound ([`flatten`]).
//! - Exact-area rasterizers, non-zero and even-odd, exact for self-intersecting and
//!   overlapping outlines too, and a proof that an outline fills with windings 0 and 1 only
//!   ([`raster`]).
//! - TrueType, CFF and CFF2 glyphs, collections, variable fonts ([`font`]); shaped,
//!   wrapped, aligned text with fallback fonts ([`text`]).
//! - Premultiplied RGBA pixmaps, sRGB or linear-light compositing, PNG, and pixel comparison
//!   for golden-image tests ([`image`]).
//!
//! ## From font bytes to PNG
//! ```
//! use casteljau::font::Font;
//! use casteljau::image::Pixmap;
//! use casteljau::text::{render, RenderStyle, TextOptions};
//!
//! // One glyph's coverage, positioned relative to the pen origin (y down).
//! let font = Font::default_font();
//! let g = font.glyph_id('g').unwrap();
//! let bitmap = font.rasterize(g, 24.0).unwrap();
//! assert!(bitmap.top < 0 && bitmap.width > 0);
//!
//! // A line of text, shaped and drawn in linear light, as PNG bytes.
//! let opts = TextOptions { size: 32.0, ..TextOptions::default() };
//! let (image, layout) = render(&[font], "Hello", &opts, &RenderStyle::default()).unwrap();
//! assert!(layout.missing.is_empty());
//! let png = image.encode_png().unwrap();
//! assert_eq!(Pixmap::decode_png(&png).unwrap(), image);
//! ```
//!
//! ## Conventions
//! - Image space is y-down pixels, origin at the top-left corner of the top-left pixel; pixel
//!   `(x, y)` covers `[x, x+1] × [y, y+1]`.
//! - Font outlines are y-up font units until [`font`] scales and flips them to y-down pixels.
//! - Coverage is linear: 255 means the pixel is fully inside the shape, and a value is the
//!   exact area of the shape inside the pixel times 255, rounded.
//! - Colours in [`image`] are sRGB-encoded, premultiplied RGBA8.
//!
//! ## Safety
//! No `unsafe` code but one call, in one module (`raster/memory.rs`): `madvise`, which asks
//! Linux to back the rows a large fill covers with huge pages (feature `huge-pages`, on by
//! default). It changes no byte of any picture, only how fast a fresh pixmap's or mask's pages
//! fault in. Without the feature the crate is `#![forbid(unsafe_code)]`. Untrusted input — fonts, path data, coordinates, sizes — never
//! causes a panic, a hang or an out-of-bounds write: it gives an `Err` or is clipped.

#![cfg_attr(not(feature = "huge-pages"), forbid(unsafe_code))]

// The unit tests share files with the integration tests, which name the crate.
#[cfg(test)]
extern crate self as casteljau;

pub mod curve;
pub mod flatten;
pub mod font;
pub mod geom;
pub mod image;
pub mod paint;
pub mod path;
pub mod raster;
pub mod stroke;
pub mod surface;
pub mod svg;
pub mod text;

pub use font::{Font, GlyphBitmap, GlyphId};
pub use geom::{Affine, Point, Rect, Vec2};
pub use image::{BlendSpace, Color, Pixmap};
pub use paint::{BlendMode, Paint, PixmapPaint, Shader};
pub use path::{Path, PathBuilder};
pub use raster::{fill_mask, FillRule, Mask, MaskType};
pub use stroke::{LineCap, LineJoin, Stroke, StrokeDash};
pub use text::{render as render_text, Align, RenderStyle, TextOptions};

/// The README's Rust examples, compiled and run as doctests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
struct ReadmeExamples;
