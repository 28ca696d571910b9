//! Robustness: random SVG path data filled into random pixmaps, to find what panics or hangs.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin random_paths -- FIRST COUNT` fills cases `FIRST .. FIRST +
//! COUNT`: up to 40 random commands (every SVG command, absolute and relative) with ordinary,
//! huge (10³⁰, 3.4 · 10³⁸, −10³⁰⁰) and tiny (10⁻³⁰⁰) numbers, into a pixmap of 1 to 300 px a
//! side, under one of six transforms (scales from 10⁻³⁰⁰ to 10³⁰, a rotation, a flip), either
//! fill rule and a tolerance from 10⁻⁹ to 5 px. Reported: `PANIC case N at FILE:LINE`,
//! `ESCAPED case N: DATA ...` when a panic got out of the library, `SLOW case N` past a second;
//! `V=1` prints every case before it runs. Build it without `--release` (`cargo build
//! --manifest-path dev/Cargo.toml --bin random_paths`) to find arithmetic overflows too.
use casteljau::geom::Affine;
use casteljau::image::{Color, Paint, Pixmap};
use casteljau::path::Path;
use casteljau::raster::FillRule;

#[path = "path_data.rs"]
mod path_data;

fn main() {
    path_data::run_cases(1.0, |_, rnd| {
        let d = path_data::commands(rnd, 40);
        let (w, h) = (1 + (rnd() % 300) as u32, 1 + (rnd() % 300) as u32);
        let t = match rnd() % 6 {
            0 => Affine::IDENTITY,
            1 => Affine([1e-300, 0.0, 0.0, 1e-300, 0.0, 0.0]),
            2 => Affine([1e30, 0.0, 0.0, 1e30, 0.0, 0.0]),
            3 => Affine([0.7, 0.7, -0.7, 0.7, 50.0, -20.0]),
            4 => Affine([3.0, 0.0, 0.0, -3.0, 0.0, 300.0]),
            _ => Affine([0.01, 0.0, 0.0, 0.01, 0.0, 0.0]),
        };
        let rule = if rnd() % 2 == 0 {
            FillRule::NonZero
        } else {
            FillRule::EvenOdd
        };
        let tolerance = [0.005, 0.25, 1e-9, 5.0][(rnd() % 4) as usize];
        let case = format!(
            "{d} size {w}x{h} transform {:?} {rule:?} tolerance {tolerance}",
            t.0
        );
        let run = move || {
            let (Ok(p), Ok(mut px)) = (Path::from_svg(&d), Pixmap::new(w, h)) else {
                return;
            };
            let paint = Paint {
                tolerance,
                ..Paint::solid(Color::rgba(10, 20, 30, 200))
            };
            let _ = px.fill_path(&p, &paint, rule, &t, None);
        };
        (case, run)
    });
}
