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

/// Open polylines with subnormal coordinates (edges about 1e-317 long), anchored at vertex 2
/// and oriented by vertices 2 → 0, blended at a subnormal t: the in-between came out all NaN
/// without an error. The edge lengths underflowed to 0 (kurbo's `hypot` squares); such edges
/// are now refused as zero-length when the polyline (or ring) is made.
#[test]
fn fuzzing_test_case_03() {
    use shapeblend::{ContourPair, Outline, Polyline, ShapeBlend};
    let p = Point::new;
    let a = Polyline::new(vec![
        p(2.0722615e-317, 2.0722615e-317),
        p(0.0, 2.0722615e-317),
        p(0.0, 0.0),
    ]);
    let b = Polyline::new(vec![
        p(2.074285e-317, 0.0),
        p(3.4766779039175e-310, -6.827617695772961e-229),
        p(-6.828527034422786e-229, -6.828527034422786e-229),
    ]);
    assert!(
        matches!(
            a,
            Err(shapeblend::Error::ZeroLengthEdge {
                contour: 0,
                vertex: 0,
                next: 1
            })
        ),
        "{a:?}"
    );
    let (Ok(a), Ok(b)) = (a, b) else {
        return;
    };
    let options = BlendOptions {
        anchor: Anchor::Vertex(2),
        angle_line: AngleLine::Vertices(2, 0),
        ..BlendOptions::default()
    };
    let pairs = [ContourPair::Matched(Outline::Open(a), Outline::Open(b))];
    if let Ok(blend) = ShapeBlend::from_pairs(&pairs, &options) {
        for t in [2.121995791e-314, 0.0, 0.5, 1.0] {
            if let Ok(f) = blend.at(t) {
                assert!(
                    f.contours[0]
                        .points
                        .iter()
                        .all(|q| q.x.is_finite() && q.y.is_finite()),
                    "t = {t}: {f:?}"
                );
            }
        }
    }
}
