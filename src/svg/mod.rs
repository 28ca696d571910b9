//! SVG documents: parsed by [usvg] into a tree of paths, images and groups, and drawn with
//! casteljau's own drawing model, shape by shape with exact-area coverage.
//!
//! usvg resolves CSS, `use`, `symbol`, nested `svg`, units, `viewBox`, markers and text (into
//! paths, shaped with fonts from a [`Fonts`] database). [`render`] draws its tree:
//! - groups, with opacity, blend mode, isolation, clip path, mask and transform (a group that
//!   needs it is drawn on a layer of its own, then composited);
//! - paths, with fill, stroke, `paint-order` and `shape-rendering` (`crispEdges` is
//!   [`Paint::anti_alias`](crate::Paint::anti_alias) off);
//! - paint servers: linear and two-point radial gradients, in sRGB as browsers draw them,
//!   and patterns (a tile drawn at the device resolution, repeated, bicubic);
//! - images: PNG, JPEG, GIF and WebP, and nested SVG documents;
//! - text, as usvg's paths.
//!
//! Filters are not drawn: an element with a filter is drawn without it, and the render
//! returns one [`Warning`] naming the filters (as usvg names them: a filter used by several
//! elements may be copied, the copies named `filter1`, `filter2`, …).
//!
//! # Conventions
//! Document units are mapped to pixels by the document's own `viewBox` and size, then by the
//! caller's transform (y down, origin at the top-left corner). Colours are sRGB-encoded and
//! blend on the encoded values, as browsers blend; the pixmap is premultiplied.
//!
//! # Safety of untrusted documents
//! - Files are read only from the document's folder ([`Options::resources_dir`]) and below,
//!   symbolic links resolved first, unless [`Options::allow_external_files`]. Nothing is
//!   fetched from the network. A nested SVG image reads no files at all.
//! - Documents and svgz are limited to [`MAX_SVG_BYTES`] (inflated), image files to
//!   [`resources::MAX_IMAGE_FILE_BYTES`], output images to [`MAX_SIDE`] a side and
//!   [`crate::raster::MAX_PIXELS`] in all, checked before any pixel is allocated.
//! - XML is limited to [`MAX_XML_NODES`] nodes; usvg limits a document to 1,000,000
//!   elements nested at most 1,024 deep, and refuses `use` cycles; layers nest at most
//!   [`MAX_LAYER_DEPTH`] deep.
//!
//! # Example
//! ```
//! use casteljau::svg::{self, Options};
//!
//! let svg = br##"<svg xmlns="http://www.w3.org/2000/svg" width="20" height="10">
//!     <rect width="10" height="10" fill="#0000ff"/>
//! </svg>"##;
//! let out = svg::render_data(svg, &Options::default()).unwrap();
//! assert_eq!((out.pixmap.width(), out.pixmap.height()), (20, 10));
//! assert_eq!(out.pixmap.pixel(5, 5), Some([0, 0, 255, 255]));
//! assert_eq!(out.pixmap.pixel(15, 5), Some([0, 0, 0, 0]));
//! assert!(out.warnings.is_empty());
//! ```

mod draw;
pub mod resources;
mod threads;

pub use usvg;

use crate::geom::{Affine, Point};
use crate::image::{Color, Pixmap};
use crate::raster::{RasterError, MAX_PIXELS};
use core::fmt;
use std::path::PathBuf;
use std::sync::Arc;

/// The largest output width or height, in pixels.
pub const MAX_SIDE: u32 = 1 << 15;
/// The largest document, in bytes (an svgz inflated).
pub const MAX_SVG_BYTES: usize = 64 << 20;
/// The most XML nodes (elements, text, comments) a document may have.
pub const MAX_XML_NODES: u32 = 1 << 22;
/// The largest radius of an arc, in user units: of a circle, an ellipse, a rectangle's
/// rounded corner, or an arc of path data (whose radius grows to reach its end points, so
/// those are bounded too). usvg makes each arc into cubics within 0.1 user units (kurbo:
/// `(1.1163 · r / 0.1)^⅙` a turn), about 3,200 a turn at this radius but 3·10⁶ at 10³⁸, each
/// of which may carry a marker. A document with
/// a larger arc is refused before usvg converts it.
pub const MAX_ARC_RADIUS: f64 = 1e20;
/// The deepest nesting of layers (groups with opacity, blend modes, clips or masks, each
/// inside the last); a group deeper than this is drawn without its layer, with a warning.
pub const MAX_LAYER_DEPTH: usize = 64;

/// Something a document asked for that was not drawn as asked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// What, and why.
    pub message: String,
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

/// Why a document could not be drawn.
#[derive(Clone, Debug, PartialEq)]
pub enum SvgError {
    /// Not well-formed XML, at a 1-based line and column.
    Xml {
        /// Line.
        line: u32,
        /// Column.
        column: u32,
        /// What is wrong there.
        message: String,
    },
    /// Not an SVG document (not UTF-8, or not an `svg` root), or one usvg refused.
    NotSvg(String),
    /// A width, height or `viewBox` that is zero or negative.
    ZeroSize,
    /// An output size over [`MAX_SIDE`] a side or [`MAX_PIXELS`] in all.
    TooLarge {
        /// The width asked for.
        width: f64,
        /// The height asked for.
        height: f64,
    },
    /// A zoom or size that is not a finite positive number.
    BadScale(String),
    /// A document larger than [`MAX_SVG_BYTES`].
    TooLargeFile {
        /// Its size.
        bytes: usize,
    },
    /// svgz that inflates past its limit.
    TooLargeInflated {
        /// The limit, in bytes.
        limit: usize,
    },
    /// svgz that is not valid gzip.
    Gzip(String),
    /// A document past a limit on its elements or their nesting.
    Limit(String),
    /// The pixmap could not be made.
    Raster(RasterError),
}

impl fmt::Display for SvgError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SvgError::Xml {
                line,
                column,
                message,
            } => write!(f, "{line}:{column}: {message}"),
            SvgError::NotSvg(m) => write!(f, "not an SVG document: {m}"),
            SvgError::ZeroSize => {
                f.write_str("the document's width, height or viewBox is zero or negative")
            }
            SvgError::TooLarge { width, height } => write!(
                f,
                "the image would be {width} × {height} px: at most {MAX_SIDE} a side and {MAX_PIXELS} pixels"
            ),
            SvgError::BadScale(m) => f.write_str(m),
            SvgError::TooLargeFile { bytes } => {
                write!(f, "the document is {bytes} bytes: at most {MAX_SVG_BYTES}")
            }
            SvgError::TooLargeInflated { limit } => {
                write!(f, "the svgz inflates to more than {limit} bytes")
            }
            SvgError::Gzip(m) => write!(f, "malformed svgz: {m}"),
            SvgError::Limit(m) => write!(f, "too complex: {m}"),
            SvgError::Raster(e) => write!(f, "{e}"),
        }
    }
}

impl std::error::Error for SvgError {}

impl From<RasterError> for SvgError {
    fn from(e: RasterError) -> Self {
        SvgError::Raster(e)
    }
}

/// The fonts text is shaped with: font files and folders, the system's fonts, and the
/// families the generic names (`serif`, …) stand for.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FontSources {
    /// Folders whose fonts are loaded (recursively).
    pub dirs: Vec<PathBuf>,
    /// Font files.
    pub files: Vec<PathBuf>,
    /// Whether the system's fonts are loaded too.
    pub system: bool,
    /// The `serif` family.
    pub serif: Option<String>,
    /// The `sans-serif` family.
    pub sans_serif: Option<String>,
    /// The `cursive` family.
    pub cursive: Option<String>,
    /// The `fantasy` family.
    pub fantasy: Option<String>,
    /// The `monospace` family.
    pub monospace: Option<String>,
}

/// A font database for text in documents, loaded when text first needs a font, and shared
/// by every document it is given to (clones share it).
#[derive(Clone)]
pub struct Fonts(Arc<usvg::FontdbResolver>);

impl fmt::Debug for Fonts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("Fonts { .. }")
    }
}

impl Default for Fonts {
    /// No fonts: text is not drawn.
    fn default() -> Self {
        Fonts::new(FontSources::default())
    }
}

impl Fonts {
    /// A database of these sources.
    pub fn new(sources: FontSources) -> Fonts {
        Fonts(Arc::new(usvg::FontdbResolver::new(move || {
            let mut db = fontdb::Database::new();
            if sources.system {
                db.load_system_fonts();
            }
            for d in &sources.dirs {
                db.load_fonts_dir(d);
            }
            for f in &sources.files {
                let _ = db.load_font_file(f);
            }
            if let Some(f) = &sources.serif {
                db.set_serif_family(f);
            }
            if let Some(f) = &sources.sans_serif {
                db.set_sans_serif_family(f);
            }
            if let Some(f) = &sources.cursive {
                db.set_cursive_family(f);
            }
            if let Some(f) = &sources.fantasy {
                db.set_fantasy_family(f);
            }
            if let Some(f) = &sources.monospace {
                db.set_monospace_family(f);
            }
            db
        })))
    }
}

/// How big the output image is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Fit {
    /// The document's own size, in pixels at [`Options::dpi`], rounded.
    Original,
    /// The document's size times a factor.
    Zoom(f64),
    /// This width, the height keeping the aspect ratio (rounded up), as resvg sizes.
    Width(u32),
    /// This height, the width keeping the aspect ratio (rounded up).
    Height(u32),
}

/// How a document is read and drawn by [`parse`] and [`render_data`].
#[derive(Clone, Debug)]
pub struct Options {
    /// The folder relative references are resolved in, and the only one files are read from
    /// (unless `allow_external_files`). `None`: no file is read.
    pub resources_dir: Option<PathBuf>,
    /// Read image files outside `resources_dir` too. Default: false.
    pub allow_external_files: bool,
    /// Pixels per inch, for `in`, `cm`, `pt` and the like. Default: 96.
    pub dpi: f32,
    /// The family of text that names none. Default: `Times New Roman`, as resvg's.
    pub font_family: String,
    /// The fonts. Default: none.
    pub fonts: Fonts,
    /// The output size. Default: the document's own.
    pub fit: Fit,
    /// Painted under the document. Default: transparent.
    pub background: Color,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            resources_dir: None,
            allow_external_files: false,
            dpi: 96.0,
            font_family: "Times New Roman".to_string(),
            fonts: Fonts::default(),
            fit: Fit::Original,
            background: Color::TRANSPARENT,
        }
    }
}

/// A parsed document and what its parsing reported.
pub struct Document {
    /// usvg's tree.
    pub tree: usvg::Tree,
    /// References that were not followed, and the like.
    pub warnings: Vec<Warning>,
}

impl fmt::Debug for Document {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Document")
            .field("size", &self.tree.size())
            .field("warnings", &self.warnings)
            .finish()
    }
}

/// Parse an SVG or svgz document.
///
/// Errors: malformed XML (with its line and column), not an SVG, a zero or negative size,
/// a document or svgz over [`MAX_SVG_BYTES`].
///
/// ```
/// use casteljau::svg::{parse, Options, SvgError};
///
/// let doc = parse(br#"<svg xmlns="http://www.w3.org/2000/svg" width="8" height="4"/>"#,
///     &Options::default()).unwrap();
/// assert_eq!(doc.tree.size().width(), 8.0);
/// let e = parse(b"<svg xmlns='http://www.w3.org/2000/svg'>\n  <rect", &Options::default());
/// assert!(matches!(e, Err(SvgError::Xml { line: 2, .. })));
/// ```
pub fn parse(data: &[u8], options: &Options) -> Result<Document, SvgError> {
    if data.len() > MAX_SVG_BYTES {
        return Err(SvgError::TooLargeFile { bytes: data.len() });
    }
    let inflated;
    let data = if resources::is_gzip(data) {
        inflated = resources::inflate(data, MAX_SVG_BYTES)?;
        &inflated[..]
    } else {
        data
    };
    let text = std::str::from_utf8(data).map_err(|_| SvgError::NotSvg("not UTF-8 text".into()))?;
    let xml_options = usvg::roxmltree::ParsingOptions {
        allow_dtd: true,
        nodes_limit: MAX_XML_NODES,
        ..Default::default()
    };
    let xml = usvg::roxmltree::Document::parse_with_options(text, xml_options)
        .map_err(|e| xml_error(e, text))?;
    check_root(&xml)?;
    check_arcs(&xml)?;
    let opts = usvg::Options {
        resources_dir: options.resources_dir.clone(),
        dpi: options.dpi,
        font_family: options.font_family.clone(),
        ..usvg::Options::default()
    };
    let sandbox = resources::Sandbox::new(
        options.resources_dir.as_deref(),
        options.allow_external_files,
    );
    let resolvers = sandbox.resolvers(&*options.fonts.0);
    // usvg panics on some malformed documents (an image 10³⁸ wide with a height that is not
    // a length unwraps a size that does not exist); those are errors here, not panics.
    let converted = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        usvg::Tree::from_xmltree(&xml, &opts, &resolvers)
    }))
    .map_err(|p| {
        let why = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        SvgError::NotSvg(format!("usvg could not convert it ({why})"))
    })?;
    let tree = converted.map_err(|e| match e {
        usvg::Error::ParsingFailed(usvg::roxmltree::Error::NodesLimitReached)
        | usvg::Error::ElementsLimitReached => SvgError::Limit(
            "more than 1,000,000 elements, elements nested more than 1,024 deep, or `use` \
             elements that refer to each other in a cycle"
                .into(),
        ),
        usvg::Error::ParsingFailed(x) => xml_error(x, text),
        usvg::Error::InvalidSize => SvgError::ZeroSize,
        other => SvgError::NotSvg(other.to_string()),
    })?;
    drop(resolvers);
    let warnings = sandbox.warnings.into_inner().unwrap_or_default();
    Ok(Document { tree, warnings })
}

/// An XML error in `text` with its position given apart (roxmltree ends its message with
/// it, and gives none for the end of the text: that is where the text ends).
fn xml_error(x: usvg::roxmltree::Error, text: &str) -> SvgError {
    use usvg::roxmltree::Error as E;
    match x {
        E::NodesLimitReached => {
            return SvgError::Limit(format!("more than {MAX_XML_NODES} XML nodes"));
        }
        E::UnexpectedEndOfStream | E::UnclosedRootNode => {
            let last = text.rsplit('\n').next().unwrap_or("");
            return SvgError::Xml {
                line: text.split('\n').count() as u32,
                column: last.chars().count() as u32 + 1,
                message: x.to_string(),
            };
        }
        _ => {}
    }
    let pos = x.pos();
    let message = x.to_string();
    let suffix = format!(" at {}:{}", pos.row, pos.col);
    SvgError::Xml {
        line: pos.row,
        column: pos.col,
        message: message
            .strip_suffix(&suffix)
            .unwrap_or(&message)
            .to_string(),
    }
}

/// The root is an `svg` element, and its `viewBox`, if any, is not empty: SVG says a zero or
/// negative `viewBox` size disables rendering, which usvg would take as no `viewBox`.
fn check_root(xml: &usvg::roxmltree::Document) -> Result<(), SvgError> {
    let root = xml.root_element();
    if root.tag_name().name() != "svg" {
        return Err(SvgError::NotSvg(format!(
            "the root element is <{}>, not <svg>",
            root.tag_name().name()
        )));
    }
    if let Some(vb) = root.attribute("viewBox") {
        let nums: Vec<f64> = vb
            .split(|c: char| c == ',' || c.is_whitespace())
            .filter(|t| !t.is_empty())
            .filter_map(|t| t.parse().ok())
            .collect();
        if let [_, _, w, h] = nums[..] {
            if w <= 0.0 || h <= 0.0 {
                return Err(SvgError::ZeroSize);
            }
        }
    }
    Ok(())
}

/// Every arc of the document within [`MAX_ARC_RADIUS`].
fn check_arcs(xml: &usvg::roxmltree::Document) -> Result<(), SvgError> {
    // A length's number (its unit at most multiplies it by 96); 0 when it does not parse.
    let number = |node: usvg::roxmltree::Node, a: &str| {
        node.attribute(a)
            .and_then(|v| v.parse::<svgtypes::Length>().ok())
            .map_or(0.0, |l| l.number.abs())
    };
    let refuse = |node: usvg::roxmltree::Node, r: f64| {
        let (line, column) = {
            let p = xml.text_pos_at(node.range().start);
            (p.row, p.col)
        };
        Err(SvgError::Limit(format!(
            "an arc of radius {r:e} user units (<{}> at {line}:{column}): at most {MAX_ARC_RADIUS:e}",
            node.tag_name().name()
        )))
    };
    for node in xml.descendants().filter(|n| n.is_element()) {
        let r = match node.tag_name().name() {
            "circle" => number(node, "r"),
            "ellipse" => number(node, "rx").max(number(node, "ry")),
            // usvg cuts a corner's radii to half the rectangle's sides.
            "rect" => (number(node, "rx").min(number(node, "width") / 2.0))
                .max(number(node, "ry").min(number(node, "height") / 2.0)),
            "path" => arcs_radius(node.attribute("d").unwrap_or("")),
            _ => 0.0,
        };
        if r > MAX_ARC_RADIUS {
            return refuse(node, r);
        }
    }
    Ok(())
}

/// The largest radius of the arcs of path data, as usvg draws them: each arc's radii grown,
/// where they are too small, until it reaches its end point (kurbo's `Arc::from_svg_arc`, as
/// usvg calls it). The data up to its first error, as usvg reads it.
fn arcs_radius(d: &str) -> f64 {
    use svgtypes::PathSegment as S;
    let (mut r, mut at, mut start) = (0.0f64, (0.0, 0.0), (0.0, 0.0));
    for seg in svgtypes::PathParser::from(d) {
        let Ok(seg) = seg else { break };
        let to = |abs: bool, x: f64, y: f64| if abs { (x, y) } else { (at.0 + x, at.1 + y) };
        let end = match seg {
            S::MoveTo { abs, x, y } => {
                start = to(abs, x, y);
                start
            }
            S::LineTo { abs, x, y }
            | S::CurveTo { abs, x, y, .. }
            | S::SmoothCurveTo { abs, x, y, .. }
            | S::Quadratic { abs, x, y, .. }
            | S::SmoothQuadratic { abs, x, y } => to(abs, x, y),
            S::HorizontalLineTo { abs, x } => (if abs { x } else { at.0 + x }, at.1),
            S::VerticalLineTo { abs, y } => (at.0, if abs { y } else { at.1 + y }),
            S::EllipticalArc {
                abs,
                rx,
                ry,
                x_axis_rotation,
                large_arc,
                sweep,
                x,
                y,
            } => {
                let end = to(abs, x, y);
                let (from, to) = (Point::new(at.0, at.1), Point::new(end.0, end.1));
                let radii = (rx.abs(), ry.abs());
                let flags = (large_arc, sweep);
                if let Some(a) = crate::path::svg_arc(from, to, radii, x_axis_rotation, flags) {
                    r = r.max(a.radii.x.abs()).max(a.radii.y.abs());
                }
                end
            }
            S::ClosePath { .. } => start,
        };
        at = end;
    }
    r
}

/// The output size for a document: `(width, height)` in pixels.
///
/// Errors: a zoom or size that is not positive, or an image over [`MAX_SIDE`] a side or
/// [`MAX_PIXELS`] in all.
pub fn output_size(tree: &usvg::Tree, fit: Fit) -> Result<(u32, u32), SvgError> {
    let (w, h) = (tree.size().width() as f64, tree.size().height() as f64);
    let (iw, ih) = (w.round().max(1.0), h.round().max(1.0));
    let (ow, oh) = match fit {
        Fit::Original => (iw, ih),
        Fit::Zoom(z) => {
            if !(z.is_finite() && z > 0.0) {
                return Err(SvgError::BadScale(format!(
                    "zoom {z}: must be a positive number"
                )));
            }
            ((iw * z).round(), (ih * z).round())
        }
        Fit::Width(tw) if tw > 0 => (tw as f64, (tw as f64 * ih / iw).ceil()),
        Fit::Height(th) if th > 0 => ((th as f64 * iw / ih).ceil(), th as f64),
        _ => {
            return Err(SvgError::BadScale(
                "a width or height must be at least 1".into(),
            ))
        }
    };
    let side = |v: f64| (1.0..=MAX_SIDE as f64).contains(&v);
    if !(side(ow) && side(oh)) || ow * oh > MAX_PIXELS as f64 {
        return Err(SvgError::TooLarge {
            width: ow,
            height: oh,
        });
    }
    Ok((ow as u32, oh as u32))
}

/// Draw a document's tree onto a pixmap, its user units mapped to pixels by `transform`
/// (for a document of its own size, [`Affine::IDENTITY`]). Returns what was not drawn as
/// asked: filters, and shapes the drawing API refused (each named).
///
/// The drawing runs on the threads of the current rayon pool: the global one (a thread per
/// core) unless it is called inside [`rayon::ThreadPool::install`]. The paths of a group are
/// rasterized ahead, in parallel, and composited in document order, each thread compositing
/// its own rows, so the pixels are the same to the byte at any number of threads. A pool of
/// one thread draws one path after the other.
///
/// ```
/// use casteljau::svg::{parse, render, Options};
/// use casteljau::{Affine, Pixmap};
///
/// let doc = parse(br#"<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">
///     <circle cx="2" cy="2" r="2" fill="red" opacity="0.5"/></svg>"#, &Options::default())
///     .unwrap();
/// let mut pixmap = Pixmap::new(8, 8).unwrap();
/// let warnings = render(&doc.tree, &Affine::scale(2.0, 2.0), &mut pixmap);
/// assert!(warnings.is_empty());
/// // The centre, at half opacity: red 255 × ½ premultiplied.
/// assert_eq!(pixmap.pixel(4, 4), Some([128, 0, 0, 128]));
///
/// // On one thread: the same bytes.
/// let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().unwrap();
/// let mut alone = Pixmap::new(8, 8).unwrap();
/// one.install(|| render(&doc.tree, &Affine::scale(2.0, 2.0), &mut alone));
/// assert!(alone == pixmap);
/// ```
pub fn render(tree: &usvg::Tree, transform: &Affine, pixmap: &mut Pixmap) -> Vec<Warning> {
    let mut ctx = draw::Context::new();
    if !transform.is_finite() {
        ctx.warn("the transform is not finite: nothing drawn".into());
        return ctx.warnings;
    }
    on_the_pool(|| draw::children(tree.root(), *transform, pixmap, &mut ctx));
    ctx.finish()
}

/// Run a drawing on a thread of the current rayon pool (the global one when the caller is on
/// none: its threads then all draw, and the caller waits), with large shaded fills painted by
/// all of them.
fn on_the_pool(draw: impl FnOnce() + Send) {
    let draw = || crate::image::shared(draw);
    if rayon::current_thread_index().is_none() && rayon::current_num_threads() > 1 {
        rayon::scope(|_| draw());
    } else {
        draw();
    }
}

/// Draw one node of a tree (an element found with `usvg::Tree::node_by_id`) as the whole
/// document would draw it, its ancestors' transforms included, and nothing else.
pub(crate) fn render_node(
    node: &usvg::Node,
    transform: &Affine,
    pixmap: &mut Pixmap,
) -> Vec<Warning> {
    let mut ctx = draw::Context::new();
    // The node's ancestors' transform: its absolute one less its own (a group's).
    let own = match node {
        usvg::Node::Group(g) => g.transform(),
        _ => usvg::Transform::identity(),
    };
    let parents = own
        .invert()
        .map(|inv| node.abs_transform().pre_concat(inv))
        .unwrap_or_default();
    let transform = *transform * draw::affine(parents);
    on_the_pool(|| draw::node(node, transform, pixmap, &mut ctx));
    ctx.finish()
}

/// Decode a raster image (PNG, JPEG, GIF, WebP) into a premultiplied pixmap, under the
/// limits SVG images have.
pub(crate) fn decode_raster(data: &[u8]) -> Result<Pixmap, String> {
    draw::decode_image(data)
}

/// Every `.svg` and `.svgz` file under a folder (its subfolders too), sorted: what
/// `casteljau svg DIR` renders.
///
/// Errors: a folder that cannot be read.
pub fn find_documents(dir: &std::path::Path) -> std::io::Result<Vec<PathBuf>> {
    let mut found = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d)?.flatten() {
            let p = entry.path();
            let Ok(kind) = entry.file_type() else {
                continue;
            };
            if kind.is_dir() {
                stack.push(p);
            } else if p
                .extension()
                .and_then(|e| e.to_str())
                .is_some_and(|e| e.eq_ignore_ascii_case("svg") || e.eq_ignore_ascii_case("svgz"))
            {
                found.push(p);
            }
        }
    }
    found.sort();
    Ok(found)
}

/// A drawn document.
#[derive(Debug)]
pub struct Rendered {
    /// The picture, premultiplied.
    pub pixmap: Pixmap,
    /// Everything parsing and drawing reported, in order.
    pub warnings: Vec<Warning>,
}

/// Parse and draw a document at the size [`Options::fit`] says, on
/// [`Options::background`].
///
/// Errors: as [`parse`] and [`output_size`].
pub fn render_data(data: &[u8], options: &Options) -> Result<Rendered, SvgError> {
    let doc = parse(data, options)?;
    let (w, h) = output_size(&doc.tree, options.fit)?;
    let mut pixmap = Pixmap::new(w, h)?;
    if options.background != Color::TRANSPARENT {
        pixmap.fill(options.background);
    }
    let size = doc.tree.size();
    let t = Affine::scale(
        w as f64 / size.width() as f64,
        h as f64 / size.height() as f64,
    );
    let mut warnings = doc.warnings;
    warnings.extend(render(&doc.tree, &t, &mut pixmap));
    Ok(Rendered { pixmap, warnings })
}

#[cfg(test)]
mod tests;
