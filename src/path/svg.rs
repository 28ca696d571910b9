//! SVG path data in and out, parsed by the svgtypes crate.

use super::{Path, PathBuilder, PathEl, PathError};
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

pub(super) fn parse(d: &str) -> Result<Path, PathError> {
    use svgtypes::SimplePathSegment as S;
    let mut b = PathBuilder::new();
    for seg in svgtypes::SimplifyingPathParser::from(d) {
        match seg.map_err(|e| PathError::Svg(convert_error(d, e)))? {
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
    b.finish()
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
