//! The wire closure (section 2.2), the automatic choice, and the extra constraints.
//!
//! Expected values come from the geometry (closure, areas and distances measured on the
//! output points, the true in-betweens of articulated limbs) or from the independent edge
//! tweak, never from the wire's own numbers.

use std::f64::consts::TAU;

use kurbo::{Point, Vec2};
use proptest::prelude::*;
use shapeblend::articulated::{benchmark_cases, BenchmarkCase, BENCHMARK_TIMES};
use shapeblend::closure::{
    AutoChoice, Constraint, EdgeTweak, Wire, WireFailure, WireSettings, AUTO_THRESHOLD,
};
use shapeblend::signed_area;
use shapeblend::{Blend, BlendOptions, Closure, Error, IntrinsicForm, Ring};

/// A star-shaped ring: vertex `i` at angle `2πi/n + jitter_i`, radius `radii_i`.
fn star(radii: &[f64], jitter: &[f64]) -> Ring {
    let n = radii.len();
    let pts = (0..n)
        .map(|i| {
            let a = TAU * (i as f64 + jitter[i]) / n as f64;
            Point::new(radii[i] * a.cos(), radii[i] * a.sin())
        })
        .collect();
    Ring::new(pts).expect("a star-shaped polygon is a valid ring")
}

fn rings(case: &BenchmarkCase) -> (Ring, Ring) {
    (
        Ring::new(case.key_a()).expect("benchmark key A is a ring"),
        Ring::new(case.key_b()).expect("benchmark key B is a ring"),
    )
}

fn case(name: &str) -> BenchmarkCase {
    benchmark_cases()
        .into_iter()
        .find(|c| c.name == name)
        .expect("the benchmark has this case")
}

fn options(closure: Closure) -> BlendOptions {
    BlendOptions {
        closure,
        ..BlendOptions::default()
    }
}

/// Largest error against the truth over the benchmark's times.
fn worst_error(case: &BenchmarkCase, opts: &BlendOptions) -> f64 {
    let (a, b) = rings(case);
    let blend = Blend::new(&a, &b, opts).expect("benchmark keys are compatible");
    BENCHMARK_TIMES
        .iter()
        .map(|&t| {
            let f = blend.at(t).expect("benchmark frames close");
            case.error(&f.points, t)
        })
        .fold(0.0, f64::max)
}

/// The inputs of one closure at `t`, computed from the keys here (not by the blend):
/// interpolated lengths and directions, and the key data the wire needs.
struct Problem {
    la: Vec<f64>,
    lb: Vec<f64>,
    rotation: Vec<f64>,
    lbar: Vec<f64>,
    dirs: Vec<Vec2>,
}

fn problem(a: &Ring, b: &Ring, t: f64) -> Problem {
    let (fa, fb) = (IntrinsicForm::new(a), IntrinsicForm::new(b));
    let (da, db) = (fa.directions(), fb.directions());
    // Same turning number (simple counter-clockwise keys): branch of B by the mean rotation.
    let n = a.len();
    let w: f64 = (0..n).map(|i| fa.lengths()[i] + fb.lengths()[i]).sum();
    let rho: f64 = (0..n)
        .map(|i| (fa.lengths()[i] + fb.lengths()[i]) * (db[i] - da[i]))
        .sum::<f64>()
        / w;
    let shift = -TAU * (rho / TAU).round();
    let rotation: Vec<f64> = (0..n).map(|i| db[i] + shift - da[i]).collect();
    let lbar = (0..n)
        .map(|i| fa.lengths()[i] + t * (fb.lengths()[i] - fa.lengths()[i]))
        .collect();
    let dirs = (0..n)
        .map(|i| Vec2::from_angle(da[i] + t * rotation[i]))
        .collect();
    Problem {
        la: fa.lengths().to_vec(),
        lb: fb.lengths().to_vec(),
        rotation,
        lbar,
        dirs,
    }
}

/// Closure gap `|Σ ℓ_i d_i|` of lengths and directions.
fn gap(lengths: &[f64], dirs: &[Vec2]) -> f64 {
    lengths
        .iter()
        .zip(dirs)
        .fold(Vec2::ZERO, |s, (l, d)| s + *l * *d)
        .hypot()
}

/// Wrap into (−π, π].
fn wrap(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r > std::f64::consts::PI {
        r - TAU
    } else {
        r
    }
}

/// The wire objective `Σ s²/c_L + Σ δ²/c_θ` of a closed polygon, with the turn changes
/// measured from the directions.
#[allow(clippy::needless_range_loop)]
fn objective(wire: &Wire, p: &Problem, lengths: &[f64], out: &[Vec2]) -> f64 {
    let n = lengths.len();
    let change = |i: usize| wrap(out[i].angle() - p.dirs[i].angle());
    let mut f = 0.0;
    for i in 0..n {
        let s = lengths[i] - p.lbar[i];
        f += s * s / wire.length_compliance()[i];
        let d = wrap(change(i) - change((i + n - 1) % n));
        let c = wire.angle_compliance()[i];
        if c > 0.0 {
            f += d * d / c;
        } else {
            assert!(d.abs() < 1e-12, "a rigid vertex turned by {d}");
        }
    }
    f
}

#[test]
fn rigid_angles_give_the_edge_tweak() {
    let mut cases: Vec<(Ring, Ring)> = benchmark_cases().iter().map(rings).collect();
    cases.push((
        star(
            &[1.0, 1.3, 0.9, 1.2, 1.1, 0.8],
            &[0.0, 0.1, -0.1, 0.2, 0.0, -0.2],
        ),
        star(
            &[1.2, 0.8, 1.1, 1.0, 1.4, 0.9],
            &[0.1, 0.0, 0.1, -0.1, 0.2, 0.0],
        ),
    ));
    for (a, b) in &cases {
        for t in [0.2, 0.5, 0.8] {
            let p = problem(a, b, t);
            let n = p.lbar.len();
            let wire = Wire::new(&p.la, &p.lb, &p.rotation, f64::INFINITY).expect("valid input");
            assert!(wire.angle_compliance().iter().all(|&c| c == 0.0));
            let (mut lw, mut dw) = (vec![0.0; n], vec![Vec2::ZERO; n]);
            let report = wire
                .close(
                    &p.lbar,
                    &p.dirs,
                    &[],
                    &WireSettings::default(),
                    &mut lw,
                    &mut dw,
                )
                .expect("the rigid wire converges");
            let mut le = vec![0.0; n];
            EdgeTweak::new(&p.la, &p.lb)
                .close(&p.lbar, &p.dirs, &mut le)
                .expect("the edge tweak is regular");
            let perimeter: f64 = p.lbar.iter().sum();
            for i in 0..n {
                assert!(
                    (lw[i] - le[i]).abs() <= 1e-12 * perimeter,
                    "edge {i}: wire {} vs tweak {}",
                    lw[i],
                    le[i]
                );
                assert!(
                    (dw[i] - p.dirs[i]).hypot() <= 1e-15,
                    "direction {i} changed"
                );
            }
            assert_eq!(report.max_angle_change, 0.0);
            // One step solves the linear problem; the second only confirms it.
            assert!(report.iterations <= 2, "{} iterations", report.iterations);
        }
    }
    // And through the blend.
    for c in benchmark_cases() {
        let (a, b) = rings(&c);
        let rigid = BlendOptions {
            bend_weight: f64::INFINITY,
            ..options(Closure::Wire)
        };
        let bw = Blend::new(&a, &b, &rigid).expect("compatible");
        let be = Blend::new(&a, &b, &options(Closure::EdgeTweak)).expect("compatible");
        for t in [0.3, 0.7] {
            let (fw, fe) = (bw.at(t).expect("closes"), be.at(t).expect("closes"));
            assert_eq!(fw.diagnostics.closure, Some(Closure::Wire));
            for (p, q) in fw.points.iter().zip(&fe.points) {
                assert!(
                    (*p - *q).hypot() <= 1e-11 * c.scale(),
                    "{}: {p:?} vs {q:?}",
                    c.name
                );
            }
        }
    }
}

fn ring_strategy() -> impl Strategy<Value = (Vec<f64>, Vec<f64>, Vec<f64>, Vec<f64>, f64, f64)> {
    (4usize..40).prop_flat_map(|n| {
        (
            prop::collection::vec(0.6f64..1.4, n),
            prop::collection::vec(-0.3f64..0.3, n),
            prop::collection::vec(0.6f64..1.4, n),
            prop::collection::vec(-0.3f64..0.3, n),
            0.0f64..1.0,
            prop_oneof![Just(0.3), Just(1.0), Just(3.0)],
        )
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    /// On random star-shaped keys the wire converges, closes to 1e-12 of the perimeter, and
    /// costs no more than the edge tweak's answer (which is a feasible point of its problem).
    #[test]
    fn wire_converges_on_random_rings((ra, ja, rb, jb, t, bw) in ring_strategy()) {
        let (a, b) = (star(&ra, &ja), star(&rb, &jb));
        let p = problem(&a, &b, t);
        let n = p.lbar.len();
        let wire = Wire::new(&p.la, &p.lb, &p.rotation, bw).expect("valid input");
        let (mut lw, mut dw) = (vec![0.0; n], vec![Vec2::ZERO; n]);
        let report = wire
            .close(&p.lbar, &p.dirs, &[], &WireSettings::default(), &mut lw, &mut dw)
            .expect("converges");
        let perimeter: f64 = p.lbar.iter().sum();
        prop_assert!(gap(&lw, &dw) <= 1e-12 * perimeter * 1.0001,
            "gap {} after {} iterations", gap(&lw, &dw), report.iterations);
        let mut le = vec![0.0; n];
        EdgeTweak::new(&p.la, &p.lb).close(&p.lbar, &p.dirs, &mut le).expect("regular");
        let f_wire = objective(&wire, &p, &lw, &dw);
        let f_tweak = objective(&wire, &p, &le, &p.dirs);
        prop_assert!(f_wire <= f_tweak * (1.0 + 1e-9) + 1e-30,
            "wire objective {f_wire} above the edge tweak's {f_tweak}");
        // The free rotation is fixed: the L̄-weighted mean direction change is zero.
        let mean: f64 = (0..n).map(|i| p.lbar[i] * wrap(dw[i].angle() - p.dirs[i].angle())).sum::<f64>()
            / perimeter;
        prop_assert!(mean.abs() < 1e-12, "mean direction change {mean}");
    }

    /// The blend's wire frames do not depend on which vertex is labelled 0.
    #[test]
    fn wire_ignores_the_start_vertex((ra, ja, rb, jb, t, bw) in ring_strategy(), k in 0usize..40) {
        let (a, b) = (star(&ra, &ja), star(&rb, &jb));
        let n = a.len();
        let k = k % n;
        let opts = BlendOptions { bend_weight: bw, ..options(Closure::Wire) };
        let f = Blend::new(&a, &b, &opts).expect("compatible").at(t).expect("closes");
        let g = Blend::new(&a.rotated_start(k), &b.rotated_start(k), &opts)
            .expect("compatible").at(t).expect("closes");
        for i in 0..n {
            let d = (f.points[(i + k) % n] - g.points[i]).hypot();
            prop_assert!(d < 1e-8, "vertex {i} moved by {d}");
        }
    }
}

#[test]
fn area_is_kept_to_1e9() {
    for c in benchmark_cases() {
        let (a, b) = rings(&c);
        for closure in [Closure::Auto, Closure::EdgeTweak, Closure::Wire] {
            let opts = BlendOptions {
                keep_area: true,
                ..options(closure)
            };
            let blend = Blend::new(&a, &b, &opts).expect("compatible");
            for t in [0.25, 0.5, 0.75] {
                let f = blend.at(t).expect("converges");
                assert_eq!(f.diagnostics.closure, Some(Closure::Wire));
                let want = (1.0 - t) * a.signed_area() + t * b.signed_area();
                let got = signed_area(&f.points);
                assert!(
                    (got - want).abs() <= 1e-9 * want.abs(),
                    "{} t={t}: area {got} vs {want}",
                    c.name
                );
            }
        }
    }
}

#[test]
fn area_is_kept_on_a_shape_that_shrinks() {
    // A square blended into a diamond of the same side: the edge tweak keeps every length,
    // the area of the interpolated shape would drop (angles change). The area row fixes it.
    let sq = Ring::new(vec![
        Point::new(0., 0.),
        Point::new(2., 0.),
        Point::new(2., 2.),
        Point::new(0., 2.),
    ])
    .expect("square");
    let rh = Ring::new(vec![
        Point::new(0., 0.),
        Point::new(2., 0.),
        Point::new(3.0, 3f64.sqrt()),
        Point::new(1.0, 3f64.sqrt()),
    ])
    .expect("rhombus");
    let opts = BlendOptions {
        keep_area: true,
        ..BlendOptions::default()
    };
    let f = Blend::new(&sq, &rh, &opts)
        .expect("compatible")
        .at(0.5)
        .expect("converges");
    let want = 0.5 * (4.0 + 2.0 * 3f64.sqrt());
    assert!((signed_area(&f.points) - want).abs() <= 1e-9 * want);
    assert!(f.diagnostics.iterations >= 1);
}

/// Check that `f` has the interpolated distances of `pairs` (and area, if `area`) to 1e-9.
fn check_constraints(
    a: &Ring,
    b: &Ring,
    f: &shapeblend::Frame,
    pairs: &[(usize, usize)],
    area: bool,
    what: &str,
) {
    let t = f.t;
    for &(i, j) in pairs {
        let da = (a.points()[i] - a.points()[j]).hypot();
        let db = (b.points()[i] - b.points()[j]).hypot();
        let want = (1.0 - t) * da + t * db;
        let got = (f.points[i] - f.points[j]).hypot();
        assert!(
            (got - want).abs() <= 1e-9 * want,
            "{what} t={t} ({i},{j}): {got} vs {want}"
        );
    }
    if area {
        let want = (1.0 - t) * a.signed_area() + t * b.signed_area();
        let got = signed_area(&f.points);
        assert!(
            (got - want).abs() <= 1e-9 * want.abs(),
            "{what} t={t}: area {got} vs {want}"
        );
    }
}

#[test]
fn distances_are_kept_to_1e9() {
    for c in benchmark_cases() {
        let (a, b) = rings(&c);
        let n = a.len();
        let pairs = vec![(0, n / 2), (n / 3, (2 * n) / 3 + 1), (n - 1, n / 4)];
        for closure in [Closure::Auto, Closure::EdgeTweak, Closure::Wire] {
            let opts = BlendOptions {
                distances: pairs.clone(),
                ..options(closure)
            };
            let blend = Blend::new(&a, &b, &opts).expect("compatible");
            for t in [0.1, 0.3, 0.6, 0.9] {
                let f = blend.at(t).expect("converges");
                assert_eq!(f.diagnostics.closure, Some(Closure::Wire));
                check_constraints(&a, &b, &f, &pairs, false, c.name);
            }
        }
    }
}

#[test]
fn area_and_distances_together() {
    for name in [
        "leg3",
        "snake6-wave",
        "coil9",
        "stretch3-a",
        "stretch4-c",
        "stretch6-d",
    ] {
        let c = case(name);
        let (a, b) = rings(&c);
        let n = a.len();
        for pairs in [
            vec![(0, n / 2)],
            vec![(0, n / 2), (n / 3, (2 * n) / 3 + 1), (n - 1, n / 4)],
        ] {
            let opts = BlendOptions {
                distances: pairs.clone(),
                keep_area: true,
                ..BlendOptions::default()
            };
            let blend = Blend::new(&a, &b, &opts).expect("compatible");
            for t in [0.1, 0.5, 0.9] {
                let f = blend.at(t).expect("converges");
                check_constraints(&a, &b, &f, &pairs, true, name);
            }
        }
    }
}

/// Six vertices, almost rigid, asked to keep its area and three distances that the true
/// motion does not keep. The constraints fight the stiff edges and the steps crawl (this was a
/// `WireNotConverged` before the exact-penalty line search and the restart from the closed
/// wire); the rows are met to 1e-9 all the same. (`unreachable_constraints_fail_with_a_typed_error`
/// has the rows that cannot be met.)
#[test]
fn heavily_constrained_rigid_arm_meets_every_row() {
    let c = case("arm2-flat");
    let (a, b) = rings(&c);
    let n = a.len();
    let opts = BlendOptions {
        distances: vec![(0, n / 2), (n / 3, (2 * n) / 3 + 1), (n - 1, n / 4)],
        keep_area: true,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&a, &b, &opts).expect("compatible");
    for t in [0.25, 0.5, 0.75] {
        let f = blend.at(t).expect("met");
        assert_eq!(f.diagnostics.closure, Some(Closure::Wire));
        check_constraints(&a, &b, &f, &opts.distances, true, "arm2-flat");
    }
}

#[test]
fn auto_never_loses_to_the_edge_tweak_on_the_benchmark() {
    let mut switched = 0;
    // The closures are compared under the index-free placement (centroid and mean
    // rotation), which follows the wire's bent angles on average; under the default rigid-part
    // placement the in-between is turned by a cap of the limb, and auto must not lose either.
    let index_free = |closure: Closure| BlendOptions {
        closure,
        anchor: shapeblend::Anchor::Centroid,
        angle_line: shapeblend::AngleLine::MeanRotation,
        ..BlendOptions::default()
    };
    for c in benchmark_cases() {
        let (a, b) = rings(&c);
        let by_part = (
            worst_error(&c, &options(Closure::EdgeTweak)),
            worst_error(&c, &BlendOptions::default()),
        );
        assert!(
            by_part.1 <= by_part.0 * (1.0 + 1e-9) + 1e-12,
            "{}: auto {:.3e} worse than edges {:.3e} (rigid-part placement)",
            c.name,
            by_part.1,
            by_part.0
        );
        let edges = worst_error(&c, &index_free(Closure::EdgeTweak));
        let auto = worst_error(&c, &index_free(Closure::Auto));
        assert!(
            auto <= edges * (1.0 + 1e-9) + 1e-12,
            "{}: auto {auto:.3e} worse than edges {edges:.3e}",
            c.name
        );
        let blend = Blend::new(&a, &b, &BlendOptions::default()).expect("compatible");
        let (choice, excess) = blend.auto_choice().expect("auto was asked for");
        if c.name.starts_with("stretch") {
            // The over-stretch cases: auto must switch and win clearly.
            assert_eq!(choice, AutoChoice::UseWire, "{}: excess {excess}", c.name);
            assert!(excess > AUTO_THRESHOLD);
            assert!(
                auto < 0.6 * edges,
                "{}: auto {auto:.3e} vs edges {edges:.3e}",
                c.name
            );
            switched += 1;
        }
        if choice == AutoChoice::KeepEdgeTweak {
            assert_eq!(auto, edges, "{}", c.name);
        }
    }
    assert!(switched >= 4);
}

#[test]
fn the_two_segment_arm_keeps_the_edge_tweak() {
    // The caution of the issue: closing a two-segment arm by swinging the forearm at the
    // elbow is far worse than the edge tweak, which is exact for one joint.
    let c = case("arm2-flat");
    let edges = worst_error(&c, &options(Closure::EdgeTweak));
    let auto = worst_error(&c, &BlendOptions::default());
    assert!(edges < 1e-8, "edge tweak error {edges:.3e}");
    assert_eq!(auto, edges);
    let (a, b) = rings(&c);
    let blend = Blend::new(&a, &b, &BlendOptions::default()).expect("compatible");
    assert_eq!(
        blend.auto_choice().map(|c| c.0),
        Some(AutoChoice::KeepEdgeTweak)
    );
    assert_eq!(blend.effective_closure(), Some(Closure::EdgeTweak));
    let f = blend.at(0.5).expect("closes");
    assert_eq!(f.diagnostics.closure, Some(Closure::EdgeTweak));
    assert_eq!(f.diagnostics.iterations, 0);
}

#[test]
fn over_stretch_is_detected_and_the_wire_bends() {
    let c = case("stretch6-d");
    let (a, b) = rings(&c);
    let blend = Blend::new(&a, &b, &BlendOptions::default()).expect("compatible");
    assert_eq!(blend.effective_closure(), Some(Closure::Wire));
    let f = blend.at(0.5).expect("converges");
    let d = f.diagnostics;
    assert_eq!(d.closure, Some(Closure::Wire));
    assert!(d.iterations >= 2);
    assert!(
        d.max_angle_change > 1e-3,
        "angle change {}",
        d.max_angle_change
    );
    assert!(d.max_length_change > 0.0);
    assert!(!d.wire_failed);
    // Its lengths stay closer to the key range than the edge tweak's.
    let e = Blend::new(&a, &b, &options(Closure::EdgeTweak))
        .expect("compatible")
        .at(0.5)
        .expect("closes");
    assert!(d.max_relative_tweak < e.diagnostics.max_relative_tweak);
}

#[test]
fn non_convergence_is_an_error() {
    let c = case("stretch3-a");
    let (a, b) = rings(&c);
    let opts = BlendOptions {
        wire_max_iterations: 1,
        ..options(Closure::Wire)
    };
    let err = Blend::new(&a, &b, &opts)
        .expect("compatible")
        .at(0.5)
        .expect_err("one step is not enough");
    assert!(
        matches!(
            err,
            Error::WireNotConverged {
                contour: 0,
                iterations: 1,
                ..
            }
        ),
        "{err:?}"
    );
    assert!(err.to_string().contains("did not converge"));
    // Auto keeps the edge tweak's frame and says so.
    let auto = BlendOptions {
        wire_max_iterations: 1,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&a, &b, &auto).expect("compatible");
    let f = blend.at(0.5).expect("falls back");
    assert!(f.diagnostics.wire_failed);
    assert_eq!(f.diagnostics.closure, Some(Closure::EdgeTweak));
    assert!(f.diagnostics.warning().is_some());
    let e = Blend::new(&a, &b, &options(Closure::EdgeTweak))
        .expect("compatible")
        .at(0.5)
        .expect("closes");
    // The same frame, to rounding: an explicit edge tweak takes the lane kernel, auto's
    // fallback the plain path, whose sums round in another order.
    let size = e
        .points
        .iter()
        .map(|p| p.to_vec2().hypot())
        .fold(0.0, f64::max);
    for (p, q) in f.points.iter().zip(&e.points) {
        assert!((*p - *q).hypot() <= 1e-13 * size, "{p:?} vs {q:?}");
    }
}

#[test]
fn unreachable_constraints_fail_with_a_typed_error() {
    // A unit square cannot have a diagonal 100 times its perimeter.
    let (la, lb) = ([1.0; 4], [1.0, 1.5, 1.0, 1.5]);
    let wire = Wire::new(&la, &lb, &[0.0, 0.1, 0.0, -0.1], 1.0).expect("valid");
    let dirs: Vec<Vec2> = (0..4)
        .map(|i| Vec2::from_angle(0.25 * TAU * i as f64))
        .collect();
    let (mut l, mut d) = (vec![0.0; 4], vec![Vec2::ZERO; 4]);
    let far = [Constraint::Distance {
        i: 0,
        j: 2,
        target: 400.0,
    }];
    let r = wire.close(
        &[1.0; 4],
        &dirs,
        &far,
        &WireSettings::default(),
        &mut l,
        &mut d,
    );
    assert!(
        matches!(
            r,
            Err(WireFailure::NotConverged { .. } | WireFailure::Singular { .. })
        ),
        "{r:?}"
    );
    // Two copies of the same distance make the k × k system singular.
    let twice = [
        Constraint::Distance {
            i: 0,
            j: 2,
            target: 1.5,
        },
        Constraint::Distance {
            i: 2,
            j: 0,
            target: 1.5,
        },
    ];
    let r = wire.close(
        &[1.0; 4],
        &dirs,
        &twice,
        &WireSettings::default(),
        &mut l,
        &mut d,
    );
    assert_eq!(r, Err(WireFailure::Singular { iteration: 0 }));
    let bad = [Constraint::Distance {
        i: 1,
        j: 1,
        target: 1.0,
    }];
    let r = wire.close(
        &[1.0; 4],
        &dirs,
        &bad,
        &WireSettings::default(),
        &mut l,
        &mut d,
    );
    assert_eq!(r, Err(WireFailure::BadConstraint { index: 0 }));
}

#[test]
fn options_are_validated() {
    let c = case("leg3");
    let (a, b) = rings(&c);
    for bw in [0.0, -1.0, f64::NAN] {
        let opts = BlendOptions {
            bend_weight: bw,
            ..BlendOptions::default()
        };
        assert!(matches!(
            Blend::new(&a, &b, &opts),
            Err(Error::InvalidOption(_))
        ));
    }
    let opts = BlendOptions {
        distances: vec![(0, a.len())],
        ..BlendOptions::default()
    };
    assert!(matches!(
        Blend::new(&a, &b, &opts),
        Err(Error::IndexOutOfRange {
            what: "distance vertex",
            ..
        })
    ));
    let opts = BlendOptions {
        distances: vec![(3, 3)],
        ..BlendOptions::default()
    };
    assert!(matches!(
        Blend::new(&a, &b, &opts),
        Err(Error::InvalidOption(_))
    ));
    let opts = BlendOptions {
        auto_threshold: -0.1,
        ..BlendOptions::default()
    };
    assert!(matches!(
        Blend::new(&a, &b, &opts),
        Err(Error::InvalidOption(_))
    ));
}

#[test]
fn benchmark_limbs_are_valid_throughout() {
    let cases = benchmark_cases();
    assert!(cases.len() >= 10);
    for c in &cases {
        for k in 0..=20 {
            let t = k as f64 / 20.0;
            let pose = c.a.lerp(&c.b, t);
            assert!(c.limb.is_valid(&pose), "{} at t = {t}", c.name);
            let ring = Ring::new(c.limb.outline(&pose)).expect("a valid ring");
            assert!(ring.signed_area() > 0.0);
        }
    }
}

#[test]
fn wire_frames_reach_the_keys() {
    // At t = 0 and 1 the interpolated polygon is a key and already closed: no step, the key.
    let c = case("stretch4-c");
    let (a, b) = rings(&c);
    let blend = Blend::new(&a, &b, &options(Closure::Wire)).expect("compatible");
    for t in [0.0, 1.0] {
        let f = blend.at(t).expect("closes");
        assert_eq!(f.diagnostics.iterations, 0);
        assert!(c.error(&f.points, t) < 1e-12, "t = {t}");
    }
}

/// The case `wire_converges_on_random_rings` once shrank to (its seed is kept in
/// `wire.proptest-regressions`): two four-vertex stars where one soft edge (compliance 1,
/// the others below 0.01) meets two soft vertices. From the interpolated polygon the wire's
/// energy is concave along a turn of edge 2 (the straight wire buckles), and the equilibrium
/// lies far down a shallow valley: edge 3 shortens by 0.19, edge 2 turns by 0.15 rad. The
/// solver used to crawl along it and stop after 60 steps with `NotConverged`.
#[test]
fn wire_reaches_the_equilibrium_of_four_vertex_stars_that_buckle() {
    let ra = [
        1.00235519332497,
        1.0826127819130904,
        1.077719527993027,
        1.1505264555569876,
    ];
    let ja = [
        0.11895670538623385,
        0.23727654190176523,
        -0.09874950407820557,
        0.010657822038382574,
    ];
    let rb = [
        0.9050969482419366,
        1.0564370644238366,
        1.1941841562086992,
        0.7043825878948347,
    ];
    let jb = [
        -0.14759531675116505,
        0.14949955720586,
        -0.16735835181137235,
        0.2632535154126082,
    ];
    let (t, bw) = (0.45327001611489365, 1.0);
    let (a, b) = (star(&ra, &ja), star(&rb, &jb));
    let p = problem(&a, &b, t);
    let n = p.lbar.len();
    let wire = Wire::new(&p.la, &p.lb, &p.rotation, bw).expect("valid input");
    let (mut lw, mut dw) = (vec![0.0; n], vec![Vec2::ZERO; n]);
    let report = wire
        .close(
            &p.lbar,
            &p.dirs,
            &[],
            &WireSettings::default(),
            &mut lw,
            &mut dw,
        )
        .expect("converges");
    assert!(report.iterations <= 20, "{} iterations", report.iterations);
    let perimeter: f64 = p.lbar.iter().sum();
    assert!(gap(&lw, &dw) <= 1e-12 * perimeter, "gap {}", gap(&lw, &dw));
    let tweak = EdgeTweak::new(&p.la, &p.lb);
    let mut le = vec![0.0; n];
    tweak.close(&p.lbar, &p.dirs, &mut le).expect("regular");
    let f_wire = objective(&wire, &p, &lw, &dw);
    let f_tweak = objective(&wire, &p, &le, &p.dirs);
    assert!(
        f_wire <= f_tweak,
        "wire {f_wire} above the edge tweak's {f_tweak}"
    );
    // An equilibrium, not just a cheaper closed polygon: turning any one edge a little and
    // closing again by the lengths alone (the edge tweak, whose weights are proportional to
    // the wire's length compliances) costs more.
    for i in 0..n {
        for h in [-1e-4, 1e-4] {
            let mut d = dw.clone();
            d[i] = Vec2::from_angle(d[i].angle() + h);
            let mut l = vec![0.0; n];
            tweak.close(&p.lbar, &d, &mut l).expect("regular");
            let f = objective(&wire, &p, &l, &d);
            assert!(f > f_wire, "turning edge {i} by {h}: {f} below {f_wire}");
        }
    }
}
