//! [`Graph::parse`] as a state struct: [`Parser`] holds the source, its line index, the
//! registry and the parsed file; each phase is one method, run in this order by
//! [`Parser::parse`]:
//!
//! 1. [`Parser::new`]: TOML into the file's shape;
//! 2. [`Parser::check_stage_tables`]: `[defaults.<stage>]` / `[resources.<stage>]` name stages;
//! 3. [`Parser::vars`]: the named fan-out lists;
//! 4. [`Parser::declarations`]: per `[[node]]`, its stage, lists and param lines ([`Decl`]);
//! 5. [`Parser::paths`]: every node's path (pass 1), unique ([`PathIndex`]);
//! 6. [`Parser::overrides`]: which `[[override]]`s apply to which node;
//! 7. [`Parser::build_nodes`]: pass 2, each node's effective settings, sources, resources,
//!    outputs and bound inputs ([`Builder`] keeps what fan-outs share);
//! 8. [`Parser::resolve_deferred`]: outputs of producers declared after their consumer;
//! 9. [`Parser::order`]: topological order (or every node of a cycle), then
//!    [`Graph::reorder`].
use super::bind::Binder;
use super::error::LineIndex;
use super::file::{self, DEFAULT_MAX_NODES, ForDecl, GraphFile, InputDecl, ListDecl};
use super::path_index::PathIndex;
use super::template::{Binding, Glob, interpolate, interpolate_param};
use super::{Graph, GraphError, GraphErrorKind, Node, NodeId};
use crate::engine::fasthash::FastMap;
use crate::engine::params::{ParamValue, Params};
use crate::engine::resources::Resources;
use crate::engine::settings::{Sources, given_sources};
use crate::engine::stage::{InputSpec, OutputSpec, ParamError, Registry, Stage};
use petgraph::graph::{DiGraph, NodeIndex};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::Path;
use std::sync::Arc;

/// What all instances of one `[[node]]` declaration share (kept once, not per node).
pub(super) struct Decl {
    pub(super) stage: Arc<dyn Stage>,
    /// Fan-out lists of the `for`, in order.
    lists: Vec<(String, Vec<toml::Value>)>,
    /// Param name -> line (defaults and the node's own params), for errors.
    param_lines: BTreeMap<String, usize>,
    pub(super) input_names: Vec<String>,
    pub(super) input_lines: Vec<usize>,
    pub(super) line: usize,
}

/// A bound input source whose producer is declared later: its output is resolved once
/// every node's outputs are known.
pub(super) struct Deferred {
    pub(super) node: NodeId,
    pub(super) input: usize,
    pub(super) source: usize,
    pub(super) out_name: Option<String>,
    pub(super) ty: String,
    pub(super) line: usize,
}

/// Every node path (pass 1), with its index.
struct Paths {
    paths: Vec<String>,
    index: PathIndex,
}

/// Overrides per node (indices into the file's `[[override]]` list, in file order), and
/// the sorted path list if a glob needed it (reused by input globs).
struct Overrides<'p> {
    of_node: FastMap<NodeId, Vec<usize>>,
    sorted: Option<Vec<(&'p str, NodeId)>>,
}

/// A graph file being expanded and validated.
pub(super) struct Parser<'a> {
    path: &'a Path,
    lines: LineIndex,
    registry: &'a Registry,
    gf: GraphFile,
    /// `[graph] max_nodes`.
    max_nodes: usize,
}

/// One node's effective settings with what follows from them alone.
struct Resolved {
    /// Canonical bytes of the effective settings (what the key hashes).
    bytes: Box<[u8]>,
    outputs: Arc<[OutputSpec]>,
    inputs: Vec<InputSpec>,
}

/// The last resolution of one declaration, by its given params' bytes: consecutive nodes
/// of a fan-out mostly share their params, and a resolve (a serde round trip for a typed
/// stage), `outputs` and `inputs` then run once. One entry per declaration, so a fan-out
/// whose every node differs (the 700k-node bench) keeps no table.
type Last = Option<(Vec<u8>, Result<Arc<Resolved>, ParamError>)>;

/// What pass 2 shares between nodes: one copy of each distinct outputs list, sources list
/// and resources table, and the last effective settings per declaration.
struct Builder {
    outputs_seen: HashSet<Arc<[OutputSpec]>>,
    sources_seen: HashSet<Arc<Sources>>,
    resources_seen: HashMap<String, Arc<Resources>>,
    no_resources: Arc<Resources>,
    last_resolved: Vec<Last>,
    /// Last sources list per declaration, by its overrides (valid when no given top-level
    /// value is a table, so the given leaf names are the declaration's and overrides' keys).
    last_sources: Vec<Option<(Vec<usize>, Arc<Sources>)>>,
}

#[allow(clippy::result_large_err)]
impl<'a> Parser<'a> {
    /// Parses the TOML (a syntax or shape error is located at its line).
    pub(super) fn new(
        path: &'a Path,
        src: &'a str,
        registry: &'a Registry,
    ) -> Result<Parser<'a>, GraphError> {
        let lines = LineIndex::new(src);
        let gf: GraphFile = toml::from_str(src).map_err(|e| {
            let line = e.span().map(|s| lines.of(s.start)).unwrap_or(0);
            GraphError {
                file: path.to_path_buf(),
                line,
                node: None,
                param: None,
                kind: GraphErrorKind::Parse(e.message().to_string()),
            }
        })?;
        let max_nodes = gf.graph.max_nodes.unwrap_or(DEFAULT_MAX_NODES);
        let at = |line, kind| GraphError {
            file: path.to_path_buf(),
            line,
            node: None,
            param: None,
            kind,
        };
        if max_nodes == 0 {
            return Err(at(
                0,
                GraphErrorKind::TooLarge("[graph] max_nodes must be >= 1".into()),
            ));
        }
        if gf.node.is_empty() {
            return Err(at(1, GraphErrorKind::NoNodes));
        }
        Ok(Parser {
            path,
            lines,
            registry,
            gf,
            max_nodes: usize::try_from(max_nodes).unwrap_or(usize::MAX),
        })
    }

    /// Runs every phase.
    pub(super) fn parse(self) -> Result<Graph, GraphError> {
        self.check_stage_tables()?;
        let vars = self.vars()?;
        let decls = self.declarations(&vars)?;
        drop(vars);
        let Paths { paths, index } = self.paths(&decls)?;
        let ov = self.overrides(&paths, &index)?;
        let (mut nodes, deferred) = self.build_nodes(&decls, &paths, &index, ov)?;
        self.resolve_deferred(&mut nodes, &paths, deferred)?;
        for (n, p) in nodes.iter_mut().zip(paths) {
            n.path = p;
        }
        self.order(nodes, index)
    }

    /// An error at `line`, naming the node and param where given.
    fn err(
        &self,
        line: usize,
        node: Option<&str>,
        param: Option<&str>,
        kind: GraphErrorKind,
    ) -> GraphError {
        GraphError {
            file: self.path.to_path_buf(),
            line,
            node: node.map(str::to_string),
            param: param.map(str::to_string),
            kind,
        }
    }

    /// 1-based line of a byte offset of the source.
    fn line(&self, offset: usize) -> usize {
        self.lines.of(offset)
    }

    fn unknown_stage(&self, stage: &str) -> GraphErrorKind {
        GraphErrorKind::UnknownStage {
            stage: stage.to_string(),
            known: self.registry.names().map(str::to_string).collect(),
        }
    }

    /// `[defaults.<stage>]` and `[resources.<stage>]` must name a stage kind (a typo would
    /// silently do nothing).
    fn check_stage_tables(&self) -> Result<(), GraphError> {
        for (stage_name, defs) in &self.gf.defaults {
            if self.registry.get(stage_name).is_none() {
                let line = defs
                    .values()
                    .map(|v| self.line(v.span().start))
                    .min()
                    .unwrap_or(0);
                return Err(self.err(line, None, None, self.unknown_stage(stage_name)));
            }
        }
        for (stage_name, t) in &self.gf.resources {
            if self.registry.get(stage_name).is_none() {
                return Err(self.err(
                    self.line(t.span().start),
                    None,
                    None,
                    self.unknown_stage(stage_name),
                ));
            }
        }
        Ok(())
    }

    /// The named lists of `[vars]`.
    fn vars(&self) -> Result<BTreeMap<String, Vec<toml::Value>>, GraphError> {
        let mut vars = BTreeMap::new();
        for (name, decl) in &self.gf.vars {
            let line = self.line(decl.span().start);
            let list = expand_list(decl.get_ref(), self.max_nodes).map_err(|e| {
                self.err(
                    line,
                    None,
                    None,
                    GraphErrorKind::BadTemplate(format!("var {name}: {e}")),
                )
            })?;
            vars.insert(name.clone(), list);
        }
        Ok(vars)
    }

    /// One [`Decl`] per `[[node]]`: its stage, its fan-out lists, where its params are.
    fn declarations(
        &self,
        vars: &BTreeMap<String, Vec<toml::Value>>,
    ) -> Result<Vec<Decl>, GraphError> {
        let mut decls: Vec<Decl> = Vec::with_capacity(self.gf.node.len());
        for decl in &self.gf.node {
            let line = self.line(decl.span().start);
            let d = decl.get_ref();
            let node = Some(d.path.get_ref().as_str());
            let stage_name = d.stage.get_ref();
            let stage = self.registry.get(stage_name).cloned().ok_or_else(|| {
                self.err(
                    self.line(d.stage.span().start),
                    node,
                    None,
                    self.unknown_stage(stage_name),
                )
            })?;
            let lists = self.lists_of(d, line, vars)?;
            let mut param_lines: BTreeMap<String, usize> = BTreeMap::new();
            for (k, v) in self.gf.defaults.get(stage_name).into_iter().flatten() {
                param_lines.insert(k.clone(), self.line(v.span().start));
            }
            for (k, v) in &d.params {
                param_lines.insert(k.clone(), self.line(v.span().start));
            }
            decls.push(Decl {
                stage,
                lists,
                param_lines,
                input_names: d.inputs.keys().cloned().collect(),
                input_lines: d
                    .inputs
                    .values()
                    .map(|v| self.line(v.span().start))
                    .collect(),
                line,
            });
        }
        Ok(decls)
    }

    /// The fan-out lists of a declaration's `for`, in order.
    fn lists_of(
        &self,
        d: &file::NodeDecl,
        line: usize,
        vars: &BTreeMap<String, Vec<toml::Value>>,
    ) -> Result<Vec<(String, Vec<toml::Value>)>, GraphError> {
        let node = Some(d.path.get_ref().as_str());
        match d.for_.as_ref().map(|f| f.get_ref()) {
            None => Ok(Vec::new()),
            Some(ForDecl::Names(names)) => names
                .iter()
                .map(|n| {
                    vars.get(n).map(|l| (n.clone(), l.clone())).ok_or_else(|| {
                        self.err(
                            line,
                            node,
                            None,
                            GraphErrorKind::BadTemplate(format!(
                                "`for` names `{n}`, which is not in [vars] (have: {})",
                                vars.keys().cloned().collect::<Vec<_>>().join(", ")
                            )),
                        )
                    })
                })
                .collect(),
            Some(ForDecl::Inline(m)) => m
                .iter()
                .map(|(n, l)| {
                    expand_list(l, self.max_nodes)
                        .map(|v| (n.clone(), v))
                        .map_err(|e| {
                            self.err(
                                line,
                                node,
                                None,
                                GraphErrorKind::BadTemplate(format!("for.{n}: {e}")),
                            )
                        })
                })
                .collect(),
        }
    }

    /// A template error of declaration `d` (declared at `line`).
    fn tmpl_err(&self, d: &file::NodeDecl, line: usize, e: String) -> GraphError {
        self.err(
            line,
            Some(d.path.get_ref()),
            None,
            GraphErrorKind::BadTemplate(e),
        )
    }

    /// Pass 1: every node's path (only), so overrides and references can be resolved
    /// before any node is built; paths must be unique.
    fn paths(&self, decls: &[Decl]) -> Result<Paths, GraphError> {
        let total = self.node_count(decls)?;
        let mut paths: Vec<String> = Vec::with_capacity(total);
        let mut decl_of: Vec<u32> = Vec::with_capacity(total);
        for (di, (decl, d)) in decls.iter().zip(&self.gf.node).enumerate() {
            let d = d.get_ref();
            for binding in CrossProduct::new(&decl.lists) {
                let p = interpolate(d.path.get_ref(), &binding)
                    .map_err(|e| self.tmpl_err(d, decl.line, e))?;
                if let Err(why) = check_path(&p) {
                    return Err(self.err(decl.line, None, None, GraphErrorKind::BadPath(why)));
                }
                paths.push(p);
                decl_of.push(di as u32);
            }
        }
        let index = PathIndex::build(&paths).map_err(|(later, first)| {
            self.err(
                decls[decl_of[later] as usize].line,
                Some(&paths[later]),
                None,
                GraphErrorKind::DuplicatePath {
                    first_line: decls[decl_of[first] as usize].line,
                },
            )
        })?;
        Ok(Paths { paths, index })
    }

    /// How many nodes the declarations expand to, in checked arithmetic, at most
    /// `max_nodes` (before any path is allocated).
    fn node_count(&self, decls: &[Decl]) -> Result<usize, GraphError> {
        let mut total: usize = 0;
        for (decl, d) in decls.iter().zip(&self.gf.node) {
            let too_large = |why: String| {
                self.err(
                    decl.line,
                    Some(d.get_ref().path.get_ref()),
                    None,
                    GraphErrorKind::TooLarge(why),
                )
            };
            let sizes = || {
                decl.lists
                    .iter()
                    .map(|(n, v)| format!("{n}: {}", v.len()))
                    .collect::<Vec<_>>()
                    .join(" x ")
            };
            let n = CrossProduct::count(&decl.lists).ok_or_else(|| {
                too_large(format!(
                    "the cross product of its `for` lists ({}) overflows a node count",
                    sizes()
                ))
            })?;
            total = total
                .checked_add(n)
                .filter(|&t| t <= self.max_nodes)
                .ok_or_else(|| {
                    too_large(format!(
                        "the graph expands to more than [graph] max_nodes = {} nodes \
                         (this declaration: {n}{})",
                        self.max_nodes,
                        if decl.lists.is_empty() {
                            String::new()
                        } else {
                            format!(" = {}", sizes())
                        }
                    ))
                })?;
        }
        Ok(total)
    }

    /// Which overrides apply to which node, in file order; each must match a node.
    fn overrides<'p>(
        &self,
        paths: &'p [String],
        index: &PathIndex,
    ) -> Result<Overrides<'p>, GraphError> {
        let mut sorted_paths: Option<Vec<(&str, NodeId)>> = None;
        let mut of_node: FastMap<NodeId, Vec<usize>> = FastMap::default();
        for (k, o) in self.gf.overrides.iter().enumerate() {
            let line = self.line(o.span().start);
            let od = o.get_ref();
            let hits: Vec<NodeId> = if od.pattern.contains('*') {
                let sp = sorted_paths.get_or_insert_with(|| sorted(paths));
                let glob = Glob::new(&od.pattern);
                sp.iter()
                    .filter(|(p, _)| glob.matches(p))
                    .map(|(_, i)| *i)
                    .collect()
            } else {
                index.get(&od.pattern, |i| &paths[i]).into_iter().collect()
            };
            if hits.is_empty() {
                return Err(self.err(
                    line,
                    None,
                    None,
                    GraphErrorKind::OverrideMatchesNothing {
                        pattern: od.pattern.clone(),
                    },
                ));
            }
            for i in hits {
                of_node.entry(i).or_default().push(k);
            }
        }
        Ok(Overrides {
            of_node,
            sorted: sorted_paths,
        })
    }

    /// Pass 2: per node, its params (checked, then kept as bytes only), outputs and inputs.
    /// A binding error is kept and reported after every node is built (as before), the
    /// inputs of later nodes left unbound.
    #[allow(clippy::type_complexity)]
    fn build_nodes(
        &self,
        decls: &[Decl],
        paths: &[String],
        index: &PathIndex,
        ov: Overrides<'_>,
    ) -> Result<(Vec<Node>, Vec<Deferred>), GraphError> {
        let mut nodes: Vec<Node> = Vec::with_capacity(paths.len());
        let mut b = Builder {
            outputs_seen: HashSet::new(),
            sources_seen: HashSet::new(),
            resources_seen: HashMap::new(),
            no_resources: Arc::new(Resources::default()),
            last_resolved: vec![None; decls.len()],
            last_sources: vec![None; decls.len()],
        };
        let mut bind = Binder {
            paths,
            index,
            sorted_paths: ov.sorted,
            glob_cache: HashMap::new(),
            deferred: Vec::new(),
        };
        let err = |l: usize, n: Option<&str>, p: Option<&str>, k| self.err(l, n, p, k);
        let mut first_bind_err: Option<GraphError> = None;
        let mut i: NodeId = 0;
        for (di, (decl, d)) in decls.iter().zip(&self.gf.node).enumerate() {
            let d = d.get_ref();
            for binding in CrossProduct::new(&decl.lists) {
                let ovs = ov.of_node.get(&i).map(Vec::as_slice).unwrap_or(&[]);
                let given = self.given_params(decl, d, &binding, ovs)?;
                let resolved = self.effective(&mut b, di, decl, &given, ovs, &paths[i])?;
                let sources = self.sources(&mut b, di, d, &given, ovs);
                drop(given);
                let resources = self.resources(&mut b, decl, d, ovs, &paths[i])?;
                let refs = self.input_refs(decl, d, &binding)?;
                let outputs = resolved.outputs.clone();
                let inputs = if first_bind_err.is_none() {
                    bind.bind(&err, &nodes, i, decl, &resolved.inputs, &refs)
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
                    params_bytes: resolved.bytes.clone(),
                    sources,
                    resources,
                    inputs,
                    outputs,
                    line: decl.line,
                });
                i += 1;
            }
        }
        match first_bind_err {
            Some(e) => Err(e),
            None => Ok((nodes, bind.deferred)),
        }
    }

    /// The params the graph gives one node: `[defaults.<stage>]`, the node's own (both
    /// interpolated), then its overrides' in file order.
    fn given_params(
        &self,
        decl: &Decl,
        d: &file::NodeDecl,
        binding: &Binding,
        ovs: &[usize],
    ) -> Result<Params, GraphError> {
        let defaults = self.gf.defaults.get(d.stage.get_ref());
        let mut params = Params::default();
        for (k, v) in defaults.into_iter().flatten().chain(&d.params) {
            params.0.insert(
                k.clone(),
                interpolate_param(v.get_ref(), binding)
                    .map_err(|e| self.tmpl_err(d, decl.line, e))?,
            );
        }
        for &k in ovs {
            for (name, v) in &self.gf.overrides[k].get_ref().params {
                params
                    .0
                    .insert(name.clone(), ParamValue::from_toml(v.get_ref()));
            }
        }
        Ok(params)
    }

    /// Effective settings (code defaults + given), memoised: a fan-out gives most of its
    /// nodes the same params, and resolving costs a serde round trip. A refusal names the
    /// line of the param at fault (its last override, else its own or its default's line).
    fn effective(
        &self,
        b: &mut Builder,
        di: usize,
        decl: &Decl,
        given: &Params,
        ovs: &[usize],
        path: &str,
    ) -> Result<Arc<Resolved>, GraphError> {
        let given_bytes = given.canonical_bytes();
        let resolved = match &b.last_resolved[di] {
            Some((g, r)) if *g == given_bytes => r.clone(),
            _ => {
                let r = decl.stage.resolve(given).map(|params| {
                    let bytes = if params == *given {
                        given_bytes.clone().into_boxed_slice()
                    } else {
                        params.canonical_bytes().into_boxed_slice()
                    };
                    let outs = decl.stage.outputs(&params);
                    let outputs = match b.outputs_seen.get(outs.as_slice()) {
                        Some(o) => o.clone(),
                        None => {
                            let o: Arc<[OutputSpec]> = outs.into();
                            b.outputs_seen.insert(o.clone());
                            o
                        }
                    };
                    let inputs = decl.stage.inputs(&params);
                    Arc::new(Resolved {
                        bytes,
                        outputs,
                        inputs,
                    })
                });
                b.last_resolved[di] = Some((given_bytes, r.clone()));
                r
            }
        };
        resolved.map_err(|pe| {
            let top = pe.param.split('.').next().unwrap_or("");
            let line = ovs
                .iter()
                .rev()
                .find_map(|&k| self.gf.overrides[k].get_ref().params.get(top))
                .map(|v| self.line(v.span().start))
                .or_else(|| decl.param_lines.get(top).copied())
                .unwrap_or(decl.line);
            self.err(
                line,
                Some(path),
                (!pe.param.is_empty()).then_some(pe.param.as_str()),
                GraphErrorKind::BadParam { reason: pe.reason },
            )
        })
    }

    /// Which given leaves came from `[defaults.<stage>]` (the rest from the graph), one
    /// shared list per distinct answer.
    fn sources(
        &self,
        b: &mut Builder,
        di: usize,
        d: &file::NodeDecl,
        given: &Params,
        ovs: &[usize],
    ) -> Arc<Sources> {
        let flat = !given.0.values().any(|v| matches!(v, ParamValue::Table(_)));
        if flat
            && let Some((o, s)) = &b.last_sources[di]
            && o.as_slice() == ovs
        {
            return s.clone();
        }
        let s = self.sources_uncached(b, d, given, ovs);
        if flat {
            b.last_sources[di] = Some((ovs.to_vec(), s.clone()));
        }
        s
    }

    fn sources_uncached(
        &self,
        b: &mut Builder,
        d: &file::NodeDecl,
        given: &Params,
        ovs: &[usize],
    ) -> Arc<Sources> {
        let from_defaults: Vec<&str> = self
            .gf
            .defaults
            .get(d.stage.get_ref())
            .into_iter()
            .flatten()
            .map(|(k, _)| k.as_str())
            .filter(|k| {
                !d.params.contains_key(*k)
                    && !ovs
                        .iter()
                        .any(|&o| self.gf.overrides[o].get_ref().params.contains_key(*k))
            })
            .collect();
        let src_list = given_sources(given, &from_defaults);
        match b.sources_seen.get(src_list.as_slice()) {
            Some(s) => s.clone(),
            None => {
                let s: Arc<Sources> = src_list.into();
                b.sources_seen.insert(s.clone());
                s
            }
        }
    }

    /// Run resources: `[resources.<stage>]`, then the node's, then overrides'; one shared
    /// copy per distinct table.
    fn resources(
        &self,
        b: &mut Builder,
        decl: &Decl,
        d: &file::NodeDecl,
        ovs: &[usize],
        path: &str,
    ) -> Result<Arc<Resources>, GraphError> {
        let mut res_table = toml::Table::new();
        let mut res_line = decl.line;
        let layers = self
            .gf
            .resources
            .get(d.stage.get_ref())
            .into_iter()
            .chain(d.resources.as_ref())
            .chain(
                ovs.iter()
                    .filter_map(|&k| self.gf.overrides[k].get_ref().resources.as_ref()),
            );
        for t in layers {
            res_line = self.line(t.span().start);
            for (k, v) in t.get_ref() {
                res_table.insert(k.clone(), v.clone());
            }
        }
        if res_table.is_empty() {
            return Ok(b.no_resources.clone());
        }
        let res_text = res_table.to_string();
        if let Some(r) = b.resources_seen.get(&res_text) {
            return Ok(r.clone());
        }
        let r: Resources = toml::Value::Table(res_table)
            .try_into()
            .map_err(|e: toml::de::Error| {
                let pe = ParamError::from_serde(e.message().to_string());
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
                self.err(
                    res_line,
                    Some(path),
                    Some(&param),
                    GraphErrorKind::BadParam { reason },
                )
            })?;
        let r = Arc::new(r);
        b.resources_seen.insert(res_text, r.clone());
        Ok(r)
    }

    /// The node's input references, interpolated, in the order of its `inputs` table.
    fn input_refs(
        &self,
        decl: &Decl,
        d: &file::NodeDecl,
        binding: &Binding,
    ) -> Result<Vec<InputDecl>, GraphError> {
        d.inputs
            .values()
            .map(|v| match v.get_ref() {
                InputDecl::One(s) => interpolate(s, binding).map(InputDecl::One),
                InputDecl::Many(list) => list
                    .iter()
                    .map(|s| interpolate(s, binding))
                    .collect::<Result<_, _>>()
                    .map(InputDecl::Many),
            })
            .collect::<Result<_, _>>()
            .map_err(|e| self.tmpl_err(d, decl.line, e))
    }

    /// Sources whose producer was declared after the consumer: their outputs, now that
    /// every node's are known.
    fn resolve_deferred(
        &self,
        nodes: &mut [Node],
        paths: &[String],
        deferred: Vec<Deferred>,
    ) -> Result<(), GraphError> {
        let err = |l: usize, n: Option<&str>, p: Option<&str>, k| self.err(l, n, p, k);
        for df in deferred {
            let p = nodes[df.node].inputs[df.input].sources[df.source].0;
            let name = nodes[df.node].inputs[df.input].name.clone();
            let oi = super::bind::resolve_output(
                &err,
                paths,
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
        Ok(())
    }

    /// Topological order; on a cycle, petgraph's Tarjan SCC names every node on it.
    fn order(self, nodes: Vec<Node>, index: PathIndex) -> Result<Graph, GraphError> {
        let Some((order, consumers)) = kahn(&nodes) else {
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
            return Err(self.err(
                nodes[ordered[0]].line,
                None,
                None,
                GraphErrorKind::Cycle(names),
            ));
        };
        Ok(Graph::reorder(
            self.path,
            self.gf.graph,
            nodes,
            index,
            order,
            consumers,
        ))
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
pub(super) fn sorted(paths: &[String]) -> Vec<(&str, NodeId)> {
    let mut v: Vec<(&str, NodeId)> = paths.iter().map(String::as_str).zip(0..).collect();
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

/// A node path must name a place inside any directory it is exported to: non-empty,
/// relative, without NUL or control characters, and every `/`-separated component a plain
/// name (not empty, `.` or `..`).
fn check_path(p: &str) -> Result<(), String> {
    let why = if p.is_empty() {
        "is empty"
    } else if p.contains('\0') {
        "contains a NUL character"
    } else if p.chars().any(char::is_control) {
        "contains a control character"
    } else if p.starts_with('/') {
        "is absolute (node paths are relative, such as `design-0007/booster`)"
    } else if p.split('/').any(str::is_empty) {
        "has an empty component (`//` or a trailing `/`)"
    } else if p.split('/').any(|c| c == "." || c == "..") {
        "has a `.` or `..` component (an export would leave its directory)"
    } else {
        return Ok(());
    };
    Err(format!("node path {p:?} {why}"))
}

/// The values of a list; a range longer than `max` (the graph's `max_nodes`) is refused
/// before anything is allocated.
fn expand_list(l: &ListDecl, max: usize) -> Result<Vec<toml::Value>, String> {
    match l {
        // An empty fan-out would silently drop every node of its template (a typo such as
        // `range = [30, 30]`): refused like any other bad list.
        ListDecl::Range { range: [a, b] } => {
            if b <= a {
                return Err(format!(
                    "range [{a}, {b}] is empty (end is exclusive and must be > start)"
                ));
            }
            let len = i128::from(*b) - i128::from(*a);
            if len > max as i128 {
                return Err(format!(
                    "range [{a}, {b}] has {len} values, more than [graph] max_nodes = {max}"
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
    /// The number of combinations, `None` if it overflows.
    fn count(lists: &[(String, Vec<toml::Value>)]) -> Option<usize> {
        lists
            .iter()
            .try_fold(1usize, |n, (_, v)| n.checked_mul(v.len()))
    }

    /// Callers check [`CrossProduct::count`] first ([`Parser::node_count`]).
    fn new(lists: &'a [(String, Vec<toml::Value>)]) -> Self {
        let total = Self::count(lists).expect("node count checked before expanding");
        CrossProduct {
            lists,
            next: 0,
            total,
        }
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
