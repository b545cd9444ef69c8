//! Every estimated number of the study module, in one overridable place. Appendix B's
//! figures (A1-A7) are not in the text, so each fit is a line argued from the text and Table
//! II (slope, sign, band: see each field) that stays inside the recorded ranges over the
//! independent's range, and each lap guide window is a set of convex 2-D regions argued
//! from Appendix B's words; a graph file overrides any field (`rules` table of the `sample`
//! node, `RuleSettings`). The sampler's own tuning numbers (criterion weights, move budget)
//! are algorithm settings, not estimates of the boosters: `SamplerSettings` (`sampler.rs`,
//! the `sampler` table) documents and overrides them.

use serde::{Deserialize, Serialize};

use super::error::StudyError;
use super::params::{Interval, check_interval, table_ii};
use super::window::{LapRegion, LapWindow, is_convex};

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

    /// The decreasing line through `(a.min, b.max)` and `(a.max, b.min)`: maps range `a`
    /// onto range `b` with a negative sign.
    pub fn range_map_decreasing(a: Interval, b: Interval) -> Self {
        let slope = -b.width() / a.width();
        LinearFit {
            intercept: b.max - slope * a.min,
            slope,
        }
    }

    /// True if the line stays inside `b` (within 1e-9) over the whole of `a`: it "passes
    /// through the recorded ranges".
    pub fn stays_inside(&self, a: Interval, b: Interval) -> bool {
        [a.min, a.max]
            .iter()
            .all(|&x| self.eval(x) >= b.min - 1e-9 && self.eval(x) <= b.max + 1e-9)
    }

    /// The fitted dependent value at `x`.
    pub fn eval(&self, x: f64) -> f64 {
        self.intercept + self.slope * x
    }
}

/// The shoulder guide position window of the fixed guide, the only shoulder guide type with
/// a position (full boosters; a backless booster's flexible or free guide has none, Appendix
/// B): one convex region of the seatback frame in `(x_mm, y_mm)` = (Table II #19
/// anterior/posterior, #20 lateral offset from the centreline). Sampled like a lap window:
/// `x` over the region's x extent, then `y` over the region's slice at that `x`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ShoulderWindow {
    /// Convex polygon, vertices `[x_mm, y_mm]`, in order (either sense).
    pub polygon_xy_mm: Vec<[f64; 2]>,
}

impl ShoulderWindow {
    /// The window as a one-region position window (no angle), for `ResolvedWindow`.
    pub(crate) fn as_window(&self) -> LapWindow {
        LapWindow {
            regions: vec![region(
                "fixed",
                &self.polygon_xy_mm,
                Interval::new(0.0, 0.0),
            )],
        }
    }

    /// True if the guide position `(x_mm, y_mm)` lies in the window (boundary included).
    pub fn contains(&self, x_mm: f64, y_mm: f64) -> bool {
        self.as_window().region_at(x_mm, y_mm).is_some()
    }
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
    /// Estimate: Fig. A6 not in text. Cushion length 1 on total cushion length, positive:
    /// the line that splits the total's excess over `l1.min + l2.min` between the segments in
    /// proportion to their Table II widths (slope 181.1 / (181.1 + 175.7) = 0.508, intercept
    /// 107.1 - 0.508 x 141.4 = 35.3 mm). It stays inside both segments' ranges over the whole
    /// total range (length 1 140.9-241.3 mm, length 2 67.1-164.4 mm). The old "range onto
    /// range" line (slope 0.916) forced length 2 = total - length 1 into 100.8-117.5 mm, a
    /// sliver of Table II's 34.3-210.0.
    pub cushion_length_1_fit: LinearFit,
    /// Estimate: half-width of the band around the A6 line, mm; 45 mm. Appendix B places
    /// length 1 on the line without noise, but Table II records length 1 over 181.1 mm and
    /// length 2 over 175.7 mm with their sum (the total) over only 197.8 mm: a noiseless line
    /// cannot reproduce both ranges, so the sample's residuals about the A6 line must be wide.
    /// 45 mm is the largest distance from the line's ends to Table II's segment extremes
    /// (241.3 -> 288.2 is 46.9, 67.1 -> 34.3 is 32.8, 164.4 -> 210.0 is 45.6), so both segments
    /// reach (nearly) their recorded extremes.
    pub cushion_length_1_band_mm: f64,
    /// Estimate: Fig. A7 not in text. Cushion angle 2 on cushion angle 1, negative: the line
    /// through (55.8, 105.2) and (84.6, 54.7) deg (slope -1.75), mapping Table II's angle 1
    /// range onto angle 2's. Sign argued from the geometry: a seatpan that rises steeply from
    /// the bight (small angle 1) ends in a falling front segment, a near-level one in a raised
    /// front lip; with the positive sign every angle 1 above ~76 deg sent the front segment
    /// into the bench (76 % of all rejections), which boosters that rest on the bench and a
    /// generation the paper calls "robust across the parameters" cannot have. The slope's
    /// magnitude is fixed by the ranges: with no band (Appendix B) only |slope| = 1.75 lets
    /// angle 2 reach its whole Table II range.
    pub cushion_angle_2_fit: LinearFit,
    /// Half-width of the band around the A7 line, deg; 0 = on the line (Appendix B).
    pub cushion_angle_2_band_deg: f64,
    /// Estimate: Fig. A3 not in text. The wide lap guide window: the band between the lines
    /// (20.6, 10.0)-(206.4, -3.9) and (20.6, 87.2)-(206.4, 45.0) mm (seatpan frame), which
    /// keeps Table II's extremes of #16 and #17 (x 20.6-206.4, z -3.9-87.2) but couples them:
    /// guides sit high in the aft region and low forward (Appendix B names an "aft region"
    /// and a "low, forward area"), so the implausible box corner x 206 mm, z 87 mm is out.
    /// Three regions (Appendix B): aft x <= 95 mm, angles 40-100.6 deg ("more vertical");
    /// forward-low below the band's mid-line, -8.7-50 deg ("more horizontal"); forward-high
    /// above it, 10-80 deg.
    pub lap_wide: LapWindow,
    /// Estimate: Fig. A3 not in text. The narrow guide window (three boosters of the sample,
    /// large highbacks): the middle of the wide band, (40, 15), (160, 2), (160, 45), (40, 75)
    /// mm, with Table II's whole angle range.
    pub lap_narrow: LapWindow,
    /// Estimate: Fig. A3 not in text. The slipring (fixed, flexible) window (backless travel
    /// boosters, guides at the hip close to the cushion top): the lower half of the wide
    /// band, (20.6, 10.0), (206.4, -3.9), (206.4, 30.0), (20.6, 50.0) mm; no angle (Appendix
    /// B: "the slipring window does not have an angle range defined"), stored `[0, 0]`.
    pub lap_slipring: LapWindow,
    /// Estimate: Fig. A4 not in text. The fixed (full-booster) shoulder guide window. Table
    /// II makes #19 (x, anterior/posterior, -71.0..74.2 mm) and #20 (y, lateral offset,
    /// 100.7..264.0 mm) depend on each other and on the guide type (#18), so the window is a
    /// 2-D region, not the box. Argued relation: the guides sit at the shoulder on the
    /// seatback's sides, so the further out they are the further forward the side wings that
    /// carry them reach, and the closer in, the further back (at or behind the seatback
    /// surface, beside the neck) they must sit; the offset and the fore/aft position co-vary
    /// positively. The window is the hexagon (-71.0, 100.7), (-71.0, 180.0), (20.0, 264.0),
    /// (74.2, 264.0), (74.2, 180.0), (-20.0, 100.7) mm: it keeps both Table II ranges whole
    /// but cuts the two corners that contradict the relation, guides far forward at the
    /// narrowest spacing (x > -20 mm at y 100.7 mm, well forward of the seatback where the
    /// child's shoulders are) and far aft at the widest (x < 20 mm at y 264 mm, behind wings
    /// that reach that far out). The corner cuts (legs 94.2 x 79.3 and 91 x 84 mm) leave 68 %
    /// of the box.
    pub shoulder_full: ShoulderWindow,
}

fn region(name: &str, polygon_xz_mm: &[[f64; 2]], angle_deg: Interval) -> LapRegion {
    LapRegion {
        name: name.to_string(),
        polygon_xz_mm: polygon_xz_mm.to_vec(),
        angle_deg,
    }
}

impl Default for RuleSettings {
    fn default() -> Self {
        use table_ii::*;
        let (l1, l2) = (CUSHION_LENGTH_1_MM, CUSHION_LENGTH_2_MM);
        let split = l1.width() / (l1.width() + l2.width());
        // Wide band corners (estimates, see `lap_wide`): aft split at x = 95 mm, where the
        // band runs from z 4.4 to 70.3 mm (mid-line 37.4); the forward end's mid-line is 20.6.
        let (x0, x1, xs) = (LAP_GUIDE_X_MM.min, LAP_GUIDE_X_MM.max, 95.0);
        let (z0, z1) = (LAP_GUIDE_Z_MM.min, LAP_GUIDE_Z_MM.max);
        let no_angle = Interval::new(0.0, 0.0);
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
            cushion_length_1_fit: LinearFit {
                intercept: l1.min - split * (l1.min + l2.min),
                slope: split,
            },
            cushion_length_1_band_mm: 45.0,
            cushion_angle_2_fit: LinearFit::range_map_decreasing(
                CUSHION_ANGLE_1_DEG,
                CUSHION_ANGLE_2_DEG,
            ),
            cushion_angle_2_band_deg: 0.0,
            lap_wide: LapWindow {
                regions: vec![
                    region(
                        "aft",
                        &[[x0, 10.0], [xs, 4.4], [xs, 70.3], [x0, z1]],
                        Interval::new(40.0, LAP_GUIDE_ANGLE_DEG.max),
                    ),
                    region(
                        "forward-low",
                        &[[xs, 4.4], [x1, z0], [x1, 20.6], [xs, 37.4]],
                        Interval::new(LAP_GUIDE_ANGLE_DEG.min, 50.0),
                    ),
                    region(
                        "forward-high",
                        &[[xs, 37.4], [x1, 20.6], [x1, 45.0], [xs, 70.3]],
                        Interval::new(10.0, 80.0),
                    ),
                ],
            },
            lap_narrow: LapWindow {
                regions: vec![region(
                    "narrow",
                    &[[40.0, 15.0], [160.0, 2.0], [160.0, 45.0], [40.0, 75.0]],
                    LAP_GUIDE_ANGLE_DEG,
                )],
            },
            lap_slipring: LapWindow {
                regions: vec![region(
                    "slipring",
                    &[[x0, 10.0], [x1, z0], [x1, 30.0], [x0, 50.0]],
                    no_angle,
                )],
            },
            shoulder_full: {
                let (x, y) = (SHOULDER_GUIDE_X_MM, SHOULDER_GUIDE_Y_MM);
                ShoulderWindow {
                    polygon_xy_mm: vec![
                        [x.min, y.min],
                        [x.min, 180.0],
                        [20.0, y.max],
                        [x.max, y.max],
                        [x.max, 180.0],
                        [-20.0, y.min],
                    ],
                }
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
        check_interval(
            "cushion_depth_backless_mm",
            &self.cushion_depth_backless_mm,
            0.0,
            1000.0,
        )?;
        let sh = &self.shoulder_full.polygon_xy_mm;
        if sh
            .iter()
            .any(|v| v[0].abs() > POS.1 || !(0.0..=POS.1).contains(&v[1]))
        {
            return Err(StudyError::BadRule {
                parameter: "shoulder_full.polygon_xy_mm".to_string(),
                value: f64::NAN,
                reason: format!(
                    "vertices must have x within +/-{0} mm and a lateral offset y in [0, {0}] mm",
                    POS.1
                ),
            });
        }
        if !is_convex(sh) {
            return Err(StudyError::BadRule {
                parameter: "shoulder_full.polygon_xy_mm".to_string(),
                value: sh.len() as f64,
                reason: "must be a convex polygon of >= 3 finite vertices with non-zero area"
                    .to_string(),
            });
        }
        for (name, w) in [
            ("lap_wide", &self.lap_wide),
            ("lap_narrow", &self.lap_narrow),
            ("lap_slipring", &self.lap_slipring),
        ] {
            if w.regions.is_empty() {
                return Err(StudyError::BadRule {
                    parameter: format!("{name}.regions"),
                    value: 0.0,
                    reason: "a window needs at least one region".to_string(),
                });
            }
            for (k, r) in w.regions.iter().enumerate() {
                let at = format!("{name}.regions[{k}]");
                check_interval(&format!("{at}.angle_deg"), &r.angle_deg, ANG.0, ANG.1)?;
                if r.polygon_xz_mm.iter().flatten().any(|v| v.abs() > POS.1) {
                    return Err(StudyError::BadRule {
                        parameter: format!("{at}.polygon_xz_mm"),
                        value: f64::NAN,
                        reason: format!("vertices must lie within +/-{} mm", POS.1),
                    });
                }
                if !is_convex(&r.polygon_xz_mm) {
                    return Err(StudyError::BadRule {
                        parameter: format!("{at}.polygon_xz_mm"),
                        value: r.polygon_xz_mm.len() as f64,
                        reason: "must be a convex polygon of >= 3 finite vertices with \
                                 non-zero area"
                            .to_string(),
                    });
                }
            }
        }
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
    fn default_fits_pass_through_the_recorded_ranges() {
        use table_ii::*;
        let r = RuleSettings::default();
        let fits = [
            (
                &r.cushion_depth_full_fit,
                SEATBACK_DEPTH_BIGHT_MM,
                CUSHION_DEPTH_BIGHT_MM,
            ),
            (
                &r.seatback_depth_300_fit,
                SEATBACK_DEPTH_BIGHT_MM,
                SEATBACK_DEPTH_300_MM,
            ),
            (
                &r.cushion_length_1_fit,
                TOTAL_CUSHION_LENGTH_MM,
                CUSHION_LENGTH_1_MM,
            ),
            (
                &r.cushion_angle_2_fit,
                CUSHION_ANGLE_1_DEG,
                CUSHION_ANGLE_2_DEG,
            ),
        ];
        for (fit, a, b) in fits {
            assert!(fit.stays_inside(a, b), "{fit:?}");
        }
        // Length 2 = total - length 1 on the A6 line stays inside its range too.
        let rest = LinearFit {
            intercept: -r.cushion_length_1_fit.intercept,
            slope: 1.0 - r.cushion_length_1_fit.slope,
        };
        assert!(rest.stays_inside(TOTAL_CUSHION_LENGTH_MM, CUSHION_LENGTH_2_MM));
        assert!(r.cushion_angle_2_fit.slope < 0.0);
    }

    #[test]
    fn a_concave_region_is_refused() {
        let mut r = RuleSettings::default();
        r.lap_wide.regions[0].polygon_xz_mm = vec![[0.0, 0.0], [1.0, 0.0], [0.2, 0.2], [0.0, 1.0]];
        let e = r.validate().unwrap_err().to_string();
        assert!(e.contains("lap_wide.regions[0].polygon_xz_mm"), "{e}");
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
        assert_eq!(r.lap_narrow, RuleSettings::default().lap_narrow);
        assert_eq!(r.lap_wide, RuleSettings::default().lap_wide);
    }
}
