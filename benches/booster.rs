//! Criterion bench: one design's `booster::build` (target < 50 ms) and the bench model.

use criterion::{Criterion, criterion_group, criterion_main};
use dag::booster::*;
use dag::testkit;

fn bench_build(c: &mut Criterion) {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let spec = testkit::reference_spec();
    c.bench_function("booster_build_reference", |b| {
        b.iter(|| build(&spec, &bench, &s).unwrap())
    });
    c.bench_function("bench_build", |b| {
        b.iter(|| build_bench(&BenchSettings::default()).unwrap())
    });
}

criterion_group!(benches, bench_build);
criterion_main!(benches);
