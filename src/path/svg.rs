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
/// The ellipse arc of SVG path data from `from` to `to` (radii too small to reach `to` grown
/// until they do, as SVG says), or `None` where SVG draws a line or nothing: radii of zero,
/// ends that coincide.
pub(crate) fn svg_arc(
    from: Point,
    to: Point,
    (rx, ry): (f64, f64),
    x_axis_rotation: f64,
    (large_arc, sweep): (bool, bool),
) -> Option<kurbo::Arc> {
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
    (!ends_coincide(&svg))
        .then(|| kurbo::Arc::from_svg_arc(&svg))
        .flatten()
}

fn arc(
    b: &mut PathBuilder,
    from: Point,
    to: Point,
    (rx, ry): (f64, f64),
    x_axis_rotation: f64,
    (large_arc, sweep): (bool, bool),
) {
    let Some(a) = svg_arc(from, to, (rx, ry), x_axis_rotation, (large_arc, sweep)) else {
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
mod tests;
