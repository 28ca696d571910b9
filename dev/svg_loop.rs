//! Render one SVG document N times at a width, for a profiler, and print a hash of the last
//! picture (so a change can be shown to move no pixel).
//!
//!     cargo run --release --manifest-path dev/Cargo.toml --bin svg_loop -- FILE WIDTH N

use casteljau::svg::{self, Fit, Options};
use casteljau::{Affine, Pixmap};

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (file, width, n) = (&a[1], a[2].parse().unwrap(), a[3].parse::<usize>().unwrap());
    let doc = svg::parse(&std::fs::read(file).unwrap(), &Options::default()).unwrap();
    let (w, h) = svg::output_size(&doc.tree, Fit::Width(width)).unwrap();
    let t = Affine::scale(
        w as f64 / doc.tree.size().width() as f64,
        h as f64 / doc.tree.size().height() as f64,
    );
    let start = std::time::Instant::now();
    let mut last = None;
    for _ in 0..n {
        let mut px = Pixmap::new(w, h).unwrap();
        let _ = svg::render(&doc.tree, &t, &mut px);
        last = Some(px);
    }
    let el = start.elapsed() / n as u32;
    let px = last.unwrap();
    let hash = px.data().iter().fold(0xcbf29ce484222325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    });
    println!("{w}x{h}: {el:?} per render, hash {hash:016x}");
}
