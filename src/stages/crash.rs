//! Pipeline step 6, `crash` (one per routed variant): the FMVSS 213 frontal crash of the
//! settled occupant, booster and routed belt on the embedded solver (paper, "Final
//! Simulation"). Inputs: the settled state (shared by both lap-anchor variants), the routed
//! belt, the booster, the bench, the occupant and the shared pulse node, so a pulse edit
//! reruns every crash and what follows, never routing or settling. A solver failure is the
//! variant's recorded rejection; the irregularities of a finished run (booster ejected, a
//! belt off the occupant) are warnings on a kept result.
use super::artifacts::OccupantArtifact;
use super::pulse::PulseArtifact;
use super::typed::{Accepted, Artifact, DomainStage, Produced, Settings, accepted_input};
use super::verdict::{Rejected, Verdict, warning_flag};
use crate::booster::{Bench, Booster};
use crate::engine::stage::{Inputs, ParamError, StageCtx, StageError};
use crate::scene::{CrashError, CrashSettings, Crashed, Routed, Settled, crash};
use crate::sim::{Curve, SimError};
use std::path::{Path, PathBuf};

impl Settings for CrashSettings {
    fn validate(&self) -> Result<(), ParamError> {
        CrashSettings::validate(self).map_err(|(name, value, reason)| {
            ParamError::new(name, format!("{value} is refused: {reason}"))
        })
    }
}

/// The recorded crash run of one variant.
impl Artifact for Crashed {
    const TYPE: &'static str = "crashed";
    fn show(&self) -> serde_json::Value {
        // The channels and frames are long: the figures.
        serde_json::json!({
            "lap_anchor": self.lap_anchor,
            "flags": self.flags.iter().map(|f| f.name()).collect::<Vec<_>>(),
            "samples": self.time_ms.len(),
            "channels": self.channels.iter().map(|c| format!("{} ({})", c.name, c.unit)).collect::<Vec<_>>(),
            "frames": self.frames.len(),
            "spans": self.spans,
            "tighten_takeup_mm": self.tighten_takeup_mm,
            "tighten_residual_mm": self.tighten_residual_mm,
            "retractor_payout_mm": self.retractor_payout_mm,
            "retractor_locked": self.retractor_locked,
            "added_belt_mass_kg": self.added_belt_mass_kg,
            "final_kinetic_j": self.final_kinetic_j,
            "external_work_j": self.external_work_j,
            "dt_ms": self.dt_ms,
            "steps": self.steps,
            "dt_limited_by": self.dt_limited_by,
        })
    }
}

/// Short check name of a solver failure.
fn failure_check(e: &SimError) -> &'static str {
    match e {
        SimError::NotFinite { .. } => "crash-not-finite",
        SimError::EnergyGrowth { .. } => "crash-energy-growth",
        SimError::RunawayPenetration { .. } => "crash-runaway-penetration",
        SimError::UnstableTimeStep { .. } => "crash-unstable-time-step",
        SimError::BadModel(_) => "crash-bad-model",
    }
}

/// The pulse as the solver's load curve (g against ms), zero past its end.
pub fn pulse_curve(p: &PulseArtifact, end_ms: f64) -> Result<Curve, StageError> {
    Curve::new(p.pulse.curve_points(end_ms))
        .map_err(|e| StageError::msg(format!("pulse {}: {e}", p.pulse.name)))
}

/// One variant's crash run.
pub struct CrashStage;

impl DomainStage for CrashStage {
    const NAME: &'static str = "crash";
    const VERSION: u32 = 18;
    const DESCRIBE: &'static str = "step 6: FMVSS 213 frontal crash of the settled occupant, booster and routed belt (embedded solver)";
    const INPUTS: &'static [&'static str] =
        &["settled", "routed", "booster", "bench", "occupant", "pulse"];
    const OUTPUTS: &'static [&'static str] = &["crashed"];
    type Settings = CrashSettings;
    type In = (
        Accepted<Settled>,
        Accepted<Routed>,
        Accepted<Booster>,
        Bench,
        OccupantArtifact,
        PulseArtifact,
    );
    type Out = Verdict<Crashed>;

    fn run(
        &self,
        s: &CrashSettings,
        (Accepted(settled), Accepted(routed), Accepted(booster), bench, occ, pulse): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let curve = pulse_curve(&pulse, s.duration_ms)?;
        match crash(&occ.model, &settled, &routed, &booster, &bench, &curve, s) {
            Ok(c) => {
                let flags = c
                    .flags
                    .iter()
                    .map(|f| warning_flag(&format!("crash: {}", f.name())))
                    .collect();
                Ok(Produced {
                    out: Verdict::Ok(c),
                    flags,
                    log: None,
                })
            }
            Err(CrashError::Solver(e)) => Ok(Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: failure_check(&e).into(),
                detail: e.to_string(),
            })
            .into()),
            Err(CrashError::BadBelt(e)) => Ok(Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: "crash-bad-belt".into(),
                detail: e,
            })
            .into()),
            Err(e @ CrashError::BadSetting { .. }) => Err(StageError::msg(e.to_string())),
        }
    }

    fn export(
        &self,
        node: &str,
        s: &CrashSettings,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Crashed>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let crashed = v.ok().map_err(|r| {
            StageError::msg(format!("{node} was rejected ({}: {})", r.check, r.detail))
        })?;
        let occ = OccupantArtifact::decode(inputs.one("occupant")?).map_err(StageError::msg)?;
        let booster: Booster = accepted_input(inputs, "booster")?;
        let bench = Bench::decode(inputs.one("bench")?).map_err(StageError::msg)?;
        let pulse = PulseArtifact::decode(inputs.one("pulse")?).map_err(StageError::msg)?;
        let routed: Routed = accepted_input(inputs, "routed")?;
        let a = super::files::CrashedArtifacts {
            crashed: &crashed,
            routed: &routed,
            model: &occ.model,
            booster: &booster,
            bench: &bench,
            pulse: &pulse,
        };
        super::files::write_crashed(node, &a, s, dir).map(Some)
    }
}
