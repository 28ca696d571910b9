//! One paragraph laid out: bidi levels (UAX #9), runs of one script, level and font, each
//! shaped whole, lines broken at UAX #14 opportunities (between grapheme clusters for a word
//! wider than the line), then each line's runs reordered visually (rule L2).
//!
//! Byte offsets here are into the paragraph; [`super::layout`] adds the paragraph's start.

use super::{TextError, TextOptions};
use crate::font::{Font, GlyphId};
use core::ops::Range;
use std::borrow::Cow;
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
    /// The shaper's flag: breaking a line before this glyph's cluster would change the
    /// glyphs on either side (a ligature, a joined form, a kerned pair), so the pieces are
    /// shaped again.
    pub(super) unsafe_to_break: bool,
}

/// A run of one font, script and bidi level, shaped: its glyphs in visual order (right to
/// left for an odd level, as the shaper gives them).
pub(super) struct Run {
    pub(super) font: usize,
    pub(super) range: Range<usize>,
    /// Shaped right to left (its glyphs' clusters fall left to right).
    pub(super) rtl: bool,
    /// The script it was shaped as.
    pub(super) script: Option<harfrust::Script>,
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

/// Whether a character is drawn by no glyph of its own whatever the font (UAX #44's
/// Default_Ignorable_Code_Point: joiners, variation selectors, bidi controls, soft hyphen), so
/// that a font lacking it still covers a text that has it.
fn ignorable(c: char) -> bool {
    matches!(c as u32,
        0xAD | 0x34F | 0x61C | 0x115F..=0x1160 | 0x17B4..=0x17B5 | 0x180B..=0x180F
        | 0x200B..=0x200F | 0x202A..=0x202E | 0x2060..=0x206F | 0x3164 | 0xFE00..=0xFE0F
        | 0xFEFF | 0xFFA0 | 0xFFF0..=0xFFF8 | 0x1BCA0..=0x1BCA3 | 0x1D173..=0x1D17A
        | 0xE0000..=0xE0FFF)
}

/// Whether a character ends a line inside a paragraph (UAX #14's mandatory breaks that UAX #9
/// keeps in the paragraph: U+2028, vertical tab, form feed). It hangs at its line's end and is
/// not drawn.
pub(super) fn line_separator(c: char) -> bool {
    matches!(c, '\u{2028}' | '\u{b}' | '\u{c}')
}

/// Whether a character needs a glyph from the font drawing it.
pub(super) fn needs_glyph(c: char) -> bool {
    !c.is_control() && !ignorable(c) && !line_separator(c)
}

/// The paragraph's script runs: maximal ranges of one script, Common and Inherited
/// characters taking their neighbours' (the previous strong one's, or at the start the next),
/// and one bidi level; with each character's own script, by character.
pub(super) fn script_runs(
    para: &str,
    levels: &[Level],
) -> (Vec<(Range<usize>, Level)>, Vec<Script>) {
    let c_script: Vec<Script> = para.chars().map(script).collect();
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
    let mut runs: Vec<(Range<usize>, Level, Script)> = Vec::new();
    for ((i, c), &s) in para.char_indices().zip(&scripts) {
        let (end, level) = (
            i + c.len_utf8(),
            levels.get(i).copied().unwrap_or(Level::ltr()),
        );
        match runs.last_mut() {
            Some(r) if r.1 == level && r.2 == s => r.0.end = end,
            _ => runs.push((i..end, level, s)),
        }
    }
    (runs.into_iter().map(|(r, l, _)| (r, l)).collect(), c_script)
}

/// The paragraph's runs: maximal ranges of one font, one script (Common and Inherited
/// characters taking their neighbours') and one bidi level. Fonts are chosen as Pango chooses
/// them, but a word at a time:
/// - a word (letters of one script, with their marks) gets the first font that has all of it,
///   else the one that has most of it, so that it is shaped whole in one font; only letters that
///   font lacks come from another (the first that has them);
/// - punctuation, digits and symbols get the first font that has them;
/// - a space between two characters of one font gets that font, else the first that has it;
/// - a combining mark, joiner or variation selector gets the font of its base (where that font
///   lacks it, the whole cluster moves to the first font that has all of it);
/// - a grapheme cluster split between fonts (an emoji ZWJ sequence, a flag) moves whole to the
///   first font that has all of it.
///
/// A character no font has is drawn as the first font's `.notdef` and added to `missing`.
fn itemize(
    fonts: &[Font],
    para: &str,
    levels: &[Level],
    missing: &mut Vec<char>,
) -> Vec<(usize, Range<usize>, Level)> {
    let chars: Vec<(usize, char)> = para.char_indices().collect();
    let (script_runs, c_script) = script_runs(para, levels);
    let has = |f: usize, c: char| !needs_glyph(c) || fonts[f].glyph_id(c).is_some();
    let first_with = |c: char| (0..fonts.len()).find(|&f| has(f, c));
    // The common case: the first font has every character, and every rule below gives it.
    if chars.iter().all(|&(_, c)| has(0, c)) {
        return script_runs.into_iter().map(|(r, l)| (0, r, l)).collect();
    }
    let letter = |k: usize| !weak_script(c_script[k]);
    let mut font_of: Vec<Option<usize>> = vec![None; chars.len()];
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k].1;
        if k > 0 && joins_previous(c, c_script[k]) {
            // Below, once its base has a font.
            k += 1;
        } else if letter(k) {
            // The word: letters of this script, and the marks among them.
            let end = k + chars[k..]
                .iter()
                .enumerate()
                .take_while(|&(j, &(_, d))| {
                    c_script[k + j] == c_script[k] || joins_previous(d, c_script[k + j])
                })
                .count();
            let word = &chars[k..end];
            let count = |f: usize| {
                word.iter()
                    .filter(|&&(_, d)| fonts[f].glyph_id(d).is_some())
                    .count()
            };
            // The first font with most of the word (all of it, if one has it all).
            let mut word_font = 0;
            let mut best = count(0);
            for f in 1..fonts.len() {
                let n = count(f);
                if n > best {
                    (word_font, best) = (f, n);
                }
            }
            for j in k..end {
                let d = chars[j].1;
                if !joins_previous(d, c_script[j]) {
                    font_of[j] = if has(word_font, d) {
                        Some(word_font)
                    } else {
                        first_with(d)
                    };
                }
            }
            k = end;
        } else if c.is_whitespace() {
            k += 1;
        } else {
            font_of[k] = first_with(c);
            k += 1;
        }
    }
    // Spaces: the next character's font when it is in the same script run (as Pango gives
    // them), else the previous one's, where that font has them; else the first font that has
    // them.
    let mut run_of = Vec::with_capacity(chars.len());
    let mut r = 0;
    for &(i, _) in &chars {
        while script_runs.get(r).is_some_and(|(range, _)| range.end <= i) {
            r += 1;
        }
        run_of.push(r);
    }
    // The next character that is not whitespace, for each character (from the right, so that
    // a million spaces take a million steps).
    let mut next_ink = vec![None; chars.len()];
    let mut after = None;
    for k in (0..chars.len()).rev() {
        next_ink[k] = after;
        if !chars[k].1.is_whitespace() {
            after = Some(k);
        }
    }
    let mut prev: Option<usize> = None;
    for k in 0..chars.len() {
        let c = chars[k].1;
        if !c.is_whitespace() || font_of[k].is_some() {
            prev = font_of[k].or(prev);
            continue;
        }
        let next = next_ink[k]
            .filter(|&j| run_of[j] == run_of[k])
            .and_then(|j| font_of[j]);
        font_of[k] = [next, prev]
            .into_iter()
            .flatten()
            .find(|&f| has(f, c))
            .or_else(|| first_with(c))
            .or(prev);
    }
    // Marks, joiners and variation selectors: their base's font; where it lacks one, the first
    // font that has the whole cluster (the base too), else the first that has the mark. A
    // cluster is moved only while it is of a real cluster's length (`MAX_MOVED` characters),
    // so that a million marks on one base take linear time.
    const MAX_MOVED: usize = 32;
    let mut base = 0;
    for k in 1..chars.len() {
        let c = chars[k].1;
        if !joins_previous(c, c_script[k]) {
            base = k;
            continue;
        }
        let base_font = font_of[k - 1];
        if base_font.is_some_and(|f| has(f, c)) {
            font_of[k] = base_font;
            continue;
        }
        let whole = (k - base < MAX_MOVED)
            .then(|| (0..fonts.len()).find(|&f| chars[base..=k].iter().all(|&(_, d)| has(f, d))))
            .flatten();
        match whole {
            Some(f) => font_of[base..=k].iter_mut().for_each(|x| *x = Some(f)),
            // No font has it: the base's `.notdef` (below), reported missing.
            None => font_of[k] = first_with(c),
        }
    }
    // A grapheme cluster (an emoji ZWJ sequence, a flag, Hangul jamo) split between fonts
    // moves whole to the first font that has all of it.
    let mut k = 0;
    for (_, g) in para.grapheme_indices(true) {
        let n = g.chars().count();
        let cluster = k..k + n;
        k += n;
        let mut fs = font_of[cluster.clone()].iter().flatten();
        let first = fs.next();
        if !(2..=MAX_MOVED).contains(&n) || fs.all(|f| Some(f) == first) {
            continue;
        }
        if let Some(f) = (0..fonts.len()).find(|&f| g.chars().all(|c| has(f, c))) {
            font_of[cluster].iter_mut().for_each(|x| *x = Some(f));
        }
    }
    // Characters no font has: the first font's `.notdef`, as the surrounding run's.
    let mut runs: Vec<(usize, Range<usize>, Level)> = Vec::new();
    let mut script_run = script_runs.iter().peekable();
    let mut prev_font = 0;
    let mut seen: std::collections::HashSet<char> = missing.iter().copied().collect();
    for (k, &(i, c)) in chars.iter().enumerate() {
        let f = font_of[k].unwrap_or_else(|| {
            if !c.is_whitespace() && seen.insert(c) {
                missing.push(c);
            }
            prev_font
        });
        prev_font = f;
        while script_run.peek().is_some_and(|(r, _)| r.end <= i) {
            script_run.next();
        }
        let (run_start, level) = script_run
            .peek()
            .map_or((0, Level::ltr()), |(r, l)| (r.start, *l));
        let end = i + c.len_utf8();
        match runs.last_mut() {
            // One run: the same font and level, and the same script run.
            Some(last) if last.0 == f && last.2 == level && last.1.start >= run_start => {
                last.1.end = end
            }
            _ => runs.push((f, i..end, level)),
        }
    }
    runs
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

/// Shapes runs of a layout: harfrust with the layout's features, size and language, and the
/// shape plans made so far, by font, direction and script (a plan is a third of a short run's
/// shaping; a paragraph of mixed scripts has many runs of a few kinds).
pub(super) struct Shaper<'a> {
    fonts: &'a [Font],
    opts: &'a TextOptions,
    language: Option<harfrust::Language>,
    plans: Vec<(usize, bool, Option<harfrust::Script>, harfrust::ShapePlan)>,
    buf: Option<harfrust::Buffer>,
}

impl<'a> Shaper<'a> {
    pub(super) fn new(fonts: &'a [Font], opts: &'a TextOptions) -> Shaper<'a> {
        let language = opts
            .language
            .as_deref()
            .and_then(|l| l.parse::<harfrust::Language>().ok());
        Shaper {
            fonts,
            opts,
            language,
            plans: Vec::new(),
            buf: Some(harfrust::Buffer::new()),
        }
    }

    /// Shape the paragraph's runs.
    pub(super) fn shape(
        &mut self,
        para: &str,
        info: &ParagraphBidiInfo<'_>,
        missing: &mut Vec<char>,
    ) -> Result<Vec<Run>, TextError> {
        let mut out = Vec::new();
        for (f, range, level) in itemize(self.fonts, para, &info.levels, missing) {
            let rtl = level.is_rtl();
            let (glyphs, script) = self.shape_text(f, para, range.clone(), rtl, None)?;
            out.push(Run {
                font: f,
                range,
                rtl,
                script,
                glyphs,
            });
        }
        Ok(out)
    }

    /// The glyphs of `para[range]` in font `f` (clusters as paragraph offsets), in its
    /// direction, and the script it was shaped as: `script`, or if none guessed from the text.
    pub(super) fn shape_text(
        &mut self,
        f: usize,
        para: &str,
        range: Range<usize>,
        rtl: bool,
        script: Option<harfrust::Script>,
    ) -> Result<(Vec<Glyph>, Option<harfrust::Script>), TextError> {
        let font = &self.fonts[f];
        let features = &self.opts.features[..];
        let mut buf = self.buf.take().unwrap_or_default();
        buf.clear();
        buf.push_str(&para[range.clone()]);
        buf.set_direction(if rtl {
            harfrust::Direction::RightToLeft
        } else {
            harfrust::Direction::LeftToRight
        });
        buf.set_language(self.language.clone());
        buf.guess_segment_properties();
        if script.is_some() {
            buf.set_script(script);
        }
        let script = buf.script();
        let (plans, language) = (&mut self.plans, &self.language);
        let shaped = crate::font::guarded(|| {
            let k = match plans
                .iter()
                .position(|p| p.0 == f && p.1 == rtl && p.2 == script)
            {
                Some(k) => k,
                None => {
                    let plan = harfrust::ShapePlan::new(
                        font.skrifa_font(),
                        buf.direction(),
                        script,
                        language.as_ref(),
                        features,
                    );
                    plans.push((f, rtl, script, plan));
                    plans.len() - 1
                }
            };
            let shaper = harfrust::ShaperFont::new(font.skrifa_font());
            let options = harfrust::ShapeOptions::new()
                .features(features)
                .plan(Some(&plans[k].3));
            harfrust::shape(&shaper, &mut buf, options)
        });
        if !matches!(shaped, Some(Ok(()))) {
            // The buffer may be half shaped: a new one next time.
            return Err(TextError::Shaping(
                font.family_name().unwrap_or_else(|| format!("#{}", f + 1)),
            ));
        }
        let s = self.opts.size / font.units_per_em().max(1) as f64;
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
                unsafe_to_break: i.unsafe_to_break(),
            })
            .collect();
        self.buf = Some(buf);
        Ok((glyphs, script))
    }
}

/// Advances summed by the byte their cluster starts at: `widths[b] − widths[a]` is the width of
/// the glyphs whose clusters start in `a..b` (paragraph bytes), in constant time, so that a
/// paragraph of a million characters breaks in linear time.
pub(super) fn prefix_widths(para: &str, runs: &[Run]) -> Vec<f64> {
    let mut w = vec![0.0; para.len() + 1];
    for g in runs.iter().flat_map(|r| &r.glyphs) {
        // A line separator is not drawn, and takes no width.
        if g.cluster < para.len() && !para[g.cluster..].starts_with(line_separator) {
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
    // Lines end at the line separators inside the paragraph whatever the width; one at the
    // paragraph's end is followed by an empty line.
    let mandatory: Vec<usize> = para
        .char_indices()
        .filter(|&(_, c)| line_separator(c))
        .map(|(i, c)| i + c.len_utf8())
        .collect();
    let ends_in_separator = mandatory.last() == Some(&para.len());
    let Some(limit) = limit else {
        let mut lines = Vec::new();
        let mut start = 0;
        for &m in &mandatory {
            lines.push(start..m);
            start = m;
        }
        if start < para.len() || lines.is_empty() || ends_in_separator {
            lines.push(start..para.len());
        }
        return lines;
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
    // A line separator is always an opportunity (its character starts no cluster of its own
    // when the shaper joined it, which it does not).
    for &m in &mandatory {
        if let Err(k) = opportunities.binary_search(&m) {
            opportunities.insert(k, m);
        }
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
        if mandatory.binary_search(&b).is_ok() {
            lines.push(start..b);
            start = b;
        }
    }
    if end > start || lines.is_empty() || ends_in_separator {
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

/// Whether a line may not start or end at byte `p` of a run without shaping the pieces again:
/// `p` is inside a cluster, or the shaper flagged the glyph there unsafe to break before.
fn unsafe_to_break(r: &Run, p: usize) -> bool {
    let at = glyphs_in(r, &(p..p + 1));
    at.is_empty() || at.iter().any(|g| g.unsafe_to_break)
}

/// The first position at or after `p` (and before `end`) where the run may be cut without
/// shaping again, or `end`.
fn safe_after(r: &Run, p: usize, end: usize) -> usize {
    let mut starts: Vec<usize> = glyphs_in(r, &(p..end)).iter().map(|g| g.cluster).collect();
    starts.sort_unstable();
    starts.dedup();
    starts
        .into_iter()
        .find(|&c| c > p && !unsafe_to_break(r, c))
        .unwrap_or(end)
}

/// The last position at or before `p` (and after `start`) where the run may be cut without
/// shaping again, or `start`.
fn safe_before(r: &Run, start: usize, p: usize) -> usize {
    let mut starts: Vec<usize> = glyphs_in(r, &(start..p))
        .iter()
        .map(|g| g.cluster)
        .collect();
    starts.sort_unstable();
    starts.dedup();
    starts
        .into_iter()
        .rev()
        .find(|&c| c > start && !unsafe_to_break(r, c))
        .unwrap_or(start)
}

/// The glyphs of the part `piece` of run `r`, in visual order. Where the piece cuts the run at
/// a position the shaper flagged unsafe to break, the stretch from the cut to the nearest safe
/// position is shaped again on its own (a word, usually), as HarfBuzz's flags are meant to be
/// used; the rest keeps the run's glyphs.
fn piece_glyphs<'r>(
    r: &'r Run,
    para: &str,
    piece: Range<usize>,
    shaper: &mut Shaper<'_>,
) -> Result<Cow<'r, [Glyph]>, TextError> {
    let cut_start = piece.start > r.range.start && unsafe_to_break(r, piece.start);
    let cut_end = piece.end < r.range.end && unsafe_to_break(r, piece.end);
    if !cut_start && !cut_end {
        return Ok(Cow::Borrowed(glyphs_in(r, &piece)));
    }
    // Logical order: [piece.start, a) shaped again, [a, b) as shaped, [b, piece.end) again.
    let a = if cut_start {
        safe_after(r, piece.start, piece.end)
    } else {
        piece.start
    };
    let b = if cut_end {
        safe_before(r, a, piece.end)
    } else {
        piece.end
    };
    let mut shape = |range: Range<usize>| -> Result<Vec<Glyph>, TextError> {
        if range.is_empty() {
            return Ok(Vec::new());
        }
        Ok(shaper.shape_text(r.font, para, range, r.rtl, r.script)?.0)
    };
    let (first, last) = if b > a {
        (shape(piece.start..a)?, shape(b..piece.end)?)
    } else {
        // No safe position between the cuts: the whole piece.
        return shape(piece).map(Cow::Owned);
    };
    let middle = glyphs_in(r, &(a..b));
    // Visual order: left to right, so a right-to-left run's last part comes first.
    let parts = if r.rtl {
        [&last[..], middle, &first[..]]
    } else {
        [&first[..], middle, &last[..]]
    };
    Ok(Cow::Owned(parts.concat()))
}

/// A line's glyphs in visual order with their pen positions (rule L2 on its runs), its width
/// without its trailing whitespace, and that whitespace's width. A run the line cuts where
/// the shaper said it is unsafe to (inside a ligature, between joined letters) has the piece
/// on the line shaped again, as Pango and browsers do.
pub(super) fn place_line(
    para: &str,
    info: &ParagraphBidiInfo<'_>,
    runs: &[Run],
    widths: &[f64],
    line: Range<usize>,
    shaper: &mut Shaper<'_>,
) -> Result<Line, TextError> {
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
                let piece = r.range.start.max(v.start)..r.range.end.min(v.end);
                let piece_glyphs = piece_glyphs(r, para, piece, shaper)?;
                for g in piece_glyphs.iter() {
                    if para[g.cluster..].starts_with(line_separator) {
                        continue;
                    }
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
    Ok(Line {
        glyphs,
        width: x - hang,
        hang,
    })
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
