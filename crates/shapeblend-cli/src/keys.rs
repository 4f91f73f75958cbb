//! Reading keys: any input the formats crate reads (JSON, SVG, font glyphs), checked and turned
//! into the core's outlines.
//!
//! Repairs are reported, never silent: consecutive repeated vertices (and a closing vertex that
//! repeats the first) are dropped with a warning, and so are the filled contours with no area
//! that the SVG and font readers leave out ([`shapeblend_io::Drawing::dropped`]; JSON is taken
//! exactly as given, so a flat ring there is an error). A ring that crosses itself is blended with a
//! warning ([`crate::crossing`]). Warnings are collected in [`Key::warnings`] and printed by
//! the command only when it succeeds, so a failing run prints exactly one line. Everything else
//! the core refuses is an error naming the file, the contour and the vertex.

use kurbo::Point;
use shapeblend::{Outline, Polyline, Ring};
use shapeblend_io::{Drawing, ReadOptions};

use crate::fail::{from_lib, Failure};

/// Largest key file accepted, in bytes.
pub const MAX_FILE_BYTES: u64 = 64 * 1024 * 1024;

/// Largest number of vertices in one key (after flattening).
pub const MAX_VERTICES: usize = 2_000_000;

/// A key as read: its name for messages, what the file said, and its validated outlines.
pub struct Key {
    /// What messages call it (the spec as given).
    pub name: String,
    /// The drawing (styles, view box).
    pub drawing: Drawing,
    /// One outline per contour of the drawing, in order.
    pub outlines: Vec<Outline>,
    /// Repairs made and doubts raised while reading, one line each (without `shapeblend: `).
    pub warnings: Vec<String>,
}

/// What becomes of a key's contour that crosses itself.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Crossings {
    /// Resolved in drawings (SVG, font glyphs), which a renderer fills by their fill rule,
    /// so that the keys blend as they are seen (Inter's `e`, `G`, `P` and `R` are one
    /// self-crossing contour each, which blended as it is balloons); JSON rings, which are
    /// taken exactly as given, kept (the default).
    #[default]
    Auto,
    /// Resolved in every key (`--resolve-crossings`).
    Resolve,
    /// Kept in every key, blended as drawn (`--keep-crossings`).
    Keep,
}

impl Crossings {
    /// Whether the key `spec` has its crossing contours resolved.
    fn resolves(self, spec: &str) -> bool {
        let (file, _) = shapeblend_io::split_selector(spec);
        let json = std::path::Path::new(file)
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("json"));
        match self {
            Crossings::Auto => !json,
            Crossings::Resolve => true,
            Crossings::Keep => false,
        }
    }
}

/// Read and validate a key (`file.json`, `file.svg[#id]`, `font.ttf#glyph[@axis=value]`);
/// shapes with a contour that crosses itself are first replaced by the simple contours their
/// fill rule fills ([`resolve_crossings`]) as `crossings` says.
pub fn read_key(spec: &str, read: &ReadOptions, crossings: Crossings) -> Result<Key, Failure> {
    let (file, _) = shapeblend_io::split_selector(spec);
    match std::fs::metadata(file) {
        Err(e) => {
            let why = match e.kind() {
                std::io::ErrorKind::NotFound => "no such file".to_string(),
                std::io::ErrorKind::PermissionDenied => "permission denied".to_string(),
                _ => e.to_string(),
            };
            return Err(Failure::input(format!("{spec}: {why}")));
        }
        Ok(m) if m.is_dir() => {
            return Err(Failure::input(format!("{spec}: is a folder, not a file")))
        }
        Ok(m) if m.len() > MAX_FILE_BYTES => {
            return Err(Failure::input(format!(
                "{spec}: the file is larger than {} MiB",
                MAX_FILE_BYTES >> 20
            )))
        }
        Ok(m) if m.len() == 0 => return Err(Failure::input(format!("{spec}: the file is empty"))),
        Ok(_) => {}
    }
    let drawing =
        shapeblend_io::read_input(spec, read).map_err(|e| Failure::input(e.to_string()))?;
    if !crossings.resolves(spec) {
        return key_from_drawing(spec, drawing);
    }
    let (drawing, note) = resolve_crossings(spec, drawing);
    // What is left crossing after a split is the split itself: not to be split again.
    let hint = match note {
        Some(_) => crate::crossing::SPLIT_TOUCHES,
        None => crate::crossing::SPLIT_HINT,
    };
    let mut key = checked_key(spec, drawing, hint)?;
    key.warnings.extend(note);
    Ok(key)
}

/// Every shape of `drawing` with a closed contour that crosses itself
/// (the check of [`crate::crossing`]) is replaced by the simple contours its fill rule fills
/// ([`shapeblend_io::resolve_shapes`]); the note says which contours and what they
/// became. Shapes without a crossing are left exactly as read.
pub fn resolve_crossings(spec: &str, drawing: Drawing) -> (Drawing, Option<String>) {
    let mut crossing: Vec<usize> = Vec::new();
    for (k, c) in drawing.contours.iter().enumerate() {
        let (points, _) = drop_repeats(&c.points, c.closed);
        // Only rings the core accepts are checked (the others are refused, with their
        // reason, when the key is made): the crossing check needs edges of finite length.
        if c.closed && Ring::new(points.clone()).is_ok() && crate::crossing::crosses(&points) {
            crossing.push(k);
        }
    }
    let mut shapes: Vec<usize> = crossing
        .iter()
        .map(|&k| drawing.styling.shape_of[k])
        .collect();
    shapes.dedup();
    if shapes.is_empty() {
        return (drawing, None);
    }
    let (resolved, report) = shapeblend_io::resolve_shapes(&drawing, &shapes);
    if report.is_empty() {
        return (drawing, None);
    }
    let list = |v: &[usize]| {
        v.iter()
            .map(usize::to_string)
            .collect::<Vec<_>>()
            .join(", ")
    };
    let (before, after) = report
        .iter()
        .fold((0, 0), |(b, a), &(_, was, is)| (b + was, a + is));
    let note = format!(
        "note: {spec}: contour{} {} crossed {}; resolved by the fill rule, as a renderer fills it: {before} contour(s) of {} shape(s) became {after} simple contour(s) (--keep-crossings blends them as drawn)",
        if crossing.len() == 1 { "" } else { "s" },
        list(&crossing),
        if crossing.len() == 1 { "itself" } else { "themselves" },
        report.len()
    );
    (resolved, Some(note))
}

/// Check a drawing read elsewhere (e.g. embedded bytes) and turn it into a key.
pub fn key_from_drawing(spec: &str, drawing: Drawing) -> Result<Key, Failure> {
    checked_key(spec, drawing, crate::crossing::SPLIT_HINT)
}

/// [`key_from_drawing`], a crossing contour's warning ending in `hint`
/// ([`crate::crossing::warning`]).
fn checked_key(spec: &str, drawing: Drawing, hint: &str) -> Result<Key, Failure> {
    let total: usize = drawing.contours.iter().map(|c| c.points.len()).sum();
    if total > MAX_VERTICES {
        return Err(Failure::input(format!(
            "{spec}: {total} vertices is more than the limit of {MAX_VERTICES}; simplify the input or raise --tolerance"
        )));
    }
    let mut outlines = Vec::with_capacity(drawing.contours.len());
    let mut warnings = Vec::new();
    if let Some(w) = no_area_warning(spec, &drawing.dropped) {
        warnings.push(w);
    }
    for (k, c) in drawing.contours.iter().enumerate() {
        let (points, dropped) = drop_repeats(&c.points, c.closed);
        let needed = if c.closed { 3 } else { 2 };
        if dropped > 0 && points.len() < needed {
            let kind = if c.closed {
                "a ring"
            } else {
                "an open polyline"
            };
            return Err(Failure::input(if points.len() <= 1 && c.points.len() > 1 {
                format!(
                    "{spec}: contour {k}: all {} vertices are the same point; {kind} needs at least {needed} distinct vertices",
                    c.points.len()
                )
            } else {
                format!(
                    "{spec}: contour {k} has {} distinct vertices ({dropped} repeated); {kind} needs at least {needed}",
                    points.len()
                )
            }));
        }
        if dropped > 0 {
            warnings.push(format!(
                "{spec}: contour {k}: dropped {dropped} repeated vertex(es)"
            ));
        }
        let outline = if c.closed {
            let ring = Ring::with_contour(points, k).map_err(|e| from_lib(spec, e))?;
            warnings.extend(crate::crossing::warning(spec, k, ring.points(), hint));
            Outline::Closed(ring)
        } else {
            Outline::Open(Polyline::with_contour(points, k).map_err(|e| from_lib(spec, e))?)
        };
        outlines.push(outline);
    }
    Ok(Key {
        name: spec.to_string(),
        drawing,
        outlines,
        warnings,
    })
}

/// Most left-out contours a warning names one by one.
const NAMED_NO_AREA: usize = 4;

/// One warning for every filled contour the reader left out because it has no area (SVG and
/// font input; see [`shapeblend_io::NoArea`]), `None` when there are none.
fn no_area_warning(spec: &str, dropped: &[shapeblend_io::NoArea]) -> Option<String> {
    let n = dropped.len();
    let mut named: Vec<String> = dropped
        .iter()
        .take(NAMED_NO_AREA)
        .map(|d| d.to_string())
        .collect();
    if n > NAMED_NO_AREA {
        named.push(format!("and {} more", n - NAMED_NO_AREA));
    }
    (n > 0).then(|| {
        format!(
            "{spec}: left out {n} filled {} with no area, which draw nothing: {}",
            if n == 1 { "subpath" } else { "subpaths" },
            named.join(", ")
        )
    })
}

/// Drop vertices equal to their predecessor (and, for closed contours, a last vertex equal to
/// the first). Returns the points and how many were dropped.
pub fn drop_repeats(points: &[Point], closed: bool) -> (Vec<Point>, usize) {
    let mut out: Vec<Point> = Vec::with_capacity(points.len());
    for &p in points {
        if out.last() != Some(&p) {
            out.push(p);
        }
    }
    while closed && out.len() > 1 && out.first() == out.last() {
        out.pop();
    }
    let dropped = points.len() - out.len();
    (out, dropped)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn repeats_are_dropped_and_counted() {
        let p = |x: f64| Point::new(x, 0.0);
        let (pts, n) = drop_repeats(&[p(0.), p(1.), p(1.), p(2.), p(0.)], true);
        assert_eq!((pts.len(), n), (3, 2));
        let (pts, n) = drop_repeats(&[p(0.), p(1.), p(0.)], false);
        assert_eq!((pts.len(), n), (3, 0));
    }
}
