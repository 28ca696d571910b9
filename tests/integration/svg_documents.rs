//! SVG documents through the library: what is drawn, what is refused, and what an untrusted
//! document may read (only files in its own folder, never the network).

use casteljau::svg::{self, Fit, Options, SvgError};
use std::io::Write;
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("svg")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A 4 × 4 opaque red PNG, written by our own encoder.
fn red_png(path: &Path) {
    let mut p = casteljau::Pixmap::new(4, 4).unwrap();
    p.fill(casteljau::Color::rgba(255, 0, 0, 255));
    p.save_png(path).unwrap();
}

/// A document showing `href` as a 10 × 10 image, rendered from the folder `dir`.
fn render_image(dir: &Path, href: &str, allow: bool) -> svg::Rendered {
    let doc = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
            width="10" height="10"><image width="10" height="10" xlink:href="{href}"/></svg>"#
    );
    let opts = Options {
        resources_dir: Some(dir.to_path_buf()),
        allow_external_files: allow,
        ..Options::default()
    };
    svg::render_data(doc.as_bytes(), &opts).unwrap()
}

fn centre(r: &svg::Rendered) -> [u8; 4] {
    r.pixmap.pixel(5, 5).unwrap()
}

#[test]
fn images_are_read_from_the_documents_folder_and_below_only() {
    let root = tmp("sandbox");
    let doc_dir = root.join("doc");
    std::fs::create_dir_all(doc_dir.join("img")).unwrap();
    red_png(&doc_dir.join("img/inside.png"));
    red_png(&root.join("secret.png"));

    // Below its folder: read.
    let r = render_image(&doc_dir, "img/inside.png", false);
    assert_eq!(centre(&r), [255, 0, 0, 255]);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);

    // Above it, by `..`, by an absolute path, by a symbolic link inside: not read, and said.
    let abs = root.join("secret.png");
    #[cfg(unix)]
    std::os::unix::fs::symlink(&abs, doc_dir.join("link.png")).unwrap();
    let mut hrefs = vec!["../secret.png".to_string(), abs.display().to_string()];
    if cfg!(unix) {
        hrefs.push("link.png".into());
    }
    for href in &hrefs {
        let r = render_image(&doc_dir, href, false);
        assert_eq!(centre(&r), [0, 0, 0, 0], "{href} was read");
        assert_eq!(r.warnings.len(), 1, "{href}: {:?}", r.warnings);
        assert!(
            r.warnings[0].message.contains("outside the SVG's folder"),
            "{}",
            r.warnings[0]
        );
        // Unless asked.
        let r = render_image(&doc_dir, href, true);
        assert_eq!(
            centre(&r),
            [255, 0, 0, 255],
            "{href} with external files allowed"
        );
    }

    // A system file: refused (and never read: the message says where it is, not what).
    let r = render_image(&doc_dir, "/etc/passwd", false);
    assert_eq!(centre(&r), [0, 0, 0, 0]);
    assert!(r.warnings[0].message.contains("outside"));
    let r = render_image(&doc_dir, "../../../../../../../../etc/passwd", false);
    assert!(r.warnings[0].message.contains("outside"));

    // The network: never, even when external files are allowed.
    for url in [
        "http://127.0.0.1:9/x.png",
        "https://example.com/x.png",
        "file:///etc/passwd",
    ] {
        let r = render_image(&doc_dir, url, true);
        assert_eq!(centre(&r), [0, 0, 0, 0]);
        assert!(r.warnings[0].message.contains("URL"), "{}", r.warnings[0]);
    }

    // Without a folder (a document from memory), no file at all.
    let doc =
        br#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
        width="10" height="10"><image width="10" height="10" xlink:href="inside.png"/></svg>"#;
    let r = svg::render_data(doc, &Options::default()).unwrap();
    assert_eq!(centre(&r), [0, 0, 0, 0]);
    assert!(r.warnings[0].message.contains("no folder"));
}

#[test]
fn a_nested_svg_image_reads_no_files() {
    // inner.svg (in the folder) shows a PNG that is also in the folder; SVG says an image's
    // own references are not followed.
    let dir = tmp("nested");
    red_png(&dir.join("red.png"));
    std::fs::write(
        dir.join("inner.svg"),
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
            width="10" height="10"><rect width="5" height="10" fill="blue"/>
            <image x="5" width="5" height="10" xlink:href="red.png"/></svg>"#,
    )
    .unwrap();
    let r = render_image(&dir, "inner.svg", false);
    assert_eq!(r.pixmap.pixel(2, 5), Some([0, 0, 255, 255]));
    assert_eq!(r.pixmap.pixel(7, 5), Some([0, 0, 0, 0]));
}

/// `bytes` of `fill` inside a document, gzipped.
fn svgz_of(filler: usize) -> Vec<u8> {
    let mut z = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
    z.write_all(br#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><rect width="4" height="4"/>"#)
        .unwrap();
    let spaces = vec![b' '; 1 << 20];
    let mut left = filler;
    while left > 0 {
        let n = left.min(spaces.len());
        z.write_all(&spaces[..n]).unwrap();
        left -= n;
    }
    z.write_all(b"</svg>").unwrap();
    z.finish().unwrap()
}

#[test]
fn svgz_is_inflated_under_a_limit() {
    let small = svgz_of(1000);
    let r = svg::render_data(&small, &Options::default()).unwrap();
    assert_eq!(r.pixmap.pixel(2, 2), Some([0, 0, 0, 255]));
    // A gzip bomb: 65 MiB of spaces in some 64 KiB. Refused once the limit is passed.
    let bomb = svgz_of(svg::MAX_SVG_BYTES + (1 << 20));
    assert!(bomb.len() < 1 << 18, "{}", bomb.len());
    let e = svg::render_data(&bomb, &Options::default()).unwrap_err();
    assert!(matches!(e, SvgError::TooLargeInflated { .. }), "{e}");
    // Not gzip after the magic number.
    let e = svg::render_data(&[0x1f, 0x8b, 1, 2, 3], &Options::default()).unwrap_err();
    assert!(matches!(e, SvgError::Gzip(_)), "{e}");
}

#[test]
fn sizes_are_checked_before_anything_is_allocated() {
    let doc = |w: &str, h: &str| {
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}"/>"#)
    };
    let o = Options::default();
    for (w, h) in [("0", "10"), ("10", "-3"), ("0", "0")] {
        let e = svg::render_data(doc(w, h).as_bytes(), &o).unwrap_err();
        assert_eq!(e, SvgError::ZeroSize, "{w} × {h}");
    }
    let e = svg::render_data(
        br#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 0 10"/>"#,
        &o,
    )
    .unwrap_err();
    assert_eq!(e, SvgError::ZeroSize);
    let e = svg::render_data(doc("1e9", "1e9").as_bytes(), &o).unwrap_err();
    assert!(matches!(e, SvgError::TooLarge { .. }), "{e}");
    // The limit is per side and in all: 2¹⁵ a side passes alone, not squared.
    let tall = svg::parse(doc("1", "32768").as_bytes(), &o).unwrap();
    assert_eq!(svg::output_size(&tall.tree, Fit::Original), Ok((1, 32768)));
    let side = svg::parse(doc("32768", "32768").as_bytes(), &o).unwrap();
    assert!(svg::output_size(&side.tree, Fit::Original).is_err());
    assert!(svg::output_size(&tall.tree, Fit::Zoom(2.0)).is_err());
    assert!(svg::output_size(&tall.tree, Fit::Zoom(f64::NAN)).is_err());
    assert!(svg::output_size(&tall.tree, Fit::Width(0)).is_err());
    // resvg's sizing: the width given, the height scaled and rounded up.
    let d = svg::parse(doc("200", "101").as_bytes(), &o).unwrap();
    assert_eq!(svg::output_size(&d.tree, Fit::Width(300)), Ok((300, 152)));
    assert_eq!(svg::output_size(&d.tree, Fit::Height(50)), Ok((100, 50)));
}

#[test]
fn malformed_documents_say_where() {
    let o = Options::default();
    let e = svg::parse(
        b"<svg xmlns='http://www.w3.org/2000/svg'>\n <rect width='1'\n</svg>",
        &o,
    )
    .unwrap_err();
    match e {
        SvgError::Xml { line, column, .. } => assert_eq!((line, column), (3, 1)),
        e => panic!("{e}"),
    }
    let e = svg::parse(b"<html/>", &o).unwrap_err();
    assert_eq!(
        e.to_string(),
        "not an SVG document: the root element is <html>, not <svg>"
    );
    assert!(matches!(
        svg::parse(&[0xff, 0xfe, 0], &o),
        Err(SvgError::NotSvg(_))
    ));
}

#[test]
fn deep_nesting_and_use_cycles_are_bounded() {
    let o = Options::default();
    // 10⁵ nested groups: refused by usvg's depth limit (no stack overflow).
    let n = 100_000;
    let deep = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">{}<rect width="4" height="4"/>{}</svg>"#,
        r#"<g opacity="0.9">"#.repeat(n),
        "</g>".repeat(n)
    );
    assert!(matches!(
        svg::render_data(deep.as_bytes(), &o),
        Err(SvgError::Limit(_))
    ));
    // 1,000 nested layers (within usvg's limit): drawn, layers past the 64th flattened with a
    // warning, in bounded memory.
    let n = 1000;
    let layers = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">{}<rect width="4" height="4"/>{}</svg>"#,
        r#"<g opacity="0.999">"#.repeat(n),
        "</g>".repeat(n)
    );
    let r = svg::render_data(layers.as_bytes(), &o).unwrap();
    assert_eq!(r.warnings.len(), 1);
    assert!(r.pixmap.pixel(2, 2).unwrap()[3] > 200);
    // `use` elements referring to each other.
    let cycle = br##"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink"
        width="4" height="4"><g id="a"><use xlink:href="#b"/></g><g id="b"><use xlink:href="#a"/></g></svg>"##;
    assert!(svg::render_data(cycle, &o).is_err());
    // 2³⁰ copies by doubling `use`s: refused, quickly.
    let mut laughs = String::from(
        r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="4" height="4"><defs><rect id="l0" width="1" height="1"/>"#,
    );
    for i in 1..30 {
        laughs += &format!(
            r##"<g id="l{i}"><use xlink:href="#l{0}"/><use xlink:href="#l{0}"/></g>"##,
            i - 1
        );
    }
    laughs += r##"</defs><use xlink:href="#l29"/></svg>"##;
    assert!(matches!(
        svg::render_data(laughs.as_bytes(), &o),
        Err(SvgError::Limit(_))
    ));
}

#[test]
fn a_filter_is_left_out_with_one_warning_naming_it() {
    let doc = br##"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
        <filter id="blur"><feGaussianBlur stdDeviation="2"/></filter>
        <rect width="5" height="10" fill="blue" filter="url(#blur)"/>
        <rect x="5" width="5" height="10" fill="blue" filter="url(#blur)"/></svg>"##;
    let r = svg::render_data(doc, &Options::default()).unwrap();
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(
        r.warnings[0].message.contains("'blur'"),
        "{}",
        r.warnings[0]
    );
    assert!(
        r.warnings[0].message.contains("2 elements"),
        "{}",
        r.warnings[0]
    );
    // Drawn as if it had none.
    assert_eq!(r.pixmap.pixel(2, 5), Some([0, 0, 255, 255]));
    assert_eq!(r.pixmap.pixel(7, 5), Some([0, 0, 255, 255]));
}

#[test]
fn shapes_are_exact_area_and_the_background_is_under_them() {
    // A circle of radius 4 at (5, 5), 10 × 10 px, on white: its total coverage (the sum of
    // 1 − red/255 over the pixels) is the disc's area, 16π, to the flattening and rounding.
    let doc = br##"<svg xmlns="http://www.w3.org/2000/svg" width="10" height="10">
        <circle cx="5" cy="5" r="4" fill="#000"/></svg>"##;
    let opts = Options {
        background: casteljau::Color::WHITE,
        ..Options::default()
    };
    let r = svg::render_data(doc, &opts).unwrap();
    let area: f64 = r
        .pixmap
        .data()
        .chunks(4)
        .map(|p| 1.0 - p[0] as f64 / 255.0)
        .sum();
    let exact = 16.0 * std::f64::consts::PI;
    assert!((area - exact).abs() < 0.2, "{area} vs {exact}");
    assert_eq!(r.pixmap.pixel(0, 0), Some([255, 255, 255, 255]));
}

#[test]
fn a_pattern_a_fraction_of_a_pixel_off_is_its_shapes_drawn_one_by_one() {
    // A pattern translated by a fraction of a device pixel, against the same shapes drawn
    // one by one (the fill road, exact by its own oracles): the same pixels, to rounding.
    // Its tile holds two bars that meet the tile's edges (a grey one across the right and
    // left edges, a green one across the bottom and top), so the tile's wrap is tested: in
    // the shapes, each bar is one rectangle across the tiles' seam.
    for (x, y, width) in [
        (5.0, 10.0, 300),
        (0.0, 3.5, 300),
        (2.3, 7.1, 200),
        (0.0, 0.0, 300),
    ] {
        let mut squares = String::new();
        for i in -1..8 {
            for j in -1..8 {
                let (px, py) = (x + 20.0 * i as f64, y + 20.0 * j as f64);
                squares += &format!(
                    r#"<rect x="{}" y="{}" width="12" height="6" fill="grey"/><rect x="{}" y="{}" width="4" height="9" fill="green"/>"#,
                    px + 12.0,
                    py + 2.0,
                    px + 5.0,
                    py + 14.0
                );
            }
        }
        let tile = r#"<rect x="12" y="2" width="8" height="6" fill="grey"/><rect width="4" y="2" height="6" fill="grey"/><rect x="5" y="14" width="4" height="6" fill="green"/><rect x="5" width="4" height="3" fill="green"/>"#;
        let head = r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 200 200">"#;
        let pattern = format!(
            r#"{head}<pattern id="p" patternUnits="userSpaceOnUse" x="{x}" y="{y}" width="20" height="20">{tile}</pattern><rect x="{x}" y="{y}" width="160" height="160" fill="url(#p)"/></svg>"#
        );
        let shapes = format!("{head}{squares}</svg>");
        let opts = Options {
            fit: Fit::Width(width),
            ..Options::default()
        };
        let a = svg::render_data(pattern.as_bytes(), &opts).unwrap().pixmap;
        let b = svg::render_data(shapes.as_bytes(), &opts).unwrap().pixmap;
        // Inside the filled square (at its edge, the tile's own coverage of a square's edge
        // is multiplied by the fill's coverage of the same edge: any shader fill does that).
        let k = width as f64 / 200.0;
        let (x0, y0) = ((x * k).ceil() as u32, (y * k).ceil() as u32);
        let (x1, y1) = (
            ((x + 160.0) * k).floor() as u32,
            ((y + 160.0) * k).floor() as u32,
        );
        for py in y0..y1 {
            for px in x0..x1 {
                let (p, q) = (a.pixel(px, py).unwrap(), b.pixel(px, py).unwrap());
                let d = (0..4).map(|i| p[i].abs_diff(q[i])).max().unwrap();
                assert!(
                    d <= 1,
                    "x {x}, y {y}, {width} px: ({px}, {py}) {p:?} vs {q:?}"
                );
            }
        }
    }
}

/// Regression tests for what `dev/svg_fuzz.rs` found, each named after its mutant.
#[test]
fn svg_fuzz_2938_a_dashed_circle_at_1e38_is_dashed_at_once() {
    // kurbo's arc lengths are absolute (10⁻⁶): at y = 10³⁸ the rounding of every subsegment
    // (10²²) kept it halving for minutes. Each subpath is now dashed moved to the origin.
    let doc = br#"<svg viewBox="0 0 200 200" xmlns="http://www.w3.org/2000/svg">
        <circle cx="100" cy="1e38" r="70" fill="none" stroke="green" stroke-width="10"
            stroke-dasharray="30, 20, 10, 30, 20, 10"/>
        <circle cx="1e38" cy="100" r="70" fill="none" stroke="green" stroke-width="10"
            stroke-dasharray="30, 20, 10"/></svg>"#;
    let r = svg::render_data(doc, &Options::default()).unwrap();
    assert!(r.pixmap.data().iter().all(|&b| b == 0));
    // The same circle in view, dashed: its dashes drawn (moved to the origin and back).
    let doc = br#"<svg viewBox="0 0 200 200" xmlns="http://www.w3.org/2000/svg">
        <circle cx="100" cy="100" r="70" fill="none" stroke="green" stroke-width="10"
            stroke-dasharray="30, 20"/></svg>"#;
    let r = svg::render_data(doc, &Options::default()).unwrap();
    // The first dash starts at the circle's rightmost point and runs 30 units clockwise
    // (y down); the gap after it is from 30 to 50 units of arc.
    let at = |arc: f64| {
        let a = arc / 70.0;
        let (x, y) = (100.0 + 70.0 * a.cos(), 100.0 + 70.0 * a.sin());
        r.pixmap.pixel(x as u32, y as u32).unwrap()[3]
    };
    assert_eq!(at(15.0), 255);
    assert_eq!(at(40.0), 0);
    assert_eq!(at(65.0), 255);
}

/// A mutant that once panicked inside usvg: now an error, not a panic.
fn usvg_panic_is_an_error(mutant: u32) {
    let path = format!(
        "{}/tests/fixtures/svg-fuzz/mutant-{mutant}.svg",
        env!("CARGO_MANIFEST_DIR")
    );
    let e = svg::render_data(&std::fs::read(path).unwrap(), &Options::default()).unwrap_err();
    assert!(matches!(e, SvgError::NotSvg(_)), "{mutant}: {e}");
}

#[test]
fn svg_fuzz_4483_an_image_too_large_to_fit_is_an_error_not_a_panic() {
    // usvg unwraps the size of an image 10³⁸ wide whose height is not a length.
    usvg_panic_is_an_error(4483);
}

#[test]
fn svg_fuzz_21235_a_self_recursive_mask_mutant_is_an_error_not_a_panic() {
    usvg_panic_is_an_error(21235);
}

#[test]
fn svg_fuzz_22254_a_pattern_in_bounding_box_units_mutant_is_an_error_not_a_panic() {
    usvg_panic_is_an_error(22254);
}

#[test]
fn svg_fuzz_24627_a_mask_on_itself_mutant_is_an_error_not_a_panic() {
    usvg_panic_is_an_error(24627);
}

#[test]
fn svg_fuzz_29616_a_pattern_in_use_mutant_is_an_error_not_a_panic() {
    usvg_panic_is_an_error(29616);
}

#[test]
fn svg_fuzz_41061_an_invalid_pattern_units_mutant_is_an_error_not_a_panic() {
    usvg_panic_is_an_error(41061);
}

/// Real documents (the tiger at 2048 px, and the benches' 96 documents from Debian's icon
/// themes, clip art and Inkscape tutorials at 1024 px) draw the same bytes on 1 and 2 threads:
/// the paths rasterized ahead and composited a band of rows per thread give what drawing one
/// path after the other gives.
#[test]
fn real_documents_are_the_same_bytes_on_one_and_two_threads() {
    let data = concat!(env!("CARGO_MANIFEST_DIR"), "/benches/data");
    let mut files = svg::find_documents(&Path::new(data).join("documents")).unwrap();
    files.push(Path::new(data).join("Ghostscript_Tiger.svg"));
    let pools = [1, 2].map(|n| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .unwrap()
    });
    for f in &files {
        let width = if f.ends_with("Ghostscript_Tiger.svg") {
            2048
        } else {
            1024
        };
        let options = svg::Options {
            fit: svg::Fit::Width(width),
            ..svg::Options::default()
        };
        let doc = std::fs::read(f).unwrap();
        let [one, two] = &pools.each_ref().map(|p| {
            p.install(|| svg::render_data(&doc, &options))
                .unwrap()
                .pixmap
        });
        assert!(one == two, "{}", f.display());
    }
    assert_eq!(files.len(), 97);
}

/// Layers drawn ahead on other threads report what they left out as the document's order
/// has it: each filter once with the count of elements, the layers nested too deep once.
#[test]
fn layers_drawn_ahead_warn_as_one_thread_does() {
    let deep = |n: usize| {
        let open = r#"<g opacity="0.9">"#.repeat(n);
        format!(
            r#"{open}<rect width="10" height="10" fill="blue"/>{}"#,
            "</g>".repeat(n)
        )
    };
    let filtered = |f: &str| {
        format!(
            r#"<g opacity="0.5"><g filter="url(#{f})"><circle cx="20" cy="20" r="9" fill="red"/></g><rect x="30" width="9" height="9" fill="green"/></g>"#
        )
    };
    let body = [
        filtered("a"),
        deep(70),
        filtered("b"),
        filtered("a"),
        deep(80),
        r#"<rect y="40" width="40" height="4" fill="black"/>"#.to_string(),
    ]
    .concat();
    let doc = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="64" height="64"><filter id="a"><feGaussianBlur stdDeviation="2"/></filter><filter id="b"><feOffset dx="1"/></filter>{body}</svg>"#
    );
    let options = Options {
        fit: Fit::Width(512),
        ..Options::default()
    };
    let renders = [1, 2, 3].map(|n| {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .stack_size(64 << 20)
            .build()
            .unwrap();
        let r = pool
            .install(|| svg::render_data(doc.as_bytes(), &options))
            .unwrap();
        let warnings: Vec<String> = r.warnings.iter().map(|w| w.to_string()).collect();
        (r.pixmap, warnings)
    });
    let warnings = &renders[0].1;
    let deep_ones = warnings
        .iter()
        .filter(|w| w.contains("nested more than"))
        .count();
    assert_eq!(deep_ones, 1, "{warnings:?}");
    let last = warnings.last().unwrap();
    assert!(
        last.contains("3 elements") && last.contains("'a', 'b'"),
        "{warnings:?}"
    );
    for r in &renders[1..] {
        assert!(r.0 == renders[0].0);
        assert_eq!(r.1, *warnings);
    }
}

/// A mutant with an arc too large for usvg to convert in bounded time: refused quickly, with
/// the element and its place named.
fn huge_arc_is_refused(mutant: u32, element: &str) {
    let path = format!(
        "{}/tests/fixtures/svg-fuzz/mutant-{mutant}.svg",
        env!("CARGO_MANIFEST_DIR")
    );
    let options = Options {
        fit: Fit::Width(300),
        ..Options::default()
    };
    let e = svg::render_data(&std::fs::read(path).unwrap(), &options).unwrap_err();
    let m = e.to_string();
    assert!(matches!(e, SvgError::Limit(_)), "{mutant}: {m}");
    assert!(
        m.contains("radius 1e38") && m.contains(element),
        "{mutant}: {m}"
    );
}

#[test]
fn svg_fuzz_133498_an_ellipse_of_radius_1e38_is_refused_regression() {
    // usvg made it millions of cubics: 38 s at 300 px.
    huge_arc_is_refused(133498, "<ellipse>");
}

#[test]
fn svg_fuzz_136225_a_circle_of_radius_1e38_with_markers_is_refused_regression() {
    // A marker on each of the millions of cubics: 18 s and 4.2 GB inside usvg.
    huge_arc_is_refused(136225, "<circle>");
}

/// The arc bound, by the radius usvg draws: a path arc's radii grown to reach its end point
/// count, a rectangle's corners cut to half its sides do not, and arcs just inside the bound
/// are drawn (an ellipse 10²⁰ wide is a band across the image).
#[test]
fn arcs_are_bounded_by_the_radius_usvg_draws() {
    let doc = |body: &str| {
        format!(r#"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="100">{body}</svg>"#)
    };
    let refused = [
        r#"<circle cx="50" cy="50" r="2e20"/>"#,
        r#"<ellipse cx="50" cy="50" rx="20" ry="-3e20"/>"#,
        r#"<rect width="1e30" height="10" rx="1e21"/>"#,
        // Radii 10⁻³ and 10¹⁸ grown 5,000 times to reach a point 10 units away: 5·10²¹.
        r#"<path d="M 10 10 a 0.001 1e18 0 0 1 10 0"/>"#,
        r#"<path d="M 0 0 L 1e21 0 A 1 1 0 0 1 -1e21 0"/>"#,
    ];
    for body in refused {
        match svg::render_data(doc(body).as_bytes(), &Options::default()) {
            Err(e) => assert!(matches!(e, SvgError::Limit(_)), "{body}: {e}"),
            Ok(_) => panic!("{body}: drawn"),
        }
    }
    let drawn = [
        r#"<rect width="50" height="10" rx="1e38"/>"#,
        r#"<path d="M 10 10 A 1e19 1e19 0 0 1 20 10"/>"#,
        r#"<path d="M 10 10 a 0.001 1e16 0 0 1 10 0"/>"#,
        r#"<ellipse cx="50" cy="50" rx="1e20" ry="20"/>"#,
        // Ends that coincide: an arc SVG leaves out (where kurbo would divide by zero).
        r#"<path d="M 10 10 A 5 5 0 0 1 10 10 Z"/>"#,
    ];
    for body in drawn {
        let r = svg::render_data(doc(body).as_bytes(), &Options::default());
        assert!(r.is_ok(), "{body}: {:?}", r.err());
    }
    let band = svg::render_data(doc(drawn[3]).as_bytes(), &Options::default()).unwrap();
    assert_eq!(band.pixmap.pixel(0, 50).map(|p| p[3]), Some(255));
    assert_eq!(band.pixmap.pixel(99, 50).map(|p| p[3]), Some(255));
    assert_eq!(band.pixmap.pixel(50, 20).map(|p| p[3]), Some(0));
}
