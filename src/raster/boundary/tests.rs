use super::*;
use crate::raster::{DenseRasterizer, Rasterizer, SpanSink};
use proptest::prelude::*;

#[test]
fn a_boundary_prepared_first_gives_the_same_pieces_and_counts_them_at_most() {
    // A star {7/3} (crossings everywhere), two overlapping squares, a polygon that gives
    // no piece (along one line), under both rules; reusing the polygon between them.
    let star: Vec<Point> = (0..7)
        .map(|i| {
            let a = (i * 3 % 7) as f64 / 7.0 * std::f64::consts::TAU;
            Point::new(20.0 + 15.0 * a.cos(), 20.0 + 15.0 * a.sin())
        })
        .collect();
    let square = |x: f64, y: f64| {
        [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)].map(|(a, b)| Point::new(x + a, y + b))
    };
    let cases: [Vec<Vec<Point>>; 3] = [
        vec![star],
        vec![square(2.0, 2.0).to_vec(), square(7.0, 6.0).to_vec()],
        vec![vec![Point::new(1.0, 1.0), Point::new(5.0, 1.0)]],
    ];
    let mut poly = Polygon::default();
    for polys in &cases {
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let fill = |poly: &mut Polygon| {
                poly.clear();
                for c in polys {
                    poly.move_to(c[0]);
                    c[1..].iter().for_each(|&p| poly.line_to(p));
                }
            };
            fill(&mut poly);
            let mut whole = Vec::new();
            poly.boundary_into(rule, |a, b, r| whole.push((a, b, r)))
                .unwrap();
            fill(&mut poly);
            let at_most = poly.prepare().unwrap();
            let kept = poly.prepared(rule).unwrap().to_vec();
            fill(&mut poly);
            poly.prepare().unwrap();
            let mut given = Vec::new();
            poly.prepared_into(rule, |a, b, r| given.push((a, b, r)))
                .unwrap();
            assert_eq!(kept, whole, "{rule:?}");
            assert_eq!(given, whole, "{rule:?}");
            assert!(whole.len() <= at_most, "{} > {at_most}", whole.len());
        }
    }
    // The star's 7 lines cross 14 times: both lines of each crossing are cut there.
    let mut poly = Polygon::default();
    poly.move_to(cases[0][0][0]);
    cases[0][0][1..].iter().for_each(|&p| poly.line_to(p));
    assert_eq!(poly.prepare().unwrap(), 7 + 1 + 2 * 14);
    // Under even-odd every one of the 7 + 2 · 14 pieces bounds the inside, on either side:
    // given in their lines' direction, each starts where the one before it ends.
    let mut pieces = Vec::new();
    poly.prepared_into(FillRule::EvenOdd, |a, b, r| pieces.push((a, b, r)))
        .unwrap();
    assert_eq!(pieces.len(), 7 + 2 * 14);
    assert!(pieces.iter().any(|p| p.2) && pieces.iter().any(|p| !p.2));
    for (k, w) in pieces.windows(2).enumerate() {
        assert_eq!(w[0].1, w[1].0, "piece {} joins the one before it", k + 1);
    }
}

/// Polygons filled through their boundary, into a `w × h` mask.
fn by_boundary(polys: &[Vec<Point>], rule: FillRule, w: u32, h: u32) -> Result<Vec<u8>, Refused> {
    by_boundary_with(polys, rule, w, h, None)
}

/// [`by_boundary`], finding crossings from tiles of lines past `many_lines` lines.
fn by_boundary_with(
    polys: &[Vec<Point>],
    rule: FillRule,
    w: u32,
    h: u32,
    many_lines: Option<usize>,
) -> Result<Vec<u8>, Refused> {
    let mut pts = Vec::new();
    let mut starts = vec![0];
    for p in polys {
        pts.extend_from_slice(p);
        starts.push(pts.len());
    }
    let mut ras = DenseRasterizer::new();
    let mut out = vec![0u8; (w * h) as usize];
    let mut s = ras.begin_proved(w, h);
    let mut scratch = Buffers {
        many_lines,
        ..Buffers::default()
    };
    boundary(&pts, &starts, rule, &mut scratch, |a, b, right| {
        s.signed_segment(a, b, right)
    })?;
    s.finish_rows(&mut SpanSink(
        |y: u32, x0: u32, cov: &[u8]| {
            let at = (y * w + x0) as usize;
            out[at..at + cov.len()].copy_from_slice(cov);
        },
        Vec::new(),
    ));
    Ok(out)
}

/// The same polygons through the row rasterizer (exact by strips, other code).
fn by_rows(polys: &[Vec<Point>], rule: FillRule, w: u32, h: u32) -> Vec<u8> {
    let mut r = Rasterizer::new(w, h).unwrap();
    for p in polys {
        r.begin_contour();
        for (i, &a) in p.iter().enumerate() {
            r.add_line(a, p[(i + 1) % p.len()]);
        }
    }
    r.mask(rule).unwrap().data
}

fn largest_difference(a: &[u8], b: &[u8]) -> u8 {
    a.iter()
        .zip(b)
        .map(|(&x, &y)| x.abs_diff(y))
        .max()
        .unwrap_or(0)
}

fn star(n: usize, k: usize, c: f64, r: f64) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let a = (i * k % n) as f64 * std::f64::consts::TAU / n as f64;
            Point::new(c + r * a.cos(), c + r * a.sin())
        })
        .collect()
}

#[test]
fn star_polygons_match_the_row_rasterizer() {
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        for (n, k) in [(5, 2), (7, 3), (64, 27)] {
            let p = vec![star(n, k, 40.0, 36.0)];
            let got = by_boundary(&p, rule, 80, 80).unwrap();
            let want = by_rows(&p, rule, 80, 80);
            assert!(largest_difference(&got, &want) <= 1, "{{{n}/{k}}} {rule:?}");
        }
    }
}

#[test]
fn many_lines_take_the_tiles_and_match_the_row_rasterizer() {
    // A spiral of 6,000 points wound five times, closed by a chord through it: past
    // MANY_LINES, with crossings on every turn.
    let p: Vec<Point> = (0..6000)
        .map(|i| {
            let t = i as f64 / 6000.0;
            let a = t * 5.0 * std::f64::consts::TAU;
            let r = 4.0 + 30.0 * t;
            Point::new(40.0 + r * a.cos(), 40.0 + r * 0.8 * a.sin())
        })
        .collect();
    assert!(p.len() > MANY_LINES);
    let p = vec![p];
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let want = by_rows(&p, rule, 80, 80);
        for road in [None, Some(usize::MAX)] {
            let got = by_boundary_with(&p, rule, 80, 80, road).unwrap();
            assert!(largest_difference(&got, &want) <= 1, "{rule:?} {road:?}");
        }
    }
}

#[test]
fn many_small_contours_cast_their_rays_together() {
    // 2,048 contours: two overlapping squares in each cell of a 32 × 32 grid (crossings in
    // every cell). One ray per contour over every line would be 2,048 × 8,192 tests.
    let sq = |x: f64, y: f64, r: f64| {
        vec![
            Point::new(x - r, y - r),
            Point::new(x + r, y - r * 0.9),
            Point::new(x + r * 0.9, y + r),
            Point::new(x - r, y + r * 0.95),
        ]
    };
    let mut polys = Vec::new();
    for i in 0..32 {
        for j in 0..32 {
            let (x, y) = (2.0 * i as f64 + 1.0, 2.0 * j as f64 + 1.0);
            polys.push(sq(x - 0.2, y - 0.15, 0.6));
            polys.push(sq(x + 0.25, y + 0.2, 0.55));
        }
    }
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let got = by_boundary(&polys, rule, 64, 64).unwrap();
        assert!(
            largest_difference(&got, &by_rows(&polys, rule, 64, 64)) <= 1,
            "{rule:?}"
        );
    }
}

#[test]
fn fields_of_small_contours_are_left_to_the_pixels() {
    // 128 × 128 small squares: each line is level with some 128 midpoints, past
    // RAY_TESTS_PER_LINE, so the boundary is not tried (pixel by pixel costs less).
    let polys: Vec<Vec<Point>> = (0..128 * 128)
        .map(|k| {
            let (x, y) = ((k % 128) as f64 * 0.5, (k / 128) as f64 * 0.5);
            vec![
                Point::new(x, y),
                Point::new(x + 0.3, y + 0.01),
                Point::new(x + 0.31, y + 0.3),
                Point::new(x - 0.01, y + 0.31),
            ]
        })
        .collect();
    assert_eq!(by_boundary(&polys, FillRule::NonZero, 64, 64), Err(Refused));
}

#[test]
fn contours_stacked_in_one_band_of_heights_are_refused() {
    // 12,000 tall thin triangles side by side: every sloped line is level with every
    // midpoint, 24,000 × 12,000 tests, past RAY_TESTS_PER_LINE and MAX_RAY_TESTS.
    let polys: Vec<Vec<Point>> = (0..12_000)
        .map(|i| {
            let x = i as f64 * 0.005;
            vec![
                Point::new(x, 0.0),
                Point::new(x + 0.004, 0.0),
                Point::new(x + 0.002, 60.0),
            ]
        })
        .collect();
    const { assert!(24_000 * 12_000 > MAX_RAY_TESTS) };
    assert_eq!(by_boundary(&polys, FillRule::NonZero, 64, 64), Err(Refused));
}

#[test]
fn long_lines_over_many_tiles_are_refused() {
    // A square spiral of 8,000 lines, turned 45°: the boxes of its long lines are squares
    // over much of the tiles, 3.6 million entries in all (4,200 lines give 0.56 million,
    // under the limit), though the spiral crosses itself only where it closes.
    let (mut x, mut y) = (0.0f64, 0.0f64);
    let mut p = vec![];
    for k in 0..8000 {
        let l = 0.1 * (k + 1) as f64;
        match k % 4 {
            0 => x += l,
            1 => y += l,
            2 => x -= l,
            _ => y -= l,
        }
        let r = std::f64::consts::FRAC_1_SQRT_2;
        p.push(Point::new(500.0 + r * (x - y), 500.0 + r * (x + y)));
    }
    let p = vec![p];
    assert!(p[0].len() > MANY_LINES);
    assert_eq!(by_boundary(&p, FillRule::NonZero, 8, 8), Err(Refused));
}

#[test]
fn crossings_beyond_count_are_refused() {
    // A star {n/k} has n(k − 1) crossings: {1027/513} 525,824, over MAX_HITS / 2 = 524,288;
    // {1025/512} 523,775, under it.
    const { assert!(1027 * 512 > MAX_HITS / 2 && 1025 * 511 < MAX_HITS / 2) };
    let over = vec![star(1027, 513, 500.0, 480.0)];
    assert_eq!(by_boundary(&over, FillRule::EvenOdd, 8, 8), Err(Refused));
    // Refused at once: not tried a second time with its points moved, which cannot make
    // the crossings fewer (the points are left where the first try put them).
    let (pts, starts) = (&over[0], [0, over[0].len()]);
    let mut scratch = Buffers::default();
    let refused = boundary(pts, &starts, FillRule::EvenOdd, &mut scratch, |_, _, _| {});
    assert_eq!(refused, Err(Refused));
    let first_try = scratch.q.clone();
    scratch.quantize(pts, &starts, 0).unwrap();
    assert_eq!(first_try, scratch.q);
    scratch.quantize(pts, &starts, JITTER).unwrap();
    assert_ne!(first_try, scratch.q);
    let under = vec![star(1025, 512, 500.0, 480.0)];
    assert!(by_boundary(&under, FillRule::EvenOdd, 8, 8).is_ok());
}

#[test]
fn pentagram_centre_follows_the_rule() {
    // The centre of {5/2} has winding 2: inside under non-zero, outside under even-odd.
    let p = vec![star(5, 2, 20.0, 18.0)];
    let nz = by_boundary(&p, FillRule::NonZero, 40, 40).unwrap();
    let eo = by_boundary(&p, FillRule::EvenOdd, 40, 40).unwrap();
    assert_eq!((nz[20 * 40 + 20], eo[20 * 40 + 20]), (255, 0));
}

#[test]
fn bow_tie_area_is_two_triangles() {
    // (0,0) → (8,8) → (8,0) → (0,8): two triangles of area 16 each.
    let p = vec![vec![
        Point::new(0.0, 0.0),
        Point::new(8.0, 8.0),
        Point::new(8.0, 0.0),
        Point::new(0.0, 8.0),
    ]];
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let got = by_boundary(&p, rule, 8, 8).unwrap();
        let area: f64 = got.iter().map(|&v| v as f64 / 255.0).sum();
        assert!((area - 32.0).abs() < 0.1, "{area}");
        // The pixel at the crossing holds the two triangles' tips: half of it.
        assert_eq!(got[3 * 8 + 4], 128);
    }
}

#[test]
fn nested_contours_take_their_windings_from_the_ray() {
    // Same orientation: a hole under even-odd only; opposite: a hole under both.
    let square = |a: f64, b: f64, ccw: bool| {
        let mut s = vec![
            Point::new(a, a),
            Point::new(b, a),
            Point::new(b, b),
            Point::new(a, b),
        ];
        if ccw {
            s.reverse();
        }
        s
    };
    for ccw in [false, true] {
        let p = vec![square(1.5, 18.5, false), square(6.25, 13.75, ccw)];
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = by_boundary(&p, rule, 20, 20).unwrap();
            assert_eq!(got, by_rows(&p, rule, 20, 20), "{ccw} {rule:?}");
            let hole = rule == FillRule::EvenOdd || ccw;
            assert_eq!(got[10 * 20 + 10], if hole { 0 } else { 255 });
        }
    }
}

/// Contours that meet other than by crossing: a vertex of one triangle on a line of the
/// other; two squares sharing part of a line; a line straight back along the previous one.
fn contacts() -> Vec<Vec<Vec<Point>>> {
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    vec![
        vec![
            p(&[(1.0, 1.0), (9.0, 1.0), (5.0, 5.0)]),
            p(&[(5.0, 5.0), (9.0, 9.0), (1.0, 9.0)]),
        ],
        vec![
            p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
            p(&[(5.0, 2.0), (9.0, 2.0), (9.0, 4.0), (5.0, 4.0)]),
        ],
        vec![p(&[(1.0, 1.0), (8.0, 1.0), (4.0, 1.0), (4.0, 8.0)])],
    ]
}

#[test]
fn contacts_other_than_crossings_are_found_on_the_grid() {
    for polys in contacts() {
        let mut pts = Vec::new();
        let mut starts = vec![0];
        for p in &polys {
            pts.extend_from_slice(p);
            starts.push(pts.len());
        }
        // By chains, and by tiles of lines.
        for many_lines in [None, Some(0)] {
            let mut s = Buffers {
                many_lines,
                ..Buffers::default()
            };
            let back = s.quantize(&pts, &starts, 0).unwrap();
            let found = s.turns_back().and_then(|()| s.crossings(back));
            assert_eq!(found, Err(Refused), "{polys:?} {many_lines:?}");
        }
    }
}

#[test]
fn thousands_of_crossings_in_many_chunks_match_the_row_rasterizer() {
    // A Lissajous figure of 12,000 points (frequencies 47 and 53): 2·47·53 − 47 − 53 =
    // 4,882 self-crossings, more than a chunk of pairs, so the pairs reach the test in
    // several chunks on either road.
    let p: Vec<Point> = (0..12000)
        .map(|i| {
            let t = i as f64 / 12000.0 * std::f64::consts::TAU;
            Point::new(
                40.0 + 36.0 * (47.0 * t).sin(),
                40.0 + 36.0 * (53.0 * t + 0.3).sin(),
            )
        })
        .collect();
    let starts = [0, p.len()];
    for many_lines in [None, Some(usize::MAX)] {
        let mut s = Buffers {
            many_lines,
            ..Buffers::default()
        };
        let back = s.quantize(&p, &starts, 0).unwrap();
        s.crossings(back).unwrap();
        // Two hits a crossing.
        let crossings = s.hits.len() / 2;
        assert_eq!(crossings, 4882, "{many_lines:?}");
        assert!(crossings > PAIRS_CHUNK);
        let p = vec![p.clone()];
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let want = by_rows(&p, rule, 80, 80);
            let got = by_boundary_with(&p, rule, 80, 80, many_lines).unwrap();
            assert!(
                largest_difference(&got, &want) <= 1,
                "{rule:?} {many_lines:?}"
            );
        }
    }
}

#[test]
fn contacts_are_parted_by_moving_the_points() {
    // The second try moves each point by a few grid steps: the contacts become crossings
    // or gaps, and the coverage stays that of the shape.
    for polys in contacts() {
        for rule in [FillRule::NonZero, FillRule::EvenOdd] {
            let got = by_boundary(&polys, rule, 10, 10).unwrap();
            let d = largest_difference(&got, &by_rows(&polys, rule, 10, 10));
            assert!(d <= 1, "{polys:?} {rule:?}: {d}");
        }
    }
}

#[test]
fn grid_snapped_polygons_are_almost_never_refused() {
    // Quarter-pixel points, shared all over: the second try parts nearly all.
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = |n: u64| {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state % n
    };
    let mut refused = 0;
    for _ in 0..200 {
        let polys: Vec<Vec<Point>> = (0..1 + next(3))
            .map(|_| {
                (0..3 + next(12))
                    .map(|_| Point::new(next(48) as f64 * 0.25, next(48) as f64 * 0.25))
                    .collect()
            })
            .collect();
        match by_boundary(&polys, FillRule::NonZero, 12, 12) {
            Ok(got) => {
                let d = largest_difference(&got, &by_rows(&polys, FillRule::NonZero, 12, 12));
                assert!(d <= 1, "{polys:?}: {d}");
            }
            Err(Refused) => refused += 1,
        }
    }
    assert!(refused <= 4, "{refused} of 200 refused");
}

/// A triangle, then a square every one of whose sloped lines is crossed at its midpoint
/// (where the ray would start), by two thin bars.
fn square_crossed_at_its_midpoints() -> Vec<Vec<Point>> {
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    vec![
        p(&[(7.0, 7.0), (9.5, 7.5), (8.0, 9.5)]),
        p(&[(1.0, 1.0), (5.0, 1.0), (5.0, 5.0), (1.0, 5.0)]),
        p(&[(3.0, 0.5), (3.0, 6.0), (3.5, 6.0), (3.5, 0.5)]),
        p(&[(0.5, 3.0), (6.0, 3.0), (6.0, 3.5), (0.5, 3.5)]),
    ]
}

#[test]
fn a_contour_with_no_ray_to_start_from_is_refused() {
    let polys = square_crossed_at_its_midpoints();
    assert_eq!(by_boundary(&polys, FillRule::NonZero, 10, 10), Err(Refused));
}

#[test]
fn contours_along_one_line_are_dropped() {
    // A line there and back, and three points on one line, across a triangle: they wind
    // nowhere, so the triangle alone is drawn (not refused for their overlapping lines).
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
    let triangle = p(&[(1.0, 1.0), (9.0, 2.0), (3.0, 9.0)]);
    let polys = vec![
        triangle.clone(),
        p(&[(0.5, 5.0), (9.5, 5.5)]),
        p(&[(5.0, 0.5), (5.5, 5.5), (6.0, 10.5)]),
    ];
    for rule in [FillRule::NonZero, FillRule::EvenOdd] {
        let got = by_boundary(&polys, rule, 10, 10).unwrap();
        let want = by_rows(std::slice::from_ref(&triangle), rule, 10, 10);
        assert!(largest_difference(&got, &want) <= 1, "{rule:?}");
    }
}

#[test]
fn points_off_the_grid_are_refused() {
    let far = vec![vec![
        Point::new(0.0, 0.0),
        Point::new(1e7, 3.0),
        Point::new(2.0, 5.0),
    ]];
    assert_eq!(by_boundary(&far, FillRule::NonZero, 10, 10), Err(Refused));
    let nan = vec![vec![
        Point::new(0.0, 0.0),
        Point::new(f64::NAN, 3.0),
        Point::new(2.0, 5.0),
    ]];
    assert_eq!(by_boundary(&nan, FillRule::NonZero, 10, 10), Err(Refused));
}

fn polygon(range: f64, len: std::ops::Range<usize>) -> impl Strategy<Value = Vec<Point>> {
    proptest::collection::vec(
        (-0.2 * range..1.2 * range, -0.2 * range..1.2 * range).prop_map(|(x, y)| Point::new(x, y)),
        len,
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Random polygons, several crossing contours, parts outside the image: never refused
    /// (no contacts but crossings, almost surely) and within 1/255 of the row rasterizer.
    #[test]
    fn random_polygons_match_the_row_rasterizer(
        polys in proptest::collection::vec(polygon(24.0, 3..30), 1..4),
        evenodd in any::<bool>(),
        by_lines in any::<bool>(),
    ) {
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        let got = by_boundary_with(&polys, rule, 24, 24, by_lines.then_some(0));
        prop_assert!(got.is_ok());
        let d = largest_difference(&got.unwrap(), &by_rows(&polys, rule, 24, 24));
        prop_assert!(d <= 1, "{}", d);
    }

    /// Points on a quarter-pixel grid: shared points, edges along one line, horizontal
    /// edges. Refused or within 1/255.
    #[test]
    fn grid_snapped_polygons_are_refused_or_match(
        polys in proptest::collection::vec(
            proptest::collection::vec((0i32..48, 0i32..48), 3..16), 1..3),
        evenodd in any::<bool>(),
        by_lines in any::<bool>(),
    ) {
        let polys: Vec<Vec<Point>> = polys
            .iter()
            .map(|p| p.iter().map(|&(x, y)| Point::new(x as f64 * 0.25, y as f64 * 0.25)).collect())
            .collect();
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        if let Ok(got) = by_boundary_with(&polys, rule, 12, 12, by_lines.then_some(0)) {
            let d = largest_difference(&got, &by_rows(&polys, rule, 12, 12));
            prop_assert!(d <= 1, "{}", d);
        }
    }
}
