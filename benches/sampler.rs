//! Sampling 30 and 1,000 study designs with the default annealing settings, unconstrained
//! (no booster checks): 100,000 moves at n = 30, 75,000 at n = 1,000 (the pair-update cap).

use criterion::{Criterion, criterion_group, criterion_main};
use dag::study::{ParamSpace, RuleSettings, SamplerSettings, sample_designs};
use std::hint::black_box;

fn bench_sampler(c: &mut Criterion) {
    let space = ParamSpace::default();
    let rules = RuleSettings::default();
    let settings = SamplerSettings::default();
    let mut group = c.benchmark_group("sample_designs");
    group.sample_size(10);
    for n in [30usize, 1000] {
        group.bench_function(format!("n{n}"), |b| {
            b.iter(|| sample_designs(&space, &rules, &settings, black_box(n), &[]).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_sampler);
criterion_main!(benches);
