//! Error against the true in-between for the edge tweak, the wire and auto on the
//! articulated benchmark (`cargo run -p shapeblend --release --example closure_quality`).
use shapeblend::articulated::{benchmark_cases, BENCHMARK_TIMES};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

fn main() -> Result<(), shapeblend::Error> {
    let bw: f64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(shapeblend::closure::DEFAULT_BEND_WEIGHT);
    println!("bend_weight = {bw}");
    println!(
        "{:<16} {:>4} {:>10} {:>10} {:>10} {:>8} {:>6} {:>9}",
        "case", "n", "edges", "wire", "auto", "tweak", "iters", "auto=wire"
    );
    for case in benchmark_cases() {
        let a = Ring::new(case.key_a())?;
        let b = Ring::new(case.key_b())?;
        let mut row = Vec::new();
        let mut tweak: f64 = 0.0;
        let mut iters = 0;
        let mut wired = 0;
        for closure in [Closure::EdgeTweak, Closure::Wire, Closure::Auto] {
            let opts = BlendOptions {
                closure,
                bend_weight: bw,
                ..Default::default()
            };
            let blend = Blend::new(&a, &b, &opts)?;
            let mut worst: f64 = 0.0;
            for &t in &BENCHMARK_TIMES {
                let f = blend.at(t)?;
                worst = worst.max(case.error(&f.points, t));
                if closure == Closure::EdgeTweak {
                    tweak = tweak.max(f.diagnostics.max_relative_tweak);
                }
                if closure == Closure::Wire {
                    iters = iters.max(f.diagnostics.iterations);
                }
                if closure == Closure::Auto && f.diagnostics.closure == Some(Closure::Wire) {
                    wired += 1;
                }
            }
            row.push(worst);
        }
        println!(
            "{:<16} {:>4} {:>10.3e} {:>10.3e} {:>10.3e} {:>8.3} {:>6} {:>9}",
            case.name,
            a.len(),
            row[0],
            row[1],
            row[2],
            tweak,
            iters,
            wired
        );
    }
    Ok(())
}
