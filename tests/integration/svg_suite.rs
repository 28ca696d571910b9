//! Four chapters of resvg's conformance suite (shapes, painting, paint-servers, masking):
//! every file rendered at 300 px wide with the harness's fonts, scored against its reference
//! by the suite's rule, with a table per chapter. The files in `passing.txt` must pass: a
//! ratchet. `CASTELJAU_SUITE_OUT=DIR` writes each failure's picture there as expected |
//! difference | actual.

use casteljau::image::compare::{diff_picture, suite_score, SuiteRule, SuiteScore};
use casteljau::svg::{self, Fit, FontSources, Fonts, Options};
use casteljau::Pixmap;
use rayon::prelude::*;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

const SUITE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/svg-suite");

/// The fonts and generic families of resvg's harness (the suite's README).
fn fonts() -> Fonts {
    Fonts::new(FontSources {
        dirs: vec![PathBuf::from(SUITE).join("fonts")],
        system: false,
        serif: Some("Noto Serif".into()),
        sans_serif: Some("Noto Sans".into()),
        cursive: Some("Yellowtail".into()),
        fantasy: Some("Sedgwick Ave Display".into()),
        monospace: Some("Noto Mono".into()),
        ..FontSources::default()
    })
}

/// Every test: its name (path under the suite, without `.svg`).
fn names() -> Vec<String> {
    let files = svg::find_documents(&Path::new(SUITE).join("tests")).unwrap();
    let mut names: Vec<String> = files
        .iter()
        .map(|p| {
            let rel = p.strip_prefix(SUITE).unwrap().with_extension("");
            rel.to_string_lossy().replace('\\', "/")
        })
        .collect();
    names.sort();
    names
}

/// Straight RGBA8 of a PNG, as the suite's script decodes it.
fn decode(path: &Path) -> (u32, u32, Vec<u8>) {
    let img = image::open(path).unwrap().into_rgba8();
    let (w, h) = img.dimensions();
    (w, h, img.into_raw())
}

enum Outcome {
    Scored(SuiteScore),
    Size((u32, u32), (u32, u32)),
    Error(String),
}

#[test]
fn resvg_suite_chapters_pass_as_before() {
    let fonts = fonts();
    let all = names();
    let results: Vec<(String, Option<Outcome>, Option<Pixmap>)> = all
        .par_iter()
        .map(|name| {
            let svg_path = Path::new(SUITE).join(format!("{name}.svg"));
            let png_path = Path::new(SUITE).join(format!("{name}.png"));
            if !png_path.exists() {
                return (name.clone(), None, None);
            }
            let options = Options {
                resources_dir: svg_path.parent().map(Path::to_path_buf),
                // The suite's own files refer to its `resources/` folder, above theirs.
                allow_external_files: true,
                fonts: fonts.clone(),
                fit: Fit::Width(300),
                ..Options::default()
            };
            let data = std::fs::read(&svg_path).unwrap();
            let out = match svg::render_data(&data, &options) {
                Ok(r) => r.pixmap,
                Err(e) => return (name.clone(), Some(Outcome::Error(e.to_string())), None),
            };
            let (w, h, reference) = decode(&png_path);
            if (w, h) != (out.width(), out.height()) {
                let o = Outcome::Size((out.width(), out.height()), (w, h));
                return (name.clone(), Some(o), None);
            }
            let s = suite_score(&reference, &out.to_straight_rgba(), SuiteRule::default()).unwrap();
            (name.clone(), Some(Outcome::Scored(s)), Some(out))
        })
        .collect();

    let listed: BTreeSet<String> = include_str!("../fixtures/svg-suite/passing.txt")
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(String::from)
        .collect();
    let mut table: BTreeMap<String, (usize, usize)> = BTreeMap::new();
    let (mut regressions, mut newly) = (Vec::new(), Vec::new());
    let out_dir = std::env::var_os("CASTELJAU_SUITE_OUT").map(PathBuf::from);
    for (name, outcome, pixmap) in &results {
        let Some(outcome) = outcome else { continue };
        let chapter = name.split('/').take(2).collect::<Vec<_>>().join("/");
        let row = table.entry(chapter).or_default();
        row.1 += 1;
        let (passes, why) = match outcome {
            Outcome::Scored(s) => (
                s.passes,
                format!("mean {:.3}, big {:.5}", s.mean, s.big_fraction),
            ),
            Outcome::Size(got, want) => (false, format!("size {got:?}, expected {want:?}")),
            Outcome::Error(e) => (false, format!("error: {e}")),
        };
        if passes {
            row.0 += 1;
            if !listed.contains(name) {
                newly.push(name.clone());
            }
        } else {
            eprintln!("fail  {name}  {why}");
            if listed.contains(name) {
                regressions.push(format!("{name}: {why}"));
            }
            if let (Some(dir), Some(ours)) = (&out_dir, pixmap) {
                let reference = Pixmap::load_png(Path::new(SUITE).join(format!("{name}.png")));
                if let Ok(p) = reference.map(|r| diff_picture(&r, ours, 2)) {
                    std::fs::create_dir_all(dir).unwrap();
                    let file = dir.join(format!("{}.png", name.replace('/', "__")));
                    p.unwrap().save_png(file).unwrap();
                }
            }
        }
    }
    let (mut pass, mut scored) = (0, 0);
    for (chapter, (p, n)) in &table {
        eprintln!("{chapter:<32} {p:>4} / {n:>4}");
        pass += p;
        scored += n;
    }
    eprintln!("total {pass} / {scored} pass");
    for n in &newly {
        eprintln!("newly passing (add to passing.txt): {n}");
    }
    for l in &listed {
        assert!(
            results.iter().any(|(n, o, _)| n == l && o.is_some()),
            "passing.txt lists '{l}', which is not a scored test"
        );
    }
    assert!(
        regressions.is_empty(),
        "{} file(s) of passing.txt no longer pass:\n{}",
        regressions.len(),
        regressions.join("\n")
    );
}

/// One document on every core draws the same bytes, and warns the same in the same order, as
/// one path after the other: each file of
/// the chapters at 300 px (and the masking chapter at 900 px, where more fills are large
/// enough for their painting to be shared), in pools of 1, 2 and 3 threads. One thread is the
/// oracle: it draws each path in turn and records nothing.
#[test]
fn suite_documents_are_the_same_bytes_on_one_two_and_three_threads() {
    let fonts = fonts();
    let pools: Vec<rayon::ThreadPool> = [1, 2, 3]
        .map(|n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n)
                .stack_size(64 << 20)
                .build()
                .unwrap()
        })
        .into();
    let mut checked = 0;
    for name in names() {
        let svg_path = Path::new(SUITE).join(format!("{name}.svg"));
        let widths: &[u32] = if name.starts_with("tests/masking") {
            &[300, 900]
        } else {
            &[300]
        };
        let data = std::fs::read(&svg_path).unwrap();
        for &width in widths {
            let options = Options {
                resources_dir: svg_path.parent().map(Path::to_path_buf),
                allow_external_files: true,
                fonts: fonts.clone(),
                fit: Fit::Width(width),
                ..Options::default()
            };
            // The pixels, and the warnings in their order.
            let renders: Vec<Option<(Vec<u8>, Vec<String>)>> = pools
                .iter()
                .map(|p| p.install(|| svg::render_data(&data, &options).ok()))
                .map(|r| {
                    r.map(|r| {
                        let warnings = r.warnings.iter().map(|w| w.to_string()).collect();
                        (r.pixmap.data().to_vec(), warnings)
                    })
                })
                .collect();
            for (n, r) in renders.iter().enumerate().skip(1) {
                assert!(*r == renders[0], "{name} at {width} px: {} threads", n + 1);
            }
            checked += renders[0].is_some() as usize;
        }
    }
    assert!(checked > 700, "{checked} renders compared");
}
