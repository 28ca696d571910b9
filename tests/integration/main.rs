//! Integration tests, built as one binary.

mod cli;
mod color_glyphs;
mod curve_values;
mod curves;
mod exact;
mod fixtures;
mod flatten;
mod font_stack;
mod fonts;
mod glyph_oracle;
mod glyphs;
mod golden;
mod hinting_lcd;
mod strokes;
mod surfaces;
mod svg_documents;
mod svg_suite;
mod text_layout;
mod tiny_skia_check;

/// Proptest's settings for these tests: `cases` cases, with the failures found kept at `path`,
/// in the crate's one `proptest-regressions` folder (the tests run from the package's root).
fn proptest_config(cases: u32, path: &'static str) -> proptest::test_runner::Config {
    use proptest::test_runner::{Config, FileFailurePersistence};
    Config {
        failure_persistence: Some(Box::new(FileFailurePersistence::Direct(path))),
        ..Config::with_cases(cases)
    }
}
