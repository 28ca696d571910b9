//! Adaptive tessellation of patches into triangle meshes, to a flatness tolerance measured in
//! pixels after projection.

use super::camera::Camera;
use super::BezierPatch;
use crate::curve::bezier::de_casteljau;
use crate::curve::Line;
use crate::geom::{Point, Point3, Vec3};

/// A triangle mesh with a normal per vertex.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    /// Vertex positions.
    pub positions: Vec<Point3>,
    /// Unit normals, one per vertex (from the surface, never NaN).
    pub normals: Vec<Vec3>,
    /// Triangles as indices into `positions`.
    pub triangles: Vec<[u32; 3]>,
}

impl Mesh {
    /// Wavefront OBJ text: `v`, `vn` and `f a//a b//b c//c` lines (1-based).
    pub fn to_obj(&self) -> String {
        use core::fmt::Write;
        let mut s = String::from("# casteljau tessellation\n");
        for p in &self.positions {
            let _ = writeln!(s, "v {} {} {}", p.x, p.y, p.z);
        }
        for n in &self.normals {
            let _ = writeln!(s, "vn {} {} {}", n.x, n.y, n.z);
        }
        for t in &self.triangles {
            let [a, b, c] = t.map(|i| i + 1);
            let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
        }
        s
    }
}

/// The deepest subdivision level: at most 2^7 × 2^7 quads per patch.
const MAX_LEVEL: u32 = 7;

/// Subdivision levels a projected control polygon needs so that each of its `2^level`
/// uniform pieces has its projected control points within `tol` px of the projected chord.
/// Perspective maps the curve into the convex hull of its projected control points (for points
/// in front of the camera), so this bounds the projected curve's distance from its chords.
fn curve_level(cam: &Camera, pts: &[Point3], tol: f64, depth: u32) -> u32 {
    let proj: Vec<Point> = pts.iter().map(|p| cam.project(*p).0).collect();
    let chord = Line::new(proj[0], proj[proj.len() - 1]);
    let err = proj[1..proj.len() - 1]
        .iter()
        .map(|p| chord.distance_to(*p))
        .fold(0.0, f64::max);
    if err <= tol || depth >= MAX_LEVEL {
        return 0;
    }
    let (l, r) = crate::curve::bezier::split_points(pts, 0.5);
    1 + curve_level(cam, &l, tol, depth + 1).max(curve_level(cam, &r, tol, depth + 1))
}

/// Levels a patch needs so that each of its uniform sub-patches is within `tol` px of the
/// bilinear quad through its projected corners.
fn patch_level(cam: &Camera, p: &BezierPatch, tol: f64, depth: u32) -> u32 {
    let (m, n) = p.degrees();
    let c = [
        p.control(0, 0),
        p.control(0, n),
        p.control(m, 0),
        p.control(m, n),
    ]
    .map(|q| cam.project(q).0);
    let mut err: f64 = 0.0;
    for i in 0..=m {
        for j in 0..=n {
            let (s, t) = (i as f64 / m as f64, j as f64 / n as f64);
            let bil = c[0].lerp(c[1], t).lerp(c[2].lerp(c[3], t), s);
            err = err.max(cam.project(p.control(i, j)).0.distance(bil));
        }
    }
    if err <= tol || depth >= MAX_LEVEL {
        return 0;
    }
    1 + p
        .subdivide()
        .iter()
        .map(|q| patch_level(cam, q, tol, depth + 1))
        .max()
        .unwrap_or(0)
}

/// Tessellate patches for a camera: each patch becomes a uniform grid whose level comes from
/// its own projected flatness (so near patches get more triangles than far ones). The vertices
/// on each boundary are placed by that boundary curve's own level, computed from the curve
/// alone, so two patches that share a boundary put identical vertices on it and no crack opens
/// where their levels differ.
pub fn tessellate(patches: &[BezierPatch], cam: &Camera, tolerance_px: f64) -> Mesh {
    let tol = tolerance_px.max(1e-3);
    let mut mesh = Mesh::default();
    for p in patches {
        let (m, n) = p.degrees();
        let edges = [p.row(0), p.row(m), p.column(0), p.column(n)];
        let edge_levels = edges.each_ref().map(|e| curve_level(cam, e, tol, 0));
        let level = patch_level(cam, p, tol, 0).max(edge_levels.iter().copied().max().unwrap_or(0));
        let k = 1usize << level;
        let base = mesh.positions.len() as u32;
        for a in 0..=k {
            for b in 0..=k {
                let (u, v) = (a as f64 / k as f64, b as f64 / k as f64);
                // On a boundary, follow that boundary curve's own, coarser, sampling.
                let snapped = if a == 0 || a == k {
                    let e = if a == 0 { 0 } else { 1 };
                    snap(&edges[e], edge_levels[e], level, b)
                } else if b == 0 || b == k {
                    let e = if b == 0 { 2 } else { 3 };
                    snap(&edges[e], edge_levels[e], level, a)
                } else {
                    None
                };
                mesh.positions
                    .push(snapped.unwrap_or_else(|| p.eval_unchecked(u, v)));
                mesh.normals.push(p.normal(u, v));
            }
        }
        let id = |a: usize, b: usize| base + (a * (k + 1) + b) as u32;
        for a in 0..k {
            for b in 0..k {
                mesh.triangles
                    .push([id(a, b), id(a + 1, b), id(a + 1, b + 1)]);
                mesh.triangles
                    .push([id(a, b), id(a + 1, b + 1), id(a, b + 1)]);
            }
        }
    }
    mesh
}

/// The position of sample `idx` of `2^level` on a boundary curve whose own level is
/// `edge_level ≤ level`: on the chord between the curve's coarse samples.
fn snap(curve: &[Point3], edge_level: u32, level: u32, idx: usize) -> Option<Point3> {
    let step = 1usize << (level - edge_level.min(level));
    let coarse = 1usize << edge_level.min(level);
    let (lo, rem) = (idx / step, idx % step);
    let at = |c: usize| de_casteljau(curve, c as f64 / coarse as f64);
    if rem == 0 {
        return Some(at(lo));
    }
    let f = rem as f64 / step as f64;
    let (a, b) = (at(lo), at(lo + 1));
    Some(Point3::new(
        a.x + (b.x - a.x) * f,
        a.y + (b.y - a.y) * f,
        a.z + (b.z - a.z) * f,
    ))
}
