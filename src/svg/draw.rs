//! Drawing a usvg tree with casteljau's drawing model: each node in document order, groups
//! that need it on layers of their own.

use super::Warning;
use crate::geom::{Affine, Point, Rect};
use crate::image::{Color, Pixmap};
use crate::paint::{
    BlendMode, FilterQuality, Gradient, GradientStop, LinearGradient, Paint, Pattern, PixmapPaint,
    RadialGradient, Shader, SpreadMode,
};
use crate::path::{Path, PathBuilder};
use crate::raster::{FillRule, Mask, MaskType};
use crate::stroke::{LineCap, LineJoin, Stroke, StrokeDash};
use std::collections::HashSet;
use usvg::tiny_skia_path::PathSegment;

/// The largest side of a pattern tile or a decoded image, in pixels.
const MAX_TILE_SIDE: u32 = 1 << 14;
/// The most pixels in a pattern tile (a 64 MiB pixmap).
const MAX_TILE_PIXELS: f64 = (1u64 << 24) as f64;

/// What one render collects on its way down the tree.
pub(super) struct Context {
    /// Warnings, in document order.
    pub warnings: Vec<Warning>,
    /// Filters already warned about (one warning per filter).
    filters_seen: HashSet<String>,
    /// The filters met, in order, and how many elements they were on.
    filter_ids: Vec<String>,
    filtered: usize,
    /// Layers open now, each inside the last.
    layers: usize,
    /// Whether the layer limit was reported.
    layers_warned: bool,
}

impl Context {
    pub(super) fn new() -> Context {
        Context {
            warnings: Vec::new(),
            filters_seen: HashSet::new(),
            filter_ids: Vec::new(),
            filtered: 0,
            layers: 0,
            layers_warned: false,
        }
    }

    /// The warnings, with one for all the filters left out.
    pub(super) fn finish(mut self) -> Vec<Warning> {
        if !self.filter_ids.is_empty() {
            let names: Vec<String> = self.filter_ids.iter().map(|f| format!("'{f}'")).collect();
            let n = self.filtered;
            self.warn(format!(
                "filters are not supported: {n} element{} drawn without {} ({})",
                if n == 1 { "" } else { "s" },
                if n == 1 {
                    "its filter"
                } else {
                    "their filters"
                },
                names.join(", ")
            ));
        }
        self.warnings
    }

    pub(super) fn warn(&mut self, message: String) {
        self.warnings.push(Warning { message });
    }

    /// Count a group's filters (left out).
    pub(super) fn filters_met(&mut self, group: &usvg::Group) {
        for f in group.filters() {
            if !self.filters_seen.contains(f.id()) {
                self.filters_seen.insert(f.id().to_string());
                self.filter_ids.push(f.id().to_string());
            }
            self.filtered += 1;
        }
    }

    /// A context for drawing a layer ahead, on another thread, `layers` deep in layers:
    /// nothing collected yet.
    pub(super) fn ahead(layers: usize) -> Context {
        Context {
            layers,
            ..Context::new()
        }
    }

    /// How many layers deep the drawing is.
    pub(super) fn layers(&self) -> usize {
        self.layers
    }

    /// Take in what a context made by [`Context::ahead`] collected, as if it had been
    /// collected here: its warnings in order, its filters. (Layers are drawn ahead only where
    /// the layer limit cannot be reached: see `svg::threads`.)
    pub(super) fn absorb(&mut self, other: Context) {
        debug_assert!(!other.layers_warned);
        self.warnings.extend(other.warnings);
        for id in other.filter_ids {
            if self.filters_seen.insert(id.clone()) {
                self.filter_ids.push(id);
            }
        }
        self.filtered += other.filtered;
    }
}

/// usvg's rectangle as ours.
pub(super) fn rect_of(r: usvg::Rect) -> Rect {
    Rect::new(
        r.left().into(),
        r.top().into(),
        r.right().into(),
        r.bottom().into(),
    )
}

/// usvg's transform (tiny-skia's order: `sx ky kx sy tx ty`) as ours.
pub(super) fn affine(t: usvg::Transform) -> Affine {
    Affine([t.sx, t.ky, t.kx, t.sy, t.tx, t.ty].map(f64::from))
}

/// A usvg path as ours (the same segments, in the same user units).
fn path_of(data: &usvg::tiny_skia_path::Path) -> Option<Path> {
    let mut b = PathBuilder::new();
    for seg in data.segments() {
        match seg {
            PathSegment::MoveTo(p) => b.move_to(p.x.into(), p.y.into()),
            PathSegment::LineTo(p) => b.line_to(p.x.into(), p.y.into()),
            PathSegment::QuadTo(c, p) => b.quad_to(c.x.into(), c.y.into(), p.x.into(), p.y.into()),
            PathSegment::CubicTo(c1, c2, p) => b.cubic_to(
                c1.x.into(),
                c1.y.into(),
                c2.x.into(),
                c2.y.into(),
                p.x.into(),
                p.y.into(),
            ),
            PathSegment::Close => b.close(),
        };
    }
    b.finish().ok()
}

/// Draw a group's children.
pub(super) fn children(
    group: &usvg::Group,
    transform: Affine,
    pixmap: &mut Pixmap,
    ctx: &mut Context,
) {
    if super::threads::children(group, transform, pixmap, ctx) {
        return;
    }
    for node in group.children() {
        node_into(node, transform, pixmap, ctx);
    }
}

/// Draw one node.
pub(super) fn node(node: &usvg::Node, transform: Affine, pixmap: &mut Pixmap, ctx: &mut Context) {
    node_into(node, transform, pixmap, ctx)
}

fn node_into(node: &usvg::Node, transform: Affine, pixmap: &mut Pixmap, ctx: &mut Context) {
    match node {
        usvg::Node::Group(g) => group_into(g, transform, pixmap, ctx),
        usvg::Node::Path(p) => path_into(p, transform, pixmap, ctx),
        usvg::Node::Image(i) => image_into(i, transform, pixmap, ctx),
        usvg::Node::Text(t) => group_into(t.flattened(), transform, pixmap, ctx),
    }
}

/// The device pixels a rectangle (in the space `transform` maps from) touches, grown by 2 px
/// for anti-aliased edges and cut to the pixmap: `(x, y, w, h)`, or `None` when empty.
pub(super) fn device_box(
    r: Rect,
    transform: Affine,
    w: u32,
    h: u32,
) -> Option<(i32, i32, u32, u32)> {
    let Rect { x0, y0, x1, y1 } = Rect::from_points(r.corners().map(|p| transform * p))?;
    if !(x0.is_finite() && x1.is_finite() && y0.is_finite() && y1.is_finite()) {
        return None;
    }
    let l = (x0.floor() - 2.0).max(0.0);
    let t = (y0.floor() - 2.0).max(0.0);
    let r = (x1.ceil() + 2.0).min(w as f64);
    let b = (y1.ceil() + 2.0).min(h as f64);
    (r > l && b > t).then_some((l as i32, t as i32, (r - l) as u32, (b - t) as u32))
}

fn group_into(group: &usvg::Group, transform: Affine, pixmap: &mut Pixmap, ctx: &mut Context) {
    let transform = transform * affine(group.transform());
    ctx.filters_met(group);
    if !group.should_isolate() {
        children(group, transform, pixmap, ctx);
        return;
    }
    if ctx.layers >= super::MAX_LAYER_DEPTH {
        if !ctx.layers_warned {
            ctx.layers_warned = true;
            ctx.warn(format!(
                "groups nested more than {} layers deep are drawn without their opacity, blend mode, clip and mask",
                super::MAX_LAYER_DEPTH
            ));
        }
        children(group, transform, pixmap, ctx);
        return;
    }
    let size = (pixmap.width(), pixmap.height());
    if let Some(layer) = layer_of(group, transform, size, ctx) {
        layer.draw(group, pixmap, ctx);
    }
}

/// A group drawn on a layer of its own: its pixels (cut to the pixmap's), where they go, and
/// how they are drawn there.
pub(super) struct Layer {
    pixels: Pixmap,
    x: i32,
    y: i32,
    paint: PixmapPaint,
}

/// Draw a group that needs a layer (`transform` with its own in it) onto one, for a pixmap of
/// `(w, h)`: `None` when nothing of it shows there.
pub(super) fn layer_of(
    group: &usvg::Group,
    transform: Affine,
    (w, h): (u32, u32),
    ctx: &mut Context,
) -> Option<Layer> {
    // The group's pixels within the pixmap (nothing outside can show: there are no filters
    // to move pixels in).
    let bounds = if group.filters().is_empty() {
        group.layer_bounding_box()?.to_rect()
    } else {
        // Drawn without its filter: the filter region does not bound the children.
        group
            .stroke_bounding_box()
            .or_else(|| Some(group.layer_bounding_box()?.to_rect()))?
    };
    let (x, y, lw, lh) = device_box(rect_of(bounds), transform, w, h)?;
    let mut layer = Pixmap::new(lw, lh).ok()?;
    let shift = Affine::translate(-(x as f64), -(y as f64)) * transform;
    ctx.layers += 1;
    children(group, shift, &mut layer, ctx);
    ctx.layers -= 1;
    if let Some(clip) = group.clip_path() {
        if let Some(mask) = clip_mask(clip, shift, lw, lh, ctx) {
            let _ = layer.apply_mask(&mask);
        }
    }
    if let Some(mask) = group.mask() {
        apply_svg_mask(mask, shift, &mut layer, ctx);
    }
    let paint = PixmapPaint {
        opacity: group.opacity().get(),
        blend_mode: blend_mode(group.blend_mode()),
        quality: FilterQuality::Nearest,
        ..PixmapPaint::default()
    };
    Some(Layer {
        pixels: layer,
        x,
        y,
        paint,
    })
}

impl Layer {
    /// Draw the layer of `group` onto the pixmap it was made for.
    pub(super) fn draw(&self, group: &usvg::Group, pixmap: &mut Pixmap, ctx: &mut Context) {
        let (x, y) = (self.x, self.y);
        if let Err(e) = pixmap.draw_pixmap(x, y, &self.pixels, &self.paint, &Affine::IDENTITY, None)
        {
            ctx.warn(format!("group '{}' not drawn: {e}", group.id()));
        }
    }
}

/// The coverage of a `clipPath` (the union of its children, each clipped by its own clip
/// path, intersected with the clip path's own clip path) in a `w × h` layer.
fn clip_mask(
    clip: &usvg::ClipPath,
    transform: Affine,
    w: u32,
    h: u32,
    ctx: &mut Context,
) -> Option<Mask> {
    let t = transform * affine(clip.transform());
    let mut mask = Mask::new(w, h).ok()?;
    clip_children(clip.root(), t, &mut mask, ctx);
    if let Some(outer) = clip.clip_path() {
        if let Some(m) = clip_mask(outer, transform, w, h, ctx) {
            let _ = mask.intersect(&m);
        }
    }
    Some(mask)
}

fn clip_children(group: &usvg::Group, transform: Affine, mask: &mut Mask, ctx: &mut Context) {
    for node in group.children() {
        match node {
            usvg::Node::Path(p) => {
                if !p.is_visible() {
                    continue;
                }
                let Some(fill) = p.fill() else { continue };
                let Some(path) = path_of(p.data()) else {
                    continue;
                };
                let aa = p.rendering_mode().use_shape_antialiasing();
                match Mask::from_path(
                    mask.width,
                    mask.height,
                    &path,
                    fill_rule(fill.rule()),
                    aa,
                    &transform,
                ) {
                    Ok(m) => {
                        let _ = mask.union(&m);
                    }
                    Err(e) => ctx.warn(format!("clip path '{}' not drawn: {e}", p.id())),
                }
            }
            usvg::Node::Text(t) => clip_children(t.flattened(), transform, mask, ctx),
            usvg::Node::Group(g) => {
                let t = transform * affine(g.transform());
                match g.clip_path() {
                    Some(clip) => {
                        let Ok(mut inner) = Mask::new(mask.width, mask.height) else {
                            continue;
                        };
                        clip_children(g, t, &mut inner, ctx);
                        if let Some(m) = clip_mask(clip, t, mask.width, mask.height, ctx) {
                            let _ = inner.intersect(&m);
                        }
                        let _ = mask.union(&inner);
                    }
                    None => clip_children(g, t, mask, ctx),
                }
            }
            usvg::Node::Image(_) => {}
        }
    }
}

/// Multiply a layer by an SVG `mask`: its content drawn within its rectangle, as alpha or
/// luminance, times the mask's own mask.
fn apply_svg_mask(mask: &usvg::Mask, transform: Affine, layer: &mut Pixmap, ctx: &mut Context) {
    let (w, h) = (layer.width(), layer.height());
    if mask.root().children().is_empty() {
        layer.fill(Color::TRANSPARENT);
        return;
    }
    let Ok(mut content) = Pixmap::new(w, h) else {
        return;
    };
    children(mask.root(), transform, &mut content, ctx);
    let rect = rect_of(mask.rect().to_rect());
    if let Some(region) = crate::image::draw::polygon_path(&rect.corners())
        .and_then(|p| Mask::from_path(w, h, &p, FillRule::NonZero, true, &transform).ok())
    {
        let _ = content.apply_mask(&region);
    }
    if let Some(inner) = mask.mask() {
        apply_svg_mask(inner, transform, layer, ctx);
    }
    let kind = match mask.kind() {
        usvg::MaskType::Luminance => MaskType::Luminance,
        usvg::MaskType::Alpha => MaskType::Alpha,
    };
    let _ = layer.apply_mask(&Mask::from_pixmap(&content, kind));
}

fn fill_rule(r: usvg::FillRule) -> FillRule {
    match r {
        usvg::FillRule::NonZero => FillRule::NonZero,
        usvg::FillRule::EvenOdd => FillRule::EvenOdd,
    }
}

pub(super) fn blend_mode(m: usvg::BlendMode) -> BlendMode {
    use usvg::BlendMode as B;
    match m {
        B::Normal => BlendMode::SourceOver,
        B::Multiply => BlendMode::Multiply,
        B::Screen => BlendMode::Screen,
        B::Overlay => BlendMode::Overlay,
        B::Darken => BlendMode::Darken,
        B::Lighten => BlendMode::Lighten,
        B::ColorDodge => BlendMode::ColorDodge,
        B::ColorBurn => BlendMode::ColorBurn,
        B::HardLight => BlendMode::HardLight,
        B::SoftLight => BlendMode::SoftLight,
        B::Difference => BlendMode::Difference,
        B::Exclusion => BlendMode::Exclusion,
        B::Hue => BlendMode::Hue,
        B::Saturation => BlendMode::Saturation,
        B::Color => BlendMode::Color,
        B::Luminosity => BlendMode::Luminosity,
        B::PlusLighter => BlendMode::Plus,
    }
}

fn path_into(p: &usvg::Path, transform: Affine, pixmap: &mut Pixmap, ctx: &mut Context) {
    let Some((path, aa)) = drawable(p) else {
        return;
    };
    for part in parts(p) {
        if let Shape::Stroke(Err(e)) = &part.shape {
            ctx.warn(part.failed(p, e));
            continue;
        }
        let Some(painted) = shader_of(part.paint, part.opacity, transform, ctx) else {
            continue;
        };
        let done = painted.paint(aa, |paint| match &part.shape {
            Shape::Fill(rule) => pixmap
                .fill_path(&path, paint, *rule, &transform, None)
                .map_err(|e| e.to_string()),
            Shape::Stroke(stroke) => stroke.as_ref().map_or(Ok(()), |stroke| {
                pixmap
                    .stroke_path(&path, paint, stroke, &transform, None)
                    .map_err(|e| e.to_string())
            }),
        });
        if let Some(Err(e)) = done {
            ctx.warn(part.failed(p, e));
        }
    }
}

/// A path's outline as ours and whether it is anti-aliased; `None` when it is hidden or has
/// no outline.
pub(super) fn drawable(p: &usvg::Path) -> Option<(Path, bool)> {
    if !p.is_visible() {
        return None;
    }
    Some((
        path_of(p.data())?,
        p.rendering_mode().use_shape_antialiasing(),
    ))
}

/// What one part of a path draws: its fill, or its stroke (or why the stroke cannot be).
pub(super) enum Shape {
    Fill(FillRule),
    Stroke(Result<Stroke, String>),
}

/// A path's fill or stroke, with its paint.
pub(super) struct Part<'a> {
    pub shape: Shape,
    pub paint: &'a usvg::Paint,
    pub opacity: f32,
}

impl Part<'_> {
    /// The warning for this part of `p` not drawn, for `e`.
    pub(super) fn failed(&self, p: &usvg::Path, e: impl std::fmt::Display) -> String {
        let verb = match self.shape {
            Shape::Fill(_) => "filled",
            Shape::Stroke(_) => "stroked",
        };
        format!("path '{}' not {verb}: {e}", p.id())
    }
}

/// A path's fill and stroke, in its paint order.
pub(super) fn parts(p: &usvg::Path) -> Vec<Part<'_>> {
    let fill = p.fill().map(|f| Part {
        shape: Shape::Fill(fill_rule(f.rule())),
        paint: f.paint(),
        opacity: f.opacity().get(),
    });
    let stroke = p.stroke().map(|s| Part {
        shape: Shape::Stroke(stroke_of(s)),
        paint: s.paint(),
        opacity: s.opacity().get(),
    });
    if p.paint_order() == usvg::PaintOrder::FillAndStroke {
        fill.into_iter().chain(stroke).collect()
    } else {
        stroke.into_iter().chain(fill).collect()
    }
}

/// usvg's stroke as ours, or why it cannot be one.
fn stroke_of(s: &usvg::Stroke) -> Result<Stroke, String> {
    let dash = match s.dasharray() {
        Some(a) => {
            let a: Vec<f64> = a.iter().map(|&v| v.into()).collect();
            StrokeDash::new(&a, s.dashoffset().into()).map_err(|e| e.to_string())?
        }
        None => None,
    };
    Ok(Stroke {
        width: s.width().get().into(),
        line_cap: match s.linecap() {
            usvg::LineCap::Butt => LineCap::Butt,
            usvg::LineCap::Round => LineCap::Round,
            usvg::LineCap::Square => LineCap::Square,
        },
        line_join: match s.linejoin() {
            usvg::LineJoin::Miter => LineJoin::Miter,
            usvg::LineJoin::MiterClip => LineJoin::MiterClip,
            usvg::LineJoin::Round => LineJoin::Round,
            usvg::LineJoin::Bevel => LineJoin::Bevel,
        },
        miter_limit: f64::from(s.miterlimit().get()).max(1.0),
        dash,
    })
}

/// A paint server made ready: a shader, or a pattern's tile with its transform (in user
/// units) and opacity, which the caller borrows into a shader.
enum Painted {
    Shader(Shader<'static>),
    /// A pattern's tile, the transform from its pixels to user units, its opacity and how
    /// it is sampled.
    Tile(Pixmap, Affine, f32, FilterQuality),
}

impl Painted {
    /// Run `draw` with this as a paint (`None` when the pattern cannot be made one).
    fn paint<R>(self, anti_alias: bool, draw: impl FnOnce(&Paint) -> R) -> Option<R> {
        let tile;
        let shader = match self {
            Painted::Shader(s) => s,
            Painted::Tile(px, t, opacity, quality) => {
                tile = px;
                Pattern::new(&tile, SpreadMode::Repeat, quality, opacity, t).ok()?
            }
        };
        Some(draw(&Paint {
            anti_alias,
            ..Paint::shader(shader)
        }))
    }
}

fn color_of(c: usvg::Color, opacity: f32) -> Color {
    Color::rgba(c.red, c.green, c.blue, (opacity * 255.0).round() as u8)
}

fn gradient_of(g: &usvg::BaseGradient, opacity: f32) -> Option<Gradient> {
    let stops = g
        .stops()
        .iter()
        .map(|s| {
            GradientStop::new(
                s.offset().get().into(),
                color_of(s.color(), s.opacity().get() * opacity),
            )
        })
        .collect();
    let spread = match g.spread_method() {
        usvg::SpreadMethod::Pad => SpreadMode::Pad,
        usvg::SpreadMethod::Reflect => SpreadMode::Reflect,
        usvg::SpreadMethod::Repeat => SpreadMode::Repeat,
    };
    // SVG interpolates colour and alpha apart, as browsers and resvg draw it.
    Some(
        Gradient::new(stops)
            .ok()?
            .with_spread(spread)
            .with_straight_alpha(true),
    )
}

fn shader_of(
    paint: &usvg::Paint,
    opacity: f32,
    transform: Affine,
    ctx: &mut Context,
) -> Option<Painted> {
    match paint {
        usvg::Paint::Pattern(pattern) => {
            let (tile, t, quality) = pattern_tile(pattern, transform, ctx)?;
            Some(Painted::Tile(tile, t, opacity, quality))
        }
        _ => plain_shader(paint, opacity).map(Painted::Shader),
    }
}

/// The shader of a colour or a gradient (`None` for a pattern, or a gradient that paints
/// nothing): paints made without drawing anything.
pub(super) fn plain_shader(paint: &usvg::Paint, opacity: f32) -> Option<Shader<'static>> {
    let pt = |x: f32, y: f32| Point::new(x.into(), y.into());
    match paint {
        usvg::Paint::Color(c) => Some(Shader::Solid(color_of(*c, opacity))),
        usvg::Paint::LinearGradient(lg) => {
            let g = gradient_of(lg, opacity)?;
            LinearGradient::new(
                pt(lg.x1(), lg.y1()),
                pt(lg.x2(), lg.y2()),
                g,
                affine(lg.transform()),
            )
            .ok()
        }
        usvg::Paint::RadialGradient(rg) => {
            let g = gradient_of(rg, opacity)?;
            RadialGradient::new(
                pt(rg.fx(), rg.fy()),
                rg.fr().get().into(),
                pt(rg.cx(), rg.cy()),
                rg.r().get().into(),
                g,
                affine(rg.transform()),
            )
            .ok()
        }
        usvg::Paint::Pattern(_) => None,
    }
}

/// The stretch of a transform along each axis: `(|T·x̂|, |T·ŷ|)`.
fn axis_scales(t: Affine) -> (f64, f64) {
    let [a, b, c, d, _, _] = t.0;
    (a.hypot(b), c.hypot(d))
}

/// A pattern's tile drawn at the device resolution, the transform that maps its pixels into
/// the user space of the shape it paints, and how it is to be sampled.
///
/// The tile's pixels span the pattern's rectangle exactly (its size is the device size
/// rounded, and the content is scaled to fit), so the period is the pattern's own however
/// often it repeats. Where the tile's pixels land on device pixels one for one but a
/// fraction of a pixel off (a pattern at `x = 5` in a document drawn 1.5×), the content is
/// drawn that fraction off inside the tile instead, wrapping round, so that the tile is
/// sampled pixel for pixel and its edges are the content's exact coverage, not a resampling.
fn pattern_tile(
    pattern: &usvg::Pattern,
    transform: Affine,
    ctx: &mut Context,
) -> Option<(Pixmap, Affine, FilterQuality)> {
    let pt = affine(pattern.transform());
    let (sx, sy) = axis_scales(transform * pt);
    let rect = pattern.rect();
    let tw = (f64::from(rect.width()) * sx).round();
    let th = (f64::from(rect.height()) * sy).round();
    if !(tw >= 1.0 && th >= 1.0) {
        return None;
    }
    if tw > MAX_TILE_SIDE as f64 || th > MAX_TILE_SIDE as f64 || tw * th > MAX_TILE_PIXELS {
        ctx.warn(format!(
            "pattern '{}' not drawn: its tile would be {tw} × {th} px (at most {MAX_TILE_SIDE} a side)",
            pattern.id()
        ));
        return None;
    }
    let (kx, ky) = (tw / f64::from(rect.width()), th / f64::from(rect.height()));
    let to_user = pt
        * Affine::translate(rect.x().into(), rect.y().into())
        * Affine::scale(1.0 / kx, 1.0 / ky);
    let content = Affine::scale(kx, ky);
    // One for one with device pixels, and the fraction of a pixel they are off by.
    let [a, b, c, d, e, f] = (transform * to_user).0;
    let one = |v: f64| (v - 1.0).abs() < 1e-9;
    let zero = |v: f64| v.abs() < 1e-9;
    let frac = |v: f64| {
        if zero(v - v.round()) {
            0.0
        } else {
            v - v.floor()
        }
    };
    let aligned = one(a) && one(d) && zero(b) && zero(c);
    let (fx, fy) = (frac(e), frac(f));
    // The content drawn (fx, fy) further on, on a pixmap one pixel larger on each axis that
    // moved, then wrapped round: what passes the tile's far edge is added at its near edge.
    // Exact where the content keeps within its tile (else it would have to be cut there at
    // a fraction of a pixel): otherwise the tile is resampled.
    let inside = || {
        pattern.root().layer_bounding_box().is_some_and(|b| {
            let (w, h) = (f64::from(rect.width()), f64::from(rect.height()));
            let eps = 1e-6 * (w + h);
            f64::from(b.left()) >= -eps
                && f64::from(b.top()) >= -eps
                && f64::from(b.right()) <= w + eps
                && f64::from(b.bottom()) <= h + eps
        })
    };
    let shifted = aligned && (fx, fy) != (0.0, 0.0) && inside();
    if !shifted {
        let mut tile = Pixmap::new(tw as u32, th as u32).ok()?;
        children(pattern.root(), content, &mut tile, ctx);
        let quality = if aligned && (fx, fy) == (0.0, 0.0) {
            FilterQuality::Nearest
        } else {
            FilterQuality::Bicubic
        };
        return Some((tile, to_user, quality));
    }
    let (w, h) = (tw as usize, th as usize);
    let (ww, wh) = (w + (fx > 0.0) as usize, h + (fy > 0.0) as usize);
    let mut wide = Pixmap::new(ww as u32, wh as u32).ok()?;
    children(
        pattern.root(),
        Affine::translate(fx, fy) * content,
        &mut wide,
        ctx,
    );
    let src = wide.data();
    let mut data = vec![0u8; w * h * 4];
    for y in 0..wh {
        for x in 0..ww {
            let (tx, ty) = (x % w, y % h);
            let s = &src[(y * ww + x) * 4..][..4];
            let d = &mut data[(ty * w + tx) * 4..][..4];
            for k in 0..4 {
                d[k] = d[k].saturating_add(s[k]);
            }
        }
    }
    let tile = Pixmap::from_data(w as u32, h as u32, data).ok()?;
    Some((
        tile,
        to_user * Affine::translate(-fx, -fy),
        FilterQuality::Nearest,
    ))
}

fn image_into(image: &usvg::Image, transform: Affine, pixmap: &mut Pixmap, ctx: &mut Context) {
    if !image.is_visible() {
        return;
    }
    let quality = match image.rendering_mode() {
        usvg::ImageRendering::OptimizeQuality | usvg::ImageRendering::HighQuality => {
            FilterQuality::Mitchell
        }
        usvg::ImageRendering::Smooth => FilterQuality::Bilinear,
        usvg::ImageRendering::OptimizeSpeed
        | usvg::ImageRendering::CrispEdges
        | usvg::ImageRendering::Pixelated => FilterQuality::Nearest,
    };
    let data = match image.kind() {
        usvg::ImageKind::SVG(tree) => {
            // A nested document, on a layer of its own as an image is.
            let Ok(mut layer) = Pixmap::new(pixmap.width(), pixmap.height()) else {
                return;
            };
            children(tree.root(), transform, &mut layer, ctx);
            let _ = pixmap.draw_pixmap(
                0,
                0,
                &layer,
                &PixmapPaint::default(),
                &Affine::IDENTITY,
                None,
            );
            return;
        }
        usvg::ImageKind::PNG(d)
        | usvg::ImageKind::JPEG(d)
        | usvg::ImageKind::GIF(d)
        | usvg::ImageKind::WEBP(d) => d,
    };
    let raster = match decode_image(data) {
        Ok(r) => r,
        Err(e) => {
            ctx.warn(format!("image '{}' not drawn: {e}", image.id()));
            return;
        }
    };
    let paint = PixmapPaint {
        quality,
        ..PixmapPaint::default()
    };
    // The image's size is its pixels' in usvg's tree; scaled should a decoder disagree.
    let size = image.size();
    let fit = Affine::scale(
        f64::from(size.width()) / raster.width() as f64,
        f64::from(size.height()) / raster.height() as f64,
    );
    if let Err(e) = pixmap.draw_pixmap(0, 0, &raster, &paint, &(transform * fit), None) {
        ctx.warn(format!("image '{}' not drawn: {e}", image.id()));
    }
}

/// Decode a PNG, JPEG, GIF (its first frame) or WebP image into a premultiplied pixmap, with
/// limits on its size.
pub(super) fn decode_image(data: &[u8]) -> Result<Pixmap, String> {
    let mut reader = image::ImageReader::new(std::io::Cursor::new(data))
        .with_guessed_format()
        .map_err(|e| e.to_string())?;
    let mut limits = image::Limits::default();
    limits.max_image_width = Some(MAX_TILE_SIDE);
    limits.max_image_height = Some(MAX_TILE_SIDE);
    limits.max_alloc = Some(256 << 20);
    reader.limits(limits);
    let rgba = reader.decode().map_err(|e| e.to_string())?.into_rgba8();
    let (w, h) = rgba.dimensions();
    let mut data = rgba.into_raw();
    crate::image::premultiply(&mut data);
    Pixmap::from_data(w, h, data).map_err(|e| e.to_string())
}
