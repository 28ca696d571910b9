//! `casteljau path`: fill SVG path data.

use super::common::{arg_or_stdin, canvas, color, size, write_png, CliError, CliResult, PaintArgs};
use casteljau::geom::Affine;
use casteljau::image::Paint;
use casteljau::path::Path;
use casteljau::raster::FillRule;

#[derive(clap::Args)]
pub struct Args {
    /// SVG path data, e.g. "M10 10 h 80 v 80 h -80 Z"; `-` reads standard input.
    data: String,
    /// Image size WxH. Default: from (0,0) to the path's right and bottom, rounded up.
    #[arg(long)]
    size: Option<String>,
    /// How windings map to inside and outside.
    #[arg(long, value_enum, default_value_t = FillRuleArg::Nonzero)]
    fill_rule: FillRuleArg,
    #[command(flatten)]
    paint: PaintArgs,
    /// Transform "a b c d e f" (SVG matrix order) applied to the path.
    #[arg(long, allow_hyphen_values = true)]
    transform: Option<String>,
    /// Flattening tolerance in pixels.
    #[arg(long, default_value_t = casteljau::flatten::DEFAULT_TOLERANCE)]
    tolerance: f64,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
}

/// `--fill-rule`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum FillRuleArg {
    /// Inside where the winding number is not zero.
    Nonzero,
    /// Inside where the winding number is odd.
    Evenodd,
}

pub fn run(a: Args) -> CliResult {
    let path = Path::from_svg(&arg_or_stdin(&a.data)?).map_err(CliError::input)?;
    let rule = match a.fill_rule {
        FillRuleArg::Nonzero => FillRule::NonZero,
        FillRuleArg::Evenodd => FillRule::EvenOdd,
    };
    let t = match &a.transform {
        None => Affine::IDENTITY,
        Some(s) => {
            let v: Vec<f64> = s
                .split([' ', ','])
                .filter(|p| !p.is_empty())
                .map(|p| p.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| CliError::input(format!("invalid transform '{s}'")))?;
            let m: [f64; 6] = v
                .try_into()
                .map_err(|_| CliError::input(format!("transform needs 6 numbers: '{s}'")))?;
            let t = Affine(m);
            if !t.is_finite() {
                return Err(CliError::input(format!("transform is not finite: '{s}'")));
            }
            t
        }
    };
    if !(a.tolerance.is_finite() && a.tolerance > 0.0) {
        return Err(CliError::input(format!(
            "tolerance must be positive, got {}",
            a.tolerance
        )));
    }
    let (w, h) = match &a.size {
        Some(s) => size(s)?,
        None => {
            let b = path
                .transform(&t)
                .map_err(CliError::input)?
                .bounds()
                .ok_or_else(|| CliError::input("the path is empty"))?;
            let (w, h) = (b.x1.ceil(), b.y1.ceil());
            if !(w >= 1.0 && h >= 1.0) {
                return Err(CliError::input(
                    "the path lies above or left of the origin: give --size",
                ));
            }
            if w > u32::MAX as f64 || h > u32::MAX as f64 {
                return Err(CliError::input(format!(
                    "image size {w}x{h} is too large to allocate"
                )));
            }
            (w as u32, h as u32)
        }
    };
    let mut img = canvas(w, h, color(&a.paint.background)?)?;
    let paint = Paint {
        color: color(&a.paint.color)?,
        fill_rule: rule,
        blend: a.paint.blend.into(),
        tolerance: a.tolerance,
    };
    img.fill_path(&path, &paint, &t).map_err(CliError::input)?;
    write_png(img.encode_png(), &a.output)
}
