//! Plot the same five points through three Catmull-Rom parameterisations (uniform, centripetal,
//! chordal) and a Bézier curve of their control polygon, each curve flattened and stroked.
//!
//! `cargo run --example plot_curves -- curves.png`

use casteljau::curve::{Bezier, CatmullRom};
use casteljau::flatten::flatten_cubic;
use casteljau::{Color, Pixmap, Point};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "curves.png".into());
    let pts: Vec<Point> = [
        (30.0, 200.0),
        (60.0, 60.0),
        (80.0, 70.0),
        (260.0, 40.0),
        (330.0, 210.0),
    ]
    .map(|(x, y)| Point::new(x, y))
    .to_vec();
    let mut pixmap = Pixmap::new(360, 240)?;
    pixmap.fill(Color::WHITE);
    let splines = [
        (CatmullRom::uniform(), "#d62828"),
        (CatmullRom::centripetal(), "#2a9d8f"),
        (CatmullRom::chordal(), "#264653"),
    ];
    for (builder, colour) in splines {
        let spline = builder.build(&pts)?;
        // Each cubic segment flattened within 0.05 px, then stroked 1.5 px wide.
        let mut line = vec![pts[0]];
        for seg in &spline.segments {
            let c = casteljau::curve::CubicBez::new(seg[0], seg[1], seg[2], seg[3]);
            flatten_cubic(&c, 0.05, |p| line.push(p));
        }
        pixmap.stroke_polyline(&line, 1.5, Color::parse(colour)?)?;
    }
    // The Bézier curve of degree 4 with the points as its control polygon, by de Casteljau.
    let bezier = Bezier::new(pts.clone())?;
    let line: Vec<Point> = (0..=200)
        .map(|i| bezier.eval(i as f64 / 200.0))
        .collect::<Result<_, _>>()?;
    pixmap.stroke_polyline(&line, 1.0, Color::parse("#e9a23b")?)?;
    for &p in &pts {
        pixmap.dot(p, 3.0, Color::BLACK)?;
    }
    pixmap.save_png(&out)?;
    println!("wrote {out}");
    Ok(())
}
