//! `casteljau svg`: SVG documents to PNG, one file or a folder of them.

use crate::common::{color, CliError, CliResult};
use casteljau::svg::{self, Fit, FontSources, Fonts, Options, SvgError};
use clap::Parser;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Parser)]
pub struct Args {
    /// An .svg or .svgz file, `-` for standard input (which reads no other file), or a
    /// folder: every .svg and .svgz under it is rendered.
    input: PathBuf,
    /// The PNG to write (`-` for standard output), or for a folder the folder to write into
    /// (its tree mirrored).
    #[arg(short, long)]
    output: PathBuf,
    /// Scale the document to this width in pixels, keeping its aspect ratio.
    #[arg(short, long, conflicts_with_all = ["height", "zoom"])]
    width: Option<u32>,
    /// Scale the document to this height in pixels, keeping its aspect ratio.
    #[arg(long, conflicts_with = "zoom")]
    height: Option<u32>,
    /// Scale the document by this factor.
    #[arg(short, long)]
    zoom: Option<f64>,
    /// Paint this colour under the document (default: transparent).
    #[arg(long)]
    background: Option<String>,
    /// Load the fonts in this folder (may be given more than once).
    #[arg(long = "font-dir", value_name = "DIR", visible_alias = "use-fonts-dir")]
    font_dirs: Vec<PathBuf>,
    /// Load this font file (may be given more than once).
    #[arg(
        long = "font-file",
        value_name = "FILE",
        visible_alias = "use-font-file"
    )]
    font_files: Vec<PathBuf>,
    /// Do not load the system's fonts (a hermetic render).
    #[arg(long, visible_alias = "no-system-fonts")]
    skip_system_fonts: bool,
    /// The family of text that names none.
    #[arg(long, default_value = "Times New Roman")]
    font_family: String,
    /// The family `serif` stands for.
    #[arg(long)]
    serif_family: Option<String>,
    /// The family `sans-serif` stands for.
    #[arg(long)]
    sans_serif_family: Option<String>,
    /// The family `cursive` stands for.
    #[arg(long)]
    cursive_family: Option<String>,
    /// The family `fantasy` stands for.
    #[arg(long)]
    fantasy_family: Option<String>,
    /// The family `monospace` stands for.
    #[arg(long)]
    monospace_family: Option<String>,
    /// Pixels per inch, for physical units (in, cm, mm, pt, pc).
    #[arg(long, default_value_t = 96.0)]
    dpi: f32,
    /// Read images outside the SVG's own folder too (never from the network).
    #[arg(long)]
    allow_external_files: bool,
    /// Draw with this many threads (default: one per core). The picture is the same, to the
    /// byte, at any number.
    #[arg(long, value_name = "N")]
    threads: Option<usize>,
}

pub fn run(a: Args) -> CliResult {
    if !(a.dpi.is_finite() && a.dpi > 0.0) {
        return Err(CliError::input(format!(
            "--dpi {}: must be a positive number",
            a.dpi
        )));
    }
    let fit = match (a.width, a.height, a.zoom) {
        (Some(w), _, _) => Fit::Width(w),
        (_, Some(h), _) => Fit::Height(h),
        (_, _, Some(z)) => Fit::Zoom(z),
        _ => Fit::Original,
    };
    if let Fit::Width(0) | Fit::Height(0) = fit {
        return Err(CliError::input("--width and --height must be at least 1"));
    }
    if let Fit::Zoom(z) = fit {
        if !(z.is_finite() && z > 0.0) {
            return Err(CliError::input(format!(
                "--zoom {z}: must be a positive number"
            )));
        }
    }
    let background = match &a.background {
        Some(c) => color(c)?,
        None => casteljau::Color::TRANSPARENT,
    };
    let fonts = Fonts::new(FontSources {
        dirs: a.font_dirs.clone(),
        files: a.font_files.clone(),
        system: !a.skip_system_fonts,
        serif: a.serif_family.clone(),
        sans_serif: a.sans_serif_family.clone(),
        cursive: a.cursive_family.clone(),
        fantasy: a.fantasy_family.clone(),
        monospace: a.monospace_family.clone(),
    });
    let options = Options {
        resources_dir: None,
        allow_external_files: a.allow_external_files,
        dpi: a.dpi,
        font_family: a.font_family.clone(),
        fonts,
        fit,
        background,
    };
    if a.threads == Some(0) {
        return Err(CliError::input("--threads must be at least 1"));
    }
    // Deeply nested documents recurse deeply: threads with room for it.
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(a.threads.unwrap_or(0))
        .stack_size(64 << 20)
        .build()
        .map_err(|e| CliError::output(format!("cannot start threads: {e}")))?;
    if a.input.is_dir() {
        return pool.install(|| batch(&a.input, &a.output, &options));
    }
    let warnings = pool.install(|| one(&a.input, &a.output, &options))?;
    let name = match a.input.to_str() {
        Some("-") => "<stdin>".to_string(),
        _ => a.input.display().to_string(),
    };
    for w in warnings {
        eprintln!("casteljau: warning: {name}: {w}");
    }
    Ok(())
}

/// Render one file; the warnings, or the error as the user is told it.
fn one(input: &Path, output: &Path, options: &Options) -> Result<Vec<svg::Warning>, CliError> {
    let stdin = input == Path::new("-");
    let name = if stdin {
        "<stdin>".to_string()
    } else {
        input.display().to_string()
    };
    let too_large = |len: u64| {
        CliError::input(format!(
            "{name}: the document is {len} bytes or more: at most {}",
            svg::MAX_SVG_BYTES
        ))
    };
    let data = if stdin {
        // Read one byte past the limit, no more.
        let mut d = Vec::new();
        std::io::Read::read_to_end(
            &mut std::io::Read::take(std::io::stdin().lock(), svg::MAX_SVG_BYTES as u64 + 1),
            &mut d,
        )
        .map_err(|e| CliError::input(format!("cannot read standard input: {e}")))?;
        if d.len() > svg::MAX_SVG_BYTES {
            return Err(too_large(d.len() as u64));
        }
        d
    } else {
        let len = std::fs::metadata(input)
            .map_err(|e| CliError::input(format!("cannot read '{name}': {e}")))?
            .len();
        if len > svg::MAX_SVG_BYTES as u64 {
            return Err(too_large(len));
        }
        std::fs::read(input).map_err(|e| CliError::input(format!("cannot read '{name}': {e}")))?
    };
    // A document from standard input has no folder: it reads no files.
    let resources_dir = (!stdin).then(|| {
        input
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .unwrap_or(Path::new("."))
            .to_path_buf()
    });
    let options = Options {
        resources_dir,
        ..options.clone()
    };
    let rendered = svg::render_data(&data, &options).map_err(|e| {
        // `FILE:LINE:COL: message` where the XML is malformed, as compilers say where.
        let message = match e {
            SvgError::Xml { .. } => format!("{name}:{e}"),
            _ => format!("{name}: {e}"),
        };
        match e {
            SvgError::Raster(_) => CliError::output(message),
            _ => CliError::input(message),
        }
    })?;
    let written = if output == Path::new("-") {
        let mut out = std::io::BufWriter::new(std::io::stdout().lock());
        rendered
            .pixmap
            .write_png(&mut out)
            .and_then(|_| std::io::Write::flush(&mut out).map_err(casteljau::image::ImageError::Io))
    } else {
        rendered.pixmap.save_png(output)
    };
    written.map_err(|e| CliError::output(format!("cannot write '{}': {e}", output.display())))?;
    Ok(rendered.warnings)
}

/// Render a folder in parallel (in the current pool): a progress bar on a terminal, one line
/// per failure, a summary; status 1 when any file failed.
fn batch(dir: &Path, out: &Path, options: &Options) -> CliResult {
    use rayon::prelude::*;
    let files = svg::find_documents(dir)
        .map_err(|e| CliError::input(format!("cannot read '{}': {e}", dir.display())))?;
    let start = Instant::now();
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(files.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let failed: usize = files
        .par_iter()
        .map(|f| {
            let rel = f.strip_prefix(dir).unwrap_or(f);
            let target = out.join(rel).with_extension("png");
            let r = target
                .parent()
                .map_or(Ok(()), std::fs::create_dir_all)
                .map_err(|e| CliError::output(format!("cannot create '{}': {e}", target.display())))
                .and_then(|_| one(f, &target, options));
            bar.inc(1);
            match r {
                Ok(warnings) => {
                    for w in warnings {
                        bar.suspend(|| eprintln!("casteljau: warning: {}: {w}", f.display()));
                    }
                    0
                }
                Err(e) => {
                    bar.suspend(|| eprintln!("casteljau: error: {}", e.message));
                    1
                }
            }
        })
        .sum();
    bar.finish_and_clear();
    eprintln!(
        "casteljau: {} files, {} rendered, {} failed, in {:.2} s",
        files.len(),
        files.len() - failed,
        failed,
        start.elapsed().as_secs_f64()
    );
    if failed > 0 {
        std::process::exit(1);
    }
    Ok(())
}
