//! Text: shaping with harfrust, font fallback, line breaking, alignment, and drawing through a
//! glyph cache.
//!
//! # Units
//! Layout is in pixels, y-down, with the top of the first line at `y = 0` and the first line's
//! baseline at its ascent. Glyph positions are fractional (not snapped to pixels); when drawn,
//! each is rasterized at its sub-pixel phase, quantized to [`SUBPIXEL_STEPS`] steps per pixel.
//!
//! # Fonts
//! [`layout`] takes a list of fonts, first to last: a word the first lacks comes from the
//! next. [`FontDatabase`] (fontdb's) finds a font by family, weight and style, and the fonts a
//! text needs beyond those given ([`FontDatabase::fallback`]), from the system's fonts or font
//! folders.
//!
//! # Colour
//! Glyph coverage is linear. [`draw`] composes on the sRGB-encoded values by default
//! ([`BlendSpace::Srgb`]), as browsers, SVG and every other drawing in casteljau do, which
//! looks bolder and darker. [`BlendSpace::Linear`] composes in linear light instead: a pixel
//! half covered by black on white emits half the light of white, which keeps stems the same
//! visual weight at every size.
//!
//! # Example
//! ```
//! use casteljau::font::Font;
//! use casteljau::text::{render, Align, RenderStyle, TextOptions};
//!
//! let fonts = [Font::default_font()];
//! let opts = TextOptions { size: 24.0, align: Align::Center, ..TextOptions::default() };
//! // An image 200 px wide: the text wraps at 200 px less the padding on both sides.
//! let style = RenderStyle { padding: 4, width: Some(200), ..RenderStyle::default() };
//! let (pixmap, layout) = render(&fonts, "Exact coverage, wrapped and centred", &opts, &style)?;
//! assert!(layout.lines >= 2);
//! assert!(layout.missing.is_empty());
//! assert_eq!(pixmap.width(), 200);
//! # Ok::<(), casteljau::text::RenderError>(())
//! ```

mod cache;
mod font_lookup;
mod lines;

pub use cache::GlyphCache;
pub use font_lookup::{
    uncovered, FontDatabase, FontRequest, FontStyle, FoundFont, GENERIC_FAMILIES,
    MAX_FALLBACK_FONTS,
};
/// An OpenType feature setting for shaping (harfrust's), e.g. `-kern` or `+liga`; see
/// [`parse_features`].
pub use harfrust::Feature;

use crate::font::{Font, GlyphId, HintTarget, Hinting, Subpixel};
use crate::image::{BlendSpace, Color, Pixmap};
use core::fmt;

/// Sub-pixel phases per pixel, in x and in y, for positioning and caching glyphs.
pub const SUBPIXEL_STEPS: u32 = 4;

/// Horizontal alignment of lines.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Align {
    /// Flush with the paragraph's start: left for a left-to-right paragraph, right for a
    /// right-to-left one (the default).
    #[default]
    Start,
    /// Flush with the paragraph's end.
    End,
    /// Flush left.
    Left,
    /// Centred.
    Center,
    /// Flush right.
    Right,
}

/// A paragraph's base direction.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Direction {
    /// From the paragraph's first strong character, left to right when it has none.
    #[default]
    Auto,
    /// Left to right.
    Ltr,
    /// Right to left.
    Rtl,
}

/// How text is laid out.
#[derive(Clone, Debug, PartialEq)]
pub struct TextOptions {
    /// Pixels per em. Default: 48.
    pub size: f64,
    /// Wrap lines at this width in pixels, at UAX #14 break opportunities ([`line_breaks`]);
    /// a word wider than the line breaks between grapheme clusters. Default: no wrapping.
    pub wrap_width: Option<f64>,
    /// Alignment. Default: the paragraph's start.
    pub align: Align,
    /// Each paragraph's base direction. Default: from its first strong character (UAX #9).
    pub direction: Direction,
    /// The text's language, a BCP 47 tag such as `sr` or `tr`, for the shaper's
    /// language-specific forms. Default: none.
    pub language: Option<String>,
    /// Multiplier of the distance between baselines: a line's largest descent plus the next
    /// line's largest ascent (of the fonts on each) plus the first font's line gap. With one
    /// font, its line height (ascender − descender + line gap). Default: 1.0.
    pub line_height: f64,
    /// OpenType features switched on or off, e.g. `-kern`, `+liga`. Default: none (the
    /// shaper's defaults, kerning and standard ligatures on).
    pub features: Vec<Feature>,
}

impl Default for TextOptions {
    fn default() -> Self {
        TextOptions {
            size: 48.0,
            wrap_width: None,
            align: Align::Start,
            direction: Direction::Auto,
            language: None,
            line_height: 1.0,
            features: Vec::new(),
        }
    }
}

/// Why text could not be laid out.
#[derive(Clone, Debug, PartialEq)]
pub enum TextError {
    /// No font was given.
    NoFont,
    /// The text has nothing to draw (empty, or only white space).
    NothingToRender,
    /// A size, width or line height that is not finite and positive.
    InvalidOption(&'static str),
    /// A feature string that does not parse.
    BadFeature(String),
    /// Shaping failed on the font's malformed layout tables (`GSUB`, `GPOS`, `GDEF`); the
    /// family name, when it has one.
    Shaping(String),
    /// No font of the family asked for is in the [`FontDatabase`] (installed, or in the
    /// folders given).
    UnknownFamily(String),
    /// A font found in a [`FontDatabase`] does not open: its family and why.
    Font(String, crate::font::FontError),
}

impl fmt::Display for TextError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            TextError::NoFont => write!(f, "no font given"),
            TextError::NothingToRender => write!(f, "the text has nothing to render"),
            TextError::InvalidOption(o) => write!(f, "invalid {o}: must be finite and positive"),
            TextError::BadFeature(s) => write!(f, "invalid feature '{s}': use e.g. -kern,+liga"),
            TextError::Shaping(name) => write!(
                f,
                "shaping failed: the layout tables (GSUB, GPOS, GDEF) of the font {name} are malformed"
            ),
            TextError::UnknownFamily(name) => write!(f, "no font of the family '{name}' was found"),
            TextError::Font(name, e) => write!(f, "the font {name}: {e}"),
        }
    }
}

impl std::error::Error for TextError {}

/// Parse a feature list such as `-kern,+liga,ss01`.
pub fn parse_features(s: &str) -> Result<Vec<Feature>, TextError> {
    s.split(',')
        .map(str::trim)
        .filter(|p| !p.is_empty())
        .map(|p| {
            // The parser accepts a bare sign, so check the tag: 1 to 4 letters or digits.
            let tag: String = p
                .trim_start_matches(['+', '-'])
                .chars()
                .take_while(|c| !matches!(c, '[' | '='))
                .collect();
            let ok = (1..=4).contains(&tag.len()) && tag.chars().all(|c| c.is_ascii_alphanumeric());
            let f = p.parse::<Feature>().ok().filter(|_| ok);
            f.ok_or_else(|| TextError::BadFeature(p.to_string()))
        })
        .collect()
}

/// One glyph placed on the page.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlacedGlyph {
    /// Index of the font in the list given to [`layout`].
    pub font: usize,
    /// The glyph.
    pub glyph: GlyphId,
    /// The byte offset in the text of the first character of the glyph's cluster.
    pub cluster: usize,
    /// The glyph's bidi embedding level (even: left to right, odd: right to left).
    pub level: u8,
    /// The glyph's advance, pixels.
    pub advance: f64,
    /// Pen position x, pixels.
    pub x: f64,
    /// Baseline y, pixels (y-down).
    pub y: f64,
    /// The line it is on, from 0.
    pub line: usize,
}

/// The result of laying out text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Layout {
    /// Every glyph, line by line, each line's in visual order (left to right).
    pub glyphs: Vec<PlacedGlyph>,
    /// The width lines are aligned in: the wrap width, or the widest line.
    pub width: f64,
    /// From the top of the first line to the bottom of the last (its descent).
    pub height: f64,
    /// Number of lines.
    pub lines: usize,
    /// Each line's baseline y, pixels (y-down).
    pub baselines: Vec<f64>,
    /// Characters no font has, each once, in order of appearance; drawn as the first font's
    /// `.notdef`.
    pub missing: Vec<char>,
    /// Explicit bidi embeddings, overrides and isolates (U+202A–U+202E, U+2066–U+2069) ignored
    /// because they would nest deeper than UAX #9's 125 levels.
    pub ignored_embeddings: usize,
}

/// Lay out text in the fonts given, first to last for fallback.
///
/// Fonts are chosen a word at a time: a word (letters of one script and their marks) is drawn
/// in the first font that has all of it, else the one that has most of it; punctuation, digits
/// and symbols in the first font that has them; a space in the next character's font within
/// its script run, else the previous one's; a mark, and a grapheme cluster such as an emoji ZWJ
/// sequence, in one font. A character no font has is the first font's `.notdef`, listed in
/// [`Layout::missing`]. [`FontDatabase`] finds fonts by family and by the characters a text
/// needs. Each line is as tall as the largest ascent and descent of the fonts on it.
pub fn layout(fonts: &[Font], text: &str, opts: &TextOptions) -> Result<Layout, TextError> {
    let first = fonts.first().ok_or(TextError::NoFont)?;
    if !(opts.size.is_finite() && opts.size > 0.0 && opts.size <= crate::font::MAX_PX_PER_EM) {
        return Err(TextError::InvalidOption("size"));
    }
    if !(opts.line_height.is_finite() && opts.line_height > 0.0) {
        return Err(TextError::InvalidOption("line height"));
    }
    if let Some(w) = opts.wrap_width {
        if !(w.is_finite() && w > 0.0) {
            return Err(TextError::InvalidOption("width"));
        }
    }
    if text.chars().all(|c| c.is_whitespace() || c.is_control()) {
        return Err(TextError::NothingToRender);
    }
    let scale = |f: &Font| opts.size / f.units_per_em().max(1) as f64;
    let ascent = |f: &Font| f.ascender() as f64 * scale(f);
    let descent = |f: &Font| -(f.descender() as f64) * scale(f);
    let gap = first.line_gap() as f64 * scale(first);

    let mut missing: Vec<char> = Vec::new();
    let mut shaper = lines::Shaper::new(fonts, opts);
    // Each line with its paragraph's start and direction.
    let mut lines: Vec<(usize, bool, lines::Line)> = Vec::new();
    for (start, para) in paragraphs(text) {
        let level = match opts.direction {
            Direction::Auto => None,
            Direction::Ltr => Some(unicode_bidi::Level::ltr()),
            Direction::Rtl => Some(unicode_bidi::Level::rtl()),
        };
        let info = lines::bidi(para, level);
        let runs = shaper.shape(para, &info, &mut missing)?;
        let rtl = info.paragraph_level.is_rtl();
        let widths = lines::prefix_widths(para, &runs);
        for range in lines::break_lines(para, &runs, &widths, opts.wrap_width) {
            let line = lines::place_line(para, &info, &runs, &widths, range, &mut shaper)?;
            lines.push((start, rtl, line));
        }
    }
    let widest = lines.iter().map(|l| l.2.width).fold(0.0, f64::max);
    let width = opts.wrap_width.unwrap_or(widest);
    // Each line's ascent and descent: the largest of the fonts on it (the first font's for a
    // line with no glyphs), as Pango and CSS size line boxes.
    let extents: Vec<(f64, f64)> = lines
        .iter()
        .map(|(_, _, line)| {
            let mut used: Vec<usize> = line.glyphs.iter().map(|g| g.font).collect();
            used.sort_unstable();
            used.dedup();
            if used.is_empty() {
                return (ascent(first), descent(first));
            }
            used.iter().fold((f64::MIN, f64::MIN), |(a, d), &f| {
                (a.max(ascent(&fonts[f])), d.max(descent(&fonts[f])))
            })
        })
        .collect();
    let mut baselines = Vec::with_capacity(lines.len());
    for (k, &(a, _)) in extents.iter().enumerate() {
        baselines.push(match k {
            0 => a,
            _ => baselines[k - 1] + (extents[k - 1].1 + a + gap) * opts.line_height,
        });
    }
    let mut glyphs = Vec::new();
    for (k, (start, rtl, line)) in lines.iter().enumerate() {
        let baseline = baselines[k];
        let w = line.width;
        let x0 = match (opts.align, rtl) {
            (Align::Left, _) | (Align::Start, false) | (Align::End, true) => 0.0,
            (Align::Center, _) => 0.5 * (width - w),
            (Align::Right, _) | (Align::Start, true) | (Align::End, false) => width - w,
        };
        // A right-to-left line's trailing whitespace is at its left, hanging outside.
        let x0 = if *rtl { x0 - line.hang } else { x0 };
        for g in &line.glyphs {
            glyphs.push(PlacedGlyph {
                font: g.font,
                glyph: g.glyph.glyph,
                cluster: start + g.glyph.cluster,
                level: g.level,
                advance: g.glyph.advance,
                x: x0 + g.x + g.glyph.dx,
                y: baseline - g.glyph.dy,
                line: k,
            });
        }
    }
    let n = lines.len();
    let height = match (baselines.last(), extents.last()) {
        (Some(b), Some(e)) => b + e.1,
        _ => 0.0,
    };
    Ok(Layout {
        glyphs,
        width,
        height,
        lines: n,
        baselines,
        missing,
        ignored_embeddings: if text.chars().any(is_explicit_bidi) {
            overflowing_embeddings(text)
        } else {
            0
        },
    })
}

impl Layout {
    /// The layout as JSON, for a user placing glyphs themselves (a GPU text atlas, a PDF
    /// writer): `{"width", "height", "lines": [{"baseline", "glyphs": [{"font", "glyph",
    /// "cluster", "x", "y", "advance", "level"}]}]}`, pixels, y down; `font` indexes `fonts`, the
    /// names given for the fonts (a file and its face, say), which are written as `"fonts"`.
    ///
    /// ```
    /// use casteljau::font::Font;
    /// use casteljau::text::{layout, TextOptions};
    ///
    /// let l = layout(&[Font::default_font()], "Hi", &TextOptions::default())?;
    /// let json = l.to_json(&["DejaVuSans.ttf#0"]);
    /// assert!(json.starts_with(r#"{"fonts":["DejaVuSans.ttf#0"],"width":"#));
    /// assert!(json.contains(r#""cluster":1"#));
    /// # Ok::<(), casteljau::text::TextError>(())
    /// ```
    pub fn to_json(&self, fonts: &[&str]) -> String {
        use std::fmt::Write;
        let esc = |s: &str| -> String {
            let mut o = String::new();
            for c in s.chars() {
                match c {
                    '"' => o.push_str("\\\""),
                    '\\' => o.push_str("\\\\"),
                    c if (c as u32) < 0x20 => {
                        let _ = write!(o, "\\u{:04x}", c as u32);
                    }
                    c => o.push(c),
                }
            }
            o
        };
        let num = |v: f64| {
            if v.is_finite() {
                format!("{}", (v * 1e4).round() / 1e4)
            } else {
                "0".into()
            }
        };
        let mut o = String::from("{\"fonts\":[");
        o.push_str(
            &fonts
                .iter()
                .map(|f| format!("\"{}\"", esc(f)))
                .collect::<Vec<_>>()
                .join(","),
        );
        let _ = write!(
            o,
            "],\"width\":{},\"height\":{},\"lines\":[",
            num(self.width),
            num(self.height)
        );
        // Glyphs come line by line: each line's are the next run of them.
        let mut rest = &self.glyphs[..];
        for line in 0..self.lines {
            let n = rest.iter().take_while(|g| g.line == line).count();
            let (glyphs, after) = rest.split_at(n);
            rest = after;
            if line > 0 {
                o.push(',');
            }
            let baseline = self.baselines.get(line).copied().unwrap_or(0.0);
            let _ = write!(o, "{{\"baseline\":{},\"glyphs\":[", num(baseline));
            for (k, g) in glyphs.iter().enumerate() {
                if k > 0 {
                    o.push(',');
                }
                let _ = write!(
                    o,
                    "{{\"font\":{},\"glyph\":{},\"cluster\":{},\"x\":{},\"y\":{},\"advance\":{},\"level\":{}}}",
                    g.font, g.glyph.0, g.cluster, num(g.x), num(g.y), num(g.advance), g.level
                );
            }
            o.push_str("]}");
        }
        o.push_str("]}");
        o
    }
}

/// Where text may break between lines (UAX #14, unicode-linebreak, Unicode 15.0): the byte
/// offsets after which a line may end, the end of the text included. [`layout`] breaks at
/// these where a line is full, except inside a cluster the shaper joined; a mandatory break
/// (a newline) always breaks. Scripts written without spaces (Thai, Lao, Khmer, Myanmar) get no
/// opportunity inside their words: there is no dictionary.
///
/// ```
/// use casteljau::text::line_breaks;
///
/// // After spaces and hyphens, between ideographs, never before closing punctuation.
/// assert_eq!(line_breaks("well-known (yes)!"), [5, 11, 17]);
/// assert_eq!(line_breaks("中文。"), [3, 9]);
/// ```
pub fn line_breaks(text: &str) -> Vec<usize> {
    unicode_linebreak::linebreaks(text)
        .map(|(i, _)| i)
        .collect()
}

/// The text's paragraphs, split at UAX #9's paragraph separators (LF, CR, CR LF, U+0085,
/// U+2029): each with its byte offset, the separator left out. The other mandatory breaks
/// (U+2028, vertical tab, form feed) end lines inside a paragraph, whose bidi they share.
fn paragraphs(text: &str) -> Vec<(usize, &str)> {
    const SEPARATORS: [char; 4] = ['\n', '\r', '\u{85}', '\u{2029}'];
    let mut out = Vec::new();
    let mut start = 0;
    for (i, op) in unicode_linebreak::linebreaks(text) {
        if op == unicode_linebreak::BreakOpportunity::Mandatory && text[..i].ends_with(SEPARATORS) {
            let p = &text[start..i];
            let p = p.strip_suffix("\r\n").unwrap_or(p);
            let p = p.strip_suffix(SEPARATORS).unwrap_or(p);
            out.push((start, p));
            start = i;
        }
    }
    // A text ending in a separator has an empty last paragraph, a line of its own.
    if start < text.len() || text.is_empty() || text.ends_with(SEPARATORS) {
        out.push((start, &text[start..]));
    }
    out
}

/// Whether a character is an explicit bidi formatting character (embedding, override,
/// isolate, or their terminators).
fn is_explicit_bidi(c: char) -> bool {
    matches!(c, '\u{202A}'..='\u{202E}' | '\u{2066}'..='\u{2069}')
}

/// How many explicit embeddings, overrides and isolates of `text` overflow UAX #9's depth of
/// 125 (rules X1–X8, per paragraph): the ones the bidi algorithm ignores.
fn overflowing_embeddings(text: &str) -> usize {
    const MAX_DEPTH: u8 = 125;
    let mut ignored = 0;
    for (_, para) in paragraphs(text) {
        let base = unicode_bidi::ParagraphBidiInfo::new(para, None)
            .paragraph_level
            .number();
        // The levels pushed (and whether each is an isolate), the overflowing openers still
        // open, and the overflowing isolates among them.
        let mut stack: Vec<(u8, bool)> = vec![(base, false)];
        let (mut over_isolates, mut over_embeddings) = (0usize, 0usize);
        for c in para.chars() {
            let top = stack.last().map_or(base, |s| s.0);
            let (rtl, isolate) = match c {
                '\u{202B}' | '\u{202E}' => (true, false),
                '\u{202A}' | '\u{202D}' => (false, false),
                '\u{2067}' | '\u{2068}' => (true, true),
                '\u{2066}' => (false, true),
                '\u{202C}' => {
                    if over_isolates == 0 {
                        if over_embeddings > 0 {
                            over_embeddings -= 1;
                        } else if stack.len() > 1 && !stack.last().is_some_and(|s| s.1) {
                            stack.pop();
                        }
                    }
                    continue;
                }
                '\u{2069}' => {
                    if over_isolates > 0 {
                        over_isolates -= 1;
                    } else if stack.iter().skip(1).any(|s| s.1) {
                        over_embeddings = 0;
                        while stack.pop().is_some_and(|s| !s.1) {}
                    }
                    continue;
                }
                _ => continue,
            };
            let next = if rtl { (top + 1) | 1 } else { (top + 2) & !1 };
            if next <= MAX_DEPTH && over_isolates == 0 && over_embeddings == 0 {
                stack.push((next, isolate));
            } else {
                ignored += 1;
                if isolate {
                    over_isolates += 1;
                } else if over_isolates == 0 {
                    over_embeddings += 1;
                }
            }
        }
    }
    ignored
}

/// Where a glyph's pen lands: the whole pixel and the sub-pixel phase (in
/// `1/SUBPIXEL_STEPS` px) of `(px, py)`. A hinted font's glyphs are fitted to whole pixels, so
/// they land on whole pixel rows, and with [`HintTarget::Normal`] on whole columns too.
fn pen_phase(font: &Font, px: f64, py: f64) -> (i64, i64, u8, u8) {
    let steps = SUBPIXEL_STEPS as f64;
    let (hinting, target) = font.hinting();
    let phase = |v: f64, snap: bool| -> (i64, u8) {
        if snap {
            return (v.round() as i64, 0);
        }
        let i = v.floor();
        let f = ((v - i) * steps).round();
        // A phase that rounds up to a whole pixel moves to the next pixel's phase 0.
        if f >= steps {
            (i as i64 + 1, 0)
        } else {
            (i as i64, f as u8)
        }
    };
    let hinted = hinting != Hinting::None;
    let (ix, fx) = phase(px, hinted && target == HintTarget::Normal);
    let (iy, fy) = phase(py, hinted);
    (ix, iy, fx, fy)
}

/// Draw `g` in colour, when its font has colour data for it: whether it was drawn so.
fn draw_color(
    target: &mut Pixmap,
    font: &Font,
    g: &PlacedGlyph,
    size: f64,
    (ix, iy, fx, fy): (i64, i64, u8, u8),
    color: Color,
    cache: &mut GlyphCache,
) -> bool {
    let Some(cg) = cache.get_color(font, g.font, g.glyph, size, fx, fy, color) else {
        return false;
    };
    let (x, y) = (ix + cg.left as i64, iy + cg.top as i64);
    if let (Ok(x), Ok(y)) = (i32::try_from(x), i32::try_from(y)) {
        let paint = crate::paint::PixmapPaint::default();
        // Whole-pixel placement: each pixel is the image's own.
        let _ = target.draw_pixmap(
            x,
            y,
            &cg.pixmap,
            &paint,
            &crate::geom::Affine::IDENTITY,
            None,
        );
    }
    true
}

/// Draw a layout into a pixmap with its top-left at `(ox, oy)`, rasterizing glyphs through
/// `cache`. Glyphs with colour data (emoji) are drawn in their own colours
/// ([`Font::color_glyph`]), `color` standing for the text colour in their palettes.
#[allow(clippy::too_many_arguments)] // each is a separate input of the draw; none is optional
pub fn draw(
    target: &mut Pixmap,
    fonts: &[Font],
    layout: &Layout,
    size: f64,
    origin: (f64, f64),
    color: Color,
    blend: BlendSpace,
    cache: &mut GlyphCache,
) -> Result<(), crate::font::FontError> {
    draw_glyphs(
        target,
        fonts,
        layout,
        size,
        origin,
        color,
        cache,
        |t, font, g, (x, y, fx, fy), c| {
            let bm = c.get(font, g.font, g.glyph, size, fx, fy)?;
            if bm.width > 0 {
                let (left, top) = (x + bm.left as i64, y + bm.top as i64);
                t.draw_coverage(&bm.data, bm.width, bm.height, left, top, color, blend);
            }
            Ok(())
        },
    )
}

/// [`draw`] for an LCD display whose sub-pixels are in `order`: each glyph's coverage per
/// colour channel ([`Font::rasterize_lcd`]), composited channel by channel.
#[allow(clippy::too_many_arguments)] // draw's inputs and the order
pub fn draw_lcd(
    target: &mut Pixmap,
    fonts: &[Font],
    layout: &Layout,
    size: f64,
    origin: (f64, f64),
    color: Color,
    blend: BlendSpace,
    order: Subpixel,
    cache: &mut GlyphCache,
) -> Result<(), crate::font::FontError> {
    draw_glyphs(
        target,
        fonts,
        layout,
        size,
        origin,
        color,
        cache,
        |t, font, g, (x, y, fx, fy), c| {
            let bm = c.get_lcd(font, g.font, g.glyph, size, fx, fy, order)?;
            if bm.width > 0 {
                let (left, top) = (x + bm.left as i64, y + bm.top as i64);
                t.draw_lcd_coverage(&bm.data, bm.width, bm.height, left, top, color, blend);
            }
            Ok(())
        },
    )
}

/// Every glyph of a layout at its pen position (whole pixel and phase, [`pen_phase`]): in
/// colour where its font has colour data for it, else through `coverage`.
#[allow(clippy::too_many_arguments)] // draw's inputs and the coverage drawing
fn draw_glyphs(
    target: &mut Pixmap,
    fonts: &[Font],
    layout: &Layout,
    size: f64,
    (ox, oy): (f64, f64),
    color: Color,
    cache: &mut GlyphCache,
    mut coverage: impl FnMut(
        &mut Pixmap,
        &Font,
        &PlacedGlyph,
        (i64, i64, u8, u8),
        &mut GlyphCache,
    ) -> Result<(), crate::font::FontError>,
) -> Result<(), crate::font::FontError> {
    for g in &layout.glyphs {
        let font = &fonts[g.font];
        let pen = pen_phase(font, ox + g.x, oy + g.y);
        if !draw_color(target, font, g, size, pen, color, cache) {
            coverage(target, font, g, pen, cache)?;
        }
    }
    Ok(())
}

/// How [`render`] draws: colours, padding and image width.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderStyle {
    /// Text colour. Default: black.
    pub color: Color,
    /// Background. Default: white.
    pub background: Color,
    /// Space around the text, pixels. Default: 16.
    pub padding: u32,
    /// Image width; the text wraps at the width less the padding. Default: fit the text.
    pub width: Option<u32>,
    /// Compositing space. Default: the sRGB-encoded values.
    pub blend: BlendSpace,
    /// Sub-pixel (LCD) rendering for a display with this order of sub-pixels. Default: none
    /// (grayscale coverage).
    pub subpixel: Option<Subpixel>,
    /// The `CPAL` palette colour glyphs are drawn with. Default: 0, the font's first.
    pub palette: u16,
}

impl Default for RenderStyle {
    fn default() -> Self {
        RenderStyle {
            color: Color::BLACK,
            background: Color::WHITE,
            padding: 16,
            width: None,
            blend: BlendSpace::Srgb,
            subpixel: None,
            palette: 0,
        }
    }
}

/// Why text could not be rendered.
#[derive(Clone, Debug, PartialEq)]
pub enum RenderError {
    /// Layout failed.
    Text(TextError),
    /// A glyph failed.
    Font(crate::font::FontError),
    /// The image would be empty or too large.
    Raster(crate::raster::RasterError),
}

impl fmt::Display for RenderError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RenderError::Text(e) => e.fmt(f),
            RenderError::Font(e) => e.fmt(f),
            RenderError::Raster(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for RenderError {}

/// Lay out and draw text into a new pixmap sized to it (plus padding) or to `style.width`.
/// `options.wrap_width` is replaced by the width less the padding when `style.width` is set.
/// Returns the image and the layout (whose `missing` lists characters no font has).
pub fn render(
    fonts: &[Font],
    text: &str,
    options: &TextOptions,
    style: &RenderStyle,
) -> Result<(Pixmap, Layout), RenderError> {
    let pad = style.padding as f64;
    let mut opts = options.clone();
    if let Some(w) = style.width {
        if w as f64 <= 2.0 * pad {
            return Err(RenderError::Text(TextError::InvalidOption(
                "width (it leaves no room inside the padding)",
            )));
        }
        opts.wrap_width = Some(w as f64 - 2.0 * pad);
    }
    let lay = layout(fonts, text, &opts).map_err(RenderError::Text)?;
    let w = style
        .width
        .map_or((lay.width + 2.0 * pad).ceil(), |w| w as f64);
    let h = (lay.height + 2.0 * pad).ceil();
    let too_large = crate::raster::RasterError::TooLarge {
        width: w as u64,
        height: h as u64,
    };
    if !(w >= 1.0 && h >= 1.0 && w <= u32::MAX as f64 && h <= u32::MAX as f64) {
        return Err(RenderError::Raster(too_large));
    }
    let mut img = Pixmap::new(w as u32, h as u32).map_err(RenderError::Raster)?;
    img.fill(style.background);
    let mut cache = GlyphCache::new();
    cache.set_palette(style.palette);
    let (size, origin, color, blend) = (opts.size, (pad, pad), style.color, style.blend);
    match style.subpixel {
        None => draw(
            &mut img, fonts, &lay, size, origin, color, blend, &mut cache,
        ),
        Some(order) => draw_lcd(
            &mut img, fonts, &lay, size, origin, color, blend, order, &mut cache,
        ),
    }
    .map_err(RenderError::Font)?;
    Ok((img, lay))
}
