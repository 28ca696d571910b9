//! Blend modes and gradients against f64 evaluations of their definitions: the W3C
//! Compositing and Blending formulas, written here again in f64 from the specification
//! (premultiplied colour `co = cs·(1 − αb) + cb·(1 − αs) + αs·αb·B(Cs, Cb)`), and gradients
//! evaluated from their stops in f64.

use super::*;
use crate::geom::{Affine, Point};
use crate::image::Pixmap;
use crate::path::Path;
use crate::raster::FillRule;
use proptest::prelude::*;

type C64 = [f64; 4];

fn lum(c: [f64; 3]) -> f64 {
    0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]
}

fn clip_color(c: [f64; 3]) -> [f64; 3] {
    let l = lum(c);
    let n = c.iter().copied().fold(f64::INFINITY, f64::min);
    let x = c.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let mut c = c;
    if n < 0.0 {
        c = c.map(|v| l + (v - l) * l / (l - n));
    }
    if x > 1.0 {
        c = c.map(|v| l + (v - l) * (1.0 - l) / (x - l));
    }
    c
}

fn set_lum(c: [f64; 3], l: f64) -> [f64; 3] {
    let d = l - lum(c);
    clip_color(c.map(|v| v + d))
}

fn sat(c: [f64; 3]) -> f64 {
    c.iter().copied().fold(f64::NEG_INFINITY, f64::max)
        - c.iter().copied().fold(f64::INFINITY, f64::min)
}

fn set_sat(c: [f64; 3], s: f64) -> [f64; 3] {
    // The spec's Cmax/Cmid/Cmin form.
    let mut idx = [0usize, 1, 2];
    idx.sort_by(|&a, &b| c[a].total_cmp(&c[b]));
    let (mn, md, mx) = (idx[0], idx[1], idx[2]);
    let mut out = [0.0; 3];
    if c[mx] > c[mn] {
        out[md] = (c[md] - c[mn]) * s / (c[mx] - c[mn]);
        out[mx] = s;
    }
    out[mn] = 0.0;
    out
}

fn b_sep(mode: BlendMode, cs: f64, cb: f64) -> f64 {
    let hard = |cs: f64, cb: f64| {
        if cs <= 0.5 {
            cb * 2.0 * cs
        } else {
            // screen(cb, 2cs − 1)
            let s = 2.0 * cs - 1.0;
            cb + s - cb * s
        }
    };
    match mode {
        BlendMode::Multiply => cs * cb,
        BlendMode::Screen => cb + cs - cb * cs,
        BlendMode::Overlay => hard(cb, cs),
        BlendMode::Darken => cs.min(cb),
        BlendMode::Lighten => cs.max(cb),
        BlendMode::ColorDodge => {
            if cb == 0.0 {
                0.0
            } else if cs == 1.0 {
                1.0
            } else {
                (cb / (1.0 - cs)).min(1.0)
            }
        }
        BlendMode::ColorBurn => {
            if cb == 1.0 {
                1.0
            } else if cs == 0.0 {
                0.0
            } else {
                1.0 - ((1.0 - cb) / cs).min(1.0)
            }
        }
        BlendMode::HardLight => hard(cs, cb),
        BlendMode::SoftLight => {
            if cs <= 0.5 {
                cb - (1.0 - 2.0 * cs) * cb * (1.0 - cb)
            } else {
                let d = if cb <= 0.25 {
                    ((16.0 * cb - 12.0) * cb + 4.0) * cb
                } else {
                    cb.sqrt()
                };
                cb + (2.0 * cs - 1.0) * (d - cb)
            }
        }
        BlendMode::Difference => (cs - cb).abs(),
        BlendMode::Exclusion => cs + cb - 2.0 * cs * cb,
        _ => unreachable!(),
    }
}

/// The W3C result in f64, premultiplied.
fn reference(mode: BlendMode, s: C64, b: C64) -> C64 {
    let (sa, ba) = (s[3], b[3]);
    let pd = |fa: f64, fb: f64| [0, 1, 2, 3].map(|k| s[k] * fa + b[k] * fb);
    let un = |c: C64| {
        if c[3] > 0.0 {
            [c[0] / c[3], c[1] / c[3], c[2] / c[3]]
        } else {
            [0.0; 3]
        }
    };
    let over = |bl: [f64; 3]| {
        let mut r = [0.0; 4];
        for k in 0..3 {
            r[k] = s[k] * (1.0 - ba) + b[k] * (1.0 - sa) + sa * ba * bl[k];
        }
        r[3] = sa + ba - sa * ba;
        r
    };
    let (cs, cb) = (un(s), un(b));
    match mode {
        BlendMode::Clear => [0.0; 4],
        BlendMode::Source => s,
        BlendMode::Destination => b,
        BlendMode::SourceOver => pd(1.0, 1.0 - sa),
        BlendMode::DestinationOver => pd(1.0 - ba, 1.0),
        BlendMode::SourceIn => pd(ba, 0.0),
        BlendMode::DestinationIn => pd(0.0, sa),
        BlendMode::SourceOut => pd(1.0 - ba, 0.0),
        BlendMode::DestinationOut => pd(0.0, 1.0 - sa),
        BlendMode::SourceAtop => {
            let mut r = pd(ba, 1.0 - sa);
            r[3] = ba;
            r
        }
        BlendMode::DestinationAtop => {
            let mut r = pd(1.0 - ba, sa);
            r[3] = sa;
            r
        }
        BlendMode::Xor => pd(1.0 - ba, 1.0 - sa),
        BlendMode::Plus => pd(1.0, 1.0).map(|v| v.min(1.0)),
        BlendMode::Modulate => [0, 1, 2, 3].map(|k| s[k] * b[k]),
        BlendMode::Hue => over(set_lum(set_sat(cs, sat(cb)), lum(cb))),
        BlendMode::Saturation => over(set_lum(set_sat(cb, sat(cs)), lum(cb))),
        BlendMode::Color => over(set_lum(cs, lum(cb))),
        BlendMode::Luminosity => over(set_lum(cb, lum(cs))),
        m => over([0, 1, 2].map(|k| b_sep(m, cs[k], cb[k]))),
    }
}

/// A premultiplied colour from straight RGB and alpha bytes, as a pixmap holds it.
fn premul(rgb: [u8; 3], a: u8) -> [u8; 4] {
    let p = |c: u8| ((c as u32 * a as u32 + 127) / 255) as u8;
    [p(rgb[0]), p(rgb[1]), p(rgb[2]), a]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Every mode on random premultiplied bytes: within 1/255 of the f64 formula, colours at
    /// most alpha.
    #[test]
    fn blend_modes_match_the_w3c_formulas(
        s in (any::<[u8; 3]>(), any::<u8>()),
        d in (any::<[u8; 3]>(), any::<u8>()),
        mode in 0usize..29,
    ) {
        let mode = BlendMode::ALL[mode];
        let (s, d) = (premul(s.0, s.1), premul(d.0, d.1));
        let f32s = s.map(|v| v as f32 / 255.0);
        let f32d = d.map(|v| v as f32 / 255.0);
        let got = mode.blend(f32s, f32d);
        let want = reference(mode, s.map(|v| v as f64 / 255.0), d.map(|v| v as f64 / 255.0));
        for k in 0..4 {
            prop_assert!(((got[k] as f64) - want[k]).abs() * 255.0 <= 1.0,
                "{:?} {:?} over {:?}: {:?} vs {:?}", mode, s, d, got, want);
        }
        for k in 0..3 {
            prop_assert!(got[k] <= got[3] + 1e-6);
        }
    }

    /// Through a pixmap: a rectangle of one colour in each mode onto random pixels, at
    /// random coverage (a rectangle's partly covered column), within 1/255 of
    /// `d + c·(B(s, d) − d)` in f64.
    #[test]
    fn composited_pixels_match_the_formula_at_any_coverage(
        s in (any::<[u8; 3]>(), any::<u8>()),
        d in (any::<[u8; 3]>(), any::<u8>()),
        mode in 0usize..29,
        cover in 0.0f64..1.0,
    ) {
        let mode = BlendMode::ALL[mode];
        let dst = premul(d.0, d.1);
        let mut px = Pixmap::from_data(2, 1, [dst, dst].concat()).unwrap();
        let color = Color::rgba(s.0[0], s.0[1], s.0[2], s.1);
        let paint = Paint { blend_mode: mode, ..Paint::solid(color) };
        let rect = Path::from_svg(&format!("M 0 0 H {} V 1 H 0 Z", 1.0 + cover)).unwrap();
        px.fill_path(&rect, &paint, FillRule::NonZero, &Affine::IDENTITY, None).unwrap();
        // The shader's colour premultiplied in f64, as the paint holds it.
        let a = s.1 as f64 / 255.0;
        let src = [s.0[0], s.0[1], s.0[2]].map(|v| v as f64 / 255.0 * a);
        let src = [src[0], src[1], src[2], a];
        let dd = dst.map(|v| v as f64 / 255.0);
        let r = reference(mode, src, dd);
        for (x, c) in [(0u32, 1.0), (1, (cover * 255.0).round() / 255.0)] {
            let got = px.pixel(x, 0).unwrap();
            for k in 0..4 {
                let want = (dd[k] + c * (r[k].min(1.0) - dd[k])) * 255.0;
                prop_assert!((got[k] as f64 - want).abs() <= 1.0,
                    "{:?} at {}: {:?} vs {}", mode, c, got, want);
            }
            prop_assert!(got[..3].iter().all(|&v| v <= got[3]));
        }
    }
}

fn bw() -> Gradient {
    Gradient::new(vec![
        GradientStop::new(0.0, Color::rgba(255, 0, 0, 255)),
        GradientStop::new(0.4, Color::rgba(0, 0, 255, 128)),
        GradientStop::new(1.0, Color::rgba(0, 200, 40, 255)),
    ])
    .unwrap()
}

/// The f64 colour of `bw()` at `t` in `[0, 1]`: premultiplied stops, interpolated in sRGB.
fn bw_ref(t: f64) -> C64 {
    let stops = [
        (0.0, [255.0, 0.0, 0.0, 255.0]),
        (0.4, [0.0, 0.0, 255.0, 128.0]),
        (1.0, [0.0, 200.0, 40.0, 255.0]),
    ];
    let pm = |c: [f64; 4]| {
        let a = c[3] / 255.0;
        [c[0] / 255.0 * a, c[1] / 255.0 * a, c[2] / 255.0 * a, a]
    };
    let t = t.clamp(0.0, 1.0);
    let i = if t <= 0.4 { 0 } else { 1 };
    let (t0, c0) = stops[i];
    let (t1, c1) = stops[i + 1];
    let f = (t - t0) / (t1 - t0);
    let (a, b) = (pm(c0), pm(c1));
    [0, 1, 2, 3].map(|k| a[k] + (b[k] - a[k]) * f)
}

#[test]
fn linear_gradients_are_their_stops_at_pixel_centres() {
    // From (10, 5) to (90, 45) under a rotation and scale: every pixel is the f64 colour at
    // its centre mapped back, within 1/255.
    let t = Affine::translate(3.0, 1.0) * Affine::scale(1.5, 1.0);
    let (p0, p1) = (Point::new(10.0, 5.0), Point::new(90.0, 45.0));
    let shader = LinearGradient::new(p0, p1, bw(), Affine::rotate(0.05)).unwrap();
    let mut px = Pixmap::new(160, 60).unwrap();
    let rect = Path::from_svg("M -10 -10 H 200 V 200 H -10 Z").unwrap();
    px.fill_path(&rect, &Paint::shader(shader), FillRule::NonZero, &t, None)
        .unwrap();
    let inv = (t * Affine::rotate(0.05)).inverse().unwrap();
    let d = p1 - p0;
    let mut worst = 0.0f64;
    for y in 0..60 {
        for x in 0..160 {
            let q = inv * Point::new(x as f64 + 0.5, y as f64 + 0.5);
            let tt = (q - p0).dot(d) / d.dot(d);
            let want = bw_ref(tt);
            let got = px.pixel(x, y).unwrap();
            for k in 0..4 {
                worst = worst.max((got[k] as f64 - want[k] * 255.0).abs());
            }
        }
    }
    assert!(worst <= 1.0, "{worst}");
}

#[test]
fn radial_gradients_take_the_largest_circle_through_each_point() {
    // Focal circle (30, 30, r 5) to (40, 32, r 25): t solved in f64 for each pixel centre.
    let (c0, r0, c1, r1) = (Point::new(30.0, 30.0), 5.0, Point::new(40.0, 32.0), 25.0);
    let shader = RadialGradient::new(
        c0,
        r0,
        c1,
        r1,
        bw().with_spread(SpreadMode::Reflect),
        Affine::IDENTITY,
    )
    .unwrap();
    let mut px = Pixmap::new(80, 64).unwrap();
    px.fill_rect(
        crate::geom::Rect::new(0.0, 0.0, 80.0, 64.0),
        &Paint::shader(shader),
        &Affine::IDENTITY,
        None,
    )
    .unwrap();
    let mut worst = 0.0f64;
    for y in 0..64 {
        for x in 0..80 {
            let p = Point::new(x as f64 + 0.5, y as f64 + 0.5);
            // Bisect for the largest t in [−50, 50] with |p − c(t)| = r(t), r(t) ≥ 0.
            let f = |t: f64| {
                let c = c0 + (c1 - c0) * t;
                (p - c).length() - (r0 + (r1 - r0) * t)
            };
            let mut t = None;
            let n = 20000;
            for i in (0..n).rev() {
                let (a, b) = (
                    -50.0 + 100.0 * i as f64 / n as f64,
                    -50.0 + 100.0 * (i + 1) as f64 / n as f64,
                );
                if r0 + (r1 - r0) * b < 0.0 {
                    break;
                }
                if f(a).signum() != f(b).signum() {
                    let (mut lo, mut hi) = (a, b);
                    for _ in 0..60 {
                        let m = 0.5 * (lo + hi);
                        if f(m).signum() == f(lo).signum() {
                            lo = m
                        } else {
                            hi = m
                        }
                    }
                    t = Some(0.5 * (lo + hi));
                    break;
                }
            }
            let want = match t {
                Some(t) => {
                    let m = t.abs() % 2.0;
                    bw_ref(if m > 1.0 { 2.0 - m } else { m })
                }
                None => [0.0; 4],
            };
            let got = px.pixel(x, y).unwrap();
            for k in 0..4 {
                worst = worst.max((got[k] as f64 - want[k] * 255.0).abs());
            }
        }
    }
    assert!(worst <= 1.0, "{worst}");
}

#[test]
fn stops_at_one_offset_make_a_hard_edge_and_spreads_are_exact_at_the_period() {
    let g = Gradient::new(vec![
        GradientStop::new(0.0, Color::BLACK),
        GradientStop::new(0.5, Color::BLACK),
        GradientStop::new(0.5, Color::WHITE),
        GradientStop::new(1.0, Color::WHITE),
    ])
    .unwrap();
    assert_eq!(g.color_at(0.499_99), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(g.color_at(0.5), [1.0; 4]);
    let ramp = Gradient::new(vec![
        GradientStop::new(0.0, Color::BLACK),
        GradientStop::new(1.0, Color::WHITE),
    ])
    .unwrap();
    let rep = ramp.clone().with_spread(SpreadMode::Repeat);
    let refl = ramp.clone().with_spread(SpreadMode::Reflect);
    for k in -3..4 {
        let k = k as f32;
        assert_eq!(rep.color_at(k + 0.25), ramp.color_at(0.25), "{k}");
        assert_eq!(rep.color_at(k), ramp.color_at(0.0), "{k}");
        assert_eq!(refl.color_at(2.0 * k + 0.25), ramp.color_at(0.25));
        assert_eq!(refl.color_at(2.0 * k + 1.0), ramp.color_at(1.0));
        assert_eq!(refl.color_at(2.0 * k + 1.75), ramp.color_at(0.25));
    }
    // Pad: the ends go on.
    assert_eq!(ramp.color_at(-7.0), [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(ramp.color_at(7.0), [1.0; 4]);
}

#[test]
fn linear_light_interpolation_decodes_the_stops() {
    // Half way from black to white in linear light is 0.5 linear: 0.7354 encoded.
    let g = Gradient::new(vec![
        GradientStop::new(0.0, Color::BLACK),
        GradientStop::new(1.0, Color::WHITE),
    ])
    .unwrap()
    .with_interpolation(ColorInterpolation::LinearRgb);
    let c = g.color_at(0.5);
    assert!((c[0] - 0.735_36).abs() < 2e-4, "{c:?}");
}

#[test]
fn degenerate_gradients_paint_as_svg_and_skia_do_and_bad_ones_are_errors() {
    let p = Point::new(5.0, 5.0);
    let last = Color::rgba(0, 200, 40, 255);
    assert_eq!(
        LinearGradient::new(p, p, bw(), Affine::IDENTITY).unwrap(),
        Shader::Solid(last)
    );
    // Equal circles, as Skia and Chrome paint them (and the resvg suite's
    // `radialGradient/fr=0.5` reference shows): padded, the first stop inside and the last
    // outside; of radius 0, the last stop; repeated or reflected, the mean of the stops.
    let equal = RadialGradient::new(p, 3.0, p, 3.0, bw(), Affine::IDENTITY).unwrap();
    let first = Color::rgba(255, 0, 0, 255)
        .premultiplied()
        .map(|v| v as f32 / 255.0);
    let last_f = last.premultiplied().map(|v| v as f32 / 255.0);
    assert_eq!(equal.color_at(Point::new(6.0, 5.0)), first);
    assert_eq!(equal.color_at(Point::new(9.0, 5.0)), last_f);
    assert_eq!(
        RadialGradient::new(p, 0.0, p, 0.0, bw(), Affine::IDENTITY).unwrap(),
        Shader::Solid(last)
    );
    // Black to white, repeated: the mean is mid grey, ½ · 255 rounded.
    for spread in [SpreadMode::Repeat, SpreadMode::Reflect] {
        let ramp = Gradient::new(vec![
            GradientStop::new(0.0, Color::BLACK),
            GradientStop::new(1.0, Color::WHITE),
        ])
        .unwrap()
        .with_spread(spread);
        assert_eq!(
            RadialGradient::new(p, 3.0, p, 3.0, ramp, Affine::IDENTITY).unwrap(),
            Shader::Solid(Color::rgba(128, 128, 128, 255))
        );
    }
    let one = Gradient::new(vec![GradientStop::new(0.3, Color::WHITE)]).unwrap();
    assert_eq!(
        LinearGradient::new(p, Point::new(9.0, 9.0), one, Affine::IDENTITY).unwrap(),
        Shader::Solid(Color::WHITE)
    );
    assert_eq!(Gradient::new(vec![]), Err(PaintError::NoStops));
    assert!(Gradient::new(vec![GradientStop::new(f64::NAN, Color::WHITE)]).is_err());
    let nan = Point::new(f64::NAN, 0.0);
    assert!(LinearGradient::new(nan, p, bw(), Affine::IDENTITY).is_err());
    assert!(RadialGradient::new(p, 0.0, p, f64::INFINITY, bw(), Affine::IDENTITY).is_err());
    assert!(RadialGradient::new(p, -1.0, p, 2.0, bw(), Affine::IDENTITY).is_err());
    assert!(
        LinearGradient::new(p, Point::new(1.0, 1.0), bw(), Affine::scale(f64::NAN, 1.0)).is_err()
    );
}

#[test]
fn crisp_edges_cover_pixels_whose_centres_are_inside() {
    // A triangle with edges at every angle: aliased, each pixel is 255 exactly when its
    // centre is inside (by the triangle's three half-planes here), else untouched.
    let (a, b, c) = (
        Point::new(3.3, 2.1),
        Point::new(57.9, 20.6),
        Point::new(14.2, 44.7),
    );
    let tri = Path::from_svg(&format!(
        "M {} {} L {} {} L {} {} Z",
        a.x, a.y, b.x, b.y, c.x, c.y
    ))
    .unwrap();
    let paint = Paint {
        anti_alias: false,
        ..Paint::default()
    };
    let mut px = Pixmap::new(64, 48).unwrap();
    px.fill_path(&tri, &paint, FillRule::NonZero, &Affine::IDENTITY, None)
        .unwrap();
    let side = |p: Point, q: Point, r: Point| (q - p).cross(r - p);
    for y in 0..48 {
        for x in 0..64 {
            let m = Point::new(x as f64 + 0.5, y as f64 + 0.5);
            let inside = side(a, b, m) > 0.0 && side(b, c, m) > 0.0 && side(c, a, m) > 0.0;
            let want = if inside { 255 } else { 0 };
            assert_eq!(px.pixel(x, y).unwrap()[3], want, "({x}, {y})");
        }
    }
}

#[test]
fn clip_masks_multiply_coverage_and_must_fit() {
    use crate::raster::Mask;
    let mut clip = Mask::new(4, 1).unwrap();
    clip.data.copy_from_slice(&[255, 128, 0, 64]);
    let mut px = Pixmap::new(4, 1).unwrap();
    let rect = Path::from_svg("M 0 0 H 4 V 1 H 0 Z").unwrap();
    px.fill_path(
        &rect,
        &Paint::default(),
        FillRule::NonZero,
        &Affine::IDENTITY,
        Some(&clip),
    )
    .unwrap();
    let alpha: Vec<u8> = (0..4).map(|x| px.pixel(x, 0).unwrap()[3]).collect();
    assert_eq!(alpha, [255, 128, 0, 64]);
    let small = Mask::new(2, 1).unwrap();
    assert!(px
        .fill_path(
            &rect,
            &Paint::default(),
            FillRule::NonZero,
            &Affine::IDENTITY,
            Some(&small)
        )
        .is_err());
}

#[test]
fn masks_from_pixmaps_take_alpha_or_luminance() {
    use crate::raster::{Mask, MaskType};
    let px = Pixmap::from_data(2, 1, vec![255, 255, 255, 255, 0, 128, 0, 128]).unwrap();
    assert_eq!(Mask::from_pixmap(&px, MaskType::Alpha).data, [255, 128]);
    // 0.7154 · 128 = 91.6.
    assert_eq!(Mask::from_pixmap(&px, MaskType::Luminance).data, [255, 92]);
}

#[test]
fn pixmaps_draw_exactly_at_whole_pixels_and_smoothly_between() {
    // A 3 × 2 image drawn at (1, 1): the same pixels. A horizontal ramp drawn scaled 4×:
    // bilinear, Catmull-Rom and Mitchell reproduce a linear ramp between the centres.
    let img = Pixmap::from_data(
        3,
        2,
        vec![
            255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 10, 20, 30, 40, 0, 0, 0, 0, 90, 90, 90,
            90,
        ],
    )
    .unwrap();
    let mut px = Pixmap::new(5, 4).unwrap();
    px.draw_pixmap(1, 1, &img, &PixmapPaint::default(), &Affine::IDENTITY, None)
        .unwrap();
    for y in 0..2 {
        for x in 0..3 {
            assert_eq!(px.pixel(x + 1, y + 1), img.pixel(x, y));
        }
    }
    assert_eq!(px.pixel(0, 0), Some([0; 4]));
    let ramp: Vec<u8> = (0..8u8)
        .flat_map(|i| [i * 30, i * 30, i * 30, 255])
        .collect();
    let ramp = Pixmap::from_data(8, 1, ramp).unwrap();
    for quality in [
        FilterQuality::Bilinear,
        FilterQuality::Bicubic,
        FilterQuality::Mitchell,
    ] {
        let mut px = Pixmap::new(32, 4).unwrap();
        let paint = PixmapPaint {
            quality,
            ..PixmapPaint::default()
        };
        px.draw_pixmap(0, 0, &ramp, &paint, &Affine::scale(4.0, 4.0), None)
            .unwrap();
        // Device x + ½ is image u = (x + ½)/4; between centres 0.5 and 7.5 the ramp is
        // 30·(u − ½) (the cubics reach one pixel further on each side, where the padded
        // edge bends it: from centre 1.5 to 6.5).
        let xs = match quality {
            FilterQuality::Bicubic | FilterQuality::Mitchell => 6..26,
            _ => 2..30,
        };
        for x in xs {
            let u = (x as f64 + 0.5) / 4.0;
            let want = 30.0 * (u - 0.5);
            let got = px.pixel(x, 1).unwrap()[0] as f64;
            assert!(
                (got - want).abs() <= 1.0,
                "{quality:?} x {x}: {got} vs {want}"
            );
        }
    }
}

#[test]
fn layers_composite_with_opacity_and_a_mask() {
    use crate::raster::{Mask, MaskType};
    // Two overlapping squares drawn into a layer, the layer at half opacity: where they
    // overlap the pixel is the layer's colour at half, not two halves stacked (group
    // opacity).
    let mut layer = Pixmap::new(8, 1).unwrap();
    let red = Paint::solid(Color::rgba(255, 0, 0, 255));
    for d in ["M 0 0 H 5 V 1 H 0 Z", "M 3 0 H 8 V 1 H 3 Z"] {
        layer
            .fill_path(
                &Path::from_svg(d).unwrap(),
                &red,
                FillRule::NonZero,
                &Affine::IDENTITY,
                None,
            )
            .unwrap();
    }
    let mut px = Pixmap::new(8, 1).unwrap();
    px.fill(Color::WHITE);
    let mut mask_px = Pixmap::new(8, 1).unwrap();
    mask_px.fill(Color::WHITE);
    let mut mask = Mask::from_pixmap(&mask_px, MaskType::Luminance);
    mask.data[7] = 0;
    let paint = PixmapPaint {
        opacity: 0.5,
        ..PixmapPaint::default()
    };
    px.draw_pixmap(0, 0, &layer, &paint, &Affine::IDENTITY, Some(&mask))
        .unwrap();
    assert_eq!(px.pixel(4, 0), Some([255, 128, 128, 255]));
    assert_eq!(px.pixel(0, 0), Some([255, 128, 128, 255]));
    assert_eq!(px.pixel(7, 0), Some([255, 255, 255, 255]));
}
