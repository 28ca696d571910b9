//! The glyph cache.

use super::SUBPIXEL_STEPS;
use crate::font::{
    ColorGlyph, ColorOptions, Font, FontError, GlyphBitmap, GlyphId, LcdBitmap, Subpixel,
};
use crate::image::Color;
use std::collections::HashMap;

/// A colour glyph's key: font index, glyph, size bits, sub-pixel phases, foreground RGBA.
type ColorKey = (usize, u16, u64, u8, u8, [u8; 4]);

/// Cache of rasterized glyphs keyed by font, glyph, size and sub-pixel phase: a glyph repeated
/// at the same size and phase is rasterized once.
#[derive(Debug, Default)]
pub struct GlyphCache {
    map: HashMap<(usize, u16, u64, u8, u8), GlyphBitmap>,
    lcd: HashMap<(usize, u16, u64, u8, u8, Subpixel), LcdBitmap>,
    /// Colour glyphs drawn, keyed as `map` with the foreground colour (`None`: the glyph has
    /// no colour data, or it failed and is drawn as an outline).
    color: HashMap<ColorKey, Option<ColorGlyph>>,
    /// Whether a glyph has colour data.
    colored: HashMap<(usize, u16), bool>,
    palette: u16,
    counts: Counts,
}

/// Lookups served from the cache, and glyphs made for it.
#[derive(Debug, Default)]
struct Counts {
    hits: usize,
    misses: usize,
}

/// The entry for `key`, made by `make` on a miss (an error is not kept), with one lookup.
fn cached<'m, K: std::hash::Hash + Eq, V>(
    map: &'m mut HashMap<K, V>,
    key: K,
    counts: &mut Counts,
    make: impl FnOnce() -> Result<V, FontError>,
) -> Result<&'m V, FontError> {
    use std::collections::hash_map::Entry;
    match map.entry(key) {
        Entry::Occupied(e) => {
            counts.hits += 1;
            Ok(e.into_mut())
        }
        Entry::Vacant(e) => {
            counts.misses += 1;
            Ok(e.insert(make()?))
        }
    }
}

impl GlyphCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }
    /// Draw colour glyphs with `CPAL` palette `palette` (default 0) from now on.
    pub fn set_palette(&mut self, palette: u16) {
        if palette != self.palette {
            self.palette = palette;
            self.color.clear();
        }
    }

    /// The colour image of `glyph` (see [`Font::color_glyph`]) keyed as [`GlyphCache::get`]
    /// is, with `foreground` for the palette's text-colour entry: `None` for a glyph drawn
    /// as an outline, including one whose colour data failed (counted in
    /// [`Font::color_failures`]).
    #[allow(clippy::too_many_arguments)] // get's inputs and the foreground
    pub fn get_color(
        &mut self,
        font: &Font,
        font_index: usize,
        glyph: GlyphId,
        size: f64,
        px: u8,
        py: u8,
        foreground: Color,
    ) -> Option<&ColorGlyph> {
        // Most fonts have no colour data at all: no lookup per glyph for them.
        if !font.has_color_glyphs() {
            return None;
        }
        let colored = *self
            .colored
            .entry((font_index, glyph.0))
            .or_insert_with(|| font.color_format(glyph).is_some());
        if !colored {
            return None;
        }
        let fg = [foreground.r, foreground.g, foreground.b, foreground.a];
        let key = (font_index, glyph.0, size.to_bits(), px, py, fg);
        let palette = self.palette;
        let drawn = cached(&mut self.color, key, &mut self.counts, || {
            let s = SUBPIXEL_STEPS as f64;
            let options = ColorOptions {
                palette,
                foreground,
            };
            let drawn = font.color_glyph(glyph, size, px as f64 / s, py as f64 / s, &options);
            Ok(drawn.unwrap_or_else(|_| {
                font.count_color_failure();
                None
            }))
        });
        drawn.ok()?.as_ref()
    }

    /// How many glyphs were rasterized.
    pub fn misses(&self) -> usize {
        self.counts.misses
    }
    /// How many lookups were served from the cache.
    pub fn hits(&self) -> usize {
        self.counts.hits
    }

    /// The bitmap of `glyph` of `font` (index `font_index` in the caller's list) at `size`
    /// px/em, pen at phase `(px, py)` in `1/SUBPIXEL_STEPS` px.
    pub fn get(
        &mut self,
        font: &Font,
        font_index: usize,
        glyph: GlyphId,
        size: f64,
        px: u8,
        py: u8,
    ) -> Result<&GlyphBitmap, FontError> {
        let key = (font_index, glyph.0, size.to_bits(), px, py);
        let s = SUBPIXEL_STEPS as f64;
        cached(&mut self.map, key, &mut self.counts, || {
            font.rasterize_subpixel(glyph, size, px as f64 / s, py as f64 / s)
        })
    }

    /// [`GlyphCache::get`] for sub-pixel coverage in the display order `order`.
    #[allow(clippy::too_many_arguments)] // get's inputs and the order
    pub fn get_lcd(
        &mut self,
        font: &Font,
        font_index: usize,
        glyph: GlyphId,
        size: f64,
        px: u8,
        py: u8,
        order: Subpixel,
    ) -> Result<&LcdBitmap, FontError> {
        let key = (font_index, glyph.0, size.to_bits(), px, py, order);
        let s = SUBPIXEL_STEPS as f64;
        cached(&mut self.lcd, key, &mut self.counts, || {
            font.rasterize_lcd(glyph, size, px as f64 / s, py as f64 / s, order)
        })
    }
}
