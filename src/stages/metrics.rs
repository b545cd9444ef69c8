//! Pipeline step 7, `metrics` (one per crash run): excursions, submarining, HIC36, chest
//! 3 ms clip and deflection, belt peaks, torso rotation, booster travel and the FMVSS 213
//! pass/fail of one variant (`metrics` module doc for the definitions). Inputs: the crash
//! record and the bench (its seat reference point and point Z); a metric definition change
//! reruns the metrics only, never the crash.
use super::typed::{Accepted, Artifact, DomainStage, Produced, Settings};
use super::verdict::{Rejected, Verdict, warning_flag};
use crate::booster::Bench;
use crate::engine::stage::{Inputs, ParamError, StageCtx, StageError};
use crate::metrics::{Metrics, MetricsError, MetricsSettings, metrics};
use crate::scene::Crashed;
use std::path::{Path, PathBuf};

impl Settings for MetricsSettings {
    fn validate(&self) -> Result<(), ParamError> {
        MetricsSettings::validate(self).map_err(|(name, value, reason)| {
            ParamError::new(name, format!("{value} is refused: {reason}"))
        })
    }
}

/// The metrics of one variant.
impl Artifact for Metrics {
    const TYPE: &'static str = "metrics";
}

/// One variant's metrics.
pub struct MetricsStage;

impl DomainStage for MetricsStage {
    const NAME: &'static str = "metrics";
    const VERSION: u32 = 16;
    const DESCRIBE: &'static str = "step 7: excursions, submarining, HIC36, chest, belt peaks and FMVSS 213 pass/fail of a crash run";
    const INPUTS: &'static [&'static str] = &["crashed", "bench"];
    const OUTPUTS: &'static [&'static str] = &["metrics"];
    type Settings = MetricsSettings;
    type In = (Accepted<Crashed>, Bench);
    type Out = Verdict<Metrics>;

    fn run(
        &self,
        s: &MetricsSettings,
        (Accepted(crashed), bench): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        match metrics(
            &crashed,
            bench.seat_reference_point_mm[0],
            bench.point_z_mm[0],
            s,
        ) {
            Ok(m) => {
                let mut flags: Vec<String> = m
                    .flags
                    .iter()
                    .filter(|f| f.starts_with("metric-"))
                    .map(|f| warning_flag(&format!("metrics: {f}")))
                    .collect();
                if !m.fmvss213_pass {
                    flags.push(warning_flag(&format!(
                        "metrics: FMVSS 213 limits exceeded: {}",
                        m.exceeded.join(" ")
                    )));
                }
                Ok(Produced {
                    out: Verdict::Ok(m),
                    flags,
                    log: None,
                })
            }
            Err(e @ MetricsError::BadSetting { .. }) => Err(StageError::msg(e.to_string())),
            Err(e) => Ok(Verdict::Rejected(Rejected {
                stage: Self::NAME.into(),
                check: "metrics-bad-record".into(),
                detail: e.to_string(),
            })
            .into()),
        }
    }

    fn export(
        &self,
        node: &str,
        _: &MetricsSettings,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let v = Verdict::<Metrics>::decode(&outputs[0].1).map_err(StageError::msg)?;
        let text = serde_json::to_string_pretty(&v).map_err(|e| StageError::msg(e.to_string()))?;
        let name = format!("{}.json", crate::engine::stage::export_stem(node));
        Ok(Some(vec![crate::engine::stage::write_export(
            dir,
            &name,
            text.as_bytes(),
        )?]))
    }
}
