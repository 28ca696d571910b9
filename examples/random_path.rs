//! Profiling: a random closed path of 200 cubics (the paths bench's, same generator and seed)
//! filled into 256 × 256 under non-zero.
use casteljau::geom::{Affine, Point};
use casteljau::path::PathBuilder;
use casteljau::raster::{fill_mask, FillRule};

fn main() {
    let s = 256.0;
    let mut state = 0x2545_F491_4F6C_DD1Du64;
    let mut next = || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut p = || Point::new(s * (0.05 + 0.9 * next()), s * (0.05 + 0.9 * next()));
    let mut b = PathBuilder::new();
    let p0 = p();
    b.move_to(p0.x, p0.y);
    for _ in 0..200 {
        let (c1, c2, e) = (p(), p(), p());
        b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
    }
    b.close();
    let path = b.finish().unwrap();
    let t = std::time::Instant::now();
    let m = fill_mask(&path, &Affine::IDENTITY, FillRule::NonZero, 256, 256).unwrap();
    let sum: u64 = m.data.iter().map(|&v| v as u64).sum();
    println!("coverage sum {sum}, {:?}", t.elapsed());
}
