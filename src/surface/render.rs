//! Drawing patches: a perspective camera, adaptive tessellation, depth order, Lambert shading,
//! and anti-aliasing through the crate's exact-area rasterizer.
//!
//! # Seams
//! Filling adjacent triangles one after another with analytic anti-aliasing blends each shared
//! edge twice (coverage α over α leaves `(1 − α)²` of the background showing): the conflation
//! seam. This renderer never blends one triangle over another. Colour comes from the triangles
//! in back-to-front order, each overwriting every pixel it touches, so a pixel takes the colour
//! of the front-most triangle that touches it. Coverage comes once, from the union of all
//! triangles (each oriented the same way, filled non-zero) through the exact-area rasterizer,
//! and blends that colour over the background. Inside the surface the union covers every pixel
//! fully, so no seam can show; along the silhouette the coverage is exact.
//!
//! # Example
//! ```
//! use casteljau::geom::Point3;
//! use casteljau::surface::render::{render, RenderOptions};
//! use casteljau::surface::BezierPatch;
//!
//! // One bilinear patch, a square tilted towards the camera, shaded into 64 × 64 pixels.
//! let square = BezierPatch::new(1, 1, vec![
//!     Point3::new(-1.0, -1.0, 0.0), Point3::new(-1.0, 1.0, 0.0),
//!     Point3::new(1.0, -1.0, 0.5), Point3::new(1.0, 1.0, 0.5),
//! ])?;
//! let options = RenderOptions { width: 64, height: 64, ..RenderOptions::default() };
//! let (pixmap, mesh) = render(&[square], &options).unwrap();
//! assert_eq!((pixmap.width(), pixmap.height()), (64, 64));
//! assert!(!mesh.triangles.is_empty());
//! // The middle of the image is the surface, not the white background.
//! assert_ne!(pixmap.pixel(32, 32), Some([255, 255, 255, 255]));
//! # Ok::<(), casteljau::surface::SurfaceError>(())
//! ```

pub use super::camera::Camera;
use super::{tessellate, BezierPatch, Mesh};
use crate::geom::{Point, Point3, VectorSpace};
use crate::image::{linear_to_srgb, srgb_to_linear, Color, Pixmap};
use crate::path::PathBuilder;
use crate::raster::{FillRule, RasterError, Rasterizer};

/// How to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RenderOptions {
    /// Image width. Default: 512.
    pub width: u32,
    /// Image height. Default: 512.
    pub height: u32,
    /// Camera yaw around z, degrees (0 looks from +x). Default: 80.
    pub yaw: f64,
    /// Camera pitch above the horizon, degrees. Default: 20.
    pub pitch: f64,
    /// Tessellation flatness, pixels. Default: 0.25.
    pub tolerance: f64,
    /// Draw the isoparametric curves (u, v = 0, ¼, ½, ¾, 1) instead of shading. Default: off.
    pub wireframe: bool,
    /// Draw each patch's control polygons over the picture. Default: off.
    pub control_net: bool,
    /// Surface colour. Default: a warm grey.
    pub color: Color,
    /// Background. Default: white.
    pub background: Color,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            width: 512,
            height: 512,
            yaw: 80.0,
            pitch: 20.0,
            tolerance: 0.25,
            wireframe: false,
            control_net: false,
            color: Color::rgba(205, 180, 140, 255),
            background: Color::WHITE,
        }
    }
}

/// Bounding box of the control points.
fn bounds(patches: &[BezierPatch]) -> (Point3, Point3) {
    let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for p in patches.iter().flat_map(|p| p.controls()) {
        lo = Point3::new(lo.x.min(p.x), lo.y.min(p.y), lo.z.min(p.z));
        hi = Point3::new(hi.x.max(p.x), hi.y.max(p.y), hi.z.max(p.z));
    }
    (lo, hi)
}

/// Render patches; also returns the mesh that was drawn (empty in wireframe mode).
pub fn render(patches: &[BezierPatch], o: &RenderOptions) -> Result<(Pixmap, Mesh), RasterError> {
    if !(o.tolerance.is_finite() && o.tolerance > 0.0 && o.yaw.is_finite() && o.pitch.is_finite()) {
        return Err(RasterError::NonFinite);
    }
    let mut img = Pixmap::new(o.width, o.height)?;
    img.fill(o.background);
    if patches.is_empty() {
        return Ok((img, Mesh::default()));
    }
    let (lo, hi) = bounds(patches);
    let cam = Camera::orbit(lo, hi, o.yaw, o.pitch, o.width, o.height);
    let mut mesh = Mesh::default();
    if o.wireframe {
        draw_isocurves(&mut img, patches, &cam)?;
    } else {
        mesh = tessellate(patches, &cam, o.tolerance);
        shade(&mut img, &mesh, &cam, o)?;
    }
    if o.control_net {
        draw_control_net(&mut img, patches, &cam)?;
    }
    Ok((img, mesh))
}

/// Shade the mesh into `img`: each triangle's pixels through the union's coverage, nearest
/// depth first, lit two-sided (the steps are the comments inside; some 120 lines, as the
/// triangle loop shares the depth buffer, the light and the union).
fn shade(
    img: &mut Pixmap,
    mesh: &Mesh,
    cam: &Camera,
    o: &RenderOptions,
) -> Result<(), RasterError> {
    let (w, h) = (o.width as usize, o.height as usize);
    // Light from over the viewer's left shoulder.
    let light = (cam.up * 0.8 - cam.right * 0.45 - cam.forward * 0.6)
        .normalize()
        .unwrap_or(cam.up);
    let base = [
        srgb_to_linear(o.color.r),
        srgb_to_linear(o.color.g),
        srgb_to_linear(o.color.b),
    ];
    struct Tri {
        pts: [Point; 3],
        inv_z: [f64; 3],
        depth: f64,
        /// Linear-light colour at each vertex (Gouraud).
        color: [[f32; 3]; 3],
    }
    let mut tris: Vec<Tri> = Vec::with_capacity(mesh.triangles.len());
    for t in &mesh.triangles {
        let [a, b, c] = t.map(|i| mesh.positions[i as usize]);
        let (pa, za) = cam.project(a);
        let (pb, zb) = cam.project(b);
        let (pc, zc) = cam.project(c);
        let area2 = (pb - pa).cross(pc - pa);
        if area2.abs() < 1e-12 {
            continue;
        }
        // Two-sided Lambert per vertex: each normal is turned towards the viewer.
        let lit = |i: u32, p: Point3| -> [f32; 3] {
            let mut n = mesh.normals[i as usize];
            if n.dot(cam.eye() - p) < 0.0 {
                n = -n;
            }
            let k = (0.12 + 0.88 * n.dot(light).max(0.0)) as f32;
            base.map(|c| (c * k).min(1.0))
        };
        let (ca, cb, cc) = (lit(t[0], a), lit(t[1], b), lit(t[2], c));
        let (pts, inv_z, color) = if area2 > 0.0 {
            ([pa, pb, pc], [1.0 / za, 1.0 / zb, 1.0 / zc], [ca, cb, cc])
        } else {
            ([pa, pc, pb], [1.0 / za, 1.0 / zc, 1.0 / zb], [ca, cc, cb])
        };
        tris.push(Tri {
            pts,
            inv_z,
            depth: (za + zb + zc) / 3.0,
            color,
        });
    }
    tris.sort_by(|a, b| b.depth.total_cmp(&a.depth));
    // Colour: back to front, each triangle overwriting the pixels it touches where it is
    // nearer than what is there (1/z is linear in screen space; it is evaluated at the pixel
    // centre and clamped to the triangle's own range, so a grazing triangle cannot extrapolate
    // itself in front of its neighbours). Surfaces that pass through each other, as the spout
    // through the body, are resolved per pixel.
    let mut colors = vec![[o.background.r, o.background.g, o.background.b]; w * h];
    let mut nearest = vec![0.0f64; w * h];
    let mut r = Rasterizer::new(o.width, o.height)?;
    for t in &tris {
        r.reset();
        r.begin_contour();
        for k in 0..3 {
            r.add_line(t.pts[k], t.pts[(k + 1) % 3]);
        }
        let [p0, p1, p2] = t.pts;
        let det = (p1 - p0).cross(p2 - p0);
        let (lo, hi) = (
            t.inv_z.iter().copied().fold(f64::INFINITY, f64::min),
            t.inv_z.iter().copied().fold(0.0, f64::max),
        );
        r.rasterize(FillRule::NonZero, |y, x0, cov| {
            let row = y as usize * w + x0 as usize;
            for (k, &c) in cov.iter().enumerate() {
                if c == 0 {
                    continue;
                }
                let q = Point::new(x0 as f64 + k as f64 + 0.5, y as f64 + 0.5);
                let b1 = (q - p0).cross(p2 - p0) / det;
                let b2 = (p1 - p0).cross(q - p0) / det;
                let iz = (t.inv_z[0] * (1.0 - b1 - b2) + t.inv_z[1] * b1 + t.inv_z[2] * b2)
                    .clamp(lo, hi);
                if iz >= nearest[row + k] {
                    nearest[row + k] = iz;
                    let (w1, w2) = (b1.clamp(0.0, 1.0) as f32, b2.clamp(0.0, 1.0) as f32);
                    let w0 = (1.0 - w1 - w2).max(0.0);
                    let sum = w0 + w1 + w2;
                    colors[row + k] = [0, 1, 2].map(|ch| {
                        linear_to_srgb(
                            (t.color[0][ch] * w0 + t.color[1][ch] * w1 + t.color[2][ch] * w2) / sum,
                        )
                    });
                }
            }
        });
    }
    // Coverage: the union, once, blended over the background.
    let mut union = Rasterizer::new(o.width, o.height)?;
    for (p, q) in uncancelled_edges(tris.iter().map(|t| t.pts)) {
        union.begin_contour();
        union.add_line(p, q);
    }
    let bg = o.background.premultiplied();
    let mut data = img.data().to_vec();
    union.rasterize(FillRule::NonZero, |y, x0, cov| {
        for (k, &c) in cov.iter().enumerate() {
            let i = y as usize * w + x0 as usize + k;
            let col = colors[i];
            let a = c as u32;
            for ch in 0..3 {
                data[i * 4 + ch] =
                    crate::image::div255(col[ch] as u32 * a + bg[ch] as u32 * (255 - a));
            }
            data[i * 4 + 3] = crate::image::div255(255 * a + bg[3] as u32 * (255 - a));
        }
    });
    *img = Pixmap::from_data(o.width, o.height, data)?;
    Ok(())
}

/// The edges of triangles (each a closed contour) that do not cancel: an edge from `p` to `q`
/// and one from `q` to `p` (the same points, bit for bit, as the two triangles either side of a
/// mesh edge facing the same way have) add windings that sum to zero everywhere, so dropping
/// both leaves every winding number, and so the non-zero fill, exactly as it was. What remains
/// is the silhouette and the folds, in an order fixed by the points, each edge as often as its
/// net count. Inside the surface the union rasterizer then has no pieces to order: a mesh that
/// projects into a sliver (a control point of 3.4 · 10³⁸ among unit ones) does not give its
/// few pixels every edge of its triangles.
fn uncancelled_edges(tris: impl IntoIterator<Item = [Point; 3]>) -> Vec<(Point, Point)> {
    type Key = (u64, u64);
    let key = |p: Point| -> Key { (p.x.to_bits(), p.y.to_bits()) };
    // (lesser end, greater end, +1 when it runs from the lesser to the greater, else −1)
    let mut edges: Vec<(Key, Key, i32)> = tris
        .into_iter()
        .flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])))
        .map(|(p, q)| {
            let (a, b) = (key(p), key(q));
            if a <= b {
                (a, b, 1)
            } else {
                (b, a, -1)
            }
        })
        .collect();
    edges.sort_unstable();
    let at = |k: Key| Point::new(f64::from_bits(k.0), f64::from_bits(k.1));
    let mut out = Vec::new();
    for run in edges.chunk_by(|e, f| e.0 == f.0 && e.1 == f.1) {
        let net: i32 = run.iter().map(|e| e.2).sum();
        let (a, b) = (at(run[0].0), at(run[0].1));
        let (p, q) = if net > 0 { (a, b) } else { (b, a) };
        for _ in 0..net.unsigned_abs() {
            out.push((p, q));
        }
    }
    out
}

/// Project a 3-D curve densely enough for a smooth stroke.
fn project_curve(cam: &Camera, f: impl Fn(f64) -> Point3) -> Vec<Point> {
    (0..=64)
        .map(|i| cam.project(f(i as f64 / 64.0)).0)
        .collect()
}

fn draw_isocurves(
    img: &mut Pixmap,
    patches: &[BezierPatch],
    cam: &Camera,
) -> Result<(), RasterError> {
    let ink = Color::rgba(40, 40, 60, 255);
    let mut b = PathBuilder::new();
    let mut any = false;
    for p in patches {
        for k in 0..=4 {
            let s = k as f64 / 4.0;
            for line in [
                project_curve(cam, |t| p.eval_unchecked(s, t)),
                project_curve(cam, |t| p.eval_unchecked(t, s)),
            ] {
                if let Some(path) = crate::image::draw::polyline_path(
                    &line,
                    if k == 0 || k == 4 { 1.1 } else { 0.7 },
                ) {
                    for el in path.elements() {
                        b.push(*el);
                    }
                    any = true;
                }
            }
        }
    }
    if any {
        if let Ok(path) = b.finish() {
            img.fill_simple(&path, ink)?;
        }
    }
    Ok(())
}

fn draw_control_net(
    img: &mut Pixmap,
    patches: &[BezierPatch],
    cam: &Camera,
) -> Result<(), RasterError> {
    let red = Color::rgba(200, 30, 30, 200);
    for p in patches {
        let (m, n) = p.degrees();
        for i in 0..=m {
            let line: Vec<Point> = p.row(i).iter().map(|q| cam.project(*q).0).collect();
            img.stroke_polyline(&line, 0.8, red)?;
        }
        for j in 0..=n {
            let line: Vec<Point> = p.column(j).iter().map(|q| cam.project(*q).0).collect();
            img.stroke_polyline(&line, 0.8, red)?;
        }
        for q in p.controls() {
            img.dot(cam.project(*q).0, 1.6, red)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A `k × k` grid of squares, two triangles each, all turning the same way, with its
    /// points shared as a mesh shares them: `(x, y)` moved by `jitter`.
    fn grid(k: usize, jitter: impl Fn(usize, usize) -> (f64, f64)) -> Vec<[Point; 3]> {
        let at = |a: usize, b: usize| {
            let (dx, dy) = jitter(a, b);
            Point::new(2.0 + 3.0 * a as f64 + dx, 2.0 + 3.0 * b as f64 + dy)
        };
        let mut tris = Vec::new();
        for a in 0..k {
            for b in 0..k {
                tris.push([at(a, b), at(a + 1, b), at(a + 1, b + 1)]);
                tris.push([at(a, b), at(a + 1, b + 1), at(a, b + 1)]);
            }
        }
        tris
    }

    fn coverage(edges: impl IntoIterator<Item = (Point, Point)>, w: u32, h: u32) -> Vec<u8> {
        let mut r = Rasterizer::new(w, h).unwrap();
        for (p, q) in edges {
            r.begin_contour();
            r.add_line(p, q);
        }
        let mut out = vec![0u8; (w * h) as usize];
        r.rasterize(FillRule::NonZero, |y, x0, cov| {
            let at = (y * w + x0) as usize;
            out[at..at + cov.len()].copy_from_slice(cov);
        });
        out
    }

    #[test]
    fn a_grid_keeps_its_border_and_a_fold_keeps_both_edges() {
        let tris = grid(6, |_, _| (0.0, 0.0));
        let edges = uncancelled_edges(tris.iter().copied());
        // 72 triangles, 216 edges: the 24 along the border remain.
        assert_eq!(edges.len(), 24);
        let on_border = |p: Point| [p.x, p.y].iter().any(|&v| v == 2.0 || v == 2.0 + 3.0 * 6.0);
        for (p, q) in &edges {
            assert!(on_border(*p) && on_border(*q), "{p:?} {q:?}");
        }
        // Two triangles folded over their shared edge, both turned the same way: that edge
        // runs the same way in each and adds winding twice.
        let (a, b) = (Point::new(0.0, 0.0), Point::new(4.0, 0.0));
        let fold = [
            [a, b, Point::new(2.0, 3.0)],
            [b, a, Point::new(2.0, -3.0)],
            [b, a, Point::new(1.0, 2.0)],
        ];
        let edges = uncancelled_edges(fold);
        // The first two cancel along a–b; the third's b→a is left once.
        assert_eq!(edges.iter().filter(|e| **e == (b, a)).count(), 1);
        assert_eq!(edges.len(), 7);
        let twice = uncancelled_edges([fold[1], fold[2]]);
        assert_eq!(twice.iter().filter(|e| **e == (b, a)).count(), 2);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Rasterized under the non-zero rule, the edges that remain cover exactly what every
        /// triangle's three edges cover: meshes whose points are moved far enough that
        /// triangles fold over their neighbours (each triangle turned to face one way, so that
        /// edges add up as well as cancel), and overlapping loose triangles besides.
        #[test]
        fn what_remains_covers_what_every_edge_covers(
            moves in proptest::collection::vec((-4.0f64..4.0, -4.0f64..4.0), 64),
            loose in proptest::collection::vec(
                proptest::array::uniform3((0.0f64..26.0, 0.0f64..26.0)), 0..6),
        ) {
            let mut tris = grid(7, |a, b| moves[(a * 8 + b) % 64]);
            tris.extend(loose.iter().map(|t| t.map(|(x, y)| Point::new(x, y))));
            // Each turned to face the same way, as `shade` turns them: a folded triangle's
            // edge then runs the way its neighbour's does.
            for t in &mut tris {
                if (t[1] - t[0]).cross(t[2] - t[0]) < 0.0 {
                    t.swap(1, 2);
                }
            }
            let all = tris.iter().flat_map(|t| (0..3).map(move |k| (t[k], t[(k + 1) % 3])));
            let full = coverage(all, 26, 26);
            let kept = coverage(uncancelled_edges(tris.iter().copied()), 26, 26);
            for (k, (f, c)) in full.iter().zip(&kept).enumerate() {
                prop_assert!(f.abs_diff(*c) <= 1, "pixel {k}: {f} against {c}");
            }
        }
    }
}
