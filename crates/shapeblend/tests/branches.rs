//! Turning-angle branches (issue 2, item 4).
//!
//! A thin spike turns by almost +π at its tip. If, in the other key, the spike's two sides have
//! crossed just below the tip (a cusp that turned a little too far), the tip turns by a little
//! more than π, which the wrap into (−π, π] reads as almost −π: the wrapped turning numbers of
//! the keys differ (1 and 0). Interpolating the wrapped angles would open the spike through a
//! straight angle; moving that one angle by 2π keeps the tip turning by about π throughout.

mod common;

use std::f64::consts::PI;

use common::*;
use kurbo::Point;
use shapeblend::{Blend, BlendOptions, IntrinsicForm, Ring};

const TIP: usize = 4;

/// A 4 × 2 block with a spike of height 4 on top; the spike's return foot is at `(foot, 2)`.
/// With `foot` < 2.2 the spike is an ordinary thin spike (tip turning π − ε); with `foot` > 2.2
/// the return edge has crossed the outgoing one (tip turning π + ε, read as −π + ε).
fn spiked(foot: f64, tip_x: f64) -> Vec<Point> {
    pts(&[
        (0., 0.),
        (4., 0.),
        (4., 2.),
        (2.2, 2.),
        (tip_x, 6.),
        (foot, 2.),
        (0., 2.5),
    ])
}

fn tip_turn(p: &[Point]) -> f64 {
    turning_at(p, TIP)
}

#[test]
fn a_cusp_read_on_the_other_branch_is_moved_once() {
    let a = spiked(1.8, 2.0);
    let b = spiked(2.6, 2.1);
    let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b.clone()).unwrap());
    let (fa, fb) = (IntrinsicForm::new(&ra), IntrinsicForm::new(&rb));
    // The set-up: tip turns ≈ +π in A and ≈ −π in B; turning numbers 1 and 0; same orientation.
    assert!(fa.turning()[TIP] > 0.9 * PI, "{}", fa.turning()[TIP]);
    assert!(fb.turning()[TIP] < -0.9 * PI, "{}", fb.turning()[TIP]);
    assert_eq!((fa.turning_number(), fb.turning_number()), (1, 0));
    assert!(fa.signed_area() > 0.0 && fb.signed_area() > 0.0);

    let mut worst_close: f64 = 0.0;
    let mut closest_to_zero = PI;
    for (first, second) in [(&a, &b), (&b, &a)] {
        let blend = Blend::new(
            &Ring::new(first.clone()).unwrap(),
            &Ring::new(second.clone()).unwrap(),
            &BlendOptions::default(),
        )
        .unwrap();
        // Fewest moves: |w_A − w_B| = 1.
        assert_eq!(blend.branch_moves(), 1);
        // The moved vertex is the tip: in the interpolating frame the tip turns by ≈ π at
        // t = 1/2 (between π − ε_A and π + ε_B), every other vertex by the mean of its keys.
        let d = blend.interpolated_directions(0.5);
        let (ta, tb) = (
            IntrinsicForm::new(&Ring::new(first.clone()).unwrap()),
            IntrinsicForm::new(&Ring::new(second.clone()).unwrap()),
        );
        for v in 1..a.len() {
            let turn = d[v] - d[v - 1];
            if v == TIP {
                assert!((turn.abs() - PI).abs() < 0.1, "tip turns by {turn}");
            } else {
                let mean = 0.5 * (ta.turning()[v] + tb.turning()[v]);
                assert!((turn - mean).abs() < 1e-12, "vertex {v}: {turn} vs {mean}");
            }
        }
        for f in blend.frames(101) {
            let f = f.unwrap();
            assert!(f.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
            // The spike stays a spike: the tip turns by nearly ±π, never through 0.
            let turn = tip_turn(&f.points);
            closest_to_zero = closest_to_zero.min(turn.abs());
            assert!(turn.abs() > PI - 0.2, "t = {}: tip turns by {turn}", f.t);
            // And it keeps its length (both keys' spike sides are about 4 long).
            let side = (f.points[TIP] - f.points[TIP - 1]).hypot();
            assert!((side - 4.0).abs() < 0.1, "t = {}: spike side {side}", f.t);
            // The frame closes with the tweak's lengths (no fold warning in this blend).
            assert_eq!(f.diagnostics.non_positive_edges, 0);
            let lbar = blend.interpolated_lengths(f.t);
            let per: f64 = lbar.iter().sum();
            let gap = (f.points[0] - f.points[a.len() - 1]).hypot();
            worst_close = worst_close.max((gap - edge_lengths(&f.points)[a.len() - 1]).abs() / per);
        }
    }
    // Relabelling the start vertex of both keys moves the same (tip) vertex: same in-betweens.
    let n = a.len();
    let opts = BlendOptions::default();
    let blend = Blend::new(&ra, &rb, &opts).unwrap();
    for k in 1..n {
        let relabelled = Blend::new(&ra.rotated_start(k), &rb.rotated_start(k), &opts).unwrap();
        assert_eq!(relabelled.branch_moves(), 1);
        for t in [0.25, 0.5, 0.75] {
            let (f, g) = (blend.at(t).unwrap(), relabelled.at(t).unwrap());
            let undone: Vec<Point> = (0..n).map(|i| g.points[(i + n - k) % n]).collect();
            assert!(
                max_dist(&f.points, &undone) < 1e-9 * diameter(&a),
                "k = {k}, t = {t}"
            );
        }
    }
    println!(
        "cusp blend: smallest |tip turning| over the frames = {closest_to_zero:.4} (π = {PI:.4}); \
         closing-edge check {worst_close:.3e}"
    );
}

/// Without reconciliation the tip would turn by the mean of the wrapped angles, ≈ 0, at t = 1/2.
/// This shows the test above would catch a missing or misplaced move.
#[test]
fn the_wrapped_angles_alone_would_open_the_spike() {
    let (a, b) = (spiked(1.8, 2.0), spiked(2.6, 2.1));
    let mean = 0.5 * (tip_turn(&a) + tip_turn(&b));
    assert!(mean.abs() < 0.1, "{mean}");
}

/// Two cusps: two moves, no more.
#[test]
fn two_cusps_two_moves() {
    // A block with two spikes; in B both have crossed over.
    let key = |f1: f64, f2: f64| {
        pts(&[
            (0., 0.),
            (8., 0.),
            (8., 2.),
            (6.2, 2.),
            (6.0, 6.),
            (f1, 2.),
            (2.2, 2.5),
            (2.0, 6.5),
            (f2, 2.5),
            (0., 2.5),
        ])
    };
    let (a, b) = (key(5.8, 1.8), key(6.6, 2.6));
    let (fa, fb) = (
        IntrinsicForm::new(&Ring::new(a.clone()).unwrap()),
        IntrinsicForm::new(&Ring::new(b.clone()).unwrap()),
    );
    assert_eq!((fa.turning_number(), fb.turning_number()), (1, -1));
    let blend = Blend::new(
        &Ring::new(a).unwrap(),
        &Ring::new(b).unwrap(),
        &BlendOptions::default(),
    )
    .unwrap();
    assert_eq!(blend.branch_moves(), 2);
    for f in blend.frames(51) {
        let f = f.unwrap();
        for tip in [4, 7] {
            let turn = turning_at(&f.points, tip);
            assert!(
                turn.abs() > PI - 0.2,
                "t = {}: tip {tip} turns by {turn}",
                f.t
            );
        }
    }
}

/// Ordinary keys need no move.
#[test]
fn simple_keys_need_no_move() {
    let a = spiked(1.8, 2.0);
    let b = spiked(1.9, 1.0);
    let blend = Blend::new(
        &Ring::new(a).unwrap(),
        &Ring::new(b).unwrap(),
        &BlendOptions::default(),
    )
    .unwrap();
    assert_eq!(blend.branch_moves(), 0);
}
