//! Property tests for the curve algebra.

use casteljau::curve::{
    bernstein_basis, classify_joint, make_c1, matrix, Bezier, CatmullRom, Continuity, CubicBez,
    EndCondition, HermiteSegment,
};
use casteljau::geom::{Affine, AffineSpace, Point, Point3, Vec2};
use proptest::prelude::*;

fn coord() -> impl Strategy<Value = f64> {
    -1000.0..1000.0f64
}
fn point() -> impl Strategy<Value = Point> {
    (coord(), coord()).prop_map(|(x, y)| Point::new(x, y))
}
fn points(min: usize, max: usize) -> impl Strategy<Value = Vec<Point>> {
    prop::collection::vec(point(), min..=max)
}
fn point3() -> impl Strategy<Value = Point3> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| Point3::new(x, y, z))
}
fn extent(pts: &[Point]) -> f64 {
    pts.iter()
        .map(|p| p.x.abs().max(p.y.abs()))
        .fold(1.0, f64::max)
}

/// Signed distance sign test: is `p` inside (or on) the convex polygon `hull` (ccw, y-up)?
fn in_hull(hull: &[Point], p: Point, eps: f64) -> bool {
    match hull.len() {
        0 => false,
        1 => p.distance(hull[0]) <= eps,
        2 => casteljau::curve::Line::new(hull[0], hull[1]).distance_to(p) <= eps,
        n => (0..n).all(|i| {
            let a = hull[i];
            let b = hull[(i + 1) % n];
            let e = b - a;
            e.cross(p - a) >= -eps * e.length()
        }),
    }
}

proptest! {
    #![proptest_config(crate::proptest_config(256, "proptest-regressions/integration/curves.txt"))]

    #[test]
    fn bernstein_is_a_partition_of_unity(n in 1usize..30, t in 0.0..=1.0f64) {
        let b = bernstein_basis(n, t);
        let sum: f64 = b.iter().sum();
        prop_assert!((sum - 1.0).abs() < 1e-12, "sum {sum}");
        prop_assert!(b.iter().all(|v| *v >= 0.0));
    }

    #[test]
    fn three_evaluations_of_a_cubic_agree(pts in points(4, 4), t in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let a = c.eval(t).unwrap();
        let b = c.eval_bernstein(t).unwrap();
        let m = c.eval_matrix(t).unwrap();
        let scale = extent(&pts);
        prop_assert!((a - b).length() <= 1e-9 * scale, "{a:?} {b:?}");
        prop_assert!((a - m).length() <= 1e-9 * scale, "{a:?} {m:?}");
        let fast = CubicBez::new(pts[0], pts[1], pts[2], pts[3]);
        prop_assert!((fast.eval(t) - a).length() <= 1e-9 * scale);
        prop_assert!((fast.eval_matrix(t) - a).length() <= 1e-9 * scale);
    }

    #[test]
    fn de_casteljau_and_bernstein_agree_for_any_degree(pts in points(2, 12), t in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let d = c.eval(t).unwrap() - c.eval_bernstein(t).unwrap();
        prop_assert!(d.length() <= 1e-9 * extent(&pts));
    }

    #[test]
    fn curves_interpolate_their_end_points(pts in points(2, 10)) {
        let c = Bezier::new(pts.clone()).unwrap();
        prop_assert_eq!(c.eval(0.0).unwrap(), pts[0]);
        prop_assert!((c.eval(1.0).unwrap() - pts[pts.len() - 1]).length() <= 1e-12 * extent(&pts));
    }

    #[test]
    fn split_halves_rejoin(pts in points(2, 9), t in 0.0..=1.0f64, s in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let (l, r) = c.split(t).unwrap();
        let tol = 1e-9 * extent(&pts);
        prop_assert!((l.eval(s).unwrap() - c.eval(s * t).unwrap()).length() <= tol);
        prop_assert!((r.eval(s).unwrap() - c.eval(t + s * (1.0 - t)).unwrap()).length() <= tol);
        prop_assert_eq!(l.points()[l.degree()], r.points()[0]);
    }

    #[test]
    fn subdivision_matrices_agree_with_split_at_half(pts in points(4, 4)) {
        let c = Bezier::new(pts.clone()).unwrap();
        let (l, r) = c.split(0.5).unwrap();
        let (ml, mr) = c.subdivide_matrix();
        let tol = 1e-12 * extent(&pts);
        for i in 0..4 {
            prop_assert!((l.points()[i] - ml.points()[i]).length() <= tol);
            prop_assert!((r.points()[i] - mr.points()[i]).length() <= tol);
        }
        // And with the H_Z1 / H_Z2 constants directly.
        let hz1: Vec<Vec<f64>> = matrix::SUBDIVIDE_LEFT.iter().map(|r| r.to_vec()).collect();
        let hz2: Vec<Vec<f64>> = matrix::SUBDIVIDE_RIGHT.iter().map(|r| r.to_vec()).collect();
        let a = matrix::apply(&hz1, &pts);
        let b = matrix::apply(&hz2, &pts);
        for i in 0..4 {
            prop_assert!((l.points()[i] - a[i]).length() <= tol);
            prop_assert!((r.points()[i] - b[i]).length() <= tol);
        }
    }

    #[test]
    fn affine_invariance(pts in points(2, 8), t in 0.0..=1.0f64,
                         m in prop::array::uniform6(-3.0..3.0f64)) {
        let a = Affine(m);
        let c = Bezier::new(pts.clone()).unwrap();
        let tc = Bezier::new(pts.iter().map(|p| a * *p).collect()).unwrap();
        let lhs = a * c.eval(t).unwrap();
        let rhs = tc.eval(t).unwrap();
        prop_assert!((lhs - rhs).length() <= 1e-9 * extent(&pts) * 10.0);
    }

    #[test]
    fn curve_lies_in_convex_hull(pts in points(2, 8), t in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let hull = c.convex_hull();
        let p = c.eval(t).unwrap();
        prop_assert!(in_hull(&hull, p, 1e-9 * extent(&pts)), "{p:?} outside {hull:?}");
    }

    #[test]
    fn bounding_box_holds_every_point_and_is_tight(pts in points(2, 7)) {
        let c = Bezier::new(pts.clone()).unwrap();
        let b = c.bounding_box();
        let eps = 1e-9 * extent(&pts);
        let mut seen = casteljau::geom::Rect::from_point(pts[0]);
        for i in 0..=2000 {
            let p = c.eval(i as f64 / 2000.0).unwrap();
            prop_assert!(b.inflate(eps).contains(p));
            seen = seen.union_point(p);
        }
        // Dense sampling approaches the box from inside.
        let slack = 1e-4 * extent(&pts);
        prop_assert!(seen.x0 - b.x0 <= slack && b.x1 - seen.x1 <= slack);
        prop_assert!(seen.y0 - b.y0 <= slack && b.y1 - seen.y1 <= slack);
    }

    #[test]
    fn hodograph_matches_finite_differences(pts in points(2, 8), t in 0.01..0.99f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let d = c.derivative().eval(t).unwrap();
        let h = 1e-6;
        let fd = (c.eval(t + h).unwrap() - c.eval(t - h).unwrap()) * (0.5 / h);
        prop_assert!((d - fd).length() <= 1e-5 * extent(&pts));
    }

    #[test]
    fn degree_elevation_keeps_the_curve(pts in points(2, 8), t in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let e = c.elevate();
        prop_assert!((c.eval(t).unwrap() - e.eval(t).unwrap()).length() <= 1e-9 * extent(&pts));
    }

    #[test]
    fn three_d_curves_evaluate_alike(pts in prop::collection::vec(point3(), 4..=4), t in 0.0..=1.0f64) {
        let c = Bezier::new(pts.clone()).unwrap();
        let a = c.eval(t).unwrap();
        let b = c.eval_bernstein(t).unwrap();
        let m = c.eval_matrix(t).unwrap();
        prop_assert!(a.distance(b) <= 1e-6 && a.distance(m) <= 1e-6);
        let (lo, hi) = c.bounding_box();
        prop_assert!(a.x >= lo.x - 1e-9 && a.z <= hi.z + 1e-9);
    }

    #[test]
    fn splines_pass_through_every_point_and_are_c1(
        pts in points(2, 12),
        kind in 0usize..5,
        reflect in any::<bool>(),
    ) {
        let builder = match kind {
            0 => CatmullRom::uniform(),
            1 => CatmullRom::centripetal(),
            2 => CatmullRom::chordal(),
            3 => CatmullRom::kochanek_bartels(0.3, 0.0, -0.4),
            _ => CatmullRom::uniform().with_ends(EndCondition::Tangents(Vec2::new(10.0, 0.0), Vec2::new(0.0, 5.0))),
        };
        let builder = if reflect && kind < 4 { builder.with_ends(EndCondition::Reflect) } else { builder };
        let s = builder.build(&pts).unwrap();
        prop_assert_eq!(s.segments.len(), pts.len() - 1);
        for (i, seg) in s.segments.iter().enumerate() {
            prop_assert_eq!(seg[0], pts[i]);
            prop_assert_eq!(seg[3], pts[i + 1]);
            prop_assert!(seg.iter().all(|p| p.is_finite()));
        }
        for (i, c) in s.continuity(1e-7).iter().enumerate() {
            prop_assert!(*c >= Continuity::C1 || pts[i] == pts[i + 1] || pts[i + 1] == pts[i + 2],
                "joint {i}: {c:?}");
        }
    }

    #[test]
    fn repeated_points_never_give_nan(p in point(), q in point(), kind in 0usize..3) {
        let pts = [p, p, q, q, q, p];
        let b = match kind { 0 => CatmullRom::uniform(), 1 => CatmullRom::centripetal(), _ => CatmullRom::chordal() };
        let s = b.build(&pts).unwrap();
        for seg in &s.segments {
            prop_assert!(seg.iter().all(|p| p.is_finite()));
        }
        prop_assert!(s.knots.iter().all(|k| k.is_finite()));
    }

    #[test]
    fn make_c1_gives_c1_joints(chain in prop::collection::vec(points(4, 4), 2..6)) {
        let mut segs: Vec<Bezier<Point>> = chain.into_iter().map(|p| Bezier::new(p).unwrap()).collect();
        make_c1(&mut segs);
        for w in segs.windows(2) {
            let c = classify_joint(w[0].points(), w[1].points(), 1.0, 1.0, 1e-9);
            prop_assert!(c >= Continuity::C1, "{c:?}");
        }
    }

    #[test]
    fn hermite_bezier_conversion_is_exact(p0 in point(), p1 in point(), d0 in point(), d1 in point(), u in 0.0..=1.0f64) {
        let h = HermiteSegment::new(p0, p1, d0.to_vec2(), d1.to_vec2()).unwrap();
        let b = Bezier::new(h.to_bezier().to_vec()).unwrap();
        prop_assert!((h.eval(u) - b.eval(u).unwrap()).length() <= 1e-9 * 1000.0);
    }
}

#[test]
fn one_dimensional_catmull_rom() {
    let s = CatmullRom::<f64>::centripetal()
        .build(&[0.0, 1.0, 4.0, 9.0])
        .unwrap();
    assert_eq!(s.segments.len(), 3);
    assert_eq!(s.eval(s.knots[2]).unwrap(), 4.0);
}

#[test]
fn bad_spline_input_is_an_error() {
    assert!(CatmullRom::<Vec2>::uniform().build(&[Point::ZERO]).is_err());
    assert!(CatmullRom::<Vec2>::uniform()
        .build(&[Point::ZERO, Point::new(f64::NAN, 1.0)])
        .is_err());
    let kb_centripetal = CatmullRom {
        tcb: (0.5, 0.0, 0.0),
        ..CatmullRom::<Vec2>::centripetal()
    };
    assert!(kb_centripetal
        .build(&[Point::ZERO, Point::new(1.0, 1.0)])
        .is_err());
    let bad_tangent = CatmullRom::uniform().with_ends(EndCondition::Tangents(
        Vec2::new(f64::INFINITY, 0.0),
        Vec2::ZERO,
    ));
    assert!(bad_tangent
        .build(&[Point::ZERO, Point::new(1.0, 1.0)])
        .is_err());
}

#[test]
fn kochanek_bartels_continuity_breaks_c1_on_purpose() {
    let pts = [
        Point::new(0.0, 0.0),
        Point::new(10.0, 10.0),
        Point::new(20.0, 0.0),
        Point::new(30.0, 10.0),
    ];
    let s = CatmullRom::kochanek_bartels(0.0, 0.8, 0.0)
        .build(&pts)
        .unwrap();
    let c = s.continuity(1e-9);
    assert!(c.iter().all(|c| *c == Continuity::C0), "{c:?}");
    // Tension 1 gives zero tangents at inner points.
    let s = CatmullRom::kochanek_bartels(1.0, 0.0, 0.0)
        .build(&pts)
        .unwrap();
    assert_eq!(s.segments[1][1], pts[1]);
}

/// Does the polyline through `pts` cross itself (non-adjacent segments intersect)?
fn self_intersects(pts: &[Point]) -> bool {
    let seg_x = |a: Point, b: Point, c: Point, d: Point| {
        let d1 = (b - a).cross(c - a);
        let d2 = (b - a).cross(d - a);
        let d3 = (d - c).cross(a - c);
        let d4 = (d - c).cross(b - c);
        d1 * d2 < 0.0 && d3 * d4 < 0.0
    };
    for i in 0..pts.len() - 1 {
        for j in i + 2..pts.len() - 1 {
            if seg_x(pts[i], pts[i + 1], pts[j], pts[j + 1]) {
                return true;
            }
        }
    }
    false
}

#[test]
fn uniform_loops_where_centripetal_does_not() {
    // As in Yuksel et al.: a short segment between far neighbours. Uniform Catmull-Rom's
    // tangents at the short segment's ends are half the long chords, so the segment loops;
    // centripetal spacing shrinks them.
    let pts = [
        Point::new(-20.0, -5.0),
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(21.0, -5.0),
    ];
    let sample = |seg: &[Point; 4]| -> Vec<Point> {
        let c = CubicBez::new(seg[0], seg[1], seg[2], seg[3]);
        (0..=4000).map(|i| c.eval(i as f64 / 4000.0)).collect()
    };
    let uni = CatmullRom::uniform().build(&pts).unwrap();
    let cen = CatmullRom::centripetal().build(&pts).unwrap();
    assert!(
        self_intersects(&sample(&uni.segments[1])),
        "uniform should loop"
    );
    assert!(
        !self_intersects(&sample(&cen.segments[1])),
        "centripetal must not loop"
    );
    // Uniform matches the basis-matrix form.
    for i in 0..=10 {
        let u = i as f64 / 10.0;
        let m = matrix::eval_points(&matrix::CATMULL_ROM, &pts, u);
        let b = CubicBez::new(
            uni.segments[1][0],
            uni.segments[1][1],
            uni.segments[1][2],
            uni.segments[1][3],
        );
        assert!((m - b.eval(u)).length() < 1e-12);
    }
}
