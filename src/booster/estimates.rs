//! `BoosterSettings`: the one place for every booster number the paper gives (with source)
//! and every number that had to be estimated (marked "estimate" with the reason). The graph
//! file may override any field (`[booster]` table, unknown keys refused).

use serde::{Deserialize, Serialize};

use super::bench_settings::FoamLaw;
use super::error::SettingsError;

/// Settings of booster generation; `Default` = paper values plus documented estimates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BoosterSettings {
    /// Gap between booster and bench, normal to each bench surface, mm. Paper: 2 mm.
    pub placement_gap_mm: f64,
    /// Target hexahedron edge, mm. Paper: 10 mm.
    pub target_edge_mm: f64,
    /// Minimum hexahedron edge, mm. Paper: 4 mm.
    pub min_edge_mm: f64,
    /// Minimum elements through cushion and seatback depth. Paper: 3.
    pub min_elements_through: u32,
    /// Booster bulk density, kg/mm^3. Paper: 2.34e-7 (test-sample bulk volume and mass).
    pub density_kg_mm3: f64,
    /// Seatback height, vertical from the booster bight to the seatback top, mm. estimate:
    /// not a Table II parameter; above the shoulder guide (below) and the Hybrid III 6YO
    /// seated shoulder (~0.6 x 635 mm sitting height), low enough to keep most masses inside
    /// Table II's 11.32 kg.
    pub seatback_height_mm: f64,
    /// High stiffness booster Young's modulus, GPa. Paper: elastic 2 MPa = 0.002 GPa.
    pub high_stiffness_youngs_modulus_gpa: f64,
    /// Poisson's ratio of the high stiffness material. estimate: not in the text; 0.3.
    pub high_stiffness_poisson: f64,
    /// Low stiffness booster foam. Paper: low density foam, E 44.16 MPa, density 2.34e-7;
    /// curve, HU, shape and damping are estimates (see `low_stiffness_foam_default`).
    pub low_stiffness_foam: FoamLaw,
    /// Shell cover thickness, mm. estimate: not in the text; 1 mm plastic skin.
    pub cover_thickness_mm: f64,
    /// Young's modulus of the deformable shell covers, GPa. estimate: same as the
    /// high-stiffness body (0.002 GPa) so covers add contact surface, not stiffness.
    pub cover_youngs_modulus_gpa: f64,
    /// Height of the shoulder guide along the seatback frame x from the bight, mm. estimate:
    /// not a Table II parameter (only fore/aft and lateral are); at the 6YO seated shoulder
    /// (~0.6 x 635 mm sitting height = 381 mm).
    pub shoulder_guide_height_mm: f64,
    /// Guide spacing (as Table II #20) used for a backless flexible shoulder guide when the
    /// spec stores 0, mm. estimate: "placed directly over the shoulder" (Appendix B): 65 mm
    /// from the centreline, the 6YO's mid-shoulder.
    pub backless_shoulder_guide_y_mm: f64,
    /// Seatback width beyond the shoulder guides on each side, mm: a full booster's seatback
    /// is the guide spacing (paper Methods: "the width of the seatback was determined by the
    /// distance between the shoulder belt guides") plus a side wing that carries each guide.
    /// estimate: 80 mm wings give 261-424 mm seatbacks over Table II #20's range, against
    /// Table II #6's 293-448 mm cushions.
    pub seatback_wing_mm: f64,
    /// Offset of SR2 (lower shoulder slipring, narrow guides) above SR4 along seatpan z, mm.
    /// estimate: both belts pass the same narrow guide; 10 mm keeps the rings distinct.
    pub sr2_offset_mm: f64,
    /// Wide lap guide profile: primary axis length, mm. estimate: Fig. A13 not in the text.
    pub wide_guide_length_mm: f64,
    /// Wide lap guide profile: opening across the primary axis, mm. estimate (Fig. A13).
    pub wide_guide_opening_mm: f64,
    /// Wide lap guide lateral extent of the contact ribbon, mm. estimate (Fig. A13).
    pub wide_guide_extent_mm: f64,
    /// Flexible lap guide fabric length, mm. Paper Table A7: 20 mm.
    pub flexible_lap_fabric_mm: f64,
    /// Flexible shoulder guide leash length, mm. estimate: Table A7 gives no length.
    pub flexible_shoulder_leash_mm: f64,
    /// Nodes of a low-stiffness aft-bottom attachment set. Paper Table A7: 12.
    pub aft_bottom_attach_nodes: u32,
    /// Nodes of a low-stiffness side / seatback attachment set. Paper Table A7: 10.
    pub closest_attach_nodes: u32,
    /// ISOFIX fixture axis behind the bench bight, global `[x_mm, z_mm]`. estimate: the
    /// paper says only "posterior to the bench"; just behind the bight foam.
    pub isofix_axis_xz_mm: [f64; 2],
    /// ISOFIX anchor lateral spacing, mm. estimate: ISO 13216 280 mm bar spacing (from memory,
    /// unverified).
    pub isofix_spacing_mm: f64,
    /// Nodes of a low-stiffness ISOFIX node group at each end of the fixture. estimate: the
    /// paper says "a group of nodes"; 12 like Table A7's sets.
    pub isofix_group_nodes: u32,
    /// First node/element id of the booster (id layout, not physics).
    pub first_id: u32,
    /// First part/material/section id of the booster (id layout).
    pub first_part_id: u32,
    /// Most solid elements a booster mesh may have (not physics: a guard). Checked before
    /// anything is allocated: against an upper bound for the largest Table II booster when
    /// the graph is loaded ([`BoosterSettings::mesh_elements_bound`]), and against the
    /// design's exact count before meshing. estimate: 2,000,000 (the default 10 mm edge
    /// bounds the largest booster at ~81,000; 4 mm edges at ~1.2 million).
    pub max_mesh_elements: u64,
}

/// Largest booster envelope the bound assumes, mm: cushion length, breadth and depth, and
/// seatback depth (Table II maxima: 405.7, 447.9, 142.8 and 197.0 mm, rounded up).
const ENVELOPE_CUSHION_MM: [f64; 3] = [410.0, 450.0, 145.0];
const ENVELOPE_SEATBACK_DEPTH_MM: f64 = 200.0;
/// Widest shoulder-guide spacing of the sampled space (Table II #20: 264.0 mm, rounded up).
const ENVELOPE_GUIDE_SPACING_MM: f64 = 265.0;
/// Cushion patches the profile is meshed in, at most (each may round up by one cell).
const CUSHION_PATCHES: f64 = 4.0;

impl Default for BoosterSettings {
    fn default() -> Self {
        BoosterSettings {
            placement_gap_mm: 2.0,
            target_edge_mm: 10.0,
            min_edge_mm: 4.0,
            min_elements_through: 3,
            density_kg_mm3: 2.34e-7,
            seatback_height_mm: 450.0,
            high_stiffness_youngs_modulus_gpa: 0.002,
            high_stiffness_poisson: 0.3,
            low_stiffness_foam: low_stiffness_foam_default(),
            cover_thickness_mm: 1.0,
            cover_youngs_modulus_gpa: 0.002,
            shoulder_guide_height_mm: 380.0,
            backless_shoulder_guide_y_mm: 130.0,
            seatback_wing_mm: 80.0,
            sr2_offset_mm: 10.0,
            wide_guide_length_mm: 80.0,
            wide_guide_opening_mm: 30.0,
            wide_guide_extent_mm: 40.0,
            flexible_lap_fabric_mm: 20.0,
            flexible_shoulder_leash_mm: 150.0,
            aft_bottom_attach_nodes: 12,
            closest_attach_nodes: 10,
            isofix_axis_xz_mm: [40.0, -20.0],
            isofix_spacing_mm: 280.0,
            isofix_group_nodes: 12,
            first_id: 8_000_001,
            first_part_id: 801,
            max_mesh_elements: 2_000_000,
        }
    }
}

/// Atmospheric pressure, GPa (101.325 kPa, standard atmosphere).
const P_ATM_GPA: f64 = 101.325e-6;
/// Adult male maximum expiratory pressure, GPa. estimate: ~140 cmH2O = 13.7 kPa (the paper
/// uses it as the airbag cube's internal pressure [21] but gives no number).
const P_MEP_GPA: f64 = 13.7e-6;

/// The low stiffness foam: paper E 44.16 MPa and density 2.34e-7 kg/mm^3; loading curve
/// estimate: isothermal (Boyle) pressure rise of the paper's tuning cube, an airbag at the
/// adult maximum expiratory pressure compressed to strain e: stress = (p_atm + p_mep) e/(1-e),
/// tabulated to 55% (the paper's tuning range) and on to 85%; HU, shape, damping estimates
/// (an inflatable returns its energy: little hysteresis).
pub fn low_stiffness_foam_default() -> FoamLaw {
    let strains = [0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.55, 0.65, 0.75, 0.85];
    let mut curve = vec![[0.0, 0.0]];
    for e in strains {
        curve.push([e, (P_ATM_GPA + P_MEP_GPA) * e / (1.0 - e)]);
    }
    FoamLaw {
        density_kg_mm3: 2.34e-7,
        youngs_modulus_gpa: 0.04416,
        loading_curve: curve,
        hysteresis_unloading: 0.8,
        shape_factor: 5.0,
        decay_per_ms: 0.01,
        viscous_damping: 0.1,
    }
}

impl BoosterSettings {
    /// Upper bound of the solid element count of the largest booster Table II allows
    /// (cushion plus a seatback of `seatback_height_mm`), with the cell counts the mesher
    /// uses (`hex::cells_for` along, layers through), in floating point (no overflow).
    pub fn mesh_elements_bound(&self) -> f64 {
        let (h, hmin) = (self.target_edge_mm, self.min_edge_mm);
        let along = |len: f64| {
            (len / h)
                .round()
                .max(1.0)
                .min((len / hmin).floor().max(1.0))
        };
        let through = |t: f64| {
            (t / h)
                .round()
                .min((t / hmin).floor())
                .max(f64::from(self.min_elements_through))
        };
        let [cl, cb, cd] = ENVELOPE_CUSHION_MM;
        // The meshed cushion path runs along the top and down the front face (length plus
        // depth), in up to `CUSHION_PATCHES` patches, each rounded to whole cells.
        (along(cl + cd) + CUSHION_PATCHES) * along(cb) * through(cd)
            + along(self.seatback_height_mm)
                * along(ENVELOPE_GUIDE_SPACING_MM + 2.0 * self.seatback_wing_mm)
                * through(ENVELOPE_SEATBACK_DEPTH_MM)
    }

    /// Refuses unusable values, naming the setting.
    pub fn validate(&self) -> Result<(), SettingsError> {
        if !(self.placement_gap_mm >= 0.0 && self.placement_gap_mm.is_finite()) {
            return Err(SettingsError {
                field: "placement_gap_mm",
                value: self.placement_gap_mm,
                reason: "must be a finite number >= 0".into(),
            });
        }
        let pos: [(&'static str, f64); 13] = [
            ("target_edge_mm", self.target_edge_mm),
            ("min_edge_mm", self.min_edge_mm),
            ("density_kg_mm3", self.density_kg_mm3),
            ("seatback_height_mm", self.seatback_height_mm),
            (
                "high_stiffness_youngs_modulus_gpa",
                self.high_stiffness_youngs_modulus_gpa,
            ),
            ("cover_thickness_mm", self.cover_thickness_mm),
            ("cover_youngs_modulus_gpa", self.cover_youngs_modulus_gpa),
            ("wide_guide_length_mm", self.wide_guide_length_mm),
            ("wide_guide_opening_mm", self.wide_guide_opening_mm),
            ("wide_guide_extent_mm", self.wide_guide_extent_mm),
            ("isofix_spacing_mm", self.isofix_spacing_mm),
            ("flexible_lap_fabric_mm", self.flexible_lap_fabric_mm),
            (
                "flexible_shoulder_leash_mm",
                self.flexible_shoulder_leash_mm,
            ),
        ];
        for (field, value) in pos {
            if !(value > 0.0 && value.is_finite()) {
                return Err(SettingsError {
                    field,
                    value,
                    reason: "must be a finite number > 0".into(),
                });
            }
        }
        if !(self.seatback_wing_mm >= 0.0 && self.seatback_wing_mm.is_finite()) {
            return Err(SettingsError {
                field: "seatback_wing_mm",
                value: self.seatback_wing_mm,
                reason: "must be a finite number >= 0".into(),
            });
        }
        if self.min_edge_mm > self.target_edge_mm {
            return Err(SettingsError {
                field: "min_edge_mm",
                value: self.min_edge_mm,
                reason: format!("must not exceed target_edge_mm = {}", self.target_edge_mm),
            });
        }
        if self.min_elements_through == 0 {
            return Err(SettingsError {
                field: "min_elements_through",
                value: 0.0,
                reason: "must be >= 1".into(),
            });
        }
        if !(self.high_stiffness_poisson > -1.0 && self.high_stiffness_poisson < 0.5) {
            return Err(SettingsError {
                field: "high_stiffness_poisson",
                value: self.high_stiffness_poisson,
                reason: "must be in (-1, 0.5)".into(),
            });
        }
        let bound = self.mesh_elements_bound();
        if bound.is_nan() || bound > self.max_mesh_elements as f64 {
            return Err(SettingsError {
                field: "target_edge_mm",
                value: self.target_edge_mm,
                reason: format!(
                    "the largest booster would mesh into about {bound:.3e} elements, more than \
                     max_mesh_elements = {} (raise target_edge_mm and min_edge_mm, or the cap)",
                    self.max_mesh_elements
                ),
            });
        }
        self.low_stiffness_foam.validate("low_stiffness_foam")
    }
}
