//! Path fills that stress the roads of `fill_path` in other ways than the bench: stars of many
//! points (crossings everywhere, long lines), a spiral of long lines crossing itself once,
//! rings, and a field of small overlapping squares (many contours level with one another).
//! Each is filled into a 1024 × 1024 pixmap; the best of three times and a sum of the pixels
//! are printed, to compare builds.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin path_zoo`
use casteljau::geom::{Affine, Point};
use casteljau::image::{Paint, Pixmap};
use casteljau::path::PathBuilder;
use casteljau::raster::FillRule;
use std::f64::consts::{FRAC_1_SQRT_2, TAU};

/// A star polygon {n/k} around the image's centre.
fn star(n: usize, k: usize) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let a = (i * k % n) as f64 * TAU / n as f64;
            Point::new(512.0 + 480.0 * a.cos(), 512.0 + 480.0 * a.sin())
        })
        .collect()
}

/// A square spiral of `n` lines, turned 45°.
fn spiral(n: usize) -> Vec<Point> {
    let (mut x, mut y) = (0.0f64, 0.0f64);
    (0..n)
        .map(|k| {
            let l = 0.22 * (k + 1) as f64;
            match k % 4 {
                0 => x += l,
                1 => y += l,
                2 => x -= l,
                _ => y -= l,
            }
            Point::new(
                512.0 + FRAC_1_SQRT_2 * (x - y),
                512.0 + FRAC_1_SQRT_2 * (x + y),
            )
        })
        .collect()
}

fn rings() -> Vec<Vec<Point>> {
    (0..200)
        .map(|k| {
            let r = 10.0 + 2.3 * k as f64;
            (0..64)
                .map(|i| {
                    let a = i as f64 * TAU / 64.0 + k as f64;
                    Point::new(512.0 + r * a.cos(), 512.0 + r * a.sin())
                })
                .collect()
        })
        .collect()
}

/// Two overlapping squares in each cell of a 141 × 141 grid.
fn squares() -> Vec<Vec<Point>> {
    let sq = |x: f64, y: f64, w: f64, h: f64| {
        vec![
            Point::new(x, y),
            Point::new(x + w, y),
            Point::new(x + w, y + h),
            Point::new(x, y + h),
        ]
    };
    let mut v = Vec::new();
    for i in 0..141 {
        for j in 0..141 {
            let (x, y) = (i as f64 * 7.2 + 1.0, j as f64 * 7.2 + 1.0);
            v.push(sq(x, y, 5.0, 5.0));
            v.push(sq(x + 2.0, y + 2.0, 4.5, 4.3));
        }
    }
    v
}

fn main() {
    let shapes: Vec<(&str, Vec<Vec<Point>>, FillRule)> = vec![
        ("star {1001/500}", vec![star(1001, 500)], FillRule::EvenOdd),
        ("star {301/100}", vec![star(301, 100)], FillRule::NonZero),
        ("spiral, 2,000 lines", vec![spiral(2000)], FillRule::NonZero),
        ("200 rings", rings(), FillRule::EvenOdd),
        ("39,762 squares", squares(), FillRule::NonZero),
    ];
    for (name, polys, rule) in shapes {
        let mut b = PathBuilder::new();
        for p in &polys {
            b.move_to(p[0].x, p[0].y);
            for q in &p[1..] {
                b.line_to(q.x, q.y);
            }
            b.close();
        }
        let path = b.finish().unwrap();
        let paint = Paint::default();
        let mut best = std::time::Duration::MAX;
        let mut sum = 0u64;
        for _ in 0..3 {
            let t = std::time::Instant::now();
            let mut px = Pixmap::new(1024, 1024).unwrap();
            px.fill_path(&path, &paint, rule, &Affine::IDENTITY, None)
                .unwrap();
            best = best.min(t.elapsed());
            sum = px.data().iter().map(|&v| v as u64).sum();
        }
        println!("{name}: {best:?} (pixel sum {sum})");
    }
}
