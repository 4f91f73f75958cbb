//! The articulated cases of `scripts/peer-defaults.sh`, keyed as a user would give them.
//!
//! Every case of [`shapeblend::articulated::benchmark_cases`] is written with its first key as
//! it is and its second key **resampled**: a vertex inserted in the middle of every third
//! edge, two more on every fifth, and the start vertex moved by a third of the ring — the
//! same outline, but no vertex correspondence is given. The unresampled second key (`b0`)
//! is written too, for the paper's hand settings (`--correspond index --anchor vertex:0
//! --angle-line edge:0`) as the reference, and the true in-betweens at t = 0.25, 0.5, 0.75
//! ([`BenchmarkCase::truth`]) with the case's scale ([`BenchmarkCase::scale`], the limb
//! length).
//!
//! `cargo run --release -p shapeblend --example default_cases -- FILE.json`

use kurbo::Point;
use shapeblend::articulated::{benchmark_cases, BenchmarkCase};

/// Blend parameters at which the defaults benchmark measures.
const TIMES: [f64; 3] = [0.25, 0.5, 0.75];

/// The same outline with other vertices: points inserted on some edges, start shifted.
fn ring_json(ring: &[Point]) -> serde_json::Value {
    ring.iter().map(|p| [p.x, p.y]).collect::<Vec<_>>().into()
}

fn case_json(case: &BenchmarkCase) -> serde_json::Value {
    let truth: Vec<_> = TIMES
        .iter()
        .map(|&t| serde_json::json!({ "t": t, "ring": ring_json(&case.truth(t)) }))
        .collect();
    serde_json::json!({
        "name": case.name,
        "scale": case.scale(),
        "a": ring_json(&case.key_a()),
        "b": ring_json(&case.key_b_resampled()),
        "b0": ring_json(&case.key_b()),
        "truth": truth,
    })
}

fn main() {
    let Some(path) = std::env::args().nth(1) else {
        eprintln!("usage: default_cases FILE.json");
        std::process::exit(2);
    };
    let cases: Vec<_> = benchmark_cases().iter().map(case_json).collect();
    let doc = serde_json::json!({ "times": TIMES, "cases": cases });
    if let Err(e) = std::fs::write(&path, format!("{doc}\n")) {
        eprintln!("{path}: {e}");
        std::process::exit(1);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn resampling_keeps_the_outline_and_changes_the_count() {
        let ring = benchmark_cases()[0].key_b();
        let r = shapeblend::articulated::resampled(&ring);
        assert!(r.len() > ring.len());
        // Every original vertex is still there.
        assert!(ring.iter().all(|p| r.contains(p)));
    }
}
