//! Colours and the sRGB transfer function.

use core::fmt;
use std::sync::OnceLock;

/// An sRGB-encoded colour with straight (not premultiplied) alpha, 8 bits per channel.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Color {
    /// Red.
    pub r: u8,
    /// Green.
    pub g: u8,
    /// Blue.
    pub b: u8,
    /// Alpha, 255 = opaque.
    pub a: u8,
}

/// A colour string that could not be parsed.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ColorError(pub String);

impl fmt::Display for ColorError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "invalid colour '{}': use #rgb, #rrggbb, #rrggbbaa or a CSS colour name",
            self.0
        )
    }
}

impl std::error::Error for ColorError {}

impl Color {
    /// Opaque black.
    pub const BLACK: Color = Color::rgba(0, 0, 0, 255);
    /// Opaque white.
    pub const WHITE: Color = Color::rgba(255, 255, 255, 255);
    /// Fully transparent.
    pub const TRANSPARENT: Color = Color::rgba(0, 0, 0, 0);

    /// A colour from its channels.
    pub const fn rgba(r: u8, g: u8, b: u8, a: u8) -> Color {
        Color { r, g, b, a }
    }

    /// Parse `#rgb`, `#rrggbb`, `#rrggbbaa`, a CSS colour name, or `transparent` (parsed by
    /// svgtypes, which also takes `rgb(…)` forms). Channels are sRGB-encoded, not
    /// premultiplied.
    ///
    /// ```
    /// use casteljau::image::Color;
    ///
    /// assert_eq!(Color::parse("#f80").unwrap(), Color::rgba(255, 136, 0, 255));
    /// assert_eq!(Color::parse("teal").unwrap(), Color::rgba(0, 128, 128, 255));
    /// assert_eq!(Color::parse("#00000080").unwrap().premultiplied(), [0, 0, 0, 128]);
    /// assert!(Color::parse("not a colour").is_err());
    /// ```
    pub fn parse(s: &str) -> Result<Color, ColorError> {
        let t = s.trim();
        if t.eq_ignore_ascii_case("transparent") {
            return Ok(Color::TRANSPARENT);
        }
        match t.parse::<svgtypes::Color>() {
            Ok(c) => Ok(Color::rgba(c.red, c.green, c.blue, c.alpha)),
            Err(_) => Err(ColorError(s.to_string())),
        }
    }

    /// Premultiplied channels.
    pub fn premultiplied(&self) -> [u8; 4] {
        let a = self.a as u32;
        [
            div255(self.r as u32 * a),
            div255(self.g as u32 * a),
            div255(self.b as u32 * a),
            self.a,
        ]
    }
}

/// `round(x / 255)` for `x ≤ 255 · 255`, exact.
#[inline]
pub(crate) fn div255(x: u32) -> u8 {
    let x = x + 128;
    ((x + (x >> 8)) >> 8) as u8
}

/// `x^(1/5)` by Newton's method: only IEEE basic operations, so the same bits everywhere.
fn fifth_root(x: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    let mut y = 1.0;
    for _ in 0..60 {
        let y4 = y * y * y * y;
        y -= (y4 * y - x) / (5.0 * y4);
    }
    y
}

/// sRGB decoding of an encoded value in `[0, 1]` (IEC 61966-2-1), deterministic.
fn decode(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        let x = (c + 0.055) / 1.055;
        let r = fifth_root(x);
        x * x * r * r // x^2.4 = x² · x^0.4
    }
}

struct Tables {
    to_linear: [f32; 256],
    thresholds: [f32; 255],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let mut to_linear = [0.0f32; 256];
        for (i, v) in to_linear.iter_mut().enumerate() {
            *v = decode(i as f64 / 255.0) as f32;
        }
        let mut thresholds = [0.0f32; 255];
        for (k, v) in thresholds.iter_mut().enumerate() {
            *v = decode((k as f64 + 0.5) / 255.0) as f32;
        }
        Tables {
            to_linear,
            thresholds,
        }
    })
}

/// sRGB-encoded byte to linear light in `[0, 1]`.
#[inline]
pub fn srgb_to_linear(v: u8) -> f32 {
    tables().to_linear[v as usize]
}

/// Linear light in `[0, 1]` to the nearest sRGB-encoded byte.
#[inline]
pub fn linear_to_srgb(l: f32) -> u8 {
    tables().thresholds.partition_point(|t| *t < l) as u8
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_css_forms() {
        assert_eq!(Color::parse("#f00").unwrap(), Color::rgba(255, 0, 0, 255));
        assert_eq!(
            Color::parse("#11223344").unwrap(),
            Color::rgba(0x11, 0x22, 0x33, 0x44)
        );
        assert_eq!(
            Color::parse("purple").unwrap(),
            Color::rgba(128, 0, 128, 255)
        );
        assert_eq!(Color::parse("transparent").unwrap().a, 0);
        assert!(Color::parse("#12").is_err());
        assert!(Color::parse("notacolour").is_err());
    }

    #[test]
    fn transfer_function_round_trips() {
        for v in 0..=255u8 {
            assert_eq!(linear_to_srgb(srgb_to_linear(v)), v);
        }
        assert!((srgb_to_linear(128) - 0.2158605).abs() < 1e-6);
        assert_eq!(linear_to_srgb(0.5), 188);
    }

    #[test]
    fn div255_is_exact() {
        for x in 0..=255 * 255u32 {
            assert_eq!(div255(x) as u32, (x as f64 / 255.0).round() as u32, "{x}");
        }
    }
}
