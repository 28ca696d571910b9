//! Spline parameterisations and bases against values derived by hand from their definitions,
//! written here as literals (the derivations are in the comments; they were checked with exact
//! rational arithmetic). The property tests in `curves.rs` check interpolation and continuity,
//! which hold for any α or tangent rule; these pin the α, the knot spacing and the tangent
//! formulas themselves.

use casteljau::curve::{hermite_basis, matrix, CatmullRom, HermiteSegment, PiecewiseCubic};
use casteljau::geom::{Point, Vec2};

/// The four points of every Catmull-Rom case. Their chords have lengths 4, 9 and 25
/// (`(4, 0)`, `(0, 9)`, `(15, 20)`), so the spacings `|Δp|^α` are whole numbers:
/// α = 0: 1, 1, 1; α = ½: 2, 3, 5; α = 1: 4, 9, 25.
const P: [(f64, f64); 4] = [(0.0, 0.0), (4.0, 0.0), (4.0, 9.0), (19.0, 29.0)];

fn points() -> Vec<Point> {
    P.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

fn assert_spline(
    name: &str,
    s: &PiecewiseCubic<Point>,
    knots: &[f64],
    expected: &[[(f64, f64); 4]],
) {
    assert_eq!(s.knots.len(), knots.len(), "{name}: knot count");
    for (i, (&k, &e)) in s.knots.iter().zip(knots).enumerate() {
        assert!(
            (k - e).abs() < 1e-12,
            "{name}: knot {i} is {k}, expected {e}"
        );
    }
    assert_eq!(s.segments.len(), expected.len(), "{name}: segment count");
    for (i, (seg, exp)) in s.segments.iter().zip(expected).enumerate() {
        assert_segment(&format!("{name}: segment {i}"), seg, exp);
    }
}

/// Each of a segment's control points within 10⁻¹² of its expected value.
fn assert_segment(name: &str, seg: &[Point; 4], expected: &[(f64, f64); 4]) {
    for (j, (p, &(x, y))) in seg.iter().zip(expected).enumerate() {
        assert!(
            (p.x - x).abs() < 1e-12 && (p.y - y).abs() < 1e-12,
            "{name}: control point {j} is ({}, {}), expected ({x}, {y})",
            p.x,
            p.y
        );
    }
}

// Non-uniform Catmull-Rom, as the Barry-Goldman pyramid gives it: with knots t₀ < t₁ < …,
// `hᵢ = tᵢ₊₁ − tᵢ = |pᵢ₊₁ − pᵢ|^α`, the velocity at an inner point (d/dt of the pyramid at tᵢ) is
//
//   vᵢ = (pᵢ − pᵢ₋₁)/hᵢ₋₁ − (pᵢ₊₁ − pᵢ₋₁)/(hᵢ₋₁ + hᵢ) + (pᵢ₊₁ − pᵢ)/hᵢ,
//
// and segment i, reparameterised to u ∈ [0, 1] (d/du = hᵢ · d/dt), has the Bézier points
//
//   pᵢ,  pᵢ + hᵢ vᵢ / 3,  pᵢ₊₁ − hᵢ vᵢ₊₁ / 3,  pᵢ₊₁.
//
// At the ends (`EndCondition::Duplicate`, p₋₁ = p₀) the spacing h₋₁ = 0 for α > 0: the terms
// of the vanished interval drop (the limit of the pyramid for α < 1), leaving
// v₀ = (p₁ − p₀)/h₀, and likewise v₃ = (p₃ − p₂)/h₂.

#[test]
fn centripetal_catmull_rom_from_the_knot_spacing() {
    // α = ½: h = 2, 3, 5; knots 0, 2, 5, 10.
    // v₀ = (4, 0)/2 = (2, 0).
    // v₁ = (4, 0)/2 − (4, 9)/5 + (0, 9)/3 = (2 − 0.8, −1.8 + 3) = (6/5, 6/5).
    // v₂ = (0, 9)/3 − (15, 29)/8 + (15, 20)/5 = (−15/8 + 3, 3 − 29/8 + 4) = (9/8, 27/8).
    // v₃ = (15, 20)/5 = (3, 4).
    // Segment 0 (h = 2): (0,0) + (2/3)(2,0) = (4/3, 0); (4,0) − (2/3)(6/5,6/5) = (16/5, −4/5).
    // Segment 1 (h = 3): (4,0) + (6/5,6/5) = (26/5, 6/5); (4,9) − (9/8,27/8) = (23/8, 45/8).
    // Segment 2 (h = 5): (4,9) + (5/3)(9/8,27/8) = (47/8, 117/8); (19,29) − (5/3)(3,4) = (14, 67/3).
    let s = CatmullRom::centripetal().build(&points()).unwrap();
    assert_spline(
        "centripetal",
        &s,
        &[0.0, 2.0, 5.0, 10.0],
        &[
            [
                (0.0, 0.0),
                (4.0 / 3.0, 0.0),
                (16.0 / 5.0, -4.0 / 5.0),
                (4.0, 0.0),
            ],
            [
                (4.0, 0.0),
                (26.0 / 5.0, 6.0 / 5.0),
                (23.0 / 8.0, 45.0 / 8.0),
                (4.0, 9.0),
            ],
            [
                (4.0, 9.0),
                (47.0 / 8.0, 117.0 / 8.0),
                (14.0, 67.0 / 3.0),
                (19.0, 29.0),
            ],
        ],
    );
}

#[test]
fn chordal_catmull_rom_from_the_knot_spacing() {
    // α = 1: h = 4, 9, 25; knots 0, 4, 13, 38.
    // v₀ = (4, 0)/4 = (1, 0).
    // v₁ = (4, 0)/4 − (4, 9)/13 + (0, 9)/9 = (1 − 4/13, −9/13 + 1) = (9/13, 4/13).
    // v₂ = (0, 9)/9 − (15, 29)/34 + (15, 20)/25 = (−15/34 + 3/5, 1 − 29/34 + 4/5)
    //    = (27/170, 161/170).
    // Segment 0 (h = 4): (4/3, 0); (4,0) − (4/3)(9/13, 4/13) = (40/13, −16/39).
    // Segment 1 (h = 9): (4,0) + 3(9/13, 4/13) = (79/13, 12/13);
    //                    (4,9) − 3(27/170, 161/170) = (599/170, 1047/170).
    // Segment 2 (h = 25): (4,9) + (25/3)(27/170, 161/170) = (181/34, 1723/102);
    //                     (19,29) − (25/3)(15/25, 20/25) = (14, 67/3).
    let s = CatmullRom::chordal().build(&points()).unwrap();
    assert_spline(
        "chordal",
        &s,
        &[0.0, 4.0, 13.0, 38.0],
        &[
            [
                (0.0, 0.0),
                (4.0 / 3.0, 0.0),
                (40.0 / 13.0, -16.0 / 39.0),
                (4.0, 0.0),
            ],
            [
                (4.0, 0.0),
                (79.0 / 13.0, 12.0 / 13.0),
                (599.0 / 170.0, 1047.0 / 170.0),
                (4.0, 9.0),
            ],
            [
                (4.0, 9.0),
                (181.0 / 34.0, 1723.0 / 102.0),
                (14.0, 67.0 / 3.0),
                (19.0, 29.0),
            ],
        ],
    );
}

#[test]
fn uniform_catmull_rom_has_half_chord_tangents() {
    // α = 0: every spacing is 1 (the duplicated end points too), knots 0, 1, 2, 3, and the
    // velocity formula reduces to mᵢ = (pᵢ₊₁ − pᵢ₋₁)/2:
    // m₀ = ((4,0) − (0,0))/2 = (2, 0)      (p₋₁ = p₀)
    // m₁ = ((4,9) − (0,0))/2 = (2, 9/2)
    // m₂ = ((19,29) − (4,0))/2 = (15/2, 29/2)
    // m₃ = ((19,29) − (4,9))/2 = (15/2, 10)  (p₄ = p₃)
    // Segment 0: (0,0) + (2,0)/3 = (2/3, 0); (4,0) − (2, 9/2)/3 = (10/3, −3/2).
    // Segment 1: (4,0) + (2, 9/2)/3 = (14/3, 3/2); (4,9) − (15/2, 29/2)/3 = (3/2, 25/6).
    // Segment 2: (4,9) + (15/2, 29/2)/3 = (13/2, 83/6); (19,29) − (15/2, 10)/3 = (33/2, 77/3).
    let s = CatmullRom::uniform().build(&points()).unwrap();
    assert_spline(
        "uniform",
        &s,
        &[0.0, 1.0, 2.0, 3.0],
        &[
            [(0.0, 0.0), (2.0 / 3.0, 0.0), (10.0 / 3.0, -1.5), (4.0, 0.0)],
            [(4.0, 0.0), (14.0 / 3.0, 1.5), (1.5, 25.0 / 6.0), (4.0, 9.0)],
            [
                (4.0, 9.0),
                (6.5, 83.0 / 6.0),
                (16.5, 77.0 / 3.0),
                (19.0, 29.0),
            ],
        ],
    );
}

#[test]
fn kochanek_bartels_tangents_from_tension_continuity_and_bias() {
    // Kochanek and Bartels (1984), uniform parameter. For the segment pᵢ → pᵢ₊₁ the tangent
    // leaving pᵢ and the one arriving at pᵢ₊₁ are
    //   outᵢ = (1−t)(1+c)(1+b)/2 · (pᵢ − pᵢ₋₁) + (1−t)(1−c)(1−b)/2 · (pᵢ₊₁ − pᵢ),
    //   inᵢ₊₁ = (1−t)(1−c)(1+b)/2 · (pᵢ₊₁ − pᵢ) + (1−t)(1+c)(1−b)/2 · (pᵢ₊₂ − pᵢ₊₁).
    // With t = ½, c = −½, b = ¼, segment 1 (p₁ = (4,0) → p₂ = (4,9)):
    //   out₁: ½·½·(5/4)/2 = 5/32 on (4,0), ½·(3/2)·(3/4)/2 = 9/32 on (0,9): (5/8, 81/32).
    //   in₂: ½·(3/2)·(5/4)/2 = 15/32 on (0,9), ½·½·(3/4)/2 = 3/32 on (15,20):
    //        (45/32, 135/32 + 60/32) = (45/32, 195/32).
    //   Bézier points: (4,0) + out₁/3 = (101/24, 27/32); (4,9) − in₂/3 = (113/32, 223/32).
    // A swapped continuity sign exchanges the (1±c) factors and moves both inner points.
    let s = CatmullRom::kochanek_bartels(0.5, -0.5, 0.25)
        .build(&points())
        .unwrap();
    let seg = s.segments[1];
    let expected = [
        (4.0, 0.0),
        (101.0 / 24.0, 27.0 / 32.0),
        (113.0 / 32.0, 223.0 / 32.0),
        (4.0, 9.0),
    ];
    assert_segment("Kochanek-Bartels segment 1", &seg, &expected);
    assert_eq!(s.knots, vec![0.0, 1.0, 2.0, 3.0]);
}

#[test]
fn hermite_basis_at_one_half() {
    // H₀ = 2u³ − 3u² + 1 = 2/8 − 3/4 + 1 = 1/2;  H₁ = −2u³ + 3u² = 1/2;
    // H₂ = u³ − 2u² + u = 1/8 − 1/2 + 1/2 = 1/8;  H₃ = u³ − u² = −1/8.
    assert_eq!(hermite_basis(0.5), [0.5, 0.5, 0.125, -0.125]);
    // The derivatives at ½: H₀' = 6u² − 6u = −3/2, H₁' = 3/2, H₂' = 3u² − 4u + 1 = −1/4,
    // H₃' = 3u² − 2u = −1/4. With p₀ = (0,0), p₁ = (4,0), d₀ = (0,8), d₁ = (0,−8):
    // x(½) = ½(4,0) + ⅛(0,8) − ⅛(0,−8) = (2, 2); x'(½) = (3/2)(4,0) − ¼(0,8) − ¼(0,−8) = (6, 0).
    let h = HermiteSegment::new(
        Point::new(0.0, 0.0),
        Point::new(4.0, 0.0),
        Vec2::new(0.0, 8.0),
        Vec2::new(0.0, -8.0),
    )
    .unwrap();
    assert_eq!(h.eval(0.5), Point::new(2.0, 2.0));
    assert_eq!(h.deriv(0.5), Vec2::new(6.0, 0.0));
    // H₂' and H₃' agree at ½, so at ¼ as well: H₁ = −2/64 + 3/16 = 5/32, H₂ = 1/64 − 1/8 + 1/4
    // = 9/64, H₃ = 1/64 − 1/16 = −3/64; H₁' = −6/16 + 6/4 = 9/8, H₂' = 3/16 − 1 + 1 = 3/16,
    // H₃' = 3/16 − 1/2 = −5/16.
    // x(¼) = (5/32)(4,0) + (9/64)(0,8) − (3/64)(0,−8) = (5/8, 3/2);
    // x'(¼) = (9/8)(4,0) + (3/16)(0,8) − (5/16)(0,−8) = (9/2, 4).
    assert_eq!(
        hermite_basis(0.25),
        [27.0 / 32.0, 5.0 / 32.0, 9.0 / 64.0, -3.0 / 64.0]
    );
    assert_eq!(h.eval(0.25), Point::new(0.625, 1.5));
    assert_eq!(h.deriv(0.25), Vec2::new(4.5, 4.0));
}

#[test]
fn bezier_hermite_conversion_matrices_follow_from_the_bases() {
    // A cubic's Bézier points from its Hermite data [p₀, p₁, d₀, d₁] (b₁ = p₀ + d₀/3,
    // b₂ = p₁ − d₁/3): B = M_HZ · G, so β_H = β_Z · M_HZ.
    let third = 1.0 / 3.0;
    let m_hz: matrix::Mat4 = [
        [1.0, 0.0, 0.0, 0.0],
        [1.0, 0.0, third, 0.0],
        [0.0, 1.0, 0.0, -third],
        [0.0, 1.0, 0.0, 0.0],
    ];
    // The inverse: p₀ = b₀, p₁ = b₃, d₀ = 3(b₁ − b₀), d₁ = 3(b₃ − b₂); β_Z = β_H · M_ZH.
    let m_zh: matrix::Mat4 = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
        [-3.0, 3.0, 0.0, 0.0],
        [0.0, 0.0, -3.0, 3.0],
    ];
    let close = |a: &matrix::Mat4, b: &matrix::Mat4| {
        (0..4).all(|i| (0..4).all(|j| (a[i][j] - b[i][j]).abs() < 1e-15))
    };
    assert!(close(
        &matrix::mul(&matrix::BEZIER, &m_hz),
        &matrix::HERMITE
    ));
    assert!(close(
        &matrix::mul(&matrix::HERMITE, &m_zh),
        &matrix::BEZIER
    ));
    let identity = [
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ];
    assert!(close(&matrix::mul(&m_hz, &m_zh), &identity));
    // The library's conversion is the matrix's: p₀ = (1,2), p₁ = (7,5), d₀ = (3,−6), d₁ = (9,3)
    // give b₁ = (1,2) + (1,−2) = (2, 0) and b₂ = (7,5) − (3,1) = (4, 4).
    let h = HermiteSegment::new(
        Point::new(1.0, 2.0),
        Point::new(7.0, 5.0),
        Vec2::new(3.0, -6.0),
        Vec2::new(9.0, 3.0),
    )
    .unwrap();
    assert_eq!(
        h.to_bezier(),
        [
            Point::new(1.0, 2.0),
            Point::new(2.0, 0.0),
            Point::new(4.0, 4.0),
            Point::new(7.0, 5.0)
        ]
    );
}
