//! Writes `src/caption_glyphs.txt`, the outlines that raster captions are drawn with
//! ([`shapeblend_io::caption`]): printable ASCII from the Inter variable font's default
//! instance (SIL OFL 1.1, see `src/caption_glyphs-LICENSE.txt`), flattened by this crate's own
//! font reader at 1/200 em, in units of 1/1000 em, y down from the baseline.
//!
//! `cargo run -p shapeblend-io --example caption_glyphs -- path/to/Inter.var.ttf > crates/shapeblend-io/src/caption_glyphs.txt`

use shapeblend_io::ReadOptions;
use shapeblend_io::{read_glyph, GlyphSelector};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args()
        .nth(1)
        .ok_or("usage: caption_glyphs path/to/Inter.var.ttf")?;
    let data = std::fs::read(&path)?;
    let face = ttf_parser::Face::parse(&data, 0)?;
    let upem = f64::from(face.units_per_em());
    let ascender = f64::from(face.tables().hhea.ascender);
    let k = 1000.0 / upem;
    let opts = ReadOptions {
        tolerance: Some(upem / 200.0),
    };
    println!("# Printable ASCII of Inter (The Inter Project Authors, SIL OFL 1.1: caption_glyphs-LICENSE.txt),");
    println!("# default instance, flattened at 1/200 em by examples/caption_glyphs.rs. Units: 1/1000 em,");
    println!(
        "# y down from the baseline. Line: char code, advance, then contours separated by '|',"
    );
    println!("# each a list of x,y points.");
    for code in 0x20u32..0x7f {
        let ch = char::from_u32(code).ok_or("not a char")?;
        let gid = face.glyph_index(ch).ok_or("missing glyph")?;
        let advance = face.glyph_hor_advance(gid).map_or(upem, f64::from) * k;
        let contours = match read_glyph(
            &data,
            &path,
            &GlyphSelector {
                ch,
                variations: vec![],
            },
            &opts,
        ) {
            Ok(d) => d
                .contours
                .iter()
                .map(|c| {
                    c.points
                        .iter()
                        .map(|p| {
                            format!("{},{}", (p.x * k).round(), ((p.y - ascender) * k).round())
                        })
                        .collect::<Vec<_>>()
                        .join(" ")
                })
                .collect::<Vec<_>>()
                .join("|"),
            // The space has no outline.
            Err(_) => String::new(),
        };
        println!("{code} {} {contours}", advance.round());
    }
    Ok(())
}
