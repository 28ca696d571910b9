//! Random SVG path data for the robustness drivers (`random_paths`, `random_strokes`): every
//! command, absolute and relative, with ordinary, huge and tiny numbers.

/// One random number as SVG path data writes it.
pub fn number(r: &mut impl FnMut() -> u64) -> String {
    match r() % 12 {
        0 => format!("{}", (r() % 2000) as f64 / 7.0 - 100.0),
        1 => "1e30".into(),
        2 => "-1e300".into(),
        3 => "1e-300".into(),
        4 => "0".into(),
        5 => format!("{}", (r() % 100_000) as f64 * 13.1),
        6 => "3.4e38".into(),
        7 => format!("{}", r() % 300),
        8 => format!("{}.{}", r() % 300, r() % 1000),
        9 => format!("{}", (r() % 300) as f64 + 0.5),
        10 => format!("-{}", r() % 50),
        _ => format!("{}", (r() % 256) as f64 * 0.999_999),
    }
}

/// `M 10 10` and then 1 to `most` random commands with their numbers.
pub fn commands(rnd: &mut impl FnMut() -> u64, most: u64) -> String {
    let cmds = "MLHVCSQTAZmlhvcsqtaz";
    let args = [2, 2, 1, 1, 6, 4, 4, 2, 7, 0, 2, 2, 1, 1, 6, 4, 4, 2, 7, 0];
    let mut d = String::from("M 10 10");
    for _ in 0..1 + rnd() % most {
        let k = (rnd() % cmds.len() as u64) as usize;
        let c = cmds.as_bytes()[k] as char;
        d.push(' ');
        d.push(c);
        for j in 0..args[k] {
            d.push(' ');
            if c.eq_ignore_ascii_case(&'a') && (j == 3 || j == 4) {
                // The arc's flags.
                d.push(if rnd() & 1 == 0 { '0' } else { '1' });
            } else {
                d.push_str(&number(rnd));
            }
        }
    }
    d
}
