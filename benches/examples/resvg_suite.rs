//! Render the suite's four chapters with resvg 0.51 (the peer), as the suite's harness does,
//! into OUT_DIR (NAME-with-/-as-__.png), to score resvg by the same rule as casteljau:
//!
//!     cargo run --release --manifest-path benches/Cargo.toml --example resvg_suite -- OUT_DIR
//!     python3 svgcompare.py tests/fixtures/svg-suite LIST OUT_DIR

use resvg::usvg;
use std::path::{Path, PathBuf};
use std::sync::Arc;

const SUITE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/svg-suite");

fn main() {
    let out = PathBuf::from(std::env::args().nth(1).expect("OUT_DIR"));
    std::fs::create_dir_all(&out).unwrap();
    let mut db = usvg::fontdb::Database::new();
    db.load_fonts_dir(Path::new(SUITE).join("fonts"));
    db.set_serif_family("Noto Serif");
    db.set_sans_serif_family("Noto Sans");
    db.set_cursive_family("Yellowtail");
    db.set_fantasy_family("Sedgwick Ave Display");
    db.set_monospace_family("Noto Mono");
    let db = Arc::new(db);
    let fonts = usvg::FontdbResolver::new(move || db);
    let files = casteljau::svg::find_documents(&Path::new(SUITE).join("tests")).unwrap();
    for f in files {
        let opt = usvg::Options {
            resources_dir: f.parent().map(Path::to_path_buf),
            ..usvg::Options::default()
        };
        let resolvers = usvg::Resolvers {
            font: &fonts,
            ..usvg::Resolvers::default()
        };
        let Ok(tree) = usvg::Tree::from_data(&std::fs::read(&f).unwrap(), &opt, &resolvers) else {
            continue;
        };
        let size = tree.size().to_int_size().scale_to_width(300).unwrap();
        let mut px = resvg::tiny_skia::Pixmap::new(size.width(), size.height()).unwrap();
        let t = resvg::tiny_skia::Transform::from_scale(
            size.width() as f32 / tree.size().width(),
            size.height() as f32 / tree.size().height(),
        );
        resvg::render(&tree, t, &mut px.as_mut());
        let rel = f.strip_prefix(SUITE).unwrap().with_extension("");
        let name = rel.to_string_lossy().replace('/', "__");
        px.save_png(out.join(format!("{name}.png"))).unwrap();
    }
}
