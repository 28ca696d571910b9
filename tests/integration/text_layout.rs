//! Text layout against ICU 72.1 (Unicode 15.0), an independent implementation: its line-break
//! opportunities and its bidi visual runs for mixed paragraphs, committed in
//! `tests/fixtures/text-layout/icu.txt` by `tools/icu_layout_oracle.py`.

use casteljau::font::Font;
use casteljau::image::compare::{suite_score, SuiteRule};
use casteljau::image::{BlendSpace, Color, Pixmap};
use casteljau::text::{
    draw, layout, line_breaks, render, Align, FontDatabase, FontRequest, GlyphCache, PlacedGlyph,
    RenderStyle, TextOptions,
};
use std::path::Path;

struct Paragraph {
    name: String,
    text: String,
    breaks: Vec<usize>,
    base_level: u8,
    /// Visual runs: logical byte range and whether right to left.
    runs: Vec<(usize, usize, bool)>,
}

fn icu() -> Vec<Paragraph> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/text-layout/icu.txt");
    std::fs::read_to_string(p)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
        .map(|l| {
            let f: Vec<&str> = l.split('\t').collect();
            let bytes: Vec<u8> = (0..f[1].len() / 2)
                .map(|i| u8::from_str_radix(&f[1][2 * i..2 * i + 2], 16).unwrap())
                .collect();
            let runs = f[4]
                .split(' ')
                .map(|r| {
                    let (range, dir) = r.split_once(':').unwrap();
                    let (a, b) = range.split_once('-').unwrap();
                    (a.parse().unwrap(), b.parse().unwrap(), dir == "R")
                })
                .collect();
            Paragraph {
                name: f[0].into(),
                text: String::from_utf8(bytes).unwrap(),
                breaks: f[2].split(',').map(|b| b.parse().unwrap()).collect(),
                base_level: f[3].parse().unwrap(),
                runs,
            }
        })
        .collect()
}

/// The break opportunities are ICU's, for every paragraph but Thai: ICU breaks Thai words by
/// dictionary, unicode-linebreak (no dictionary) only at the end of the run.
#[test]
fn line_break_opportunities_are_icus() {
    for p in icu() {
        let ours = line_breaks(&p.text);
        if p.name == "thai" {
            assert_eq!(ours, [p.text.len()], "thai");
            assert!(p.breaks.len() > 3, "ICU breaks Thai by dictionary");
            continue;
        }
        assert_eq!(ours, p.breaks, "{}: {:?}", p.name, p.text);
    }
}

/// Wrapped at a width in pixels, every line starts at one of ICU's opportunities, and is as
/// full as the opportunities allow: the next segment (to the next opportunity, its trailing
/// spaces left out) would not have fitted.
#[test]
fn wrapped_lines_break_at_icus_opportunities_greedily() {
    let fonts = [Font::default_font()];
    let (mut checked, mut pieces) = (0, 0);
    for width in [60.0, 120.0, 250.0] {
        for p in icu().iter().filter(|p| p.name != "thai") {
            let opts = TextOptions {
                size: 16.0,
                wrap_width: Some(width),
                ..TextOptions::default()
            };
            let l = layout(&fonts, &p.text, &opts).unwrap();
            // Every glyph of the paragraph once, wrapped or not.
            let one_line = layout(
                &fonts,
                &p.text,
                &TextOptions {
                    wrap_width: None,
                    ..opts.clone()
                },
            )
            .unwrap();
            let clusters = |l: &casteljau::text::Layout| {
                let mut c: Vec<usize> = l.glyphs.iter().map(|g| g.cluster).collect();
                c.sort();
                c
            };
            assert_eq!(
                clusters(&l),
                clusters(&one_line),
                "{} at {width} px",
                p.name
            );
            // Glyph advances by cluster, and each line's first and last clusters.
            let mut lines: Vec<Vec<(usize, f64)>> = Vec::new();
            let mut last_y = f64::NAN;
            for g in &l.glyphs {
                if g.y != last_y {
                    lines.push(Vec::new());
                    last_y = g.y;
                }
                lines.last_mut().unwrap().push((g.cluster, g.advance));
            }
            let advance = |range: std::ops::Range<usize>| -> f64 {
                l.glyphs
                    .iter()
                    .filter(|g| range.contains(&g.cluster))
                    .map(|g| g.advance)
                    .sum()
            };
            let ink = |a: usize, b: usize| -> f64 {
                let end = a + p.text[a..b].trim_end().len();
                advance(a..end)
            };
            let starts: Vec<usize> = lines
                .iter()
                .map(|line| line.iter().map(|g| g.0).min().unwrap())
                .collect();
            for (k, &s) in starts.iter().enumerate().skip(1) {
                let label = format!("{} at {width} px, line {k}", p.name);
                // A line that is a piece of a word wider than the line starts between grapheme
                // clusters, not at an opportunity.
                let prev = starts[k - 1];
                let word_too_wide = p
                    .breaks
                    .iter()
                    .find(|&&b| b > prev)
                    .is_some_and(|&b| ink(prev, b) > width);
                if word_too_wide {
                    pieces += 1;
                    continue;
                }
                checked += 1;
                assert!(p.breaks.contains(&s), "{label}: starts at byte {s}");
                // Greedy: the next segment would not have fitted on the line before.
                let next = p.breaks.iter().copied().find(|&b| b > s).unwrap();
                assert!(
                    ink(prev, next) > width - 1e-9,
                    "{label}: the segment to {next} fitted"
                );
            }
        }
    }
    println!("{checked} line starts at opportunities checked, {pieces} inside words too wide");
    assert!(checked > 40 && pieces > 0, "{checked} {pieces}");
}

/// On one line, the glyphs left to right visit ICU's visual runs in ICU's order, each run's
/// clusters increasing left to right in a left-to-right run and decreasing in a right-to-left
/// one; and a right-to-left paragraph is aligned right by default (its start).
#[test]
fn visual_order_is_icus() {
    let fonts = [Font::default_font()];
    for p in icu().iter().filter(|p| p.name != "thai") {
        let opts = TextOptions {
            size: 16.0,
            ..TextOptions::default()
        };
        let l = layout(&fonts, &p.text, &opts).unwrap();
        let mut last: Option<(usize, usize)> = None;
        for g in &l.glyphs {
            let run = p
                .runs
                .iter()
                .position(|&(a, b, _)| (a..b).contains(&g.cluster))
                .unwrap_or_else(|| panic!("{}: cluster {} in no run", p.name, g.cluster));
            let rtl = p.runs[run].2;
            assert_eq!(
                g.level % 2 == 1,
                rtl,
                "{}: cluster {} level {}",
                p.name,
                g.cluster,
                g.level
            );
            if let Some((r, c)) = last {
                assert!(run >= r, "{}: run {run} after run {r}", p.name);
                if run == r {
                    let ordered = if rtl { g.cluster <= c } else { g.cluster >= c };
                    assert!(
                        ordered,
                        "{}: cluster {} after {c} in run {run}",
                        p.name, g.cluster
                    );
                }
            }
            last = Some((run, g.cluster));
        }
        if p.base_level == 1 {
            let right = l.glyphs.iter().map(|g| g.x + g.advance).fold(0.0, f64::max);
            assert!(
                (right - l.width).abs() < 1e-6,
                "{}: right edge {right} of {}",
                p.name,
                l.width
            );
        }
    }
}

/// The Unicode line-breaking test (LineBreakTest.txt, Unicode 15.0, 7,654 cases): how many
/// `line_breaks` gives exactly, stated in `docs/text.md`. The cases missed are the test's
/// regular-expression form of LB25 (a break after a closing bracket or a comma before `%`, `$`
/// or a digit, outside a number) and LB30's exclusion of East Asian wide brackets (U+2329).
#[test]
fn the_unicode_line_breaking_test() {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/text-layout/LineBreakTest.txt");
    let (mut pass, mut total) = (0, 0);
    for line in std::fs::read_to_string(p)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#'))
    {
        // "× 0023 × 0020 ÷ 0023 ÷": a break opportunity after each ÷.
        let mut text = String::new();
        let mut expected = Vec::new();
        for t in line.split_whitespace() {
            match t {
                "×" => {}
                "÷" => {
                    if !text.is_empty() {
                        expected.push(text.len());
                    }
                }
                hex => text.push(char::from_u32(u32::from_str_radix(hex, 16).unwrap()).unwrap()),
            }
        }
        total += 1;
        pass += (line_breaks(&text) == expected) as usize;
    }
    let rate = pass as f64 / total as f64;
    println!("LineBreakTest: {pass} of {total} ({:.2} %)", rate * 100.0);
    assert_eq!(total, 7_654);
    assert!(pass >= LINE_BREAK_TEST_PASSES, "{pass}");
}

/// The cases passed when this was written: a ratchet, never lowered.
const LINE_BREAK_TEST_PASSES: usize = 7_595;

/// The property test's font lists: the embedded font alone; Cantarell (Latin only) before it;
/// Noto Sans, Amiri and M+ 1p.
fn font_lists() -> &'static [Vec<Font>] {
    static LISTS: std::sync::OnceLock<Vec<Vec<Font>>> = std::sync::OnceLock::new();
    LISTS.get_or_init(|| {
        let root = Path::new(env!("CARGO_MANIFEST_DIR"));
        let open = |p: &str| Font::from_vec(std::fs::read(root.join(p)).unwrap(), 0).unwrap();
        vec![
            vec![Font::default_font()],
            vec![open("fonts/Cantarell-Regular.otf"), Font::default_font()],
            vec![
                open("tests/fixtures/svg-suite/fonts/NotoSans-Regular.ttf"),
                open("tests/fixtures/text-layout/fonts/Amiri-Regular.ttf"),
                open("tests/fixtures/text-layout/fonts/MPLUS1p-Regular.ttf"),
            ],
        ]
    })
}

proptest::proptest! {
    #![proptest_config(crate::proptest_config(64, "proptest-regressions/text_layout.txt"))]

    /// Random mixed text (Latin, Arabic, Hebrew, digits, brackets, spaces, marks, embedding
    /// controls, CJK, emoji, newlines, line separators) at random widths, in one of three font lists (fallback
    /// at work in two): it lays out, every glyph of the unwrapped paragraph is placed once,
    /// and no line's glyphs overlap.
    #[test]
    fn random_mixed_text_places_every_glyph_once(
        picks in proptest::collection::vec(0usize..25, 1..60),
        width in 20.0f64..400.0,
        font_list in 0usize..3,
    ) {
        const POOL: [&str; 25] = [
            "a", "Hello", " ", "  ", "م", "رحبا", "ש", "לום", "1", "٢", "(", ")", "[", "]", "\u{301}",
            "\u{202B}", "\u{202C}", "\u{2067}", "\u{2069}", "中", "文", "👍🏽", "\n", "-", "\u{2028}",
        ];
        let text: String = picks.iter().map(|&i| POOL[i]).collect();
        if text.chars().all(|c| c.is_whitespace() || c.is_control() || ('\u{202A}'..='\u{202E}').contains(&c) || ('\u{2066}'..='\u{2069}').contains(&c) || c == '\u{301}') {
            return Ok(());
        }
        let fonts = &font_lists()[font_list];
        let opts = TextOptions { size: 16.0, wrap_width: Some(width), ..TextOptions::default() };
        let Ok(wrapped) = layout(fonts, &text, &opts) else { return Ok(()) };
        let one = layout(fonts, &text, &TextOptions { wrap_width: None, ..opts.clone() }).unwrap();
        let clusters = |l: &casteljau::text::Layout| {
            let mut c: Vec<usize> = l.glyphs.iter().map(|g| g.cluster).collect();
            c.sort();
            c
        };
        proptest::prop_assert_eq!(clusters(&wrapped), clusters(&one));
        // Along each line, pens advance: each glyph's pen (less its offset) at or after the
        // previous one's end.
        let mut prev: Option<(f64, f64)> = None;
        for g in &wrapped.glyphs {
            if let Some((y, end)) = prev {
                if y == g.y && g.advance > 0.0 {
                    proptest::prop_assert!(g.x >= end - 1.0, "{:?}: {} before {}", text, g.x, end);
                }
            }
            prev = Some((g.y, g.x + g.advance));
        }
    }
}

type PangoGlyph = (String, Option<u16>, usize, f64, f64, f64);

/// A case of `tests/fixtures/text-layout/pango.txt` (see `tools/pango_layout_oracle.py`).
struct PangoCase {
    name: String,
    px: f64,
    width: f64,
    align: String,
    text: String,
    /// Each line: its byte range, baseline, and glyphs (family, glyph id, cluster, x, y,
    /// advance); no glyph id for Pango's empty glyph, the hanging space that ends a wrapped line.
    lines: Vec<(usize, usize, f64, Vec<PangoGlyph>)>,
}

fn pango_cases() -> Vec<PangoCase> {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/text-layout/pango.txt");
    let mut cases: Vec<PangoCase> = Vec::new();
    for l in std::fs::read_to_string(p).unwrap().lines() {
        let f: Vec<&str> = l.split(' ').collect();
        match f[0] {
            "case" => {
                let bytes: Vec<u8> = (0..f[5].len() / 2)
                    .map(|i| u8::from_str_radix(&f[5][2 * i..2 * i + 2], 16).unwrap())
                    .collect();
                cases.push(PangoCase {
                    name: f[1].into(),
                    px: f[2].parse().unwrap(),
                    width: f[3].parse().unwrap(),
                    align: f[4].into(),
                    text: String::from_utf8(bytes).unwrap(),
                    lines: Vec::new(),
                });
            }
            "line" => cases.last_mut().unwrap().lines.push((
                f[1].parse().unwrap(),
                f[2].parse().unwrap(),
                f[3].parse().unwrap(),
                Vec::new(),
            )),
            "glyph" => {
                let line = cases.last_mut().unwrap().lines.last_mut().unwrap();
                line.3.push((
                    f[1].replace('_', " "),
                    f[2].parse().ok(),
                    f[3].parse().unwrap(),
                    f[4].parse().unwrap(),
                    f[5].parse().unwrap(),
                    f[6].parse().unwrap(),
                ));
            }
            _ => {}
        }
    }
    cases
}

/// The committed fonts the Pango cases were made with, found as `-f "Noto Sans" --font-dir
/// … --no-system-fonts` finds them: the family, then fallback for what it lacks.
fn pango_fonts(text: &str) -> (Vec<Font>, Vec<String>) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures");
    let mut db = FontDatabase::new();
    db.load_fonts_dir(root.join("svg-suite/fonts"));
    db.load_fonts_dir(root.join("text-layout/fonts"));
    let request = FontRequest::default();
    let first = db.query("Noto Sans", &request).unwrap();
    let mut fonts = vec![first.font];
    let mut families = vec![first.family];
    for f in db.fallback(text, &fonts, &request) {
        fonts.push(f.font);
        families.push(f.family);
    }
    (fonts, families)
}

/// The start of the grapheme cluster the byte `i` is in.
fn grapheme_start(text: &str, i: usize) -> usize {
    use unicode_segmentation::UnicodeSegmentation;
    text.grapheme_indices(true)
        .map(|(a, _)| a)
        .take_while(|&a| a <= i)
        .last()
        .unwrap_or(0)
}

fn pango_options(c: &PangoCase) -> TextOptions {
    TextOptions {
        size: c.px,
        wrap_width: Some(c.width),
        // Pango's left and right are the paragraph's start and end (auto-dir).
        align: match c.align.as_str() {
            "left" => Align::Start,
            "right" => Align::End,
            _ => Align::Center,
        },
        ..TextOptions::default()
    }
}

/// Mixed Latin, Arabic, Hebrew, Chinese and Japanese paragraphs, wrapped and aligned, against
/// Pango 1.50 (HarfBuzz, fontconfig) given the same fonts: the same fallback fonts for the same
/// runs, the same lines, the same glyphs in the same visual order, at the same places.
#[test]
fn layouts_are_pangos() {
    let mut worst = (0.0f64, 0.0f64);
    for c in pango_cases() {
        let (fonts, families) = pango_fonts(&c.text);
        let l = layout(&fonts, &c.text, &pango_options(&c)).unwrap();
        assert!(l.missing.is_empty(), "{}: {:?}", c.name, l.missing);
        assert_eq!(l.lines, c.lines.len(), "{}: lines", c.name);
        for (k, (start, end, baseline, pango)) in c.lines.iter().enumerate() {
            let ours: Vec<&PlacedGlyph> = l.glyphs.iter().filter(|g| g.line == k).collect();
            let id = |g: &PlacedGlyph| (families[g.font].clone(), g.glyph.0, g.cluster);
            let ours_ids: Vec<_> = ours
                .iter()
                .zip(pango)
                .map(|(g, p)| {
                    let hung = p.1.is_none() && c.text[g.cluster..].starts_with(' ');
                    (
                        families[g.font].clone(),
                        if hung { None } else { Some(g.glyph.0) },
                        g.cluster,
                    )
                })
                .collect();
            // Pango gives a mark its own cluster (HarfBuzz's monotone characters), casteljau
            // its base's (HarfBuzz's default, monotone graphemes): compared by grapheme.
            let pango_ids: Vec<_> = pango
                .iter()
                .map(|p| (p.0.clone(), p.1, grapheme_start(&c.text, p.2)))
                .collect();
            assert_eq!(ours.len(), pango.len(), "{} line {k}", c.name);
            assert_eq!(ours_ids, pango_ids, "{} line {k}", c.name);
            assert!(ours.iter().all(|g| (*start..*end).contains(&g.cluster)));
            let db = (l.baselines[k] - baseline).abs();
            worst.1 = worst.1.max(db);
            assert!(
                db < 0.01,
                "{} line {k}: baseline {} vs {baseline}",
                c.name,
                l.baselines[k]
            );
            for (g, p) in ours.iter().zip(pango) {
                // Pango zeroes the advance of the space a wrapped line ends with (it hangs).
                let last_space = c.text[g.cluster..].starts_with(' ') && p.5 == 0.0;
                if last_space {
                    // Hung, drawn nowhere: Pango puts it at the line's end with no advance,
                    // casteljau past the end with its advance.
                    continue;
                }
                let dx = (g.x - p.3).abs();
                worst.0 = worst.0.max(dx);
                assert!(
                    dx < 0.1,
                    "{} line {k}: glyph {:?} at {} vs {}",
                    c.name,
                    id(g),
                    g.x,
                    p.3
                );
                let dy = (g.y - p.4).abs();
                worst.1 = worst.1.max(dy);
                assert!(
                    dy < 0.01,
                    "{} line {k}: glyph {:?} at y {} vs {}",
                    c.name,
                    id(g),
                    g.y,
                    p.4
                );
                assert!(
                    (g.advance - p.5).abs() < 0.01,
                    "{} line {k}: advance",
                    c.name
                );
            }
        }
    }
    eprintln!(
        "largest difference from Pango: x {:.4} px, y {:.4} px",
        worst.0, worst.1
    );
}

/// The same paragraphs drawn, against Pango's pictures (cairo, FreeType's grey coverage, no
/// hinting, drawn at 4x and averaged since cairo 1.16 puts glyphs on whole pixels): a mean
/// difference of at most 0.25/255, and at most 0.01 % of the pixels more than 96/255 apart.
/// Measured: a mean of 0.035 to 0.079/255 and no pixel over 96/255. The rule fails a picture
/// with one glyph a pixel out of place, which is checked too.
#[test]
fn golden_images_are_pangos() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/text-layout/pango");
    let rule = SuiteRule {
        max_mean: 0.25,
        big: 96.0,
        max_big_fraction: 0.0001,
    };
    for c in pango_cases() {
        let (fonts, _) = pango_fonts(&c.text);
        let style = RenderStyle {
            color: Color::BLACK,
            background: Color::WHITE,
            padding: 16,
            width: Some(c.width as u32 + 32),
            ..RenderStyle::default()
        };
        let (ours, lay) = render(&fonts, &c.text, &pango_options(&c), &style).unwrap();
        let reference = Pixmap::load_png(dir.join(format!("{}.png", c.name))).unwrap();
        assert_eq!(ours.width(), reference.width(), "{}", c.name);
        assert!(
            ours.height().abs_diff(reference.height()) <= 1,
            "{}",
            c.name
        );
        // The rows both have (cairo rounds the layout's height, casteljau rounds it up).
        let h = ours.height().min(reference.height()) as usize;
        let row = 4 * ours.width() as usize;
        let score = |p: &Pixmap| {
            let a = &reference.to_straight_rgba()[..h * row];
            suite_score(a, &p.to_straight_rgba()[..h * row], rule).unwrap()
        };
        let s = score(&ours);
        eprintln!(
            "{}: mean {:.3}/255, {:.4} % over 96/255",
            c.name,
            s.mean,
            100.0 * s.big_fraction
        );
        assert!(
            s.passes,
            "{}: mean {:.3}, big {:.5}",
            c.name, s.mean, s.big_fraction
        );
        // One glyph (the first of a letter) a pixel to the right fails.
        let mut moved = lay.clone();
        let letter = |g: &PlacedGlyph| c.text[g.cluster..].starts_with(char::is_alphabetic);
        let k = moved.glyphs.iter().position(letter).unwrap();
        moved.glyphs[k].x += 1.0;
        let mut shifted = Pixmap::new(ours.width(), ours.height()).unwrap();
        shifted.fill(Color::WHITE);
        let mut cache = GlyphCache::new();
        let (size, origin) = (c.px, (16.0, 16.0));
        draw(
            &mut shifted,
            &fonts,
            &moved,
            size,
            origin,
            Color::BLACK,
            BlendSpace::Srgb,
            &mut cache,
        )
        .unwrap();
        assert!(
            !score(&shifted).passes,
            "{}: a glyph out of place passes",
            c.name
        );
    }
}

/// Bad input of the layout issue, each a clear result in bounded time (no timing asserted):
/// lone combining marks drawn, 10⁵ nested embeddings past UAX #9's depth ignored and counted,
/// 10⁶ characters with no break opportunity broken between grapheme clusters.
#[test]
fn lone_marks_deep_embeddings_and_unbreakable_text_lay_out() {
    let fonts = [Font::default_font()];
    let opts = TextOptions {
        size: 12.0,
        ..TextOptions::default()
    };
    // Marks with no base, after a space, and on a base: each drawn, none missing.
    let l = layout(&fonts, "\u{301}\u{301} \u{301}x\u{301}", &opts).unwrap();
    assert!(l.missing.is_empty(), "{:?}", l.missing);
    assert!(l.glyphs.iter().all(|g| g.glyph.0 != 0));
    assert_eq!(l.ignored_embeddings, 0);
    // 10⁵ right-to-left embeddings: 63 fit in 125 levels (1, 3, …, 125), the rest are ignored.
    let deep = format!(
        "{}abc שלום{}",
        "\u{202B}".repeat(100_000),
        "\u{202C}".repeat(100_000)
    );
    let l = layout(&fonts, &deep, &opts).unwrap();
    assert_eq!(l.ignored_embeddings, 100_000 - 63);
    assert!(l.glyphs.iter().any(|g| g.level == 125));
    // Isolates overflow the same way, and their terminators are matched.
    let iso = format!("{}x{}", "\u{2067}".repeat(200), "\u{2069}".repeat(200));
    assert_eq!(
        layout(&fonts, &iso, &opts).unwrap().ignored_embeddings,
        200 - 63
    );
    // 10⁶ letters with no break opportunity, wrapped at 500 px: lines of whole graphemes, every
    // glyph placed once, none past the width.
    let long = "x".repeat(1_000_000);
    let l = layout(
        &fonts,
        &long,
        &TextOptions {
            wrap_width: Some(500.0),
            ..opts.clone()
        },
    )
    .unwrap();
    assert_eq!(l.glyphs.len(), 1_000_000);
    assert!(l.lines > 1000);
    assert!(l.glyphs.iter().all(|g| g.x + g.advance <= 500.0 + 1e-6));
    // A character no font has makes fonts be chosen one by one; then 10⁶ spaces, and 10⁵
    // marks no font has on one base, take linear time (each space looked ahead, each mark
    // back, once made this quadratic).
    let spaces = format!("\u{10FFFD}{}x", " ".repeat(1_000_000));
    let l = layout(&fonts, &spaces, &opts).unwrap();
    assert_eq!(l.missing, ['\u{10FFFD}']);
    let marks = format!("x{}", "\u{1DFA}".repeat(100_000));
    assert!(fonts[0].glyph_id('\u{1DFA}').is_none());
    let l = layout(&fonts, &marks, &opts).unwrap();
    assert_eq!(l.missing, ['\u{1DFA}']);
}

/// A combining mark stays in its base's font, and a word in one font; where the font lacks
/// the mark, the cluster moves whole to a font that has both.
#[test]
fn marks_stay_with_their_base() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let cantarell = Font::from_vec(
        std::fs::read(root.join("fonts/Cantarell-Regular.otf")).unwrap(),
        0,
    )
    .unwrap();
    let dejavu = Font::default_font();
    // U+0308 (diaeresis) is in both; U+0305 (overline) in DejaVu Sans only.
    assert!(cantarell.glyph_id('\u{308}').is_some() && dejavu.glyph_id('\u{308}').is_some());
    assert!(cantarell.glyph_id('\u{305}').is_none() && dejavu.glyph_id('\u{305}').is_some());
    let fonts = [cantarell, dejavu];
    let l = layout(&fonts, "ae\u{308}o a\u{305}o", &TextOptions::default()).unwrap();
    assert!(l.missing.is_empty());
    // The fonts of a cluster's glyphs, each once.
    let font_of = |cluster: usize| {
        let mut fs: Vec<usize> = l
            .glyphs
            .iter()
            .filter(|g| g.cluster == cluster)
            .map(|g| g.font)
            .collect();
        fs.dedup();
        fs
    };
    assert_eq!(font_of(1), [0], "e and its diaeresis in Cantarell");
    assert_eq!(font_of(0), [0]);
    assert_eq!(font_of(4), [0]);
    // The second word is shaped whole in the first font that has all of it.
    assert_eq!(font_of(6), [1], "a and its overline in DejaVu Sans");
    assert_eq!(font_of(9), [1]);
    // A digit's mark the first font lacks: the cluster moves, not the mark alone.
    let l = layout(&fonts, "1\u{305}", &TextOptions::default()).unwrap();
    assert!(l.glyphs.iter().all(|g| g.font == 1));
}

/// An emoji ZWJ sequence and a flag stay whole: one cluster, in one font, although the first
/// font with an emoji has only some of each (`tests/fixtures/fallback-fonts`, by
/// `tools/fallback_test_fonts.py`).
#[test]
fn emoji_sequences_stay_one_cluster_in_one_font() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/fallback-fonts");
    let open = |f: &str| Font::from_vec(std::fs::read(dir.join(f)).unwrap(), 0).unwrap();
    let fonts = [
        Font::default_font(),
        open("FallbackEmojiPartial.ttf"),
        open("FallbackEmoji.ttf"),
    ];
    let family = "\u{1F468}\u{200D}\u{1F469}\u{200D}\u{1F467}";
    let flag = "\u{1F1EB}\u{1F1F7}";
    let text = format!("a {family} {flag} b");
    let l = layout(&fonts, &text, &TextOptions::default()).unwrap();
    assert!(l.missing.is_empty(), "{:?}", l.missing);
    for (start, len) in [(2, family.len()), (3 + family.len(), flag.len())] {
        let glyphs: Vec<&PlacedGlyph> = l
            .glyphs
            .iter()
            .filter(|g| (start..start + len).contains(&g.cluster))
            .collect();
        assert!(glyphs.len() >= 2);
        assert!(glyphs.iter().all(|g| g.font == 2), "{glyphs:?}");
        assert!(glyphs.iter().all(|g| g.cluster == start), "{glyphs:?}");
    }
    assert!(l
        .glyphs
        .iter()
        .filter(|g| g.cluster == 0 || g.cluster == text.len() - 1)
        .all(|g| g.font == 0));
}

/// A variable font whose `wght` axis has its minimum above its maximum (from a mutant of
/// Inter, rebuilt by `tools/malformed_fonts.py`): found by family at a weight, it opens at its
/// default instead of panicking in the weight's clamp.
#[test]
fn a_crossed_weight_axis_found_by_family_regression() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/malformed-fonts/fvar-crossed.ttf");
    let mut db = FontDatabase::new();
    db.load_font_file(&path).unwrap();
    let bold = FontRequest {
        weight: 700,
        ..FontRequest::default()
    };
    let found = db.query("Crossed Axis", &bold).unwrap();
    assert!(found.font.variations().is_empty());
    let fonts = db.fallback("A", &[], &bold);
    assert_eq!(fonts.len(), 1);
}

/// U+2028, vertical tab and form feed end lines inside a paragraph (UAX #14's mandatory
/// breaks), which keeps one base direction (UAX #9 splits paragraphs only at LF, CR, NEL and
/// U+2029): after "Hello" the Hebrew line is still a left-to-right paragraph's, so `start` puts
/// it at the left; after a newline it is a paragraph of its own, right to left, put at the
/// right. The separator draws nothing and is no missing character.
#[test]
fn line_separators_keep_the_paragraph() {
    let fonts = [Font::default_font()];
    let opts = TextOptions {
        size: 20.0,
        ..TextOptions::default()
    };
    for sep in ["\u{2028}", "\u{b}", "\u{c}"] {
        let l = layout(&fonts, &format!("Hello world{sep}שלום"), &opts).unwrap();
        assert_eq!(l.lines, 2, "{sep:?}");
        assert!(l.missing.is_empty(), "{sep:?}: {:?}", l.missing);
        let second: Vec<&PlacedGlyph> = l.glyphs.iter().filter(|g| g.line == 1).collect();
        assert_eq!(second.len(), 4, "{sep:?}");
        assert!(second.iter().all(|g| g.level == 1));
        let left = second.iter().map(|g| g.x).fold(f64::MAX, f64::min);
        assert!(left.abs() < 1e-9, "{sep:?}: {left}");
        // No glyph for the separator itself.
        assert!(l.glyphs.iter().all(|g| g.cluster != 11));
    }
    let l = layout(&fonts, "Hello world\nשלום", &opts).unwrap();
    let second: Vec<&PlacedGlyph> = l.glyphs.iter().filter(|g| g.line == 1).collect();
    let right = second
        .iter()
        .map(|g| g.x + g.advance)
        .fold(f64::MIN, f64::max);
    assert!((right - l.width).abs() < 1e-9);
    // At the end, a separator is followed by an empty line; wrapped text breaks at it too.
    assert_eq!(layout(&fonts, "a\u{2028}", &opts).unwrap().lines, 2);
    let wrapped = TextOptions {
        wrap_width: Some(1000.0),
        ..opts.clone()
    };
    assert_eq!(layout(&fonts, "a b\u{2028}c d", &wrapped).unwrap().lines, 2);
}

/// A word wider than the line, broken between letters that join: each piece is shaped again,
/// so each line has the glyphs HarfBuzz (harfrust) gives that line's text on its own (the
/// letters at the break in their final and initial forms), as Pango and browsers draw it.
#[test]
fn a_word_broken_across_lines_is_shaped_again() {
    let amiri = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/text-layout/fonts/Amiri-Regular.ttf");
    let fonts = [Font::from_vec(std::fs::read(amiri).unwrap(), 0).unwrap()];
    // A long word of letters that all join (no alef), broken inside; then the same with words
    // after it, whose line keeps the paragraph's glyphs past the first safe position.
    for (text, width) in [
        ("مستشفيمستشفيمستشفي", 80.0),
        ("مستشفيمستشفيمستشفي سمك كبير", 120.0),
    ] {
        let changed = broken_word_lines_are_shaped_alone(&fonts, text, width);
        assert!(
            changed >= 2,
            "{text}: {changed} lines differ from the unbroken text"
        );
    }
}

/// Lay `word` out at `width`, check that each line has the glyphs of its text shaped alone,
/// and say how many lines have glyphs other than the unbroken text's.
fn broken_word_lines_are_shaped_alone(fonts: &[Font], word: &str, width: f64) -> usize {
    let opts = TextOptions {
        size: 24.0,
        wrap_width: Some(width),
        ..TextOptions::default()
    };
    let l = layout(fonts, word, &opts).unwrap();
    assert!(l.lines >= 2, "{}", l.lines);
    // Each line's text: from its first character to the next line's.
    let starts: Vec<usize> = (0..l.lines)
        .map(|k| {
            l.glyphs
                .iter()
                .filter(|g| g.line == k)
                .map(|g| g.cluster)
                .min()
                .unwrap()
        })
        .collect();
    let shaper = harfrust::ShaperFont::new(fonts[0].skrifa_font());
    let mut changed = 0;
    for k in 0..l.lines {
        let end = starts.get(k + 1).copied().unwrap_or(word.len());
        // The line's text, less the space it ends with (which hangs).
        let text = word[starts[k]..end].trim_end();
        let mut buf = harfrust::Buffer::new();
        buf.push_str(text);
        buf.set_direction(harfrust::Direction::RightToLeft);
        buf.guess_segment_properties();
        harfrust::shape(&shaper, &mut buf, harfrust::ShapeOptions::new()).unwrap();
        let alone: Vec<u32> = buf.glyph_infos().iter().map(|i| i.glyph_id).collect();
        let ours: Vec<u32> = l
            .glyphs
            .iter()
            .filter(|g| g.line == k && g.cluster < starts[k] + text.len())
            .map(|g| g.glyph.0 as u32)
            .collect();
        assert_eq!(ours, alone, "line {k}");
        // Whether the glyphs differ from the unbroken text's.
        let whole = layout(
            fonts,
            word,
            &TextOptions {
                wrap_width: None,
                ..opts.clone()
            },
        )
        .unwrap();
        let in_whole: Vec<u32> = whole
            .glyphs
            .iter()
            .filter(|g| (starts[k]..starts[k] + text.len()).contains(&g.cluster))
            .map(|g| g.glyph.0 as u32)
            .collect();
        changed += (in_whole != ours) as usize;
    }
    changed
}
