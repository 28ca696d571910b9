//! Integration tests, built as one binary.

mod curves;
mod exact;
mod flatten;
mod glyphs;
mod raster;
mod tiny_skia_check;
