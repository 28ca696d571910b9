//! Integration tests, built as one binary.

mod curves;
mod exact;
mod cli;
mod flatten;
mod fonts;
mod glyphs;
mod golden;
mod raster;
mod surfaces;
mod tiny_skia_check;
