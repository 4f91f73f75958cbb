//! The benchmark's workload without criterion, for CPU-time measurements on a shared machine:
//! `N` repetitions of the correspondence of horse-01 and horse-02 resampled to `SIZE`
//! vertices (the same rings as `benches/correspond.rs`).
//!
//! Run: `perf stat -e task-clock target/release/examples/correspond_timing SIZE N [MODEL]`
//! (after `cargo build --release -p shapeblend --example correspond_timing`). `MODEL` is
//! `shapes` (least work with its default constants), `limbs` (turning-angle bending in
//! radians), `auto` ([`WorkModel::Auto`]) or `default` (the default options,
//! `Strategy::Auto`: the whole default choice of a matching).

use shapeblend::correspond::{correspond, CorrespondOptions, WorkModel, WorkParams};

#[path = "../benches/support/horses.rs"]
mod horses;
use horses::{resample, silhouette};

fn main() {
    let (h1, h2) = (silhouette("horse-01.json"), silhouette("horse-02.json"));
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(10_000);
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    let a = resample(&h1, n, 1);
    let b = resample(&h2, n, 2);
    let opts = match std::env::args().nth(3).as_deref() {
        Some("limbs") => CorrespondOptions {
            work: WorkParams::default().limbs_variant(),
            ..CorrespondOptions::least_work()
        },
        Some("auto") => CorrespondOptions {
            model: WorkModel::Auto,
            ..CorrespondOptions::least_work()
        },
        Some("default") => CorrespondOptions::default(),
        _ => CorrespondOptions::least_work(),
    };
    let mut w = 0.0;
    for _ in 0..reps {
        w = correspond(&a, &b, &opts).map_or(f64::NAN, |c| c.work);
    }
    println!("{n}: work {w}");
}
