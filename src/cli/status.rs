//! `dag status`: fresh / dirty (with reasons) / pending, without running anything.
use super::args::StatusArgs;
use super::output::{emit, emit_json};
use super::{CliError, exit};
use crate::engine::Store;
use crate::engine::dirty::render;
use crate::engine::status::{NodeStatus, counts, plan};

pub fn status(a: StatusArgs) -> Result<i32, CliError> {
    let root = a.store.store.clone();
    let (graph, store) = super::graph_and_store(&a.graph, move || Store::open_reader(&root))?;
    let st = plan(&graph, &store.actions);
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
