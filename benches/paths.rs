//! Path fills into RGBA images against tiny-skia and vello_cpu, in the same run: a random
//! closed path of 200 cubics, a circle, a 64-pointed star under even-odd and three overlapping
//! circles, at 256, 1024 and 4096 px (shapes scale with the image).

mod common;
use casteljau::geom::{Affine, Point};
use casteljau::image::{Color, Paint, Pixmap};
use casteljau::path::{Path, PathBuilder, PathEl};
use casteljau::raster::FillRule;
use common::*;
use criterion::{criterion_group, Criterion};
use vello_cpu::kurbo;

const SIZES: [u32; 3] = [256, 1024, 4096];

fn shapes(s: f64) -> Vec<(&'static str, Path, FillRule)> {
    let mut r = Rng(0x2545_F491_4F6C_DD1D);
    let mut p = || Point::new(s * (0.05 + 0.9 * r.next()), s * (0.05 + 0.9 * r.next()));
    let mut b = PathBuilder::new();
    let p0 = p();
    b.move_to(p0.x, p0.y);
    for _ in 0..200 {
        let (c1, c2, e) = (p(), p(), p());
        b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
    }
    b.close();
    let random = b.finish().unwrap();
    let circle =
        casteljau::image::draw::circle_path(Point::new(0.5 * s, 0.5 * s), 0.45 * s).unwrap();
    let mut b = PathBuilder::new();
    let n = 64;
    for k in 0..n {
        // A star polygon {64/27}: every vertex joined to the 27th next.
        let a = (k * 27 % n) as f64 * std::f64::consts::TAU / n as f64;
        let q = Point::new(0.5 * s + 0.45 * s * a.cos(), 0.5 * s + 0.45 * s * a.sin());
        if k == 0 {
            b.move_to(q.x, q.y);
        } else {
            b.line_to(q.x, q.y);
        }
    }
    b.close();
    let star = b.finish().unwrap();
    // Three overlapping circles, as icons and text drawn as paths overlap: a few crossings.
    let mut b = PathBuilder::new();
    for (x, y) in [(0.38, 0.4), (0.62, 0.4), (0.5, 0.62)] {
        let c = casteljau::image::draw::circle_path(Point::new(x * s, y * s), 0.3 * s).unwrap();
        for e in c.elements() {
            match *e {
                PathEl::MoveTo(a) => b.move_to(a.x, a.y),
                PathEl::LineTo(a) => b.line_to(a.x, a.y),
                PathEl::QuadTo(a, c) => b.quad_to(a.x, a.y, c.x, c.y),
                PathEl::CubicTo(a, c, d) => b.cubic_to(a.x, a.y, c.x, c.y, d.x, d.y),
                PathEl::Close => b.close(),
            };
        }
    }
    vec![
        ("random 200 cubics", random, FillRule::NonZero),
        ("circle", circle, FillRule::NonZero),
        ("star, even-odd", star, FillRule::EvenOdd),
        ("three circles", b.finish().unwrap(), FillRule::NonZero),
    ]
}

fn ours(path: &Path, rule: FillRule, size: u32) -> Pixmap {
    let mut px = Pixmap::new(size, size).unwrap();
    let paint = Paint::solid(Color::rgba(20, 60, 200, 255));
    px.fill_path(path, &paint, rule, &Affine::IDENTITY, None)
        .unwrap();
    px
}

fn skia(path: &tiny_skia::Path, rule: FillRule, size: u32) -> tiny_skia::Pixmap {
    let mut px = tiny_skia::Pixmap::new(size, size).unwrap();
    let mut paint = tiny_skia::Paint::default();
    paint.set_color_rgba8(20, 60, 200, 255);
    paint.anti_alias = true;
    let fr = if rule == FillRule::EvenOdd {
        tiny_skia::FillRule::EvenOdd
    } else {
        tiny_skia::FillRule::Winding
    };
    px.fill_path(path, &paint, fr, tiny_skia::Transform::identity(), None);
    px
}

fn kurbo_path(p: &Path) -> kurbo::BezPath {
    let k = |a: Point| kurbo::Point::new(a.x, a.y);
    let mut b = kurbo::BezPath::new();
    for e in p.elements() {
        match *e {
            PathEl::MoveTo(a) => b.move_to(k(a)),
            PathEl::LineTo(a) => b.line_to(k(a)),
            PathEl::QuadTo(a, c) => b.quad_to(k(a), k(c)),
            PathEl::CubicTo(a, c, d) => b.curve_to(k(a), k(c), k(d)),
            PathEl::Close => b.close_path(),
        }
    }
    b
}

fn vello(path: &kurbo::BezPath, rule: FillRule, size: u32) -> vello_cpu::Pixmap {
    let mut ctx = vello_cpu::RenderContext::new(size as u16, size as u16);
    ctx.set_paint(vello_cpu::color::palette::css::BLUE);
    ctx.set_fill_rule(if rule == FillRule::EvenOdd {
        vello_cpu::peniko::Fill::EvenOdd
    } else {
        vello_cpu::peniko::Fill::NonZero
    });
    ctx.fill_path(path);
    let mut px = vello_cpu::Pixmap::new(size as u16, size as u16);
    ctx.render(&mut px, &mut vello_cpu::Resources::new());
    px
}

fn bench(c: &mut Criterion) {
    for size in SIZES {
        let mut g = c.benchmark_group(format!("paths/{size}"));
        for (name, p, rule) in shapes(size as f64) {
            let (sp, kp) = (skia_path(&p).unwrap(), kurbo_path(&p));
            g.bench_function(format!("casteljau/{name}"), |b| {
                b.iter(|| ours(&p, rule, size))
            });
            g.bench_function(format!("tiny-skia/{name}"), |b| {
                b.iter(|| skia(&sp, rule, size))
            });
            g.bench_function(format!("vello_cpu/{name}"), |b| {
                b.iter(|| vello(&kp, rule, size))
            });
        }
        g.finish();
    }
}

fn summary() {
    println!("\npath fill summary: time per fill (including the image allocation), ratios > 1: ours faster");
    println!(
        "{:>5} {:<18} | {:>10} {:>10} {:>10} | {:>8} {:>8}",
        "px", "shape", "ours", "tiny-skia", "vello_cpu", "ts/ours", "vc/ours"
    );
    for size in SIZES {
        for (name, p, rule) in shapes(size as f64) {
            let (sp, kp) = (skia_path(&p).unwrap(), kurbo_path(&p));
            let it = if size >= 4096 { 1 } else { 5 };
            let r = times_side_by_side(
                &mut [
                    &mut || {
                        std::hint::black_box(ours(&p, rule, size));
                    },
                    &mut || {
                        std::hint::black_box(skia(&sp, rule, size));
                    },
                    &mut || {
                        std::hint::black_box(vello(&kp, rule, size));
                    },
                ],
                it,
                9,
            );
            let (o, t, v) = (r[0], r[1], r[2]);
            println!(
                "{size:>5} {name:<18} | {:>10} {:>10} {:>10} | {:>8.2} {:>8.2}",
                fmt(o),
                fmt(t),
                fmt(v),
                t.as_secs_f64() / o.as_secs_f64(),
                v.as_secs_f64() / o.as_secs_f64()
            );
        }
    }
}

criterion_group!(benches, bench);

fn main() {
    run(benches, summary);
}
