//! The study table: one row per design with what each pipeline step made of it (built or
//! rejected and why, mass, chosen seed, PSIS gap, Table A2 steps), as JSON and CSV.
use super::artifacts::Positioned;
use super::typed::{Artifact, DomainStage, NoSettings, Produced};
use super::verdict::Verdict;
use crate::booster::Booster;
use crate::engine::stage::{Inputs, StageCtx, StageError};
use crate::export::csv::CsvWriter;
use crate::study::Design;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One design's row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Row {
    pub design: u32,
    pub booster_type: String,
    pub lap_anchor: String,
    pub posture: String,
    /// `built`, or `rejected: <check>`.
    pub booster: String,
    pub mass_kg: Option<f64>,
    /// `placed`, `rejected: <check>` or `not run`.
    pub position: String,
    pub seed_recline_index: Option<u32>,
    pub seed_extension_index: Option<u32>,
    pub psis_gap_mm: Option<f64>,
    /// Table A2 step ids that acted, e.g. `1 2a 3b 5a`.
    pub steps: String,
    /// The first rejection's detail, if any.
    pub reason: String,
}

/// The whole table.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StudyTable {
    pub rows: Vec<Row>,
}

fn name<T: Serialize>(v: &T) -> String {
    serde_json::to_value(v)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// Builds the rows; the three lists are aligned by design (the graph binds them by glob,
/// which sorts by path).
pub fn rows(
    designs: &[Design],
    boosters: &[Verdict<Booster>],
    positions: &[Verdict<Positioned>],
) -> Vec<Row> {
    designs
        .iter()
        .zip(boosters)
        .zip(positions)
        .map(|((d, b), p)| {
            let mut row = Row {
                design: d.index,
                booster_type: name(&d.booster.booster_type),
                lap_anchor: name(&d.lap_anchor),
                posture: name(&d.posture),
                booster: "built".into(),
                mass_kg: None,
                position: "placed".into(),
                seed_recline_index: None,
                seed_extension_index: None,
                psis_gap_mm: None,
                steps: String::new(),
                reason: String::new(),
            };
            match b {
                Verdict::Ok(b) => row.mass_kg = Some(b.mass_kg),
                Verdict::Rejected(r) => {
                    row.booster = format!("rejected: {}", r.check);
                    row.reason = r.detail.clone();
                }
            }
            match p {
                Verdict::Ok(p) => {
                    row.seed_recline_index = Some(p.placement.recline_index as u32);
                    row.seed_extension_index = Some(p.placement.extension_index as u32);
                    row.psis_gap_mm = Some(p.placement.psis_gap_mm);
                    let ids: Vec<&str> = p
                        .placement
                        .steps_acted
                        .iter()
                        .map(|s| s.table_a2_id())
                        .collect();
                    row.steps = ids.join(" ");
                }
                Verdict::Rejected(r) if r.stage == "position" => {
                    row.position = format!("rejected: {}", r.check);
                    row.reason = r.detail.clone();
                }
                Verdict::Rejected(_) => row.position = "not run".into(),
            }
            row
        })
        .collect()
}

/// The table as CSV.
pub fn csv(t: &StudyTable) -> Result<String, String> {
    let mut w = CsvWriter::new(&[
        "design",
        "booster_type",
        "lap_anchor",
        "posture",
        "booster",
        "mass_kg",
        "position",
        "seed_recline_index",
        "seed_extension_index",
        "psis_gap_mm",
        "steps",
        "reason",
    ]);
    let opt = |v: Option<f64>| v.map(|x| format!("{x:.3}")).unwrap_or_default();
    let opt_u = |v: Option<u32>| v.map(|x| x.to_string()).unwrap_or_default();
    for r in &t.rows {
        w.row(&[
            r.design.to_string(),
            r.booster_type.clone(),
            r.lap_anchor.clone(),
            r.posture.clone(),
            r.booster.clone(),
            opt(r.mass_kg),
            r.position.clone(),
            opt_u(r.seed_recline_index),
            opt_u(r.seed_extension_index),
            opt(r.psis_gap_mm),
            r.steps.clone(),
            r.reason.clone(),
        ])
        .map_err(|e| e.to_string())?;
    }
    Ok(w.finish())
}

/// Collects every design's verdicts into the study table.
pub struct TableStage;

impl DomainStage for TableStage {
    const NAME: &'static str = "study-table";
    const VERSION: u32 = 1;
    const DESCRIBE: &'static str =
        "study table: one row per design (booster built/rejected, mass, seed, PSIS gap, steps)";
    const INPUTS: &'static [&'static str] = &["designs", "boosters", "positions"];
    const OUTPUTS: &'static [&'static str] = &["table"];
    type Settings = NoSettings;
    type In = (Vec<Design>, Vec<Verdict<Booster>>, Vec<Verdict<Positioned>>);
    type Out = StudyTable;

    fn run(
        &self,
        _: &NoSettings,
        (designs, boosters, positions): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<StudyTable>, StageError> {
        if designs.len() != boosters.len() || designs.len() != positions.len() {
            return Err(StageError::msg(format!(
                "inputs are not aligned: {} designs, {} boosters, {} positions (bind them with matching globs)",
                designs.len(),
                boosters.len(),
                positions.len()
            )));
        }
        Ok(StudyTable {
            rows: rows(&designs, &boosters, &positions),
        }
        .into())
    }

    fn export(
        &self,
        node: &str,
        _: &NoSettings,
        outputs: &[(String, Vec<u8>)],
        _: &Inputs,
        dir: &Path,
    ) -> Result<Option<Vec<PathBuf>>, StageError> {
        let t = StudyTable::decode(&outputs[0].1).map_err(StageError::msg)?;
        let text = csv(&t).map_err(StageError::msg)?;
        let name = format!("{}.csv", crate::engine::stage::export_stem(node));
        Ok(Some(vec![crate::engine::stage::write_export(
            dir,
            &name,
            text.as_bytes(),
        )?]))
    }
}

/// What a study table says about the study, for the end of `dag run`: how many designs
/// were built and placed, rejected (by which check), and kept with a warning.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    pub designs: usize,
    /// Built and placed.
    pub placed: usize,
    /// Rejected by a check, per `stage: check`.
    pub rejected: BTreeMap<String, usize>,
    /// Kept, with a warning (a computed mass outside the Table II recorded range).
    pub warned: usize,
}

impl Summary {
    pub fn of(t: &StudyTable) -> Summary {
        let mut s = Summary {
            designs: t.rows.len(),
            ..Summary::default()
        };
        for r in &t.rows {
            if let Some(check) = r.booster.strip_prefix("rejected: ") {
                *s.rejected.entry(format!("booster {check}")).or_default() += 1;
            } else if let Some(check) = r.position.strip_prefix("rejected: ") {
                *s.rejected.entry(format!("position {check}")).or_default() += 1;
            } else if r.position == "placed" {
                s.placed += 1;
            }
            if r.mass_kg.and_then(super::booster::mass_warning).is_some() {
                s.warned += 1;
            }
        }
        s
    }

    /// One line: `30 designs: 23 built and placed, 7 rejected (booster CushionPastBenchEnd 2, ...), 1 kept with a warning`.
    pub fn line(&self) -> String {
        let rejected: usize = self.rejected.values().sum();
        let by: Vec<String> = self
            .rejected
            .iter()
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        format!(
            "{} designs: {} built and placed, {} rejected by a check{}, {} kept with a warning (mass outside the Table II range)",
            self.designs,
            self.placed,
            rejected,
            if by.is_empty() {
                String::new()
            } else {
                format!(" ({})", by.join(", "))
            },
            self.warned
        )
    }
}
