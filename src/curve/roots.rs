//! Real roots of low-degree polynomials, and of Bernstein polynomials of any degree.

/// Real roots of `a + b·t + c·t²`, in ascending order. A polynomial that is identically zero
/// has no isolated roots and gives none.
pub fn solve_quadratic(a: f64, b: f64, c: f64) -> Vec<f64> {
    let scale = a.abs().max(b.abs()).max(c.abs());
    if scale == 0.0 || !scale.is_finite() {
        return Vec::new();
    }
    let (a, b, c) = (a / scale, b / scale, c / scale);
    if c.abs() < 1e-14 {
        if b.abs() < 1e-14 {
            return Vec::new();
        }
        return vec![-a / b];
    }
    let disc = b * b - 4.0 * a * c;
    if disc < 0.0 {
        return Vec::new();
    }
    if disc == 0.0 {
        return vec![-b / (2.0 * c)];
    }
    // Numerically stable form: avoid cancellation in -b ± sqrt(disc).
    let q = -0.5 * (b + b.signum() * disc.sqrt());
    let (r1, r2) = if q == 0.0 {
        (0.0, -b / c)
    } else {
        (q / c, a / q)
    };
    if r1 <= r2 {
        vec![r1, r2]
    } else {
        vec![r2, r1]
    }
}

/// Real roots of `a + b·t + c·t² + d·t³`, in ascending order.
pub fn solve_cubic(a: f64, b: f64, c: f64, d: f64) -> Vec<f64> {
    let scale = a.abs().max(b.abs()).max(c.abs()).max(d.abs());
    if scale == 0.0 || !scale.is_finite() {
        return Vec::new();
    }
    if (d / scale).abs() < 1e-12 {
        return solve_quadratic(a, b, c);
    }
    // Monic t³ + p2 t² + p1 t + p0, then the trigonometric / Cardano method.
    let (p2, p1, p0) = (c / d, b / d, a / d);
    let q = (3.0 * p1 - p2 * p2) / 9.0;
    let r = (9.0 * p2 * p1 - 27.0 * p0 - 2.0 * p2 * p2 * p2) / 54.0;
    let disc = q * q * q + r * r;
    let shift = p2 / 3.0;
    let mut roots = if disc > 0.0 {
        let s = (r + disc.sqrt()).cbrt();
        let t = (r - disc.sqrt()).cbrt();
        vec![s + t - shift]
    } else if q == 0.0 {
        vec![r.cbrt() - shift]
    } else {
        let theta = (r / (-q * q * q).sqrt()).clamp(-1.0, 1.0).acos();
        let m = 2.0 * (-q).sqrt();
        vec![
            m * (theta / 3.0).cos() - shift,
            m * ((theta + 2.0 * core::f64::consts::PI) / 3.0).cos() - shift,
            m * ((theta + 4.0 * core::f64::consts::PI) / 3.0).cos() - shift,
        ]
    };
    // One Newton step each sharpens roots near multiple roots.
    for t in roots.iter_mut() {
        let f = a + *t * (b + *t * (c + *t * d));
        let df = b + *t * (2.0 * c + *t * 3.0 * d);
        if df != 0.0 {
            let n = *t - f / df;
            if n.is_finite() {
                *t = n;
            }
        }
    }
    roots.sort_by(f64::total_cmp);
    roots
}

/// Roots in `[0, 1]` of the 1-D Bernstein polynomial with coefficients `coeffs`, found by
/// recursive de Casteljau subdivision: a sub-interval whose coefficients all have one sign holds
/// no root (convex hull property). Depth is bounded, so any input terminates; roots closer than
/// about 1e-12 apart merge.
pub(crate) fn bernstein_roots(coeffs: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    if coeffs.len() < 2 || coeffs.iter().any(|c| !c.is_finite()) {
        return out;
    }
    let scale = coeffs.iter().fold(0.0f64, |m, c| m.max(c.abs()));
    if scale == 0.0 {
        return out;
    }
    let c: Vec<f64> = coeffs.iter().map(|v| v / scale).collect();
    isolate(&c, 0.0, 1.0, 0, &mut out);
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-10);
    out
}

fn isolate(c: &[f64], t0: f64, t1: f64, depth: u32, out: &mut Vec<f64>) {
    let pos = c.iter().all(|&v| v > 0.0);
    let neg = c.iter().all(|&v| v < 0.0);
    if pos || neg {
        return;
    }
    if depth >= 48 || t1 - t0 < 1e-13 {
        out.push(0.5 * (t0 + t1));
        return;
    }
    let (l, r) = split_1d(c, 0.5);
    let tm = 0.5 * (t0 + t1);
    isolate(&l, t0, tm, depth + 1, out);
    isolate(&r, tm, t1, depth + 1, out);
}

/// de Casteljau split of 1-D Bernstein coefficients.
pub(crate) fn split_1d(c: &[f64], t: f64) -> (Vec<f64>, Vec<f64>) {
    let n = c.len();
    let mut work = c.to_vec();
    let mut left = Vec::with_capacity(n);
    let mut right = vec![0.0; n];
    for k in 0..n {
        left.push(work[0]);
        right[n - 1 - k] = work[n - 1 - k];
        for i in 0..n - 1 - k {
            work[i] += (work[i + 1] - work[i]) * t;
        }
    }
    (left, right)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quadratic_roots() {
        assert_eq!(solve_quadratic(-1.0, 0.0, 1.0), vec![-1.0, 1.0]);
        assert_eq!(solve_quadratic(2.0, -1.0, 0.0), vec![2.0]);
        assert!(solve_quadratic(1.0, 0.0, 1.0).is_empty());
        assert!(solve_quadratic(0.0, 0.0, 0.0).is_empty());
    }

    #[test]
    fn cubic_roots() {
        // (t-1)(t-2)(t-3) = t³ - 6t² + 11t - 6
        let r = solve_cubic(-6.0, 11.0, -6.0, 1.0);
        assert_eq!(r.len(), 3);
        for (a, b) in r.iter().zip([1.0, 2.0, 3.0]) {
            assert!((a - b).abs() < 1e-9, "{r:?}");
        }
        let r = solve_cubic(-1.0, 0.0, 0.0, 1.0);
        assert!((r[0] - 1.0).abs() < 1e-12);
    }

    #[test]
    fn bernstein_roots_find_crossings() {
        // 1-D quadratic Bernstein (1, -1, 1): p(t) = 1 - 4t + 4t², double root at 1/2 is a touch;
        // (1, -2, 1): p = 1 - 6t + 6t², roots (3 ± √3)/6.
        let r = bernstein_roots(&[1.0, -2.0, 1.0]);
        assert_eq!(r.len(), 2);
        assert!((r[0] - (3.0 - 3f64.sqrt()) / 6.0).abs() < 1e-9);
        assert!(bernstein_roots(&[1.0, 2.0, 3.0]).is_empty());
        assert!(bernstein_roots(&[0.0, 0.0]).is_empty());
    }
}
