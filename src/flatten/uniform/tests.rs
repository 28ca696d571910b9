use super::*;
use crate::curve::{CubicBez, QuadBez};
use crate::flatten::distance_to_polyline;

fn check(pts: &[Point], eval: impl Fn(f64) -> Point, tol: f64) {
    for i in 0..=2000 {
        let p = eval(i as f64 / 2000.0);
        let d = distance_to_polyline(p, pts);
        assert!(d <= tol * (1.0 + 1e-9), "distance {d} > {tol}");
    }
}

#[test]
fn quad_stays_within_tolerance() {
    let q = QuadBez::new(
        Point::new(0.0, 0.0),
        Point::new(50.0, 90.0),
        Point::new(100.0, 0.0),
    );
    for tol in [0.5, 0.05, 0.005] {
        let mut pts = vec![q.p0];
        quad(q.p0, q.p1, q.p2, tol, |p| pts.push(p));
        assert_eq!(*pts.last().unwrap(), q.p2);
        check(&pts, |t| q.eval(t), tol);
    }
}

#[test]
fn cubic_with_a_loop_stays_within_tolerance() {
    let c = CubicBez::new(
        Point::new(0.0, 0.0),
        Point::new(120.0, 80.0),
        Point::new(-20.0, 80.0),
        Point::new(100.0, 0.0),
    );
    for tol in [0.5, 0.05, 0.005] {
        let mut pts = vec![c.p0];
        cubic(c.p0, c.p1, c.p2, c.p3, tol, |p| pts.push(p));
        assert_eq!(*pts.last().unwrap(), c.p3);
        check(&pts, |t| c.eval(t), tol);
    }
}

#[test]
fn turning_second_differences_are_halved_into_fewer_chords_within_tolerance() {
    // A = p0 − 2p1 + p2 = (−200, 100) and B = p1 − 2p2 + p3 = (200, 0): of near lengths,
    // but turned round, so that the second derivative shrinks between the ends and halves
    // need fewer chords than the whole curve's count.
    let c = CubicBez::new(
        Point::new(0.0, 0.0),
        Point::new(100.0, 0.0),
        Point::new(0.0, 100.0),
        Point::new(100.0, 200.0),
    );
    for tol in [0.005, 0.001] {
        let whole = steps(0.75 * len(-200.0, 100.0), tol);
        let mut pts = vec![c.p0];
        cubic(c.p0, c.p1, c.p2, c.p3, tol, |p| pts.push(p));
        let chords = pts.len() - 1;
        assert!(chords + 3 <= whole, "{chords} chords of {whole}");
        assert_eq!(*pts.last().unwrap(), c.p3);
        check(&pts, |t| c.eval(t), tol);
    }
}

fn fewer(c: [Point; 4], tol: f64) -> Vec<Point> {
    let mut v = vec![c[0]];
    cubic_fewer(c[0], c[1], c[2], c[3], tol, |p| v.push(p));
    v
}

#[test]
fn arcs_of_even_speed_are_cut_as_by_cubic() {
    // A quarter circle of radius 100: the pieces would save nothing.
    let k = 0.552_284_749_8 * 100.0;
    let c = [
        Point::new(100.0, 0.0),
        Point::new(100.0, k),
        Point::new(k, 100.0),
        Point::new(0.0, 100.0),
    ];
    let mut want = vec![c[0]];
    cubic(c[0], c[1], c[2], c[3], 0.005, |p| want.push(p));
    assert!(want.len() > NORMAL_FROM);
    assert_eq!(fewer(c, 0.005), want);
}

#[test]
fn fewer_chords_of_degenerate_and_hostile_cubics_are_bounded() {
    let p = Point::new(1.0, 1.0);
    let far = Point::new(1e300, -1e300);
    let cases = [
        [p, p, p, p],
        [p, far, Point::new(-1e300, 1e300), p],
        [p, Point::new(f64::NAN, 0.0), p, Point::new(2.0, 2.0)],
        [p, Point::new(f64::INFINITY, 0.0), p, Point::new(2.0, 2.0)],
        // A cusp (the speed vanishes inside) and a curve doubling back on its chord.
        [
            Point::new(0.0, 0.0),
            Point::new(300.0, 300.0),
            Point::new(0.0, 300.0),
            Point::new(300.0, 0.0),
        ],
        [
            Point::new(0.0, 0.0),
            Point::new(400.0, 0.0),
            Point::new(-200.0, 0.0),
            Point::new(100.0, 0.0),
        ],
    ];
    for c in cases {
        let v = fewer(c, 0.01);
        assert!(v.len() - 1 <= MAX_SEGMENTS_PER_CURVE, "{c:?}");
        let last = *v.last().unwrap();
        assert!(last == c[3] || last.x.is_nan(), "{c:?}");
    }
    for c in &cases[4..] {
        let b = CubicBez::new(c[0], c[1], c[2], c[3]);
        check(&fewer(*c, 0.01), |t| b.eval(t), 0.01);
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(2000))]

    /// Every point of a cubic lies within the tolerance of [`cubic_fewer`]'s chords, which
    /// are never more than Wang's count for the whole curve.
    #[test]
    fn fewer_chords_stay_within_tolerance(
        c in proptest::collection::vec((-300.0f64..300.0, -300.0f64..300.0), 4),
        tol in 0.01f64..0.5,
    ) {
        let p: Vec<Point> = c.iter().map(|&(x, y)| Point::new(x, y)).collect();
        let v = fewer([p[0], p[1], p[2], p[3]], tol);
        proptest::prop_assert_eq!(*v.last().unwrap(), p[3]);
        let d2 = |u: Point, w: Point, z: Point| len(u.x - 2.0 * w.x + z.x, u.y - 2.0 * w.y + z.y);
        let k = steps(0.75 * d2(p[0], p[1], p[2]).max(d2(p[1], p[2], p[3])), tol);
        proptest::prop_assert!(v.len() - 1 <= k, "{} chords, Wang {}", v.len() - 1, k);
        let b = CubicBez::new(p[0], p[1], p[2], p[3]);
        for i in 0..=1500 {
            let d = distance_to_polyline(b.eval(i as f64 / 1500.0), &v);
            proptest::prop_assert!(d <= tol * (1.0 + 1e-9), "distance {} > {}", d, tol);
        }
    }

    /// Chord counts from a root taken at one scale are never below the counts the curve
    /// scaled, moved and flipped takes from its own bound (they are equal but for rounding).
    #[test]
    fn counts_from_roots_never_fall_short(
        c in proptest::collection::vec((-2000.0f64..2000.0, -2000.0f64..2000.0), 4),
        s in 0.001f64..0.5,
        tol in 0.001f64..0.5,
        (dx, dy) in (-50.0f64..50.0, -50.0f64..50.0),
    ) {
        let p: Vec<Point> = c.iter().map(|&(x, y)| Point::new(x, y)).collect();
        let q: Vec<Point> = p.iter().map(|v| Point::new(v.x * s + dx, dy - v.y * s)).collect();
        let f = root_scale(s, tol);
        let kq = count_from_root(quad_root(p[0], p[1], p[2]) * f);
        let want = steps(quad_bound(q[0], q[1], q[2]), tol);
        proptest::prop_assert!(kq >= want && kq <= want + 1, "quad {} vs {}", kq, want);
        let kc = count_from_root(cubic_root(p[0], p[1], p[2], p[3]) * f);
        let d2 = |u: Point, v: Point, w: Point| len(u.x - 2.0 * v.x + w.x, u.y - 2.0 * v.y + w.y);
        let want = steps(0.75 * d2(q[0], q[1], q[2]).max(d2(q[1], q[2], q[3])), tol);
        proptest::prop_assert!(kc >= want && kc <= want + 1, "cubic {} vs {}", kc, want);
    }
}

#[test]
fn reciprocals_are_the_divisions() {
    for k in 1..2 * SPLIT_FROM {
        assert_eq!(reciprocal(k).to_bits(), (1.0 / k as f64).to_bits(), "1/{k}");
    }
}

#[test]
fn degenerate_and_hostile_curves_are_bounded() {
    let p = Point::new(1.0, 1.0);
    let mut n = 0;
    quad(p, p, p, 0.01, |_| n += 1);
    assert_eq!(n, 1);
    let mut n = 0;
    let far = Point::new(1e300, -1e300);
    cubic(p, far, Point::new(-1e300, 1e300), p, 0.01, |_| n += 1);
    assert!(n <= MAX_SEGMENTS_PER_CURVE);
    let mut n = 0;
    quad(p, Point::new(f64::NAN, 0.0), p, 0.01, |_| n += 1);
    assert_eq!(n, 1);
    // Counts from roots: NaN is one chord, overflow the cap.
    assert_eq!(count_from_root(f64::NAN), 1);
    assert_eq!(count_from_root(0.0), 1);
    assert_eq!(count_from_root(f64::INFINITY), MAX_SEGMENTS_PER_CURVE);
    assert_eq!(count_from_root(2.000001), 3);
    assert_eq!(count_from_root(2.0), 2);
}
