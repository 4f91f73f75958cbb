//! The error against the true in-between of the edge tweak, the wire and auto on the
//! articulated benchmark, as a Markdown table:
//!
//! `cargo run -p shapeblend --release --example closure_quality [bend_weight]`
//!
//! The error of a case is the worst over [`BENCHMARK_TIMES`] of [`BenchmarkCase::error`]: the
//! largest vertex distance from the true in-between after matching area centroids, divided
//! by the limb's skeleton length.

use shapeblend::articulated::{benchmark_cases, BENCHMARK_TIMES};
use shapeblend::closure::{AutoChoice, DEFAULT_BEND_WEIGHT};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

fn main() -> Result<(), shapeblend::Error> {
    let bend_weight: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_BEND_WEIGHT);
    println!("bend weight {bend_weight}\n");
    println!(
        "| case | joints | vertices | edges | wire | auto | auto's choice (excess) | wire steps |"
    );
    println!("|---|---:|---:|---:|---:|---:|---|---:|");
    for case in benchmark_cases() {
        let a = Ring::new(case.key_a())?;
        let b = Ring::new(case.key_b())?;
        let mut errors = Vec::new();
        let mut steps = 0;
        let mut choice = String::new();
        for closure in [Closure::EdgeTweak, Closure::Wire, Closure::Auto] {
            let options = BlendOptions {
                closure,
                bend_weight,
                ..BlendOptions::default()
            };
            let blend = Blend::new(&a, &b, &options)?;
            if let Some((c, excess)) = blend.auto_choice() {
                let name = match c {
                    AutoChoice::KeepEdgeTweak => "edges",
                    AutoChoice::UseWire => "wire",
                    AutoChoice::KeepArea => "wire keeping area",
                };
                choice = format!("{name} ({excess:.3})");
            }
            let mut worst: f64 = 0.0;
            for &t in &BENCHMARK_TIMES {
                let frame = blend.at(t)?;
                worst = worst.max(case.error(&frame.points, t));
                if closure == Closure::Wire {
                    steps = steps.max(frame.diagnostics.iterations);
                }
            }
            errors.push(worst);
        }
        println!(
            "| {} | {} | {} | {:.2e} | {:.2e} | {:.2e} | {choice} | {steps} |",
            case.name,
            case.a.joints.len(),
            a.len(),
            errors[0],
            errors[1],
            errors[2]
        );
    }
    Ok(())
}
