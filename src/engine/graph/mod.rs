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
//! params the stage rejects, duplicate paths, bad templates, cycles (every node on them).
pub mod error;
mod file;
mod path_index;
pub mod template;

use super::fasthash::FastMap;
use super::params::{ParamValue, Params};
use super::resources::Resources;
use super::settings::{Sources, given_sources};
use super::stage::{ANY, InputSpec, OutputSpec, Registry, Stage};
use error::LineIndex;
pub use error::{GraphError, GraphErrorKind};
use file::{ForDecl, GraphFile, InputDecl, ListDecl};
use path_index::PathIndex;
use petgraph::graph::{DiGraph, NodeIndex};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use template::{Binding, glob_match, interpolate, interpolate_param};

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

/// What all instances of one `[[node]]` declaration share (kept once, not per node).
struct Decl {
    stage: Arc<dyn Stage>,
    /// Fan-out lists of the `for`, in order.
    lists: Vec<(String, Vec<toml::Value>)>,
    /// Param name -> line (defaults and the node's own params), for errors.
    param_lines: BTreeMap<String, usize>,
    input_names: Vec<String>,
    input_lines: Vec<usize>,
    line: usize,
}

/// A bound input source whose producer is declared later: its output is resolved once
/// every node's outputs are known.
struct Deferred {
    node: NodeId,
    input: usize,
    source: usize,
    out_name: Option<String>,
    ty: String,
    line: usize,
}

impl Graph {
    /// Reads, expands and validates a graph file.
    pub fn load(path: &Path, registry: &Registry) -> Result<Graph, GraphError> {
        let src = std::fs::read_to_string(path).map_err(|e| GraphError {
            file: path.to_path_buf(),
            line: 0,
            node: None,
            param: None,
            kind: GraphErrorKind::Io(e.to_string()),
        })?;
        Graph::parse(path, &src, registry)
    }

    /// Expands and validates graph source text (`path` is used in messages).
    pub fn parse(path: &Path, src: &str, registry: &Registry) -> Result<Graph, GraphError> {
        let err = |line: usize, node: Option<&str>, param: Option<&str>, kind| GraphError {
            file: path.to_path_buf(),
            line,
            node: node.map(str::to_string),
            param: param.map(str::to_string),
            kind,
        };
        let lines = LineIndex::new(src);
        let line_of = |_: &str, offset: usize| lines.of(offset);
        let gf: GraphFile = toml::from_str(src).map_err(|e| {
            let line = e.span().map(|s| line_of(src, s.start)).unwrap_or(0);
            err(
                line,
                None,
                None,
                GraphErrorKind::Parse(e.message().to_string()),
            )
        })?;

        // `[defaults.<stage>]` must name a stage kind (a typo would silently do nothing).
        for (stage_name, defs) in &gf.defaults {
            if registry.get(stage_name).is_none() {
                let line = defs
                    .values()
                    .map(|v| line_of(src, v.span().start))
                    .min()
                    .unwrap_or(0);
                return Err(err(
                    line,
                    None,
                    None,
                    GraphErrorKind::UnknownStage {
                        stage: stage_name.clone(),
                        known: registry.names().map(str::to_string).collect(),
                    },
                ));
            }
        }

        // `[resources.<stage>]` likewise.
        for (stage_name, t) in &gf.resources {
            if registry.get(stage_name).is_none() {
                return Err(err(
                    line_of(src, t.span().start),
                    None,
                    None,
                    GraphErrorKind::UnknownStage {
                        stage: stage_name.clone(),
                        known: registry.names().map(str::to_string).collect(),
                    },
                ));
            }
        }

        // Named lists.
        let mut vars: BTreeMap<String, Vec<toml::Value>> = BTreeMap::new();
        for (name, decl) in &gf.vars {
            let line = line_of(src, decl.span().start);
            let list = expand_list(decl.get_ref()).map_err(|e| {
                err(
                    line,
                    None,
                    None,
                    GraphErrorKind::BadTemplate(format!("var {name}: {e}")),
                )
            })?;
            vars.insert(name.clone(), list);
        }

        // Declarations.
        let mut decls: Vec<Decl> = Vec::with_capacity(gf.node.len());
        for decl in &gf.node {
            let line = line_of(src, decl.span().start);
            let d = decl.get_ref();
            let stage_name = d.stage.get_ref();
            let stage = registry.get(stage_name).cloned().ok_or_else(|| {
                err(
                    line_of(src, d.stage.span().start),
                    Some(d.path.get_ref()),
                    None,
                    GraphErrorKind::UnknownStage {
                        stage: stage_name.clone(),
                        known: registry.names().map(str::to_string).collect(),
                    },
                )
            })?;
            let lists: Vec<(String, Vec<toml::Value>)> = match d.for_.as_ref().map(|f| f.get_ref())
            {
                None => Vec::new(),
                Some(ForDecl::Names(names)) => names
                    .iter()
                    .map(|n| {
                        vars.get(n).map(|l| (n.clone(), l.clone())).ok_or_else(|| {
                            err(
                                line,
                                Some(d.path.get_ref()),
                                None,
                                GraphErrorKind::BadTemplate(format!(
                                    "`for` names `{n}`, which is not in [vars] (have: {})",
                                    vars.keys().cloned().collect::<Vec<_>>().join(", ")
                                )),
                            )
                        })
                    })
                    .collect::<Result<_, _>>()?,
                Some(ForDecl::Inline(m)) => m
                    .iter()
                    .map(|(n, l)| {
                        expand_list(l).map(|v| (n.clone(), v)).map_err(|e| {
                            err(
                                line,
                                Some(d.path.get_ref()),
                                None,
                                GraphErrorKind::BadTemplate(format!("for.{n}: {e}")),
                            )
                        })
                    })
                    .collect::<Result<_, _>>()?,
            };
            let mut param_lines: BTreeMap<String, usize> = BTreeMap::new();
            for (k, v) in gf.defaults.get(stage_name).into_iter().flatten() {
                param_lines.insert(k.clone(), line_of(src, v.span().start));
            }
            for (k, v) in &d.params {
                param_lines.insert(k.clone(), line_of(src, v.span().start));
            }
            decls.push(Decl {
                stage,
                lists,
                param_lines,
                input_names: d.inputs.keys().cloned().collect(),
                input_lines: d
                    .inputs
                    .values()
                    .map(|v| line_of(src, v.span().start))
                    .collect(),
                line,
            });
        }
        let tmpl_err = |d: &file::NodeDecl, line: usize, e: String| {
            err(
                line,
                Some(d.path.get_ref()),
                None,
                GraphErrorKind::BadTemplate(e),
            )
        };

        // Pass 1: every node's path (only), so overrides and references can be resolved
        // before any node is built.
        let total: usize = decls
            .iter()
            .map(|d| CrossProduct::new(&d.lists).len())
            .sum();
        let mut paths: Vec<String> = Vec::with_capacity(total);
        let mut decl_of: Vec<u32> = Vec::with_capacity(total);
        for (di, (decl, d)) in decls.iter().zip(&gf.node).enumerate() {
            let d = d.get_ref();
            for binding in CrossProduct::new(&decl.lists) {
                paths.push(
                    interpolate(d.path.get_ref(), &binding)
                        .map_err(|e| tmpl_err(d, decl.line, e))?,
                );
                decl_of.push(di as u32);
            }
        }

        // Paths must be unique.
        let index = PathIndex::build(&paths).map_err(|(later, first)| {
            err(
                decls[decl_of[later] as usize].line,
                Some(&paths[later]),
                None,
                GraphErrorKind::DuplicatePath {
                    first_line: decls[decl_of[first] as usize].line,
                },
            )
        })?;
        drop(decl_of);

        // Overrides: which apply to which node, in file order.
        let mut sorted_paths: Option<Vec<(&str, NodeId)>> = None;
        let mut node_overrides: FastMap<NodeId, Vec<usize>> = FastMap::default();
        for (k, o) in gf.overrides.iter().enumerate() {
            let line = line_of(src, o.span().start);
            let od = o.get_ref();
            let hits: Vec<NodeId> = if od.pattern.contains('*') {
                let sp = sorted_paths.get_or_insert_with(|| sorted(&paths));
                sp.iter()
                    .filter(|(p, _)| glob_match(&od.pattern, p))
                    .map(|(_, i)| *i)
                    .collect()
            } else {
                index.get(&od.pattern, |i| &paths[i]).into_iter().collect()
            };
            if hits.is_empty() {
                return Err(err(
                    line,
                    None,
                    None,
                    GraphErrorKind::OverrideMatchesNothing {
                        pattern: od.pattern.clone(),
                    },
                ));
            }
            for i in hits {
                node_overrides.entry(i).or_default().push(k);
            }
        }

        // Pass 2: params (checked, then kept as bytes only), outputs and inputs per node.
        let mut nodes: Vec<Node> = Vec::with_capacity(total);
        let mut outputs_seen: HashSet<Arc<[OutputSpec]>> = HashSet::new();
        let mut sources_seen: HashSet<Arc<Sources>> = HashSet::new();
        let mut resources_seen: HashMap<String, Arc<Resources>> = HashMap::new();
        let no_resources = Arc::new(Resources::default());
        type Resolved = Result<Params, super::stage::ParamError>;
        let mut resolved_memo: HashMap<(String, Vec<u8>), Resolved> = HashMap::new();
        let mut bind = Binder {
            paths: &paths,
            index: &index,
            sorted_paths,
            glob_cache: HashMap::new(),
            deferred: Vec::new(),
        };
        let mut first_bind_err: Option<GraphError> = None;
        let mut i: NodeId = 0;
        for (decl, d) in decls.iter().zip(&gf.node) {
            let d = d.get_ref();
            let defaults = gf.defaults.get(d.stage.get_ref());
            for binding in CrossProduct::new(&decl.lists) {
                let terr = |e| tmpl_err(d, decl.line, e);
                let mut params = Params::default();
                for (k, v) in defaults.into_iter().flatten().chain(&d.params) {
                    params.0.insert(
                        k.clone(),
                        interpolate_param(v.get_ref(), &binding).map_err(terr)?,
                    );
                }
                let ovs = node_overrides.get(&i).map(Vec::as_slice).unwrap_or(&[]);
                for &k in ovs {
                    for (name, v) in &gf.overrides[k].get_ref().params {
                        params
                            .0
                            .insert(name.clone(), ParamValue::from_toml(v.get_ref()));
                    }
                }
                // Effective settings (code defaults + given), memoised: a fan-out gives most
                // of its nodes the same params, and resolving costs a serde round trip.
                let given_bytes = params.canonical_bytes();
                let memo_key = (decl.stage.name().to_string(), given_bytes);
                let resolved = match resolved_memo.get(&memo_key) {
                    Some(r) => r.clone(),
                    None => {
                        let r = decl
                            .stage
                            .resolve(&params)
                            .map_err(|pe| (pe, memo_key.1.clone()));
                        resolved_memo.insert(memo_key.clone(), r.clone().map_err(|(pe, _)| pe));
                        r.map_err(|(pe, _)| pe)
                    }
                };
                let effective = match resolved {
                    Ok(e) => e,
                    Err(pe) => {
                        let top = pe.param.split('.').next().unwrap_or("");
                        let line = ovs
                            .iter()
                            .rev()
                            .find_map(|&k| gf.overrides[k].get_ref().params.get(top))
                            .map(|v| line_of(src, v.span().start))
                            .or_else(|| decl.param_lines.get(top).copied())
                            .unwrap_or(decl.line);
                        return Err(err(
                            line,
                            Some(&paths[i]),
                            (!pe.param.is_empty()).then_some(pe.param.as_str()),
                            GraphErrorKind::BadParam { reason: pe.reason },
                        ));
                    }
                };
                let from_defaults: Vec<&str> = defaults
                    .into_iter()
                    .flatten()
                    .map(|(k, _)| k.as_str())
                    .filter(|k| {
                        !d.params.contains_key(*k)
                            && !ovs
                                .iter()
                                .any(|&o| gf.overrides[o].get_ref().params.contains_key(*k))
                    })
                    .collect();
                let src_list = given_sources(&params, &from_defaults);
                let sources = match sources_seen.get(src_list.as_slice()) {
                    Some(s) => s.clone(),
                    None => {
                        let s: Arc<Sources> = src_list.into();
                        sources_seen.insert(s.clone());
                        s
                    }
                };
                let params = effective;
                // Run resources: `[resources.<stage>]`, then the node's, then overrides'.
                let mut res_table = toml::Table::new();
                let mut res_line = decl.line;
                let layers = gf
                    .resources
                    .get(d.stage.get_ref())
                    .into_iter()
                    .chain(d.resources.as_ref())
                    .chain(
                        ovs.iter()
                            .filter_map(|&k| gf.overrides[k].get_ref().resources.as_ref()),
                    );
                for t in layers {
                    res_line = line_of(src, t.span().start);
                    for (k, v) in t.get_ref() {
                        res_table.insert(k.clone(), v.clone());
                    }
                }
                let res_text = if res_table.is_empty() {
                    String::new()
                } else {
                    res_table.to_string()
                };
                let resources = match resources_seen.get(&res_text) {
                    _ if res_text.is_empty() => no_resources.clone(),
                    Some(r) => r.clone(),
                    None => {
                        let r: Resources = toml::Value::Table(res_table)
                            .try_into()
                            .map_err(|e: toml::de::Error| {
                                let pe =
                                    super::stage::ParamError::from_serde(e.message().to_string());
                                (
                                    format!("resources.{}", pe.param)
                                        .trim_end_matches('.')
                                        .to_string(),
                                    pe.reason,
                                )
                            })
                            .and_then(|r: Resources| {
                                r.validate()
                                    .map(|_| r)
                                    .map_err(|(f, why)| (format!("resources.{f}"), why))
                            })
                            .map_err(|(param, reason)| {
                                err(
                                    res_line,
                                    Some(&paths[i]),
                                    Some(&param),
                                    GraphErrorKind::BadParam { reason },
                                )
                            })?;
                        let r = Arc::new(r);
                        resources_seen.insert(res_text, r.clone());
                        r
                    }
                };
                let refs: Vec<InputDecl> = d
                    .inputs
                    .values()
                    .map(|v| match v.get_ref() {
                        InputDecl::One(s) => interpolate(s, &binding).map(InputDecl::One),
                        InputDecl::Many(list) => list
                            .iter()
                            .map(|s| interpolate(s, &binding))
                            .collect::<Result<_, _>>()
                            .map(InputDecl::Many),
                    })
                    .collect::<Result<_, _>>()
                    .map_err(terr)?;
                let outs = decl.stage.outputs(&params);
                let outputs = match outputs_seen.get(outs.as_slice()) {
                    Some(o) => o.clone(),
                    None => {
                        let o: Arc<[OutputSpec]> = outs.into();
                        outputs_seen.insert(o.clone());
                        o
                    }
                };
                let inputs = if first_bind_err.is_none() {
                    let specs = decl.stage.inputs(&params);
                    bind.bind(&err, &nodes, i, decl, &specs, &refs)
                        .unwrap_or_else(|e| {
                            first_bind_err = Some(e);
                            Vec::new()
                        })
                } else {
                    Vec::new()
                };
                nodes.push(Node {
                    path: String::new(),
                    stage: decl.stage.clone(),
                    params_bytes: params.canonical_bytes().into_boxed_slice(),
                    sources,
                    resources,
                    inputs,
                    outputs,
                    line: decl.line,
                });
                i += 1;
            }
        }
        if let Some(e) = first_bind_err {
            return Err(e);
        }
        // Sources whose producer was declared after the consumer.
        for df in std::mem::take(&mut bind.deferred) {
            let p = nodes[df.node].inputs[df.input].sources[df.source].0;
            let name = nodes[df.node].inputs[df.input].name.clone();
            let oi = resolve_output(
                &err,
                &paths,
                &nodes[p].outputs,
                p,
                df.node,
                &name,
                df.out_name.as_deref(),
                &df.ty,
                df.line,
            )?;
            nodes[df.node].inputs[df.input].sources[df.source].1 = oi;
        }
        drop(bind);
        for (n, p) in nodes.iter_mut().zip(paths) {
            n.path = p;
        }

        // Topological order; on a cycle, petgraph's Tarjan SCC names every node on it.
        let (order, consumers) = match kahn(&nodes) {
            Some(o) => o,
            None => {
                let mut pg: DiGraph<(), ()> = DiGraph::with_capacity(nodes.len(), nodes.len());
                for _ in 0..nodes.len() {
                    pg.add_node(());
                }
                for (i, n) in nodes.iter().enumerate() {
                    for b in &n.inputs {
                        for &(p, _) in &b.sources {
                            pg.add_edge(NodeIndex::new(p), NodeIndex::new(i), ());
                        }
                    }
                }
                let sccs = petgraph::algo::tarjan_scc(&pg);
                let cyc = sccs
                    .into_iter()
                    .find(|c| c.len() > 1 || pg.contains_edge(c[0], c[0]))
                    .expect("no topological order so a cycle exists");
                let mut ids: Vec<NodeId> = cyc.iter().map(|n| n.index()).collect();
                ids.sort_by_key(|&i| (nodes[i].line, nodes[i].path.clone()));
                let ordered = order_cycle(&ids, &nodes);
                let names = ordered.iter().map(|&i| nodes[i].path.clone()).collect();
                return Err(err(
                    nodes[ordered[0]].line,
                    None,
                    None,
                    GraphErrorKind::Cycle(names),
                ));
            }
        };
        Ok(Graph::reorder(
            path, gf.graph, nodes, index, order, consumers,
        ))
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

/// Topological order that keeps declaration order where the edges allow (Kahn, FIFO);
/// `None` if there is a cycle.
/// Also returns each node's consumers (ascending, a consumer once per edge).
fn kahn(nodes: &[Node]) -> Option<(Vec<NodeId>, Vec<Vec<NodeId>>)> {
    let n = nodes.len();
    let mut indeg = vec![0u32; n];
    let mut consumers: Vec<Vec<NodeId>> = vec![Vec::new(); n];
    for (i, nd) in nodes.iter().enumerate() {
        for b in &nd.inputs {
            for &(p, _) in &b.sources {
                indeg[i] += 1;
                consumers[p].push(i);
            }
        }
    }
    let mut queue: std::collections::VecDeque<NodeId> = (0..n).filter(|&i| indeg[i] == 0).collect();
    let mut order = Vec::with_capacity(n);
    while let Some(i) = queue.pop_front() {
        order.push(i);
        for &c in &consumers[i] {
            indeg[c] -= 1;
            if indeg[c] == 0 {
                queue.push_back(c);
            }
        }
    }
    (order.len() == n).then_some((order, consumers))
}

/// Every path with its node, sorted (for glob matches, which list in path order).
fn sorted(paths: &[String]) -> Vec<(&str, NodeId)> {
    let mut v: Vec<(&str, NodeId)> = paths.iter().map(String::as_str).zip(0..).collect();
    v.sort_unstable();
    v
}

/// Error constructor of [`Graph::parse`]: (line, node, param, kind).
type ErrFn<'a> = dyn Fn(usize, Option<&str>, Option<&str>, GraphErrorKind) -> GraphError + 'a;

/// Binds input references to producers while nodes are being built.
struct Binder<'p> {
    paths: &'p [String],
    index: &'p PathIndex,
    sorted_paths: Option<Vec<(&'p str, NodeId)>>,
    glob_cache: HashMap<String, Vec<NodeId>>,
    deferred: Vec<Deferred>,
}

impl<'p> Binder<'p> {
    /// Node `i`'s inputs in the stage's declared order; `built` holds nodes `0..i`.
    #[allow(clippy::too_many_arguments, clippy::result_large_err)]
    fn bind(
        &mut self,
        err: &ErrFn<'_>,
        built: &[Node],
        i: NodeId,
        decl: &Decl,
        specs: &[InputSpec],
        refs: &[InputDecl],
    ) -> Result<Vec<BoundInput>, GraphError> {
        let path = self.paths[i].as_str();
        let open = decl.stage.open_inputs();
        for (name, l) in decl.input_names.iter().zip(&decl.input_lines) {
            if !open && !specs.iter().any(|s| &s.name == name) {
                return Err(err(
                    *l,
                    Some(path),
                    None,
                    GraphErrorKind::UnknownInput {
                        input: name.to_string(),
                        declared: specs.iter().map(|s| s.name.clone()).collect(),
                    },
                ));
            }
        }
        let mut order: Vec<(&str, &str, bool, bool)> = specs
            .iter()
            .map(|s| (s.name.as_str(), s.ty.as_str(), s.many, s.optional))
            .collect();
        if open {
            for name in &decl.input_names {
                if !order.iter().any(|o| o.0 == name) {
                    order.push((name.as_str(), ANY, true, false));
                }
            }
        }
        let mut bound: Vec<BoundInput> = Vec::with_capacity(order.len());
        for (name, ty, many, optional) in order {
            let Some(k) = decl.input_names.iter().position(|n| n == name) else {
                if optional {
                    continue;
                }
                return Err(err(
                    decl.line,
                    Some(path),
                    None,
                    GraphErrorKind::MissingInput {
                        input: name.to_string(),
                        detail: "not bound in `inputs`".into(),
                    },
                ));
            };
            let l = decl.input_lines[k];
            let rs: Vec<&str> = match &refs[k] {
                InputDecl::One(s) => vec![s.as_str()],
                InputDecl::Many(v) => v.iter().map(|s| s.as_str()).collect(),
            };
            let mut sources = Vec::new();
            for rf in rs {
                let (node_ref, out_name) = match rf.rsplit_once(':') {
                    Some((n, o)) => (n, Some(o)),
                    None => (rf, None),
                };
                let producers: Vec<NodeId> = if node_ref.contains('*') {
                    if let Some(v) = self.glob_cache.get(node_ref) {
                        v.clone()
                    } else {
                        let paths = self.paths;
                        let sp = self.sorted_paths.get_or_insert_with(|| sorted(paths));
                        let v: Vec<NodeId> = sp
                            .iter()
                            .filter(|(p, _)| glob_match(node_ref, p))
                            .map(|(_, i)| *i)
                            .collect();
                        self.glob_cache.insert(node_ref.to_string(), v.clone());
                        v
                    }
                } else {
                    let paths = self.paths;
                    self.index
                        .get(node_ref, |j| &paths[j])
                        .into_iter()
                        .collect()
                };
                if producers.is_empty() {
                    return Err(err(
                        l,
                        Some(path),
                        None,
                        GraphErrorKind::MissingInput {
                            input: name.to_string(),
                            detail: format!("no node matches `{node_ref}`"),
                        },
                    ));
                }
                for p in producers {
                    let oi = if p < i {
                        resolve_output(
                            err,
                            self.paths,
                            &built[p].outputs,
                            p,
                            i,
                            name,
                            out_name,
                            ty,
                            l,
                        )?
                    } else {
                        self.deferred.push(Deferred {
                            node: i,
                            input: bound.len(),
                            source: sources.len(),
                            out_name: out_name.map(str::to_string),
                            ty: ty.to_string(),
                            line: l,
                        });
                        0
                    };
                    sources.push((p, oi));
                }
            }
            if !many && sources.len() != 1 {
                return Err(err(
                    l,
                    Some(path),
                    None,
                    GraphErrorKind::MissingInput {
                        input: name.to_string(),
                        detail: format!("takes exactly one artifact, bound to {}", sources.len()),
                    },
                ));
            }
            bound.push(BoundInput {
                name: name.to_string(),
                sources,
            });
        }
        Ok(bound)
    }
}

/// Index of the output of producer `p` that input `name` of node `i` takes, type-checked.
#[allow(clippy::too_many_arguments, clippy::result_large_err)]
fn resolve_output(
    err: &ErrFn<'_>,
    paths: &[String],
    outs: &[OutputSpec],
    p: NodeId,
    i: NodeId,
    name: &str,
    out_name: Option<&str>,
    ty: &str,
    l: usize,
) -> Result<usize, GraphError> {
    let list = || {
        outs.iter()
            .map(|s| s.name.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    };
    let oi = match out_name {
        Some(o) => outs.iter().position(|s| s.name == o).ok_or_else(|| {
            err(
                l,
                Some(&paths[i]),
                None,
                GraphErrorKind::MissingInput {
                    input: name.to_string(),
                    detail: format!("{} has no output `{o}` (outputs: {})", paths[p], list()),
                },
            )
        })?,
        None if outs.len() == 1 => 0,
        None => {
            return Err(err(
                l,
                Some(&paths[i]),
                None,
                GraphErrorKind::MissingInput {
                    input: name.to_string(),
                    detail: format!(
                        "{} has {} outputs; name one as `{}:<output>` ({})",
                        paths[p],
                        outs.len(),
                        paths[p],
                        list()
                    ),
                },
            ));
        }
    };
    let found = &outs[oi].ty;
    if ty != ANY && found != ty {
        return Err(err(
            l,
            Some(&paths[i]),
            None,
            GraphErrorKind::WrongType {
                input: name.to_string(),
                expected: ty.to_string(),
                found: found.clone(),
                producer: format!("{}:{}", paths[p], outs[oi].name),
            },
        ));
    }
    Ok(oi)
}

/// A true cycle inside a strongly connected component, in edge order: the shortest one
/// through its first-declared node (an SCC may hold several loops; each printed arrow is an
/// edge, so the user can break this one and rerun for the next).
fn order_cycle(ids: &[NodeId], nodes: &[Node]) -> Vec<NodeId> {
    let start = ids[0];
    // consumers of x within the SCC, in declaration order
    let consumers = |x: NodeId| {
        ids.iter().copied().filter(move |&c| {
            nodes[c]
                .inputs
                .iter()
                .any(|b| b.sources.iter().any(|s| s.0 == x))
        })
    };
    let mut parent: HashMap<NodeId, NodeId> = HashMap::new();
    let mut queue = std::collections::VecDeque::from([start]);
    while let Some(x) = queue.pop_front() {
        for c in consumers(x) {
            if c == start {
                let mut path = vec![x];
                let mut cur = x;
                while cur != start {
                    cur = parent[&cur];
                    path.push(cur);
                }
                path.reverse();
                return path;
            }
            if let std::collections::hash_map::Entry::Vacant(e) = parent.entry(c) {
                e.insert(x);
                queue.push_back(c);
            }
        }
    }
    ids.to_vec() // not reached: every node of an SCC lies on a cycle
}

fn expand_list(l: &ListDecl) -> Result<Vec<toml::Value>, String> {
    match l {
        // An empty fan-out would silently drop every node of its template (a typo such as
        // `range = [30, 30]`): refused like any other bad list.
        ListDecl::Range { range: [a, b] } => {
            if b <= a {
                return Err(format!(
                    "range [{a}, {b}] is empty (end is exclusive and must be > start)"
                ));
            }
            Ok((*a..*b).map(toml::Value::Integer).collect())
        }
        ListDecl::Values(v) if v.is_empty() => Err("the list is empty".to_string()),
        ListDecl::Values(v) => Ok(v.clone()),
    }
}

/// All combinations of the lists, first list outermost, made one at a time (a study of
/// 100,000 designs never holds 100,000 bindings).
struct CrossProduct<'a> {
    lists: &'a [(String, Vec<toml::Value>)],
    next: usize,
    total: usize,
}

impl<'a> CrossProduct<'a> {
    fn new(lists: &'a [(String, Vec<toml::Value>)]) -> Self {
        let total = lists.iter().map(|(_, v)| v.len()).product();
        CrossProduct {
            lists,
            next: 0,
            total,
        }
    }

    fn len(&self) -> usize {
        self.total - self.next
    }
}

impl Iterator for CrossProduct<'_> {
    type Item = Binding;

    fn next(&mut self) -> Option<Binding> {
        if self.next >= self.total {
            return None;
        }
        // Mixed-radix digits of `next`, last list fastest.
        let mut rest = self.next;
        let mut b = Binding::new();
        for (name, values) in self.lists.iter().rev() {
            b.insert(name.clone(), values[rest % values.len()].clone());
            rest /= values.len();
        }
        self.next += 1;
        Some(b)
    }
}
