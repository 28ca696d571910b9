//! Glyph outlines: decoded once from the font, in font units (y-up).

use super::{Font, FontError, GlyphId};
use crate::path::{Path, PathBuilder};
use crate::raster::{refine_until_proved, winding_is_zero_or_one, BezierPiece};
use std::borrow::Cow;

/// Rounds of curve splitting the outline proof may use (each halves the curves that stop it).
const PROOF_ROUNDS: usize = 4;
use std::sync::OnceLock;

/// One command of an [`Outline`]; its points follow in [`Outline::points`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verb {
    /// Start a contour at one point.
    Move,
    /// A line to one point.
    Line,
    /// A quadratic Bézier through a control point to an end point.
    Quad,
    /// A cubic Bézier through two control points to an end point.
    Cubic,
}

/// A glyph outline in font units (y-up), as skrifa draws it: contours of lines and
/// quadratic or cubic Béziers, every contour closed (a contour ends where the next [`Verb::Move`]
/// starts, or at the end). Points are finite.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Outline {
    /// The commands.
    pub verbs: Vec<Verb>,
    /// The points, 1 per move or line, 2 per quadratic, 3 per cubic, in order.
    pub points: Vec<(f32, f32)>,
    /// The box of every point, control points included: `(x0, y0, x1, y1)`.
    pub bounds: (f32, f32, f32, f32),
    /// Whether [`crate::raster::winding_is_zero_or_one`] proved the outline (set by the font's
    /// outline cache; false for a freshly decoded outline).
    pub(crate) proved: bool,
    /// Whether, failing that, each contour alone was proved (its windings are 0 and one other
    /// value): then only pixels that two contours share need a check of their own.
    pub(crate) contours_proved: bool,
    /// Whether the proof was run (so that a failed one is not run again).
    pub(crate) tried: bool,
    /// Per curve, in order, the square root of its flattening bound in font units
    /// ([`crate::flatten::uniform::quad_root`]), set by the font's outline cache: at any size the
    /// chord count is then one multiplication away. Empty for a freshly decoded outline.
    pub(crate) roots: Vec<f64>,
}

impl Outline {
    /// The outline as Bézier pieces per contour (zero-length pieces dropped, each contour closed
    /// by a line when it does not end where it starts).
    pub fn pieces(&self) -> Vec<Vec<BezierPiece>> {
        let mut out = Vec::new();
        let n = self.pieces_into(&mut out);
        out.truncate(n);
        out
    }

    /// [`Outline::pieces`] into the first contours of `out`, whose buffers are reused (those
    /// past them are left as they are, to be reused later): how many contours there are.
    pub(crate) fn pieces_into(&self, out: &mut Vec<Vec<BezierPiece>>) -> usize {
        let mut used = 0;
        let mut pts = self.points.iter().map(|&(x, y)| (x as f64, y as f64));
        let mut next = || pts.next().unwrap_or_default();
        let (mut start, mut cur) = ((0.0, 0.0), (0.0, 0.0));
        // Close the contour being built, and take back its place when it has no piece.
        let close = |out: &mut Vec<Vec<BezierPiece>>, used: &mut usize, cur, start| {
            if let Some(c) = out[..*used].last_mut() {
                if cur != start {
                    c.push(BezierPiece::new(&[cur, start]));
                }
                if c.is_empty() {
                    *used -= 1;
                }
            }
        };
        for (i, v) in self.verbs.iter().enumerate() {
            let p = match v {
                Verb::Move => {
                    close(out, &mut used, cur, start);
                    start = next();
                    cur = start;
                    if used == out.len() {
                        out.push(Vec::new());
                    }
                    let c = &mut out[used];
                    used += 1;
                    c.clear();
                    // Room for its verbs up to the next move, and one for a closing line.
                    let n = self.verbs[i + 1..]
                        .iter()
                        .take_while(|v| **v != Verb::Move)
                        .count();
                    c.reserve(n + 1);
                    continue;
                }
                Verb::Line => BezierPiece::new(&[cur, next()]),
                Verb::Quad => BezierPiece::new(&[cur, next(), next()]),
                Verb::Cubic => BezierPiece::new(&[cur, next(), next(), next()]),
            };
            cur = p.pts[p.n - 1];
            if p.pts[1..p.n].iter().any(|&q| q != p.pts[0]) {
                if let Some(c) = out[..used].last_mut() {
                    c.push(p);
                }
            }
        }
        close(out, &mut used, cur, start);
        used
    }

    /// The outline of contours of pieces (each contour's last piece ending at its start), and
    /// whether every point was stored exactly (`f32` holds it). Then the outline's
    /// [`Outline::pieces`] are `contours` again, and a proof on those holds for it; else the
    /// proof must be run again on the rounded points.
    fn from_pieces(contours: &[Vec<BezierPiece>]) -> (Outline, bool) {
        let mut c = Collector {
            o: Outline::default(),
            open: false,
            bad: false,
        };
        // Room for every verb and point at once (a move per contour, a verb per piece).
        let pieces: usize = contours.iter().map(Vec::len).sum();
        let points: usize = contours.iter().flatten().map(|p| p.n - 1).sum();
        c.o.verbs.reserve_exact(contours.len() + pieces);
        c.o.points.reserve_exact(contours.len() + points);
        let mut exact = true;
        let mut f = |q: (f64, f64)| {
            let r = (q.0 as f32, q.1 as f32);
            exact &= r.0 as f64 == q.0 && r.1 as f64 == q.1;
            r
        };
        for contour in contours {
            let (x, y) = f(contour[0].pts[0]);
            c.o.verbs.push(Verb::Move);
            c.push(x, y);
            for p in contour {
                c.o.verbs
                    .push([Verb::Line, Verb::Quad, Verb::Cubic][p.n - 2]);
                for &q in &p.pts[1..p.n] {
                    let (x, y) = f(q);
                    c.push(x, y);
                }
            }
        }
        (c.o, exact)
    }

    /// Run the whole-outline exactness proof (see [`crate::raster::winding_is_zero_or_one`]),
    /// splitting curves where that makes it hold. On success the outline holds the split
    /// curves (the same shape) and is marked proved.
    fn prove(&mut self) {
        self.tried = true;
        match self.proof() {
            Some(Cow::Borrowed(_)) => self.proved = true,
            Some(Cow::Owned(o)) => *self = o,
            None => {
                if let Some(o) = self.contour_proof() {
                    *self = o;
                }
            }
        }
    }

    /// Each contour proved on its own (overlapping contours, as variable fonts keep them),
    /// splitting curves where that makes it hold: the outline to keep, or `None`.
    fn contour_proof(&self) -> Option<Outline> {
        let mut pieces = self.pieces();
        for c in &mut pieces {
            if !refine_until_proved(core::slice::from_mut(c), PROOF_ROUNDS) {
                return None;
            }
        }
        // Check again on the points as stored (f32), unless they are the ones proved. Halving
        // adds a bit per round to coordinates, so integer font units up to 2¹⁵ stay exact.
        let (mut refined, exact) = Outline::from_pieces(&pieces);
        (exact
            || refined
                .pieces()
                .iter()
                .all(|c| winding_is_zero_or_one(core::slice::from_ref(c))))
        .then(|| {
            refined.contours_proved = true;
            refined.tried = true;
            refined
        })
    }

    /// The outline proved (as stored, or with its curves split where the proof needed it), or
    /// `None` when the proof does not hold. The borrowed outline is proved though its flag is
    /// not set.
    pub(crate) fn proof(&self) -> Option<Cow<'_, Outline>> {
        self.proof_with(&mut Vec::new())
    }

    /// [`Outline::proof`] with the pieces in `scratch`, whose buffers are reused.
    pub(crate) fn proof_with(
        &self,
        scratch: &mut Vec<Vec<BezierPiece>>,
    ) -> Option<Cow<'_, Outline>> {
        let n = self.pieces_into(scratch);
        let pieces = &mut scratch[..n];
        let before = pieces.iter().map(Vec::len).sum::<usize>();
        if !refine_until_proved(pieces, PROOF_ROUNDS) {
            return None;
        }
        if pieces.iter().map(Vec::len).sum::<usize>() == before {
            // Nothing was split: the proof was on the stored points.
            return Some(Cow::Borrowed(self));
        }
        // Check again on the split points as stored (f32), unless they are the ones proved.
        let (mut refined, exact) = Outline::from_pieces(pieces);
        (exact || winding_is_zero_or_one(&refined.pieces())).then(|| {
            refined.proved = true;
            refined.tried = true;
            Cow::Owned(refined)
        })
    }

    /// The flattening roots of its curves (see [`Outline::roots`]).
    fn curve_roots(&self) -> Vec<f64> {
        use crate::flatten::uniform::{cubic_root, quad_root};
        use crate::geom::Point;
        let mut pts = self
            .points
            .iter()
            .map(|&(x, y)| Point::new(x as f64, y as f64));
        let mut next = || pts.next().unwrap_or_default();
        let mut cur = Point::ZERO;
        let mut roots = Vec::new();
        for v in &self.verbs {
            match v {
                Verb::Move | Verb::Line => cur = next(),
                Verb::Quad => {
                    let (c, p) = (next(), next());
                    roots.push(quad_root(cur, c, p));
                    cur = p;
                }
                Verb::Cubic => {
                    let (c1, c2, p) = (next(), next(), next());
                    roots.push(cubic_root(cur, c1, c2, p));
                    cur = p;
                }
            }
        }
        roots
    }

    /// Every point multiplied by `s` (font units to pixels).
    pub(crate) fn scale(&mut self, s: f32) {
        self.scale_translate(s, 0.0);
    }

    /// Every point multiplied by `s`, then moved right by `dx`.
    fn scale_translate(&mut self, s: f32, dx: f32) {
        for p in &mut self.points {
            *p = (p.0 * s + dx, p.1 * s);
        }
        let b = self.bounds;
        self.bounds = (b.0 * s + dx, b.1 * s, b.2 * s + dx, b.3 * s);
    }

    /// Whether the outline is proved to fill with winding numbers 0 and one other value only.
    pub fn is_proved(&self) -> bool {
        self.proved
    }

    /// The outline as a path (font units, y-up).
    pub fn to_path(&self) -> Result<Path, FontError> {
        let mut b = PathBuilder::new();
        let mut pts = self.points.iter().map(|&(x, y)| (x as f64, y as f64));
        let mut next = || pts.next().unwrap_or_default();
        for (k, v) in self.verbs.iter().enumerate() {
            match v {
                Verb::Move => {
                    if k > 0 {
                        b.close();
                    }
                    let p = next();
                    b.move_to(p.0, p.1);
                }
                Verb::Line => {
                    let p = next();
                    b.line_to(p.0, p.1);
                }
                Verb::Quad => {
                    let (c, p) = (next(), next());
                    b.quad_to(c.0, c.1, p.0, p.1);
                }
                Verb::Cubic => {
                    let (c1, c2, p) = (next(), next(), next());
                    b.cubic_to(c1.0, c1.1, c2.0, c2.1, p.0, p.1);
                }
            }
        }
        if !self.verbs.is_empty() {
            b.close();
        }
        b.finish().map_err(|_| FontError::MalformedGlyph(0))
    }
}

/// Collects skrifa's outline callbacks. A drawing command before any move-to, or a point that
/// is not finite, marks the outline malformed.
struct Collector {
    o: Outline,
    open: bool,
    bad: bool,
}

impl Collector {
    #[inline]
    fn push(&mut self, x: f32, y: f32) {
        self.bad |= !(x.is_finite() && y.is_finite());
        let b = &mut self.o.bounds;
        if self.o.points.is_empty() {
            *b = (x, y, x, y);
        } else {
            *b = (b.0.min(x), b.1.min(y), b.2.max(x), b.3.max(y));
        }
        self.o.points.push((x, y));
    }
    #[inline]
    fn draw(&mut self, v: Verb) {
        self.bad |= !self.open;
        self.o.verbs.push(v);
    }
}

impl skrifa::PathSink for Collector {
    fn move_to(&mut self, x: f32, y: f32) {
        self.o.verbs.push(Verb::Move);
        self.push(x, y);
        self.open = true;
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.draw(Verb::Line);
        self.push(x, y);
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.draw(Verb::Quad);
        self.push(x1, y1);
        self.push(x, y);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.draw(Verb::Cubic);
        self.push(x1, y1);
        self.push(x2, y2);
        self.push(x, y);
    }
    fn close(&mut self) {
        self.open = false;
    }
}

/// Draw an outline from one of the font's scalers (font units or pixels, y-up): `Ok(None)`
/// for one with no contour, an error for one that stops midway or has points that are not
/// finite.
pub(crate) fn draw_scaled(
    o: &skrifa::ScalerOutline<'_>,
    glyph: GlyphId,
) -> Result<Option<Outline>, FontError> {
    let mut c = collector();
    let drawn = o.draw(skrifa::DrawMemory::Scratch, &mut c).map(|_| ());
    collected(c, drawn, glyph)
}

/// Decode a glyph's outline from the font (no cache), in font units as the font stores it:
/// TrueType points with `gvar` deltas kept fractional, and CFF/CFF2 charstring values as the
/// 16.16 fixed-point numbers they are, neither rounded to whole units (FreeType's unscaled
/// outlines, and skrifa's, round both). `Ok(None)` for a glyph with no outline (a space); an
/// error for one whose outline is malformed.
pub fn decode_outline(font: &Font, glyph: GlyphId) -> Result<Option<Outline>, FontError> {
    let decoded = super::guarded(|| match font.format {
        super::OutlineFormat::TrueType => decode_glyf(font, glyph),
        super::OutlineFormat::Cff | super::OutlineFormat::Cff2 => decode_charstring(font, glyph),
        super::OutlineFormat::Bitmap => Ok(None),
    });
    decoded.unwrap_or(Err(FontError::MalformedGlyph(glyph.0)))
}

/// A new collector, with room for a typical glyph so that decoding does not grow the buffers
/// step by step.
fn collector() -> Collector {
    Collector {
        o: Outline {
            verbs: Vec::with_capacity(48),
            points: Vec::with_capacity(96),
            ..Outline::default()
        },
        open: false,
        bad: false,
    }
}

/// The collected outline, or the error of a draw that failed or sent a bad point.
fn collected<E>(
    c: Collector,
    drawn: Result<(), E>,
    glyph: GlyphId,
) -> Result<Option<Outline>, FontError> {
    if drawn.is_err() || c.bad {
        return Err(FontError::MalformedGlyph(glyph.0));
    }
    Ok((!c.o.verbs.is_empty()).then_some(c.o))
}

/// skrifa's TrueType outlines of a font, made once and kept with the font they borrow from.
#[derive(yoke::Yokeable)]
struct GlyfOutlines<'a>(skrifa::outline::OutlineGlyphCollection<'a>);

/// The TrueType decoder of a font: its outline collection, shared by the font's clones (the
/// variation is given at each draw).
pub(crate) struct GlyfDecoder(yoke::Yoke<GlyfOutlines<'static>, Box<skrifa::Font>>);

impl GlyfDecoder {
    pub(crate) fn new(font: &skrifa::Font, face_index: u32) -> Result<GlyfDecoder, FontError> {
        use skrifa::MetadataProvider;
        yoke::Yoke::try_attach_to_cart(Box::new(font.clone()), |f: &skrifa::Font| {
            let bytes = match f.source() {
                skrifa::font::Source::Blob(b) => b.as_ref(),
                skrifa::font::Source::TableFunction(_) => &[],
            };
            let data = skrifa::FontRef::from_index(bytes, face_index)
                .map_err(|e| FontError::Parse(e.to_string()))?;
            Ok(GlyfOutlines(data.outline_glyphs()))
        })
        .map(GlyfDecoder)
    }
}

impl core::fmt::Debug for GlyfDecoder {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("GlyfDecoder")
    }
}

/// A TrueType outline, drawn by skrifa in floating point (its HarfBuzz path style: deltas and
/// component transforms are not rounded).
fn decode_glyf(font: &Font, glyph: GlyphId) -> Result<Option<Outline>, FontError> {
    use skrifa::instance::{LocationRef, Size};
    use skrifa::outline::{pen::PathStyle, DrawSettings};
    let Some(decoder) = &font.glyf else {
        return Err(FontError::NoOutlines);
    };
    let Some(g) = decoder.0.get().0.get(glyph.into()) else {
        return Ok(None);
    };
    let location = LocationRef::new(font.font.normalized_coords());
    let settings =
        DrawSettings::unhinted(Size::unscaled(), location).with_path_style(PathStyle::HarfBuzz);
    let mut c = collector();
    let drawn = g.draw(settings, &mut c);
    // skrifa moves the points by xMin − lsb (phantom point 1, with its deltas), as FreeType
    // and HarfBuzz do; the outline as stored does not move, so move them back.
    if let Ok(m) = &drawn {
        let dx = m.lsb.unwrap_or(0.0);
        if dx != 0.0 {
            c.o.scale_translate(1.0, dx);
        }
    }
    collected(c, drawn.map(|_| ()), glyph)
}

/// The CFF subfonts of a font at one variation, read on first use (a private dictionary each).
#[derive(Debug, Default)]
pub(crate) struct SubfontCache {
    slots: OnceLock<Box<[OnceLock<Option<skrifa::raw::ps::cff::Subfont>>]>>,
}

/// A CFF or CFF2 charstring, evaluated by read-fonts, its 16.16 values taken as they are (with
/// the font matrix, where there is one, applied in `f64`).
fn decode_charstring(font: &Font, glyph: GlyphId) -> Result<Option<Outline>, FontError> {
    let outlines = font.font.outline_glyphs();
    let Some(cff) = outlines.cff_font() else {
        return Err(FontError::NoOutlines);
    };
    let gid: skrifa::GlyphId = glyph.into();
    if gid.to_u32() >= cff.num_glyphs() {
        return Ok(None);
    }
    let coords = font.font.normalized_coords();
    let bad = || FontError::MalformedGlyph(glyph.0);
    let index = cff.subfont_index(gid).ok_or_else(bad)?;
    let slots = font.subfonts.slots.get_or_init(|| {
        (0..cff.num_subfonts().max(1))
            .map(|_| OnceLock::new())
            .collect()
    });
    let subfont = match slots.get(index as usize) {
        Some(slot) => *slot
            .get_or_init(|| cff.subfont(index, coords).ok())
            .as_ref()
            .ok_or_else(bad)?,
        None => cff.subfont(index, coords).map_err(|_| bad())?,
    };
    let t = cff.transform(&subfont, None);
    let fixed = |v: skrifa::raw::types::Fixed| v.to_bits() as f64 / 65536.0;
    let m = t.matrix.elements().map(fixed);
    let identity = t.matrix == skrifa::raw::types::Matrix::IDENTITY;
    // A scale forced on an "unscaled" draw maps the matrix's em to the font's (26.6: 64 is 1).
    let k = t.scale.map_or(1.0, |s| fixed(s) / 64.0);
    let mut sink = Charstring {
        c: collector(),
        map: move |x, y| {
            let (x, y) = (fixed(x), fixed(y));
            let (x, y) = if identity {
                (x, y)
            } else {
                (m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5])
            };
            ((x * k) as f32, (y * k) as f32)
        },
    };
    let drawn = cff
        .evaluate_charstring(&subfont, gid, coords, &mut sink)
        .map(|_| ());
    collected(sink.c, drawn, glyph)
}

/// Charstring commands into a collector, each point mapped to font units by `map`.
struct Charstring<F> {
    c: Collector,
    map: F,
}

impl<F: Fn(Fixed, Fixed) -> (f32, f32)> skrifa::raw::ps::charstring::CommandSink for Charstring<F> {
    fn move_to(&mut self, x: Fixed, y: Fixed) {
        let (x, y) = (self.map)(x, y);
        skrifa::PathSink::move_to(&mut self.c, x, y);
    }
    fn line_to(&mut self, x: Fixed, y: Fixed) {
        let (x, y) = (self.map)(x, y);
        skrifa::PathSink::line_to(&mut self.c, x, y);
    }
    fn curve_to(&mut self, x1: Fixed, y1: Fixed, x2: Fixed, y2: Fixed, x: Fixed, y: Fixed) {
        let ((x1, y1), (x2, y2), (x, y)) =
            ((self.map)(x1, y1), (self.map)(x2, y2), (self.map)(x, y));
        skrifa::PathSink::curve_to(&mut self.c, x1, y1, x2, y2, x, y);
    }
    fn close(&mut self) {
        skrifa::PathSink::close(&mut self.c);
    }
}

use skrifa::raw::types::Fixed;

/// The outline of a glyph in font units, y-up, as the font stores it. `Ok(None)` for a glyph
/// with no outline (a space); an error for one whose outline is malformed.
pub fn glyph_path(font: &Font, glyph: GlyphId) -> Result<Option<Path>, FontError> {
    match decode_outline(font, glyph)? {
        None => Ok(None),
        Some(o) => o
            .to_path()
            .map(Some)
            .map_err(|_| FontError::MalformedGlyph(glyph.0)),
    }
}

/// Decoded outlines of one font at one variation, filled on first use: one slot per glyph, set
/// once, read without locking.
#[derive(Debug, Default)]
pub(crate) struct OutlineCache {
    slots: OnceLock<Box<[OnceLock<Option<Outline>>]>>,
}

impl OutlineCache {
    /// The cached outline of `glyph`, decoding it on first use. Errors are not cached.
    pub(crate) fn get<'c>(
        &'c self,
        font: &Font,
        glyph: GlyphId,
    ) -> Result<Option<&'c Outline>, FontError> {
        self.get_with(font.glyph_count(), glyph, || decode_outline(font, glyph))
    }

    /// [`OutlineCache::get`] for a font of `count` glyphs, decoding with `decode`.
    pub(crate) fn get_with(
        &self,
        count: u16,
        glyph: GlyphId,
        decode: impl FnOnce() -> Result<Option<Outline>, FontError>,
    ) -> Result<Option<&Outline>, FontError> {
        let slots = self
            .slots
            .get_or_init(|| (0..count).map(|_| OnceLock::new()).collect());
        let Some(slot) = slots.get(glyph.0 as usize) else {
            // Past the last glyph: the decoder decides (it reports no outline).
            return Ok(None);
        };
        if let Some(o) = slot.get() {
            return Ok(o.as_ref());
        }
        let mut o = decode()?;
        if let Some(o) = &mut o {
            o.prove();
            o.roots = o.curve_roots();
            // Kept for the font's life: no spare room.
            o.verbs.shrink_to_fit();
            o.points.shrink_to_fit();
        }
        Ok(slot.get_or_init(|| o).as_ref())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halved_integer_points_are_stored_exactly_and_thirds_are_not() {
        let c = vec![
            BezierPiece::new(&[(0.0, 0.0), (1001.0, 7.0), (2003.0, 0.0)]),
            BezierPiece::new(&[(2003.0, 0.0), (0.0, 0.0)]),
        ];
        let mut halved = vec![c.clone()];
        let (a, b) = crate::raster::split_half(&halved[0][0]);
        halved[0].splice(0..1, [a, b]);
        let (o, exact) = Outline::from_pieces(&halved);
        assert!(exact);
        let pts = |c: &[Vec<BezierPiece>]| -> Vec<Vec<(f64, f64)>> {
            c.iter()
                .map(|c| c.iter().flat_map(|p| p.pts[..p.n].to_vec()).collect())
                .collect()
        };
        assert_eq!(pts(&o.pieces()), pts(&halved));
        let third = vec![vec![
            BezierPiece::new(&[(0.0, 0.0), (1.0 / 3.0, 7.0), (2.0, 0.0)]),
            BezierPiece::new(&[(2.0, 0.0), (0.0, 0.0)]),
        ]];
        assert!(!Outline::from_pieces(&third).1);
    }

    /// Where the proof split curves and kept the split outline without proving it again (its
    /// points stored exactly), a full proof on the stored outline agrees.
    #[test]
    fn split_outlines_kept_unchecked_pass_the_full_proof() {
        let data = std::fs::read(concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fonts/Cantarell-Regular.otf"
        ))
        .unwrap();
        let font = Font::from_bytes(&data, 0).unwrap();
        let mut split = 0;
        for c in '!'..='~' {
            let o = decode_outline(&font, font.glyph_id(c).unwrap())
                .unwrap()
                .unwrap();
            if let Some(Cow::Owned(p)) = o.proof() {
                split += 1;
                assert!(winding_is_zero_or_one(&p.pieces()), "{c:?}");
                assert!(p.verbs.len() > o.verbs.len(), "{c:?}");
            }
        }
        // Cantarell has outlines that need curves split (34 of 94 at the time of writing).
        assert!(split >= 10, "{split}");
    }

    /// Pieces put into a buffer that held other outlines' (more contours, fewer, longer ones,
    /// contours with no piece) are those put into a new one, and a proof with reused pieces
    /// gives what one with new pieces gives.
    #[test]
    fn pieces_into_a_reused_buffer_are_those_into_a_new_one() {
        let o = {
            // Contours: a triangle, a point (no piece), a quadratic's, and an open one.
            let mut c = Collector {
                o: Outline::default(),
                open: false,
                bad: false,
            };
            use skrifa::PathSink;
            c.move_to(0.0, 0.0);
            c.line_to(10.0, 0.0);
            c.line_to(0.0, 10.0);
            c.close();
            c.move_to(3.0, 3.0);
            c.close();
            c.move_to(20.0, 0.0);
            c.quad_to(30.0, 10.0, 40.0, 0.0);
            c.close();
            c.move_to(50.0, 0.0);
            c.line_to(60.0, 5.0);
            c.o
        };
        let data =
            std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fonts/DejaVuSans.ttf")).unwrap();
        let font = Font::from_bytes(&data, 0).unwrap();
        let mut outlines = vec![o];
        for c in "%i@B.&:o".chars() {
            outlines.push(
                decode_outline(&font, font.glyph_id(c).unwrap())
                    .unwrap()
                    .unwrap(),
            );
        }
        let pts = |c: &[Vec<BezierPiece>]| -> Vec<Vec<Vec<(f64, f64)>>> {
            c.iter()
                .map(|c| c.iter().map(|p| p.pts[..p.n].to_vec()).collect())
                .collect()
        };
        let mut reused = Vec::new();
        for o in outlines.iter().chain(outlines.iter().rev()) {
            let mut new = Vec::new();
            let n = o.pieces_into(&mut new);
            let m = o.pieces_into(&mut reused);
            assert_eq!(pts(&reused[..m]), pts(&new[..n]));
            assert!(reused[..m].iter().all(|c| !c.is_empty()));
            let fresh = o.proof().map(|p| p.into_owned().points);
            assert_eq!(
                o.proof_with(&mut reused).map(|p| p.into_owned().points),
                fresh
            );
        }
        // The point's contour is dropped, the open one closed.
        assert_eq!(outlines[0].pieces_into(&mut reused), 3);
        assert_eq!(reused[2].len(), 2);
    }
}
