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
    let tp = pb.finish()?;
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
