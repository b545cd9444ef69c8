//! `bench` (shared): the updated FMVSS 213 bench of Appendix C, built once for the study.
use super::typed::{DomainStage, Produced, Settings};
use crate::booster::{Bench, BenchSettings, SettingsError, build_bench};
use crate::engine::stage::{Inputs, ParamError, StageCtx, StageError};
use std::path::{Path, PathBuf};

/// A domain settings error as the parameter error the graph file sees.
pub fn param_error(e: SettingsError) -> ParamError {
    ParamError::new(e.field, format!("{} is refused: {}", e.value, e.reason))
}

impl Settings for BenchSettings {
    fn validate(&self) -> Result<(), ParamError> {
        BenchSettings::validate(self).map_err(param_error)
    }
}

/// The shared FMVSS 213 bench; settings = `BenchSettings`.
pub struct BenchStage;

impl DomainStage for BenchStage {
    const NAME: &'static str = "bench";
    const VERSION: u32 = 3;
    const DESCRIBE: &'static str =
        "shared: updated FMVSS 213 bench (geometry, foam law, anchors, retractor)";
    const INPUTS: &'static [&'static str] = &[];
    const OUTPUTS: &'static [&'static str] = &["bench"];
    type Settings = BenchSettings;
    type In = ();
    type Out = Bench;

    fn run(
        &self,
        s: &BenchSettings,
        _: (),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Bench>, StageError> {
        Ok(build_bench(s)
            .map_err(|e| StageError::msg(e.to_string()))?
            .into())
    }

    fn export(
        &self,
        node: &str,
        _: &BenchSettings,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        use super::typed::Artifact;
        let bench = Bench::decode(&outputs[0].1).map_err(StageError::msg)?;
        super::files::write_bench(node, &bench, dir).map(Some)
    }
}

/// The seat part of the bench (foam blocks and law), what settling takes.
impl super::typed::Artifact for crate::booster::BenchSeat {
    const TYPE: &'static str = "bench-seat";
}

/// The bench's seat (foam blocks and law) as its own artifact: a belt-anchor change reruns
/// this cheap node and stops here (its output is unchanged), so settling stays fresh.
pub struct BenchSeatStage;

impl DomainStage for BenchSeatStage {
    const NAME: &'static str = "bench-seat";
    const VERSION: u32 = 4;
    const DESCRIBE: &'static str =
        "shared: the bench's foam blocks and law (what settling rests on)";
    const INPUTS: &'static [&'static str] = &["bench"];
    const OUTPUTS: &'static [&'static str] = &["seat"];
    type Settings = super::typed::NoSettings;
    type In = (Bench,);
    type Out = crate::booster::BenchSeat;

    fn run(
        &self,
        _: &super::typed::NoSettings,
        (bench,): (Bench,),
        _: &StageCtx<'_>,
    ) -> Result<Produced<crate::booster::BenchSeat>, StageError> {
        Ok(bench.seat().into())
    }
}
