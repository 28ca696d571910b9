//! Bézier surfaces: evaluation, differential geometry, subdivision, tessellation, the teapot.

use casteljau::curve::{matrix, Continuity};
use casteljau::geom::{Point3, Vec3, VectorSpace};
use casteljau::surface::render::{render, Camera, RenderOptions};
use casteljau::surface::{parse_bpt, tessellate, BezierPatch};
use proptest::prelude::*;

fn teapot() -> Vec<BezierPatch> {
    parse_bpt(
        &std::fs::read_to_string(format!("{}/data/teapot.bpt", env!("CARGO_MANIFEST_DIR")))
            .unwrap(),
    )
    .unwrap()
}

fn p3() -> impl Strategy<Value = Point3> {
    (-10.0..10.0f64, -10.0..10.0f64, -10.0..10.0f64).prop_map(|(x, y, z)| Point3::new(x, y, z))
}

fn patch(m: usize, n: usize) -> impl Strategy<Value = BezierPatch> {
    prop::collection::vec(p3(), (m + 1) * (n + 1))
        .prop_map(move |pts| BezierPatch::new(m, n, pts).unwrap())
}

fn any_patch() -> impl Strategy<Value = BezierPatch> {
    (1usize..5, 1usize..5).prop_flat_map(|(m, n)| patch(m, n))
}

fn close(a: Point3, b: Point3, tol: f64) -> bool {
    (a - b).length() <= tol
}

proptest! {
    #![proptest_config(crate::proptest_config(200, "proptest-regressions/integration/surfaces.txt"))]

    #[test]
    fn four_evaluations_agree_on_bicubics(p in patch(3, 3), u in 0.0..=1.0f64, v in 0.0..=1.0f64) {
        let a = p.eval(u, v).unwrap();
        prop_assert!(close(a, p.eval_bernstein(u, v).unwrap(), 1e-9 * 10.0));
        prop_assert!(close(a, p.eval_matrix(u, v).unwrap(), 1e-9 * 10.0));
        prop_assert!(close(a, p.eval_subdivision(u, v, 48).unwrap(), 1e-8 * 10.0));
    }

    #[test]
    fn evaluations_agree_for_any_degree(p in any_patch(), u in 0.0..=1.0f64, v in 0.0..=1.0f64) {
        let a = p.eval(u, v).unwrap();
        prop_assert!(close(a, p.eval_bernstein(u, v).unwrap(), 1e-8));
        prop_assert!(close(a, p.eval_subdivision(u, v, 48).unwrap(), 1e-7));
    }

    #[test]
    fn corners_interpolate_corner_control_points(p in any_patch()) {
        let (m, n) = p.degrees();
        for (u, v, i, j) in [(0.0, 0.0, 0, 0), (0.0, 1.0, 0, n), (1.0, 0.0, m, 0), (1.0, 1.0, m, n)] {
            prop_assert!(close(p.eval(u, v).unwrap(), p.control(i, j), 1e-12));
        }
    }

    #[test]
    fn surface_points_lie_in_the_convex_hull(p in any_patch(), u in 0.0..=1.0f64, v in 0.0..=1.0f64,
                                             dirs in prop::collection::vec(p3(), 16)) {
        // A point is in the hull iff, in every direction, it is no further than the furthest
        // control point (support function); checked in 16 random directions and the axes.
        let x = p.eval(u, v).unwrap();
        let axes = [Point3::new(1.0, 0.0, 0.0), Point3::new(0.0, 1.0, 0.0), Point3::new(0.0, 0.0, 1.0)];
        for d in dirs.iter().chain(axes.iter()) {
            let d = Vec3::new(d.x, d.y, d.z);
            for s in [1.0, -1.0] {
                let dir = d * s;
                let support = p.controls().iter().map(|c| (*c - Point3::ZERO).dot(dir)).fold(f64::NEG_INFINITY, f64::max);
                prop_assert!((x - Point3::ZERO).dot(dir) <= support + 1e-9 * (1.0 + dir.length() * 20.0));
            }
        }
    }

    #[test]
    fn affine_invariance(p in any_patch(), u in 0.0..=1.0f64, v in 0.0..=1.0f64, m in prop::array::uniform12(-2.0..2.0f64)) {
        let f = |q: Point3| Point3::new(
            m[0] * q.x + m[1] * q.y + m[2] * q.z + m[3],
            m[4] * q.x + m[5] * q.y + m[6] * q.z + m[7],
            m[8] * q.x + m[9] * q.y + m[10] * q.z + m[11],
        );
        let lhs = f(p.eval(u, v).unwrap());
        let rhs = p.map(f).eval(u, v).unwrap();
        prop_assert!(close(lhs, rhs, 1e-8));
    }

    #[test]
    fn quarters_are_the_subdivision_matrices(p in patch(3, 3), u in 0.0..=1.0f64, v in 0.0..=1.0f64) {
        let q = p.subdivide();
        // P_21 = H_Z2 · P · H_Z1ᵀ: the second half in u, the first in v.
        for i in 0..4 {
            for j in 0..4 {
                let mut acc = Vec3::ZERO;
                for a in 0..4 {
                    for b in 0..4 {
                        acc = acc + (p.control(a, b) - Point3::ZERO) * (matrix::SUBDIVIDE_RIGHT[i][a] * matrix::SUBDIVIDE_LEFT[j][b]);
                    }
                }
                prop_assert!(close(q[2].control(i, j), Point3::ZERO + acc, 1e-9));
            }
        }
        // And each quarter is the patch over its quarter of the domain.
        let x = q[1].eval(u, v).unwrap();
        prop_assert!(close(x, p.eval(0.5 * u, 0.5 + 0.5 * v).unwrap(), 1e-9));
        let s = p.subpatch(0.2, 0.7, 0.1, 0.9).unwrap();
        prop_assert!(close(s.eval(u, v).unwrap(), p.eval(0.2 + 0.5 * u, 0.1 + 0.8 * v).unwrap(), 1e-8));
    }

    #[test]
    fn normals_are_unit_and_orthogonal_to_tangents(p in patch(3, 3), u in 0.01..0.99f64, v in 0.01..0.99f64) {
        let n = p.normal(u, v);
        prop_assert!((n.length() - 1.0).abs() < 1e-9);
        let (tu, tv) = (p.tangent_u(u, v), p.tangent_v(u, v));
        if tu.cross(tv).length() > 1e-6 {
            prop_assert!(n.dot(tu).abs() <= 1e-7 * tu.length().max(1.0));
            prop_assert!(n.dot(tv).abs() <= 1e-7 * tv.length().max(1.0));
        }
    }
}

#[test]
fn the_teapot_loads_and_its_normals_are_finite_everywhere() {
    let t = teapot();
    assert_eq!(t.len(), 32);
    let mut collapsed = 0;
    for p in &t {
        for a in 0..=8 {
            for b in 0..=8 {
                let (u, v) = (a as f64 / 8.0, b as f64 / 8.0);
                let n = p.normal(u, v);
                assert!(
                    n.x.is_finite() && n.y.is_finite() && n.z.is_finite(),
                    "{n:?}"
                );
                assert!((n.length() - 1.0).abs() < 1e-9);
                if p.tangent_u(u, v).cross(p.tangent_v(u, v)).length() < 1e-12 {
                    collapsed += 1;
                }
            }
        }
    }
    // The lid knob and the bottom centre are collapsed rows: there the limit is used.
    assert!(collapsed > 0, "expected degenerate points on the teapot");
}

#[test]
fn teapot_boundaries_are_continuous() {
    let t = teapot();
    // Rim patch 0 ends where body patch 4 begins (shared row of control points).
    assert!(t[0].continuity_u(&t[4], 1e-9) >= Continuity::C0);
    // The two upper body rings join smoothly.
    assert!(
        t[4].continuity_u(&t[8], 1e-6) >= Continuity::G1,
        "{:?}",
        t[4].continuity_u(&t[8], 1e-6)
    );
    // Patches that do not touch.
    assert_eq!(t[0].continuity_u(&t[20], 1e-9), Continuity::Discontinuous);
}

#[test]
fn tessellation_adapts_to_the_projected_size() {
    let t = teapot();
    let near = Camera::look_at(
        Point3::new(6.0, 0.0, 1.5),
        Point3::new(0.0, 0.0, 1.5),
        0.6,
        512,
        512,
    );
    let far = Camera::look_at(
        Point3::new(60.0, 0.0, 1.5),
        Point3::new(0.0, 0.0, 1.5),
        0.6,
        512,
        512,
    );
    let (mn, mf) = (tessellate(&t, &near, 0.25), tessellate(&t, &far, 0.25));
    assert!(
        mn.triangles.len() > 2 * mf.triangles.len(),
        "{} vs {}",
        mn.triangles.len(),
        mf.triangles.len()
    );
    assert!(mn.normals.iter().all(|n| (n.length() - 1.0).abs() < 1e-9));
}

#[test]
fn shared_boundaries_get_identical_vertices() {
    // Two patches sharing a boundary at very different levels: the finer one's boundary
    // vertices must lie on the coarser one's boundary polyline.
    let t = teapot();
    let cam = Camera::look_at(
        Point3::new(5.0, -2.0, 2.0),
        Point3::new(0.0, 0.0, 1.5),
        0.6,
        800,
        800,
    );
    let mesh = tessellate(&[t[0].clone(), t[4].clone()], &cam, 0.1);
    // Vertices of patch 0's u = 1 edge and patch 4's u = 0 edge coincide as sets.
    let on_edge: Vec<Point3> = mesh
        .positions
        .iter()
        .copied()
        .filter(|p| {
            let row: Vec<Point3> = t[0].row(3);
            let d = (0..=200)
                .map(|k| {
                    casteljau::curve::Bezier::new(row.clone())
                        .unwrap()
                        .eval(k as f64 / 200.0)
                        .unwrap()
                })
                .map(|q| (q - *p).length())
                .fold(f64::INFINITY, f64::min);
            d < 1e-3
        })
        .collect();
    for p in &on_edge {
        let twins = mesh
            .positions
            .iter()
            .filter(|q| (**q - *p).length() < 1e-12)
            .count();
        assert!(twins >= 2, "boundary vertex {p:?} is not shared");
    }
    assert!(on_edge.len() >= 4);
}

#[test]
fn obj_has_vertices_normals_and_faces() {
    let (_, mesh) = render(
        &teapot()[..2],
        &RenderOptions {
            width: 128,
            height: 128,
            ..RenderOptions::default()
        },
    )
    .unwrap();
    let obj = mesh.to_obj();
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("v ")).count(),
        mesh.positions.len()
    );
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("vn ")).count(),
        mesh.normals.len()
    );
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("f ")).count(),
        mesh.triangles.len()
    );
    assert!(mesh
        .triangles
        .iter()
        .flatten()
        .all(|&i| (i as usize) < mesh.positions.len()));
}

#[test]
fn golden_teapots() {
    let t = teapot();
    let shaded = render(
        &t,
        &RenderOptions {
            width: 320,
            height: 320,
            ..RenderOptions::default()
        },
    )
    .unwrap()
    .0;
    let wire = render(
        &t,
        &RenderOptions {
            width: 320,
            height: 320,
            wireframe: true,
            ..RenderOptions::default()
        },
    )
    .unwrap()
    .0;
    let mut errs = Vec::new();
    for (name, img) in [("teapot-shaded", &shaded), ("teapot-wireframe", &wire)] {
        if let Err(e) = crate::golden::check_golden("surfaces", name, img) {
            errs.push(e);
        }
    }
    assert!(errs.is_empty(), "{}", errs.join("\n"));
    // No seams: over a transparent background, every pixel well inside the body must be
    // fully opaque (conflation would leave alpha < 255 along the triangle edges).
    let clear = render(
        &t,
        &RenderOptions {
            width: 320,
            height: 320,
            background: casteljau::image::Color::TRANSPARENT,
            ..RenderOptions::default()
        },
    )
    .unwrap()
    .0;
    let mut interior = 0;
    for y in 150..230 {
        for x in 110..210 {
            assert_eq!(clear.pixel(x, y).unwrap()[3], 255, "seam at ({x}, {y})");
            interior += 1;
        }
    }
    assert_eq!(interior, 8000);
}

/// Control points that overflow the camera's projection (10³⁰⁰ among points of size 1): the
/// control net's dots panicked on their non-finite centres ("finite circle"). Now an error,
/// as for any other point that overflows.
#[test]
fn a_control_net_that_overflows_is_an_error_regression() {
    use casteljau::geom::Point3;
    use casteljau::surface::render::{render, RenderOptions};
    use casteljau::surface::BezierPatch;
    let mut pts = vec![Point3::new(0.0, 0.0, 0.0); 16];
    for (k, p) in pts.iter_mut().enumerate() {
        *p = Point3::new((k % 4) as f64, (k / 4) as f64, ((k * 7) % 5) as f64 * 0.3);
    }
    pts[5] = Point3::new(1e300, -1e300, 1e300);
    let patch = BezierPatch::new(3, 3, pts).unwrap();
    let o = RenderOptions {
        width: 64,
        height: 48,
        control_net: true,
        ..RenderOptions::default()
    };
    assert!(render(&[patch], &o).is_err());
    assert!(
        casteljau::image::draw::circle_path(casteljau::geom::Point::new(f64::NAN, 0.0), 1.0)
            .is_err()
    );
}

/// A patch with a corner at x = 3.4·10³⁸ and an inner control point at y = 10³⁰, among points
/// of size 1 (found by random `.bpt` files): the camera fits the huge extent, so the surface
/// is a ribbon about 250 px long and 10⁻⁷ px wide, and its 2 × 128² triangles (the finest
/// level, which any tolerance under 10⁻³ px gives) crowd the few pixels along it. The union of
/// the triangles was rasterized from all their edges, each such pixel ordering all the pieces
/// in it for every strip: 3.2 s at the default tolerance and past 30 s with this one, in a
/// release build. The edges shared by two triangles now cancel first (`uncancelled_edges`),
/// and the picture is the same: the projected triangles' areas add up to 1.5 · 10⁻⁵ px², so
/// every pixel is background.
#[test]
fn a_surface_projected_into_a_few_pixels_renders_quickly_regression() {
    let bpt = "1\n3 3\n0 1.9747792737899266 -1.9517420356429427\n\
        -0.7115968385364928 -0.10871156295650097 2.233785932182645\n\
        2 -2.8667724302654394 -1.9063026418585145\n-1 0.5 -0.07855364615718585\n\
        1.7921545623293902 -2.5669543978866383 -0.121561310002539\n\
        2.719956041676637 1.5457773718517007 -1\n1.0348775078575159 1e30 -0.5389980738294335\n\
        1.1402323851478595 2.985256189488857 2.0045093822531603\n\
        0.9116958211693467 -1.6444173782141271 2.811091848188135\n1.4188510596918364 -1 0\n\
        -1.4844763114343953 2.49335208208908 0\n\
        -0.9626731529715444 -2.8560438159186647 -2.6929284985151227\n\
        2.591244661187873 -0.30673695114496935 1.5576608964501233\n\
        3.4e38 2.8329472011509527 1.7079864769169228\n1 1.5268180476536832 1.9267175162989627\n\
        -2.3571323649933564 0.8398018081486827 -1.8829565285193146\n";
    let patches = parse_bpt(bpt).unwrap();
    let o = RenderOptions {
        tolerance: 1e-300,
        ..RenderOptions::default()
    };
    let (img, mesh) = render(&patches, &o).unwrap();
    assert_eq!(mesh.triangles.len(), 2 * 128 * 128);
    for y in 0..o.height {
        for x in 0..o.width {
            assert_eq!(img.pixel(x, y).unwrap(), [255; 4], "({x}, {y})");
        }
    }
}
