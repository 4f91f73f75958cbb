//! Invariants of intrinsic blends (issue 2, "Tests that must exist"), checked on random
//! star-shaped rings:
//!
//! * keys come back at t = 0 and t = 1 for every anchor and angle line (and with extra turns);
//! * a rigid motion of a key gives congruent in-betweens, each the first key rotated by `t·β`
//!   about the moving centroid;
//! * relabelling the start vertex of both keys changes nothing (index-free placements), and
//!   consecutive frames never flip;
//! * every frame closes, with the lengths the edge tweak gave it, and is finite;
//! * a sequence's frames (turned directions, each walk summing the next frame) are the
//!   independent frames, for the anchors the lane kernel places in different ways;
//! * (regression) blends are scale invariant over the whole usable `f64` range.
//!
//! Each test prints the largest difference it measured:
//! `cargo test -p shapeblend --test invariants -- --nocapture`.

mod common;

use std::f64::consts::PI;

use common::*;
use kurbo::{Affine, Point, Vec2};
use proptest::prelude::*;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Closure, EdgeTweak, Method, Ring};

/// A random pair of compatible keys: two independent star-shaped rings with the same vertex
/// count, plus indices for vertex/edge anchors and angle lines and a blend parameter.
#[derive(Clone, Debug)]
struct Pair {
    a: Vec<Point>,
    b: Vec<Point>,
    k: usize,
    i: usize,
    j: usize,
    t: f64,
}

fn pair() -> impl Strategy<Value = Pair> {
    (3usize..=10)
        .prop_flat_map(|n| {
            (
                star_params(n),
                star_params(n),
                (1.0f64..3.0, -PI..PI, -10.0f64..10.0, -10.0f64..10.0),
                (1.0f64..3.0, -PI..PI, -10.0f64..10.0, -10.0f64..10.0),
                0.1f64..5.0,
                (0..n, 0..n, 1..n),
                0.0f64..1.0,
            )
        })
        .prop_map(|(pa, pb, ga, gb, scale_b, (k, i, dj), t)| {
            let n = pa.len();
            let b = star(&pb, gb.0, gb.1, (gb.2, gb.3))
                .into_iter()
                .map(|p| (p.to_vec2() * scale_b).to_point())
                .collect();
            Pair {
                a: star(&pa, ga.0, ga.1, (ga.2, ga.3)),
                b,
                k,
                i,
                j: (i + dj) % n,
                t,
            }
        })
}

/// These invariants are those of the edge tweak (section 2.1); the wire and the automatic
/// choice have their own tests (`tests/wire.rs`).
fn options(anchor: Anchor, angle_line: AngleLine) -> BlendOptions {
    BlendOptions {
        anchor,
        angle_line,
        closure: Closure::EdgeTweak,
        ..BlendOptions::default()
    }
}

#[test]
fn keys_come_back_at_t0_and_t1() {
    let worst = Max::default();
    check(pair(), |p| {
        let (ra, rb) = (
            Ring::new(p.a.clone()).unwrap(),
            Ring::new(p.b.clone()).unwrap(),
        );
        let anchors = [Anchor::Vertex(p.k), Anchor::Centroid, Anchor::VertexMean];
        let lines = [
            AngleLine::Edge(p.k),
            AngleLine::Vertices(p.i, p.j),
            AngleLine::PrincipalAxis,
            AngleLine::MeanRotation,
        ];
        for (anchor, line, turns) in anchors.iter().flat_map(|&a| {
            lines
                .iter()
                .flat_map(move |&l| [(a, l, 0), (a, l, 1), (a, l, -2)])
        }) {
            {
                let opts = BlendOptions {
                    turns,
                    ..options(anchor, line)
                };
                let blend = Blend::new(&ra, &rb, &opts).unwrap();
                for (t, key) in [(0.0, &p.a), (1.0, &p.b)] {
                    let f = blend.at(t).unwrap();
                    let rel = worst.record(max_dist(&f.points, key) / diameter(key));
                    prop_assert!(
                        rel <= 1e-12,
                        "{anchor:?} {line:?} turns {turns} t={t}: {rel:e}"
                    );
                }
            }
        }
        Ok(())
    });
    println!(
        "keys come back: largest |P(t) − P_key| / diameter = {:.3e}",
        worst.get()
    );
}

/// Rotation angles for the rigid-motion test, with weight on the ends near ±π.
fn beta() -> impl Strategy<Value = f64> {
    prop_oneof![
        4 => -PI + 1e-9..PI - 1e-9,
        1 => Just(0.0),
        1 => Just(PI - 1e-9),
        1 => Just(-PI + 1e-9),
        1 => PI - 1e-6..PI - 1e-9,
        1 => -PI + 1e-9..-PI + 1e-6,
    ]
}

#[test]
fn rigid_motion_gives_congruent_inbetweens() {
    let (worst_len, worst_pos) = (Max::default(), Max::default());
    let strategy = (3usize..=10).prop_flat_map(|n| {
        (
            star_params(n),
            (1.0f64..3.0, -PI..PI, -10.0f64..10.0, -10.0f64..10.0),
            beta(),
            (-10.0f64..10.0, -10.0f64..10.0),
            0..n,
        )
    });
    check(strategy, |(params, g, beta, (cx, cy), k)| {
        let a = star(&params, g.0, g.1, (g.2, g.3));
        let motion = Affine::translate(Vec2::new(cx, cy)) * Affine::rotate(beta);
        let b: Vec<Point> = a.iter().map(|&p| motion * p).collect();
        let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b.clone()).unwrap());
        let la = edge_lengths(&a);
        let (ca, cb) = (centroid(&a), centroid(&b));
        let size = diameter(&a);
        for line in [
            AngleLine::MeanRotation,
            AngleLine::PrincipalAxis,
            AngleLine::Edge(k),
            AngleLine::Vertices(k, (k + 2) % a.len()),
        ] {
            let blend = Blend::new(&ra, &rb, &options(Anchor::Centroid, line)).unwrap();
            for step in 0..=20 {
                let t = f64::from(step) / 20.0;
                let f = blend.at(t).unwrap();
                // Congruence: every edge keeps its length (1e-12 relative).
                for (l, l0) in edge_lengths(&f.points).iter().zip(&la) {
                    let rel = worst_len.record((l - l0).abs() / l0);
                    prop_assert!(rel <= 1e-12, "{line:?} t={t}: edge length {rel:e}");
                }
                // And the in-between is A rotated by t·β about the moving centroid.
                let c = ca.lerp(cb, t);
                let expected: Vec<Point> = a
                    .iter()
                    .map(|&p| c + (Affine::rotate(t * beta) * (p - ca).to_point()).to_vec2())
                    .collect();
                let rel = worst_pos.record(max_dist(&f.points, &expected) / size);
                prop_assert!(rel <= 1e-12, "{line:?} t={t} β={beta}: position {rel:e}");
            }
        }
        Ok(())
    });
    println!(
        "rigid motion: largest edge-length difference / length = {:.3e}; \
         largest distance to A rotated by tβ about the moving centroid / diameter = {:.3e}",
        worst_len.get(),
        worst_pos.get()
    );
}

/// Two elongated keys whose principal axes are well defined in every in-between: the second is
/// the first with its radii perturbed by up to ±15 %, stretched differently, rotated by `γ` and
/// moved.
fn elongated_pair() -> impl Strategy<Value = (Vec<Point>, Vec<Point>, usize)> {
    (4usize..=10).prop_flat_map(|n| {
        (
            star_params(n),
            proptest::collection::vec(0.85f64..1.15, n),
            (2.0f64..4.0, 2.0f64..4.0),
            (-PI..PI, -2.8f64..2.8),
            (-10.0f64..10.0, -10.0f64..10.0),
            1..n,
        )
            .prop_map(|(params, noise, (sa, sb), (rot, gamma), (cx, cy), k)| {
                let pb: Vec<(f64, f64)> = params
                    .iter()
                    .zip(&noise)
                    .map(|(&(j, r), &e)| (j, r * e))
                    .collect();
                (
                    star(&params, sa, rot, (0.0, 0.0)),
                    star(&pb, sb, rot + gamma, (cx, cy)),
                    k,
                )
            })
    })
}

/// Relabelling the start vertex of both keys by `k` leaves every in-between unchanged, and
/// consecutive frames (t step 1/200) never flip: a 180° turn of a frame would move vertices by
/// about the size of the shape in one step, while the blend moves them by a few hundredths.
/// Besides an absolute bound (0.25 × size per step) every step must be within 3× the larger of
/// its two neighbours (a flip is an isolated jump; smooth motion changes its step by O(1/200)).
fn relabel_check(anchor: Anchor, line: AngleLine, random_pairs: bool) {
    let (worst_same, worst_step, worst_ratio) = (Max::default(), Max::default(), Max::default());
    let run = |(a, b, k): (Vec<Point>, Vec<Point>, usize)| {
        let n = a.len();
        let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b.clone()).unwrap());
        let opts = options(anchor, line);
        let blend = Blend::new(&ra, &rb, &opts).unwrap();
        let relabelled = Blend::new(&ra.rotated_start(k), &rb.rotated_start(k), &opts).unwrap();
        let size = diameter(&a).max(diameter(&b));
        let mut frames = Vec::with_capacity(201);
        for step in 0..=200 {
            let t = f64::from(step) / 200.0;
            let f = blend.at(t).unwrap();
            let g = relabelled.at(t).unwrap();
            // Undo the relabelling: vertex i of the relabelled blend is vertex i + k.
            let undone: Vec<Point> = (0..n).map(|i| g.points[(i + n - k) % n]).collect();
            let rel = worst_same.record(max_dist(&f.points, &undone) / size);
            prop_assert!(rel <= 1e-9, "{line:?} t={t}: relabelled differs by {rel:e}");
            frames.push(f.points);
        }
        let steps: Vec<f64> = frames
            .windows(2)
            .map(|w| max_dist(&w[0], &w[1]) / size)
            .collect();
        for (i, &st) in steps.iter().enumerate() {
            worst_step.record(st);
            prop_assert!(st <= 0.25, "{line:?} step {i}: frame jumps by {st:e}");
            let before = if i > 0 { steps[i - 1] } else { 0.0 };
            let after = steps.get(i + 1).copied().unwrap_or(0.0);
            let ratio = worst_ratio.record(st / before.max(after).max(1e-9));
            prop_assert!(
                ratio <= 3.0,
                "{line:?} step {i}: {st:e} vs {before:e}, {after:e}"
            );
        }
        Ok(())
    };
    if random_pairs {
        check(pair().prop_map(|p| (p.a, p.b, p.k.max(1))), run);
    } else {
        check(elongated_pair(), run);
    }
    println!(
        "start-vertex invariance ({line:?}, {} pairs): largest difference / size = {:.3e}; \
         largest vertex move between frames 1/200 apart / size = {:.3e}; \
         largest step / larger neighbouring step = {:.3}",
        if random_pairs { "random" } else { "elongated" },
        worst_same.get(),
        worst_step.get(),
        worst_ratio.get()
    );
}

#[test]
fn start_vertex_invariance_principal_axis() {
    relabel_check(Anchor::Centroid, AngleLine::PrincipalAxis, false);
}

#[test]
fn start_vertex_invariance_mean_rotation() {
    relabel_check(Anchor::Centroid, AngleLine::MeanRotation, false);
    relabel_check(Anchor::Centroid, AngleLine::MeanRotation, true);
}

#[test]
fn start_vertex_invariance_vertex_fit() {
    relabel_check(Anchor::Centroid, AngleLine::VertexFit, false);
    relabel_check(Anchor::Centroid, AngleLine::VertexFit, true);
}

#[test]
fn start_vertex_invariance_automatic_placement() {
    // The rigid-part searches (exact and near) find the same part whatever the labels.
    relabel_check(Anchor::Auto, AngleLine::Auto, false);
    relabel_check(Anchor::Auto, AngleLine::Auto, true);
}

/// A key turned by nearly half a turn: the principal axis is defined only modulo π, so this is
/// where a 180° flip would show. Frames must move by a small step all the way.
#[test]
fn no_flip_when_turning_almost_half_a_turn() {
    let a = pts(&[(0., 0.), (4., 0.), (4.5, 1.), (0.5, 1.2), (-0.3, 0.6)]);
    let mut worst: f64 = 0.0;
    for gamma in [
        PI - 0.2,
        PI - 0.05,
        -PI + 0.05,
        0.5 * PI + 0.01,
        -0.5 * PI - 0.01,
    ] {
        let b: Vec<Point> = a
            .iter()
            .map(|&p| Affine::translate(Vec2::new(3.0, -1.0)) * Affine::rotate(gamma) * p)
            .collect();
        // A slight change of shape so the axis is not exactly rigid.
        let mut b = b;
        b[2] += Vec2::new(0.2, 0.1);
        let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b).unwrap());
        for line in [AngleLine::PrincipalAxis, AngleLine::MeanRotation] {
            let blend = Blend::new(&ra, &rb, &options(Anchor::Centroid, line)).unwrap();
            let frames: Vec<_> = blend.frames(201).map(|f| f.unwrap().points).collect();
            for w in frames.windows(2) {
                let rel = max_dist(&w[0], &w[1]) / diameter(&a);
                worst = worst.max(rel);
                assert!(rel < 0.05, "γ = {gamma}, {line:?}: step {rel}");
            }
        }
    }
    println!("near half a turn: largest vertex move between frames / diameter = {worst:.3e}");
}

#[test]
fn frames_close_and_are_finite() {
    let (worst_close, worst_gap) = (Max::default(), Max::default());
    check(pair(), |p| {
        let (ra, rb) = (
            Ring::new(p.a.clone()).unwrap(),
            Ring::new(p.b.clone()).unwrap(),
        );
        let la = edge_lengths(&p.a);
        let lb = edge_lengths(&p.b);
        for line in [AngleLine::MeanRotation, AngleLine::Edge(p.k)] {
            let blend = Blend::new(&ra, &rb, &options(Anchor::VertexMean, line)).unwrap();
            let tweak = EdgeTweak::new(&la, &lb);
            for t in [0.0, 0.25, 0.5, 0.75, 1.0, p.t] {
                let f = blend.at(t).unwrap();
                prop_assert!(f.points.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
                let d = f.diagnostics;
                prop_assert!(d.closure_gap.is_finite() && d.closure_gap >= 0.0);
                prop_assert!(d.max_relative_tweak.is_finite() && d.max_relative_tweak >= 0.0);
                prop_assert!(d.rotation.is_finite());
                prop_assert_eq!(d.warning().is_some(), d.non_positive_edges > 0);
                // The lengths the tweak gives for this frame's interpolated lengths/directions.
                let lbar = blend.interpolated_lengths(t);
                let dirs: Vec<Vec2> = blend
                    .interpolated_directions(t)
                    .iter()
                    .map(|a| Vec2::new(a.cos(), a.sin()))
                    .collect();
                let mut want = vec![0.0; lbar.len()];
                let report = tweak.close(&lbar, &dirs, &mut want).unwrap();
                prop_assert!((report.gap.hypot() - d.closure_gap).abs() <= 1e-12 * perimeter(&p.a));
                // The walked polygon closes: every output edge, the closing one P_{n−1} → P_0
                // included, has the tweaked length (Σ L_i e_i = 0 to 1e-12 × perimeter).
                let per: f64 = want.iter().map(|l| l.abs()).sum();
                let got = edge_lengths(&f.points);
                for (g, w) in got.iter().zip(&want) {
                    let rel = worst_close.record((g - w.abs()).abs() / per);
                    prop_assert!(rel <= 1e-12, "t={t}: edge {g} vs tweak {w}: {rel:e}");
                }
                // Σ L_i (cos α_i, sin α_i) with the tweaked lengths is zero.
                let sum = want
                    .iter()
                    .zip(&dirs)
                    .fold(Vec2::ZERO, |s, (l, d)| s + *l * *d);
                worst_gap.record(sum.hypot() / per);
                prop_assert!(sum.hypot() <= 1e-12 * per);
            }
            // Linear baseline frames are finite too.
            let lin = Blend::new(
                &ra,
                &rb,
                &BlendOptions {
                    method: Method::Linear,
                    ..options(Anchor::VertexMean, line)
                },
            )
            .unwrap();
            let f = lin.at(p.t).unwrap();
            prop_assert!(f.points.iter().all(|q| q.x.is_finite() && q.y.is_finite()));
        }
        Ok(())
    });
    println!(
        "closure: largest |output edge length − tweaked length| / perimeter = {:.3e}; \
         largest |Σ L_i e_i| / perimeter = {:.3e}",
        worst_close.get(),
        worst_gap.get()
    );
}

#[test]
fn sequences_give_the_independent_frames() {
    let worst = Max::default();
    check(pair(), |p| {
        let (ra, rb) = (
            Ring::new(p.a.clone()).unwrap(),
            Ring::new(p.b.clone()).unwrap(),
        );
        let size = perimeter(&p.a).max(perimeter(&p.b));
        // Centroid: placed from the walk's moments; P_0: placed as the walk writes; vertex
        // mean and vertex k: placed from the walk's vertices.
        for anchor in [
            Anchor::Centroid,
            Anchor::Vertex(0),
            Anchor::VertexMean,
            Anchor::Vertex(p.k),
        ] {
            let blend = Blend::new(&ra, &rb, &options(anchor, AngleLine::MeanRotation)).unwrap();
            // 70 frames: re-syncs at 0, 32, 64 and 69, frames prepared by the previous walk
            // between them.
            for frame in blend.sequence(70) {
                let f = frame.unwrap();
                let exact = blend.at(f.t).unwrap();
                for (q, e) in f.points.iter().zip(&exact.points) {
                    let d = worst.record((*q - *e).hypot() / size);
                    prop_assert!(d <= 1e-12, "{anchor:?}, t = {}: {q:?} vs {e:?}", f.t);
                }
                prop_assert_eq!(
                    f.diagnostics.non_positive_edges,
                    exact.diagnostics.non_positive_edges
                );
                let gap = (f.diagnostics.closure_gap - exact.diagnostics.closure_gap).abs();
                prop_assert!(gap <= 1e-12 * size);
            }
        }
        Ok(())
    });
    println!(
        "sequences: largest |sequence frame − independent frame| / perimeter = {:.3e}",
        worst.get()
    );
}

/// Regression: the closure determinant `EG − F²` grows like size⁴ and the area moments like
/// size⁴ too, so shapes of size ≳ 1e77 (or ≲ 1e−77) that `Ring::new` accepts used to be refused
/// as "cannot be closed (all edges are parallel)" or "principal axis not well defined". A blend
/// must be scale invariant: the in-between of scaled keys is the scaled in-between.
#[test]
fn blends_are_scale_invariant() {
    let a = pts(&[(0., 0.), (3., 0.), (4., 2.), (0., 1.)]);
    let b = pts(&[(0., 0.), (2., 0.), (4., 3.), (1., 1.)]);
    let mut worst: f64 = 0.0;
    for line in [
        AngleLine::MeanRotation,
        AngleLine::PrincipalAxis,
        AngleLine::Edge(1),
    ] {
        let opts = options(Anchor::Centroid, line);
        let unit = Blend::new(
            &Ring::new(a.clone()).unwrap(),
            &Ring::new(b.clone()).unwrap(),
            &opts,
        )
        .unwrap();
        for s in [1e-140, 1e-100, 1e-80, 1e-20, 1e20, 1e80, 1e100, 1e140] {
            let scaled = |p: &[Point]| -> Vec<Point> {
                p.iter().map(|q| (q.to_vec2() * s).to_point()).collect()
            };
            let blend = Blend::new(
                &Ring::new(scaled(&a)).unwrap(),
                &Ring::new(scaled(&b)).unwrap(),
                &opts,
            )
            .unwrap_or_else(|e| panic!("scale {s:e}, {line:?}: {e}"));
            for t in [0.0, 0.3, 0.5, 1.0] {
                let f = blend
                    .at(t)
                    .unwrap_or_else(|e| panic!("scale {s:e}, {line:?}: {e}"));
                let want = scaled(&unit.at(t).unwrap().points);
                let rel = max_dist(&f.points, &want) / (5.0 * s);
                worst = worst.max(rel);
                assert!(rel <= 1e-12, "scale {s:e}, {line:?}, t={t}: {rel:e}");
            }
        }
    }
    println!("scale invariance 1e-140 … 1e140: largest difference / size = {worst:.3e}");
}

/// Largest change of the placement rotation between consecutive frames (t step 1/200), and
/// the smallest anisotropy of the in-betweens' area moments; `None` if a frame fails.
fn rotation_steps(blend: &Blend) -> Option<(f64, f64, Vec<Vec<Point>>)> {
    let (mut worst, mut min_aniso, mut prev) = (0.0_f64, 1.0_f64, None::<f64>);
    let mut frames = Vec::new();
    for step in 0..=200 {
        let f = blend.at(f64::from(step) / 200.0).ok()?;
        let (_, aniso) = shapeblend::area_moments(&f.points)?.principal_axis();
        min_aniso = min_aniso.min(aniso);
        let rot = f.diagnostics.rotation;
        if let Some(p) = prev {
            worst = worst.max(wrap(rot - p).abs());
        }
        prev = Some(rot);
        frames.push(f.points);
    }
    Some((worst, min_aniso, frames))
}

/// Regression: two unrelated keys whose in-betweens keep a well-defined axis (anisotropy
/// ≥ 0.11 throughout), but whose axis, followed through the blend, turns by Δ ≈ 1.43 while
/// the mean edge rotation is ρ̄ ≈ 3.05. Choosing Δ ≡ axis_B − axis_A (mod π) nearest ρ̄ gave
/// Δ ≈ 4.57 = 1.43 + π, so the correction from the in-between's axis to φ(t) had to grow from 0
/// to π and the frame flipped by 180° at t ≈ 0.39 (placement rotation +1.56 → −1.52).
#[test]
fn principal_axis_follows_the_inbetween_and_does_not_flip() {
    let a = pts(&[
        (0.15100394921144264, 0.30780728834935717),
        (-0.33230656093185773, 0.8097095052891732),
        (-0.9745844699282321, 0.07833455265425215),
        (-0.3302637856548666, -0.48982320126404383),
        (0.4594846601957705, -0.6275671886754768),
        (0.4546445145367096, -0.015186228641107358),
        (0.9359236790095253, 0.34990896942667554),
    ]);
    let b = pts(&[
        (-0.04046841154499403, -0.5172676653461232),
        (1.5558877549098482, 0.4242928335284831),
        (1.5010810090193334, 1.2069554911676266),
        (2.0627494618064754, 2.174877315214625),
        (1.2339792077706448, 2.047860268000079),
        (-0.15382756152951016, 1.1423859962787144),
        (0.47481666442672854, 0.6477903686717054),
    ]);
    let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b.clone()).unwrap());
    let blend = Blend::new(
        &ra,
        &rb,
        &options(Anchor::Centroid, AngleLine::PrincipalAxis),
    )
    .unwrap();
    let (worst, min_aniso, frames) = rotation_steps(&blend).unwrap();
    assert!(min_aniso > 0.1, "{min_aniso}");
    assert!(
        worst < 0.05,
        "placement rotation jumps by {worst} between frames"
    );
    for w in frames.windows(2) {
        assert!(max_dist(&w[0], &w[1]) < 0.05 * diameter(&b));
    }
    assert!(max_dist(&frames[0], &a) < 1e-12 * diameter(&a));
    assert!(max_dist(&frames[200], &b) < 1e-12 * diameter(&b));
    println!("axis-track regression: largest rotation change between frames = {worst:.3e}");
}

/// Random unrelated pairs with the principal axis: wherever the in-betweens keep a clearly
/// defined axis (anisotropy ≥ 0.05 in every frame), the placement rotation never jumps between
/// consecutive frames (a 180° flip would jump by π) and the keys come back.
#[test]
fn principal_axis_never_flips_on_random_pairs() {
    let (worst, tested) = (Max::default(), std::cell::Cell::new(0));
    check(pair(), |p| {
        let (ra, rb) = (
            Ring::new(p.a.clone()).unwrap(),
            Ring::new(p.b.clone()).unwrap(),
        );
        let opts = options(Anchor::Centroid, AngleLine::PrincipalAxis);
        let Ok(blend) = Blend::new(&ra, &rb, &opts) else {
            return Ok(());
        };
        let Some((jump, min_aniso, frames)) = rotation_steps(&blend) else {
            return Ok(());
        };
        if min_aniso < 0.05 {
            return Ok(()); // near-isotropic in-betweens: the axis itself swings
        }
        tested.set(tested.get() + 1);
        worst.record(jump);
        prop_assert!(jump < PI / 4.0, "placement rotation jumps by {jump}");
        prop_assert!(max_dist(&frames[0], &p.a) <= 1e-12 * diameter(&p.a));
        prop_assert!(max_dist(&frames[200], &p.b) <= 1e-12 * diameter(&p.b));
        Ok(())
    });
    println!(
        "principal axis on random pairs ({} of the cases anisotropic throughout): \
         largest rotation change between frames 1/200 apart = {:.3e} rad",
        tested.get(),
        worst.get()
    );
}

/// A frame is a function of the blend and `t` alone: 200 frames of a 1 004-vertex blend,
/// computed twice on one blend (and once more on a fresh one, and from another thread), are
/// the same bit for bit, for the default placement and for the area centroid with the mean
/// rotation (where a centroid predictor built after 32 frames once changed the last digits
/// of later frames: 96 of 200 differed by up to 4.4·10⁻¹⁴).
#[test]
fn frames_do_not_depend_on_what_was_computed_before() {
    let (limb, pa, pb) = shapeblend::articulated::timing_limb(1004);
    let (a, b) = (
        Ring::new(limb.outline(&pa)).unwrap(),
        Ring::new(limb.outline(&pb)).unwrap(),
    );
    let times: Vec<f64> = (0..200).map(|k| (k as f64 + 0.5) / 200.0).collect();
    for opts in [
        BlendOptions::default(),
        options(Anchor::Centroid, AngleLine::MeanRotation),
    ] {
        let blend = Blend::new(&a, &b, &opts).unwrap();
        let first: Vec<Vec<Point>> = times.iter().map(|&t| blend.at(t).unwrap().points).collect();
        let second: Vec<Vec<Point>> = times.iter().map(|&t| blend.at(t).unwrap().points).collect();
        assert_eq!(first, second);
        let fresh = Blend::new(&a, &b, &opts).unwrap();
        assert_eq!(
            fresh.at(0.7495).unwrap().points,
            blend.at(0.7495).unwrap().points
        );
        let other = std::thread::scope(|s| {
            s.spawn(|| {
                times
                    .iter()
                    .rev()
                    .map(|&t| blend.at(t).unwrap().points)
                    .collect::<Vec<_>>()
            })
            .join()
            .unwrap()
        });
        assert!(other.into_iter().rev().eq(first));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Determinism, as a property: for limbs of 20–3 000 vertices, every closure and a few
    /// placements, frames asked for in a random order, again, and as a sequence are the same
    /// bit for bit.
    #[test]
    fn frames_are_the_same_in_any_order_and_in_a_sequence(
        n in 20usize..3000,
        closure in prop::sample::select(vec![Closure::Auto, Closure::EdgeTweak, Closure::Wire]),
        place in 0usize..3,
        count in 3usize..40,
        seed in any::<u64>(),
    ) {
        let (limb, pa, pb) = shapeblend::articulated::timing_limb(n);
        let (a, b) = (
            Ring::new(limb.outline(&pa)).unwrap(),
            Ring::new(limb.outline(&pb)).unwrap(),
        );
        let (anchor, angle_line) = [
            (Anchor::Auto, AngleLine::Auto),
            (Anchor::Centroid, AngleLine::MeanRotation),
            (Anchor::Vertex(0), AngleLine::Edge(0)),
        ][place];
        let opts = BlendOptions { closure, anchor, angle_line, ..BlendOptions::default() };
        let blend = Blend::new(&a, &b, &opts).unwrap();
        let in_order: Vec<_> = blend.sequence(count).map(|f| f.unwrap()).collect();
        // A random order of the same times (a Fisher–Yates shuffle by a small LCG).
        let mut order: Vec<usize> = (0..count).collect();
        let mut x = seed | 1;
        for i in (1..count).rev() {
            x = x.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            order.swap(i, (x >> 33) as usize % (i + 1));
        }
        for &k in &order {
            let f = blend.at(in_order[k].t).unwrap();
            prop_assert_eq!(&f.points, &in_order[k].points);
        }
        let fresh = Blend::new(&a, &b, &opts).unwrap();
        let k = order[0];
        prop_assert_eq!(&fresh.at(in_order[k].t).unwrap().points, &in_order[k].points);
    }
}
