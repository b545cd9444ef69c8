//! Pipeline step 4, `settle` (one per design x posture): the positioned occupant and the
//! booster under gravity on the bench, on the embedded solver (paper, "Settling
//! Simulation"; Table A3). Its inputs carry no belt (no lap anchor, no bench anchors: the
//! bench comes in as its seat part), so the two anchor variants of a design share one
//! settling result and a belt change leaves it fresh. A solver failure (energy growth, runaway penetration,
//! NaN, unstable step) is the design's recorded rejection; the irregularities of a run that
//! finished (not settled, booster slid out, pelvis not seated) are warnings on a kept result.
use super::artifacts::{OccupantArtifact, Positioned};
use super::typed::{Accepted, Artifact, DomainStage, Produced, Settings, accepted_input};
use super::verdict::{Rejected, Verdict, warning_flag};
use crate::booster::{BenchSeat, Booster};
use crate::engine::stage::{Inputs, ParamError, StageCtx, StageError};
use crate::scene::{SettleError, SettleSettings, Settled, settle};
use crate::sim::SimError;
use std::path::{Path, PathBuf};

impl Settings for SettleSettings {
    fn validate(&self) -> Result<(), ParamError> {
        SettleSettings::validate(self).map_err(|(name, value, reason)| {
            ParamError::new(name, format!("{value} is refused: {reason}"))
        })
    }
}

/// The settled state of one design.
impl Artifact for Settled {
    const TYPE: &'static str = "settled";
    fn show(&self) -> serde_json::Value {
        // The poses and the history are long: the figures and the contacts.
        serde_json::json!({
            "flags": self.flags,
            "settle_time_ms": self.settle_time_ms,
            "residual_ke_mj": self.residual_ke_mj,
            "pelvis_sink_mm": self.pelvis_sink_mm,
            "h_point_z_mm": self.h_point_z_mm,
            "booster_sink_mm": self.booster_sink_mm,
            "vertical_force_ratio": self.vertical_force_ratio,
            "constraint_force_ratio": self.constraint_force_ratio,
            "psis_gap_change_mm": self.psis_gap_change_mm,
            "seating": self.seating,
            "booster_transform": self.booster_transform,
            "dt_ms": self.dt_ms,
            "steps": self.steps,
            "dt_limited_by": self.dt_limited_by,
            "contacts": self.contacts,
        })
    }
}

/// Short check name of a solver failure.
fn failure_check(e: &SimError) -> &'static str {
    match e {
        SimError::NotFinite { .. } => "settle-not-finite",
        SimError::EnergyGrowth { .. } => "settle-energy-growth",
        SimError::RunawayPenetration { .. } => "settle-runaway-penetration",
        SimError::UnstableTimeStep { .. } => "settle-unstable-time-step",
        SimError::BadModel(_) => "settle-bad-model",
    }
}

/// One design's settling run.
pub struct SettleStage;

impl DomainStage for SettleStage {
    const NAME: &'static str = "settle";
    const VERSION: u32 = 5;
    const DESCRIBE: &'static str = "step 4: settle occupant and booster under gravity on the bench (embedded solver, Table A3)";
    const INPUTS: &'static [&'static str] = &["placement", "booster", "seat", "occupant"];
    const OUTPUTS: &'static [&'static str] = &["settled"];
    type Settings = SettleSettings;
    type In = (
        Accepted<Positioned>,
        Accepted<Booster>,
        BenchSeat,
        OccupantArtifact,
    );
    type Out = Verdict<Settled>;

    fn run(
        &self,
        s: &SettleSettings,
        (Accepted(p), Accepted(booster), bench, occ): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        match settle(&occ.model, &p.placement, &p.seat, &booster, &bench, s) {
            Ok(settled) => {
                let flags = settled
                    .flags
                    .iter()
                    .map(|f| warning_flag(&format!("settle: {}", f.name())))
                    .collect();
                Ok(Produced {
                    out: Verdict::Ok(settled),
                    flags,
                    log: None,
                })
            }
            Err(SettleError::Solver(e)) => Ok(Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: failure_check(&e).into(),
                detail: e.to_string(),
            })
            .into()),
            Err(e @ SettleError::BadSetting { .. }) => Err(StageError::msg(e.to_string())),
        }
    }

    fn export(
        &self,
        node: &str,
        s: &SettleSettings,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Settled>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let settled = v.ok().map_err(|r| {
            StageError::msg(format!("{node} was rejected ({}: {})", r.check, r.detail))
        })?;
        let occ = OccupantArtifact::decode(inputs.one("occupant")?).map_err(StageError::msg)?;
        let booster: Booster = accepted_input(inputs, "booster")?;
        let bench = BenchSeat::decode(inputs.one("seat")?).map_err(StageError::msg)?;
        let p: Positioned = accepted_input(inputs, "placement")?;
        super::files::write_settled(node, &settled, &occ.model, &booster, &bench, &p, s, dir)
            .map(Some)
    }
}
