//! Profiling loop: warm ASCII glyphs at one size (`COLD=1`: each outline decoded every time, as
//! the glyphs bench's cold table; `INTO=1`: into one reused bitmap, `Font::rasterize_into`;
//! `CHARS=...`: only those glyphs; `ITERS`: rounds).
use casteljau::font::{decode_outline, Font};
use casteljau::raster::Scratch;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let px: f64 = a[2].parse().unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    let chars: String = std::env::var("CHARS").unwrap_or_else(|_| ('!'..='~').collect());
    let ids: Vec<_> = chars.chars().map(|c| f.glyph_id(c).unwrap()).collect();
    let mut n = 0;
    let t = std::time::Instant::now();
    let iters: u32 = std::env::var("ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2000);
    let cold = std::env::var("COLD").is_ok();
    let into = std::env::var("INTO").is_ok();
    let mut r = Scratch::new();
    let mut out = casteljau::font::GlyphBitmap::default();
    for _ in 0..iters {
        for &g in &ids {
            n += if cold {
                let o = decode_outline(&f, g).unwrap().unwrap();
                f.rasterize_outline(&o, g, px, 0.0, 0.0, 0.005, &mut r)
                    .unwrap()
                    .data
                    .len()
            } else if into {
                f.rasterize_into(g, px, 0.0, 0.0, &mut out).unwrap();
                out.data.len()
            } else {
                f.rasterize(g, px).unwrap().data.len()
            };
        }
    }
    println!("{n} {:?}/glyph", t.elapsed() / (iters * ids.len() as u32));
}
