//! Fonts: faces read by skrifa / read-fonts (fontations), TrueType (quadratic) and CFF/CFF2
//! (cubic) outlines, collections, variable fonts, metrics, hinting, and glyph rasterization.
//!
//! # Units
//! Metrics from [`Font`] are in font units (y-up, as the font stores them) unless the method
//! takes a pixel size. Glyph bitmaps and outlines in pixels are y-down with the pen origin at
//! `(0, 0)`: a bitmap's `left` and `top` locate its top-left pixel corner relative to the origin,
//! so a glyph sitting on the baseline has a negative `top`.
//!
//! # Untrusted fonts
//! Fonts are untrusted input. Parsing, outline decoding (depth-limited by read-fonts for
//! composites and subroutines), hinting and rasterization never panic; a malformed glyph whose
//! outline stops midway gives [`FontError::MalformedGlyph`], never a partial picture, and
//! hinting instructions that fail give the unhinted glyph.
//!
//! read-fonts and harfrust report malformed tables as errors. The calls that interpret a font's
//! tables still go through `guarded` (decoding an outline, hinting, shaping), which would turn
//! a panic into an error: none has been seen on the mutated-font fuzz (`docs/robustness.md`).
//! A panic's message would go to the panic hook, and under `panic = "abort"` nothing can be
//! caught.
//!
//! # Example
//! ```
//! use casteljau::font::Font;
//!
//! let font = Font::default_font(); // DejaVu Sans, embedded
//! let g = font.glyph_id('H').expect("DejaVu Sans has an H");
//! assert_eq!(font.units_per_em(), 2048);
//!
//! // 8-bit linear coverage at 32 px per em, the pen origin at (0, 0), y down: the glyph sits on
//! // the baseline, so its top is negative and its bottom row ends at y = 0.
//! let bitmap = font.rasterize(g, 32.0)?;
//! assert!(bitmap.top < 0);
//! assert_eq!(bitmap.top + bitmap.height as i32, 0);
//! // H's stems are solid: some pixel is fully covered.
//! assert!(bitmap.data.contains(&255));
//! // The advance in pixels at that size.
//! assert!((font.advance_px(g, 32.0) - 24.06).abs() < 0.01);
//! # Ok::<(), casteljau::font::FontError>(())
//! ```

mod color;
mod glyph;
mod hinting;
mod lcd;
mod outline;

pub use color::{ColorFormat, ColorGlyph, ColorOptions, MAX_PAINT_OPERATIONS};
pub use glyph::GlyphBitmap;
pub use hinting::{HintTarget, Hinting};
pub use lcd::{lcd_filter, LcdBitmap, Subpixel, LCD_FILTER};
pub use outline::{decode_outline, glyph_path, Outline, Verb};

use core::fmt;
use skrifa::raw::types::NameId;
use skrifa::Tag;
use std::sync::Arc;

/// A glyph's index in its font.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct GlyphId(pub u16);

impl From<GlyphId> for skrifa::GlyphId {
    fn from(g: GlyphId) -> Self {
        skrifa::GlyphId::new(g.0 as u32)
    }
}

/// The font every command uses when given none: DejaVu Sans (Bitstream Vera licence, see
/// `fonts/DejaVuSans-LICENSE.txt`), embedded in the library.
pub static DEFAULT_FONT: &[u8] = include_bytes!("../../fonts/DejaVuSans.ttf");

/// `f`, a call into read-fonts, skrifa or harfrust with a font's data, or `None` when it
/// panicked (see the module's notes on untrusted fonts). Nothing of the call's state outlives
/// it: a panic leaves only the caller's buffers, which the caller drops.
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> Option<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).ok()
}

/// Why a font could not be used.
#[derive(Clone, Debug, PartialEq)]
pub enum FontError {
    /// The data is not a font, or is truncated or malformed (read-fonts' reason).
    Parse(String),
    /// The face index is past the last face of the collection.
    FaceIndexOutOfRange {
        /// The index asked for.
        index: u32,
        /// How many faces the file holds.
        count: u32,
    },
    /// The font has no outlines (no `glyf`, `CFF ` or `CFF2` table) and no colour bitmaps.
    NoOutlines,
    /// A variation axis the font does not have.
    UnknownAxis(String),
    /// A named instance the font does not have.
    UnknownInstance(String),
    /// The font is not variable but variations were asked for.
    NotVariable,
    /// A pixel size that is not finite and positive, or is too large.
    InvalidSize(f64),
    /// A glyph outline is malformed (it stopped part-way, or has non-finite points).
    MalformedGlyph(u16),
    /// The glyph bitmap would be too large to allocate.
    TooLarge,
}

impl fmt::Display for FontError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FontError::Parse(e) => write!(f, "not a usable font: {e}"),
            FontError::FaceIndexOutOfRange { index, count } => {
                write!(
                    f,
                    "face index {index} is out of range: the file has {count} face(s)"
                )
            }
            FontError::NoOutlines => {
                write!(f, "the font has no outlines and no colour bitmaps")
            }
            FontError::UnknownAxis(t) => write!(f, "the font has no variation axis '{t}'"),
            FontError::UnknownInstance(n) => write!(f, "the font has no named instance '{n}'"),
            FontError::NotVariable => write!(f, "the font is not a variable font"),
            FontError::InvalidSize(px) => write!(f, "invalid pixel size {px}"),
            FontError::MalformedGlyph(g) => write!(f, "glyph {g} has a malformed outline"),
            FontError::TooLarge => write!(f, "the glyph bitmap would be too large"),
        }
    }
}

impl std::error::Error for FontError {}

/// The largest pixels-per-em accepted by [`Font::rasterize`].
pub const MAX_PX_PER_EM: f64 = 10_000.0;

/// The kind of outlines a face has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OutlineFormat {
    /// TrueType `glyf`: quadratic.
    TrueType,
    /// `CFF `: cubic.
    Cff,
    /// `CFF2`: cubic, variable.
    Cff2,
    /// No outlines: every glyph is a colour bitmap (`CBDT` or `sbix`), drawn with
    /// [`Font::color_glyph`].
    Bitmap,
}

impl fmt::Display for OutlineFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            OutlineFormat::TrueType => "TrueType",
            OutlineFormat::Cff => "CFF",
            OutlineFormat::Cff2 => "CFF2",
            OutlineFormat::Bitmap => "bitmap",
        })
    }
}

/// A variation axis.
#[derive(Clone, Debug, PartialEq)]
pub struct Axis {
    /// Four-letter tag, e.g. `wght`.
    pub tag: String,
    /// Smallest value.
    pub min: f32,
    /// Default value.
    pub default: f32,
    /// Largest value.
    pub max: f32,
    /// The axis name from the `name` table, when there is one.
    pub name: Option<String>,
}

/// A named instance of a variable font: a name and a value for every axis.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedInstance {
    /// The instance's subfamily name, e.g. "Bold".
    pub name: String,
    /// One value per axis, in axis order.
    pub coords: Vec<f32>,
}

/// One face of a font file, at one variation, ready to shape and rasterize.
///
/// The font holds its file's bytes: [`Font::from_bytes`] copies them, [`Font::from_vec`] and
/// [`Font::from_static`] do not. Clones share the bytes, the tables read so far and the outlines
/// decoded so far.
#[derive(Clone)]
pub struct Font {
    font: skrifa::Font,
    /// Its face in the file.
    face_index: u32,
    format: OutlineFormat,
    /// The user coordinates set so far, in the order they were set.
    variations: Vec<(Tag, f32)>,
    /// The TrueType outlines' decoder (for a `glyf` font).
    glyf: Option<Arc<outline::GlyfDecoder>>,
    /// The CFF subfonts read so far, at the current variation.
    subfonts: Arc<outline::SubfontCache>,
    /// Outlines decoded so far at the current variation (shared by clones until one of them
    /// changes its variation).
    outlines: Arc<outline::OutlineCache>,
    /// Hinting, and the hinted outlines per size.
    hinting: hinting::HintState,
    /// Colour glyphs that failed to draw (drawn as outlines).
    color_failures: Arc<std::sync::atomic::AtomicUsize>,
    /// Whether the font has any colour data (`COLR`, `SVG `, bitmap strikes).
    has_color: bool,
}

impl fmt::Debug for Font {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Font")
            .field("family", &self.family_name())
            .field("format", &self.format)
            .finish()
    }
}

impl Font {
    /// Parse face `face_index` of a font file or collection, copying the bytes.
    ///
    /// ```
    /// use casteljau::font::{Font, FontError, OutlineFormat};
    ///
    /// let data = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fonts/NotoMono+Cantarell.ttc"))?;
    /// assert_eq!(Font::face_count(&data)?, 2);
    /// let cantarell = Font::from_bytes(&data, 1)?;
    /// assert_eq!(cantarell.outline_format(), OutlineFormat::Cff);
    /// assert!(matches!(Font::from_bytes(&data, 2), Err(FontError::FaceIndexOutOfRange { .. })));
    /// assert!(Font::from_bytes(b"not a font", 0).is_err());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_bytes(data: &[u8], face_index: u32) -> Result<Font, FontError> {
        Font::from_vec(data.to_vec(), face_index)
    }

    /// [`Font::from_bytes`] taking the bytes, without a copy.
    ///
    /// ```
    /// use casteljau::font::Font;
    ///
    /// let data = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fonts/DejaVuSans.ttf"))?;
    /// let font = Font::from_vec(data, 0)?;
    /// assert_eq!(font.family_name().as_deref(), Some("DejaVu Sans"));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_vec(data: Vec<u8>, face_index: u32) -> Result<Font, FontError> {
        Font::check_index(&data, face_index)?;
        Font::from_blob(skrifa::font::Blob::from(data), face_index)
    }

    /// [`Font::from_bytes`] on shared bytes, without a copy: the faces of one collection, or a
    /// font a font database holds, can share one buffer.
    ///
    /// ```
    /// use casteljau::font::Font;
    /// use std::sync::Arc;
    ///
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/fonts/NotoMono+Cantarell.ttc");
    /// let data: Arc<Vec<u8>> = Arc::new(std::fs::read(path)?);
    /// let mono = Font::from_shared(data.clone(), 0)?;
    /// let cantarell = Font::from_shared(data, 1)?;
    /// assert_eq!(mono.bytes().as_ptr(), cantarell.bytes().as_ptr());
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn from_shared(
        data: std::sync::Arc<dyn AsRef<[u8]> + Send + Sync>,
        face_index: u32,
    ) -> Result<Font, FontError> {
        Font::check_index((*data).as_ref(), face_index)?;
        Font::from_blob(skrifa::font::Blob::Shared(data), face_index)
    }

    /// [`Font::from_bytes`] on bytes that live for the whole program, without a copy.
    pub fn from_static(data: &'static [u8], face_index: u32) -> Result<Font, FontError> {
        Font::check_index(data, face_index)?;
        Font::from_blob(skrifa::font::Blob::from(data), face_index)
    }

    fn check_index(data: &[u8], face_index: u32) -> Result<(), FontError> {
        let count = Font::face_count(data)?;
        if face_index >= count {
            return Err(FontError::FaceIndexOutOfRange {
                index: face_index,
                count,
            });
        }
        Ok(())
    }

    fn from_blob(blob: skrifa::font::Blob, face_index: u32) -> Result<Font, FontError> {
        let font = guarded(|| skrifa::Font::new(blob, face_index))
            .flatten()
            .ok_or_else(|| FontError::Parse("malformed tables".into()))?;
        let format = match font.outline_glyphs().underlying_source() {
            Some(skrifa::OutlineSource::Glyf) => OutlineFormat::TrueType,
            Some(skrifa::OutlineSource::Cff) => OutlineFormat::Cff,
            Some(skrifa::OutlineSource::Cff2) => OutlineFormat::Cff2,
            _ if !font.bitmap_strikes().is_empty() => OutlineFormat::Bitmap,
            _ => return Err(FontError::NoOutlines),
        };
        let glyf = match format {
            OutlineFormat::TrueType => {
                Some(Arc::new(outline::GlyfDecoder::new(&font, face_index)?))
            }
            _ => None,
        };
        let has_color = {
            use skrifa::raw::TableProvider;
            !font.color_glyphs().is_empty()
                || !font.bitmap_strikes().is_empty()
                || font.tables().svg().is_ok()
        };
        Ok(Font {
            has_color,
            glyf,
            subfonts: Default::default(),
            font,
            face_index,
            format,
            variations: Vec::new(),
            outlines: Default::default(),
            hinting: Default::default(),
            color_failures: Default::default(),
        })
    }

    /// The embedded default font, DejaVu Sans.
    pub fn default_font() -> Font {
        Font::from_static(DEFAULT_FONT, 0).expect("the embedded font parses")
    }

    /// How many faces a font file holds (1 for a plain font file), or an error for data that
    /// is not a font.
    pub fn face_count(data: &[u8]) -> Result<u32, FontError> {
        match skrifa::raw::FileRef::new(data) {
            Ok(skrifa::raw::FileRef::Font(_)) => Ok(1),
            Ok(skrifa::raw::FileRef::Collection(c)) => Ok(c.len()),
            Err(e) => Err(FontError::Parse(e.to_string())),
        }
    }

    /// The underlying skrifa font, at the variation set.
    pub fn skrifa_font(&self) -> &skrifa::Font {
        &self.font
    }

    /// The bytes of the font's file.
    pub fn bytes(&self) -> &[u8] {
        match self.font.source() {
            skrifa::font::Source::Blob(b) => b.as_ref(),
            // Fonts are made from bytes only (`from_blob`).
            skrifa::font::Source::TableFunction(_) => &[],
        }
    }

    /// The face's index in its file (0 for a file that is not a collection).
    pub fn face_index(&self) -> u32 {
        self.face_index
    }

    /// The outline format.
    pub fn outline_format(&self) -> OutlineFormat {
        self.format
    }

    /// The glyph for a character, or `None` when the font does not map it.
    pub fn glyph_id(&self, c: char) -> Option<GlyphId> {
        let g = self.font.charmap().map_unicode(c)?.to_u32();
        (g != 0).then(|| GlyphId(g.min(u16::MAX as u32) as u16))
    }

    /// Units per em.
    pub fn units_per_em(&self) -> u16 {
        self.font.units_per_em()
    }
    fn line(&self) -> skrifa::font::metrics::LineBox {
        self.font.metrics().h_line().unwrap_or_default()
    }
    /// Ascender, font units (positive, above the baseline), with variations applied (`MVAR`).
    pub fn ascender(&self) -> i16 {
        round_i16(self.line().ascender.to_f64())
    }
    /// Descender, font units (negative, below the baseline).
    pub fn descender(&self) -> i16 {
        round_i16(self.line().descender.to_f64())
    }
    /// Line gap, font units.
    pub fn line_gap(&self) -> i16 {
        round_i16(self.line().line_gap.to_f64())
    }
    /// Number of glyphs.
    pub fn glyph_count(&self) -> u16 {
        self.font.num_glyphs().min(u16::MAX as u32) as u16
    }
    /// Horizontal advance of a glyph, font units (with variations applied).
    pub fn advance(&self, glyph: GlyphId) -> f32 {
        guarded(|| self.font.glyph_metrics().h_advance(glyph.into())).unwrap_or(0.0)
    }
    /// Horizontal advance of a glyph in pixels at `px_per_em`.
    pub fn advance_px(&self, glyph: GlyphId, px_per_em: f64) -> f64 {
        self.advance(glyph) as f64 * px_per_em / self.units_per_em().max(1) as f64
    }
    /// Bounding box of a glyph's outline (its points, control points included), font units,
    /// y-up: `(x_min, y_min, x_max, y_max)`, or `None` for a glyph with no outline.
    pub fn glyph_bounds(&self, glyph: GlyphId) -> Option<(f32, f32, f32, f32)> {
        let o = self.outlines.get(self, glyph).ok()??;
        Some(o.bounds)
    }

    /// The family name, when the `name` table has one.
    pub fn family_name(&self) -> Option<String> {
        self.name(NameId::TYPOGRAPHIC_FAMILY_NAME.to_u16())
            .or_else(|| self.name(NameId::FAMILY_NAME.to_u16()))
    }
    /// The style (subfamily) name.
    pub fn style_name(&self) -> Option<String> {
        self.name(NameId::TYPOGRAPHIC_SUBFAMILY_NAME.to_u16())
            .or_else(|| self.name(NameId::SUBFAMILY_NAME.to_u16()))
    }

    /// A name-table entry as text (the English one, or the first).
    pub fn name(&self, id: u16) -> Option<String> {
        let n = self.font.names().get(NameId::new(id))?.english_or_first()?;
        let s: String = n.name().chars().collect();
        (!s.is_empty()).then_some(s)
    }

    /// The variation axes.
    pub fn axes(&self) -> Vec<Axis> {
        self.font
            .axes()
            .iter()
            .map(|a| Axis {
                tag: tag_string(a.tag()),
                min: a.min_value(),
                default: a.default_value(),
                max: a.max_value(),
                name: self.name(a.name().to_u16()),
            })
            .collect()
    }

    /// Set an axis value (`wght`, 700.0). Values outside the axis range are clamped, as the
    /// OpenType specification requires.
    pub fn set_variation(&mut self, tag: &str, value: f32) -> Result<(), FontError> {
        if self.font.axes().is_empty() {
            return Err(FontError::NotVariable);
        }
        let t = parse_tag(tag).ok_or_else(|| FontError::UnknownAxis(tag.to_string()))?;
        if !value.is_finite() {
            return Err(FontError::UnknownAxis(format!("{tag}={value}")));
        }
        if self.font.axes().get_by_tag(t).is_none() {
            return Err(FontError::UnknownAxis(tag.to_string()));
        }
        self.variations.retain(|v| v.0 != t);
        self.variations.push((t, value));
        let font = guarded(|| {
            self.font
                .instance_builder()
                .variations(self.variations.iter())
                .build()
        })
        .ok_or_else(|| FontError::Parse("malformed variation tables".into()))?;
        self.set_instance(font);
        Ok(())
    }

    /// The font moved to another instance: the decoded outlines and the hinted sizes belong to
    /// the old one.
    fn set_instance(&mut self, font: skrifa::Font) {
        self.font = font;
        self.subfonts = Default::default();
        self.outlines = Default::default();
        self.hinting = self.hinting.cleared();
    }

    /// The user coordinates set with [`Font::set_variation`], in the order they were set.
    pub fn variations(&self) -> Vec<(String, f32)> {
        self.variations
            .iter()
            .map(|&(t, v)| (tag_string(t), v))
            .collect()
    }

    /// Set several axes from text such as `wght=700,wdth=90`.
    pub fn set_variations_str(&mut self, spec: &str) -> Result<(), FontError> {
        for part in spec.split(',').map(str::trim).filter(|s| !s.is_empty()) {
            let (tag, value) = part
                .split_once('=')
                .ok_or_else(|| FontError::UnknownAxis(part.to_string()))?;
            let v: f32 = value
                .trim()
                .parse()
                .map_err(|_| FontError::UnknownAxis(part.to_string()))?;
            self.set_variation(tag.trim(), v)?;
        }
        Ok(())
    }

    /// The named instances from the `fvar` table.
    pub fn named_instances(&self) -> Vec<NamedInstance> {
        self.font
            .named_instances()
            .iter()
            .enumerate()
            .map(|(i, inst)| NamedInstance {
                name: self
                    .name(inst.subfamily_name().to_u16())
                    .unwrap_or_else(|| format!("instance {i}")),
                coords: inst.user_coords().collect(),
            })
            .collect()
    }

    /// Select a named instance by name (case-insensitive).
    pub fn set_named_instance(&mut self, name: &str) -> Result<(), FontError> {
        let inst = self
            .named_instances()
            .into_iter()
            .find(|i| i.name.eq_ignore_ascii_case(name))
            .ok_or_else(|| FontError::UnknownInstance(name.to_string()))?;
        for (axis, v) in self.axes().iter().zip(inst.coords) {
            self.set_variation(&axis.tag, v)?;
        }
        Ok(())
    }
}

fn round_i16(v: f64) -> i16 {
    v.round().clamp(i16::MIN as f64, i16::MAX as f64) as i16
}

fn parse_tag(s: &str) -> Option<Tag> {
    let b = s.as_bytes();
    if b.is_empty() || b.len() > 4 || !b.iter().all(|c| c.is_ascii_graphic() || *c == b' ') {
        return None;
    }
    let mut t = [b' '; 4];
    t[..b.len()].copy_from_slice(b);
    Some(Tag::new(&t))
}

fn tag_string(t: Tag) -> String {
    t.to_be_bytes()
        .iter()
        .map(|&c| c as char)
        .collect::<String>()
        .trim_end()
        .to_string()
}
