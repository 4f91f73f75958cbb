//! How the automatic closure's threshold and the wire's default bend weight were chosen:
//! random articulated limbs (2–6 segments, widths 0.1–1.6, flat or round caps, 1–3 pieces per
//! side, joint angles up to ±115° in each key, every in-between a simple outline), blended
//! with the edge tweak, the wire and auto, and measured against the true in-between
//! ([`BenchmarkCase::error`], worst over [`BENCHMARK_TIMES`]).
//!
//! `cargo run -p shapeblend --release --example auto_tune [trials]`

use shapeblend::articulated::{BenchmarkCase, Cap, Limb, Pose, BENCHMARK_TIMES};
use shapeblend::closure::AutoChoice;
use shapeblend::{Blend, BlendOptions, Closure, Ring};

/// xorshift64: a fixed, dependency-free sequence.
struct Rng(u64);

impl Rng {
    fn f(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn random_case(rng: &mut Rng) -> Option<BenchmarkCase> {
    let m = 2 + (rng.f() * 5.0) as usize;
    let segments: Vec<f64> = (0..m).map(|_| 0.3 + 2.0 * rng.f()).collect();
    let width = 0.1 + 1.5 * rng.f();
    let cap = if rng.f() < 0.5 {
        Cap::Flat
    } else {
        Cap::Round(1 + (rng.f() * 5.0) as usize)
    };
    let pieces = 1 + (rng.f() * 3.0) as usize;
    let limb = Limb {
        origin: kurbo::Point::ZERO,
        segments,
        width,
        cap,
        pieces,
    };
    let mut joints = || {
        (0..m - 1)
            .map(|_| (rng.f() - 0.5) * 4.0)
            .collect::<Vec<_>>()
    };
    let a = Pose {
        base: 0.0,
        joints: joints(),
    };
    let b = Pose {
        base: 0.0,
        joints: joints(),
    };
    let b = Pose {
        base: (rng.f() - 0.5) * 3.0,
        ..b
    };
    let valid = (0..=10).all(|k| limb.is_valid(&a.lerp(&b, k as f64 / 10.0)));
    valid.then_some(BenchmarkCase {
        name: "random",
        limb,
        a,
        b,
    })
}

/// Worst error over the benchmark times and the largest relative tweak `|S_i|/L̄_i`.
fn run(case: &BenchmarkCase, a: &Ring, b: &Ring, opts: &BlendOptions) -> Option<(f64, f64)> {
    let blend = Blend::new(a, b, opts).ok()?;
    let (mut err, mut rel) = (0.0_f64, 0.0_f64);
    for &t in &BENCHMARK_TIMES {
        let f = blend.at(t).ok()?;
        err = err.max(case.error(&f.points, t));
        rel = rel.max(f.diagnostics.max_relative_tweak);
    }
    Some((err, rel))
}

struct Row {
    edges: f64,
    relative: f64,
    excess: f64,
    wire: Vec<f64>,
    auto: f64,
}

fn main() {
    let trials: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(60_000);
    let weights = [0.3, 0.5, 1.0, 2.0, 3.0];
    let mut rng = Rng(0x2545_f491_4f6c_dd1d);
    let mut rows = Vec::new();
    for _ in 0..trials {
        let Some(case) = random_case(&mut rng) else {
            continue;
        };
        let (Ok(a), Ok(b)) = (Ring::new(case.key_a()), Ring::new(case.key_b())) else {
            continue;
        };
        let edges_opts = BlendOptions {
            closure: Closure::EdgeTweak,
            ..BlendOptions::default()
        };
        let Some((edges, relative)) = run(&case, &a, &b, &edges_opts) else {
            continue;
        };
        // Skip the few limbs whose in-betweens turn the wrong way round (an error of the
        // order of the limb, not a closure matter) and those the edge tweak barely changes.
        if edges > 0.3 || relative < 0.05 {
            continue;
        }
        let Ok(blend) = Blend::new(&a, &b, &BlendOptions::default()) else {
            continue;
        };
        let Some((choice, excess)) = blend.auto_choice() else {
            continue;
        };
        let wire = weights
            .iter()
            .map(|&w| {
                let opts = BlendOptions {
                    closure: Closure::Wire,
                    bend_weight: w,
                    ..BlendOptions::default()
                };
                run(&case, &a, &b, &opts).map_or(f64::INFINITY, |r| r.0)
            })
            .collect();
        let auto = run(&case, &a, &b, &BlendOptions::default()).map_or(f64::INFINITY, |r| r.0);
        if choice == AutoChoice::UseWire {
            println!("auto chose the wire: edges {edges:.3e}, auto {auto:.3e}, excess {excess:.3}\n  {case:?}");
        }
        rows.push(Row {
            edges,
            relative,
            excess,
            wire,
            auto,
        });
    }
    println!("{} limbs with a relative tweak ≥ 0.05", rows.len());
    let report = |label: &str, picked: &[&Row], k: usize| {
        let lose = picked
            .iter()
            .filter(|r| r.wire[k] > r.edges * 1.0001)
            .count();
        let win = picked.iter().filter(|r| r.wire[k] < r.edges * 0.9).count();
        let worst = picked
            .iter()
            .map(|r| r.wire[k] / r.edges)
            .fold(0.0, f64::max);
        let best = picked
            .iter()
            .map(|r| r.wire[k] / r.edges)
            .fold(f64::INFINITY, f64::min);
        println!(
            "{label:<28} bend {:<4} switched {:<4} wire worse {lose:<4} wire ≥10% better {win:<4} wire/edges worst {worst:.3e} best {best:.3}",
            weights[k],
            picked.len()
        );
    };
    for th in [0.25, 0.5, 0.75] {
        let picked: Vec<&Row> = rows.iter().filter(|r| r.relative > th).collect();
        for k in 0..weights.len() {
            report(&format!("|S|/L̄ > {th}"), &picked, k);
        }
    }
    for th in [0.02, 0.05, 0.1, 0.2] {
        let picked: Vec<&Row> = rows.iter().filter(|r| r.excess > th).collect();
        for k in 0..weights.len() {
            report(&format!("excess > {th}"), &picked, k);
        }
    }
    let worse = rows
        .iter()
        .filter(|r| r.auto > r.edges * (1.0 + 1e-9) + 1e-12)
        .count();
    println!(
        "shipped auto: worse than the edge tweak on {worse} of {} limbs",
        rows.len()
    );
}
