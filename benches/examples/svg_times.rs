//! Each document rendered by casteljau and by resvg 0.51 from the same parsed tree, one
//! thread each, side by side: the median time of each and resvg ÷ ours, slowest first, to find
//! the documents where casteljau falls behind (the svg bench's "no pathological inputs" check).
//!
//!     cargo run --release --manifest-path benches/Cargo.toml --example svg_times -- WIDTH FILE|DIR ...

use casteljau::geom::Affine;
use casteljau::image::Pixmap;
use casteljau::svg::{self, Fit, Options};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

fn median_time(f: &mut dyn FnMut()) -> Duration {
    let mut t: Vec<Duration> = Vec::new();
    let start = Instant::now();
    while t.len() < 5 || (start.elapsed() < Duration::from_millis(200) && t.len() < 101) {
        let s = Instant::now();
        f();
        t.push(s.elapsed());
    }
    t.sort();
    t[t.len() / 2]
}

fn main() {
    // Ours on one thread, as resvg runs.
    rayon::ThreadPoolBuilder::new()
        .num_threads(1)
        .build_global()
        .unwrap();
    let mut args = std::env::args().skip(1);
    let width: u32 = args.next().and_then(|w| w.parse().ok()).expect("WIDTH");
    let mut files: Vec<PathBuf> = Vec::new();
    for a in args {
        let p = PathBuf::from(a);
        if p.is_dir() {
            files.extend(svg::find_documents(&p).unwrap());
        } else {
            files.push(p);
        }
    }
    let mut rows = Vec::new();
    let (mut all_ours, mut all_theirs) = (Duration::ZERO, Duration::ZERO);
    for f in &files {
        let opts = Options {
            resources_dir: f.parent().map(Path::to_path_buf),
            ..Options::default()
        };
        let Ok(doc) = svg::parse(&std::fs::read(f).unwrap(), &opts) else {
            continue;
        };
        let tree = doc.tree;
        let Ok((w, h)) = svg::output_size(&tree, Fit::Width(width)) else {
            continue;
        };
        let (sx, sy) = (
            w as f64 / tree.size().width() as f64,
            h as f64 / tree.size().height() as f64,
        );
        let ours = median_time(&mut || {
            let mut px = Pixmap::new(w, h).unwrap();
            let _ = svg::render(&tree, &Affine::scale(sx, sy), &mut px);
            std::hint::black_box(px);
        });
        let theirs = median_time(&mut || {
            let mut px = resvg::tiny_skia::Pixmap::new(w, h).unwrap();
            let t = resvg::tiny_skia::Transform::from_scale(sx as f32, sy as f32);
            resvg::render(&tree, t, &mut px.as_mut());
            std::hint::black_box(px);
        });
        all_ours += ours;
        all_theirs += theirs;
        rows.push((
            theirs.as_secs_f64() / ours.as_secs_f64(),
            ours,
            theirs,
            f.clone(),
        ));
    }
    rows.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (r, o, t, f) in &rows {
        println!(
            "{r:7.3}  ours {:>10.3?}  resvg {:>10.3?}  {}",
            o,
            t,
            f.display()
        );
    }
    println!(
        "{} documents at {width} px: ours {:.3?}, resvg {:.3?}, resvg ÷ ours {:.3}",
        rows.len(),
        all_ours,
        all_theirs,
        all_theirs.as_secs_f64() / all_ours.as_secs_f64()
    );
}
