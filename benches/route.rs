//! Belt routing speed: one routing node (the reference booster with narrow and with wide lap
//! guides, full, fixed shoulder guide, forward anchors) at the default settings (issue
//! target: under 100 ms of one core; the paper needed 14 minutes on 12 CPUs).

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use dag::booster::{BenchSettings, BoosterSettings, LapGuide, build, build_bench};
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::scene::{RouteSettings, SettleSettings, route, seat_geometry, settle};
use dag::study::Posture;
use dag::testkit::reference_spec;

fn bench(c: &mut Criterion) {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let os = OccupantSettings::default();
    let model = OccupantModel::build(&os).unwrap();
    let seeds = catalog(&os).unwrap();
    let mut g = c.benchmark_group("route");
    g.sample_size(10);
    for (name, lap) in [
        ("reference_narrow", LapGuide::Narrow),
        ("reference_wide", LapGuide::Wide),
    ] {
        let mut spec = reference_spec();
        spec.lap_guide_type = lap;
        let booster = build(&spec, &bench, &BoosterSettings::default()).unwrap();
        let seat = seat_geometry(&booster, &bench, Posture::Upright.psis_gap_mm());
        let p = position(&model, &seeds, &seat, &PositionSettings::default()).unwrap();
        let settled = settle(
            &model,
            &p,
            &seat,
            &booster,
            &bench.seat(),
            &SettleSettings::default(),
        )
        .unwrap();
        let s = RouteSettings::default();
        g.bench_function(name, |b| {
            b.iter(|| {
                // a solver rejection is a result too: time it either way
                let _ = route(
                    &model,
                    &settled,
                    &booster,
                    black_box(&bench),
                    &bench.lap_anchors_forward,
                    &s,
                );
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
