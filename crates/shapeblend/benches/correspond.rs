//! Least-work correspondence of two different horse silhouettes (MPEG-7 horse-01 and horse-02),
//! each resampled to `N` vertices by arc length, with the default fast start search.
//!
//! Run: `cargo bench -p shapeblend --bench correspond`

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use shapeblend::correspond::{correspond, CorrespondOptions};

#[path = "support/horses.rs"]
mod horses;
use horses::{resample, silhouette};

fn bench(c: &mut Criterion) {
    let (h1, h2) = (silhouette("horse-01.json"), silhouette("horse-02.json"));
    let mut group = c.benchmark_group("correspond");
    group.sample_size(10);
    for n in [230usize, 1000, 10_000] {
        let a = resample(&h1, n, 1);
        let b = resample(&h2, n, 2);
        let opts = CorrespondOptions::least_work();
        group.bench_with_input(
            BenchmarkId::new("horse-01 vs horse-02", n),
            &n,
            |bench, _| bench.iter(|| correspond(&a, &b, &opts).map(|c| c.work)),
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
