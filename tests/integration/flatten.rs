//! The flatness bound, checked by dense sampling over random and degenerate curves.

use casteljau::curve::{CubicBez, QuadBez};
use casteljau::flatten::{distance_to_polyline, flatten_cubic, flatten_quad, uniform};
use casteljau::geom::Point;
use proptest::prelude::*;

const SAMPLES: usize = 3000;

/// Curve → polyline: every sampled curve point within `tol`. Polyline → curve: every vertex
/// and segment midpoint within `tol` of the densely sampled curve (itself a polyline that is
/// far closer to the curve than `tol`).
fn check(eval: impl Fn(f64) -> Point, poly: &[Point], tol: f64, scale: f64) -> Result<(), String> {
    let eps = 1e-9 * scale.max(1.0);
    let dense: Vec<Point> = (0..=SAMPLES)
        .map(|i| eval(i as f64 / SAMPLES as f64))
        .collect();
    let mut near = 0;
    for (i, p) in dense.iter().enumerate() {
        let d = windowed_distance(*p, poly, &mut near, 8, tol + eps);
        if d > tol + eps {
            return Err(format!(
                "curve at t = {} is {d} from the polyline (tol {tol})",
                i as f64 / SAMPLES as f64
            ));
        }
    }
    // The dense polyline deviates from the curve by far less than the slack allowed here.
    let slack = tol * 0.02 + eps;
    let window = 8 + 4 * SAMPLES / poly.len().max(1);
    let mut near = 0;
    for w in poly.windows(2) {
        for q in [w[0], w[0].midpoint(w[1])] {
            let d = windowed_distance(q, &dense, &mut near, window, tol + slack);
            if d > tol + slack {
                return Err(format!(
                    "polyline point {q:?} is {d} from the curve (tol {tol})"
                ));
            }
        }
    }
    Ok(())
}

/// Distance from `p` to the polyline `pts`. Queries advance along both, so the nearest
/// segment is usually near the last one: a window around it is tried first (its minimum is an
/// upper bound on the true distance), and the whole polyline is scanned only when the window
/// is not within `good`.
fn windowed_distance(p: Point, pts: &[Point], near: &mut usize, window: usize, good: f64) -> f64 {
    let lo = near.saturating_sub(window / 4 + 1);
    let hi = (*near + window).min(pts.len());
    let (mut d, mut at) = (f64::INFINITY, *near);
    for k in lo..hi {
        let dk = distance_to_polyline(p, &pts[k..(k + 2).min(pts.len())]);
        if dk < d {
            (d, at) = (dk, k);
        }
    }
    if d <= good {
        *near = at;
        d
    } else {
        distance_to_polyline(p, pts)
    }
}

fn quad_poly(q: &QuadBez, tol: f64) -> Vec<Point> {
    let mut v = vec![q.p0];
    flatten_quad(q, tol, |p| v.push(p));
    v
}

fn cubic_poly(c: &CubicBez, tol: f64) -> Vec<Point> {
    let mut v = vec![c.p0];
    flatten_cubic(c, tol, |p| v.push(p));
    v
}

/// The same curves through the glyph path's flattener (closed-form counts, uniform steps).
fn quad_poly_uniform(q: &QuadBez, tol: f64) -> Vec<Point> {
    let mut v = vec![q.p0];
    uniform::quad(q.p0, q.p1, q.p2, tol, |p| v.push(p));
    v
}

fn cubic_poly_uniform(c: &CubicBez, tol: f64) -> Vec<Point> {
    let mut v = vec![c.p0];
    uniform::cubic(c.p0, c.p1, c.p2, c.p3, tol, |p| v.push(p));
    v
}

fn p(range: f64) -> impl Strategy<Value = Point> {
    (-range..range, -range..range).prop_map(|(x, y)| Point::new(x, y))
}

fn tol() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.25), Just(0.05), Just(0.01), 0.001..1.0f64]
}

proptest! {
    #![proptest_config(crate::proptest_config(1500, "proptest-regressions/integration/flatten.txt"))]

    #[test]
    fn quadratics_stay_within_tolerance(a in p(200.0), b in p(200.0), c in p(200.0), tol in tol()) {
        let q = QuadBez::new(a, b, c);
        for poly in [quad_poly(&q, tol), quad_poly_uniform(&q, tol)] {
            if let Err(e) = check(|t| q.eval(t), &poly, tol, 200.0) {
                return Err(TestCaseError::fail(e));
            }
        }
    }

    #[test]
    fn cubics_stay_within_tolerance(a in p(200.0), b in p(200.0), c in p(200.0), d in p(200.0), tol in tol()) {
        let cb = CubicBez::new(a, b, c, d);
        for poly in [cubic_poly(&cb, tol), cubic_poly_uniform(&cb, tol)] {
            if let Err(e) = check(|t| cb.eval(t), &poly, tol, 200.0) {
                return Err(TestCaseError::fail(e));
            }
        }
    }

    #[test]
    fn collinear_and_coincident_controls(x in prop::collection::vec(-50.0..50.0f64, 4), k in 0usize..4, tol in tol()) {
        // All control points on one line, in any order (overshoot), some coincident.
        let dir = Point::new(0.6, 0.8);
        let mut pts: Vec<Point> = x.iter().map(|t| Point::new(dir.x * t, dir.y * t)).collect();
        if k > 0 {
            pts[k] = pts[k - 1];
        }
        let cb = CubicBez::new(pts[0], pts[1], pts[2], pts[3]);
        for poly in [cubic_poly(&cb, tol), cubic_poly_uniform(&cb, tol)] {
            if let Err(e) = check(|t| cb.eval(t), &poly, tol, 50.0) {
                return Err(TestCaseError::fail(e));
            }
        }
        let q = QuadBez::new(pts[0], pts[1], pts[3]);
        for poly in [quad_poly(&q, tol), quad_poly_uniform(&q, tol)] {
            if let Err(e) = check(|t| q.eval(t), &poly, tol, 50.0) {
                return Err(TestCaseError::fail(e));
            }
        }
    }

    #[test]
    fn tiny_and_huge_curves(a in p(1.0), b in p(1.0), c in p(1.0), d in p(1.0), s in prop_oneof![Just(1e-6), Just(1e-3), Just(1e4), Just(1e6)]) {
        let sc = |q: Point| Point::new(q.x * s, q.y * s);
        let cb = CubicBez::new(sc(a), sc(b), sc(c), sc(d));
        let tol = 0.25;
        for poly in [cubic_poly(&cb, tol), cubic_poly_uniform(&cb, tol)] {
            if let Err(e) = check(|t| cb.eval(t), &poly, tol, s) {
                return Err(TestCaseError::fail(e));
            }
        }
    }
}

#[test]
fn named_degenerate_curves() {
    let cases = [
        // Cusp: the tangent reverses at t = 0.5.
        CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(100.0, 100.0),
            Point::new(0.0, 100.0),
            Point::new(100.0, 0.0),
        ),
        // Loop.
        CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(200.0, 100.0),
            Point::new(-100.0, 100.0),
            Point::new(100.0, 0.0),
        ),
        // Inflection.
        CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(50.0, 100.0),
            Point::new(50.0, -100.0),
            Point::new(100.0, 0.0),
        ),
        // Collinear with overshoot, as (0,0),(20,0),(10,0) for a quadratic.
        CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(20.0, 0.0),
            Point::new(20.0, 0.0),
            Point::new(10.0, 0.0),
        ),
        // Closed: start = end.
        CubicBez::new(
            Point::new(0.0, 0.0),
            Point::new(50.0, 80.0),
            Point::new(-50.0, 80.0),
            Point::new(0.0, 0.0),
        ),
        // All points equal.
        CubicBez::new(
            Point::new(3.0, 3.0),
            Point::new(3.0, 3.0),
            Point::new(3.0, 3.0),
            Point::new(3.0, 3.0),
        ),
    ];
    for c in cases {
        for tol in [0.25, 0.05, 0.01] {
            check(|t| c.eval(t), &cubic_poly(&c, tol), tol, 200.0)
                .unwrap_or_else(|e| panic!("{c:?}: {e}"));
        }
    }
    let q = QuadBez::new(
        Point::new(0.0, 0.0),
        Point::new(20.0, 0.0),
        Point::new(10.0, 0.0),
    );
    check(|t| q.eval(t), &quad_poly(&q, 0.05), 0.05, 20.0).unwrap();
}

#[test]
fn cubics_of_uneven_speed_take_fewer_chords_within_tolerance() {
    // The paths bench's random cubics: `cubic_fewer` makes 23,072 chords of them where
    // `uniform::cubic` makes 32,444 (0.71×), each within the tolerance.
    let (mut n_fewer, mut n_uniform) = (0, 0);
    for (i, [p0, p1, p2, p3]) in crate::fixtures::random_cubics(256.0)
        .into_iter()
        .enumerate()
    {
        let mut v = vec![p0];
        uniform::cubic_fewer(p0, p1, p2, p3, 0.005, |p| v.push(p));
        assert_eq!(*v.last().unwrap(), p3);
        n_fewer += v.len() - 1;
        uniform::cubic(p0, p1, p2, p3, 0.005, |_| n_uniform += 1);
        if i < 12 {
            let c = CubicBez::new(p0, p1, p2, p3);
            check(|t| c.eval(t), &v, 0.005, 256.0).unwrap();
        }
    }
    assert!(
        (n_fewer as f64) < 0.75 * n_uniform as f64,
        "{n_fewer} against {n_uniform}"
    );
}
