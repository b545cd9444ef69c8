//! Input binding: an input reference (`node`, `node:output`, a list, a glob) resolved to
//! producers' outputs, type-checked, while the nodes are being built.
use super::file::InputDecl;
use super::parser::{Decl, Deferred, sorted};
use super::path_index::PathIndex;
use super::template::Glob;
use super::{BoundInput, GraphError, GraphErrorKind, Node, NodeId};
use crate::engine::stage::{ANY, InputSpec, OutputSpec};
use std::collections::HashMap;

/// Error constructor of [`Graph::parse`]: (line, node, param, kind).
pub(super) type ErrFn<'a> =
    dyn Fn(usize, Option<&str>, Option<&str>, GraphErrorKind) -> GraphError + 'a;

/// Binds input references to producers while nodes are being built.
pub(super) struct Binder<'p> {
    pub(super) paths: &'p [String],
    pub(super) index: &'p PathIndex,
    pub(super) sorted_paths: Option<Vec<(&'p str, NodeId)>>,
    pub(super) glob_cache: HashMap<String, Vec<NodeId>>,
    pub(super) deferred: Vec<Deferred>,
}

impl<'p> Binder<'p> {
    /// Node `i`'s inputs in the stage's declared order; `built` holds nodes `0..i`.
    #[allow(clippy::too_many_arguments, clippy::result_large_err)]
    pub(super) fn bind(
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
                        let glob = Glob::new(node_ref);
                        let v: Vec<NodeId> = sp
                            .iter()
                            .filter(|(p, _)| glob.matches(p))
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
pub(super) fn resolve_output(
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
