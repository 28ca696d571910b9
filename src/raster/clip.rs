//! Clipping lines to the image, in f64, before anything becomes a cell index.

use super::dense::grid::clamp_point;
use crate::geom::Point;

/// Clip the line `p0 → p1` to the image `[0, w] × [0, h]` for filling: parts above or below are
/// dropped (they change no coverage inside), parts right of `x = w` are dropped (they only
/// change cells past the last column), and parts left of `x = 0` are projected onto `x = 0`
/// (they still change the winding of every pixel to their right). `emit` receives the pieces in
/// order along the line.
pub(super) fn clip_line(p0: Point, p1: Point, w: f64, h: f64, mut emit: impl FnMut(Point, Point)) {
    if !(p0.is_finite() && p1.is_finite()) || p0.y == p1.y {
        return;
    }
    if (p0.y <= 0.0 && p1.y <= 0.0) || (p0.y >= h && p1.y >= h) {
        return;
    }
    if p0.x >= w && p1.x >= w {
        return;
    }
    // Clamp the ends into 0 ≤ y ≤ h and find x there on the line (slope form, so that a
    // vertical line keeps its exact x whatever the size of its y coordinates).
    let d = p1 - p0;
    let x_at = |y: f64| -> f64 {
        if y == p0.y {
            return p0.x;
        }
        if y == p1.y {
            return p1.x;
        }
        let slope = d.x / d.y;
        let x = if slope.is_finite() {
            p0.x + (y - p0.y) * slope
        } else {
            p0.x + d.x * ((y - p0.y) / d.y)
        };
        x.clamp(p0.x.min(p1.x), p0.x.max(p1.x))
    };
    let (ya, yb) = (p0.y.clamp(0.0, h), p1.y.clamp(0.0, h));
    if ya == yb {
        return;
    }
    let a = Point::new(x_at(ya), ya);
    let b = Point::new(x_at(yb), yb);
    if a.x <= 0.0 && b.x <= 0.0 {
        emit(Point::new(0.0, a.y), Point::new(0.0, b.y));
        return;
    }
    if a.x >= 0.0 && b.x >= 0.0 && a.x <= w && b.x <= w {
        emit(a, b);
        return;
    }
    // Split where the piece crosses x = 0 and x = w; y there from the inverse slope.
    let e = b - a;
    let y_at = |x: f64| -> f64 {
        let inv = e.y / e.x;
        let y = if inv.is_finite() {
            a.y + (x - a.x) * inv
        } else {
            a.y + e.y * ((x - a.x) / e.x)
        };
        y.clamp(a.y.min(b.y), a.y.max(b.y))
    };
    let mut cuts = [a, b, b, b];
    let mut n = 1;
    for xc in [0.0, w] {
        if (a.x < xc && b.x > xc) || (a.x > xc && b.x < xc) {
            cuts[n] = Point::new(xc, y_at(xc));
            n += 1;
        }
    }
    cuts[n] = b;
    // Order the cuts along the piece (by y, which is monotone along it).
    let up = b.y < a.y;
    cuts[1..n].sort_by(|p, q| {
        if up {
            q.y.total_cmp(&p.y)
        } else {
            p.y.total_cmp(&q.y)
        }
    });
    for k in 0..n {
        let (q0, q1) = (cuts[k], cuts[k + 1]);
        if q0.y == q1.y {
            continue;
        }
        let xm = 0.5 * (q0.x + q1.x);
        if xm < 0.0 {
            emit(Point::new(0.0, q0.y), Point::new(0.0, q1.y));
        } else if xm <= w {
            emit(
                Point::new(q0.x.clamp(0.0, w), q0.y),
                Point::new(q1.x.clamp(0.0, w), q1.y),
            );
        }
    }
}

/// Cut the line `a → b` where it crosses the lines `x = 0`, `x = w`, `y = 0` and `y = h`, and
/// project each piece onto `[0, w] × [0, h]` (in `f32`): a piece left of the image becomes
/// vertical on `x = 0` (it still changes the winding of every pixel to its right), one right of
/// it vertical on `x = w` (past the last column), one above or below horizontal on the border
/// (no area). Coverage inside the image is unchanged, and the pieces join end to end, so chains
/// through the image stay chains. Lines with a non-finite end give nothing.
///
/// The cuts are found so that each piece stays on its side of the border whatever the size of
/// the coordinates: first where the line enters and leaves the band `0 ≤ y ≤ h` (those points'
/// y exact, their x from the nearer end), then, inside the band, where it crosses `x = 0` and
/// `x = w` (those points' x exact, y from the nearer end), in the order the line meets them.
/// Each cut lies on its border line exactly, so a line whose ends are 10³⁰ px away cannot
/// send a piece through the image by rounding.
pub(super) fn project_pieces(
    a: Point,
    b: Point,
    w: f64,
    h: f64,
    mut piece: impl FnMut((f32, f32), (f32, f32)),
) {
    if !(a.is_finite() && b.is_finite()) {
        return;
    }
    let (wf, hf) = (w as f32, h as f32);
    let (ya, yb) = (a.y.clamp(0.0, h), b.y.clamp(0.0, h));
    if ya == yb {
        // Wholly above or below the band, or level: one piece along the border or level.
        piece(clamp_point(a, wf, hf), clamp_point(b, wf, hf));
        return;
    }
    // Where the line is inside the band.
    let x_at = |y: f64| Point::new(other_at((a.y, a.x), (b.y, b.x), y), y);
    let (p, q) = (x_at(ya), x_at(yb));
    let mut pts = [Point::ZERO; 6];
    pts[0] = a;
    pts[1] = p;
    let mut n = 2;
    let edges = if p.x <= q.x { [0.0, w] } else { [w, 0.0] };
    for e in edges {
        if (p.x < e && e < q.x) || (q.x < e && e < p.x) {
            let y = other_at((p.x, p.y), (q.x, q.y), e);
            // Monotone along the line, as the line is.
            let prev = pts[n - 1].y;
            let y = if q.y >= prev {
                y.clamp(prev, q.y)
            } else {
                y.clamp(q.y, prev)
            };
            pts[n] = Point::new(e, y);
            n += 1;
        }
    }
    pts[n] = q;
    pts[n + 1] = b;
    let mut from = clamp_point(pts[0], wf, hf);
    for &pt in &pts[1..n + 2] {
        let to = clamp_point(pt, wf, hf);
        piece(from, to);
        from = to;
    }
}

/// On the line through `u` and `v`, given as `(c, o)` pairs, the `o` where `c` has the value
/// `at` (between theirs), interpolated from the nearer of the two and kept within their `o`
/// range; halved terms keep every step finite for finite input.
fn other_at(u: (f64, f64), v: (f64, f64), at: f64) -> f64 {
    if at == u.0 {
        return u.1;
    }
    if at == v.0 {
        return v.1;
    }
    let (near, far) = if (at - u.0).abs() <= (at - v.0).abs() {
        (u, v)
    } else {
        (v, u)
    };
    let t = (at * 0.5 - near.0 * 0.5) / (far.0 * 0.5 - near.0 * 0.5);
    let o = near.1 + (far.1 * 0.5 - near.1 * 0.5) * t * 2.0;
    o.clamp(u.1.min(v.1), u.1.max(v.1))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn clip(p0: (f64, f64), p1: (f64, f64)) -> Vec<(Point, Point)> {
        let mut v = Vec::new();
        clip_line(
            Point::new(p0.0, p0.1),
            Point::new(p1.0, p1.1),
            10.0,
            10.0,
            |a, b| v.push((a, b)),
        );
        v
    }

    #[test]
    fn left_parts_project_onto_the_edge() {
        let v = clip((-10.0, 0.0), (10.0, 10.0));
        assert_eq!(v.len(), 2);
        assert_eq!(v[0], (Point::new(0.0, 0.0), Point::new(0.0, 5.0)));
        assert_eq!(v[1].1, Point::new(10.0, 10.0));
    }

    #[test]
    fn outside_and_degenerate_lines_vanish() {
        assert!(clip((0.0, -5.0), (10.0, -1.0)).is_empty());
        assert!(clip((11.0, 0.0), (20.0, 10.0)).is_empty());
        assert!(clip((0.0, 3.0), (10.0, 3.0)).is_empty());
        assert!(clip((f64::NAN, 0.0), (1.0, 1.0)).is_empty());
    }

    #[test]
    fn huge_coordinates_clip_to_the_image() {
        // Far left: projected onto x = 0 over the whole height.
        assert_eq!(
            clip((-1e30, -1e30), (-1e30, 1e30)),
            vec![(Point::new(0.0, 0.0), Point::new(0.0, 10.0))]
        );
        assert_eq!(
            clip((5.0, 1e30), (5.0, -1e30)),
            vec![(Point::new(5.0, 10.0), Point::new(5.0, 0.0))]
        );
        // Far right: dropped.
        assert!(clip((1e30, -1e30), (1e30, 1e30)).is_empty());
        for (a, b) in clip((-1e9, -3e9), (1e9, 3e9)) {
            assert!((0.0..=10.0).contains(&a.x) && (0.0..=10.0).contains(&b.y));
        }
    }
}
