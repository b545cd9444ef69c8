//! Every estimated number of the study module, in one overridable place. Appendix B's
//! figures (A1-A7) are not in the text, so each fit is a linear map of the independent
//! parameter's Table II range onto the dependent one's and each window is a Table II box;
//! a graph file overrides any field (`[study.rules]` table, `RuleSettings`).

use serde::{Deserialize, Serialize};

use super::error::StudyError;
use super::params::{Interval, check_interval, table_ii};

/// A straight line `dependent = intercept + slope * independent` (units of the two fields).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LinearFit {
    /// Value at independent = 0.
    pub intercept: f64,
    /// d dependent / d independent.
    pub slope: f64,
}

impl LinearFit {
    /// The increasing line through `(a.min, b.min)` and `(a.max, b.max)`: maps range `a`
    /// onto range `b` (our stand-in for an unpublished best-fit line).
    pub fn range_map(a: Interval, b: Interval) -> Self {
        let slope = b.width() / a.width();
        LinearFit {
            intercept: b.min - slope * a.min,
            slope,
        }
    }

    /// The fitted dependent value at `x`.
    pub fn eval(&self, x: f64) -> f64 {
        self.intercept + self.slope * x
    }
}

/// A rectangular lap guide position window in the seatpan frame (mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PositionWindow {
    /// Anterior/posterior range, mm.
    pub x_mm: Interval,
    /// Superior/inferior range, mm.
    pub z_mm: Interval,
}

/// A position window with one angle range (narrow lap guide).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AngledWindow {
    /// Anterior/posterior range, mm.
    pub x_mm: Interval,
    /// Superior/inferior range, mm.
    pub z_mm: Interval,
    /// Guide angle range, deg.
    pub angle_deg: Interval,
}

/// The wide lap guide window, split in three regions with their own angle ranges
/// (Appendix B): aft (`x <= aft_max_x_mm`), forward-low (`x > aft_max_x_mm`,
/// `z <= forward_low_max_z_mm`), forward-high (the rest).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WideWindow {
    /// Anterior/posterior range of the whole window, mm.
    pub x_mm: Interval,
    /// Superior/inferior range of the whole window, mm.
    pub z_mm: Interval,
    /// Boundary between the aft region and the two forward regions, mm.
    pub aft_max_x_mm: f64,
    /// Boundary between forward-low and forward-high, mm.
    pub forward_low_max_z_mm: f64,
    /// Angle range in the aft region (more vertical), deg.
    pub aft_angle_deg: Interval,
    /// Angle range in the forward-low region (more horizontal), deg.
    pub forward_low_angle_deg: Interval,
    /// Angle range in the forward-high region, deg.
    pub forward_high_angle_deg: Interval,
}

/// The shoulder guide window for full boosters in the seatback frame (mm).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShoulderWindow {
    /// Anterior/posterior range, mm.
    pub x_mm: Interval,
    /// Lateral offset range of each guide from the centreline, mm.
    pub y_mm: Interval,
}

/// The Appendix B dependency rules' numbers. All defaults are estimates (figures not in
/// the text); each field's doc says how it was made.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RuleSettings {
    /// Estimate: Fig. A2 not in text; linear map of Table II seatback depth at bight onto
    /// Table II cushion depth at bight (full boosters).
    pub cushion_depth_full_fit: LinearFit,
    /// Estimate: half-width of Fig. A2's 95 % prediction band, mm; 30 mm (about a quarter
    /// of the Table II cushion depth range, assuming a residual s.d. near 15 mm).
    pub cushion_depth_full_band_mm: f64,
    /// Estimate: Fig. A1 not in text; backless sub-range unknown, so the Table II range of
    /// cushion depth at bight, mm.
    pub cushion_depth_backless_mm: Interval,
    /// Estimate: Fig. A5 not in text; linear map of Table II seatback depth at bight onto
    /// Table II seatback depth at 300 mm (positive relation, paper Methods).
    pub seatback_depth_300_fit: LinearFit,
    /// Half-width of the band around the A5 line, mm; 0 = on the line, as Appendix B says
    /// ("generated along the line of best fit ... rather than sampled with additional noise").
    pub seatback_depth_300_band_mm: f64,
    /// Estimate: Fig. A6 not in text; linear map of Table II total cushion length onto Table
    /// II cushion length 1 (then length 2 = total - length 1 lands in 100.8-117.5 mm).
    pub cushion_length_1_fit: LinearFit,
    /// Half-width of the band around the A6 line, mm; 0 = on the line (Appendix B).
    pub cushion_length_1_band_mm: f64,
    /// Estimate: Fig. A7 not in text; linear map of Table II cushion angle 1 onto Table II
    /// cushion angle 2 (sign of the relation unknown; taken positive).
    pub cushion_angle_2_fit: LinearFit,
    /// Half-width of the band around the A7 line, deg; 0 = on the line (Appendix B).
    pub cushion_angle_2_band_deg: f64,
    /// Estimate: Fig. A3 not in text; wide window = Table II x/z box split at x = 100 mm and
    /// z = 40 mm; aft angles 40-100.6 deg (more vertical), forward-low -8.7-50 deg (more
    /// horizontal), forward-high 10-80 deg.
    pub lap_wide: WideWindow,
    /// Estimate: Fig. A3 not in text; narrow window = Table II x/z box and angle range.
    pub lap_narrow: AngledWindow,
    /// Estimate: Fig. A3 not in text; slipring (fixed, flexible) window = Table II x/z box.
    pub lap_slipring: PositionWindow,
    /// Estimate: Fig. A4 not in text; full-booster shoulder window = Table II x/y box.
    pub shoulder_full: ShoulderWindow,
}

impl Default for RuleSettings {
    fn default() -> Self {
        use table_ii::*;
        let lap_box = PositionWindow {
            x_mm: LAP_GUIDE_X_MM,
            z_mm: LAP_GUIDE_Z_MM,
        };
        RuleSettings {
            cushion_depth_full_fit: LinearFit::range_map(
                SEATBACK_DEPTH_BIGHT_MM,
                CUSHION_DEPTH_BIGHT_MM,
            ),
            cushion_depth_full_band_mm: 30.0,
            cushion_depth_backless_mm: CUSHION_DEPTH_BIGHT_MM,
            seatback_depth_300_fit: LinearFit::range_map(
                SEATBACK_DEPTH_BIGHT_MM,
                SEATBACK_DEPTH_300_MM,
            ),
            seatback_depth_300_band_mm: 0.0,
            cushion_length_1_fit: LinearFit::range_map(
                TOTAL_CUSHION_LENGTH_MM,
                CUSHION_LENGTH_1_MM,
            ),
            cushion_length_1_band_mm: 0.0,
            cushion_angle_2_fit: LinearFit::range_map(CUSHION_ANGLE_1_DEG, CUSHION_ANGLE_2_DEG),
            cushion_angle_2_band_deg: 0.0,
            lap_wide: WideWindow {
                x_mm: LAP_GUIDE_X_MM,
                z_mm: LAP_GUIDE_Z_MM,
                aft_max_x_mm: 100.0,
                forward_low_max_z_mm: 40.0,
                aft_angle_deg: Interval::new(40.0, LAP_GUIDE_ANGLE_DEG.max),
                forward_low_angle_deg: Interval::new(LAP_GUIDE_ANGLE_DEG.min, 50.0),
                forward_high_angle_deg: Interval::new(10.0, 80.0),
            },
            lap_narrow: AngledWindow {
                x_mm: LAP_GUIDE_X_MM,
                z_mm: LAP_GUIDE_Z_MM,
                angle_deg: LAP_GUIDE_ANGLE_DEG,
            },
            lap_slipring: lap_box,
            shoulder_full: ShoulderWindow {
                x_mm: SHOULDER_GUIDE_X_MM,
                y_mm: SHOULDER_GUIDE_Y_MM,
            },
        }
    }
}

fn check_finite(parameter: &str, value: f64) -> Result<(), StudyError> {
    if value.is_finite() {
        Ok(())
    } else {
        Err(StudyError::BadRule {
            parameter: parameter.to_string(),
            value,
            reason: "must be finite".to_string(),
        })
    }
}

fn check_band(parameter: &str, value: f64) -> Result<(), StudyError> {
    check_finite(parameter, value)?;
    if value < 0.0 {
        return Err(StudyError::BadRule {
            parameter: parameter.to_string(),
            value,
            reason: "a band half-width must be >= 0".to_string(),
        });
    }
    Ok(())
}

fn check_fit(parameter: &str, fit: &LinearFit) -> Result<(), StudyError> {
    check_finite(&format!("{parameter}.intercept"), fit.intercept)?;
    check_finite(&format!("{parameter}.slope"), fit.slope)
}

impl RuleSettings {
    /// Validate the rule numbers: finite fits, non-negative bands, sane windows.
    pub fn validate(&self) -> Result<(), StudyError> {
        const POS: (f64, f64) = (-1000.0, 1000.0);
        const ANG: (f64, f64) = (-180.0, 180.0);
        check_fit("cushion_depth_full_fit", &self.cushion_depth_full_fit)?;
        check_fit("seatback_depth_300_fit", &self.seatback_depth_300_fit)?;
        check_fit("cushion_length_1_fit", &self.cushion_length_1_fit)?;
        check_fit("cushion_angle_2_fit", &self.cushion_angle_2_fit)?;
        check_band(
            "cushion_depth_full_band_mm",
            self.cushion_depth_full_band_mm,
        )?;
        check_band(
            "seatback_depth_300_band_mm",
            self.seatback_depth_300_band_mm,
        )?;
        check_band("cushion_length_1_band_mm", self.cushion_length_1_band_mm)?;
        check_band("cushion_angle_2_band_deg", self.cushion_angle_2_band_deg)?;
        let w = &self.lap_wide;
        let n = &self.lap_narrow;
        let s = &self.lap_slipring;
        let sh = &self.shoulder_full;
        let windows: [(&str, &Interval, (f64, f64)); 13] = [
            (
                "cushion_depth_backless_mm",
                &self.cushion_depth_backless_mm,
                (0.0, 1000.0),
            ),
            ("lap_wide.x_mm", &w.x_mm, POS),
            ("lap_wide.z_mm", &w.z_mm, POS),
            ("lap_wide.aft_angle_deg", &w.aft_angle_deg, ANG),
            (
                "lap_wide.forward_low_angle_deg",
                &w.forward_low_angle_deg,
                ANG,
            ),
            (
                "lap_wide.forward_high_angle_deg",
                &w.forward_high_angle_deg,
                ANG,
            ),
            ("lap_narrow.x_mm", &n.x_mm, POS),
            ("lap_narrow.z_mm", &n.z_mm, POS),
            ("lap_narrow.angle_deg", &n.angle_deg, ANG),
            ("lap_slipring.x_mm", &s.x_mm, POS),
            ("lap_slipring.z_mm", &s.z_mm, POS),
            ("shoulder_full.x_mm", &sh.x_mm, POS),
            ("shoulder_full.y_mm", &sh.y_mm, (0.0, 1000.0)),
        ];
        for (name, iv, (lo, hi)) in windows {
            check_interval(name, iv, lo, hi)?;
        }
        check_finite("lap_wide.aft_max_x_mm", w.aft_max_x_mm)?;
        check_finite("lap_wide.forward_low_max_z_mm", w.forward_low_max_z_mm)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_map_sends_range_ends_to_range_ends() {
        let f = LinearFit::range_map(Interval::new(10.0, 20.0), Interval::new(100.0, 300.0));
        assert!((f.eval(10.0) - 100.0).abs() < 1e-12);
        assert!((f.eval(20.0) - 300.0).abs() < 1e-12);
    }

    #[test]
    fn default_rules_are_valid_and_roundtrip_through_toml() {
        let r = RuleSettings::default();
        r.validate().unwrap();
        let text = toml::to_string(&r).unwrap();
        let back: RuleSettings = toml::from_str(&text).unwrap();
        assert_eq!(back, r);
    }

    #[test]
    fn one_field_override_keeps_other_defaults() {
        let r: RuleSettings = toml::from_str("seatback_depth_300_band_mm = 5.0").unwrap();
        assert_eq!(r.seatback_depth_300_band_mm, 5.0);
        assert_eq!(r.lap_wide, RuleSettings::default().lap_wide);
    }
}
