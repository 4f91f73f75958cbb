//! The rotation field (`shapeblend::rotation_field`): shape change between two drawings is
//! blended like straight paths, rotation of parts as the paper blends it.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};
use shapeblend::articulated::benchmark_cases;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Ring};

/// A five-pointed star's outline (sharp corners: the shape of drawings whose corners two keys
/// do not share) at arc parameter `u` (one turn per unit; straight between corners).
fn blob(u: f64) -> Point {
    let corner = |k: usize| {
        let th = TAU * k as f64 / 10.0;
        let r = if k.is_multiple_of(2) { 1.0 } else { 0.45 };
        Vec2::new(r * th.cos(), r * th.sin())
    };
    let x = u.rem_euclid(1.0) * 10.0;
    let k = (x.floor() as usize).min(9);
    let f = x - k as f64;
    (corner(k) + f * (corner((k + 1) % 10) - corner(k))).to_point()
}

/// The blob sampled at `n` parameters jittered by up to `jitter` of the spacing (a fixed
/// pseudo-random pattern per `seed`), turned by `angle` about the origin.
fn sampled(n: usize, jitter: f64, seed: f64, angle: f64) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let u = (i as f64 + jitter * (seed * (i as f64 + 1.0)).sin()) / n as f64;
            let p = blob(u).to_vec2();
            let (s, c) = angle.sin_cos();
            Point::new(c * p.x - s * p.y, s * p.x + c * p.y)
        })
        .collect()
}

fn options(window: f64) -> BlendOptions {
    BlendOptions {
        anchor: Anchor::Centroid,
        angle_line: AngleLine::VertexFit,
        rotation_window: window,
        ..BlendOptions::default()
    }
}

/// Largest distance from a vertex of `points` (moved to put its vertex mean at the origin) to
/// the blob turned by `angle` (densely sampled, also centred).
fn off_outline(points: &[Point], angle: f64) -> f64 {
    let truth: Vec<Point> = (0..4000).map(|k| blob(k as f64 / 4000.0)).collect();
    let mean = |p: &[Point]| p.iter().fold(Vec2::ZERO, |s, q| s + q.to_vec2()) / p.len() as f64;
    let (ct, cp) = (mean(&truth), mean(points));
    let (s, c) = angle.sin_cos();
    let truth: Vec<Point> = truth
        .iter()
        .map(|p| {
            let v = *p - ct;
            Point::new(c * v.x - s * v.y, s * v.x + c * v.y)
        })
        .collect();
    points
        .iter()
        .map(|p| {
            let q = (p.to_vec2() - cp).to_point();
            truth
                .iter()
                .map(|t| (*t - q).hypot())
                .fold(f64::INFINITY, f64::min)
        })
        .fold(0.0, f64::max)
}

#[test]
fn two_samplings_of_one_outline_blend_nearer_the_outline() {
    // The same star drawn twice with other vertices (its corners cut differently: jittered by
    // up to 45 % of the spacing), the second turned by 50°: the in-between at t = ½ should be
    // the star turned by 25°. The paper interpolates the jumps of direction between corner
    // and cut as rotations; the field blends them as shape.
    let angle = 50f64.to_radians();
    let (mut sum_with, mut sum_without) = (0.0, 0.0);
    for (n, seeds) in [(48, (1.7, 2.9)), (40, (0.3, 4.1)), (64, (2.2, 5.5))] {
        let a = Ring::new(sampled(n, 0.45, seeds.0, 0.0)).unwrap();
        let b = Ring::new(sampled(n, 0.45, seeds.1, angle)).unwrap();
        let with = Blend::new(&a, &b, &options(0.06)).unwrap();
        let without = Blend::new(&a, &b, &options(0.0)).unwrap();
        let e_with = off_outline(&with.at(0.5).unwrap().points, 0.5 * angle);
        let e_without = off_outline(&without.at(0.5).unwrap().points, 0.5 * angle);
        eprintln!("{n} vertices: field {e_with:.4}, paper {e_without:.4}");
        (sum_with, sum_without) = (sum_with + e_with, sum_without + e_without);
        // Both reproduce the keys.
        for blend in [&with, &without] {
            for (t, key) in [(0.0, &a), (1.0, &b)] {
                let frame = blend.at(t).unwrap();
                for (p, q) in frame.points.iter().zip(key.points()) {
                    assert!((*p - *q).hypot() < 1e-9, "t {t}: {p:?} vs {q:?}");
                }
            }
        }
    }
    assert!(
        sum_with < 0.9 * sum_without,
        "field {sum_with:.4} vs paper {sum_without:.4}"
    );
}

#[test]
fn articulated_keys_blend_exactly_as_the_paper_blends_them() {
    // Rigid segments: the rotation is one angle per part and the median keeps its steps, so
    // no edge has a shape turn and every frame is the paper's, bit for bit. (The stretching
    // cases are left out: a part shorter than the window, like the 3 % side of a stretched
    // segment in `stretch3-b`, reads as shape change there.)
    for case in benchmark_cases()
        .into_iter()
        .filter(|c| !c.name.starts_with("stretch"))
    {
        let (a, b) = (
            Ring::new(case.key_a()).unwrap(),
            Ring::new(case.key_b()).unwrap(),
        );
        let field = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
        let paper = Blend::new(
            &a,
            &b,
            &BlendOptions {
                rotation_window: 0.0,
                ..BlendOptions::default()
            },
        )
        .unwrap();
        for t in [0.25, 0.5, 0.75] {
            assert_eq!(
                field.at(t).unwrap().points,
                paper.at(t).unwrap().points,
                "{} t {t}",
                case.name
            );
        }
    }
}

#[test]
fn a_window_outside_its_range_is_refused() {
    let a = Ring::new(sampled(12, 0.0, 1.0, 0.0)).unwrap();
    for w in [-0.1, 0.6, f64::NAN] {
        let err = Blend::new(&a, &a, &options(w)).unwrap_err();
        assert!(err.to_string().contains("rotation window"), "{err}");
    }
}

#[test]
fn frames_with_shape_turns_are_a_function_of_t() {
    // The plain path computes these frames (the lane kernel interpolates eq. 3–5 only): a
    // sequence, a reused scratch and single frames agree bit for bit, in any order.
    let a = Ring::new(sampled(40, 0.45, 0.3, 0.0)).unwrap();
    let b = Ring::new(sampled(40, 0.45, 4.1, 0.8)).unwrap();
    let blend = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
    let times: Vec<f64> = shapeblend::frame_times(9).collect();
    let sequence: Vec<Vec<Point>> = blend.sequence(9).map(|f| f.unwrap().points).collect();
    for (k, t) in times.iter().enumerate().rev() {
        assert_eq!(blend.at(*t).unwrap().points, sequence[k], "t {t}");
    }
    let mut scratch = shapeblend::Scratch::default();
    let mut out = vec![Point::ZERO; 40];
    for (k, t) in times.iter().enumerate() {
        blend.at_into_slice(*t, &mut scratch, &mut out).unwrap();
        assert_eq!(out, sequence[k], "t {t}");
    }
}
