//! Blends through more than two keys (`KeySequence`): the keys reproduced at their times, a
//! C¹ motion through the middle key, no overshoot of lengths, rigid motion kept rigid, and
//! exactly `Blend` for two keys.

use kurbo::{Affine, Point};
use shapeblend::articulated::{Limb, Pose};
use shapeblend::correspond::{correspond_keys, CorrespondOptions};
use shapeblend::{Blend, BlendOptions, KeySequence, Method, Ring};

/// Three poses of a two-joint limb: straight, bent, bent back and turned.
fn limb_keys() -> (Limb, Vec<Ring>) {
    let limb = Limb::new(vec![2.0, 1.5, 1.0], 0.4);
    let poses = [
        Pose {
            base: 0.0,
            joints: vec![0.0, 0.0],
        },
        Pose {
            base: 0.5,
            joints: vec![0.9, 0.6],
        },
        Pose {
            base: 1.3,
            joints: vec![0.2, -0.5],
        },
    ];
    let rings = poses
        .iter()
        .map(|p| Ring::new(limb.outline(p)).unwrap())
        .collect();
    (limb, rings)
}

fn size(r: &Ring) -> f64 {
    let p = r.points();
    let (mut lo, mut hi) = (p[0], p[0]);
    for q in p {
        lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
        hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
    }
    (hi - lo).hypot()
}

#[test]
fn the_frames_at_the_key_times_are_the_keys() {
    let (_, keys) = limb_keys();
    let times = [0.0, 0.4, 1.0];
    let seq = KeySequence::new(&keys, &times, &BlendOptions::default()).unwrap();
    for (key, &t) in keys.iter().zip(&times) {
        let f = seq.at(t).unwrap();
        let tol = 1e-9 * size(key);
        for (p, q) in f.points.iter().zip(key.points()) {
            assert!(p.distance(*q) <= tol, "t = {t}: {p:?} vs {q:?}");
        }
    }
}

/// Finite differences of every vertex from both sides of the middle key agree (to `O(h)`):
/// the motion is C¹ there. Straight vertex paths between the keys have a corner there, for
/// contrast, that the same measure sees.
#[test]
fn the_motion_is_c1_through_the_middle_key() {
    let (_, keys) = limb_keys();
    let times = [0.0, 0.4, 1.0];
    let jump = |options: &BlendOptions| -> f64 {
        let seq = KeySequence::new(&keys, &times, options).unwrap();
        let h = 1e-5;
        let (before, at, after) = (
            seq.at(0.4 - h).unwrap().points,
            seq.at(0.4).unwrap().points,
            seq.at(0.4 + h).unwrap().points,
        );
        let mut worst = 0.0_f64;
        for i in 0..at.len() {
            let left = (at[i] - before[i]) / h;
            let right = (after[i] - at[i]) / h;
            worst = worst.max((right - left).hypot());
        }
        worst / size(&keys[1])
    };
    let intrinsic = jump(&BlendOptions::default());
    let linear = jump(&BlendOptions {
        method: Method::Linear,
        ..BlendOptions::default()
    });
    eprintln!("jump of velocity at the middle key: intrinsic {intrinsic:e}, linear {linear:e}");
    // Measured 1.04e-4 (the second derivative times h, per unit of size) against 2.32 for the
    // straight paths' corner (2026-12-22; `cargo test -p shapeblend --test key_sequence
    // the_motion_is_c1 -- --nocapture` prints them).
    assert!(intrinsic < 1e-3, "intrinsic jump of velocity {intrinsic:e}");
    assert!(linear > 0.5, "linear jump of velocity {linear:e}");
}

/// A side that is long, very short, then long again: a spline that overshoots (Catmull–Rom
/// would) goes below zero near the short key; the monotone spline stays within the keys'
/// lengths, so the interpolated lengths stay positive.
#[test]
fn lengths_do_not_overshoot_into_negative_values() {
    let ring = |w: f64| {
        Ring::new(vec![
            Point::new(0.0, 0.0),
            Point::new(4.0, 0.0),
            Point::new(4.0, w),
            Point::new(0.0, w),
        ])
        .unwrap()
    };
    let keys = [ring(3.0), ring(0.01), ring(3.0), ring(2.9)];
    let times = [0.0, 0.1, 0.9, 1.0];
    let seq = KeySequence::new(&keys, &times, &BlendOptions::default()).unwrap();
    for k in 0..=200 {
        let t = k as f64 / 200.0;
        let f = seq.at(t).unwrap();
        assert_eq!(f.diagnostics.non_positive_edges, 0, "t = {t}");
        let w = (f.points[2] - f.points[1]).hypot();
        assert!(
            (0.01 - 1e-12..=3.0 + 1e-12).contains(&w),
            "t = {t}: width {w}"
        );
    }
}

#[test]
fn rigid_motion_stays_rigid() {
    let bar: Vec<Point> = [(0., 0.), (4., 0.), (4., 1.), (2., 1.5), (0., 1.)]
        .map(|(x, y)| Point::new(x, y))
        .to_vec();
    let turned = |a: f64, dx: f64| {
        let m = Affine::translate((dx, 0.5 * dx)) * Affine::rotate(a);
        Ring::new(bar.iter().map(|&p| m * p).collect()).unwrap()
    };
    let keys = [turned(0.0, 0.0), turned(1.2, 3.0), turned(2.0, 4.0)];
    let seq = KeySequence::new(&keys, &[0.0, 0.5, 1.0], &BlendOptions::default()).unwrap();
    let edges = |p: &[Point]| -> Vec<f64> {
        (0..p.len())
            .map(|i| (p[(i + 1) % p.len()] - p[i]).hypot())
            .collect()
    };
    let want = edges(&bar);
    for k in 0..=20 {
        let f = seq.at(k as f64 / 20.0).unwrap();
        for (a, b) in edges(&f.points).iter().zip(&want) {
            assert!((a - b).abs() < 1e-9, "t = {}: {a} vs {b}", k as f64 / 20.0);
        }
    }
}

#[test]
fn two_keys_are_the_pair_blend() {
    let (_, keys) = limb_keys();
    let options = BlendOptions::default();
    let seq = KeySequence::new(&keys[..2], &[1.0, 3.0], &options).unwrap();
    let blend = Blend::new(&keys[0], &keys[1], &options).unwrap();
    // Times whose local parameter is exact in binary.
    for k in 0..=8 {
        let u = k as f64 / 8.0;
        let f = seq.at(1.0 + 2.0 * u).unwrap();
        assert_eq!(f.points, blend.at(u).unwrap().points, "u = {u}");
    }
}

/// Keys with different vertex counts and starts: `correspond_keys` gives them one structure,
/// and the sequence through them reproduces each key's outline at its time.
#[test]
fn differently_sampled_keys_get_one_structure() {
    let (_, keys) = limb_keys();
    let resample = |r: &Ring, every: usize, shift: usize| -> Vec<Point> {
        let p = r.points();
        let n = p.len();
        let mut out = Vec::new();
        for k in 0..n {
            let (a, b) = (p[(k + shift) % n], p[(k + shift + 1) % n]);
            out.push(a);
            if k % every == 0 {
                out.push(a.lerp(b, 0.5));
            }
        }
        out
    };
    let inputs = vec![
        keys[0].points().to_vec(),
        resample(&keys[1], 3, 5),
        resample(&keys[2], 2, 11),
    ];
    let rings = correspond_keys(&inputs, &CorrespondOptions::default()).unwrap();
    let rings: Vec<Ring> = rings.into_iter().map(|r| Ring::new(r).unwrap()).collect();
    let times = [0.0, 0.5, 1.0];
    let seq = KeySequence::new(&rings, &times, &BlendOptions::default()).unwrap();
    for (k, &t) in times.iter().enumerate() {
        let f = seq.at(t).unwrap();
        for (p, q) in f.points.iter().zip(rings[k].points()) {
            assert!(p.distance(*q) < 1e-9 * size(&rings[k]), "key {k}");
        }
    }
    // Between the keys the in-between stays a limb: no folds.
    for j in 0..=20 {
        let f = seq.at(j as f64 / 20.0).unwrap();
        assert_eq!(f.diagnostics.non_positive_edges, 0);
    }
}

/// Whole extra turns per segment: the outline spins once more in the first segment only, and
/// still passes through every key.
#[test]
fn segments_take_their_own_whole_turns() {
    let bar: Vec<Point> = [(0., 0.), (4., 0.), (4., 1.), (2., 1.5), (0., 1.)]
        .map(|(x, y)| Point::new(x, y))
        .to_vec();
    let turned = |a: f64| Ring::new(bar.iter().map(|&p| Affine::rotate(a) * p).collect()).unwrap();
    let keys = [turned(0.0), turned(0.5), turned(1.0)];
    let times = [0.0, 0.5, 1.0];
    let seq = KeySequence::with_turns(&keys, &times, &BlendOptions::default(), &[1, 0], 0).unwrap();
    for (key, &t) in keys.iter().zip(&times) {
        for (p, q) in seq.at(t).unwrap().points.iter().zip(key.points()) {
            assert!(p.distance(*q) < 1e-9, "t = {t}");
        }
    }
    // The direction of edge 0, followed through the frames: it turns by 0.5 + 2π in the first
    // segment and by 0.5 in the second.
    let angle = |t: f64| {
        let p = seq.at(t).unwrap().points;
        (p[1] - p[0]).atan2()
    };
    let mut turned_by = [0.0, 0.0];
    for (s, range) in [(0, (0.0, 0.5)), (1, (0.5, 1.0))] {
        let mut previous = angle(range.0);
        for j in 1..=200 {
            let a = angle(range.0 + (range.1 - range.0) * j as f64 / 200.0);
            let mut d = a - previous;
            d -= std::f64::consts::TAU * (d / std::f64::consts::TAU).round();
            turned_by[s] += d;
            previous = a;
        }
    }
    let tau = std::f64::consts::TAU;
    assert!((turned_by[0] - (0.5 + tau)).abs() < 1e-9, "{turned_by:?}");
    assert!((turned_by[1] - 0.5).abs() < 1e-9, "{turned_by:?}");
    // One count per segment, or refused.
    assert!(KeySequence::with_turns(&keys, &times, &BlendOptions::default(), &[1], 0).is_err());
}

/// Open polylines through three keys: the keys at their times, no closure (lengths stay the
/// interpolated ones), and two keys are exactly `OpenBlend`.
#[test]
fn strokes_move_through_their_keys() {
    use shapeblend::{OpenBlend, Polyline};
    let stroke = |a: f64, bend: f64| {
        let m = Affine::rotate(a);
        Polyline::new(vec![
            m * Point::new(0.0, 0.0),
            m * Point::new(3.0, 0.0),
            m * (Point::new(3.0, 0.0) + 2.0 * kurbo::Vec2::from_angle(bend)),
        ])
        .unwrap()
    };
    let keys = [stroke(0.0, 0.0), stroke(0.4, 1.0), stroke(1.2, 0.3)];
    let times = [0.0, 0.3, 1.0];
    let options = BlendOptions {
        anchor: shapeblend::Anchor::Vertex(0),
        ..BlendOptions::default()
    };
    let seq = KeySequence::open(&keys, &times, &options, &[0, 0], 0).unwrap();
    assert_eq!(seq.len(), 3);
    for (key, &t) in keys.iter().zip(&times) {
        for (p, q) in seq.at(t).unwrap().points.iter().zip(key.points()) {
            assert!(p.distance(*q) < 1e-12, "t = {t}");
        }
    }
    for k in 0..=20 {
        let p = seq.at(k as f64 / 20.0).unwrap().points;
        assert!(((p[1] - p[0]).hypot() - 3.0).abs() < 1e-12);
        assert!(((p[2] - p[1]).hypot() - 2.0).abs() < 1e-12);
    }
    let pair = KeySequence::open(&keys[..2], &[0.0, 1.0], &options, &[0], 0).unwrap();
    let blend = OpenBlend::new(&keys[0], &keys[1], &options, 0).unwrap();
    for k in 0..=8 {
        let u = k as f64 / 8.0;
        assert_eq!(pair.at(u).unwrap().points, blend.at(u).unwrap().points);
    }
}

/// Strokes through three keys, as two keys place them: a zigzag hatching, a smooth stroke
/// and the zigzag again, all lying level, are turned by the vertex fit, so no frame turns
/// outside the keys' own range; and a tick matched to a loop and back, which would unroll far
/// beyond both, moves on straight lines through the keys.
#[test]
fn strokes_through_keys_keep_their_orientation_and_size() {
    use shapeblend::{procrustes_rotation, Polyline};
    // A sawtooth: long teeth rising by 30°, short ones falling steeply; its chord lies level.
    let mut zigzag = vec![Point::ZERO];
    for k in 0..10 {
        let last = zigzag[zigzag.len() - 1];
        let (len, angle) = if k % 2 == 0 {
            (2.0, 30f64)
        } else {
            (
                2.0 * 30f64.to_radians().sin() / 80f64.to_radians().sin(),
                -80.0,
            )
        };
        zigzag.push(last + len * kurbo::Vec2::from_angle(angle.to_radians()));
    }
    let smooth: Vec<Point> = (0..11).map(|k| Point::new(1.5 * k as f64, 0.0)).collect();
    let keys = [zigzag.clone(), smooth, zigzag].map(|p| Polyline::new(p).unwrap());
    let times = [0.0, 0.5, 1.0];
    let options = BlendOptions {
        anchor: shapeblend::Anchor::Vertex(0),
        ..BlendOptions::default()
    };
    let seq = KeySequence::open(&keys, &times, &options, &[0, 0], 0).unwrap();
    assert_eq!(seq.straightened(), None);
    let omegas: Vec<f64> = keys
        .iter()
        .map(|k| procrustes_rotation(keys[0].points(), k.points()))
        .collect();
    let (lo, hi) = omegas
        .iter()
        .fold((f64::MAX, f64::MIN), |(l, h), &w| (l.min(w), h.max(w)));
    for k in 0..=40 {
        let tau = k as f64 / 40.0;
        let frame = seq.at(tau).unwrap().points;
        let turn = procrustes_rotation(keys[0].points(), &frame);
        assert!(
            turn >= lo - 1e-9 && turn <= hi + 1e-9,
            "τ = {tau}: {turn} outside [{lo}, {hi}]"
        );
    }
    // The mean edge rotation (the splines' own directions) turns it away from both.
    let mean = BlendOptions {
        angle_line: shapeblend::AngleLine::MeanRotation,
        ..options.clone()
    };
    let swung = KeySequence::open(&keys, &times, &mean, &[0, 0], 0).unwrap();
    let far = (0..=40)
        .map(|k| procrustes_rotation(keys[0].points(), &swung.at(k as f64 / 40.0).unwrap().points))
        .fold(0.0f64, |m, w| m.max((w - w.clamp(lo, hi)).abs()));
    assert!(far > 0.05, "{far}");

    let tick: Vec<Point> = (0..30).map(|k| Point::new(0.1 * k as f64, 0.0)).collect();
    let lap: Vec<Point> = (0..30)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 29.0;
            Point::new(8.0 * a.cos(), 8.0 * a.sin())
        })
        .collect();
    let keys = [tick.clone(), lap, tick].map(|p| Polyline::new(p).unwrap());
    let seq = KeySequence::open(&keys, &times, &options, &[0, 0], 0).unwrap();
    assert!(seq
        .straightened()
        .is_some_and(|r| r > shapeblend::SIZE_GUARD.1));
    for k in 0..=10 {
        let u = k as f64 / 10.0;
        let (a, b) = if u <= 0.5 {
            (&keys[0], &keys[1])
        } else {
            (&keys[1], &keys[2])
        };
        let v = if u <= 0.5 { 2.0 * u } else { 2.0 * u - 1.0 };
        for ((p, qa), qb) in seq
            .at(u)
            .unwrap()
            .points
            .iter()
            .zip(a.points())
            .zip(b.points())
        {
            assert!(p.distance(qa.lerp(*qb, v)) < 1e-12, "τ = {u}");
        }
    }
}
