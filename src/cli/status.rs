//! `dag status`: fresh / dirty (with reasons) / pending, without running anything.
use super::args::StatusArgs;
use super::output::{emit, emit_json};
use super::{CliError, exit};
use crate::engine::dirty::render;
use crate::engine::status::{NodeStatus, counts, plan_with_outputs, verify_requested};
use crate::engine::{Graph, Store};

/// Loads the graph, opens the store read-only (warning when it does not exist) and plans,
/// verifying the requested nodes' outputs. Writes nothing.
pub(super) fn planned(
    graph: &std::path::Path,
    store: &std::path::Path,
) -> Result<(Graph, Store, Vec<NodeStatus>), CliError> {
    let root = store.to_path_buf();
    let (graph, (store, missing)) =
        super::graph_and_store(graph, move || Store::open_reader_or_empty(&root))?;
    if missing {
        eprintln!(
            "dag: warning: store {} does not exist (check --store / DAG_STORE); every node is reported as never run",
            store.root.display()
        );
    }
    for w in &store.actions.load_warnings {
        eprintln!("dag: warning: {w}");
    }
    let (mut st, outs) = plan_with_outputs(&graph, &store.actions);
    verify_requested(&graph, &mut st, &outs, |o| store.verify_outputs(o));
    drop(outs);
    Ok((graph, store, st))
}

pub fn status(a: StatusArgs) -> Result<i32, CliError> {
    let (graph, store, st) = planned(&a.graph, &a.store.store)?;
    let (fresh, dirty, pending) = counts(&st);
    if a.json {
        let mut d = Vec::new();
        let mut p = Vec::new();
        let mut f = Vec::new();
        for (i, s) in st.iter().enumerate() {
            let path = &graph.nodes[i].path;
            match s {
                NodeStatus::Fresh => f.push(serde_json::json!(path)),
                NodeStatus::Dirty(why) => d.push(serde_json::json!({
                    "path": path,
                    "why": why.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
                })),
                NodeStatus::Pending { upstream } => {
                    p.push(serde_json::json!({ "path": path, "upstream": upstream }))
                }
            }
        }
        emit_json(&serde_json::json!({
            "graph": graph.file.display().to_string(),
            "nodes": st.len(),
            "fresh": fresh,
            "fresh_nodes": f,
            "dirty": d,
            "pending": p,
        }));
    } else {
        let mut s = String::new();
        for (i, x) in st.iter().enumerate() {
            let path = &graph.nodes[i].path;
            match x {
                NodeStatus::Fresh if a.verbose => s.push_str(&format!("fresh    {path}\n")),
                NodeStatus::Fresh => {}
                NodeStatus::Dirty(why) => {
                    s.push_str(&format!("dirty    {path}: {}\n", render(why)))
                }
                NodeStatus::Pending { upstream } => {
                    s.push_str(&format!("pending  {path} (after {upstream})\n"))
                }
            }
        }
        s.push_str(&format!(
            "{}: {} nodes, {fresh} fresh, {dirty} dirty, {pending} pending\n",
            graph.name,
            st.len()
        ));
        emit(&s);
    }
    super::skip_drop((graph, store, st));
    Ok(exit::OK)
}

/// `dag run --dry-run`: what a run would execute, from the plan; opens the store read-only
/// and writes nothing (so it works on a read-only store).
pub fn dry_run(
    graph: &std::path::Path,
    store: &std::path::Path,
    json: bool,
    verbose: bool,
) -> Result<i32, CliError> {
    let (graph, store, st) = planned(graph, store)?;
    let (fresh, dirty, pending) = counts(&st);
    if json {
        let mut would = Vec::new();
        let mut p = Vec::new();
        for (i, s) in st.iter().enumerate() {
            let path = &graph.nodes[i].path;
            match s {
                NodeStatus::Fresh => {}
                NodeStatus::Dirty(why) => would.push(serde_json::json!({
                    "path": path,
                    "why": why.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
                })),
                NodeStatus::Pending { upstream } => {
                    p.push(serde_json::json!({ "path": path, "upstream": upstream }))
                }
            }
        }
        emit_json(&serde_json::json!({
            "dry_run": true,
            "graph": graph.file.display().to_string(),
            "would_run": would,
            "pending": p,
            "cached": fresh,
        }));
    } else {
        let mut s = String::new();
        for (i, x) in st.iter().enumerate() {
            let path = &graph.nodes[i].path;
            match x {
                NodeStatus::Dirty(why) if verbose => {
                    s.push_str(&format!("would run  {path}: {}\n", render(why)))
                }
                NodeStatus::Dirty(_) => s.push_str(&format!("would run  {path}\n")),
                NodeStatus::Pending { upstream } => s.push_str(&format!(
                    "maybe      {path} (runs unless {upstream} reproduces its output)\n"
                )),
                NodeStatus::Fresh => {}
            }
        }
        s.push_str(&format!(
            "{}: dry run, nothing written: {dirty} would run, {pending} more may run, {fresh} cached\n",
            graph.name
        ));
        emit(&s);
    }
    super::skip_drop((graph, store, st));
    Ok(exit::OK)
}
