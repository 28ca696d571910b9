//! One document on every core, the module that shares the drawing among threads: the paths
//! of a group rasterized ahead, in parallel, and composited in document order.
//!
//! Compositing is an order (each path blends onto what the paths before it left), but a
//! path's coverage depends on nothing drawn before it: only on its outline, its transform and
//! the pixmap's size. So the leaves a group draws onto one pixmap (its paths, those of the
//! groups in it that need no layer of their own, and the rest as they come) are taken in
//! windows. While one thread composites a window, in order, the pool rasterizes the paths of
//! the next into recorded coverage ([`crate::raster::Recorded`]), each on its own. A recording
//! is composited with the same calls the rasterizer would have made, so the pixels are the
//! same to the bit as the paths drawn one after the other, at any number of threads (the
//! tests compare them).
//!
//! Anything else in the window (a layer, an image, a path painted by a pattern, whose tile is
//! a drawing of its own) is drawn in place when the compositing reaches it, with its own
//! children taken the same way. Warnings keep the document's order: a path rasterized ahead
//! carries its own to the compositing.
//!
//! The work runs in the current rayon pool: the global one (all cores) unless the caller
//! installs one (`casteljau svg --threads N`). A pool of one thread draws everything in
//! place, without recordings.

use super::draw::{self, drawable, layer_of, parts, plain_shader, Context, Layer, Shape};
use crate::geom::Affine;
use crate::image::Pixmap;
use crate::image::RecordedFill;
use crate::paint::Paint;

/// The most leaves in a window.
const WINDOW_LEAVES: usize = 64;
/// The most bytes the boxes of a window's leaves may hold together (a byte of coverage for
/// each pixel of a path's box, four for a layer's: so its recordings and layers hold at most
/// about 64 MiB), unless one leaf alone holds more.
const WINDOW_BYTES: f64 = (64u64 << 20) as f64;

/// Layers are drawn ahead down to this many layers deep (below, in place, each with its own
/// children taken ahead).
const AHEAD_LAYERS: usize = 4;
/// A layer is drawn ahead only if its drawing recurses less deep than this (its groups, and
/// the contents of masks, clip paths, patterns and nested documents): for the stacks of the
/// pool's threads.
const AHEAD_DEPTH: usize = 48;
// A layer drawn ahead never reaches the layer limit, whose warning is given once in all.
const _: () = assert!(AHEAD_LAYERS + AHEAD_DEPTH < super::MAX_LAYER_DEPTH);

/// What a group draws onto its pixmap, in order.
enum Leaf<'a> {
    /// A path painted by colours and gradients only, rasterized ahead.
    Path(&'a usvg::Path, Affine),
    /// A group on a layer of its own (its transform in the one given), drawn ahead.
    Layer(&'a usvg::Group, Affine),
    /// Anything else, drawn in place.
    Node(&'a usvg::Node, Affine),
}

/// A leaf drawn ahead.
enum Prepared {
    /// A path's parts.
    Path(Vec<Ready>),
    /// A layer (`None`: nothing of it shows), with what its drawing collected.
    Layer(Option<Layer>, Context),
    /// Nothing: the leaf is drawn in place.
    InPlace,
}

/// A path's parts rasterized ahead: each coverage with its paint, or the warning it gave.
enum Ready {
    Coverage(Box<RecordedFill<'static>>),
    Warning(String),
}

/// Draw a group's children onto `pixmap` on every core of the current pool; `false` (nothing
/// drawn) when there is one core, or fewer than two paths to draw at once.
pub(super) fn children(
    group: &usvg::Group,
    transform: Affine,
    pixmap: &mut Pixmap,
    ctx: &mut Context,
) -> bool {
    if rayon::current_num_threads() < 2 {
        return false;
    }
    let layers = ctx.layers();
    let mut leaves = Vec::new();
    collect(group, transform, layers, &mut leaves);
    if leaves
        .iter()
        .filter(|l| !matches!(l, Leaf::Node(..)))
        .nth(1)
        .is_none()
    {
        return false;
    }
    let size = (pixmap.width(), pixmap.height());
    let windows = windows(&leaves, size);
    let mut ready = prepare(windows[0], size, layers);
    for (k, window) in windows.iter().enumerate() {
        let mut next = None;
        rayon::in_place_scope(|s| {
            if let Some(w) = windows.get(k + 1) {
                s.spawn(|_| next = Some(prepare(w, size, layers)));
            }
            composite(window, std::mem::take(&mut ready), pixmap, ctx);
        });
        ready = next.unwrap_or_default();
    }
    true
}

/// How deep drawing `group` recurses, counted up to `limit`: its groups (and texts'), and
/// the contents of masks, clip paths, patterns and nested documents.
fn depth(group: &usvg::Group, limit: usize) -> usize {
    if limit == 0 {
        return 0;
    }
    let mut d = 0;
    let mut within = |g: &usvg::Group| d = d.max(1 + depth(g, limit - 1));
    let mut clip = group.clip_path();
    while let Some(c) = clip {
        within(c.root());
        clip = c.clip_path();
    }
    let mut mask = group.mask();
    while let Some(m) = mask {
        within(m.root());
        mask = m.mask();
    }
    for node in group.children() {
        match node {
            usvg::Node::Group(g) => within(g),
            usvg::Node::Text(t) => within(t.flattened()),
            usvg::Node::Path(p) => {
                let paints = [p.fill().map(|f| f.paint()), p.stroke().map(|s| s.paint())];
                for paint in paints.into_iter().flatten() {
                    if let usvg::Paint::Pattern(pattern) = paint {
                        within(pattern.root());
                    }
                }
            }
            usvg::Node::Image(i) => {
                if let usvg::ImageKind::SVG(tree) = i.kind() {
                    within(tree.root());
                }
            }
        }
    }
    d
}

/// The leaves of `group`, mapped by `transform`, `layers` deep in layers: the children of
/// groups that need no layer (and of texts', their outlines) taken in their place.
fn collect<'a>(group: &'a usvg::Group, transform: Affine, layers: usize, out: &mut Vec<Leaf<'a>>) {
    for node in group.children() {
        let inner = match node {
            usvg::Node::Group(g) => Some(g.as_ref()),
            usvg::Node::Text(t) => Some(t.flattened()),
            _ => None,
        };
        match (node, inner) {
            (_, Some(g)) if !g.should_isolate() => {
                collect(g, transform * draw::affine(g.transform()), layers, out)
            }
            (_, Some(g)) if layers < AHEAD_LAYERS && depth(g, AHEAD_DEPTH) < AHEAD_DEPTH => {
                out.push(Leaf::Layer(g, transform))
            }
            (usvg::Node::Path(p), _) if ahead(p) => out.push(Leaf::Path(p, transform)),
            _ => out.push(Leaf::Node(node, transform)),
        }
    }
}

/// Whether a path's paints need nothing drawn (no pattern).
fn ahead(p: &usvg::Path) -> bool {
    let pattern = |paint: &usvg::Paint| matches!(paint, usvg::Paint::Pattern(_));
    !(p.fill().is_some_and(|f| pattern(f.paint()))
        || p.stroke().is_some_and(|s| pattern(s.paint())))
}

/// The leaves cut into windows of at most [`WINDOW_LEAVES`], whose boxes hold at most
/// [`WINDOW_BYTES`] together (or one leaf).
fn windows<'l, 'a>(leaves: &'l [Leaf<'a>], (w, h): (u32, u32)) -> Vec<&'l [Leaf<'a>]> {
    let mut out = Vec::new();
    let (mut start, mut pixels) = (0, 0.0);
    for (i, leaf) in leaves.iter().enumerate() {
        let boxed = |b: Option<usvg::Rect>, t: Affine| {
            b.and_then(|b| draw::device_box(draw::rect_of(b), t, w, h))
                .map_or(0.0, |(_, _, bw, bh)| bw as f64 * bh as f64)
        };
        // A coverage byte a pixel of a path's box; four bytes a pixel of a layer's.
        let bytes = match leaf {
            Leaf::Path(p, t) => boxed(p.stroke_bounding_box(), *t),
            Leaf::Layer(g, t) => {
                4.0 * boxed(g.stroke_bounding_box(), *t * draw::affine(g.transform()))
            }
            Leaf::Node(..) => 0.0,
        };
        if i > start && (i - start == WINDOW_LEAVES || pixels + bytes > WINDOW_BYTES) {
            out.push(&leaves[start..i]);
            (start, pixels) = (i, 0.0);
        }
        pixels += bytes;
    }
    out.push(&leaves[start..]);
    out
}

/// The leaves of a window drawn ahead, in parallel, for a pixmap of `size` `layers` deep in
/// layers: each path's coverage, each layer.
fn prepare(window: &[Leaf<'_>], size: (u32, u32), layers: usize) -> Vec<Prepared> {
    use rayon::prelude::*;
    window
        .par_iter()
        .map(|leaf| match leaf {
            Leaf::Path(p, t) => Prepared::Path(rasterize(p, *t, size)),
            Leaf::Layer(g, t) => {
                let mut ctx = Context::ahead(layers);
                let t = *t * draw::affine(g.transform());
                ctx.filters_met(g);
                // Its large shaded fills painted on every core too, as in place.
                let layer = crate::image::shared(|| layer_of(g, t, size, &mut ctx));
                Prepared::Layer(layer, ctx)
            }
            Leaf::Node(..) => Prepared::InPlace,
        })
        .collect()
}

/// A path's parts, in its paint order, rasterized for a pixmap of `size`: what
/// `draw::path_into` draws, without the pixmap.
fn rasterize(p: &usvg::Path, transform: Affine, size: (u32, u32)) -> Vec<Ready> {
    let Some((path, aa)) = drawable(p) else {
        return Vec::new();
    };
    let mut out = Vec::new();
    for part in parts(p) {
        let stroke = match &part.shape {
            Shape::Stroke(Err(e)) => {
                out.push(Ready::Warning(part.failed(p, e)));
                continue;
            }
            Shape::Stroke(Ok(s)) => Some(s),
            Shape::Fill(_) => None,
        };
        let Some(shader) = plain_shader(part.paint, part.opacity) else {
            continue;
        };
        let paint = Paint {
            anti_alias: aa,
            ..Paint::shader(shader)
        };
        let done = match (&part.shape, stroke) {
            (Shape::Fill(rule), _) => Pixmap::record_fill(size, &path, paint, *rule, &transform)
                .map_err(|e| e.to_string()),
            (_, Some(stroke)) => Pixmap::record_stroke(size, &path, paint, stroke, &transform)
                .map_err(|e| e.to_string()),
            _ => Ok(None),
        };
        match done {
            Ok(Some(r)) => out.push(Ready::Coverage(Box::new(r))),
            Ok(None) => {}
            Err(e) => out.push(Ready::Warning(part.failed(p, e))),
        }
    }
    out
}

/// Composite a window in order: the paths rasterized ahead from `ready` (those between two
/// leaves drawn in place together, their rows shared among the pool's threads), the rest drawn
/// in place.
fn composite(window: &[Leaf<'_>], ready: Vec<Prepared>, pixmap: &mut Pixmap, ctx: &mut Context) {
    let mut batch: Vec<Box<RecordedFill<'static>>> = Vec::new();
    let flush = |batch: &mut Vec<Box<RecordedFill<'static>>>, pixmap: &mut Pixmap| {
        let fills: Vec<&RecordedFill<'_>> = batch.iter().map(|f| &**f).collect();
        pixmap.composite_recorded(&fills);
        batch.clear();
    };
    for (leaf, ready) in window.iter().zip(ready) {
        match (leaf, ready) {
            (Leaf::Path(..), Prepared::Path(parts)) => {
                for part in parts {
                    match part {
                        Ready::Coverage(r) => batch.push(r),
                        // Warnings say what was not drawn: their order is the document's
                        // whether or not the coverage before them is composited yet.
                        Ready::Warning(w) => ctx.warn(w),
                    }
                }
            }
            (Leaf::Layer(g, _), Prepared::Layer(layer, drawn)) => {
                ctx.absorb(drawn);
                if let Some(layer) = layer {
                    flush(&mut batch, pixmap);
                    layer.draw(g, pixmap, ctx);
                }
            }
            (Leaf::Node(node, t), _) => {
                flush(&mut batch, pixmap);
                draw::node(node, *t, pixmap, ctx);
            }
            _ => {}
        }
    }
    flush(&mut batch, pixmap);
}
