//! `status`: what is fresh and what would run and why, computed without running anything.
use super::digest::Digest;
use super::dirty::DirtyReason;
use super::graph::{Graph, NodeId};
use super::key::KeyBuilder;
use super::schedule::dirty_reasons;
use super::store::actions::{ActionLog, OutRef};
use rayon::prelude::*;

/// Status of one node.
#[derive(Debug, Clone, PartialEq)]
pub enum NodeStatus {
    /// A cache entry matches: the next run reuses it.
    Fresh,
    /// Will run, for these reasons.
    Dirty(Vec<DirtyReason>),
    /// Waits on a dirty upstream node; runs unless that node reproduces identical bytes.
    Pending { upstream: String },
}

/// Levels with at least this many nodes are checked in parallel.
const PAR_MIN: usize = 2048;

/// Plans a run. Nodes are in topological order, so a node's producers are on lower levels
/// (level = longest producer chain); each level is checked in parallel (700k nodes).
pub fn plan(graph: &Graph, actions: &ActionLog) -> Vec<NodeStatus> {
    plan_with_outputs(graph, actions).0
}

/// [`plan`], with the cache entry outputs of every fresh node (to verify the requested ones,
/// which no consumer reads: see [`verify_requested`]).
pub fn plan_with_outputs<'a>(
    graph: &Graph,
    actions: &'a ActionLog,
) -> (Vec<NodeStatus>, Vec<Option<&'a [OutRef]>>) {
    let n = graph.nodes.len();
    let mut level = vec![0u32; n];
    for (i, node) in graph.nodes.iter().enumerate() {
        level[i] = node
            .inputs
            .iter()
            .flat_map(|b| b.sources.iter())
            .map(|&(p, _)| level[p] + 1)
            .max()
            .unwrap_or(0);
    }
    let levels = level.iter().max().map_or(0, |&m| m as usize + 1);
    let mut by_level: Vec<Vec<NodeId>> = vec![Vec::new(); levels];
    for (i, &l) in level.iter().enumerate() {
        by_level[l as usize].push(i);
    }
    drop(level);
    let mut outs: Vec<Option<&[OutRef]>> = vec![None; n];
    let mut st: Vec<Option<NodeStatus>> = vec![None; n];
    for ids in by_level {
        let check = |&i: &NodeId| check_node(graph, actions, &outs, &st, i);
        let done: Vec<(NodeStatus, Option<&[OutRef]>)> = if ids.len() >= PAR_MIN {
            ids.par_iter().map(check).collect()
        } else {
            ids.iter().map(check).collect()
        };
        for (&i, (s, o)) in ids.iter().zip(done) {
            st[i] = Some(s);
            outs[i] = o;
        }
    }
    let st = st
        .into_iter()
        .map(|s| s.expect("every node is on a level"))
        .collect();
    (st, outs)
}

/// Marks fresh requested nodes (nothing in the graph reads them) whose outputs fail
/// `verify` as dirty with [`DirtyReason::CacheCorrupt`]: a run would recompute them.
pub fn verify_requested(
    graph: &Graph,
    st: &mut [NodeStatus],
    outs: &[Option<&[OutRef]>],
    verify: impl Fn(&[OutRef]) -> Result<(), String>,
) {
    for (i, s) in st.iter_mut().enumerate() {
        if !matches!(s, NodeStatus::Fresh) || !graph.dependants[i].is_empty() {
            continue;
        }
        if let Some(o) = outs[i]
            && let Err(detail) = verify(o)
        {
            *s = NodeStatus::Dirty(vec![DirtyReason::CacheCorrupt { detail }]);
        }
    }
}

/// Status of node `i` (and its outputs when fresh), its producers being decided.
fn check_node<'a>(
    graph: &Graph,
    actions: &'a ActionLog,
    outs: &[Option<&'a [OutRef]>],
    st: &[Option<NodeStatus>],
    i: NodeId,
) -> (NodeStatus, Option<&'a [OutRef]>) {
    let node = &graph.nodes[i];
    let blocked = node
        .inputs
        .iter()
        .flat_map(|b| b.sources.iter())
        .find(|(p, _)| outs[*p].is_none());
    if let Some(&(p, _)) = blocked {
        let upstream = match &st[p] {
            Some(NodeStatus::Pending { upstream }) => upstream.clone(),
            _ => graph.nodes[p].path.clone(),
        };
        return (NodeStatus::Pending { upstream }, None);
    }
    let out = |p: NodeId, o: usize| outs[p].expect("fresh")[o].digest;
    let mut kb = KeyBuilder::new(
        node.stage.name(),
        node.stage.version(),
        &node.params_bytes,
        node.inputs.len(),
    );
    for b in &node.inputs {
        kb.input(&b.name, b.sources.iter().map(|&(p, o)| out(p, o)));
    }
    let key = kb.finish();
    match actions.get(&key) {
        Some(e) => (NodeStatus::Fresh, Some(&e.outputs)),
        None => {
            let digests: Vec<Vec<Digest>> = node
                .inputs
                .iter()
                .map(|b| b.sources.iter().map(|&(p, o)| out(p, o)).collect())
                .collect();
            let why = dirty_reasons(graph, actions, i, &key, &digests);
            (NodeStatus::Dirty(why), None)
        }
    }
}

/// Node ids by status kind: (fresh, dirty, pending).
pub fn counts(st: &[NodeStatus]) -> (usize, usize, usize) {
    let mut c = (0, 0, 0);
    for s in st {
        match s {
            NodeStatus::Fresh => c.0 += 1,
            NodeStatus::Dirty(_) => c.1 += 1,
            NodeStatus::Pending { .. } => c.2 += 1,
        }
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::schedule::{Quiet, RunOptions, run};
    use crate::engine::store::Store;
    use std::sync::atomic::AtomicBool;

    fn graph(root_text: &str, designs: usize) -> Graph {
        let src = format!(
            "[[node]]\npath = \"root\"\nstage = \"text\"\nparams = {{ text = \"{root_text}\" }}\n\n\
             [[node]]\npath = \"d-{{d}}/a\"\nstage = \"fold\"\nfor = {{ d = {{ range = [0, {designs}] }} }}\n\
             params = {{ index = \"{{d}}\" }}\ninputs = {{ in = \"root\" }}\n\n\
             [[node]]\npath = \"d-{{d}}/b\"\nstage = \"fold\"\nfor = {{ d = {{ range = [0, {designs}] }} }}\n\
             params = {{ index = \"{{d}}\" }}\ninputs = {{ in = \"d-{{d}}/a\" }}\n"
        );
        let reg = crate::engine::builtin::registry();
        Graph::parse(std::path::Path::new("t.toml"), &src, &reg).expect("valid graph")
    }

    /// Levels wider than `PAR_MIN` take the parallel path; the result must be the
    /// sequential one: all fresh after a run, then root dirty and everything else pending on it.
    #[test]
    fn wide_levels_plan_like_a_forward_pass() {
        let designs = PAR_MIN + 100;
        let dir = tempfile::tempdir().unwrap();
        let g = graph("r1", designs);
        let mut store = Store::open_writer(dir.path(), false, false).unwrap();
        let opts = RunOptions {
            jobs: 2,
            force: Vec::new(),
        };
        let rep = run(&g, &mut store, &opts, &AtomicBool::new(false), &Quiet);
        assert!(rep.record.failed.is_empty());
        assert_eq!(counts(&plan(&g, &store.actions)), (2 * designs + 1, 0, 0));
        let g2 = graph("r2", designs);
        let st = plan(&g2, &store.actions);
        assert_eq!(counts(&st), (0, 1, 2 * designs));
        assert!(matches!(&st[0], NodeStatus::Dirty(_)));
        assert!(
            st[1..]
                .iter()
                .all(|s| matches!(s, NodeStatus::Pending { upstream } if upstream == "root"))
        );
    }
}
