//! The two UAX #14 line breakers the guide names, on casteljau's inputs: unicode-linebreak
//! (which `text::line_breaks` and the layout use) and icu_segmenter (ICU4X, with its compiled
//! data, in its `auto` mode: dictionaries for Chinese and Japanese, LSTM models for Thai, Lao,
//! Khmer and Myanmar). Conformance to the Unicode line-breaking test and agreement with ICU 72's
//! opportunities (`tests/fixtures/text-layout`), then the time each takes to find every break
//! opportunity of a paragraph, side by side in the same run.

mod common;
use common::*;
use criterion::Criterion;
use icu_segmenter::options::LineBreakOptions;
use icu_segmenter::LineSegmenter;

fn fixture(name: &str) -> String {
    std::fs::read_to_string(format!(
        "{}/../tests/fixtures/text-layout/{name}",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

fn unicode_linebreak_breaks(text: &str) -> Vec<usize> {
    unicode_linebreak::linebreaks(text)
        .map(|(i, _)| i)
        .collect()
}

fn icu4x_breaks(seg: &icu_segmenter::LineSegmenterBorrowed<'static>, text: &str) -> Vec<usize> {
    // ICU4X reports the start of the text too.
    seg.segment_str(text).filter(|&i| i > 0).collect()
}

/// LineBreakTest.txt: (text, expected opportunities) per line.
fn line_break_test() -> Vec<(String, Vec<usize>)> {
    fixture("LineBreakTest.txt")
        .lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|line| {
            let line = line.split('#').next().unwrap();
            let (mut text, mut expected) = (String::new(), Vec::new());
            for t in line.split_whitespace() {
                match t {
                    "×" => {}
                    "÷" => {
                        if !text.is_empty() {
                            expected.push(text.len());
                        }
                    }
                    hex => {
                        text.push(char::from_u32(u32::from_str_radix(hex, 16).unwrap()).unwrap())
                    }
                }
            }
            (text, expected)
        })
        .collect()
}

/// icu.txt: (name, text, ICU 72's opportunities) per paragraph.
fn icu72() -> Vec<(String, String, Vec<usize>)> {
    fixture("icu.txt")
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let bytes: Vec<u8> = (0..f[1].len() / 2)
                .map(|i| u8::from_str_radix(&f[1][2 * i..2 * i + 2], 16).unwrap())
                .collect();
            let breaks = f[2].split(',').map(|b| b.parse().unwrap()).collect();
            (f[0].to_string(), String::from_utf8(bytes).unwrap(), breaks)
        })
        .collect()
}

/// The paragraphs timed: 1,000 Latin words (as the shaping bench), and Chinese, Thai and mixed
/// text of about the same length.
fn paragraphs() -> Vec<(&'static str, String)> {
    let latin = paragraph();
    let repeat = |s: &str, n: usize| s.repeat(n);
    vec![
        ("latin", latin),
        (
            "chinese",
            repeat("这是一个很长的中文句子，用来测试换行是否正确。", 150),
        ),
        ("thai", repeat("ภาษาไทยไม่มีช่องว่างระหว่างคำ ", 150)),
        (
            "mixed",
            repeat(
                "Hello مرحبا بالعالم — שלום עולם (2024). 中文和日本語の文章。 ",
                60,
            ),
        ),
    ]
}

fn bench(c: &mut Criterion) {
    let icu = LineSegmenter::new_auto(LineBreakOptions::default());
    for (name, text) in paragraphs() {
        let mut g = c.benchmark_group(format!("line_breaking/{name}"));
        g.bench_function("unicode-linebreak", |b| {
            b.iter(|| std::hint::black_box(unicode_linebreak_breaks(&text)).len())
        });
        g.bench_function("icu_segmenter", |b| {
            b.iter(|| std::hint::black_box(icu4x_breaks(&icu, &text)).len())
        });
        g.finish();
    }
}

fn summary() {
    let icu = LineSegmenter::new_auto(LineBreakOptions::default());
    let dict = LineSegmenter::new_dictionary(LineBreakOptions::default());
    let tests = line_break_test();
    let pass = |f: &dyn Fn(&str) -> Vec<usize>| tests.iter().filter(|(t, e)| &f(t) == e).count();
    let ul = pass(&|t| unicode_linebreak_breaks(t));
    let ix = pass(&|t| icu4x_breaks(&icu, t));
    let id = pass(&|t| icu4x_breaks(&dict, t));
    let pc = |n: usize| 100.0 * n as f64 / tests.len() as f64;
    println!("\nline breaking summary");
    println!(
        "LineBreakTest.txt ({} cases): unicode-linebreak {ul} ({:.2} %), icu_segmenter auto {ix} ({:.2} %), dictionary {id} ({:.2} %)",
        tests.len(),
        pc(ul),
        pc(ix),
        pc(id)
    );
    println!("ICU 72.1's opportunities (icu.txt): paragraph | unicode-linebreak | icu_segmenter auto | dictionary");
    for (name, text, want) in icu72() {
        let a = unicode_linebreak_breaks(&text) == want;
        let b = icu4x_breaks(&icu, &text) == want;
        let c = icu4x_breaks(&dict, &text) == want;
        println!("  {name:<20} | {a:<5} | {b:<5} | {c}");
    }
    println!(
        "time per paragraph: unicode-linebreak, icu_segmenter auto, dictionary; each icu_segmenter ÷ unicode-linebreak (>1: unicode-linebreak is faster)"
    );
    for (name, text) in paragraphs() {
        let t = times_side_by_side(
            &mut [
                &mut || {
                    std::hint::black_box(unicode_linebreak_breaks(&text));
                },
                &mut || {
                    std::hint::black_box(icu4x_breaks(&icu, &text));
                },
                &mut || {
                    std::hint::black_box(icu4x_breaks(&dict, &text));
                },
            ],
            5,
            15,
        );
        let r = |k: usize| t[k].as_secs_f64() / t[0].as_secs_f64();
        println!(
            "  {name:<8} {:>6} chars | {:>9} {:>9} {:>9} | {:>7.2} {:>7.2}",
            text.chars().count(),
            fmt(t[0]),
            fmt(t[1]),
            fmt(t[2]),
            r(1),
            r(2)
        );
    }
}

fn bench_all() {
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c);
}

fn main() {
    run(bench_all, summary);
}
