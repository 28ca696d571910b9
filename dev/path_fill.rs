//! Profiling: the paths bench's shapes (`random`, `circle`, `star`; `venn`, three overlapping
//! circles) filled into an s × s pixmap
//! (`ITERS` fills; `SUM=1` prints a hash of the pixels instead of one byte's worth; `OUT=F.png`
//! saves the last fill).
use casteljau::geom::{Affine, Point};
use casteljau::image::{Color, Paint, Pixmap};
use casteljau::path::{Path, PathBuilder, PathEl};
use casteljau::raster::FillRule;

#[path = "../tests/integration/fixtures.rs"]
mod fixtures;
fn main() {
    let mut args = std::env::args().skip(1);
    let shape = args.next().unwrap_or_else(|| "star".into());
    let s: u32 = args.next().and_then(|v| v.parse().ok()).unwrap_or(256);
    let iters: u32 = std::env::var("ITERS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(20);
    let sf = s as f64;
    let mut b = PathBuilder::new();
    let mut rule = FillRule::NonZero;
    match shape.as_str() {
        "random" => {
            // The bench's random path (the tests' copy of its generator).
            let cubics = fixtures::random_cubics(sf);
            b.move_to(cubics[0][0].x, cubics[0][0].y);
            for [_, c1, c2, e] in cubics {
                b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
            }
        }
        "venn" => {
            // Three overlapping circles: a few crossings, not proved.
            for (cx, cy) in [(0.38, 0.4), (0.62, 0.4), (0.5, 0.62)] {
                let c = Point::new(cx * sf, cy * sf);
                append(
                    &mut b,
                    &casteljau::image::draw::circle_path(c, 0.3 * sf).unwrap(),
                );
            }
        }
        "circle" => {
            let c = Point::new(0.5 * sf, 0.5 * sf);
            append(
                &mut b,
                &casteljau::image::draw::circle_path(c, 0.45 * sf).unwrap(),
            );
        }
        _ => {
            rule = FillRule::EvenOdd;
            let n = 64;
            for k in 0..n {
                let a = (k * 27 % n) as f64 * std::f64::consts::TAU / n as f64;
                let q = Point::new(
                    0.5 * sf + 0.45 * sf * a.cos(),
                    0.5 * sf + 0.45 * sf * a.sin(),
                );
                if k == 0 {
                    b.move_to(q.x, q.y);
                } else {
                    b.line_to(q.x, q.y);
                }
            }
        }
    }
    b.close();
    let path = b.finish().unwrap();
    let paint = Paint::solid(Color::rgba(20, 60, 200, 255));
    let sum = std::env::var("SUM").is_ok();
    let t = std::time::Instant::now();
    let mut n = 0u64;
    for _ in 0..iters {
        let mut p = Pixmap::new(s, s).unwrap();
        p.fill_path(&path, &paint, rule, &Affine::IDENTITY, None)
            .unwrap();
        // One byte read keeps the fill; summing all of them would cost more than the fill
        // (`SUM=1`: a hash of every byte, to check that a change moved no pixel).
        n += if sum {
            p.data()
                .iter()
                .fold(n, |h, &v| (h ^ v as u64).wrapping_mul(1_099_511_628_211))
        } else {
            p.data()[p.data().len() / 2 + 2] as u64
        };
    }
    println!("{n} {:?}/fill", t.elapsed() / iters);
    if let Ok(out) = std::env::var("OUT") {
        let mut p = Pixmap::new(s, s).unwrap();
        p.fill_path(&path, &paint, rule, &Affine::IDENTITY, None)
            .unwrap();
        p.save_png(out).unwrap();
    }
}

/// Add every element of `p` to `b`.
fn append(b: &mut PathBuilder, p: &Path) {
    for e in p.elements() {
        match *e {
            PathEl::MoveTo(p) => b.move_to(p.x, p.y),
            PathEl::LineTo(p) => b.line_to(p.x, p.y),
            PathEl::QuadTo(a, p) => b.quad_to(a.x, a.y, p.x, p.y),
            PathEl::CubicTo(a, c, p) => b.cubic_to(a.x, a.y, c.x, c.y, p.x, p.y),
            PathEl::Close => b.close(),
        };
    }
}
