//! Every value of a 500-design sample lies inside its Table II range, and every Appendix B
//! dependency rule holds, each checked explicitly against numbers written out here.

use dag::booster::{BoosterType, LapGuide, ShoulderGuide};
use dag::study::{Design, ParamSpace, RuleSettings, SamplerSettings, sample_designs};

const EPS: f64 = 1e-9;

fn inside(name: &str, v: f64, lo: f64, hi: f64) {
    assert!(
        v >= lo - EPS && v <= hi + EPS,
        "{name} = {v} outside [{lo}, {hi}]"
    );
}

/// Line through (a0, b0) and (a1, b1): the default "range onto range" fits.
fn line(x: f64, a0: f64, a1: f64, b0: f64, b1: f64) -> f64 {
    b0 + (b1 - b0) / (a1 - a0) * (x - a0)
}

fn designs() -> Vec<Design> {
    let settings = SamplerSettings {
        iterations: 500,
        ..SamplerSettings::default()
    };
    let (_, d) = sample_designs(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &settings,
        500,
        &[],
    )
    .unwrap();
    assert_eq!(d.len(), 500);
    d
}

#[test]
fn sample_of_500_obeys_table_ii_and_every_dependency_rule() {
    let rules = RuleSettings::default();
    let all = designs();
    for (i, d) in all.iter().enumerate() {
        assert_eq!(d.index as usize, i);
        let full = d.booster.booster_type == BoosterType::Full;
        // Table II ranges of the independent and always-applicable parameters.
        inside(
            "total_cushion_length_mm",
            d.booster.total_cushion_length_mm,
            207.9,
            405.7,
        );
        inside(
            "cushion_angle_1_deg",
            d.booster.cushion_angle_1_deg,
            55.8,
            84.6,
        );
        inside(
            "cushion_depth_bight_mm",
            d.booster.cushion_depth_bight_mm,
            31.6,
            142.8,
        );
        inside(
            "cushion_breadth_mm",
            d.booster.cushion_breadth_mm,
            293.2,
            447.9,
        );
        inside(
            "cushion_length_1_mm",
            d.booster.cushion_length_1_mm,
            107.1,
            288.2,
        );
        inside(
            "cushion_length_2_mm",
            d.booster.cushion_length_2_mm,
            34.3,
            210.0,
        );
        inside(
            "cushion_angle_2_deg",
            d.booster.cushion_angle_2_deg,
            54.7,
            105.2,
        );
        inside(
            "lap_guide_angle_deg",
            d.booster.lap_guide_angle_deg,
            -8.7,
            100.6,
        );
        inside("lap_guide_x_mm", d.booster.lap_guide_x_mm, 20.6, 206.4);
        inside("lap_guide_z_mm", d.booster.lap_guide_z_mm, -3.9, 87.2);

        // Rule: cushion length 1 within +/- 45 mm of the A6 line, which splits the total's
        // excess over 107.1 + 34.3 mm in proportion 181.1 : 175.7; length 2 = total - length 1.
        let l1 = 107.1 + 181.1 / (181.1 + 175.7) * (d.booster.total_cushion_length_mm - 141.4);
        assert!(
            (d.booster.cushion_length_1_mm - l1).abs() <= 45.0 + EPS,
            "design {i}: length 1 outside the A6 band"
        );
        assert!(
            (d.booster.cushion_length_2_mm
                - (d.booster.total_cushion_length_mm - d.booster.cushion_length_1_mm))
                .abs()
                < EPS,
            "design {i}: length 2 != total - length 1"
        );
        // Rule: cushion angle 2 on the decreasing A7 line of angle 1.
        let a2 = line(d.booster.cushion_angle_1_deg, 55.8, 84.6, 105.2, 54.7);
        assert!(
            (d.booster.cushion_angle_2_deg - a2).abs() < EPS,
            "design {i}: angle 2 off its line"
        );

        if full {
            inside(
                "seatback_depth_bight_mm",
                d.booster.seatback_depth_bight_mm,
                26.4,
                197.0,
            );
            inside(
                "seatback_depth_300_mm",
                d.booster.seatback_depth_300_mm,
                48.2,
                141.3,
            );
            inside(
                "shoulder_guide_x_mm",
                d.booster.shoulder_guide_x_mm,
                -71.0,
                74.2,
            );
            inside(
                "shoulder_guide_y_mm",
                d.booster.shoulder_guide_y_mm,
                100.7,
                264.0,
            );
            // Rule: depth at 300 mm on the A5 line of depth at bight.
            let sb300 = line(d.booster.seatback_depth_bight_mm, 26.4, 197.0, 48.2, 141.3);
            assert!(
                (d.booster.seatback_depth_300_mm - sb300).abs() < EPS,
                "design {i}: sb300 off its line"
            );
            // Rule: cushion depth within the A2 prediction band (+/- 30 mm) of its line.
            let cd = line(d.booster.seatback_depth_bight_mm, 26.4, 197.0, 31.6, 142.8);
            assert!(
                (d.booster.cushion_depth_bight_mm - cd).abs() <= 30.0 + EPS,
                "design {i}: cushion depth outside the A2 band"
            );
            // Rule: full boosters have a fixed shoulder guide inside the window.
            assert_eq!(
                d.booster.shoulder_guide_type,
                ShoulderGuide::Fixed,
                "design {i}"
            );
            assert!(
                rules
                    .shoulder_full
                    .contains(d.booster.shoulder_guide_x_mm, d.booster.shoulder_guide_y_mm),
                "design {i}: shoulder guide ({}, {}) outside the window",
                d.booster.shoulder_guide_x_mm,
                d.booster.shoulder_guide_y_mm
            );
        } else {
            // Rule: backless => seatback depths 0, shoulder guide flexible or free, no position.
            assert_eq!(d.booster.seatback_depth_bight_mm, 0.0, "design {i}");
            assert_eq!(d.booster.seatback_depth_300_mm, 0.0, "design {i}");
            assert!(
                matches!(
                    d.booster.shoulder_guide_type,
                    ShoulderGuide::Flexible | ShoulderGuide::Free
                ),
                "design {i}: backless with {:?}",
                d.booster.shoulder_guide_type
            );
            assert_eq!(
                (d.booster.shoulder_guide_x_mm, d.booster.shoulder_guide_y_mm),
                (0.0, 0.0)
            );
            // Rule: backless cushion depth sampled independently in its own range.
            assert!(
                rules
                    .cushion_depth_backless_mm
                    .contains(d.booster.cushion_depth_bight_mm)
            );
        }

        // Rule: lap guide inside its type's window; angle per region; sliprings no angle.
        match d.booster.lap_guide_type {
            LapGuide::Wide => {
                let (x, z) = (d.booster.lap_guide_x_mm, d.booster.lap_guide_z_mm);
                // Inside the band between (20.6, 10.0)-(206.4, -3.9) and (20.6, 87.2)-(206.4, 45.0).
                let lo = line(x, 20.6, 206.4, 10.0, -3.9);
                let hi = line(x, 20.6, 206.4, 87.2, 45.0);
                assert!(
                    z >= lo - 0.1 && z <= hi + 0.1,
                    "design {i}: wide guide at ({x}, {z}) outside the band [{lo}, {hi}]"
                );
                let region = rules
                    .lap_wide
                    .region_at(x, z)
                    .expect("inside a wide region");
                let (lo, hi) = match region {
                    // Aft guides more vertical, forward-low more horizontal (Appendix B).
                    0 => {
                        assert!(x <= 95.0 + EPS);
                        (40.0, 100.6)
                    }
                    1 => {
                        assert!(x >= 95.0 - EPS);
                        (-8.7, 50.0)
                    }
                    _ => {
                        assert!(x >= 95.0 - EPS);
                        (10.0, 80.0)
                    }
                };
                inside(
                    "wide lap guide angle",
                    d.booster.lap_guide_angle_deg,
                    lo,
                    hi,
                );
            }
            LapGuide::Narrow => {
                let w = &rules.lap_narrow;
                assert!(
                    w.region_at(d.booster.lap_guide_x_mm, d.booster.lap_guide_z_mm)
                        .is_some()
                );
                inside(
                    "narrow lap guide angle",
                    d.booster.lap_guide_angle_deg,
                    -8.7,
                    100.6,
                );
            }
            LapGuide::Fixed | LapGuide::Flexible => {
                let w = &rules.lap_slipring;
                assert!(
                    w.region_at(d.booster.lap_guide_x_mm, d.booster.lap_guide_z_mm)
                        .is_some()
                );
                assert_eq!(
                    d.booster.lap_guide_angle_deg, 0.0,
                    "design {i}: slipring with an angle"
                );
            }
        }
        // Guide positions 16 and 17 depend on each other: no guide far forward and high.
        assert!(
            !(d.booster.lap_guide_x_mm > 180.0 && d.booster.lap_guide_z_mm > 50.0),
            "design {i}: lap guide at ({}, {})",
            d.booster.lap_guide_x_mm,
            d.booster.lap_guide_z_mm
        );
    }
}

#[test]
fn sample_of_500_covers_every_level_and_wide_region() {
    let all = designs();
    let rules = RuleSettings::default();
    let count = |f: &dyn Fn(&Design) -> bool| all.iter().filter(|d| f(d)).count();
    // Balanced LHS levels: 500 / 2 booster types, 500 / 4 lap guides, 500 / 3 postures.
    assert_eq!(count(&|d| d.booster.booster_type == BoosterType::Full), 250);
    for t in [
        LapGuide::Wide,
        LapGuide::Narrow,
        LapGuide::Fixed,
        LapGuide::Flexible,
    ] {
        assert_eq!(count(&|d| d.booster.lap_guide_type == t), 125, "{t:?}");
    }
    assert!(count(&|d| d.booster.isofix) == 250);
    assert!(count(&|d| d.booster.shoulder_guide_type == ShoulderGuide::Free) > 0);
    assert!(count(&|d| d.booster.shoulder_guide_type == ShoulderGuide::Flexible) > 0);
    for region in 0..3 {
        let n = count(&|d| {
            d.booster.lap_guide_type == LapGuide::Wide
                && rules
                    .lap_wide
                    .region_at(d.booster.lap_guide_x_mm, d.booster.lap_guide_z_mm)
                    == Some(region)
        });
        assert!(n > 0, "no wide guide in {region:?}");
    }
}
