//! Hinting, opt-in: outlines fitted to the pixel grid at one size by skrifa's hinters (see
//! [`Hinting`] for which runs when), then filled with exact area like any other outline.

use super::outline::{Outline, OutlineCache};
use super::{Font, FontError, GlyphId};
use skrifa::{HintOptions, RasterTarget, ScalerFont};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

/// Which hinter fits outlines to the pixel grid, as FreeType fits them.
///
/// | `Hinting` | engine | FreeType's equivalent |
/// |---|---|---|
/// | `None` (default) | none: the exact outline | `FT_LOAD_NO_HINTING` |
/// | `Auto` | skrifa's automatic hinter | `FT_LOAD_FORCE_AUTOHINT` |
/// | `Full` | the font's TrueType instructions or CFF hints, the automatic hinter for a font that has none | the default load |
///
/// [`HintTarget::Light`] moves points vertically only (FreeType's `FT_LOAD_TARGET_LIGHT`), so
/// glyphs keep their shapes and advances; [`HintTarget::Normal`] fits both directions
/// (`FT_LOAD_TARGET_NORMAL`). As in FreeType, light hinting of a TrueType font is the automatic
/// hinter's, whichever `Hinting` asks for it (FreeType's interpreter has no light mode, and its
/// light target runs the automatic hinter on TrueType fonts); a CFF font's own hints run in
/// light mode. Instructions run pedantic (FreeType's `FT_LOAD_PEDANTIC`): where a glyph's
/// program fails (a loop past the interpreter's budget, a stack overflow), the glyph is drawn
/// unhinted and counted in [`Font::hinting_failures`], rather than drawn as far as its program
/// got, as FreeType draws it by default. A hinted glyph is fitted to whole pixels: text drawn with hinting puts
/// baselines on whole pixels, and with the normal target pen positions too.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Hinting {
    /// No hinting: the outline as the font draws it (the default).
    #[default]
    None,
    /// The automatic hinter, whatever instructions the font has.
    Auto,
    /// The font's own instructions (TrueType bytecode or CFF hints), falling back to the
    /// automatic hinter for a font that has none.
    Full,
}

/// How strongly a hinter fits outlines.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum HintTarget {
    /// Vertical fitting only: stems and heights land on pixel rows, widths and advances are
    /// kept (FreeType's light target, the default).
    #[default]
    Light,
    /// Both directions, for grayscale anti-aliasing (FreeType's normal target).
    Normal,
}

/// Sizes kept hinted per font (each holds its hinter's state and its decoded outlines).
const KEPT_SIZES: usize = 8;

/// One size's hinter and its outlines.
pub(crate) struct HintedSize {
    ppem: f32,
    scaler: ScalerFont,
    outlines: OutlineCache,
}

/// A font's hinting: what was asked for, and the sizes hinted so far (shared by clones).
#[derive(Clone, Default)]
pub(crate) struct HintState {
    options: Option<(Hinting, HintTarget)>,
    sizes: Arc<Mutex<Vec<Arc<HintedSize>>>>,
    /// Glyphs drawn unhinted because their hinting failed.
    failures: Arc<AtomicUsize>,
}

impl HintState {
    /// The same hinting with no size hinted yet (after the font's variation changed).
    pub(crate) fn cleared(&self) -> HintState {
        HintState {
            options: self.options,
            ..HintState::default()
        }
    }
}

impl HintedSize {
    fn new(font: &Font, ppem: f32, (hinting, target): (Hinting, HintTarget)) -> HintedSize {
        let truetype = font.format == super::OutlineFormat::TrueType;
        let auto = hinting == Hinting::Auto || (target == HintTarget::Light && truetype);
        let options = if auto {
            HintOptions::auto()
        } else {
            HintOptions::auto_fallback()
        };
        let target = match target {
            HintTarget::Light => RasterTarget::Light,
            HintTarget::Normal => RasterTarget::Normal,
        };
        let options = options.with_target(target).with_pedantic(true);
        let scaler = ScalerFont::hinted(font.font.clone(), ppem, options);
        HintedSize {
            ppem,
            scaler,
            outlines: OutlineCache::default(),
        }
    }

    /// The hinted outline of `glyph`, in pixels (y-up), or the unhinted one scaled to pixels
    /// when hinting it fails (counted in `failures`), kept for the rasterizer (with its curves
    /// split where the exactness proof needed it).
    pub(crate) fn outline(
        &self,
        font: &Font,
        glyph: GlyphId,
        failures: &AtomicUsize,
    ) -> Result<Option<&Outline>, FontError> {
        self.outlines.get_with(font.glyph_count(), glyph, || {
            self.draw(font, glyph, failures)
        })
    }

    /// [`HintedSize::outline`] drawn afresh, as the hinter gives it.
    fn draw(
        &self,
        font: &Font,
        glyph: GlyphId,
        failures: &AtomicUsize,
    ) -> Result<Option<Outline>, FontError> {
        let hinted = super::guarded(|| {
            let o = self.scaler.outline(glyph.into())?;
            Some(super::outline::draw_scaled(&o, glyph))
        });
        match hinted {
            Some(None) => Ok(None),
            Some(Some(Ok(o))) => Ok(o),
            _ => {
                failures.fetch_add(1, Ordering::Relaxed);
                let s = self.ppem / font.units_per_em().max(1) as f32;
                Ok(super::decode_outline(font, glyph)?.map(|mut o| {
                    o.scale(s);
                    o
                }))
            }
        }
    }
}

impl Font {
    /// Hint glyphs from now on (see [`Hinting`]); [`Hinting::None`] switches it
    /// off. Rasterizing then fits each outline at its size before filling it with exact area.
    ///
    /// ```
    /// use casteljau::font::{Font, HintTarget, Hinting};
    ///
    /// let mut font = Font::default_font();
    /// let h = font.glyph_id('H').unwrap();
    /// // Rows in which H's crossbar is solid between its stems.
    /// let solid_rows = |b: &casteljau::font::GlyphBitmap| {
    ///     let w = b.width as usize;
    ///     (0..b.height as usize)
    ///         .filter(|&y| b.data[y * w + 2..y * w + w - 2].iter().all(|&v| v == 255))
    ///         .count()
    /// };
    /// // Unhinted at 12 px, the crossbar straddles two rows, neither of them solid.
    /// assert_eq!(solid_rows(&font.rasterize(h, 12.0)?), 0);
    /// // Hinted by the font's instructions, it is fitted to one whole row.
    /// font.set_hinting(Hinting::Full, HintTarget::Normal);
    /// assert_eq!(solid_rows(&font.rasterize(h, 12.0)?), 1);
    /// # Ok::<(), casteljau::font::FontError>(())
    /// ```
    pub fn set_hinting(&mut self, hinting: Hinting, target: HintTarget) {
        let options = (hinting != Hinting::None).then_some((hinting, target));
        if options != self.hinting.options {
            self.hinting = HintState {
                options,
                ..HintState::default()
            };
        }
    }

    /// The hinting set with [`Font::set_hinting`].
    pub fn hinting(&self) -> (Hinting, HintTarget) {
        self.hinting
            .options
            .unwrap_or((Hinting::None, HintTarget::default()))
    }

    /// The outline of `glyph` as rasterizing draws it at `px_per_em`: hinted with the font's
    /// hinting, in pixels (y-up, the pen at the origin, 1/64 px steps), or `None` without
    /// hinting (the outline is then [`super::decode_outline`]'s, in font units) or for a glyph
    /// with no outline.
    ///
    /// ```
    /// use casteljau::font::{Font, HintTarget, Hinting};
    ///
    /// let mut font = Font::default_font();
    /// font.set_hinting(Hinting::Full, HintTarget::Normal);
    /// let h = font.glyph_id('H').unwrap();
    /// let o = font.hinted_outline(h, 12.0)?.expect("H has an outline");
    /// // Fitted vertically: the top and bottom on whole pixels.
    /// assert_eq!((o.bounds.1, o.bounds.3), (0.0, 9.0));
    /// # Ok::<(), casteljau::font::FontError>(())
    /// ```
    pub fn hinted_outline(
        &self,
        glyph: GlyphId,
        px_per_em: f64,
    ) -> Result<Option<Outline>, FontError> {
        if !(px_per_em.is_finite() && px_per_em > 0.0 && px_per_em <= super::MAX_PX_PER_EM) {
            return Err(FontError::InvalidSize(px_per_em));
        }
        let Some((size, failures)) = self.hinted_size(px_per_em) else {
            return Ok(None);
        };
        size.draw(self, glyph, failures)
    }

    /// How many glyphs were drawn unhinted because the font's instructions failed on them (a
    /// loop past the interpreter's budget, a stack overflow), since hinting was set.
    pub fn hinting_failures(&self) -> usize {
        self.hinting.failures.load(Ordering::Relaxed)
    }

    /// The hinter for `px_per_em`, or `None` without hinting.
    pub(crate) fn hinted_size(&self, px_per_em: f64) -> Option<(Arc<HintedSize>, &AtomicUsize)> {
        let options = self.hinting.options?;
        let ppem = px_per_em as f32;
        let mut sizes = self.hinting.sizes.lock().unwrap_or_else(|e| e.into_inner());
        let size = match sizes.iter().position(|s| s.ppem == ppem) {
            Some(k) => sizes[k].clone(),
            None => {
                // Setup programs that fail make every glyph of the size fail, and drawn
                // unhinted.
                let s = Arc::new(HintedSize::new(self, ppem, options));
                if sizes.len() == KEPT_SIZES {
                    sizes.remove(0);
                }
                sizes.push(s.clone());
                s
            }
        };
        Some((size, &self.hinting.failures))
    }
}
