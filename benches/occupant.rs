//! Occupant module speed: positioning one design (target < 20 ms) and computing the whole
//! 30-seed catalog (target < 1 s).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::testkit::sample_seat;

fn bench(c: &mut Criterion) {
    let st = OccupantSettings::default();
    let model = OccupantModel::build(&st).unwrap();
    let seeds = catalog(&st).unwrap();
    let cfg = PositionSettings::default();
    let full = sample_seat(0).seat;
    let backless = sample_seat(1).seat;
    let upright = sample_seat(8).seat; // Table II corner: step 2b acts
    c.bench_function("position_full_booster", |b| {
        b.iter(|| position(&model, &seeds, black_box(&full), &cfg).unwrap())
    });
    c.bench_function("position_backless", |b| {
        b.iter(|| position(&model, &seeds, black_box(&backless), &cfg).unwrap())
    });
    c.bench_function("position_upright_back_step_2b", |b| {
        b.iter(|| position(&model, &seeds, black_box(&upright), &cfg).unwrap())
    });
    c.bench_function("seed_catalog_30", |b| {
        b.iter(|| catalog(black_box(&st)).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
