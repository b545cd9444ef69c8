//! Pipeline step 1, `sample`: the maximin design of the whole study.
//!
//! It declares one output per design (`d0000`, `d0001`, …). A design node binds to its own
//! output (`sample:d0007`), so its key depends on that design's bytes alone: growing the
//! study reruns `sample`, every old design's output is bit-identical (the sampler keeps
//! existing points), and nothing downstream of an old design runs again.
use super::artifacts::DesignTable;
use super::typed::{DomainStage, Produced, Settings};
use crate::engine::stage::{OutputSpec, ParamError, StageCtx, StageError};
use crate::study::{Design, ParamSpace, RuleSettings, SamplerSettings, UnitPoint, sample_designs};
use serde::{Deserialize, Serialize};

/// Largest design count one `sample` node takes.
const MAX_DESIGNS: u64 = 100_000;

/// The design count: one batch, or a list of batches that grow the study (each batch is
/// added to the previous ones, which are kept bit-identical).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Batches {
    One(u64),
    Grow(Vec<u64>),
}

impl Default for Batches {
    fn default() -> Self {
        Batches::One(0)
    }
}

/// The `sample` stage's settings (graph file).
#[derive(Debug, Clone, Default, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SampleSettings {
    /// Number of designs (required), or a list of batch sizes to grow the study.
    pub n: Batches,
    /// Sample the total afresh instead of growing batch by batch.
    pub resample: bool,
    /// Sampler settings (seed, p, cooling, …).
    pub sampler: SamplerSettings,
    /// Parameter space (defaults: Table II); narrow ranges here.
    pub space: ParamSpace,
    /// Appendix B rule settings (fits and windows; estimates documented in `study::estimates`).
    pub rules: RuleSettings,
}

impl SampleSettings {
    /// The batches to sample, in order.
    pub fn batches(&self) -> Vec<usize> {
        let b: Vec<usize> = match &self.n {
            Batches::One(n) => vec![*n as usize],
            Batches::Grow(l) => l.iter().map(|n| *n as usize).collect(),
        };
        if self.resample {
            vec![b.iter().sum()]
        } else {
            b
        }
    }
}

impl Settings for SampleSettings {
    fn validate(&self) -> Result<(), ParamError> {
        let list = match &self.n {
            Batches::One(0) => {
                return Err(ParamError::new("n", "the number of designs is required"));
            }
            Batches::One(n) => vec![*n],
            Batches::Grow(l) if l.is_empty() => {
                return Err(ParamError::new("n", "an empty list of batches"));
            }
            Batches::Grow(l) => l.clone(),
        };
        let total: u64 = list.iter().fold(0u64, |a, b| a.saturating_add(*b));
        if list.contains(&0) || total > MAX_DESIGNS {
            return Err(ParamError::new(
                "n",
                format!("must be a design count in 1..={MAX_DESIGNS} (in all), got {list:?}"),
            ));
        }
        self.space
            .validate()
            .map_err(|e| ParamError::new("space", e.to_string()))?;
        self.rules
            .validate()
            .map_err(|e| ParamError::new("rules", e.to_string()))?;
        self.sampler
            .validate()
            .map_err(|e| ParamError::new("sampler", e.to_string()))
    }
}

/// Maximin space-filling sample of the study (Morris-Mitchell phi_p, simulated annealing).
pub struct Sample;

impl DomainStage for Sample {
    const NAME: &'static str = "sample";
    // 2: Appendix B fits A6/A7 re-derived, lap windows as 2-D regions (issue 9).
    const VERSION: u32 = 2;
    const DESCRIBE: &'static str = "step 1: maximin design over Table II + anchor + posture, Appendix B rules; one output per design";
    const INPUTS: &'static [&'static str] = &[];
    const OUTPUTS: &'static [&'static str] = &["table"];
    type Settings = SampleSettings;
    type In = ();
    type Out = (DesignTable, Vec<Design>);

    fn outputs(&self, s: &SampleSettings) -> Vec<OutputSpec> {
        let total: usize = s.batches().iter().sum();
        let mut v = vec![OutputSpec::new("table", "design-table")];
        v.extend((0..total).map(|i| OutputSpec::new(&format!("d{i:04}"), "design")));
        v
    }

    fn run(
        &self,
        s: &SampleSettings,
        _: (),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let mut points: Vec<UnitPoint> = Vec::new();
        let mut designs = Vec::new();
        let mut total = 0;
        for b in s.batches() {
            total += b;
            let (pts, ds) = sample_designs(&s.space, &s.rules, &s.sampler, total, &points)
                .map_err(|e| StageError::msg(e.to_string()))?;
            points = pts;
            designs = ds;
        }
        let table = DesignTable {
            points,
            designs: designs.clone(),
        };
        Ok((table, designs).into())
    }

    fn export(
        &self,
        node: &str,
        _: &SampleSettings,
        outputs: &[(String, Vec<u8>)],
        _: &crate::engine::stage::Inputs,
        dir: &std::path::Path,
    ) -> Result<Option<Vec<std::path::PathBuf>>, StageError> {
        use super::typed::Artifact;
        let table = DesignTable::decode(&outputs[0].1).map_err(StageError::msg)?;
        let csv = designs_csv(&table.designs).map_err(StageError::msg)?;
        let name = format!("{}.designs.csv", crate::engine::stage::export_stem(node));
        Ok(Some(vec![crate::engine::stage::write_export(
            dir,
            &name,
            csv.as_bytes(),
        )?]))
    }
}

/// The design table as CSV (RFC 4180 quoting), one row per design, columns named as the
/// fields of the flat design record (`Design::to_flat`).
pub fn designs_csv(designs: &[Design]) -> Result<String, String> {
    let rows: Vec<serde_json::Value> = designs
        .iter()
        .map(|d| serde_json::Value::Object(d.to_flat()))
        .collect();
    let Some(serde_json::Value::Object(first)) = rows.first() else {
        return Ok(String::new());
    };
    let cols: Vec<String> = first.keys().cloned().collect();
    let mut w = crate::export::csv::CsvWriter::new(&cols);
    for r in &rows {
        let cells: Vec<String> = cols
            .iter()
            .map(|c| match &r[c] {
                serde_json::Value::String(x) => x.clone(),
                v => v.to_string(),
            })
            .collect();
        w.row(&cells).map_err(|e| e.to_string())?;
    }
    Ok(w.finish())
}
