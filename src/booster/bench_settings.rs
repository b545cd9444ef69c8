//! `BenchSettings`: every number of the updated FMVSS 213 bench model with its source; the
//! graph file may override any of them (`[bench]` table, unknown keys refused).

use serde::{Deserialize, Serialize};

use super::error::SettingsError;

/// Low-density-foam style material law (LS-DYNA *MAT_LOW_DENSITY_FOAM parameters).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FoamLaw {
    /// Mass density, kg/mm^3.
    pub density_kg_mm3: f64,
    /// Young's modulus (tension and contact stiffness), GPa.
    pub youngs_modulus_gpa: f64,
    /// Nominal stress vs nominal strain loading curve, points `[strain, stress_gpa]`, strain
    /// ascending from `[0, 0]`.
    pub loading_curve: Vec<[f64; 2]>,
    /// Hysteretic unloading factor HU in (0, 1]; 1 = no hysteresis.
    pub hysteresis_unloading: f64,
    /// Unloading shape factor SHAPE (> 0).
    pub shape_factor: f64,
    /// Viscous decay constant BETA, 1/ms.
    pub decay_per_ms: f64,
    /// Viscous damping coefficient DAMP (LS-DYNA recommends 0.05-0.5).
    pub viscous_damping: f64,
}

impl Default for FoamLaw {
    /// The NHTSA-Woodbridge bench foam (Appendix C). The tuned values of Fig. A9 are NOT in
    /// the text: every number here is an estimate of a polyurethane seat foam.
    fn default() -> Self {
        FoamLaw {
            // estimate: typical moulded PU seat foam ~50 kg/m^3 = 5.0e-8 kg/mm^3.
            density_kg_mm3: 5.0e-8,
            // estimate: initial compression modulus of seat foam ~0.1 MPa = 1.0e-4 GPa.
            youngs_modulus_gpa: 1.0e-4,
            // estimate: seat foam with a plateau around 5-7 kPa and densification above 60%
            // strain (shape of Fig. A9's force-displacement, values not in the text),
            // bottoming out past 90 % (the seat pan under it): a belted crash pushed the
            // booster 98 mm through the 100 mm cushion when the curve ended at 150 kPa, and
            // in 10 of the pilot's 60 runs when it ended at 2 MPa at 97 %.
            // stress in GPa (1 kPa = 1e-6 GPa).
            loading_curve: vec![
                [0.0, 0.0],
                [0.05, 2.5e-6],
                [0.10, 4.0e-6],
                [0.20, 5.0e-6],
                [0.40, 6.5e-6],
                [0.60, 12.0e-6],
                [0.70, 20.0e-6],
                [0.80, 45.0e-6],
                [0.90, 150.0e-6],
                [0.95, 600.0e-6],
                [0.97, 2000.0e-6],
                [0.975, 20000.0e-6],
            ],
            // estimate: Fig. A9 shows marked hysteresis; HU 0.2 dissipates most load energy.
            hysteresis_unloading: 0.2,
            // estimate: mid-range unloading shape factor.
            shape_factor: 5.0,
            // estimate: BETA 0.01/ms (viscous relaxation over ~100 ms).
            decay_per_ms: 0.01,
            // estimate: LS-DYNA's recommended range 0.05-0.5; 0.2.
            viscous_damping: 0.2,
        }
    }
}

impl FoamLaw {
    /// Checks the law: positive density and modulus, HU in (0, 1], curve starting at the
    /// origin with ascending strain below 1 and non-decreasing stress.
    pub fn validate(&self, name: &'static str) -> Result<(), SettingsError> {
        let bad = |value: f64, reason: &str| SettingsError {
            field: name,
            value,
            reason: reason.into(),
        };
        if self.density_kg_mm3.is_nan() || self.density_kg_mm3 <= 0.0 {
            return Err(bad(self.density_kg_mm3, "density_kg_mm3 must be > 0"));
        }
        if self.youngs_modulus_gpa.is_nan() || self.youngs_modulus_gpa <= 0.0 {
            return Err(bad(
                self.youngs_modulus_gpa,
                "youngs_modulus_gpa must be > 0",
            ));
        }
        if !(self.hysteresis_unloading > 0.0 && self.hysteresis_unloading <= 1.0) {
            return Err(bad(
                self.hysteresis_unloading,
                "hysteresis_unloading must be in (0, 1]",
            ));
        }
        if self.shape_factor.is_nan() || self.shape_factor <= 0.0 {
            return Err(bad(self.shape_factor, "shape_factor must be > 0"));
        }
        if self.loading_curve.len() < 2 || self.loading_curve[0] != [0.0, 0.0] {
            return Err(bad(
                f64::NAN,
                "loading_curve needs >= 2 points starting at [0, 0]",
            ));
        }
        for w in self.loading_curve.windows(2) {
            if !(w[1][0] > w[0][0] && w[1][0] < 1.0 && w[1][1] >= w[0][1]) {
                return Err(bad(
                    w[1][0],
                    "loading_curve strain must ascend below 1 with non-decreasing stress",
                ));
            }
        }
        Ok(())
    }

    /// Nominal stress at a nominal strain (linear interpolation, end slope extrapolated), GPa.
    pub fn stress_gpa(&self, strain: f64) -> f64 {
        let c = &self.loading_curve;
        if strain <= 0.0 {
            return 0.0;
        }
        for w in c.windows(2) {
            if strain <= w[1][0] {
                let t = (strain - w[0][0]) / (w[1][0] - w[0][0]);
                return w[0][1] + t * (w[1][1] - w[0][1]);
            }
        }
        let (a, b) = (c[c.len() - 2], c[c.len() - 1]);
        b[1] + (strain - b[0]) * (b[1] - a[1]) / (b[0] - a[0])
    }
}

/// One lap belt anchor pair: outboard (left, the shoulder belt side) and inboard (right,
/// buckle side), global frame, mm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AnchorPair {
    /// Outboard (left, Y < 0) lap anchor, mm.
    pub outboard_mm: [f64; 3],
    /// Inboard (right, Y > 0) lap anchor (buckle stalk root), mm.
    pub inboard_mm: [f64; 3],
}

/// Seatbelt retractor: constant force until a payout, then locked (paper, NHTSA surrogate).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Retractor {
    /// Retractor location (webbing exit), global, mm.
    pub location_mm: [f64; 3],
    /// Spool force during free payout, kN.
    pub force_kn: f64,
    /// Payout after which the retractor locks, mm.
    pub lock_payout_mm: f64,
}

impl Default for Retractor {
    fn default() -> Self {
        Retractor {
            // estimate: on the outboard side behind the seatback, below the shoulder anchor.
            location_mm: [300.0, -250.0, 300.0],
            // paper / Appendix C: 14 N = 0.014 kN.
            force_kn: 0.014,
            // paper / Appendix C: 50.8 mm (2 in) payout, then locked.
            lock_payout_mm: 50.8,
        }
    }
}

/// Everything that defines the bench model; `Default` = the documented values.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BenchSettings {
    /// Seat pan (cushion top) angle from horizontal, front edge up, deg.
    /// facts.md: updated FMVSS 213 bench "about 15 deg" (unverified).
    pub cushion_angle_deg: f64,
    /// Seatback angle from vertical, top aft, deg. facts.md: "about 20 deg" (unverified).
    pub back_angle_deg: f64,
    /// Cushion top length from the bight to the front edge, mm. estimate: the FMVSS 213
    /// drawings are not in the text; the IIHS rig's 51 cm (facts.md, verified) is used.
    pub cushion_length_mm: f64,
    /// Seatback surface length from the bight to the top, mm. estimate: IIHS rig 61 cm.
    pub back_length_mm: f64,
    /// Bench width (both foam blocks), mm. estimate: a full-width rear bench; the IIHS rig
    /// is 42 cm wide (facts.md) but boosters reach 448 mm (Table II), so 1000 mm.
    pub width_mm: f64,
    /// Cushion foam thickness normal to its surface, mm. estimate (drawings not in text).
    pub cushion_foam_thickness_mm: f64,
    /// Seatback foam thickness normal to its surface, mm. estimate (drawings not in text).
    pub back_foam_thickness_mm: f64,
    /// Target hexahedron edge of the bench foam mesh, mm. estimate: coarse enough to be cheap.
    pub element_size_mm: f64,
    /// Bench foam (NHTSA-Woodbridge, Appendix C; values estimates, Fig. A9 not in text).
    pub foam: FoamLaw,
    /// FMVSS 213 seat reference point, mm. estimate: the drawings are not available; placed at
    /// the bight (origin).
    pub seat_reference_point_mm: [f64; 3],
    /// FMVSS 213 point Z (knee excursion reference), mm. estimate: at the bight (origin).
    pub point_z_mm: [f64; 3],
    /// IIHS "forward" lap anchors. estimate: coordinates not found (facts.md).
    pub lap_anchors_forward: AnchorPair,
    /// IIHS "aft" lap anchors. estimate: coordinates not found (facts.md).
    pub lap_anchors_aft: AnchorPair,
    /// FMVSS 213 shoulder belt anchor (D-ring), mm. estimate: coordinates not found
    /// (facts.md); outboard left, above and behind the bench back.
    pub shoulder_anchor_mm: [f64; 3],
    /// Buckle (SR3) location with the forward lap anchors, mm: it stands on a rigid stalk
    /// from the inboard anchor, so with other anchors it moves with the inboard one.
    /// estimate: beside the hip, outside the widest Table II cushion (#6: 447.9 mm).
    pub buckle_mm: [f64; 3],
    /// Retractor model (paper values; location estimate).
    pub retractor: Retractor,
    /// First node/element id of the bench mesh (id layout, not physics).
    pub first_id: u32,
    /// First part id of the bench parts (id layout).
    pub first_part_id: u32,
}

impl Default for BenchSettings {
    fn default() -> Self {
        BenchSettings {
            cushion_angle_deg: 15.0,
            back_angle_deg: 20.0,
            cushion_length_mm: 510.0,
            back_length_mm: 610.0,
            width_mm: 1000.0,
            cushion_foam_thickness_mm: 100.0,
            back_foam_thickness_mm: 75.0,
            element_size_mm: 25.0,
            foam: FoamLaw::default(),
            seat_reference_point_mm: [0.0, 0.0, 0.0],
            point_z_mm: [0.0, 0.0, 0.0],
            // estimate: forward anchors below and 40 mm ahead of the bight: measured on the
            // 30 pilot designs (`examples/route_probe`), the median lap belt angle is 70 deg
            // (51-104), inside the usual 45-75 deg; at 100 mm ahead it was 83 deg.
            lap_anchors_forward: AnchorPair {
                outboard_mm: [-40.0, -250.0, -90.0],
                inboard_mm: [-40.0, 250.0, -90.0],
            },
            // estimate: aft anchors behind and below the bight.
            lap_anchors_aft: AnchorPair {
                outboard_mm: [50.0, -250.0, -60.0],
                inboard_mm: [50.0, 250.0, -60.0],
            },
            shoulder_anchor_mm: [300.0, -250.0, 650.0],
            buckle_mm: [-80.0, 250.0, 60.0],
            retractor: Retractor::default(),
            first_id: 9_000_001,
            first_part_id: 901,
        }
    }
}

impl BenchSettings {
    /// Refuses non-physical values, naming the setting.
    pub fn validate(&self) -> Result<(), SettingsError> {
        let checks: [(&'static str, f64, f64, f64); 7] = [
            ("cushion_angle_deg", self.cushion_angle_deg, -45.0, 45.0),
            ("back_angle_deg", self.back_angle_deg, -45.0, 60.0),
            ("cushion_length_mm", self.cushion_length_mm, 1.0, 5000.0),
            ("back_length_mm", self.back_length_mm, 1.0, 5000.0),
            ("width_mm", self.width_mm, 1.0, 5000.0),
            (
                "cushion_foam_thickness_mm",
                self.cushion_foam_thickness_mm,
                1.0,
                1000.0,
            ),
            (
                "back_foam_thickness_mm",
                self.back_foam_thickness_mm,
                1.0,
                1000.0,
            ),
        ];
        for (field, value, min, max) in checks {
            if !(value >= min && value <= max) {
                return Err(SettingsError {
                    field,
                    value,
                    reason: format!("must be in [{min}, {max}]"),
                });
            }
        }
        if self.element_size_mm.is_nan() || self.element_size_mm < 1.0 {
            return Err(SettingsError {
                field: "element_size_mm",
                value: self.element_size_mm,
                reason: "must be >= 1 mm".into(),
            });
        }
        if !(self.retractor.force_kn >= 0.0 && self.retractor.lock_payout_mm >= 0.0) {
            return Err(SettingsError {
                field: "retractor.force_kn",
                value: self.retractor.force_kn,
                reason: "force and lock payout must be >= 0".into(),
            });
        }
        self.foam.validate("foam")
    }
}
