//! Fonts found by family name and by the characters they cover: fontdb's database of the
//! system's fonts and of font folders, with CSS font matching for a family, weight and style,
//! and fallback chosen by coverage of a text's script runs.

use super::lines::{needs_glyph, script_runs};
use super::TextError;
use crate::font::{guarded, Font, FontError};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Font files read so far, shared by the faces opened from them.
type SharedFiles = Vec<(PathBuf, Arc<dyn AsRef<[u8]> + Send + Sync>)>;

/// The families a CSS generic family stands for in [`FontDatabase::query`], first to last:
/// the common ones of Linux, then of macOS and Windows.
pub const GENERIC_FAMILIES: [(&str, &[&str]); 4] = [
    (
        "sans-serif",
        &[
            "DejaVu Sans",
            "Noto Sans",
            "Liberation Sans",
            "Cantarell",
            "Helvetica",
            "Arial",
        ],
    ),
    (
        "serif",
        &[
            "DejaVu Serif",
            "Noto Serif",
            "Liberation Serif",
            "Times",
            "Times New Roman",
        ],
    ),
    (
        "monospace",
        &[
            "DejaVu Sans Mono",
            "Noto Sans Mono",
            "Noto Mono",
            "Liberation Mono",
            "Menlo",
            "Consolas",
            "Courier New",
        ],
    ),
    (
        "system-ui",
        &[
            "Cantarell",
            "Noto Sans",
            "DejaVu Sans",
            "Helvetica",
            "Segoe UI",
            "Arial",
        ],
    ),
];

/// The families of a CSS generic family name.
fn generic_family(name: &str) -> Option<&'static [&'static str]> {
    GENERIC_FAMILIES
        .iter()
        .find(|(g, _)| g.eq_ignore_ascii_case(name))
        .map(|(_, f)| *f)
}

/// The most fonts [`FontDatabase::fallback`] returns, however many scripts a text has (a text
/// of every assigned character would otherwise take hundreds, and each makes layout slower).
pub const MAX_FALLBACK_FONTS: usize = 64;

/// A face's slant, for [`FontDatabase::query`] and [`FontDatabase::fallback`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum FontStyle {
    /// Upright.
    #[default]
    Normal,
    /// Italic (an oblique face where the family has no italic, as CSS matches).
    Italic,
    /// Oblique (an italic face where the family has no oblique).
    Oblique,
}

impl From<FontStyle> for fontdb::Style {
    fn from(s: FontStyle) -> fontdb::Style {
        match s {
            FontStyle::Normal => fontdb::Style::Normal,
            FontStyle::Italic => fontdb::Style::Italic,
            FontStyle::Oblique => fontdb::Style::Oblique,
        }
    }
}

/// What [`FontDatabase::query`] and [`FontDatabase::fallback`] look for besides a family or
/// characters.
///
/// ```
/// use casteljau::text::{FontRequest, FontStyle};
///
/// // Bold italic, for Japanese text (Han characters from a Japanese face).
/// let r = FontRequest { weight: 700, style: FontStyle::Italic, language: Some("ja".into()) };
/// assert_eq!(FontRequest::default().weight, 400);
/// # let _ = r;
/// ```
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FontRequest {
    /// The weight, 1 to 1000: 400 regular (the default), 700 bold.
    pub weight: u16,
    /// The slant. Default: upright.
    pub style: FontStyle,
    /// The text's language (BCP 47), which picks among fonts that differ only in the region
    /// their Han characters are drawn for (`ja` the JP faces, `ko` KR, `zh-Hant` TC, `zh-HK` HK,
    /// other `zh` SC). Without one, text with kana is taken as Japanese, with Hangul as Korean,
    /// other Han as Simplified Chinese. Default: none.
    pub language: Option<String>,
}

impl Default for FontRequest {
    fn default() -> Self {
        FontRequest {
            weight: 400,
            style: FontStyle::Normal,
            language: None,
        }
    }
}

/// The region suffix of the CJK families (`Noto Sans CJK JP`, `Source Han Sans SC`) for a
/// language, or guessed from the text's kana and Hangul.
fn cjk_region(language: Option<&str>, text: &str) -> &'static str {
    let l = language.unwrap_or("").to_ascii_lowercase();
    let has = |r: std::ops::RangeInclusive<char>| text.chars().any(|c| r.contains(&c));
    if l.starts_with("ja") {
        "JP"
    } else if l.starts_with("ko") {
        "KR"
    } else if l.starts_with("zh") {
        if l.contains("hant") || l.ends_with("-tw") {
            "TC"
        } else if l.ends_with("-hk") || l.ends_with("-mo") {
            "HK"
        } else {
            "SC"
        }
    } else if has('\u{3040}'..='\u{30FF}') {
        "JP"
    } else if has('\u{AC00}'..='\u{D7AF}') || has('\u{1100}'..='\u{11FF}') {
        "KR"
    } else {
        "SC"
    }
}

/// A font found in a [`FontDatabase`], opened.
#[derive(Clone, Debug)]
pub struct FoundFont {
    /// The face, with its `wght` axis set to the weight asked for when it is variable.
    pub font: Font,
    /// The file it is in (`None` for font data loaded from memory).
    pub path: Option<PathBuf>,
    /// Its family name, as the database has it.
    pub family: String,
}

impl FoundFont {
    /// A name for the face: its file and face index (`/usr/share/fonts/x.ttc#1`), or its family
    /// for font data from memory.
    ///
    /// ```
    /// use casteljau::font::Font;
    /// use casteljau::text::{FontDatabase, FontRequest};
    ///
    /// let mut db = FontDatabase::new();
    /// db.load_font_data(Font::default_font().bytes().to_vec());
    /// let found = db.query("DejaVu Sans", &FontRequest::default())?;
    /// assert_eq!(found.name(), "DejaVu Sans#0");
    /// # Ok::<(), casteljau::text::TextError>(())
    /// ```
    pub fn name(&self) -> String {
        match &self.path {
            Some(p) => format!("{}#{}", p.display(), self.font.face_index()),
            None => format!("{}#{}", self.family, self.font.face_index()),
        }
    }
}

/// A database of fonts (fontdb's): the system's, font folders', single files'. Nothing is
/// loaded until asked for, so a render that needs none stays hermetic.
///
/// ```
/// use casteljau::font::Font;
/// use casteljau::text::{FontDatabase, FontRequest};
///
/// let mut db = FontDatabase::new();
/// db.load_font_data(Font::default_font().bytes().to_vec());
/// // CSS matching: the nearest weight the family has, the family name in any case.
/// let bold = FontRequest { weight: 700, ..FontRequest::default() };
/// let found = db.query("dejavu sans", &bold)?;
/// assert_eq!(found.family, "DejaVu Sans");
/// assert!(db.query("No Such Family", &bold).is_err());
/// # Ok::<(), casteljau::text::TextError>(())
/// ```
pub struct FontDatabase {
    db: fontdb::Database,
}

impl Default for FontDatabase {
    fn default() -> Self {
        FontDatabase::new()
    }
}

impl std::fmt::Debug for FontDatabase {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "FontDatabase {{ {} faces }}", self.db.len())
    }
}

impl FontDatabase {
    /// An empty database.
    pub fn new() -> FontDatabase {
        FontDatabase {
            db: fontdb::Database::new(),
        }
    }

    /// Add the system's fonts (fontconfig's folders on Linux, the system font folders
    /// elsewhere).
    pub fn load_system_fonts(&mut self) {
        // fontdb reads each file's names; a malformed one must not end the program (the font
        // module's notes on untrusted fonts): the faces read before it stay.
        guarded(|| self.db.load_system_fonts());
    }

    /// Add every font file in a folder and its subfolders.
    pub fn load_fonts_dir(&mut self, dir: impl AsRef<Path>) {
        guarded(|| self.db.load_fonts_dir(dir));
    }

    /// Add one font file (every face of a collection).
    pub fn load_font_file(&mut self, path: impl AsRef<Path>) -> std::io::Result<()> {
        guarded(|| self.db.load_font_file(path))
            .unwrap_or_else(|| Err(std::io::Error::other("a malformed font")))
    }

    /// Add font data (every face of a collection).
    pub fn load_font_data(&mut self, data: Vec<u8>) {
        guarded(|| self.db.load_font_data(data));
    }

    /// The number of faces.
    pub fn len(&self) -> usize {
        self.db.len()
    }

    /// Whether it has no face.
    pub fn is_empty(&self) -> bool {
        self.db.is_empty()
    }

    /// Every family name, sorted, each once.
    pub fn families(&self) -> Vec<String> {
        let mut f: Vec<String> = self
            .db
            .faces()
            .flat_map(|face| face.families.iter().map(|(n, _)| n.clone()))
            .collect();
        f.sort_unstable();
        f.dedup();
        f
    }

    /// The face of `family` (matched without regard to case) that CSS font matching picks for
    /// the request's weight and style: the family's nearest weight and slant. A variable face
    /// gets its `wght` axis set to the weight, within the axis' range. A CSS generic family
    /// (`serif`, `sans-serif`, `monospace`, `system-ui`) is the first installed of the common
    /// families of its kind ([`GENERIC_FAMILIES`]). [`TextError::UnknownFamily`] when no face
    /// has the family.
    pub fn query(&self, family: &str, request: &FontRequest) -> Result<FoundFont, TextError> {
        if let Some(candidates) = generic_family(family) {
            return candidates
                .iter()
                .find_map(|f| self.query(f, request).ok())
                .ok_or_else(|| TextError::UnknownFamily(family.to_string()));
        }
        let (weight, style) = (request.weight, request.style);
        let wanted = family.to_lowercase();
        let name = self
            .db
            .faces()
            .flat_map(|f| f.families.iter().map(|(n, _)| n.as_str()))
            .find(|n| n.to_lowercase() == wanted)
            .ok_or_else(|| TextError::UnknownFamily(family.to_string()))?;
        let query = fontdb::Query {
            families: &[fontdb::Family::Name(name)],
            weight: fontdb::Weight(weight),
            stretch: fontdb::Stretch::Normal,
            style: style.into(),
        };
        let id = self
            .db
            .query(&query)
            .ok_or_else(|| TextError::UnknownFamily(family.to_string()))?;
        self.open(id, weight, &mut SharedFiles::new())
    }

    /// Fonts for the characters of `text` that no font of `fonts` has, to be given to
    /// [`layout`](super::layout) after them. For each script run of the text with such
    /// characters, the face chosen is, in this order:
    /// 1. the one that has the most of them;
    /// 2. the one that has most of the run's other characters, so that the run can be shaped
    ///    in one font;
    /// 3. for Han, the one drawn for the request's language (see [`FontRequest::language`]);
    /// 4. the one whose family shares most words with the first font's (`Sans`, `Serif`,
    ///    `Mono`);
    /// 5. the nearest style and weight;
    /// 6. the first family name in alphabetical order, so that the choice does not depend on
    ///    the order the folders were read in.
    ///
    /// A run one face does not cover gets another for the rest, up to [`MAX_FALLBACK_FONTS`] in
    /// all. Characters no face has are left out (and drawn as `.notdef`).
    ///
    /// ```
    /// use casteljau::font::Font;
    /// use casteljau::text::{uncovered, FontDatabase, FontRequest};
    ///
    /// let latin_only = Font::from_static(include_bytes!("../../fonts/Cantarell-Regular.otf"), 0)?;
    /// let mut db = FontDatabase::new();
    /// db.load_font_data(Font::default_font().bytes().to_vec());
    /// let text = "Hello, שלום";
    /// assert_eq!(uncovered(std::slice::from_ref(&latin_only), text), ['ש', 'ל', 'ו', 'ם']);
    /// let found = db.fallback(text, &[latin_only], &FontRequest::default());
    /// assert_eq!(found.len(), 1);
    /// assert_eq!(found[0].family, "DejaVu Sans");
    /// # Ok::<(), casteljau::font::FontError>(())
    /// ```
    pub fn fallback(&self, text: &str, fonts: &[Font], request: &FontRequest) -> Vec<FoundFont> {
        let (weight, style) = (request.weight, request.style);
        let region = cjk_region(request.language.as_deref(), text);
        let words =
            |f: &str| -> Vec<String> { f.split_whitespace().map(str::to_lowercase).collect() };
        let first_words = fonts
            .first()
            .and_then(|f| f.family_name())
            .map(|f| words(&f))
            .unwrap_or_default();
        let levels = vec![unicode_bidi::Level::ltr(); text.len()];
        let (runs, _) = script_runs(text, &levels);
        let mut found: Vec<FoundFont> = Vec::new();
        // Each run with a character no font has: its characters, each once.
        let needs: Vec<Vec<char>> = runs
            .iter()
            .map(|(r, _)| {
                let mut cs: Vec<char> = text[r.clone()]
                    .chars()
                    .filter(|&c| needs_glyph(c))
                    .collect();
                cs.sort_unstable();
                cs.dedup();
                cs
            })
            .filter(|cs| {
                cs.iter()
                    .any(|&c| !fonts.iter().any(|f| f.glyph_id(c).is_some()))
            })
            .collect();
        if needs.is_empty() {
            return found;
        }
        // Which of those characters each face has, read once per face.
        let mut all: Vec<char> = needs.iter().flatten().copied().collect();
        all.sort_unstable();
        all.dedup();
        let want_style: fontdb::Style = style.into();
        type Order = (bool, std::cmp::Reverse<usize>, bool, u16, String, String);
        let faces: Vec<(fontdb::ID, Vec<bool>, Order)> = self
            .db
            .faces()
            .filter_map(|face| {
                let has = guarded(|| {
                    self.db.with_face_data(face.id, |data, index| {
                        let f = skrifa::FontRef::from_index(data, index).ok()?;
                        let map = skrifa::MetadataProvider::charmap(&f);
                        Some(
                            all.iter()
                                .map(|&c| map.map(c).is_some())
                                .collect::<Vec<bool>>(),
                        )
                    })
                })???;
                let family = face
                    .families
                    .first()
                    .map(|f| f.0.clone())
                    .unwrap_or_default();
                let suffix = family.rsplit(' ').next().unwrap_or("");
                let other_region =
                    matches!(suffix, "JP" | "KR" | "SC" | "TC" | "HK") && suffix != region;
                let shared = words(&family)
                    .iter()
                    .filter(|w| first_words.contains(w))
                    .count();
                let order = (
                    other_region,
                    std::cmp::Reverse(shared),
                    face.style != want_style,
                    face.weight.0.abs_diff(weight),
                    family,
                    face.post_script_name.clone(),
                );
                Some((face.id, has, order))
            })
            .collect();
        let index = |c: char| all.binary_search(&c).ok();
        let mut chosen: Vec<usize> = Vec::new();
        let mut files = SharedFiles::new();
        for run in &needs {
            let mut rest: Vec<char> = run
                .iter()
                .copied()
                .filter(|&c| {
                    !fonts.iter().any(|f| f.glyph_id(c).is_some())
                        && !found.iter().any(|f| f.font.glyph_id(c).is_some())
                })
                .collect();
            while !rest.is_empty() && found.len() < MAX_FALLBACK_FONTS {
                let count = |has: &[bool], cs: &[char]| {
                    cs.iter()
                        .filter(|&&c| index(c).is_some_and(|i| has[i]))
                        .count()
                };
                let best = faces
                    .iter()
                    .enumerate()
                    .filter(|(k, _)| !chosen.contains(k))
                    .map(|(k, (_, has, order))| (count(has, &rest), count(has, run), order, k))
                    .filter(|c| c.0 > 0)
                    .max_by(|a, b| (a.0, a.1).cmp(&(b.0, b.1)).then_with(|| b.2.cmp(a.2)));
                let Some((_, _, _, k)) = best else { break };
                chosen.push(k);
                let Ok(f) = self.open(faces[k].0, weight, &mut files) else {
                    continue;
                };
                rest.retain(|&c| f.font.glyph_id(c).is_none());
                found.push(f);
            }
        }
        found
    }

    /// Open a face of the database, its `wght` axis set to `weight` where it has one. A file is
    /// read once into `files` and shared by every face opened from it (the faces of a CJK
    /// collection are some 20 MB each time); font data from memory is shared as it is.
    fn open(
        &self,
        id: fontdb::ID,
        weight: u16,
        files: &mut SharedFiles,
    ) -> Result<FoundFont, TextError> {
        let info = self.db.face(id).ok_or(TextError::NoFont)?;
        let family = info
            .families
            .first()
            .map(|f| f.0.clone())
            .unwrap_or_default();
        let bad = |e: FontError| TextError::Font(family.clone(), e);
        let (data, path) = match &info.source {
            fontdb::Source::Binary(d) => (d.clone(), None),
            fontdb::Source::SharedFile(p, d) => (d.clone(), Some(p.clone())),
            fontdb::Source::File(p) => match files.iter().find(|f| &f.0 == p) {
                Some(f) => (f.1.clone(), Some(p.clone())),
                None => {
                    let bytes =
                        std::fs::read(p).map_err(|e| bad(FontError::Parse(e.to_string())))?;
                    let d: Arc<dyn AsRef<[u8]> + Send + Sync> = Arc::new(bytes);
                    files.push((p.clone(), d.clone()));
                    (d, Some(p.clone()))
                }
            },
        };
        let mut font = Font::from_shared(data, info.index).map_err(bad)?;
        // A malformed `fvar` can give an axis whose minimum is above its maximum: left alone.
        let axis = font.axes().into_iter().find(|a| a.tag == "wght");
        if let Some(axis) = axis.filter(|a| a.min <= a.max) {
            let w = (weight as f32).clamp(axis.min, axis.max);
            if w != axis.default {
                // The axis exists and the value is within it: this cannot fail.
                let _ = font.set_variation("wght", w);
            }
        }
        Ok(FoundFont { font, path, family })
    }
}

/// The characters of `text` that need a glyph and that no font of `fonts` has, each once, in
/// order of appearance: what [`FontDatabase::fallback`] looks for.
///
/// ```
/// use casteljau::font::Font;
/// use casteljau::text::uncovered;
///
/// assert_eq!(uncovered(&[Font::default_font()], "Hi 中文!"), ['中', '文']);
/// ```
pub fn uncovered(fonts: &[Font], text: &str) -> Vec<char> {
    let mut seen = std::collections::HashSet::new();
    let mut out: Vec<char> = Vec::new();
    for c in text.chars() {
        if needs_glyph(c)
            && !c.is_whitespace()
            && seen.insert(c)
            && !fonts.iter().any(|f| f.glyph_id(c).is_some())
        {
            out.push(c);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    const DIR: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/fallback-fonts");

    /// The fallback fonts, loaded in this order or the reverse.
    fn database(reverse: bool) -> FontDatabase {
        let mut files: Vec<_> = std::fs::read_dir(DIR)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        files.sort();
        if reverse {
            files.reverse();
        }
        let mut db = FontDatabase::new();
        for f in files {
            db.load_font_file(f).unwrap();
        }
        db
    }

    fn fixture(path: &str) -> Font {
        let p = format!("{}/{path}", env!("CARGO_MANIFEST_DIR"));
        Font::from_vec(std::fs::read(p).unwrap(), 0).unwrap()
    }

    /// The family and style name of each font chosen.
    fn chosen(db: &FontDatabase, text: &str, first: &Font, request: &FontRequest) -> Vec<String> {
        db.fallback(text, std::slice::from_ref(first), request)
            .into_iter()
            .map(|f| format!("{} {}", f.family, f.font.style_name().unwrap_or_default()))
            .collect()
    }

    /// The order of `fallback` among faces of equal coverage: language (Han), the first
    /// font's family words, weight and style, then the name; whatever order the files were
    /// read in.
    #[test]
    fn fallback_prefers_language_family_likeness_weight_and_style() {
        let dejavu = Font::default_font();
        let serif = fixture("tests/fixtures/svg-suite/fonts/NotoSerif-Regular.ttf");
        let ja = |r: FontRequest| FontRequest {
            language: Some("ja".into()),
            ..r
        };
        for reverse in [false, true] {
            let db = database(reverse);
            let any = FontRequest::default();
            // No language and no kana: Simplified Chinese.
            assert_eq!(
                chosen(&db, "中日", &dejavu, &any),
                ["Fallback Sans CJK SC Regular"]
            );
            assert_eq!(
                chosen(&db, "中日", &dejavu, &ja(any.clone())),
                ["Fallback Sans CJK JP Regular"]
            );
            // Kana (which no face here has) means Japanese.
            assert_eq!(
                chosen(&db, "中の", &dejavu, &any),
                ["Fallback Sans CJK JP Regular"]
            );
            assert_eq!(
                chosen(&db, "中", &serif, &ja(any.clone())),
                ["Fallback Serif CJK JP Regular"]
            );
            let bold = ja(FontRequest {
                weight: 700,
                ..any.clone()
            });
            assert_eq!(
                chosen(&db, "中", &dejavu, &bold),
                ["Fallback Sans CJK JP Bold"]
            );
            let italic = ja(FontRequest {
                style: FontStyle::Italic,
                ..any.clone()
            });
            assert_eq!(
                chosen(&db, "中", &dejavu, &italic),
                ["Fallback Sans CJK JP Italic"]
            );
        }
    }

    /// Coverage first: the face with all of a run's missing characters beats faces with some.
    #[test]
    fn fallback_takes_the_face_covering_the_run() {
        let cantarell = fixture("fonts/Cantarell-Regular.otf");
        for reverse in [false, true] {
            let db = database(reverse);
            let any = FontRequest::default();
            assert_eq!(
                chosen(&db, "אב", &cantarell, &any),
                ["Fallback Hebrew Regular"]
            );
            // Two runs, two faces; a character no face has is left out.
            assert_eq!(
                chosen(&db, "אב 中 ☃", &cantarell, &any),
                ["Fallback Hebrew Regular", "Fallback Sans CJK SC Regular"]
            );
            // Nothing missing, nothing looked up.
            assert!(chosen(&db, "abc", &cantarell, &any).is_empty());
        }
        assert_eq!(uncovered(&[cantarell], "a ☃  \u{200d}☃"), ['☃']);
    }

    #[test]
    fn query_matches_family_case_weight_and_style() {
        let db = database(false);
        let q = |family: &str, weight: u16, style: FontStyle| {
            let r = FontRequest {
                weight,
                style,
                language: None,
            };
            db.query(family, &r)
                .map(|f| f.font.style_name().unwrap_or_default())
        };
        assert_eq!(
            q("fallback sans cjk jp", 400, FontStyle::Normal).unwrap(),
            "Regular"
        );
        assert_eq!(
            q("Fallback Sans CJK JP", 900, FontStyle::Normal).unwrap(),
            "Bold"
        );
        assert_eq!(
            q("Fallback Sans CJK JP", 400, FontStyle::Oblique).unwrap(),
            "Italic"
        );
        // CSS: no italic face, the upright one.
        assert_eq!(
            q("Fallback Hebrew", 400, FontStyle::Italic).unwrap(),
            "Regular"
        );
        assert_eq!(
            q("Fallback Nothing", 400, FontStyle::Normal),
            Err(TextError::UnknownFamily("Fallback Nothing".into()))
        );
    }
}
