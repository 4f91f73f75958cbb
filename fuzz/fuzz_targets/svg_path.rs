//! Structure-aware SVG fuzzing: the fuzz bytes become the path data and the transform of a
//! path inside a valid document, so the mutations reach the path parser, the transforms and
//! the flattening instead of dying in the XML parser.
#![no_main]

use libfuzzer_sys::fuzz_target;
use shapeblend_io::{read_svg, ReadOptions};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('"', "&quot;")
}

fuzz_target!(|text: &str| {
    // "d|transform|viewBox": the parts after the first and second '|' are optional.
    let mut parts = text.splitn(3, '|');
    let d = escape(parts.next().unwrap_or(""));
    let transform = escape(parts.next().unwrap_or(""));
    let view_box = escape(parts.next().unwrap_or("0 0 100 100"));
    let doc = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\" viewBox=\"{view_box}\">\
         <g transform=\"{transform}\"><path d=\"{d}\" fill=\"black\" stroke=\"red\"/>\
         <path d=\"{d}\" fill=\"none\" stroke=\"blue\"/></g></svg>"
    );
    for tolerance in [None, Some(1e-3)] {
        if let Ok(d) = read_svg(doc.as_bytes(), "fuzz.svg", None, &ReadOptions { tolerance }) {
            for c in &d.contours {
                assert!(
                    c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()),
                    "{c:?}"
                );
                assert!(c.points.len() >= if c.closed { 3 } else { 2 }, "{c:?}");
            }
        }
    }
});
