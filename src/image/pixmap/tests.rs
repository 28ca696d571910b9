use super::*;
use crate::path::PathBuilder;

/// The same image made a new pixmap (its rows written as the fill reaches them) and from
/// given zeros (written in place).
fn fresh_and_given(w: u32, h: u32) -> (Pixmap, Pixmap) {
    let fresh = Pixmap::new(w, h).unwrap();
    assert!(fresh.data.written().is_none(), "{w} × {h} is made lazily");
    let given = Pixmap::from_data(w, h, vec![0; w as usize * h as usize * 4]).unwrap();
    (fresh, given)
}

#[test]
fn pixmaps_can_be_shared_between_threads() {
    fn shared<T: Send + Sync>() {}
    shared::<Pixmap>();
    // A new pixmap read from two threads at once: one of them zeroes it, both see zeros.
    let p = Pixmap::new(64, 64).unwrap();
    std::thread::scope(|s| {
        let a = s.spawn(|| p.data().iter().all(|&b| b == 0));
        let b = s.spawn(|| p.data().len());
        assert!(a.join().unwrap());
        assert_eq!(b.join().unwrap(), 64 * 64 * 4);
    });
}

#[test]
fn a_new_pixmap_reads_as_zeros_however_it_is_read() {
    let (a, b) = fresh_and_given(37, 11);
    assert_eq!(a.pixel(36, 10), Some([0; 4]));
    assert!(
        a.data.written().is_none(),
        "a pixel read alone zeroes nothing"
    );
    assert_eq!(a.clone(), b);
    assert_eq!(a.data(), b.data());
    assert_eq!(a.to_straight_rgba(), b.to_straight_rgba());
    let (c, _) = fresh_and_given(5, 5);
    assert_eq!(
        c.encode_png().unwrap(),
        Pixmap::new(5, 5).unwrap().encode_png().unwrap()
    );
}

#[test]
fn a_new_pixmap_fills_as_a_zeroed_one_on_every_road() {
    // A shape in the middle rows only (rows above and below are zeroed after), one that
    // crosses itself (the boundary road), a many-pointed star under even-odd, a path
    // wholly outside, and one with a point not finite (an error, nothing drawn).
    let star: String = (0..24)
        .map(|k| {
            let a = (k * 11 % 24) as f64 * std::f64::consts::TAU / 24.0;
            let c = if k == 0 { 'M' } else { 'L' };
            format!("{c} {} {} ", 150.0 + 140.0 * a.cos(), 90.0 + 80.0 * a.sin())
        })
        .collect();
    let cases = [
        ("M 40 60 C 200 20 260 160 40 120 Z", FillRule::NonZero),
        (
            "M 10 10 L 290 170 L 290 10 L 10 170 Z M 100 5 L 200 175 L 60 90 Z",
            FillRule::NonZero,
        ),
        (star.as_str(), FillRule::EvenOdd),
        ("M -50 -50 L -10 -50 L -10 -10 Z", FillRule::NonZero),
    ];
    // Opaque (runs copied), translucent (runs blended) and in linear light; in an image
    // whose rows are zeroed as reached and in one past `memory::APPEND_FROM`, whose new pixels
    // are appended; each filled a second time over the first, shifted (in place).
    let paints = [Color::rgba(20, 60, 200, 255), Color::rgba(200, 40, 10, 140)]
        .into_iter()
        .flat_map(|color| {
            [BlendSpace::Srgb, BlendSpace::Linear].map(|blend| Paint {
                blend,
                ..Paint::solid(color)
            })
        });
    for paint in paints {
        for (k, (d, rule)) in [1.0, 4.0].into_iter().flat_map(|k| cases.map(|c| (k, c))) {
            let (w, h) = ((300.0 * k) as u32, (180.0 * k) as u32);
            assert_eq!(
                w as usize * h as usize * 4 >= crate::raster::memory::APPEND_FROM,
                k > 1.0
            );
            let (mut a, mut b) = fresh_and_given(w, h);
            let p = Path::from_svg(d).unwrap();
            for t in [
                Affine::scale(k, k),
                Affine::translate(7.5, -3.25) * Affine::scale(k, k),
            ] {
                a.fill_path(&p, &paint, rule, &t, None).unwrap();
                b.fill_path(&p, &paint, rule, &t, None).unwrap();
                assert_eq!(a.data().len(), w as usize * h as usize * 4);
                assert!(a.data() == b.data(), "{d} at {w} × {h}, {paint:?}");
            }
        }
    }
    let (mut a, b) = fresh_and_given(30, 20);
    let p = Path::from_svg("M 1 1 L 20 1 L 20 20 Z").unwrap();
    assert!(a
        .fill_path(
            &p,
            &Paint::default(),
            FillRule::NonZero,
            &Affine::scale(f64::NAN, 1.0),
            None
        )
        .is_err());
    assert_eq!(a, b);
}

#[test]
fn a_new_pixmap_filled_with_a_colour_is_that_colour_throughout() {
    for (w, h) in [(1, 1), (7, 3), (64, 9)] {
        let (mut a, mut b) = fresh_and_given(w, h);
        let c = Color::rgba(9, 80, 200, 200);
        a.fill(c);
        b.fill(c);
        assert_eq!(a, b, "{w} × {h}");
    }
}

#[test]
fn fill_sets_every_pixel_to_the_premultiplied_colour() {
    // Sizes with and without a tail past the 64-byte blocks, and one of 4 MiB (advised).
    let c = Color::rgba(200, 100, 50, 128);
    for (w, h) in [(1, 1), (5, 3), (33, 7), (1024, 1024)] {
        let mut p = Pixmap::new(w, h).unwrap();
        p.fill(c);
        let v = c.premultiplied();
        assert!(p.data().chunks_exact(4).all(|px| px == v), "{w} × {h}");
    }
}

#[test]
fn a_small_fill_writes_only_the_pages_it_covers() {
    // A 4 × 4 square in a fresh 4096 × 4096 pixmap (64 MiB, mapped afresh): the pages the
    // fill writes are the only ones backed. Each band writing an uncovered pixel (what the
    // last pixels of a span once did) would back 128 pages and more. Tried three times:
    // the kernel may merge another thread's new memory into the same mapping meanwhile.
    let p = crate::path::Path::from_svg("M 2000 2000 h 4 v 4 h -4 Z").unwrap();
    let mut grew = Vec::new();
    for _ in 0..3 {
        let mut px = Pixmap::new(4096, 4096).unwrap();
        let mid = px.data().as_ptr() as usize + px.data().len() / 2;
        let Some(before) = crate::raster::memory::smaps_kb(mid, "Rss") else {
            return;
        };
        px.fill_path(
            &p,
            &Paint::default(),
            FillRule::NonZero,
            &Affine::IDENTITY,
            None,
        )
        .unwrap();
        let after = crate::raster::memory::smaps_kb(mid, "Rss").unwrap();
        assert!(px.pixel(2001, 2001).unwrap()[3] == 255);
        if after.saturating_sub(before) <= 64 {
            return;
        }
        grew.push(after - before);
    }
    panic!("the mapping grew by {grew:?} kB");
}

#[test]
fn zero_and_huge_sizes_are_refused() {
    assert_eq!(Pixmap::new(0, 10), Err(RasterError::ZeroSize));
    assert!(matches!(
        Pixmap::new(100_000, 100_000),
        Err(RasterError::TooLarge { .. })
    ));
    assert!(matches!(
        Pixmap::new(u32::MAX, u32::MAX),
        Err(RasterError::TooLarge { .. })
    ));
}

#[test]
fn pixel_data_of_the_wrong_length_is_refused_as_such() {
    assert_eq!(
        Pixmap::from_data(2, 2, vec![0; 15]),
        Err(RasterError::WrongLength {
            expected: 16,
            got: 15
        })
    );
    assert!(Pixmap::from_data(2, 2, vec![0; 16]).is_ok());
    assert_eq!(Pixmap::from_data(0, 2, vec![]), Err(RasterError::ZeroSize));
}

#[test]
fn half_covered_pixel_blends() {
    let mut p = Pixmap::new(2, 1).unwrap();
    p.fill(Color::WHITE);
    let mut b = PathBuilder::new();
    b.move_to(0.0, 0.0)
        .line_to(0.5, 0.0)
        .line_to(0.5, 1.0)
        .line_to(0.0, 1.0)
        .close();
    let path = b.finish().unwrap();
    p.fill_path(
        &path,
        &Paint::default(),
        FillRule::NonZero,
        &Affine::IDENTITY,
        None,
    )
    .unwrap();
    assert_eq!(p.pixel(0, 0), Some([127, 127, 127, 255]));
    assert_eq!(p.pixel(1, 0), Some([255, 255, 255, 255]));
    let mut q = Pixmap::new(1, 1).unwrap();
    q.fill(Color::WHITE);
    let paint = Paint {
        blend: BlendSpace::Linear,
        ..Paint::default()
    };
    q.fill_path(&path, &paint, FillRule::NonZero, &Affine::IDENTITY, None)
        .unwrap();
    // Coverage 128/255 of black over white leaves 1 − 128/255 = 0.49804 of the light;
    // encoded: 1.055 · 0.49804^(1/2.4) − 0.055 = 0.73405 → 187.2 → 187.
    assert_eq!(q.pixel(0, 0), Some([187, 187, 187, 255]));
}

#[test]
fn png_round_trip() {
    let mut p = Pixmap::new(3, 2).unwrap();
    p.fill(Color::rgba(10, 200, 30, 255));
    let q = Pixmap::decode_png(&p.encode_png().unwrap()).unwrap();
    assert_eq!(p, q);
    assert!(Pixmap::decode_png(b"not a png").is_err());
}

/// Source-over of premultiplied `src` at coverage `c / 255` onto `d` as the compositor
/// specifies it, bit for bit: an opaque colour as `round(s·c/255) + round(d·(255 − c)/255)`, a
/// translucent one rounded once, `round(s·c/255 + d·(1 − αs·c/255²))`. Either is within 1/255
/// of the exact value, which this checks too.
fn over(src: [u8; 4], c: u8, d: [u8; 4]) -> [u8; 4] {
    let cf = c as f64 / 255.0;
    let a = src[3] as f64 / 255.0 * cf;
    let out = [0, 1, 2, 3].map(|k| {
        if src[3] == 255 {
            (src[k] as f64 * cf).round() + (d[k] as f64 * (255.0 - c as f64) / 255.0).round()
        } else {
            (src[k] as f64 * cf + d[k] as f64 * (1.0 - a)).round()
        }
    });
    for k in 0..4 {
        let exact = src[k] as f64 * cf + d[k] as f64 * (1.0 - a);
        assert!((out[k] - exact).abs() <= 1.0, "{src:?} at {c} over {d:?}");
    }
    out.map(|v| v.min(255.0) as u8)
}

#[test]
fn lane_blend_is_the_blend_of_each_channel() {
    // Every coverage, over pixels with channels above their alpha too (bytes of a user's
    // buffer), one pixel at a time and in spans of whole blocks and a tail.
    let dests = [
        [0, 0, 0, 0],
        [255, 255, 255, 255],
        [255, 255, 255, 0],
        [1, 128, 254, 200],
        [200, 17, 90, 90],
        [0, 0, 0, 255],
    ];
    for src in [
        [20, 60, 200, 255],
        [255, 255, 255, 255],
        [128, 0, 77, 128],
        [9, 250, 3, 11],
        [0, 0, 0, 0],
    ] {
        for c in 0..=255u8 {
            for d in dests {
                let color = Color::rgba(src[0], src[1], src[2], src[3]);
                let mut px = d;
                composite_span(&mut px, &[c], color, BlendSpace::Srgb);
                let pre = color.premultiplied();
                let want = if c == 0 { d } else { over(pre, c, d) };
                assert_eq!(px, want, "src {src:?} c {c} over {d:?}");
            }
        }
    }
    // Spans of 16 + 16 + 16 + 5 pixels: a block of mixed coverage, one clear, one full,
    // and a tail, over the pixels above in turn.
    let covs: Vec<u8> = (0..53)
        .map(|k| match k {
            0..=15 => (k * 37 % 256) as u8,
            16..=31 => 0,
            32..=47 => 255,
            _ => (k * 91 % 256) as u8,
        })
        .collect();
    for src in [[20, 60, 200, 255], [128, 0, 77, 128]] {
        let color = Color::rgba(src[0], src[1], src[2], src[3]);
        let pre = color.premultiplied();
        let mut px: Vec<u8> = (0..53).flat_map(|k| dests[k % dests.len()]).collect();
        let want: Vec<u8> = (0..53)
            .flat_map(|k| {
                let d = dests[k % dests.len()];
                if covs[k] == 0 {
                    d
                } else {
                    over(pre, covs[k], d)
                }
            })
            .collect();
        composite_span(&mut px, &covs, color, BlendSpace::Srgb);
        assert_eq!(px, want, "src {src:?}");
    }
}
