//! Pipeline step 2 as engine stages: `bench` (shared: the updated FMVSS 213 bench) and
//! `booster` (one per design: profile, mesh, materials, guides, fit checks).
use super::adapt::{input, output, settings, settings_at_run, show_json};
use super::study::BOOSTER_SPEC;
use super::verdict::{Rejected, Verdict};
use crate::booster::{
    Bench, BenchSettings, Booster, BoosterError, BoosterSettings, BoosterSpec, build, build_bench,
};
use crate::engine::Params;
use crate::engine::stage::{
    InputSpec, Inputs, OutputSpec, Outputs, ParamError, Stage, StageCtx, StageError,
};

/// Artifact type of the bench.
pub const BENCH: &str = "bench";
/// Artifact type of a booster verdict.
pub const BOOSTER: &str = "booster";

/// The shared FMVSS 213 bench (Appendix C); params = `BenchSettings` overrides.
pub struct BenchStage;

impl Stage for BenchStage {
    fn name(&self) -> &str {
        "bench"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "shared: updated FMVSS 213 bench (geometry, foam law, anchors, retractor)"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("bench", BENCH)]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        let s: BenchSettings = settings(params, &[])?;
        s.validate()
            .map_err(|e| ParamError::new(e.field, format!("{} is refused: {}", e.value, e.reason)))
    }
    fn run(&self, _: &StageCtx<'_>, params: &Params, _: &Inputs) -> Result<Outputs, StageError> {
        let s: BenchSettings = settings_at_run(params, &[])?;
        let b = build_bench(&s).map_err(|e| StageError::msg(e.to_string()))?;
        Ok(Outputs::new(vec![output(&b)]))
    }
    fn show(&self, _: &str, payload: &[u8]) -> serde_json::Value {
        show_json::<Bench>(payload)
    }
    fn export(
        &self,
        node: &str,
        _: &Params,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, StageError> {
        let bench: Bench = crate::engine::codec::decode(&outputs[0].1).map_err(StageError::msg)?;
        super::files::write_bench(node, &bench, dir)
    }
}

/// One design's booster; a failed fit check is a recorded rejection, not a failure.
pub struct BoosterStage;

impl Stage for BoosterStage {
    fn name(&self) -> &str {
        "booster"
    }
    fn version(&self) -> u32 {
        1
    }
    fn describe(&self) -> &str {
        "step 2: parametric booster (profile, hex mesh, covers, materials, joint, ISOFIX, guides, checks)"
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![
            InputSpec::one("spec", BOOSTER_SPEC),
            InputSpec::one("bench", BENCH),
        ]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("booster", BOOSTER)]
    }
    fn check(&self, params: &Params) -> Result<(), ParamError> {
        let s: BoosterSettings = settings(params, &[])?;
        s.validate()
            .map_err(|e| ParamError::new(e.field, format!("{} is refused: {}", e.value, e.reason)))
    }
    fn run(
        &self,
        _: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError> {
        let s: BoosterSettings = settings_at_run(params, &[])?;
        let spec: BoosterSpec = input(inputs, "spec")?;
        let bench: Bench = input(inputs, "bench")?;
        let verdict: Verdict<Booster> = match build(&spec, &bench, &s) {
            Ok(b) => Verdict::Ok(b),
            Err(BoosterError::Rejected(r)) => Verdict::Rejected(Rejected {
                stage: "booster".into(),
                check: format!("{:?}", r.check),
                detail: r.detail,
            }),
            // A spec or settings error is a bug upstream or a bad override: fail the node.
            Err(e) => return Err(StageError::msg(e.to_string())),
        };
        let mut flags: Vec<String> = verdict.flag().into_iter().collect();
        if let Verdict::Ok(b) = &verdict {
            let range = crate::study::table_ii::MASS_KG;
            if !range.contains(b.mass_kg) {
                // Not a rejection: the paper computes mass, it does not sample or check it.
                flags.push(format!(
                    "mass {:.2} kg outside the recorded range {}-{} kg (Table II #13)",
                    b.mass_kg, range.min, range.max
                ));
            }
        }
        Ok(Outputs {
            payloads: vec![output(&verdict)],
            log: None,
            flags,
        })
    }
    fn show(&self, _: &str, payload: &[u8]) -> serde_json::Value {
        // The mesh is large: show the summary, not every node.
        match crate::engine::codec::decode::<Verdict<Booster>>(payload) {
            Ok(Verdict::Ok(b)) => serde_json::json!({
                "spec": b.spec,
                "mass_kg": b.mass_kg,
                "volume_mm3": b.volume_mm3,
                "nodes": b.mesh.nodes.len(),
                "solids": b.mesh.solids.len(),
                "shells": b.mesh.shells.len(),
                "parts": b.mesh.parts,
                "guides": b.guides,
                "isofix": b.isofix,
                "profile": b.profile,
            }),
            Ok(Verdict::Rejected(r)) => serde_json::json!({ "rejected": r }),
            Err(e) => serde_json::json!({ "error": e }),
        }
    }
    fn export(
        &self,
        node: &str,
        _: &Params,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &std::path::Path,
    ) -> Result<Vec<std::path::PathBuf>, StageError> {
        let v: Verdict<Booster> =
            crate::engine::codec::decode(&outputs[0].1).map_err(StageError::msg)?;
        let bench: Bench = input(inputs, "bench")?;
        match v {
            Verdict::Ok(b) => super::files::write_booster(node, &b, &bench, dir),
            Verdict::Rejected(r) => Err(StageError::msg(format!(
                "{node} was rejected ({}: {}); nothing to export",
                r.check, r.detail
            ))),
        }
    }
}
