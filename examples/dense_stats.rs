//! How often each exactness proof holds for the printable ASCII glyphs of a font: the
//! whole-outline proof (warm: the font's outline cache runs it once per glyph) and the per-pixel
//! proof (cold: a freshly decoded outline), per size. Glyphs neither proves are drawn by the
//! row rasterizer.
//!
//! `cargo run --release --example dense_stats -- fonts/DejaVuSans.ttf`
use casteljau::font::{decode_outline, Font};
use casteljau::raster::DenseRasterizer;

fn main() {
    let path = std::env::args().nth(1).expect("usage: dense_stats FONT");
    let data = std::fs::read(&path).unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    let mut r = DenseRasterizer::new();
    let chars: Vec<char> = ('!'..='~').collect();
    let warm = chars
        .iter()
        .filter(|&&c| {
            let g = f.glyph_id(c).unwrap();
            f.rasterize(g, 12.0).unwrap();
            // The cache holds the proved outline now.
            f.rasterize_with(g, 12.0, 0.0, 0.0, 0.005, &mut r).unwrap();
            r.last_proved()
        })
        .count();
    println!(
        "{path}: whole-outline proof holds for {warm}/{} glyphs",
        chars.len()
    );
    for px in [8.0, 12.0, 24.0, 48.0, 100.0, 200.0] {
        let (mut ok, mut bad) = (0, String::new());
        for &c in &chars {
            let g = f.glyph_id(c).unwrap();
            let o = decode_outline(&f, g).unwrap().unwrap();
            f.rasterize_outline(&o, g, px, 0.0, 0.0, 0.005, &mut r)
                .unwrap();
            if r.last_proved() {
                ok += 1;
            } else {
                bad.push(c);
            }
        }
        println!(
            "{px:>5} px: per-pixel proof {ok}/{}; row rasterizer for {bad}",
            chars.len()
        );
    }
}
