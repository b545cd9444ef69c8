//! Belt guides follow the Table A6 use matrix for every lap x shoulder guide combination, and
//! the lap sliprings sit at the sampled seatpan-frame position, SR4 right and SR5 left at half
//! the cushion breadth.

use dag::booster::GuideName::*;
use dag::booster::*;
use dag::testkit;

#[test]
fn table_a6_matrix() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let full = testkit::reference_spec();
    let backless = BoosterSpec {
        booster_type: BoosterType::Backless,
        seatback_depth_bight_mm: 0.0,
        seatback_depth_300_mm: 0.0,
        shoulder_guide_type: ShoulderGuide::Free,
        ..full.clone()
    };
    for (lap, base) in [
        (LapGuide::Wide, vec![SR3, WC1, WC2]),
        (LapGuide::Narrow, vec![SR2, SR3, SR4, SR5]),
        (LapGuide::Flexible, vec![SR3, SR4, SR5]),
        (LapGuide::Fixed, vec![SR3, SR4, SR5]),
    ] {
        for (sg, template) in [
            (ShoulderGuide::Free, &backless),
            (ShoulderGuide::Flexible, &backless),
            (ShoulderGuide::Fixed, &full),
        ] {
            let spec = BoosterSpec {
                lap_guide_type: lap,
                shoulder_guide_type: sg,
                ..template.clone()
            };
            let b = build(&spec, &bench, &s).unwrap();
            let mut want = base.clone();
            if sg != ShoulderGuide::Free {
                want.push(SR1);
            }
            want.sort();
            assert_eq!(b.guides.names(), want, "{lap:?} x {sg:?}");
        }
    }
}

#[test]
fn lap_sliprings_at_sampled_position() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let spec = BoosterSpec {
        lap_guide_type: LapGuide::Fixed,
        lap_guide_angle_deg: 0.0,
        ..testkit::reference_spec()
    };
    let b = build(&spec, &bench, &BoosterSettings::default()).unwrap();
    let f = &b.profile.seatpan_frame;
    for r in b
        .guides
        .sliprings
        .iter()
        .filter(|r| matches!(r.name, SR4 | SR5))
    {
        let d: Vec<f64> = (0..3).map(|k| r.point_mm[k] - f.origin_mm[k]).collect();
        let local = |a: [f64; 3]| d[0] * a[0] + d[1] * a[1] + d[2] * a[2];
        assert!((local(f.x_axis) - spec.lap_guide_x_mm).abs() < 1e-9);
        assert!((local(f.z_axis) - spec.lap_guide_z_mm).abs() < 1e-9);
        let y = if r.name == SR4 { 180.0 } else { -180.0 };
        assert!(
            (r.point_mm[1] - y).abs() < 1e-9,
            "{:?} at y {}",
            r.name,
            r.point_mm[1]
        );
    }
}
