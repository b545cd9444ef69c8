//! Pipeline step 2, `booster` (one per design): profile, hex mesh, covers, materials,
//! joint, ISOFIX, belt guides and the fit checks against the bench.
use super::bench::param_error;
use super::typed::{Artifact, DomainStage, Produced, Settings};
use super::verdict::{Rejected, Verdict, warning_flag};
use crate::booster::{Bench, Booster, BoosterError, BoosterSettings, BoosterSpec, build};
use crate::engine::stage::{Inputs, ParamError, StageCtx, StageError};
use std::path::{Path, PathBuf};

impl Settings for BoosterSettings {
    fn validate(&self) -> Result<(), ParamError> {
        BoosterSettings::validate(self).map_err(param_error)
    }
}

/// The warning for a computed mass outside the Table II #13 recorded range. Not a
/// rejection: the paper computes mass, it does not sample or check it.
pub fn mass_warning(mass_kg: f64) -> Option<String> {
    let range = crate::study::table_ii::MASS_KG;
    (!range.contains(mass_kg)).then(|| {
        warning_flag(&format!(
            "mass {mass_kg:.2} kg outside the recorded range {}-{} kg (Table II #13)",
            range.min, range.max
        ))
    })
}

/// One design's booster; a failed fit check is a recorded rejection, not a failure.
pub struct BoosterStage;

impl DomainStage for BoosterStage {
    const NAME: &'static str = "booster";
    const VERSION: u32 = 2;
    const DESCRIBE: &'static str = "step 2: parametric booster (profile, hex mesh, covers, materials, joint, ISOFIX, guides, checks)";
    const INPUTS: &'static [&'static str] = &["spec", "bench"];
    const OUTPUTS: &'static [&'static str] = &["booster"];
    type Settings = BoosterSettings;
    type In = (BoosterSpec, Bench);
    type Out = Verdict<Booster>;

    fn run(
        &self,
        s: &BoosterSettings,
        (spec, bench): (BoosterSpec, Bench),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let verdict = match build(&spec, &bench, s) {
            Ok(b) => Verdict::Ok(b),
            Err(BoosterError::Rejected(r)) => Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: format!("{:?}", r.check),
                detail: r.detail,
            }),
            // A spec or settings error is a bug upstream or a bad override: fail the node.
            Err(e) => return Err(StageError::msg(e.to_string())),
        };
        let flags = match &verdict {
            Verdict::Ok(b) => mass_warning(b.mass_kg).into_iter().collect(),
            Verdict::Rejected(_) => Vec::new(),
        };
        Ok(Produced {
            out: verdict,
            flags,
            log: None,
        })
    }

    fn export(
        &self,
        node: &str,
        _: &BoosterSettings,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Booster>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let bench = Bench::decode(inputs.one("bench")?).map_err(StageError::msg)?;
        match v {
            Verdict::Ok(b) => super::files::write_booster(node, &b, &bench, dir).map(Some),
            Verdict::Rejected(r) => Err(StageError::msg(format!(
                "{node} was rejected ({}: {}); nothing to export",
                r.check, r.detail
            ))),
        }
    }
}
