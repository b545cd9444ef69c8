//! The study parameter space (paper Table II plus the restraint/occupant variables) and the
//! realised `Design` record; field names follow the agreed list (`briefs/fields.md`).
//!
//! The booster parameters have one vocabulary, the booster module's: a `Design` embeds a
//! [`BoosterSpec`] and the space's level lists use its enums.

use serde::{Deserialize, Serialize};

use super::error::StudyError;
use crate::booster::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide, Stiffness};

/// Lap belt anchor location, IIHS booster protocol forward/aft positions (paper, Methods).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LapAnchor {
    /// IIHS forward anchor position.
    Forward,
    /// IIHS aft anchor position.
    Aft,
}

/// Occupant slouch posture (paper, "HBM slouching posture"; Fig. 8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Posture {
    /// 19 mm PSIS gap.
    Upright,
    /// Pelvis shifted 25 mm forward.
    Moderate,
    /// Pelvis shifted 50 mm forward.
    Extreme,
}

impl Posture {
    /// Gap between PSIS and the (booster or bench) seatback in mm: 19 mm baseline (paper ref. 19),
    /// +25 mm moderate, +50 mm extreme slouch (paper, "HBM slouching posture").
    pub fn psis_gap_mm(self) -> f64 {
        match self {
            Posture::Upright => 19.0,
            Posture::Moderate => 19.0 + 25.0,
            Posture::Extreme => 19.0 + 50.0,
        }
    }
}

/// One realised booster/restraint/occupant design: every Table II parameter except mass
/// (the booster module computes it) as the booster's [`BoosterSpec`], plus lap anchor and
/// posture. Plain data, cacheable.
///
/// Realised designs obey the Appendix B rules on top of the spec's own validity: the lap
/// guide angle is 0.0 for slipring guides (fixed, flexible); a full booster's shoulder guide
/// is fixed; a backless booster's shoulder guide position is 0.0 (not applicable, its
/// flexible guide sits directly over the shoulder). `shoulder_guide_y_mm` is the distance
/// between the two shoulder guides (paper Methods: "the width of the seatback was determined
/// by the distance between the shoulder belt guides"), so each guide sits half of it from
/// the centreline: 50-132 mm over Table II #20's range, from the base of the 6-year-old's
/// neck to the edge of its shoulder, the spread of shoulder-belt fit real boosters give.
/// (Read as an offset, 101-264 mm, it put 52 of the pilot's 60 belts off the shoulder.)
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Design {
    /// Position of the design in the study sample (0-based).
    pub index: u32,
    /// Table II parameters 1-12 and 14-20.
    pub booster: BoosterSpec,
    /// Lap belt anchor location.
    pub lap_anchor: LapAnchor,
    /// Occupant posture.
    pub posture: Posture,
}

/// The fields of a [`Design`] that are not booster parameters; in the flat record every
/// other field is one of the [`BoosterSpec`]'s.
const OWN_FIELDS: [&str; 3] = ["index", "lap_anchor", "posture"];

impl Design {
    /// The design as one flat record, the booster's fields inline next to `index`,
    /// `lap_anchor` and `posture`: the columns of the design table and the names a graph
    /// file overrides per design.
    pub fn to_flat(&self) -> serde_json::Map<String, serde_json::Value> {
        let mut flat = serde_json::Map::new();
        let Ok(serde_json::Value::Object(m)) = serde_json::to_value(self) else {
            return flat; // unreachable: a Design serialises to an object
        };
        for (k, v) in m {
            match v {
                serde_json::Value::Object(booster) if k == "booster" => flat.extend(booster),
                v => {
                    flat.insert(k, v);
                }
            }
        }
        flat
    }

    /// The inverse of [`Design::to_flat`]; an unknown or missing field is an error naming it.
    pub fn from_flat(
        flat: serde_json::Map<String, serde_json::Value>,
    ) -> Result<Design, serde_json::Error> {
        let mut top = serde_json::Map::new();
        let mut booster = serde_json::Map::new();
        for (k, v) in flat {
            if OWN_FIELDS.contains(&k.as_str()) {
                top.insert(k, v);
            } else {
                booster.insert(k, v);
            }
        }
        top.insert("booster".into(), serde_json::Value::Object(booster));
        serde_json::from_value(serde_json::Value::Object(top))
    }
}

/// A closed interval `[min, max]` in the unit of the field it bounds; `min == max` pins it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Interval {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
}

impl Interval {
    /// `[min, max]`.
    pub const fn new(min: f64, max: f64) -> Self {
        Interval { min, max }
    }

    /// `max - min`.
    pub fn width(&self) -> f64 {
        self.max - self.min
    }

    /// Linear map of a unit coordinate `u` in [0, 1] into the interval.
    pub fn lerp(&self, u: f64) -> f64 {
        (self.min + u * (self.max - self.min)).clamp(self.min, self.max)
    }

    /// True if `x` lies in the interval (inclusive).
    pub fn contains(&self, x: f64) -> bool {
        x >= self.min && x <= self.max
    }

    /// Intersection, `None` if empty.
    pub fn intersect(&self, other: &Interval) -> Option<Interval> {
        let lo = self.min.max(other.min);
        let hi = self.max.min(other.max);
        (lo <= hi).then_some(Interval::new(lo, hi))
    }
}

/// Table II recorded ranges (paper, Table II "Recorded Range").
pub mod table_ii {
    use super::Interval;
    /// 2: seatback depth at bight, mm.
    pub const SEATBACK_DEPTH_BIGHT_MM: Interval = Interval::new(26.4, 197.0);
    /// 3: total cushion length, mm.
    pub const TOTAL_CUSHION_LENGTH_MM: Interval = Interval::new(207.9, 405.7);
    /// 4: cushion angle 1, deg.
    pub const CUSHION_ANGLE_1_DEG: Interval = Interval::new(55.8, 84.6);
    /// 5: cushion depth at bight, mm.
    pub const CUSHION_DEPTH_BIGHT_MM: Interval = Interval::new(31.6, 142.8);
    /// 6: cushion breadth, mm.
    pub const CUSHION_BREADTH_MM: Interval = Interval::new(293.2, 447.9);
    /// 7: seatback depth at 300 mm, mm.
    pub const SEATBACK_DEPTH_300_MM: Interval = Interval::new(48.2, 141.3);
    /// 8: cushion length 1, mm.
    pub const CUSHION_LENGTH_1_MM: Interval = Interval::new(107.1, 288.2);
    /// 9: cushion length 2, mm.
    pub const CUSHION_LENGTH_2_MM: Interval = Interval::new(34.3, 210.0);
    /// 10: cushion angle 2, deg.
    pub const CUSHION_ANGLE_2_DEG: Interval = Interval::new(54.7, 105.2);
    /// 13: booster mass, kg (not sampled; the booster module computes it).
    pub const MASS_KG: Interval = Interval::new(0.25, 11.32);
    /// 15: lap guide angle, deg.
    pub const LAP_GUIDE_ANGLE_DEG: Interval = Interval::new(-8.7, 100.6);
    /// 16: lap guide anterior/posterior position, mm.
    pub const LAP_GUIDE_X_MM: Interval = Interval::new(20.6, 206.4);
    /// 17: lap guide superior/inferior position, mm.
    pub const LAP_GUIDE_Z_MM: Interval = Interval::new(-3.9, 87.2);
    /// 19: shoulder guide anterior/posterior position, mm.
    pub const SHOULDER_GUIDE_X_MM: Interval = Interval::new(-71.0, 74.2);
    /// 20: shoulder guide lateral/medial position (offset from the centreline), mm.
    pub const SHOULDER_GUIDE_Y_MM: Interval = Interval::new(100.7, 264.0);
}

/// The space a study samples: a range per continuous parameter and a level list per
/// categorical one. `Default` is Table II; a graph file may narrow any of it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ParamSpace {
    /// 1: booster types to sample (Table II: full, backless).
    pub booster_type: Vec<BoosterType>,
    /// 2: seatback depth at bight range for full boosters, mm (Table II).
    pub seatback_depth_bight_mm: Interval,
    /// 3: total cushion length, mm (Table II).
    pub total_cushion_length_mm: Interval,
    /// 4: cushion angle 1, deg (Table II).
    pub cushion_angle_1_deg: Interval,
    /// 5: cushion depth at bight, mm (Table II).
    pub cushion_depth_bight_mm: Interval,
    /// 6: cushion breadth, mm (Table II).
    pub cushion_breadth_mm: Interval,
    /// 7: seatback depth at 300 mm for full boosters, mm (Table II).
    pub seatback_depth_300_mm: Interval,
    /// 8: cushion length 1, mm (Table II).
    pub cushion_length_1_mm: Interval,
    /// 9: cushion length 2, mm (Table II).
    pub cushion_length_2_mm: Interval,
    /// 10: cushion angle 2, deg (Table II).
    pub cushion_angle_2_deg: Interval,
    /// 11: stiffness levels (Table II: low, high).
    pub cushion_stiffness: Vec<Stiffness>,
    /// 12: ISOFIX levels (Table II: not fixed, fixed).
    pub isofix: Vec<bool>,
    /// 14: lap guide types (Table II: wide, narrow, fixed, flexible).
    pub lap_guide_type: Vec<LapGuide>,
    /// 15: lap guide angle, deg (Table II).
    pub lap_guide_angle_deg: Interval,
    /// 16: lap guide x, mm, seatpan frame (Table II).
    pub lap_guide_x_mm: Interval,
    /// 17: lap guide z, mm, seatpan frame (Table II).
    pub lap_guide_z_mm: Interval,
    /// 18 (backless only): shoulder guide types for backless boosters (Appendix B: flexible
    /// or none); full boosters always get `fixed`.
    pub shoulder_guide_type_backless: Vec<ShoulderGuide>,
    /// 19: shoulder guide x, mm, seatback frame (Table II).
    pub shoulder_guide_x_mm: Interval,
    /// 20: shoulder guide y (offset from the centreline), mm, seatback frame (Table II).
    pub shoulder_guide_y_mm: Interval,
    /// Lap anchor levels (paper: IIHS forward, aft).
    pub lap_anchor: Vec<LapAnchor>,
    /// Posture levels (paper: upright, 25 mm, 50 mm slouch).
    pub posture: Vec<Posture>,
}

impl Default for ParamSpace {
    fn default() -> Self {
        use table_ii::*;
        ParamSpace {
            booster_type: vec![BoosterType::Full, BoosterType::Backless],
            seatback_depth_bight_mm: SEATBACK_DEPTH_BIGHT_MM,
            total_cushion_length_mm: TOTAL_CUSHION_LENGTH_MM,
            cushion_angle_1_deg: CUSHION_ANGLE_1_DEG,
            cushion_depth_bight_mm: CUSHION_DEPTH_BIGHT_MM,
            cushion_breadth_mm: CUSHION_BREADTH_MM,
            seatback_depth_300_mm: SEATBACK_DEPTH_300_MM,
            cushion_length_1_mm: CUSHION_LENGTH_1_MM,
            cushion_length_2_mm: CUSHION_LENGTH_2_MM,
            cushion_angle_2_deg: CUSHION_ANGLE_2_DEG,
            cushion_stiffness: vec![Stiffness::Low, Stiffness::High],
            isofix: vec![false, true],
            lap_guide_type: vec![
                LapGuide::Wide,
                LapGuide::Narrow,
                LapGuide::Fixed,
                LapGuide::Flexible,
            ],
            lap_guide_angle_deg: LAP_GUIDE_ANGLE_DEG,
            lap_guide_x_mm: LAP_GUIDE_X_MM,
            lap_guide_z_mm: LAP_GUIDE_Z_MM,
            shoulder_guide_type_backless: vec![ShoulderGuide::Flexible, ShoulderGuide::Free],
            shoulder_guide_x_mm: SHOULDER_GUIDE_X_MM,
            shoulder_guide_y_mm: SHOULDER_GUIDE_Y_MM,
            lap_anchor: vec![LapAnchor::Forward, LapAnchor::Aft],
            posture: vec![Posture::Upright, Posture::Moderate, Posture::Extreme],
        }
    }
}

/// Check an interval: finite, `min <= max`, inside the sanity limits `[lo, hi]`.
pub(crate) fn check_interval(
    parameter: &str,
    iv: &Interval,
    lo: f64,
    hi: f64,
) -> Result<(), StudyError> {
    for value in [iv.min, iv.max] {
        if !value.is_finite() {
            return Err(StudyError::NonFinite {
                parameter: parameter.to_string(),
                value,
            });
        }
    }
    if iv.min > iv.max {
        return Err(StudyError::InvertedRange {
            parameter: parameter.to_string(),
            min: iv.min,
            max: iv.max,
        });
    }
    if iv.min < lo || iv.max > hi {
        return Err(StudyError::OutsideSanity {
            parameter: parameter.to_string(),
            min: iv.min,
            max: iv.max,
            limit_min: lo,
            limit_max: hi,
        });
    }
    Ok(())
}

/// Check a level list: non-empty, no duplicates.
fn check_levels<T: PartialEq + std::fmt::Debug>(
    parameter: &str,
    levels: &[T],
) -> Result<(), StudyError> {
    if levels.is_empty() {
        return Err(StudyError::EmptyLevels {
            parameter: parameter.to_string(),
        });
    }
    for (i, level) in levels.iter().enumerate() {
        if levels[..i].contains(level) {
            return Err(StudyError::DuplicateLevel {
                parameter: parameter.to_string(),
                level: format!("{level:?}").to_lowercase(),
            });
        }
    }
    Ok(())
}

/// Sanity limits (not paper values): a length/depth is in [0, 1000] mm, a position in
/// [-1000, 1000] mm, a cushion angle in [0, 180] deg, the lap guide angle in [-180, 180] deg.
const LENGTH_MM: (f64, f64) = (0.0, 1000.0);
const POSITION_MM: (f64, f64) = (-1000.0, 1000.0);
const CUSHION_ANGLE_DEG: (f64, f64) = (0.0, 180.0);
const GUIDE_ANGLE_DEG: (f64, f64) = (-180.0, 180.0);

impl ParamSpace {
    /// Validate a user-given space: every range finite, `min <= max` and inside the sanity
    /// limits; every level list non-empty without duplicates; backless shoulder guides not
    /// `fixed`. The error names the parameter.
    pub fn validate(&self) -> Result<(), StudyError> {
        let ranges: [(&str, &Interval, (f64, f64)); 14] = [
            (
                "seatback_depth_bight_mm",
                &self.seatback_depth_bight_mm,
                LENGTH_MM,
            ),
            (
                "total_cushion_length_mm",
                &self.total_cushion_length_mm,
                LENGTH_MM,
            ),
            (
                "cushion_angle_1_deg",
                &self.cushion_angle_1_deg,
                CUSHION_ANGLE_DEG,
            ),
            (
                "cushion_depth_bight_mm",
                &self.cushion_depth_bight_mm,
                LENGTH_MM,
            ),
            ("cushion_breadth_mm", &self.cushion_breadth_mm, LENGTH_MM),
            (
                "seatback_depth_300_mm",
                &self.seatback_depth_300_mm,
                LENGTH_MM,
            ),
            ("cushion_length_1_mm", &self.cushion_length_1_mm, LENGTH_MM),
            ("cushion_length_2_mm", &self.cushion_length_2_mm, LENGTH_MM),
            (
                "cushion_angle_2_deg",
                &self.cushion_angle_2_deg,
                CUSHION_ANGLE_DEG,
            ),
            (
                "lap_guide_angle_deg",
                &self.lap_guide_angle_deg,
                GUIDE_ANGLE_DEG,
            ),
            ("lap_guide_x_mm", &self.lap_guide_x_mm, POSITION_MM),
            ("lap_guide_z_mm", &self.lap_guide_z_mm, POSITION_MM),
            (
                "shoulder_guide_x_mm",
                &self.shoulder_guide_x_mm,
                POSITION_MM,
            ),
            ("shoulder_guide_y_mm", &self.shoulder_guide_y_mm, LENGTH_MM),
        ];
        for (name, iv, (lo, hi)) in ranges {
            check_interval(name, iv, lo, hi)?;
        }
        check_levels("booster_type", &self.booster_type)?;
        check_levels("cushion_stiffness", &self.cushion_stiffness)?;
        check_levels("isofix", &self.isofix)?;
        check_levels("lap_guide_type", &self.lap_guide_type)?;
        check_levels(
            "shoulder_guide_type_backless",
            &self.shoulder_guide_type_backless,
        )?;
        if self
            .shoulder_guide_type_backless
            .contains(&ShoulderGuide::Fixed)
        {
            return Err(StudyError::InvalidLevel {
                parameter: "shoulder_guide_type_backless".to_string(),
                level: "fixed".to_string(),
                reason: "backless boosters have a flexible guide or none (Appendix B)".to_string(),
            });
        }
        check_levels("lap_anchor", &self.lap_anchor)?;
        check_levels("posture", &self.posture)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_space_is_valid_and_matches_table_ii() {
        let s = ParamSpace::default();
        s.validate().unwrap();
        assert_eq!(s.total_cushion_length_mm, Interval::new(207.9, 405.7));
        assert_eq!(s.lap_guide_type.len(), 4);
    }

    #[test]
    fn space_parses_from_toml_with_a_narrowed_range() {
        let s: ParamSpace = toml::from_str(
            "total_cushion_length_mm = { min = 250.0, max = 300.0 }\nposture = [\"upright\"]",
        )
        .unwrap();
        assert_eq!(s.total_cushion_length_mm, Interval::new(250.0, 300.0));
        assert_eq!(s.posture, vec![Posture::Upright]);
        assert_eq!(s.cushion_breadth_mm, table_ii::CUSHION_BREADTH_MM);
    }

    #[test]
    fn unknown_field_is_refused() {
        assert!(
            toml::from_str::<ParamSpace>("cushion_lenght_mm = { min = 1.0, max = 2.0 }").is_err()
        );
    }

    #[test]
    fn enums_serialize_as_lowercase_strings() {
        let json = serde_json::to_string(&(
            BoosterType::Backless,
            LapGuide::Flexible,
            ShoulderGuide::Free,
            LapAnchor::Aft,
            Posture::Moderate,
            Stiffness::High,
        ))
        .unwrap();
        assert_eq!(
            json,
            r#"["backless","flexible","free","aft","moderate","high"]"#
        );
    }

    #[test]
    fn posture_gaps() {
        assert_eq!(Posture::Moderate.psis_gap_mm(), 44.0);
        assert_eq!(Posture::Extreme.psis_gap_mm(), 69.0);
    }
}
