//! A crash whose belt never carries `belt_loaded_kn` restrained nothing and says so: the
//! reference booster with no pulse (30 ms of gravity on the settled, belted occupant) has
//! both `lap-belt-never-loaded` and `shoulder-belt-never-loaded`; the same variant under the
//! nominal FMVSS 213 pulse loads both belts and has neither flag.

use super::crash_fixture::{Inputs, reference_inputs};
use dag::crash::Pulse;
use dag::scene::{CrashFlag, CrashSettings, crash};
use dag::sim::Curve;

#[test]
fn a_belt_that_never_loads_is_flagged_and_a_loaded_one_is_not() {
    let Inputs {
        settled,
        routed,
        bench,
        booster,
        model,
    } = reference_inputs();
    let never = [
        CrashFlag::LapBeltNeverLoaded,
        CrashFlag::ShoulderBeltNeverLoaded,
    ];

    let quiet = CrashSettings {
        duration_ms: 30.0,
        ..CrashSettings::default()
    };
    let none = Curve::constant(0.0);
    let c = crash(&model, &settled, &routed, &booster, &bench, &none, &quiet).unwrap();
    for f in never {
        assert!(
            c.flags.contains(&f),
            "no pulse: flags {:?} lack {f:?}",
            c.flags
        );
    }

    let cs = CrashSettings::default();
    let pulse = Curve::new(Pulse::nominal_fmvss213().curve_points(cs.duration_ms)).unwrap();
    let c = crash(&model, &settled, &routed, &booster, &bench, &pulse, &cs).unwrap();
    for f in never {
        assert!(
            !c.flags.contains(&f),
            "nominal pulse: flags {:?} have {f:?}",
            c.flags
        );
    }
}
