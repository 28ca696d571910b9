use super::*;
use crate::geom::Point;

#[test]
fn relative_and_implicit_commands() {
    let p = Path::from_svg("m10 10 l10 0 0 10 h-10 z").unwrap();
    let els = p.elements();
    assert_eq!(els[0], PathEl::MoveTo(Point::new(10.0, 10.0)));
    assert_eq!(els[2], PathEl::LineTo(Point::new(20.0, 20.0)));
    assert_eq!(els[3], PathEl::LineTo(Point::new(10.0, 20.0)));
}

#[test]
fn arcs_become_cubics() {
    let p = Path::from_svg("M0 0 A10 10 0 0 1 20 0").unwrap();
    assert!(p
        .elements()
        .iter()
        .any(|e| matches!(e, PathEl::CubicTo(..))));
    let b = p.bounds().unwrap();
    assert!((b.y0 + 10.0).abs() < 0.2, "{b:?}");
}

/// svgtypes' own simplification into elements, as `parse` was before it did its own.
fn by_svgtypes(d: &str) -> Path {
    use svgtypes::SimplePathSegment as S;
    let mut b = PathBuilder::new();
    for seg in svgtypes::SimplifyingPathParser::from(d) {
        match seg.unwrap() {
            S::MoveTo { x, y } => b.move_to(x, y),
            S::LineTo { x, y } => b.line_to(x, y),
            S::Quadratic { x1, y1, x, y } => b.quad_to(x1, y1, x, y),
            S::CurveTo {
                x1,
                y1,
                x2,
                y2,
                x,
                y,
            } => b.cubic_to(x1, y1, x2, y2, x, y),
            S::ClosePath => b.close(),
        };
    }
    b.finish().unwrap()
}

/// Random path data of every command but arcs, absolute and relative, with implicit
/// repeats, closes in a row and drawing on after closes.
fn random_path_data(seed: u64) -> String {
    let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut rnd = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        x
    };
    let cmds = "MLHVCSQTZmlhvcsqtz";
    let args = [2, 2, 1, 1, 6, 4, 4, 2, 0, 2, 2, 1, 1, 6, 4, 4, 2, 0];
    let mut d = String::from("M 3 4");
    for _ in 0..1 + rnd() % 30 {
        let k = (rnd() % cmds.len() as u64) as usize;
        d.push(' ');
        d.push(cmds.as_bytes()[k] as char);
        // Sometimes the arguments twice: an implicit repeat.
        for _ in 0..1 + usize::from(rnd() % 4 == 0 && args[k] > 0) {
            for _ in 0..args[k] {
                d.push_str(&format!(" {}", (rnd() % 4001) as f64 / 8.0 - 250.0));
            }
        }
    }
    d
}

#[test]
fn every_command_but_arcs_gives_what_svgtypes_simplifying_parser_gives() {
    for seed in 0..3000 {
        let d = random_path_data(seed);
        assert_eq!(Path::from_svg(&d).unwrap(), by_svgtypes(&d), "{d}");
    }
}

#[test]
fn arcs_lie_on_their_ellipse() {
    // Rotated ellipses, both flags, radii scaled up (the last: too small for its ends):
    // from, radii, rotation, flags, to.
    for (from, (rx, ry), rot, (large_arc, sweep), to) in [
        (
            (10.0, 20.0),
            (30.0, 12.0),
            25.0,
            (false, true),
            (50.0, -7.0),
        ),
        (
            (10.0, 20.0),
            (30.0, 12.0),
            25.0,
            (true, false),
            (50.0, -7.0),
        ),
        (
            (-5.0, 3.0),
            (400.0, 90.0),
            -60.0,
            (true, true),
            (295.0, 103.0),
        ),
        ((0.0, 0.0), (1.0, 1.0), 0.0, (false, true), (1000.0, 0.0)),
    ] {
        let flag = |f: bool| u8::from(f);
        let d = format!(
            "M{} {} A{rx} {ry} {rot} {} {} {} {}",
            from.0,
            from.1,
            flag(large_arc),
            flag(sweep),
            to.0,
            to.1
        );
        let p = Path::from_svg(&d).unwrap();
        let (from, to) = (Point::new(from.0, from.1), Point::new(to.0, to.1));
        let end = match p.elements().last() {
            Some(PathEl::CubicTo(_, _, e)) => *e,
            e => panic!("{d}: {e:?}"),
        };
        assert_eq!(end, to, "{d}: ends where the data says");
        // The arc's centre and radii from its own parametrization.
        let a = kurbo::Arc::from_svg_arc(&kurbo::SvgArc {
            from: kurbo::Point::new(from.x, from.y),
            to: kurbo::Point::new(to.x, to.y),
            radii: kurbo::Vec2::new(rx, ry),
            x_rotation: f64::to_radians(rot),
            large_arc,
            sweep,
        })
        .unwrap();
        let (sin, cos) = a.x_rotation.sin_cos();
        // Implicit equation of the ellipse at a point: 1 on it.
        let on = |q: Point| {
            let (dx, dy) = (q.x - a.center.x, q.y - a.center.y);
            let (u, v) = (dx * cos + dy * sin, -dx * sin + dy * cos);
            ((u / a.radii.x).powi(2) + (v / a.radii.y).powi(2)).sqrt()
        };
        let mut cur = from;
        let mut worst = 0.0f64;
        for e in &p.elements()[1..] {
            let PathEl::CubicTo(c1, c2, e) = *e else {
                panic!("{d}: {e:?}")
            };
            let c = crate::curve::CubicBez::new(cur, c1, c2, e);
            for k in 0..=32 {
                worst = worst.max((on(c.eval(k as f64 / 32.0)) - 1.0).abs());
            }
            cur = e;
        }
        // Relative to the radii: 10⁻¹⁰ asked, a little more for the radial measure.
        assert!(worst < 1e-9, "{d}: {worst:e}");
        assert!(p.elements().len() <= 49, "{d}: {}", p.elements().len());
    }
}

#[test]
fn a_relative_arc_is_the_absolute_one() {
    assert_eq!(
        Path::from_svg("M-5 3 a 400 90 -60 1 1 300 100").unwrap(),
        Path::from_svg("M-5 3 A 400 90 -60 1 1 295 103").unwrap()
    );
}

#[test]
fn closes_in_a_row_and_huge_radii_regression() {
    // svgtypes recursed once per repeated close: 10⁵ of them overflowed the stack (an
    // abort); and buffered an arc's cubics, taking each from the front (past 10 s for a
    // radius of 3.4 · 10³⁸, which kurbo cut into millions of cubics at 0.1 units).
    let many = format!("M 0 0 L 5 5 L 0 5 {}", "Z ".repeat(1_000_000));
    assert_eq!(Path::from_svg(&many).unwrap().elements().len(), 4);
    let huge = Path::from_svg("M 0 0 a 3.4e38 1 0 0 0 0 1").unwrap();
    assert!(huge.elements().len() <= 49, "{}", huge.elements().len());
    assert!(
        matches!(huge.elements().last(), Some(PathEl::CubicTo(_, _, e)) if *e == Point::new(0.0, 1.0)),
        "{:?}",
        huge.elements().last()
    );
}

#[test]
fn arcs_between_points_a_subnormal_apart_are_omitted_regression() {
    // kurbo asserts (where debug assertions are on) that the half chord does not vanish
    // against the radii: these ends differ by 10⁻³⁰⁰, and so its square underflows.
    for d in [
        "M 0 1e-300 A 5 3 0 1 1 0 0",
        "M 3 4 a 97 133 -11 0 1 1e-300 1e-300",
    ] {
        let p = Path::from_svg(d).unwrap();
        assert!(
            matches!(p.elements()[1], PathEl::LineTo(_)),
            "{d}: {:?}",
            p.elements()
        );
    }
}

#[test]
fn round_trips() {
    let p = Path::from_svg("M1.5 2 Q3 4 5 6 C7 8 9 10 11.25 -12 Z").unwrap();
    assert_eq!(Path::from_svg(&p.to_svg()).unwrap(), p);
}

#[test]
fn errors_name_the_byte_position() {
    let e = Path::from_svg("M 10 10 L 20 x").unwrap_err();
    let PathError::Svg(e) = e else {
        panic!("{e:?}")
    };
    assert_eq!(e.position, 13, "{e}");
    let e = Path::from_svg("M 10 10 L 20").unwrap_err();
    assert!(matches!(e, PathError::Svg(_)), "{e:?}");
    // Non-ASCII before the error: the position is in bytes, not characters.
    let e = Path::from_svg("M 1 1 L 2 é").unwrap_err();
    let PathError::Svg(e) = e else { panic!() };
    assert_eq!(e.position, 10, "{e}");
}
