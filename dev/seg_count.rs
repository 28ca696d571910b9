//! Segments per glyph from the uniform flattener at the default tolerance.
use casteljau::font::{Font, Verb};
use casteljau::geom::Point;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let data = std::fs::read(&a[1]).unwrap();
    let f = Font::from_bytes(&data, 0).unwrap();
    for px in [8.0, 12.0, 24.0, 48.0, 100.0, 200.0] {
        let s = px / f.units_per_em() as f64;
        let (mut n, mut g) = (0usize, 0usize);
        for c in '!'..='~' {
            let o = casteljau::font::decode_outline(&f, f.glyph_id(c).unwrap())
                .unwrap()
                .unwrap();
            let mut pts = o
                .points
                .iter()
                .map(|&(x, y)| Point::new(x as f64 * s, y as f64 * s));
            let mut cur = Point::ZERO;
            for v in &o.verbs {
                match v {
                    Verb::Move => cur = pts.next().unwrap(),
                    Verb::Line => {
                        cur = pts.next().unwrap();
                        n += 1
                    }
                    Verb::Quad => {
                        let (c1, p) = (pts.next().unwrap(), pts.next().unwrap());
                        casteljau::flatten::uniform::quad(cur, c1, p, 0.005, |_| n += 1);
                        cur = p
                    }
                    Verb::Cubic => {
                        let (c1, c2, p) = (
                            pts.next().unwrap(),
                            pts.next().unwrap(),
                            pts.next().unwrap(),
                        );
                        casteljau::flatten::uniform::cubic(cur, c1, c2, p, 0.005, |_| n += 1);
                        cur = p
                    }
                }
            }
            g += 1;
        }
        println!("{px}: {:.1} segments/glyph", n as f64 / g as f64);
    }
}
