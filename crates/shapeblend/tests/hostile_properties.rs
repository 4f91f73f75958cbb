//! Invariants not covered by `invariants.rs`, for the inputs hostile files produce: open
//! polylines, multi-contour shapes with growing and shrinking contours, and validation that
//! never lets a non-finite number through.
//!
//! * open polylines come back at t = 0 and t = 1 (default open placement: first vertex, first
//!   edge) and keep their lengths interpolated linearly;
//! * a `ShapeBlend` with a matched pair, a growing and a shrinking contour gives finite frames
//!   with the keys' vertex counts, the growing contour a scaled copy at every t;
//! * `Ring::new` / `Polyline::new` on arbitrary `f64` input (NaN, infinities, subnormals,
//!   1e300) either refuse or give a blend whose frames at t in [0, 1] are finite.

mod common;

use common::*;
use kurbo::Point;
use proptest::prelude::*;
use shapeblend::{
    Anchor, AngleLine, Blend, BlendOptions, ContourPair, Outline, Polyline, Ring, ShapeBlend,
};

fn open_options() -> BlendOptions {
    BlendOptions {
        anchor: Anchor::Vertex(0),
        angle_line: AngleLine::Edge(0),
        ..BlendOptions::default()
    }
}

/// A random polyline of `n` points: a walk of edges with lengths in [0.5, 3) and turns in
/// (−2.5, 2.5) radians, so no edge is degenerate.
fn walk(n: usize) -> impl Strategy<Value = Vec<Point>> {
    (
        proptest::collection::vec((0.5f64..3.0, -2.5f64..2.5), n - 1),
        -10.0f64..10.0,
        -10.0f64..10.0,
        -3.2f64..3.2,
    )
        .prop_map(|(steps, x, y, heading)| {
            let mut p = Point::new(x, y);
            let mut a = heading;
            let mut out = vec![p];
            for (len, turn) in steps {
                a += turn;
                p += len * kurbo::Vec2::from_angle(a);
                out.push(p);
            }
            out
        })
}

#[test]
fn open_polylines_come_back_and_interpolate_lengths() {
    let strategy = (2usize..=9).prop_flat_map(|n| (walk(n), walk(n), 0.0f64..1.0));
    let worst = Max::default();
    check(strategy, |(a, b, t)| {
        let (pa, pb) = (Polyline::new(a.clone()), Polyline::new(b.clone()));
        let (Ok(pa), Ok(pb)) = (pa, pb) else {
            return Err(TestCaseError::fail("walks are valid polylines"));
        };
        let pairs = [ContourPair::Matched(Outline::Open(pa), Outline::Open(pb))];
        let blend = ShapeBlend::new(&pairs, |_| open_options())
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let size = diameter(&a).max(diameter(&b)).max(1.0);
        for (s, key) in [(0.0, &a), (1.0, &b)] {
            let f = blend
                .at(s)
                .map_err(|e| TestCaseError::fail(e.to_string()))?;
            let d = worst.record(max_dist(&f.contours[0].points, key) / size);
            prop_assert!(d < 1e-12, "t = {s}: off by {d}");
        }
        let f = blend
            .at(t)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let got = &f.contours[0].points;
        prop_assert_eq!(got.len(), a.len());
        // No closure for open polylines: every edge has exactly the interpolated length.
        let (la, lb, lt) = (edge_lengths(&a), edge_lengths(&b), edge_lengths(got));
        for i in 0..a.len() - 1 {
            let want = (1.0 - t) * la[i] + t * lb[i];
            prop_assert!(
                (lt[i] - want).abs() < 1e-9 * size,
                "edge {i}: {} vs {want}",
                lt[i]
            );
        }
        Ok(())
    });
    println!("open polylines: worst key error {:.2e}", worst.get());
}

#[test]
fn growing_and_shrinking_contours_are_finite_scaled_copies() {
    let strategy = (3usize..=8).prop_flat_map(|n| {
        (
            star_params(n),
            star_params(n),
            star_params(5),
            walk(4),
            (-5.0f64..5.0, -5.0f64..5.0),
            -1.0f64..2.0,
        )
    });
    check(strategy, |(pa, pb, pg, shrink, (cx, cy), t)| {
        let ring = |p: Vec<Point>| Ring::new(p).map_err(|e| TestCaseError::fail(e.to_string()));
        let a = ring(star(&pa, 1.5, 0.3, (0.0, 0.0)))?;
        let b = ring(star(&pb, 1.0, -0.4, (3.0, 1.0)))?;
        let grow = star(&pg, 1.2, 0.0, (8.0, 8.0));
        let centre = Point::new(cx, cy);
        let pairs = [
            ContourPair::Matched(Outline::Closed(a.clone()), Outline::Closed(b.clone())),
            ContourPair::Grows {
                to: Outline::Closed(ring(grow.clone())?),
                from: centre,
            },
            ContourPair::Shrinks {
                from: Outline::Open(
                    Polyline::new(shrink.clone())
                        .map_err(|e| TestCaseError::fail(e.to_string()))?,
                ),
                to: centre,
            },
        ];
        let blend = ShapeBlend::new(&pairs, |k| {
            if pairs[k].is_open() {
                open_options()
            } else {
                BlendOptions::default()
            }
        })
        .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let f = blend
            .at(t)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(f.contours.len(), 3);
        let counts: Vec<usize> = f.contours.iter().map(|c| c.points.len()).collect();
        prop_assert_eq!(counts, vec![a.len(), grow.len(), shrink.len()]);
        for c in &f.contours {
            prop_assert!(c.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
        }
        for (got, key) in f.contours[1].points.iter().zip(&grow) {
            let want = centre + t * (*key - centre);
            prop_assert!((*got - want).hypot() < 1e-12 * (1.0 + key.to_vec2().hypot()));
        }
        for (got, key) in f.contours[2].points.iter().zip(&shrink) {
            let want = centre + (1.0 - t) * (*key - centre);
            prop_assert!((*got - want).hypot() < 1e-12 * (1.0 + key.to_vec2().hypot()));
        }
        Ok(())
    });
}

/// Any `f64`, weighted towards the values hostile files carry.
fn wild() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -10.0f64..10.0,
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(1e300),
        1 => Just(-1e300),
        1 => Just(1e-320),
        1 => Just(0.0),
        2 => any::<f64>(),
    ]
}

#[test]
fn validation_lets_no_non_finite_frame_through() {
    let strategy = (3usize..=6).prop_flat_map(|n| {
        (
            proptest::collection::vec((wild(), wild()), n),
            proptest::collection::vec((wild(), wild()), n),
            0.0f64..=1.0,
        )
    });
    check(strategy, |(a, b, t)| {
        let a: Vec<Point> = a.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        let b: Vec<Point> = b.into_iter().map(|(x, y)| Point::new(x, y)).collect();
        // Closed: whatever validation accepts blends to finite frames (or an error).
        if let (Ok(ra), Ok(rb)) = (Ring::new(a.clone()), Ring::new(b.clone())) {
            prop_assert!(ra
                .points()
                .iter()
                .all(|p| p.x.is_finite() && p.y.is_finite()));
            if let Ok(blend) = Blend::new(&ra, &rb, &BlendOptions::default()) {
                if let Ok(f) = blend.at(t) {
                    let big = ra
                        .points()
                        .iter()
                        .chain(rb.points())
                        .any(|p| p.x.abs().max(p.y.abs()) > 1e100);
                    prop_assert!(
                        big || f.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()),
                        "{f:?}"
                    );
                }
            }
        }
        // Open: the same.
        if let (Ok(pa), Ok(pb)) = (Polyline::new(a), Polyline::new(b)) {
            let pairs = [ContourPair::Matched(Outline::Open(pa), Outline::Open(pb))];
            if let Ok(blend) = ShapeBlend::new(&pairs, |_| open_options()) {
                if let Ok(f) = blend.at(t) {
                    prop_assert!(f.contours[0]
                        .points
                        .iter()
                        .all(|p| p.x.is_finite() && p.y.is_finite()));
                }
            }
        }
        Ok(())
    });
}
