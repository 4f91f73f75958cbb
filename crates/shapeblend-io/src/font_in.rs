//! Font glyphs in, through [ttf-parser](https://docs.rs/ttf-parser) 0.25.
//!
//! `font.ttf#A` reads the outline of the glyph for the character `A`; `font.ttf#U+0041` names the
//! character by its code point; `font.ttf#g@wght=900` (or `#g@wght=900,opsz=32`) sets variation
//! axes of a variable font first. A font without that axis, or a value outside the axis range,
//! is an error, as is a character the font has no glyph for.
//!
//! # Coordinates
//!
//! Glyph outlines are in font units with y up. They are converted to y-down user units by
//! `(x, ascender − y)` (the `hhea` ascender of the default instance), so the glyph sits in the
//! view box `0..advance × 0..(ascender − descender)`
//! like text on a page, and every writer treats it like an SVG drawing.
//!
//! # Flattening with exact correspondence
//!
//! Quadratic (TrueType) and cubic (CFF) segments are flattened by evaluating them with kurbo at
//! *uniform* parameter steps. The number of steps of each segment is chosen from the glyph's
//! **default instance** (the font with no variation set) so that the chord error there is below
//! the tolerance; every instance of the glyph then uses the same numbers, and duplicate points are
//! removed at the same indices. So the same glyph at two weights has the same number of contours
//! and of points, vertex `i` of one corresponding to vertex `i` of the other — the exact
//! correspondence a variable font gives. (Adaptive flattening such as [`kurbo::flatten`] would
//! place different numbers of points at different weights.)
//!
//! The default tolerance is [`crate::svg_in::DEFAULT_RELATIVE_TOLERANCE`] × the diagonal of the
//! em square (about 2.9 units for a 2048-unit em).
//!
//! A contour with no area in the instance read (fewer than 3 distinct points, or flat within
//! the merge distance `tolerance × 10⁻³`, see [`crate::geom::has_no_area`]) fills nothing and is
//! left out, listed in [`Drawing::dropped`]. An instance may then have fewer contours than
//! another (a counter that closes at the heaviest weight); the contours are paired as usual.

use crate::error::IoError;
use crate::geom;
use crate::model::{Contour, Drawing, NoArea, Style, Styling};
use crate::output::ReadOptions;
use kurbo::{CubicBez, ParamCurve, Point, QuadBez, Rect};

/// A parsed glyph selector: which character, and the variation axis values to set.
#[derive(Debug, Clone, PartialEq)]
pub struct GlyphSelector {
    /// The character whose glyph to read.
    pub ch: char,
    /// Axis tag (4 characters, e.g. `wght`) and value, in the order given.
    pub variations: Vec<(String, f64)>,
}

/// Parses the part after `#`: `A`, `U+0041`, `g@wght=900`, `g@wght=900,wdth=75`.
pub fn parse_glyph_selector(s: &str) -> Result<GlyphSelector, String> {
    // The glyph is everything before the first '@' unless the glyph itself is '@'.
    let (glyph, rest) = if let Some(r) = s.strip_prefix('@') {
        if r.is_empty() || r.starts_with('@') {
            ("@", r.strip_prefix('@').unwrap_or(""))
        } else {
            return Err(format!(
                "\"#{s}\" names no glyph; write e.g. #A, #U+0041 or #A@wght=700"
            ));
        }
    } else {
        match s.split_once('@') {
            Some((g, r)) => (g, r),
            None => (s, ""),
        }
    };
    let ch = parse_char(glyph)?;
    let mut variations = Vec::new();
    for part in rest.split([',', '@']).filter(|p| !p.trim().is_empty()) {
        let (tag, value) = part
            .split_once('=')
            .ok_or_else(|| format!("axis setting \"{part}\" should look like wght=700"))?;
        let tag = tag.trim();
        if tag.len() != 4 || !tag.is_ascii() {
            return Err(format!(
                "axis tag \"{tag}\" should be 4 characters, like wght"
            ));
        }
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("axis value \"{value}\" for {tag} is not a number"))?;
        if !v.is_finite() {
            return Err(format!("axis value \"{value}\" for {tag} is not finite"));
        }
        variations.push((tag.to_string(), v));
    }
    Ok(GlyphSelector { ch, variations })
}

fn parse_char(g: &str) -> Result<char, String> {
    let mut it = g.chars();
    match (it.next(), it.next()) {
        (Some(c), None) => return Ok(c),
        (None, _) => return Err("empty glyph selector; write e.g. #A or #U+0041".into()),
        _ => {}
    }
    let hex = g
        .strip_prefix("U+")
        .or_else(|| g.strip_prefix("u+"))
        .ok_or_else(|| format!("\"{g}\" is not one character or U+XXXX"))?;
    let cp = u32::from_str_radix(hex, 16).map_err(|_| format!("\"{g}\": bad hex code point"))?;
    char::from_u32(cp).ok_or_else(|| format!("\"{g}\" is not a Unicode scalar value"))
}

fn describe(ch: char) -> String {
    if ch.is_control() || ch.is_whitespace() {
        format!("U+{:04X}", ch as u32)
    } else {
        format!("'{ch}' (U+{:04X})", ch as u32)
    }
}

/// Reads a glyph from a font file. `label` names the file in errors.
pub fn read_glyph_file(
    path: &std::path::Path,
    label: &str,
    sel: &GlyphSelector,
    opts: &ReadOptions,
) -> Result<Drawing, IoError> {
    let data = std::fs::read(path).map_err(|source| IoError::Read {
        path: label.to_string(),
        source,
    })?;
    read_glyph(&data, label, sel, opts)
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Seg {
    Line(Point),
    Quad(Point, Point),
    Cubic(Point, Point, Point),
}

#[derive(Default)]
struct Collector {
    contours: Vec<(Point, Vec<Seg>)>,
}

impl Collector {
    fn seg(&mut self, s: Seg) {
        if let Some(c) = self.contours.last_mut() {
            c.1.push(s);
        }
    }
}

impl ttf_parser::OutlineBuilder for Collector {
    fn move_to(&mut self, x: f32, y: f32) {
        self.contours
            .push((Point::new(f64::from(x), f64::from(y)), Vec::new()));
    }
    fn line_to(&mut self, x: f32, y: f32) {
        self.seg(Seg::Line(Point::new(f64::from(x), f64::from(y))));
    }
    fn quad_to(&mut self, x1: f32, y1: f32, x: f32, y: f32) {
        self.seg(Seg::Quad(
            Point::new(f64::from(x1), f64::from(y1)),
            Point::new(f64::from(x), f64::from(y)),
        ));
    }
    fn curve_to(&mut self, x1: f32, y1: f32, x2: f32, y2: f32, x: f32, y: f32) {
        self.seg(Seg::Cubic(
            Point::new(f64::from(x1), f64::from(y1)),
            Point::new(f64::from(x2), f64::from(y2)),
            Point::new(f64::from(x), f64::from(y)),
        ));
    }
    fn close(&mut self) {}
}

fn same_structure(a: &Collector, b: &Collector) -> bool {
    a.contours.len() == b.contours.len()
        && a.contours.iter().zip(&b.contours).all(|(x, y)| {
            x.1.len() == y.1.len()
                && x.1
                    .iter()
                    .zip(&y.1)
                    .all(|(s, t)| std::mem::discriminant(s) == std::mem::discriminant(t))
        })
}

/// Number of uniform steps so that the chord error of the segment is below `tol`.
fn steps(start: Point, s: &Seg, tol: f64) -> usize {
    let n = match *s {
        Seg::Line(_) => 1.0,
        Seg::Quad(p1, p2) => {
            // Chord error of n uniform pieces ≤ |p0 − 2p1 + p2| / (4 n²).
            let dd = (start.to_vec2() - 2.0 * p1.to_vec2() + p2.to_vec2()).hypot();
            (dd / (4.0 * tol)).sqrt().ceil()
        }
        Seg::Cubic(p1, p2, p3) => {
            // |B''| ≤ 6 max(|p0 − 2p1 + p2|, |p1 − 2p2 + p3|); error ≤ max|B''| / (8 n²).
            let d1 = (start.to_vec2() - 2.0 * p1.to_vec2() + p2.to_vec2()).hypot();
            let d2 = (p1.to_vec2() - 2.0 * p2.to_vec2() + p3.to_vec2()).hypot();
            (0.75 * d1.max(d2) / tol).sqrt().ceil()
        }
    };
    if n.is_finite() {
        n.clamp(1.0, 256.0) as usize
    } else {
        1
    }
}

fn flatten_contour(start: Point, segs: &[Seg], counts: &[usize]) -> Vec<Point> {
    let mut pts = vec![start];
    let mut p0 = start;
    for (s, &n) in segs.iter().zip(counts) {
        match *s {
            Seg::Line(p) => {
                pts.push(p);
                p0 = p;
            }
            Seg::Quad(p1, p2) => {
                let q = QuadBez::new(p0, p1, p2);
                for k in 1..=n {
                    pts.push(q.eval(k as f64 / n as f64));
                }
                p0 = p2;
            }
            Seg::Cubic(p1, p2, p3) => {
                let c = CubicBez::new(p0, p1, p2, p3);
                for k in 1..=n {
                    pts.push(c.eval(k as f64 / n as f64));
                }
                p0 = p3;
            }
        }
    }
    pts
}

/// Reads a glyph from font bytes (face 0 of a collection). `label` names the file in errors.
pub fn read_glyph(
    data: &[u8],
    label: &str,
    sel: &GlyphSelector,
    opts: &ReadOptions,
) -> Result<Drawing, IoError> {
    let err_font = |e: ttf_parser::FaceParsingError| IoError::Font {
        path: label.to_string(),
        msg: e.to_string(),
    };
    let reference = ttf_parser::Face::parse(data, 0).map_err(err_font)?;
    let mut face = reference.clone();
    for (tag, value) in &sel.variations {
        let bytes: [u8; 4] = tag.as_bytes().try_into().map_err(|_| IoError::Selector {
            path: label.to_string(),
            msg: format!("axis tag \"{tag}\" should be 4 characters, like wght"),
        })?;
        let t = ttf_parser::Tag::from_bytes(&bytes);
        let axis = face.variation_axes().into_iter().find(|a| a.tag == t);
        let Some(axis) = axis else {
            let available: Vec<String> = face
                .variation_axes()
                .into_iter()
                .map(|a| a.tag.to_string())
                .collect();
            return Err(IoError::NoAxis {
                path: label.to_string(),
                axis: tag.clone(),
                available: if available.is_empty() {
                    "none".into()
                } else {
                    available.join(", ")
                },
            });
        };
        let (min, max) = (f64::from(axis.min_value), f64::from(axis.max_value));
        if *value < min || *value > max {
            return Err(IoError::AxisRange {
                path: label.to_string(),
                axis: tag.clone(),
                value: *value,
                min,
                max,
            });
        }
        face.set_variation(t, *value as f32)
            .ok_or_else(|| IoError::NoAxis {
                path: label.to_string(),
                axis: tag.clone(),
                available: "none".into(),
            })?;
    }
    if face.tables().cmap.is_none() {
        // ttf-parser skips tables that lie past the end of the data: a truncated font "has" no
        // glyphs, which would otherwise read as a missing character.
        return Err(IoError::Font {
            path: label.to_string(),
            msg: "it has no character map (cmap table); is the file truncated?".into(),
        });
    }
    let missing = || IoError::GlyphMissing {
        path: label.to_string(),
        glyph: describe(sel.ch),
    };
    let gid = face.glyph_index(sel.ch).ok_or_else(missing)?;

    let mut target = Collector::default();
    face.outline_glyph(gid, &mut target);
    target.contours.retain(|c| !c.1.is_empty());
    if target.contours.is_empty() {
        return Err(IoError::NoShapes {
            path: label.to_string(),
            msg: format!("glyph {} has no outline", describe(sel.ch)),
        });
    }
    let mut refc = Collector::default();
    reference.outline_glyph(gid, &mut refc);
    refc.contours.retain(|c| !c.1.is_empty());
    if !same_structure(&refc, &target) {
        // Cannot happen for well-formed variable fonts; fall back to the instance itself.
        refc = Collector {
            contours: target.contours.clone(),
        };
    }

    let upem = f64::from(face.units_per_em());
    let tol = opts
        .tolerance
        .unwrap_or(crate::svg_in::DEFAULT_RELATIVE_TOLERANCE * upem * std::f64::consts::SQRT_2);
    if !(tol.is_finite() && tol > 0.0) {
        return Err(IoError::Invalid {
            path: label.to_string(),
            msg: format!("tolerance {tol} must be a positive number"),
        });
    }
    let eps = tol * 1e-3;
    // The metrics of the default instance, straight from `hhea` and `hmtx`: the same y flip for
    // every instance of a variable glyph, and no HVAR/MVAR delta arithmetic, which overflows
    // in ttf-parser 0.25 on malformed variation stores (fuzz case 05).
    let hhea = face.tables().hhea;
    let ascender = f64::from(hhea.ascender);
    let descender = f64::from(hhea.descender);
    let advance = face
        .tables()
        .hmtx
        .and_then(|h| h.advance(gid))
        .map(f64::from)
        .unwrap_or(upem);

    let mut contours = Vec::new();
    let mut dropped = Vec::new();
    for (k, ((rs, rsegs), (ts, tsegs))) in refc.contours.iter().zip(&target.contours).enumerate() {
        let mut p0 = *rs;
        let mut counts = Vec::with_capacity(rsegs.len());
        for s in rsegs {
            counts.push(steps(p0, s, tol));
            p0 = match *s {
                Seg::Line(p) | Seg::Quad(_, p) | Seg::Cubic(_, _, p) => p,
            };
        }
        let rpts = flatten_contour(*rs, rsegs, &counts);
        let tpts = flatten_contour(*ts, tsegs, &counts);
        let mask = geom::dedup_mask(&rpts, true, eps);
        let points: Vec<Point> = tpts
            .into_iter()
            .zip(mask)
            .filter(|(_, keep)| *keep)
            .map(|(p, _)| Point::new(p.x, ascender - p.y))
            .collect();
        // A contour with no area (a point, a zero-width sliver) fills nothing: left out.
        if geom::has_no_area(&points, eps) {
            if let Some(&at) = points.first() {
                dropped.push(NoArea {
                    place: format!("contour {}", k + 1),
                    at,
                });
            }
        } else {
            contours.push(Contour::closed(points));
        }
    }
    if contours.is_empty() {
        return Err(IoError::NoShapes {
            path: label.to_string(),
            msg: format!("glyph {} has no outline", describe(sel.ch)),
        });
    }
    geom::orient_for_fill(&mut contours, crate::model::FillRule::NonZero);
    let mut view_box = Rect::new(0.0, 0.0, advance.max(1.0), (ascender - descender).max(1.0));
    if let Some(b) = geom::bounds(contours.iter()) {
        view_box = view_box.union(b);
    }
    let styling = Styling::single(contours.len(), Style::default());
    Ok(Drawing {
        contours,
        styling,
        view_box,
        dropped,
    })
}
