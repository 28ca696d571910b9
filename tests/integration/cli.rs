//! The command line: the main job, and one-line errors with exit status 2 for bad input.

use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_casteljau"))
}

fn font(name: &str) -> String {
    format!("{}/fonts/{name}", env!("CARGO_MANIFEST_DIR"))
}

fn tmp(name: &str) -> std::path::PathBuf {
    let d = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("cli");
    std::fs::create_dir_all(&d).unwrap();
    d.join(name)
}

/// Run, expect failure with `code`, a single-line message, and no panic.
fn fails(args: &[&str], code: i32) -> String {
    let out = bin().args(args).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(code), "{args:?}: {err}");
    assert!(!err.contains("panicked"), "{args:?} panicked: {err}");
    assert_eq!(
        err.trim().lines().count(),
        1,
        "{args:?}: not one line: {err}"
    );
    err
}

#[test]
fn text_with_the_embedded_font_makes_a_png() {
    let out = tmp("hello.png");
    let st = bin()
        .args(["text", "Hello", "-o"])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let img = casteljau::image::Pixmap::load_png(&out).unwrap();
    assert!(img.width() > 100 && img.height() > 40);
    // Black text on a transparent background (the default of every command that draws):
    // corners clear, some pixels opaque black.
    assert_eq!(img.pixel(0, 0), Some([0, 0, 0, 0]));
    assert!(img.data().chunks(4).any(|p| p == [0, 0, 0, 255]));
}

#[test]
fn glyph_json_and_png_agree() {
    let out = tmp("g.png");
    let o = bin()
        .args([
            "glyph",
            "-f",
            &font("DejaVuSans.ttf"),
            "g",
            "--font-size",
            "24",
            "--json",
            "-o",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success());
    let line = String::from_utf8(o.stdout).unwrap();
    let field = |k: &str| -> i64 {
        let i = line.find(&format!("\"{k}\":")).unwrap() + k.len() + 3;
        line[i..]
            .split([',', '}'])
            .next()
            .unwrap()
            .parse::<f64>()
            .unwrap() as i64
    };
    let img = image::open(&out).unwrap();
    assert_eq!(img.width() as i64, field("width"));
    assert_eq!(img.height() as i64, field("height"));
    assert!(
        field("top") < 0 && field("top") + field("height") > 0,
        "{line}"
    );
    // A space is empty: a 1×1 image, width 0 in the JSON.
    let o = bin()
        .args(["glyph", "-f", &font("DejaVuSans.ttf"), " ", "--json", "-o"])
        .arg(tmp("space.png"))
        .output()
        .unwrap();
    assert!(String::from_utf8(o.stdout).unwrap().contains("\"width\":0"));
    assert_eq!(image::open(tmp("space.png")).unwrap().width(), 1);
}

#[test]
fn bad_input_is_a_one_line_error_with_status_2() {
    let dir = tmp("");
    let out = dir.join("x.png");
    let out = out.to_str().unwrap();
    // Unreadable file.
    fails(&["text", "Hi", "-f", "/nonexistent/font.ttf", "-o", out], 2);
    // Not a font.
    let junk = dir.join("junk.ttf");
    std::fs::write(&junk, b"this is not a font at all").unwrap();
    fails(&["text", "Hi", "-f", junk.to_str().unwrap(), "-o", out], 2);
    // Truncated font.
    let data = std::fs::read(font("DejaVuSans.ttf")).unwrap();
    let cut = dir.join("cut.ttf");
    std::fs::write(&cut, &data[..200]).unwrap();
    fails(&["text", "Hi", "-f", cut.to_str().unwrap(), "-o", out], 2);
    // Bitmap-only font: the outline tables renamed away.
    let bm = dir.join("bitmap-only.ttf");
    std::fs::write(&bm, crate::fonts::without_outlines(&data)).unwrap();
    let e = fails(&["text", "Hi", "-f", bm.to_str().unwrap(), "-o", out], 2);
    assert!(e.contains("outlines"), "{e}");
    // Face index out of range.
    fails(
        &[
            "text",
            "Hi",
            "-f",
            &font("NotoMono+Cantarell.ttc"),
            "--face",
            "2",
            "-o",
            out,
        ],
        2,
    );
    // Unknown axis; variations on a static font.
    fails(
        &[
            "text",
            "Hi",
            "-f",
            &font("Inter-roman.var.ttf"),
            "--var",
            "wdth=80",
            "-o",
            out,
        ],
        2,
    );
    fails(&["text", "Hi", "--var", "wght=700", "-o", out], 2);
    // Nothing renderable.
    fails(&["text", "  \n ", "-o", out], 2);
    // Too large to allocate.
    fails(
        &[
            "text",
            "Hi",
            "--font-size",
            "9000",
            "--padding",
            "40000",
            "-o",
            out,
        ],
        2,
    );
    fails(&["text", "Hi", "--width", "100000", "-o", out], 2);
    // Bad sizes and options.
    fails(&["text", "Hi", "--font-size", "NaN", "-o", out], 2);
    fails(&["text", "Hi", "--color", "nocolour", "-o", out], 2);
    fails(&["text", "Hi", "--features", "+", "-o", out], 2);
    fails(
        &["glyph", "-f", &font("DejaVuSans.ttf"), "ab", "-o", out],
        2,
    );
    fails(
        &[
            "glyph",
            "-f",
            &font("DejaVuSans.ttf"),
            "\u{10FFFD}",
            "-o",
            out,
        ],
        2,
    );
    // Paths.
    let e = fails(&["path", "M 10 10 L 20 x", "-o", out], 2);
    assert!(e.contains("byte 13"), "{e}");
    fails(&["path", "M 0 0 L 10 10 Z", "--size", "0x10", "-o", out], 2);
    fails(&["path", "M 0 0 L 1e30 1e30 L 0 1e30 Z", "-o", out], 2);
    fails(
        &["path", "M 0 0 L 10 10 Z", "--fill-rule", "odd", "-o", out],
        2,
    );
    // Curves.
    fails(
        &["curve", "--kind", "bezier", "--points", "1,2", "-o", out],
        2,
    );
    fails(
        &[
            "curve", "--kind", "hermite", "--points", "1,2 3,4", "-o", out,
        ],
        2,
    );
    fails(
        &[
            "curve",
            "--kind",
            "centripetal",
            "--points",
            "1,2 3,x",
            "-o",
            out,
        ],
        2,
    );
    fails(
        &[
            "curve", "--kind", "spiral", "--points", "1,2 3,4", "-o", out,
        ],
        2,
    );
}

#[test]
fn missing_characters_are_reported_once() {
    let o = bin()
        .args(["text", "a\u{10FFFD}b\u{10FFFD}", "--no-system-fonts", "-o"])
        .arg(tmp("missing.png"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.matches("U+10FFFD").count(), 1, "{err}");
}

#[test]
fn info_lists_collection_faces_and_instances() {
    let o = bin()
        .args(["info", "-f", &font("NotoMono+Cantarell.ttc")])
        .output()
        .unwrap();
    let s = String::from_utf8(o.stdout).unwrap();
    assert!(
        s.contains("2 face(s)") && s.contains("Noto Mono") && s.contains("CFF"),
        "{s}"
    );
    let o = bin()
        .args(["info", "-f", &font("Inter-roman.var.ttf")])
        .output()
        .unwrap();
    let s = String::from_utf8(o.stdout).unwrap();
    assert!(
        s.contains("wght 100 to 900") && s.contains("Bold (wght=700)"),
        "{s}"
    );
}

#[test]
fn curve_prints_joint_continuity() {
    let o = bin()
        .args([
            "curve",
            "--kind",
            "centripetal",
            "--points",
            "10,10 50,80 90,20 130,70",
            "-o",
        ])
        .arg(tmp("c.png"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let s = String::from_utf8(o.stdout).unwrap();
    assert_eq!(s.matches(": C1").count(), 2, "{s}");
    let o = bin()
        .args([
            "curve",
            "--kind",
            "kochanek-bartels",
            "--tcb",
            "0,0.7,0",
            "--points",
            "10,10 50,80 90,20",
            "-o",
        ])
        .arg(tmp("kb.png"))
        .output()
        .unwrap();
    assert!(String::from_utf8(o.stdout)
        .unwrap()
        .contains("joint 1 at (50, 80): C0"));
}

#[test]
fn diff_exit_status_says_match_differ_or_bad_input() {
    let golden = format!(
        "{}/tests/golden/paths/star-nonzero.png",
        env!("CARGO_MANIFEST_DIR")
    );
    let other = format!(
        "{}/tests/golden/paths/star-evenodd.png",
        env!("CARGO_MANIFEST_DIR")
    );
    let run = |args: &[&str]| bin().arg("diff").args(args).output().unwrap();
    let o = run(&[&golden, &golden]);
    assert_eq!(o.status.code(), Some(0));
    let pic = tmp("diff.png");
    let o = run(&[&golden, &other, "-o", pic.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(1));
    let s = String::from_utf8(o.stdout).unwrap();
    assert!(
        s.contains("pixel(s) differ") && s.contains("largest difference"),
        "{s}"
    );
    assert_eq!(image::open(&pic).unwrap().width(), 120 * 3 + 8);
    // Within a generous tolerance and budget they match.
    assert_eq!(
        run(&[&golden, &other, "--channel-tolerance", "255"])
            .status
            .code(),
        Some(0)
    );
    // Bad input: missing file, not a PNG, different sizes.
    fails(&["diff", &golden, "/nonexistent.png"], 2);
    let junk = tmp("junk.png");
    std::fs::write(&junk, b"GIF89a").unwrap();
    fails(&["diff", &golden, junk.to_str().unwrap()], 2);
    let curve = format!(
        "{}/tests/golden/curves/bezier.png",
        env!("CARGO_MANIFEST_DIR")
    );
    fails(&["diff", &golden, &curve], 2);
}

#[test]
fn surface_renders_and_rejects_malformed_files() {
    let teapot = format!("{}/data/teapot.bpt", env!("CARGO_MANIFEST_DIR"));
    let (png, obj) = (tmp("teapot.png"), tmp("teapot.obj"));
    let o = bin()
        .args([
            "surface",
            &teapot,
            "--size",
            "160x120",
            "--obj",
            obj.to_str().unwrap(),
            "-o",
            png.to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(image::open(&png).unwrap().width(), 160);
    let text = std::fs::read_to_string(&obj).unwrap();
    assert!(
        text.lines().any(|l| l.starts_with("vn ")) && text.lines().any(|l| l.starts_with("f "))
    );
    let bad = tmp("bad.bpt");
    std::fs::write(&bad, "1\n3 3\n0 0 0\n1 2\n").unwrap();
    let e = fails(
        &[
            "surface",
            bad.to_str().unwrap(),
            "-o",
            png.to_str().unwrap(),
        ],
        2,
    );
    assert!(e.contains("line 4"), "{e}");
    fails(
        &[
            "surface",
            &teapot,
            "--view",
            "sideways",
            "-o",
            png.to_str().unwrap(),
        ],
        2,
    );
    fails(
        &[
            "surface",
            &teapot,
            "--size",
            "0x10",
            "-o",
            png.to_str().unwrap(),
        ],
        2,
    );
    fails(
        &["surface", "/nonexistent.bpt", "-o", png.to_str().unwrap()],
        2,
    );
}

/// Fonts that made ttf-parser and rustybuzz panic (see `fonts.rs`): the broken charstring is a
/// one-line error with status 2, and the broken `GSUB` lookup is skipped, as HarfBuzz skips it.
#[test]
fn fonts_that_made_the_parsers_panic_are_one_line_errors_regression() {
    let write = |name: &str, d: Vec<u8>| {
        let p = tmp(name);
        std::fs::write(&p, d).unwrap();
        p.to_str().unwrap().to_string()
    };
    let cff2 = write(
        "broken-accent.otf",
        crate::fonts::patched("SourceSans3VF-Italic.otf", 148_083, 100),
    );
    let gsub = write(
        "broken-gsub.otf",
        crate::fonts::patched("Cantarell-Regular.otf", 96_203, 255),
    );
    let png = tmp("broken.png");
    let png = png.to_str().unwrap();
    let e = fails(&["glyph", "-f", &cff2, "Ó", "-o", png], 2);
    assert!(e.contains("malformed outline"), "{e}");
    let e = fails(&["glyph", "-f", &cff2, "Ó", "--outline", "-o", png], 2);
    assert!(e.contains("malformed outline"), "{e}");
    let e = fails(&["text", "Ó", "-f", &cff2, "-o", png], 2);
    assert!(e.contains("malformed outline"), "{e}");
    let out = Command::new(env!("CARGO_BIN_EXE_casteljau"))
        .args(["text", "i W", "-f", &gsub, "-o", png])
        .output()
        .unwrap();
    assert!(out.status.success() && out.stderr.is_empty(), "{out:?}");
}

/// A reader that goes away early (`casteljau info F | head -1`) ends the command quietly:
/// printing to the closed pipe panicked. The command starts only once the pipe's reading end
/// is closed (a shell waits for a line first), so that its first write meets the closed pipe.
#[cfg(unix)]
#[test]
fn a_closed_pipe_ends_a_report_quietly_regression() {
    use std::io::{Read, Write};
    use std::process::Stdio;
    let mut child = Command::new("sh")
        .args(["-c", "read go && exec \"$0\" info -f \"$1\""])
        .arg(env!("CARGO_BIN_EXE_casteljau"))
        .arg(font("Inter-roman.var.ttf"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let mut go = child.stdin.take().unwrap();
    go.write_all(b"go\n").unwrap();
    drop(go);
    let mut err = String::new();
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    let st = child.wait().unwrap();
    assert!(!err.contains("panicked"), "{err}");
    assert_eq!(st.code(), Some(0), "{err}");
}

/// Path data from standard input (`-`), past what a command line holds in one argument (some
/// 128 KiB on Linux): 6,400 small squares, about 190 KiB.
#[test]
fn path_data_can_come_from_standard_input() {
    use std::io::Write;
    use std::process::Stdio;
    let mut d = String::new();
    for k in 0..6400 {
        let (x, y) = ((k % 80) as f64, (k / 80) as f64);
        d.push_str(&format!("M {x}.25 {y}.25 h 0.5 v 0.5 h -0.5 Z "));
    }
    assert!(d.len() > 150_000, "{}", d.len());
    let out = tmp("stdin-path.png");
    let mut child = bin()
        .args(["path", "-", "--size", "80x80", "-o"])
        .arg(&out)
        .stdin(Stdio::piped())
        .spawn()
        .unwrap();
    child.stdin.take().unwrap().write_all(d.as_bytes()).unwrap();
    assert!(child.wait().unwrap().success());
    let img = image::open(&out).unwrap().to_rgba8();
    // Each pixel a quarter covered by its square: alpha about 64 everywhere.
    assert!(
        img.pixels().all(|p| p.0[3].abs_diff(64) <= 1),
        "{:?}",
        img.get_pixel(3, 3)
    );
}

/// Number lists that start with a minus sign are values, not options: `--points "-3,20 ..."`
/// was refused as an unknown argument `-3`, and so were a transform and a view starting with
/// a negative number.
#[test]
fn number_lists_may_start_with_a_minus_sign() {
    let png = tmp("minus.png");
    let png = png.to_str().unwrap();
    for args in [
        &[
            "curve",
            "--kind",
            "catmull-rom",
            "--points",
            "-3,20 40,5 60,50",
            "-o",
            png,
        ][..],
        &[
            "curve",
            "--kind",
            "hermite",
            "--points",
            "5,5 50,40",
            "--tangents",
            "-20,0 0,-20",
            "-o",
            png,
        ],
        &[
            "curve",
            "--kind",
            "kochanek-bartels",
            "--points",
            "5,5 30,40 60,10",
            "--tcb",
            "-0.5,0,0",
            "-o",
            png,
        ],
        &[
            "path",
            "M 1 1 h 6 v 6 h -6 Z",
            "--transform",
            "-1 0 0 1 8 0",
            "--size",
            "8x8",
            "-o",
            png,
        ],
        &[
            "surface",
            "data/teapot.bpt",
            "--view",
            "-30,-10",
            "--size",
            "32x32",
            "-o",
            png,
        ],
    ] {
        let out = bin()
            .current_dir(env!("CARGO_MANIFEST_DIR"))
            .args(args)
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(out.status.success(), "{args:?}: {err}");
    }
}

/// A curve whose points overflow when drawn (a tension of 10³⁰⁰) is bad input, status 2; it
/// was status 1, as for a file that cannot be written.
#[test]
fn a_curve_that_overflows_is_bad_input_regression() {
    let png = tmp("overflow.png");
    let e = fails(
        &[
            "curve",
            "--kind",
            "kochanek-bartels",
            "--points",
            "219,45 275,159 0,46 3.4e38,-8",
            "--tcb",
            "1e300,0,0",
            "--size",
            "300x200",
            "-o",
            png.to_str().unwrap(),
        ],
        2,
    );
    assert!(e.contains("overflows"), "{e}");
}

#[test]
fn path_strokes_dashes_gradients_and_opacity() {
    // A 4 px wide round-capped line across a 40 × 20 image, dashed 6 on 4 off from x = 5,
    // over a gradient-filled square at half opacity.
    let out = tmp("stroke.png");
    let st = bin()
        .args([
            "path",
            "M 5 10 H 35",
            "--size",
            "40x20",
            "--fill",
            "none",
            "--stroke",
            "black",
            "--stroke-width",
            "4",
            "--line-cap",
            "butt",
            "--dash",
            "6 4",
            "-o",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let img = casteljau::Pixmap::load_png(&out).unwrap();
    // Dashes at x 5..11, 15..21, 25..31; gaps between; rows 8..12.
    for (x, on) in [
        (7, true),
        (12, false),
        (17, true),
        (23, false),
        (29, true),
        (33, false),
    ] {
        assert_eq!(
            img.pixel(x, 9).unwrap()[3],
            if on { 255 } else { 0 },
            "x {x}"
        );
    }
    assert_eq!(img.pixel(7, 7).unwrap()[3], 0);
    let st = bin()
        .args([
            "path",
            "M 0 0 H 20 V 20 H 0 Z",
            "--gradient",
            "linear:0,0,20,0:0=black,1=white",
            "--opacity",
            "0.5",
            "--background",
            "white",
            "-o",
        ])
        .arg(&out)
        .status()
        .unwrap();
    assert!(st.success());
    let img = casteljau::Pixmap::load_png(&out).unwrap();
    // Pixel 0's centre is at t = 0.5/20: grey 6.4, half over white: 130.7.
    assert_eq!(img.pixel(0, 5), Some([131, 131, 131, 255]));
    // Pixel 19: t = 0.975, grey 248.6, half over white: 251.8.
    assert_eq!(img.pixel(19, 5).unwrap()[0], 252);
}

#[test]
fn bad_stroke_and_paint_options_are_one_line_errors() {
    let out = tmp("bad.png");
    let o = out.to_str().unwrap();
    for (args, says) in [
        (
            vec!["--stroke", "black", "--stroke-width", "nan"],
            "stroke-width",
        ),
        (
            vec!["--stroke", "black", "--stroke-width", "-2"],
            "stroke-width",
        ),
        (
            vec!["--stroke", "black", "--miter-limit", "0.5"],
            "miter-limit",
        ),
        (vec!["--stroke", "black", "--dash", "4 x"], "--dash"),
        (vec!["--stroke", "black", "--dash", "inf 2"], "--dash"),
        (vec!["--stroke", "black", "--line-join", "pointy"], "pointy"),
        (vec!["--stroke", "black", "--line-cap", "flat"], "flat"),
        (vec!["--stroke", "nocolour"], "nocolour"),
        (vec!["--gradient", "linear:0,0,1:0=red"], "linear takes"),
        (
            vec!["--gradient", "conic:0,0,1,1:0=red"],
            "linear or radial",
        ),
        (vec!["--gradient", "radial:5,5,-1:0=red"], "radius"),
        (vec!["--gradient", "linear:0,0,1,1:"], "stop"),
        (vec!["--gradient", "linear:0,0,1,1:0=red:spiral"], "spread"),
        (vec!["--opacity", "2"], "opacity"),
    ] {
        let mut all = vec!["path", "M 1 1 H 9 V 9 Z", "--size", "10x10", "-o", o];
        all.extend(args.iter().copied());
        let err = fails(&all, 2);
        assert!(err.contains(says), "{args:?}: {err}");
    }
    // Dashes too small to count along a long path: refused, not made.
    let err = fails(
        &[
            "path",
            "M 0 0 H 1000000",
            "--size",
            "10x10",
            "--stroke",
            "black",
            "--dash",
            "1e-9 1e-9",
            "-o",
            o,
        ],
        2,
    );
    assert!(err.contains("dash pattern"), "{err}");
}

#[test]
fn svg_renders_a_document_at_the_size_asked() {
    let dir = tmp("svg-one");
    let _ = std::fs::create_dir_all(&dir);
    let doc = dir.with_extension("svg");
    std::fs::write(
        &doc,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 20 10"><rect width="10" height="10" fill="blue"/></svg>"#,
    )
    .unwrap();
    let out = tmp("svg-one.png");
    let o = bin()
        .arg("svg")
        .arg(&doc)
        .arg("-o")
        .arg(&out)
        .args(["--width", "300", "--background", "white"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let img = casteljau::image::Pixmap::load_png(&out).unwrap();
    assert_eq!((img.width(), img.height()), (300, 150));
    assert_eq!(img.pixel(10, 10), Some([0, 0, 255, 255]));
    assert_eq!(img.pixel(290, 10), Some([255, 255, 255, 255]));
    let o = bin()
        .arg("svg")
        .arg(&doc)
        .arg("-o")
        .arg(&out)
        .args(["-z", "0.5"])
        .output()
        .unwrap();
    assert!(o.status.success());
    let img = casteljau::image::Pixmap::load_png(&out).unwrap();
    assert_eq!((img.width(), img.height()), (10, 5));
    assert_eq!(img.pixel(9, 0), Some([0, 0, 0, 0]));
}

#[test]
fn svg_bad_input_is_one_line_with_status_2() {
    let put = |name: &str, body: &[u8]| {
        let p = tmp(name);
        std::fs::write(&p, body).unwrap();
        p.display().to_string()
    };
    let out = tmp("svg-bad.png").display().to_string();
    let malformed = put(
        "malformed.svg",
        b"<svg xmlns='http://www.w3.org/2000/svg'>\n  <rect\n",
    );
    let e = fails(&["svg", &malformed, "-o", &out], 2);
    assert!(e.contains(&format!("{malformed}:3:1: ")), "{e}");
    let cases: Vec<(String, &str)> = vec![
        (put("png.svg", b"\x89PNG\r\n\x1a\n\0\0"), "not UTF-8"),
        (put("html.svg", b"<html/>"), "not <svg>"),
        (
            put(
                "zero.svg",
                br#"<svg xmlns="http://www.w3.org/2000/svg" width="0" height="9"/>"#,
            ),
            "zero or negative",
        ),
        (
            put(
                "huge.svg",
                br#"<svg xmlns="http://www.w3.org/2000/svg" width="1e9" height="1e9"/>"#,
            ),
            "at most 32768 a side",
        ),
        (tmp("absent.svg").display().to_string(), "cannot read"),
    ];
    for (file, says) in &cases {
        let e = fails(&["svg", file, "-o", &out], 2);
        assert!(e.contains(says), "{file}: {e}");
        assert!(e.contains(file.as_str()), "{file}: {e}");
    }
    let ok = put(
        "ok.svg",
        br#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"/>"#,
    );
    for bad in [
        &["--zoom", "0"][..],
        &["--zoom", "nan"],
        &["--width", "0"],
        &["--dpi", "-1"],
    ] {
        let mut args = vec!["svg", ok.as_str(), "-o", out.as_str()];
        args.extend_from_slice(bad);
        fails(&args, 2);
    }
    fails(&["svg", &ok, "-o", &out, "--width", "5", "--zoom", "2"], 2);
}

#[test]
fn svg_folder_renders_every_file_and_reports_the_bad_one() {
    let dir = tmp("svg-batch-in");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("sub")).unwrap();
    let good = br#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4"><rect width="4" height="4"/></svg>"#;
    std::fs::write(dir.join("a.svg"), good).unwrap();
    std::fs::write(dir.join("sub/b.svg"), good).unwrap();
    std::fs::write(dir.join("sub/bad.svg"), b"<svg").unwrap();
    std::fs::write(dir.join("notes.txt"), b"not a document").unwrap();
    let out = tmp("svg-batch-out");
    let _ = std::fs::remove_dir_all(&out);
    let o = bin()
        .arg("svg")
        .arg(&dir)
        .arg("-o")
        .arg(&out)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(err.contains("bad.svg:1:"), "{err}");
    assert!(err.contains("3 files, 2 rendered, 1 failed"), "{err}");
    for f in ["a.png", "sub/b.png"] {
        let img = casteljau::image::Pixmap::load_png(out.join(f)).unwrap();
        assert_eq!(img.pixel(1, 1), Some([0, 0, 0, 255]), "{f}");
    }
    assert!(!out.join("sub/bad.png").exists());
    assert!(!out.join("notes.png").exists());
}

#[test]
fn svg_reads_standard_input_and_writes_standard_output() {
    use std::io::Write;
    use std::process::Stdio;
    let mut child = bin()
        .args(["svg", "-", "-o", "-", "--width", "8"])
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // A document from standard input has no folder: its image reference is not read.
    child
        .stdin
        .take()
        .unwrap()
        .write_all(
            br#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="4" height="4">
            <rect width="4" height="4" fill="red"/><image width="4" height="4" xlink:href="Cargo.toml"/></svg>"#,
        )
        .unwrap();
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert!(
        err.contains("<stdin>: 'Cargo.toml' not read: the document has no folder"),
        "{err}"
    );
    let img = casteljau::image::Pixmap::decode_png(&out.stdout).unwrap();
    assert_eq!((img.width(), img.height()), (8, 8));
    assert_eq!(img.pixel(4, 4), Some([255, 0, 0, 255]));
}

/// `--hinting`, `--hint-target`, `--subpixel` and `--palette` on `text` and `glyph`: hinted
/// and LCD text render; a hinted glyph is the library's hinted glyph; an LCD glyph is an RGB
/// image of its three coverages; a colour glyph is written in colour; bad values are one-line
/// errors with status 2.
#[test]
fn hinting_subpixel_and_colour_options() {
    use casteljau::font::{Font, HintTarget, Hinting, Subpixel};
    use casteljau::image::Pixmap;
    let run = |args: &[&str]| {
        let out = bin().args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).to_string()
    };
    let png = tmp("options.png");
    let p = png.to_str().unwrap();
    run(&[
        "text",
        "Hinted",
        "--font-size",
        "12",
        "--hinting",
        "full",
        "--hint-target",
        "normal",
        "-o",
        p,
    ]);
    run(&[
        "text",
        "LCD",
        "--font-size",
        "14",
        "--subpixel",
        "bgr",
        "-o",
        p,
    ]);
    // The hinted glyph: the library's, pixel for pixel.
    run(&[
        "glyph",
        "H",
        "--font-size",
        "12",
        "--hinting",
        "auto",
        "-o",
        p,
    ]);
    let mut hinted = Font::default_font();
    hinted.set_hinting(Hinting::Auto, HintTarget::Light);
    let b = hinted
        .rasterize(hinted.glyph_id('H').unwrap(), 12.0)
        .unwrap();
    let img = Pixmap::load_png(&png).unwrap();
    assert_eq!((img.width(), img.height()), (b.width, b.height));
    let gray: Vec<u8> = img.data().chunks(4).map(|px| px[0]).collect();
    assert_eq!(gray, b.data);
    // The LCD glyph: its red, green and blue are the library's three coverages.
    run(&[
        "glyph",
        "l",
        "--font-size",
        "16",
        "--subpixel",
        "rgb",
        "-o",
        p,
    ]);
    let plain = Font::default_font();
    let lcd = plain
        .rasterize_lcd(plain.glyph_id('l').unwrap(), 16.0, 0.0, 0.0, Subpixel::Rgb)
        .unwrap();
    let img = Pixmap::load_png(&png).unwrap();
    let rgb: Vec<[u8; 3]> = img
        .data()
        .chunks(4)
        .map(|px| [px[0], px[1], px[2]])
        .collect();
    assert_eq!(rgb, lcd.data);
    // A colour glyph, in colour, with a palette past the last (the first is used).
    let emoji = "tests/fixtures/color-fonts/NotoColorEmojiCOLR.subset.ttf";
    let json = run(&[
        "glyph",
        "🐝",
        "-f",
        emoji,
        "--palette",
        "7",
        "--json",
        "-o",
        p,
    ]);
    assert!(json.contains("\"color\":true"), "{json}");
    let img = Pixmap::load_png(&png).unwrap();
    assert!(img
        .data()
        .chunks(4)
        .any(|px| px[3] == 255 && px[0].abs_diff(px[2]) > 60));
    run(&[
        "text",
        "Hi 🐝",
        "-f",
        &font("DejaVuSans.ttf"),
        "-f",
        emoji,
        "-o",
        p,
    ]);
    // Bad values.
    fails(&["text", "x", "--hinting", "strong", "-o", p], 2);
    fails(&["text", "x", "--subpixel", "rgbw", "-o", p], 2);
    fails(&["glyph", "x", "--palette", "-1", "-o", p], 2);
    fails(
        &["glyph", "x", "--subpixel", "rgb", "--outline", "-o", p],
        2,
    );
}

/// A font whose instructions loop and overflow the stack (`tools/malformed_fonts.py`), hinted:
/// the text renders, unhinted where the instructions failed, with one warning line.
#[test]
fn failing_instructions_are_one_warning_regression() {
    let f = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/malformed-fonts/hint-loop.ttf"
    );
    let png = tmp("hint-loop.png");
    let out = bin()
        .args([
            "text",
            "AB",
            "-f",
            f,
            "--hinting",
            "full",
            "--hint-target",
            "normal",
            "-o",
        ])
        .arg(&png)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.contains("hinting failed on 2 glyph(s)"), "{err}");
}

/// `--layout-json`: the layout the image was drawn from, in the image's pixels: the same glyphs
/// as the library's layout, moved by the padding, line by line.
#[test]
fn layout_json_is_the_drawn_layout() {
    use casteljau::text::{layout, TextOptions};
    let json = tmp("layout.json");
    let png = tmp("layout.png");
    let text = "Hello שלום\n(123)";
    let out = bin()
        .args([
            "text",
            text,
            "--font-size",
            "20",
            "--padding",
            "5",
            "--layout-json",
        ])
        .arg(&json)
        .arg("-o")
        .arg(&png)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let j = std::fs::read_to_string(&json).unwrap();
    let l = layout(
        &[casteljau::font::Font::default_font()],
        text,
        &TextOptions {
            size: 20.0,
            ..TextOptions::default()
        },
    )
    .unwrap();
    assert!(
        j.starts_with(r#"{"fonts":["embedded DejaVu Sans#0"],"#),
        "{j}"
    );
    assert_eq!(j.matches(r#""glyph":"#).count(), l.glyphs.len());
    assert_eq!(j.matches(r#""baseline":"#).count(), 2);
    for g in &l.glyphs {
        let entry = format!(
            r#""glyph":{},"cluster":{},"x":{},"#,
            g.glyph.0,
            g.cluster,
            ((g.x + 5.0) * 1e4).round() / 1e4
        );
        assert!(j.contains(&entry), "{entry} in {j}");
    }
    // The Hebrew word is right to left: its glyphs' level is 1.
    assert!(j.contains(r#""level":1"#));
}

fn fixture_dir(d: &str) -> String {
    format!("{}/tests/fixtures/{d}", env!("CARGO_MANIFEST_DIR"))
}

/// The fonts a `--layout-json` file names.
fn layout_fonts(json: &std::path::Path) -> Vec<String> {
    let j = std::fs::read_to_string(json).unwrap();
    let list = j
        .split_once(r#""fonts":["#)
        .unwrap()
        .1
        .split_once(']')
        .unwrap()
        .0;
    list.split(',')
        .map(|s| s.trim_matches('"').to_string())
        .collect()
}

/// `-f` takes a family, found in `--font-dir` folders (here with no system font, so the test is
/// hermetic), matched without regard to case, at the weight asked for.
#[test]
fn fonts_are_found_by_family_and_weight() {
    let dir = fixture_dir("svg-suite/fonts");
    let json = tmp("family.json");
    for (weight, file) in [
        ("normal", "NotoSans-Regular.ttf"),
        ("bold", "NotoSans-Bold.ttf"),
        ("650", "NotoSans-Bold.ttf"),
    ] {
        let o = bin()
            .args([
                "text",
                "Hi",
                "-f",
                "noto sans",
                "--weight",
                weight,
                "--no-system-fonts",
                "--font-dir",
                &dir,
            ])
            .arg("--layout-json")
            .arg(&json)
            .arg("-o")
            .arg(tmp("family.png"))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let fonts = layout_fonts(&json);
        assert_eq!(fonts.len(), 1);
        assert!(
            fonts[0].ends_with(&format!("{file}#0")),
            "{weight}: {fonts:?}"
        );
    }
    // A variable family is set to the weight: Inter at 700 is wider than at 400.
    let width = |weight: &str| {
        let o = bin()
            .args([
                "text",
                "Hamburgefonts",
                "-f",
                "Inter",
                "--weight",
                weight,
                "--no-system-fonts",
            ])
            .args([
                "--font-dir",
                &format!("{}/fonts", env!("CARGO_MANIFEST_DIR")),
            ])
            .arg("-o")
            .arg(tmp("inter.png"))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        casteljau::image::Pixmap::load_png(tmp("inter.png"))
            .unwrap()
            .width()
    };
    assert!(width("700") > width("400") + 10);
    fails(
        ["text", "x", "--weight", "heavyish", "-o", "x.png"].as_slice(),
        2,
    );
}

/// The CSS generic families: the first installed of the common families of each kind (here in
/// a folder, hermetically), and `sans-serif` the embedded font when none is.
#[test]
fn generic_families_are_common_families() {
    let dir = fixture_dir("svg-suite/fonts");
    let json = tmp("generic.json");
    for (family, dirs, file) in [
        ("serif", true, "NotoSerif-Regular.ttf#0"),
        ("Monospace", true, "NotoMono-Regular.ttf#0"),
        ("sans-serif", true, "NotoSans-Regular.ttf#0"),
        ("sans-serif", false, "embedded DejaVu Sans#0"),
    ] {
        let mut cmd = bin();
        cmd.args(["text", "Hi", "-f", family, "--no-system-fonts"]);
        if dirs {
            cmd.args(["--font-dir", &dir]);
        }
        let o = cmd
            .arg("--layout-json")
            .arg(&json)
            .arg("-o")
            .arg(tmp("generic.png"))
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let fonts = layout_fonts(&json);
        assert!(fonts[0].ends_with(file), "{family}: {fonts:?}");
    }
    let out = tmp("generic.png");
    fails(
        &[
            "text",
            "x",
            "-f",
            "serif",
            "--no-system-fonts",
            "-o",
            out.to_str().unwrap(),
        ],
        2,
    );
}

/// A family no font has is an error with exit status 2, and says where it looked.
#[test]
fn a_family_no_font_has_is_an_error() {
    let out = tmp("nofamily.png");
    let out = out.to_str().unwrap();
    let e = fails(
        &[
            "text",
            "x",
            "-f",
            "No Such Family",
            "--no-system-fonts",
            "-o",
            out,
        ],
        2,
    );
    assert!(
        e.contains("'No Such Family'") && e.contains("--font-dir"),
        "{e}"
    );
    let dir = fixture_dir("text-layout/fonts");
    let e = fails(
        &[
            "glyph",
            "-f",
            "Nope Sans",
            "--font-dir",
            &dir,
            "--no-system-fonts",
            "a",
            "-o",
            out,
        ],
        2,
    );
    assert!(e.contains("'Nope Sans'"), "{e}");
    // A folder that is not there.
    let e = fails(&["text", "x", "--font-dir", "no/such/dir", "-o", out], 2);
    assert!(e.contains("'no/such/dir': not a folder"), "{e}");
    // A name that looks like a file is read as one.
    let e = fails(&["text", "x", "-f", "missing.ttf", "-o", out], 2);
    assert!(e.contains("cannot read 'missing.ttf'"), "{e}");
}

/// Characters the fonts given lack come from `--font-dir` (and the system's, which this test
/// leaves out): the font that covers each script run, after the given ones; with
/// `--no-system-fonts` and no folder, nothing is looked up and they are `.notdef`, warned once.
#[test]
fn missing_characters_come_from_fonts_covering_their_run() {
    let dir = fixture_dir("text-layout/fonts");
    let json = tmp("fallback.json");
    let text = "Hello 中文 مرحبا";
    let o = bin()
        .args([
            "text",
            text,
            "--no-system-fonts",
            "--font-dir",
            &dir,
            "--layout-json",
        ])
        .arg(&json)
        .arg("-o")
        .arg(tmp("fallback.png"))
        .output()
        .unwrap();
    assert!(o.status.success());
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let fonts = layout_fonts(&json);
    // DejaVu Sans has the Arabic; only the Han comes from the folder, from M+ 1p.
    assert_eq!(fonts.len(), 2, "{fonts:?}");
    assert_eq!(fonts[0], "embedded DejaVu Sans#0");
    assert!(fonts[1].ends_with("MPLUS1p-Regular.ttf#0"), "{fonts:?}");
    let o = bin()
        .args(["text", text, "--no-system-fonts", "-o"])
        .arg(tmp("fallback.png"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 2, "{err}");
    assert!(err.contains("U+4E2D") && err.contains("U+6587"), "{err}");
}

/// Nested embeddings past UAX #9's 125 levels render, with one warning saying how many were
/// ignored.
#[test]
fn deep_embeddings_are_warned_about() {
    let text = format!("{}abc{}", "\u{202B}".repeat(1000), "\u{202C}".repeat(1000));
    let o = bin()
        .args(["text", &text, "--no-system-fonts", "-o"])
        .arg(tmp("deep.png"))
        .output()
        .unwrap();
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.trim(), "casteljau: warning: 937 bidi embedding(s) nested deeper than 125 levels were ignored (UAX #9)");
}

#[test]
fn svg_writes_the_same_bytes_at_any_number_of_threads() {
    let tiger = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/benches/data/Ghostscript_Tiger.svg"
    );
    let png = |threads: &str| {
        let out = tmp(&format!("tiger-{threads}.png"));
        let o = out.to_str().unwrap();
        let args = [
            "svg",
            tiger,
            "-o",
            o,
            "--width",
            "1024",
            "--threads",
            threads,
        ];
        let status = bin().args(args).status().unwrap();
        assert!(status.success(), "{threads} threads");
        std::fs::read(out).unwrap()
    };
    let one = png("1");
    assert!(png("2") == one && png("5") == one);
    let e = fails(&["svg", tiger, "-o", "x.png", "--threads", "0"], 2);
    assert!(e.contains("--threads"), "{e}");
}
