//! What the subcommands share: the font and paint options, errors with exit codes, font
//! loading, colours, sizes.

use casteljau::font::{Font, FontError, HintTarget, Hinting, Subpixel, DEFAULT_FONT};
use casteljau::image::{BlendSpace, Color, Pixmap};
use casteljau::text::{uncovered, FontDatabase, FontRequest, FontStyle};
use std::fmt::Display;
use std::path::{Path, PathBuf};

/// The font options of `text`, `glyph` and `info`.
#[derive(clap::Args)]
pub struct FontArgs {
    /// A font file (TrueType, OpenType CFF/CFF2, or a collection) or an installed family
    /// ("Noto Sans"). `text` takes several: a word missing from the first comes from the next,
    /// then from the system's fonts. Default: the embedded DejaVu Sans.
    #[arg(short = 'f', long = "font", value_name = "FONT")]
    pub fonts: Vec<String>,
    /// The weight of the families named: 1 to 1000 (400 regular, 700 bold), or thin,
    /// extralight, light, normal, medium, semibold, bold, extrabold, black. A variable face is
    /// set to it.
    #[arg(long, value_parser = parse_weight, default_value = "normal")]
    pub weight: u16,
    /// The slant of the families named.
    #[arg(long, value_enum, default_value_t = StyleArg::Normal)]
    pub style: StyleArg,
    /// Also look for families and fallback fonts in this folder (may be given more than once);
    /// used with `--no-system-fonts` too.
    #[arg(long = "font-dir", value_name = "DIR")]
    pub font_dirs: Vec<PathBuf>,
    /// Use no installed font: only the fonts given, the `--font-dir` folders and the embedded
    /// default (a render the same on every machine).
    #[arg(long, visible_alias = "skip-system-fonts")]
    pub no_system_fonts: bool,
    /// Face index in the (first) font file's collection.
    #[arg(long, default_value_t = 0)]
    pub face: u32,
    /// Variations of the (first) font: axis values (wght=700,wdth=90) or a named instance (Bold).
    #[arg(long)]
    pub var: Option<String>,
    /// Fit outlines to the pixel grid: `auto` is the automatic hinter, `full` the font's own
    /// instructions (the automatic hinter for a font that has none). Hinted outlines still
    /// fill with exact area.
    #[arg(long, value_enum, default_value_t = HintingArg::None)]
    pub hinting: HintingArg,
    /// How strongly to hint: `light` moves points vertically only (FreeType's light target),
    /// `normal` in both directions.
    #[arg(long, value_enum, default_value_t = HintTargetArg::Light)]
    pub hint_target: HintTargetArg,
    /// LCD sub-pixel rendering for a display whose sub-pixels are in this order: coverage at
    /// three times the resolution across the stripes, through FreeType's default filter.
    #[arg(long, value_enum)]
    pub subpixel: Option<SubpixelArg>,
    /// The CPAL palette colour glyphs (emoji) are drawn with; 0 is the font's first.
    #[arg(long, default_value_t = 0)]
    pub palette: u16,
}

/// `--style`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum StyleArg {
    Normal,
    Italic,
    Oblique,
}

/// `--weight`: a number from 1 to 1000 or a CSS name.
fn parse_weight(s: &str) -> Result<u16, String> {
    let named = match s.to_ascii_lowercase().replace(['-', ' '], "").as_str() {
        "thin" | "hairline" => Some(100),
        "extralight" | "ultralight" => Some(200),
        "light" => Some(300),
        "normal" | "regular" | "book" => Some(400),
        "medium" => Some(500),
        "semibold" | "demibold" => Some(600),
        "bold" => Some(700),
        "extrabold" | "ultrabold" => Some(800),
        "black" | "heavy" => Some(900),
        _ => None,
    };
    match named.or_else(|| s.parse::<u16>().ok()) {
        Some(w) if (1..=1000).contains(&w) => Ok(w),
        _ => Err(format!(
            "'{s}' is not a weight: 1 to 1000, or a name such as bold"
        )),
    }
}

/// `--hinting`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum HintingArg {
    None,
    Auto,
    Full,
}

/// `--hint-target`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum HintTargetArg {
    Light,
    Normal,
}

/// `--subpixel`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum SubpixelArg {
    Rgb,
    Bgr,
    Vrgb,
    Vbgr,
}

impl FontArgs {
    /// The hinting asked for.
    pub fn hinting(&self) -> (Hinting, HintTarget) {
        let h = match self.hinting {
            HintingArg::None => Hinting::None,
            HintingArg::Auto => Hinting::Auto,
            HintingArg::Full => Hinting::Full,
        };
        let t = match self.hint_target {
            HintTargetArg::Light => HintTarget::Light,
            HintTargetArg::Normal => HintTarget::Normal,
        };
        (h, t)
    }

    /// The sub-pixel order asked for.
    pub fn subpixel(&self) -> Option<Subpixel> {
        self.subpixel.map(|s| match s {
            SubpixelArg::Rgb => Subpixel::Rgb,
            SubpixelArg::Bgr => Subpixel::Bgr,
            SubpixelArg::Vrgb => Subpixel::Vrgb,
            SubpixelArg::Vbgr => Subpixel::Vbgr,
        })
    }
}

/// One warning line for a font whose hinting failed on some glyphs (drawn unhinted), and one
/// for one whose colour glyphs failed (drawn as outlines).
pub fn warn_hinting_failures(font: &Font, name: &str) {
    let n = font.hinting_failures();
    if n > 0 {
        eprintln!(
            "casteljau: warning: {name}: the font's hinting failed on {n} glyph(s); drawn unhinted"
        );
    }
    let n = font.color_failures();
    if n > 0 {
        eprintln!(
            "casteljau: warning: {name}: {n} colour glyph(s) are malformed; drawn as outlines"
        );
    }
}

/// A font file as read, or the embedded default.
pub struct FontFile {
    pub name: String,
    pub data: std::borrow::Cow<'static, [u8]>,
}

impl FontFile {
    /// The file at `path`, read, or the embedded default for `None`.
    pub fn open(path: Option<&str>) -> Result<FontFile, CliError> {
        Ok(match path {
            Some(f) => FontFile {
                name: f.to_string(),
                data: read_file(f)?.into(),
            },
            None => FontFile {
                name: "embedded DejaVu Sans".into(),
                data: DEFAULT_FONT.into(),
            },
        })
    }
}

/// A font opened for a command, with the name it is reported by: its file, or its family when
/// it is not from a file.
pub struct NamedFont {
    pub font: Font,
    pub name: String,
}

impl From<casteljau::text::FoundFont> for NamedFont {
    /// A font found in a database, named by its file (its family for data from memory).
    fn from(f: casteljau::text::FoundFont) -> NamedFont {
        NamedFont {
            name: f.path.map_or(f.family, |p| p.display().to_string()),
            font: f.font,
        }
    }
}

/// Whether `-f` names a file rather than a family: an existing file, or a name with a path
/// separator or a font file's extension.
pub fn is_file(f: &str) -> bool {
    let ext = Path::new(f)
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    let font_ext = matches!(
        ext.as_deref(),
        Some("ttf" | "otf" | "ttc" | "otc" | "woff" | "woff2" | "dfont" | "pfb")
    );
    Path::new(f).is_file() || f.contains(['/', '\\']) || font_ext
}

impl FontArgs {
    /// The fonts named, opened and hinted as asked (the embedded default when none is), then
    /// for `text` the fonts that have the characters of `text` none of them has: from
    /// `--font-dir` folders and (unless `--no-system-fonts`) the system's. The font database is
    /// read only when a family is named or a character is missing.
    pub fn open_fonts(
        &self,
        text: Option<&str>,
        language: Option<&str>,
    ) -> Result<Vec<NamedFont>, CliError> {
        let request = FontRequest {
            weight: self.weight,
            style: match self.style {
                StyleArg::Normal => FontStyle::Normal,
                StyleArg::Italic => FontStyle::Italic,
                StyleArg::Oblique => FontStyle::Oblique,
            },
            language: language.map(String::from),
        };
        if let Some(d) = self.font_dirs.iter().find(|d| !d.is_dir()) {
            return Err(CliError::input(format!(
                "--font-dir '{}': not a folder",
                d.display()
            )));
        }
        let db = std::cell::OnceCell::new();
        let database = || -> &FontDatabase {
            db.get_or_init(|| {
                let mut d = FontDatabase::new();
                if !self.no_system_fonts {
                    d.load_system_fonts();
                }
                for dir in &self.font_dirs {
                    d.load_fonts_dir(dir);
                }
                d
            })
        };
        let mut fonts: Vec<NamedFont> = Vec::new();
        let names: Vec<Option<&str>> = if self.fonts.is_empty() {
            vec![None]
        } else {
            self.fonts.iter().map(|f| Some(f.as_str())).collect()
        };
        for (i, name) in names.into_iter().enumerate() {
            let var = if i == 0 { self.var.as_deref() } else { None };
            let named = match name {
                Some(family) if !is_file(family) => {
                    let where_ = if self.no_system_fonts {
                        "only --font-dir folders are searched with --no-system-fonts"
                    } else {
                        "`fc-list : family` lists the installed ones; --font-dir adds a folder"
                    };
                    let found = match database().query(family, &request) {
                        Ok(found) => found,
                        // `sans-serif` with none installed: the embedded DejaVu Sans.
                        Err(_) if family.eq_ignore_ascii_case("sans-serif") => {
                            casteljau::text::FoundFont {
                                font: open_font(&FontFile::open(None)?, 0, None)?,
                                path: None,
                                family: "embedded DejaVu Sans".into(),
                            }
                        }
                        Err(e) => return Err(CliError::input(format!("{e} ({where_})"))),
                    };
                    let mut named = NamedFont::from(found);
                    apply_variations(&mut named.font, &named.name, var)?;
                    named
                }
                _ => {
                    let file = FontFile::open(name)?;
                    let face = if i == 0 { self.face } else { 0 };
                    let font = open_font(&file, face, var)?;
                    NamedFont {
                        name: file.name,
                        font,
                    }
                }
            };
            fonts.push(named);
        }
        if let Some(text) = text {
            let given: Vec<Font> = fonts.iter().map(|f| f.font.clone()).collect();
            let lookup = !self.no_system_fonts || !self.font_dirs.is_empty();
            if lookup && !uncovered(&given, text).is_empty() {
                let found = database().fallback(text, &given, &request);
                fonts.extend(found.into_iter().map(NamedFont::from));
            }
        }
        let (h, t) = self.hinting();
        for f in &mut fonts {
            f.font.set_hinting(h, t);
        }
        Ok(fonts)
    }

    /// The one font of a command that takes one.
    pub fn one_font(&self) -> Result<NamedFont, CliError> {
        if self.fonts.len() > 1 {
            return Err(CliError::input("this command takes one font (-f FONT)"));
        }
        Ok(self.open_fonts(None, None)?.remove(0))
    }
}

/// The paint options of the commands that draw a user's shapes (`text`, `path`).
#[derive(clap::Args)]
pub struct PaintArgs {
    /// Colour of what is drawn (for `path`, its fill; `none` for no fill): #rgb, #rrggbb,
    /// #rrggbbaa or a CSS name.
    #[arg(long, visible_alias = "fill", default_value = "black")]
    pub color: String,
    /// Background colour, or transparent.
    #[arg(long, default_value = "transparent")]
    pub background: String,
    /// Where colours blend: on the sRGB-encoded values, as browsers and SVG do, or in linear
    /// light.
    #[arg(long, value_enum, default_value_t = Blend::Srgb)]
    pub blend: Blend,
}

/// `--blend`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
pub enum Blend {
    /// On the sRGB-encoded values.
    Srgb,
    /// In linear light.
    Linear,
}

impl From<Blend> for BlendSpace {
    fn from(b: Blend) -> BlendSpace {
        match b {
            Blend::Srgb => BlendSpace::Srgb,
            Blend::Linear => BlendSpace::Linear,
        }
    }
}

/// A message and an exit status: 2 for bad input, 1 for a failure to write output.
pub struct CliError {
    pub code: i32,
    pub message: String,
}

impl CliError {
    /// Bad input: exit status 2.
    pub fn input(m: impl Display) -> Self {
        CliError {
            code: 2,
            message: m.to_string(),
        }
    }
    /// A drawing that failed: bad input (status 2) when its points overflow, else status 1.
    pub fn drawing(e: casteljau::raster::RasterError) -> Self {
        match e {
            casteljau::raster::RasterError::NonFinite => CliError::input(e),
            _ => CliError::output(e),
        }
    }
    /// Output or runtime failure: exit status 1.
    pub fn output(m: impl Display) -> Self {
        CliError {
            code: 1,
            message: m.to_string(),
        }
    }
}

pub type CliResult = Result<(), CliError>;

/// An argument as given, or standard input when it is `-` (for data too long for a command
/// line, which holds some 128 KiB an argument).
pub fn arg_or_stdin(arg: &str) -> Result<String, CliError> {
    if arg != "-" {
        return Ok(arg.to_string());
    }
    let mut s = String::new();
    std::io::Read::read_to_string(&mut std::io::stdin(), &mut s)
        .map_err(|e| CliError::input(format!("cannot read standard input: {e}")))?;
    Ok(s)
}

/// Read a file into memory, or say which one could not be read.
pub fn read_file(path: &str) -> Result<Vec<u8>, CliError> {
    std::fs::read(path).map_err(|e| CliError::input(format!("cannot read '{path}': {e}")))
}

/// Open face `face` of font data, apply `--var` settings (axis values, or a named instance).
pub fn open_font(file: &FontFile, face: u32, var: Option<&str>) -> Result<Font, CliError> {
    let name = &file.name;
    // The embedded font is used where it lies; a file's bytes are copied into the font.
    let f = match &file.data {
        std::borrow::Cow::Borrowed(d) => Font::from_static(d, face),
        std::borrow::Cow::Owned(d) => Font::from_bytes(d, face),
    };
    let mut f = f.map_err(|e| CliError::input(format!("{name}: {e}")))?;
    apply_variations(&mut f, name, var)?;
    Ok(f)
}

/// Apply `--var` settings: axis values, or a named instance.
fn apply_variations(f: &mut Font, name: &str, var: Option<&str>) -> Result<(), CliError> {
    if let Some(v) = var {
        let r = if v.contains('=') {
            f.set_variations_str(v)
        } else {
            f.set_named_instance(v)
        };
        r.map_err(|e: FontError| CliError::input(format!("{name}: {e}")))?;
    }
    Ok(())
}

/// Parse a colour option.
pub fn color(s: &str) -> Result<Color, CliError> {
    Color::parse(s).map_err(CliError::input)
}

/// Parse `WxH`.
pub fn size(s: &str) -> Result<(u32, u32), CliError> {
    let bad = || CliError::input(format!("invalid size '{s}': expected WxH, e.g. 640x480"));
    let (w, h) = s.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    Ok((w, h))
}

/// A pixmap filled with a background, or the reason it cannot be made.
pub fn canvas(w: u32, h: u32, background: Color) -> Result<Pixmap, CliError> {
    let mut p = Pixmap::new(w, h).map_err(CliError::input)?;
    p.fill(background);
    Ok(p)
}

/// Write a PNG, or say why not.
pub fn write_png(bytes: Result<Vec<u8>, casteljau::image::ImageError>, out: &str) -> CliResult {
    let bytes = bytes.map_err(CliError::output)?;
    std::fs::write(out, bytes).map_err(|e| CliError::output(format!("cannot write '{out}': {e}")))
}

/// One line to standard output. When the reader has gone away (a closed pipe: `casteljau info
/// F | head -1`) the command ends there, with success, as Unix tools do; any other write error
/// is a one-line error with status 2.
pub fn print_line(args: std::fmt::Arguments<'_>) {
    use std::io::Write;
    let mut o = std::io::stdout().lock();
    if let Err(e) = o.write_fmt(args).and_then(|_| o.write_all(b"\n")) {
        if e.kind() == std::io::ErrorKind::BrokenPipe {
            std::process::exit(0);
        }
        eprintln!("casteljau: error: cannot write to standard output: {e}");
        std::process::exit(2);
    }
}
