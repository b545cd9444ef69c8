//! Over 200 designs from the real sampler, built into real boosters on the default bench,
//! every placed occupant clears booster and bench, keeps the posture's PSIS gap within 1 mm
//! and sits at least 2 mm above the booster cushion, and Table A2 step 5b (upward
//! translation for the legs) acts for some design. Step 2b (rotating past the least
//! reclined seed) cannot act here: Table II seatbacks on this bench recline 16-31 deg and the
//! least reclined seed is 4 deg; `occupant_positioning_steps_exercised` drives it with
//! generated seats more upright than any seed.
use dag::booster::{BenchSettings, BoosterError, BoosterSettings, build, build_bench};
use dag::occupant::position::Step;
use dag::occupant::seeds::catalog;
use dag::occupant::surfaces::SurfaceId;
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, position};
use dag::scene::seat_geometry;
use dag::study::{ParamSpace, RuleSettings, SamplerSettings, sample_designs};

#[test]
fn two_hundred_sampled_designs_are_placed_cleanly() {
    let settings = SamplerSettings {
        seed: 7,
        iterations: 4_000,
        ..SamplerSettings::default()
    };
    let (_, designs) = sample_designs(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &settings,
        200,
        &[],
    )
    .unwrap();
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let occ = OccupantSettings::default();
    let model = OccupantModel::build(&occ).unwrap();
    let seeds = catalog(&occ).unwrap();
    let cfg = PositionSettings::default();
    let (mut placed, mut booster_rejected, mut position_rejected) = (0, 0, Vec::new());
    let (mut rotated, mut raised_for_legs) = (0, 0);
    for d in &designs {
        let booster = match build(&d.booster, &bench, &BoosterSettings::default()) {
            Ok(b) => b,
            Err(BoosterError::Rejected(_)) => {
                booster_rejected += 1;
                continue;
            }
            Err(e) => panic!("design {}: {e}", d.index),
        };
        let seat = seat_geometry(&booster, &bench, d.posture.psis_gap_mm());
        let p = match position(&model, &seeds, &seat, &cfg) {
            Ok(p) => p,
            Err(e) => {
                position_rejected.push(format!("design {}: {e}", d.index));
                continue;
            }
        };
        placed += 1;
        for g in &p.gaps {
            assert!(
                g.gap_mm >= 0.0,
                "design {}: {:?} interferes with {:?} ({} mm)",
                d.index,
                g.segment,
                g.surface,
                g.gap_mm
            );
        }
        assert!(
            (p.psis_gap_mm - d.posture.psis_gap_mm()).abs() <= 1.0,
            "design {}: PSIS gap {} vs target {}",
            d.index,
            p.psis_gap_mm,
            d.posture.psis_gap_mm()
        );
        let cushion = p
            .gaps
            .iter()
            .filter(|g| {
                matches!(
                    g.surface,
                    SurfaceId::BoosterCushion1 | SurfaceId::BoosterCushion2
                )
            })
            .map(|g| g.gap_mm)
            .fold(f64::MAX, f64::min);
        assert!(
            cushion >= 2.0 - 1e-2,
            "design {}: {cushion} mm above the cushion",
            d.index
        );
        rotated += p
            .steps_acted
            .iter()
            .any(|s| matches!(s, Step::RotateModel { .. })) as usize;
        raised_for_legs += p
            .steps_acted
            .iter()
            .any(|s| matches!(s, Step::RaiseForLegs { .. })) as usize;
    }
    eprintln!(
        "placed {placed}, booster rejected {booster_rejected}, positioning rejected {}, step 2b {rotated}, step 5b {raised_for_legs}",
        position_rejected.len()
    );
    assert!(
        position_rejected.is_empty(),
        "positioning failed: {position_rejected:#?}"
    );
    assert!(placed >= 100, "only {placed} of 200 designs placed");
    assert!(raised_for_legs > 0, "step 5b never acted");
}
