//! A hash of every printable ASCII glyph bitmap of a font at several sizes (pen at a sub-pixel
//! offset), to check that a speed change leaves the output bit-identical: run it before and
//! after and compare.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin glyph_hash -- fonts/DejaVuSans.ttf`
use casteljau::font::Font;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(a.get(1).expect("usage: glyph_hash FONT")).unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    for px in [8.0, 9.5, 12.0, 17.3, 24.0, 48.0, 100.0, 200.0] {
        let mut h: u64 = 1469598103934665603;
        for c in '!'..='~' {
            let b = f
                .rasterize_subpixel(f.glyph_id(c).unwrap(), px, 0.3, 0.7)
                .unwrap();
            for &v in &b.data {
                h = (h ^ v as u64).wrapping_mul(1099511628211);
            }
        }
        println!("{px}: {h:016x}");
    }
}
