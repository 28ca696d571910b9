//! Exactness of the rasterizer against an independent computation, and robustness.

use casteljau::geom::{Affine, Point};
use casteljau::path::{Path, PathBuilder};
use casteljau::raster::{fill_mask, FillRule, Rasterizer};
use proptest::prelude::*;

fn reference(poly: &[Point], rule: FillRule, w: usize, h: usize) -> Vec<f64> {
    crate::exact::coverage(&[poly.to_vec()], rule, w, h, 1024)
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

fn check_exact(poly: &[Point], rule: FillRule, w: u32, h: u32) -> Result<(), String> {
    let mask = fill_mask(&polygon_path(poly), &Affine::IDENTITY, rule, w, h).unwrap();
    let r = reference(poly, rule, w as usize, h as usize);
    for (i, (&got, &want)) in mask.data.iter().zip(&r).enumerate() {
        let err = (got as f64 - 255.0 * want).abs();
        if err > 1.0 {
            return Err(format!(
                "pixel ({}, {}): got {got}, exact {:.3} ({rule:?}, {poly:?})",
                i % w as usize,
                i / w as usize,
                255.0 * want
            ));
        }
    }
    Ok(())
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
fn paths_far_outside_and_huge_do_not_panic_or_leak() {
    let cases = [
        "M -1e30 -1e30 L 1e30 -1e30 L 1e30 1e30 L -1e30 1e30 Z",
        "M -1e9 -1e9 L 1e9 -1e9 L 1e9 1e9 L -1e9 1e9 Z",
        "M 1e9 1e9 C 1e10 1e10 -1e10 1e10 1e9 -1e9 Z",
        "M -1e30 0 C 1e30 1e30 -1e30 1e30 1e30 0 Z",
        "M 500 500 L 600 500 L 600 600 Z",
        "M -50 -50 L -40 -50 L -40 -40 Z",
        "M 5 5 L 5 5 L 5 5 Z",
        "M 2 2 L 8 2.0000001 L 2 2.0000002 Z",
        "M 0 0 L 10 10 L 0 0 Z",
    ];
    for d in cases {
        let p = Path::from_svg(d).unwrap();
        let m = fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 16, 16).unwrap();
        assert_eq!(m.data.len(), 256, "{d}");
    }
    // The huge square covers everything.
    let p = Path::from_svg(cases[0]).unwrap();
    let m = fill_mask(&p, &Affine::IDENTITY, FillRule::NonZero, 16, 16).unwrap();
    assert!(m.data.iter().all(|&v| v == 255));
    // Zero-area paths cover nothing.
    for d in &cases[6..] {
        let m = fill_mask(
            &Path::from_svg(d).unwrap(),
            &Affine::IDENTITY,
            FillRule::NonZero,
            16,
            16,
        )
        .unwrap();
        assert!(m.data.iter().all(|&v| v <= 1), "{d}");
    }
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
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut r = || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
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
