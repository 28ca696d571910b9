//! Pack the printable ASCII glyphs of a font into one atlas image, as a GPU text renderer
//! would, with each glyph's placement printed (pixels, y down from the baseline).
//!
//! `cargo run --example glyph_atlas -- [FONT] [PX] atlas.png`

use casteljau::raster::Scratch;
use casteljau::{Font, GlyphBitmap, Mask, Pixmap};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let data = match args.first() {
        Some(f) if f.ends_with(".ttf") || f.ends_with(".otf") || f.ends_with(".ttc") => {
            std::fs::read(f)?
        }
        _ => casteljau::font::DEFAULT_FONT.to_vec(),
    };
    let px: f64 = args.iter().find_map(|a| a.parse().ok()).unwrap_or(32.0);
    let out = args
        .iter()
        .find(|a| a.ends_with(".png"))
        .cloned()
        .unwrap_or("atlas.png".into());
    let font = Font::from_bytes(&data, 0)?;

    // Rasterize every glyph once, reusing one scratch.
    let mut scratch = Scratch::new();
    let mut glyphs: Vec<(char, GlyphBitmap)> = Vec::new();
    for c in '!'..='~' {
        let Some(g) = font.glyph_id(c) else { continue };
        glyphs.push((
            c,
            font.rasterize_with(g, px, 0.0, 0.0, 0.005, &mut scratch)?,
        ));
    }
    // Shelf packing into rows of 512 px.
    let (width, pad) = (512u32, 1u32);
    let (mut x, mut y, mut shelf) = (0u32, 0u32, 0u32);
    let mut places = Vec::new();
    for (_, b) in &glyphs {
        if x + b.width + pad > width {
            (x, y, shelf) = (0, y + shelf + pad, 0);
        }
        places.push((x, y));
        x += b.width + pad;
        shelf = shelf.max(b.height);
    }
    let mut atlas = Mask::new(width, y + shelf)?;
    for ((c, b), &(ax, ay)) in glyphs.iter().zip(&places) {
        for row in 0..b.height {
            let src = &b.data[(row * b.width) as usize..((row + 1) * b.width) as usize];
            let at = ((ay + row) * width + ax) as usize;
            atlas.data[at..at + src.len()].copy_from_slice(src);
        }
        println!(
            "{c} at ({ax}, {ay}) size {}×{} bearing ({}, {})",
            b.width, b.height, b.left, b.top
        );
    }
    // The atlas as a white-on-black picture.
    let rgba: Vec<u8> = atlas.data.iter().flat_map(|&v| [v, v, v, 255]).collect();
    Pixmap::from_data(atlas.width, atlas.height, rgba)?.save_png(&out)?;
    println!("wrote {out}");
    Ok(())
}
