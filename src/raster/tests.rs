//! Exactness of the rasterizer against an independent computation, and robustness: every road
//! against the exact polygon reference of `tests/integration/exact.rs` (shared with the
//! integration tests), and the roads against one another.

#[path = "../../tests/integration/exact.rs"]
mod exact;
#[path = "../../tests/integration/fixtures.rs"]
mod fixtures;

use casteljau::geom::{Affine, Point};
use casteljau::path::PathEl;
use casteljau::path::{Path, PathBuilder};
use casteljau::raster::{
    fill_contours, fill_mask, winding_is_zero_or_one, BezierPiece, DenseRasterizer, FillRule,
    Rasterizer,
};
use proptest::prelude::*;

fn reference(poly: &[Point], rule: FillRule, w: usize, h: usize) -> Vec<f64> {
    exact::coverage(&[poly.to_vec()], rule, w, h, 1024)
}

fn polygon_path(poly: &[Point]) -> Path {
    let mut b = PathBuilder::new();
    b.move_to(poly[0].x, poly[0].y);
    for p in &poly[1..] {
        b.line_to(p.x, p.y);
    }
    b.close();
    b.finish().unwrap()
}

/// The first pixel more than 1/255 from the exact coverage, as a message.
fn off_by_more_than_one(got: &[u8], exact: &[f64], w: u32) -> Option<String> {
    got.iter().zip(exact).enumerate().find_map(|(i, (&g, &e))| {
        ((g as f64 - 255.0 * e).abs() > 1.0).then(|| {
            format!(
                "pixel ({}, {}): got {g}, exact {:.3}",
                i % w as usize,
                i / w as usize,
                255.0 * e
            )
        })
    })
}

fn check_exact(poly: &[Point], rule: FillRule, w: u32, h: u32) -> Result<(), String> {
    let mask = fill_mask(&polygon_path(poly), &Affine::IDENTITY, rule, w, h).unwrap();
    let r = reference(poly, rule, w as usize, h as usize);
    match off_by_more_than_one(&mask.data, &r, w) {
        Some(e) => Err(format!("{e} ({rule:?}, {poly:?})")),
        None => Ok(()),
    }
}

fn pt(range: f64) -> impl Strategy<Value = Point> {
    (-range * 0.2..range * 1.2, -range * 0.2..range * 1.2).prop_map(|(x, y)| Point::new(x, y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    #[test]
    fn random_polygons_are_exact(poly in prop::collection::vec(pt(24.0), 3..10), evenodd in any::<bool>()) {
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        if let Err(e) = check_exact(&poly, rule, 24, 24) {
            return Err(TestCaseError::fail(e));
        }
    }

    #[test]
    fn grid_snapped_polygons_are_exact(poly in prop::collection::vec((-2i32..34, -2i32..34), 3..12), evenodd in any::<bool>()) {
        // Quarter-pixel grid: horizontal edges, shared rows, coincident vertices.
        let poly: Vec<Point> = poly.iter().map(|&(x, y)| Point::new(x as f64 * 0.25 + 1.0, y as f64 * 0.25 + 1.0)).collect();
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        if let Err(e) = check_exact(&poly, rule, 12, 12) {
            return Err(TestCaseError::fail(e));
        }
    }

    /// Polygons of 24 to 48 random points cross themselves in most rows: path fills take the
    /// boundary of the inside (or the row rasterizer), never the per-pixel proof.
    #[test]
    fn polygons_crossing_all_over_are_exact(poly in prop::collection::vec(pt(24.0), 24..48), evenodd in any::<bool>()) {
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        if let Err(e) = check_exact(&poly, rule, 24, 24) {
            return Err(TestCaseError::fail(e));
        }
    }

    #[test]
    fn small_dense_polygons_are_exact(poly in prop::collection::vec(pt(4.0), 3..14), evenodd in any::<bool>()) {
        // Many edges per pixel: crossings and overlaps inside single pixels.
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        if let Err(e) = check_exact(&poly, rule, 4, 4) {
            return Err(TestCaseError::fail(e));
        }
    }
}

#[test]
fn overlapping_squares_are_exact_under_both_rules() {
    // Two overlapping squares, same orientation: winding 2 in the overlap, which must be
    // inside for non-zero and outside for even-odd, with exact edges at fractional positions.
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let mut b = PathBuilder::new();
        b.move_to(1.3, 1.3)
            .line_to(6.7, 1.3)
            .line_to(6.7, 6.7)
            .line_to(1.3, 6.7)
            .close();
        b.move_to(3.5, 3.5)
            .line_to(9.2, 3.5)
            .line_to(9.2, 9.2)
            .line_to(3.5, 9.2)
            .close();
        let path = b.finish().unwrap();
        let m = fill_mask(&path, &Affine::IDENTITY, rule, 10, 10).unwrap();
        let inside_overlap = m.get(5, 5);
        assert_eq!(
            inside_overlap,
            if rule == FillRule::NonZero { 255 } else { 0 }
        );
        assert_eq!(m.get(1, 1), (0.7f64 * 0.7 * 255.0).round() as u8);
    }
}

#[test]
fn horizontal_edge_between_clusters_regression() {
    // Found as DejaVu Sans '#' at 8 px: a horizontal bar edge lies between two column clusters
    // of a row, so the winding left of the second cluster changes part-way down the row.
    // Two overlapping bars with their horizontal edges inside one pixel row.
    let mut b = PathBuilder::new();
    b.move_to(0.5, 2.3)
        .line_to(7.5, 2.3)
        .line_to(7.5, 2.9)
        .line_to(0.5, 2.9)
        .close();
    b.move_to(2.2, 0.5)
        .line_to(2.6, 0.5)
        .line_to(2.6, 5.5)
        .line_to(2.2, 5.5)
        .close();
    b.move_to(5.2, 0.5)
        .line_to(5.6, 0.5)
        .line_to(5.6, 5.5)
        .line_to(5.2, 5.5)
        .close();
    let path = b.finish().unwrap();
    let m = fill_mask(&path, &Affine::IDENTITY, FillRule::NonZero, 8, 6).unwrap();
    // Pixel (3, 2): only the bar, 0.6 px tall: 153.
    assert_eq!(m.get(3, 2), 153);
    // Pixel (2, 2): the stem's 0.4 px wide column plus the bar's 0.6 × 0.6 beside it: 193.8.
    assert_eq!(m.get(2, 2), 194);
}

#[test]
fn crossing_in_one_pixel_regression() {
    // A bow-tie whose crossing lies inside pixel (1, 1): accumulation alone gives the average
    // winding there, not the area.
    let poly = [
        Point::new(0.0, 0.0),
        Point::new(3.0, 3.0),
        Point::new(3.0, 0.0),
        Point::new(0.0, 3.0),
    ];
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        check_exact(&poly, rule, 3, 3).unwrap();
    }
}

#[test]
fn a_boundary_refused_after_its_first_pieces_is_drawn_exactly() {
    // A triangle, then a square whose sloped lines are each crossed at their midpoints by two
    // thin bars: the boundary road has given the triangle's pieces to the image when the square
    // leaves it no ray to start from, so the image must be cleared and drawn another way.
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    let polys = vec![
        p(&[(7.0, 7.0), (9.5, 7.5), (8.0, 9.5)]),
        p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
        p(&[(3.0, 0.5), (3.0, 6.0), (3.5, 6.0), (3.5, 0.5)]),
        p(&[(0.5, 3.0), (6.0, 3.0), (6.0, 3.5), (0.5, 3.5)]),
    ];
    let mut b = PathBuilder::new();
    for poly in &polys {
        b.move_to(poly[0].x, poly[0].y);
        for q in &poly[1..] {
            b.line_to(q.x, q.y);
        }
        b.close();
    }
    let path = b.finish().unwrap();
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        for _ in 0..2 {
            // Twice: the second fill starts from what the first left.
            let m = fill_mask(&path, &Affine::IDENTITY, rule, 10, 10).unwrap();
            let r = exact::coverage(&polys, rule, 10, 10, 1024);
            if let Some(e) = off_by_more_than_one(&m.data, &r, 10) {
                panic!("{e} ({rule:?})");
            }
        }
    }
}

#[test]
fn a_crossing_path_reaching_far_out_is_exact() {
    // Crossings all over, and one vertex too far out for the boundary's grid: the row
    // rasterizer draws it, exactly.
    let mut poly: Vec<Point> = (0..40)
        .map(|k| {
            let a = (k * 17 % 40) as f64 * std::f64::consts::TAU / 40.0;
            Point::new(12.0 + 11.0 * a.cos(), 12.0 + 11.0 * a.sin())
        })
        .collect();
    poly.push(Point::new(3e8, 12.5));
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        check_exact(&poly, rule, 24, 24).unwrap();
    }
}

/// What a path far outside or huge covers, worked out by hand for every pixel of the image
/// (origin at the top left, y down): a constant, or the bowtie's right wedge.
#[derive(Clone, Copy, Debug)]
enum Expect {
    /// Every pixel covered this much (0 to 255).
    All(u8),
    /// `M -1e9 -1e9 L 1e9 1e9 L 1e9 -1e9 L -1e9 1e9 Z`: two triangles meeting at the origin,
    /// winding ±1; in the image the inside is `y < x`: pixels right of the diagonal are full,
    /// those on it half, those left of it empty (both rules).
    RightOfDiagonal,
    /// A small polygon, inside or outside the image by its size: the independent reference.
    Reference(&'static [(f64, f64)]),
}

impl Expect {
    /// The expected coverage of every pixel of a `w × h` image, 0 to 255.
    fn pixels(self, rule: FillRule, w: u32, h: u32) -> Vec<f64> {
        match self {
            Expect::All(v) => vec![v as f64; (w * h) as usize],
            Expect::RightOfDiagonal => (0..w * h)
                .map(|i| match (i % w).cmp(&(i / w)) {
                    core::cmp::Ordering::Greater => 255.0,
                    core::cmp::Ordering::Equal => 127.5,
                    core::cmp::Ordering::Less => 0.0,
                })
                .collect(),
            Expect::Reference(poly) => {
                let poly: Vec<Point> = poly.iter().map(|&(x, y)| Point::new(x, y)).collect();
                reference(&poly, rule, w as usize, h as usize)
                    .iter()
                    .map(|c| 255.0 * c)
                    .collect()
            }
        }
    }
}

/// The hand-worked cases: squares around the image (full), a cubic from (1e9, 1e9) out to
/// ±1e10 and back to (1e9, −1e9), closed by the line x = 1e9 (it crosses rows 0 to 1000 at
/// x ≈ 5.69·10⁷, worked out with 50-digit arithmetic: the image is outside, empty), a 1e30 arch
/// over the line y = 0 (its top at y = 7.5·10²⁹: the image is inside, full), shapes beside the
/// image or inside it by its size (the reference) and zero-area shapes (empty).
const FAR_AND_HUGE: [(&str, Expect); 10] = [
    (
        "M -1e30 -1e30 L 1e30 -1e30 L 1e30 1e30 L -1e30 1e30 Z",
        Expect::All(255),
    ),
    (
        "M -1e9 -1e9 L 1e9 -1e9 L 1e9 1e9 L -1e9 1e9 Z",
        Expect::All(255),
    ),
    (
        "M 1e9 1e9 C 1e10 1e10 -1e10 1e10 1e9 -1e9 Z",
        Expect::All(0),
    ),
    (
        "M -1e30 0 C 1e30 1e30 -1e30 1e30 1e30 0 Z",
        Expect::All(255),
    ),
    (
        "M -1e9 -1e9 L 1e9 1e9 L 1e9 -1e9 L -1e9 1e9 Z",
        Expect::RightOfDiagonal,
    ),
    (
        "M 500 500 L 600 500 L 600 600 Z",
        Expect::Reference(&[(500.0, 500.0), (600.0, 500.0), (600.0, 600.0)]),
    ),
    ("M -50 -50 L -40 -50 L -40 -40 Z", Expect::All(0)),
    ("M 5 5 L 5 5 L 5 5 Z", Expect::All(0)),
    ("M 2 2 L 8 2.0000001 L 2 2.0000002 Z", Expect::All(0)),
    ("M 0 0 L 10 10 L 0 0 Z", Expect::All(0)),
];

/// Fills each hand-worked case into `w × h` with both rules; every pixel within 1/255.
fn check_far_and_huge(w: u32, h: u32) {
    for (d, expect) in FAR_AND_HUGE {
        let p = Path::from_svg(d).unwrap();
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let m = fill_mask(&p, &Affine::IDENTITY, rule, w, h).unwrap();
            assert_eq!(m.data.len(), (w * h) as usize, "{d}");
            for (i, (&v, &e)) in m.data.iter().zip(&expect.pixels(rule, w, h)).enumerate() {
                let (x, y) = (i as u32 % w, i as u32 / w);
                assert!(
                    (v as f64 - e).abs() <= 1.0,
                    "{d} ({rule:?}) in {w} × {h}: pixel ({x}, {y}) is {v}, expected {e}"
                );
            }
        }
    }
}

#[test]
fn paths_far_outside_and_huge_do_not_panic_or_leak() {
    check_far_and_huge(16, 16);
}

#[test]
fn paths_far_outside_and_huge_in_images_of_many_bands() {
    // As above, in images whose fills keep their lines for bands of 2^17 pixels: 800 × 800
    // (proved paths) and 1200 × 1000 (the boundary of the inside too).
    check_far_and_huge(800, 800);
    check_far_and_huge(1200, 1000);
}

#[test]
fn a_huge_triangle_cuts_the_image_along_its_edge() {
    // Its top edge is the line y = x/2 + 4, given by end points 1e9 px away: cut at the
    // image's border and projected, it must still cut every pixel where the line does (clamping
    // the end points instead would draw y = x).
    let p = Path::from_svg("M -1e9 -499999996 L 1e9 500000004 L -1e9 1e9 Z").unwrap();
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let m = fill_mask(&p, &Affine::IDENTITY, rule, 16, 16).unwrap();
        for y in 0..16u32 {
            for x in 0..16u32 {
                // The part of the pixel below the line, by the midpoint rule over 1000 strips
                // (exact to 1e-6 for a straight line).
                let area: f64 = (0..1000)
                    .map(|k| {
                        let u = x as f64 + (k as f64 + 0.5) / 1000.0;
                        (y as f64 + 1.0 - (u / 2.0 + 4.0)).clamp(0.0, 1.0) / 1000.0
                    })
                    .sum();
                let got = m.get(x, y) as f64;
                assert!(
                    (got - 255.0 * area).abs() <= 1.0,
                    "({x}, {y}): {got}, want {:.1}",
                    255.0 * area
                );
            }
        }
    }
}

#[test]
fn open_contours_leaving_the_image_close_as_the_row_rasterizer_closes_them() {
    // No `Z`: the closing line runs outside the image from one side to another, and must be
    // cut and projected like every other line (a chord between the clamped ends would not do).
    for d in [
        "M -5 3 L 12 -6 L 21 9 L 6 25",
        "M 8 -10 L 30 8 L 8 30 L -12 8",
        "M -5 3 L 12 -6 L 21 9 L 6 25 M 2 2 L 6 2 L 4 6",
    ] {
        let p = Path::from_svg(d).unwrap();
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = fill_mask(&p, &Affine::IDENTITY, rule, 16, 16).unwrap().data;
            let mut r = Rasterizer::new(16, 16).unwrap();
            r.add_path(&p, &Affine::IDENTITY, 0.005).unwrap();
            let want = r.mask(rule).unwrap().data;
            let (off, x, y) = max_diff(&got, &want, 16);
            assert!(off <= 1, "{d} {rule:?}: off by {off} at ({x}, {y})");
        }
    }
}

#[test]
fn closing_line_that_gives_the_band_up_regression() {
    // A line there and back (zero area): only its implicit closing line makes most rows
    // unproved. The band was given up while that line was being added, after the path had
    // been handed over, so its last pieces were dropped and row 13 came out 26 instead of 0.
    let p =
        Path::from_svg("M -1.3886489032477625 14.794792760953177 L 21.536907843975605 0").unwrap();
    let m = fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 7, 14).unwrap();
    assert!(m.data.iter().all(|&v| v == 0), "{:?}", m.data);
}

#[test]
fn a_row_callback_that_panics_leaves_no_trace_in_the_next_fill() {
    // The per-thread dense buffers are cleared as the sweep reads them; a callback that
    // panics halfway must not leave the rest of its image in the next one.
    let p = Path::from_svg("M 2 1 L 30 4 L 26 29 L 3 25 Z").unwrap();
    let first = fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 32, 32).unwrap();
    let caught = std::panic::catch_unwind(|| {
        casteljau::raster::fill_path_rows(
            &p,
            &Affine::IDENTITY,
            FillRule::NonZero,
            0.005,
            32,
            32,
            |y, _, _| assert!(y < 10, "stop"),
        )
    });
    assert!(caught.is_err());
    // A small triangle in the top rows: nothing may show below it.
    let q = Path::from_svg("M 5 2 L 9 2 L 9 5 Z").unwrap();
    let small = fill_mask(&q, &Affine::IDENTITY, FillRule::NonZero, 32, 32).unwrap();
    assert!(
        small.data[6 * 32..].iter().all(|&v| v == 0),
        "stale coverage"
    );
    assert!(small.data[..6 * 32].contains(&255));
    assert_eq!(
        fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 32, 32).unwrap(),
        first
    );
}

#[test]
fn points_that_overflow_under_the_transform_are_an_error() {
    let p = Path::from_svg("M 0 0 L 1e300 0 L 0 1e300 Z").unwrap();
    let t = Affine::scale(1e10, 1e10);
    assert_eq!(
        fill_mask(&p, &t, FillRule::NonZero, 8, 8),
        Err(casteljau::raster::RasterError::NonFinite)
    );
    let mut px = casteljau::image::Pixmap::new(8, 8).unwrap();
    assert!(px
        .fill_path(
            &p,
            &casteljau::image::Paint::default(),
            FillRule::NonZero,
            &t,
            None
        )
        .is_err());
}

#[test]
fn a_huge_image_of_a_small_shape_needs_only_row_buffers() {
    // 20000 × 20000 would be 1.6 GB of f32 cells for a dense accumulator; the rasterizer only
    // holds one row, and the callback sees only the rows that are covered.
    let mut r = Rasterizer::new(20000, 20000).unwrap();
    let p = Path::from_svg("M 10000 10000 L 10010 10000 L 10010 10010 Z").unwrap();
    r.add_path(&p, &Affine::IDENTITY, 0.1).unwrap();
    let mut rows = 0;
    let mut area = 0u64;
    r.rasterize(FillRule::NonZero, |_, _, cov| {
        rows += 1;
        area += cov.iter().map(|&c| c as u64).sum::<u64>();
    });
    assert_eq!(rows, 10);
    assert!((area as f64 / 255.0 - 50.0).abs() < 0.5, "{area}");
}

#[test]
fn output_is_identical_between_runs() {
    let p = Path::from_svg("M 3 3 C 30 -10 40 50 10 40 Q -5 30 3 3 Z M 10 10 L 20 12 L 12 20 Z")
        .unwrap();
    let a = fill_mask(&p, &Affine::rotate(0.3), FillRule::EvenOdd, 48, 48).unwrap();
    for _ in 0..3 {
        assert_eq!(
            fill_mask(&p, &Affine::rotate(0.3), FillRule::EvenOdd, 48, 48).unwrap(),
            a
        );
    }
}

#[test]
fn zero_size_is_an_error() {
    let p = Path::from_svg("M 0 0 L 1 1 L 0 1 Z").unwrap();
    assert!(fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 0, 5).is_err());
    assert!(fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 70000, 5).is_err());
    assert!(fill_mask(
        &p,
        &Affine([f64::NAN, 0.0, 0.0, 1.0, 0.0, 0.0]),
        FillRule::NonZero,
        5,
        5
    )
    .is_err());
}

#[test]
fn rows_of_many_crossing_curves_regression() {
    // Found with the path-fill benchmark: a random closed path of many cubics makes each row
    // one cluster of hundreds of crossing pieces, which the exact sweep once handled in time
    // that grew with the cube of the row's pieces. Now large clusters go a column at a time;
    // the result must still be exact (against the independent reference, for the polyline).
    let mut r = fixtures::unit_floats(0x9E37_79B9_7F4A_7C15);
    let mut b = PathBuilder::new();
    b.move_to(16.0, 16.0);
    for _ in 0..60 {
        let mut p = || 32.0 * r();
        let (a, c, d, e, f, g) = (p(), p(), p(), p(), p(), p());
        b.cubic_to(a, c, d, e, f, g);
    }
    b.close();
    let path = b.finish().unwrap();
    // Flatten once, coarsely, and rasterize that polygon: the comparison is then exact.
    let mut poly: Vec<Point> = Vec::new();
    casteljau::flatten::flatten(&path, 0.05, |el| match el {
        casteljau::path::PathEl::MoveTo(p) | casteljau::path::PathEl::LineTo(p) => poly.push(p),
        _ => {}
    });
    assert!(poly.len() > 300, "{}", poly.len());
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        check_exact(&poly, rule, 32, 32).unwrap();
    }
}

/// Polygons through the dense rasterizer (every point inside the image), against the exact
/// reference under the non-zero rule. Returns whether the per-pixel proof held.
fn check_dense(polys: &[Vec<Point>], w: u32, h: u32) -> Result<bool, String> {
    check_dense_rule(polys, w, h, FillRule::NonZero)
}

fn rule_of(evenodd: bool) -> FillRule {
    if evenodd {
        FillRule::EvenOdd
    } else {
        FillRule::NonZero
    }
}

fn check_dense_rule(polys: &[Vec<Point>], w: u32, h: u32, rule: FillRule) -> Result<bool, String> {
    let mut d = DenseRasterizer::new();
    d.begin_with_rule(w, h, rule);
    for poly in polys {
        d.move_to(poly[0]);
        for &p in &poly[1..] {
            d.line_to(p);
        }
    }
    let mut out = vec![0u8; (w * h) as usize];
    let proved = d.finish(&mut out);
    let r = exact::coverage(polys, rule, w as usize, h as usize, 1024);
    match off_by_more_than_one(&out, &r, w) {
        Some(e) => Err(format!("{e} (proved {proved}, {rule:?}, {polys:?})")),
        None => Ok(proved),
    }
}

fn inside(range: f64) -> impl Strategy<Value = Point> {
    (0.0..range, 0.0..range).prop_map(|(x, y)| Point::new(x, y))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]

    #[test]
    fn dense_rasterizer_is_exact_on_overlapping_polygons(
        polys in prop::collection::vec(prop::collection::vec(inside(24.0), 3..9), 1..4),
        evenodd in any::<bool>()
    ) {
        if let Err(e) = check_dense_rule(&polys, 24, 24, rule_of(evenodd)) {
            return Err(TestCaseError::fail(e));
        }
    }

    #[test]
    fn dense_rasterizer_is_exact_on_many_edges_per_pixel(
        polys in prop::collection::vec(prop::collection::vec(inside(4.0), 3..12), 1..3),
        evenodd in any::<bool>()
    ) {
        if let Err(e) = check_dense_rule(&polys, 4, 4, rule_of(evenodd)) {
            return Err(TestCaseError::fail(e));
        }
    }

    #[test]
    fn path_fills_match_the_row_rasterizer(
        subpaths in prop::collection::vec((prop::collection::vec(pt(20.0), 2..8), any::<bool>()), 1..4),
        evenodd in any::<bool>(),
        w in 1u32..24, h in 1u32..24
    ) {
        // Every road of `fill_mask` (proved, per pixel, given up, crossings) against the row
        // rasterizer on the same lines: open and closed subpaths, partly outside the image.
        let mut b = PathBuilder::new();
        for (pts, close) in &subpaths {
            b.move_to(pts[0].x, pts[0].y);
            for q in &pts[1..] {
                b.line_to(q.x, q.y);
            }
            if *close {
                b.close();
            }
        }
        let p = b.finish().unwrap();
        let rule = rule_of(evenodd);
        let got = fill_mask(&p, &Affine::IDENTITY, rule, w, h).unwrap().data;
        let mut r = Rasterizer::new(w, h).unwrap();
        r.add_path(&p, &Affine::IDENTITY, 0.005).unwrap();
        let want = r.mask(rule).unwrap().data;
        let (off, x, y) = max_diff(&got, &want, w);
        prop_assert!(off <= 1, "off by {off} at ({x}, {y})");
    }

    #[test]
    fn curved_path_fills_match_the_row_rasterizer(
        subpaths in prop::collection::vec((pt(20.0), prop::collection::vec((pt(20.0), pt(20.0), pt(20.0)), 1..4)), 1..3),
        evenodd in any::<bool>(),
        w in 1u32..24, h in 1u32..24
    ) {
        // The same with cubics: the two flatteners' polylines differ, each within 0.0005 px of
        // the curves, so a pixel differs by at most 2 × 0.0005 × the curve's length in it
        // (under 0.4/255 for the few pixels of length in these curves) plus rounding.
        let mut b = PathBuilder::new();
        for (start, cubics) in &subpaths {
            b.move_to(start.x, start.y);
            for (c1, c2, e) in cubics {
                b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
            }
            b.close();
        }
        let p = b.finish().unwrap();
        let rule = rule_of(evenodd);
        let tol = 0.0005;
        let got = casteljau::raster::fill_mask_with_tolerance(&p, &Affine::IDENTITY, rule, w, h, tol)
            .unwrap()
            .data;
        let mut r = Rasterizer::new(w, h).unwrap();
        r.add_path(&p, &Affine::IDENTITY, tol).unwrap();
        let want = r.mask(rule).unwrap().data;
        let (off, x, y) = max_diff(&got, &want, w);
        prop_assert!(off <= 2, "off by {off} at ({x}, {y})");
    }

    #[test]
    fn dense_rasterizer_is_exact_with_lines_outside_the_image(
        polys in prop::collection::vec(prop::collection::vec(pt(16.0), 3..9), 1..3),
        evenodd in any::<bool>()
    ) {
        // Lines leaving the image are cut at its border and projected onto it.
        if let Err(e) = check_dense_rule(&polys, 16, 16, rule_of(evenodd)) {
            return Err(TestCaseError::fail(e));
        }
    }

    #[test]
    fn dense_rasterizer_proves_convex_polygons(
        cx in 6.0..18.0f64, cy in 6.0..18.0f64, r in 2.0..5.5f64, n in 3usize..40, phase in 0.0..1.0f64
    ) {
        // Convex and alone: every pixel holds one monotone chain (or the start's wrap), so the
        // dense pass must prove it, not fall back. (Below r = 2 one pixel can hold all three
        // sides of a triangle, a chain turning a full circle, which no per-pixel proof takes;
        // such a pixel is computed on its own, and exactness is checked either way.)
        let poly: Vec<Point> = (0..n)
            .map(|i| {
                let a = (i as f64 + phase) / n as f64 * std::f64::consts::TAU;
                Point::new(cx + r * a.cos(), cy + r * a.sin())
            })
            .collect();
        match check_dense(&[poly], 24, 24) {
            Ok(proved) => prop_assert!(proved, "a convex polygon fell back"),
            Err(e) => return Err(TestCaseError::fail(e)),
        }
    }
}

/// A circle as four cubic arcs (clockwise or not), as Bézier pieces.
fn circle_pieces(cx: f64, cy: f64, r: f64, ccw: bool) -> Vec<BezierPiece> {
    let k = 0.552_284_749_831 * r;
    let pts = [
        [
            (cx + r, cy),
            (cx + r, cy + k),
            (cx + k, cy + r),
            (cx, cy + r),
        ],
        [
            (cx, cy + r),
            (cx - k, cy + r),
            (cx - r, cy + k),
            (cx - r, cy),
        ],
        [
            (cx - r, cy),
            (cx - r, cy - k),
            (cx - k, cy - r),
            (cx, cy - r),
        ],
        [
            (cx, cy - r),
            (cx + k, cy - r),
            (cx + r, cy - k),
            (cx + r, cy),
        ],
    ];
    let mut v: Vec<BezierPiece> = pts.iter().map(|p| BezierPiece { pts: *p, n: 4 }).collect();
    if ccw {
        v.reverse();
        for p in &mut v {
            p.pts.reverse();
        }
    }
    v
}

fn contours_path(contours: &[Vec<BezierPiece>]) -> Path {
    let mut b = PathBuilder::new();
    for c in contours {
        b.move_to(c[0].pts[0].0, c[0].pts[0].1);
        for p in c {
            let q = p.pts;
            b.cubic_to(q[1].0, q[1].1, q[2].0, q[2].1, q[3].0, q[3].1);
        }
        b.close();
    }
    b.finish().unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    #[test]
    fn whole_outline_proof_is_sound(
        circles in prop::collection::vec((4.0..28.0f64, 4.0..28.0f64, 0.4..4.0f64, any::<bool>()), 1..6)
    ) {
        // Circles that may nest, touch or overlap, either way round: whenever the proof holds,
        // raw accumulation must give the exact area (within the flattening), and when it does
        // not, the checked paths must.
        let contours: Vec<Vec<BezierPiece>> =
            circles.iter().map(|&(x, y, r, ccw)| circle_pieces(x, y, r, ccw)).collect();
        let (mask, _proved) = fill_contours(&contours, 32, 32, 0.005, &mut casteljau::raster::Scratch::new()).unwrap();
        let mut polys: Vec<Vec<Point>> = Vec::new();
        casteljau::flatten::flatten(&contours_path(&contours), 1e-4, |el| match el {
            PathEl::MoveTo(p) => polys.push(vec![p]),
            PathEl::LineTo(p) => polys.last_mut().unwrap().push(p),
            _ => {}
        });
        let exact = exact::coverage(&polys, FillRule::NonZero, 32, 32, 256);
        for (i, (&got, &want)) in mask.data.iter().zip(&exact).enumerate() {
            let err = (got as f64 - 255.0 * want).abs();
            prop_assert!(err <= 3.0, "pixel ({}, {}): got {got}, exact {:.2}", i % 32, i / 32, 255.0 * want);
        }
    }
}

#[test]
fn whole_outline_proof_holds_for_a_ring_and_fails_for_overlaps() {
    let ring = vec![
        circle_pieces(16.0, 16.0, 10.0, false),
        circle_pieces(16.0, 16.0, 9.0, true),
    ];
    let (_, proved) =
        fill_contours(&ring, 32, 32, 0.005, &mut casteljau::raster::Scratch::new()).unwrap();
    assert!(proved, "a thin ring must be proved after splitting");
    assert!(
        !winding_is_zero_or_one(&ring),
        "the ring's hulls overlap before splitting"
    );
    let same = vec![
        circle_pieces(16.0, 16.0, 10.0, false),
        circle_pieces(16.0, 16.0, 9.0, false),
    ];
    let (_, proved) =
        fill_contours(&same, 32, 32, 0.005, &mut casteljau::raster::Scratch::new()).unwrap();
    assert!(
        !proved,
        "nested circles of one orientation have winding 2 inside"
    );
    let overlap = vec![
        circle_pieces(12.0, 16.0, 6.0, false),
        circle_pieces(19.0, 16.0, 6.0, false),
    ];
    let (_, proved) = fill_contours(
        &overlap,
        32,
        32,
        0.005,
        &mut casteljau::raster::Scratch::new(),
    )
    .unwrap();
    assert!(!proved);
}

/// The largest difference between two masks, and where.
fn max_diff(a: &[u8], b: &[u8], w: u32) -> (u8, u32, u32) {
    let (i, d) = a
        .iter()
        .zip(b)
        .map(|(&x, &y)| x.abs_diff(y))
        .enumerate()
        .max_by_key(|&(_, d)| d)
        .unwrap_or((0, 0));
    (d, i as u32 % w, i as u32 / w)
}

#[test]
fn fills_larger_than_a_band_match_the_row_rasterizer() {
    // Three bands of dense buffers. The shapes cross the bands' edges and leave the image on
    // every side; the star crosses itself everywhere (its bands go to the row rasterizer).
    let (w, h) = (1500u32, 1400u32);
    assert!((w * h) as usize > 2 * casteljau::raster::BAND_PIXELS);
    let polygon = |pts: &[Point]| polygon_path(pts);
    let ngon: Vec<Point> = (0..200)
        .map(|i| {
            let a = i as f64 / 200.0 * std::f64::consts::TAU;
            Point::new(150.0 + 700.0 * a.cos(), 650.0 + 700.0 * a.sin())
        })
        .collect();
    let star: Vec<Point> = (0..7)
        .map(|i| {
            let a = (i * 3 % 7) as f64 / 7.0 * std::f64::consts::TAU;
            Point::new(750.0 + 800.0 * a.cos(), 700.0 + 800.0 * a.sin())
        })
        .collect();
    let row = |p: &Path, rule| {
        let mut r = Rasterizer::new(w, h).unwrap();
        r.add_path(p, &Affine::IDENTITY, 0.005).unwrap();
        r.mask(rule).unwrap().data
    };
    // Two overlapping 100-gons: the proof fails on a few pairs, so each band proves its pixels
    // one by one and computes the few where the outlines cross.
    let ring = |cx: f64, cy: f64, r: f64| -> Vec<Point> {
        (0..100)
            .map(|i| {
                let a = i as f64 / 100.0 * std::f64::consts::TAU;
                Point::new(cx + r * a.cos(), cy + r * a.sin())
            })
            .collect()
    };
    let mut b = PathBuilder::new();
    for poly in [ring(600.0, 700.0, 500.0), ring(900.0, 650.0, 400.0)] {
        b.move_to(poly[0].x, poly[0].y);
        for q in &poly[1..] {
            b.line_to(q.x, q.y);
        }
        b.close();
    }
    let overlap = b.finish().unwrap();
    for (name, p, rule) in [
        ("overlap", overlap.clone(), FillRule::NonZero),
        ("overlap", overlap, FillRule::EvenOdd),
        ("200-gon", polygon(&ngon), FillRule::NonZero),
        ("200-gon", polygon(&ngon), FillRule::EvenOdd),
        ("star", polygon(&star), FillRule::NonZero),
        ("star", polygon(&star), FillRule::EvenOdd),
    ] {
        let got = fill_mask(&p, &Affine::IDENTITY, rule, w, h).unwrap().data;
        // Same lines, both exact: rounding only.
        let (d, x, y) = max_diff(&got, &row(&p, rule), w);
        assert!(d <= 1, "{name} {rule:?}: off by {d} at ({x}, {y})");
    }
    // Curves: the two flatteners' polylines differ, each within 0.005 px of the curve, so a
    // pixel's area differs by at most 2 × 0.005 × √2 (the longest boundary in a pixel), 3.6/255.
    let circle = casteljau::image::draw::circle_path(Point::new(-100.0, 1300.0), 900.0).unwrap();
    let got = fill_mask(&circle, &Affine::IDENTITY, FillRule::NonZero, w, h).unwrap();
    let (d, x, y) = max_diff(&got.data, &row(&circle, FillRule::NonZero), w);
    assert!(d <= 4, "circle: off by {d} at ({x}, {y})");
    assert!(got.data.contains(&255) && got.data.contains(&0));
}

#[test]
fn a_random_path_crossing_itself_everywhere_matches_the_row_rasterizer() {
    // The paths bench's random path: 200 cubics with control points anywhere in the image,
    // 17,674 crossings, filled through the boundary of its inside (its cubics cut into
    // pieces of their own chord counts) against the row rasterizer's adaptive flattening. Both
    // polylines lie within 0.005 px of the curves; 2/255 apart at most where measured, 3/255
    // allowed.
    for s in [256u32, 700] {
        let cubics = fixtures::random_cubics(s as f64);
        let mut b = PathBuilder::new();
        b.move_to(cubics[0][0].x, cubics[0][0].y);
        for [_, c1, c2, e] in cubics {
            b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
        }
        let path = b.finish().unwrap();
        let got = fill_mask(&path, &Affine::IDENTITY, FillRule::NonZero, s, s)
            .unwrap()
            .data;
        let mut r = Rasterizer::new(s, s).unwrap();
        r.add_path(&path, &Affine::IDENTITY, 0.005).unwrap();
        let want = r.mask(FillRule::NonZero).unwrap().data;
        let (off, x, y) = max_diff(&got, &want, s);
        assert!(off <= 3, "{s} px: off by {off} at ({x}, {y})");
        // Mostly covered, not empty (a fill that gave up would be far off anyway).
        let ink: u64 = got.iter().map(|&v| v as u64).sum();
        assert!(ink > (s as u64 * s as u64) * 255 / 2, "{s} px: {ink}");
    }
}

#[test]
fn pixmaps_new_given_and_over_huge_pages_fill_alike() {
    // 2048 × 1536 RGBA (12 MiB): `Pixmap::new` writes its rows as the fill reaches them,
    // `from_data` is filled in place, and a mask drawn onto given memory takes a third road.
    // At 4096 × 2304 (36 MiB) `Pixmap::new` zeroes the memory when made and `fill_path`
    // advises the rows of a shape this large as wanting huge pages (feature `huge-pages`).
    // The same pixels on every road.
    let p = Path::from_svg("M 100 700 C 600 -300 1500 1800 1950 300 L 1000 1500 Z").unwrap();
    let paint = casteljau::image::Paint::default();
    for (w, h) in [(2048, 1536), (4096, 2304)] {
        let mut a = casteljau::image::Pixmap::new(w, h).unwrap();
        let plain = vec![0u8; w as usize * h as usize * 4];
        let mut b = casteljau::image::Pixmap::from_data(w, h, plain.clone()).unwrap();
        let mut c = casteljau::image::Pixmap::from_data(w, h, plain).unwrap();
        let rule = FillRule::NonZero;
        a.fill_path(&p, &paint, rule, &Affine::IDENTITY, None)
            .unwrap();
        b.fill_path(&p, &paint, rule, &Affine::IDENTITY, None)
            .unwrap();
        let m = fill_mask(&p, &Affine::IDENTITY, rule, w, h).unwrap();
        c.draw_mask(&m, 0, 0, casteljau::Color::BLACK, paint.blend);
        assert!(a.data() == b.data(), "{w} × {h}");
        assert!(a.data() == c.data(), "{w} × {h}");
        // The fill covers a good part of it, with partly covered edges.
        let alpha: Vec<u8> = a.data().iter().skip(3).step_by(4).copied().collect();
        assert!(alpha.iter().filter(|&&v| v == 255).count() > 500_000);
        assert!(alpha.iter().any(|&v| v > 0 && v < 255));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// A new pixmap (its pixels written as fills reach them: row by row in small images,
    /// appended from 2 MiB on) ends up with the same bytes as one given zeros and filled in
    /// place, after one to three fills of random polygons (crossing themselves or not, parts
    /// outside) in random colours, opaque or not, under either rule and in either blend space.
    #[test]
    fn new_pixmaps_fill_as_given_zeros_do(
        (w, h) in prop_oneof![(16u32..300, 16u32..300), (740u32..1100, 720u32..760)],
        shapes in prop::collection::vec(
            (
                prop::collection::vec((-0.2f64..1.2, -0.2f64..1.2), 3..12),
                any::<bool>(),
                any::<bool>(),
                (any::<u8>(), 1u8..=255),
            ),
            1..4,
        ),
    ) {
        use casteljau::image::{BlendSpace, Color, Paint, Pixmap};
        let mut a = Pixmap::new(w, h).unwrap();
        let mut b = Pixmap::from_data(w, h, vec![0; w as usize * h as usize * 4]).unwrap();
        for (pts, evenodd, linear, (c, alpha)) in &shapes {
            let poly: Vec<Point> =
                pts.iter().map(|&(x, y)| Point::new(x * w as f64, y * h as f64)).collect();
            let paint = Paint {
                blend: if *linear { BlendSpace::Linear } else { BlendSpace::Srgb },
                ..Paint::solid(Color::rgba(*c, c.wrapping_mul(7), 200, if *alpha > 128 { 255 } else { *alpha }))
            };
            let rule = if *evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
            let p = polygon_path(&poly);
            a.fill_path(&p, &paint, rule, &Affine::IDENTITY, None).unwrap();
            b.fill_path(&p, &paint, rule, &Affine::IDENTITY, None).unwrap();
        }
        prop_assert!(a.data() == b.data(), "{} × {}", w, h);
    }
}

/// A sink that asks for runs of at least `run_min` pixels and assembles what it is given,
/// counting runs shorter than that and pixels given twice.
struct RunRecorder {
    w: usize,
    img: Vec<u8>,
    given: Vec<bool>,
    run_min: usize,
    runs: usize,
    short_runs: usize,
    twice: usize,
}

impl RunRecorder {
    fn new(w: u32, h: u32, run_min: usize) -> RunRecorder {
        let n = w as usize * h as usize;
        RunRecorder {
            w: w as usize,
            img: vec![0; n],
            given: vec![false; n],
            run_min,
            runs: 0,
            short_runs: 0,
            twice: 0,
        }
    }
    fn put(&mut self, y: u32, x: usize, v: u8) {
        let i = y as usize * self.w + x;
        self.twice += self.given[i] as usize;
        self.given[i] = true;
        self.img[i] = v;
    }
}

impl casteljau::raster::RowSink for RunRecorder {
    fn span(&mut self, y: u32, x0: u32, cov: &[u8]) {
        for (k, &v) in cov.iter().enumerate() {
            self.put(y, x0 as usize + k, v);
        }
    }
    fn run(&mut self, y: u32, x0: u32, len: u32, cov: u8) {
        self.runs += 1;
        self.short_runs += ((len as usize) < self.run_min) as usize;
        for k in 0..len as usize {
            self.put(y, x0 as usize + k, cov);
        }
    }
    fn run_min(&self) -> usize {
        self.run_min
    }
}

/// Whatever run length a sink asks for, it gets the same pixels, each once, and no run shorter
/// than it asked for: on the proved road (a circle), the boundary road (the paths bench's star
/// under even-odd and its random path), in bands (1,100 px) and through the row rasterizer.
#[test]
fn a_sink_gets_the_same_pixels_whatever_run_length_it_asks_for() {
    let star = |s: f64| {
        let mut b = PathBuilder::new();
        for k in 0..64 {
            let a = (k * 27 % 64) as f64 * std::f64::consts::TAU / 64.0;
            let (x, y) = (0.5 * s + 0.45 * s * a.cos(), 0.5 * s + 0.45 * s * a.sin());
            if k == 0 {
                b.move_to(x, y)
            } else {
                b.line_to(x, y)
            };
        }
        b.close();
        b.finish().unwrap()
    };
    let random = |s: f64| {
        let cubics = fixtures::random_cubics(s);
        let mut b = PathBuilder::new();
        b.move_to(cubics[0][0].x, cubics[0][0].y);
        for [_, c1, c2, e] in cubics {
            b.cubic_to(c1.x, c1.y, c2.x, c2.y, e.x, e.y);
        }
        b.close();
        b.finish().unwrap()
    };
    let circle = |s: f64| {
        casteljau::image::draw::circle_path(Point::new(0.5 * s, 0.5 * s), 0.4 * s).unwrap()
    };
    let t = Affine::IDENTITY;
    for s in [256u32, 1100] {
        let sf = s as f64;
        let shapes = [
            ("circle", circle(sf), FillRule::NonZero),
            ("star", star(sf), FillRule::EvenOdd),
            ("random", random(sf), FillRule::NonZero),
        ];
        for (name, path, rule) in &shapes {
            let draw = |run_min: usize, rows: bool| {
                let mut rec = RunRecorder::new(s, s, run_min);
                if rows {
                    let mut r = Rasterizer::new(s, s).unwrap();
                    r.add_path(path, &t, 0.005).unwrap();
                    r.rasterize_into(*rule, &mut rec);
                } else {
                    casteljau::raster::fill_path_into(path, &t, *rule, 0.005, s, s, &mut rec)
                        .unwrap();
                }
                rec
            };
            for rows in [false, true] {
                if rows && s > 256 {
                    continue;
                }
                let base = draw(16, rows);
                assert!(base.runs > 0, "{name} at {s} px gives runs");
                for run_min in [1, 64, 1 << 20] {
                    let got = draw(run_min, rows);
                    let at = format!("{name} at {s} px, rows {rows}, runs of {run_min}");
                    assert_eq!(got.twice, 0, "{at}: a pixel given twice");
                    assert_eq!(got.short_runs, 0, "{at}: a run shorter than asked for");
                    assert!(got.img == base.img, "{at}: other pixels");
                    // The stretches of one value are the same whatever is asked; the longer
                    // the runs asked for, the fewer of them are runs.
                    match run_min {
                        1 => assert!(got.runs >= base.runs, "{at}: no fewer runs"),
                        64 => assert!(got.runs <= base.runs, "{at}: no more runs"),
                        _ => assert_eq!(got.runs, 0, "{at}: no stretch is that long"),
                    }
                }
            }
        }
    }
}

/// Circles and a rotated ellipse from SVG arcs, scaled up, within 3/255 of their exact
/// coverage in every pixel (polygons of 2,000 sides, 1.5 · 10⁻⁴ px inside at most, through
/// `exact::coverage`). svgtypes cut arcs into cubics within 0.1 path units: the first circle was
/// 7/255 off, the second 15/255.
#[test]
fn svg_arcs_are_within_three_levels_of_their_exact_coverage() {
    let n = 2_000;
    for (r, ry, rot, s) in [
        (100.0, 100.0, 0.0f64, 1.0),
        (30.0, 30.0, 0.0, 4.0),
        (60.0, 25.0, 30.0, 2.0),
    ] {
        let (cx, cy) = (1.05 * r, 1.05 * r);
        let (sin, cos) = rot.to_radians().sin_cos();
        let at = |a: f64| {
            let (u, v) = (r * a.cos(), ry * a.sin());
            Point::new(cx + u * cos - v * sin, cy + u * sin + v * cos)
        };
        let (p0, p1) = (at(0.0), at(std::f64::consts::PI));
        let d = format!(
            "M {} {} A {r} {ry} {rot} 1 1 {} {} A {r} {ry} {rot} 1 1 {} {} Z",
            p0.x, p0.y, p1.x, p1.y, p0.x, p0.y
        );
        let path = Path::from_svg(&d).unwrap();
        let size = (2.1 * r * s).ceil() as usize;
        let t = Affine([s, 0.0, 0.0, s, 0.0, 0.0]);
        let got = fill_mask(&path, &t, FillRule::NonZero, size as u32, size as u32).unwrap();
        let poly: Vec<Point> = (0..n)
            .map(|k| {
                let q = at(k as f64 / n as f64 * std::f64::consts::TAU);
                Point::new(q.x * s, q.y * s)
            })
            .collect();
        let want = reference(&poly, FillRule::NonZero, size, size);
        let worst = got
            .data
            .iter()
            .zip(&want)
            .map(|(&g, &w)| (g as f64 - 255.0 * w).abs())
            .fold(0.0, f64::max);
        assert!(worst <= 3.0, "{d} at scale {s}: {worst:.2}/255");
    }
}

/// A polygon of 600 long random lines (some 40,000 crossings) drawn small enough that a pixel
/// holds hundreds of them, crossing each other all over: the row rasterizer and the dense
/// pass's pixels computed one by one agree with the boundary road (all three exact) within
/// a rounding. Such pixels now go to cells (`exact::cell_area`); with strips alone, 3,000
/// such lines took 4.8 s inside 10 × 10 pixels and 350 s inside one.
#[test]
fn pixels_crossed_by_hundreds_of_crossing_lines_are_exact() {
    let mut r = fixtures::unit_floats(41);
    let pts: Vec<Point> = (0..600).map(|_| Point::new(r(), r())).collect();
    for size in [12u32, 2] {
        let s = size as f64 - 0.001;
        let poly: Vec<Point> = pts.iter().map(|p| Point::new(p.x * s, p.y * s)).collect();
        let path = polygon_path(&poly);
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let best = fill_mask(&path, &Affine::IDENTITY, rule, size, size).unwrap();
            let mut rows = Rasterizer::new(size, size).unwrap();
            rows.begin_contour();
            for k in 0..poly.len() {
                rows.add_line(poly[k], poly[(k + 1) % poly.len()]);
            }
            let by_rows = rows.mask(rule).unwrap();
            let mut d = DenseRasterizer::new();
            d.begin_with_rule(size, size, rule);
            d.move_to(poly[0]);
            for p in &poly[1..] {
                d.line_to(*p);
            }
            d.close();
            let mut dense = vec![0; (size * size) as usize];
            d.finish(&mut dense);
            for (name, got) in [("rows", &by_rows.data), ("dense", &dense)] {
                let off = got
                    .iter()
                    .zip(&best.data)
                    .map(|(a, b)| a.abs_diff(*b))
                    .max();
                assert!(off <= Some(1), "{size} px {rule:?} {name}: off by {off:?}");
            }
            // Not all full or empty: the crossings leave holes under either rule.
            assert!(
                best.data.iter().any(|&v| v > 10 && v < 245),
                "{size} {rule:?}"
            );
        }
    }
}

#[test]
fn a_glyph_too_large_for_dense_buffers_takes_the_row_rasterizer() {
    // 'o' at 4000 px is about 2200 × 2300 pixels, over DENSE_MAX_PIXELS: it must be drawn by the
    // row rasterizer (memory per row, not per pixel) and still be exact.
    let data = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fonts/DejaVuSans.ttf")).unwrap();
    let font = casteljau::font::Font::from_bytes(&data, 0).unwrap();
    let g = font.glyph_id('o').unwrap();
    let bm = font.rasterize(g, 4000.0).unwrap();
    assert!(bm.width as usize * bm.height as usize > super::DENSE_MAX_PIXELS);
    // The same glyph at 40 px, scaled: the ink (total coverage / 255) scales by 100².
    let small = font.rasterize(g, 40.0).unwrap();
    let ink =
        |b: &casteljau::font::GlyphBitmap| b.data.iter().map(|&v| v as f64).sum::<f64>() / 255.0;
    let ratio = ink(&bm) / (ink(&small) * 1e4);
    assert!((ratio - 1.0).abs() < 2e-3, "ink ratio {ratio}");
    // The middle of the left stroke is solid, the middle of the counter empty.
    let row = bm.height as usize / 2;
    let line = &bm.data[row * bm.width as usize..(row + 1) * bm.width as usize];
    assert!(line.iter().take(bm.width as usize / 5).any(|&v| v == 255));
    assert_eq!(line[bm.width as usize / 2], 0);
}
