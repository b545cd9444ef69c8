//! `BoosterSpec`: the 20 Table II booster parameters (fields.md names) and their validation.

use serde::{Deserialize, Serialize};

use super::error::SpecError;

/// Booster type (Table II #1): a full (highback) booster or a backless cushion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum BoosterType {
    /// Cushion plus seatback (six parts).
    Full,
    /// Cushion only (three parts).
    Backless,
}

/// Cushion construction stiffness (Table II #11): plastic ("high") or foam/inflatable ("low").
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Stiffness {
    /// Inflatable and foam boosters: low density foam, E 44.16 MPa (paper).
    Low,
    /// Plastic boosters: elastic, E 2 MPa (paper).
    High,
}

/// Lap belt guide type (Table II #14, Fig. 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LapGuide {
    /// Open structure with a wide opening: modelled as a contact part (WC1/WC2), Appendix F.
    Wide,
    /// Narrow open structure: sliprings SR2, SR4, SR5 (Table A6).
    Narrow,
    /// Closed slipring rigidly attached to the cushion: SR4, SR5 (Table A6/A7).
    Fixed,
    /// Closed slipring on a 20 mm fabric strap: SR4, SR5 (Table A6/A7).
    Flexible,
}

impl LapGuide {
    /// Slipring guides (fixed, flexible) carry no angle (Appendix B: "not assigned an angle").
    pub fn has_angle(self) -> bool {
        matches!(self, LapGuide::Wide | LapGuide::Narrow)
    }
}

/// Shoulder belt guide type (Table II #18, Fig. 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ShoulderGuide {
    /// Slipring SR1 fixed to the seatback (all full boosters, Appendix F).
    Fixed,
    /// Slipring SR1 on a leash to the cushion (backless boosters).
    Flexible,
    /// No upper shoulder guide, no slipring (Appendix F).
    Free,
}

/// One booster design: the Table II parameters with units, as agreed in fields.md.
///
/// Frames (DESIGN.md section 4): lap guide coordinates are in the booster seatpan frame
/// (x forward along cushion segment 1 from the booster bight, z up normal to it); shoulder
/// guide coordinates are in the seatback frame: `shoulder_guide_x_mm` is the anterior/posterior
/// offset *normal* to the seatback surface (the seatback frame's fore/aft axis, Table A3),
/// positive forward; `shoulder_guide_y_mm` is the lateral half-spacing of the guides from the
/// booster centreline (the seatback width is twice it, see `profile` docs).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BoosterSpec {
    /// #1 booster type.
    pub booster_type: BoosterType,
    /// #2 horizontal distance from bench seatback surface forward to the booster seatback
    /// surface at the booster bight height, mm (Table II 26.4-197.0; 0 for backless).
    pub seatback_depth_bight_mm: f64,
    /// #3 total cushion length = segment 1 + segment 2 along the segments, mm (207.9-405.7).
    pub total_cushion_length_mm: f64,
    /// #4 cushion segment 1 angle from the upward vertical to the forward segment direction,
    /// deg (55.8-84.6; 90 = level, below 90 rising forward).
    pub cushion_angle_1_deg: f64,
    /// #5 vertical thickness of the booster cushion above the bench at the bight, mm
    /// (31.6-142.8).
    pub cushion_depth_bight_mm: f64,
    /// #6 cushion breadth = lateral distance between the lap belt guides = cushion width, mm
    /// (293.2-447.9).
    pub cushion_breadth_mm: f64,
    /// #7 seatback depth (as #2) 300 mm above the booster bight, mm (48.2-141.3; 0 backless).
    pub seatback_depth_300_mm: f64,
    /// #8 cushion segment 1 length from the bight to the inflection, mm (107.1-288.2).
    pub cushion_length_1_mm: f64,
    /// #9 cushion segment 2 length from the inflection to the seatpan end, mm (34.3-210.0).
    pub cushion_length_2_mm: f64,
    /// #10 cushion segment 2 angle, same convention as #4, deg (54.7-105.2).
    pub cushion_angle_2_deg: f64,
    /// #11 construction stiffness.
    pub cushion_stiffness: Stiffness,
    /// #12 ISOFIX attachment to a fixture behind the bench.
    pub isofix: bool,
    /// #14 lap belt guide type.
    pub lap_guide_type: LapGuide,
    /// #15 lap guide primary-axis angle from seatpan x toward seatpan z, deg (-8.7-100.6);
    /// meaningless for slipring guides (fixed, flexible): store 0.0.
    pub lap_guide_angle_deg: f64,
    /// #16 lap guide anterior/posterior position, seatpan frame x, mm (20.6-206.4).
    pub lap_guide_x_mm: f64,
    /// #17 lap guide superior/inferior position, seatpan frame z, mm (-3.9-87.2).
    pub lap_guide_z_mm: f64,
    /// #18 shoulder belt guide type.
    pub shoulder_guide_type: ShoulderGuide,
    /// #19 shoulder guide anterior/posterior offset normal to the seatback, mm (-71.0-74.2).
    pub shoulder_guide_x_mm: f64,
    /// #20 shoulder guide lateral half-spacing from the centreline, mm (100.7-264.0).
    pub shoulder_guide_y_mm: f64,
}

/// Tolerance on `total = length_1 + length_2`, mm (rounding in a user-written spec).
pub const LENGTH_SUM_TOLERANCE_MM: f64 = 0.5;

impl BoosterSpec {
    /// Checks every field for finiteness, physical sense and the type rules (backless has no
    /// seatback, total length is the sum of the segments); the error names the field.
    pub fn validate(&self) -> Result<(), SpecError> {
        let reals: [(&'static str, f64); 14] = [
            ("seatback_depth_bight_mm", self.seatback_depth_bight_mm),
            ("total_cushion_length_mm", self.total_cushion_length_mm),
            ("cushion_angle_1_deg", self.cushion_angle_1_deg),
            ("cushion_depth_bight_mm", self.cushion_depth_bight_mm),
            ("cushion_breadth_mm", self.cushion_breadth_mm),
            ("seatback_depth_300_mm", self.seatback_depth_300_mm),
            ("cushion_length_1_mm", self.cushion_length_1_mm),
            ("cushion_length_2_mm", self.cushion_length_2_mm),
            ("cushion_angle_2_deg", self.cushion_angle_2_deg),
            ("lap_guide_angle_deg", self.lap_guide_angle_deg),
            ("lap_guide_x_mm", self.lap_guide_x_mm),
            ("lap_guide_z_mm", self.lap_guide_z_mm),
            ("shoulder_guide_x_mm", self.shoulder_guide_x_mm),
            ("shoulder_guide_y_mm", self.shoulder_guide_y_mm),
        ];
        for (field, value) in reals {
            if !value.is_finite() {
                return Err(SpecError::NotFinite { field, value });
            }
        }
        positive("total_cushion_length_mm", self.total_cushion_length_mm)?;
        positive("cushion_depth_bight_mm", self.cushion_depth_bight_mm)?;
        positive("cushion_breadth_mm", self.cushion_breadth_mm)?;
        positive("cushion_length_1_mm", self.cushion_length_1_mm)?;
        positive("cushion_length_2_mm", self.cushion_length_2_mm)?;
        open_range("cushion_angle_1_deg", self.cushion_angle_1_deg, 0.0, 180.0)?;
        open_range("cushion_angle_2_deg", self.cushion_angle_2_deg, 0.0, 180.0)?;
        let sum = self.cushion_length_1_mm + self.cushion_length_2_mm;
        if (sum - self.total_cushion_length_mm).abs() > LENGTH_SUM_TOLERANCE_MM {
            return Err(SpecError::Inconsistent {
                field: "total_cushion_length_mm",
                value: self.total_cushion_length_mm,
                reason: format!(
                    "must equal cushion_length_1_mm + cushion_length_2_mm = {sum:.3} \
                     (Appendix B) within {LENGTH_SUM_TOLERANCE_MM} mm"
                ),
            });
        }
        match self.booster_type {
            BoosterType::Full => {
                positive("seatback_depth_bight_mm", self.seatback_depth_bight_mm)?;
                positive("seatback_depth_300_mm", self.seatback_depth_300_mm)?;
                positive("shoulder_guide_y_mm", self.shoulder_guide_y_mm)?;
            }
            BoosterType::Backless => {
                for (field, value) in [
                    ("seatback_depth_bight_mm", self.seatback_depth_bight_mm),
                    ("seatback_depth_300_mm", self.seatback_depth_300_mm),
                ] {
                    if value != 0.0 {
                        return Err(SpecError::Inconsistent {
                            field,
                            value,
                            reason: "a backless booster has no seatback: must be 0 (Appendix B)"
                                .into(),
                        });
                    }
                }
                if self.shoulder_guide_type == ShoulderGuide::Fixed {
                    return Err(SpecError::Inconsistent {
                        field: "shoulder_guide_type",
                        value: f64::NAN,
                        reason: "fixed shoulder guide needs a seatback; backless boosters use \
                                 flexible or free (Appendix F)"
                            .into(),
                    });
                }
                if self.shoulder_guide_y_mm < 0.0 {
                    return Err(SpecError::OutOfRange {
                        field: "shoulder_guide_y_mm",
                        value: self.shoulder_guide_y_mm,
                        min: 0.0,
                        max: f64::INFINITY,
                    });
                }
            }
        }
        Ok(())
    }
}

fn positive(field: &'static str, value: f64) -> Result<(), SpecError> {
    if value > 0.0 {
        Ok(())
    } else {
        Err(SpecError::OutOfRange {
            field,
            value,
            min: 0.0,
            max: f64::INFINITY,
        })
    }
}

fn open_range(field: &'static str, value: f64, min: f64, max: f64) -> Result<(), SpecError> {
    if value > min && value < max {
        Ok(())
    } else {
        Err(SpecError::OutOfRange {
            field,
            value,
            min,
            max,
        })
    }
}
