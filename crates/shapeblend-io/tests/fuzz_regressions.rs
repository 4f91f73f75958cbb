//! Inputs found by fuzzing (`fuzz/`, targets `svg`, `svg_path`, `json`, `font`), kept as
//! regression tests. The numbers run across the project, in the order found (case 01 is the
//! core's, in `crates/shapeblend/tests/fuzz_regressions.rs`).

use shapeblend_io::read_svg;
use shapeblend_io::ReadOptions;
use shapeblend_io::{read_glyph, GlyphSelector};

/// Inter with the fuzz target's byte patches applied (see `fuzz/fuzz_targets/font.rs`): each
/// 4-byte patch is a 24-bit offset scaled over the file and the byte to write there.
fn patched_inter(patches: &[u8]) -> Vec<u8> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/Inter.var.ttf");
    let mut f = std::fs::read(path).expect("Inter");
    for p in patches.chunks_exact(4) {
        let at = (u32::from_le_bytes([p[0], p[1], p[2], 0]) as usize * f.len()) >> 24;
        f[at] = p[3];
    }
    f
}

/// A mutated icon with a coordinate of 1.1e22 in a 24-unit view box: flattening the curve at
/// the default tolerance (0.034) asked kurbo for 4.7 GB of quadratics (and would have made
/// billions of points). The reader estimates the points first and refuses with a clear error.
#[test]
fn fuzzing_test_case_02() {
    let svg = br#"<svg xmlns="http://www.w3.org/2000/svg" id="mdi-run" viewBox="0 0 24 24"><path d="M13.5,5.5C14.59,5.5 15.5,4..09,11000000000000000000000/0000000000000000000000000000.79,13 19,13V11C17.09,11 15.5,10 14.69,8.5,16L2.8.,18L9.89,19.38Z" /></svg>"#;
    let e = read_svg(svg, "run.svg", None, &ReadOptions::default())
        .expect_err("the path is far too large for its view box");
    let msg = e.to_string();
    assert!(
        msg.starts_with("run.svg: path #0") && msg.contains("would flatten to more than"),
        "{msg}"
    );
}

/// A mutated icon whose viewBox starts at x = 3.3e43: after the viewBox mapping the curves'
/// coordinates are so large that f64 keeps none of their detail, and kurbo's adaptive
/// flattening computed an unbounded subdivision count from the rounding noise (a 2 GB
/// allocation, then a practically endless loop). The reader now flattens at uniform steps
/// whose number is bounded before any point is made; the file reads (or fails) quickly, and
/// whatever it reads is finite.
#[test]
fn fuzzing_test_case_04() {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" id="mdi-walk" viewBox="33333333333333333333333333333333333333333333  0 24 24"><path d="M14.12,10H19V8.2H15.38L13.38,4.87C13.08,4.37 12.54,4.03 11.92,4.03C11.74,4.03 11.58,4.06 11.42,4.11L6,5.8V11H7.8V7.33l9.91,6.67L6,22H7.8L10.67,13.89L13,17V22H1.87C13.08,4.37 12.54,4.03 11.92,4.03C11.74,4.03 11.58,4.06 11.42,4.11L6,5.8V11H7.8V7.33l9.91,6.67L6,22H7.8L10.67,13.89L13,17V22H14.8V15.59L12.31,11.054.8V15.59L12.31,11.05L13.04,8.18M13.8 14,3.8Z" />[</svg>"#;
    let start = std::time::Instant::now();
    match read_svg(svg.as_bytes(), "walk.svg", None, &ReadOptions::default()) {
        Ok(d) => {
            for c in &d.contours {
                assert!(c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
                assert!(c.points.len() < 10_000, "{}", c.points.len());
            }
        }
        Err(e) => assert!(e.to_string().starts_with("walk.svg: "), "{e}"),
    }
    assert!(start.elapsed().as_secs() < 10);
}

/// Inter with four bytes changed in its HVAR table: ttf-parser 0.25 computes a region index
/// `index * axis_count + i` in u16 and overflowed (a panic with overflow checks, garbage
/// without). The reader no longer asks for variation-adjusted metrics (HVAR/MVAR): it takes the
/// default instance's `hhea` ascender and `hmtx` advance.
#[test]
fn fuzzing_test_case_05() {
    let font = patched_inter(&[
        0, 0, 37, 0, 191, 88, 255, 115, 108, 110, 116, 144, 17, 1, 128, 0,
    ]);
    let sel = GlyphSelector {
        ch: 'Q',
        variations: Vec::new(),
    };
    match read_glyph(&font, "patched.ttf", &sel, &ReadOptions::default()) {
        Ok(d) => assert!(d
            .contours
            .iter()
            .all(|c| c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()))),
        Err(e) => assert!(e.to_string().starts_with("patched.ttf: "), "{e}"),
    }
}

/// A mutated icon with an arc to a point at 4.5e56: usvg (through svgtypes and kurbo) turns
/// arcs into cubics while parsing, as many as the radius asks for, and ran out of memory. The
/// reader counts the arcs' pieces first and refuses.
#[test]
fn fuzzing_test_case_06() {
    let svg = r#"<svg xmlns="http://www.w3.org/2000/svg" Bd="mdi-checkbox-jlank-circle-outline" viewBox="6(0 24 24"><path d="M12,20A8,8 0 0,1 4,12A8,4 0 0,1 12,455555555555555555555555555555555555555555555555555555555A8,8 0 0,1 20,12A8,8 0 0,1 (2,20M12,2A10,97 0 0,0 0,12A10,10 0 0,0 12,22A10,17 0 0,0 22,12,10 A100 0,0 12,2Z" /></svg>"#;
    let e = read_svg(svg.as_bytes(), "arc.svg", None, &ReadOptions::default())
        .expect_err("absurd arcs");
    let msg = e.to_string();
    assert!(
        msg.starts_with("arc.svg: ") && msg.contains("would become more than"),
        "{msg}"
    );
}

/// Like case 06, but the absurd arc hides behind another: an arc rotated by 6.7e20 degrees
/// ends (as svgtypes computes it) away from its stated end point, and the next arc, with a
/// radius of 1.2e81, starts from there and sweeps a half turn of a huge ellipse. The arc count
/// now follows svgtypes' current point.
#[test]
fn fuzzing_test_case_07() {
    let svg = r#"<svg xlkns="htt000/svg" id="md 24"><path d="M12,20A7,8 0 0,1 4,12A8,8 0666660000000000000000 0 0,1 20,12E80  8,0,1 12,20M12, 0 0,0 1,4A8,8 0 0,1 20,12E8,8 0 0,1 12,20?!M12,2Z" /></svg>"#;
    let e = read_svg(svg.as_bytes(), "arc.svg", None, &ReadOptions::default())
        .expect_err("absurd arcs");
    let msg = e.to_string();
    assert!(
        msg.starts_with("arc.svg: ") && msg.contains("would become more than"),
        "{msg}"
    );
}

/// Path data with one arc to x = 4.4e30 (target `svg_path`, which wraps the path data into a
/// document): about 85 000 cubics, which svgtypes hands out of the front of a buffer at a cost
/// quadratic in their number — over 10 s. One arc may now become at most 4096 pieces.
#[test]
fn fuzzing_test_case_08() {
    let d = "M040  2A430 20 45 1 0   4444444444444444444444444444444 5";
    let svg = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"100\" viewBox=\"0 0 100 100\"><path d=\"{d}\" fill=\"black\"/></svg>"
    );
    let start = std::time::Instant::now();
    let e = read_svg(svg.as_bytes(), "arc.svg", None, &ReadOptions::default())
        .expect_err("an absurd arc");
    assert!(
        e.to_string()
            .starts_with("arc.svg: an arc in the path data would become more than 4096"),
        "{e}"
    );
    assert!(start.elapsed().as_secs() < 5, "{:?}", start.elapsed());
}

/// Another mutated icon, with arcs to points near 1.5e17 (target `svg`): tens of thousands of
/// cubics for one arc, handed out by svgtypes in quadratic time (over 15 s). Fixed with case 08.
#[test]
fn fuzzing_test_case_09() {
    let svg = r#"<svg xlkns="htt000/svg" id="md 24"><path d="M12,20A7,8 0 0,1 4,12A8,8 066666000000


00000000000000000048914691236517205 0,1 148914691236517205 0,1 11,4A8,8 0 0,1 20,12M80  8,0,1 12,20M12, 0 0,0 1,4A8,8 0 0,1 20,12E8,8-0 0,1 12,20?!M12,2Z" /></svg>"#;
    let start = std::time::Instant::now();
    let e = read_svg(svg.as_bytes(), "arc.svg", None, &ReadOptions::default())
        .expect_err("an absurd arc");
    assert!(e.to_string().contains("would become more than"), "{e}");
    assert!(start.elapsed().as_secs() < 5, "{:?}", start.elapsed());
}
