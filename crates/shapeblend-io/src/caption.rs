//! Captions as outlines, for the raster writers (PNG, GIF, APNG): tiny-skia fills paths but
//! has no text, so a caption is drawn from glyph outlines kept in this crate.
//!
//! The outlines are printable ASCII of the Inter font's default instance (The Inter Project
//! Authors, SIL Open Font License 1.1, `caption_glyphs-LICENSE.txt` beside the data),
//! flattened at 1/200 em by this crate's own font reader (`examples/caption_glyphs.rs` writes
//! `caption_glyphs.txt`). A caption is the glyphs side by side at their advances, no kerning;
//! a character outside printable ASCII is drawn as `?`. SVG output writes a `<text>` element
//! instead, so there the viewer's sans-serif font draws it.

use std::sync::OnceLock;

use kurbo::Point;

use crate::model::Contour;

/// One glyph: its advance and its contours, in 1/1000 em, y down from the baseline.
struct Glyph {
    advance: f64,
    contours: Vec<Vec<Point>>,
}

/// The glyphs of printable ASCII, index `code − 0x20`, parsed once from the data (a constant:
/// the parse cannot differ between calls).
fn glyphs() -> &'static [Glyph] {
    static GLYPHS: OnceLock<Vec<Glyph>> = OnceLock::new();
    GLYPHS.get_or_init(|| parse(include_str!("caption_glyphs.txt")))
}

fn parse(data: &str) -> Vec<Glyph> {
    let mut out: Vec<Glyph> = Vec::with_capacity(95);
    for line in data
        .lines()
        .filter(|l| !l.starts_with('#') && !l.is_empty())
    {
        let mut fields = line.splitn(3, ' ');
        let _code = fields.next();
        let advance = fields.next().and_then(|a| a.parse().ok()).unwrap_or(500.0);
        let contours = fields
            .next()
            .unwrap_or("")
            .split('|')
            .map(|c| {
                c.split_whitespace()
                    .filter_map(|xy| {
                        let (x, y) = xy.split_once(',')?;
                        Some(Point::new(x.parse().ok()?, y.parse().ok()?))
                    })
                    .collect::<Vec<_>>()
            })
            .filter(|c| c.len() >= 3)
            .collect();
        out.push(Glyph { advance, contours });
    }
    out
}

fn glyph(ch: char) -> Option<&'static Glyph> {
    let g = glyphs();
    let index = |c: char| (c as usize).checked_sub(0x20).filter(|&i| i < g.len());
    index(ch).or_else(|| index('?')).map(|i| &g[i])
}

/// The width of `text` set at `size` (user units per em).
pub fn caption_width(text: &str, size: f64) -> f64 {
    text.chars()
        .filter_map(glyph)
        .map(|g| g.advance * size / 1000.0)
        .sum()
}

/// The outline of `text` set at `size` (user units per em) with its baseline starting at
/// `at`: closed contours, holes the other way round, to be filled by the nonzero rule.
///
/// ```
/// use kurbo::Point;
/// let o = shapeblend_io::caption_outline("o", Point::new(10.0, 20.0), 12.0);
/// assert_eq!(o.len(), 2); // the bowl and its counter
/// assert!(o.iter().flat_map(|c| &c.points).all(|p| p.y <= 20.5 && p.y > 20.0 - 12.0));
/// ```
pub fn caption_outline(text: &str, at: Point, size: f64) -> Vec<Contour> {
    let k = size / 1000.0;
    let mut x = at.x;
    let mut out = Vec::new();
    for g in text.chars().filter_map(glyph) {
        for c in &g.contours {
            out.push(Contour::closed(
                c.iter()
                    .map(|p| Point::new(x + p.x * k, at.y + p.y * k))
                    .collect(),
            ));
        }
        x += g.advance * k;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_printable_character_is_there() {
        assert_eq!(glyphs().len(), 95);
        // The space has no outline but an advance; letters have both.
        assert!(glyphs()[0].contours.is_empty() && glyphs()[0].advance > 0.0);
        for ch in ('a'..='z').chain('A'..='Z').chain('0'..='9') {
            let g = glyph(ch).expect("a glyph");
            assert!(!g.contours.is_empty() && g.advance > 0.0, "{ch}");
        }
    }

    #[test]
    fn captions_advance_and_fall_back() {
        let w = caption_width("linear", 10.0);
        assert!(w > 20.0 && w < 40.0, "{w}");
        assert_eq!(caption_width("é", 10.0), caption_width("?", 10.0));
        let o = caption_outline("ll", Point::ZERO, 10.0);
        assert_eq!(o.len(), 2);
        let right = |c: &Contour| c.points.iter().map(|p| p.x).fold(f64::MIN, f64::max);
        assert!(right(&o[1]) > right(&o[0]) + 1.0);
    }
}
