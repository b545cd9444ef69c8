//! Pipeline step 1, `sample`: the maximin design of the whole study.
//!
//! It declares one output per design (`d0000`, `d0001`, …). A design node binds to its own
//! output (`sample:d0007`), so its key depends on that design's bytes alone: growing the
//! study reruns `sample`, every old design's output is bit-identical (the sampler keeps
//! existing points), and nothing downstream of an old design runs again.
//!
//! Feasibility (issue 9): the booster's geometric checks (profile, fit on the bench,
//! meshable thickness; `booster::check`) constrain the annealer, on the study's own bench:
//! the node takes the `bench-seat` artifact as its `seat` input (the foam blocks the checks
//! place the booster on, so a bench change reruns the sample and a belt-anchor change does
//! not), with `feasibility.booster` booster settings, which must match the `booster` nodes'
//! (the defaults do); a design that still fails is flagged with the check and its numbers. The node also probes `feasibility.probe_points` random
//! LHS points of the unconstrained space and reports the raw infeasible fraction (log and
//! the table's `feasibility` report).
use super::artifacts::{DesignTable, FeasibilityReport};
use super::typed::{Artifact, DomainStage, Produced, Settings};
use crate::booster::{BenchSeat, BoosterError, BoosterSettings, check};
use crate::engine::stage::{OutputSpec, ParamError, StageCtx, StageError};
use crate::study::{
    Design, ParamSpace, Realizer, RuleSettings, SamplerSettings, UnitPoint, random_lhs,
    sample_designs_with,
};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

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

/// The booster feasibility constraint of the sampler.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FeasibilitySettings {
    /// Constrain the annealer with the booster checks (default true).
    pub enabled: bool,
    /// Random LHS points probed to report the unconstrained space's infeasible fraction
    /// (default 1,000; 0 = no probe).
    pub probe_points: u32,
    /// Booster settings of the checks (gap, minimum edge, elements through, seatback height;
    /// must match the `booster` node's; default = its defaults).
    pub booster: BoosterSettings,
}

impl Default for FeasibilitySettings {
    fn default() -> Self {
        FeasibilitySettings {
            enabled: true,
            probe_points: 1_000,
            booster: BoosterSettings::default(),
        }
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
    /// The booster feasibility constraint and its report.
    pub feasibility: FeasibilitySettings,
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
            .map_err(|e| ParamError::new("sampler", e.to_string()))?;
        self.feasibility
            .booster
            .validate()
            .map_err(|e| ParamError::new("feasibility.booster", e.to_string()))
    }
}

/// Maximin space-filling sample of the study (Morris-Mitchell phi_p, simulated annealing).
pub struct Sample;

impl DomainStage for Sample {
    const NAME: &'static str = "sample";
    // 2: Appendix B fits A6/A7 re-derived, lap windows as 2-D regions, booster feasibility
    // constraint, level-weighted objective with a budget growing with n (issue 9).
    // 3: the checks run on the `seat` input, not on a bench of the node's own settings.
    // 4: objective = continuous phi_p + mixed phi_p + centred L2 discrepancy, budget
    // 3,000 moves per point capped by pair updates (issue 9 item 4).
    // 5: the fixed shoulder guide window is a 2-D region, not the Table II box.
    const VERSION: u32 = 5;
    const DESCRIBE: &'static str = "step 1: maximin design over Table II + anchor + posture, Appendix B rules; one output per design";
    const INPUTS: &'static [&'static str] = &["seat"];
    const OUTPUTS: &'static [&'static str] = &["table"];
    type Settings = SampleSettings;
    type In = (BenchSeat,);
    type Out = (DesignTable, Vec<Design>);

    fn outputs(&self, s: &SampleSettings) -> Vec<OutputSpec> {
        let total: usize = s.batches().iter().sum();
        let mut v = vec![OutputSpec::new("table", DesignTable::TYPE)];
        v.extend((0..total).map(|i| OutputSpec::new(&format!("d{i:04}"), Design::TYPE)));
        v
    }

    fn run(
        &self,
        s: &SampleSettings,
        (bench,): (BenchSeat,),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Self::Out>, StageError> {
        let f = &s.feasibility;
        // The check's verdict on one design: None = buildable, Some(check: numbers).
        let verdict = |d: &Design| match check(&d.booster, &bench, &f.booster) {
            Ok(()) => None,
            Err(BoosterError::Rejected(r)) => Some((r.check.to_string(), r.detail)),
            Err(e) => Some(("invalid".to_string(), e.to_string())),
        };
        let mut feasible = |d: &Design| !f.enabled || verdict(d).is_none();
        let mut points: Vec<UnitPoint> = Vec::new();
        let mut designs = Vec::new();
        let mut total = 0;
        for b in s.batches() {
            total += b;
            let (pts, ds) = sample_designs_with(
                &s.space,
                &s.rules,
                &s.sampler,
                total,
                &points,
                &mut feasible,
            )
            .map_err(|e| StageError::msg(e.to_string()))?;
            points = pts;
            designs = ds;
        }
        // Probe the unconstrained space (a random LHS, seeded from the sampler's seed).
        let mut report = FeasibilityReport {
            constrained: f.enabled,
            probe_points: f.probe_points,
            ..FeasibilityReport::default()
        };
        if f.probe_points > 0 {
            let realizer =
                Realizer::new(&s.space, &s.rules).map_err(|e| StageError::msg(e.to_string()))?;
            let probe = random_lhs(
                &s.space,
                &s.rules,
                f.probe_points as usize,
                s.sampler.seed ^ 0x5EED_F00D,
            )
            .map_err(|e| StageError::msg(e.to_string()))?;
            let mut by_check: BTreeMap<String, u32> = BTreeMap::new();
            for (i, p) in probe.iter().enumerate() {
                let d = realizer
                    .realize(i as u32, p)
                    .map_err(|e| StageError::msg(e.to_string()))?;
                if let Some((c, _)) = verdict(&d) {
                    *by_check.entry(c).or_default() += 1;
                }
            }
            report.probe_infeasible = by_check.values().sum();
            report.probe_by_check = by_check.into_iter().collect();
        }
        let mut flags = Vec::new();
        for d in &designs {
            if let Some((c, detail)) = verdict(d) {
                flags.push(format!("design {} fails check {c}: {detail}", d.index));
                report
                    .infeasible_designs
                    .push((d.index, format!("{c}: {detail}")));
            }
        }
        let log = format!(
            "unconstrained space: {} of {} random LHS points fail a booster check ({:.1} %){}\n\
             sample: {} designs, {} fail a check (constraint {})\n",
            report.probe_infeasible,
            report.probe_points,
            100.0 * report.raw_infeasible_fraction(),
            report
                .probe_by_check
                .iter()
                .map(|(c, k)| format!("; {c} {k}"))
                .collect::<String>(),
            designs.len(),
            report.infeasible_designs.len(),
            if f.enabled { "on" } else { "off" },
        );
        let table = DesignTable {
            points,
            designs: designs.clone(),
            feasibility: report,
        };
        Ok(Produced {
            out: (table, designs),
            flags,
            log: Some(log.into_bytes()),
        })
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
