//! Every artifact type that travels between pipeline stages: its type name (what a graph
//! file's wiring is checked against) and, where a plain dump of every field would bury the
//! point, its `dag show` summary. Stage files import from here, not from each other.
use super::typed::Artifact;
use crate::booster::{Bench, Booster, BoosterSpec};
use crate::occupant::OccupantModel;
use crate::occupant::OccupantSettings;
use crate::occupant::position::{Placement, SeatGeometry};
use crate::occupant::seeds::Seed;
use crate::study::{Design, UnitPoint};
use serde::{Deserialize, Serialize};

pub use super::table::StudyTable;

/// One design's values (sampled, with per-design overrides).
impl Artifact for Design {
    const TYPE: &'static str = "design";
}

/// The Table II booster parameters of a design only (what the booster stage sees, so a
/// posture or anchor change leaves the booster fresh).
impl Artifact for BoosterSpec {
    const TYPE: &'static str = "booster-spec";
}

/// What the sample node found about the booster feasibility constraint (issue 9).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct FeasibilityReport {
    /// True if the annealer ran with the booster's geometric checks as a constraint.
    pub constrained: bool,
    /// Random LHS points of the unconstrained space that were probed.
    pub probe_points: u32,
    /// How many of them fail a booster check: the raw infeasible fraction's numerator.
    pub probe_infeasible: u32,
    /// Probe failures per check name, sorted by name.
    pub probe_by_check: Vec<(String, u32)>,
    /// Designs of the sample that still fail a check: (index, check and numbers); empty
    /// unless the annealer found no feasible arrangement within its budget.
    pub infeasible_designs: Vec<(u32, String)>,
}

impl FeasibilityReport {
    /// `probe_infeasible / probe_points` (0 when nothing was probed).
    pub fn raw_infeasible_fraction(&self) -> f64 {
        if self.probe_points == 0 {
            0.0
        } else {
            f64::from(self.probe_infeasible) / f64::from(self.probe_points)
        }
    }
}

/// The whole sample: unit points and realised designs, in design order, plus the
/// feasibility report.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignTable {
    pub points: Vec<UnitPoint>,
    pub designs: Vec<Design>,
    pub feasibility: FeasibilityReport,
}

impl Artifact for DesignTable {
    const TYPE: &'static str = "design-table";
}

/// The shared updated FMVSS 213 bench.
impl Artifact for Bench {
    const TYPE: &'static str = "bench";
}

/// A built booster (travels as a `Verdict<Booster>`: built or rejected by a fit check).
impl Artifact for Booster {
    const TYPE: &'static str = "booster";
    fn show(&self) -> serde_json::Value {
        // The summary (the mesh is not stored; `dag export` regenerates it).
        serde_json::json!({
            "spec": self.spec,
            "mass_kg": self.mass_kg,
            "volume_mm3": self.volume_mm3,
            "nodes": self.mesh_counts.nodes,
            "solids": self.mesh_counts.solids,
            "shells": self.mesh_counts.shells,
            "parts": self.parts,
            "guides": self.guides,
            "isofix": self.isofix,
            "profile": self.profile,
        })
    }
}

/// The shared occupant: the settings it was built from and the built model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OccupantArtifact {
    pub settings: OccupantSettings,
    pub model: OccupantModel,
}

impl Artifact for OccupantArtifact {
    const TYPE: &'static str = "occupant-model";
}

/// One pre-settling seed posture.
impl Artifact for Seed {
    const TYPE: &'static str = "seed";
}

/// A placement with the seat it was computed against (for exports and later stages).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Positioned {
    pub placement: Placement,
    pub seat: SeatGeometry,
}

impl Artifact for Positioned {
    const TYPE: &'static str = "placement";
    fn show(&self) -> serde_json::Value {
        let p = &self.placement;
        serde_json::json!({
            "seed": { "recline_index": p.recline_index, "extension_index": p.extension_index },
            "extra_rotation_deg": p.extra_rotation_deg,
            "transform": p.transform,
            "psis_gap_mm": p.psis_gap_mm,
            "steps_acted": p.steps_acted,
            "gaps": p.gaps,
            "landmarks": p.state.landmarks,
        })
    }
}

/// One row per design of the study.
impl Artifact for StudyTable {
    const TYPE: &'static str = "study-table";
}
