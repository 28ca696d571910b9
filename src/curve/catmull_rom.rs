//! Catmull-Rom splines: uniform, centripetal and chordal (Yuksel, Schaefer and Keyser, "On the
//! parameterization of Catmull-Rom curves", 2009/2011), and Kochanek-Bartels (TCB) splines.

use super::{check_finite, CurveError, PiecewiseCubic};
use crate::geom::{AffineSpace, VectorSpace};

/// How knots are spaced: `t_{i+1} − t_i = |p_{i+1} − p_i|^α`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Parameterization {
    /// `α = 0`: equal spacing; tangents `½(p_{i+1} − p_{i−1})`, basis matrix `β_CR`.
    Uniform,
    /// `α = ½`: never forms cusps or self-intersections within a segment (Yuksel et al.).
    Centripetal,
    /// `α = 1`: spacing by chord length.
    Chordal,
    /// Any `α ∈ [0, 1]`.
    Alpha(f64),
}

impl Parameterization {
    /// The exponent `α`.
    pub fn alpha(&self) -> f64 {
        match *self {
            Parameterization::Uniform => 0.0,
            Parameterization::Centripetal => 0.5,
            Parameterization::Chordal => 1.0,
            Parameterization::Alpha(a) => a,
        }
    }
}

/// How the first and last segments get the neighbour each lacks.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EndCondition<V> {
    /// The missing neighbour is the end point itself (`p_{−1} = p_0`).
    Duplicate,
    /// The missing neighbour is the end point's mirror of its inner neighbour
    /// (`p_{−1} = 2 p_0 − p_1`), which makes the end tangent the chord direction.
    Reflect,
    /// The derivatives at the first and last point, in the end segment's own parameter
    /// `u ∈ [0, 1]`.
    Tangents(V, V),
}

/// A Catmull-Rom or Kochanek-Bartels spline builder.
///
/// The result is a [`PiecewiseCubic`] that passes through every input point, segment `i`
/// joining `p_i` to `p_{i+1}`. Knots are the cumulative spacings, so the spline is C1 in its own
/// parameter (Kochanek-Bartels with `continuity ≠ 0` is C0 by design).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CatmullRom<V> {
    /// Knot spacing. Default: [`Parameterization::Uniform`].
    pub parameterization: Parameterization,
    /// End segments. Default: [`EndCondition::Duplicate`].
    pub ends: EndCondition<V>,
    /// Kochanek-Bartels tension, continuity and bias, each usually in `[−1, 1]`; `(0, 0, 0)`
    /// is Catmull-Rom. Only with the uniform parameterization. Default: `(0, 0, 0)`.
    pub tcb: (f64, f64, f64),
}

impl<V: VectorSpace> Default for CatmullRom<V> {
    fn default() -> Self {
        CatmullRom {
            parameterization: Parameterization::Uniform,
            ends: EndCondition::Duplicate,
            tcb: (0.0, 0.0, 0.0),
        }
    }
}

impl<V: VectorSpace> CatmullRom<V> {
    /// Uniform Catmull-Rom.
    pub fn uniform() -> Self {
        Self::default()
    }
    /// Centripetal Catmull-Rom (`α = ½`).
    pub fn centripetal() -> Self {
        CatmullRom {
            parameterization: Parameterization::Centripetal,
            ..Self::default()
        }
    }
    /// Chordal Catmull-Rom (`α = 1`).
    pub fn chordal() -> Self {
        CatmullRom {
            parameterization: Parameterization::Chordal,
            ..Self::default()
        }
    }
    /// Kochanek-Bartels with tension, continuity and bias.
    pub fn kochanek_bartels(tension: f64, continuity: f64, bias: f64) -> Self {
        CatmullRom {
            tcb: (tension, continuity, bias),
            ..Self::default()
        }
    }
    /// The same builder with other end conditions.
    pub fn with_ends(self, ends: EndCondition<V>) -> Self {
        CatmullRom { ends, ..self }
    }

    /// Build the spline through `points` (at least 2). (Some 120 lines: the input checks, then
    /// the tangent rules of both families over one extended point list.)
    pub fn build<P: AffineSpace<Vector = V>>(
        &self,
        points: &[P],
    ) -> Result<PiecewiseCubic<P>, CurveError> {
        let n = points.len();
        if n < 2 {
            return Err(CurveError::TooFewPoints { needed: 2, got: n });
        }
        check_finite(points)?;
        let alpha = self.parameterization.alpha();
        if !(0.0..=1.0).contains(&alpha) {
            return Err(CurveError::ParameterOutOfDomain {
                name: "alpha",
                value: alpha,
            });
        }
        let (t, c, b) = self.tcb;
        for (name, v) in [("tension", t), ("continuity", c), ("bias", b)] {
            if !v.is_finite() {
                return Err(CurveError::ParameterOutOfDomain { name, value: v });
            }
        }
        let kb = self.tcb != (0.0, 0.0, 0.0);
        if kb && alpha != 0.0 {
            return Err(CurveError::ParameterOutOfDomain {
                name: "alpha (with tension/continuity/bias)",
                value: alpha,
            });
        }
        if let EndCondition::Tangents(a, b) = self.ends {
            if !a.is_finite() {
                return Err(CurveError::NonFinite { index: n });
            }
            if !b.is_finite() {
                return Err(CurveError::NonFinite { index: n + 1 });
            }
        }

        // Extended point list q[0] = p_{−1}, q[1..=n] = p, q[n+1] = p_n.
        let before = match self.ends {
            EndCondition::Reflect => points[0].translate(points[0].diff(points[1])),
            _ => points[0],
        };
        let after = match self.ends {
            EndCondition::Reflect => points[n - 1].translate(points[n - 1].diff(points[n - 2])),
            _ => points[n - 1],
        };
        let q = |i: usize| -> P {
            if i == 0 {
                before
            } else if i == n + 1 {
                after
            } else {
                points[i - 1]
            }
        };
        // Knot spacing between q[i] and q[i+1].
        let dt = |i: usize| -> f64 {
            let d = q(i + 1).distance(q(i));
            if alpha == 0.0 {
                1.0
            } else {
                d.powf(alpha)
            }
        };
        // Velocity at q[j] in the knot parameter (Barry-Goldman pyramid's end derivative).
        let velocity = |j: usize| -> V {
            let (h0, h1) = (dt(j - 1), dt(j));
            let (prev, p, next) = (q(j - 1), q(j), q(j + 1));
            match (usable(h0), usable(h1)) {
                (true, true) => {
                    p.diff(prev) * (1.0 / h0) - next.diff(prev) * (1.0 / (h0 + h1))
                        + next.diff(p) * (1.0 / h1)
                }
                (false, true) => next.diff(p) * (1.0 / h1),
                (true, false) => p.diff(prev) * (1.0 / h0),
                (false, false) => V::ZERO,
            }
        };
        // Kochanek-Bartels tangents, uniform parameter: the outgoing one starts a segment,
        // the incoming one ends the previous segment.
        let kb_out = |j: usize| -> V {
            let (prev, p, next) = (q(j - 1), q(j), q(j + 1));
            p.diff(prev) * ((1.0 - t) * (1.0 + c) * (1.0 + b) * 0.5)
                + next.diff(p) * ((1.0 - t) * (1.0 - c) * (1.0 - b) * 0.5)
        };
        let kb_in = |j: usize| -> V {
            let (prev, p, next) = (q(j - 1), q(j), q(j + 1));
            p.diff(prev) * ((1.0 - t) * (1.0 - c) * (1.0 + b) * 0.5)
                + next.diff(p) * ((1.0 - t) * (1.0 + c) * (1.0 - b) * 0.5)
        };

        let mut segments = Vec::with_capacity(n - 1);
        let mut knots = Vec::with_capacity(n);
        knots.push(0.0);
        for i in 1..n {
            // Segment from q[i] to q[i+1].
            let h = dt(i);
            let (p0, p1) = (q(i), q(i + 1));
            let (mut m0, mut m1) = if kb {
                (kb_out(i), kb_in(i + 1))
            } else if usable(h) {
                (velocity(i) * h, velocity(i + 1) * h)
            } else {
                (V::ZERO, V::ZERO)
            };
            if let EndCondition::Tangents(ds, de) = self.ends {
                if i == 1 {
                    m0 = ds;
                }
                if i == n - 1 {
                    m1 = de;
                }
            }
            segments.push([
                p0,
                p0.translate(m0 * (1.0 / 3.0)),
                p1.translate(m1 * (-1.0 / 3.0)),
                p1,
            ]);
            knots.push(knots[i - 1] + if usable(h) { h } else { 0.0 });
        }
        Ok(PiecewiseCubic::new(segments, knots))
    }
}

#[inline]
fn usable(h: f64) -> bool {
    h > 0.0 && h.is_finite()
}
