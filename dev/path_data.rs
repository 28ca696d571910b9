//! What the robustness drivers (`random_paths`, `random_strokes`) share: random SVG path data
//! (every command, absolute and relative, with ordinary, huge and tiny numbers) and the loop
//! that runs the cases and reports what panics or is slow.

/// One random number as SVG path data writes it.
pub fn number(r: &mut dyn FnMut() -> u64) -> String {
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
pub fn commands(rnd: &mut dyn FnMut() -> u64, most: u64) -> String {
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

/// Run cases `FIRST .. FIRST + COUNT` (the command line's two arguments): `case(n, rnd)` draws
/// case `n` from its own xorshift generator and gives its description and a run of it.
/// Printed: `PANIC case N at FILE:LINE`, `ESCAPED case N: ...` when a panic got out of the
/// library, `SLOW case N` past `slow` seconds; `V=1` prints every case before it runs.
pub fn run_cases<F: FnOnce() + std::panic::UnwindSafe>(
    slow: f64,
    mut case: impl FnMut(u64, &mut dyn FnMut() -> u64) -> (String, F),
) {
    use std::sync::atomic::{AtomicU64, Ordering};
    let a: Vec<String> = std::env::args().collect();
    let first: u64 = a[1].parse().expect("FIRST");
    let count: u64 = a[2].parse().expect("COUNT");
    static CASE: AtomicU64 = AtomicU64::new(0);
    std::panic::set_hook(Box::new(|info| {
        let at = info.location().map(|l| l.to_string()).unwrap_or_default();
        println!("PANIC case {} at {at}", CASE.load(Ordering::Relaxed));
    }));
    let verbose = std::env::var_os("V").is_some();
    for n in first..first + count {
        CASE.store(n, Ordering::Relaxed);
        // xorshift64 from the case's number.
        let mut x = n.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
        let mut rnd = move || {
            x ^= x << 13;
            x ^= x >> 7;
            x ^= x << 17;
            x
        };
        let (description, run) = case(n, &mut rnd);
        if verbose {
            println!("case {n}: {description}");
        }
        let start = std::time::Instant::now();
        if std::panic::catch_unwind(run).is_err() {
            println!("ESCAPED case {n}: {description}");
        }
        let took = start.elapsed();
        if took.as_secs_f64() > slow {
            println!("SLOW case {n} ({took:?}): {description}");
        }
    }
    println!("done");
}
