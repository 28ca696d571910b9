//! `casteljau text`: text to PNG.

use super::common::{
    arg_or_stdin, color, warn_hinting_failures, write_png, CliError, CliResult, FontArgs, PaintArgs,
};
use casteljau::font::Font;
use casteljau::text::{parse_features, render, Align, Direction, RenderStyle, TextOptions};

#[derive(clap::Args)]
pub struct Args {
    /// The text; `-` reads standard input. Lines break at newlines.
    text: String,
    #[command(flatten)]
    font: FontArgs,
    /// Pixels per em.
    #[arg(long = "font-size", visible_alias = "px", default_value_t = 48.0)]
    font_size: f64,
    #[command(flatten)]
    paint: PaintArgs,
    /// Space around the text, pixels.
    #[arg(long, default_value_t = 16)]
    padding: u32,
    /// Image width in pixels; the text wraps on word boundaries at the width less the padding.
    /// Default: the image fits the text.
    #[arg(long)]
    width: Option<u32>,
    /// Alignment of the lines: `start` and `end` follow each paragraph's direction.
    #[arg(long, value_enum, default_value_t = AlignArg::Start)]
    align: AlignArg,
    /// Each paragraph's base direction: `auto` takes its first strong character's.
    #[arg(long, value_enum, default_value_t = DirectionArg::Auto)]
    direction: DirectionArg,
    /// The text's language (a BCP 47 tag such as `sr`, `tr`), for language-specific forms.
    #[arg(long)]
    lang: Option<String>,
    /// Multiplier of the font's line height.
    #[arg(long, default_value_t = 1.0)]
    line_height: f64,
    /// OpenType features, e.g. "-kern,+liga,+ss01".
    #[arg(long, default_value = "")]
    features: String,
    /// Also write the layout as JSON to this file: each line's baseline and glyphs (font,
    /// glyph id, cluster, x, y, advance, bidi level), pixels, y down, the image's padding
    /// included.
    #[arg(long, value_name = "FILE")]
    layout_json: Option<String>,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
}

/// `--direction`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum DirectionArg {
    Auto,
    Ltr,
    Rtl,
}

/// `--align`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum AlignArg {
    Start,
    End,
    Left,
    #[value(alias = "centre")]
    Center,
    Right,
}

pub fn run(a: Args) -> CliResult {
    let text = arg_or_stdin(&a.text)?;
    let named = a.font.open_fonts(Some(&text), a.lang.as_deref())?;
    let (fonts, names): (Vec<Font>, Vec<String>) =
        named.into_iter().map(|f| (f.font, f.name)).unzip();
    let align = match a.align {
        AlignArg::Start => Align::Start,
        AlignArg::End => Align::End,
        AlignArg::Left => Align::Left,
        AlignArg::Center => Align::Center,
        AlignArg::Right => Align::Right,
    };
    let opts = TextOptions {
        size: a.font_size,
        wrap_width: None,
        align,
        direction: match a.direction {
            DirectionArg::Auto => Direction::Auto,
            DirectionArg::Ltr => Direction::Ltr,
            DirectionArg::Rtl => Direction::Rtl,
        },
        language: a.lang.clone(),
        line_height: a.line_height,
        features: parse_features(&a.features).map_err(CliError::input)?,
    };
    let style = RenderStyle {
        color: color(&a.paint.color)?,
        background: color(&a.paint.background)?,
        padding: a.padding,
        width: a.width,
        blend: a.paint.blend.into(),
        subpixel: a.font.subpixel(),
        palette: a.font.palette,
    };
    let (img, lay) = render(&fonts, &text, &opts, &style).map_err(CliError::input)?;
    for (font, name) in fonts.iter().zip(&names) {
        warn_hinting_failures(font, name);
    }
    if let Some(path) = &a.layout_json {
        let names: Vec<String> = names
            .iter()
            .zip(&fonts)
            .map(|(n, f)| format!("{n}#{}", f.face_index()))
            .collect();
        let names: Vec<&str> = names.iter().map(String::as_str).collect();
        // In the image's pixels: the layout moved by the padding.
        let mut placed = lay.clone();
        let pad = a.padding as f64;
        for g in &mut placed.glyphs {
            g.x += pad;
            g.y += pad;
        }
        for b in &mut placed.baselines {
            *b += pad;
        }
        std::fs::write(path, placed.to_json(&names) + "\n")
            .map_err(|e| CliError::input(format!("cannot write '{path}': {e}")))?;
    }
    if lay.ignored_embeddings > 0 {
        eprintln!(
            "casteljau: warning: {} bidi embedding(s) nested deeper than 125 levels were ignored (UAX #9)",
            lay.ignored_embeddings
        );
    }
    for c in &lay.missing {
        eprintln!(
            "casteljau: warning: no font has '{c}' (U+{:04X}); drawing .notdef",
            *c as u32
        );
    }
    write_png(img.encode_png(), &a.output)
}
