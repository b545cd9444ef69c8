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
use crate::metrics::Metrics;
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
    /// `completed`, `rejected: <check>`, `not run`, or empty when the table has no metrics.
    pub crashed: String,
    /// The variant's metrics (`metrics` module doc: definitions).
    pub metrics: Option<Metrics>,
    /// Every sampled parameter of the design, `(name, value)` in the design's order.
    pub params: Vec<(String, String)>,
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
/// `metrics` (optional, per lap anchor, aligned by design) fills the crash columns.
pub fn rows(
    designs: &[Design],
    boosters: &[Verdict<Booster>],
    positions: &[Verdict<Positioned>],
    settles: &[Verdict<Settled>],
    routes: &[(&str, &[Verdict<Routed>])],
    metrics: &[(&str, &[Verdict<Metrics>])],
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
            if let Some((_, list)) = metrics.iter().find(|(a, _)| a == anchor) {
                match &list[i] {
                    Verdict::Ok(m) => {
                        r.crashed = "completed".into();
                        r.metrics = Some(m.clone());
                    }
                    Verdict::Rejected(x) if x.stage == "crash" || x.stage == "metrics" => {
                        r.crashed = format!("rejected: {}", x.check);
                        if r.reason.is_empty() {
                            r.reason = x.detail.clone();
                        }
                    }
                    Verdict::Rejected(_) => r.crashed = "not run".into(),
                }
            }
            out.push(r);
        }
    }
    out
}

/// A design's sampled parameters, flattened to `name = value` (nested names dotted).
fn params_of(d: &Design) -> Vec<(String, String)> {
    fn flatten(prefix: &str, v: &serde_json::Value, out: &mut Vec<(String, String)>) {
        match v {
            serde_json::Value::Object(m) => {
                for (k, x) in m {
                    let name = if prefix.is_empty() {
                        k.clone()
                    } else {
                        format!("{prefix}.{k}")
                    };
                    flatten(&name, x, out);
                }
            }
            serde_json::Value::String(x) => out.push((prefix.to_string(), x.clone())),
            serde_json::Value::Null => out.push((prefix.to_string(), String::new())),
            other => out.push((prefix.to_string(), other.to_string())),
        }
    }
    let mut out = Vec::new();
    if let Ok(v) = serde_json::to_value(&d.booster) {
        flatten("", &v, &mut out);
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
                crashed: String::new(),
                metrics: None,
                params: params_of(d),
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

/// Metric columns of `metrics.csv` after `design, lap_anchor, posture` (issue order), then
/// `flags`, the belt fit, and every sampled parameter.
pub const METRIC_COLUMNS: [&str; 15] = [
    "head_excursion_mm",
    "knee_excursion_mm",
    "pelvis_excursion_mm",
    "submarined",
    "submarine_time_ms",
    "hic36",
    "chest_3ms_g",
    "chest_deflection_mm",
    "lap_belt_peak_kn",
    "shoulder_belt_peak_kn",
    "torso_angle_change_deg",
    "booster_travel_mm",
    "fmvss213_pass",
    "exceeded",
    "crashed",
];

/// The numeric metrics of a row by column name (for plots and the summary).
pub fn metric_value(m: &Metrics, column: &str) -> Option<f64> {
    Some(match column {
        "head_excursion_mm" => m.head_excursion_mm,
        "knee_excursion_mm" => m.knee_excursion_mm,
        "pelvis_excursion_mm" => m.pelvis_excursion_mm,
        "hic36" => m.hic36,
        "chest_3ms_g" => m.chest_3ms_g,
        "chest_deflection_mm" => m.chest_deflection_mm,
        "lap_belt_peak_kn" => m.lap_belt_peak_kn,
        "shoulder_belt_peak_kn" => m.shoulder_belt_peak_kn,
        "torso_angle_change_deg" => m.torso_angle_change_deg,
        "booster_travel_mm" => m.booster_travel_mm,
        _ => return None,
    })
}

/// `metrics.csv`: one row per variant with the metrics, the flags of every step, the belt
/// fit and every sampled parameter.
pub fn metrics_csv(t: &StudyTable) -> Result<String, String> {
    let params: Vec<String> = t
        .rows
        .first()
        .map(|r| r.params.iter().map(|(k, _)| k.clone()).collect())
        .unwrap_or_default();
    let mut head: Vec<String> = ["design", "lap_anchor", "posture"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    head.extend(METRIC_COLUMNS.iter().map(|s| s.to_string()));
    head.push("flags".into());
    for c in [
        "routed",
        "lap_belt_to_asis_mm",
        "lap_belt_on_thighs",
        "shoulder_belt_midsternum_mm",
        "shoulder_belt_to_neck_mm",
        "lap_belt_angle_deg",
        "sliprings",
    ] {
        head.push(c.into());
    }
    head.extend(params.iter().cloned());
    head.push("reason".into());
    let refs: Vec<&str> = head.iter().map(String::as_str).collect();
    let mut w = CsvWriter::new(&refs);
    let opt = |v: Option<f64>| v.map(|x| format!("{x:.3}")).unwrap_or_default();
    for r in &t.rows {
        let m = r.metrics.as_ref();
        let mut row = vec![
            r.design.to_string(),
            r.lap_anchor.clone(),
            r.posture.clone(),
        ];
        for c in METRIC_COLUMNS {
            row.push(match (c, m) {
                ("submarined", Some(m)) => m.submarined.to_string(),
                ("submarine_time_ms", Some(m)) => opt(m.submarine_time_ms),
                ("fmvss213_pass", Some(m)) => m.fmvss213_pass.to_string(),
                ("exceeded", Some(m)) => m.exceeded.join(" "),
                ("crashed", _) => r.crashed.clone(),
                (c, Some(m)) => opt(metric_value(m, c)),
                (_, None) => String::new(),
            });
        }
        let mut flags: Vec<String> = r
            .settle_flags
            .split_whitespace()
            .chain(r.belt_flags.split_whitespace())
            .filter(|f| !f.starts_with("rejected") && *f != "not" && *f != "run")
            .map(str::to_string)
            .collect();
        if let Some(m) = m {
            flags.extend(m.flags.iter().cloned());
        }
        row.push(flags.join(" "));
        row.push(r.routed.clone());
        row.push(opt(r.lap_belt_to_asis_mm));
        row.push(
            r.lap_belt_on_thighs
                .map(|b| b.to_string())
                .unwrap_or_default(),
        );
        row.push(opt(r.shoulder_belt_midsternum_mm));
        row.push(opt(r.shoulder_belt_to_neck_mm));
        row.push(opt(r.lap_belt_angle_deg));
        row.push(r.sliprings.clone());
        for k in &params {
            row.push(
                r.params
                    .iter()
                    .find(|(n, _)| n == k)
                    .map(|(_, v)| v.clone())
                    .unwrap_or_default(),
            );
        }
        row.push(r.reason.clone());
        w.row(&row).map_err(|e| e.to_string())?;
    }
    Ok(w.finish())
}

/// Each metric against each numeric sampled parameter: one SVG per metric, a grid of
/// scatter panels, forward and aft variants as two series.
pub fn metric_plots(t: &StudyTable) -> Vec<(String, String)> {
    use crate::export::plot::{Series, grid, line_chart};
    let params: Vec<String> = t
        .rows
        .first()
        .map(|r| {
            r.params
                .iter()
                .filter(|(_, v)| v.parse::<f64>().is_ok())
                .map(|(k, _)| k.clone())
                .collect()
        })
        .unwrap_or_default();
    let mut out = Vec::new();
    for metric in METRIC_COLUMNS {
        if !t.rows.iter().any(|r| {
            r.metrics
                .as_ref()
                .and_then(|m| metric_value(m, metric))
                .is_some()
        }) {
            continue;
        }
        let charts: Vec<String> = params
            .iter()
            .map(|p| {
                let series: Vec<Series> = ["forward", "aft"]
                    .iter()
                    .map(|anchor| {
                        let pts = t
                            .rows
                            .iter()
                            .filter(|r| r.lap_anchor == *anchor)
                            .filter_map(|r| {
                                let y = metric_value(r.metrics.as_ref()?, metric)?;
                                let x = r.params.iter().find(|(n, _)| n == p)?.1.parse().ok()?;
                                Some((x, y))
                            })
                            .collect();
                        Series::dots(anchor, pts)
                    })
                    .collect();
                line_chart(&series, p, metric, &format!("{metric} vs {p}"))
            })
            .collect();
        out.push((
            format!("metrics.{metric}.svg"),
            grid(
                &charts,
                4,
                &format!("{metric} against each sampled parameter"),
            ),
        ));
    }
    out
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
    const VERSION: u32 = 6;
    const DESCRIBE: &'static str = "study table: one row per design, or per design and lap-anchor variant with routes (booster, mass, seed, PSIS gap, steps, settling, belt fit, crash metrics); exports metrics.csv and metric plots";
    const INPUTS: &'static [&'static str] = &[
        "designs",
        "boosters",
        "positions",
        "settles",
        "routes_forward",
        "routes_aft",
        "metrics_forward",
        "metrics_aft",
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
        OptionalList<Verdict<Metrics>>,
        OptionalList<Verdict<Metrics>>,
    );
    type Out = StudyTable;

    fn run(
        &self,
        _: &NoSettings,
        (
            designs,
            boosters,
            positions,
            settles,
            OptionalList(fwd),
            OptionalList(aft),
            OptionalList(mfwd),
            OptionalList(maft),
        ): Self::In,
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
        let mut metrics: Vec<(&str, &[Verdict<Metrics>])> = Vec::new();
        for (anchor, list) in [("forward", &mfwd), ("aft", &maft)] {
            if list.is_empty() {
                continue;
            }
            if list.len() != n || !routes.iter().any(|(a, _)| *a == anchor) {
                return Err(StageError::msg(format!(
                    "inputs are not aligned: {n} designs, {} routes_{anchor}, {} metrics_{anchor} (bind them with matching globs)",
                    routes
                        .iter()
                        .find(|(a, _)| *a == anchor)
                        .map_or(0, |(_, l)| l.len()),
                    list.len()
                )));
            }
            metrics.push((anchor, list));
        }
        Ok(StudyTable {
            rows: rows(&designs, &boosters, &positions, &settles, &routes, &metrics),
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
        let stem = crate::engine::stage::export_stem(node);
        let mut files = vec![crate::engine::stage::write_export(
            dir,
            &format!("{stem}.csv"),
            text.as_bytes(),
        )?];
        if t.rows.iter().any(|r| !r.crashed.is_empty()) {
            let m = metrics_csv(&t).map_err(StageError::msg)?;
            files.push(crate::engine::stage::write_export(
                dir,
                "metrics.csv",
                m.as_bytes(),
            )?);
            let summary = Summary::of(&t).report();
            files.push(crate::engine::stage::write_export(
                dir,
                "metrics-summary.txt",
                summary.as_bytes(),
            )?);
            for (name, svg) in metric_plots(&t) {
                files.push(crate::engine::stage::write_export(
                    dir,
                    &name,
                    svg.as_bytes(),
                )?);
            }
        }
        Ok(Some(files))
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
    /// Crash runs (variants with a metrics column): completed, rejected per check,
    /// flagged per flag, passing FMVSS 213; the completed runs' metric values per column.
    pub crashes: usize,
    pub completed: usize,
    pub crash_rejected: BTreeMap<String, usize>,
    pub crash_flagged: BTreeMap<String, usize>,
    pub passed: usize,
    pub submarined: usize,
    pub values: BTreeMap<String, Vec<f64>>,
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
            if !r.crashed.is_empty() {
                s.crashes += 1;
                if let Some(check) = r.crashed.strip_prefix("rejected: ") {
                    *s.crash_rejected.entry(check.to_string()).or_default() += 1;
                }
                if let Some(m) = &r.metrics {
                    s.completed += 1;
                    s.passed += usize::from(m.fmvss213_pass);
                    s.submarined += usize::from(m.submarined);
                    for f in &m.flags {
                        *s.crash_flagged.entry(f.clone()).or_default() += 1;
                    }
                    for c in METRIC_COLUMNS {
                        if let Some(v) = metric_value(m, c) {
                            s.values.entry(c.to_string()).or_default().push(v);
                        }
                    }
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
            + &self.crash_line()
    }

    /// `; crash: 52 of 60 completed, 8 rejected (...), 40 pass FMVSS 213, 10 submarined`
    /// (empty without metrics).
    fn crash_line(&self) -> String {
        if self.crashes == 0 {
            return String::new();
        }
        let rejected: usize = self.crash_rejected.values().sum();
        format!(
            "; crash: {} of {} variants completed, {} rejected{}, {} pass FMVSS 213, {} submarined",
            self.completed,
            self.crashes,
            rejected,
            if rejected == 0 {
                String::new()
            } else {
                format!(
                    " ({})",
                    self.crash_rejected
                        .iter()
                        .map(|(k, n)| format!("{k} {n}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            },
            self.passed,
            self.submarined
        )
    }

    /// The study's summary as text: the counts line, then each metric's distribution
    /// (n, min, quartiles, median, max) and the crash flags.
    pub fn report(&self) -> String {
        let mut out = self.line() + "\n\nmetric distributions over the completed crash runs:\n";
        out.push_str(&format!(
            "{:<24} {:>4} {:>9} {:>9} {:>9} {:>9} {:>9}\n",
            "metric", "n", "min", "q1", "median", "q3", "max"
        ));
        for (k, v) in &self.values {
            let mut v: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
            v.sort_by(f64::total_cmp);
            if v.is_empty() {
                continue;
            }
            let q = |f: f64| v[((v.len() - 1) as f64 * f).round() as usize];
            out.push_str(&format!(
                "{:<24} {:>4} {:>9.1} {:>9.1} {:>9.1} {:>9.1} {:>9.1}\n",
                k,
                v.len(),
                v[0],
                q(0.25),
                q(0.5),
                q(0.75),
                v[v.len() - 1]
            ));
        }
        if !self.crash_flagged.is_empty() {
            out.push_str("\ncrash flags:\n");
            for (k, n) in &self.crash_flagged {
                out.push_str(&format!("  {k}: {n}\n"));
            }
        }
        out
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
