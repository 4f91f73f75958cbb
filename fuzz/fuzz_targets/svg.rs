//! Fuzz the SVG reader on arbitrary bytes (plain and gzip-compressed SVG, any XML): a drawing or
//! an error, never a panic; a drawing's contours hold only finite points and have enough of
//! them (3 for a ring, 2 for a polyline).
#![no_main]

use libfuzzer_sys::fuzz_target;
use shapeblend_io::{read_svg, ReadOptions};

fuzz_target!(|data: &[u8]| {
    if let Ok(d) = read_svg(data, "fuzz.svg", None, &ReadOptions::default()) {
        for c in &d.contours {
            assert!(
                c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()),
                "{c:?}"
            );
            assert!(c.points.len() >= if c.closed { 3 } else { 2 }, "{c:?}");
        }
    }
});
