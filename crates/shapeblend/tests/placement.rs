//! Automatic placement (section 3): the rigid part's angle line and the arc anchor path.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};
use proptest::prelude::*;
use shapeblend::articulated::{benchmark_cases, BenchmarkCase, BENCHMARK_TIMES};
use shapeblend::placement::AnchorPath;
use shapeblend::procrustes_rotation;
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, OpenBlend, Polyline, Ring};

fn with(anchor: Anchor, angle_line: AngleLine) -> BlendOptions {
    BlendOptions {
        anchor,
        angle_line,
        ..BlendOptions::default()
    }
}

fn keys(case: &BenchmarkCase) -> (Ring, Ring) {
    (
        Ring::new(case.key_a()).unwrap(),
        Ring::new(case.key_b()).unwrap(),
    )
}

/// Largest vertex distance to the true in-between as it stands (the limb's base joint stays
/// at the origin), relative to the limb length.
fn absolute_error(case: &BenchmarkCase, points: &[Point], t: f64) -> f64 {
    let truth = case.truth(t);
    points
        .iter()
        .zip(&truth)
        .map(|(p, q)| (*p - *q).hypot())
        .fold(0.0, f64::max)
        / case.scale()
}

/// (shape error, absolute error) of a placement at `t`.
fn errors(case: &BenchmarkCase, options: &BlendOptions, t: f64) -> (f64, f64) {
    let (a, b) = keys(case);
    let frame = Blend::new(&a, &b, options).unwrap().at(t).unwrap();
    (
        case.error(&frame.points, t),
        absolute_error(case, &frame.points, t),
    )
}

fn star(n: usize, wobble: f64, phase: f64, centre: Point) -> Vec<Point> {
    (0..n)
        .map(|i| {
            let th = TAU * i as f64 / n as f64;
            let r = 1.0 + wobble * (3.0 * th + phase).sin();
            centre + r * Vec2::from_angle(th)
        })
        .collect()
}

fn rotate(p: Point, angle: f64) -> Point {
    let (s, c) = angle.sin_cos();
    Point::new(c * p.x - s * p.y, s * p.x + c * p.y)
}

#[test]
fn auto_is_within_twice_the_papers_error_on_the_articulated_benchmark() {
    let paper = with(Anchor::Vertex(0), AngleLine::Edge(0));
    let old = with(Anchor::Centroid, AngleLine::MeanRotation);
    let mut better_than_old = 0;
    for case in benchmark_cases() {
        for &t in &BENCHMARK_TIMES {
            let (shape, absolute) = errors(&case, &BlendOptions::default(), t);
            let (paper_shape, paper_absolute) = errors(&case, &paper, t);
            let name = case.name;
            assert!(shape <= 2.0 * paper_shape + 1e-6, "{name} {t}: {shape}");
            assert!(
                absolute <= 2.0 * paper_absolute + 1e-6,
                "{name} {t}: {absolute} vs {paper_absolute}"
            );
            if absolute < 0.5 * errors(&case, &old, t).1 {
                better_than_old += 1;
            }
        }
    }
    // The old default's anchor moved on the chord, 4–21 % of the limb length off.
    assert!(better_than_old >= 40, "{better_than_old}");
}

#[test]
fn pivoting_arms_are_placed_exactly() {
    // Two segments about a fixed base joint: the base cap is rigid and moves on the arc
    // about the origin, exactly the true in-between's motion.
    for case in benchmark_cases()
        .iter()
        .filter(|c| c.name.starts_with("arm2"))
    {
        let (a, b) = keys(case);
        let blend = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
        let part = blend.rigid_part().unwrap();
        assert!(part.vertices(a.len()).any(|k| k == 0), "{part:?}");
        let (anchor, path) = blend.anchor_path().unwrap();
        assert!(matches!(anchor, Anchor::Vertex(_)));
        assert!(path.centre().unwrap().to_vec2().hypot() < 1e-12, "{path:?}");
        for &t in &BENCHMARK_TIMES {
            let frame = blend.at(t).unwrap();
            let e = absolute_error(case, &frame.points, t);
            assert!(e < 1e-6, "{} {t}: {e}", case.name);
        }
    }
}

#[test]
fn keys_are_reproduced() {
    let mut pairs: Vec<(Ring, Ring)> = benchmark_cases().iter().map(keys).collect();
    pairs.push((
        Ring::new(star(40, 0.3, 0.0, Point::ZERO)).unwrap(),
        Ring::new(star(40, 0.2, 1.0, Point::new(2.0, 1.0))).unwrap(),
    ));
    for (a, b) in &pairs {
        let blend = Blend::new(a, b, &BlendOptions::default()).unwrap();
        let size = a.perimeter();
        for (t, key) in [(0.0, a), (1.0, b)] {
            let frame = blend.at(t).unwrap();
            for (p, q) in frame.points.iter().zip(key.points()) {
                assert!((*p - *q).hypot() <= 1e-12 * size, "{t}: {p:?} vs {q:?}");
            }
        }
    }
}

#[test]
fn without_a_rigid_part_auto_is_centroid_and_vertex_fit() {
    let a = Ring::new(star(37, 0.3, 0.0, Point::ZERO)).unwrap();
    let b = Ring::new(star(37, 0.25, 0.9, Point::new(3.0, -1.0))).unwrap();
    let auto = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
    assert_eq!(auto.rigid_part(), None);
    let old = Blend::new(&a, &b, &with(Anchor::Centroid, AngleLine::VertexFit)).unwrap();
    for t in [-0.5, 0.0, 0.3, 0.5, 1.0, 1.7] {
        assert_eq!(auto.at(t).unwrap(), old.at(t).unwrap(), "{t}");
    }
    let auto: Vec<_> = auto.sequence(17).map(|f| f.unwrap()).collect();
    let old: Vec<_> = old.sequence(17).map(|f| f.unwrap()).collect();
    assert_eq!(auto, old);
}

#[test]
fn the_arc_tends_to_the_chord_as_the_rotation_vanishes() {
    // A ring moved by a rotation ε about (4, 0) and a translation: as ε → 0 the frames tend
    // to the translated ring, the anchor path to the chord, without a jump.
    let a = star(23, 0.2, 0.4, Point::ZERO);
    let shift = Vec2::new(1.0, 2.0);
    let moved = |eps: f64| -> Ring {
        let c = Point::new(4.0, 0.0);
        Ring::new(
            a.iter()
                .map(|p| c + rotate(*p - c.to_vec2(), eps).to_vec2() + shift)
                .collect(),
        )
        .unwrap()
    };
    let ra = Ring::new(a.clone()).unwrap();
    let at = |eps: f64, t: f64| {
        Blend::new(&ra, &moved(eps), &BlendOptions::default())
            .unwrap()
            .at(t)
            .unwrap()
            .points
    };
    for t in [0.25, 0.5, 0.9] {
        let still = at(0.0, t);
        for (p, q) in still.iter().zip(&a) {
            assert!((*p - (*q + t * shift)).hypot() < 1e-12, "translation, {t}");
        }
        let mut previous = f64::INFINITY;
        for eps in [1e-2, 1e-4, 1e-6, 1e-9, 1e-12] {
            let gap = at(eps, t)
                .iter()
                .zip(&still)
                .map(|(p, q)| (*p - *q).hypot())
                .fold(0.0, f64::max);
            // Every point moves by at most |ε|·(distance to the centre ≈ 6) along the way.
            assert!(gap <= 10.0 * eps + 1e-12, "{t} {eps}: {gap}");
            assert!(gap <= previous + 1e-12);
            previous = gap;
        }
    }
}

/// Automatic placement of an open polyline is the vertex mean and the vertex fit: the first
/// key's least-squares rotation onto each in-between is `t·ω`.
#[test]
fn open_polylines_are_placed_by_the_vertex_fit() {
    let a = Polyline::new(vec![
        Point::new(0.0, 0.0),
        Point::new(1.0, 0.0),
        Point::new(2.0, 1.0),
        Point::new(2.5, 0.5),
    ])
    .unwrap();
    let b = Polyline::new(vec![
        Point::new(0.0, 1.0),
        Point::new(1.0, 2.0),
        Point::new(1.0, 3.0),
        Point::new(0.2, 3.1),
    ])
    .unwrap();
    let auto = OpenBlend::new(&a, &b, &BlendOptions::default(), 0).unwrap();
    let fit = OpenBlend::new(&a, &b, &with(Anchor::VertexMean, AngleLine::VertexFit), 0).unwrap();
    assert_eq!(auto.straightened(), None);
    let omega = shapeblend::procrustes_rotation(a.points(), b.points());
    for t in [0.0, 0.4, 0.7, 1.0] {
        let frame = auto.at(t).unwrap();
        assert_eq!(frame, fit.at(t).unwrap());
        let turn = shapeblend::procrustes_rotation(a.points(), &frame.points);
        assert!(
            (turn - t * omega).abs() < 1e-12,
            "t = {t}: {turn} vs {}",
            t * omega
        );
        let mean = shapeblend::vertex_mean(&frame.points);
        let expected =
            shapeblend::vertex_mean(a.points()).lerp(shapeblend::vertex_mean(b.points()), t);
        assert!((mean - expected).hypot() < 1e-12, "t = {t}");
    }
    let key = auto.at(1.0).unwrap();
    for (p, q) in key.points.iter().zip(b.points()) {
        assert!((*p - *q).hypot() < 1e-12);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A rigid motion of a ring, or of an open polyline (a stroke), is reproduced at every `t`
    /// by the default placement: the in-between is the key turned by `t·θ` about the motion's
    /// fixed centre (every vertex on its arc).

    /// Any two strokes of one point count, with the default placement: the keys at `t = 0`
    /// and `1` (intrinsic or straightened by the size guard), finite frames between, and
    /// straightened pairs exactly the straight-line blend.
    #[test]
    fn strokes_reproduce_their_keys(
        a in proptest::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 2..30),
        seed in proptest::collection::vec((-50.0f64..50.0, -50.0f64..50.0), 30),
        t in 0.0f64..1.0,
    ) {
        let to_points = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Point::new(x, y)).collect::<Vec<_>>();
        let (pa, pb) = (to_points(&a), to_points(&seed[..a.len()]));
        let (Ok(ka), Ok(kb)) = (Polyline::new(pa.clone()), Polyline::new(pb.clone())) else {
            return Ok(());
        };
        let blend = OpenBlend::new(&ka, &kb, &BlendOptions::default(), 0).unwrap();
        for (s, key) in [(0.0, &pa), (1.0, &pb)] {
            let frame = blend.at(s).unwrap();
            for (p, q) in frame.points.iter().zip(key) {
                prop_assert!((*p - *q).hypot() < 1e-9, "t = {}: {:?} vs {:?}", s, p, q);
            }
        }
        let frame = blend.at(t).unwrap();
        prop_assert!(frame.points.iter().all(|p| p.x.is_finite() && p.y.is_finite()));
        if blend.straightened().is_some() {
            for ((p, qa), qb) in frame.points.iter().zip(&pa).zip(&pb) {
                prop_assert_eq!(*p, qa.lerp(*qb, t));
            }
        }
    }
    #[test]
    fn a_rigid_motion_is_reproduced_on_its_arc(
        n in 3usize..60,
        wobble in 0.0f64..0.4,
        phase in 0.0f64..TAU,
        theta in -3.0f64..3.0,
        dx in -5.0f64..5.0,
        dy in -5.0f64..5.0,
        t in -0.5f64..1.5,
        stroke in proptest::bool::ANY,
    ) {
        let a = if stroke {
            // Two thirds of a star: an open arc of its outline.
            star(n + n / 2, wobble, phase, Point::new(0.5, -0.3))[..n].to_vec()
        } else {
            star(n, wobble, phase, Point::new(0.5, -0.3))
        };
        let b: Vec<Point> = a.iter().map(|p| rotate(*p, theta) + Vec2::new(dx, dy)).collect();
        let frame = if stroke {
            let (pa, pb) = (Polyline::new(a.clone()).unwrap(), Polyline::new(b.clone()).unwrap());
            let blend = OpenBlend::new(&pa, &pb, &BlendOptions::default(), 0).unwrap();
            prop_assert!(blend.straightened().is_none());
            blend.at(t).unwrap()
        } else {
            let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b.clone()).unwrap());
            let blend = Blend::new(&ra, &rb, &BlendOptions::default()).unwrap();
            prop_assert!(blend.rigid_part().is_some());
            blend.at(t).unwrap()
        };
        for ((p, qa), qb) in frame.points.iter().zip(&a).zip(&b) {
            let want = AnchorPath::arc(*qa, *qb, theta).at(t);
            prop_assert!((*p - want).hypot() < 1e-9, "{:?} vs {:?}", p, want);
        }
    }
}

/// Keys whose small edges turn every way: a ring of `n` vertices whose radius zigzags, and the
/// same ring with the zigzag shifted by half a tooth, turned by `omega` and moved.
fn noisy_pair(n: usize, omega: f64) -> (Ring, Ring) {
    let tooth = |phase: f64| -> Vec<Point> {
        (0..n)
            .map(|i| {
                let th = TAU * i as f64 / n as f64;
                let r = 1.0 + 0.3 * (2.0 * th).cos() + 0.08 * ((i as f64 + phase) * 2.1).sin();
                r * Vec2::from_angle(th)
            })
            .map(|v| v.to_point())
            .collect()
    };
    let b: Vec<Point> = tooth(1.5)
        .into_iter()
        .map(|p| rotate(p, omega) + Vec2::new(2.0, 0.5))
        .collect();
    (Ring::new(tooth(0.0)).unwrap(), Ring::new(b).unwrap())
}

#[test]
fn the_vertex_fit_turns_by_t_omega_and_reproduces_the_keys() {
    // The fit's promise: the Procrustes rotation of the first key onto the frame at t is t·ω.
    for omega in [0.0, 0.7, -2.5] {
        let (a, b) = noisy_pair(64, omega);
        let opts = with(Anchor::Centroid, AngleLine::VertexFit);
        let blend = Blend::new(&a, &b, &opts).unwrap();
        let w = procrustes_rotation(a.points(), b.points());
        for t in [0.0, 0.25, 0.5, 0.75, 1.0, 1.3] {
            let frame = blend.at(t).unwrap();
            let turn = procrustes_rotation(a.points(), &frame.points);
            let want = shapeblend::wrap_angle(t * w);
            assert!(
                shapeblend::wrap_angle(turn - want).abs() < 1e-9,
                "ω {omega} t {t}: turned {turn}, want {want}"
            );
        }
        for (t, key) in [(0.0, &a), (1.0, &b)] {
            let frame = blend.at(t).unwrap();
            for (p, q) in frame.points.iter().zip(key.points()) {
                assert!((*p - *q).hypot() < 1e-9, "ω {omega} t {t}: {p:?} vs {q:?}");
            }
        }
    }
}

#[test]
fn the_vertex_fit_moves_a_rigid_ring_rigidly() {
    // A ring turned by 100° about a far point: every frame is the ring turned by t·100°.
    let a = star(29, 0.2, 0.3, Point::ZERO);
    let angle = 100f64.to_radians();
    let pivot = Vec2::new(4.0, 1.0);
    let b: Vec<Point> = a
        .iter()
        .map(|&p| rotate(p - pivot, angle) + pivot)
        .collect();
    let (ra, rb) = (Ring::new(a.clone()).unwrap(), Ring::new(b).unwrap());
    let blend = Blend::new(&ra, &rb, &with(Anchor::Centroid, AngleLine::VertexFit)).unwrap();
    let centroid = |p: &[Point]| Ring::new(p.to_vec()).unwrap().centroid();
    for t in [0.2, 0.5, 0.9] {
        let frame = blend.at(t).unwrap();
        let c = centroid(&frame.points);
        let c0 = centroid(&a);
        for (p, q) in frame.points.iter().zip(&a) {
            let want = rotate((*q - c0).to_point(), t * angle) + c.to_vec2();
            assert!((*p - want).hypot() < 1e-9, "t {t}: {p:?} vs {want:?}");
        }
    }
}

/// The vertex fit, asked for explicitly, places open polylines too (it is their default).
#[test]
fn the_vertex_fit_places_open_polylines() {
    let a = Polyline::new(vec![
        Point::ZERO,
        Point::new(1.0, 0.0),
        Point::new(2.0, 1.0),
    ])
    .unwrap();
    let b = Polyline::new(vec![
        Point::ZERO,
        Point::new(1.0, 1.0),
        Point::new(1.0, 2.0),
    ])
    .unwrap();
    let blend = OpenBlend::new(&a, &b, &with(Anchor::Auto, AngleLine::VertexFit), 0).unwrap();
    let f = blend.at(1.0).unwrap();
    assert!(f
        .points
        .iter()
        .zip(b.points())
        .all(|(p, q)| (*p - *q).hypot() < 1e-12));
}

/// The paper's diver (section 3): with `anchor_gravity` the anchor falls on the parabola
/// `(1 − t)·a_A + t·a_B + ½·g·t·(t − 1)` — the keys at both ends, the second difference of
/// the path the acceleration — while the shape itself blends as before.
#[test]
fn the_divers_anchor_lies_on_its_parabola() {
    let case = benchmark_cases()
        .into_iter()
        .find(|c| c.name == "leg3")
        .expect("a benchmark case");
    let (a, b) = keys(&case);
    let gravity = Vec2::new(0.0, 9.81);
    let plain = with(Anchor::Centroid, AngleLine::MeanRotation);
    let falling = BlendOptions {
        anchor_gravity: Some(gravity),
        ..plain.clone()
    };
    let (bp, bf) = (
        Blend::new(&a, &b, &plain).unwrap(),
        Blend::new(&a, &b, &falling).unwrap(),
    );
    let (ca, cb) = (a.centroid(), b.centroid());
    let size = a
        .points()
        .iter()
        .map(|p| (*p - ca).hypot())
        .fold(0.0, f64::max);
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        let f = bf.at(t).unwrap();
        let centroid = shapeblend::area_centroid(&f.points);
        let want = ca.lerp(cb, t) + gravity * (0.5 * t * (t - 1.0));
        assert!(
            (centroid - want).hypot() < 1e-9 * size,
            "t = {t}: {centroid:?} vs {want:?}"
        );
        // The same shape as without gravity, moved by the parabola's offset.
        let p = bp.at(t).unwrap();
        let shift = gravity * (0.5 * t * (t - 1.0));
        for (q, r) in f.points.iter().zip(&p.points) {
            assert!((*q - (*r + shift)).hypot() < 1e-9 * size, "t = {t}");
        }
    }
    let path = AnchorPath::Parabola {
        from: ca,
        to: cb,
        gravity,
    };
    let h = 1e-3;
    let second = (path.at(0.5 + h) - 2.0 * path.at(0.5).to_vec2() + path.at(0.5 - h).to_vec2())
        .to_vec2()
        / (h * h);
    assert!((second - gravity).hypot() < 1e-6, "{second:?}");
    assert_eq!((path.at(0.0), path.at(1.0)), (ca, cb));
}

/// A contour pair of two different drawings (a large shape matched to a tiny one, as
/// `shapeblend blend` matches the horses of openclipart's `cavallo_architetto_franc_06` and
/// `_07`): its edge-tweak in-betweens fold until their signed area nearly cancels.
fn folding_pair() -> (Ring, Ring) {
    let path = format!(
        "{}/tests/data/cavallo-contour-pair.json",
        env!("CARGO_MANIFEST_DIR")
    );
    let doc: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let ring = |k: usize| {
        let points = doc["contours"][k]
            .as_array()
            .unwrap()
            .iter()
            .map(|p| Point::new(p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
            .collect();
        Ring::new(points).unwrap()
    };
    (ring(0), ring(1))
}

/// Whether `p` lies in the bounding box of both keys, widened by a tenth of its size.
fn near_keys(p: Point, a: &Ring, b: &Ring) -> bool {
    let all = a.points().iter().chain(b.points());
    let (mut lo, mut hi) = (
        Point::new(f64::MAX, f64::MAX),
        Point::new(f64::MIN, f64::MIN),
    );
    for q in all {
        lo = Point::new(lo.x.min(q.x), lo.y.min(q.y));
        hi = Point::new(hi.x.max(q.x), hi.y.max(q.y));
    }
    let pad = 0.1 * (hi - lo).hypot();
    (lo.x - pad..=hi.x + pad).contains(&p.x) && (lo.y - pad..=hi.y + pad).contains(&p.y)
}

#[test]
fn a_straying_centroid_gives_the_anchor_to_the_vertex_mean() {
    let (a, b) = folding_pair();
    let size = a.perimeter().max(b.perimeter());
    // Anchored at the area centroid as asked, an in-between is thrown far off the picture:
    // its centroid (moments over a nearly cancelled area) is far from all its vertices.
    let centroid = Blend::new(&a, &b, &with(Anchor::Centroid, AngleLine::Auto)).unwrap();
    let thrown = centroid.at(0.25).unwrap();
    assert!(!near_keys(shapeblend::vertex_mean(&thrown.points), &a, &b));
    // The default anchor finds no rigid part, sees the centroid stray and takes the vertex
    // mean, on the chord between the keys' vertex means, for the whole blend.
    let blend = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
    let (ma, mb) = (a.vertex_mean(), b.vertex_mean());
    for k in 0..=20 {
        let t = k as f64 / 20.0;
        let f = blend.at(t).unwrap();
        let mean = shapeblend::vertex_mean(&f.points);
        assert!(
            (mean - ma.lerp(mb, t)).hypot() < 1e-9 * size,
            "t = {t}: {mean:?}"
        );
        assert!(f.points.iter().all(|&p| near_keys(p, &a, &b)), "t = {t}");
    }
    // The keys come back.
    for (t, key) in [(0.0, &a), (1.0, &b)] {
        let f = blend.at(t).unwrap();
        for (p, q) in f.points.iter().zip(key.points()) {
            assert!((*p - *q).hypot() < 1e-9 * size, "t = {t}");
        }
    }
}

#[test]
fn a_centroid_that_stays_inside_keeps_the_anchor() {
    // Two lumpy rings of one vertex count, no rigid part: the area centroid moves on the
    // chord, as section 3's centroid anchor does.
    let lumpy = |lobes: f64, phase: f64, scale: f64, at: Vec2| {
        let points = (0..40)
            .map(|k| {
                let th = TAU * k as f64 / 40.0;
                let r = scale * (1.0 + 0.3 * (lobes * th + phase).sin());
                Point::new(r * th.cos(), r * th.sin()) + at
            })
            .collect();
        Ring::new(points).unwrap()
    };
    let a = lumpy(3.0, 0.0, 1.0, Vec2::ZERO);
    let b = lumpy(5.0, 1.0, 1.5, Vec2::new(4.0, 1.0));
    let blend = Blend::new(&a, &b, &BlendOptions::default()).unwrap();
    let (ca, cb) = (a.centroid(), b.centroid());
    for k in 0..=10 {
        let t = k as f64 / 10.0;
        let f = blend.at(t).unwrap();
        let c = shapeblend::area_centroid(&f.points);
        assert!((c - ca.lerp(cb, t)).hypot() < 1e-9, "t = {t}: {c:?}");
    }
}
