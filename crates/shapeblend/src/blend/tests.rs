//! Tests of the blend: the lane kernel against the plain path, sequences, folds, placement.

use super::*;
use crate::articulated::{Cap, Limb, Pose};

fn arm_blend(options: &BlendOptions, joints: usize) -> Blend {
    let limb = Limb {
        cap: Cap::Round(5),
        pieces: 4,
        ..Limb::new(vec![2.0; joints + 1], 0.4)
    };
    let pa = Pose {
        base: 0.2,
        joints: vec![0.1; joints],
    };
    let pb = Pose {
        base: 2.0,
        joints: vec![0.9; joints],
    };
    let a = Ring::new(limb.outline(&pa)).unwrap();
    let b = Ring::new(limb.outline(&pb)).unwrap();
    Blend::new(&a, &b, options).unwrap()
}

#[cfg(feature = "simd")]
/// The three-joint arm blended by the edge tweak (the lane kernel), placed by the area
/// centroid (whose target the lane kernel predicts) and the mean rotation.
fn edge_tweak_arm() -> Blend {
    let options = BlendOptions {
        closure: Closure::EdgeTweak,
        // The paper's interpolation: the lane kernel's domain.
        rotation_window: 0.0,
        anchor: Anchor::Centroid,
        angle_line: AngleLine::MeanRotation,
        ..BlendOptions::default()
    };
    arm_blend(&options, 3)
}

#[cfg(feature = "simd")]
/// The lane kernel and placement of an edge-tweak blend.
fn lane_parts(blend: &Blend) -> (&LaneTweak, &Placement) {
    (blend.lanes().unwrap(), blend.placement.as_ref().unwrap())
}

fn diameter(points: &[Point]) -> f64 {
    let (mut lo, mut hi) = (points[0], points[0]);
    for p in points {
        lo = Point::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Point::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    (hi - lo).hypot()
}

#[test]
fn sequence_matches_independent_frames() {
    let cases = [
        BlendOptions::default(),
        BlendOptions {
            turns: 2,
            ..BlendOptions::default()
        },
        BlendOptions {
            angle_line: AngleLine::Edge(3),
            anchor: Anchor::Vertex(0),
            ..BlendOptions::default()
        },
        BlendOptions {
            anchor: Anchor::Vertex(0),
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            ..BlendOptions::default()
        },
        BlendOptions {
            method: Method::Linear,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::Wire,
            ..BlendOptions::default()
        },
    ];
    for (c, options) in cases.iter().enumerate() {
        let blend = arm_blend(options, 3);
        for count in [1, 2, 3, 1000] {
            let frames: Vec<Frame> = blend.sequence(count).map(|f| f.unwrap()).collect();
            assert_eq!(frames.len(), count);
            let times: Vec<f64> = frame_times(count).collect();
            for (f, &t) in frames.iter().zip(&times) {
                assert_eq!(f.t, t);
                let exact = blend.at(t).unwrap();
                let scale = diameter(&exact.points);
                let worst = f
                    .points
                    .iter()
                    .zip(&exact.points)
                    .map(|(p, q)| (*p - *q).hypot())
                    .fold(0.0, f64::max);
                assert!(
                    worst <= 1e-12 * scale,
                    "case {c}, count {count}, t = {t}: {worst:e} vs {scale}"
                );
                let (d, e) = (f.diagnostics, exact.diagnostics);
                assert!((d.rotation - e.rotation).abs() <= 1e-12);
                assert!((d.closure_gap - e.closure_gap).abs() <= 1e-12 * scale);
            }
        }
    }
}

#[test]
fn reused_scratch_gives_identical_frames() {
    let blend = arm_blend(&BlendOptions::default(), 2);
    let other = arm_blend(&BlendOptions::default(), 5);
    let mut scratch = Scratch::default();
    let mut points = Vec::new();
    for t in [0.0, 0.3, 0.77, 1.0, 1.4] {
        // Interleave a blend of another size so the buffers really are reused.
        other.at_with(t, &mut scratch, &mut points).unwrap();
        let d = blend.at_with(t, &mut scratch, &mut points).unwrap();
        let exact = blend.at(t).unwrap();
        assert_eq!(points, exact.points);
        assert_eq!(d, exact.diagnostics);
    }
}

#[test]
fn frames_written_into_slices_equal_frames_in_vectors() {
    let cases = [
        (BlendOptions::default(), 0.37),
        (
            BlendOptions {
                method: Method::Linear,
                ..BlendOptions::default()
            },
            0.37,
        ),
        (
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
            0.37,
        ),
        // The lane kernel (above) and the plain path it falls back to beyond the range
        // of its sine and cosine.
        (
            BlendOptions {
                closure: Closure::EdgeTweak,
                // The paper's interpolation: the lane kernel's domain.
                rotation_window: 0.0,
                turns: 1,
                ..BlendOptions::default()
            },
            1e6,
        ),
    ];
    for (options, t) in &cases {
        let blend = arm_blend(options, 3);
        let n = blend.len();
        let exact = blend.at(*t).unwrap();
        let mut scratch = Scratch::default();
        // An odd offset into a larger buffer, whose other points must stay untouched.
        let mut buf = vec![Point::new(-7.0, 7.0); n + 13];
        let d = blend
            .at_into_slice(*t, &mut scratch, &mut buf[5..5 + n])
            .unwrap();
        assert_eq!(&buf[5..5 + n], exact.points.as_slice());
        assert_eq!(d, exact.diagnostics);
        assert!(buf[..5]
            .iter()
            .chain(&buf[5 + n..])
            .all(|p| *p == Point::new(-7.0, 7.0)));
        let short = blend.at_into_slice(*t, &mut scratch, &mut buf[..n - 1]);
        assert_eq!(
            short,
            Err(Error::OutputLength {
                expected: n,
                found: n - 1
            })
        );
        // Sequences: the same frames into a slice as into a vector.
        let mut seq = blend.sequence(40);
        let mut vec_seq = blend.sequence(40);
        let mut points = Vec::new();
        while let Some(r) = seq.next_into_slice(&mut buf[..n]) {
            let (ts, ds) = r.unwrap();
            let (tv, dv) = vec_seq.next_into(&mut points).unwrap().unwrap();
            assert_eq!((ts, ds), (tv, dv));
            assert_eq!(&buf[..n], points.as_slice());
        }
        assert!(vec_seq.next_into(&mut points).is_none());
        let mut seq = blend.sequence(3);
        let wrong = seq.next_into_slice(&mut buf[..n + 1]).unwrap();
        assert!(matches!(wrong, Err(Error::OutputLength { found, .. }) if found == n + 1));
    }
}

#[test]
fn vectors_are_resized_to_the_frame_and_cleared_on_error() {
    let blend = arm_blend(&BlendOptions::default(), 2);
    let mut scratch = Scratch::default();
    let mut points = vec![Point::ZERO; 3 * blend.len()];
    blend.at_with(0.5, &mut scratch, &mut points).unwrap();
    assert_eq!(points, blend.at(0.5).unwrap().points);
    assert!(blend.at_with(f64::NAN, &mut scratch, &mut points).is_err());
    assert!(points.is_empty());
}

#[test]
fn wire_frames_with_reused_buffers_match_a_plain_reference() {
    // The optimised wire frame (`at_with`, buffers reused across blends of other sizes)
    // against a straightforward one: directions by `f64::sin_cos`, `Wire::close` with
    // fresh buffers, a plain walk and the placement without walk statistics.
    let cases = [
        BlendOptions {
            closure: Closure::Wire,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::Wire,
            bend_weight: 0.05,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::Wire,
            keep_area: true,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::Wire,
            distances: vec![(0, 7)],
            ..BlendOptions::default()
        },
    ];
    let mut scratch = Scratch::default();
    let mut points = Vec::new();
    let mut compared = 0;
    for (c, options) in cases.iter().enumerate() {
        // Joint counts of the small arms; 0 is the bench's timing limb at about 10³
        // vertices, which the Gauss–Newton step takes in several blocks.
        for joints in [1, 3, 6, 0] {
            let blend = if joints == 0 {
                let (limb, pa, pb) = crate::articulated::timing_limb(1000);
                let a = Ring::new(limb.outline(&pa)).unwrap();
                let b = Ring::new(limb.outline(&pb)).unwrap();
                Blend::new(&a, &b, options).unwrap()
            } else {
                arm_blend(options, joints)
            };
            let other = arm_blend(options, joints + 2);
            let Plan::Wire(plan) = &blend.plan else {
                panic!("case {c}: a wire blend");
            };
            let wire = &plan.wire;
            let placement = blend.placement.as_ref().unwrap();
            for t in [0.0, 0.15, 0.37, 0.5, 0.8, 1.0, 1.2] {
                let Ok(d) = blend.at_with(t, &mut scratch, &mut points) else {
                    assert!(blend.at(t).is_err(), "case {c}, t = {t}");
                    continue;
                };
                let lbar = blend.interpolated_lengths(t);
                let dirs: Vec<Vec2> = blend
                    .interpolated_directions(t)
                    .iter()
                    .map(|a| Vec2::new(a.cos(), a.sin()))
                    .collect();
                let n = lbar.len();
                let (mut lengths, mut out) = (vec![0.0; n], vec![Vec2::ZERO; n]);
                let extra = plan.constraints_at(t);
                let r = wire
                    .close(&lbar, &dirs, &extra, &plan.settings, &mut lengths, &mut out)
                    .unwrap();
                let mut q = vec![Point::ZERO];
                for i in 0..n - 1 {
                    let p = q[i] + lengths[i] * out[i];
                    q.push(p);
                }
                let rotation = placement.place(t, &mut q, None).unwrap();
                let scale = diameter(&q);
                let worst = points
                    .iter()
                    .zip(&q)
                    .map(|(p, q)| (*p - *q).hypot())
                    .fold(0.0, f64::max);
                assert!(
                    worst <= 1e-13 * scale,
                    "case {c}, {joints} joints, t = {t}: {worst:e} vs {scale}"
                );
                assert_eq!(d.iterations, r.iterations);
                assert!((d.rotation - rotation).abs() <= 1e-13);
                assert!((d.max_angle_change - r.max_angle_change).abs() <= 1e-13);
                assert!((d.max_length_change - r.max_length_change).abs() <= 1e-13 * scale);
                assert_eq!(d.non_positive_edges, r.non_positive);
                compared += 1;
                // Let a blend of another size use the buffers in between.
                let _ = other.at_with(t, &mut scratch, &mut points);
            }
        }
    }
    assert!(compared >= 95, "{compared} frames compared");
}

#[test]
fn fused_edge_tweak_reports_what_the_closure_reports() {
    // The frame's diagnostics against `EdgeTweak::close` on the interpolated lengths and
    // directions (computed here with `f64::sin_cos`), and its edges against the closed
    // lengths.
    let options = BlendOptions {
        closure: Closure::EdgeTweak,
        // The paper's interpolation: the lane kernel's domain.
        rotation_window: 0.0,
        ..BlendOptions::default()
    };
    let blend = arm_blend(&options, 3);
    let (fa, fb) = (
        IntrinsicForm::new(blend.key_a()),
        IntrinsicForm::new(blend.key_b()),
    );
    let tweak = EdgeTweak::new(fa.lengths(), fb.lengths());
    for t in [0.0, 0.2, 0.5, 0.9, 1.0] {
        let frame = blend.at(t).unwrap();
        let lbar = blend.interpolated_lengths(t);
        let dirs: Vec<Vec2> = blend
            .interpolated_directions(t)
            .iter()
            .map(|a| Vec2::new(a.cos(), a.sin()))
            .collect();
        let mut lengths = vec![0.0; lbar.len()];
        let r = tweak.close(&lbar, &dirs, &mut lengths).unwrap();
        let d = frame.diagnostics;
        assert_eq!(d.closure, Some(Closure::EdgeTweak));
        assert!((d.closure_gap - r.gap.hypot()).abs() < 1e-12);
        assert!((d.max_relative_tweak - r.max_relative).abs() < 1e-12);
        let change = lengths
            .iter()
            .zip(&lbar)
            .map(|(l, b)| (l - b).abs())
            .fold(0.0, f64::max);
        assert!((d.max_length_change - change).abs() < 1e-12);
        assert_eq!(d.non_positive_edges, r.non_positive);
        let n = frame.points.len();
        for (i, l) in lengths.iter().enumerate() {
            let e = (frame.points[(i + 1) % n] - frame.points[i]).hypot();
            assert!((e - l).abs() < 1e-12, "t = {t}, edge {i}: {e} vs {l}");
        }
    }
}

#[cfg(feature = "simd")]
/// A star-shaped ring of `n` vertices: radius `1 + a·sin(2θ + φ) + 0.1·sin 5θ` (an
/// elongated shape, so its principal axis is defined), scaled by `size`.
fn star(n: usize, a: f64, phi: f64, size: f64) -> Ring {
    Ring::new(
        (0..n)
            .map(|i| {
                let th = TAU * i as f64 / n as f64;
                let r = size * (1.0 + a * (2.0 * th + phi).sin() + 0.1 * (5.0 * th).sin());
                Point::new(r * th.cos() + 0.3 * size, r * th.sin() - 0.1 * size)
            })
            .collect(),
    )
    .unwrap()
}

#[cfg(feature = "simd")]
#[test]
fn lane_kernel_matches_the_plain_path() {
    // Every lane layout (n < 8 with empty lanes, n = 8m exactly, one pad, seven pads),
    // every anchor and angle line, interpolation and extrapolation, huge and tiny shapes:
    // the lane kernel's frame and diagnostics against steps 1–4 done plainly.
    let placements = [
        (Anchor::Centroid, AngleLine::MeanRotation),
        (Anchor::VertexMean, AngleLine::MeanRotation),
        (Anchor::Vertex(2), AngleLine::MeanRotation),
        // P_0: placed before the walk, written in place.
        (Anchor::Vertex(0), AngleLine::MeanRotation),
        (Anchor::Centroid, AngleLine::Edge(1)),
        (Anchor::Vertex(0), AngleLine::PrincipalAxis),
        // No rigid part in these stars: the fallback, centroid and vertex fit.
        (Anchor::Centroid, AngleLine::VertexFit),
        (Anchor::Auto, AngleLine::Auto),
    ];
    let mut compared = 0;
    for n in [3, 4, 5, 7, 8, 9, 15, 16, 17, 56, 57, 63, 64, 65, 200, 1001] {
        for size in [1.0, 1e-150, 3e150] {
            let (a, b) = (star(n, 0.3, 0.0, size), star(n, 0.2, 1.3, 1.7 * size));
            for &(anchor, angle_line) in &placements {
                let options = BlendOptions {
                    closure: Closure::EdgeTweak,
                    // The paper's interpolation: the lane kernel's domain.
                    rotation_window: 0.0,
                    anchor,
                    angle_line,
                    ..BlendOptions::default()
                };
                let blend = Blend::new(&a, &b, &options).unwrap();
                assert!(blend.lanes().is_some());
                let placement = blend.placement.as_ref().unwrap();
                for t in [-0.6, 0.0, 0.3, 0.5, 1.0, 1.8] {
                    let mut scratch = Scratch::default();
                    let mut lane_points = Vec::new();
                    let lane = blend.at_with(t, &mut scratch, &mut lane_points);
                    let mut plain_points = Vec::new();
                    blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
                    let plain =
                        blend.close_walk_place(t, placement, &mut scratch, &mut plain_points);
                    let (lane, plain) = match (lane, plain) {
                        (Ok(l), Ok(p)) => (l, p),
                        (Err(l), Err(p)) => {
                            assert_eq!(l.to_string(), p.to_string());
                            continue;
                        }
                        (l, p) => panic!("n = {n}, t = {t}: {l:?} vs {p:?}"),
                    };
                    let d = diameter(&plain_points);
                    for (p, q) in lane_points.iter().zip(&plain_points) {
                        assert!(
                            (*p - *q).hypot() <= 1e-12 * d,
                            "n = {n}, size {size}, {anchor:?}, {angle_line:?}, t = {t}: {p:?} vs {q:?}"
                        );
                    }
                    assert_eq!(lane_points.len(), plain_points.len());
                    let close = |x: f64, y: f64, scale: f64| (x - y).abs() <= 1e-9 * scale;
                    assert!(close(lane.closure_gap, plain.closure_gap, d));
                    assert!(close(lane.max_length_change, plain.max_length_change, d));
                    assert!(close(
                        lane.max_relative_tweak,
                        plain.max_relative_tweak,
                        1.0
                    ));
                    assert!(close(lane.rotation, plain.rotation, 1.0));
                    assert_eq!(lane.non_positive_edges, plain.non_positive_edges);
                    assert_eq!(lane.first_non_positive_edge, plain.first_non_positive_edge);
                    assert_eq!(lane.closure, plain.closure);
                    compared += 1;
                }
            }
        }
    }
    assert!(compared > 1500, "{compared}");
}

#[cfg(feature = "simd")]
/// Two 61-pointed stars blended by the edge tweak, whose far extrapolations (t = 2 … 5,
/// −2, −4) fold edges.
fn folding_stars() -> Blend {
    let (a, b) = (star(61, 0.3, 0.0, 1.0), star(61, 0.45, 2.0, 0.5));
    let options = BlendOptions {
        closure: Closure::EdgeTweak,
        // The paper's interpolation: the lane kernel's domain.
        rotation_window: 0.0,
        ..BlendOptions::default()
    };
    Blend::new(&a, &b, &options).unwrap()
}

#[cfg(feature = "simd")]
#[test]
fn auto_placement_agrees_between_the_lane_kernel_and_the_plain_path() {
    // Automatic placement on an arm (a rigid base cap: a directed line and the arc
    // anchor), with auto anchor or line alone and with extra turns: frames alone, by the
    // plain steps and in a sequence agree.
    let placements = [
        (Anchor::Auto, AngleLine::Auto, 0),
        (Anchor::Auto, AngleLine::MeanRotation, 0),
        (Anchor::Auto, AngleLine::Edge(2), 0),
        (Anchor::Centroid, AngleLine::Auto, 0),
        (Anchor::Auto, AngleLine::Auto, 1),
    ];
    for (anchor, angle_line, turns) in placements {
        let options = BlendOptions {
            closure: Closure::EdgeTweak,
            // The paper's interpolation: the lane kernel's domain.
            rotation_window: 0.0,
            anchor,
            angle_line,
            turns,
            ..BlendOptions::default()
        };
        let blend = arm_blend(&options, 3);
        assert!(blend.lanes().is_some() && blend.rigid_part().is_some());
        let placement = blend.placement.as_ref().unwrap();
        let count = 41;
        let sequence: Vec<Frame> = blend.sequence(count).map(|f| f.unwrap()).collect();
        for (k, frame) in sequence.iter().enumerate() {
            let t = frame.t;
            let alone = blend.at(t).unwrap();
            let mut scratch = Scratch::default();
            let mut plain = Vec::new();
            blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
            blend
                .close_walk_place(t, placement, &mut scratch, &mut plain)
                .unwrap();
            let d = diameter(&plain);
            for ((p, q), r) in alone.points.iter().zip(&plain).zip(&frame.points) {
                assert!(
                    (*p - *q).hypot() <= 1e-12 * d,
                    "{anchor:?} {angle_line:?} {k}"
                );
                assert!(
                    (*r - *q).hypot() <= 1e-12 * d,
                    "{anchor:?} {angle_line:?} {k}"
                );
            }
        }
    }
}

#[cfg(feature = "simd")]
#[test]
fn lane_frames_are_a_function_of_t_alone() {
    // A frame is the same, bit for bit, whether the blend is fresh or has made 240 frames
    // near every reference before (a centroid predictor built after 32 frames once
    // changed the last digits), and it is the plain path's to 10⁻¹³ of its size.
    let blend = edge_tweak_arm();
    let (_, placement) = lane_parts(&blend);
    let mut scratch = Scratch::default();
    let mut points = Vec::new();
    let mut worst = 0.0_f64;
    let times: Vec<f64> = (0..=240).map(|k| k as f64 / 240.0).collect();
    let warm: Vec<Frame> = times.iter().map(|&t| blend.at(t).unwrap()).collect();
    for (&t, lane) in times.iter().zip(&warm) {
        let fresh = edge_tweak_arm().at(t).unwrap();
        assert_eq!(fresh.points, lane.points, "t = {t}");
        assert_eq!(blend.at(t).unwrap().points, lane.points, "t = {t}, again");
        blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
        blend
            .close_walk_place(t, placement, &mut scratch, &mut points)
            .unwrap();
        let size = diameter(&points);
        for (p, q) in lane.points.iter().zip(&points) {
            worst = worst.max((*p - *q).hypot() / size);
        }
    }
    assert!(worst <= 1e-13, "{worst:e}");
}

#[cfg(feature = "simd")]
#[test]
fn lane_kernel_counts_folded_edges_like_the_plain_path() {
    // Far extrapolation folds edges: the count and the first folded edge agree.
    let blend = folding_stars();
    let placement = blend.placement.as_ref().unwrap();
    let mut folded = 0;
    for t in [2.0, 3.0, 5.0, -2.0, -4.0] {
        let mut scratch = Scratch::default();
        let mut points = Vec::new();
        let lane = blend.at_with(t, &mut scratch, &mut points).unwrap();
        blend.fill_directions(t, placement.frame_spin(t), &mut scratch);
        let plain = blend
            .close_walk_place(t, placement, &mut scratch, &mut points)
            .unwrap();
        assert_eq!(lane.non_positive_edges, plain.non_positive_edges, "t = {t}");
        assert_eq!(lane.first_non_positive_edge, plain.first_non_positive_edge);
        folded += lane.non_positive_edges;
    }
    assert!(folded > 0, "no folded edge: the test does not test");
}

#[cfg(feature = "simd")]
#[test]
fn directions_beyond_the_fast_range_take_the_plain_path() {
    // |α| > 10⁶ at t = 10⁶ (the mean rotation spins the frame's directions by 2π·t): the
    // lane kernel declines and the plain path computes it.
    let (a, b) = (star(20, 0.3, 0.0, 1.0), star(20, 0.2, 1.3, 1.0));
    let options = BlendOptions {
        closure: Closure::EdgeTweak,
        // The paper's interpolation: the lane kernel's domain.
        rotation_window: 0.0,
        anchor: Anchor::Centroid,
        angle_line: AngleLine::MeanRotation,
        turns: 1,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&a, &b, &options).unwrap();
    let lanes = blend.lanes().unwrap();
    let placement = blend.placement.as_ref().unwrap();
    let t = 1e6;
    let mut scratch = Scratch::default();
    let mut points = vec![Point::ZERO; 20];
    assert!(blend
        .lane_frame(lanes, t, placement, &mut scratch, &mut points)
        .is_none());
    let frame = blend.at(t).unwrap();
    assert_eq!(frame.points.len(), 20);
    assert!(frame
        .points
        .iter()
        .all(|p| p.x.is_finite() && p.y.is_finite()));
}

#[test]
fn sequences_are_the_frames_alone() {
    // Every frame of a sequence is the frame alone at its t, bit for bit: edge tweak
    // (lane kernel), with a rigid-part anchor (default) and the area centroid, and the
    // wire.
    for opts in [
        BlendOptions::default(),
        BlendOptions {
            anchor: Anchor::Centroid,
            angle_line: AngleLine::MeanRotation,
            ..BlendOptions::default()
        },
        BlendOptions {
            closure: Closure::Wire,
            ..BlendOptions::default()
        },
    ] {
        let blend = arm_blend(
            &BlendOptions {
                rotation_window: 0.0,
                ..opts
            },
            3,
        );
        for frame in blend.sequence(70) {
            let frame = frame.unwrap();
            assert_eq!(
                frame.points,
                blend.at(frame.t).unwrap().points,
                "t = {}",
                frame.t
            );
        }
    }
}
