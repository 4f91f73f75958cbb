//! Time per frame of the wire closure against the edge tweak (`cargo bench -p shapeblend
//! --bench closure`). Shapes: a wobbly circle whose wobble changes phase and amplitude
//! between the keys (every vertex bends; from 5 to 3 lobes), and a two-segment arm (a limb; only the joints
//! bend), each at 230, 10⁴ and 10⁶ vertices. Iteration counts are printed before timing.

use std::f64::consts::TAU;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use kurbo::Point;
use shapeblend::articulated::{Cap, Limb, Pose};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

/// `n` points of `r(φ) = 1 + amp·sin(k·φ + phase) + 0.04·sin(2φ)` at `φ = 2πi/n`.
fn wobbly(n: usize, k: f64, amp: f64, phase: f64) -> Ring {
    let pts = (0..n)
        .map(|i| {
            let phi = TAU * i as f64 / n as f64;
            let r = 1.0 + amp * (k * phi + phase).sin() + 0.04 * (2.0 * phi).sin();
            Point::new(r * phi.cos(), r * phi.sin())
        })
        .collect();
    Ring::new(pts).expect("a wobbly circle is a valid ring")
}

/// A two-segment arm with about `n` vertices (pieces per side and round caps).
fn arm(n: usize, elbow: f64, base: f64) -> Ring {
    let pieces = (n.saturating_sub(10) / 4).max(1);
    let limb = Limb {
        cap: Cap::Round(4),
        pieces,
        ..Limb::new(vec![3.0, 2.5], 0.6)
    };
    let pose = Pose {
        base,
        joints: vec![elbow],
    };
    Ring::new(limb.outline(&pose)).expect("the arm outline is a valid ring")
}

fn bench(c: &mut Criterion) {
    let sizes = [230usize, 10_000, 1_000_000];
    type Keys = fn(usize) -> (Ring, Ring);
    let shapes: [(&str, Keys); 2] = [
        ("wobbly", |n| {
            (wobbly(n, 5.0, 0.1, 0.0), wobbly(n, 3.0, 0.15, 1.0))
        }),
        ("arm", |n| (arm(n, 0.0, 0.0), arm(n, 2.0, 1.5))),
    ];
    for (shape, make) in shapes {
        let mut group = c.benchmark_group(format!("closure/{shape}"));
        for &n in &sizes {
            if n >= 1_000_000 {
                group.sample_size(10);
            } else {
                group.sample_size(30);
            }
            let (a, b) = make(n);
            for closure in [Closure::EdgeTweak, Closure::Wire] {
                let options = BlendOptions {
                    closure,
                    ..BlendOptions::default()
                };
                let blend = Blend::new(&a, &b, &options).expect("compatible keys");
                let probe = blend.at(0.5).expect("the frame closes");
                eprintln!(
                    "{shape} n={} {closure:?}: iterations {}, gap before {:.3e}, max length change {:.3e}, max angle change {:.3e}",
                    a.len(),
                    probe.diagnostics.iterations,
                    probe.diagnostics.closure_gap,
                    probe.diagnostics.max_length_change,
                    probe.diagnostics.max_angle_change
                );
                let mut points = Vec::with_capacity(a.len());
                group.bench_with_input(
                    BenchmarkId::new(format!("{closure:?}"), a.len()),
                    &blend,
                    |bench, blend| {
                        bench.iter(|| blend.at_into(black_box(0.5), &mut points).expect("closes"))
                    },
                );
            }
        }
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
