//! Integration tests, built as one binary.

mod curves;
mod flatten;
mod raster;
mod tiny_skia_check;
