//! Images: an RGBA8 premultiplied pixmap, solid fills of paths and coverage masks, PNG in and
//! out through the image crate.
//!
//! Pixels are sRGB-encoded and premultiplied. Compositing is source-over, in one of two spaces
//! ([`BlendSpace`]): on the encoded values, as most 2-D libraries do, or in linear light, which is
//! physically right for anti-aliased edges and text (a 50 % covered pixel then emits half the
//! light, instead of looking too dark).
//!
//! # Example
//! ```
//! use casteljau::geom::Affine;
//! use casteljau::image::{Color, Paint, Pixmap};
//! use casteljau::path::Path;
//! use casteljau::raster::FillRule;
//!
//! let mut pixmap = Pixmap::new(20, 10).unwrap();
//! pixmap.fill(Color::WHITE);
//! // The left half, in opaque red: covered pixels take the colour exactly.
//! let square = Path::from_svg("M 0 0 H 10 V 10 H 0 Z").unwrap();
//! let paint = Paint::solid(Color::parse("#ff0000").unwrap());
//! pixmap.fill_path(&square, &paint, FillRule::NonZero, &Affine::IDENTITY, None).unwrap();
//! assert_eq!(pixmap.pixel(5, 5), Some([255, 0, 0, 255]));
//! assert_eq!(pixmap.pixel(15, 5), Some([255, 255, 255, 255]));
//! // PNG in and out, as straight RGBA8.
//! let png = pixmap.encode_png().unwrap();
//! assert_eq!(Pixmap::decode_png(&png).unwrap(), pixmap);
//! ```

mod color;
pub mod compare;
pub mod draw;
mod painter;
mod pixmap;

pub use crate::paint::Paint;
pub(crate) use color::div255;
pub use color::{linear_to_srgb, srgb_to_linear, Color, ColorError};
pub(crate) use pixmap::{premultiply, shared, RecordedFill};
pub use pixmap::{BlendSpace, ImageError, Pixmap};
