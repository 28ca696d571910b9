//! Robustness: mutated SVG documents through the library, to find what panics or takes too
//! long. Mutant `N` takes one of the suite's files (`tests/fixtures/svg-suite`), then either
//! changes one to eight random bytes, or sets one to four attribute values to extreme ones
//! (huge, tiny, negative, NaN, empty, self references), or repeats an element, and renders
//! the result 300 px wide, as the suite does.
//!
//!     cargo run --release --manifest-path dev/Cargo.toml --bin svg_fuzz -- FIRST COUNT
//!
//! A panic is reported as `PANIC mutant N (FILE): MESSAGE`, a render over `SLOW_SECONDS` (2)
//! as `SLOW mutant N (FILE): T s`; `DUMP=DIR` writes those mutants there. `svg_fuzz file
//! PATH` renders one file (a written mutant) and exits with status 3 if it panicked.

use casteljau::svg::{self, Fit, FontSources, Fonts, Options};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

const SUITE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/fixtures/svg-suite");

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const VALUES: &[&str] = &[
    "1e38",
    "-1e38",
    "3e38",
    "1e-38",
    "0",
    "-1",
    "-0.0001",
    "NaN",
    "inf",
    "",
    "100000",
    "999999999",
    "1e9 1e9",
    "0 0 0 0",
    "url(#svg1)",
    "url(#patt1)",
    "url(#clip1)",
    "url(#mask1)",
    "url(#lg1)",
    "url(#rg1)",
    "url(#marker1)",
    "#svg1",
    "#rect1",
    "none",
    "50%",
    "1000%",
    "rotate(90) scale(1e6)",
    "matrix(0 0 0 0 0 0)",
    "scale(1e-30)",
    "M 0 0 L 1e38 1e38 Z",
    "M 0 0 C 1e30 -1e30 -1e30 1e30 5 5",
    "0.0001 0.0001",
    "1 0 1 0 1 0 1 0 1 0 1 0 1",
];

fn mutate(src: &[u8], rng: &mut Rng) -> Vec<u8> {
    let mut d = src.to_vec();
    match rng.below(3) {
        0 => {
            for _ in 0..1 + rng.below(8) {
                let i = rng.below(d.len());
                d[i] = rng.next() as u8;
            }
        }
        1 => {
            for _ in 0..1 + rng.below(4) {
                let quotes: Vec<usize> = d
                    .windows(2)
                    .enumerate()
                    .filter(|(_, w)| w == b"=\"")
                    .map(|(i, _)| i + 2)
                    .collect();
                if quotes.is_empty() {
                    break;
                }
                let start = quotes[rng.below(quotes.len())];
                let Some(len) = d[start..].iter().position(|&c| c == b'"') else {
                    break;
                };
                let v = VALUES[rng.below(VALUES.len())].as_bytes();
                d.splice(start..start + len, v.iter().copied());
            }
        }
        _ => {
            let opens: Vec<usize> = d
                .iter()
                .enumerate()
                .filter(|(i, &c)| {
                    c == b'<' && d.get(i + 1).is_some_and(|c| c.is_ascii_alphabetic())
                })
                .map(|(i, _)| i)
                .collect();
            if let Some(&s) = opens.get(rng.below(opens.len())) {
                if let Some(e) = d[s..].iter().position(|&c| c == b'>') {
                    let el = d[s..=s + e].to_vec();
                    for _ in 0..1 + rng.below(50) {
                        d.splice(s..s, el.iter().copied());
                    }
                }
            }
        }
    }
    d
}

fn options(dir: &Path, fonts: &Fonts) -> Options {
    Options {
        resources_dir: Some(dir.to_path_buf()),
        allow_external_files: true,
        fonts: fonts.clone(),
        fit: Fit::Width(300),
        ..Options::default()
    }
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    std::panic::set_hook(Box::new(|_| {}));
    let fonts = Fonts::new(FontSources {
        dirs: vec![PathBuf::from(SUITE).join("fonts")],
        sans_serif: Some("Noto Sans".into()),
        ..FontSources::default()
    });
    if a[1] == "file" {
        let p = PathBuf::from(&a[2]);
        let data = std::fs::read(&p).unwrap();
        let dir = p.parent().unwrap().to_path_buf();
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            svg::render_data(&data, &options(&dir, &fonts)).map(|_| ())
        }));
        match r {
            Ok(r) => println!("{r:?}"),
            Err(_) => std::process::exit(3),
        }
        return;
    }
    let (first, count): (u64, u64) = (a[1].parse().unwrap(), a[2].parse().unwrap());
    let slow = Duration::from_secs_f64(
        std::env::var("SLOW_SECONDS")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(2.0),
    );
    let dump = std::env::var_os("DUMP").map(PathBuf::from);
    let all = svg::find_documents(&Path::new(SUITE).join("tests")).unwrap();
    // A watchdog: a render past `HANG_SECONDS` (20) is reported, its mutant written, and the
    // run ends with status 4.
    let current = std::sync::Arc::new(std::sync::Mutex::new((first, Instant::now(), Vec::new())));
    let hang = Duration::from_secs_f64(
        std::env::var("HANG_SECONDS")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(20.0),
    );
    {
        let current = current.clone();
        let dump = dump.clone();
        std::thread::spawn(move || loop {
            std::thread::sleep(Duration::from_millis(500));
            let c = current.lock().unwrap();
            if c.1.elapsed() > hang {
                println!("HANG mutant {} past {:.0} s", c.0, hang.as_secs_f64());
                if let Some(d) = &dump {
                    std::fs::create_dir_all(d).unwrap();
                    std::fs::write(d.join(format!("hang-{}.svg", c.0)), &c.2).unwrap();
                }
                std::process::exit(4);
            }
        });
    }
    let (mut panics, mut slows, mut errors) = (0, 0, 0);
    let start = Instant::now();
    for n in first..first + count {
        let mut rng = Rng(0x9E37_79B9_7F4A_7C15 ^ (n.wrapping_mul(0x2545_F491_4F6C_DD1D) | 1));
        let file = &all[rng.below(all.len())];
        let src = std::fs::read(file).unwrap();
        let data = mutate(&src, &mut rng);
        let opts = options(file.parent().unwrap(), &fonts);
        *current.lock().unwrap() = (n, Instant::now(), data.clone());
        let t = Instant::now();
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            svg::render_data(&data, &opts).map(|_| ())
        }));
        let el = t.elapsed();
        let name = file.strip_prefix(SUITE).unwrap().display().to_string();
        let keep = |tag: &str| {
            if let Some(d) = &dump {
                std::fs::create_dir_all(d).unwrap();
                std::fs::write(d.join(format!("{tag}-{n}.svg")), &data).unwrap();
            }
        };
        match r {
            Err(e) => {
                panics += 1;
                let m = e
                    .downcast_ref::<String>()
                    .cloned()
                    .or_else(|| e.downcast_ref::<&str>().map(|s| s.to_string()))
                    .unwrap_or_default();
                println!("PANIC mutant {n} ({name}): {m}");
                keep("panic");
            }
            Ok(r) => errors += r.is_err() as usize,
        }
        if el > slow {
            slows += 1;
            println!("SLOW mutant {n} ({name}): {:.2} s", el.as_secs_f64());
            keep("slow");
        }
    }
    println!(
        "mutants {first}..{}: {panics} panics, {slows} slow, {errors} refused, in {:.1} s",
        first + count,
        start.elapsed().as_secs_f64()
    );
}
