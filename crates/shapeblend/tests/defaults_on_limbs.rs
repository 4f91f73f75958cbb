//! The defaults on the articulated benchmark keyed as users key it: the second key resampled
//! (points added on its sides, its start moved), as `BENCHMARKS.md`'s *Articulated limbs,
//! second key resampled* (`examples/default_cases.rs` builds the same keys). Floors are below
//! the figures measured on 2026-12-22, not derived from the code.

use kurbo::{Line, ParamCurveNearest, Point};
use shapeblend::articulated::{benchmark_cases, BenchmarkCase};
use shapeblend::correspond::{correspond, CorrespondOptions};
use shapeblend::{Blend, BlendOptions, Ring};

/// Hausdorff distance between two outlines, their edges sampled every `step`.
fn hausdorff(p: &[Point], q: &[Point], step: f64) -> f64 {
    let edges = |r: &[Point]| -> Vec<Line> {
        (0..r.len())
            .map(|i| Line::new(r[i], r[(i + 1) % r.len()]))
            .collect()
    };
    let one_way = |from: &[Point], to: &[Point]| {
        let targets = edges(to);
        let mut worst = 0.0_f64;
        for e in edges(from) {
            let k = (e.length() / step).ceil().max(1.0) as usize;
            for j in 0..k {
                let s = e.p0.lerp(e.p1, j as f64 / k as f64);
                let d = targets
                    .iter()
                    .map(|t| t.nearest(s, 1e-12).distance_sq)
                    .fold(f64::INFINITY, f64::min);
                worst = worst.max(d.sqrt());
            }
        }
        worst
    };
    one_way(p, q).max(one_way(q, p))
}

/// The error of the defaults at t = ½, in limb lengths.
fn default_error(case: &BenchmarkCase) -> f64 {
    let (a, b) = (case.key_a(), case.key_b_resampled());
    let c = correspond(&a, &b, &CorrespondOptions::default()).expect("valid keys");
    let (ra, rb) = (Ring::new(c.a).unwrap(), Ring::new(c.b).unwrap());
    let frame = Blend::new(&ra, &rb, &BlendOptions::default())
        .unwrap()
        .at(0.5)
        .unwrap();
    hausdorff(&frame.points, &case.truth(0.5), case.scale() / 200.0) / case.scale()
}

#[test]
fn defaults_follow_the_limbs_through_resampled_keys() {
    let errors: Vec<(&str, f64)> = benchmark_cases()
        .iter()
        .map(|c| (c.name, default_error(c)))
        .collect();
    let of = |name: &str| errors.iter().find(|e| e.0 == name).map(|e| e.1).unwrap();
    // Measured 0.0051 and 0.0061 (0.56 and 0.016 before side points were spread by arc length
    // rather than matched to corners): the flat and the round two-segment arms.
    assert!(of("arm2-flat") <= 0.02, "{errors:?}");
    assert!(of("arm2-round") <= 0.012, "{errors:?}");
    // Measured 0.052 (0.46 before).
    assert!(of("zigzag3-wide") <= 0.08, "{errors:?}");
    // Measured 0.0019 (0.396 when the twin matchings from the two ends of the uniform coil were
    // decided by the arc-length map, which picked the tip's end).
    assert!(of("coil9") <= 0.01, "{errors:?}");
    // The L whose bend reverses with its root in place, mirrored: the root stays (measured
    // 3e-16; 0.40 when least work's rigid swap of root and tip won, before the in-place
    // candidate).
    assert!(of("arm2-reverse") <= 0.01, "{errors:?}");
    // Measured mean 0.074 (0.109 before the in-place candidate, 0.139 before the twins
    // were told apart, 0.185 before the side points).
    let mean = errors.iter().map(|e| e.1).sum::<f64>() / errors.len() as f64;
    assert!(mean <= 0.085, "mean {mean}: {errors:?}");
}
