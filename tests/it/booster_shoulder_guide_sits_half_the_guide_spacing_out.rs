//! Table II #20 is the distance between the two shoulder guides: a full booster's SR1 sits
//! half of it outboard of the centreline (global -Y) and its seatback is that spacing plus a
//! wing on each side; a backless booster's flexible guide with no sampled position uses the
//! documented spacing, half of it out.

use dag::booster::*;
use dag::testkit;

fn sr1_y(b: &Booster) -> f64 {
    b.guides
        .sliprings
        .iter()
        .find(|r| r.name == GuideName::SR1)
        .expect("SR1")
        .point_mm[1]
}

#[test]
fn shoulder_guide_sits_half_the_guide_spacing_outboard() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    for spacing in [100.7, 180.0, 264.0] {
        let spec = BoosterSpec {
            shoulder_guide_y_mm: spacing,
            ..testkit::reference_spec()
        };
        let b = build(&spec, &bench, &s).unwrap();
        assert!(
            (sr1_y(&b) + spacing / 2.0).abs() < 1e-9,
            "spacing {spacing}: SR1 at y = {}",
            sr1_y(&b)
        );
        assert!(
            (b.surfaces.seatback_width_mm - (spacing + 2.0 * s.seatback_wing_mm)).abs() < 1e-9,
            "spacing {spacing}: seatback {} mm wide",
            b.surfaces.seatback_width_mm
        );
    }
    let backless = BoosterSpec {
        booster_type: BoosterType::Backless,
        seatback_depth_bight_mm: 0.0,
        seatback_depth_300_mm: 0.0,
        shoulder_guide_type: ShoulderGuide::Flexible,
        shoulder_guide_x_mm: 0.0,
        shoulder_guide_y_mm: 0.0,
        ..testkit::reference_spec()
    };
    let b = build(&backless, &bench, &s).unwrap();
    assert!((sr1_y(&b) + s.backless_shoulder_guide_y_mm / 2.0).abs() < 1e-9);
}
