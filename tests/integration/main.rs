//! Integration tests, built as one binary.

mod cli;
mod curves;
mod exact;
mod fixtures;
mod flatten;
mod fonts;
mod glyphs;
mod golden;
mod raster;
mod surfaces;
mod tiny_skia_check;
