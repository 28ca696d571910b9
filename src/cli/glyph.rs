//! `casteljau glyph`: one glyph's coverage bitmap, its metrics as JSON, or an outline view.

use super::common::{canvas, warn_hinting_failures, write_png, CliError, CliResult, FontArgs};
use casteljau::flatten::{flatten, DEFAULT_TOLERANCE};
use casteljau::font::glyph_path;
use casteljau::geom::{Affine, Point};
use casteljau::image::Color;
use casteljau::path::PathEl;
use casteljau::raster::Mask;

#[derive(clap::Args)]
pub struct Args {
    /// The character to render.
    char: String,
    #[command(flatten)]
    font: FontArgs,
    /// Pixels per em.
    #[arg(long = "font-size", visible_alias = "px", default_value_t = 48.0)]
    font_size: f64,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
    /// Print the bitmap's placement as one JSON line.
    #[arg(long)]
    json: bool,
    /// Draw an enlarged view of the outline instead: on-curve points, control points and the
    /// flattened polyline over the coverage. Without it, a colour glyph (emoji) is drawn in
    /// its colours, as RGBA.
    #[arg(long)]
    outline: bool,
}

pub fn run(a: Args) -> CliResult {
    let super::common::NamedFont { font, name } = a.font.one_font()?;
    let mut chars = a.char.chars();
    let (Some(c), None) = (chars.next(), chars.next()) else {
        return Err(CliError::input(format!(
            "CHAR must be exactly one character, got '{}'",
            a.char
        )));
    };
    let gid = font.glyph_id(c).ok_or_else(|| {
        CliError::input(format!(
            "{}: the font has no glyph for '{c}' (U+{:04X})",
            name, c as u32
        ))
    })?;
    if font.color_format(gid).is_some() && !a.outline {
        let options = casteljau::font::ColorOptions {
            palette: a.font.palette,
            ..Default::default()
        };
        match font.color_glyph(gid, a.font_size, 0.0, 0.0, &options) {
            Ok(Some(g)) => {
                if a.json {
                    let placed = (g.left, g.top, g.pixmap.width(), g.pixmap.height());
                    print_json(&font, gid, a.font_size, placed, true);
                }
                return write_png(g.pixmap.encode_png(), &a.output);
            }
            Ok(None) => {}
            Err(e) => eprintln!("casteljau: warning: {}: {e}; drawing its outline", name),
        }
    }
    if let Some(order) = a.font.subpixel() {
        if a.outline {
            return Err(CliError::input(
                "--outline draws grayscale coverage: drop --subpixel",
            ));
        }
        return lcd_glyph(&font, &name, gid, a.font_size, order, a.json, &a.output);
    }
    let bm = font.rasterize(gid, a.font_size).map_err(CliError::input)?;
    warn_hinting_failures(&font, &name);
    if a.json {
        print_json(
            &font,
            gid,
            a.font_size,
            (bm.left, bm.top, bm.width, bm.height),
            false,
        );
    }
    if a.outline {
        return outline_view(&font, gid, a.font_size, &bm, &a.output);
    }
    let mask = if bm.width == 0 {
        Mask::new(1, 1).map_err(CliError::input)?
    } else {
        Mask {
            width: bm.width,
            height: bm.height,
            data: bm.data,
        }
    };
    write_png(mask.encode_png(), &a.output)
}

/// `--json`: the glyph, its image's placement `(left, top, width, height)` and its advance.
fn print_json(
    font: &casteljau::font::Font,
    gid: casteljau::font::GlyphId,
    px: f64,
    (left, top, width, height): (i32, i32, u32, u32),
    color: bool,
) {
    let color = if color { ",\"color\":true" } else { "" };
    out!(
        "{{\"glyph_id\":{},\"left\":{left},\"top\":{top},\"width\":{width},\"height\":{height},\"advance\":{}{color}}}",
        gid.0,
        font.advance_px(gid, px)
    );
}

/// A glyph's sub-pixel coverage as an opaque RGB image: each channel its coverage.
fn lcd_glyph(
    font: &casteljau::font::Font,
    name: &str,
    gid: casteljau::font::GlyphId,
    px: f64,
    order: casteljau::font::Subpixel,
    json: bool,
    output: &str,
) -> CliResult {
    let bm = font
        .rasterize_lcd(gid, px, 0.0, 0.0, order)
        .map_err(CliError::input)?;
    warn_hinting_failures(font, name);
    if json {
        print_json(font, gid, px, (bm.left, bm.top, bm.width, bm.height), false);
    }
    // Opaque, so premultiplied bytes are the straight ones.
    let (w, h) = (bm.width.max(1), bm.height.max(1));
    let mut data = [0, 0, 0, 255].repeat(w as usize * h as usize);
    for (p, c) in data.chunks_exact_mut(4).zip(&bm.data) {
        p[..3].copy_from_slice(c);
    }
    let img = casteljau::image::Pixmap::from_data(w, h, data).map_err(CliError::input)?;
    write_png(img.encode_png(), output)
}

/// The enlarged outline view.
fn outline_view(
    font: &casteljau::font::Font,
    gid: casteljau::font::GlyphId,
    px: f64,
    bm: &casteljau::font::GlyphBitmap,
    out: &str,
) -> CliResult {
    let zoom = (640.0 / (bm.width.max(bm.height).max(1) as f64))
        .clamp(2.0, 64.0)
        .floor();
    let (w, h) = (
        bm.width.max(1) * zoom as u32 + 40,
        bm.height.max(1) * zoom as u32 + 40,
    );
    let mut img = canvas(w, h, Color::WHITE)?;
    let err = CliError::drawing;
    // Coverage as enlarged grey pixels.
    for y in 0..bm.height {
        for x in 0..bm.width {
            let v = bm.data[(y * bm.width + x) as usize];
            if v == 0 {
                continue;
            }
            let g = 255 - (v as u32 * 160 / 255) as u8;
            let (x0, y0) = (20.0 + x as f64 * zoom, 20.0 + y as f64 * zoom);
            let sq = casteljau::image::draw::polygon_path(&[
                Point::new(x0, y0),
                Point::new(x0 + zoom, y0),
                Point::new(x0 + zoom, y0 + zoom),
                Point::new(x0, y0 + zoom),
            ]);
            if let Some(sq) = sq {
                img.fill_simple(&sq, Color::rgba(g, g, g, 255))
                    .map_err(err)?;
            }
        }
    }
    let Some(path) = glyph_path(font, gid).map_err(CliError::input)? else {
        return write_png(img.encode_png(), out);
    };
    // Font units → enlarged pixels.
    let t = Affine::translate(20.0 - bm.left as f64 * zoom, 20.0 - bm.top as f64 * zoom)
        * Affine::scale(zoom, zoom)
        * font.pixel_transform(px, 0.0, 0.0);
    let path = path.transform(&t).map_err(CliError::input)?;
    // The flattened polyline, at the default tolerance in glyph pixels.
    let mut poly: Vec<Point> = Vec::new();
    let mut polys: Vec<Vec<Point>> = Vec::new();
    flatten(&path, DEFAULT_TOLERANCE * zoom, |el| match el {
        PathEl::MoveTo(p) => {
            if poly.len() > 1 {
                polys.push(std::mem::take(&mut poly));
            }
            poly = vec![p];
        }
        PathEl::LineTo(p) => poly.push(p),
        PathEl::Close => {
            if let Some(&f) = poly.first() {
                poly.push(f);
            }
        }
        _ => {}
    });
    polys.push(poly);
    let green = Color::rgba(0, 150, 60, 255);
    for p in &polys {
        img.stroke_polyline(p, 1.5, green).map_err(err)?;
    }
    // Control polygons and points.
    let (mut cur, red, blue) = (
        Point::ZERO,
        Color::rgba(220, 40, 40, 255),
        Color::rgba(30, 80, 220, 255),
    );
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) | PathEl::LineTo(p) => {
                img.dot(p, 3.0, blue).map_err(err)?;
                cur = p;
            }
            PathEl::QuadTo(c1, p) => {
                img.stroke_polyline(&[cur, c1, p], 0.75, Color::rgba(220, 40, 40, 140))
                    .map_err(err)?;
                img.dot(c1, 2.5, red).map_err(err)?;
                img.dot(p, 3.0, blue).map_err(err)?;
                cur = p;
            }
            PathEl::CubicTo(c1, c2, p) => {
                img.stroke_polyline(&[cur, c1, c2, p], 0.75, Color::rgba(220, 40, 40, 140))
                    .map_err(err)?;
                img.dot(c1, 2.5, red).map_err(err)?;
                img.dot(c2, 2.5, red).map_err(err)?;
                img.dot(p, 3.0, blue).map_err(err)?;
                cur = p;
            }
            PathEl::Close => {}
        }
    }
    write_png(img.encode_png(), out)
}
