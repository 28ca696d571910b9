//! Fill SVG path data into a PNG: a star under both fill rules, side by side.
//!
//! `cargo run --example fill_svg_path -- star.png`

use casteljau::{Affine, Color, FillRule, Paint, Path, Pixmap};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "star.png".into());
    // A five-pointed star whose edges cross: the centre has winding 2.
    let star = Path::from_svg("M 50 5 L 79 95 L 2 39 L 98 39 L 21 95 Z")?;
    let mut pixmap = Pixmap::new(220, 110)?;
    pixmap.fill(Color::WHITE);
    for (i, rule) in [FillRule::NonZero, FillRule::EvenOdd]
        .into_iter()
        .enumerate()
    {
        let paint = Paint::solid(Color::parse("#1e6fd9")?);
        // Path units to pixels: each star moved into its half of the image.
        let t = Affine::translate(5.0 + 110.0 * i as f64, 5.0);
        pixmap.fill_path(&star, &paint, rule, &t, None)?;
    }
    pixmap.save_png(&out)?;
    println!("wrote {out}");
    Ok(())
}
