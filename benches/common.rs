//! Shared inputs and the ratio summary.
#![allow(dead_code)]

use std::time::{Duration, Instant};

pub fn font_bytes(name: &str) -> Vec<u8> {
    std::fs::read(format!("{}/../fonts/{name}", env!("CARGO_MANIFEST_DIR"))).unwrap()
}

pub const ASCII: std::ops::RangeInclusive<char> = '!'..='~';

/// Median time per call of each of `fs`, over `runs` rounds (after untimed ones) in which every
/// one of them runs a batch of `iters` calls in turn: the peers share whatever the machine does
/// meanwhile (a shared machine slows down in bursts), so their ratios hold better than timings
/// made one after another.
pub fn times_side_by_side(fs: &mut [&mut dyn FnMut()], iters: u32, runs: usize) -> Vec<Duration> {
    let mut v: Vec<Vec<Duration>> = vec![Vec::with_capacity(runs); fs.len()];
    // Untimed rounds first, for a quarter of a second at least: buffers grown, pages faulted
    // in, caches and predictors warm, and the machine past its slow start.
    let warm = Instant::now();
    while warm.elapsed() < Duration::from_millis(250) {
        for f in fs.iter_mut() {
            for _ in 0..iters {
                f();
            }
        }
    }
    for _ in 0..runs {
        for (f, t) in fs.iter_mut().zip(v.iter_mut()) {
            let start = Instant::now();
            for _ in 0..iters {
                f();
            }
            t.push(start.elapsed() / iters);
        }
    }
    v.into_iter()
        .map(|mut t| {
            t.sort();
            t[runs / 2]
        })
        .collect()
}

pub fn fmt(d: Duration) -> String {
    let ns = d.as_nanos() as f64;
    if ns < 1e3 {
        format!("{ns:.0} ns")
    } else if ns < 1e6 {
        format!("{:.2} µs", ns / 1e3)
    } else {
        format!("{:.2} ms", ns / 1e6)
    }
}

/// A small deterministic generator (xorshift), so every run flattens the same curves.
pub struct Rng(pub u64);
impl Rng {
    pub fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// A tiny-skia path from a casteljau path.
pub fn skia_path(p: &casteljau::path::Path) -> Option<tiny_skia::Path> {
    use casteljau::path::PathEl;
    let mut pb = tiny_skia::PathBuilder::new();
    for e in p.elements() {
        match *e {
            PathEl::MoveTo(a) => pb.move_to(a.x as f32, a.y as f32),
            PathEl::LineTo(a) => pb.line_to(a.x as f32, a.y as f32),
            PathEl::QuadTo(a, b) => pb.quad_to(a.x as f32, a.y as f32, b.x as f32, b.y as f32),
            PathEl::CubicTo(a, b, c) => pb.cubic_to(
                a.x as f32, a.y as f32, b.x as f32, b.y as f32, c.x as f32, c.y as f32,
            ),
            PathEl::Close => pb.close(),
        }
    }
    pb.finish()
}

/// A row of a side-by-side bench: its name, ours, the peer's.
pub type Row = (String, Box<dyn FnMut()>, Box<dyn FnMut()>);

/// Each row as two criterion benchmarks, `casteljau/NAME` and `PEER/NAME`.
pub fn bench_rows(
    g: &mut criterion::BenchmarkGroup<'_, criterion::measurement::WallTime>,
    peer: &str,
    rows: Vec<Row>,
) {
    for (name, mut ours, mut theirs) in rows {
        g.bench_function(format!("casteljau/{name}"), |b| b.iter(&mut ours));
        g.bench_function(format!("{peer}/{name}"), |b| b.iter(&mut theirs));
    }
}

/// The summary table: for each row, both times side by side (`iters` calls a batch, `runs`
/// rounds) and the ratio peer ÷ ours.
pub fn summary_rows(peer: &str, ratio: &str, rows: Vec<Row>, iters: u32, runs: usize) {
    let width = rows
        .iter()
        .map(|r| r.0.chars().count())
        .max()
        .unwrap_or(3)
        .max(3);
    println!(
        "{:<width$} | {:>10} {:>10} | {:>10}",
        "row", "ours", peer, ratio
    );
    for (name, mut ours, mut theirs) in rows {
        let r = times_side_by_side(&mut [&mut *ours, &mut *theirs], iters, runs);
        println!(
            "{name:<width$} | {:>10} {:>10} | {:>10.2}",
            fmt(r[0]),
            fmt(r[1]),
            r[1].as_secs_f64() / r[0].as_secs_f64()
        );
    }
}

/// Run the criterion groups then the ratio summary, or the summary alone with
/// `--summary-only`.
pub fn run(benches: fn(), summary: fn()) {
    if std::env::args().any(|a| a == "--summary-only") {
        summary();
        return;
    }
    benches();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
    summary();
}

/// The paragraph: 1,000 words drawn from a fixed list by a fixed generator.
pub fn paragraph() -> String {
    let words = "the quick brown fox jumps over lazy dog curves bezier casteljau raster exact \
                 area glyph outline font shaping kerning ligature spline tangent hull \
                 subdivision of a and to in is with for on by pixel coverage"
        .split(' ')
        .filter(|w| !w.is_empty())
        .collect::<Vec<_>>();
    let mut rng = Rng(1);
    (0..1000)
        .map(|_| words[(rng.next() * words.len() as f64) as usize % words.len()])
        .collect::<Vec<_>>()
        .join(" ")
}
