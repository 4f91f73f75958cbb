//! Placement on the articulated benchmark: the old defaults (area centroid + mean rotation),
//! automatic placement (the rigid part, anchor on the arc) and the paper's `P_0` + `L_0`, all
//! with index correspondence (vertex `i` ↔ vertex `i`).
//!
//! Two errors per placement, both relative to the limb length: `shape`, the benchmark's
//! [`BenchmarkCase::error`] (centroids moved together, rotation kept), and `abs`, the largest
//! vertex distance to the true in-between as it stands (the limb's base joint stays at the
//! origin, so this also measures the anchor path). Each at `t = 0.5` and the largest over
//! [`BENCHMARK_TIMES`].
//!
//! ```text
//! cargo run --release -p shapeblend --example placement_table
//! ```

use kurbo::Point;
use shapeblend::articulated::{benchmark_cases, BenchmarkCase, BENCHMARK_TIMES};
use shapeblend::{Anchor, AngleLine, Blend, BlendOptions, Ring};

/// Errors of one placement: (shape at 0.5, shape max, absolute at 0.5, absolute max).
fn errors(case: &BenchmarkCase, anchor: Anchor, angle_line: AngleLine) -> [f64; 4] {
    let (Ok(a), Ok(b)) = (Ring::new(case.key_a()), Ring::new(case.key_b())) else {
        return [f64::NAN; 4];
    };
    let options = BlendOptions {
        anchor,
        angle_line,
        ..BlendOptions::default()
    };
    let Ok(blend) = Blend::new(&a, &b, &options) else {
        return [f64::NAN; 4];
    };
    let absolute = |p: &[Point], t: f64| {
        let truth = case.truth(t);
        p.iter()
            .zip(&truth)
            .map(|(p, q)| (*p - *q).hypot())
            .fold(0.0, f64::max)
            / case.scale()
    };
    let mut out = [0.0; 4];
    for &t in &BENCHMARK_TIMES {
        let Ok(frame) = blend.at(t) else {
            return [f64::NAN; 4];
        };
        let (shape, abs) = (case.error(&frame.points, t), absolute(&frame.points, t));
        if t == 0.5 {
            (out[0], out[2]) = (shape, abs);
        }
        out[1] = out[1].max(shape);
        out[3] = out[3].max(abs);
    }
    out
}

fn main() {
    let placements = [
        ("old", Anchor::Centroid, AngleLine::MeanRotation),
        ("auto", Anchor::Auto, AngleLine::Auto),
        ("paper", Anchor::Vertex(0), AngleLine::Edge(0)),
    ];
    println!("shape error (centroids together) and absolute error, / limb length");
    println!(
        "{:<14} {:>30} {:>30} {:>30}  part",
        "case", "old centroid+mean", "auto", "paper vertex:0+edge:0"
    );
    println!(
        "{:<14} {:>30} {:>30} {:>30}",
        "", "t=.5 max | abs .5 max", "t=.5 max | abs .5 max", "t=.5 max | abs .5 max"
    );
    for case in benchmark_cases() {
        let mut line = format!("{:<14}", case.name);
        for &(_, anchor, angle_line) in &placements {
            let e = errors(&case, anchor, angle_line);
            line += &format!(" {:>6.4} {:>6.4} | {:>6.4} {:>6.4}", e[0], e[1], e[2], e[3]);
        }
        let part = Ring::new(case.key_a())
            .and_then(|a| Ring::new(case.key_b()).map(|b| (a, b)))
            .ok()
            .and_then(|(a, b)| Blend::new(&a, &b, &BlendOptions::default()).ok())
            .and_then(|blend| blend.rigid_part());
        match part {
            Some(p) => line += &format!("  {}+{}e", p.first, p.edges),
            None => line += "  none",
        }
        println!("{line}");
    }
}
