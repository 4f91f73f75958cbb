//! The least-work correspondence on articulated limbs, whose true correspondence is known
//! (`tests/common/limbs.rs`; the full table: `examples/limb_correspondence.rs`). The floors are
//! below the figures measured on 2026-12-13 (in `correspond/LIMBS.md`), not derived from the
//! code.

mod common;

use common::limbs::{limb_cases, measure, measure_pinned, Quality};
use shapeblend::correspond::{
    correspond, AngleUnit, BendMeasure, CorrespondOptions, WorkModel, WorkParams,
};

fn turning_radians() -> CorrespondOptions {
    CorrespondOptions {
        work: WorkParams {
            angle_unit: AngleUnit::Radians,
            bend_measure: BendMeasure::TurningAngle,
            ..WorkParams::default()
        },
        ..CorrespondOptions::least_work()
    }
}

/// `(name, quality)` of every limb case, with A's `pinned` vertices pinned to their partners.
fn table(opts: &CorrespondOptions, pinned: &[usize]) -> Vec<(&'static str, Quality)> {
    limb_cases()
        .iter()
        .map(|case| {
            let q = measure_pinned(case, opts, pinned).expect("limb outlines are valid rings");
            (case.name, q)
        })
        .collect()
}

fn mean_matched(rows: &[(&str, Quality)]) -> f64 {
    rows.iter().map(|(_, q)| q.matched).sum::<f64>() / rows.len() as f64
}

#[test]
fn default_work_floor_on_limbs() {
    // Measured: mean 50.7%; the linear-blend bending in degrees pairs joints with cap corners.
    let rows = table(&CorrespondOptions::least_work(), &[]);
    let mean = mean_matched(&rows);
    assert!(mean >= 0.50, "mean matched {:.1}%", 100.0 * mean);
}

#[test]
fn turning_angle_in_radians_recovers_the_demo_arm() {
    let case = limb_cases()
        .into_iter()
        .find(|c| c.name == "demo-arm")
        .expect("the demo arm is a limb case");
    let q = measure(&case, &turning_radians()).expect("valid rings");
    // Measured: 100% matched, blend error 0.000 (true correspondence 0.000).
    assert_eq!(q.matched, 1.0, "{q:?}");
    assert!(q.error <= 0.005, "{q:?}");
    let linear = measure(&case, &CorrespondOptions::least_work()).expect("valid rings");
    // Measured: 0% matched, error 0.886 with the defaults.
    assert!(linear.error > 0.5, "{linear:?}");
}

#[test]
fn turning_angle_in_radians_floor_on_limbs() {
    let rows = table(&turning_radians(), &[]);
    for (name, q) in &rows {
        // The search finds at least the truth's work: what is left is the model's choice
        // (symmetric limbs whose mirrored or reversed matching costs as little).
        assert!(q.work <= q.true_work * (1.0 + 1e-9), "{name}: {q:?}");
    }
    // Measured: mean 69.6%; 100% on 10 of the 15 cases.
    let mean = mean_matched(&rows);
    assert!(mean >= 0.69, "mean matched {:.1}%", 100.0 * mean);
    let full = rows.iter().filter(|(_, q)| q.matched == 1.0).count();
    assert!(full >= 10, "{full} cases fully matched");
}

#[test]
fn one_pin_settles_the_symmetric_limbs() {
    // Measured: mean 96.2%, worst 43% (stretch6-d), every other case 100%.
    let rows = table(&turning_radians(), &[0]);
    let mean = mean_matched(&rows);
    assert!(mean >= 0.96, "mean matched {:.1}%", 100.0 * mean);
    for (name, q) in &rows {
        assert!(q.matched >= 0.4, "{name}: {q:?}");
    }
}

fn auto() -> CorrespondOptions {
    CorrespondOptions {
        model: WorkModel::Auto,
        ..CorrespondOptions::least_work()
    }
}

#[test]
fn auto_model_matches_as_many_vertices_as_the_better_model_on_every_limb() {
    let (shapes, limbs, auto) = (
        table(&CorrespondOptions::least_work(), &[]),
        table(&turning_radians(), &[]),
        table(&auto(), &[]),
    );
    for ((name, s), ((_, l), (_, a))) in shapes.iter().zip(limbs.iter().zip(&auto)) {
        assert!(
            a.matched >= s.matched.max(l.matched) - 1e-12,
            "{name}: auto {:.3}, shapes {:.3}, limbs {:.3}",
            a.matched,
            s.matched,
            l.matched
        );
    }
    // Measured: mean 69.6% (as `turning radians`), 100% on 10 of the 15 cases.
    let mean = mean_matched(&auto);
    assert!(mean >= 0.69, "mean matched {:.1}%", 100.0 * mean);
    let full = auto.iter().filter(|(_, q)| q.matched == 1.0).count();
    assert!(full >= 10, "{full} cases fully matched");
}

#[test]
fn auto_model_returns_one_of_the_two_models_results() {
    for case in limb_cases() {
        let a = case.key_a();
        let b = common::limbs::shifted_b(&case, a.len() / 3);
        let auto = correspond(&a, &b, &auto()).expect("valid rings");
        let shapes = correspond(&a, &b, &CorrespondOptions::least_work()).expect("valid rings");
        let limbs = correspond(&a, &b, &turning_radians()).expect("valid rings");
        assert!(auto == shapes || auto == limbs, "{}", case.name);
        if case.name == "demo-arm" {
            // Measured: the linear-blend model's matching leaves a closure gap of 0.136 of the
            // perimeter, the turning-angle one 0.026.
            assert_eq!(auto, limbs);
        }
    }
}
