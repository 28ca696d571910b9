//! Curves and chords per glyph at a size (printable ASCII, or the glyphs of `CHARS`), as the
//! glyph rasterizer flattens them, and how many chords stay inside one pixel.
//!
//! `cargo run --release --manifest-path dev/Cargo.toml --bin chord_count -- fonts/DejaVuSans.ttf 12 [TOLERANCE]`
use casteljau::flatten::{uniform, DEFAULT_TOLERANCE};
use casteljau::font::{decode_outline, Font, Verb};
use casteljau::geom::Point;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let px: f64 = a[2].parse().unwrap();
    let tol: f64 = a
        .get(3)
        .map(|t| t.parse().unwrap())
        .unwrap_or(DEFAULT_TOLERANCE);
    let f = Font::from_bytes(&data, 0).unwrap();
    let s = px / f.units_per_em() as f64;
    let (mut lines, mut inpix, mut curves, mut n) = (0usize, 0usize, 0usize, 0usize);
    for c in std::env::var("CHARS")
        .unwrap_or_else(|_| ('!'..='~').collect())
        .chars()
    {
        let o = decode_outline(&f, f.glyph_id(c).unwrap()).unwrap().unwrap();
        n += 1;
        let mut pts = o
            .points
            .iter()
            .map(|p| Point::new(p.0 as f64 * s, -p.1 as f64 * s));
        let mut cur = Point::ZERO;
        let mut push = |p: Point, cur: &mut Point| {
            lines += 1;
            if cur.x.floor() == p.x.floor() && cur.y.floor() == p.y.floor() {
                inpix += 1;
            }
            *cur = p;
        };
        for v in &o.verbs {
            match v {
                Verb::Move => cur = pts.next().unwrap(),
                Verb::Line => {
                    let p = pts.next().unwrap();
                    push(p, &mut cur)
                }
                Verb::Quad => {
                    curves += 1;
                    let (c1, p) = (pts.next().unwrap(), pts.next().unwrap());
                    let mut v = vec![];
                    uniform::quad(cur, c1, p, tol, |q| v.push(q));
                    for q in v {
                        push(q, &mut cur)
                    }
                }
                Verb::Cubic => {
                    curves += 1;
                    let (c1, c2, p) = (
                        pts.next().unwrap(),
                        pts.next().unwrap(),
                        pts.next().unwrap(),
                    );
                    let mut v = vec![];
                    uniform::cubic(cur, c1, c2, p, tol, |q| v.push(q));
                    for q in v {
                        push(q, &mut cur)
                    }
                }
            }
        }
    }
    println!(
        "{px} px tol {tol}: {:.1} curves, {:.1} lines/glyph, {:.0}% inside one pixel",
        curves as f64 / n as f64,
        lines as f64 / n as f64,
        100.0 * inpix as f64 / lines as f64
    );
}
