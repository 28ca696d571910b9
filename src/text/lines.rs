//! One paragraph laid out: bidi levels (UAX #9), runs of one script, level and font, each
//! shaped whole, lines broken at UAX #14 opportunities (between grapheme clusters for a word
//! wider than the line), then each line's runs reordered visually (rule L2).
//!
//! Byte offsets here are into the paragraph; [`super::layout`] adds the paragraph's start.

use super::{TextError, TextOptions};
use crate::font::{Font, GlyphId};
use core::ops::Range;
use unicode_bidi::{Level, ParagraphBidiInfo};
use unicode_script::{Script, UnicodeScript};
use unicode_segmentation::UnicodeSegmentation;

/// A shaped glyph.
#[derive(Clone, Copy, Debug)]
pub(super) struct Glyph {
    pub(super) glyph: GlyphId,
    /// The paragraph byte offset of its cluster's first character.
    pub(super) cluster: usize,
    pub(super) advance: f64,
    pub(super) dx: f64,
    pub(super) dy: f64,
}

/// A run of one font, script and bidi level, shaped: its glyphs in visual order (right to
/// left for an odd level, as the shaper gives them).
pub(super) struct Run {
    pub(super) font: usize,
    pub(super) range: Range<usize>,
    /// Shaped right to left (its glyphs' clusters fall left to right).
    pub(super) rtl: bool,
    pub(super) glyphs: Vec<Glyph>,
}

/// A glyph placed on a line: its run's font and level, and its pen x from the line's start.
#[derive(Clone, Copy, Debug)]
pub(super) struct LineGlyph {
    pub(super) font: usize,
    pub(super) level: u8,
    pub(super) glyph: Glyph,
    pub(super) x: f64,
}

/// A line: its glyphs in visual order, its width without the whitespace that hangs at its
/// end, and that whitespace's width (which sits at the left of a right-to-left paragraph's
/// line, outside the text's box).
pub(super) struct Line {
    pub(super) glyphs: Vec<LineGlyph>,
    pub(super) width: f64,
    pub(super) hang: f64,
}

/// A character's script (unicode-script's table lookup, with ASCII answered at once).
fn script(c: char) -> Script {
    match c {
        'a'..='z' | 'A'..='Z' => Script::Latin,
        _ if c.is_ascii() => Script::Common,
        _ => c.script(),
    }
}

/// Whether a character belongs with the one before it, whatever the fonts have: combining
/// marks, joiners and variation selectors (all of script Inherited).
fn joins_previous(c: char, script: Script) -> bool {
    !c.is_ascii() && script == Script::Inherited
}

/// Whether a character's script joins its neighbours' (Common, Inherited, Unknown).
fn weak_script(s: Script) -> bool {
    matches!(s, Script::Common | Script::Inherited | Script::Unknown)
}

/// The paragraph's runs: maximal ranges of one font, one script (Common and Inherited
/// characters taking their neighbours') and one bidi level. A character no font has is drawn
/// as the first font's `.notdef` and added to `missing`.
fn itemize(
    fonts: &[Font],
    para: &str,
    levels: &[Level],
    missing: &mut Vec<char>,
) -> Vec<(usize, Range<usize>, Level)> {
    // Scripts, weak ones resolved: from the previous strong one, or (at the start) the next.
    let chars: Vec<(usize, char)> = para.char_indices().collect();
    // The characters' own scripts, and (below) with the weak ones resolved.
    let c_script: Vec<Script> = chars.iter().map(|&(_, c)| script(c)).collect();
    let mut scripts = c_script.clone();
    let mut last = None;
    for s in scripts.iter_mut() {
        if weak_script(*s) {
            if let Some(l) = last {
                *s = l;
            }
        } else {
            last = Some(*s);
        }
    }
    let first_strong = scripts.iter().copied().find(|s| !weak_script(*s));
    for s in scripts.iter_mut() {
        if weak_script(*s) {
            *s = first_strong.unwrap_or(Script::Common);
        } else {
            break;
        }
    }
    let mut runs: Vec<(usize, Range<usize>, Level, Script)> = Vec::new();
    let mut prev_font: Option<usize> = None;
    for (k, &(i, c)) in chars.iter().enumerate() {
        let has = |f: usize| fonts[f].glyph_id(c).is_some();
        let f = match prev_font {
            Some(p) if joins_previous(c, c_script[k]) || (c.is_whitespace() && has(p)) => p,
            _ => match (0..fonts.len()).find(|&f| has(f)) {
                Some(f) => f,
                None => {
                    if !c.is_control() && !c.is_whitespace() && !missing.contains(&c) {
                        missing.push(c);
                    }
                    prev_font.unwrap_or(0)
                }
            },
        };
        let end = i + c.len_utf8();
        let (level, script) = (levels[i], scripts[k]);
        match runs.last_mut() {
            Some(r) if r.0 == f && r.2 == level && r.3 == script => r.1.end = end,
            _ => runs.push((f, i..end, level, script)),
        }
        prev_font = Some(f);
    }
    runs.into_iter().map(|(f, r, l, _)| (f, r, l)).collect()
}

/// A paragraph's bidi levels: unicode-bidi's, or at once for ASCII text not forced right to
/// left (every level 0; unicode-bidi's analysis is a third of a Latin paragraph's layout).
pub(super) fn bidi(para: &str, level: Option<Level>) -> ParagraphBidiInfo<'_> {
    if para.is_ascii() && !matches!(level, Some(l) if l.is_rtl()) {
        return ParagraphBidiInfo {
            text: para,
            // Not read: a pure left-to-right paragraph is never reordered (`visual_runs`).
            original_classes: Vec::new(),
            levels: vec![Level::ltr(); para.len()],
            paragraph_level: Level::ltr(),
            is_pure_ltr: true,
        };
    }
    ParagraphBidiInfo::new(para, level)
}

/// Shape the paragraph's runs.
pub(super) fn shape(
    fonts: &[Font],
    para: &str,
    info: &ParagraphBidiInfo<'_>,
    opts: &TextOptions,
    missing: &mut Vec<char>,
) -> Result<Vec<Run>, TextError> {
    let (features, size) = (&opts.features[..], opts.size);
    let language = opts
        .language
        .as_deref()
        .and_then(|l| l.parse::<harfrust::Language>().ok());
    let mut out = Vec::new();
    let mut buf = harfrust::Buffer::new();
    for (f, range, level) in itemize(fonts, para, &info.levels, missing) {
        let font = &fonts[f];
        buf.clear();
        buf.push_str(&para[range.clone()]);
        buf.set_direction(if level.is_rtl() {
            harfrust::Direction::RightToLeft
        } else {
            harfrust::Direction::LeftToRight
        });
        buf.set_language(language.clone());
        buf.guess_segment_properties();
        let shaped = crate::font::guarded(|| {
            let shaper = harfrust::ShaperFont::new(font.skrifa_font());
            let options = harfrust::ShapeOptions::new().features(features);
            harfrust::shape(&shaper, &mut buf, options)
        });
        if !matches!(shaped, Some(Ok(()))) {
            return Err(TextError::Shaping(
                font.family_name().unwrap_or_else(|| format!("#{}", f + 1)),
            ));
        }
        let s = size / font.units_per_em().max(1) as f64;
        let glyphs = buf
            .glyph_infos()
            .iter()
            .zip(buf.glyph_positions())
            .map(|(i, p)| Glyph {
                glyph: GlyphId(i.glyph_id.min(u16::MAX as u32) as u16),
                cluster: range.start + i.cluster as usize,
                advance: p.x_advance as f64 * s,
                dx: p.x_offset as f64 * s,
                dy: p.y_offset as f64 * s,
            })
            .collect();
        out.push(Run {
            font: f,
            range,
            rtl: level.is_rtl(),
            glyphs,
        });
    }
    Ok(out)
}

/// Advances summed by the byte their cluster starts at: `widths[b] − widths[a]` is the width of
/// the glyphs whose clusters start in `a..b` (paragraph bytes), in constant time, so that a
/// paragraph of a million characters breaks in linear time.
pub(super) fn prefix_widths(para: &str, runs: &[Run]) -> Vec<f64> {
    let mut w = vec![0.0; para.len() + 1];
    for g in runs.iter().flat_map(|r| &r.glyphs) {
        if g.cluster < para.len() {
            w[g.cluster + 1] += g.advance;
        }
    }
    for i in 1..w.len() {
        w[i] += w[i - 1];
    }
    w
}

fn width_of(widths: &[f64], range: Range<usize>) -> f64 {
    widths[range.end] - widths[range.start]
}

/// The glyphs of a run whose clusters start in `range`: a slice, since clusters run one way
/// through a run's glyphs (up left to right, down right to left).
fn glyphs_in<'r>(r: &'r Run, range: &Range<usize>) -> &'r [Glyph] {
    let g = &r.glyphs;
    let (a, b) = if r.rtl {
        (
            g.partition_point(|x| x.cluster >= range.end),
            g.partition_point(|x| x.cluster >= range.start),
        )
    } else {
        (
            g.partition_point(|x| x.cluster < range.start),
            g.partition_point(|x| x.cluster < range.end),
        )
    };
    &g[a..b.max(a)]
}

/// Whether a character hangs at a line's end (UAX #14's spaces; `char::is_whitespace` less the
/// breaks, which are never inside a paragraph here).
fn hangs(c: char) -> bool {
    c.is_whitespace()
}

/// The byte length of the whitespace that ends `s`.
fn trailing_space(s: &str) -> usize {
    s.len() - s.trim_end_matches(hangs).len()
}

/// Break a paragraph into lines no wider than `limit` (trailing whitespace hanging): byte
/// ranges in logical order. A break opportunity inside a cluster (the shaper joined the
/// characters on both sides) is not taken.
pub(super) fn break_lines(
    para: &str,
    runs: &[Run],
    widths: &[f64],
    limit: Option<f64>,
) -> Vec<Range<usize>> {
    let Some(limit) = limit else {
        let whole = 0..para.len();
        return vec![whole];
    };
    let mut starts = vec![false; para.len() + 1];
    for g in runs.iter().flat_map(|r| &r.glyphs) {
        starts[g.cluster.min(para.len())] = true;
    }
    let at_cluster = |i: usize| i == para.len() || starts[i];
    let mut opportunities: Vec<usize> = unicode_linebreak::linebreaks(para)
        .map(|(i, _)| i)
        .filter(|&i| i > 0 && at_cluster(i))
        .collect();
    if opportunities.last() != Some(&para.len()) {
        opportunities.push(para.len());
    }
    let mut lines = Vec::new();
    let (mut start, mut end) = (0usize, 0usize);
    let fits = |a: usize, b: usize| {
        let ink = b - trailing_space(&para[a..b]);
        width_of(widths, a..ink) <= limit + 1e-9
    };
    for &b in &opportunities {
        if end > start && !fits(start, b) {
            lines.push(start..end);
            start = end;
        }
        if !fits(start, b) {
            // One segment wider than the line: between grapheme clusters.
            start = split_graphemes(para, widths, start..b, limit, &mut lines);
        }
        end = b;
    }
    if end > start || lines.is_empty() {
        lines.push(start..end.max(start));
    }
    lines
}

/// Lines of whole grapheme clusters out of `range`, each as wide as fits (at least one
/// cluster), pushed to `lines`: where the last, unfinished one starts.
fn split_graphemes(
    para: &str,
    widths: &[f64],
    range: Range<usize>,
    limit: f64,
    lines: &mut Vec<Range<usize>>,
) -> usize {
    let mut start = range.start;
    let mut end = start;
    for (i, g) in para[range.clone()].grapheme_indices(true) {
        let (a, b) = (range.start + i, range.start + i + g.len());
        let ink = b - trailing_space(&para[start..b]);
        if end > start && width_of(widths, start..ink.max(start)) > limit + 1e-9 {
            lines.push(start..a);
            start = a;
        }
        end = b;
    }
    start
}

/// A line's runs of one level in visual order (rules L1 and L2 of UAX #9), as byte ranges,
/// from the paragraph's levels: unicode-bidi's `visual_runs` copies the whole paragraph's
/// levels for every line, which makes a long paragraph quadratic.
fn visual_runs(info: &ParagraphBidiInfo<'_>, line: Range<usize>) -> Vec<(Range<usize>, Level)> {
    use unicode_bidi::BidiClass::{B, BN, FSI, LRE, LRI, LRO, PDF, PDI, RLE, RLI, RLO, S, WS};
    if info.is_pure_ltr {
        return vec![(line, info.paragraph_level)];
    }
    let mut levels = info.levels[line.clone()].to_vec();
    let classes = &info.original_classes[line.clone()];
    // L1: separators, and whitespace (and isolate and embedding controls) before them and at
    // the line's end, take the paragraph's level.
    let para = info.paragraph_level;
    let mut trailing = true;
    for i in (0..levels.len()).rev() {
        match classes[i] {
            B | S => {
                levels[i] = para;
                trailing = true;
            }
            WS | FSI | LRI | RLI | PDI | BN | LRE | RLE | LRO | RLO | PDF => {
                if trailing {
                    levels[i] = para;
                }
            }
            _ => trailing = false,
        }
    }
    // Runs of one level, in logical order (levels are per byte; a character's bytes share one).
    let mut runs: Vec<(Range<usize>, Level)> = Vec::new();
    for (i, &l) in levels.iter().enumerate() {
        let at = line.start + i;
        match runs.last_mut() {
            Some((r, rl)) if *rl == l => r.end = at + 1,
            _ => runs.push((at..at + 1, l)),
        }
    }
    // L2: from the highest level down to the lowest odd one, reverse every sequence of runs
    // at that level or above.
    let max = runs.iter().map(|r| r.1.number()).max().unwrap_or(0);
    let min_odd = runs
        .iter()
        .map(|r| r.1.number())
        .filter(|l| l % 2 == 1)
        .min();
    if let Some(min_odd) = min_odd {
        for level in (min_odd..=max).rev() {
            let mut i = 0;
            while i < runs.len() {
                if runs[i].1.number() >= level {
                    let j = i + runs[i..]
                        .iter()
                        .take_while(|r| r.1.number() >= level)
                        .count();
                    runs[i..j].reverse();
                    i = j;
                } else {
                    i += 1;
                }
            }
        }
    }
    runs
}

/// A line's glyphs in visual order with their pen positions (rule L2 on its runs), its width
/// without its trailing whitespace, and that whitespace's width.
pub(super) fn place_line(
    para: &str,
    info: &ParagraphBidiInfo<'_>,
    runs: &[Run],
    widths: &[f64],
    line: Range<usize>,
) -> Line {
    let mut glyphs = Vec::new();
    let mut x = 0.0;
    if !line.is_empty() {
        for (v, level) in visual_runs(info, line.clone()) {
            // The runs it overlaps (runs are in logical order), right to left for an odd level.
            let first = runs.partition_point(|r| r.range.end <= v.start);
            let last = runs.partition_point(|r| r.range.start < v.end);
            let mut parts: Vec<&Run> = runs[first..last.max(first)].iter().collect();
            if level.is_rtl() {
                parts.reverse();
            }
            for r in parts {
                for g in glyphs_in(r, &v) {
                    glyphs.push(LineGlyph {
                        font: r.font,
                        level: level.number(),
                        glyph: *g,
                        x,
                    });
                    x += g.advance;
                }
            }
        }
    }
    let space = trailing_space(&para[line.clone()]);
    let hang = width_of(widths, line.end - space..line.end);
    Line {
        glyphs,
        width: x - hang,
        hang,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Our per-line L1/L2 give unicode-bidi's visual runs (which copy the whole paragraph's
    /// levels per line), for every line of mixed paragraphs.
    #[test]
    fn visual_runs_are_unicode_bidis() {
        let texts = [
            "Hello مرحبا بالعالم — שלום עולם.",
            "Price (السعر): 123.45 ₪ [שקל] and 67%.  ",
            "שלום (world) 2024, עולם!\tnext עברית ",
            "العدد ١٢٣ و 456 في (القائمة).",
        ];
        for t in texts {
            let info = ParagraphBidiInfo::new(t, None);
            let bounds: Vec<usize> = (0..=t.len()).filter(|&i| t.is_char_boundary(i)).collect();
            for (k, &a) in bounds.iter().enumerate() {
                for &b in &bounds[k + 1..] {
                    let ours: Vec<(Range<usize>, u8)> = visual_runs(&info, a..b)
                        .into_iter()
                        .map(|(r, l)| (r, l.number()))
                        .collect();
                    let (levels, runs) = info.visual_runs(a..b);
                    let theirs: Vec<(Range<usize>, u8)> = runs
                        .into_iter()
                        .map(|r| {
                            let l = levels[r.start].number();
                            (r, l)
                        })
                        .collect();
                    assert_eq!(ours, theirs, "{t:?} {a}..{b}");
                }
            }
        }
    }
}
