//! Glyph outlines as paths.

use super::{Font, FontError, GlyphId};
use crate::path::{Path, PathBuilder};

/// Collects ttf-parser's outline callbacks into a path, in font units (y-up). A contour that
/// the font leaves open is closed; a drawing command before any move-to marks the outline
/// malformed.
struct Collector {
    b: PathBuilder,
    open: bool,
    bad: bool,
}

impl ttf_parser::OutlineBuilder for Collector {
    fn move_to(&mut self, x: f32, y: f32) {
        if self.open {
            self.b.close();
        }
        self.b.move_to(x as f64, y as f64);
        self.open = true;
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.bad |= !self.open;
        self.b.line_to(x as f64, y as f64);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.bad |= !self.open;
        self.b.quad_to(x1 as f64, y1 as f64, x as f64, y as f64);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.bad |= !self.open;
        self.b.cubic_to(
            x1 as f64, y1 as f64, x2 as f64, y2 as f64, x as f64, y as f64,
        );
    }
    fn close(&mut self) {
        if self.open {
            self.b.close();
        }
        self.open = false;
    }
}

/// The outline of a glyph in font units, y-up, as the font stores it. `Ok(None)` for a glyph
/// with no outline (a space); an error for one whose outline is malformed.
pub fn glyph_path(font: &Font<'_>, glyph: GlyphId) -> Result<Option<Path>, FontError> {
    let mut c = Collector {
        b: PathBuilder::new(),
        open: false,
        bad: false,
    };
    let result = font.face().outline_glyph(glyph, &mut c);
    if c.open {
        c.b.close();
    }
    let path =
        c.b.finish()
            .map_err(|_| FontError::MalformedGlyph(glyph.0))?;
    if c.bad {
        return Err(FontError::MalformedGlyph(glyph.0));
    }
    match result {
        // ttf-parser returns None both for empty glyphs and for outlines it gave up on; an
        // outline that sent segments before giving up is malformed, not empty.
        None if !path.is_empty() => Err(FontError::MalformedGlyph(glyph.0)),
        None => Ok(None),
        Some(_) if path.is_empty() => Ok(None),
        Some(_) => Ok(Some(path)),
    }
}
