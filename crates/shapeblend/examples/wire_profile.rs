//! A driver for profiling the closures under callgrind: 50 wire frames (with `edges` as the
//! first argument, 50 edge-tweak frames; with `linear`, 50 frames of straight vertex paths,
//! the floor) of the bench's 10⁴-vertex timing limb at `t = 0.37`, default placement, through
//! `Blend::at_with` with reused buffers, as `shapeblend bench` times them. The cost of one
//! frame is the difference of two runs with different frame counts.
//!
//! ```text
//! cargo build --release -p shapeblend --example wire_profile
//! valgrind --tool=callgrind target/release/examples/wire_profile [wire|edges|linear] [frames] [n]
//! ```

use std::hint::black_box;

use shapeblend::articulated::timing_limb;
use shapeblend::{Blend, BlendOptions, Closure, Method, Ring, Scratch};

/// Print the wire frames of the benchmark cases and the timing limb (plain, keeping area,
/// keeping distances), one coordinate per line in full precision, for comparing builds.
fn dump() -> Result<(), shapeblend::Error> {
    let mut keys: Vec<(String, Ring, Ring)> = Vec::new();
    for c in shapeblend::articulated::benchmark_cases() {
        keys.push((
            c.name.to_string(),
            Ring::new(c.limb.outline(&c.a))?,
            Ring::new(c.limb.outline(&c.b))?,
        ));
    }
    for n in [230, 10_000] {
        let (limb, pa, pb) = timing_limb(n);
        keys.push((
            format!("timing{n}"),
            Ring::new(limb.outline(&pa))?,
            Ring::new(limb.outline(&pb))?,
        ));
    }
    for (name, a, b) in &keys {
        let m = a.len();
        let variants = [
            BlendOptions {
                closure: Closure::Wire,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                keep_area: true,
                ..BlendOptions::default()
            },
            BlendOptions {
                closure: Closure::Wire,
                distances: vec![(0, m / 2)],
                ..BlendOptions::default()
            },
            BlendOptions::default(),
        ];
        for (v, options) in variants.iter().enumerate() {
            let blend = Blend::new(a, b, options)?;
            for t in [0.0, 0.1, 0.37, 0.5, 0.9, 1.0, 1.3] {
                match blend.at(t) {
                    Ok(f) => {
                        let d = f.diagnostics;
                        println!("{name} {v} {t} steps {} rot {:e}", d.iterations, d.rotation);
                        for p in &f.points {
                            println!("{:e} {:e}", p.x, p.y);
                        }
                    }
                    Err(e) => println!("{name} {v} {t} error {e}"),
                }
            }
        }
    }
    Ok(())
}

fn main() -> Result<(), shapeblend::Error> {
    let args: Vec<String> = std::env::args().collect();
    if args.get(1).map(String::as_str) == Some("dump") {
        return dump();
    }
    let (method, closure) = match args.get(1).map(String::as_str) {
        Some("edges") => (Method::Intrinsic, Closure::EdgeTweak),
        Some("linear") => (Method::Linear, Closure::EdgeTweak),
        _ => (Method::Intrinsic, Closure::Wire),
    };
    let frames: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(50);
    let n: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(10_000);
    let (limb, pa, pb) = timing_limb(n);
    let a = Ring::new(limb.outline(&pa))?;
    let b = Ring::new(limb.outline(&pb))?;
    let options = BlendOptions {
        method,
        closure,
        ..BlendOptions::default()
    };
    let blend = Blend::new(&a, &b, &options)?;
    let mut scratch = Scratch::default();
    let mut points = Vec::with_capacity(blend.len());
    let mut last = None;
    for _ in 0..frames {
        last = Some(blend.at_with(black_box(0.37), &mut scratch, &mut points)?);
    }
    if let Some(d) = last {
        println!(
            "{} vertices, {frames} frames, closure {:?}, {} steps",
            blend.len(),
            d.closure,
            d.iterations
        );
    }
    Ok(())
}
