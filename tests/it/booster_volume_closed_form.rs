//! The booster volume (sum of exact hexahedron volumes) equals closed forms: a box-like
//! design on a level bench is (A + B) x D x breadth + A x H x width; and for generated designs
//! it equals the profile outline areas (shoelace) times the widths. Mass = volume x 2.34e-7.

use dag::booster::*;
use dag::testkit;

fn shoelace(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    ((0..n)
        .map(|i| p[i][0] * p[(i + 1) % n][1] - p[(i + 1) % n][0] * p[i][1])
        .sum::<f64>()
        * 0.5)
        .abs()
}

#[test]
fn box_like_design_on_a_level_bench() {
    let bench = build_bench(&BenchSettings {
        cushion_angle_deg: 0.0,
        back_angle_deg: 0.0,
        ..Default::default()
    })
    .unwrap();
    let s = BoosterSettings::default();
    let spec = BoosterSpec {
        seatback_depth_bight_mm: 80.0,
        seatback_depth_300_mm: 80.0,
        cushion_angle_1_deg: 90.0,
        cushion_angle_2_deg: 90.0,
        cushion_depth_bight_mm: 60.0,
        total_cushion_length_mm: 300.0,
        cushion_length_1_mm: 200.0,
        cushion_length_2_mm: 100.0,
        cushion_breadth_mm: 400.0,
        shoulder_guide_y_mm: 150.0,
        ..testkit::reference_spec()
    };
    let b = build(&spec, &bench, &s).unwrap();
    let expect = (80.0 + 300.0) * 60.0 * 400.0
        + 80.0 * s.seatback_height_mm * (150.0 + 2.0 * s.seatback_wing_mm);
    assert!(
        (b.volume_mm3 - expect).abs() < 1e-6 * expect,
        "{} vs {expect}",
        b.volume_mm3
    );
    assert!((b.mass_kg - expect * 2.34e-7).abs() < 1e-9 * b.mass_kg.max(1.0));
}

#[test]
fn generated_designs_volume_is_outline_area_times_width() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let mut n = 0;
    for spec in testkit::demo_specs(99, 30) {
        let Ok(b) = build(&spec, &bench, &s) else {
            continue;
        };
        let p = &b.profile;
        let mut expect = shoelace(&p.cushion_outline_mm) * p.cushion_width_mm;
        if !p.seatback_outline_mm.is_empty() {
            expect += shoelace(&p.seatback_outline_mm) * p.seatback_width_mm;
        }
        assert!(
            (b.volume_mm3 - expect).abs() < 1e-9 * expect,
            "{} vs {expect}",
            b.volume_mm3
        );
        assert_eq!(b.mass_kg, b.volume_mm3 * 2.34e-7);
        n += 1;
    }
    assert!(n >= 20);
}
