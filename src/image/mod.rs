//! Images: an RGBA8 premultiplied pixmap, solid fills of paths and coverage masks, PNG in and
//! out through the image crate.
//!
//! Pixels are sRGB-encoded and premultiplied. Compositing is source-over, in one of two spaces
//! ([`BlendSpace`]): on the encoded values, as most 2-D libraries do, or in linear light, which is
//! physically right for anti-aliased edges and text (a 50 % covered pixel then emits half the
//! light, instead of looking too dark).

mod color;
pub mod compare;
pub mod draw;
mod pixmap;

pub(crate) use color::div255;
pub use color::{linear_to_srgb, srgb_to_linear, Color, ColorError};
pub use pixmap::{BlendSpace, ImageError, Paint, Pixmap};
