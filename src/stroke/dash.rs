//! Dashing, by kurbo's dash iterator (arc lengths to 10⁻⁶), with a cap on the dashes made.

use super::{StrokeDash, StrokeError};
use crate::geom::Point;
use crate::path::{Path, PathBuilder, PathEl};

/// The longest dash array accepted.
pub const MAX_DASH_ARRAY: usize = 4096;

/// The longest segment dashed (the length of its control polygon, in the path's units), and
/// the farthest a subpath reaches from its start: arc lengths are found to 10⁻⁶ by halving
/// the curve's parameter, which takes more halvings than a 64-bit count holds past about
/// 10¹², and coordinates past this round by more than the 10⁻⁶ sought.
pub const MAX_DASHED_SEGMENT: f64 = 1e10;

/// The shortest period of a dash pattern, in device pixels: a finer pattern is an error. Its
/// exact coverage is a uniform grey, but it costs the square of its density: a 40 px wide
/// line dashed every 1/64 px takes a quarter of a second, every 0.002 px fourteen (every 1/16
/// px, 12 ms).
pub const MIN_DASH_PERIOD: f64 = 1.0 / 16.0;

/// The most dashes one stroke makes: a pattern that would make more (dashes of 10⁻⁹ along a
/// path 10⁶ long) is an error, not a gigabyte of outline.
pub const MAX_DASHES: usize = 1 << 18;

/// The dashes of `path` as open subpaths (a dash across a closed subpath's start is one
/// subpath).
pub(super) fn dash(path: &Path, d: &StrokeDash, scale: f64) -> Result<Path, StrokeError> {
    // At least this many dashes (chords are no longer than arcs): refused before dashing
    // rather than after a quarter of a million.
    let period: f64 = d.array.iter().sum();
    if period * scale < MIN_DASH_PERIOD {
        return Err(StrokeError::DashesTooFine);
    }
    let mut chords = 0.0;
    let (mut last, mut start) = (Point::ZERO, Point::ZERO);
    for el in path.elements() {
        let legs = match *el {
            PathEl::MoveTo(p) => {
                (last, start) = (p, p);
                continue;
            }
            PathEl::LineTo(p) => last.distance(p),
            PathEl::QuadTo(a, p) => last.distance(a) + a.distance(p),
            PathEl::CubicTo(a, b, p) => last.distance(a) + a.distance(b) + b.distance(p),
            PathEl::Close => last.distance(start),
        };
        if legs.is_nan() || legs > MAX_DASHED_SEGMENT {
            return Err(StrokeError::DashedSegmentTooLong);
        }
        let end = match *el {
            PathEl::LineTo(p) | PathEl::QuadTo(_, p) | PathEl::CubicTo(_, _, p) => p,
            _ => start,
        };
        chords += last.distance(end);
        last = end;
    }
    if chords / period * (d.array.len() / 2) as f64 > MAX_DASHES as f64 {
        return Err(StrokeError::TooManyDashes);
    }
    let mut b = PathBuilder::new();
    let mut dashes = 0usize;
    // Each subpath dashed on its own (the pattern restarts at each, as SVG says), moved so
    // that it starts at the origin: kurbo finds arc lengths to 10⁻⁶ in absolute terms, which
    // coordinates near 10³⁸ (whose rounding is 10²²) would never reach.
    let els = path.elements();
    let mut i = 0;
    while i < els.len() {
        let end = els[i + 1..]
            .iter()
            .position(|e| matches!(e, PathEl::MoveTo(_)))
            .map_or(els.len(), |k| i + 1 + k);
        let sub = &els[i..end];
        i = end;
        let origin = match sub[0] {
            PathEl::MoveTo(p) => p,
            _ => Point::ZERO,
        };
        let far = sub.iter().any(|e| {
            let pts: &[Point] = match e {
                PathEl::MoveTo(p) | PathEl::LineTo(p) => std::slice::from_ref(p),
                PathEl::QuadTo(a, p) => &[*a, *p],
                PathEl::CubicTo(a, c, p) => &[*a, *c, *p],
                PathEl::Close => &[],
            };
            pts.iter().any(|q| {
                let d = q.distance(origin);
                d.is_nan() || d > MAX_DASHED_SEGMENT
            })
        });
        if far {
            return Err(StrokeError::DashedSegmentTooLong);
        }
        let to = |p: Point| kurbo::Point::new(p.x - origin.x, p.y - origin.y);
        let from = |p: kurbo::Point| Point::new(p.x + origin.x, p.y + origin.y);
        let moved = sub.iter().map(|el| match *el {
            PathEl::MoveTo(p) => kurbo::PathEl::MoveTo(to(p)),
            PathEl::LineTo(p) => kurbo::PathEl::LineTo(to(p)),
            PathEl::QuadTo(a, p) => kurbo::PathEl::QuadTo(to(a), to(p)),
            PathEl::CubicTo(a, c, p) => kurbo::PathEl::CurveTo(to(a), to(c), to(p)),
            PathEl::Close => kurbo::PathEl::ClosePath,
        });
        for el in kurbo::dash(moved, d.offset, &d.array) {
            match el {
                kurbo::PathEl::MoveTo(p) => {
                    dashes += 1;
                    if dashes > MAX_DASHES {
                        return Err(StrokeError::TooManyDashes);
                    }
                    b.push(PathEl::MoveTo(from(p)))
                }
                kurbo::PathEl::LineTo(p) => b.push(PathEl::LineTo(from(p))),
                kurbo::PathEl::QuadTo(a, p) => b.push(PathEl::QuadTo(from(a), from(p))),
                kurbo::PathEl::CurveTo(a, c, p) => {
                    b.push(PathEl::CubicTo(from(a), from(c), from(p)))
                }
                kurbo::PathEl::ClosePath => b.push(PathEl::Close),
            };
        }
    }
    Ok(b.finish()?)
}
