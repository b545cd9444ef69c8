//! `dag regress GRAPH --baseline FILE`: the study table's metrics against a committed
//! baseline, within per-metric tolerances ([`crate::stages::regress`] documents what is
//! compared and the defaults); each moved row is traced to the first node upstream of its
//! metrics node whose key differs from the one the baseline was made with (the baseline's
//! JSON sidecar, `FILE` with the extension `.json`, written by `--write-baseline FILE`).
//! Exit 0 within tolerance, 1 regressions found, 2 bad usage or input (no study result,
//! an unreadable baseline or tolerances file).
use super::args::RegressArgs;
use super::output::{emit, emit_json};
use super::{CliError, exit};
use crate::engine::Store;
use crate::engine::key::KEY_VERSION;
use crate::engine::record::ActionRecord;
use crate::engine::settings::with_sources;
use crate::stages::regress::{
    Comparison, NodeStamp, Sidecar, Table, Tolerances, compare, root_causes,
};
use crate::stages::table::{StudyTable, metrics_csv};
use crate::stages::typed::{Artifact, DomainStage};
use serde_json::json;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn read(path: &Path, what: &str) -> Result<String, CliError> {
    std::fs::read_to_string(path)
        .map_err(|e| CliError::Usage(format!("{what} {}: {e}", path.display())))
}

/// The baseline's sidecar path: `FILE` with the extension `.json`.
pub fn sidecar_path(baseline: &Path) -> PathBuf {
    baseline.with_extension("json")
}

fn stamp(r: &ActionRecord) -> NodeStamp {
    NodeStamp {
        stage: r.stage.clone(),
        stage_version: r.stage_version,
        key: r.key.hex(),
        settings: with_sources(&r.params, &r.given)
            .into_iter()
            .map(|s| (s.name, (s.value.to_string(), s.source.to_string())))
            .collect(),
        producers: r
            .inputs
            .iter()
            .flat_map(|i| i.producers.iter().cloned())
            .collect(),
    }
}

/// The study's current state: its table, and the sidecar describing its chain.
fn current(store: &Store, graph: &crate::engine::Graph) -> Result<(StudyTable, Sidecar), CliError> {
    let tables: Vec<&str> = graph
        .nodes
        .iter()
        .filter(|n| n.stage.name() == crate::stages::table::TableStage::NAME)
        .map(|n| n.path.as_str())
        .collect();
    let [node] = tables[..] else {
        return Err(CliError::Usage(format!(
            "{}: regress needs exactly one study-table node, the graph has {}",
            graph.file.display(),
            tables.len()
        )));
    };
    let rec = store.actions.record_for_path(node).ok_or_else(|| {
        CliError::Usage(format!(
            "study-table node `{node}` has no result in store {}: run `dag run {}` first",
            store.root.display(),
            graph.file.display()
        ))
    })?;
    let out = store
        .actions
        .get(&rec.key)
        .and_then(|e| e.outputs.first().cloned())
        .ok_or_else(|| CliError::Usage(format!("`{node}`: its result was dropped")))?;
    let bytes = store
        .read_output(&out)
        .map_err(|e| CliError::Usage(format!("`{node}`: {e}")))?;
    let table =
        StudyTable::decode(&bytes).map_err(|e| CliError::Usage(format!("`{node}`: {e}")))?;
    let mut nodes = BTreeMap::new();
    let mut stack = vec![rec.clone()];
    while let Some(r) = stack.pop() {
        for p in r.inputs.iter().flat_map(|i| i.producers.iter()) {
            if nodes.contains_key(p) || p == node {
                continue;
            }
            if let Some(pr) = store.actions.record_for_path(p) {
                nodes.insert(p.clone(), stamp(&pr));
                stack.push(pr);
            }
        }
    }
    nodes.insert(node.to_string(), stamp(&rec));
    // The metrics lists are aligned with the designs, in the table's row order.
    let mut designs: Vec<u32> = Vec::new();
    for r in &table.rows {
        if !designs.contains(&r.design) {
            designs.push(r.design);
        }
    }
    let mut variants = BTreeMap::new();
    for i in &rec.inputs {
        if let Some(anchor) = i.name.strip_prefix("metrics_") {
            for (d, p) in designs.iter().zip(&i.producers) {
                variants.insert(format!("{d}/{anchor}"), p.clone());
            }
        }
    }
    Ok((
        table,
        Sidecar {
            key_version: KEY_VERSION,
            table_node: node.to_string(),
            variants,
            nodes,
        },
    ))
}

fn write_file(path: &Path, text: &str) -> Result<(), CliError> {
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| CliError::Usage(format!("{}: {e}", d.display())))?;
    }
    std::fs::write(path, text).map_err(|e| CliError::Usage(format!("{}: {e}", path.display())))
}

pub fn regress(a: RegressArgs) -> Result<i32, CliError> {
    let root = a.store.store.clone();
    let (graph, store) = super::graph_and_store(&a.graph, move || Store::open_reader(&root))?;
    let (table, now) = current(&store, &graph)?;
    let csv = metrics_csv(&table).map_err(|e| CliError::Usage(format!("metrics.csv: {e}")))?;
    if let Some(out) = &a.write_baseline {
        write_file(out, &csv)?;
        let side = sidecar_path(out);
        let text = serde_json::to_string_pretty(&now).map_err(anyhow::Error::from)? + "\n";
        write_file(&side, &text)?;
        emit(&format!(
            "wrote baseline {} ({} rows) and {} ({} nodes)\n",
            out.display(),
            table.rows.len(),
            side.display(),
            now.nodes.len()
        ));
        return Ok(exit::OK);
    }
    let baseline = a.baseline.as_ref().expect("clap requires one of the two");
    let tol = match &a.tolerances {
        Some(f) => {
            Tolerances::with_overrides(&f.display().to_string(), &read(f, "tolerances file")?)?
        }
        None => Tolerances::default(),
    };
    let name = baseline.display().to_string();
    let then_table = Table::parse(&name, &read(baseline, "baseline")?)?;
    let side = sidecar_path(baseline);
    let then: Sidecar = serde_json::from_str(&read(&side, "baseline sidecar")?)
        .map_err(|e| CliError::Usage(format!("baseline sidecar {}: {e}", side.display())))?;
    let now_table = Table::parse("the study's metrics.csv", &csv)?;
    let cmp = compare(&then_table, &now_table, &tol);
    let causes: BTreeMap<String, Vec<crate::stages::regress::Cause>> = cmp
        .moved
        .iter()
        .map(|r| {
            let v = format!("{}/{}", r.design, r.lap_anchor);
            let c = now
                .variants
                .get(&v)
                .map(|m| root_causes(&now.nodes, &then.nodes, m))
                .unwrap_or_default();
            (v, c)
        })
        .collect();
    let code = if cmp.regressed() {
        exit::FAILED
    } else {
        exit::OK
    };
    if a.json {
        emit_json(&json!({
            "baseline": name,
            "ok": !cmp.regressed(),
            "key_version": { "baseline": then.key_version, "current": KEY_VERSION },
            "comparison": cmp,
            "causes": causes.iter().map(|(v, cs)| (v.clone(), cs.iter().map(|c| json!({
                "node": c.node, "stage": c.stage, "changes": c.changes,
                "why": store.actions.record_for_path(&c.node).map(|r| r.why.iter().map(|w| w.to_string()).collect::<Vec<_>>()).unwrap_or_default(),
            })).collect::<Vec<_>>())).collect::<BTreeMap<_, _>>(),
        }));
        return Ok(code);
    }
    emit(&report(&store, &name, &then, &cmp, &causes));
    Ok(code)
}

fn report(
    store: &Store,
    name: &str,
    then: &Sidecar,
    cmp: &Comparison,
    causes: &BTreeMap<String, Vec<crate::stages::regress::Cause>>,
) -> String {
    let mut s = format!(
        "regress against {name}: {} rows compared, {} moved, {} missing here, {} not in the baseline: {}\n",
        cmp.rows_compared,
        cmp.moved.len(),
        cmp.missing_in_current.len(),
        cmp.missing_in_baseline.len(),
        if cmp.regressed() {
            "REGRESSED"
        } else {
            "within tolerance"
        }
    );
    if then.key_version != KEY_VERSION {
        s.push_str(&format!(
            "note: the baseline was made with KEY_VERSION {}, this dag uses {}: every key differs\n",
            then.key_version, KEY_VERSION
        ));
    }
    for c in &cmp.columns_missing_in_current {
        s.push_str(&format!("column {c}: in the baseline only\n"));
    }
    for c in &cmp.columns_missing_in_baseline {
        s.push_str(&format!("column {c}: not in the baseline\n"));
    }
    for (d, a) in &cmp.missing_in_current {
        s.push_str(&format!(
            "row design {d} {a}: in the baseline, missing from the study\n"
        ));
    }
    for (d, a) in &cmp.missing_in_baseline {
        s.push_str(&format!(
            "row design {d} {a}: in the study, not in the baseline\n"
        ));
    }
    for r in &cmp.moved {
        s.push_str(&format!("design {} {}:\n", r.design, r.lap_anchor));
        for m in &r.moved {
            let delta = m.delta.map(|d| format!("Δ {d:+.3}, ")).unwrap_or_default();
            s.push_str(&format!(
                "  {} {} → {} ({delta}tolerance {})\n",
                m.column,
                if m.baseline.is_empty() {
                    "(empty)"
                } else {
                    &m.baseline
                },
                if m.current.is_empty() {
                    "(empty)"
                } else {
                    &m.current
                },
                m.tolerance
            ));
        }
        let cs = &causes[&format!("{}/{}", r.design, r.lap_anchor)];
        if cs.is_empty() {
            s.push_str("  why: every node upstream has the baseline's key (the baseline file was edited, or the result is not deterministic)\n");
        }
        for c in cs {
            s.push_str(&format!("  why: {c}\n"));
            if let Some(rec) = store.actions.record_for_path(&c.node) {
                s.push_str(&format!(
                    "       explain {}: stage {} v{}, key {}, ran in {} because: {}\n",
                    c.node,
                    rec.stage,
                    rec.stage_version,
                    rec.key.short(),
                    rec.run_id,
                    rec.why
                        .iter()
                        .map(|w| w.to_string())
                        .collect::<Vec<_>>()
                        .join("; ")
                ));
            }
        }
    }
    s
}
