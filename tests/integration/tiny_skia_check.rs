//! Cross-check against tiny-skia: same paths, both rasterizers, close agreement.
//!
//! tiny-skia's anti-aliasing supersamples (4× vertically with 1/256 horizontal precision), so it
//! is the less exact of the two; this catches gross errors (winding, offsets, missed edges).

use casteljau::geom::{Affine, Point};
use casteljau::path::{Path, PathEl};
use casteljau::raster::{fill_mask, FillRule};
use proptest::prelude::*;

/// Mean |difference| per pixel, in 1/255, over the pixels either rasterizer covers. Measured on
/// this corpus (2026-12-13) at the default tolerance 0.005 px: worst path 7.06, average 1.99
/// (at 0.01 px it was 5.75 and 2.38). tiny-skia's 4× vertical supersampling accounts for it:
/// every path is also checked against the exact area below, where ours must stay within
/// 0.5/255 on average (and 8/255 in every pixel). A path past it (slivers: one found on
/// 2026-12-14 gave 8.1) is judged by the exact area: tiny-skia must be at least 4× further off.
const MAX_MEAN_DIFF: f64 = 7.5;

/// Paths of at least this many px² of coverage must match tiny-skia's total within 1 %, or else
/// match the exact area within 0.2 % (tiny-skia was measured 1.1 % below the exact area on one
/// such path, with edges along a pixel boundary); smaller slivers are judged in the corpus total.
const MIN_AREA_FOR_RATIO: u64 = 1000;

pub fn tiny_skia_mask(path: &Path, rule: FillRule, w: u32, h: u32) -> Option<Vec<u8>> {
    let tp = ts_path(path)?;
    let mut m = tiny_skia::Mask::new(w, h)?;
    let fr = match rule {
        FillRule::NonZero => tiny_skia::FillRule::Winding,
        FillRule::EvenOdd => tiny_skia::FillRule::EvenOdd,
    };
    m.fill_path(&tp, fr, true, tiny_skia::Transform::identity());
    Some(m.data().to_vec())
}

/// (total coverage ratio, mean |diff| over pixels either covers, in 1/255)
pub fn compare(path: &Path, rule: FillRule, w: u32, h: u32) -> Option<(f64, f64)> {
    let ours = fill_mask(path, &Affine::IDENTITY, rule, w, h).unwrap();
    let theirs = tiny_skia_mask(path, rule, w, h)?;
    let (mut so, mut st, mut diff, mut n) = (0u64, 0u64, 0u64, 0u64);
    for (&a, &b) in ours.data.iter().zip(&theirs) {
        so += a as u64;
        st += b as u64;
        if a != 0 || b != 0 {
            diff += (a as i64 - b as i64).unsigned_abs();
            n += 1;
        }
    }
    if st == 0 && so == 0 {
        return Some((1.0, 0.0));
    }
    Some((so as f64 / st.max(1) as f64, diff as f64 / n.max(1) as f64))
}

/// Exact coverage in the 128 × 128 image, from the outline flattened at 1e-4 px.
fn exact_coverage(path: &Path, rule: FillRule) -> Vec<f64> {
    let mut polys: Vec<Vec<Point>> = Vec::new();
    casteljau::flatten::flatten(path, 1e-4, |el| match el {
        PathEl::MoveTo(p) => polys.push(vec![p]),
        PathEl::LineTo(p) => polys.last_mut().unwrap().push(p),
        _ => {}
    });
    crate::exact::coverage(&polys, rule, 128, 128, 256)
}

fn exact_area(path: &Path, rule: FillRule) -> f64 {
    exact_coverage(path, rule).iter().sum()
}

/// Our (mean, max) |coverage − exact| in 1/255 over the pixels either covers.
fn error_against_exact(path: &Path, rule: FillRule) -> (f64, f64) {
    let ours = fill_mask(path, &Affine::IDENTITY, rule, 128, 128).unwrap();
    mask_error_against_exact(&ours.data, path, rule)
}

/// A 128 × 128 mask's (mean, max) |coverage − exact| in 1/255 over the pixels either covers.
fn mask_error_against_exact(mask: &[u8], path: &Path, rule: FillRule) -> (f64, f64) {
    let exact = exact_coverage(path, rule);
    let (mut sum, mut max, mut n) = (0.0, 0.0f64, 0usize);
    for (&o, &e) in mask.iter().zip(&exact) {
        if o != 0 || e > 0.0 {
            let d = (o as f64 - 255.0 * e).abs();
            sum += d;
            max = max.max(d);
            n += 1;
        }
    }
    (sum / n.max(1) as f64, max)
}

fn random_path(pts: &[Point], kinds: &[u8]) -> Path {
    let mut els = vec![PathEl::MoveTo(pts[0])];
    let mut i = 1;
    for k in kinds {
        if i + 3 > pts.len() {
            break;
        }
        els.push(match k % 3 {
            0 => PathEl::LineTo(pts[i]),
            1 => PathEl::QuadTo(pts[i], pts[i + 1]),
            _ => PathEl::CubicTo(pts[i], pts[i + 1], pts[i + 2]),
        });
        i += 1 + (k % 3) as usize;
    }
    els.push(PathEl::Close);
    Path::from_elements(els).unwrap()
}

proptest! {
    #![proptest_config(crate::proptest_config(200, "proptest-regressions/integration/tiny_skia_check.txt"))]

    #[test]
    fn random_curved_paths_agree(
        pts in prop::collection::vec((4.0..124.0f64, 4.0..124.0f64).prop_map(|(x, y)| Point::new(x, y)), 12..30),
        kinds in prop::collection::vec(any::<u8>(), 4..10),
        evenodd in any::<bool>(),
    ) {
        let rule = if evenodd { FillRule::EvenOdd } else { FillRule::NonZero };
        let path = random_path(&pts, &kinds);
        if let Some((ratio, mean)) = compare(&path, rule, 128, 128) {
            // Thin slivers make the ratio noisy; judge it when there is real area.
            let area = fill_mask(&path, &Affine::IDENTITY, rule, 128, 128).unwrap().data.iter().map(|&v| v as u64).sum::<u64>();
            if area > 255 * MIN_AREA_FOR_RATIO && (ratio - 1.0).abs() > 0.01 {
                // tiny-skia is the less exact of the two: where they differ by more than 1 %,
                // the exact area decides, and ours must be within 0.2 % of it.
                let exact = exact_area(&path, rule);
                let ours = area as f64 / 255.0;
                prop_assert!((ours - exact).abs() <= 0.002 * exact,
                    "ours {ours} vs tiny-skia ratio {ratio}, exact area {exact}");
            }
            let (exact_mean, exact_max) = error_against_exact(&path, rule);
            if mean > MAX_MEAN_DIFF {
                // Far from tiny-skia (slivers, which its 4× vertical supersampling gets wrong):
                // the exact area decides, and tiny-skia must be the one that is off.
                let theirs = tiny_skia_mask(&path, rule, 128, 128).unwrap();
                let (their_mean, _) = mask_error_against_exact(&theirs, &path, rule);
                prop_assert!(4.0 * exact_mean < their_mean,
                    "mean diff {mean} from tiny-skia; against the exact area ours {exact_mean}, theirs {their_mean}");
            }
            // Glyphs are held to 3/255 per pixel (glyphs.rs); here several chords of crossing
            // curves can share a pixel, each within the tolerance, so the per-pixel check only
            // catches gross errors (a winding or clipping bug costs tens to hundreds).
            prop_assert!(exact_mean <= 0.5 && exact_max <= 8.0, "against the exact area: mean {exact_mean}, max {exact_max}");
        }
    }
}

#[test]
fn sliver_path_where_tiny_skia_is_off_regression() {
    // Found by `random_curved_paths_agree`: two slivers and a curve. The mean difference from
    // tiny-skia is 8.1/255, over MAX_MEAN_DIFF, but against the exact area ours is 0.25/255 off
    // on average (1.4 at most) and tiny-skia's 7.5 (49 at most).
    let path = Path::from_svg(
        "M 102.37495136331573 48.65528224117376 L 58.793213413797744 4.0 \
         L 113.00947939294169 59.191099795040685 \
         Q 110.62190546318652 43.15585692072298 99.14531144908591 50.9739162667145 \
         L 4.0 115.83910816476916 Z",
    )
    .unwrap();
    let (_, mean) = compare(&path, FillRule::NonZero, 128, 128).unwrap();
    assert!(mean > MAX_MEAN_DIFF, "{mean}");
    let (ours, ours_max) = error_against_exact(&path, FillRule::NonZero);
    let theirs = tiny_skia_mask(&path, FillRule::NonZero, 128, 128).unwrap();
    let (theirs, _) = mask_error_against_exact(&theirs, &path, FillRule::NonZero);
    assert!(
        ours <= 0.5 && ours_max <= 2.0,
        "ours {ours} (max {ours_max})"
    );
    assert!(theirs > 5.0, "tiny-skia {theirs}");
}

#[test]
fn corpus_total_coverage_agrees_within_one_percent() {
    use proptest::strategy::ValueTree;
    use proptest::test_runner::TestRunner;
    let mut runner = TestRunner::deterministic();
    let strat = (
        prop::collection::vec(
            (4.0..124.0f64, 4.0..124.0f64).prop_map(|(x, y)| Point::new(x, y)),
            12..30,
        ),
        prop::collection::vec(any::<u8>(), 4..10),
    );
    let (mut ours, mut theirs) = (0u64, 0u64);
    for i in 0..150 {
        let (pts, kinds) = strat.new_tree(&mut runner).unwrap().current();
        let rule = if i % 2 == 0 {
            FillRule::NonZero
        } else {
            FillRule::EvenOdd
        };
        let path = random_path(&pts, &kinds);
        let Some(t) = tiny_skia_mask(&path, rule, 128, 128) else {
            continue;
        };
        theirs += t.iter().map(|&v| v as u64).sum::<u64>();
        ours += fill_mask(&path, &Affine::IDENTITY, rule, 128, 128)
            .unwrap()
            .data
            .iter()
            .map(|&v| v as u64)
            .sum::<u64>();
    }
    let ratio = ours as f64 / theirs as f64;
    assert!(
        theirs > 0 && (ratio - 1.0).abs() <= 0.01,
        "corpus coverage ratio {ratio}"
    );
}

/// tiny-skia's path for one of ours (f32 coordinates), or `None` when it has none.
fn ts_path(path: &Path) -> Option<tiny_skia::Path> {
    let mut pb = tiny_skia::PathBuilder::new();
    for el in path.elements() {
        match *el {
            PathEl::MoveTo(p) => pb.move_to(p.x as f32, p.y as f32),
            PathEl::LineTo(p) => pb.line_to(p.x as f32, p.y as f32),
            PathEl::QuadTo(a, p) => pb.quad_to(a.x as f32, a.y as f32, p.x as f32, p.y as f32),
            PathEl::CubicTo(a, b, p) => pb.cubic_to(
                a.x as f32, a.y as f32, b.x as f32, b.y as f32, p.x as f32, p.y as f32,
            ),
            PathEl::Close => pb.close(),
        }
    }
    pb.finish()
}

/// Mean and largest |difference| in 1/255 over the pixels either covers, and the ratio of
/// the total coverages.
fn agreement(a: &[u8], b: &[u8]) -> (f64, u8, f64) {
    let (mut sum, mut n, mut max, mut ta, mut tb) = (0u64, 0u64, 0u8, 0u64, 0u64);
    for (&x, &y) in a.iter().zip(b) {
        ta += x as u64;
        tb += y as u64;
        if x != 0 || y != 0 {
            let d = x.abs_diff(y);
            sum += d as u64;
            n += 1;
            max = max.max(d);
        }
    }
    (
        sum as f64 / n.max(1) as f64,
        max,
        ta as f64 / tb.max(1) as f64,
    )
}

/// Strokes: the same polylines and circles stroked by both, every join and cap, dashed or
/// not. Both outlines are polygons (tiny-skia's of lines; ours within 0.005 px), so they
/// differ by tiny-skia's 4× vertical supersampling, as fills do: measured 2026-12-18 at
/// most 2.9/255 on average over covered pixels, coverage totals within 0.4 %. The bounds
/// are those of the fill corpus (7.5) and 1 %.
#[test]
fn strokes_agree_with_tiny_skia() {
    use casteljau::stroke::{LineCap, LineJoin, Stroke, StrokeDash};
    let paths = [
        "M 10 80 L 30 12 L 48 78 L 70 30 L 90 50",
        "M 20 20 L 80 20 L 80 80 L 20 80 Z",
        "M 50 50 m 35 0 a 35 35 0 1 0 -70 0 a 35 35 0 1 0 70 0",
    ];
    let (w, h) = (100, 100);
    let mut worst = (0.0f64, 0.0f64);
    for d in paths {
        let path = Path::from_svg(d).unwrap();
        let tp = ts_path(&path).unwrap();
        for (cap, tcap) in [
            (LineCap::Butt, tiny_skia::LineCap::Butt),
            (LineCap::Round, tiny_skia::LineCap::Round),
            (LineCap::Square, tiny_skia::LineCap::Square),
        ] {
            for (join, tjoin) in [
                (LineJoin::Miter, tiny_skia::LineJoin::Miter),
                (LineJoin::MiterClip, tiny_skia::LineJoin::MiterClip),
                (LineJoin::Round, tiny_skia::LineJoin::Round),
                (LineJoin::Bevel, tiny_skia::LineJoin::Bevel),
            ] {
                for dashed in [false, true] {
                    let s = Stroke {
                        width: 6.0,
                        line_cap: cap,
                        line_join: join,
                        miter_limit: 3.0,
                        dash: if dashed {
                            StrokeDash::new(&[17.0, 6.0], 3.0).unwrap()
                        } else {
                            None
                        },
                    };
                    let ts = tiny_skia::Stroke {
                        width: 6.0,
                        line_cap: tcap,
                        line_join: tjoin,
                        miter_limit: 3.0,
                        dash: if dashed {
                            tiny_skia::StrokeDash::new(vec![17.0, 6.0], 3.0)
                        } else {
                            None
                        },
                    };
                    let mut ours = casteljau::Pixmap::new(w, h).unwrap();
                    ours.stroke_path(
                        &path,
                        &casteljau::Paint::default(),
                        &s,
                        &Affine::IDENTITY,
                        None,
                    )
                    .unwrap();
                    let ours: Vec<u8> = ours.data().chunks_exact(4).map(|p| p[3]).collect();
                    let mut theirs = tiny_skia::Mask::new(w, h).unwrap();
                    // tiny-skia's path stroker does not dash: its pixmap dashes first.
                    let dashed_tp = match &ts.dash {
                        Some(d) => tp.dash(d, 1.0).unwrap(),
                        None => tp.clone(),
                    };
                    let outline = dashed_tp.stroke(&ts, 1.0).unwrap();
                    theirs.fill_path(
                        &outline,
                        tiny_skia::FillRule::Winding,
                        true,
                        tiny_skia::Transform::identity(),
                    );
                    let (mean, _, ratio) = agreement(&ours, theirs.data());
                    worst = (worst.0.max(mean), worst.1.max((ratio - 1.0).abs()));
                    assert!(
                        mean <= MAX_MEAN_DIFF && (ratio - 1.0).abs() <= 0.01,
                        "{d} {s:?}: mean {mean:.2}/255, coverage ratio {ratio:.4}"
                    );
                }
            }
        }
    }
    eprintln!(
        "strokes vs tiny-skia: worst mean {:.2}/255, worst coverage ratio off by {:.4}",
        worst.0, worst.1
    );
}

/// Gradients: both evaluate at pixel centres; linear and two-point conical, every spread,
/// against tiny-skia's within 2/255 in every pixel (tiny-skia's f32 pipeline; measured
/// 2026-12-18: at most 1).
#[test]
fn gradients_agree_with_tiny_skia() {
    use casteljau::paint::{Gradient, GradientStop, LinearGradient, RadialGradient, SpreadMode};
    use casteljau::{Color, Paint, Pixmap, Point, Rect};
    let stops = [
        (0.0, [255, 0, 0, 255]),
        (0.3, [0, 0, 255, 255]),
        (1.0, [0, 200, 40, 255]),
    ];
    let (w, h) = (96u32, 64u32);
    let mut worst = 0u8;
    for (spread, tspread) in [
        (SpreadMode::Pad, tiny_skia::SpreadMode::Pad),
        (SpreadMode::Reflect, tiny_skia::SpreadMode::Reflect),
        (SpreadMode::Repeat, tiny_skia::SpreadMode::Repeat),
    ] {
        let g = Gradient::new(
            stops
                .iter()
                .map(|&(o, c)| GradientStop::new(o, Color::rgba(c[0], c[1], c[2], c[3])))
                .collect(),
        )
        .unwrap()
        .with_spread(spread);
        let ts_stops = || {
            stops
                .iter()
                .map(|&(o, c)| {
                    tiny_skia::GradientStop::new(
                        o as f32,
                        tiny_skia::Color::from_rgba8(c[0], c[1], c[2], c[3]),
                    )
                })
                .collect::<Vec<_>>()
        };
        let pt = |x: f64, y: f64| Point::new(x, y);
        let tp = |x: f32, y: f32| tiny_skia::Point::from_xy(x, y);
        let id = tiny_skia::Transform::identity();
        let cases = [
            (
                LinearGradient::new(pt(10.0, 5.0), pt(40.0, 30.0), g.clone(), Affine::IDENTITY)
                    .unwrap(),
                tiny_skia::LinearGradient::new(
                    tp(10.0, 5.0),
                    tp(40.0, 30.0),
                    ts_stops(),
                    tspread,
                    id,
                )
                .unwrap(),
            ),
            (
                RadialGradient::new(
                    pt(40.0, 30.0),
                    0.0,
                    pt(48.0, 32.0),
                    20.0,
                    g.clone(),
                    Affine::IDENTITY,
                )
                .unwrap(),
                tiny_skia::RadialGradient::new(
                    tp(40.0, 30.0),
                    0.0,
                    tp(48.0, 32.0),
                    20.0,
                    ts_stops(),
                    tspread,
                    id,
                )
                .unwrap(),
            ),
        ];
        for (ours, theirs) in cases {
            let mut a = Pixmap::new(w, h).unwrap();
            a.fill_rect(
                Rect::new(0.0, 0.0, w as f64, h as f64),
                &Paint::shader(ours),
                &Affine::IDENTITY,
                None,
            )
            .unwrap();
            let mut b = tiny_skia::Pixmap::new(w, h).unwrap();
            let p = tiny_skia::Paint {
                shader: theirs,
                ..Default::default()
            };
            b.fill_rect(
                tiny_skia::Rect::from_xywh(0.0, 0.0, w as f32, h as f32).unwrap(),
                &p,
                id,
                None,
            );
            let d = a
                .data()
                .iter()
                .zip(b.data())
                .map(|(x, y)| x.abs_diff(*y))
                .max()
                .unwrap();
            worst = worst.max(d);
            assert!(d <= 2, "{spread:?}: {d}/255");
        }
    }
    eprintln!("gradients vs tiny-skia: worst {worst}/255");
}

/// Blend modes: a translucent colour over a ramp of colours and alphas in every mode both
/// have, against tiny-skia's within 3/255 (its low-precision pipeline rounds on 8 bits).
/// The non-separable modes differ on purpose: tiny-skia's are off the W3C formulas, which
/// ours follow (`paint::tests`). At destination (0, 222, 195, 222) under luminosity the
/// formula gives green 196.3 (by hand: `SetLum(Cb, Lum(Cs))` clipped to (0, 0.766, 0.673)),
/// ours 196, tiny-skia 208; hue is 3 off. Those are bounded by 12 here.
#[test]
fn blend_modes_agree_with_tiny_skia() {
    use casteljau::{BlendMode, Color, Paint, Pixmap, Rect};
    let pairs = [
        (BlendMode::Clear, tiny_skia::BlendMode::Clear),
        (BlendMode::Source, tiny_skia::BlendMode::Source),
        (BlendMode::Destination, tiny_skia::BlendMode::Destination),
        (BlendMode::SourceOver, tiny_skia::BlendMode::SourceOver),
        (
            BlendMode::DestinationOver,
            tiny_skia::BlendMode::DestinationOver,
        ),
        (BlendMode::SourceIn, tiny_skia::BlendMode::SourceIn),
        (
            BlendMode::DestinationIn,
            tiny_skia::BlendMode::DestinationIn,
        ),
        (BlendMode::SourceOut, tiny_skia::BlendMode::SourceOut),
        (
            BlendMode::DestinationOut,
            tiny_skia::BlendMode::DestinationOut,
        ),
        (BlendMode::SourceAtop, tiny_skia::BlendMode::SourceAtop),
        (
            BlendMode::DestinationAtop,
            tiny_skia::BlendMode::DestinationAtop,
        ),
        (BlendMode::Xor, tiny_skia::BlendMode::Xor),
        (BlendMode::Plus, tiny_skia::BlendMode::Plus),
        (BlendMode::Modulate, tiny_skia::BlendMode::Modulate),
        (BlendMode::Screen, tiny_skia::BlendMode::Screen),
        (BlendMode::Overlay, tiny_skia::BlendMode::Overlay),
        (BlendMode::Darken, tiny_skia::BlendMode::Darken),
        (BlendMode::Lighten, tiny_skia::BlendMode::Lighten),
        (BlendMode::ColorDodge, tiny_skia::BlendMode::ColorDodge),
        (BlendMode::ColorBurn, tiny_skia::BlendMode::ColorBurn),
        (BlendMode::HardLight, tiny_skia::BlendMode::HardLight),
        (BlendMode::SoftLight, tiny_skia::BlendMode::SoftLight),
        (BlendMode::Difference, tiny_skia::BlendMode::Difference),
        (BlendMode::Exclusion, tiny_skia::BlendMode::Exclusion),
        (BlendMode::Multiply, tiny_skia::BlendMode::Multiply),
        (BlendMode::Hue, tiny_skia::BlendMode::Hue),
        (BlendMode::Saturation, tiny_skia::BlendMode::Saturation),
        (BlendMode::Color, tiny_skia::BlendMode::Color),
        (BlendMode::Luminosity, tiny_skia::BlendMode::Luminosity),
    ];
    let (w, h) = (64u32, 16u32);
    // A destination of every hue, lightness and alpha: premultiplied bytes.
    let mut dst = Vec::new();
    for y in 0..h {
        for x in 0..w {
            let a = 40 + (y * 13) as u8;
            let c = [(x * 4) as u8, (255 - x * 3) as u8, (y * 16) as u8];
            dst.extend(c.map(|v| ((v as u32 * a as u32 + 127) / 255) as u8));
            dst.push(a);
        }
    }
    let mut worst = (0u8, BlendMode::Clear);
    for (mode, tmode) in pairs {
        let mut a = Pixmap::from_data(w, h, dst.clone()).unwrap();
        let paint = Paint {
            blend_mode: mode,
            ..Paint::solid(Color::rgba(200, 120, 30, 180))
        };
        a.fill_rect(
            Rect::new(0.0, 0.0, w as f64, h as f64),
            &paint,
            &Affine::IDENTITY,
            None,
        )
        .unwrap();
        let mut b =
            tiny_skia::Pixmap::from_vec(dst.clone(), tiny_skia::IntSize::from_wh(w, h).unwrap())
                .unwrap();
        let mut p = tiny_skia::Paint::default();
        p.set_color_rgba8(200, 120, 30, 180);
        p.blend_mode = tmode;
        // tiny-skia 0.12's low-precision overlay and hard light overflow a u16 (a panic where
        // overflow is checked): its high-precision pipeline for those.
        p.force_hq_pipeline = matches!(mode, BlendMode::Overlay | BlendMode::HardLight);
        b.fill_rect(
            tiny_skia::Rect::from_xywh(0.0, 0.0, w as f32, h as f32).unwrap(),
            &p,
            tiny_skia::Transform::identity(),
            None,
        );
        let d = a
            .data()
            .iter()
            .zip(b.data())
            .map(|(x, y)| x.abs_diff(*y))
            .max()
            .unwrap();
        if d > worst.0 && !matches!(mode, BlendMode::Hue | BlendMode::Luminosity) {
            worst = (d, mode);
        }
        let non_separable = matches!(
            mode,
            BlendMode::Hue | BlendMode::Saturation | BlendMode::Color | BlendMode::Luminosity
        );
        assert!(d <= if non_separable { 12 } else { 3 }, "{mode:?}: {d}/255");
    }
    eprintln!(
        "blend modes vs tiny-skia, hue and luminosity aside: worst {}/255 ({:?})",
        worst.0, worst.1
    );
}

/// Crisp edges, clip masks and images: an aliased star (both cover a pixel when its centre is
/// inside; pixels whose centres lie within 1/32 px of an edge are left out: tiny-skia puts the
/// edges' points on a grid of 1/64 px, and measured 2026-12-18 decided four such pixels apart,
/// (31, 5) among them, whose centre is 0.003 px outside the edge by hand; ours are checked
/// exactly against the half-planes in `paint::tests`), a fill through an anti-aliased clip mask (both multiply coverage by the
/// mask: within the fills' own difference), and an image drawn scaled 3× with bilinear
/// filtering (within 2/255 in every pixel away from the image's edges).
#[test]
fn crisp_edges_clips_and_images_agree_with_tiny_skia() {
    use casteljau::{Color, Mask, Paint, Pixmap, PixmapPaint};
    let (w, h) = (64u32, 64u32);
    let star =
        Path::from_svg("M 32.3 3.1 L 50.7 58.2 L 3.4 23.9 L 61.2 24.1 L 13.8 58.8 Z").unwrap();
    let tp = ts_path(&star).unwrap();
    // Aliased.
    let mut ours = Pixmap::new(w, h).unwrap();
    let paint = Paint {
        anti_alias: false,
        ..Paint::default()
    };
    ours.fill_path(&star, &paint, FillRule::NonZero, &Affine::IDENTITY, None)
        .unwrap();
    let mut theirs = tiny_skia::Mask::new(w, h).unwrap();
    theirs.fill_path(
        &tp,
        tiny_skia::FillRule::Winding,
        false,
        tiny_skia::Transform::identity(),
    );
    let lines: Vec<(Point, Point)> = {
        let p: Vec<Point> = star
            .elements()
            .iter()
            .filter_map(|e| match *e {
                PathEl::MoveTo(p) | PathEl::LineTo(p) => Some(p),
                _ => None,
            })
            .collect();
        (0..p.len()).map(|i| (p[i], p[(i + 1) % p.len()])).collect()
    };
    let near_edge = |x: u32, y: u32| {
        let c = Point::new(x as f64 + 0.5, y as f64 + 0.5);
        lines.iter().any(|&(a, b)| {
            let d = b - a;
            let t = ((c - a).dot(d) / d.dot(d)).clamp(0.0, 1.0);
            (c - (a + d * t)).length() < 1.0 / 32.0
        })
    };
    let mut differ = 0;
    for y in 0..h {
        for x in 0..w {
            let a = ours.pixel(x, y).unwrap()[3];
            let b = theirs.data()[(y * w + x) as usize];
            if a != b && !near_edge(x, y) {
                differ += 1;
            }
        }
    }
    assert_eq!(differ, 0, "aliased pixels that differ");
    // Through a clip mask: a disc's anti-aliased mask, the star filled through it.
    let disc = Path::from_svg("M 52 32 A 20 20 0 1 0 12 32 A 20 20 0 1 0 52 32 Z").unwrap();
    let clip = Mask::from_path(w, h, &disc, FillRule::NonZero, true, &Affine::IDENTITY).unwrap();
    let mut ours = Pixmap::new(w, h).unwrap();
    ours.fill_path(
        &star,
        &Paint::default(),
        FillRule::NonZero,
        &Affine::IDENTITY,
        Some(&clip),
    )
    .unwrap();
    let mut ts_clip = tiny_skia::Mask::new(w, h).unwrap();
    ts_clip.fill_path(
        &ts_path(&disc).unwrap(),
        tiny_skia::FillRule::Winding,
        true,
        tiny_skia::Transform::identity(),
    );
    let mut ts_px = tiny_skia::Pixmap::new(w, h).unwrap();
    ts_px.fill_path(
        &tp,
        &tiny_skia::Paint::default(),
        tiny_skia::FillRule::Winding,
        tiny_skia::Transform::identity(),
        Some(&ts_clip),
    );
    let a: Vec<u8> = ours.data().chunks_exact(4).map(|p| p[3]).collect();
    let b: Vec<u8> = ts_px.data().chunks_exact(4).map(|p| p[3]).collect();
    let (mean, _, ratio) = agreement(&a, &b);
    assert!(
        mean <= MAX_MEAN_DIFF && (ratio - 1.0).abs() <= 0.01,
        "clipped: mean {mean:.2}, ratio {ratio:.4}"
    );
    // An image scaled 3×, bilinear.
    let img_data: Vec<u8> = (0..8 * 8)
        .flat_map(|i: u32| {
            let (x, y) = (i % 8, i / 8);
            [(x * 30) as u8, (y * 30) as u8, 128, 255]
        })
        .collect();
    let img = Pixmap::from_data(8, 8, img_data.clone()).unwrap();
    let mut ours = Pixmap::new(w, h).unwrap();
    ours.fill(Color::WHITE);
    ours.draw_pixmap(
        0,
        0,
        &img,
        &PixmapPaint::default(),
        &Affine::scale(3.0, 3.0),
        None,
    )
    .unwrap();
    let ts_img =
        tiny_skia::Pixmap::from_vec(img_data, tiny_skia::IntSize::from_wh(8, 8).unwrap()).unwrap();
    let mut ts_px = tiny_skia::Pixmap::new(w, h).unwrap();
    ts_px.fill(tiny_skia::Color::WHITE);
    let pp = tiny_skia::PixmapPaint {
        quality: tiny_skia::FilterQuality::Bilinear,
        ..Default::default()
    };
    ts_px.draw_pixmap(
        0,
        0,
        ts_img.as_ref(),
        &pp,
        tiny_skia::Transform::from_scale(3.0, 3.0),
        None,
    );
    let mut worst = 0u8;
    for y in 2..22 {
        for x in 2..22 {
            let o = ((y * w + x) * 4) as usize;
            for k in 0..4 {
                worst = worst.max(ours.data()[o + k].abs_diff(ts_px.data()[o + k]));
            }
        }
    }
    eprintln!("images vs tiny-skia: worst {worst}/255 inside");
    assert!(worst <= 2, "image: {worst}/255");
}
