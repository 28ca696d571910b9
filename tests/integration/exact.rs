//! An exact-area reference, independent of the rasterizer.

use casteljau::geom::Point;
use casteljau::raster::FillRule;

/// Coverage of closed polygons (any self-intersections and overlaps) in every pixel of a
/// `w × h` image: the area inside, under the rule, integrated over `n` sub-scanlines per pixel
/// row, each one solved exactly in x by sorting its crossings. Between events (vertices and
/// crossings) the inside length is linear in y, so the midpoint rule is exact there; the few
/// sub-scanlines holding an event err by at most 1/n of a pixel each.
pub fn coverage(polys: &[Vec<Point>], rule: FillRule, w: usize, h: usize, n: usize) -> Vec<f64> {
    let mut cov = vec![0.0; w * h];
    let mut xs: Vec<(f64, i32)> = Vec::new();
    for row in 0..h {
        for s in 0..n {
            let y = row as f64 + (s as f64 + 0.5) / n as f64;
            xs.clear();
            for poly in polys {
                for i in 0..poly.len() {
                    let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                    if (a.y <= y && b.y > y) || (b.y <= y && a.y > y) {
                        let x = a.x + (y - a.y) * (b.x - a.x) / (b.y - a.y);
                        xs.push((x, if b.y > a.y { 1 } else { -1 }));
                    }
                }
            }
            xs.sort_by(|p, q| p.0.total_cmp(&q.0));
            let mut wn = 0;
            for k in 0..xs.len() {
                wn += xs[k].1;
                let inside = match rule {
                    FillRule::NonZero => wn != 0,
                    FillRule::EvenOdd => wn % 2 != 0,
                };
                if !inside || k + 1 == xs.len() {
                    continue;
                }
                let (x0, x1) = (xs[k].0.max(0.0), xs[k + 1].0.min(w as f64));
                if x1 <= x0 {
                    continue;
                }
                let (c0, c1) = (x0.floor() as usize, (x1.ceil() as usize).min(w));
                for c in c0..c1 {
                    let l = (x1.min(c as f64 + 1.0) - x0.max(c as f64)).max(0.0);
                    cov[row * w + c] += l / n as f64;
                }
            }
        }
    }
    cov
}
