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
pub mod template;

use super::params::{ParamValue, Params};
use super::stage::{ANY, OutputSpec, Registry, Stage};
use error::LineIndex;
pub use error::{GraphError, GraphErrorKind};
use file::{ForDecl, GraphFile, InputDecl, ListDecl};
use petgraph::graph::{DiGraph, NodeIndex};
use std::collections::{BTreeMap, HashMap};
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
    pub params: Params,
    /// Canonical params bytes, computed once (hashed into every key computation).
    pub params_bytes: Vec<u8>,
    /// Bound inputs in the stage's declared order.
    pub inputs: Vec<BoundInput>,
    pub outputs: Vec<OutputSpec>,
    /// Line of the `[[node]]` declaration.
    pub line: usize,
}

/// A validated graph: nodes in topological order (producers before consumers).
pub struct Graph {
    pub file: PathBuf,
    pub name: String,
    /// `[graph] description`, if given.
    pub description: Option<String>,
    pub nodes: Vec<Node>,
    pub by_path: HashMap<String, NodeId>,
    /// For each node, the nodes that consume one of its outputs (deduplicated).
    pub dependants: Vec<Vec<NodeId>>,
}

struct Raw {
    path: String,
    stage: Arc<dyn Stage>,
    params: Params,
    /// Index of the `[[node]]` declaration in [`Decl`]s.
    decl: usize,
    /// Params set by `[[override]]`s, with their lines (later entries win), for errors.
    override_lines: Vec<(String, usize)>,
    /// Interpolated input references, parallel to the declaration's `input_names`.
    inputs: Vec<InputDecl>,
    line: usize,
}

/// What all instances of one `[[node]]` declaration share (kept once, not per node).
struct Decl {
    /// Param name -> line (defaults and the node's own params), for errors.
    param_lines: BTreeMap<String, usize>,
    input_names: Vec<String>,
    input_lines: Vec<usize>,
}

impl Raw {
    /// Line on which param `name` was set for this node.
    fn param_line(&self, decls: &[Decl], name: &str) -> Option<usize> {
        self.override_lines
            .iter()
            .rev()
            .find(|(k, _)| k == name)
            .map(|(_, l)| *l)
            .or_else(|| decls[self.decl].param_lines.get(name).copied())
    }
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

        // Expand templates.
        let mut raws: Vec<Raw> = Vec::new();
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
            let defaults = gf.defaults.get(stage_name);
            for (k, v) in defaults.into_iter().flatten() {
                param_lines.insert(k.clone(), line_of(src, v.span().start));
            }
            for (k, v) in &d.params {
                param_lines.insert(k.clone(), line_of(src, v.span().start));
            }
            let decl_index = decls.len();
            decls.push(Decl {
                param_lines,
                input_names: d.inputs.keys().cloned().collect(),
                input_lines: d
                    .inputs
                    .values()
                    .map(|v| line_of(src, v.span().start))
                    .collect(),
            });
            let bindings = CrossProduct::new(&lists);
            raws.reserve(bindings.len());
            for binding in bindings {
                let tmpl_err = |e: String| {
                    err(
                        line,
                        Some(d.path.get_ref()),
                        None,
                        GraphErrorKind::BadTemplate(e),
                    )
                };
                let path = interpolate(d.path.get_ref(), &binding).map_err(tmpl_err)?;
                let mut params = Params::default();
                for (k, v) in defaults.into_iter().flatten() {
                    params.0.insert(
                        k.clone(),
                        interpolate_param(v.get_ref(), &binding).map_err(tmpl_err)?,
                    );
                }
                for (k, v) in &d.params {
                    params.0.insert(
                        k.clone(),
                        interpolate_param(v.get_ref(), &binding).map_err(tmpl_err)?,
                    );
                }
                let mut inputs = Vec::with_capacity(d.inputs.len());
                for v in d.inputs.values() {
                    let iv = match v.get_ref() {
                        InputDecl::One(s) => {
                            InputDecl::One(interpolate(s, &binding).map_err(tmpl_err)?)
                        }
                        InputDecl::Many(list) => InputDecl::Many(
                            list.iter()
                                .map(|s| interpolate(s, &binding))
                                .collect::<Result<_, _>>()
                                .map_err(tmpl_err)?,
                        ),
                    };
                    inputs.push(iv);
                }
                raws.push(Raw {
                    path,
                    stage: stage.clone(),
                    params,
                    decl: decl_index,
                    override_lines: Vec::new(),
                    inputs,
                    line,
                });
            }
        }

        // Paths must be unique.
        let mut by_path: HashMap<String, NodeId> = HashMap::with_capacity(raws.len());
        for (i, r) in raws.iter().enumerate() {
            if let Some(&first) = by_path.get(&r.path) {
                return Err(err(
                    r.line,
                    Some(&r.path),
                    None,
                    GraphErrorKind::DuplicatePath {
                        first_line: raws[first].line,
                    },
                ));
            }
            by_path.insert(r.path.clone(), i);
        }

        // Overrides.
        let mut sorted_paths: Option<Vec<(&str, NodeId)>> = None;
        for o in &gf.overrides {
            let line = line_of(src, o.span().start);
            let od = o.get_ref();
            let hits: Vec<NodeId> = if od.pattern.contains('*') {
                let sp = sorted_paths.get_or_insert_with(|| sorted(&by_path));
                sp.iter()
                    .filter(|(p, _)| glob_match(&od.pattern, p))
                    .map(|(_, i)| *i)
                    .collect()
            } else {
                by_path.get(&od.pattern).copied().into_iter().collect()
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
                for (k, v) in &od.params {
                    raws[i]
                        .params
                        .0
                        .insert(k.clone(), ParamValue::from_toml(v.get_ref()));
                    raws[i]
                        .override_lines
                        .push((k.clone(), line_of(src, v.span().start)));
                }
            }
        }
        drop(sorted_paths);

        // Params and outputs per node, then bind inputs.
        let mut nodes: Vec<Node> = Vec::with_capacity(raws.len());
        for r in &mut raws {
            let params = std::mem::take(&mut r.params);
            if let Err(pe) = r.stage.check(&params) {
                let top = pe.param.split('.').next().unwrap_or("");
                let line = r.param_line(&decls, top).unwrap_or(r.line);
                return Err(err(
                    line,
                    Some(&r.path),
                    (!pe.param.is_empty()).then_some(pe.param.as_str()),
                    GraphErrorKind::BadParam { reason: pe.reason },
                ));
            }
            let outputs = r.stage.outputs(&params);
            nodes.push(Node {
                path: std::mem::take(&mut r.path),
                stage: r.stage.clone(),
                params_bytes: params.canonical_bytes(),
                params,
                inputs: Vec::new(),
                outputs,
                line: r.line,
            });
        }
        let mut glob_cache: HashMap<String, Vec<NodeId>> = HashMap::new();
        let mut sorted_paths: Option<Vec<(&str, NodeId)>> = None;
        for (i, r) in raws.iter().enumerate() {
            let specs = r.stage.inputs(&nodes[i].params);
            let open = r.stage.open_inputs();
            let decl = &decls[r.decl];
            let mut bound: Vec<BoundInput> = Vec::with_capacity(specs.len().max(r.inputs.len()));
            for (name, l) in decl.input_names.iter().zip(&decl.input_lines) {
                if !open && !specs.iter().any(|s| &s.name == name) {
                    return Err(err(
                        *l,
                        Some(&nodes[i].path),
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
            for (name, ty, many, optional) in order {
                let Some(k) = decl.input_names.iter().position(|n| n == name) else {
                    if optional {
                        continue;
                    }
                    return Err(err(
                        r.line,
                        Some(&nodes[i].path),
                        None,
                        GraphErrorKind::MissingInput {
                            input: name.to_string(),
                            detail: "not bound in `inputs`".into(),
                        },
                    ));
                };
                let (decl, l) = (&r.inputs[k], &decl.input_lines[k]);
                let refs: Vec<&str> = match decl {
                    InputDecl::One(s) => vec![s.as_str()],
                    InputDecl::Many(v) => v.iter().map(|s| s.as_str()).collect(),
                };
                let mut sources = Vec::new();
                for rf in refs {
                    let (node_ref, out_name) = match rf.rsplit_once(':') {
                        Some((n, o)) => (n, Some(o)),
                        None => (rf, None),
                    };
                    let producers: Vec<NodeId> = if node_ref.contains('*') {
                        if let Some(v) = glob_cache.get(node_ref) {
                            v.clone()
                        } else {
                            let sp = sorted_paths.get_or_insert_with(|| sorted(&by_path));
                            let v: Vec<NodeId> = sp
                                .iter()
                                .filter(|(p, _)| glob_match(node_ref, p))
                                .map(|(_, i)| *i)
                                .collect();
                            glob_cache.insert(node_ref.to_string(), v.clone());
                            v
                        }
                    } else {
                        by_path.get(node_ref).copied().into_iter().collect()
                    };
                    if producers.is_empty() {
                        return Err(err(
                            *l,
                            Some(&nodes[i].path),
                            None,
                            GraphErrorKind::MissingInput {
                                input: name.to_string(),
                                detail: format!("no node matches `{node_ref}`"),
                            },
                        ));
                    }
                    for p in producers {
                        let outs = &nodes[p].outputs;
                        let oi = match out_name {
                            Some(o) => outs.iter().position(|s| s.name == o).ok_or_else(|| {
                                err(
                                    *l,
                                    Some(&nodes[i].path),
                                    None,
                                    GraphErrorKind::MissingInput {
                                        input: name.to_string(),
                                        detail: format!(
                                            "{} has no output `{o}` (outputs: {})",
                                            nodes[p].path,
                                            outs.iter()
                                                .map(|s| s.name.as_str())
                                                .collect::<Vec<_>>()
                                                .join(", ")
                                        ),
                                    },
                                )
                            })?,
                            None if outs.len() == 1 => 0,
                            None => {
                                return Err(err(
                                    *l,
                                    Some(&nodes[i].path),
                                    None,
                                    GraphErrorKind::MissingInput {
                                        input: name.to_string(),
                                        detail: format!(
                                            "{} has {} outputs; name one as `{}:<output>` ({})",
                                            nodes[p].path,
                                            outs.len(),
                                            nodes[p].path,
                                            outs.iter()
                                                .map(|s| s.name.as_str())
                                                .collect::<Vec<_>>()
                                                .join(", ")
                                        ),
                                    },
                                ));
                            }
                        };
                        let found = &outs[oi].ty;
                        if ty != ANY && found != ty {
                            return Err(err(
                                *l,
                                Some(&nodes[i].path),
                                None,
                                GraphErrorKind::WrongType {
                                    input: name.to_string(),
                                    expected: ty.to_string(),
                                    found: found.clone(),
                                    producer: format!("{}:{}", nodes[p].path, outs[oi].name),
                                },
                            ));
                        }
                        sources.push((p, oi));
                    }
                }
                if !many && sources.len() != 1 {
                    return Err(err(
                        *l,
                        Some(&nodes[i].path),
                        None,
                        GraphErrorKind::MissingInput {
                            input: name.to_string(),
                            detail: format!(
                                "takes exactly one artifact, bound to {}",
                                sources.len()
                            ),
                        },
                    ));
                }
                bound.push(BoundInput {
                    name: name.to_string(),
                    sources,
                });
            }
            nodes[i].inputs = bound;
        }
        drop(sorted_paths);

        // Topological order; on a cycle, petgraph's Tarjan SCC names every node on it.
        let order = match kahn(&nodes) {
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
        Ok(Graph::reorder(path, gf.graph, nodes, by_path, order))
    }

    /// Renumbers nodes into topological order and builds the dependant lists.
    fn reorder(
        path: &Path,
        meta: file::GraphMeta,
        nodes: Vec<Node>,
        mut by_path: HashMap<String, NodeId>,
        order: Vec<NodeId>,
    ) -> Graph {
        // Declaration order is usually topological already: then nothing moves.
        let out: Vec<Node> = if order.iter().enumerate().all(|(new, &old)| new == old) {
            nodes
        } else {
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
            for v in by_path.values_mut() {
                *v = new_id[*v];
            }
            out
        };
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
        self.by_path.get(path).copied()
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
fn kahn(nodes: &[Node]) -> Option<Vec<NodeId>> {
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
    (order.len() == n).then_some(order)
}

fn sorted(by_path: &HashMap<String, NodeId>) -> Vec<(&str, NodeId)> {
    let mut v: Vec<(&str, NodeId)> = by_path.iter().map(|(p, &i)| (p.as_str(), i)).collect();
    v.sort_unstable();
    v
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
        ListDecl::Range { range: [a, b] } => {
            if b < a {
                return Err(format!("range [{a}, {b}] is empty: end must be >= start"));
            }
            Ok((*a..*b).map(toml::Value::Integer).collect())
        }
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
