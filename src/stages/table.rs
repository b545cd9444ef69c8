//! The study table: one row per design, or per routed variant when the routes are bound
//! (`routes_forward`, `routes_aft`: one row per design and lap-anchor variant), with what
//! each pipeline step made of it (built or rejected and why, mass, chosen seed, PSIS gap,
//! Table A2 steps, settling figures and flags, routing and belt fit), as JSON and CSV.
use super::artifacts::Positioned;
use super::typed::{Artifact, DomainStage, NoSettings, OptionalList, Produced};
use super::verdict::Verdict;
use crate::booster::Booster;
use crate::engine::stage::{Inputs, StageCtx, StageError};
use crate::export::csv::CsvWriter;
use crate::scene::{Routed, Settled};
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
    /// `true` at rest at the end of settling, `false` run but flagged or not at rest,
    /// empty if settling did not run or failed (see `settle_flags` / `reason`).
    pub settled: Option<bool>,
    /// Settling flags (`not-settled booster-slid-out ...`), or `rejected: <check>` /
    /// `not run`.
    pub settle_flags: String,
    pub pelvis_sink_mm: Option<f64>,
    pub booster_sink_mm: Option<f64>,
    pub residual_ke_mj: Option<f64>,
    pub vertical_force_ratio: Option<f64>,
    pub settle_time_ms: Option<f64>,
    /// `routed`, `rejected: <check>`, `not run`, or empty when the table has no routes.
    pub routed: String,
    /// Belt flags of the routed variant (`belt-twisted shoulder-belt-on-neck ...`).
    pub belt_flags: String,
    /// Belt fit (`scene::belt_fit` module doc: definitions and signs).
    pub lap_belt_to_asis_mm: Option<f64>,
    pub lap_belt_on_thighs: Option<bool>,
    pub shoulder_belt_midsternum_mm: Option<f64>,
    pub shoulder_belt_to_neck_mm: Option<f64>,
    pub lap_belt_angle_deg: Option<f64>,
    /// Table A6 guides the belt passes, space-separated.
    pub sliprings: String,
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

/// Builds the rows; the lists are aligned by design (the graph binds them by glob, which
/// sorts by path). `routes` holds zero or more variants, each a (lap anchor, list aligned
/// by design): with none, one row per design; else one row per design and variant.
pub fn rows(
    designs: &[Design],
    boosters: &[Verdict<Booster>],
    positions: &[Verdict<Positioned>],
    settles: &[Verdict<Settled>],
    routes: &[(&str, &[Verdict<Routed>])],
) -> Vec<Row> {
    let base = design_rows(designs, boosters, positions, settles);
    if routes.is_empty() {
        return base;
    }
    let mut out = Vec::new();
    for (i, row) in base.into_iter().enumerate() {
        for (anchor, list) in routes {
            let mut r = row.clone();
            r.lap_anchor = anchor.to_string();
            match &list[i] {
                Verdict::Ok(rt) => {
                    r.routed = "routed".into();
                    let names: Vec<&str> = rt.flags.iter().map(|f| f.name()).collect();
                    r.belt_flags = names.join(" ");
                    r.lap_belt_to_asis_mm = Some(rt.fit.lap_belt_to_asis_mm);
                    r.lap_belt_on_thighs = Some(rt.fit.lap_belt_on_thighs);
                    r.shoulder_belt_midsternum_mm = Some(rt.fit.shoulder_belt_midsternum_mm);
                    r.shoulder_belt_to_neck_mm = Some(rt.fit.shoulder_belt_to_neck_mm);
                    r.lap_belt_angle_deg = Some(rt.fit.lap_belt_angle_deg);
                    r.sliprings = rt.sliprings.join(" ");
                }
                Verdict::Rejected(x) if x.stage == "route" => {
                    r.routed = format!("rejected: {}", x.check);
                    r.reason = x.detail.clone();
                }
                Verdict::Rejected(_) => r.routed = "not run".into(),
            }
            out.push(r);
        }
    }
    out
}

fn design_rows(
    designs: &[Design],
    boosters: &[Verdict<Booster>],
    positions: &[Verdict<Positioned>],
    settles: &[Verdict<Settled>],
) -> Vec<Row> {
    designs
        .iter()
        .zip(boosters)
        .zip(positions)
        .zip(settles)
        .map(|(((d, b), p), st)| {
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
                settled: None,
                settle_flags: String::new(),
                pelvis_sink_mm: None,
                booster_sink_mm: None,
                residual_ke_mj: None,
                vertical_force_ratio: None,
                settle_time_ms: None,
                routed: String::new(),
                belt_flags: String::new(),
                lap_belt_to_asis_mm: None,
                lap_belt_on_thighs: None,
                shoulder_belt_midsternum_mm: None,
                shoulder_belt_to_neck_mm: None,
                lap_belt_angle_deg: None,
                sliprings: String::new(),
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
            match st {
                Verdict::Ok(s) => {
                    row.settled = Some(s.flags.is_empty());
                    let names: Vec<&str> = s.flags.iter().map(|f| f.name()).collect();
                    row.settle_flags = names.join(" ");
                    row.pelvis_sink_mm = Some(s.pelvis_sink_mm);
                    row.booster_sink_mm = Some(s.booster_sink_mm);
                    row.residual_ke_mj = Some(s.residual_ke_mj);
                    row.vertical_force_ratio = Some(s.vertical_force_ratio);
                    row.settle_time_ms = s.settle_time_ms;
                }
                Verdict::Rejected(r) if r.stage == "settle" => {
                    row.settle_flags = format!("rejected: {}", r.check);
                    row.reason = r.detail.clone();
                }
                Verdict::Rejected(_) => row.settle_flags = "not run".into(),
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
        "settled",
        "settle_flags",
        "pelvis_sink_mm",
        "booster_sink_mm",
        "residual_ke_mj",
        "vertical_force_ratio",
        "settle_time_ms",
        "routed",
        "belt_flags",
        "lap_belt_to_asis_mm",
        "lap_belt_on_thighs",
        "shoulder_belt_midsternum_mm",
        "shoulder_belt_to_neck_mm",
        "lap_belt_angle_deg",
        "sliprings",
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
            r.settled.map(|b| b.to_string()).unwrap_or_default(),
            r.settle_flags.clone(),
            opt(r.pelvis_sink_mm),
            opt(r.booster_sink_mm),
            opt(r.residual_ke_mj),
            opt(r.vertical_force_ratio),
            opt(r.settle_time_ms),
            r.routed.clone(),
            r.belt_flags.clone(),
            opt(r.lap_belt_to_asis_mm),
            r.lap_belt_on_thighs
                .map(|b| b.to_string())
                .unwrap_or_default(),
            opt(r.shoulder_belt_midsternum_mm),
            opt(r.shoulder_belt_to_neck_mm),
            opt(r.lap_belt_angle_deg),
            r.sliprings.clone(),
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
    const VERSION: u32 = 3;
    const DESCRIBE: &'static str = "study table: one row per design, or per design and lap-anchor variant with routes (booster, mass, seed, PSIS gap, steps, settling, belt fit)";
    const INPUTS: &'static [&'static str] = &[
        "designs",
        "boosters",
        "positions",
        "settles",
        "routes_forward",
        "routes_aft",
    ];
    const OUTPUTS: &'static [&'static str] = &["table"];
    type Settings = NoSettings;
    type In = (
        Vec<Design>,
        Vec<Verdict<Booster>>,
        Vec<Verdict<Positioned>>,
        Vec<Verdict<Settled>>,
        OptionalList<Verdict<Routed>>,
        OptionalList<Verdict<Routed>>,
    );
    type Out = StudyTable;

    fn run(
        &self,
        _: &NoSettings,
        (designs, boosters, positions, settles, OptionalList(fwd), OptionalList(aft)): Self::In,
        _: &StageCtx<'_>,
    ) -> Result<Produced<StudyTable>, StageError> {
        let n = designs.len();
        if boosters.len() != n || positions.len() != n || settles.len() != n {
            return Err(StageError::msg(format!(
                "inputs are not aligned: {} designs, {} boosters, {} positions, {} settles (bind them with matching globs)",
                n,
                boosters.len(),
                positions.len(),
                settles.len()
            )));
        }
        let mut routes: Vec<(&str, &[Verdict<Routed>])> = Vec::new();
        for (anchor, list) in [("forward", &fwd), ("aft", &aft)] {
            if list.is_empty() {
                continue;
            }
            if list.len() != n {
                return Err(StageError::msg(format!(
                    "inputs are not aligned: {n} designs, {} routes_{anchor} (bind them with matching globs)",
                    list.len()
                )));
            }
            routes.push((anchor, list));
        }
        Ok(StudyTable {
            rows: rows(&designs, &boosters, &positions, &settles, &routes),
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
    /// Settled at rest with no flag; settled with flags (per flag name).
    pub settled: usize,
    pub settle_flagged: BTreeMap<String, usize>,
    /// Routed variants (0 when the table has no routes): routed, rejected per check,
    /// routed with belt flags (per flag name).
    pub variants: usize,
    pub routed: usize,
    pub route_rejected: BTreeMap<String, usize>,
    pub belt_flagged: BTreeMap<String, usize>,
}

impl Summary {
    pub fn of(t: &StudyTable) -> Summary {
        let mut s = Summary::default();
        let mut seen = std::collections::BTreeSet::new();
        for r in &t.rows {
            if !r.routed.is_empty() {
                s.variants += 1;
                if r.routed == "routed" {
                    s.routed += 1;
                    for f in r.belt_flags.split_whitespace() {
                        *s.belt_flagged.entry(f.to_string()).or_default() += 1;
                    }
                } else if let Some(check) = r.routed.strip_prefix("rejected: ") {
                    *s.route_rejected.entry(check.to_string()).or_default() += 1;
                }
            }
            // the design's own columns count once (a row per variant repeats them)
            if !seen.insert(r.design) {
                continue;
            }
            s.designs += 1;
            if let Some(check) = r.booster.strip_prefix("rejected: ") {
                *s.rejected.entry(format!("booster {check}")).or_default() += 1;
            } else if let Some(check) = r.position.strip_prefix("rejected: ") {
                *s.rejected.entry(format!("position {check}")).or_default() += 1;
            } else if let Some(check) = r.settle_flags.strip_prefix("rejected: ") {
                *s.rejected.entry(format!("settle {check}")).or_default() += 1;
                s.placed += 1;
            } else if r.position == "placed" {
                s.placed += 1;
            }
            if r.settled == Some(true) {
                s.settled += 1;
            } else if r.settled == Some(false) {
                for f in r.settle_flags.split_whitespace() {
                    *s.settle_flagged.entry(f.to_string()).or_default() += 1;
                }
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
        let flagged: Vec<String> = self
            .settle_flagged
            .iter()
            .map(|(k, n)| format!("{k} {n}"))
            .collect();
        format!(
            "{} designs: {} built and placed, {} rejected by a check{}, {} kept with a warning (mass outside the Table II range); settling: {} at rest{}",
            self.designs,
            self.placed,
            rejected,
            if by.is_empty() {
                String::new()
            } else {
                format!(" ({})", by.join(", "))
            },
            self.warned,
            self.settled,
            if flagged.is_empty() {
                String::new()
            } else {
                format!(", flagged: {}", flagged.join(", "))
            }
        ) + &self.routing_line()
    }

    /// `; routing: 52 of 60 variants routed, 8 rejected (route-energy-growth 8), flagged: ...`
    /// (empty without routes).
    fn routing_line(&self) -> String {
        if self.variants == 0 {
            return String::new();
        }
        let join = |m: &BTreeMap<String, usize>| {
            m.iter()
                .map(|(k, n)| format!("{k} {n}"))
                .collect::<Vec<_>>()
                .join(", ")
        };
        let rejected: usize = self.route_rejected.values().sum();
        format!(
            "; routing: {} of {} variants routed, {} rejected{}{}",
            self.routed,
            self.variants,
            rejected,
            if rejected == 0 {
                String::new()
            } else {
                format!(" ({})", join(&self.route_rejected))
            },
            if self.belt_flagged.is_empty() {
                String::new()
            } else {
                format!(", belt flags: {}", join(&self.belt_flagged))
            }
        )
    }
}
