//! Binomial coefficients and Bernstein polynomials.

/// The binomial coefficient `C(n, k)` as `f64` (exact up to `n = 56`, then correctly rounded to
/// within a few ulps). Zero when `k > n`.
pub fn binomial(n: usize, k: usize) -> f64 {
    if k > n {
        return 0.0;
    }
    let k = k.min(n - k);
    let mut c = 1.0f64;
    for i in 0..k {
        c = c * (n - i) as f64 / (i + 1) as f64;
    }
    // The stepwise products stay within rounding error of an integer while one is representable.
    if c < 9.0e15 {
        c.round()
    } else {
        c
    }
}

/// The Bernstein polynomial `B_i^n(t) = C(n,i) t^i (1−t)^(n−i)`. Zero when `i > n`.
pub fn bernstein(n: usize, i: usize, t: f64) -> f64 {
    if i > n {
        return 0.0;
    }
    binomial(n, i) * t.powi(i as i32) * (1.0 - t).powi((n - i) as i32)
}

/// All `n + 1` Bernstein polynomials of degree `n` at `t`, computed by the de Casteljau-style
/// recurrence `B_i^n = (1−t) B_i^{n−1} + t B_{i−1}^{n−1}` (stable, no binomials).
pub fn bernstein_basis(n: usize, t: f64) -> Vec<f64> {
    let mut b = vec![0.0; n + 1];
    b[0] = 1.0;
    let s = 1.0 - t;
    for k in 1..=n {
        let mut prev = 0.0;
        for v in b.iter_mut().take(k + 1) {
            let cur = *v;
            *v = s * cur + t * prev;
            prev = cur;
        }
    }
    b
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn binomials() {
        assert_eq!(binomial(5, 2), 10.0);
        assert_eq!(binomial(10, 0), 1.0);
        assert_eq!(binomial(3, 4), 0.0);
        assert_eq!(binomial(30, 15), 155_117_520.0);
    }

    #[test]
    fn basis_matches_closed_form() {
        for n in 1..12 {
            let b = bernstein_basis(n, 0.37);
            for (i, v) in b.iter().enumerate() {
                assert!((v - bernstein(n, i, 0.37)).abs() < 1e-14, "n={n} i={i}");
            }
        }
    }
}
