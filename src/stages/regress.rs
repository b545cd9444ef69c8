//! Regression of a study's metrics against a committed baseline (`dag regress`).
//!
//! | what | compared how | default tolerance (pass if within abs **or** rel) |
//! | --- | --- | --- |
//! | `head_excursion_mm`, `knee_excursion_mm`, `pelvis_excursion_mm` | numeric | 2 mm, 1 % |
//! | `submarine_time_ms` | numeric | 1 ms |
//! | `hic36` | numeric | 5, 2 % |
//! | `chest_3ms_g` | numeric | 1 g, 2 % |
//! | `chest_deflection_mm` | numeric | 1 mm, 2 % |
//! | `lap_belt_peak_kn`, `shoulder_belt_peak_kn` | numeric | 0.1 kN, 2 % |
//! | `torso_angle_change_deg` | numeric | 1 deg |
//! | `booster_travel_mm` | numeric | 1 mm |
//! | `lap_belt_to_asis_mm`, `shoulder_belt_midsternum_mm`, `shoulder_belt_to_neck_mm` | numeric | 0.5 mm |
//! | `lap_belt_angle_deg` | numeric | 0.5 deg |
//! | every other column (`submarined`, `fmvss213_pass`, `exceeded`, `crashed`, `flags`, `routed`, `lap_belt_on_thighs`, `sliprings`, `posture`, the sampled parameters, `reason`) | exact text | — |
//!
//! Rows are keyed by `design` + `lap_anchor`; rows on one side only are reported, and so
//! are columns on one side only. A numeric cell that is empty on one side (a crash that did
//! not complete) differs exactly. The defaults live in [`DEFAULT_TOLERANCES`] (this table
//! is their documentation); a TOML file overrides them per column:
//! `hic36 = { abs = 10.0, rel = 0.05 }` (a table replaces that column's tolerance whole;
//! an unknown column name is refused).
//!
//! The baseline is the study's `metrics.csv` ([`crate::stages::table::metrics_csv`]) plus a
//! JSON sidecar ([`Sidecar`]) holding each upstream node's key, stage version and settings
//! as they were when it was written, so a moved row can be traced to the first node whose
//! key differs: [`root_causes`].
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};

/// An absolute and/or relative tolerance: a value passes if within either one given.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tolerance {
    #[serde(default)]
    pub abs: Option<f64>,
    #[serde(default)]
    pub rel: Option<f64>,
}

impl Tolerance {
    /// Whether `current` is within this tolerance of `baseline`.
    pub fn holds(&self, baseline: f64, current: f64) -> bool {
        let d = (current - baseline).abs();
        self.abs.is_some_and(|a| d <= a) || self.rel.is_some_and(|r| d <= r * baseline.abs())
    }
}

impl std::fmt::Display for Tolerance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match (self.abs, self.rel) {
            (Some(a), Some(r)) => write!(f, "±{a} or ±{}%", r * 100.0),
            (Some(a), None) => write!(f, "±{a}"),
            (None, Some(r)) => write!(f, "±{}%", r * 100.0),
            (None, None) => write!(f, "exact"),
        }
    }
}

const fn tol(abs: f64, rel: Option<f64>) -> Tolerance {
    Tolerance {
        abs: Some(abs),
        rel,
    }
}

/// The default tolerance of every numeric column (the module doc's table).
pub const DEFAULT_TOLERANCES: [(&str, Tolerance); 15] = [
    ("head_excursion_mm", tol(2.0, Some(0.01))),
    ("knee_excursion_mm", tol(2.0, Some(0.01))),
    ("pelvis_excursion_mm", tol(2.0, Some(0.01))),
    ("submarine_time_ms", tol(1.0, None)),
    ("hic36", tol(5.0, Some(0.02))),
    ("chest_3ms_g", tol(1.0, Some(0.02))),
    ("chest_deflection_mm", tol(1.0, Some(0.02))),
    ("lap_belt_peak_kn", tol(0.1, Some(0.02))),
    ("shoulder_belt_peak_kn", tol(0.1, Some(0.02))),
    ("torso_angle_change_deg", tol(1.0, None)),
    ("booster_travel_mm", tol(1.0, None)),
    ("lap_belt_to_asis_mm", tol(0.5, None)),
    ("shoulder_belt_midsternum_mm", tol(0.5, None)),
    ("shoulder_belt_to_neck_mm", tol(0.5, None)),
    ("lap_belt_angle_deg", tol(0.5, None)),
];

/// Why a regression could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum RegressError {
    #[error("{file}: line {line}: {detail}")]
    Csv {
        file: String,
        line: usize,
        detail: String,
    },
    #[error(
        "{file}: no `{column}` column (a baseline is a metrics.csv keyed by design + lap_anchor)"
    )]
    NoKeyColumn { file: String, column: String },
    #[error("{file}: row {design}/{lap_anchor} appears twice")]
    DuplicateRow {
        file: String,
        design: String,
        lap_anchor: String,
    },
    #[error("tolerances file {file}: {detail}")]
    Tolerances { file: String, detail: String },
    #[error("tolerances file {file}: `{column}` is not a numeric metric column (known: {known})")]
    UnknownColumn {
        file: String,
        column: String,
        known: String,
    },
}

/// The tolerance of every numeric column.
#[derive(Debug, Clone, PartialEq)]
pub struct Tolerances(pub BTreeMap<String, Tolerance>);

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances(
            DEFAULT_TOLERANCES
                .iter()
                .map(|(c, t)| (c.to_string(), *t))
                .collect(),
        )
    }
}

impl Tolerances {
    /// The defaults with the columns of a TOML text (`column = { abs = .., rel = .. }`)
    /// replaced; `file` names it in errors.
    pub fn with_overrides(file: &str, text: &str) -> Result<Tolerances, RegressError> {
        let given: BTreeMap<String, Tolerance> =
            toml::from_str(text).map_err(|e| RegressError::Tolerances {
                file: file.into(),
                detail: e.to_string(),
            })?;
        let mut t = Tolerances::default();
        for (c, v) in given {
            if !t.0.contains_key(&c) {
                return Err(RegressError::UnknownColumn {
                    file: file.into(),
                    column: c,
                    known: t.0.keys().cloned().collect::<Vec<_>>().join(", "),
                });
            }
            if v.abs.is_none() && v.rel.is_none() {
                return Err(RegressError::Tolerances {
                    file: file.into(),
                    detail: format!("`{c}` gives neither abs nor rel"),
                });
            }
            t.0.insert(c, v);
        }
        Ok(t)
    }
}

/// A parsed CSV: header and rows keyed by (design, lap_anchor).
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: Vec<String>,
    pub rows: BTreeMap<(String, String), Vec<String>>,
}

impl Table {
    /// Parses a `metrics.csv`; `file` names it in errors.
    pub fn parse(file: &str, text: &str) -> Result<Table, RegressError> {
        let mut recs = crate::export::csv::read_records(text)
            .map_err(|line| RegressError::Csv {
                file: file.into(),
                line,
                detail: "unterminated quoted field".into(),
            })?
            .into_iter();
        let header = recs.next().map(|(_, h)| h).unwrap_or_default();
        let col = |c: &str| {
            header
                .iter()
                .position(|h| h == c)
                .ok_or_else(|| RegressError::NoKeyColumn {
                    file: file.into(),
                    column: c.into(),
                })
        };
        let (di, ai) = (col("design")?, col("lap_anchor")?);
        let mut rows = BTreeMap::new();
        for (line, r) in recs {
            if r.len() != header.len() {
                return Err(RegressError::Csv {
                    file: file.into(),
                    line,
                    detail: format!("{} fields, the header has {}", r.len(), header.len()),
                });
            }
            let k = (r[di].clone(), r[ai].clone());
            if rows.insert(k.clone(), r).is_some() {
                return Err(RegressError::DuplicateRow {
                    file: file.into(),
                    design: k.0,
                    lap_anchor: k.1,
                });
            }
        }
        Ok(Table { header, rows })
    }
}

/// One cell outside its tolerance (or differing, for exact columns).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Moved {
    pub column: String,
    pub baseline: String,
    pub current: String,
    /// current - baseline, for numeric cells with a number on both sides.
    pub delta: Option<f64>,
    /// The tolerance it broke (`exact` for exact columns).
    pub tolerance: String,
}

/// A row with moved cells.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MovedRow {
    pub design: String,
    pub lap_anchor: String,
    pub moved: Vec<Moved>,
}

/// The comparison of two tables.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Comparison {
    pub rows_compared: usize,
    pub moved: Vec<MovedRow>,
    /// (design, lap_anchor) of rows in the baseline only.
    pub missing_in_current: Vec<(String, String)>,
    /// ... and in the current table only.
    pub missing_in_baseline: Vec<(String, String)>,
    pub columns_missing_in_current: Vec<String>,
    pub columns_missing_in_baseline: Vec<String>,
}

impl Comparison {
    /// Whether anything regressed.
    pub fn regressed(&self) -> bool {
        !(self.moved.is_empty()
            && self.missing_in_current.is_empty()
            && self.missing_in_baseline.is_empty()
            && self.columns_missing_in_current.is_empty()
            && self.columns_missing_in_baseline.is_empty())
    }
}

/// Compares `current` with `baseline`, column by column of the baseline.
pub fn compare(baseline: &Table, current: &Table, tol: &Tolerances) -> Comparison {
    let cols = |t: &Table| t.header.iter().cloned().collect::<BTreeSet<_>>();
    let (bc, cc) = (cols(baseline), cols(current));
    let mut c = Comparison {
        columns_missing_in_current: bc.difference(&cc).cloned().collect(),
        columns_missing_in_baseline: cc.difference(&bc).cloned().collect(),
        ..Comparison::default()
    };
    let shared: Vec<(usize, usize, &String)> = baseline
        .header
        .iter()
        .enumerate()
        .filter(|(_, h)| *h != "design" && *h != "lap_anchor")
        .filter_map(|(i, h)| {
            current
                .header
                .iter()
                .position(|x| x == h)
                .map(|j| (i, j, h))
        })
        .collect();
    for (k, b) in &baseline.rows {
        let Some(r) = current.rows.get(k) else {
            c.missing_in_current.push(k.clone());
            continue;
        };
        c.rows_compared += 1;
        let mut moved = Vec::new();
        for &(i, j, h) in &shared {
            let (bv, cv) = (&b[i], &r[j]);
            let t = tol.0.get(h.as_str());
            let nums = (bv.parse::<f64>(), cv.parse::<f64>());
            let (ok, delta) = match (t, nums) {
                (Some(t), (Ok(x), Ok(y))) => (t.holds(x, y), Some(y - x)),
                _ => (bv == cv, None),
            };
            if !ok {
                moved.push(Moved {
                    column: h.clone(),
                    baseline: bv.clone(),
                    current: cv.clone(),
                    delta,
                    tolerance: t.map_or("exact".into(), |t| t.to_string()),
                });
            }
        }
        if !moved.is_empty() {
            c.moved.push(MovedRow {
                design: k.0.clone(),
                lap_anchor: k.1.clone(),
                moved,
            });
        }
    }
    c.missing_in_baseline = current
        .rows
        .keys()
        .filter(|k| !baseline.rows.contains_key(*k))
        .cloned()
        .collect();
    c
}

/// What the baseline knew of one node.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NodeStamp {
    pub stage: String,
    pub stage_version: u32,
    pub key: String,
    /// Effective settings: dotted name -> (value, source).
    pub settings: BTreeMap<String, (String, String)>,
    /// Producer node paths of the inputs, in order.
    pub producers: Vec<String>,
}

/// The baseline's sidecar: the key version and every node of the study's chain.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Sidecar {
    pub key_version: u32,
    /// The study-table node the baseline was read from.
    pub table_node: String,
    /// Variant (`design/lap_anchor`, as in the CSV) -> its metrics node path.
    pub variants: BTreeMap<String, String>,
    pub nodes: BTreeMap<String, NodeStamp>,
}

/// Why a node's key differs from the baseline's.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cause {
    pub node: String,
    pub stage: String,
    /// Human lines: `setting tighten_ms 40.0 → 30.0 (graph)`, `stage crash version 14 → 15`.
    pub changes: Vec<String>,
}

impl std::fmt::Display for Cause {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.node, self.changes.join("; "))
    }
}

/// The differences between a node's stamp then and now.
pub fn changes(then: Option<&NodeStamp>, now: &NodeStamp) -> Vec<String> {
    let Some(then) = then else {
        return vec![format!("node not in the baseline (stage {})", now.stage)];
    };
    let mut out = Vec::new();
    if then.stage != now.stage {
        out.push(format!("stage {} → {}", then.stage, now.stage));
    } else if then.stage_version != now.stage_version {
        out.push(format!(
            "stage {} version {} → {}",
            now.stage, then.stage_version, now.stage_version
        ));
    }
    let names: BTreeSet<&String> = then.settings.keys().chain(now.settings.keys()).collect();
    for n in names {
        match (then.settings.get(n), now.settings.get(n)) {
            (Some(a), Some(b)) if a.0 != b.0 => {
                out.push(format!("setting {n} {} → {} ({})", a.0, b.0, b.1))
            }
            (Some(a), None) => out.push(format!("setting {n} {} removed", a.0)),
            (None, Some(b)) => out.push(format!("setting {n} added = {} ({})", b.0, b.1)),
            _ => {}
        }
    }
    if then.producers != now.producers {
        out.push(format!(
            "inputs {} → {}",
            then.producers.join(" "),
            now.producers.join(" ")
        ));
    }
    if out.is_empty() {
        out.push(format!(
            "key {} → {} with the same stage version, settings and inputs (code or KEY_VERSION change)",
            &then.key[..12.min(then.key.len())],
            &now.key[..12.min(now.key.len())]
        ));
    }
    out
}

/// The nodes upstream of `start` (inclusive) whose key differs from the baseline's while
/// every producer's key matches: where the difference entered the chain, nearest first.
pub fn root_causes(
    now: &BTreeMap<String, NodeStamp>,
    then: &BTreeMap<String, NodeStamp>,
    start: &str,
) -> Vec<Cause> {
    let differs = |n: &str| match (now.get(n), then.get(n)) {
        (Some(a), Some(b)) => a.key != b.key,
        (Some(_), None) => true,
        _ => false,
    };
    let mut out = Vec::new();
    let mut seen = BTreeSet::new();
    let mut queue = std::collections::VecDeque::from([start.to_string()]);
    while let Some(n) = queue.pop_front() {
        if !seen.insert(n.clone()) || !differs(&n) {
            continue;
        }
        let stamp = &now[&n];
        let up: Vec<&String> = stamp
            .producers
            .iter()
            .filter(|p| differs(p.as_str()))
            .collect();
        if up.is_empty() {
            out.push(Cause {
                node: n.clone(),
                stage: stamp.stage.clone(),
                changes: changes(then.get(&n), stamp),
            });
        }
        queue.extend(up.into_iter().cloned());
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn table(text: &str) -> Table {
        Table::parse("t.csv", text).unwrap()
    }

    #[test]
    fn a_cell_beyond_both_tolerances_moves_and_one_within_either_does_not() {
        let b = table("design,lap_anchor,hic36,flags\n0,aft,100.000,\"a b\"\n1,aft,100.000,\n");
        let c = table("design,lap_anchor,hic36,flags\n0,aft,104.000,\"a b\"\n1,aft,108.000,\n");
        let r = compare(&b, &c, &Tolerances::default());
        assert_eq!(r.rows_compared, 2);
        assert_eq!(r.moved.len(), 1);
        assert_eq!(r.moved[0].design, "1");
        assert_eq!(r.moved[0].moved[0].delta, Some(8.0));
        assert_eq!(r.moved[0].moved[0].tolerance, "±5 or ±2%");
    }

    #[test]
    fn exact_columns_and_one_sided_rows_are_reported() {
        let b = table("design,lap_anchor,flags\n0,aft,x\n2,aft,\n");
        let c = table("design,lap_anchor,flags\n0,aft,y\n3,aft,\n");
        let r = compare(&b, &c, &Tolerances::default());
        assert_eq!(r.moved[0].moved[0].tolerance, "exact");
        assert_eq!(r.missing_in_current, vec![("2".into(), "aft".into())]);
        assert_eq!(r.missing_in_baseline, vec![("3".into(), "aft".into())]);
        assert!(r.regressed());
    }

    #[test]
    fn overrides_replace_a_column_and_refuse_unknown_ones() {
        let t = Tolerances::with_overrides("t.toml", "hic36 = { abs = 50.0 }").unwrap();
        assert_eq!(
            t.0["hic36"],
            Tolerance {
                abs: Some(50.0),
                rel: None
            }
        );
        assert!(matches!(
            Tolerances::with_overrides("t.toml", "hic = { abs = 1.0 }"),
            Err(RegressError::UnknownColumn { .. })
        ));
    }

    fn stamp(key: &str, v: u32, t: &str, producers: &[&str]) -> NodeStamp {
        NodeStamp {
            stage: "s".into(),
            stage_version: v,
            key: key.into(),
            settings: [(
                "tighten_ms".to_string(),
                (t.to_string(), "graph".to_string()),
            )]
            .into(),
            producers: producers.iter().map(|s| s.to_string()).collect(),
        }
    }

    #[test]
    fn the_root_cause_is_the_differing_node_whose_producers_all_match() {
        let then: BTreeMap<_, _> = [
            ("a".to_string(), stamp("ka", 1, "1", &[])),
            ("b".to_string(), stamp("kb", 1, "40", &["a"])),
            ("c".to_string(), stamp("kc", 1, "1", &["b", "a"])),
        ]
        .into();
        let mut now = then.clone();
        now.insert("b".into(), stamp("kb2", 1, "30", &["a"]));
        now.insert("c".into(), stamp("kc2", 1, "1", &["b", "a"]));
        let r = root_causes(&now, &then, "c");
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].to_string(), "b: setting tighten_ms 40 → 30 (graph)");
        now.insert("b".into(), stamp("kb3", 2, "40", &["a"]));
        assert_eq!(
            root_causes(&now, &then, "c")[0].changes,
            ["stage s version 1 → 2"]
        );
    }
}
