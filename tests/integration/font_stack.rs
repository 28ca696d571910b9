//! The font stack cross-checked: every glyph of every committed font, decoded by casteljau
//! (skrifa) and by ttf-parser, at the default and at two variation instances, has the same
//! points, and the same advance and metrics; the role tiny-skia plays for fills.
//!
//! The two differ by design in one place, stated and bounded here: CFF and CFF2 charstring
//! arithmetic. The CFF specification (Technical Note #5177, "Type 2 Charstring Format")
//! defines operands as 16.16 fixed-point numbers, which skrifa keeps (as FreeType does), while
//! ttf-parser computes in `f32`. TrueType outlines are integers (and half units where two
//! off-curve points imply one on the curve), and `gvar` deltas are applied in 16.16 by both,
//! so there the points must agree exactly.

use casteljau::font::{decode_outline, Font, GlyphId, OutlineFormat, Verb};
use std::path::Path;

/// One segment: its verb and its points, the start point included.
type Segment = (Verb, Vec<(f32, f32)>);

/// The fonts checked: casteljau's own and the SVG suite's.
fn committed_fonts() -> Vec<std::path::PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut out = Vec::new();
    for dir in ["fonts", "tests/fixtures/svg-suite/fonts"] {
        let mut files: Vec<_> = std::fs::read_dir(root.join(dir))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| {
                matches!(
                    p.extension().and_then(|e| e.to_str()),
                    Some("ttf" | "otf" | "ttc")
                )
            })
            .collect();
        files.sort();
        out.extend(files);
    }
    out
}

/// Contours of segments, from verbs and points (each contour closed by a line where it does
/// not end at its start, and lines no longer than `eps` in x and in y dropped: zero-length ones,
/// which a filler ignores, and for charstrings the closing line `f32` arithmetic leaves where
/// 16.16 closes exactly).
fn contours(verbs: &[Verb], points: &[(f32, f32)], eps: f32) -> Vec<Vec<Segment>> {
    let mut out: Vec<Vec<Segment>> = Vec::new();
    let mut pts = points.iter().copied();
    let (mut start, mut cur) = ((0.0, 0.0), (0.0, 0.0));
    let close = move |out: &mut Vec<Vec<Segment>>, cur: (f32, f32), start: (f32, f32)| {
        if let Some(c) = out.last_mut() {
            if (cur.0 - start.0).abs() > eps || (cur.1 - start.1).abs() > eps {
                c.push((Verb::Line, vec![cur, start]));
            }
        }
    };
    for v in verbs {
        let n = match v {
            Verb::Move => {
                close(&mut out, cur, start);
                start = pts.next().unwrap();
                cur = start;
                out.push(Vec::new());
                continue;
            }
            Verb::Line => 1,
            Verb::Quad => 2,
            Verb::Cubic => 3,
        };
        let mut seg = vec![cur];
        seg.extend(pts.by_ref().take(n));
        cur = *seg.last().unwrap();
        let short = (seg[0].0 - seg[1].0).abs() <= eps && (seg[0].1 - seg[1].1).abs() <= eps;
        if !(*v == Verb::Line && short) {
            out.last_mut().unwrap().push((*v, seg));
        }
    }
    close(&mut out, cur, start);
    out.retain(|c| !c.is_empty());
    out
}

/// ttf-parser's outline of a glyph, as verbs and points.
#[derive(Default)]
struct Collect {
    verbs: Vec<Verb>,
    points: Vec<(f32, f32)>,
}

impl ttf_parser::OutlineBuilder for Collect {
    fn move_to(&mut self, x: f32, y: f32) {
        self.verbs.push(Verb::Move);
        self.points.push((x, y));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.verbs.push(Verb::Line);
        self.points.push((x, y));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.verbs.push(Verb::Quad);
        self.points.extend([(x1, y1), (x, y)]);
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.verbs.push(Verb::Cubic);
        self.points.extend([(x1, y1), (x2, y2), (x, y)]);
    }
    fn close(&mut self) {}
}

/// The largest distance between the points of two outlines given as contours, when they have
/// the same contours of the same segments, each contour allowed to start at another segment
/// (FreeType's and ttf-parser's choices of a TrueType contour's first point differ); `None`
/// when they do not.
fn distance(a: &[Vec<Segment>], b: &[Vec<Segment>]) -> Option<f32> {
    if a.len() != b.len() {
        return None;
    }
    let seg_d = |x: &Segment, y: &Segment| -> Option<f32> {
        (x.0 == y.0).then(|| {
            x.1.iter()
                .zip(&y.1)
                .map(|(p, q)| (p.0 - q.0).abs().max((p.1 - q.1).abs()))
                .fold(0.0, f32::max)
        })
    };
    let mut worst = 0.0f32;
    for (ca, cb) in a.iter().zip(b) {
        if ca.len() != cb.len() {
            return None;
        }
        let n = ca.len();
        let best = (0..n)
            .filter_map(|r| {
                (0..n)
                    .map(|i| seg_d(&ca[i], &cb[(i + r) % n]))
                    .try_fold(0.0f32, |m, d| d.map(|d| m.max(d)))
            })
            .fold(None, |m: Option<f32>, d| Some(m.map_or(d, |m| m.min(d))));
        worst = worst.max(best?);
    }
    Some(worst)
}

/// The font's normalized coordinates (F2Dot14 bits).
fn normalized(font: &Font) -> Vec<i16> {
    let c = font.skrifa_font().normalized_coords();
    let mut v: Vec<i16> = c.iter().map(|c| c.to_bits()).collect();
    v.resize(font.axes().len(), 0);
    v
}

fn normalized_ttf(face: &ttf_parser::Face<'_>) -> Vec<i16> {
    face.variation_coordinates()
        .iter()
        .map(|c| c.get())
        .collect()
}

/// The instances checked: the default, and every axis near a quarter and near nine tenths of
/// the way from its minimum to its maximum, at a value that skrifa and ttf-parser normalize to
/// the same F2Dot14 coordinates. They do not always: ttf-parser truncates the normalized value
/// to 2.14 where the specification rounds (see
/// `normalized_coordinates_are_rounded_to_2_14_as_the_specification_says`), so a nearby value
/// is taken where the two agree.
fn instances(font: &Font, data: &[u8], face: u32) -> Vec<Vec<(String, f32)>> {
    let axes = font.axes();
    let mut out = vec![Vec::new()];
    if axes.is_empty() {
        return out;
    }
    for t in [0.25f32, 0.9] {
        for step in 0..256 {
            let inst: Vec<(String, f32)> = axes
                .iter()
                .map(|a| {
                    let span = a.max - a.min;
                    (
                        a.tag.clone(),
                        (a.min + t * span + step as f32 * span / 8192.0).min(a.max),
                    )
                })
                .collect();
            let mut ours = font.clone();
            let mut theirs = ttf_parser::Face::parse(data, face).unwrap();
            for (tag, v) in &inst {
                ours.set_variation(tag, *v).unwrap();
                theirs.set_variation(ttf_parser::Tag::from_bytes_lossy(tag.as_bytes()), *v);
            }
            if normalized(&ours) == normalized_ttf(&theirs) {
                out.push(inst);
                break;
            }
        }
    }
    assert_eq!(out.len(), 3, "no common instance found");
    out
}

/// The OpenType specification ("Coordinate scales and normalization", in `avar`): a user value
/// is normalized as `(v − default) / (max − default)` (or over `default − min` below the
/// default), then converted to 2.14 *by rounding*. Inter's weight axis is 100–400–900 with no
/// `avar`, so 820 is 0.84, 13,762.56 in 2.14 units: 13,763. skrifa rounds, as the
/// specification says; ttf-parser truncates to 13,762.
#[test]
fn normalized_coordinates_are_rounded_to_2_14_as_the_specification_says() {
    let data =
        std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join("fonts/Inter-roman.var.ttf"))
            .unwrap();
    let mut font = Font::from_bytes(&data, 0).unwrap();
    for (v, expected) in [
        (820.0f32, 13_763i16),
        (300.0, -5_461),
        (900.0, 16_384),
        (100.0, -16_384),
    ] {
        let t = if v >= 400.0 {
            (v - 400.0) / 500.0
        } else {
            (v - 400.0) / 300.0
        };
        assert_eq!((t as f64 * 16384.0).round() as i16, expected, "{v}");
        font.set_variation("wght", v).unwrap();
        assert_eq!(normalized(&font), vec![expected], "{v}");
    }
    let mut theirs = ttf_parser::Face::parse(&data, 0).unwrap();
    theirs.set_variation(ttf_parser::Tag::from_bytes(b"wght"), 820.0);
    assert_eq!(normalized_ttf(&theirs), vec![13_762]);
}

#[test]
fn every_glyph_of_every_committed_font_has_ttf_parsers_points() {
    let mut report = Vec::new();
    let mut checked = 0usize;
    let mut worst = 0.0f32;
    for path in committed_fonts() {
        let data = std::fs::read(&path).unwrap();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        for face in 0..Font::face_count(&data).unwrap() {
            let base = Font::from_bytes(&data, face).unwrap();
            for inst in instances(&base, &data, face) {
                let mut ours = base.clone();
                let mut theirs = ttf_parser::Face::parse(&data, face).unwrap();
                for (tag, v) in &inst {
                    ours.set_variation(tag, *v).unwrap();
                    let t = ttf_parser::Tag::from_bytes_lossy(tag.as_bytes());
                    theirs.set_variation(t, *v).unwrap();
                }
                let tolerance = match (ours.outline_format(), inst.is_empty()) {
                    (OutlineFormat::TrueType, true) => 0.0,
                    (OutlineFormat::TrueType, false) => VARIED_TOLERANCE,
                    _ => CFF_TOLERANCE,
                };
                let eps = tolerance;
                let label = format!("{name} face {face} {inst:?}");
                // The same point in design space, or there is nothing to compare (see
                // `instances`).
                assert_eq!(normalized(&ours), normalized_ttf(&theirs), "{label}");
                assert_eq!(ours.glyph_count(), theirs.number_of_glyphs(), "{label}");
                assert_eq!(ours.units_per_em(), theirs.units_per_em(), "{label}");
                assert_eq!(
                    (ours.ascender(), ours.descender(), ours.line_gap()),
                    (theirs.ascender(), theirs.descender(), theirs.line_gap()),
                    "{label}: ascender, descender, line gap"
                );
                for g in 0..ours.glyph_count() {
                    let mut c = Collect::default();
                    theirs.outline_glyph(ttf_parser::GlyphId(g), &mut c);
                    let a = contours(&c.verbs, &c.points, eps);
                    let b = decode_outline(&ours, GlyphId(g))
                        .unwrap_or_else(|e| panic!("{label} glyph {g}: {e}"))
                        .map(|o| contours(&o.verbs, &o.points, eps))
                        .unwrap_or_default();
                    checked += 1;
                    match distance(&a, &b) {
                        Some(d) if d <= tolerance => worst = worst.max(d),
                        d => report.push(format!(
                            "{label} glyph {g}: {} contours, ttf-parser {}, {}",
                            b.len(),
                            a.len(),
                            d.map_or("different segments".into(), |d| format!(
                                "points up to {d} font units apart"
                            ))
                        )),
                    }
                    let (ad_ours, ad_theirs) = (
                        ours.advance(GlyphId(g)),
                        theirs
                            .glyph_hor_advance(ttf_parser::GlyphId(g))
                            .unwrap_or(0) as f32,
                    );
                    if (ad_ours - ad_theirs).abs() > 0.5 {
                        report.push(format!(
                            "{label} glyph {g}: advance {ad_ours}, ttf-parser {ad_theirs}"
                        ));
                    }
                }
            }
        }
    }
    println!("{checked} glyph outlines checked; points at most {worst} font units apart");
    let mut by_label: Vec<(String, usize, String)> = Vec::new();
    for r in &report {
        let l = r[..r.find(" glyph ").unwrap_or(r.len())].to_string();
        match by_label.iter_mut().find(|x| x.0 == l) {
            Some(x) => x.1 += 1,
            None => by_label.push((l, 1, r.clone())),
        }
    }
    assert!(
        report.is_empty(),
        "{} differences:\n{}",
        report.len(),
        by_label
            .iter()
            .map(|(l, n, first)| format!("{l}: {n}, first: {first}"))
            .collect::<Vec<_>>()
            .join("\n")
    );
}

/// How far TrueType points at a variation instance may be apart, font units: skrifa sums the
/// `gvar` deltas in 16.16 fixed point, ttf-parser in `f32` (the specification computes them
/// as real numbers; both round).
const VARIED_TOLERANCE: f32 = 1.0 / 512.0;

/// How far CFF and CFF2 points may be apart, font units: 16.16 fixed point against `f32` over
/// a charstring's additions (each rounds to 2⁻¹⁶ in one, and to 2⁻¹⁴ at a magnitude of 1,000
/// in the other).
const CFF_TOLERANCE: f32 = 1.0 / 512.0;
