//! `status`: what is fresh and what would run and why, computed without running anything.
use super::dirty::DirtyReason;
use super::graph::Graph;
use super::key::{KeyInputs, node_key};
use super::schedule::dirty_reasons;
use super::store::actions::{ActionLog, OutRef};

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

/// Plans a run: nodes are in topological order, so one forward pass suffices.
pub fn plan(graph: &Graph, actions: &ActionLog) -> Vec<NodeStatus> {
    let n = graph.nodes.len();
    let mut outs: Vec<Option<Box<[OutRef]>>> = vec![None; n];
    let mut st: Vec<NodeStatus> = Vec::with_capacity(n);
    for i in 0..n {
        let node = &graph.nodes[i];
        let blocked = node
            .inputs
            .iter()
            .flat_map(|b| b.sources.iter())
            .find(|(p, _)| outs[*p].is_none());
        if let Some(&(p, _)) = blocked {
            let upstream = match &st[p] {
                NodeStatus::Pending { upstream } => upstream.clone(),
                _ => graph.nodes[p].path.clone(),
            };
            st.push(NodeStatus::Pending { upstream });
            continue;
        }
        let digests: Vec<Vec<super::digest::Digest>> = node
            .inputs
            .iter()
            .map(|b| {
                b.sources
                    .iter()
                    .map(|&(p, o)| outs[p].as_ref().expect("fresh")[o].digest)
                    .collect()
            })
            .collect();
        let named: Vec<(&str, Vec<super::digest::Digest>)> = node
            .inputs
            .iter()
            .zip(&digests)
            .map(|(b, d)| (b.name.as_str(), d.clone()))
            .collect();
        let key = node_key(&KeyInputs {
            stage: node.stage.name(),
            stage_version: node.stage.version(),
            params_bytes: &node.params_bytes,
            inputs: &named,
        });
        match actions.get(&key) {
            Some(e) => {
                outs[i] = Some(e.outputs.clone());
                st.push(NodeStatus::Fresh);
            }
            None => st.push(NodeStatus::Dirty(dirty_reasons(
                graph, actions, i, &key, &digests,
            ))),
        }
    }
    st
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
