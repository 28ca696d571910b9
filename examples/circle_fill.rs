//! Profiling: a circle of radius 0.45 s filled into an s × s RGBA pixmap (the paths bench shape).
use casteljau::geom::{Affine, Point};
use casteljau::image::{Color, Paint, Pixmap};
fn main() {
    let s: u32 = std::env::args()
        .nth(1)
        .and_then(|v| v.parse().ok())
        .unwrap_or(1024);
    let iters: u32 = std::env::var("ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(100);
    let path = casteljau::image::draw::circle_path(
        Point::new(0.5 * s as f64, 0.5 * s as f64),
        0.45 * s as f64,
    );
    let paint = Paint {
        color: Color::rgba(20, 60, 180, 255),
        ..Paint::default()
    };
    let t = std::time::Instant::now();
    let mut n = 0u64;
    for _ in 0..iters {
        let mut p = Pixmap::new(s, s).unwrap();
        p.fill_path(&path, &paint, &Affine::IDENTITY).unwrap();
        n += p.data()[(s as usize / 2) * 4 * s as usize] as u64;
    }
    println!("{n} {:?}/fill", t.elapsed() / iters);
}
