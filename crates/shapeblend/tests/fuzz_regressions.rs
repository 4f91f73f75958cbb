//! Inputs found by fuzzing (`fuzz/`), kept as regression tests (numbered in order found).

use kurbo::Point;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Ring};

/// Principal-axis placement at an absurd extrapolation (t = −1.5e30) tripped an internal
/// assertion about the axis side; it must return a frame or an error, never panic.
#[test]
fn fuzzing_test_case_01() {
    let a = Ring::new(vec![
        Point::new(1.8014604878048136e-226, 8.442679926460106e-227),
        Point::new(1.0864618147537e-311, 2261634.5098039214),
        Point::new(2261635.999999998, 2.112894e-317),
    ]);
    let b = Ring::new(vec![
        Point::new(2261634.5107421875, 2269826.5098039214),
        Point::new(2261634.509796143, 2261634.5098039214),
        Point::new(4.24399133e-315, 0.0),
    ]);
    let (Ok(a), Ok(b)) = (a, b) else {
        panic!("the keys are valid rings");
    };
    let options = BlendOptions {
        anchor: Anchor::Centroid,
        angle_line: AngleLine::PrincipalAxis,
        turns: -2,
        ..BlendOptions::default()
    };
    if let Ok(blend) = Blend::new(&a, &b, &options) {
        let _ = blend.at(-1.5211807580521442e30);
        let mid = blend.at(0.5).expect("an ordinary in-between");
        assert!(mid
            .points
            .iter()
            .all(|p| p.x.is_finite() && p.y.is_finite()));
    }
}
