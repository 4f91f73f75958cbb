//! Fuzz the JSON key reader: arbitrary text must give a drawing or an error, never a panic or
//! a stack overflow, and a drawing holds only finite numbers.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|text: &str| {
    if let Ok(d) = shapeblend_io::read_json(text, "fuzz.json") {
        for c in &d.contours {
            assert!(c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
        }
    }
    // The frames reader shares the point parser; it must not panic either.
    let _ = shapeblend_io::frames_from_json(text, "fuzz.json");
});
