//! Settings deserialize from a graph-file TOML table with overrides and refuse unknown keys;
//! building the same design twice gives byte-identical postcard artifacts.

use dag::booster::*;
use dag::testkit;

#[test]
fn toml_overrides_and_unknown_keys() {
    let s: BoosterSettings =
        toml::from_str("seatback_height_mm = 500.0\nplacement_gap_mm = 3.0").unwrap();
    assert_eq!(s.seatback_height_mm, 500.0);
    assert_eq!(s.placement_gap_mm, 3.0);
    assert_eq!(s.density_kg_mm3, 2.34e-7);
    assert!(toml::from_str::<BoosterSettings>("seatbak_height_mm = 1.0").is_err());
    let b: BenchSettings =
        toml::from_str("cushion_angle_deg = 14.0\n[retractor]\nforce_kn = 0.02").unwrap();
    assert_eq!(
        (
            b.cushion_angle_deg,
            b.retractor.force_kn,
            b.retractor.lock_payout_mm
        ),
        (14.0, 0.02, 50.8)
    );
    let spec: BoosterSpec =
        toml::from_str(&toml::to_string(&testkit::reference_spec()).unwrap()).unwrap();
    assert_eq!(spec, testkit::reference_spec());
}

#[test]
fn same_design_same_bytes() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let spec = testkit::demo_specs(5, 1).pop().unwrap();
    let a = build(&spec, &bench, &s).map(|b| postcard::to_allocvec(&b).unwrap());
    let b = build(&spec, &bench, &s).map(|b| postcard::to_allocvec(&b).unwrap());
    assert_eq!(a, b);
    assert_eq!(
        postcard::to_allocvec(&bench).unwrap(),
        postcard::to_allocvec(&build_bench(&BenchSettings::default()).unwrap()).unwrap()
    );
}
