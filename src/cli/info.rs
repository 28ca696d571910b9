//! `casteljau info`: faces, names, outline format, glyph count, axes and instances.

use super::common::{is_file, CliError, CliResult, FontFile};
use casteljau::font::{ColorFormat, Font, GlyphId};
use casteljau::text::{FontDatabase, FontRequest};

#[derive(clap::Args)]
pub struct Args {
    /// A font file, or an installed family (the file its regular face is in). Default: the
    /// embedded DejaVu Sans.
    #[arg(short = 'f', long = "font", value_name = "FONT")]
    font: Option<String>,
}

pub fn run(a: Args) -> CliResult {
    let path = match a.font.as_deref() {
        Some(family) if !is_file(family) => {
            let mut db = FontDatabase::new();
            db.load_system_fonts();
            let found = db
                .query(family, &FontRequest::default())
                .map_err(CliError::input)?;
            let path = found
                .path
                .ok_or_else(|| CliError::input(format!("{family}: not a file")))?;
            Some(path.display().to_string())
        }
        f => f.map(String::from),
    };
    let FontFile { name, data } = FontFile::open(path.as_deref())?;
    let count = Font::face_count(&data).map_err(|e| CliError::input(format!("{}: {e}", name)))?;
    out!("{}: {count} face(s)", name);
    for i in 0..count {
        let f = Font::from_bytes(&data, i)
            .map_err(|e| CliError::input(format!("{} face {i}: {e}", name)))?;
        out!("face {i}:");
        out!("  family:       {}", f.family_name().unwrap_or_default());
        out!("  style:        {}", f.style_name().unwrap_or_default());
        out!("  outlines:     {}", f.outline_format());
        out!("  glyphs:       {}", f.glyph_count());
        let colours = color_formats(&f);
        match (colours.is_empty(), f.palette_count()) {
            (true, _) => {}
            (false, 0) => out!("  colour:       {}", colours.join(", ")),
            (false, n) => out!("  colour:       {} ({n} palette(s))", colours.join(", ")),
        }
        out!("  units per em: {}", f.units_per_em());
        out!(
            "  ascender:     {}  descender: {}  line gap: {}",
            f.ascender(),
            f.descender(),
            f.line_gap()
        );
        let axes = f.axes();
        if axes.is_empty() {
            out!("  variable:     no");
            continue;
        }
        out!("  axes:");
        for ax in &axes {
            out!(
                "    {} {} to {}, default {} ({})",
                ax.tag,
                ax.min,
                ax.max,
                ax.default,
                ax.name.clone().unwrap_or_default()
            );
        }
        let inst = f.named_instances();
        if !inst.is_empty() {
            out!("  named instances:");
            for n in inst {
                let coords: Vec<String> = axes
                    .iter()
                    .zip(&n.coords)
                    .map(|(a, v)| format!("{}={v}", a.tag))
                    .collect();
                out!("    {} ({})", n.name, coords.join(","));
            }
        }
    }
    Ok(())
}

/// The kinds of colour glyph the font has, in the order the library prefers them.
fn color_formats(f: &Font) -> Vec<&'static str> {
    let mut seen = Vec::new();
    for g in 0..f.glyph_count() {
        if let Some(k) = f.color_format(GlyphId(g)) {
            if !seen.contains(&k) {
                seen.push(k);
            }
        }
    }
    seen.sort_by_key(|k| *k as u8);
    seen.iter()
        .map(|k| match k {
            ColorFormat::ColrV1 => "COLR v1",
            ColorFormat::ColrV0 => "COLR v0",
            ColorFormat::Svg => "OpenType SVG",
            ColorFormat::Bitmap => "bitmaps (CBDT or sbix)",
        })
        .collect()
}
