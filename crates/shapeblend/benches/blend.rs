//! Criterion benchmarks: one frame by linear paths (the floor) and by the edge tweak, at 230,
//! 10⁴ and 10⁶ vertices, and whole 101-frame sequences by independent frames and by
//! [`Blend::sequence`] (the same frames, with its buffers reused). The linear baseline is always in the same run, so
//! ratios are measured under the same machine load.
//!
//! Inputs: the two poses of [`shapeblend::articulated::timing_limb`]. Run with
//! `cargo bench -p shapeblend --bench blend`.
//!
//! The outputs sit wherever the allocator put them, and at some addresses relative to the
//! keys a frame runs up to twice as slowly (most likely 4K aliasing; the linear floor at 10⁴
//! vertices measured 0.44 or 0.86 ns/vertex depending on it). `shapeblend bench` times every
//! method at eight placements of its output and reports the fastest and the slowest; prefer
//! its ratios.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use shapeblend::articulated::timing_limb;
use shapeblend::{Blend, BlendOptions, Method, Ring, Scratch};

fn blends(n: usize) -> (Blend, Blend) {
    let (limb, pa, pb) = timing_limb(n);
    let a = Ring::new(limb.outline(&pa)).expect("valid limb");
    let b = Ring::new(limb.outline(&pb)).expect("valid limb");
    let linear = Blend::new(
        &a,
        &b,
        &BlendOptions {
            method: Method::Linear,
            ..BlendOptions::default()
        },
    )
    .expect("linear blend");
    let edges = Blend::new(&a, &b, &BlendOptions::default()).expect("edge-tweak blend");
    (linear, edges)
}

fn one_frame(c: &mut Criterion) {
    let mut group = c.benchmark_group("frame");
    for n in [230, 10_000, 1_000_000] {
        let (linear, edges) = blends(n);
        if n >= 1_000_000 {
            group.sample_size(10);
            group.measurement_time(Duration::from_secs(3));
        }
        group.throughput(Throughput::Elements(linear.len() as u64));
        for (name, blend) in [("linear", &linear), ("edges", &edges)] {
            let mut scratch = Scratch::default();
            let mut points = Vec::with_capacity(blend.len());
            group.bench_with_input(BenchmarkId::new(name, n), &n, |bench, _| {
                bench.iter(|| {
                    black_box(blend.at_with(black_box(0.37), &mut scratch, &mut points)).ok()
                })
            });
        }
    }
    group.finish();
}

fn sequences(c: &mut Criterion) {
    const FRAMES: usize = 101;
    let mut group = c.benchmark_group("sequence101");
    group.sample_size(10);
    for n in [230, 10_000] {
        let (linear, edges) = blends(n);
        group.throughput(Throughput::Elements((FRAMES * linear.len()) as u64));
        let mut points = Vec::with_capacity(linear.len());
        let mut scratch = Scratch::default();
        group.bench_with_input(BenchmarkId::new("linear", n), &n, |bench, _| {
            bench.iter(|| {
                for t in shapeblend::frame_times(FRAMES) {
                    black_box(linear.at_with(t, &mut scratch, &mut points)).ok();
                }
            })
        });
        group.bench_with_input(BenchmarkId::new("edges_independent", n), &n, |bench, _| {
            bench.iter(|| {
                for t in shapeblend::frame_times(FRAMES) {
                    black_box(edges.at_with(t, &mut scratch, &mut points)).ok();
                }
            })
        });
        group.bench_with_input(BenchmarkId::new("edges_sequence", n), &n, |bench, _| {
            bench.iter(|| {
                let mut seq = edges.sequence(FRAMES);
                while let Some(r) = seq.next_into(&mut points) {
                    black_box(r).ok();
                }
            })
        });
    }
    group.finish();
}

criterion_group!(benches, one_frame, sequences);
criterion_main!(benches);
