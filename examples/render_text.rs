//! Render a paragraph to a PNG with the embedded font: wrapped at a width, centred.
//!
//! `cargo run --example render_text -- text.png`

use casteljau::{render_text, Align, Color, Font, RenderStyle, TextOptions};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "text.png".into());
    let fonts = [Font::default_font()];
    let options = TextOptions {
        size: 28.0,
        align: Align::Center,
        ..TextOptions::default()
    };
    let style = RenderStyle {
        color: Color::parse("#202020")?,
        background: Color::WHITE,
        width: Some(480),
        ..RenderStyle::default()
    };
    let text = "Every pixel is the exact area of the glyphs inside it, wrapped and centred.";
    let (pixmap, layout) = render_text(&fonts, text, &options, &style)?;
    pixmap.save_png(&out)?;
    println!(
        "wrote {out}: {} lines, {}×{} px",
        layout.lines,
        pixmap.width(),
        pixmap.height()
    );
    Ok(())
}
