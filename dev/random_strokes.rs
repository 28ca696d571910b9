//! Robustness: random paths stroked with random strokes (widths from 0 to 10⁹ and NaN, every
//! cap and join, miter limits, dashes of every kind) under random transforms into random
//! pixmaps, through a random clip, to find what panics, hangs or runs away with memory.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin random_strokes -- FIRST COUNT`
//! strokes cases `FIRST .. FIRST + COUNT` (paths as `random_paths` makes them: every SVG
//! command, huge and tiny numbers). Reported: `PANIC case N at FILE:LINE`, `ESCAPED case N:
//! ...` when a panic got out of the library, `SLOW case N` past two seconds; `V=1` prints
//! every case before it runs.
use casteljau::geom::Affine;
use casteljau::image::{Color, Paint, Pixmap};
use casteljau::path::Path;
use casteljau::raster::Mask;
use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};

#[path = "path_data.rs"]
mod path_data;

fn main() {
    path_data::run_cases(2.0, |_, rnd| {
        let d = path_data::commands(rnd, 24);
        let (w, h) = (1 + (rnd() % 200) as u32, 1 + (rnd() % 200) as u32);
        let t = match rnd() % 7 {
            0 => Affine::IDENTITY,
            1 => Affine([1e-300, 0.0, 0.0, 1e-300, 0.0, 0.0]),
            2 => Affine([1e30, 0.0, 0.0, 1e30, 0.0, 0.0]),
            3 => Affine([0.7, 0.7, -0.7, 0.7, 50.0, -20.0]),
            4 => Affine([3.0, 0.0, 0.0, -0.2, 0.0, 100.0]),
            5 => Affine([1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
            _ => Affine([0.01, 0.0, 0.0, 0.01, 0.0, 0.0]),
        };
        let width = [0.0, 1.0, 3.5, 40.0, 1e9, 1e-9, f64::NAN, 1e300][(rnd() % 8) as usize];
        let dash = match rnd() % 6 {
            0 => vec![5.0, 3.0],
            1 => vec![0.0, 4.0],
            2 => vec![1e-3, 1e-3],
            3 => vec![7.0],
            4 => vec![1e30, 1.0],
            _ => vec![],
        };
        let offset = [0.0, -13.5, 1e20, 2.5][(rnd() % 4) as usize];
        let stroke = Stroke {
            width,
            line_cap: [LineCap::Butt, LineCap::Round, LineCap::Square][(rnd() % 3) as usize],
            line_join: [
                LineJoin::Miter,
                LineJoin::MiterClip,
                LineJoin::Round,
                LineJoin::Bevel,
            ][(rnd() % 4) as usize],
            miter_limit: [1.0, 4.0, 1e6, 0.5][(rnd() % 4) as usize],
            dash: StrokeDash::new(&dash, offset).ok().flatten(),
        };
        let clip = rnd() % 3 == 0;
        let case = format!(
            "{d} size {w}x{h} transform {:?} {stroke:?} clip {clip}",
            t.0
        );
        let run = move || {
            let (Ok(p), Ok(mut px)) = (Path::from_svg(&d), Pixmap::new(w, h)) else {
                return;
            };
            let mask = Mask::new(w, h).unwrap();
            let paint = Paint::solid(Color::rgba(10, 20, 30, 200));
            let _ = px.stroke_path(&p, &paint, &stroke, &t, clip.then_some(&mask));
            let _ = p.stroke(&stroke, 1.0);
        };
        (case, run)
    });
}
