use super::*;

fn line(a: (f64, f64), b: (f64, f64)) -> BezierPiece {
    BezierPiece {
        pts: [a, b, (0.0, 0.0), (0.0, 0.0)],
        n: 2,
    }
}

fn square(x: f64, y: f64, s: f64, ccw: bool) -> Vec<BezierPiece> {
    let mut p = [(x, y), (x + s, y), (x + s, y + s), (x, y + s)];
    if !ccw {
        p.reverse();
    }
    (0..4).map(|i| line(p[i], p[(i + 1) % 4])).collect()
}

#[test]
fn nested_squares_prove_only_with_opposite_orientations() {
    let outer = square(0.0, 0.0, 10.0, true);
    let hole = square(3.0, 3.0, 4.0, false);
    let same = square(3.0, 3.0, 4.0, true);
    assert!(winding_is_zero_or_one(&[outer.clone(), hole.clone()]));
    // Same orientation nested: winding 2 inside.
    assert!(!winding_is_zero_or_one(&[outer.clone(), same.clone()]));
    // Two separate squares of opposite orientation: +1 and −1.
    let apart = square(20.0, 0.0, 4.0, false);
    assert!(!winding_is_zero_or_one(&[outer.clone(), apart.clone()]));
    let apart = square(20.0, 0.0, 4.0, true);
    assert!(winding_is_zero_or_one(&[outer.clone(), apart.clone()]));
}

#[test]
fn joints_pass_only_where_the_hulls_meet_at_the_joint_alone() {
    let piece = |p: &[(f64, f64)]| BezierPiece::new(p);
    // Smooth, through a corner, and an inflection at the joint: the hulls meet at the
    // joint only.
    let a = piece(&[(0.0, 0.0), (1.0, 1.0), (2.0, 1.0)]);
    assert!(meet_at_end(
        &a,
        &piece(&[(2.0, 1.0), (3.0, 1.0), (4.0, 0.0)])
    ));
    assert!(meet_at_end(
        &a,
        &piece(&[(2.0, 1.0), (3.0, 1.0), (4.0, 2.0)])
    ));
    let l = line((0.0, 0.0), (1.0, 0.0));
    assert!(meet_at_end(&l, &line((1.0, 0.0), (1.0, 1.0))));
    // A sharp turn (under a degree) still parts them.
    assert!(meet_at_end(&l, &line((1.0, 0.0), (0.0, 0.01))));
    // Folding back: straight along itself, or into the other's hull.
    assert!(!meet_at_end(&l, &line((1.0, 0.0), (0.5, 0.0))));
    let a = piece(&[(0.0, 0.0), (2.0, 2.0), (4.0, 0.0)]);
    assert!(!meet_at_end(
        &a,
        &piece(&[(4.0, 0.0), (3.0, 0.5), (1.0, 0.5)])
    ));
    // Tangent at the joint but curling back past it.
    let b = piece(&[(2.0, 1.0), (3.0, 1.0), (1.0, 0.8)]);
    assert!(!meet_at_end(
        &piece(&[(0.0, 0.0), (1.0, 1.0), (2.0, 1.0)]),
        &b
    ));
    // Not joined at all.
    assert!(!meet_at_end(&l, &line((1.5, 0.0), (2.0, 1.0))));
}

#[test]
fn nesting_takes_its_margin_from_the_largest_piece() {
    // Step 2 hands step 3 the largest side of a piece's box: 10 for the square, 3 for the
    // hole (the outline's size, 10, would be no piece's).
    let mut split = Vec::new();
    let hole = square(3.0, 3.0, 3.0, false);
    assert_eq!(
        pieces_apart(std::slice::from_ref(&hole), &mut split),
        Some(3.0)
    );
    let both = [square(0.0, 0.0, 10.0, true), hole];
    assert_eq!(pieces_apart(&both, &mut split), Some(10.0));
    // A contour of area at most the margin squared has no orientation to trust.
    let sliver = vec![square(0.0, 0.0, 1e-4, true)];
    assert!(nesting_with(&sliver, 1e-4));
    assert!(!nesting_with(&sliver, 1e2));
}

#[test]
fn a_piece_crossing_the_one_before_it_fails() {
    // `b` leaves the joint inside `a`'s arch and comes out through `a`: only the pair
    // `(a, b)` can tell, as every other pair of pieces is apart.
    let a = BezierPiece::new(&[(0.0, 0.0), (5.0, 5.0), (10.0, 0.0)]);
    let b = BezierPiece::new(&[(10.0, 0.0), (8.0, 1.0), (8.0, 2.0), (10.5, 1.0)]);
    let rest = [
        (10.5, 1.0),
        (12.0, 1.0),
        (12.0, -3.0),
        (0.0, -3.0),
        (0.0, 0.0),
    ];
    let mut c = vec![a, b];
    c.extend(rest.windows(2).map(|w| line(w[0], w[1])));
    assert!(turns_under_half(&b));
    assert!(!winding_is_zero_or_one(&[c.clone()]));
    // The same contour with `b` kept outside the arch holds.
    c[1] = BezierPiece::new(&[(10.0, 0.0), (11.0, 0.0), (11.0, 0.5), (10.5, 1.0)]);
    assert!(winding_is_zero_or_one(&[c]));
}

#[test]
fn overlapping_and_touching_contours_fail() {
    let a = square(0.0, 0.0, 10.0, true);
    let b = square(5.0, 5.0, 10.0, true);
    assert!(!winding_is_zero_or_one(&[a.clone(), b.clone()]));
    let c = square(10.0, 0.0, 10.0, true);
    assert!(!winding_is_zero_or_one(&[a.clone(), c.clone()]));
}

/// The proof without a limit (`usize::MAX`) must not double the limit to compare the
/// failures with it: with overflow checks on, that panicked on the first outline that
/// failed.
#[test]
fn a_failing_proof_without_a_limit_does_not_overflow() {
    let a = square(0.0, 0.0, 10.0, true);
    let b = square(5.0, 5.0, 10.0, true);
    let mut split = Vec::new();
    assert!(pieces_apart_until(&[a, b], &mut split, usize::MAX, None).is_none());
    assert!(!split.is_empty() && split.len() % 2 == 0);
}

#[test]
fn outlines_of_too_many_pieces_are_not_tried() {
    // A zig-zag over a base: provable when short, not tried past MAX_PIECES (the pair test
    // could then be quadratic in the number of pieces).
    let zigzag = |n: usize| {
        let mut pts: Vec<(f64, f64)> = (0..n).map(|i| (i as f64, (i % 2) as f64)).collect();
        pts.push((n as f64, -10.0));
        pts.push((0.0, -10.0));
        let c: Vec<BezierPiece> = (0..pts.len())
            .map(|i| line(pts[i], pts[(i + 1) % pts.len()]))
            .collect();
        c
    };
    assert!(refine_until_proved(&mut [zigzag(500)], 4));
    assert!(!refine_until_proved(&mut [zigzag(MAX_PIECES + 10)], 4));
}

/// A circle of `n` lines about `(cx, cy)`, counter-clockwise unless `cw`.
fn polygon_circle(cx: f64, cy: f64, r: f64, n: usize, cw: bool) -> Vec<BezierPiece> {
    let pt = |k: usize| {
        let a = std::f64::consts::TAU * k as f64 / n as f64 * if cw { -1.0 } else { 1.0 };
        (cx + r * a.cos(), cy + r * a.sin())
    };
    (0..n).map(|k| line(pt(k), pt((k + 1) % n))).collect()
}

#[test]
fn outlines_of_many_pieces_have_every_pair_of_boxes_tested() {
    // Over ALL_PAIRS_MAX pieces (sorted by x, the overlapping pairs gathered in chunks) and
    // under it (every pair compared): a ring proves, two rings crossing anywhere do not.
    for n in [10, 30, 150, 700] {
        let ring = [
            polygon_circle(0.0, 0.0, 100.0, n, false),
            polygon_circle(0.0, 0.0, 90.0, n, true),
        ];
        assert!(winding_is_zero_or_one(&ring), "{n}");
        // A square about a vertex of the outer circle at each of eight places (its boxes
        // come early, in the middle and late in the order by x), starting outside the
        // ring: the nesting test (step 3) passes, and only its pairs with the ring's pieces
        // fail.
        for k in 0..8 {
            let a = std::f64::consts::TAU * ((k * n / 8 + n / 16 + 1) % n) as f64 / n as f64;
            let (u, v) = (a.cos(), a.sin());
            // Corners counter-clockwise from the one farthest out.
            let corner =
                |du: f64, dv: f64| (100.0 * u + du * u - dv * v, 100.0 * v + du * v + dv * u);
            let p = [
                corner(3.0, -3.0),
                corner(3.0, 3.0),
                corner(-3.0, 3.0),
                corner(-3.0, -3.0),
            ];
            let sq: Vec<BezierPiece> = (0..4).map(|i| line(p[i], p[(i + 1) % 4])).collect();
            let mut c = ring.to_vec();
            c.push(sq);
            assert!(nesting_is_zero_or_one(&c), "{n} pieces, crossing {k}");
            assert!(!winding_is_zero_or_one(&c), "{n} pieces, crossing {k}");
        }
    }
}

#[test]
fn a_bow_tie_fails() {
    let p = [(0.0, 0.0), (10.0, 10.0), (10.0, 0.0), (0.0, 10.0)];
    let c: Vec<BezierPiece> = (0..4).map(|i| line(p[i], p[(i + 1) % 4])).collect();
    assert!(!winding_is_zero_or_one(std::slice::from_ref(&c)));
}

#[test]
fn quadratic_hulls_that_overlap_fail() {
    // A thin lens-like contour whose control triangles cross: not provable.
    let q = |a, c, b| BezierPiece {
        pts: [a, c, b, (0.0, 0.0)],
        n: 3,
    };
    let c = vec![
        q((0.0, 0.0), (5.0, 8.0), (10.0, 0.0)),
        line((10.0, 0.0), (10.0, 1.0)),
        q((10.0, 1.0), (5.0, -6.0), (0.0, 1.0)),
        line((0.0, 1.0), (0.0, 0.0)),
    ];
    assert!(!winding_is_zero_or_one(std::slice::from_ref(&c)));
}

#[test]
fn areas_are_exact() {
    // A quadratic with its control point on the chord is a line.
    let q = BezierPiece {
        pts: [(1.0, 2.0), (2.0, 3.0), (3.0, 4.0), (0.0, 0.0)],
        n: 3,
    };
    assert!((piece_area(&q) - 0.5 * cross((1.0, 2.0), (3.0, 4.0))).abs() < 1e-12);
    // The cubic (0,0) (0,1) (1,1) (1,0) closed by a line: area 3/5 (clockwise in y-up).
    let c = BezierPiece {
        pts: [(1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)],
        n: 4,
    };
    let total = piece_area(&c) + piece_area(&line((0.0, 0.0), (1.0, 0.0)));
    assert!((total - 0.6).abs() < 1e-12, "{total}");
}
