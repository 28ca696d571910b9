//! Inputs shared by several tests.

use casteljau::geom::Point;

/// Numbers in `[0, 1)` from a xorshift generator started at `seed` (not 0): the same every run.
pub fn unit_floats(seed: u64) -> impl FnMut() -> f64 {
    let mut state = seed;
    move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The paths bench's random path in an `s × s` image: a start and 200 cubics with control points
/// anywhere in the middle 90 % (xorshift, so the same every run), as `[p0, p1, p2, p3]`.
pub fn random_cubics(s: f64) -> Vec<[Point; 4]> {
    let mut next = unit_floats(0x2545_F491_4F6C_DD1D);
    let mut p = || Point::new(s * (0.05 + 0.9 * next()), s * (0.05 + 0.9 * next()));
    let mut cur = p();
    (0..200)
        .map(|_| {
            let c = [cur, p(), p(), p()];
            cur = c[3];
            c
        })
        .collect()
}
