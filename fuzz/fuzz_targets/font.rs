//! Fuzz the font glyph reader two ways, chosen by the first byte:
//!
//! * even: the rest is the font file itself (arbitrary bytes);
//! * odd: the rest is a list of byte patches applied to Inter (the variable font of the
//!   formats crate's tests, compiled in), so mutations reach deep into a real `glyf`/`gvar`
//!   without libFuzzer having to carry 805 KB inputs around.
//!
//! The next bytes choose the glyph and a weight. A drawing or an error, never a panic; a
//! drawing holds finite points only.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shapeblend_io::{read_glyph, GlyphSelector};
use shapeblend_io::ReadOptions;

static INTER: &[u8] = include_bytes!("../../crates/shapeblend-io/tests/data/Inter.var.ttf");

const GLYPHS: &[char] = &[
    'A', 'a', 'g', 'o', 'B', '8', '@', '&', 'Q', 'ß', ' ', '\u{0}',
];

fuzz_target!(|data: &[u8]| {
    if data.len() < 4 {
        return;
    }
    let (head, rest) = data.split_at(4);
    let ch = GLYPHS[head[1] as usize % GLYPHS.len()];
    let mut variations = Vec::new();
    match head[2] % 4 {
        0 => {}
        1 => variations.push((
            "wght".to_string(),
            100.0 + 800.0 * f64::from(head[3]) / 255.0,
        )),
        2 => variations.push(("opsz".to_string(), 14.0 + 18.0 * f64::from(head[3]) / 255.0)),
        _ => variations.push(("wdth".to_string(), f64::from(head[3]))),
    }
    let sel = GlyphSelector { ch, variations };
    let owned;
    let font: &[u8] = if head[0] & 1 == 0 {
        rest
    } else {
        let mut f = INTER.to_vec();
        for p in rest.chunks_exact(4) {
            // A 24-bit offset scaled over the file, then the byte to write there.
            let at = (u32::from_le_bytes([p[0], p[1], p[2], 0]) as usize * f.len()) >> 24;
            f[at] = p[3];
        }
        owned = f;
        &owned
    };
    let tolerance = if head[0] & 2 == 0 { None } else { Some(0.5) };
    if let Ok(d) = read_glyph(font, "fuzz.ttf", &sel, &ReadOptions { tolerance }) {
        for c in &d.contours {
            assert!(
                c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()),
                "{c:?}"
            );
        }
    }
});
