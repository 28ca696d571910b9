//! `casteljau diff`: compare two PNGs as decoded pixels.

use super::common::{write_png, CliError};
use casteljau::image::compare::{compare, diff_picture};
use casteljau::image::Pixmap;

#[derive(clap::Args)]
pub struct Args {
    /// The reference image.
    expected: String,
    /// The image to check.
    actual: String,
    /// Largest per-channel difference that still counts as equal.
    #[arg(long, default_value_t = 0)]
    channel_tolerance: u8,
    /// How many pixels may differ beyond the tolerance.
    #[arg(long, default_value_t = 0)]
    max_pixels: usize,
    /// Write the diff picture (expected | heat map | actual) here.
    #[arg(short, long)]
    output: Option<String>,
}

/// Exit status 0 when the images match, 1 when they differ, 2 for bad input.
pub fn run(a: Args) -> Result<i32, CliError> {
    let load = |p: &str| Pixmap::load_png(p).map_err(|e| CliError::input(format!("{p}: {e}")));
    let (e, g) = (load(&a.expected)?, load(&a.actual)?);
    let c = compare(&e, &g, a.channel_tolerance, a.max_pixels).map_err(CliError::input)?;
    if let Some(out) = &a.output {
        let pic = diff_picture(&e, &g, a.channel_tolerance).map_err(CliError::input)?;
        write_png(pic.encode_png(), out)?;
    }
    if c.matches {
        out!("match: {c}");
        Ok(0)
    } else {
        out!("differ: {c}");
        Ok(1)
    }
}
