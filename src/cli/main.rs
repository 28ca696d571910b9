//! The `casteljau` command line: text and glyphs to PNG, font information, SVG paths, curve
//! plots and image comparison.

mod common;
mod curve;
mod diff;
mod glyph;
mod info;
mod path;
mod surface;
mod text;

use clap::{Parser, Subcommand};

/// Turns vector outlines into anti-aliased pixels.
#[derive(Parser)]
#[command(name = "casteljau", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render text to a PNG.
    Text(text::Args),
    /// Render one glyph's coverage bitmap at the pen origin.
    Glyph(glyph::Args),
    /// List the faces of a font file and what they hold.
    Info(info::Args),
    /// Fill SVG path data into a PNG.
    Path(path::Args),
    /// Plot a Bézier curve or spline with its control polygon, and print joint continuity.
    Curve(curve::Args),
    /// Compare two PNGs as pixels: exit 0 when they match, 1 when they differ, 2 for bad input.
    Diff(diff::Args),
    /// Render Bézier patches from a .bpt file: shaded, wireframe, control net, OBJ export.
    Surface(surface::Args),
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Text(a) => text::run(a),
        Command::Glyph(a) => glyph::run(a),
        Command::Info(a) => info::run(a),
        Command::Path(a) => path::run(a),
        Command::Curve(a) => curve::run(a),
        Command::Surface(a) => surface::run(a),
        Command::Diff(a) => match diff::run(a) {
            Ok(code) => std::process::exit(code),
            Err(e) => Err(e),
        },
    };
    if let Err(e) = result {
        eprintln!("casteljau: error: {}", e.message);
        std::process::exit(e.code);
    }
}
