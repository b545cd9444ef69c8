//! Graph files (`graphs/*.toml`) and the validated, expanded graph they describe.
//!
//! ```toml
//! [graph]
//! name = "demo"
//!
//! [vars]                                  # named fan-out lists
//! d = { range = [0, 1000] }               # 0, 1, ..., 999
//! anchor = ["forward", "aft"]
//!
//! [defaults.fold]                         # params beneath every node of stage `fold`
//! salt = 1
//!
//! [[node]]                                # one node ...
//! path = "table"
//! stage = "text"
//! params = { text = "hello" }
//!
//! [[node]]                                # ... or a template: one node per instance of the
//! path = "design-{d:04}/{anchor}/s1"      # cross product of the `for` lists
//! stage = "fold"
//! for = ["d", "anchor"]                   # or inline: for = { d = { range = [0, 3] } }
//! params = { index = "{d}" }              # a lone placeholder keeps its type (integer)
//! inputs = { prev = "table" }             # "node", "node:output", ["a", "b"], or a glob "seed-*"
//!
//! [[override]]                            # per-instance overrides, by glob on the path
//! match = "design-0007/*/s1"
//! params = { salt = 2 }
//! ```
//! Refused before anything runs, with file, line, node and param: TOML errors, unknown
//! stage kinds, unknown/missing inputs, references to missing nodes, wrong artifact types,
//! params the stage rejects (a NaN or infinite float among them), duplicate paths, bad
//! templates, cycles (every node on them), files that are not UTF-8 or declare no node,
//! node paths that are empty, absolute, hold a NUL or a `.`/`..`/empty component, and
//! graphs (or fan-out lists) larger than `[graph] max_nodes` (default 2,000,000; counts
//! are computed with checked arithmetic before anything is allocated).
mod bind;
pub mod error;
mod file;
mod parser;
mod path_index;
pub mod template;

use super::params::Params;
use super::resources::Resources;
use super::settings::Sources;
use super::stage::{OutputSpec, Registry, Stage};
pub use error::{GraphError, GraphErrorKind};
use path_index::PathIndex;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Index of a node in [`Graph::nodes`].
pub type NodeId = usize;

/// An input slot bound to producers' outputs.
#[derive(Debug, Clone)]
pub struct BoundInput {
    pub name: String,
    /// (producer node, index of its output), in order.
    pub sources: Vec<(NodeId, usize)>,
}

/// One expanded, validated node.
pub struct Node {
    pub path: String,
    pub stage: Arc<dyn Stage>,
    /// Canonical bytes ([`Params::canonical_bytes`]) of the node's **effective settings**
    /// ([`Stage::resolve`]: code defaults merged with the graph's values): hashed into every
    /// key computation, and the only copy of the params kept (see [`Node::params`]).
    pub params_bytes: Box<[u8]>,
    /// Which settings the graph file gave (the rest are code defaults); shared per fan-out.
    pub sources: Arc<Sources>,
    /// Run resources (timeout, cpus, memory, cluster time): not in the key.
    pub resources: Arc<Resources>,
    /// Bound inputs in the stage's declared order.
    pub inputs: Vec<BoundInput>,
    /// Declared outputs, shared by all nodes whose stage declares the same list.
    pub outputs: Arc<[OutputSpec]>,
    /// Line of the `[[node]]` declaration.
    pub line: usize,
}

impl Node {
    /// The node's effective settings, decoded from [`Node::params_bytes`] (a decoded `Params` per node
    /// cost ~640 bytes at rest; nodes that run or are explained decode them when needed).
    pub fn params(&self) -> Params {
        postcard::from_bytes(&self.params_bytes).expect("canonical params bytes decode")
    }
}

/// A validated graph: nodes in topological order (producers before consumers).
pub struct Graph {
    pub file: PathBuf,
    pub name: String,
    /// `[graph] description`, if given.
    pub description: Option<String>,
    pub nodes: Vec<Node>,
    by_path: PathIndex,
    /// For each node, the nodes that consume one of its outputs (deduplicated).
    pub dependants: Vec<Vec<NodeId>>,
}

impl Graph {
    /// Reads, expands and validates a graph file.
    pub fn load(path: &Path, registry: &Registry) -> Result<Graph, GraphError> {
        let err = |line, kind| GraphError {
            file: path.to_path_buf(),
            line,
            node: None,
            param: None,
            kind,
        };
        let bytes = std::fs::read(path).map_err(|e| err(0, GraphErrorKind::Io(e.to_string())))?;
        let src = String::from_utf8(bytes).map_err(|e| {
            let offset = e.utf8_error().valid_up_to();
            err(
                error::line_of_bytes(e.as_bytes(), offset),
                GraphErrorKind::NotUtf8 { offset },
            )
        })?;
        Graph::parse(path, &src, registry)
    }

    /// Expands and validates graph source text (`path` is used in messages); the phases
    /// are the methods of the private `parser::Parser` (see `src/engine/graph/parser.rs`).
    pub fn parse(path: &Path, src: &str, registry: &Registry) -> Result<Graph, GraphError> {
        parser::Parser::new(path, src, registry)?.parse()
    }

    /// Renumbers nodes into topological order and builds the dependant lists.
    fn reorder(
        path: &Path,
        meta: file::GraphMeta,
        nodes: Vec<Node>,
        mut by_path: PathIndex,
        order: Vec<NodeId>,
        consumers: Vec<Vec<NodeId>>,
    ) -> Graph {
        // Declaration order is usually topological already: then nothing moves, and the
        // dependants are Kahn's consumer lists (ascending) without repeats.
        let identity = order.iter().enumerate().all(|(new, &old)| new == old);
        let (out, dependants) = if identity {
            let mut dependants = consumers;
            for d in &mut dependants {
                d.dedup();
            }
            (nodes, dependants)
        } else {
            drop(consumers);
            let mut new_id = vec![0usize; nodes.len()];
            for (new, &old) in order.iter().enumerate() {
                new_id[old] = new;
            }
            let mut slots: Vec<Option<Node>> = nodes.into_iter().map(Some).collect();
            let mut out: Vec<Node> = Vec::with_capacity(slots.len());
            for &old in &order {
                let mut n = slots[old].take().expect("each node once");
                for b in &mut n.inputs {
                    for s in &mut b.sources {
                        s.0 = new_id[s.0];
                    }
                }
                out.push(n);
            }
            by_path.renumber(&new_id);
            let mut dependants = vec![Vec::new(); out.len()];
            for (i, n) in out.iter().enumerate() {
                for b in &n.inputs {
                    for &(p, _) in &b.sources {
                        if dependants[p].last() != Some(&i) {
                            dependants[p].push(i);
                        }
                    }
                }
            }
            for d in &mut dependants {
                d.sort_unstable();
                d.dedup();
            }
            (out, dependants)
        };
        let gname = meta.name.unwrap_or_else(|| {
            path.file_stem()
                .map(|s| s.to_string_lossy().to_string())
                .unwrap_or_else(|| "graph".into())
        });
        Graph {
            file: path.to_path_buf(),
            name: gname,
            description: meta.description,
            nodes: out,
            by_path,
            dependants,
        }
    }

    /// The node with this path.
    pub fn node(&self, path: &str) -> Option<NodeId> {
        self.by_path.get(path, |i| &self.nodes[i].path)
    }

    /// Every node downstream of `start` (inclusive), sorted.
    pub fn downstream(&self, start: &[NodeId]) -> Vec<NodeId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = start.to_vec();
        while let Some(n) = stack.pop() {
            if std::mem::replace(&mut seen[n], true) {
                continue;
            }
            stack.extend(self.dependants[n].iter().copied());
        }
        (0..self.nodes.len()).filter(|&i| seen[i]).collect()
    }
}
