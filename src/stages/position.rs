//! Pipeline step 3, `position` (one per design): pick a seed and place the occupant per
//! Appendix D Table A2 against the booster and bench, without interference.
use super::artifacts::{OccupantArtifact, Positioned};
use super::typed::{Accepted, Artifact, DomainStage, Produced, Settings, accepted_input};
use super::verdict::{Rejected, Verdict};
use crate::booster::{Bench, Booster};
use crate::engine::stage::{Inputs, StageCtx, StageError};
use crate::occupant::seeds::Seed;
use crate::occupant::{PositionSettings, position};
use crate::scene::seat_geometry;
use crate::study::Design;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The `position` stage's settings: the Appendix D settings, plus the user-supplied seed
/// model file that `dag export` places with `*INCLUDE_TRANSFORM`.
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
pub struct PositionParams {
    #[serde(flatten)]
    pub settings: PositionSettings,
    /// Path of a user-supplied (PIPER) seed model for the exported transform deck.
    #[serde(default)]
    pub seed_model: Option<String>,
}

impl Settings for PositionParams {}

/// One design's occupant placement (Appendix D); an impossible placement is a rejection.
pub struct PositionStage;

impl DomainStage for PositionStage {
    const NAME: &'static str = "position";
    const VERSION: u32 = 3;
    const DESCRIBE: &'static str =
        "step 3: pick a seed and place the occupant per Appendix D Table A2 without interference";
    const INPUTS: &'static [&'static str] = &["design", "booster", "bench", "occupant", "seeds"];
    const OUTPUTS: &'static [&'static str] = &["placement"];
    type Settings = PositionParams;
    type In = (
        Design,
        Accepted<Booster>,
        Bench,
        OccupantArtifact,
        Vec<Seed>,
    );
    type Out = Verdict<Positioned>;

    fn run(
        &self,
        s: &PositionParams,
        (design, Accepted(booster), bench, occ, seeds): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let seat = seat_geometry(&booster, &bench, design.posture.psis_gap_mm());
        Ok(match position(&occ.model, &seeds, &seat, &s.settings) {
            Ok(placement) => Verdict::Ok(Positioned { placement, seat }),
            Err(e) => Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: position_check_name(&e),
                detail: e.to_string(),
            }),
        }
        .into())
    }

    fn export(
        &self,
        node: &str,
        s: &PositionParams,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Positioned>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let p = v.ok().map_err(|r| {
            StageError::msg(format!("{node} was rejected ({}: {})", r.check, r.detail))
        })?;
        let occ = OccupantArtifact::decode(inputs.one("occupant")?).map_err(StageError::msg)?;
        let booster: Booster = accepted_input(inputs, "booster")?;
        let bench = Bench::decode(inputs.one("bench")?).map_err(StageError::msg)?;
        super::files::write_placement(
            node,
            &p,
            &occ.model,
            &booster,
            &bench,
            s.seed_model.as_deref(),
            dir,
        )
        .map(Some)
    }
}

/// A short name for the Table A2 check a positioning error comes from.
fn position_check_name(e: &crate::occupant::PositionError) -> String {
    use crate::occupant::PositionError as P;
    match e {
        P::BadSeat { .. } => "seat-geometry",
        P::BadSeeds { .. } => "seed-catalog",
        P::PsisGap { .. } => "step-1-psis-gap",
        P::SeatbackInterference { .. } => "step-2b-seatback",
        P::NoTranslation { .. } => "steps-3-5-translation",
        P::FinalInterference { .. } => "final-interference",
        #[allow(unreachable_patterns)]
        _ => "positioning",
    }
    .to_string()
}
