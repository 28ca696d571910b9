//! Clipping lines to the image, in f64, before anything becomes a cell index.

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
