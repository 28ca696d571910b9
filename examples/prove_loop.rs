//! Profiling loop: decode and prove the printable ASCII outlines of a font.
use casteljau::font::{decode_outline, Font};
use casteljau::raster::refine_until_proved;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    let outlines: Vec<_> = ('!'..='~')
        .map(|c| decode_outline(&f, f.glyph_id(c).unwrap()).unwrap().unwrap())
        .collect();
    let iters: u32 = std::env::var("ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(200);
    let t = std::time::Instant::now();
    let mut n = 0;
    for _ in 0..iters {
        for o in &outlines {
            let mut p = o.pieces();
            n += refine_until_proved(&mut p, 4) as usize;
        }
    }
    println!(
        "{n} {:?}/outline",
        t.elapsed() / (iters * outlines.len() as u32)
    );
}
