//! Pipeline step 3 as engine stages: `occupant` (shared: the 6-year-old model), `seed` (one
//! shared node per seed posture: 5 recline x 6 knee extension) and `position` (one per
//! design: Appendix D Table A2 against the booster and bench).
use super::adapt::{input, input_list, output, settings, settings_at_run, show_json};
use super::booster::{BENCH, BOOSTER};
use super::study::DESIGN;
use super::verdict::{Rejected, Verdict};
use crate::booster::{Bench, Booster};
use crate::engine::stage::{
    InputSpec, Inputs, OutputSpec, Outputs, ParamError, Stage, StageCtx, StageError,
};
use crate::engine::{ParamValue, Params};
use crate::occupant::position::{Placement, SeatGeometry};
use crate::occupant::seeds::{Seed, seed_of};
use crate::occupant::{OccupantModel, OccupantSettings, PositionSettings, position};
use crate::scene::seat_geometry;
use crate::study::Design;
use serde::{Deserialize, Serialize};

/// Artifact type of the occupant model.
pub const OCCUPANT: &str = "occupant-model";
/// Artifact type of one seed posture.
pub const SEED: &str = "seed";
/// Artifact type of a placement verdict.
pub const PLACEMENT: &str = "placement";

/// The shared occupant: the settings it was built from and the built model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OccupantArtifact {
    pub settings: OccupantSettings,
    pub model: OccupantModel,
}

/// The Hybrid III 6YO reduced-order model; params = `OccupantSettings` overrides.
pub struct OccupantStage;

impl Stage for OccupantStage {
    fn name(&self) -> &str {
        "occupant"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "shared: reduced-order Hybrid III 6-year-old (segments, joints, shapes, landmarks)"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("model", OCCUPANT)]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        let s: OccupantSettings = settings(params, &[])?;
        OccupantModel::build(&s)
            .map(|_| ())
            .map_err(|e| ParamError::new("", e.to_string()))
    }
    fn run(&self, _: &StageCtx<'_>, params: &Params, _: &Inputs) -> Result<Outputs, StageError> {
        let s: OccupantSettings = settings_at_run(params, &[])?;
        let model = OccupantModel::build(&s).map_err(|e| StageError::msg(e.to_string()))?;
        Ok(Outputs::new(vec![output(&OccupantArtifact {
            settings: s,
            model,
        })]))
    }
    fn show(&self, _: &str, payload: &[u8]) -> serde_json::Value {
        show_json::<OccupantArtifact>(payload)
    }
}

fn index_param(params: &Params, name: &str, count: usize) -> Result<usize, ParamError> {
    match params.get(name) {
        Some(ParamValue::Int(i)) if *i >= 0 && (*i as usize) < count => Ok(*i as usize),
        Some(v) => Err(ParamError::new(
            name,
            format!("must be an integer in 0..{count}, got {v}"),
        )),
        None => Err(ParamError::new(name, format!("required (0..{count})"))),
    }
}

/// One pre-settling seed posture (paper Fig. 11: 5 recline angles x 6 knee extensions).
pub struct SeedStage;

impl Stage for SeedStage {
    fn name(&self) -> &str {
        "seed"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "shared: one of the 30 occupant seed postures (params recline 0..5, extension 0..6)"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![InputSpec::one("occupant", OCCUPANT)]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("seed", SEED)]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        index_param(params, "recline", 5)?;
        index_param(params, "extension", 6)?;
        for k in params.0.keys() {
            if k != "recline" && k != "extension" {
                return Err(ParamError::new(
                    k,
                    "unknown parameter (seed takes recline, extension)",
                ));
            }
        }
        Ok(())
    }
    fn run(
        &self,
        _: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        let r = index_param(params, "recline", 5).map_err(|e| StageError::msg(e.to_string()))?;
        let e = index_param(params, "extension", 6).map_err(|e| StageError::msg(e.to_string()))?;
        let occ: OccupantArtifact = input(inputs, "occupant")?;
        let seed =
            seed_of(&occ.model, r, e, &occ.settings).map_err(|e| StageError::msg(e.to_string()))?;
        Ok(Outputs::new(vec![output(&seed)]))
    }
    fn show(&self, _: &str, payload: &[u8]) -> serde_json::Value {
        show_json::<Seed>(payload)
    }
}

/// One design's occupant placement (Appendix D); an impossible placement is a rejection.
pub struct PositionStage;

/// A placement with the seat it was computed against (for exports and later stages).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Positioned {
    pub placement: Placement,
    pub seat: SeatGeometry,
}

impl Stage for PositionStage {
    fn name(&self) -> &str {
        "position"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "step 3: pick a seed and place the occupant per Appendix D Table A2 without interference"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![
            InputSpec::one("design", DESIGN),
            InputSpec::one("booster", BOOSTER),
            InputSpec::one("bench", BENCH),
            InputSpec::one("occupant", OCCUPANT),
            InputSpec::many("seeds", SEED),
        ]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("placement", PLACEMENT)]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        settings::<PositionSettings>(params, &["seed_model"]).map(|_| ())?;
        match params.get("seed_model") {
            None | Some(ParamValue::Str(_)) => Ok(()),
            Some(v) => Err(ParamError::new(
                "seed_model",
                format!("must be a file path, got {v}"),
            )),
        }
    }
    fn run(
        &self,
        _: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        let cfg: PositionSettings = settings_at_run(params, &["seed_model"])?;
        let design: Design = input(inputs, "design")?;
        let booster: Verdict<Booster> = input(inputs, "booster")?;
        let verdict: Verdict<Positioned> = match booster.ok() {
            Err(r) => {
                let flag = r.passed_on_flag();
                return Ok(Outputs {
                    payloads: vec![output(&Verdict::<Positioned>::Rejected(r))],
                    log: None,
                    flags: vec![flag],
                });
            }
            Ok(booster) => {
                let bench: Bench = input(inputs, "bench")?;
                let occ: OccupantArtifact = input(inputs, "occupant")?;
                let seeds: Vec<Seed> = input_list(inputs, "seeds")?;
                let seat = seat_geometry(&booster, &bench, design.posture.psis_gap_mm());
                match position(&occ.model, &seeds, &seat, &cfg) {
                    Ok(placement) => Verdict::Ok(Positioned { placement, seat }),
                    Err(e) => Verdict::Rejected(Rejected {
                        stage: "position".into(),
                        check: position_check_name(&e),
                        detail: e.to_string(),
                    }),
                }
            }
        };
        let flags = verdict.flag().into_iter().collect();
        Ok(Outputs {
            payloads: vec![output(&verdict)],
            log: None,
            flags,
        })
    }
    fn show(&self, _: &str, payload: &[u8]) -> serde_json::Value {
        match crate::engine::codec::decode::<Verdict<Positioned>>(payload) {
            Ok(Verdict::Ok(p)) => serde_json::json!({
                "seed": { "recline_index": p.placement.recline_index, "extension_index": p.placement.extension_index },
                "extra_rotation_deg": p.placement.extra_rotation_deg,
                "transform": p.placement.transform,
                "psis_gap_mm": p.placement.psis_gap_mm,
                "steps_acted": p.placement.steps_acted,
                "gaps": p.placement.gaps,
                "landmarks": p.placement.state.landmarks,
            }),
            Ok(Verdict::Rejected(r)) => serde_json::json!({ "rejected": r }),
            Err(e) => serde_json::json!({ "error": e }),
        }
    }
    fn export(
        &self,
        node: &str,
        params: &Params,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, StageError> {
        let v: Verdict<Positioned> =
            crate::engine::codec::decode(&outputs[0].1).map_err(StageError::msg)?;
        let p = v.ok().map_err(|r| {
            StageError::msg(format!("{node} was rejected ({}: {})", r.check, r.detail))
        })?;
        let occ: OccupantArtifact = input(inputs, "occupant")?;
        let booster: Verdict<Booster> = input(inputs, "booster")?;
        let booster = booster.ok().map_err(|r| StageError::msg(r.detail))?;
        let bench: Bench = input(inputs, "bench")?;
        super::files::write_placement(
            node,
            &p,
            &occ.model,
            &booster,
            &bench,
            params.str("seed_model"),
            dir,
        )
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
