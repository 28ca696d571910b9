//! # casteljau
//!
//! Turns vector outlines into anti-aliased pixels: TrueType (quadratic) and CFF/CFF2 (cubic)
//! glyph outlines and SVG-style paths become piecewise Bézier paths, are flattened by adaptive
//! de Casteljau subdivision under a strict flatness bound, and are scan-filled by an exact-area
//! anti-aliased rasterizer.
//!
//! The data flows through the modules in this order:
//! [`font`] → outline → [`path`] → [`flatten`] → [`raster`] → [`image`], with the curve
//! mathematics in [`curve`] and the geometry values in [`geom`].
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
//! `#![forbid(unsafe_code)]`. Untrusted input — fonts, path data, coordinates, sizes — never
//! causes a panic, a hang or an out-of-bounds write: it gives an `Err` or is clipped.

#![forbid(unsafe_code)]

pub mod curve;
pub mod flatten;
pub mod font;
pub mod geom;
pub mod image;
pub mod path;
pub mod raster;
pub mod surface;
pub mod text;
