//! Unit tests of the SVG module's pieces; documents as a whole are tested in
//! `tests/integration/svg_documents.rs` and `svg_suite.rs`.

use super::draw::{affine, blend_mode};
use super::resources::{inflate, is_gzip};
use super::*;
use std::io::Write;

#[test]
fn usvg_transforms_map_points_as_ours_do() {
    // tiny-skia's order is sx, ky, kx, sy, tx, ty: x' = sx·x + kx·y + tx, y' = ky·x + sy·y + ty.
    let t = usvg::Transform::from_row(2.0, 3.0, 5.0, 7.0, 11.0, 13.0);
    let mut p = [usvg::tiny_skia_path::Point::from_xy(1.0, 1.0)];
    t.map_points(&mut p);
    let ours = affine(t) * crate::geom::Point::new(1.0, 1.0);
    assert_eq!((ours.x, ours.y), (p[0].x as f64, p[0].y as f64));
    assert_eq!((ours.x, ours.y), (2.0 + 5.0 + 11.0, 3.0 + 7.0 + 13.0));
}

#[test]
fn every_usvg_blend_mode_has_its_namesake() {
    use crate::paint::BlendMode as B;
    use usvg::BlendMode as U;
    let pairs = [
        (U::Normal, B::SourceOver),
        (U::Multiply, B::Multiply),
        (U::Screen, B::Screen),
        (U::Overlay, B::Overlay),
        (U::Darken, B::Darken),
        (U::Lighten, B::Lighten),
        (U::ColorDodge, B::ColorDodge),
        (U::ColorBurn, B::ColorBurn),
        (U::HardLight, B::HardLight),
        (U::SoftLight, B::SoftLight),
        (U::Difference, B::Difference),
        (U::Exclusion, B::Exclusion),
        (U::Hue, B::Hue),
        (U::Saturation, B::Saturation),
        (U::Color, B::Color),
        (U::Luminosity, B::Luminosity),
        (U::PlusLighter, B::Plus),
    ];
    for (u, b) in pairs {
        assert_eq!(blend_mode(u), b, "{u:?}");
    }
}

fn gz(data: &[u8]) -> Vec<u8> {
    let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::fast());
    z.write_all(data).unwrap();
    z.finish().unwrap()
}

#[test]
fn inflating_stops_at_the_limit() {
    let data = vec![b'a'; 10_000];
    let z = gz(&data);
    assert!(is_gzip(&z) && !is_gzip(b"<svg"));
    assert_eq!(inflate(&z, 10_000).unwrap(), data);
    assert_eq!(
        inflate(&z, 9_999),
        Err(SvgError::TooLargeInflated { limit: 9_999 })
    );
    assert!(matches!(
        inflate(&z[..z.len() / 2], 1 << 20),
        Err(SvgError::Gzip(_))
    ));
}

#[test]
fn folders_are_searched_for_svg_and_svgz_only() {
    let d = std::env::temp_dir().join(format!("casteljau-find-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(d.join("b/c")).unwrap();
    for f in ["a.svg", "b/c/d.SVGZ", "b/e.png", "b/f.svg.txt"] {
        std::fs::write(d.join(f), b"").unwrap();
    }
    let found = find_documents(&d).unwrap();
    let rel: Vec<_> = found
        .iter()
        .map(|p| p.strip_prefix(&d).unwrap().to_path_buf())
        .collect();
    assert_eq!(rel, [PathBuf::from("a.svg"), PathBuf::from("b/c/d.SVGZ")]);
    assert!(find_documents(&d.join("absent")).is_err());
    std::fs::remove_dir_all(&d).unwrap();
}
