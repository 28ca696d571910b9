//! Fill a random closed path of 200 cubics into a 256 px image (for profiling).
use casteljau::geom::{Affine, Point};
use casteljau::image::{Paint, Pixmap};
use casteljau::path::PathBuilder;
fn main() {
    let mut s = 0x2545_F491_4F6C_DD1Du64;
    let mut r = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut p = || Point::new(256.0 * (0.05 + 0.9 * r()), 256.0 * (0.05 + 0.9 * r()));
    let mut b = PathBuilder::new();
    let p0 = p();
    b.move_to(p0.x, p0.y);
    for _ in 0..200 {
        let (c1, c2, e) = (p(), p(), p());
        b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
    }
    b.close();
    let path = b.finish().unwrap();
    let mut px = Pixmap::new(256, 256).unwrap();
    px.fill_path(&path, &Paint::default(), &Affine::IDENTITY)
        .unwrap();
    println!("{}", px.data().iter().map(|&v| v as u64).sum::<u64>());
}
