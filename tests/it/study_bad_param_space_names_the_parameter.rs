//! A bad user-given parameter space (or rule/sampler setting) is refused with a typed error
//! that names the parameter, both from Rust and from a TOML table.

use dag::booster::ShoulderGuide;
use dag::study::{Interval, ParamSpace, RuleSettings, SamplerSettings, StudyError, sample};

fn refuse(space: &ParamSpace) -> StudyError {
    sample(
        space,
        &RuleSettings::default(),
        &SamplerSettings::default(),
        5,
        &[],
    )
    .unwrap_err()
}

#[test]
fn inverted_range_names_the_parameter_and_values() {
    let space = ParamSpace {
        cushion_breadth_mm: Interval::new(400.0, 300.0),
        ..ParamSpace::default()
    };
    let err = refuse(&space);
    assert_eq!(
        err,
        StudyError::InvertedRange {
            parameter: "cushion_breadth_mm".into(),
            min: 400.0,
            max: 300.0
        }
    );
    let msg = err.to_string();
    assert!(
        msg.contains("cushion_breadth_mm") && msg.contains("400") && msg.contains("300"),
        "{msg}"
    );
}

#[test]
fn nan_bound_names_the_parameter() {
    let space = ParamSpace {
        lap_guide_z_mm: Interval::new(f64::NAN, 10.0),
        ..ParamSpace::default()
    };
    assert!(
        matches!(refuse(&space), StudyError::NonFinite { parameter, .. } if parameter == "lap_guide_z_mm")
    );
}

#[test]
fn absurd_range_names_the_parameter() {
    let space = ParamSpace {
        total_cushion_length_mm: Interval::new(-50.0, 300.0),
        ..ParamSpace::default()
    };
    assert!(
        matches!(refuse(&space), StudyError::OutsideSanity { parameter, .. } if parameter == "total_cushion_length_mm")
    );
}

#[test]
fn empty_and_duplicate_and_forbidden_levels_name_the_parameter() {
    let empty = ParamSpace {
        posture: vec![],
        ..ParamSpace::default()
    };
    assert!(
        matches!(refuse(&empty), StudyError::EmptyLevels { parameter } if parameter == "posture")
    );
    let dup = ParamSpace {
        isofix: vec![true, true],
        ..ParamSpace::default()
    };
    assert!(
        matches!(refuse(&dup), StudyError::DuplicateLevel { parameter, .. } if parameter == "isofix")
    );
    let fixed = ParamSpace {
        shoulder_guide_type_backless: vec![ShoulderGuide::Fixed],
        ..ParamSpace::default()
    };
    assert!(
        matches!(refuse(&fixed), StudyError::InvalidLevel { parameter, .. } if parameter == "shoulder_guide_type_backless")
    );
}

#[test]
fn bad_space_from_toml_is_refused_with_the_parameter_name() {
    let space: ParamSpace =
        toml::from_str("seatback_depth_300_mm = { min = 120.0, max = 60.0 }").unwrap();
    assert!(refuse(&space).to_string().contains("seatback_depth_300_mm"));
    let typo = toml::from_str::<ParamSpace>("cushion_breath_mm = { min = 1.0, max = 2.0 }");
    assert!(typo.unwrap_err().to_string().contains("cushion_breath_mm"));
}

#[test]
fn bad_rule_and_sampler_settings_name_the_setting() {
    let rules = RuleSettings {
        cushion_depth_full_band_mm: -1.0,
        ..RuleSettings::default()
    };
    let err = sample(
        &ParamSpace::default(),
        &rules,
        &SamplerSettings::default(),
        5,
        &[],
    )
    .unwrap_err();
    assert!(
        matches!(err, StudyError::BadRule { parameter, .. } if parameter == "cushion_depth_full_band_mm")
    );
    let settings = SamplerSettings {
        cooling: 1.5,
        ..SamplerSettings::default()
    };
    let err = sample(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &settings,
        5,
        &[],
    )
    .unwrap_err();
    assert!(matches!(err, StudyError::BadSampler { parameter, .. } if parameter == "cooling"));
}
