//! Fill a circle of radius 115 px into a 256 px image 200 times (for profiling).
use casteljau::geom::{Affine, Point};
use casteljau::image::{Paint, Pixmap};
fn main() {
    let c = casteljau::image::draw::circle_path(Point::new(128.0, 128.0), 115.0);
    let mut n = 0u64;
    for _ in 0..200 {
        let mut px = Pixmap::new(256, 256).unwrap();
        px.fill_path(&c, &Paint::default(), &Affine::IDENTITY)
            .unwrap();
        n += px.data()[128 * 1024] as u64;
    }
    println!("{n}");
}
