//! `casteljau text`: text to PNG.

use super::common::{arg_or_stdin, color, open_font, read_file, write_png, CliError, CliResult};
use casteljau::font::{Font, DEFAULT_FONT};
use casteljau::image::BlendSpace;
use casteljau::text::{parse_features, render, Align, RenderStyle, TextOptions};

#[derive(clap::Args)]
pub struct Args {
    /// The text; `-` reads standard input. Lines break at newlines.
    text: String,
    /// Font file; repeat for fallback fonts (a character missing from the first comes from the
    /// next). Default: the embedded DejaVu Sans.
    #[arg(short = 'f', long = "font")]
    fonts: Vec<String>,
    /// Face index in the first font's collection.
    #[arg(long, default_value_t = 0)]
    face: u32,
    /// Variations of the first font: axis values (wght=700,wdth=90) or a named instance (Bold).
    #[arg(long)]
    var: Option<String>,
    /// Pixels per em.
    #[arg(long, default_value_t = 48.0)]
    size: f64,
    /// Text colour: #rgb, #rrggbb, #rrggbbaa or a CSS name.
    #[arg(long, default_value = "black")]
    color: String,
    /// Background colour, or transparent.
    #[arg(long, default_value = "white")]
    background: String,
    /// Space around the text, pixels.
    #[arg(long, default_value_t = 16)]
    padding: u32,
    /// Image width in pixels; the text wraps on word boundaries at the width less the padding.
    /// Default: the image fits the text.
    #[arg(long)]
    width: Option<u32>,
    /// left, center or right.
    #[arg(long, default_value = "left")]
    align: String,
    /// Multiplier of the font's line height.
    #[arg(long, default_value_t = 1.0)]
    line_height: f64,
    /// OpenType features, e.g. "-kern,+liga,+ss01".
    #[arg(long, default_value = "")]
    features: String,
    /// Compositing: linear (light-correct) or srgb (on encoded values).
    #[arg(long, default_value = "linear")]
    blend: String,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
}

pub fn run(a: Args) -> CliResult {
    let text = arg_or_stdin(&a.text)?;
    let files: Vec<(String, Vec<u8>)> = a
        .fonts
        .iter()
        .map(|f| read_file(f).map(|d| (f.clone(), d)))
        .collect::<Result<_, _>>()?;
    let mut fonts: Vec<Font<'_>> = Vec::new();
    if files.is_empty() {
        fonts.push(open_font(
            DEFAULT_FONT,
            "embedded DejaVu Sans",
            0,
            a.var.as_deref(),
        )?);
    }
    for (i, (name, data)) in files.iter().enumerate() {
        let (face, var) = if i == 0 {
            (a.face, a.var.as_deref())
        } else {
            (0, None)
        };
        fonts.push(open_font(data, name, face, var)?);
    }
    let align = match a.align.as_str() {
        "left" => Align::Left,
        "center" | "centre" => Align::Center,
        "right" => Align::Right,
        o => {
            return Err(CliError::input(format!(
                "unknown alignment '{o}': use left, center or right"
            )))
        }
    };
    let blend = match a.blend.as_str() {
        "linear" => BlendSpace::Linear,
        "srgb" => BlendSpace::Srgb,
        o => {
            return Err(CliError::input(format!(
                "unknown blend '{o}': use linear or srgb"
            )))
        }
    };
    let opts = TextOptions {
        size: a.size,
        wrap_width: None,
        align,
        line_height: a.line_height,
        features: parse_features(&a.features).map_err(CliError::input)?,
    };
    let style = RenderStyle {
        color: color(&a.color)?,
        background: color(&a.background)?,
        padding: a.padding,
        width: a.width,
        blend,
    };
    let (img, lay) = render(&fonts, &text, &opts, &style).map_err(CliError::input)?;
    for c in &lay.missing {
        eprintln!(
            "casteljau: warning: no font has '{c}' (U+{:04X}); drawing .notdef",
            *c as u32
        );
    }
    write_png(img.encode_png(), &a.output)
}
