//! Overlapping outlines (Inter's variable glyphs): the dense path `Font::rasterize` takes
//! against the row rasterizer alone, time per glyph.
//!
//! `cargo run --release --example row_vs_dense -- fonts/Inter-roman.var.ttf 12 '#$&+4<>AGPQR^efkt{}'`
use casteljau::font::{decode_outline, Font};
use casteljau::raster::{FillRule, Rasterizer};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(a.get(1).expect("usage: row_vs_dense FONT PX CHARS")).unwrap();
    let px: f64 = a[2].parse().unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    let ids: Vec<_> = a[3].chars().map(|c| f.glyph_id(c).unwrap()).collect();
    let iters = 2000u32;
    let t = std::time::Instant::now();
    let mut n = 0usize;
    let mut shapes = Vec::new();
    for _ in 0..iters {
        for &g in &ids {
            n += f.rasterize(g, px).unwrap().data.len();
        }
    }
    println!(
        "dense: {:?}/glyph",
        t.elapsed() / (iters * ids.len() as u32)
    );
    // The same bitmaps from the row rasterizer, the paths and boxes prepared beforehand.
    for &g in &ids {
        let b = f.rasterize(g, px).unwrap();
        let path = decode_outline(&f, g).unwrap().unwrap().to_path().unwrap();
        let tr = f.pixel_transform(px, -b.left as f64, -b.top as f64);
        shapes.push((path, tr, b));
    }
    let t = std::time::Instant::now();
    let mut worst = 0i32;
    for i in 0..iters {
        for (path, tr, b) in &shapes {
            let mut r = Rasterizer::new(b.width, b.height).unwrap();
            r.add_path(path, tr, 0.005).unwrap();
            let m = r.to_mask(FillRule::NonZero).unwrap();
            n += m.data.len();
            if i == 0 {
                for (x, y) in m.data.iter().zip(&b.data) {
                    worst = worst.max((*x as i32 - *y as i32).abs());
                }
            }
        }
    }
    println!(
        "row: {:?}/glyph (largest difference from the dense bitmaps {worst}/255) {n}",
        t.elapsed() / (iters * ids.len() as u32)
    );
}
