//! resvg 0.51's renderings of the COLR v1 glyphs of `tests/fixtures/color-fonts` (usvg paints
//! COLR glyphs with its own painter into SVG gradients and clips), written once as the
//! independent reference of `tests/integration/color_glyphs.rs`:
//!
//!     cargo run --release --manifest-path benches/Cargo.toml --example colr_reference
//!
//! Each is one glyph at 64 px per em, its pen at (16, 80) of a 96 × 112 image, on
//! transparent.

use resvg::usvg;
use std::path::Path;
use std::sync::Arc;

const FONTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/color-fonts");

fn main() {
    let mut db = usvg::fontdb::Database::new();
    db.load_font_file(Path::new(FONTS).join("NotoColorEmojiCOLR.subset.ttf"))
        .unwrap();
    let db = Arc::new(db);
    let fonts = usvg::FontdbResolver::new(move || db);
    let out = Path::new(FONTS).join("reference");
    std::fs::create_dir_all(&out).unwrap();
    for (name, c) in [
        ("dog", '🐶'),
        ("bee", '🐝'),
        ("moon", '🌓'),
        ("party", '🥳'),
    ] {
        let svg = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" width="96" height="112"><text x="16" y="80" font-family="Noto Color Emoji COLR" font-size="64">{c}</text></svg>"#
        );
        let resolvers = usvg::Resolvers {
            font: &fonts,
            ..usvg::Resolvers::default()
        };
        let tree =
            usvg::Tree::from_data(svg.as_bytes(), &usvg::Options::default(), &resolvers).unwrap();
        let mut px = resvg::tiny_skia::Pixmap::new(96, 112).unwrap();
        resvg::render(
            &tree,
            resvg::tiny_skia::Transform::identity(),
            &mut px.as_mut(),
        );
        px.save_png(out.join(format!("colr-{name}-64.png")))
            .unwrap();
    }
}
