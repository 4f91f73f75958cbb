//! Interleaved timing of the edge tweak and the wire (minimum over repeats, which is robust
//! to other load on a shared machine), the companion of `benches/closure.rs`:
//!
//! `cargo run -p shapeblend --release --example closure_timing`

use std::f64::consts::TAU;
use std::time::Instant;

use kurbo::Point;
use shapeblend::articulated::{Cap, Limb, Pose};
use shapeblend::{Blend, BlendOptions, Closure, Ring};

fn wobbly(n: usize, k: f64, amp: f64, phase: f64) -> Result<Ring, shapeblend::Error> {
    Ring::new(
        (0..n)
            .map(|i| {
                let phi = TAU * i as f64 / n as f64;
                let r = 1.0 + amp * (k * phi + phase).sin() + 0.04 * (2.0 * phi).sin();
                Point::new(r * phi.cos(), r * phi.sin())
            })
            .collect(),
    )
}

fn arm(n: usize, elbow: f64, base: f64) -> Result<Ring, shapeblend::Error> {
    let limb = Limb {
        cap: Cap::Round(4),
        pieces: (n.saturating_sub(10) / 4).max(1),
        ..Limb::new(vec![3.0, 2.5], 0.6)
    };
    Ring::new(limb.outline(&Pose {
        base,
        joints: vec![elbow],
    }))
}

fn main() -> Result<(), shapeblend::Error> {
    println!("| shape | n | edges | wire | wire/edges | wire steps |");
    println!("|---|---:|---:|---:|---:|---:|");
    for n in [230usize, 10_000, 1_000_000] {
        for shape in ["wobbly", "arm"] {
            let (a, b) = if shape == "wobbly" {
                (wobbly(n, 5.0, 0.1, 0.0)?, wobbly(n, 3.0, 0.15, 1.0)?)
            } else {
                (arm(n, 0.0, 0.0)?, arm(n, 2.0, 1.5)?)
            };
            let make = |closure| {
                Blend::new(
                    &a,
                    &b,
                    &BlendOptions {
                        closure,
                        ..BlendOptions::default()
                    },
                )
            };
            let (edges, wire) = (make(Closure::EdgeTweak)?, make(Closure::Wire)?);
            let steps = wire.at(0.5)?.diagnostics.iterations;
            let repeats = (20_000_000 / n).clamp(5, 2000);
            let (mut te, mut tw) = (f64::INFINITY, f64::INFINITY);
            let mut points = Vec::with_capacity(n);
            for _ in 0..repeats {
                let s = Instant::now();
                edges.at_into(0.5, &mut points)?;
                te = te.min(s.elapsed().as_secs_f64());
                let s = Instant::now();
                wire.at_into(0.5, &mut points)?;
                tw = tw.min(s.elapsed().as_secs_f64());
            }
            println!(
                "| {shape} | {} | {:.1} µs | {:.1} µs | {:.2} | {steps} |",
                a.len(),
                te * 1e6,
                tw * 1e6,
                tw / te
            );
        }
    }
    Ok(())
}
