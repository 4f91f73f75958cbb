//! Bad inputs (issue 2, items 2–5): each refusal is a typed error whose one-line message names
//! the contour and, where there is one, the vertex.

mod common;

use common::pts;
use kurbo::Point;
use shapeblend::{
    Anchor, AngleLine, Blend, BlendOptions, ContourPair, Error, Key, Method, Outline, Ring,
    ShapeBlend,
};

fn ring(v: &[(f64, f64)]) -> Ring {
    Ring::new(pts(v)).unwrap()
}

fn opts(anchor: Anchor, angle_line: AngleLine) -> BlendOptions {
    BlendOptions {
        anchor,
        angle_line,
        ..BlendOptions::default()
    }
}

#[test]
fn too_few_vertices() {
    for (v, count) in [
        (vec![], 0),
        (vec![(0., 0.)], 1),
        (vec![(0., 0.), (1., 0.)], 2),
    ] {
        let e = Ring::with_contour(pts(&v), 4).unwrap_err();
        assert_eq!(e, Error::TooFewVertices { contour: 4, count });
        assert_eq!(
            e.to_string(),
            format!("contour 4 has {count} vertices; a ring needs at least 3")
        );
    }
}

#[test]
fn non_finite_coordinates() {
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        for (vertex, x_or_y) in [(0, true), (2, false), (3, true)] {
            let mut p = pts(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
            if x_or_y {
                p[vertex].x = bad;
            } else {
                p[vertex].y = bad;
            }
            let e = Ring::with_contour(p, 1).unwrap_err();
            assert_eq!(e, Error::NonFinite { contour: 1, vertex });
            assert_eq!(
                e.to_string(),
                format!("contour 1, vertex {vertex}: coordinate is not a finite number")
            );
        }
    }
}

#[test]
fn zero_length_edges() {
    // A repeated vertex in the middle.
    let e = Ring::with_contour(pts(&[(0., 0.), (1., 0.), (1., 0.), (0., 1.)]), 2).unwrap_err();
    assert_eq!(
        e,
        Error::ZeroLengthEdge {
            contour: 2,
            vertex: 1,
            next: 2
        }
    );
    assert_eq!(
        e.to_string(),
        "contour 2: edge from vertex 1 to vertex 2 has zero length"
    );
    // The first vertex repeated at the end (a common way to write closed rings).
    let e = Ring::new(pts(&[(0., 0.), (1., 0.), (0., 1.), (0., 0.)])).unwrap_err();
    assert_eq!(
        e,
        Error::ZeroLengthEdge {
            contour: 0,
            vertex: 3,
            next: 0
        }
    );
    assert!(e.to_string().contains("vertex 3 to vertex 0"), "{e}");
    // All vertices the same point.
    let e = Ring::new(pts(&[(2., 2.), (2., 2.), (2., 2.)])).unwrap_err();
    assert!(matches!(e, Error::ZeroLengthEdge { vertex: 0, .. }));
}

#[test]
fn collinear_rings() {
    for v in [
        vec![(0., 0.), (1., 1.), (3., 3.)],
        vec![(0., 0.), (2., 0.), (1., 0.), (5., 0.)],
        // Off the line by 1e-14 of the diameter: below COLLINEAR_TOL.
        vec![(0., 0.), (1., 1e-14), (2., 0.)],
    ] {
        let e = Ring::with_contour(pts(&v), 5).unwrap_err();
        assert_eq!(e, Error::Collinear { contour: 5 });
        assert_eq!(
            e.to_string(),
            "contour 5: all vertices are collinear; a ring must enclose an area"
        );
    }
    // Thin but not collinear: accepted.
    assert!(Ring::new(pts(&[(0., 0.), (1., 1e-9), (2., 0.)])).is_ok());
}

#[test]
fn overflow() {
    // An edge vector overflows: edge 1 (from vertex 1) has x = −1.5e308 − 1e308.
    let e = Ring::with_contour(pts(&[(1e308, 0.), (1e308, 1.), (-1.5e308, 0.)]), 1).unwrap_err();
    assert_eq!(
        e,
        Error::Overflow {
            contour: 1,
            vertex: 1
        }
    );
    assert!(e
        .to_string()
        .starts_with("contour 1, vertex 1: coordinates are too large"));
    // Edges fine, but the area overflows.
    let e = Ring::new(pts(&[(0., 0.), (1e200, 0.), (0., 1e200)])).unwrap_err();
    assert!(matches!(e, Error::Overflow { contour: 0, .. }), "{e:?}");
    // Large but representable: accepted and blendable (see invariants::blends_are_scale_invariant).
    let a = Ring::new(pts(&[(0., 0.), (1e150, 0.), (0., 1e150)])).unwrap();
    let f = Blend::new(&a, &a, &BlendOptions::default())
        .unwrap()
        .at(0.5)
        .unwrap();
    assert!(f.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
}

#[test]
fn mismatched_counts() {
    let a = ring(&[(0., 0.), (1., 0.), (0., 1.)]);
    let b = ring(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
    let e = Blend::for_contour(&a, &b, &BlendOptions::default(), 2).unwrap_err();
    assert_eq!(
        e,
        Error::VertexCountMismatch {
            contour: 2,
            a: 3,
            b: 4
        }
    );
    assert!(e
        .to_string()
        .starts_with("contour 2: the keys have 3 and 4 vertices"));
    // Linear blends need it too.
    let lin = BlendOptions {
        method: Method::Linear,
        ..BlendOptions::default()
    };
    assert!(matches!(
        Blend::new(&a, &b, &lin),
        Err(Error::VertexCountMismatch { .. })
    ));
    // Shapes: the contour index of a mismatch inside.
    let pair = |x: &Ring, y: &Ring| {
        ContourPair::Matched(Outline::Closed(x.clone()), Outline::Closed(y.clone()))
    };
    let e =
        ShapeBlend::new(&[pair(&a, &a), pair(&a, &b)], |_| BlendOptions::default()).unwrap_err();
    assert!(
        matches!(e, Error::VertexCountMismatch { contour: 1, .. }),
        "{e:?}"
    );
}

#[test]
fn opposite_orientation() {
    let a = ring(&[(0., 0.), (2., 0.), (2., 1.), (0., 1.)]);
    let b = a.reversed();
    let e = Blend::for_contour(&a, &b, &BlendOptions::default(), 3).unwrap_err();
    assert!(
        matches!(e, Error::OppositeOrientation { contour: 3, .. }),
        "{e:?}"
    );
    let msg = e.to_string();
    assert!(
        msg.starts_with("contour 3: the keys have opposite orientation"),
        "{msg}"
    );
    assert!(msg.contains("reverse one of them"), "{msg}");
    // Both clockwise is fine.
    assert!(Blend::new(&b, &b.rotated_start(1), &BlendOptions::default()).is_ok());
}

#[test]
fn indices_out_of_range() {
    let a = ring(&[(0., 0.), (2., 0.), (2., 1.), (1., 2.), (0., 1.)]);
    let cases = [
        (
            opts(Anchor::Vertex(5), AngleLine::MeanRotation),
            "anchor vertex",
            5,
        ),
        (
            opts(Anchor::Centroid, AngleLine::Edge(7)),
            "angle-line edge",
            7,
        ),
        (
            opts(Anchor::Centroid, AngleLine::Vertices(0, 5)),
            "angle-line vertex",
            5,
        ),
        (
            opts(Anchor::Centroid, AngleLine::Vertices(9, 1)),
            "angle-line vertex",
            9,
        ),
    ];
    for (o, what, index) in cases {
        let e = Blend::for_contour(&a, &a, &o, 1).unwrap_err();
        assert_eq!(
            e,
            Error::IndexOutOfRange {
                contour: 1,
                what,
                index,
                len: 5
            }
        );
        assert_eq!(
            e.to_string(),
            format!("contour 1: {what} {index} does not exist (the ring has 5 vertices)")
        );
    }
    // The same vertex twice is not a line.
    let e = Blend::new(&a, &a, &opts(Anchor::Centroid, AngleLine::Vertices(2, 2))).unwrap_err();
    assert!(matches!(e, Error::InvalidOption(_)));
    assert!(e.to_string().contains("two different vertices"), "{e}");
}

#[test]
fn principal_axis_undefined() {
    let axis = opts(Anchor::Centroid, AngleLine::PrincipalAxis);
    let square = ring(&[(0., 0.), (1., 0.), (1., 1.), (0., 1.)]);
    let bar = ring(&[(0., 0.), (3., 0.), (3., 1.), (0., 1.)]);
    let e = Blend::for_contour(&square, &bar, &axis, 2).unwrap_err();
    assert_eq!(
        e,
        Error::UndefinedAxis {
            contour: 2,
            key: Key::First
        }
    );
    assert!(e
        .to_string()
        .starts_with("contour 2: the principal axis of the first key is not well defined"));
    let e = Blend::new(&bar, &square, &axis).unwrap_err();
    assert_eq!(
        e,
        Error::UndefinedAxis {
            contour: 0,
            key: Key::Second
        }
    );
    assert!(e.to_string().contains("the second key"), "{e}");
    // An equilateral triangle and a regular hexagon are isotropic too.
    let h = 3f64.sqrt() / 2.0;
    for round in [
        vec![(0., 0.), (1., 0.), (0.5, h)],
        vec![
            (1., 0.),
            (0.5, h),
            (-0.5, h),
            (-1., 0.),
            (-0.5, -h),
            (0.5, -h),
        ],
    ] {
        let r = ring(&round);
        assert!(matches!(
            Blend::new(&r, &r.rotated_start(1), &axis),
            Err(Error::UndefinedAxis {
                key: Key::First,
                ..
            })
        ));
    }
    // A wide bar into a tall one (same vertex layout): the in-between at t = 1/2 is a square.
    let tall = ring(&[(0., 0.), (1., 0.), (1., 3.), (0., 3.)]);
    let blend = Blend::new(&bar, &tall, &axis).unwrap();
    let e = blend.at(0.5).unwrap_err();
    assert!(
        matches!(e, Error::UndefinedAxisAt { contour: 0, .. }),
        "{e:?}"
    );
    assert!(e.to_string().contains("t = 0.5"), "{e}");
    // The index-free alternative works for round shapes.
    assert!(Blend::new(&square, &bar, &BlendOptions::default()).is_ok());
}

#[test]
fn non_finite_t_and_bad_options() {
    let a = ring(&[(0., 0.), (1., 0.), (0., 1.)]);
    let blend = Blend::new(&a, &a, &BlendOptions::default()).unwrap();
    for t in [f64::NAN, f64::INFINITY] {
        assert!(matches!(blend.at(t), Err(Error::NonFiniteT(_))));
    }
    let bad = BlendOptions {
        axis_tolerance: f64::NAN,
        ..BlendOptions::default()
    };
    assert!(matches!(
        Blend::new(&a, &a, &bad),
        Err(Error::InvalidOption(_))
    ));
}

#[test]
fn messages_are_one_line() {
    let e = Ring::new(vec![Point::ZERO]).unwrap_err();
    assert!(!e.to_string().contains('\n'));
}
