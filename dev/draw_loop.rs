//! One row of the drawing bench in a loop, to profile: `draw_loop ROW [ITERS]`, ROW one of
//! `polyline`, `dashed`, `rounded`, `tiger`, `linear`, `radial`; prints the time per drawing and a hash of
//! the pixels (to check that a change moved none).
//!
//! `cargo build --release --manifest-path dev/Cargo.toml && perf record -g
//! dev/target/release/draw_loop tiger 50`

#[path = "../benches/drawing_inputs.rs"]
mod drawing_inputs;

use casteljau::geom::{Affine, Point, Rect};
use casteljau::image::{Color, Pixmap};
use casteljau::paint::{LinearGradient, Paint, RadialGradient};
use casteljau::raster::FillRule;
use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};

fn main() {
    let row = std::env::args().nth(1).unwrap_or_else(|| "tiger".into());
    let iters: u32 = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let blue = Paint::solid(Color::rgba(20, 60, 200, 255));
    let id = Affine::IDENTITY;
    let stops = drawing_inputs::stops;
    let draw: Box<dyn Fn(&mut Pixmap)> = match row.as_str() {
        "polyline" => {
            let p = drawing_inputs::polyline(1024);
            let s = Stroke {
                width: 3.0,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            Box::new(move |px| px.stroke_path(&p, &blue, &s, &id, None).unwrap())
        }
        "dashed" => {
            let c = drawing_inputs::circle();
            let s = Stroke {
                width: 4.0,
                line_cap: LineCap::Round,
                dash: StrokeDash::new(&[20.0, 10.0], 0.0).unwrap(),
                ..Stroke::default()
            };
            Box::new(move |px| px.stroke_path(&c, &blue, &s, &id, None).unwrap())
        }
        "rounded" => {
            let r = drawing_inputs::rounded_rects(1024);
            let s = Stroke {
                width: 1024.0 / 51.2,
                line_join: LineJoin::Round,
                ..Stroke::default()
            };
            Box::new(move |px| px.stroke_path(&r, &blue, &s, &id, None).unwrap())
        }
        "tiger" => {
            let (t, paths) = drawing_inputs::tiger(1024);
            // TIGER=fill or TIGER=stroke draws only those.
            let only = std::env::var("TIGER").unwrap_or_default();
            let (fills, strokes) = (only != "stroke", only != "fill");
            Box::new(move |px| {
                for p in &paths {
                    if let Some(c) = p.fill.filter(|_| fills) {
                        px.fill_path(&p.path, &Paint::solid(c), FillRule::NonZero, &t, None)
                            .unwrap();
                    }
                    if let Some((c, w)) = p.stroke.filter(|_| strokes) {
                        let s = Stroke {
                            width: w,
                            ..Stroke::default()
                        };
                        px.stroke_path(&p.path, &Paint::solid(c), &s, &t, None)
                            .unwrap();
                    }
                }
            })
        }
        "tiger-outline" => {
            // The tiger's stroke outlines alone (no fill), and their size.
            let (t, paths) = drawing_inputs::tiger(1024);
            let scale = t.max_scale();
            let els: usize = paths
                .iter()
                .filter_map(|p| p.stroke)
                .zip(paths.iter().filter(|p| p.stroke.is_some()))
                .map(|((_, w), p)| {
                    let s = Stroke {
                        width: w,
                        ..Stroke::default()
                    };
                    p.path.stroke(&s, scale).unwrap().elements().len()
                })
                .sum();
            println!("stroke outlines: {els} elements");
            Box::new(move |_px| {
                for p in &paths {
                    if let Some((_, w)) = p.stroke {
                        let s = Stroke {
                            width: w,
                            ..Stroke::default()
                        };
                        std::hint::black_box(p.path.stroke(&s, scale).unwrap());
                    }
                }
            })
        }
        "linear" | "radial" => {
            let pt = Point::new;
            let shader = if row == "linear" {
                LinearGradient::new(pt(0.0, 0.0), pt(1024.0, 300.0), stops(), id)
            } else {
                RadialGradient::new(pt(400.0, 380.0), 0.0, pt(512.0, 512.0), 500.0, stops(), id)
            }
            .unwrap();
            let r = Rect::new(0.0, 0.0, 1024.0, 1024.0);
            Box::new(move |px| {
                px.fill_rect(r, &Paint::shader(shader.clone()), &id, None)
                    .unwrap()
            })
        }
        other => panic!("unknown row {other}"),
    };
    let mut took = std::time::Duration::ZERO;
    let mut hash = 0u64;
    for _ in 0..iters {
        let t = std::time::Instant::now();
        let mut px = Pixmap::new(1024, 1024).unwrap();
        draw(&mut px);
        took += t.elapsed();
        hash = px
            .data()
            .iter()
            .fold(hash, |h, &v| (h ^ v as u64).wrapping_mul(1_099_511_628_211));
    }
    // The time excludes the hash.
    println!("{row}: {:?}/drawing, hash {hash:016x}", took / iters);
    if let Ok(out) = std::env::var("OUT") {
        let mut px = Pixmap::new(1024, 1024).unwrap();
        px.fill(Color::WHITE);
        draw(&mut px);
        px.save_png(out).unwrap();
    }
}
