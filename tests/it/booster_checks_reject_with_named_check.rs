//! The Results-section fit checks are typed rejections naming the check and the numbers:
//! a cushion past the bench end, a seatpan dipping into the bench cushion, a seatback leaning
//! into the bench back, and a cushion too thin for 3 elements of 4 mm.

use dag::booster::*;
use dag::testkit;

fn reject(spec: BoosterSpec) -> Rejection {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    match build(&spec, &bench, &BoosterSettings::default()) {
        Err(BoosterError::Rejected(r)) => r,
        other => panic!("expected a rejection, got {:?}", other.map(|b| b.mass_kg)),
    }
}

#[test]
fn cushion_past_bench_end() {
    let r = reject(BoosterSpec {
        seatback_depth_bight_mm: 190.0,
        total_cushion_length_mm: 400.0,
        cushion_length_1_mm: 280.0,
        cushion_length_2_mm: 120.0,
        ..testkit::reference_spec()
    });
    assert_eq!(r.check, Check::CushionPastBenchEnd);
    let msg = r.to_string();
    assert!(
        msg.contains("cushion_past_bench_end") && msg.contains("510.0"),
        "{msg}"
    );
}

#[test]
fn seatpan_into_bench_cushion() {
    let r = reject(BoosterSpec {
        cushion_depth_bight_mm: 35.0,
        cushion_angle_2_deg: 130.0,
        ..testkit::reference_spec()
    });
    assert_eq!(r.check, Check::BenchCushionInterference, "{r}");
}

#[test]
fn seatback_into_bench_back() {
    let r = reject(BoosterSpec {
        seatback_depth_bight_mm: 150.0,
        seatback_depth_300_mm: 20.0,
        ..testkit::reference_spec()
    });
    assert_eq!(r.check, Check::BenchBackInterference, "{r}");
}

#[test]
fn too_thin_to_mesh() {
    let r = reject(BoosterSpec {
        cushion_depth_bight_mm: 11.0,
        cushion_angle_1_deg: 75.0,
        cushion_angle_2_deg: 75.0,
        ..testkit::reference_spec()
    });
    assert_eq!(r.check, Check::MeshableThickness, "{r}");
}

#[test]
fn bad_spec_names_the_field() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let spec = BoosterSpec {
        cushion_length_2_mm: 50.0,
        ..testkit::reference_spec()
    };
    let e = build(&spec, &bench, &BoosterSettings::default()).unwrap_err();
    assert!(e.to_string().contains("total_cushion_length_mm"), "{e}");
}
