//! SVG documents against resvg 0.51 in the same run, each rendering the same parsed usvg tree
//! (parsing is not timed): the Ghostscript tiger at 300, 1024, 2048 and 8192 px wide, the
//! resvg suite's four chapters at 300 px wide as one total, 96 real documents (icon themes,
//! clip art, Inkscape's markers tutorial: `data/documents`) at 300 and 1200 px as one total,
//! the markers tutorial alone, and one icon-sized rounded rectangle whose corner radius is under
//! half its stroke width. Ours runs in a pool of one thread, as resvg runs; a second table sets
//! ours on 2 threads against ours on 1 (the tiger and the real documents at 2048 px).

mod common;
use casteljau::geom::Affine;
use casteljau::image::Pixmap;
use casteljau::svg::{self, usvg, Fit, FontSources, Fonts, Options};
use common::*;
use criterion::{criterion_group, Criterion};
use std::path::{Path, PathBuf};
use std::sync::Arc;

const SUITE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/svg-suite");

fn tiger() -> usvg::Tree {
    let path = format!("{}/data/Ghostscript_Tiger.svg", env!("CARGO_MANIFEST_DIR"));
    svg::parse(&std::fs::read(path).unwrap(), &Options::default())
        .unwrap()
        .tree
}

/// The suite's documents, parsed with its fonts, each with its 300 px size.
fn suite() -> Vec<(usvg::Tree, (u32, u32))> {
    let files = svg::find_documents(&Path::new(SUITE).join("tests")).unwrap();
    let fonts = Fonts::new(FontSources {
        dirs: vec![PathBuf::from(SUITE).join("fonts")],
        sans_serif: Some("Noto Sans".into()),
        serif: Some("Noto Serif".into()),
        ..FontSources::default()
    });
    let opts = Options {
        allow_external_files: true,
        fonts,
        ..Options::default()
    };
    documents(&files, 300, &opts)
}

/// Documents parsed from files with `opts` (each file's own folder for resources), each with
/// its size at `width`; those that do not parse are left out.
fn documents(files: &[PathBuf], width: u32, opts: &Options) -> Vec<(usvg::Tree, (u32, u32))> {
    files
        .iter()
        .filter_map(|f| {
            let opts = Options {
                resources_dir: f.parent().map(Path::to_path_buf),
                ..opts.clone()
            };
            let doc = svg::parse(&std::fs::read(f).unwrap(), &opts).ok()?;
            let size = svg::output_size(&doc.tree, Fit::Width(width)).ok()?;
            Some((doc.tree, size))
        })
        .collect()
}

/// A row rendering every document of `docs`, by both renderers.
fn documents_row(name: String, docs: Vec<(usvg::Tree, (u32, u32))>) -> Row {
    let a = Arc::new(docs);
    let b = a.clone();
    (
        name,
        Box::new(move || {
            for (t, s) in a.iter() {
                std::hint::black_box(ours(t, *s));
            }
        }),
        Box::new(move || {
            for (t, s) in b.iter() {
                std::hint::black_box(resvg_render(t, *s));
            }
        }),
    )
}

const DOCUMENTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/documents");

/// The icon case: a rounded rectangle whose corner radius is under half its stroke width.
const TIGHT_CORNERS: &str = r#"<svg xmlns="http://www.w3.org/2000/svg" width="16" height="16"><rect x="5.5" y="5.5" width="5" height="3" rx="0.19" ry="0.17" fill="none" stroke="black" stroke-width="1" stroke-linejoin="round"/></svg>"#;

fn scale(tree: &usvg::Tree, (w, h): (u32, u32)) -> (f64, f64) {
    (
        w as f64 / tree.size().width() as f64,
        h as f64 / tree.size().height() as f64,
    )
}

/// A pool of `n` threads, made once for each `n` (1 or 2).
fn pool(n: usize) -> &'static rayon::ThreadPool {
    static POOLS: [std::sync::OnceLock<rayon::ThreadPool>; 2] =
        [std::sync::OnceLock::new(), std::sync::OnceLock::new()];
    POOLS[n - 1].get_or_init(|| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    })
}

/// Our render on one thread, as resvg's is.
fn ours(tree: &usvg::Tree, size: (u32, u32)) -> Pixmap {
    ours_on(1, tree, size)
}

/// Our render in a pool of `threads` threads.
fn ours_on(threads: usize, tree: &usvg::Tree, size: (u32, u32)) -> Pixmap {
    let (sx, sy) = scale(tree, size);
    let mut px = Pixmap::new(size.0, size.1).unwrap();
    pool(threads).install(|| svg::render(tree, &Affine::scale(sx, sy), &mut px));
    px
}

fn resvg_render(tree: &usvg::Tree, size: (u32, u32)) -> resvg::tiny_skia::Pixmap {
    let (sx, sy) = scale(tree, size);
    let mut px = resvg::tiny_skia::Pixmap::new(size.0, size.1).unwrap();
    let t = resvg::tiny_skia::Transform::from_scale(sx as f32, sy as f32);
    resvg::render(tree, t, &mut px.as_mut());
    px
}

fn rows() -> Vec<Row> {
    let mut v: Vec<Row> = Vec::new();
    let tiger = Arc::new(tiger());
    let widths: &[u32] = if std::env::var_os("SVG_BENCH_LARGE").is_some() {
        &[300, 1024, 2048, 8192]
    } else {
        &[300, 1024, 2048]
    };
    for &w in widths {
        let size = svg::output_size(&tiger, Fit::Width(w)).unwrap();
        let (a, b) = (tiger.clone(), tiger.clone());
        v.push((
            format!("tiger at {w} px"),
            Box::new(move || {
                std::hint::black_box(ours(&a, size));
            }),
            Box::new(move || {
                std::hint::black_box(resvg_render(&b, size));
            }),
        ));
    }
    let suite = suite();
    v.push(documents_row(
        format!("suite, {} files at 300 px", suite.len()),
        suite,
    ));
    let files = svg::find_documents(Path::new(DOCUMENTS)).unwrap();
    for w in [300, 1200] {
        let docs = documents(&files, w, &Options::default());
        v.push(documents_row(
            format!("real documents, {} files at {w} px", docs.len()),
            docs,
        ));
    }
    let markers = [Path::new(DOCUMENTS).join("inkscape/making_markers.svg")];
    v.push(documents_row(
        "markers tutorial at 1024 px".into(),
        documents(&markers, 1024, &Options::default()),
    ));
    let tree = svg::parse(TIGHT_CORNERS.as_bytes(), &Options::default())
        .unwrap()
        .tree;
    let size = svg::output_size(&tree, Fit::Width(300)).unwrap();
    v.push(documents_row(
        "rounded rectangle, corner under half the stroke, 300 px".into(),
        vec![(tree, size)],
    ));
    v
}

/// Ours on 2 threads against ours on 1, in the same run: the tiger and the real documents at
/// 2048 px.
fn thread_rows() -> Vec<Row> {
    let on = |threads: usize, docs: Arc<Vec<(usvg::Tree, (u32, u32))>>| -> Box<dyn FnMut()> {
        Box::new(move || {
            for (t, s) in docs.iter() {
                std::hint::black_box(ours_on(threads, t, *s));
            }
        })
    };
    let tiger = tiger();
    let size = svg::output_size(&tiger, Fit::Width(2048)).unwrap();
    let tiger = Arc::new(vec![(tiger, size)]);
    let files = svg::find_documents(Path::new(DOCUMENTS)).unwrap();
    let docs = Arc::new(documents(&files, 2048, &Options::default()));
    vec![
        (
            "tiger at 2048 px".into(),
            on(2, tiger.clone()),
            on(1, tiger),
        ),
        (
            format!("real documents, {} files at 2048 px", docs.len()),
            on(2, docs.clone()),
            on(1, docs),
        ),
    ]
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("svg");
    g.sample_size(10);
    bench_rows(&mut g, "resvg", rows());
    g.finish();
    let mut g = c.benchmark_group("svg threads");
    g.sample_size(10);
    bench_rows(&mut g, "1 thread", thread_rows());
    g.finish();
}

fn summary() {
    println!("\nsvg summary: time per render of a parsed tree (including the image allocation), ours on one thread, ratios > 1: ours faster");
    summary_rows("resvg", "resvg/ours", rows(), 1, 7);
    println!("\nsvg threads: ours on 2 threads (\"ours\") against ours on 1, the speed-up");
    summary_rows("1 thread", "speed-up", thread_rows(), 1, 7);
}

criterion_group!(benches, bench);

fn main() {
    run(benches, summary);
}
