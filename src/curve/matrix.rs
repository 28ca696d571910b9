//! Basis matrices and subdivision matrices.
//!
//! A cubic segment in matrix form is `x(u) = [1 u u² u³] · β · G`, where `G` is the geometry
//! vector (control points, or points and tangents) and `β` the basis matrix of the scheme. Rows
//! of `β` are indexed by the power of `u`, columns by the entry of `G`. The matrices are the ones
//! of the lecture notes this crate follows (and of Foley et al., *Computer Graphics*, §11.2).

use crate::geom::AffineSpace;

/// A 4×4 matrix, row-major.
pub type Mat4 = [[f64; 4]; 4];

/// `β_Z`, the cubic Bézier basis: `G = [b0, b1, b2, b3]`.
pub const BEZIER: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [-3.0, 3.0, 0.0, 0.0],
    [3.0, -6.0, 3.0, 0.0],
    [-1.0, 3.0, -3.0, 1.0],
];

/// `β_H`, the cubic Hermite basis: `G = [p0, p1, d0, d1]`.
pub const HERMITE: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [-3.0, 3.0, -2.0, -1.0],
    [2.0, -2.0, 1.0, 1.0],
];

/// `β_CR`, the uniform Catmull-Rom basis: `G = [p_{i−1}, p_i, p_{i+1}, p_{i+2}]`, tangents
/// `½(p_{i+1} − p_{i−1})`.
pub const CATMULL_ROM: Mat4 = [
    [0.0, 1.0, 0.0, 0.0],
    [-0.5, 0.0, 0.5, 0.0],
    [1.0, -2.5, 2.0, -0.5],
    [-0.5, 1.5, -1.5, 0.5],
];

/// `H_Z1`: the control points of the first half (`t ∈ [0, ½]`) of a cubic are `H_Z1 · B`.
pub const SUBDIVIDE_LEFT: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.5, 0.5, 0.0, 0.0],
    [0.25, 0.5, 0.25, 0.0],
    [0.125, 0.375, 0.375, 0.125],
];

/// `H_Z2`: the control points of the second half (`t ∈ [½, 1]`) of a cubic are `H_Z2 · B`.
pub const SUBDIVIDE_RIGHT: Mat4 = [
    [0.125, 0.375, 0.375, 0.125],
    [0.0, 0.25, 0.5, 0.25],
    [0.0, 0.0, 0.5, 0.5],
    [0.0, 0.0, 0.0, 1.0],
];

/// The row `[1 u u² u³]`.
#[inline]
pub fn power_row(u: f64) -> [f64; 4] {
    [1.0, u, u * u, u * u * u]
}

/// The weights `[1 u u² u³] · β`: one weight per geometry entry.
#[inline]
pub fn weights(basis: &Mat4, u: f64) -> [f64; 4] {
    let r = power_row(u);
    let mut w = [0.0; 4];
    for (j, wj) in w.iter_mut().enumerate() {
        *wj = (0..4).map(|i| r[i] * basis[i][j]).sum();
    }
    w
}

/// Evaluate `[1 u u² u³] · β · G` for a geometry of four points (Bézier, Catmull-Rom: the
/// weights sum to one, so this is an affine combination).
pub fn eval_points<P: AffineSpace>(basis: &Mat4, g: &[P; 4], u: f64) -> P {
    let w = weights(basis, u);
    let o = g[0];
    let mut v = <P::Vector as crate::geom::VectorSpace>::ZERO;
    for j in 1..4 {
        v = v + g[j].diff(o) * w[j];
    }
    o.translate(v)
}

/// Subdivision matrices for degree `n` at parameter `t`: the left part's control points are
/// `L · B` with `L[i][j] = B_j^i(t)`, the right part's are `R · B` with
/// `R[i][j] = B_{j−i}^{n−i}(t)`. At `t = ½` and `n = 3` these are `H_Z1` and `H_Z2`.
pub fn subdivision_matrices(n: usize, t: f64) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let mut left = vec![vec![0.0; n + 1]; n + 1];
    let mut right = vec![vec![0.0; n + 1]; n + 1];
    for i in 0..=n {
        let bl = super::bernstein_basis(i, t);
        left[i][..=i].copy_from_slice(&bl);
        let br = super::bernstein_basis(n - i, t);
        right[i][i..].copy_from_slice(&br);
    }
    (left, right)
}

/// Apply a matrix whose rows each sum to one to a list of points: row `i` of the result is
/// `Σ_j m[i][j] · pts[j]`, written as an affine combination.
pub fn apply<P: AffineSpace>(m: &[Vec<f64>], pts: &[P]) -> Vec<P> {
    m.iter()
        .map(|row| {
            let o = pts[0];
            let mut v = <P::Vector as crate::geom::VectorSpace>::ZERO;
            for (w, p) in row.iter().zip(pts).skip(1) {
                v = v + p.diff(o) * *w;
            }
            o.translate(v)
        })
        .collect()
}

/// Multiply two 4×4 matrices.
pub fn mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut m = [[0.0; 4]; 4];
    for (i, row) in m.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn general_subdivision_matches_hz_constants() {
        let (l, r) = subdivision_matrices(3, 0.5);
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(l[i][j], SUBDIVIDE_LEFT[i][j]);
                assert_eq!(r[i][j], SUBDIVIDE_RIGHT[i][j]);
            }
        }
    }

    #[test]
    fn bezier_weights_are_bernstein() {
        let w = weights(&BEZIER, 0.3);
        for (i, wi) in w.iter().enumerate() {
            assert!((wi - super::super::bernstein(3, i, 0.3)).abs() < 1e-15);
        }
    }

    #[test]
    fn catmull_rom_is_hermite_with_central_tangents() {
        // β_CR = β_H · M where M maps [p-1, p0, p1, p2] to [p0, p1, (p1-p-1)/2, (p2-p0)/2].
        let m: Mat4 = [
            [0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 1.0, 0.0],
            [-0.5, 0.0, 0.5, 0.0],
            [0.0, -0.5, 0.0, 0.5],
        ];
        assert_eq!(mul(&HERMITE, &m), CATMULL_ROM);
    }
}
