//! Colour glyphs: emoji and colour fonts drawn in their own colours, as RGBA images (see
//! [`ColorFormat`] for how each kind is drawn).

use super::{Font, FontError, GlyphId};
use crate::geom::{Affine, Point, Rect};
use crate::image::{Color, Pixmap};
use crate::paint::{
    BlendMode, FilterQuality, Gradient, GradientStop, LinearGradient, Paint, PixmapPaint,
    RadialGradient, Shader, SpreadMode, SweepGradient,
};
use crate::path::{Path, PathBuilder};
use crate::raster::{FillRule, Mask};
use skrifa::font::glyph::color::{Brush, ColorStop, CompositeMode, Extend, PaintSink};
use skrifa::raw::types::{BoundingBox, Matrix};

/// The most operations (fills, clips, layers, transforms) one colour glyph may take: a paint
/// graph past it is refused rather than painted for minutes.
pub const MAX_PAINT_OPERATIONS: usize = 1 << 16;

/// The largest colour glyph image, pixels a side.
const MAX_SIDE: f64 = 8192.0;

/// How colour glyphs are coloured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ColorOptions {
    /// The `CPAL` palette. Default: 0, the font's first (an index past the last is the first).
    pub palette: u16,
    /// The text's colour, for palette entry `0xFFFF`. Default: black.
    pub foreground: Color,
}

impl Default for ColorOptions {
    fn default() -> Self {
        ColorOptions {
            palette: 0,
            foreground: Color::BLACK,
        }
    }
}

/// Where a glyph's colours come from, and how each is drawn.
///
/// | table | what a glyph is | drawn by |
/// |---|---|---|
/// | `COLR` v1 | a paint graph: outlines filled with solid colours and linear, radial and sweep gradients, through clips, transforms and layers composited with 28 modes | skrifa's traversal into casteljau's drawing API: each outline filled with exact area |
/// | `COLR` v0 | layers of outlines, each one colour | the same |
/// | `SVG ` | an SVG document | casteljau's SVG renderer (no file is read) |
/// | `CBDT`/`CBLC`, `sbix` | PNG images at fixed sizes (strikes) | the strike nearest above the size, scaled with Mitchell–Netravali filtering |
///
/// A glyph that has several is drawn from the first of these. Colours come from a `CPAL`
/// palette ([`ColorOptions::palette`]); entry `0xFFFF` is the text's colour. Images are
/// premultiplied, sRGB-encoded, positioned as [`super::GlyphBitmap`]s are (y-down, relative to
/// the pen origin).
///
/// Malformed colour data (a paint graph with a cycle, more than [`MAX_PAINT_OPERATIONS`]
/// operations, a PNG that does not decode) is an error, which text drawing meets by drawing
/// the glyph's outline instead, counted in [`Font::color_failures`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorFormat {
    /// A `COLR` version 1 paint graph.
    ColrV1,
    /// `COLR` version 0 layers.
    ColrV0,
    /// An OpenType SVG document.
    Svg,
    /// A PNG image in a `CBDT` or `sbix` strike.
    Bitmap,
}

/// A colour glyph drawn: premultiplied sRGB-encoded RGBA pixels, with the top-left corner at
/// `(left, top)` pixels from the pen origin (y-down).
#[derive(Clone, Debug)]
pub struct ColorGlyph {
    /// x of the image's left edge relative to the origin, pixels.
    pub left: i32,
    /// y of the image's top edge relative to the origin, pixels, y-down.
    pub top: i32,
    /// The pixels.
    pub pixmap: Pixmap,
}

impl Font {
    /// Where `glyph`'s colours come from, or `None` for a glyph drawn as an outline only.
    pub fn color_format(&self, glyph: GlyphId) -> Option<ColorFormat> {
        use skrifa::font::glyph::color::ColorVersion;
        if let Some(g) = self.font.color_glyphs().get(glyph.into()) {
            return Some(match g.version() {
                ColorVersion::V1 => ColorFormat::ColrV1,
                ColorVersion::V0 => ColorFormat::ColrV0,
            });
        }
        if self.svg_document(glyph).is_some() {
            return Some(ColorFormat::Svg);
        }
        let bitmap = self
            .font
            .bitmap_strikes()
            .select_bitmap(glyph.into(), None)?;
        matches!(bitmap.pixels(), skrifa::font::glyph::bitmap::Pixels::Png(_))
            .then_some(ColorFormat::Bitmap)
    }

    /// Whether any glyph of the font may have colours (it has a `COLR`, `SVG `, `CBDT` or
    /// `sbix` table): without, [`Font::color_format`] is `None` for every glyph.
    pub fn has_color_glyphs(&self) -> bool {
        self.has_color
    }

    /// How many `CPAL` palettes the font has.
    pub fn palette_count(&self) -> u32 {
        self.font.palettes().len()
    }

    /// How many colour glyphs failed to draw (and were drawn as outlines) since the font was
    /// opened.
    pub fn color_failures(&self) -> usize {
        self.color_failures
            .load(std::sync::atomic::Ordering::Relaxed)
    }

    pub(crate) fn count_color_failure(&self) {
        self.color_failures
            .fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    }

    /// Draw `glyph` in colour at `px_per_em` with the pen origin moved by `(dx, dy)` (pixels,
    /// y-down): `Ok(None)` for a glyph with no colour data (draw its outline instead), an error
    /// for colour data that is malformed (see [`ColorFormat`]).
    ///
    /// ```
    /// use casteljau::font::{ColorFormat, ColorOptions, Font};
    ///
    /// let data = std::fs::read(concat!(
    ///     env!("CARGO_MANIFEST_DIR"),
    ///     "/tests/fixtures/color-fonts/NotoColorEmojiCOLR.subset.ttf"
    /// ))?;
    /// let font = Font::from_vec(data, 0)?;
    /// let dog = font.glyph_id('🐶').unwrap();
    /// assert_eq!(font.color_format(dog), Some(ColorFormat::ColrV1));
    /// let g = font.color_glyph(dog, 64.0, 0.0, 0.0, &ColorOptions::default())?.unwrap();
    /// // About an em wide, above the baseline, and not one colour.
    /// assert!((60..=72).contains(&g.pixmap.width()));
    /// assert!(g.top < -40);
    /// let first = g.pixmap.pixel(g.pixmap.width() / 2, g.pixmap.height() / 2);
    /// assert!((0..g.pixmap.width()).any(|x| g.pixmap.pixel(x, g.pixmap.height() / 3) != first));
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn color_glyph(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        dx: f64,
        dy: f64,
        options: &ColorOptions,
    ) -> Result<Option<ColorGlyph>, FontError> {
        if !(px_per_em.is_finite() && px_per_em > 0.0 && px_per_em <= super::MAX_PX_PER_EM) {
            return Err(FontError::InvalidSize(px_per_em));
        }
        if !(dx.is_finite() && dy.is_finite() && dx.abs() < 1e6 && dy.abs() < 1e6) {
            return Err(FontError::InvalidSize(dx));
        }
        let s = px_per_em / self.units_per_em().max(1) as f64;
        let bad = || FontError::MalformedGlyph(glyph.0);
        if let Some(g) = self.font.color_glyphs().get(glyph.into()) {
            let bounds = super::guarded(|| g.extents())
                .ok_or_else(bad)?
                .map_err(|_| bad())?;
            // A bearing to the top-left corner and a size, the height counted downward.
            let font_box = Rect::new(
                bounds.x_bearing as f64,
                (bounds.y_bearing - bounds.height) as f64,
                (bounds.x_bearing + bounds.width) as f64,
                bounds.y_bearing as f64,
            );
            let Some(canvas) = Canvas::new(font_box, s, dx, dy)? else {
                return Ok(None);
            };
            let mut sink = Painter::new(self, canvas, options);
            let painted = super::guarded(|| g.paint(&mut sink)).ok_or_else(bad)?;
            if painted.is_err() || sink.failed {
                return Err(bad());
            }
            return Ok(Some(sink.finish()));
        }
        if let Some(doc) = self.svg_document(glyph) {
            return self.svg_glyph(glyph, &doc, s, dx, dy).map(Some);
        }
        self.bitmap_glyph(glyph, px_per_em, s, dx, dy)
    }

    /// The OpenType SVG document holding `glyph`, inflated where it is gzipped.
    fn svg_document(&self, glyph: GlyphId) -> Option<Vec<u8>> {
        use skrifa::raw::TableProvider;
        let svg = self.font.tables().svg().ok()?;
        let data = svg.glyph_data(skrifa::GlyphId::new(glyph.0 as u32))?;
        Some(data.to_vec())
    }

    /// An OpenType SVG glyph: its document, drawn in font units (y-down, the glyph origin at
    /// the document's origin), only the element `glyph<ID>` where the document holds several.
    fn svg_glyph(
        &self,
        glyph: GlyphId,
        doc: &[u8],
        s: f64,
        dx: f64,
        dy: f64,
    ) -> Result<ColorGlyph, FontError> {
        let bad = || FontError::MalformedGlyph(glyph.0);
        let options = crate::svg::Options::default();
        let parsed = crate::svg::parse(doc, &options).map_err(|_| bad())?;
        let tree = &parsed.tree;
        let id = format!("glyph{}", glyph.0);
        let node = tree.node_by_id(&id);
        // The ink's box in font units: the element's, or the whole document's.
        let b = match node {
            Some(n) => n.abs_stroke_bounding_box(),
            None => tree.root().abs_stroke_bounding_box(),
        }
        .ok_or_else(bad)?;
        let font_box = Rect::new(
            b.left() as f64,
            -(b.bottom() as f64),
            b.right() as f64,
            -(b.top() as f64),
        );
        let canvas = Canvas::new(font_box, s, dx, dy)?.ok_or_else(bad)?;
        let mut pixmap =
            Pixmap::new(canvas.width, canvas.height).map_err(|_| FontError::TooLarge)?;
        // Font units, y-down as the document is, to the canvas.
        let t = Affine([s, 0.0, 0.0, s, canvas.origin.x, canvas.origin.y]);
        match node {
            Some(n) => crate::svg::render_node(n, &t, &mut pixmap),
            None => crate::svg::render(tree, &t, &mut pixmap),
        };
        Ok(ColorGlyph {
            left: canvas.left,
            top: canvas.top,
            pixmap,
        })
    }

    /// A bitmap glyph (a PNG in a `CBDT` or `sbix` strike), scaled from its strike.
    fn bitmap_glyph(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
        s: f64,
        dx: f64,
        dy: f64,
    ) -> Result<Option<ColorGlyph>, FontError> {
        use skrifa::font::glyph::bitmap::{Origin, Pixels};
        let strikes = self.font.bitmap_strikes();
        let Some(b) = strikes.select_bitmap(glyph.into(), Some(px_per_em as f32)) else {
            return Ok(None);
        };
        let Pixels::Png(png) = b.pixels() else {
            return Ok(None);
        };
        let bad = || FontError::MalformedGlyph(glyph.0);
        let image = crate::svg::decode_raster(png).map_err(|_| bad())?;
        // Strike pixels to output pixels.
        let k = px_per_em / b.ppem().max(1) as f64;
        let (w, h) = (image.width() as f64 * k, image.height() as f64 * k);
        // The corner the inner bearings place, in output pixels from the pen (y-up).
        let cx = b.x_bearing() as f64 * s + b.inner_x_bearing() as f64 * k;
        let cy = b.y_bearing() as f64 * s + b.inner_y_bearing() as f64 * k;
        let top_up = match b.origin() {
            Origin::TopLeft => cy,
            Origin::BottomLeft => cy + h,
        };
        let font_box = Rect::new(cx / s, (top_up - h) / s, (cx + w) / s, top_up / s);
        let Some(canvas) = Canvas::new(font_box, s, dx, dy)? else {
            return Ok(None);
        };
        let mut pixmap =
            Pixmap::new(canvas.width, canvas.height).map_err(|_| FontError::TooLarge)?;
        let paint = PixmapPaint {
            quality: FilterQuality::Mitchell,
            ..PixmapPaint::default()
        };
        // The image's top-left at (cx, top_up) above the pen, scaled by k.
        let t = Affine([
            k,
            0.0,
            0.0,
            k,
            canvas.origin.x + cx,
            canvas.origin.y - top_up,
        ]);
        pixmap
            .draw_pixmap(0, 0, &image, &paint, &t, None)
            .map_err(|_| bad())?;
        Ok(Some(ColorGlyph {
            left: canvas.left,
            top: canvas.top,
            pixmap,
        }))
    }
}

/// The image a colour glyph is drawn into: whole pixels around its box (font units, y-up) at
/// scale `s` with the pen at `(dx, dy)`.
struct Canvas {
    left: i32,
    top: i32,
    width: u32,
    height: u32,
    /// The pen origin in canvas pixels.
    origin: Point,
    s: f64,
}

impl Canvas {
    fn new(b: Rect, s: f64, dx: f64, dy: f64) -> Result<Option<Canvas>, FontError> {
        let x0 = (b.x0 * s + dx).floor();
        let x1 = (b.x1 * s + dx).ceil();
        let y0 = (dy - b.y1 * s).floor();
        let y1 = (dy - b.y0 * s).ceil();
        if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
            return Err(FontError::TooLarge);
        }
        let (w, h) = (x1 - x0, y1 - y0);
        if w <= 0.0 || h <= 0.0 {
            return Ok(None);
        }
        if w > MAX_SIDE || h > MAX_SIDE {
            return Err(FontError::TooLarge);
        }
        Ok(Some(Canvas {
            left: x0 as i32,
            top: y0 as i32,
            width: w as u32,
            height: h as u32,
            origin: Point::new(dx - x0, dy - y0),
            s,
        }))
    }

    /// Font units (y-up) to canvas pixels (y-down).
    fn transform(&self) -> Affine {
        Affine([self.s, 0.0, 0.0, -self.s, self.origin.x, self.origin.y])
    }
}

/// skrifa's paint calls into layers, clips and fills on a canvas.
struct Painter<'f> {
    font: &'f Font,
    canvas: Canvas,
    palette: Vec<Color>,
    foreground: Color,
    /// Font units to canvas pixels, one per transform pushed.
    transforms: Vec<Affine>,
    /// The clip coverage, one per clip pushed (the whole canvas at the bottom).
    clips: Vec<Option<Mask>>,
    /// The layers, each with the mode it composites with (the canvas at the bottom).
    layers: Vec<(Pixmap, CompositeMode)>,
    operations: usize,
    failed: bool,
}

impl<'f> Painter<'f> {
    fn new(font: &'f Font, canvas: Canvas, options: &ColorOptions) -> Painter<'f> {
        let palettes = font.font.palettes();
        let palette = palettes
            .get(options.palette as u32)
            .or_else(|| palettes.get(0))
            .map(|p| {
                p.colors()
                    .iter()
                    .map(|c| Color::rgba(c.red, c.green, c.blue, c.alpha))
                    .collect()
            })
            .unwrap_or_default();
        let base = Pixmap::new(canvas.width, canvas.height).expect("the canvas size is checked");
        Painter {
            font,
            transforms: vec![canvas.transform()],
            canvas,
            palette,
            foreground: options.foreground,
            clips: vec![None],
            layers: vec![(base, CompositeMode::SrcOver)],
            operations: 0,
            failed: false,
        }
    }

    /// Whether painting goes on: false once an operation failed or the budget is spent.
    fn go(&mut self) -> bool {
        self.operations += 1;
        if self.operations > MAX_PAINT_OPERATIONS {
            self.failed = true;
        }
        !self.failed
    }

    /// Draw on the top layer through the current clip; a failure marks the glyph failed.
    fn paint_layer<E>(&mut self, draw: impl FnOnce(&mut Pixmap, Option<&Mask>) -> Result<(), E>) {
        let clip = self.clips.last().and_then(Option::as_ref);
        let layer = &mut self
            .layers
            .last_mut()
            .expect("the canvas is never popped")
            .0;
        if draw(layer, clip).is_err() {
            self.failed = true;
        }
    }

    fn transform(&self) -> Affine {
        *self
            .transforms
            .last()
            .expect("the base transform is never popped")
    }

    fn color(&self, index: u16, alpha: f32) -> Color {
        let c = if index == 0xFFFF {
            self.foreground
        } else {
            self.palette
                .get(index as usize)
                .copied()
                .unwrap_or(Color::BLACK)
        };
        let a = (c.a as f32 * alpha.clamp(0.0, 1.0)).round() as u8;
        Color::rgba(c.r, c.g, c.b, a)
    }

    fn gradient(&self, stops: &[ColorStop], extend: Extend) -> Option<Gradient> {
        let stops = stops
            .iter()
            .map(|s| GradientStop::new(s.offset as f64, self.color(s.palette_index, s.alpha)))
            .collect();
        let spread = match extend {
            Extend::Repeat => SpreadMode::Repeat,
            Extend::Reflect => SpreadMode::Reflect,
            _ => SpreadMode::Pad,
        };
        Gradient::new(stops).ok().map(|g| g.with_spread(spread))
    }

    /// The brush as a shader in font units, `brush_transform` (font units to font units)
    /// applied to it.
    fn shader(&self, brush: &Brush<'_>, brush_transform: Affine) -> Option<Shader<'static>> {
        let p = |q: skrifa::raw::types::Point<f32>| Point::new(q.x as f64, q.y as f64);
        match *brush {
            Brush::Solid {
                palette_index,
                alpha,
            } => Some(Shader::Solid(self.color(palette_index, alpha))),
            Brush::LinearGradient {
                p0,
                p1,
                color_stops,
                extend,
            } => {
                let g = self.gradient(color_stops, extend)?;
                LinearGradient::new(p(p0), p(p1), g, brush_transform).ok()
            }
            Brush::RadialGradient {
                c0,
                r0,
                c1,
                r1,
                color_stops,
                extend,
            } => {
                let g = self.gradient(color_stops, extend)?;
                let (r0, r1) = (r0.max(0.0) as f64, r1.max(0.0) as f64);
                RadialGradient::new(p(c0), r0, p(c1), r1, g, brush_transform).ok()
            }
            Brush::SweepGradient {
                c0,
                start_angle,
                end_angle,
                color_stops,
                extend,
            } => {
                let g = self.gradient(color_stops, extend)?;
                // skrifa gives the angles clockwise on the design grid (360° less the table's
                // counter-clockwise ones), and the shader measures from +x toward +y of its
                // own space: so that space is the design grid flipped in y.
                let flip = Affine([1.0, 0.0, 0.0, -1.0, 0.0, 0.0]);
                let c = Point::new(c0.x as f64, -(c0.y as f64));
                let (a0, a1) = (start_angle as f64, end_angle as f64);
                SweepGradient::new(c, a0, a1, g, brush_transform * flip).ok()
            }
        }
    }

    /// The outline of a glyph of the font as a path in font units (empty for none).
    fn glyph_path(&mut self, glyph: skrifa::GlyphId) -> Option<Path> {
        let g = GlyphId(glyph.to_u32().min(u16::MAX as u32) as u16);
        match self.font.outlines.get(self.font, g) {
            Ok(Some(o)) => o.to_path().ok(),
            Ok(None) => Some(Path::default()),
            Err(_) => None,
        }
    }

    fn push_clip_path(&mut self, path: &Path) {
        let (w, h) = (self.canvas.width, self.canvas.height);
        let t = self.transform();
        let clip = if path.elements().is_empty() {
            Mask::new(w, h).ok()
        } else {
            Mask::from_path(w, h, path, FillRule::NonZero, true, &t).ok()
        };
        let Some(mut clip) = clip else {
            self.failed = true;
            self.clips.push(None);
            return;
        };
        if let Some(Some(outer)) = self.clips.last() {
            let _ = clip.intersect(outer);
        }
        self.clips.push(Some(clip));
    }

    fn finish(mut self) -> ColorGlyph {
        let (pixmap, _) = self.layers.swap_remove(0);
        ColorGlyph {
            left: self.canvas.left,
            top: self.canvas.top,
            pixmap,
        }
    }
}

fn affine(m: Matrix<f32>) -> Affine {
    Affine([m.xx, m.yx, m.xy, m.yy, m.dx, m.dy].map(|v| v as f64))
}

fn blend_mode(m: CompositeMode) -> BlendMode {
    use CompositeMode as C;
    match m {
        C::Clear => BlendMode::Clear,
        C::Src => BlendMode::Source,
        C::Dest => BlendMode::Destination,
        C::DestOver => BlendMode::DestinationOver,
        C::SrcIn => BlendMode::SourceIn,
        C::DestIn => BlendMode::DestinationIn,
        C::SrcOut => BlendMode::SourceOut,
        C::DestOut => BlendMode::DestinationOut,
        C::SrcAtop => BlendMode::SourceAtop,
        C::DestAtop => BlendMode::DestinationAtop,
        C::Xor => BlendMode::Xor,
        C::Plus => BlendMode::Plus,
        C::Screen => BlendMode::Screen,
        C::Overlay => BlendMode::Overlay,
        C::Darken => BlendMode::Darken,
        C::Lighten => BlendMode::Lighten,
        C::ColorDodge => BlendMode::ColorDodge,
        C::ColorBurn => BlendMode::ColorBurn,
        C::HardLight => BlendMode::HardLight,
        C::SoftLight => BlendMode::SoftLight,
        C::Difference => BlendMode::Difference,
        C::Exclusion => BlendMode::Exclusion,
        C::Multiply => BlendMode::Multiply,
        C::HslHue => BlendMode::Hue,
        C::HslSaturation => BlendMode::Saturation,
        C::HslColor => BlendMode::Color,
        C::HslLuminosity => BlendMode::Luminosity,
        _ => BlendMode::SourceOver,
    }
}

impl PaintSink for Painter<'_> {
    fn push_transform(&mut self, transform: Matrix<f32>) {
        let t = self.transform() * affine(transform);
        self.transforms.push(t);
        if !t.is_finite() {
            self.failed = true;
        }
        self.go();
    }

    fn pop_transform(&mut self) {
        if self.transforms.len() > 1 {
            self.transforms.pop();
        }
    }

    fn push_clip_glyph(&mut self, glyph: skrifa::GlyphId) {
        if !self.go() {
            self.clips.push(None);
            return;
        }
        match self.glyph_path(glyph) {
            Some(path) => self.push_clip_path(&path),
            None => {
                self.failed = true;
                self.clips.push(None);
            }
        }
    }

    fn push_clip_box(&mut self, b: BoundingBox<f32>) {
        if !self.go() {
            self.clips.push(None);
            return;
        }
        let mut p = PathBuilder::new();
        p.move_to(b.x_min as f64, b.y_min as f64);
        p.line_to(b.x_max as f64, b.y_min as f64);
        p.line_to(b.x_max as f64, b.y_max as f64);
        p.line_to(b.x_min as f64, b.y_max as f64);
        p.close();
        match p.finish() {
            Ok(path) => self.push_clip_path(&path),
            Err(_) => {
                self.failed = true;
                self.clips.push(None);
            }
        }
    }

    fn pop_clip(&mut self) {
        if self.clips.len() > 1 {
            self.clips.pop();
        }
    }

    fn fill(&mut self, brush: Brush<'_>) {
        if !self.go() {
            return;
        }
        let Some(shader) = self.shader(&brush, self.transform()) else {
            return;
        };
        let (w, h) = (self.canvas.width as f64, self.canvas.height as f64);
        let r = Rect::new(0.0, 0.0, w, h);
        self.paint_layer(|layer, clip| {
            layer.fill_rect(r, &Paint::shader(shader), &Affine::IDENTITY, clip)
        });
    }

    fn fill_glyph(
        &mut self,
        glyph: skrifa::GlyphId,
        brush_transform: Option<Matrix<f32>>,
        brush: Brush<'_>,
    ) {
        if !self.go() {
            return;
        }
        let Some(path) = self.glyph_path(glyph) else {
            self.failed = true;
            return;
        };
        if path.elements().is_empty() {
            return;
        }
        let bt = brush_transform.map_or(Affine::IDENTITY, affine);
        let Some(shader) = self.shader(&brush, bt) else {
            return;
        };
        let t = self.transform();
        self.paint_layer(|layer, clip| {
            layer.fill_path(&path, &Paint::shader(shader), FillRule::NonZero, &t, clip)
        });
    }

    fn push_layer(&mut self, mode: CompositeMode) {
        self.go();
        match Pixmap::new(self.canvas.width, self.canvas.height) {
            Ok(p) => self.layers.push((p, mode)),
            Err(_) => self.failed = true,
        }
    }

    fn pop_layer(&mut self) {
        if self.layers.len() < 2 {
            return;
        }
        let (top, mode) = self.layers.pop().expect("checked above");
        let paint = PixmapPaint {
            blend_mode: blend_mode(mode),
            quality: FilterQuality::Nearest,
            ..PixmapPaint::default()
        };
        let below = &mut self.layers.last_mut().expect("checked above").0;
        if below
            .draw_pixmap(0, 0, &top, &paint, &Affine::IDENTITY, None)
            .is_err()
        {
            self.failed = true;
        }
    }
}
