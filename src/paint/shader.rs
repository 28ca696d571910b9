//! Shaders: what colour each pixel of a fill gets before it is blended — a solid colour, a
//! linear or two-point conical gradient, or a pattern of pixels.
//!
//! A shader is evaluated at pixel centres: device pixel `(x, y)` takes the shader's colour at
//! `(x + ½, y + ½)` mapped back through the fill's transform and the shader's own. Colours come
//! out premultiplied and sRGB-encoded, in `[0, 1]`.

use super::PaintError;
use crate::geom::{Affine, Point};
use crate::image::{Color, Pixmap};

/// How a gradient continues past its ends, or a pattern past its edges.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum SpreadMode {
    /// The end colours (the edge pixels) go on.
    #[default]
    Pad,
    /// Back and forth: `t` runs 0 → 1 → 0 → 1 ….
    Reflect,
    /// Over again: `t` runs 0 → 1, 0 → 1 ….
    Repeat,
}

/// Where a gradient interpolates between its stops.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum ColorInterpolation {
    /// On the sRGB-encoded values (SVG's default, `color-interpolation: sRGB`).
    #[default]
    Srgb,
    /// In linear light (`color-interpolation: linearRGB`).
    LinearRgb,
}

/// One colour of a gradient at an offset along it, in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GradientStop {
    /// Where along the gradient, from 0 to 1 (outside is clamped).
    pub offset: f64,
    /// The colour there.
    pub color: Color,
}

impl GradientStop {
    /// A stop.
    pub fn new(offset: f64, color: Color) -> GradientStop {
        GradientStop { offset, color }
    }
}

/// A gradient's colours along `t`: its stops, spread and interpolation.
///
/// ```
/// use casteljau::paint::{Gradient, GradientStop, SpreadMode};
/// use casteljau::Color;
///
/// let g = Gradient::new(vec![
///     GradientStop::new(0.0, Color::BLACK),
///     GradientStop::new(1.0, Color::WHITE),
/// ])
/// .unwrap()
/// .with_spread(SpreadMode::Repeat);
/// // Half way: mid grey (premultiplied, sRGB-encoded).
/// assert_eq!(g.color_at(0.5), [0.5, 0.5, 0.5, 1.0]);
/// assert_eq!(g.color_at(1.25), g.color_at(0.25));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Gradient {
    /// Offsets, non-decreasing in `[0, 1]`.
    offsets: Vec<f32>,
    /// Stop colours, premultiplied, in the interpolation space.
    colors: Vec<[f32; 4]>,
    /// Stop colours as given.
    given: Vec<Color>,
    spread: SpreadMode,
    interpolation: ColorInterpolation,
    /// Whether colours are interpolated before alpha multiplies them (SVG's gradients).
    straight: bool,
}

impl Gradient {
    /// A gradient through `stops`, padded, interpolated in sRGB. An offset is clamped to
    /// `[0, 1]` and raised to the largest before it, as SVG says; stops at one offset make a
    /// hard edge there.
    ///
    /// Errors: no stops, or an offset that is NaN.
    pub fn new(stops: Vec<GradientStop>) -> Result<Gradient, PaintError> {
        if stops.is_empty() {
            return Err(PaintError::NoStops);
        }
        let mut offsets = Vec::with_capacity(stops.len());
        let mut last = 0.0f64;
        for s in &stops {
            if s.offset.is_nan() {
                return Err(PaintError::NonFinite("gradient stop offset"));
            }
            last = s.offset.clamp(0.0, 1.0).max(last);
            offsets.push(last as f32);
        }
        let mut g = Gradient {
            offsets,
            colors: Vec::new(),
            given: stops.iter().map(|s| s.color).collect(),
            spread: SpreadMode::Pad,
            interpolation: ColorInterpolation::Srgb,
            straight: false,
        };
        g.colors = g.given.iter().map(|&c| g.stop_color(c)).collect();
        Ok(g)
    }

    /// A colour as a stop holds it: premultiplied (unless interpolated straight), in the
    /// interpolation space.
    fn stop_color(&self, c: Color) -> [f32; 4] {
        let a = c.a as f32 / 255.0;
        let rgb = [c.r, c.g, c.b].map(|v| match self.interpolation {
            ColorInterpolation::Srgb => v as f32 / 255.0,
            ColorInterpolation::LinearRgb => crate::image::srgb_to_linear(v),
        });
        if self.straight {
            return [rgb[0], rgb[1], rgb[2], a];
        }
        [rgb[0] * a, rgb[1] * a, rgb[2] * a, a]
    }

    /// The same stops with another spread.
    pub fn with_spread(mut self, spread: SpreadMode) -> Gradient {
        self.spread = spread;
        self
    }

    /// The same stops interpolated in another space.
    pub fn with_interpolation(mut self, interpolation: ColorInterpolation) -> Gradient {
        self.interpolation = interpolation;
        self.colors = self.given.iter().map(|&c| self.stop_color(c)).collect();
        self
    }

    /// The same stops with colour and alpha interpolated apart, the colour multiplied by the
    /// alpha afterwards (`straight = true`): how SVG's gradients are drawn by browsers and
    /// resvg, where a stop of transparent white fades to black through grey, not through
    /// black's own shade. The default, `false`, interpolates premultiplied colours, as CSS
    /// gradients and Skia's own shaders do.
    ///
    /// ```
    /// use casteljau::paint::{Gradient, GradientStop};
    /// use casteljau::Color;
    ///
    /// let stops = vec![
    ///     GradientStop::new(0.0, Color::rgba(255, 255, 255, 0)),
    ///     GradientStop::new(1.0, Color::BLACK),
    /// ];
    /// let pre = Gradient::new(stops.clone()).unwrap();
    /// let straight = Gradient::new(stops).unwrap().with_straight_alpha(true);
    /// // Half way: alpha ½ both ways; the colour is black, or grey ½ times alpha ½.
    /// assert_eq!(pre.color_at(0.5), [0.0, 0.0, 0.0, 0.5]);
    /// assert_eq!(straight.color_at(0.5), [0.25, 0.25, 0.25, 0.5]);
    /// ```
    pub fn with_straight_alpha(mut self, straight: bool) -> Gradient {
        self.straight = straight;
        self.colors = self.given.iter().map(|&c| self.stop_color(c)).collect();
        self
    }

    /// What a radial gradient between two equal circles paints, as Skia (and so Chrome)
    /// paints it: padded, the first stop's colour inside the circle and the last stop's
    /// outside (a circle of radius 0: the last colour everywhere); repeated or reflected,
    /// the gradient's mean colour.
    fn equal_circles(&self, centre: Point, radius: f64, transform: Affine) -> Shader<'static> {
        let n = self.given.len();
        match self.spread {
            SpreadMode::Pad if radius > 0.0 => {
                let (first, last) = (self.given[0], self.given[n - 1]);
                let edge = Gradient {
                    offsets: vec![0.0, 1.0, 1.0],
                    colors: Vec::new(),
                    given: vec![first, first, last],
                    ..self.clone()
                };
                let edge = Gradient {
                    colors: edge.given.iter().map(|&c| edge.stop_color(c)).collect(),
                    ..edge
                };
                Shader::RadialGradient(RadialGradient {
                    start: centre,
                    start_radius: 0.0,
                    end: centre,
                    end_radius: radius,
                    gradient: edge,
                    transform,
                })
            }
            SpreadMode::Pad => Shader::Solid(self.last_color()),
            SpreadMode::Repeat | SpreadMode::Reflect => {
                // The mean of the piecewise-linear colour over t in [0, 1], premultiplied.
                let mut sum = [0.0f32; 4];
                let mut t0 = 0.0f32;
                let at = |t: f32| self.output(self.interpolated(t));
                let mut c0 = at(0.0);
                let steps = self.offsets.iter().copied().chain([1.0]);
                for t in steps {
                    let c = at(t);
                    for k in 0..4 {
                        sum[k] += (t - t0) * (c0[k] + c[k]) / 2.0;
                    }
                    (t0, c0) = (t, c);
                }
                let a = sum[3].clamp(0.0, 1.0);
                let ch = |v: f32| {
                    if a > 0.0 {
                        (v / a * 255.0).round().clamp(0.0, 255.0) as u8
                    } else {
                        0
                    }
                };
                Shader::Solid(Color::rgba(
                    ch(sum[0]),
                    ch(sum[1]),
                    ch(sum[2]),
                    (a * 255.0).round() as u8,
                ))
            }
        }
    }

    /// The last stop's colour: what a degenerate gradient paints, as SVG says.
    fn last_color(&self) -> Color {
        self.given[self.given.len() - 1]
    }

    /// `t` after the spread, in `[0, 1]`.
    #[inline(always)]
    fn spread_t(&self, t: f32) -> f32 {
        match self.spread {
            SpreadMode::Pad => t.clamp(0.0, 1.0),
            SpreadMode::Repeat => {
                let f = t - t.floor();
                if f >= 1.0 {
                    0.0
                } else {
                    f
                }
            }
            SpreadMode::Reflect => {
                let m = t.abs() % 2.0;
                if m > 1.0 {
                    2.0 - m
                } else {
                    m
                }
            }
        }
    }

    /// The colour at `t` (any value; the spread maps it into `[0, 1]`), premultiplied and
    /// sRGB-encoded, in `[0, 1]`.
    #[inline(always)]
    pub fn color_at(&self, t: f32) -> [f32; 4] {
        self.output(self.interpolated(self.spread_t(t)))
    }

    /// An interpolated colour as [`Gradient::color_at`] gives it: premultiplied,
    /// sRGB-encoded.
    #[inline(always)]
    fn output(&self, c: [f32; 4]) -> [f32; 4] {
        if self.straight {
            let a = c[3];
            return match self.interpolation {
                ColorInterpolation::Srgb => [c[0] * a, c[1] * a, c[2] * a, a],
                ColorInterpolation::LinearRgb => {
                    let e = |v: f32| encode_f32(v.clamp(0.0, 1.0)) * a;
                    [e(c[0]), e(c[1]), e(c[2]), a]
                }
            };
        }
        match self.interpolation {
            ColorInterpolation::Srgb => c,
            ColorInterpolation::LinearRgb => {
                let a = c[3];
                if a <= 0.0 {
                    return [0.0; 4];
                }
                let e = |v: f32| encode_f32((v / a).min(1.0)) * a;
                [e(c[0]), e(c[1]), e(c[2]), a]
            }
        }
    }

    /// The premultiplied colour at `t` in `[0, 1]`, in the interpolation space.
    #[inline(always)]
    fn interpolated(&self, t: f32) -> [f32; 4] {
        let o = &self.offsets;
        let n = o.len();
        // The first stop past `t`: at a shared offset the later stop wins from there on.
        let i = if n <= 16 {
            // Counted without branches: t jumps about from pixel to pixel in a radial gradient.
            o.iter().map(|&v| (v <= t) as usize).sum()
        } else {
            o.partition_point(|&v| v <= t)
        };
        if i == 0 {
            return self.colors[0];
        }
        if i == n {
            return self.colors[n - 1];
        }
        let (t0, t1) = (o[i - 1], o[i]);
        let f = if t1 > t0 { (t - t0) / (t1 - t0) } else { 1.0 };
        let (a, b) = (self.colors[i - 1], self.colors[i]);
        [
            a[0] + (b[0] - a[0]) * f,
            a[1] + (b[1] - a[1]) * f,
            a[2] + (b[2] - a[2]) * f,
            a[3] + (b[3] - a[3]) * f,
        ]
    }
}

/// sRGB encoding of a linear value in `[0, 1]`, in f32.
#[inline]
pub(crate) fn encode_f32(l: f32) -> f32 {
    if l <= 0.003_130_8 {
        l * 12.92
    } else {
        1.055 * l.powf(1.0 / 2.4) - 0.055
    }
}

/// A linear gradient: `t` runs from 0 at `start` to 1 at `end`, constant across.
#[derive(Clone, Debug, PartialEq)]
pub struct LinearGradient {
    start: Point,
    end: Point,
    gradient: Gradient,
    transform: Affine,
}

impl LinearGradient {
    /// A linear gradient from `start` to `end` (in the gradient's space, mapped into the
    /// path's by `transform`). A gradient of zero length (or a single stop) is the last stop's
    /// colour, as SVG says.
    ///
    /// Errors: coordinates or a transform that are not finite.
    ///
    /// ```
    /// use casteljau::paint::{Gradient, GradientStop, LinearGradient, Paint};
    /// use casteljau::{Affine, Color, FillRule, Path, Pixmap, Point};
    ///
    /// let g = Gradient::new(vec![
    ///     GradientStop::new(0.0, Color::BLACK),
    ///     GradientStop::new(1.0, Color::WHITE),
    /// ])
    /// .unwrap();
    /// let shader = LinearGradient::new(Point::new(0.0, 0.0), Point::new(256.0, 0.0), g,
    ///     Affine::IDENTITY).unwrap();
    /// let mut pixmap = Pixmap::new(256, 1).unwrap();
    /// let rect = Path::from_svg("M 0 0 H 256 V 1 H 0 Z").unwrap();
    /// pixmap.fill_path(&rect, &Paint::shader(shader), FillRule::NonZero, &Affine::IDENTITY, None)
    ///     .unwrap();
    /// // Pixel 64's centre is at t = 64.5 / 256.
    /// assert_eq!(pixmap.pixel(64, 0), Some([64, 64, 64, 255]));
    /// ```
    // As tiny-skia's: a degenerate gradient is a solid colour, so this makes a `Shader`.
    #[allow(clippy::new_ret_no_self)]
    pub fn new(
        start: Point,
        end: Point,
        gradient: Gradient,
        transform: Affine,
    ) -> Result<Shader<'static>, PaintError> {
        if !start.is_finite() || !end.is_finite() || !transform.is_finite() {
            return Err(PaintError::NonFinite("gradient coordinate"));
        }
        if start == end || gradient.offsets.len() == 1 {
            return Ok(Shader::Solid(gradient.last_color()));
        }
        Ok(Shader::LinearGradient(LinearGradient {
            start,
            end,
            gradient,
            transform,
        }))
    }
}

/// A two-point conical gradient: circles from `(start, start_radius)` at `t = 0` to
/// `(end, end_radius)` at `t = 1`; each point takes the largest `t` whose circle passes
/// through it (with a radius of at least 0), and no colour where none does. SVG's radial
/// gradient is the one from the focal circle `(fx, fy, fr)` to `(cx, cy, r)`.
#[derive(Clone, Debug, PartialEq)]
pub struct RadialGradient {
    start: Point,
    start_radius: f64,
    end: Point,
    end_radius: f64,
    gradient: Gradient,
    transform: Affine,
}

impl RadialGradient {
    /// A two-point conical gradient. Circles that are the same paint as Skia (and Chrome)
    /// paint them: padded, the first stop's colour inside and the last outside; repeated or
    /// reflected, the gradient's mean colour; of radius 0, the last stop's colour.
    ///
    /// Errors: coordinates, radii or a transform that are not finite, or a negative radius.
    ///
    /// ```
    /// use casteljau::paint::{Gradient, GradientStop, RadialGradient, Shader};
    /// use casteljau::{Affine, Color, Point};
    ///
    /// let g = Gradient::new(vec![
    ///     GradientStop::new(0.0, Color::WHITE),
    ///     GradientStop::new(1.0, Color::BLACK),
    /// ])
    /// .unwrap();
    /// let c = Point::new(50.0, 50.0);
    /// let shader = RadialGradient::new(c, 0.0, c, 40.0, g, Affine::IDENTITY).unwrap();
    /// // Half way out: t = ½.
    /// assert_eq!(shader.color_at(Point::new(70.0, 50.0)), [0.5, 0.5, 0.5, 1.0]);
    /// ```
    #[allow(clippy::new_ret_no_self)]
    pub fn new(
        start: Point,
        start_radius: f64,
        end: Point,
        end_radius: f64,
        gradient: Gradient,
        transform: Affine,
    ) -> Result<Shader<'static>, PaintError> {
        if !start.is_finite()
            || !end.is_finite()
            || !start_radius.is_finite()
            || !end_radius.is_finite()
            || !transform.is_finite()
        {
            return Err(PaintError::NonFinite("gradient coordinate"));
        }
        if start_radius < 0.0 || end_radius < 0.0 {
            return Err(PaintError::NonFinite("gradient radius"));
        }
        if gradient.offsets.len() == 1 {
            return Ok(Shader::Solid(gradient.last_color()));
        }
        if start == end && start_radius == end_radius {
            return Ok(gradient.equal_circles(start, end_radius, transform));
        }
        Ok(Shader::RadialGradient(RadialGradient {
            start,
            start_radius,
            end,
            end_radius,
            gradient,
            transform,
        }))
    }

    /// `t` at a point of the gradient's space, or `None` where no circle passes.
    #[inline(always)]
    fn t_at(&self, p: Point) -> Option<f64> {
        let cd = self.end - self.start;
        let dr = self.end_radius - self.start_radius;
        let pd = p - self.start;
        let r0 = self.start_radius;
        let a = cd.dot(cd) - dr * dr;
        let b = pd.dot(cd) + r0 * dr;
        let c = pd.dot(pd) - r0 * r0;
        let ok = |t: f64| r0 + t * dr >= 0.0;
        if a.abs() < 1e-12 * (cd.dot(cd) + dr * dr) {
            // One root: the circles grow as fast as their centres move.
            if b == 0.0 {
                return None;
            }
            let t = c / (2.0 * b);
            return ok(t).then_some(t);
        }
        let disc = b * b - a * c;
        if disc < 0.0 {
            return None;
        }
        let s = disc.sqrt();
        let (t1, t2) = ((b + s) / a, (b - s) / a);
        let (hi, lo) = if t1 > t2 { (t1, t2) } else { (t2, t1) };
        if ok(hi) {
            Some(hi)
        } else if ok(lo) {
            Some(lo)
        } else {
            None
        }
    }
}

/// How a pattern's pixels are sampled between their centres.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum FilterQuality {
    /// The pixel the point falls in.
    Nearest,
    /// Linear between the four nearest pixel centres.
    #[default]
    Bilinear,
    /// Catmull-Rom cubic over the sixteen nearest (interpolating; clamped to
    /// premultiplied colours).
    Bicubic,
    /// Mitchell-Netravali cubic (B = C = ⅓) over the sixteen nearest: smoother than
    /// Catmull-Rom, with less ringing at hard edges, and not interpolating. What Chrome and
    /// tiny-skia use for high-quality image scaling, and SVG's `image-rendering:
    /// optimizeQuality` here.
    Mitchell,
}

/// A pattern: a pixmap repeated (or padded) over the plane, with its own transform.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern<'a> {
    pixmap: &'a Pixmap,
    spread: SpreadMode,
    quality: FilterQuality,
    opacity: f32,
    transform: Affine,
}

impl<'a> Pattern<'a> {
    /// A pattern of `pixmap`'s pixels (pixel `(i, j)` covering `[i, i+1] × [j, j+1]` of the
    /// pattern's space, mapped into the path's by `transform`), at `opacity` (clamped to
    /// `[0, 1]`).
    ///
    /// Errors: an opacity or transform that is not finite.
    ///
    /// ```
    /// use casteljau::paint::{FilterQuality, Paint, Pattern, SpreadMode};
    /// use casteljau::{Affine, Color, Pixmap, Rect};
    ///
    /// // A 2 × 2 checker, repeated and scaled 4×: 4 px squares.
    /// let mut tile = Pixmap::new(2, 2).unwrap();
    /// tile.fill_rect(Rect::new(0.0, 0.0, 1.0, 1.0), &Paint::solid(Color::BLACK),
    ///     &Affine::IDENTITY, None).unwrap();
    /// tile.fill_rect(Rect::new(1.0, 1.0, 2.0, 2.0), &Paint::solid(Color::BLACK),
    ///     &Affine::IDENTITY, None).unwrap();
    /// let shader = Pattern::new(&tile, SpreadMode::Repeat, FilterQuality::Nearest, 1.0,
    ///     Affine::scale(4.0, 4.0)).unwrap();
    /// let mut pixmap = Pixmap::new(16, 16).unwrap();
    /// pixmap.fill_rect(Rect::new(0.0, 0.0, 16.0, 16.0), &Paint::shader(shader),
    ///     &Affine::IDENTITY, None).unwrap();
    /// assert_eq!(pixmap.pixel(1, 1).unwrap()[3], 255);
    /// assert_eq!(pixmap.pixel(5, 1).unwrap()[3], 0);
    /// assert_eq!(pixmap.pixel(9, 1).unwrap()[3], 255);
    /// ```
    #[allow(clippy::new_ret_no_self)]
    pub fn new(
        pixmap: &'a Pixmap,
        spread: SpreadMode,
        quality: FilterQuality,
        opacity: f32,
        transform: Affine,
    ) -> Result<Shader<'a>, PaintError> {
        if !opacity.is_finite() || !transform.is_finite() {
            return Err(PaintError::NonFinite("pattern opacity or transform"));
        }
        Ok(Shader::Pattern(Pattern {
            pixmap,
            spread,
            quality,
            opacity: opacity.clamp(0.0, 1.0),
            transform,
        }))
    }

    /// Pixel `(i, j)` (any integers; the spread brings them in), premultiplied in `[0, 1]`.
    #[inline]
    fn texel(&self, i: i64, j: i64) -> [f32; 4] {
        let (w, h) = (self.pixmap.width() as i64, self.pixmap.height() as i64);
        let (x, y) = (self.wrap(i, w), self.wrap(j, h));
        let o = ((y * w + x) * 4) as usize;
        let d = &self.pixmap.data()[o..o + 4];
        [d[0], d[1], d[2], d[3]].map(|v| v as f32 / 255.0)
    }

    /// A texel index brought into `0 .. n` by the spread.
    #[inline(always)]
    fn wrap(&self, v: i64, n: i64) -> i64 {
        match self.spread {
            SpreadMode::Pad => v.clamp(0, n - 1),
            SpreadMode::Repeat => v.rem_euclid(n),
            SpreadMode::Reflect => {
                let m = v.rem_euclid(2 * n);
                if m >= n {
                    2 * n - 1 - m
                } else {
                    m
                }
            }
        }
    }

    /// [`Pattern::sample`] with nearest pixels along a row whose points step one texel to
    /// the right from `p0` (an image or a layer drawn at a translation): the same colours,
    /// without finding the row again for each.
    fn nearest_row(&self, p0: Point, out: &mut [[f32; 4]]) {
        let (w, h) = (self.pixmap.width() as i64, self.pixmap.height() as i64);
        let y = self.wrap(p0.y.floor() as i64, h) as usize;
        let stride = w as usize * 4;
        let row = &self.pixmap.data()[y * stride..(y + 1) * stride];
        for (i, o) in out.iter_mut().enumerate() {
            let x = self.wrap((p0.x + i as f64).floor() as i64, w) as usize;
            let d = &row[x * 4..x * 4 + 4];
            *o = [d[0], d[1], d[2], d[3]].map(|v| v as f32 / 255.0 * self.opacity);
        }
    }

    /// The colour at a point of the pattern's space.
    fn sample(&self, p: Point) -> [f32; 4] {
        let c = match self.quality {
            FilterQuality::Nearest => self.texel(p.x.floor() as i64, p.y.floor() as i64),
            FilterQuality::Bilinear => {
                let (u, v) = (p.x - 0.5, p.y - 0.5);
                let (i, j) = (u.floor(), v.floor());
                let (fx, fy) = ((u - i) as f32, (v - j) as f32);
                let (i, j) = (i as i64, j as i64);
                let (a, b) = (self.texel(i, j), self.texel(i + 1, j));
                let (c, d) = (self.texel(i, j + 1), self.texel(i + 1, j + 1));
                [0, 1, 2, 3].map(|k| {
                    let top = a[k] + (b[k] - a[k]) * fx;
                    let bot = c[k] + (d[k] - c[k]) * fx;
                    top + (bot - top) * fy
                })
            }
            FilterQuality::Bicubic | FilterQuality::Mitchell => {
                let (u, v) = (p.x - 0.5, p.y - 0.5);
                let (i, j) = (u.floor(), v.floor());
                let weights = match self.quality {
                    FilterQuality::Mitchell => mitchell,
                    _ => catmull_rom,
                };
                let (wx, wy) = (weights((u - i) as f32), weights((v - j) as f32));
                let (i, j) = (i as i64, j as i64);
                let mut out = [0.0f32; 4];
                for (dy, wy) in wy.iter().enumerate() {
                    for (dx, wx) in wx.iter().enumerate() {
                        let t = self.texel(i + dx as i64 - 1, j + dy as i64 - 1);
                        for k in 0..4 {
                            out[k] += t[k] * wx * wy;
                        }
                    }
                }
                let a = out[3].clamp(0.0, 1.0);
                [
                    out[0].clamp(0.0, a),
                    out[1].clamp(0.0, a),
                    out[2].clamp(0.0, a),
                    a,
                ]
            }
        };
        c.map(|v| v * self.opacity)
    }
}

/// The Catmull-Rom weights of the four samples around a point `f` past the second.
#[inline]
fn catmull_rom(f: f32) -> [f32; 4] {
    let (f2, f3) = (f * f, f * f * f);
    [
        0.5 * (-f3 + 2.0 * f2 - f),
        0.5 * (3.0 * f3 - 5.0 * f2 + 2.0),
        0.5 * (-3.0 * f3 + 4.0 * f2 + f),
        0.5 * (f3 - f2),
    ]
}

/// The Mitchell-Netravali (B = C = ⅓) weights of the four samples around a point `f` past
/// the second: samples at distances `1 + f`, `f`, `1 − f` and `2 − f`.
#[inline]
fn mitchell(f: f32) -> [f32; 4] {
    // k(x) = (7x³ − 12x² + 16/3) / 6 for x < 1, (−7/3 x³ + 12x² − 20x + 32/3) / 6 for x < 2.
    let near = |x: f32| ((7.0 * x - 12.0) * x * x + 16.0 / 3.0) / 6.0;
    let far = |x: f32| (((-7.0 / 3.0 * x + 12.0) * x - 20.0) * x + 32.0 / 3.0) / 6.0;
    [far(1.0 + f), near(f), near(1.0 - f), far(2.0 - f)]
}

/// What colour each pixel of a fill gets.
#[derive(Clone, Debug, PartialEq)]
pub enum Shader<'a> {
    /// One colour.
    Solid(Color),
    /// A linear gradient.
    LinearGradient(LinearGradient),
    /// A two-point conical gradient.
    RadialGradient(RadialGradient),
    /// A sweep (conic) gradient.
    SweepGradient(SweepGradient),
    /// A pattern of pixels.
    Pattern(Pattern<'a>),
}

impl Shader<'_> {
    /// The shader's own transform (the identity for a solid colour).
    fn transform(&self) -> Affine {
        match self {
            Shader::Solid(_) => Affine::IDENTITY,
            Shader::LinearGradient(g) => g.transform,
            Shader::RadialGradient(g) => g.transform,
            Shader::SweepGradient(g) => g.transform,
            Shader::Pattern(p) => p.transform,
        }
    }

    /// The colour at a point of the path's space (before the fill's transform), premultiplied
    /// and sRGB-encoded, in `[0, 1]`; transparent where a conical gradient has no circle or the
    /// shader's transform cannot be inverted.
    pub fn color_at(&self, p: Point) -> [f32; 4] {
        match self.transform().inverse() {
            Some(inv) => self.color_at_local(inv * p),
            None => [0.0; 4],
        }
    }

    /// The colour at a point of the shader's own space.
    #[inline]
    pub(crate) fn color_at_local(&self, q: Point) -> [f32; 4] {
        match self {
            Shader::Solid(c) => premultiplied(*c),
            Shader::LinearGradient(g) => {
                let d = g.end - g.start;
                let t = (q - g.start).dot(d) / d.dot(d);
                g.gradient.color_at(t as f32)
            }
            Shader::RadialGradient(g) => match g.t_at(q) {
                Some(t) => g.gradient.color_at(t as f32),
                None => [0.0; 4],
            },
            Shader::SweepGradient(g) => g.gradient.color_at(g.t_at(q) as f32),
            Shader::Pattern(p) => p.sample(q),
        }
    }

    /// The colours of `out.len()` pixels of device row `y` from column `x0`, for a fill
    /// whose transform into device pixels is `to_device`.
    pub(crate) fn shade_row(&self, inv: &Affine, y: u32, x0: u32, out: &mut [[f32; 4]]) {
        let p0 = *inv * Point::new(x0 as f64 + 0.5, y as f64 + 0.5);
        let [a, b, ..] = inv.coeffs();
        match self {
            Shader::Solid(_) => {
                let c = self.color_at_local(p0);
                out.fill(c);
            }
            Shader::LinearGradient(g) => {
                // `t` is affine along the row.
                let d = g.end - g.start;
                let dd = d.dot(d);
                let t0 = (p0 - g.start).dot(d) / dd;
                let dt = (a * d.x + b * d.y) / dd;
                for (i, o) in out.iter_mut().enumerate() {
                    *o = g.gradient.color_at((t0 + dt * i as f64) as f32);
                }
            }
            Shader::RadialGradient(g) => {
                for (i, o) in out.iter_mut().enumerate() {
                    let q = Point::new(p0.x + a * i as f64, p0.y + b * i as f64);
                    *o = match g.t_at(q) {
                        Some(t) => g.gradient.color_at(t as f32),
                        None => [0.0; 4],
                    };
                }
            }
            Shader::SweepGradient(g) => {
                for (i, o) in out.iter_mut().enumerate() {
                    let q = Point::new(p0.x + a * i as f64, p0.y + b * i as f64);
                    *o = g.gradient.color_at(g.t_at(q) as f32);
                }
            }
            Shader::Pattern(pat)
                if pat.quality == FilterQuality::Nearest && a == 1.0 && b == 0.0 =>
            {
                pat.nearest_row(p0, out)
            }
            Shader::Pattern(pat) => {
                for (i, o) in out.iter_mut().enumerate() {
                    let q = Point::new(p0.x + a * i as f64, p0.y + b * i as f64);
                    *o = pat.sample(q);
                }
            }
        }
    }

    /// The inverse of `to_device` composed with the shader's own transform: device pixels
    /// to the shader's space, or `None` when it cannot be inverted.
    pub(crate) fn device_to_local(&self, to_device: &Affine) -> Option<Affine> {
        let inv = (*to_device * self.transform()).inverse()?;
        inv.is_finite().then_some(inv)
    }
}

/// A sweep (conic) gradient around a centre: `t` runs from 0 at `start_angle` to 1 at
/// `end_angle`, in degrees, measured from the +x axis toward the +y axis of the gradient's own
/// space (counter-clockwise in a y-up space such as a font's, as `COLR`'s sweep gradients are
/// given); the spread mode says what lies outside. The colour at the centre itself is the one
/// at angle 0.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepGradient {
    center: Point,
    start_angle: f64,
    end_angle: f64,
    gradient: Gradient,
    transform: Affine,
}

impl SweepGradient {
    /// A sweep gradient. Equal angles paint as a padded gradient of zero length does: the
    /// first stop's colour before the angle, the last one's after.
    ///
    /// Errors: a centre, angles or a transform that are not finite.
    ///
    /// ```
    /// use casteljau::paint::{Gradient, GradientStop, Shader, SweepGradient};
    /// use casteljau::{Affine, Color, Point};
    ///
    /// let g = Gradient::new(vec![
    ///     GradientStop::new(0.0, Color::BLACK),
    ///     GradientStop::new(1.0, Color::WHITE),
    /// ])
    /// .unwrap();
    /// let c = Point::new(0.0, 0.0);
    /// let shader = SweepGradient::new(c, 0.0, 360.0, g, Affine::IDENTITY).unwrap();
    /// // A quarter of the way round, on the +y axis: t = ¼.
    /// assert_eq!(shader.color_at(Point::new(0.0, 10.0)), [0.25, 0.25, 0.25, 1.0]);
    /// ```
    #[allow(clippy::new_ret_no_self)]
    pub fn new(
        center: Point,
        start_angle: f64,
        end_angle: f64,
        gradient: Gradient,
        transform: Affine,
    ) -> Result<Shader<'static>, PaintError> {
        if !center.is_finite()
            || !start_angle.is_finite()
            || !end_angle.is_finite()
            || !transform.is_finite()
        {
            return Err(PaintError::NonFinite("gradient coordinate"));
        }
        if gradient.offsets.len() == 1 {
            return Ok(Shader::Solid(gradient.last_color()));
        }
        Ok(Shader::SweepGradient(SweepGradient {
            center,
            start_angle,
            end_angle,
            gradient,
            transform,
        }))
    }

    /// `t` at a point of the gradient's space (before the spread mode).
    #[inline(always)]
    fn t_at(&self, p: Point) -> f64 {
        let d = p - self.center;
        let mut a = d.y.atan2(d.x).to_degrees();
        if a < 0.0 {
            a += 360.0;
        }
        let span = self.end_angle - self.start_angle;
        if span == 0.0 {
            return if a < self.start_angle { -1.0 } else { 2.0 };
        }
        (a - self.start_angle) / span
    }
}

/// A colour premultiplied, in `[0, 1]`.
#[inline]
fn premultiplied(c: Color) -> [f32; 4] {
    let a = c.a as f32 / 255.0;
    [
        c.r as f32 / 255.0 * a,
        c.g as f32 / 255.0 * a,
        c.b as f32 / 255.0 * a,
        a,
    ]
}
