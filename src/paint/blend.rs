//! Blend modes: the Porter-Duff operators and the blend modes of W3C Compositing and Blending
//! Level 1, on premultiplied colours in `[0, 1]`.

/// How a source colour combines with the destination under it. Every mode but the
/// Porter-Duff ones is "source-over with a blend function": `B(Cs, Cd)` mixes the colours
/// where both are present (the W3C formulas, on unpremultiplied colours), and the alphas
/// combine as source-over.
///
/// ```
/// use casteljau::paint::BlendMode;
///
/// // Multiply: opaque red over opaque grey is dark red.
/// let out = BlendMode::Multiply.blend([1.0, 0.0, 0.0, 1.0], [0.5, 0.5, 0.5, 1.0]);
/// assert_eq!(out, [0.5, 0.0, 0.0, 1.0]);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum BlendMode {
    /// Nothing: both are removed.
    Clear,
    /// The source alone.
    Source,
    /// The destination alone.
    Destination,
    /// The source over the destination (the default).
    #[default]
    SourceOver,
    /// The destination over the source.
    DestinationOver,
    /// The source where the destination is.
    SourceIn,
    /// The destination where the source is.
    DestinationIn,
    /// The source where the destination is not.
    SourceOut,
    /// The destination where the source is not.
    DestinationOut,
    /// The source over the destination, only where the destination is.
    SourceAtop,
    /// The destination over the source, only where the source is.
    DestinationAtop,
    /// Each where the other is not.
    Xor,
    /// The sum, clamped (`plus-lighter`).
    Plus,
    /// The product of every channel, alpha included.
    Modulate,
    /// `Cs + Cd − Cs·Cd`.
    Screen,
    /// Hard light with the layers swapped.
    Overlay,
    /// The darker of the two.
    Darken,
    /// The lighter of the two.
    Lighten,
    /// The destination brightened towards the source.
    ColorDodge,
    /// The destination darkened towards the source.
    ColorBurn,
    /// Multiply or screen, by the source.
    HardLight,
    /// A softer hard light.
    SoftLight,
    /// `|Cs − Cd|`.
    Difference,
    /// `Cs + Cd − 2·Cs·Cd`.
    Exclusion,
    /// `Cs · Cd`.
    Multiply,
    /// The source's hue with the destination's saturation and luminosity.
    Hue,
    /// The source's saturation with the destination's hue and luminosity.
    Saturation,
    /// The source's hue and saturation with the destination's luminosity.
    Color,
    /// The source's luminosity with the destination's hue and saturation.
    Luminosity,
}

impl BlendMode {
    /// Every mode, in declaration order.
    pub const ALL: [BlendMode; 29] = [
        BlendMode::Clear,
        BlendMode::Source,
        BlendMode::Destination,
        BlendMode::SourceOver,
        BlendMode::DestinationOver,
        BlendMode::SourceIn,
        BlendMode::DestinationIn,
        BlendMode::SourceOut,
        BlendMode::DestinationOut,
        BlendMode::SourceAtop,
        BlendMode::DestinationAtop,
        BlendMode::Xor,
        BlendMode::Plus,
        BlendMode::Modulate,
        BlendMode::Screen,
        BlendMode::Overlay,
        BlendMode::Darken,
        BlendMode::Lighten,
        BlendMode::ColorDodge,
        BlendMode::ColorBurn,
        BlendMode::HardLight,
        BlendMode::SoftLight,
        BlendMode::Difference,
        BlendMode::Exclusion,
        BlendMode::Multiply,
        BlendMode::Hue,
        BlendMode::Saturation,
        BlendMode::Color,
        BlendMode::Luminosity,
    ];

    /// Whether a transparent source leaves the destination as it is (so pixels the source
    /// does not reach need not be visited).
    pub fn keeps_destination_under_transparent(self) -> bool {
        !matches!(
            self,
            BlendMode::Clear
                | BlendMode::Source
                | BlendMode::SourceIn
                | BlendMode::DestinationIn
                | BlendMode::SourceOut
                | BlendMode::DestinationAtop
                | BlendMode::Modulate
        )
    }

    /// The result of premultiplied `s` over premultiplied `d` (both RGBA in `[0, 1]`, colour
    /// at most alpha), premultiplied.
    #[inline]
    pub fn blend(self, s: [f32; 4], d: [f32; 4]) -> [f32; 4] {
        let (sa, da) = (s[3], d[3]);
        let pd = |fs: f32, fd: f32| -> [f32; 4] {
            [0, 1, 2, 3].map(|k| (s[k] * fs + d[k] * fd).min(1.0))
        };
        match self {
            BlendMode::Clear => [0.0; 4],
            BlendMode::Source => s,
            BlendMode::Destination => d,
            BlendMode::SourceOver => pd(1.0, 1.0 - sa),
            BlendMode::DestinationOver => pd(1.0 - da, 1.0),
            BlendMode::SourceIn => pd(da, 0.0),
            BlendMode::DestinationIn => pd(0.0, sa),
            BlendMode::SourceOut => pd(1.0 - da, 0.0),
            BlendMode::DestinationOut => pd(0.0, 1.0 - sa),
            BlendMode::SourceAtop => {
                let mut r = pd(da, 1.0 - sa);
                r[3] = da;
                r
            }
            BlendMode::DestinationAtop => {
                let mut r = pd(1.0 - da, sa);
                r[3] = sa;
                r
            }
            BlendMode::Xor => pd(1.0 - da, 1.0 - sa),
            BlendMode::Plus => pd(1.0, 1.0),
            BlendMode::Modulate => [0, 1, 2, 3].map(|k| s[k] * d[k]),
            BlendMode::Hue | BlendMode::Saturation | BlendMode::Color | BlendMode::Luminosity => {
                let un = |c: [f32; 4]| {
                    let a = c[3];
                    if a > 0.0 {
                        [c[0] / a, c[1] / a, c[2] / a].map(|v| v.min(1.0))
                    } else {
                        [0.0; 3]
                    }
                };
                let (cs, cd) = (un(s), un(d));
                let b = match self {
                    BlendMode::Hue => set_lum(set_sat(cs, sat(cd)), lum(cd)),
                    BlendMode::Saturation => set_lum(set_sat(cd, sat(cs)), lum(cd)),
                    BlendMode::Color => set_lum(cs, lum(cd)),
                    _ => set_lum(cd, lum(cs)),
                };
                let mut r = [0.0; 4];
                for k in 0..3 {
                    r[k] = s[k] * (1.0 - da) + d[k] * (1.0 - sa) + sa * da * b[k];
                }
                r[3] = sa + da - sa * da;
                clamp(r)
            }
            _ => {
                let mut r = [0.0; 4];
                for k in 0..3 {
                    let cs = if sa > 0.0 { (s[k] / sa).min(1.0) } else { 0.0 };
                    let cd = if da > 0.0 { (d[k] / da).min(1.0) } else { 0.0 };
                    let b = separable(self, cs, cd);
                    r[k] = s[k] * (1.0 - da) + d[k] * (1.0 - sa) + sa * da * b;
                }
                r[3] = sa + da - sa * da;
                clamp(r)
            }
        }
    }
}

/// Colour within `[0, alpha]`, alpha within `[0, 1]`.
#[inline]
fn clamp(mut r: [f32; 4]) -> [f32; 4] {
    r[3] = r[3].clamp(0.0, 1.0);
    for k in 0..3 {
        r[k] = r[k].clamp(0.0, r[3]);
    }
    r
}

/// `B(Cs, Cd)` of a separable mode, on unpremultiplied channels.
#[inline]
fn separable(mode: BlendMode, cs: f32, cd: f32) -> f32 {
    match mode {
        BlendMode::Multiply => cs * cd,
        BlendMode::Screen => cs + cd - cs * cd,
        BlendMode::Overlay => hard_light(cd, cs),
        BlendMode::Darken => cs.min(cd),
        BlendMode::Lighten => cs.max(cd),
        BlendMode::ColorDodge => {
            if cd == 0.0 {
                0.0
            } else if cs >= 1.0 {
                1.0
            } else {
                (cd / (1.0 - cs)).min(1.0)
            }
        }
        BlendMode::ColorBurn => {
            if cd >= 1.0 {
                1.0
            } else if cs <= 0.0 {
                0.0
            } else {
                1.0 - ((1.0 - cd) / cs).min(1.0)
            }
        }
        BlendMode::HardLight => hard_light(cs, cd),
        BlendMode::SoftLight => {
            if cs <= 0.5 {
                cd - (1.0 - 2.0 * cs) * cd * (1.0 - cd)
            } else {
                let dd = if cd <= 0.25 {
                    ((16.0 * cd - 12.0) * cd + 4.0) * cd
                } else {
                    cd.sqrt()
                };
                cd + (2.0 * cs - 1.0) * (dd - cd)
            }
        }
        BlendMode::Difference => (cs - cd).abs(),
        BlendMode::Exclusion => cs + cd - 2.0 * cs * cd,
        _ => cs,
    }
}

#[inline]
fn hard_light(cs: f32, cd: f32) -> f32 {
    if cs <= 0.5 {
        cd * 2.0 * cs
    } else {
        let s = 2.0 * cs - 1.0;
        cd + s - cd * s
    }
}

#[inline]
fn lum(c: [f32; 3]) -> f32 {
    0.3 * c[0] + 0.59 * c[1] + 0.11 * c[2]
}

fn clip_color(c: [f32; 3]) -> [f32; 3] {
    let l = lum(c);
    let n = c[0].min(c[1]).min(c[2]);
    let x = c[0].max(c[1]).max(c[2]);
    let mut c = c;
    if n < 0.0 {
        c = c.map(|v| l + (v - l) * l / (l - n));
    }
    if x > 1.0 {
        c = c.map(|v| l + (v - l) * (1.0 - l) / (x - l));
    }
    c
}

fn set_lum(c: [f32; 3], l: f32) -> [f32; 3] {
    let d = l - lum(c);
    clip_color(c.map(|v| v + d))
}

fn sat(c: [f32; 3]) -> f32 {
    c[0].max(c[1]).max(c[2]) - c[0].min(c[1]).min(c[2])
}

fn set_sat(c: [f32; 3], s: f32) -> [f32; 3] {
    let mx = c[0].max(c[1]).max(c[2]);
    let mn = c[0].min(c[1]).min(c[2]);
    if mx > mn {
        c.map(|v| (v - mn) * s / (mx - mn))
    } else {
        [0.0; 3]
    }
}
