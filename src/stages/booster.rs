//! Pipeline step 2, `booster` (one per design): profile, hex mesh, covers, materials,
//! joint, ISOFIX, belt guides and the fit checks against the bench.
//!
//! The stored artifact is the booster without its hexahedral mesh (a few KB instead of
//! 2-3 MB; later stages read its parts, mass moments and guide nodes). `dag export`
//! regenerates the mesh from what the node's key holds (the spec, the bench, the settings
//! of the run) and refuses to write files when the regenerated booster is not the stored
//! one byte for byte (the code changed since the run without a version bump).
use super::bench::param_error;
use super::typed::{Artifact, DomainStage, Produced, Settings};
use super::verdict::{Rejected, Verdict, warning_flag};
use crate::booster::{
    Bench, Booster, BoosterError, BoosterSettings, BoosterSpec, build, build_meshed,
};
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
    /// 3: the artifact no longer holds the mesh (parts, counts, moments, guide nodes).
    const VERSION: u32 = 3;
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
        s: &BoosterSettings,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Booster>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let bench = Bench::decode(inputs.one("bench")?).map_err(StageError::msg)?;
        match v {
            Verdict::Ok(b) => {
                let meshed = regenerate(node, &b, &bench, s, &outputs[0].1)?;
                super::files::write_booster(node, &meshed, &bench, dir).map(Some)
            }
            Verdict::Rejected(r) => Err(StageError::msg(format!(
                "{node} was rejected ({}: {}); nothing to export",
                r.check, r.detail
            ))),
        }
    }
}

/// The mesh of a stored booster, regenerated from its spec, the bench and the run's
/// settings; an error unless the regenerated booster encodes to the stored bytes.
pub fn regenerate(
    node: &str,
    stored: &Booster,
    bench: &Bench,
    s: &BoosterSettings,
    stored_bytes: &[u8],
) -> Result<crate::booster::Meshed, StageError> {
    let meshed = build_meshed(&stored.spec, bench, s)
        .map_err(|e| StageError::msg(format!("{node}: regenerating the mesh: {e}")))?;
    if Verdict::Ok(meshed.booster.clone()).encode() != stored_bytes {
        return Err(StageError::msg(format!(
            "{node}: the booster regenerated from its spec differs from the stored one (the \
             booster code changed since the run without a stage version bump); rerun with \
             --force '{node}'"
        )));
    }
    Ok(meshed)
}
