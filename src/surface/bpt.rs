//! The `.bpt` Bézier patch text format.

use super::{BezierPatch, SurfaceError};
use crate::geom::Point3;
use core::fmt;

/// A malformed `.bpt` file: the 1-based line and what is wrong there.
#[derive(Clone, Debug, PartialEq)]
pub struct BptError {
    /// 1-based line number (the line after the last when the file ends early).
    pub line: usize,
    /// What is wrong.
    pub message: String,
}

impl fmt::Display for BptError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "line {}: {}", self.line, self.message)
    }
}

impl std::error::Error for BptError {}

/// The most patches and control points accepted, so a hostile header cannot ask for gigabytes.
const MAX_PATCHES: usize = 100_000;
const MAX_DEGREE: usize = 32;

/// Parse `.bpt` text: a first line with the patch count; then, for each patch, a line `m n`
/// with its degrees, followed by `(m+1)(n+1)` lines `x y z`, row by row. Blank lines are
/// skipped.
pub fn parse_bpt(text: &str) -> Result<Vec<BezierPatch>, BptError> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, l)| (i + 1, l.trim()))
        .filter(|(_, l)| !l.is_empty());
    let last = text.lines().count() + 1;
    let mut next = |what: &str| {
        lines.next().ok_or_else(|| BptError {
            line: last,
            message: format!("file ends where {what} was expected"),
        })
    };
    let nums = |line: usize, s: &str, count: usize, what: &str| -> Result<Vec<f64>, BptError> {
        let v: Vec<f64> = s
            .split_whitespace()
            .map(|t| t.parse::<f64>())
            .collect::<Result<_, _>>()
            .map_err(|_| BptError {
                line,
                message: format!("expected {what}, found '{s}'"),
            })?;
        if v.len() != count || v.iter().any(|x| !x.is_finite()) {
            return Err(BptError {
                line,
                message: format!("expected {what}, found '{s}'"),
            });
        }
        Ok(v)
    };
    let (l, s) = next("the patch count")?;
    let count = nums(l, s, 1, "the patch count")?[0];
    if count < 1.0 || count.fract() != 0.0 || count > MAX_PATCHES as f64 {
        return Err(BptError {
            line: l,
            message: format!(
                "patch count must be a whole number from 1 to {MAX_PATCHES}, found '{s}'"
            ),
        });
    }
    let mut patches = Vec::with_capacity(count as usize);
    for _ in 0..count as usize {
        let (l, s) = next("the degrees 'm n'")?;
        let d = nums(l, s, 2, "the degrees 'm n'")?;
        let (m, n) = (d[0], d[1]);
        if m < 1.0
            || n < 1.0
            || m.fract() != 0.0
            || n.fract() != 0.0
            || m > MAX_DEGREE as f64
            || n > MAX_DEGREE as f64
        {
            return Err(BptError {
                line: l,
                message: format!(
                    "degrees must be whole numbers from 1 to {MAX_DEGREE}, found '{s}'"
                ),
            });
        }
        let (m, n) = (m as usize, n as usize);
        let mut pts = Vec::with_capacity((m + 1) * (n + 1));
        for _ in 0..(m + 1) * (n + 1) {
            let (l, s) = next("a control point 'x y z'")?;
            let v = nums(l, s, 3, "a control point 'x y z'")?;
            pts.push(Point3::new(v[0], v[1], v[2]));
        }
        patches.push(
            BezierPatch::new(m, n, pts).map_err(|e: SurfaceError| BptError {
                line: l,
                message: e.to_string(),
            })?,
        );
    }
    if let Some((l, s)) = lines.next() {
        return Err(BptError {
            line: l,
            message: format!("unexpected text after the last patch: '{s}'"),
        });
    }
    Ok(patches)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn errors_name_the_line() {
        let e = parse_bpt("1\n3 3\n0 0 0\n1 x 0\n").unwrap_err();
        assert_eq!(e.line, 4);
        let e = parse_bpt("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n").unwrap_err();
        assert_eq!(e.line, 6, "{e}");
        assert_eq!(parse_bpt("").unwrap_err().line, 1);
        assert_eq!(parse_bpt("2.5").unwrap_err().line, 1);
        assert_eq!(parse_bpt("1\n0 3\n").unwrap_err().line, 2);
        assert_eq!(
            parse_bpt("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 1\nextra\n")
                .unwrap_err()
                .line,
            7
        );
        assert!(parse_bpt("1\n1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 inf\n").is_err());
        let ok = parse_bpt("1\n1 2\n0 0 0\n1 0 0\n2 0 0\n0 1 0\n1 1 0\n2 1 1\n").unwrap();
        assert_eq!(ok[0].degrees(), (1, 2));
    }
}
