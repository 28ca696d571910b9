//! The `casteljau` command line: text and glyphs to PNG, font information, SVG paths, curve
//! plots and image comparison.

/// `println!` for the commands' reports, through [`common::print_line`]: a reader that went
/// away (`casteljau info F | head -1`) ends the command quietly instead of a panic.
macro_rules! out {
    ($($t:tt)*) => {
        crate::common::print_line(format_args!($($t)*))
    };
}

mod common;
mod curve;
mod diff;
mod glyph;
mod info;
mod path;
mod surface;
mod svg;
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
    /// Fill and stroke SVG path data into a PNG.
    Path(path::Args),
    /// Plot a Bézier curve or spline with its control polygon, and print joint continuity.
    Curve(curve::Args),
    /// Compare two PNGs as pixels: exit 0 when they match, 1 when they differ, 2 for bad input.
    Diff(diff::Args),
    /// Render SVG documents to PNG: one file, or every .svg and .svgz in a folder.
    Svg(svg::Args),
    /// Render Bézier patches from a .bpt file: shaded, wireframe, control net, OBJ export.
    Surface(surface::Args),
}

/// Panic messages held back (see [`main`]).
static HELD: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

/// usvg (through tiny-skia-path) panics on some malformed documents, and the font crates could
/// (read-fonts, skrifa and harfrust report errors; none has panicked on the mutated-font fuzz);
/// the library catches those
/// panics and returns an error, which is what the user is told. So their messages are not
/// printed when they happen, only held, and printed should one get past the library after all
/// (the process then exits with status 101, as for any panic; the default hook prints every
/// other panic's message as usual).
fn main() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let in_parser = info.location().is_some_and(|l| {
            let file = l.file().replace('\\', "/");
            file.contains("/read-fonts-")
                || file.contains("/skrifa-")
                || file.contains("/harfrust-")
                || file.contains("/usvg-")
                || file.contains("/tiny-skia-path-")
        });
        if let Ok(mut held) = HELD.lock() {
            *held = in_parser.then(|| info.to_string());
        }
        if !in_parser {
            default(info);
        }
    }));
    if std::panic::catch_unwind(run).is_err() {
        if let Some(m) = HELD.lock().ok().and_then(|mut h| h.take()) {
            eprintln!("casteljau: internal error: {m}");
        }
        std::process::exit(101);
    }
}

fn run() {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => usage_error(e),
    };
    let result = match cli.command {
        Command::Text(a) => text::run(a),
        Command::Glyph(a) => glyph::run(a),
        Command::Info(a) => info::run(a),
        Command::Path(a) => path::run(a),
        Command::Curve(a) => curve::run(a),
        Command::Surface(a) => surface::run(a),
        Command::Svg(a) => svg::run(a),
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

/// Help and version go to standard output as clap writes them (status 0); a usage error is one
/// line on stderr with status 2, clap's message and its hints (the possible values, a similar
/// value) joined.
fn usage_error(e: clap::Error) -> ! {
    use clap::error::ErrorKind;
    if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
        e.exit();
    }
    let text = e.render().to_string();
    let parts: Vec<&str> = text
        .lines()
        .map(str::trim)
        .filter(|l| {
            !l.is_empty() && !l.starts_with("For more information") && !l.starts_with("Usage:")
        })
        .collect();
    let mut line = String::new();
    for p in parts {
        if !line.is_empty() {
            line.push_str(if line.ends_with(':') { " " } else { "; " });
        }
        line.push_str(p);
    }
    eprintln!(
        "casteljau: {}",
        line.strip_prefix("error: ")
            .map_or(line.clone(), |l| format!("error: {l}"))
    );
    std::process::exit(2);
}
