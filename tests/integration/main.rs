//! Integration tests, built as one binary.

mod cli;
mod curve_values;
mod curves;
mod exact;
mod fixtures;
mod flatten;
mod fonts;
mod glyph_oracle;
mod glyphs;
mod golden;
mod raster;
mod surfaces;
mod tiny_skia_check;
