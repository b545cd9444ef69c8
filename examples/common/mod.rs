//! Set-up shared by the probes: the pilot's sampled designs built, positioned and settled
//! on the embedded solver with default settings.
use dag::booster::{Bench, BenchSettings, Booster, BoosterSettings, build, build_bench, check};
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::scene::{SettleSettings, Settled, seat_geometry, settle};
use dag::study::{Design, ParamSpace, RuleSettings, SamplerSettings, sample_designs_with};

/// One design through steps 1-4, or why it stopped.
pub struct Prepared {
    pub index: usize,
    pub design: Design,
    pub booster: Booster,
    pub settled: Settled,
}

/// The bench, the occupant model and `n` sampled designs (seed `seed`) settled; `only`
/// keeps one design.
pub fn prepare(
    n: usize,
    seed: u64,
    only: Option<usize>,
) -> (Bench, OccupantModel, Vec<Result<Prepared, String>>) {
    // `BENCH` takes TOML overrides of the bench settings (anchors, buckle, retractor)
    let bs: BenchSettings = toml::from_str(&std::env::var("BENCH").unwrap_or_default()).unwrap();
    let bench = build_bench(&bs).unwrap();
    let bs = BoosterSettings::default();
    let (_, designs) = sample_designs_with(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &SamplerSettings {
            seed,
            ..SamplerSettings::default()
        },
        n,
        &[],
        &mut |d| check(&d.booster, &bench, &bs).is_ok(),
    )
    .unwrap();
    let os = OccupantSettings::default();
    let model = OccupantModel::build(&os).unwrap();
    let seeds = catalog(&os).unwrap();
    let ss = SettleSettings::default();
    let mut out = Vec::new();
    for (i, d) in designs.into_iter().enumerate() {
        if only.is_some_and(|o| o != i) {
            continue;
        }
        let prepared = (|| {
            let b = build(&d.booster, &bench, &bs).map_err(|e| format!("build: {e}"))?;
            let seat = seat_geometry(&b, &bench, d.posture.psis_gap_mm());
            let p = position(&model, &seeds, &seat, &PositionSettings::default())
                .map_err(|e| format!("position: {e}"))?;
            let s = settle(&model, &p, &seat, &b, &bench.seat(), &ss)
                .map_err(|e| format!("settle: {e}"))?;
            Ok(Prepared {
                index: i,
                design: d,
                booster: b,
                settled: s,
            })
        })();
        out.push(prepared);
    }
    (bench, model, out)
}
