//! Golden images: references under `tests/golden/<area>/<name>.png`, compared as decoded
//! pixels with a per-channel tolerance of 1 and no pixel allowed beyond it.
//!
//! On failure the expected | heat map | actual picture is written to
//! `target/golden-diff/<area>/<name>.png` and named in the message.
//! `UPDATE_GOLDEN=1 cargo test --release` rewrites the references (look at them before
//! committing).

use casteljau::font::Font;
use casteljau::geom::Affine;
use casteljau::image::compare::{compare, diff_picture};
use casteljau::image::{Color, Paint, Pixmap};
use casteljau::path::Path;
use casteljau::raster::FillRule;
use casteljau::text::{render, Align, RenderStyle, TextOptions};
use std::path::PathBuf;

/// Per-channel difference still counted as equal.
pub const TOLERANCE: u8 = 1;
/// Pixels allowed beyond the tolerance.
pub const MAX_PIXELS: usize = 0;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Compare `actual` with the reference `area/name`, or rewrite it under `UPDATE_GOLDEN=1`.
pub fn check_golden(area: &str, name: &str, actual: &Pixmap) -> Result<(), String> {
    let reference = root()
        .join("tests/golden")
        .join(area)
        .join(format!("{name}.png"));
    check_against(&reference, area, name, actual)
}

fn check_against(
    reference: &std::path::Path,
    area: &str,
    name: &str,
    actual: &Pixmap,
) -> Result<(), String> {
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(reference.parent().unwrap()).unwrap();
        actual.save_png(reference).unwrap();
        return Ok(());
    }
    let expected = Pixmap::load_png(reference).map_err(|e| {
        format!(
            "{}: {e} (run with UPDATE_GOLDEN=1 to create it)",
            reference.display()
        )
    })?;
    let diff_path = root()
        .join("target/golden-diff")
        .join(area)
        .join(format!("{name}.png"));
    let write_diff = || {
        std::fs::create_dir_all(diff_path.parent().unwrap()).unwrap();
        if let Ok(p) = diff_picture(&expected, actual, TOLERANCE) {
            p.save_png(&diff_path).unwrap();
        }
    };
    match compare(&expected, actual, TOLERANCE, MAX_PIXELS) {
        Ok(c) if c.matches => Ok(()),
        Ok(c) => {
            write_diff();
            Err(format!(
                "golden {area}/{name}: {c}; diff picture: {}",
                diff_path.display()
            ))
        }
        Err(e) => Err(format!("golden {area}/{name}: {e}")),
    }
}

fn font_data(name: &str) -> Vec<u8> {
    std::fs::read(root().join("fonts").join(name)).unwrap()
}

const SAMPLE: &str = "Hamburgefonstiv 0123 ﬁ AV&";

fn text(fonts: &[Font], s: &str, size: f64, align: Align, width: Option<u32>) -> Pixmap {
    let opts = TextOptions {
        size,
        align,
        ..TextOptions::default()
    };
    let style = RenderStyle {
        width,
        padding: 8,
        ..RenderStyle::default()
    };
    render(fonts, s, &opts, &style).unwrap().0
}

fn run_all(cases: Vec<(&str, String, Pixmap)>) {
    let failures: Vec<String> = cases
        .iter()
        .filter_map(|(area, name, img)| check_golden(area, name, img).err())
        .collect();
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn golden_text() {
    let mut cases = Vec::new();
    for (file, face) in [
        ("DejaVuSans.ttf", 0),
        ("Cantarell-Regular.otf", 0),
        ("Inter-roman.var.ttf", 0),
        ("SourceSans3VF-Italic.otf", 0),
        ("NotoMono+Cantarell.ttc", 0),
        ("NotoMono+Cantarell.ttc", 1),
    ] {
        let data = font_data(file);
        let font = Font::from_bytes(&data, face).unwrap();
        for size in [12.0, 24.0, 48.0] {
            let stem = file.split('.').next().unwrap().replace('+', "-");
            cases.push((
                "text",
                format!("{stem}-face{face}-{size}px"),
                text(std::slice::from_ref(&font), SAMPLE, size, Align::Left, None),
            ));
        }
    }
    for (file, weights) in [
        ("Inter-roman.var.ttf", [300.0, 800.0]),
        ("SourceSans3VF-Italic.otf", [300.0, 800.0]),
    ] {
        let data = font_data(file);
        for w in weights {
            let mut font = Font::from_bytes(&data, 0).unwrap();
            font.set_variation("wght", w).unwrap();
            let stem = file.split('.').next().unwrap();
            cases.push((
                "text",
                format!("{stem}-wght{w}"),
                text(&[font], SAMPLE, 32.0, Align::Left, None),
            ));
        }
    }
    let para = "Bézier curves, flattened under a strict bound, are filled by an exact-area rasterizer: every pixel's coverage is the area inside it.";
    let dv = font_data("DejaVuSans.ttf");
    let font = Font::from_bytes(&dv, 0).unwrap();
    for (align, name) in [
        (Align::Left, "left"),
        (Align::Center, "center"),
        (Align::Right, "right"),
    ] {
        cases.push((
            "text",
            format!("paragraph-{name}"),
            text(std::slice::from_ref(&font), para, 16.0, align, Some(320)),
        ));
    }
    run_all(cases);
}

fn fill(d: &str, w: u32, h: u32, rule: FillRule, t: Affine, color: Color) -> Pixmap {
    let mut p = Pixmap::new(w, h).unwrap();
    p.fill(Color::WHITE);
    p.fill_path(
        &Path::from_svg(d).unwrap(),
        &Paint::solid(color),
        rule,
        &t,
        None,
    )
    .unwrap();
    p
}

#[test]
fn golden_paths() {
    let star = "M 60 5 L 95 110 L 5 45 L 115 45 L 25 110 Z";
    let blue = Color::rgba(30, 80, 200, 255);
    let curves =
        "M 10 60 C 10 10 110 10 110 60 S 60 110 10 60 Z M 40 60 Q 60 30 80 60 Q 60 90 40 60 Z";
    let cases = vec![
        ("paths", "star-nonzero".to_string(), fill(star, 120, 120, FillRule::NonZero, Affine::IDENTITY, blue)),
        ("paths", "star-evenodd".to_string(), fill(star, 120, 120, FillRule::EvenOdd, Affine::IDENTITY, blue)),
        ("paths", "curves".to_string(), fill(curves, 120, 120, FillRule::EvenOdd, Affine::IDENTITY, Color::rgba(200, 40, 40, 200))),
        ("paths", "clipped-at-edges".to_string(), fill("M -30 -30 L 80 20 L 140 140 L 20 90 Z M 100 -40 A 50 50 0 1 1 100 60 A 50 50 0 1 1 100 -40 Z", 120, 120, FillRule::NonZero, Affine::IDENTITY, blue)),
        ("paths", "transformed".to_string(), fill(curves, 120, 120, FillRule::NonZero, Affine::translate(60.0, 60.0) * Affine::rotate(0.6) * Affine::scale(0.8, 0.5) * Affine::translate(-60.0, -60.0), blue)),
    ];
    run_all(cases);
}

#[test]
fn golden_curve_plots() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("golden-curves");
    std::fs::create_dir_all(&dir).unwrap();
    let mut cases = Vec::new();
    for (kind, pts) in [
        ("bezier", "20,180 60,20 200,30 240,170 130,120"),
        ("hermite", "20,150 120,40 230,150"),
        ("catmull-rom", "20,120 70,30 80,32 170,160 240,40"),
        ("centripetal", "20,120 70,30 80,32 170,160 240,40"),
        ("chordal", "20,120 70,30 80,32 170,160 240,40"),
        ("kochanek-bartels", "20,120 70,30 140,150 240,40"),
    ] {
        let out = dir.join(format!("{kind}.png"));
        let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_casteljau"));
        cmd.args([
            "curve", "--kind", kind, "--points", pts, "--size", "260x200", "-o",
        ])
        .arg(&out);
        if kind == "hermite" {
            cmd.args(["--tangents", "200,-100 200,0 100,150"]);
        }
        if kind == "kochanek-bartels" {
            cmd.args(["--tcb", "0.3,-0.4,0.2"]);
        }
        assert!(cmd.status().unwrap().success(), "{kind}");
        cases.push(("curves", kind.to_string(), Pixmap::load_png(&out).unwrap()));
    }
    run_all(cases);
}

#[test]
fn an_altered_reference_fails() {
    // The comparison must be able to fail: change a reference on purpose and check again.
    let reference = root().join("tests/golden/paths/star-nonzero.png");
    let actual = Pixmap::load_png(&reference).unwrap();
    let mut data = actual.data().to_vec();
    let i = (60 * 120 + 60) * 4;
    data[i] = data[i].wrapping_add(40);
    let altered = Pixmap::from_data(120, 120, data).unwrap();
    let tmp = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("altered-star.png");
    altered.save_png(&tmp).unwrap();
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        return;
    }
    let err = check_against(&tmp, "paths", "altered-star", &actual).unwrap_err();
    assert!(
        err.contains("1 pixel(s) differ")
            && err.contains("(60, 60)")
            && err.contains("golden-diff"),
        "{err}"
    );
    assert!(root()
        .join("target/golden-diff/paths/altered-star.png")
        .exists());
    // A difference of 1 is within the tolerance.
    let mut data = actual.data().to_vec();
    data[i] = data[i]
        .saturating_sub(1)
        .max(if data[i] == 0 { 1 } else { 0 });
    let near = Pixmap::from_data(120, 120, data).unwrap();
    near.save_png(&tmp).unwrap();
    assert!(check_against(&tmp, "paths", "near-star", &actual).is_ok());
}

#[test]
fn fast_paths_give_identical_bytes() {
    // Every shortcut must give the bytes of the plain path: the glyph cache and a reused
    // rasterizer against a fresh rasterization, and band-skipping of empty rows against a
    // picture whose every row is touched.
    let data = font_data("DejaVuSans.ttf");
    let font = Font::from_bytes(&data, 0).unwrap();
    let mut cache = casteljau::text::GlyphCache::new();
    let mut scratch = casteljau::raster::Scratch::new();
    for c in "Wag&@".chars() {
        let g = font.glyph_id(c).unwrap();
        for (dx, dy) in [(0.0, 0.0), (0.25, 0.5), (0.75, 0.25)] {
            let plain = font.rasterize_subpixel(g, 31.0, dx, dy).unwrap();
            let reused = font
                .rasterize_with(
                    g,
                    31.0,
                    dx,
                    dy,
                    casteljau::flatten::DEFAULT_TOLERANCE,
                    &mut scratch,
                )
                .unwrap();
            let cached = cache
                .get(&font, 0, g, 31.0, (dx * 4.0) as u8, (dy * 4.0) as u8)
                .unwrap()
                .clone();
            let again = cache
                .get(&font, 0, g, 31.0, (dx * 4.0) as u8, (dy * 4.0) as u8)
                .unwrap()
                .clone();
            assert_eq!(plain, reused);
            assert_eq!(plain, cached);
            assert_eq!(plain, again);
        }
    }
    assert!(cache.hits() > 0 && cache.misses() == 15);
    // Empty rows skipped: the same shape drawn alone and with a thin sliver touching every row.
    let a = fill(
        "M 10 40 L 50 40 L 30 70 Z",
        64,
        128,
        FillRule::NonZero,
        Affine::IDENTITY,
        Color::BLACK,
    );
    let b = fill(
        "M 10 40 L 50 40 L 30 70 Z M 63 0 L 64 0 L 64 128 L 63 128 Z",
        64,
        128,
        FillRule::NonZero,
        Affine::IDENTITY,
        Color::BLACK,
    );
    for y in 0..128 {
        for x in 0..63 {
            assert_eq!(a.pixel(x, y), b.pixel(x, y));
        }
    }
}
