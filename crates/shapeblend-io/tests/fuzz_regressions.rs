//! Inputs found by fuzzing (`fuzz/`, targets `svg`, `svg_path`, `json`, `font`), kept as
//! regression tests. The numbers run across the project, in the order found (case 01 is the
//! core's, in `crates/shapeblend/tests/fuzz_regressions.rs`).

use shapeblend_io::svg_in::read_svg;
use shapeblend_io::ReadOptions;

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
