use super::*;

#[test]
fn coverage_bytes_are_rounded_to_nearest() {
    // Every float step near each byte's boundaries, and a sweep through [-2, 2] (NaN
    // counts as full, as `min` takes the number).
    let mut vs: Vec<f32> = (0..=400_000).map(|k| k as f32 / 100_000.0 - 2.0).collect();
    for b in 0..=255 {
        let t = (b as f32 + 0.5) / 255.0;
        let mut v = t;
        for _ in 0..8 {
            vs.push(v);
            v = f32::from_bits(v.to_bits() - 1);
        }
    }
    for v in vs {
        let exact = (v.abs().min(1.0) as f64) * 255.0;
        let got = nonzero_u8(v) as f64;
        let off = (got - exact).abs();
        assert!(off <= 0.5 + 1e-4, "{v}: {got} for {exact}");
    }
    assert_eq!(nonzero_u8(f32::NAN), 255);
    assert_eq!(nonzero_u8(-0.0), 0);
    assert_eq!(nonzero_u8(7.0), 255);
}

#[test]
fn blocks_of_the_sweep_sum_like_the_running_sum() {
    // A row of 8 × 5 + 3 cells through `prefix_row` gives the coverage of the plain running
    // sum (within a rounding), and leaves the cells zero.
    let mut acc: Vec<f32> = (0..43)
        .map(|k| ((k * 37 % 11) as f32 - 5.0) / 13.0)
        .collect();
    let mut sum = 0.0f64;
    let want: Vec<u8> = acc
        .iter()
        .map(|&c| {
            sum += c as f64;
            (sum.abs().min(1.0) * 255.0).round() as u8
        })
        .collect();
    let mut out = vec![0u8; 43];
    prefix_row(&mut acc, &mut out, nonzero_u8);
    assert!(acc.iter().all(|&c| c == 0.0));
    for (k, (&a, &b)) in out.iter().zip(&want).enumerate() {
        assert!(a.abs_diff(b) <= 1, "cell {k}: {a} against {b}");
    }
    assert!(out.iter().zip(&want).filter(|(a, b)| a != b).count() <= 2);
}

/// Draw closed polygons with the dense rasterizer (tracked) and with the row rasterizer.
fn both(polys: &[&[(f64, f64)]], w: u32, h: u32) -> (Vec<u8>, Vec<u8>, bool) {
    both_in(polys, w, h, false)
}

/// [`both`], the dense pass by contour when `by_contour`.
fn both_in(polys: &[&[(f64, f64)]], w: u32, h: u32, by_contour: bool) -> (Vec<u8>, Vec<u8>, bool) {
    let mut d = DenseRasterizer::new();
    if by_contour {
        d.begin_by_contour(w, h);
    } else {
        d.begin(w, h);
    }
    let mut r = Rasterizer::new(w, h).unwrap();
    for poly in polys {
        let p = |i: usize| Point::new(poly[i % poly.len()].0, poly[i % poly.len()].1);
        d.move_to(p(0));
        r.begin_contour();
        for i in 1..=poly.len() {
            d.line_to(p(i));
            r.add_line(p(i - 1), p(i));
        }
    }
    let mut dense = vec![0; (w * h) as usize];
    let proved = d.finish(&mut dense);
    let exact = r.mask(FillRule::NonZero).unwrap().data;
    (dense, exact, proved)
}

#[test]
fn a_simple_polygon_is_proved_and_matches_the_row_rasterizer() {
    let tri: &[(f64, f64)] = &[(1.2, 0.7), (9.6, 2.3), (4.1, 8.9)];
    let (dense, exact, proved) = both(&[tri], 11, 10);
    assert!(proved);
    for (a, b) in dense.iter().zip(&exact) {
        assert!((*a as i32 - *b as i32).abs() <= 1, "{dense:?} vs {exact:?}");
    }
    assert!(dense.contains(&255) && dense.iter().any(|&v| v > 0 && v < 255));
}

#[test]
fn a_refused_pixel_sends_its_row_to_the_row_rasterizer() {
    // Two bars overlapping in column 2 (as below); the integrated winding of the unproved
    // pixel is then spoilt by ½, which the single-pixel computation must refuse: its row is
    // drawn by the row rasterizer, and the image is still exact.
    let a: &[(f64, f64)] = &[(0.5, 0.0), (2.6, 0.0), (2.6, 4.0), (0.5, 4.0)];
    let b: &[(f64, f64)] = &[(2.2, 0.0), (4.5, 0.0), (4.5, 4.0), (2.2, 4.0)];
    let (_, exact, _) = both(&[a, b], 5, 4);
    let mut d = DenseRasterizer::new();
    d.begin(5, 4);
    for poly in [a, b] {
        d.move_to(Point::new(poly[0].0, poly[0].1));
        for q in &poly[1..] {
            d.line_to(Point::new(q.0, q.1));
        }
    }
    d.close();
    assert!(d.bad_cells.contains(&2), "pixel (2, 0) is unproved");
    // Cell 2 of row 0 adds to pixel 2's sum and not to pixel 1's.
    d.grid.acc[2] += 0.5;
    d.grid.acc[3] -= 0.5;
    let mut out = vec![0u8; 20];
    assert!(!d.finish(&mut out));
    assert!(d.redo[0], "row 0 was refused");
    assert_eq!(out, exact);
}

#[test]
fn two_contours_in_one_pixel_fall_back_and_stay_exact() {
    // Two thin bars of the same orientation overlapping in column 2: winding 2 there, where
    // raw accumulation over-covers.
    let a: &[(f64, f64)] = &[(0.5, 0.0), (2.6, 0.0), (2.6, 4.0), (0.5, 4.0)];
    let b: &[(f64, f64)] = &[(2.2, 0.0), (4.5, 0.0), (4.5, 4.0), (2.2, 4.0)];
    let (dense, exact, proved) = both(&[a, b], 5, 4);
    assert!(!proved);
    assert_eq!(dense, exact);
    // Column 2 is covered from 2.0 to 3.0... by the union: [2.0, 2.6] ∪ [2.2, 3.0] = all.
    assert_eq!(dense[2], 255);
}

#[test]
fn by_contour_overlapping_polygons_stay_exact() {
    // Two convex polygons (each proved alone) turning opposite ways and overlapping, and a
    // triangle inside the first: windings from −1 to 2 where contours share pixels.
    let a: &[(f64, f64)] = &[(0.6, 0.4), (8.3, 1.1), (7.2, 7.7), (1.1, 6.2)];
    let b: &[(f64, f64)] = &[(4.4, 2.9), (3.3, 9.6), (10.6, 8.8), (11.2, 3.1)];
    let c: &[(f64, f64)] = &[(2.2, 2.5), (4.9, 2.7), (3.1, 5.3)];
    let (dense, exact, proved) = both_in(&[a, b, c], 12, 11, true);
    assert!(!proved, "the shared pixels are computed on their own");
    let off = dense.iter().zip(&exact).map(|(x, y)| x.abs_diff(*y)).max();
    assert!(off <= Some(1), "off by {off:?}");
    // Inside the first alone: covered. Inside both, which turn opposite ways: winding 0.
    assert_eq!(dense[12 + 1], 255);
    assert_eq!(dense[5 * 12 + 6], 0);
}

#[test]
fn a_bow_tie_falls_back_and_stays_exact() {
    // Crossing inside pixel (1, 1) or so, not on a pixel corner (where each pixel would hold
    // one side only, and raw accumulation is exact).
    let bow: &[(f64, f64)] = &[(0.3, 0.1), (3.7, 3.9), (3.8, 0.2), (0.2, 3.6)];
    let (dense, exact, proved) = both(&[bow], 4, 4);
    assert!(!proved);
    assert_eq!(dense, exact);
    // Raw accumulation would be wrong here: the two lobes have opposite windings.
    let corner: &[(f64, f64)] = &[(0.0, 0.0), (4.0, 4.0), (4.0, 0.0), (0.0, 4.0)];
    let (dense, exact, proved) = both(&[corner], 4, 4);
    assert!(
        proved,
        "a crossing on a pixel corner leaves one side per pixel"
    );
    for (a, b) in dense.iter().zip(&exact) {
        assert!((*a as i32 - *b as i32).abs() <= 1);
    }
}

#[test]
fn a_sharp_turn_inside_one_pixel_is_proved_by_the_arc() {
    // A spike whose two sides meet at a sharp angle inside pixel (5, 2), not along an axis.
    let spike: &[(f64, f64)] = &[(0.5, 0.5), (5.5, 2.5), (0.5, 3.0)];
    let (dense, exact, proved) = both(&[spike], 7, 4);
    assert!(proved);
    for (a, b) in dense.iter().zip(&exact) {
        assert!((*a as i32 - *b as i32).abs() <= 1);
    }
}

#[test]
fn bottom_edge_horizontal_chord_regression() {
    // A chord lying on the image's bottom edge has both ends in "row h", which does not
    // exist: the short-chord path indexed past the buffers.
    let mut d = DenseRasterizer::new();
    let mut sink = d.begin_proved(3, 2);
    sink.move_to(Point::new(0.0, 0.0));
    sink.line_to(Point::new(2.5, 0.0));
    sink.line_to(Point::new(2.5, 2.0));
    sink.line_to(Point::new(2.2, 2.0));
    sink.line_to(Point::new(0.0, 2.0));
    let mut out = vec![0; 6];
    sink.finish(&mut out);
    assert_eq!(out, [255, 255, 128, 255, 255, 128]);
}

#[test]
fn buffers_from_a_larger_image_leave_no_trace() {
    let big: &[(f64, f64)] = &[(0.3, 0.2), (40.0, 3.0), (20.0, 30.0)];
    let small: &[(f64, f64)] = &[(0.5, 0.5), (3.5, 1.0), (1.0, 3.5)];
    let mut d = DenseRasterizer::new();
    let mut draw = |poly: &[(f64, f64)], w: u32, h: u32| {
        let mut sink = d.begin_proved(w, h);
        sink.move_to(Point::new(poly[0].0, poly[0].1));
        for q in &poly[1..] {
            sink.line_to(Point::new(q.0, q.1));
        }
        let mut out = vec![0; (w * h) as usize];
        sink.finish(&mut out);
        out
    };
    let fresh = draw(small, 4, 4);
    draw(big, 41, 31);
    assert_eq!(draw(small, 4, 4), fresh);
}

/// A closed polygon into a proved sink, swept into a new buffer.
fn proved_into<const M: bool>(
    mut sink: ProvedSink<'_, M>,
    poly: &[(f64, f64)],
    n: usize,
) -> Vec<u8> {
    sink.move_to(Point::new(poly[0].0, poly[0].1));
    for q in &poly[1..] {
        sink.line_to(Point::new(q.0, q.1));
    }
    let mut out = vec![0; n];
    sink.finish(&mut out);
    out
}

/// A contour of lines (`Err` points) and quadratics (`Ok((control, end))`) from `start`.
type Contour = (
    (f64, f64),
    Vec<Result<((f64, f64), (f64, f64)), (f64, f64)>>,
);

/// `contours` through a proved sink's exact quadratics, and through the row rasterizer with
/// each quadratic cut into chords within 10⁻⁵ px.
fn exact_and_fine<const M: bool>(
    mut sink: ProvedSink<'_, M>,
    contours: &[Contour],
    (w, h): (u32, u32),
) -> (Vec<u8>, Vec<u8>) {
    let pt = |p: (f64, f64)| Point::new(p.0, p.1);
    let mut r = Rasterizer::new(w, h).unwrap();
    for (start, els) in contours {
        sink.move_to(pt(*start));
        r.begin_contour();
        let mut cur = pt(*start);
        for el in els {
            match *el {
                Err(p) => {
                    sink.line_to(pt(p));
                    r.add_line(cur, pt(p));
                    cur = pt(p);
                }
                Ok((c, p)) => {
                    sink.quad_counted(cur, pt(c), pt(p), 0, 0.005);
                    uniform::quad(cur, pt(c), pt(p), 1e-5, |q| {
                        r.add_line(cur, q);
                        cur = q;
                    });
                }
            }
        }
        r.add_line(cur, pt(*start));
    }
    let mut out = vec![0; (w * h) as usize];
    sink.finish(&mut out);
    (out, r.mask(FillRule::NonZero).unwrap().data)
}

#[test]
fn quadratics_are_integrated_exactly_in_every_pixel() {
    let q = |c: (f64, f64), p: (f64, f64)| Ok((c, p));
    let cases: Vec<(&str, Vec<Contour>)> = vec![
        // A lens of two strongly bent arcs, each monotone.
        (
            "lens",
            vec![(
                (2.3, 3.1),
                vec![q((19.0, 2.0), (18.7, 15.4)), q((3.0, 16.0), (2.3, 3.1))],
            )],
        ),
        // An arc turning in x and in y, closed by a line.
        (
            "turning",
            vec![((3.2, 3.7), vec![q((20.5, 0.5), (5.6, 17.3))])],
        ),
        // Points a rounding outside the image.
        (
            "rounding",
            vec![(
                (-1e-9, 3.7),
                vec![
                    q((10.0, -1e-9), (21.0 + 1e-9, 21.0 + 1e-12)),
                    Err((3.0, 21.0)),
                ],
            )],
        ),
        // Control points on an end point, ends on pixel corners, tangent to pixel edges.
        (
            "corners",
            vec![(
                (4.0, 4.0),
                vec![
                    q((4.0, 4.0), (12.0, 5.5)),
                    q((16.0, 8.0), (16.0, 16.0)),
                    q((4.0, 16.0), (4.0, 16.0)),
                ],
            )],
        ),
        // Along the image's borders, and a spike out and back along a line.
        (
            "borders",
            vec![(
                (0.0, 0.0),
                vec![
                    q((14.0, 0.0), (20.0, 0.0)),
                    q((20.0, 9.0), (20.0, 20.0)),
                    Err((10.0, 20.0)),
                    q((10.0, 2.0), (10.0, 12.0)),
                    q((0.0, 20.0), (0.0, 0.0)),
                ],
            )],
        ),
        // Arcs inside one pixel, and one across a single edge.
        (
            "tiny",
            vec![
                (
                    (7.1, 7.2),
                    vec![q((7.9, 7.1), (7.8, 7.9)), q((7.2, 7.95), (7.1, 7.2))],
                ),
                (
                    (11.2, 9.4),
                    vec![q((12.6, 9.1), (12.5, 9.8)), Err((11.3, 9.9))],
                ),
            ],
        ),
    ];
    let (w, h) = (21u32, 21u32);
    let mut d = DenseRasterizer::new();
    // An arc across more columns than are merged at once, in a wide image.
    let wide: Vec<Contour> = vec![((1.3, 9.7), vec![q((40.0, 0.2), (78.6, 10.9))])];
    let sized = cases.iter().map(|(n, c)| (*n, c, (w, h)));
    for (name, contours, (w, h)) in sized.chain([("wide", &wide, (80, 12))]) {
        let (marked, fine) = exact_and_fine(d.begin_proved(w, h), contours, (w, h));
        let (unmarked, _) = exact_and_fine(d.begin_proved_small(w, h).unwrap(), contours, (w, h));
        assert_eq!(marked, unmarked, "{name}");
        assert!(marked.iter().any(|&v| v > 0 && v < 255), "{name}");
        for (k, (a, b)) in marked.iter().zip(&fine).enumerate() {
            assert!(a.abs_diff(*b) <= 1, "{name}: pixel {k}: {a} against {b}");
        }
    }
}

/// Found by `unmarked_small_images_match_marked_ones`: a chord in one row across 3 to 6
/// pixel edges was cut at each in a marked image but walked as a row in an unmarked one,
/// and one pixel of this triangle came out 198 in the first and 197 in the second.
#[test]
fn a_chord_along_one_row_is_cut_alike_marked_or_not() {
    let (w, h) = (46u32, 44u32);
    let poly = on_circle(
        &[
            1.832_806_313_393_875_2,
            3.907_727_457_810_823,
            1.066_465_969_043_099_8,
        ],
        (
            0.133_263_733_700_383_25,
            0.263_597_111_570_238_63,
            0.095_383_354_603_901_95,
        ),
        (w, h),
    );
    let n = (w * h) as usize;
    let mut d = DenseRasterizer::new();
    let marked = proved_into(d.begin_proved(w, h), &poly, n);
    let unmarked = proved_into(d.begin_proved_small(w, h).unwrap(), &poly, n);
    assert!(marked.iter().any(|&v| v > 0 && v < 255));
    assert_eq!(unmarked, marked);
}

/// The convex polygon of the points at `angles` (in order) on the circle of centre
/// `(fx · w, fy · h)` and radius `fr · max(w, h)`.
fn on_circle(angles: &[f64], (fx, fy, fr): (f64, f64, f64), (w, h): (u32, u32)) -> Vec<(f64, f64)> {
    let mut a = angles.to_vec();
    a.sort_by(f64::total_cmp);
    let (cx, cy, rad) = (fx * w as f64, fy * h as f64, fr * w.max(h) as f64);
    a.iter()
        .map(|t| (cx + rad * t.cos(), cy + rad * t.sin()))
        .collect()
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(500))]

    /// Small images swept cell by cell (no marks) match the marked sweep bit for bit, on
    /// convex polygons (proved) of any size up to the limit, drawn in turn with larger
    /// images and abandoned ones in between.
    #[test]
    fn unmarked_small_images_match_marked_ones(
        (w, h) in (1u32..70, 1u32..70),
        angles in proptest::collection::vec(0.0f64..std::f64::consts::TAU, 3..40),
        (fx, fy, fr) in (0.0f64..1.0, 0.0f64..1.0, 0.05f64..0.7),
        abandon in proptest::bool::ANY,
    ) {
        let poly = on_circle(&angles, (fx, fy, fr), (w, h));
        let n = (w * h) as usize;
        let mut d = DenseRasterizer::new();
        let marked = proved_into(d.begin_proved(w, h), &poly, n);
        match d.begin_proved_small(w, h) {
            None => proptest::prop_assert!(n > UNMARKED_MAX_PIXELS),
            Some(sink) => {
                let unmarked = proved_into(sink, &poly, n);
                proptest::prop_assert_eq!(&unmarked, &marked);
                // A larger marked image after it, and a small one after that and after an
                // abandoned one: none sees a trace of the others.
                let (bw, bh) = (w + 30, h + 30);
                let big = proved_into(d.begin_proved(bw, bh), &poly, (bw * bh) as usize);
                let mut e = DenseRasterizer::new();
                let fresh = proved_into(e.begin_proved(bw, bh), &poly, (bw * bh) as usize);
                proptest::prop_assert_eq!(big, fresh);
                if abandon {
                    let mut s = d.begin_proved_small(w, h).unwrap();
                    s.move_to(Point::new(0.5, 0.5));
                    s.line_to(Point::new(w as f64, h as f64 * 0.5));
                }
                let again = proved_into(d.begin_proved_small(w, h).unwrap(), &poly, n);
                proptest::prop_assert_eq!(&again, &marked);
            }
        }
    }
}

#[test]
fn an_unfinished_image_leaves_no_trace() {
    let tri: &[(f64, f64)] = &[(1.2, 0.7), (9.6, 2.3), (4.1, 8.9)];
    let (fresh, _, _) = both(&[tri], 11, 10);
    let mut d = DenseRasterizer::new();
    // Started and abandoned, tracked and proved.
    d.begin(11, 10);
    d.move_to(Point::new(0.5, 0.5));
    d.line_to(Point::new(7.5, 3.5));
    d.line_to(Point::new(2.5, 9.0));
    let mut s = d.begin_proved(11, 10);
    s.move_to(Point::new(3.5, 0.5));
    s.line_to(Point::new(9.5, 8.5));
    d.begin(11, 10);
    d.move_to(Point::new(tri[0].0, tri[0].1));
    d.line_to(Point::new(tri[1].0, tri[1].1));
    d.line_to(Point::new(tri[2].0, tri[2].1));
    let mut out = vec![0; 110];
    d.finish(&mut out);
    assert_eq!(out, fresh);
}

#[test]
fn buffers_of_a_big_image_are_given_back() {
    let mut d = DenseRasterizer::new();
    let tri = |d: &mut DenseRasterizer, s: f64, w: u32| {
        d.begin(w, w);
        d.move_to(Point::new(0.2 * s, 0.1 * s));
        d.line_to(Point::new(0.9 * s, 0.4 * s));
        d.line_to(Point::new(0.3 * s, 0.95 * s));
        let mut out = vec![0; (w * w) as usize];
        d.finish(&mut out);
        out
    };
    let fresh = tri(&mut DenseRasterizer::new(), 10.0, 10);
    tri(&mut d, 1500.0, 1500);
    assert!(d.state.capacity() > 1 << 21);
    assert_eq!(tri(&mut d, 10.0, 10), fresh);
    assert!(d.state.capacity() < 1 << 21 && d.grid.acc.capacity() < 1 << 21);
}

#[test]
fn arcs_grow_on_the_near_side_and_stop_before_a_half_turn() {
    assert_eq!(grow_arc(10, 20, 15), Some((10, 20)));
    assert_eq!(grow_arc(10, 20, 30), Some((10, 30)));
    assert_eq!(grow_arc(10, 20, 250), Some((250, 20)));
    assert_eq!(grow_arc(0, 100, 130), None);
    // Opposite directions are exactly a half turn apart.
    assert_eq!(sector(1.0, 0.0), 0);
    assert_eq!(sector(-1.0, 0.0), 128);
    assert_eq!(sector(0.0, 1.0), 64);
    assert_eq!(sector(0.0, -1.0), 192);
    assert_eq!(sector(1.0, 1.0).wrapping_add(128), sector(-1.0, -1.0));
}
