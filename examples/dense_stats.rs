//! How often each exactness proof holds for the printable ASCII glyphs of a font: the
//! whole-outline proof (the font's outline cache runs it once per glyph; a proved outline only
//! accumulates), and, per size, the per-pixel proof on the outline as decoded (glyphs with every
//! pixel proved; the others have some pixels computed one by one from their row's lines).
//!
//! `cargo run --release --example dense_stats -- fonts/DejaVuSans.ttf`
use casteljau::flatten::{flatten, DEFAULT_TOLERANCE};
use casteljau::font::{decode_outline, Font};
use casteljau::path::PathEl;
use casteljau::raster::DenseRasterizer;

fn main() {
    let path = std::env::args().nth(1).expect("usage: dense_stats FONT");
    let data = std::fs::read(&path).unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    let mut r = DenseRasterizer::new();
    let chars: Vec<char> = ('!'..='~').collect();
    let outlines: Vec<_> = chars
        .iter()
        .map(|&c| decode_outline(&f, f.glyph_id(c).unwrap()).unwrap().unwrap())
        .collect();
    let whole = outlines
        .iter()
        .filter(|o| {
            let mut p = o.pieces();
            casteljau::raster::refine_until_proved(&mut p, 4)
        })
        .count();
    println!(
        "{path}: whole-outline proof holds for {whole}/{} glyphs",
        chars.len()
    );
    for px in [8.0, 12.0, 24.0, 48.0, 100.0, 200.0] {
        let (mut ok, mut bad) = (0, String::new());
        for (o, &c) in outlines.iter().zip(&chars) {
            // Pixel space with a 1 px margin (y-down).
            let b = o.bounds;
            let s = px / f.units_per_em() as f64;
            let t = f.pixel_transform(px, 1.0 - b.0 as f64 * s, 1.0 + b.3 as f64 * s);
            let p = o.to_path().unwrap().transform(&t).unwrap();
            let w = ((b.2 - b.0) as f64 * s).ceil() as u32 + 2;
            let h = ((b.3 - b.1) as f64 * s).ceil() as u32 + 2;
            r.begin(w, h);
            flatten(&p, DEFAULT_TOLERANCE, |e| match e {
                PathEl::MoveTo(q) => r.move_to(q),
                PathEl::LineTo(q) => r.line_to(q),
                PathEl::Close => r.close(),
                _ => {}
            });
            let mut out = vec![0u8; (w * h) as usize];
            if r.finish(&mut out) {
                ok += 1;
            } else {
                bad.push(c);
            }
        }
        println!(
            "{px:>5} px: per-pixel proof holds for {ok}/{}; some pixels computed alone in {bad}",
            chars.len()
        );
    }
}
