//! Which rasterizer road runs. Every fill of the crate comes through here, glyph outlines
//! ([`fill_outline`]), paths ([`fill_path_into`]) and contours of Bézier pieces
//! ([`fill_contours`]): this module decides, the others compute. All roads give the exact
//! area of the (flattened) shape in every pixel; they differ in speed, and in `f32` rounding
//! by at most 1/255 (see `docs/rasterizer.md`).
//!
//! | condition | road | why it exists | what proves it exact |
//! |---|---|---|---|
//! | the whole-outline proof holds ([`super::winding_is_zero_or_one`]), image ≤ 2²² px | proved accumulation ([`super::dense::ProvedSink`]): lines and exact quadratics accumulate area and cover, one prefix sum a row; images ≤ 2¹³ px swept cell by cell | the common glyph and simple path | `glyph_oracle.rs`, `quadratics_are_integrated_exactly_in_every_pixel` |
//! | a proved path in an image over 2¹⁹ px | the same, flattened once and its lines binned into bands of 2¹⁷ px ([`super::bands`]) | cells stay in cache | `lines_given_again_to_each_band_miss_no_band` |
//! | not proved; contours only cross | the boundary of the inside ([`super::boundary`]): crossings exact on an integer grid, only the pieces between inside and outside accumulated | overlapping glyph contours, self-crossing paths | `polygons_crossing_all_over_are_exact` |
//! | contours touch other than by crossing, after the boundary's second try | the per-pixel proof ([`super::dense::DenseRasterizer`], by contour or by monotone chain), unproved pixels computed one by one ([`super::unproved`]) | what the boundary refuses | `grid_snapped_polygons_are_exact` |
//! | the paint is not anti-aliased (`crispEdges`) | the aliased road ([`super::aliased`]): each pixel centre inside or not | `shape-rendering="crispEdges"` | `aliased_fill_covers_the_pixels_whose_centres_are_inside` |
//! | 32 crossing pairs found by the proof, a quarter of a band's rows unproved, or an image over 2²² px | the row rasterizer ([`super::rows`]) | the reference, memory per row | `a_glyph_too_large_for_dense_buffers_takes_the_row_rasterizer` |

use super::bands::{self, Band};
use super::boundary::Polygon;
use super::dense::{dense_fits, DenseRasterizer, LineSink};
use super::{check_size, BezierPiece, FillRule, RasterError, Rasterizer, RowSink};
use crate::geom::Affine;
use crate::path::Path;
use std::cell::RefCell;

/// The buffers every road reuses from one fill to the next. A thread keeps one for the fills
/// it makes (glyphs, paths, text); a caller that rasterizes many glyphs itself may keep its own
/// and pass it to [`crate::font::Font::rasterize_with`]. Once it has grown to the largest
/// image it was given, fills allocate nothing in it.
///
/// ```
/// use casteljau::font::Font;
/// use casteljau::raster::Scratch;
///
/// let font = Font::default_font();
/// let mut scratch = Scratch::new();
/// for c in "abc".chars() {
///     let g = font.glyph_id(c).unwrap();
///     let bitmap = font.rasterize_with(g, 16.0, 0.0, 0.0, 0.005, &mut scratch).unwrap();
///     assert!(bitmap.width > 0);
/// }
/// ```
#[derive(Clone, Debug, Default)]
pub struct Scratch {
    /// The dense accumulator and its per-pixel proof.
    pub(super) dense: DenseRasterizer,
    /// The boundary of the inside of an outline or path that overlaps itself.
    pub(super) polygon: Polygon,
    /// The pieces of outlines proved on the spot (decoded without a font's cache), per
    /// contour.
    pub(super) pieces: Vec<Vec<BezierPiece>>,
    /// Path fills given again to each band: where each band's segments start in
    /// `band_order`, and their numbers.
    pub(super) band_starts: Vec<u32>,
    pub(super) band_order: Vec<u32>,
}

impl Scratch {
    /// Empty buffers; they grow with the first fills.
    pub fn new() -> Scratch {
        Scratch::default()
    }

    /// The buffers for proving an outline on the spot (the proof's pieces, per contour).
    pub(crate) fn proof_pieces(&mut self) -> &mut Vec<Vec<BezierPiece>> {
        &mut self.pieces
    }
}

thread_local! {
    /// The buffers behind glyph and path fills, kept per thread so that they are allocated
    /// once.
    static SCRATCH: RefCell<Scratch> = RefCell::new(Scratch::new());
}

/// Run `f` with this thread's buffers (fresh ones when they are in use further up the stack).
pub(crate) fn with_scratch<R>(f: impl FnOnce(&mut Scratch) -> R) -> R {
    SCRATCH.with(|s| match s.try_borrow_mut() {
        Ok(mut r) => f(&mut r),
        Err(_) => f(&mut Scratch::new()),
    })
}

/// An outline's lines (and quadratics) in pixel space, y down, inside `[0, w] × [0, h]`, given
/// to any sink: the glyph code's flattening, which this module runs into the road it chooses.
pub(crate) trait Lines {
    /// Give every contour to `sink`.
    fn emit<S: LineSink>(&self, sink: &mut S);
}

/// What is known of an outline's windings before it is filled.
#[derive(Clone, Copy, Debug)]
pub(crate) struct OutlineProof {
    /// The whole-outline proof holds: windings 0 and one other value only.
    pub(crate) whole: bool,
    /// Each contour alone is proved (overlapping contours, as variable fonts keep them).
    pub(crate) by_contour: bool,
}

/// Whether proving an outline on the spot, before filling it into a `w × h` image, can pay:
/// only the roads of images the dense buffers take use the proof.
pub(crate) fn proof_pays(w: u32, h: u32) -> bool {
    dense_fits(w, h)
}

/// Fill an outline under the non-zero rule into `data`, `w × h` linear 8-bit coverage, by the
/// road the module doc's table gives.
pub(crate) fn fill_outline(
    lines: &impl Lines,
    proof: OutlineProof,
    (w, h): (u32, u32),
    s: &mut Scratch,
    data: &mut [u8],
) {
    let fits = dense_fits(w, h);
    if proof.whole && fits {
        if let Some(mut sink) = s.dense.begin_proved_small(w, h) {
            lines.emit(&mut sink);
            sink.finish(data);
        } else {
            let mut sink = s.dense.begin_proved(w, h);
            lines.emit(&mut sink);
            sink.finish(data);
        }
    } else if fits && by_boundary(lines, s, (w, h), data) {
        // Overlapping contours that only cross: the boundary of the inside, accumulated.
    } else {
        if proof.by_contour {
            s.dense.begin_by_contour(w, h);
        } else {
            s.dense.begin(w, h);
        }
        lines.emit(&mut s.dense);
        s.dense.finish(data);
    }
}

/// Fill an outline through the boundary of its inside (non-zero rule) into `data`, `w × h`;
/// false, with nothing drawn, when its contours meet other than by crossing.
fn by_boundary(lines: &impl Lines, s: &mut Scratch, (w, h): (u32, u32), data: &mut [u8]) -> bool {
    s.polygon.clear();
    lines.emit(&mut s.polygon);
    let found = match s.dense.begin_proved_small(w, h) {
        Some(sink) => sink.finish_boundary(&mut s.polygon, data),
        None => s
            .dense
            .begin_proved(w, h)
            .finish_boundary(&mut s.polygon, data),
    };
    found.is_ok()
}

/// Fill `path` (mapped to pixels by `transform`, flattened to `tolerance` pixels; open contours
/// are closed) into a `width × height` image: `row(y, x0, coverage)` gets the linear 8-bit
/// coverage of pixels `x0 ..` of row `y`, for the pixels with coverage, each pixel at most once,
/// in no fixed order; the pixels not given are 0. Exact area, as the row rasterizer.
pub(crate) fn fill_path_rows(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    tolerance: f64,
    width: u32,
    height: u32,
    row: impl FnMut(u32, u32, &[u8]),
) -> Result<(), RasterError> {
    fill_path_into(
        path,
        transform,
        rule,
        tolerance,
        width,
        height,
        &mut super::SpanSink(row, Vec::new()),
    )
}

/// Fill `path` (mapped to pixels by `transform`, flattened to `tolerance` pixels; open
/// contours are closed) into a `width × height` image, row by row into `sink`: rows may come
/// in pieces, in no fixed order, each pixel at most once; pixels not given are 0. Exact area,
/// as the row rasterizer.
pub(crate) fn fill_path_into(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    tolerance: f64,
    width: u32,
    height: u32,
    sink: &mut impl RowSink,
) -> Result<(), RasterError> {
    check_size(width, height)?;
    if !transform.is_finite() || !tolerance.is_finite() {
        return Err(RasterError::NonFinite);
    }
    let t = *transform;
    let Some(bounds) = bands::bounds_meeting_image(path, &t, (width, height))? else {
        // Closed contours wholly outside enclose no pixel.
        return Ok(());
    };
    // Stopped at the first pair of pieces that meet: how many do matters only when the
    // boundary road refuses.
    let mut proof = bands::proved(path, &t, 1);
    if proof.is_err() {
        // Pieces that meet, or too many to prove: the boundary of the inside, when its
        // crossings can be found exactly.
        let done = with_scratch(|s| {
            bands::by_boundary(path, &t, rule, tolerance, (width, height), s, sink)
        });
        if done.is_ok() {
            return Ok(());
        }
        proof = bands::proved(path, &t, bands::CROSSINGS);
    }
    if proof == Err(bands::CROSSINGS) {
        // Crossings all over (the proof found that many pairs of pieces that meet): the row
        // rasterizer, without a dense pass that would give up.
        return rows_from(path, &t, rule, tolerance, (width, height), 0, sink);
    }
    let proved = proof.is_ok();
    if proved && width as usize * height as usize > bands::ONE_BAND_PIXELS {
        // Flattened once, its lines given to each band they reach: bands small enough for the
        // cells to stay in cache, without flattening the path again for each.
        with_scratch(|s| bands::flattened_once(path, &t, tolerance, (width, height), s, sink));
        return Ok(());
    }
    with_scratch(|s| {
        bands::each_band(
            path,
            &t,
            rule,
            tolerance,
            (width, height),
            bounds,
            proved,
            s,
            sink,
        )
    })
}

/// Fill `path` as [`fill_path_into`] does when `anti_alias`, else aliased: 255 where a
/// pixel's centre is inside, nothing elsewhere ([`super::aliased`]).
#[allow(clippy::too_many_arguments)]
pub(crate) fn fill_path_painted(
    path: &Path,
    transform: &Affine,
    rule: FillRule,
    tolerance: f64,
    anti_alias: bool,
    width: u32,
    height: u32,
    sink: &mut impl RowSink,
) -> Result<(), RasterError> {
    if anti_alias {
        return fill_path_into(path, transform, rule, tolerance, width, height, sink);
    }
    check_size(width, height)?;
    if !transform.is_finite() || !tolerance.is_finite() {
        return Err(RasterError::NonFinite);
    }
    super::aliased::fill_aliased(path, transform, rule, tolerance, (width, height), sink)
}

/// The row rasterizer draws the image from row `y0` on (`moved` maps the path to that row at
/// the top): for crossings all over, and when a band's per-pixel proof gives up
/// ([`bands::each_band`]).
pub(super) fn rows_from(
    path: &Path,
    moved: &Affine,
    rule: FillRule,
    tolerance: f64,
    (width, height): (u32, u32),
    y0: u32,
    sink: &mut impl RowSink,
) -> Result<(), RasterError> {
    let mut rows = Rasterizer::new(width, height - y0)?;
    rows.add_path(path, moved, tolerance)?;
    rows.rasterize_into(rule, &mut Band(sink, y0));
    Ok(())
}

/// Fill closed contours of Bézier pieces (pixel space, y-down, inside `[0, w] × [0, h]`) under
/// the non-zero rule into a `w × h` mask, flattening to `tolerance` pixels. The contours are
/// first put through [`refine_until_proved`]: when the whole-outline proof holds (the second
/// value returned) lines only accumulate; otherwise each pixel proves itself or the row
/// rasterizer draws the image. Exact either way. The tests of the whole-outline proof fill with
/// it.
#[cfg(test)]
pub(crate) fn fill_contours(
    contours: &[Vec<BezierPiece>],
    width: u32,
    height: u32,
    tolerance: f64,
    s: &mut Scratch,
) -> Result<(super::Mask, bool), RasterError> {
    use super::refine_until_proved;
    use crate::geom::Point;
    let mut mask = super::Mask::new(width, height)?;
    let mut refined = contours.to_vec();
    let proved = dense_fits(width, height) && refine_until_proved(&mut refined, 4);
    let emit = |sink: &mut dyn FnMut(bool, Point)| {
        for c in &refined {
            let Some(first) = c.first() else { continue };
            sink(true, Point::new(first.pts[0].0, first.pts[0].1));
            for p in c {
                let q = |i: usize| Point::new(p.pts[i].0, p.pts[i].1);
                match p.n {
                    2 => sink(false, q(1)),
                    3 => crate::flatten::uniform::quad(q(0), q(1), q(2), tolerance, |v| {
                        sink(false, v)
                    }),
                    _ => crate::flatten::uniform::cubic(q(0), q(1), q(2), q(3), tolerance, |v| {
                        sink(false, v)
                    }),
                }
            }
        }
    };
    let ras = &mut s.dense;
    if proved {
        let mut sink = ras.begin_proved(width, height);
        emit(&mut |m, p| if m { sink.move_to(p) } else { sink.line_to(p) });
        sink.finish(&mut mask.data);
    } else {
        ras.begin(width, height);
        emit(&mut |m, p| if m { ras.move_to(p) } else { ras.line_to(p) });
        ras.finish(&mut mask.data);
    }
    Ok((mask, proved))
}
