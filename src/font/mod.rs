//! Fonts: faces parsed by ttf-parser, TrueType (quadratic) and CFF/CFF2 (cubic) outlines,
//! collections, variable fonts, metrics, and glyph rasterization.
//!
//! # Units
//! Metrics from [`Font`] are in font units (y-up, as the font stores them) unless the method
//! takes a pixel size. Glyph bitmaps and outlines in pixels are y-down with the pen origin at
//! `(0, 0)`: a bitmap's `left` and `top` locate its top-left pixel corner relative to the origin,
//! so a glyph sitting on the baseline has a negative `top`.
//!
//! # Untrusted fonts
//! Fonts are untrusted input. Parsing, outline decoding (depth-limited by ttf-parser for
//! composites and subroutines) and rasterization never panic; a malformed glyph whose outline
//! stops midway gives [`FontError::MalformedGlyph`], never a partial picture.
//!
//! ttf-parser and rustybuzz panic on some malformed tables (a CFF2 charstring that pops an
//! empty stack indexes past its array; a chained-context lookup with a coverage missing
//! unwraps `None`). The calls that interpret a font's tables go through `guarded` (parsing
//! the face, decoding an outline, its bounds, an advance, setting a variation, shaping), which
//! catches such a panic and gives an error instead: a malformed glyph, a face that does not
//! parse, or [`crate::text::TextError::Shaping`]. The panic's message still goes to the panic
//! hook (the CLI's hook keeps quiet about these), and under `panic = "abort"` nothing can be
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

mod glyph;
mod outline;

pub use glyph::GlyphBitmap;
pub use outline::{decode_outline, glyph_path, Outline, Verb};
pub use ttf_parser::GlyphId;

use core::fmt;
use ttf_parser::Tag;

/// The font every command uses when given none: DejaVu Sans (Bitstream Vera licence, see
/// `fonts/DejaVuSans-LICENSE.txt`), embedded in the library.
pub static DEFAULT_FONT: &[u8] = include_bytes!("../../fonts/DejaVuSans.ttf");

/// `f`, a call into ttf-parser or rustybuzz with a font's data, or `None` when it panicked
/// (see the module's notes on untrusted fonts). Nothing of the call's state outlives it: a
/// panic leaves only the caller's buffers, which the caller drops.
pub(crate) fn guarded<T>(f: impl FnOnce() -> T) -> Option<T> {
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)).ok()
}

/// Why a font could not be used.
#[derive(Clone, Debug, PartialEq)]
pub enum FontError {
    /// The data is not a font, or is truncated or malformed (ttf-parser's reason).
    Parse(String),
    /// The face index is past the last face of the collection.
    FaceIndexOutOfRange {
        /// The index asked for.
        index: u32,
        /// How many faces the file holds.
        count: u32,
    },
    /// The font has no outlines (no `glyf`, `CFF ` or `CFF2` table): a bitmap-only font.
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
                write!(
                    f,
                    "the font has no outlines (bitmap-only fonts are not supported)"
                )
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
}

impl fmt::Display for OutlineFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            OutlineFormat::TrueType => "TrueType",
            OutlineFormat::Cff => "CFF",
            OutlineFormat::Cff2 => "CFF2",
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

/// One face of a font file, ready to shape and rasterize. Borrows the file's bytes.
#[derive(Clone)]
pub struct Font<'a> {
    face: rustybuzz::Face<'a>,
    format: OutlineFormat,
    /// Outlines decoded so far at the current variation (shared by clones until one of them
    /// changes its variation).
    outlines: std::sync::Arc<outline::OutlineCache>,
}

impl fmt::Debug for Font<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Font")
            .field("family", &self.family_name())
            .field("format", &self.format)
            .finish()
    }
}

impl<'a> Font<'a> {
    /// Parse face `face_index` of a font file or collection. The font borrows `data`.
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
    pub fn from_bytes(data: &'a [u8], face_index: u32) -> Result<Font<'a>, FontError> {
        let count = ttf_parser::fonts_in_collection(data).unwrap_or(1);
        if face_index >= count {
            return Err(FontError::FaceIndexOutOfRange {
                index: face_index,
                count,
            });
        }
        let malformed = || FontError::Parse("malformed tables".into());
        let face = guarded(|| ttf_parser::Face::parse(data, face_index))
            .ok_or_else(malformed)?
            .map_err(|e| FontError::Parse(e.to_string()))?;
        let t = face.tables();
        let format = if t.glyf.is_some() {
            OutlineFormat::TrueType
        } else if t.cff.is_some() {
            OutlineFormat::Cff
        } else if t.cff2.is_some() {
            OutlineFormat::Cff2
        } else {
            return Err(FontError::NoOutlines);
        };
        Ok(Font {
            face: guarded(|| rustybuzz::Face::from_face(face)).ok_or_else(malformed)?,
            format,
            outlines: Default::default(),
        })
    }

    /// The embedded default font, DejaVu Sans.
    pub fn default_font() -> Font<'static> {
        Font::from_bytes(DEFAULT_FONT, 0).expect("the embedded font parses")
    }

    /// How many faces a font file holds (1 for a plain font file), or an error for data that
    /// is not a font.
    pub fn face_count(data: &[u8]) -> Result<u32, FontError> {
        match ttf_parser::fonts_in_collection(data) {
            Some(n) => Ok(n),
            None => ttf_parser::Face::parse(data, 0)
                .map(|_| 1)
                .map_err(|e| FontError::Parse(e.to_string())),
        }
    }

    /// The underlying ttf-parser face (with the variations set).
    pub fn face(&self) -> &ttf_parser::Face<'a> {
        &self.face
    }

    /// The shaping face.
    pub(crate) fn shaping_face(&self) -> &rustybuzz::Face<'a> {
        &self.face
    }

    /// The outline format.
    pub fn outline_format(&self) -> OutlineFormat {
        self.format
    }

    /// The glyph for a character, or `None` when the font does not map it.
    pub fn glyph_id(&self, c: char) -> Option<GlyphId> {
        self.face.glyph_index(c).filter(|g| g.0 != 0)
    }

    /// Units per em.
    pub fn units_per_em(&self) -> u16 {
        self.face().units_per_em()
    }
    /// Ascender, font units (positive, above the baseline).
    pub fn ascender(&self) -> i16 {
        self.face.ascender()
    }
    /// Descender, font units (negative, below the baseline).
    pub fn descender(&self) -> i16 {
        self.face.descender()
    }
    /// Line gap, font units.
    pub fn line_gap(&self) -> i16 {
        self.face.line_gap()
    }
    /// Number of glyphs.
    pub fn glyph_count(&self) -> u16 {
        self.face.number_of_glyphs()
    }
    /// Horizontal advance of a glyph, font units (with variations applied).
    pub fn advance(&self, glyph: GlyphId) -> f32 {
        guarded(|| self.face.glyph_hor_advance(glyph))
            .flatten()
            .unwrap_or(0) as f32
    }
    /// Horizontal advance of a glyph in pixels at `px_per_em`.
    pub fn advance_px(&self, glyph: GlyphId, px_per_em: f64) -> f64 {
        self.advance(glyph) as f64 * px_per_em / self.units_per_em().max(1) as f64
    }
    /// Bounding box of a glyph's outline, font units, y-up: `(x_min, y_min, x_max, y_max)`.
    pub fn glyph_bounds(&self, glyph: GlyphId) -> Option<(i16, i16, i16, i16)> {
        guarded(|| self.face.glyph_bounding_box(glyph))
            .flatten()
            .map(|r| (r.x_min, r.y_min, r.x_max, r.y_max))
    }

    /// The family name, when the `name` table has one.
    pub fn family_name(&self) -> Option<String> {
        self.name(ttf_parser::name_id::TYPOGRAPHIC_FAMILY)
            .or_else(|| self.name(ttf_parser::name_id::FAMILY))
    }
    /// The style (subfamily) name.
    pub fn style_name(&self) -> Option<String> {
        self.name(ttf_parser::name_id::TYPOGRAPHIC_SUBFAMILY)
            .or_else(|| self.name(ttf_parser::name_id::SUBFAMILY))
    }

    /// A name-table entry as text (the first Unicode one).
    pub fn name(&self, id: u16) -> Option<String> {
        self.face
            .names()
            .into_iter()
            .filter(|n| n.name_id == id && n.is_unicode())
            .find_map(|n| n.to_string())
    }

    /// The variation axes.
    pub fn axes(&self) -> Vec<Axis> {
        self.face
            .variation_axes()
            .into_iter()
            .map(|a| Axis {
                tag: tag_string(a.tag),
                min: a.min_value,
                default: a.def_value,
                max: a.max_value,
                name: self.name(a.name_id),
            })
            .collect()
    }

    /// Set an axis value (`wght`, 700.0). Values outside the axis range are clamped, as the
    /// OpenType specification requires. After a [`FontError::Parse`] from here (variation
    /// tables that make ttf-parser panic) the coordinates are unspecified.
    pub fn set_variation(&mut self, tag: &str, value: f32) -> Result<(), FontError> {
        if !self.face.is_variable() {
            return Err(FontError::NotVariable);
        }
        let t = parse_tag(tag).ok_or_else(|| FontError::UnknownAxis(tag.to_string()))?;
        if !value.is_finite() {
            return Err(FontError::UnknownAxis(format!("{tag}={value}")));
        }
        // ttf-parser accepts tags the font lacks, so check against the axes first.
        if !self.face.variation_axes().into_iter().any(|a| a.tag == t) {
            return Err(FontError::UnknownAxis(tag.to_string()));
        }
        // The cached outlines belong to the old coordinates.
        self.outlines = Default::default();
        // ttf-parser's `avar` mapping overflows on some malformed tables (a panic where
        // overflow is checked).
        guarded(|| self.face.set_variation(t, value))
            .ok_or_else(|| FontError::Parse("malformed variation tables (avar)".into()))?
            .ok_or_else(|| FontError::UnknownAxis(tag.to_string()))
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
        let Some(data) = self.face.raw_face().table(Tag::from_bytes(b"fvar")) else {
            return Vec::new();
        };
        let rd = |o: usize| -> Option<u16> {
            Some(u16::from_be_bytes([*data.get(o)?, *data.get(o + 1)?]))
        };
        let parse = || -> Option<Vec<NamedInstance>> {
            let axes_off = rd(4)? as usize;
            let (axis_count, axis_size) = (rd(8)? as usize, rd(10)? as usize);
            let (count, size) = (rd(12)? as usize, rd(14)? as usize);
            if size < 4 + 4 * axis_count {
                return None;
            }
            let start = axes_off + axis_count * axis_size;
            let mut out = Vec::new();
            for i in 0..count {
                let o = start + i * size;
                let name_id = rd(o)?;
                let mut coords = Vec::with_capacity(axis_count);
                for k in 0..axis_count {
                    let c = o + 4 + 4 * k;
                    let v = i32::from_be_bytes([
                        *data.get(c)?,
                        *data.get(c + 1)?,
                        *data.get(c + 2)?,
                        *data.get(c + 3)?,
                    ]);
                    coords.push(v as f32 / 65536.0);
                }
                let name = self
                    .name(name_id)
                    .unwrap_or_else(|| format!("instance {i}"));
                out.push(NamedInstance { name, coords });
            }
            Some(out)
        };
        parse().unwrap_or_default()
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

fn parse_tag(s: &str) -> Option<Tag> {
    let b = s.as_bytes();
    if b.is_empty() || b.len() > 4 || !b.iter().all(|c| c.is_ascii_graphic() || *c == b' ') {
        return None;
    }
    let mut t = [b' '; 4];
    t[..b.len()].copy_from_slice(b);
    Some(Tag::from_bytes(&t))
}

fn tag_string(t: Tag) -> String {
    t.to_bytes()
        .iter()
        .map(|&c| c as char)
        .collect::<String>()
        .trim_end()
        .to_string()
}
