//! `casteljau path`: fill and stroke SVG path data.

use super::common::{arg_or_stdin, canvas, color, size, write_png, CliError, CliResult, PaintArgs};
use casteljau::geom::{Affine, Point};
use casteljau::image::{Color, Pixmap};
use casteljau::paint::{
    Gradient, GradientStop, LinearGradient, Paint, PixmapPaint, RadialGradient, Shader, SpreadMode,
};
use casteljau::path::Path;
use casteljau::raster::FillRule;
use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};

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
    /// Fill with a gradient instead of a colour: `linear:X1,Y1,X2,Y2:STOPS` or
    /// `radial:CX,CY,R[,FX,FY[,FR]]:STOPS`, STOPS being `OFFSET=COLOUR,...` (offsets 0 to 1),
    /// optionally followed by `:pad`, `:reflect` or `:repeat`; in path units.
    #[arg(long)]
    gradient: Option<String>,
    /// Stroke colour (no stroke without it).
    #[arg(long)]
    stroke: Option<String>,
    /// Stroke width in path units; 0 is a hairline, one pixel wide.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    stroke_width: f64,
    /// The ends of open subpaths.
    #[arg(long, value_enum, default_value_t = CapArg::Butt)]
    line_cap: CapArg,
    /// The corners.
    #[arg(long, value_enum, default_value_t = JoinArg::Miter)]
    line_join: JoinArg,
    /// The longest miter, in half widths (at least 1).
    #[arg(long, default_value_t = 4.0, allow_hyphen_values = true)]
    miter_limit: f64,
    /// Dash and gap lengths, e.g. "6 3" (an odd list repeats), in path units.
    #[arg(long, allow_hyphen_values = true)]
    dash: Option<String>,
    /// How far into the dash pattern the path starts (any sign).
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    dash_offset: f64,
    /// Opacity of the fill and stroke together (a layer), 0 to 1.
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    opacity: f32,
    /// Pixels covered when their centres are inside, without anti-aliasing.
    #[arg(long)]
    crisp_edges: bool,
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

/// `--line-cap`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum CapArg {
    /// Square at the end point.
    Butt,
    /// A half disc past the end.
    Round,
    /// A half square past the end.
    Square,
}

/// `--line-join`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum JoinArg {
    /// Edges extended to meet; bevelled past the miter limit.
    Miter,
    /// Edges extended to meet; cut off at the miter limit.
    MiterClip,
    /// An arc.
    Round,
    /// A triangle.
    Bevel,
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
    let fill = match a.paint.color.as_str() {
        "none" => None,
        c => Some(color(c)?),
    };
    let fill_shader = match &a.gradient {
        Some(g) => Some(gradient(g)?),
        None => fill.map(Shader::Solid),
    };
    let stroke = match &a.stroke {
        Some(c) => Some((color(c)?, stroke_style(&a)?)),
        None => None,
    };
    if !(0.0..=1.0).contains(&a.opacity) {
        return Err(CliError::input(format!(
            "opacity must be from 0 to 1, got {}",
            a.opacity
        )));
    }
    let mut img = canvas(w, h, color(&a.paint.background)?)?;
    let paint = |shader: Shader<'static>| Paint {
        shader,
        blend: a.paint.blend.into(),
        anti_alias: !a.crisp_edges,
        tolerance: a.tolerance,
        ..Paint::default()
    };
    // Drawn straight onto the image, or into a layer composited at the opacity.
    let mut layer = if a.opacity < 1.0 {
        Some(Pixmap::new(w, h).map_err(CliError::input)?)
    } else {
        None
    };
    let target = layer.as_mut().unwrap_or(&mut img);
    if let Some(shader) = fill_shader {
        target
            .fill_path(&path, &paint(shader), rule, &t, None)
            .map_err(CliError::input)?;
    }
    if let Some((c, s)) = stroke {
        target
            .stroke_path(&path, &paint(Shader::Solid(c)), &s, &t, None)
            .map_err(CliError::input)?;
    }
    if let Some(l) = layer {
        let p = PixmapPaint {
            opacity: a.opacity,
            blend: a.paint.blend.into(),
            ..PixmapPaint::default()
        };
        img.draw_pixmap(0, 0, &l, &p, &Affine::IDENTITY, None)
            .map_err(CliError::input)?;
    }
    write_png(img.encode_png(), &a.output)
}

/// Numbers separated by spaces or commas.
fn numbers(s: &str, what: &str) -> Result<Vec<f64>, CliError> {
    s.split([' ', ','])
        .filter(|p| !p.is_empty())
        .map(|p| {
            p.parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| CliError::input(format!("invalid number '{p}' in {what} '{s}'")))
        })
        .collect()
}

/// The stroke options.
fn stroke_style(a: &Args) -> Result<Stroke, CliError> {
    let dash = match &a.dash {
        Some(d) => {
            StrokeDash::new(&numbers(d, "--dash")?, a.dash_offset).map_err(CliError::input)?
        }
        None => None,
    };
    let s = Stroke {
        width: a.stroke_width,
        line_cap: match a.line_cap {
            CapArg::Butt => LineCap::Butt,
            CapArg::Round => LineCap::Round,
            CapArg::Square => LineCap::Square,
        },
        line_join: match a.line_join {
            JoinArg::Miter => LineJoin::Miter,
            JoinArg::MiterClip => LineJoin::MiterClip,
            JoinArg::Round => LineJoin::Round,
            JoinArg::Bevel => LineJoin::Bevel,
        },
        miter_limit: a.miter_limit,
        dash,
    };
    // The numbers are checked here for a message naming the option.
    if !(s.width.is_finite() && s.width >= 0.0) {
        return Err(CliError::input(format!(
            "--stroke-width must be a finite number of at least 0, got {}",
            s.width
        )));
    }
    if !(s.miter_limit.is_finite() && s.miter_limit >= 1.0) {
        return Err(CliError::input(format!(
            "--miter-limit must be a finite number of at least 1, got {}",
            s.miter_limit
        )));
    }
    if !a.dash_offset.is_finite() {
        return Err(CliError::input("--dash-offset must be a finite number"));
    }
    Ok(s)
}

/// Parse `--gradient`.
fn gradient(spec: &str) -> Result<Shader<'static>, CliError> {
    let bad = |why: &str| CliError::input(format!("invalid --gradient '{spec}': {why}"));
    let parts: Vec<&str> = spec.split(':').collect();
    if parts.len() < 3 || parts.len() > 4 {
        return Err(bad("expected KIND:GEOMETRY:STOPS[:SPREAD]"));
    }
    let geometry = numbers(parts[1], "--gradient")?;
    let mut stops = Vec::new();
    for stop in parts[2].split(',').filter(|s| !s.is_empty()) {
        let (o, c) = stop
            .split_once('=')
            .ok_or_else(|| bad("a stop is OFFSET=COLOUR"))?;
        let o: f64 = o
            .trim()
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| bad("a stop offset is a number"))?;
        let c: Color = color(c.trim())?;
        stops.push(GradientStop::new(o, c));
    }
    let spread = match parts.get(3) {
        None | Some(&"pad") => SpreadMode::Pad,
        Some(&"reflect") => SpreadMode::Reflect,
        Some(&"repeat") => SpreadMode::Repeat,
        Some(_) => return Err(bad("the spread is pad, reflect or repeat")),
    };
    let g = Gradient::new(stops)
        .map_err(|e| bad(&e.to_string()))?
        .with_spread(spread);
    let p = |x: f64, y: f64| Point::new(x, y);
    let shader = match (parts[0], geometry.as_slice()) {
        ("linear", &[x1, y1, x2, y2]) => {
            LinearGradient::new(p(x1, y1), p(x2, y2), g, Affine::IDENTITY)
        }
        ("radial", &[cx, cy, r]) => {
            RadialGradient::new(p(cx, cy), 0.0, p(cx, cy), r, g, Affine::IDENTITY)
        }
        ("radial", &[cx, cy, r, fx, fy]) => {
            RadialGradient::new(p(fx, fy), 0.0, p(cx, cy), r, g, Affine::IDENTITY)
        }
        ("radial", &[cx, cy, r, fx, fy, fr]) => {
            RadialGradient::new(p(fx, fy), fr, p(cx, cy), r, g, Affine::IDENTITY)
        }
        ("linear", _) => return Err(bad("linear takes X1,Y1,X2,Y2")),
        ("radial", _) => return Err(bad("radial takes CX,CY,R[,FX,FY[,FR]]")),
        _ => return Err(bad("the kind is linear or radial")),
    };
    shader.map_err(|e| bad(&e.to_string()))
}
