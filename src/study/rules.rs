//! Appendix B dependency rules: map a unit point to a `Design` that obeys every rule.
//!
//! Each dependent parameter has its own unit coordinate, mapped into the band its
//! independents allow (fit line +/- band, intersected with the space's range). The ranges
//! of the independents are narrowed up front (`Realizer::new`) so that every band is
//! non-empty for every unit point: e.g. total cushion length is restricted to the values for
//! which cushion length 1 on its line and length 2 = total - length 1 both fit their ranges.

use super::error::StudyError;
use super::estimates::{LinearFit, RuleSettings};
use super::params::{Design, Interval, ParamSpace};
use super::unit::{ActiveMask, ContinuousCoord as C, LevelCoord as L, UnitPoint, check_point};
use super::window::{LapWindow, ResolvedWindow};
use crate::booster::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide};

/// The set of independent values `x` for which `fit(x) +/- band` meets `dep`
/// (`None` if empty; bounds may be infinite).
fn admissible(fit: &LinearFit, band: f64, dep: &Interval) -> Option<Interval> {
    let lo = dep.min - band - fit.intercept;
    let hi = dep.max + band - fit.intercept;
    if fit.slope == 0.0 {
        return (lo <= 0.0 && 0.0 <= hi).then_some(Interval::new(f64::NEG_INFINITY, f64::INFINITY));
    }
    let (a, b) = (lo / fit.slope, hi / fit.slope);
    Some(Interval::new(a.min(b), a.max(b)))
}

/// `[fit(x) - band, fit(x) + band]` intersected with `dep`; a rounding-level miss collapses to
/// the nearest admissible point.
fn band(fit: &LinearFit, band: f64, x: f64, dep: &Interval) -> Interval {
    let y = fit.eval(x);
    Interval::new(y - band, y + band)
        .intersect(dep)
        .unwrap_or_else(|| {
            let v = y.clamp(dep.min, dep.max);
            Interval::new(v, v)
        })
}

fn infeasible(parameter: &str, reason: &str) -> StudyError {
    StudyError::Infeasible {
        parameter: parameter.to_string(),
        reason: reason.to_string(),
    }
}

fn meet(a: Option<Interval>, b: &Interval) -> Option<Interval> {
    a.and_then(|a| a.intersect(b))
}

/// A validated space + rules with the independents' admissible ranges resolved; turns unit
/// points into designs.
#[derive(Debug, Clone)]
pub struct Realizer {
    space: ParamSpace,
    rules: RuleSettings,
    seatback_depth_bight_full: Interval,
    cushion_depth_backless: Interval,
    total_cushion_length: Interval,
    cushion_angle_1: Interval,
    /// Lap windows clipped to the space's x/z box (`None` if the type is not sampled).
    lap_wide: Option<ResolvedWindow>,
    lap_narrow: Option<ResolvedWindow>,
    lap_slipring: Option<ResolvedWindow>,
    /// The fixed shoulder guide window clipped to the space's x/y box (`None` without full
    /// boosters).
    shoulder_full: Option<ResolvedWindow>,
    level_counts: [usize; L::COUNT],
}

impl Realizer {
    /// Validate `space` and `rules` and resolve every admissible range; `Infeasible` names the
    /// parameter whose constraints cannot all hold.
    pub fn new(space: &ParamSpace, rules: &RuleSettings) -> Result<Self, StudyError> {
        space.validate()?;
        rules.validate()?;
        let s = space;
        let r = rules;
        let has_full = s.booster_type.contains(&BoosterType::Full);
        let has_backless = s.booster_type.contains(&BoosterType::Backless);

        // Full boosters: seatback depth at bight must put both the A5 line (depth at 300 mm)
        // and the A2 band (cushion depth) inside their ranges.
        let sb = meet(
            meet(
                admissible(
                    &r.seatback_depth_300_fit,
                    r.seatback_depth_300_band_mm,
                    &s.seatback_depth_300_mm,
                ),
                &s.seatback_depth_bight_mm,
            ),
            &admissible(
                &r.cushion_depth_full_fit,
                r.cushion_depth_full_band_mm,
                &s.cushion_depth_bight_mm,
            )
            .unwrap_or(Interval::new(f64::INFINITY, f64::INFINITY)),
        );
        let sb = match (has_full, sb) {
            (_, Some(iv)) => iv,
            (false, None) => s.seatback_depth_bight_mm,
            (true, None) => {
                return Err(infeasible(
                    "seatback_depth_bight_mm",
                    "no full-booster value puts seatback_depth_300_mm and cushion_depth_bight_mm \
                     (fit +/- band) inside their ranges",
                ));
            }
        };
        let cd_backless = match (
            has_backless,
            r.cushion_depth_backless_mm
                .intersect(&s.cushion_depth_bight_mm),
        ) {
            (_, Some(iv)) => iv,
            (false, None) => s.cushion_depth_bight_mm,
            (true, None) => {
                return Err(infeasible(
                    "cushion_depth_bight_mm",
                    "rules.cushion_depth_backless_mm does not meet the space's range",
                ));
            }
        };

        // Cushion lengths: length 1 = A6 line +/- band inside its range, length 2 = total -
        // length 1 inside its range. Three intervals of length 1 must meet; in 1-D that is
        // pairwise, each pair giving an interval of totals.
        let f1 = &r.cushion_length_1_fit;
        let h1 = r.cushion_length_1_band_mm;
        let rest = LinearFit {
            intercept: -f1.intercept,
            slope: 1.0 - f1.slope,
        };
        let l1 = &s.cushion_length_1_mm;
        let l2 = &s.cushion_length_2_mm;
        let sum_range = Interval::new(l1.min + l2.min, l1.max + l2.max);
        let total = meet(
            meet(
                meet(admissible(f1, h1, l1), &s.total_cushion_length_mm),
                &admissible(&rest, h1, l2).unwrap_or(Interval::new(f64::INFINITY, f64::INFINITY)),
            ),
            &sum_range,
        )
        .ok_or_else(|| {
            infeasible(
                "total_cushion_length_mm",
                "no total length lets cushion_length_1_mm (fit +/- band) and cushion_length_2_mm \
                 = total - length 1 both lie in their ranges",
            )
        })?;

        let angle_1 = meet(
            admissible(
                &r.cushion_angle_2_fit,
                r.cushion_angle_2_band_deg,
                &s.cushion_angle_2_deg,
            ),
            &s.cushion_angle_1_deg,
        )
        .ok_or_else(|| {
            infeasible(
                "cushion_angle_1_deg",
                "no value puts cushion_angle_2_deg (fit +/- band) inside its range",
            )
        })?;

        let lap_types = &s.lap_guide_type;
        let need = |t: LapGuide| lap_types.contains(&t);
        let resolve = |name: &str, needed: bool, w: &LapWindow, angled: bool| {
            if !needed {
                return Ok(None);
            }
            let rw =
                ResolvedWindow::new(w, &s.lap_guide_x_mm, &s.lap_guide_z_mm).ok_or_else(|| {
                    infeasible(
                        "lap_guide_x_mm",
                        &format!("the {name} window does not meet the space's x/z box"),
                    )
                })?;
            if angled {
                for k in rw.regions() {
                    if w.regions[k]
                        .angle_deg
                        .intersect(&s.lap_guide_angle_deg)
                        .is_none()
                    {
                        return Err(infeasible(
                            "lap_guide_angle_deg",
                            &format!(
                                "the {name} window's region '{}' angle range does not meet the \
                                 space's range",
                                w.regions[k].name
                            ),
                        ));
                    }
                }
            }
            Ok(Some(rw))
        };
        let lap_wide = resolve("wide", need(LapGuide::Wide), &r.lap_wide, true)?;
        let lap_narrow = resolve("narrow", need(LapGuide::Narrow), &r.lap_narrow, true)?;
        let lap_slipring = resolve(
            "slipring",
            need(LapGuide::Fixed) || need(LapGuide::Flexible),
            &r.lap_slipring,
            false,
        )?;
        let shoulder_full = if has_full {
            Some(
                ResolvedWindow::new(
                    &r.shoulder_full.as_window(),
                    &s.shoulder_guide_x_mm,
                    &s.shoulder_guide_y_mm,
                )
                .ok_or_else(|| {
                    infeasible(
                        "shoulder_guide_x_mm",
                        "the full-booster shoulder window does not meet the space's x/y box",
                    )
                })?,
            )
        } else {
            None
        };

        let level_counts = [
            s.booster_type.len(),
            s.cushion_stiffness.len(),
            s.isofix.len(),
            s.lap_guide_type.len(),
            s.shoulder_guide_type_backless.len(),
            s.lap_anchor.len(),
            s.posture.len(),
        ];
        Ok(Realizer {
            space: space.clone(),
            rules: rules.clone(),
            seatback_depth_bight_full: sb,
            cushion_depth_backless: cd_backless,
            total_cushion_length: total,
            cushion_angle_1: angle_1,
            lap_wide,
            lap_narrow,
            lap_slipring,
            shoulder_full,
            level_counts,
        })
    }

    /// Number of levels of each categorical coordinate (`LevelCoord::ALL` order).
    pub fn level_counts(&self) -> [usize; L::COUNT] {
        self.level_counts
    }

    /// Which coordinates can change a design (the sampler's distance uses only these).
    pub fn active_mask(&self) -> ActiveMask {
        let s = &self.space;
        let r = &self.rules;
        let full = s.booster_type.contains(&BoosterType::Full);
        let backless = s.booster_type.contains(&BoosterType::Backless);
        let wide = |iv: &Interval| iv.width() > 0.0;
        let types = &s.lap_guide_type;
        let has = |t: LapGuide| types.contains(&t);
        let slip = has(LapGuide::Fixed) || has(LapGuide::Flexible);
        let windows = [
            (has(LapGuide::Wide), &self.lap_wide, &r.lap_wide, true),
            (has(LapGuide::Narrow), &self.lap_narrow, &r.lap_narrow, true),
            (slip, &self.lap_slipring, &r.lap_slipring, false),
        ];
        let (mut lap_x, mut lap_z, mut lap_angle) = (false, false, false);
        for (used, rw, w, angled) in windows {
            let Some(rw) = rw.as_ref().filter(|_| used) else {
                continue;
            };
            let (vx, vz) = rw.varies();
            lap_x |= vx;
            lap_z |= vz;
            lap_angle |= angled
                && rw.regions().any(|k| {
                    w.regions[k]
                        .angle_deg
                        .intersect(&s.lap_guide_angle_deg)
                        .is_some_and(|iv| iv.width() > 0.0)
                });
        }
        let mut continuous = vec![false; C::COUNT];
        continuous[C::SeatbackDepthBight.index()] = full && wide(&self.seatback_depth_bight_full);
        continuous[C::TotalCushionLength.index()] = wide(&self.total_cushion_length);
        continuous[C::CushionAngle1.index()] = wide(&self.cushion_angle_1);
        continuous[C::CushionDepthBight.index()] =
            (full && r.cushion_depth_full_band_mm > 0.0 && wide(&s.cushion_depth_bight_mm))
                || (backless && wide(&self.cushion_depth_backless));
        continuous[C::CushionBreadth.index()] = wide(&s.cushion_breadth_mm);
        continuous[C::SeatbackDepth300.index()] =
            full && r.seatback_depth_300_band_mm > 0.0 && wide(&s.seatback_depth_300_mm);
        continuous[C::CushionLength1.index()] = r.cushion_length_1_band_mm > 0.0
            && wide(&s.cushion_length_1_mm)
            && wide(&s.cushion_length_2_mm);
        continuous[C::CushionAngle2.index()] =
            r.cushion_angle_2_band_deg > 0.0 && wide(&s.cushion_angle_2_deg);
        continuous[C::LapGuideX.index()] = lap_x;
        continuous[C::LapGuideZ.index()] = lap_z;
        continuous[C::LapGuideAngle.index()] = lap_angle;
        let (sh_x, sh_y) = self
            .shoulder_full
            .as_ref()
            .map_or((false, false), |w| w.varies());
        continuous[C::ShoulderGuideX.index()] = full && sh_x;
        continuous[C::ShoulderGuideY.index()] = full && sh_y;
        let mut levels: Vec<bool> = self.level_counts.iter().map(|&k| k > 1).collect();
        levels[L::ShoulderGuideBackless.index()] &= backless;
        ActiveMask { continuous, levels }
    }

    /// The design of unit point `p` (numbered `index`), obeying every Appendix B rule.
    pub fn realize(&self, index: u32, p: &UnitPoint) -> Result<Design, StudyError> {
        check_point(index as usize, p, &self.level_counts)?;
        let s = &self.space;
        let r = &self.rules;
        let u = |c: C| p.continuous[c.index()];
        let lv = |c: L| p.levels[c.index()] as usize;

        let booster_type = s.booster_type[lv(L::BoosterType)];
        let full = booster_type == BoosterType::Full;

        // Seatback depths: 0 for backless (Appendix B); for full, depth at 300 mm on the A5
        // line (+/- its band, 0 by default).
        let (sb, sb300) = if full {
            let sb = self
                .seatback_depth_bight_full
                .lerp(u(C::SeatbackDepthBight));
            let sb300 = band(
                &r.seatback_depth_300_fit,
                r.seatback_depth_300_band_mm,
                sb,
                &s.seatback_depth_300_mm,
            )
            .lerp(u(C::SeatbackDepth300));
            (sb, sb300)
        } else {
            (0.0, 0.0)
        };
        // Cushion depth at bight: full inside the A2 prediction band, backless independent.
        let cushion_depth = if full {
            band(
                &r.cushion_depth_full_fit,
                r.cushion_depth_full_band_mm,
                sb,
                &s.cushion_depth_bight_mm,
            )
        } else {
            self.cushion_depth_backless
        }
        .lerp(u(C::CushionDepthBight));

        // Cushion lengths: length 1 in the A6 band, length 2 = total - length 1.
        let total = self.total_cushion_length.lerp(u(C::TotalCushionLength));
        let l2 = &s.cushion_length_2_mm;
        let by_rest = Interval::new(total - l2.max, total - l2.min);
        let l1_band = band(
            &r.cushion_length_1_fit,
            r.cushion_length_1_band_mm,
            total,
            &s.cushion_length_1_mm,
        );
        let l1 = l1_band
            .intersect(&by_rest)
            .unwrap_or(l1_band)
            .lerp(u(C::CushionLength1));
        let length_2 = total - l1;

        // Cushion angle 2 on the A7 line.
        let angle_1 = self.cushion_angle_1.lerp(u(C::CushionAngle1));
        let angle_2 = band(
            &r.cushion_angle_2_fit,
            r.cushion_angle_2_band_deg,
            angle_1,
            &s.cushion_angle_2_deg,
        )
        .lerp(u(C::CushionAngle2));

        // Lap guide: position inside the type's window; angle per wide region or narrow range;
        // sliprings have no angle (stored 0.0).
        let lap_guide_type = s.lap_guide_type[lv(L::LapGuideType)];
        let (window, rw) = match lap_guide_type {
            LapGuide::Wide => (&r.lap_wide, &self.lap_wide),
            LapGuide::Narrow => (&r.lap_narrow, &self.lap_narrow),
            LapGuide::Fixed | LapGuide::Flexible => (&r.lap_slipring, &self.lap_slipring),
        };
        // Unreachable `None`: Realizer::new resolved the window of every sampled type.
        let rw = rw
            .as_ref()
            .ok_or_else(|| infeasible("lap_guide_type", "no window for the type"))?;
        let (lap_x, lap_z, region) = rw.map(u(C::LapGuideX), u(C::LapGuideZ));
        let lap_angle = if lap_guide_type.has_angle() {
            window.regions[region]
                .angle_deg
                .intersect(&s.lap_guide_angle_deg)
                // Unreachable: Realizer::new checked every present region.
                .unwrap_or(s.lap_guide_angle_deg)
                .lerp(u(C::LapGuideAngle))
        } else {
            0.0
        };

        // Shoulder guide: full -> fixed, inside its 2-D window; backless -> flexible or free,
        // position not applicable (0.0).
        let (shoulder_guide_type, sx, sy) = if full {
            // Unreachable `None`: Realizer::new resolved the window when full is sampled.
            let w = self
                .shoulder_full
                .as_ref()
                .ok_or_else(|| infeasible("booster_type", "no shoulder window"))?;
            let (sx, sy, _) = w.map(u(C::ShoulderGuideX), u(C::ShoulderGuideY));
            (ShoulderGuide::Fixed, sx, sy)
        } else {
            (
                s.shoulder_guide_type_backless[lv(L::ShoulderGuideBackless)],
                0.0,
                0.0,
            )
        };

        Ok(Design {
            index,
            booster: BoosterSpec {
                booster_type,
                seatback_depth_bight_mm: sb,
                total_cushion_length_mm: total,
                cushion_angle_1_deg: angle_1,
                cushion_depth_bight_mm: cushion_depth,
                cushion_breadth_mm: s.cushion_breadth_mm.lerp(u(C::CushionBreadth)),
                seatback_depth_300_mm: sb300,
                cushion_length_1_mm: l1,
                cushion_length_2_mm: length_2,
                cushion_angle_2_deg: angle_2,
                cushion_stiffness: s.cushion_stiffness[lv(L::CushionStiffness)],
                isofix: s.isofix[lv(L::Isofix)],
                lap_guide_type,
                lap_guide_angle_deg: lap_angle,
                lap_guide_x_mm: lap_x,
                lap_guide_z_mm: lap_z,
                shoulder_guide_type,
                shoulder_guide_x_mm: sx,
                shoulder_guide_y_mm: sy,
            },
            lap_anchor: s.lap_anchor[lv(L::LapAnchor)],
            posture: s.posture[lv(L::Posture)],
        })
    }
}

/// Map one unit point to its design (index 0) under `space` and `rules`.
pub fn realize(
    space: &ParamSpace,
    rules: &RuleSettings,
    point: &UnitPoint,
) -> Result<Design, StudyError> {
    Realizer::new(space, rules)?.realize(0, point)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn point(u: f64, levels: [u32; L::COUNT]) -> UnitPoint {
        UnitPoint {
            continuous: vec![u; C::COUNT],
            levels: levels.to_vec(),
        }
    }

    #[test]
    fn default_space_keeps_table_ii_ranges_for_independents() {
        let r = Realizer::new(&ParamSpace::default(), &RuleSettings::default()).unwrap();
        let s = ParamSpace::default();
        assert!((r.total_cushion_length.min - s.total_cushion_length_mm.min).abs() < 1e-9);
        assert!((r.total_cushion_length.max - s.total_cushion_length_mm.max).abs() < 1e-9);
        assert!((r.seatback_depth_bight_full.max - s.seatback_depth_bight_mm.max).abs() < 1e-9);
        assert!((r.cushion_angle_1.min - s.cushion_angle_1_deg.min).abs() < 1e-9);
    }

    #[test]
    fn extreme_full_point_lands_on_range_ends() {
        let d = realize(
            &ParamSpace::default(),
            &RuleSettings::default(),
            &point(1.0, [0; 7]),
        )
        .unwrap();
        assert!((d.booster.seatback_depth_bight_mm - 197.0).abs() < 1e-9);
        assert!((d.booster.seatback_depth_300_mm - 141.3).abs() < 1e-9);
        // Length 1 at the top of the A6 band at the longest total.
        let r = RuleSettings::default();
        let top = r.cushion_length_1_fit.eval(405.7) + r.cushion_length_1_band_mm;
        assert!((d.booster.cushion_length_1_mm - top).abs() < 1e-9);
        assert!((d.booster.cushion_length_2_mm - (405.7 - top)).abs() < 1e-9);
        // Angle 2 on the decreasing A7 line: the largest angle 1 gives the smallest angle 2.
        assert!((d.booster.cushion_angle_2_deg - 54.7).abs() < 1e-9);
        assert_eq!(d.booster.shoulder_guide_type, ShoulderGuide::Fixed);
    }

    #[test]
    fn shoulder_positions_fill_the_window_but_not_the_cut_corners() {
        let r = Realizer::new(&ParamSpace::default(), &RuleSettings::default()).unwrap();
        let rules = RuleSettings::default();
        let at = |ux: f64, uy: f64| {
            let mut p = point(0.5, [0; 7]);
            p.continuous[C::ShoulderGuideX.index()] = ux;
            p.continuous[C::ShoulderGuideY.index()] = uy;
            let b = r.realize(0, &p).unwrap().booster;
            (b.shoulder_guide_x_mm, b.shoulder_guide_y_mm)
        };
        // Table II extremes of both parameters are reached...
        let near =
            |a: (f64, f64), b: (f64, f64)| (a.0 - b.0).abs() < 1e-9 && (a.1 - b.1).abs() < 1e-9;
        assert!(near(at(0.0, 0.0), (-71.0, 100.7)), "{:?}", at(0.0, 0.0));
        assert!(near(at(1.0, 1.0), (74.2, 264.0)), "{:?}", at(1.0, 1.0));
        // ...but the forward-narrow and aft-wide box corners are not: at the most forward
        // x the narrowest offset is 180 mm, at the most aft x the widest is 180 mm.
        assert!((at(1.0, 0.0).1 - 180.0).abs() < 1e-9);
        assert!((at(0.0, 1.0).1 - 180.0).abs() < 1e-9);
        assert!(!rules.shoulder_full.contains(74.2, 100.7));
        assert!(!rules.shoulder_full.contains(-71.0, 264.0));
        for i in 0..=20 {
            for j in 0..=20 {
                let (x, y) = at(i as f64 / 20.0, j as f64 / 20.0);
                assert!(rules.shoulder_full.contains(x, y), "{x} {y}");
            }
        }
    }

    #[test]
    fn narrowed_length_2_narrows_total_length() {
        let space = ParamSpace {
            cushion_length_2_mm: Interval::new(105.0, 110.0),
            ..ParamSpace::default()
        };
        let r = Realizer::new(&space, &RuleSettings::default()).unwrap();
        for u in [0.0, 0.5, 1.0] {
            let d = r.realize(0, &point(u, [0; 7])).unwrap();
            assert!(
                d.booster.cushion_length_2_mm >= 105.0 - 1e-9
                    && d.booster.cushion_length_2_mm <= 110.0 + 1e-9
            );
        }
    }

    #[test]
    fn impossible_line_is_an_infeasible_error() {
        let space = ParamSpace {
            cushion_length_2_mm: Interval::new(34.3, 50.0),
            ..ParamSpace::default()
        };
        let rules = RuleSettings {
            cushion_length_1_band_mm: 0.0,
            ..RuleSettings::default()
        };
        let err = Realizer::new(&space, &rules).unwrap_err();
        assert!(
            matches!(err, StudyError::Infeasible { ref parameter, .. } if parameter == "total_cushion_length_mm"),
            "{err}"
        );
    }
}
