//! SVG path data in and out, parsed by the svgtypes crate.

use super::{Path, PathBuilder, PathEl, PathError};
use crate::geom::Point;
use core::fmt;
use core::fmt::Write;

/// SVG path data that could not be parsed.
#[derive(Clone, Debug, PartialEq)]
pub struct SvgError {
    /// Byte offset in the input where the problem was found (the input's length when the data
    /// ended too early).
    pub position: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for SvgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid path data at byte {}: {}",
            self.position, self.message
        )
    }
}

impl std::error::Error for SvgError {}

/// Byte offset of the 1-based character position svgtypes reports.
fn byte_offset(d: &str, char_pos: usize) -> usize {
    d.char_indices()
        .nth(char_pos.saturating_sub(1))
        .map_or(d.len(), |(i, _)| i)
}

fn convert_error(d: &str, e: svgtypes::Error) -> SvgError {
    use svgtypes::Error as E;
    let (position, message) = match &e {
        E::UnexpectedEndOfStream => (d.len(), "unexpected end of data".to_string()),
        E::UnexpectedData(p) => (byte_offset(d, *p), "unexpected data".to_string()),
        E::InvalidChar(chars, p) => {
            let got = chars.first().map_or(String::from("?"), |c| {
                (*c as char).escape_default().to_string()
            });
            (byte_offset(d, *p), format!("unexpected character '{got}'"))
        }
        E::InvalidNumber(p) => (byte_offset(d, *p), "invalid number".to_string()),
        E::InvalidString(_, p) => (byte_offset(d, *p), "invalid text".to_string()),
        other => (0, other.to_string()),
    };
    SvgError { position, message }
}

/// Arcs become cubics within this fraction of their larger radius: 48 cubics for a whole
/// ellipse, whatever its size, and about 10⁻⁴ px from the true arc at most for radii up to 10⁶ px
/// whatever the transform (the path is parsed before any transform is known).
const ARC_RELATIVE_TOLERANCE: f64 = 1e-10;

/// SVG path data into absolute moves, lines, quadratics, cubics and closes, over svgtypes'
/// `PathParser`: relative coordinates made absolute, `H`/`V` made lines, `S`/`T` given their
/// reflected control points, a move implied after a close, repeated closes dropped. This is
/// what svgtypes' `SimplifyingPathParser` does, and the same elements for all but arcs; arcs
/// here take [`ARC_RELATIVE_TOLERANCE`] instead of its 0.1 path units (7/255 off in a pixel
/// for a circle of radius 100 px, 15/255 at 200 px), and long runs of closes or huge radii
/// cost nothing (it recursed once per repeated close, overflowing the stack at 10⁵ of them,
/// and buffered an arc's cubics taking each from the front: still running after 10 s for a
/// radius of 3.4 · 10³⁸).
pub(super) fn parse(d: &str) -> Result<Path, PathError> {
    use svgtypes::PathSegment as S;
    let mut b = PathBuilder::new();
    // The current point, the contour's start, and the control point a smooth cubic or
    // quadratic reflects (when the segment before was one of its kind).
    let (mut cur, mut start) = (Point::ZERO, Point::ZERO);
    let (mut cubic_ctrl, mut quad_ctrl): (Option<Point>, Option<Point>) = (None, None);
    let mut closed = false;
    for seg in svgtypes::PathParser::from(d) {
        let seg = seg.map_err(|e| PathError::Svg(convert_error(d, e)))?;
        let at = |abs: bool, x: f64, y: f64| {
            if abs {
                Point::new(x, y)
            } else {
                Point::new(cur.x + x, cur.y + y)
            }
        };
        if closed && !matches!(seg, S::MoveTo { .. } | S::ClosePath { .. }) {
            // Drawing on after a close starts a new contour where the last one started.
            b.move_to(start.x, start.y);
        }
        let (mut next_cubic, mut next_quad) = (None, None);
        match seg {
            S::MoveTo { abs, x, y } => {
                cur = at(abs, x, y);
                start = cur;
                b.move_to(cur.x, cur.y);
            }
            S::LineTo { abs, x, y } => {
                cur = at(abs, x, y);
                b.line_to(cur.x, cur.y);
            }
            S::HorizontalLineTo { abs, x } => {
                cur.x = if abs { x } else { cur.x + x };
                b.line_to(cur.x, cur.y);
            }
            S::VerticalLineTo { abs, y } => {
                cur.y = if abs { y } else { cur.y + y };
                b.line_to(cur.x, cur.y);
            }
            S::CurveTo {
                abs,
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => {
                let (c1, c2, p) = (at(abs, x1, y1), at(abs, x2, y2), at(abs, x, y));
                b.cubic_to(c1.x, c1.y, c2.x, c2.y, p.x, p.y);
                (cur, next_cubic) = (p, Some(c2));
            }
            S::SmoothCurveTo { abs, x2, y2, x, y } => {
                let c1 = cubic_ctrl.map_or(cur, |c| reflect(c, cur));
                let (c2, p) = (at(abs, x2, y2), at(abs, x, y));
                b.cubic_to(c1.x, c1.y, c2.x, c2.y, p.x, p.y);
                (cur, next_cubic) = (p, Some(c2));
            }
            S::Quadratic { abs, x1, y1, x, y } => {
                let (c, p) = (at(abs, x1, y1), at(abs, x, y));
                b.quad_to(c.x, c.y, p.x, p.y);
                (cur, next_quad) = (p, Some(c));
            }
            S::SmoothQuadratic { abs, x, y } => {
                let c = quad_ctrl.map_or(cur, |c| reflect(c, cur));
                let p = at(abs, x, y);
                b.quad_to(c.x, c.y, p.x, p.y);
                (cur, next_quad) = (p, Some(c));
            }
            S::EllipticalArc {
                abs,
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
            } => {
                let p = at(abs, x, y);
                arc(
                    &mut b,
                    cur,
                    p,
                    (rx, ry),
                    x_axis_rotation,
                    (large_arc, sweep),
                );
                cur = p;
            }
            S::ClosePath { .. } => {
                if !closed {
                    b.close();
                }
                cur = start;
            }
        }
        closed = matches!(seg, S::ClosePath { .. });
        (cubic_ctrl, quad_ctrl) = (next_cubic, next_quad);
    }
    b.finish()
}

/// Whether an arc's end points are apart by so little against its radii that kurbo's
/// centre parametrization has nothing to divide by (`(rx p.y)² + (ry p.x)²` underflows to zero,
/// `p` the half chord turned into the ellipse's frame, radii scaled up as kurbo does): SVG
/// omits an arc between the same two points, and at this precision these are the same.
fn ends_coincide(a: &kurbo::SvgArc) -> bool {
    let (sin, cos) = (a.x_rotation % core::f64::consts::TAU).sin_cos();
    let (hx, hy) = ((a.from.x - a.to.x) * 0.5, (a.from.y - a.to.y) * 0.5);
    let (px, py) = (cos * hx + sin * hy, -sin * hx + cos * hy);
    let (mut rx, mut ry) = (a.radii.x.abs(), a.radii.y.abs());
    let rf = px * px / (rx * rx) + py * py / (ry * ry);
    if rf > 1.0 {
        (rx, ry) = (rx * rf.sqrt(), ry * rf.sqrt());
    }
    let (rxpy, rypx) = (rx * py, ry * px);
    rxpy * rxpy + rypx * rypx == 0.0
}

/// `c` reflected through `p`.
fn reflect(c: Point, p: Point) -> Point {
    Point::new(2.0 * p.x - c.x, 2.0 * p.y - c.y)
}

/// An SVG elliptical arc from `from` to `to` as cubics (kurbo's centre parametrization, radii
/// scaled up when too small as SVG says), ending exactly at `to`; a line when it has no
/// ellipse (a radius of zero, or the same end points), as svgtypes draws it.
fn arc(
    b: &mut PathBuilder,
    from: Point,
    to: Point,
    (rx, ry): (f64, f64),
    x_axis_rotation: f64,
    (large_arc, sweep): (bool, bool),
) {
    let svg = kurbo::SvgArc {
        from: kurbo::Point::new(from.x, from.y),
        to: kurbo::Point::new(to.x, to.y),
        radii: kurbo::Vec2::new(rx, ry),
        x_rotation: x_axis_rotation.to_radians(),
        large_arc,
        sweep,
    };
    // Where the ends coincide kurbo would divide by zero (a debug assertion where those are
    // checked).
    let ellipse = (!ends_coincide(&svg)).then(|| kurbo::Arc::from_svg_arc(&svg));
    let Some(a) = ellipse.flatten() else {
        b.line_to(to.x, to.y);
        return;
    };
    let tolerance = a.radii.x.abs().max(a.radii.y.abs()) * ARC_RELATIVE_TOLERANCE;
    // Each cubic is added once the next one is known, so that the last can end at `to`
    // itself, not at the centre plus the radius turned.
    let mut last: Option<[kurbo::Point; 3]> = None;
    a.to_cubic_beziers(tolerance, |c1, c2, p| {
        if let Some([c1, c2, p]) = last.replace([c1, c2, p]) {
            b.cubic_to(c1.x, c1.y, c2.x, c2.y, p.x, p.y);
        }
    });
    match last {
        Some([c1, c2, _]) => b.cubic_to(c1.x, c1.y, c2.x, c2.y, to.x, to.y),
        // A sweep kurbo could not count (non-finite values): the builder refuses those where
        // they reach a point.
        None => b.line_to(to.x, to.y),
    };
}

pub(super) fn write(p: &Path) -> String {
    let mut s = String::new();
    for el in p.elements() {
        if !s.is_empty() {
            s.push(' ');
        }
        // `{}` on f64 prints the shortest text that parses back to the same value.
        let _ = match *el {
            PathEl::MoveTo(p) => write!(s, "M{} {}", p.x, p.y),
            PathEl::LineTo(p) => write!(s, "L{} {}", p.x, p.y),
            PathEl::QuadTo(a, p) => write!(s, "Q{} {} {} {}", a.x, a.y, p.x, p.y),
            PathEl::CubicTo(a, b, p) => {
                write!(s, "C{} {} {} {} {} {}", a.x, a.y, b.x, b.y, p.x, p.y)
            }
            PathEl::Close => write!(s, "Z"),
        };
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::Point;

    #[test]
    fn relative_and_implicit_commands() {
        let p = Path::from_svg("m10 10 l10 0 0 10 h-10 z").unwrap();
        let els = p.elements();
        assert_eq!(els[0], PathEl::MoveTo(Point::new(10.0, 10.0)));
        assert_eq!(els[2], PathEl::LineTo(Point::new(20.0, 20.0)));
        assert_eq!(els[3], PathEl::LineTo(Point::new(10.0, 20.0)));
    }

    #[test]
    fn arcs_become_cubics() {
        let p = Path::from_svg("M0 0 A10 10 0 0 1 20 0").unwrap();
        assert!(p
            .elements()
            .iter()
            .any(|e| matches!(e, PathEl::CubicTo(..))));
        let b = p.bounds().unwrap();
        assert!((b.y0 + 10.0).abs() < 0.2, "{b:?}");
    }

    /// svgtypes' own simplification into elements, as `parse` was before it did its own.
    fn by_svgtypes(d: &str) -> Path {
        use svgtypes::SimplePathSegment as S;
        let mut b = PathBuilder::new();
        for seg in svgtypes::SimplifyingPathParser::from(d) {
            match seg.unwrap() {
                S::MoveTo { x, y } => b.move_to(x, y),
                S::LineTo { x, y } => b.line_to(x, y),
                S::Quadratic { x1, y1, x, y } => b.quad_to(x1, y1, x, y),
                S::CurveTo {
                    x1,
                    y1,
                    x2,
                    y2,
                    x,
                    y,
                } => b.cubic_to(x1, y1, x2, y2, x, y),
                S::ClosePath => b.close(),
            };
        }
        b.finish().unwrap()
    }

    /// Random path data of every command but arcs, absolute and relative, with implicit
    /// repeats, closes in a row and drawing on after closes.
    fn random_path_data(seed: u64) -> String {
        let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut rnd = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let cmds = "MLHVCSQTZmlhvcsqtz";
        let args = [2, 2, 1, 1, 6, 4, 4, 2, 0, 2, 2, 1, 1, 6, 4, 4, 2, 0];
        let mut d = String::from("M 3 4");
        for _ in 0..1 + rnd() % 30 {
            let k = (rnd() % cmds.len() as u64) as usize;
            d.push(' ');
            d.push(cmds.as_bytes()[k] as char);
            // Sometimes the arguments twice: an implicit repeat.
            for _ in 0..1 + usize::from(rnd() % 4 == 0 && args[k] > 0) {
                for _ in 0..args[k] {
                    d.push_str(&format!(" {}", (rnd() % 4001) as f64 / 8.0 - 250.0));
                }
            }
        }
        d
    }

    #[test]
    fn every_command_but_arcs_gives_what_svgtypes_simplifying_parser_gives() {
        for seed in 0..3000 {
            let d = random_path_data(seed);
            assert_eq!(Path::from_svg(&d).unwrap(), by_svgtypes(&d), "{d}");
        }
    }

    #[test]
    fn arcs_lie_on_their_ellipse() {
        // Rotated ellipses, both flags, radii scaled up (the last: too small for its ends):
        // from, radii, rotation, flags, to.
        for (from, (rx, ry), rot, (large_arc, sweep), to) in [
            (
                (10.0, 20.0),
                (30.0, 12.0),
                25.0,
                (false, true),
                (50.0, -7.0),
            ),
            (
                (10.0, 20.0),
                (30.0, 12.0),
                25.0,
                (true, false),
                (50.0, -7.0),
            ),
            (
                (-5.0, 3.0),
                (400.0, 90.0),
                -60.0,
                (true, true),
                (295.0, 103.0),
            ),
            ((0.0, 0.0), (1.0, 1.0), 0.0, (false, true), (1000.0, 0.0)),
        ] {
            let flag = |f: bool| u8::from(f);
            let d = format!(
                "M{} {} A{rx} {ry} {rot} {} {} {} {}",
                from.0,
                from.1,
                flag(large_arc),
                flag(sweep),
                to.0,
                to.1
            );
            let p = Path::from_svg(&d).unwrap();
            let (from, to) = (Point::new(from.0, from.1), Point::new(to.0, to.1));
            let end = match p.elements().last() {
                Some(PathEl::CubicTo(_, _, e)) => *e,
                e => panic!("{d}: {e:?}"),
            };
            assert_eq!(end, to, "{d}: ends where the data says");
            // The arc's centre and radii from its own parametrization.
            let a = kurbo::Arc::from_svg_arc(&kurbo::SvgArc {
                from: kurbo::Point::new(from.x, from.y),
                to: kurbo::Point::new(to.x, to.y),
                radii: kurbo::Vec2::new(rx, ry),
                x_rotation: f64::to_radians(rot),
                large_arc,
                sweep,
            })
            .unwrap();
            let (sin, cos) = a.x_rotation.sin_cos();
            // Implicit equation of the ellipse at a point: 1 on it.
            let on = |q: Point| {
                let (dx, dy) = (q.x - a.center.x, q.y - a.center.y);
                let (u, v) = (dx * cos + dy * sin, -dx * sin + dy * cos);
                ((u / a.radii.x).powi(2) + (v / a.radii.y).powi(2)).sqrt()
            };
            let mut cur = from;
            let mut worst = 0.0f64;
            for e in &p.elements()[1..] {
                let PathEl::CubicTo(c1, c2, e) = *e else {
                    panic!("{d}: {e:?}")
                };
                let c = crate::curve::CubicBez::new(cur, c1, c2, e);
                for k in 0..=32 {
                    worst = worst.max((on(c.eval(k as f64 / 32.0)) - 1.0).abs());
                }
                cur = e;
            }
            // Relative to the radii: 10⁻¹⁰ asked, a little more for the radial measure.
            assert!(worst < 1e-9, "{d}: {worst:e}");
            assert!(p.elements().len() <= 49, "{d}: {}", p.elements().len());
        }
    }

    #[test]
    fn a_relative_arc_is_the_absolute_one() {
        assert_eq!(
            Path::from_svg("M-5 3 a 400 90 -60 1 1 300 100").unwrap(),
            Path::from_svg("M-5 3 A 400 90 -60 1 1 295 103").unwrap()
        );
    }

    #[test]
    fn closes_in_a_row_and_huge_radii_regression() {
        // svgtypes recursed once per repeated close: 10⁵ of them overflowed the stack (an
        // abort); and buffered an arc's cubics, taking each from the front (past 10 s for a
        // radius of 3.4 · 10³⁸, which kurbo cut into millions of cubics at 0.1 units).
        let many = format!("M 0 0 L 5 5 L 0 5 {}", "Z ".repeat(1_000_000));
        assert_eq!(Path::from_svg(&many).unwrap().elements().len(), 4);
        let huge = Path::from_svg("M 0 0 a 3.4e38 1 0 0 0 0 1").unwrap();
        assert!(huge.elements().len() <= 49, "{}", huge.elements().len());
        assert!(
            matches!(huge.elements().last(), Some(PathEl::CubicTo(_, _, e)) if *e == Point::new(0.0, 1.0)),
            "{:?}",
            huge.elements().last()
        );
    }

    #[test]
    fn arcs_between_points_a_subnormal_apart_are_omitted_regression() {
        // kurbo asserts (where debug assertions are on) that the half chord does not vanish
        // against the radii: these ends differ by 10⁻³⁰⁰, and so its square underflows.
        for d in [
            "M 0 1e-300 A 5 3 0 1 1 0 0",
            "M 3 4 a 97 133 -11 0 1 1e-300 1e-300",
        ] {
            let p = Path::from_svg(d).unwrap();
            assert!(
                matches!(p.elements()[1], PathEl::LineTo(_)),
                "{d}: {:?}",
                p.elements()
            );
        }
    }

    #[test]
    fn round_trips() {
        let p = Path::from_svg("M1.5 2 Q3 4 5 6 C7 8 9 10 11.25 -12 Z").unwrap();
        assert_eq!(Path::from_svg(&p.to_svg()).unwrap(), p);
    }

    #[test]
    fn errors_name_the_byte_position() {
        let e = Path::from_svg("M 10 10 L 20 x").unwrap_err();
        let PathError::Svg(e) = e else {
            panic!("{e:?}")
        };
        assert_eq!(e.position, 13, "{e}");
        let e = Path::from_svg("M 10 10 L 20").unwrap_err();
        assert!(matches!(e, PathError::Svg(_)), "{e:?}");
        // Non-ASCII before the error: the position is in bytes, not characters.
        let e = Path::from_svg("M 1 1 L 2 é").unwrap_err();
        let PathError::Svg(e) = e else { panic!() };
        assert_eq!(e.position, 10, "{e}");
    }
}
