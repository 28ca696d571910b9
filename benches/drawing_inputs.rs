//! The drawing bench's inputs, which `dev/draw_loop.rs` draws too: a random polyline, a circle,
//! gradient stops, and the Ghostscript tiger (`data/Ghostscript_Tiger.svg`) as paths and paints.

use casteljau::geom::{Affine, Point};
use casteljau::image::Color;
use casteljau::paint::{Gradient, GradientStop};
use casteljau::path::{Path, PathBuilder};

/// A polyline of 1,000 random segments across a `size` × `size` image (xorshift, one seed).
pub fn polyline(size: u32) -> Path {
    let mut s = 0x9E37_79B9_7F4A_7C15u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    let z = size as f64;
    let mut b = PathBuilder::new();
    b.move_to(z * (0.05 + 0.9 * next()), z * (0.05 + 0.9 * next()));
    for _ in 0..1000 {
        b.line_to(z * (0.05 + 0.9 * next()), z * (0.05 + 0.9 * next()));
    }
    b.finish().unwrap()
}

/// An 8 × 8 grid of rounded rectangles across a `size` × `size` image, each 5 × 3 units with
/// corners of radius 0.19 (quarter circles as cubics) at `size / 51.2` px a unit: the icon
/// whose corner radius is under half its stroke width when stroked 1 unit wide.
pub fn rounded_rects(size: u32) -> Path {
    let u = size as f64 / 51.2;
    let (w, h, r) = (5.0 * u, 3.0 * u, 0.19 * u);
    let k = 0.552_284_749_830_793_4 * r;
    let mut b = PathBuilder::new();
    for i in 0..8 {
        for j in 0..8 {
            let (x0, y0) = (u + 6.4 * u * i as f64, 2.0 * u + 6.4 * u * j as f64);
            let (x1, y1) = (x0 + w, y0 + h);
            b.move_to(x0 + r, y0);
            b.line_to(x1 - r, y0);
            b.cubic_to(x1 - r + k, y0, x1, y0 + r - k, x1, y0 + r);
            b.line_to(x1, y1 - r);
            b.cubic_to(x1, y1 - r + k, x1 - r + k, y1, x1 - r, y1);
            b.line_to(x0 + r, y1);
            b.cubic_to(x0 + r - k, y1, x0, y1 - r + k, x0, y1 - r);
            b.line_to(x0, y0 + r);
            b.cubic_to(x0, y0 + r - k, x0 + r - k, y0, x0 + r, y0);
            b.close();
        }
    }
    b.finish().unwrap()
}

/// The circle of radius 400 about (512, 512).
pub fn circle() -> Path {
    casteljau::image::draw::circle_path(Point::new(512.0, 512.0), 400.0).unwrap()
}

/// Three stops: red, yellow at the middle, blue.
pub const STOPS: [(f64, [u8; 4]); 3] = [
    (0.0, [255, 0, 0, 255]),
    (0.5, [255, 220, 0, 255]),
    (1.0, [0, 60, 255, 255]),
];

/// [`STOPS`] as a gradient.
pub fn stops() -> Gradient {
    Gradient::new(
        STOPS
            .iter()
            .map(|&(o, c)| GradientStop::new(o, Color::rgba(c[0], c[1], c[2], c[3])))
            .collect(),
    )
    .unwrap()
}

/// One drawing of the tiger: its path, fill and stroke (colour and width).
pub struct TigerPath {
    pub path: Path,
    pub fill: Option<Color>,
    pub stroke: Option<(Color, f64)>,
}

/// The value of attribute `name` in tag `tag`.
fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let i = tag.find(&key)? + key.len();
    Some(&tag[i..i + tag[i..].find('"')?])
}

fn color(s: &str) -> Option<Color> {
    if s == "none" {
        return None;
    }
    Color::parse(s).ok()
}

/// The tiger's paths with their group's paint (the file's one shape: an outer group with a
/// transform, then a group per path holding `fill`, `stroke` and `stroke-width`).
pub fn tiger(size: u32) -> (Affine, Vec<TigerPath>) {
    let svg = std::fs::read_to_string(format!(
        "{}/../benches/data/Ghostscript_Tiger.svg",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    let mut outer = Affine::IDENTITY;
    let mut out = Vec::new();
    let mut group = "";
    for tag in svg.split('<').map(|t| t.split('>').next().unwrap()) {
        if tag.starts_with("g ") {
            if let Some(m) = attr(tag, "transform") {
                let v: Vec<f64> = m
                    .trim_start_matches("matrix(")
                    .trim_end_matches(')')
                    .split(',')
                    .map(|x| x.trim().parse().unwrap())
                    .collect();
                outer = Affine([v[0], v[1], v[2], v[3], v[4], v[5]]);
            } else {
                group = tag;
            }
        } else if tag.starts_with("path ") {
            let path = Path::from_svg(attr(tag, "d").unwrap()).unwrap();
            let fill = attr(group, "fill").and_then(color);
            let stroke = attr(group, "stroke").and_then(color).map(|c| {
                let w = attr(group, "stroke-width").map_or(1.0, |w| w.parse().unwrap());
                (c, w)
            });
            out.push(TigerPath { path, fill, stroke });
        }
    }
    // The 200 × 200 view box onto the image.
    let view = Affine::scale(size as f64 / 200.0, size as f64 / 200.0);
    (view * outer, out)
}
