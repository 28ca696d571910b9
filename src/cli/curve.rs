//! `casteljau curve`: plot a Bézier curve or a spline with its control polygon and points, and
//! print the continuity of each joint.

use super::common::{canvas, size, write_png, CliError, CliResult};
use casteljau::curve::{Bezier, CatmullRom, CubicBez, EndCondition, HermiteSpline, PiecewiseCubic};
use casteljau::flatten::flatten_cubic;
use casteljau::geom::{Point, Vec2};
use casteljau::image::draw::polygon_path;
use casteljau::image::{Color, Pixmap};

#[derive(clap::Args)]
pub struct Args {
    /// The curve or spline.
    #[arg(long, value_enum)]
    kind: Kind,
    /// Points "x,y x,y ...", pixels, y down: control points for bezier, interpolated points
    /// for the splines.
    #[arg(long, allow_hyphen_values = true)]
    points: String,
    /// Tangents "x,y ...": one per point for hermite; for the Catmull-Rom kinds, two (first and
    /// last point) replace the default duplicated end points.
    #[arg(long, allow_hyphen_values = true)]
    tangents: Option<String>,
    /// Kochanek-Bartels tension, continuity, bias: "t,c,b".
    #[arg(long, default_value = "0,0,0", allow_hyphen_values = true)]
    tcb: String,
    /// Image size WxH. Default: the points' extent plus a margin.
    #[arg(long)]
    size: Option<String>,
    /// Output PNG.
    #[arg(short, long)]
    output: String,
}

/// `--kind`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum Kind {
    /// A Bézier curve of any degree through its control points.
    Bezier,
    /// A cubic Hermite spline through the points, with one tangent a point.
    Hermite,
    /// Uniform Catmull-Rom.
    CatmullRom,
    /// Centripetal Catmull-Rom (α = ½).
    Centripetal,
    /// Chordal Catmull-Rom (α = 1).
    Chordal,
    /// Kochanek-Bartels, with --tcb.
    KochanekBartels,
}

impl std::fmt::Display for Kind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        use clap::ValueEnum;
        f.write_str(
            self.to_possible_value()
                .expect("no skipped kind")
                .get_name(),
        )
    }
}

fn parse_points(s: &str, what: &str) -> Result<Vec<Point>, CliError> {
    s.split_whitespace()
        .map(|p| {
            let bad = || CliError::input(format!("malformed {what} '{p}': expected x,y"));
            let (x, y) = p.split_once(',').ok_or_else(bad)?;
            let (x, y) = (
                x.parse::<f64>().map_err(|_| bad())?,
                y.parse::<f64>().map_err(|_| bad())?,
            );
            if !(x.is_finite() && y.is_finite()) {
                return Err(bad());
            }
            Ok(Point::new(x, y))
        })
        .collect()
}

pub fn run(a: Args) -> CliResult {
    let pts = parse_points(&a.points, "point")?;
    let tangents: Vec<Vec2> = match &a.tangents {
        Some(t) => parse_points(t, "tangent")?
            .into_iter()
            .map(|p| p.to_vec2())
            .collect(),
        None => Vec::new(),
    };
    let input = |e: casteljau::curve::CurveError| CliError::input(format!("{}: {e}", a.kind));
    let ends = |n: usize| -> Result<EndCondition<Vec2>, CliError> {
        match tangents.len() {
            0 => Ok(EndCondition::Duplicate),
            2 => Ok(EndCondition::Tangents(tangents[0], tangents[1])),
            k => Err(CliError::input(format!(
                "--tangents for {} takes 2 (first and last point), got {k} for {n} points",
                a.kind
            ))),
        }
    };
    // The plotted curve as cubic segments (Bézier of any degree is plotted from its points).
    let (spline, bezier): (Option<PiecewiseCubic<Point>>, Option<Bezier<Point>>) = match a.kind {
        Kind::Bezier => (None, Some(Bezier::new(pts.clone()).map_err(input)?)),
        Kind::Hermite => {
            let s = HermiteSpline::new(&pts, &tangents).map_err(input)?;
            (Some(s.to_bezier()), None)
        }
        Kind::CatmullRom => (
            Some(
                CatmullRom::uniform()
                    .with_ends(ends(pts.len())?)
                    .build(&pts)
                    .map_err(input)?,
            ),
            None,
        ),
        Kind::Centripetal => (
            Some(
                CatmullRom::centripetal()
                    .with_ends(ends(pts.len())?)
                    .build(&pts)
                    .map_err(input)?,
            ),
            None,
        ),
        Kind::Chordal => (
            Some(
                CatmullRom::chordal()
                    .with_ends(ends(pts.len())?)
                    .build(&pts)
                    .map_err(input)?,
            ),
            None,
        ),
        Kind::KochanekBartels => {
            let v: Vec<f64> = a
                .tcb
                .split(',')
                .map(|x| x.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| {
                    CliError::input(format!("malformed --tcb '{}': expected t,c,b", a.tcb))
                })?;
            let [t, c, b] = v[..] else {
                return Err(CliError::input(format!(
                    "--tcb needs 3 numbers, got '{}'",
                    a.tcb
                )));
            };
            (
                Some(
                    CatmullRom::kochanek_bartels(t, c, b)
                        .with_ends(ends(pts.len())?)
                        .build(&pts)
                        .map_err(input)?,
                ),
                None,
            )
        }
    };
    let mut all: Vec<Point> = pts.clone();
    if let Some(s) = &spline {
        all.extend(s.segments.iter().flatten());
    }
    let (w, h) = match &a.size {
        Some(s) => size(s)?,
        None => {
            let r = casteljau::geom::Rect::from_points(all.iter().copied())
                .ok_or_else(|| CliError::input("no points"))?;
            let (w, h) = ((r.x1.max(0.0) + 20.0).ceil(), (r.y1.max(0.0) + 20.0).ceil());
            if w > 16384.0 || h > 16384.0 {
                return Err(CliError::input(format!(
                    "the points reach {w}x{h}: give --size"
                )));
            }
            (w as u32, h as u32)
        }
    };
    let mut img = canvas(w, h, Color::WHITE)?;
    if let Some(b) = &bezier {
        draw_bezier(&mut img, b)?;
    }
    if let Some(s) = &spline {
        draw_spline(&mut img, s, &pts, a.kind)?;
    }
    write_png(img.encode_png(), &a.output)
}

/// The plot's palette: the curve, the control polygon, control points and interpolated points.
const CURVE: Color = Color::rgba(20, 20, 20, 255);
const POLYGON: Color = Color::rgba(150, 150, 150, 255);
const CONTROL: Color = Color::rgba(220, 40, 40, 255);
const KNOT: Color = Color::rgba(30, 80, 220, 255);

/// A Bézier curve with its convex hull, control polygon and points.
fn draw_bezier(img: &mut Pixmap, b: &Bezier<Point>) -> CliResult {
    let err = CliError::drawing;
    if let Some(hull) = polygon_path(&b.convex_hull()) {
        img.fill_simple(&hull, Color::rgba(120, 170, 255, 70))
            .map_err(err)?;
    }
    img.stroke_polyline(b.points(), 1.0, POLYGON).map_err(err)?;
    let line: Vec<Point> = (0..=512)
        .map(|i| b.eval(i as f64 / 512.0).unwrap_or(Point::ZERO))
        .collect();
    img.stroke_polyline(&line, 2.5, CURVE).map_err(err)?;
    for p in b.points() {
        img.dot(*p, 3.5, CONTROL).map_err(err)?;
    }
    out!(
        "Bézier curve of degree {}: one segment, no joints",
        b.degree()
    );
    Ok(())
}

/// A spline's segments with their control polygons and points, and its joints' continuity.
fn draw_spline(
    img: &mut Pixmap,
    s: &PiecewiseCubic<Point>,
    pts: &[Point],
    kind: Kind,
) -> CliResult {
    let err = CliError::drawing;
    for seg in &s.segments {
        img.stroke_polyline(seg, 1.0, POLYGON).map_err(err)?;
    }
    for seg in &s.segments {
        let c = CubicBez::new(seg[0], seg[1], seg[2], seg[3]);
        let mut line = vec![c.p0];
        flatten_cubic(&c, 0.05, |p| line.push(p));
        img.stroke_polyline(&line, 2.5, CURVE).map_err(err)?;
    }
    for seg in &s.segments {
        img.dot(seg[1], 3.0, CONTROL).map_err(err)?;
        img.dot(seg[2], 3.0, CONTROL).map_err(err)?;
    }
    for p in pts {
        img.dot(*p, 4.0, KNOT).map_err(err)?;
    }
    let cont = s.continuity(1e-9);
    out!("{} spline: {} segment(s)", kind, s.segments.len());
    for (i, c) in cont.iter().enumerate() {
        let p = pts.get(i + 1).copied().unwrap_or(Point::ZERO);
        out!("joint {} at ({}, {}): {c}", i + 1, p.x, p.y);
    }
    Ok(())
}
