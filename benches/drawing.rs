//! The drawing API against tiny-skia 0.12 in the same run, at 1024 × 1024: a random
//! 1,000-segment polyline stroked 3 wide with round joins, 0.5 px wide, and dashed with round
//! caps, a dashed circle of radius 400, 64 rounded rectangles whose corner radius is under
//! half the stroke width, the
//! Ghostscript tiger's 240 paths as fills and strokes, and full-image linear and two-point
//! conical gradients.

mod common;
mod drawing_inputs;
use casteljau::geom::{Affine, Point, Rect};
use casteljau::image::{Color, Pixmap};
use casteljau::paint::{LinearGradient, Paint, RadialGradient, Shader};
use casteljau::path::Path;
use casteljau::raster::FillRule;
use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};
use common::*;
use criterion::{criterion_group, Criterion};

const SIZE: u32 = 1024;

fn ts_color(c: Color) -> tiny_skia::Color {
    tiny_skia::Color::from_rgba8(c.r, c.g, c.b, c.a)
}

fn ts_paint(c: Color) -> tiny_skia::Paint<'static> {
    let mut p = tiny_skia::Paint::default();
    p.set_color(ts_color(c));
    p.anti_alias = true;
    p
}

/// A row stroking `path` in pixels (identity transform) by both libraries, the same stroke
/// in each.
fn stroke_row(name: &str, path: Path, stroke: Stroke, color: Color) -> Row {
    let sp = skia_path(&path).unwrap();
    let ts_stroke = tiny_skia::Stroke {
        width: stroke.width as f32,
        miter_limit: stroke.miter_limit as f32,
        line_cap: match stroke.line_cap {
            LineCap::Butt => tiny_skia::LineCap::Butt,
            LineCap::Round => tiny_skia::LineCap::Round,
            LineCap::Square => tiny_skia::LineCap::Square,
        },
        line_join: match stroke.line_join {
            LineJoin::Miter => tiny_skia::LineJoin::Miter,
            LineJoin::MiterClip => tiny_skia::LineJoin::MiterClip,
            LineJoin::Round => tiny_skia::LineJoin::Round,
            LineJoin::Bevel => tiny_skia::LineJoin::Bevel,
        },
        dash: stroke.dash.as_ref().and_then(|d| {
            let a = d.array().iter().map(|&v| v as f32).collect();
            tiny_skia::StrokeDash::new(a, d.offset() as f32)
        }),
    };
    (
        name.into(),
        Box::new(move || {
            let mut px = Pixmap::new(SIZE, SIZE).unwrap();
            px.stroke_path(
                &path,
                &Paint::solid(color),
                &stroke,
                &Affine::IDENTITY,
                None,
            )
            .unwrap();
            std::hint::black_box(px);
        }),
        Box::new(move || {
            let mut px = tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
            px.stroke_path(
                &sp,
                &ts_paint(color),
                &ts_stroke,
                tiny_skia::Transform::identity(),
                None,
            );
            std::hint::black_box(px);
        }),
    )
}

fn rows() -> Vec<Row> {
    let mut v: Vec<Row> = Vec::new();
    let blue = Color::rgba(20, 60, 200, 255);
    let polyline = drawing_inputs::polyline(SIZE);
    v.push(stroke_row(
        "polyline, round joins",
        polyline.clone(),
        Stroke {
            width: 3.0,
            line_join: LineJoin::Round,
            ..Stroke::default()
        },
        blue,
    ));
    v.push(stroke_row(
        "polyline, 0.5 px wide",
        polyline.clone(),
        Stroke {
            width: 0.5,
            ..Stroke::default()
        },
        blue,
    ));
    v.push(stroke_row(
        "polyline dashed 6 on 4, round caps",
        polyline,
        Stroke {
            width: 2.0,
            line_cap: LineCap::Round,
            dash: StrokeDash::new(&[6.0, 4.0], 0.0).unwrap(),
            ..Stroke::default()
        },
        blue,
    ));
    v.push(stroke_row(
        "dashed circle r 400",
        drawing_inputs::circle(),
        Stroke {
            width: 4.0,
            line_cap: LineCap::Round,
            dash: StrokeDash::new(&[20.0, 10.0], 0.0).unwrap(),
            ..Stroke::default()
        },
        blue,
    ));
    v.push(stroke_row(
        "64 rounded rects, corners under half the width",
        drawing_inputs::rounded_rects(SIZE),
        Stroke {
            width: SIZE as f64 / 51.2,
            line_join: LineJoin::Round,
            ..Stroke::default()
        },
        blue,
    ));
    // The tiger.
    let (t, paths) = drawing_inputs::tiger(SIZE);
    let ts_t = {
        let [a, b, c, d, e, f] = t.coeffs();
        tiny_skia::Transform::from_row(a as f32, b as f32, c as f32, d as f32, e as f32, f as f32)
    };
    let ts_paths: Vec<_> = paths.iter().map(|p| skia_path(&p.path)).collect();
    let fills: Vec<_> = paths.iter().map(|p| p.fill).collect();
    let strokes: Vec<_> = paths.iter().map(|p| p.stroke).collect();
    let (fills2, strokes2) = (fills.clone(), strokes.clone());
    v.push((
        "tiger, 240 paths".into(),
        Box::new(move || {
            let mut px = Pixmap::new(SIZE, SIZE).unwrap();
            for p in &paths {
                if let Some(c) = p.fill {
                    px.fill_path(&p.path, &Paint::solid(c), FillRule::NonZero, &t, None)
                        .unwrap();
                }
                if let Some((c, w)) = p.stroke {
                    let s = Stroke {
                        width: w,
                        ..Stroke::default()
                    };
                    px.stroke_path(&p.path, &Paint::solid(c), &s, &t, None)
                        .unwrap();
                }
            }
            std::hint::black_box(px);
        }),
        Box::new(move || {
            let mut px = tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
            for ((p, f), s) in ts_paths.iter().zip(&fills2).zip(&strokes2) {
                let Some(p) = p else { continue };
                if let Some(c) = f {
                    px.fill_path(p, &ts_paint(*c), tiny_skia::FillRule::Winding, ts_t, None);
                }
                if let Some((c, w)) = s {
                    let st = tiny_skia::Stroke {
                        width: *w as f32,
                        ..tiny_skia::Stroke::default()
                    };
                    px.stroke_path(p, &ts_paint(*c), &st, ts_t, None);
                }
            }
            std::hint::black_box(px);
        }),
    ));
    // Gradients over the whole image.
    let stops = drawing_inputs::stops;
    let ts_stops = || {
        drawing_inputs::STOPS
            .iter()
            .map(|&(o, c)| {
                tiny_skia::GradientStop::new(
                    o as f32,
                    tiny_skia::Color::from_rgba8(c[0], c[1], c[2], c[3]),
                )
            })
            .collect::<Vec<_>>()
    };
    let pt = |x: f64, y: f64| Point::new(x, y);
    let tp = |x: f32, y: f32| tiny_skia::Point::from_xy(x, y);
    let shaders: [(&'static str, Shader<'static>, tiny_skia::Shader<'static>); 2] = [
        (
            "linear gradient",
            LinearGradient::new(pt(0.0, 0.0), pt(1024.0, 300.0), stops(), Affine::IDENTITY)
                .unwrap(),
            tiny_skia::LinearGradient::new(
                tp(0.0, 0.0),
                tp(1024.0, 300.0),
                ts_stops(),
                tiny_skia::SpreadMode::Pad,
                tiny_skia::Transform::identity(),
            )
            .unwrap(),
        ),
        (
            "radial gradient",
            RadialGradient::new(
                pt(400.0, 380.0),
                0.0,
                pt(512.0, 512.0),
                500.0,
                stops(),
                Affine::IDENTITY,
            )
            .unwrap(),
            tiny_skia::RadialGradient::new(
                tp(400.0, 380.0),
                0.0,
                tp(512.0, 512.0),
                500.0,
                ts_stops(),
                tiny_skia::SpreadMode::Pad,
                tiny_skia::Transform::identity(),
            )
            .unwrap(),
        ),
    ];
    for (name, ours, theirs) in shaders {
        let rect = Rect::new(0.0, 0.0, SIZE as f64, SIZE as f64);
        let ts_rect = tiny_skia::Rect::from_xywh(0.0, 0.0, SIZE as f32, SIZE as f32).unwrap();
        v.push((
            name.to_string(),
            Box::new(move || {
                let mut px = Pixmap::new(SIZE, SIZE).unwrap();
                px.fill_rect(rect, &Paint::shader(ours.clone()), &Affine::IDENTITY, None)
                    .unwrap();
                std::hint::black_box(px);
            }),
            Box::new(move || {
                let mut px = tiny_skia::Pixmap::new(SIZE, SIZE).unwrap();
                let p = tiny_skia::Paint {
                    shader: theirs.clone(),
                    ..Default::default()
                };
                px.fill_rect(ts_rect, &p, tiny_skia::Transform::identity(), None);
                std::hint::black_box(px);
            }),
        ));
    }
    v
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("drawing/1024");
    bench_rows(&mut g, "tiny-skia", rows());
    g.finish();
}

fn summary() {
    println!("\ndrawing summary at {SIZE} px: time per drawing (including the image allocation), ratios > 1: ours faster");
    summary_rows("tiny-skia", "ts/ours", rows(), 3, 9);
}

criterion_group!(benches, bench);

fn main() {
    run(benches, summary);
}
