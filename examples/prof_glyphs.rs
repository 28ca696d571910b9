//! Rasterize the ASCII glyphs of DejaVu Sans repeatedly (for profiling).
fn main() {
    let data = std::fs::read("fonts/DejaVuSans.ttf").unwrap();
    let f = casteljau::font::Font::from_bytes(&data, 0).unwrap();
    let px: f64 = std::env::args().nth(1).map_or(12.0, |s| s.parse().unwrap());
    let mut n = 0;
    for _ in 0..200 {
        for c in '!'..='~' {
            let g = f.glyph_id(c).unwrap();
            n += f.rasterize(g, px).unwrap().data.len();
        }
    }
    println!("{n}");
}
