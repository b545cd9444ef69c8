//! Effective settings: what a node's key covers, and where each value came from.
//!
//! A node's settings are its stage's code defaults merged with what the graph file gives
//! (`[defaults.<stage>]`, the node's `params`, `[[override]]`s). [`Stage::resolve`] returns
//! them as one canonical [`Params`] tree; that tree, not the graph's text, is hashed into the
//! key, so editing a code default reruns exactly what it shapes, and writing a setting with
//! the value it already has changes nothing.
//!
//! The source of each leaf (a dotted name such as `foam.density_kg_mm3`) is one of
//! [`SettingSource`]: given in the graph (node params or an override), given in
//! `[defaults.<stage>]`, or filled in by the code. Only the given leaves are listed per node
//! ([`Sources`]); every other leaf of the effective tree is `code`.
//!
//! [`Stage::resolve`]: super::stage::Stage::resolve
use super::params::{ParamValue, Params};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

/// Where one effective setting came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum SettingSource {
    /// The node's `params` or an `[[override]]` in the graph file.
    Graph,
    /// The graph file's `[defaults.<stage>]` table.
    Defaults,
    /// The stage's code default (not written in the graph file).
    Code,
    /// Captured from `dag`'s environment when the graph was loaded (a command's
    /// `pass_env`, under [`ENV_CAPTURED`]).
    Environment,
}

/// Top-level setting name whose leaves are values captured from the environment.
pub const ENV_CAPTURED: &str = "env_captured";

impl fmt::Display for SettingSource {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            SettingSource::Graph => "graph",
            SettingSource::Defaults => "defaults",
            SettingSource::Code => "code",
            SettingSource::Environment => "environment",
        })
    }
}

/// The given (non-code) leaves of one node's settings, dotted names sorted; shared by every
/// node of a fan-out that was given the same names.
pub type Sources = [(String, SettingSource)];

/// One effective setting as `explain` lists it.
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    /// Dotted name (`sampler.seed`).
    pub name: String,
    pub value: ParamValue,
    pub source: SettingSource,
}

/// The dotted leaves of a params tree, in order (a table is descended into; a list, even of
/// tables, is one leaf; an empty table is a leaf).
pub fn leaves(p: &Params) -> Vec<(String, &ParamValue)> {
    fn walk<'a>(
        prefix: &str,
        t: &'a BTreeMap<String, ParamValue>,
        out: &mut Vec<(String, &'a ParamValue)>,
    ) {
        for (k, v) in t {
            let name = if prefix.is_empty() {
                k.clone()
            } else {
                format!("{prefix}.{k}")
            };
            match v {
                ParamValue::Table(sub) if !sub.is_empty() => walk(&name, sub, out),
                v => out.push((name, v)),
            }
        }
    }
    let mut out = Vec::new();
    walk("", &p.0, &mut out);
    out
}

/// The first float that is not finite (NaN, `inf`, `-inf`), with the dotted name of its
/// leaf (a float inside a list is named by the list's leaf): every float setting must be a
/// number, whatever a stage's own checks say.
pub fn non_finite(p: &Params) -> Option<(String, f64)> {
    fn first(v: &ParamValue) -> Option<f64> {
        match v {
            ParamValue::Float(f) if !f.is_finite() => Some(*f),
            ParamValue::List(items) => items.iter().find_map(first),
            ParamValue::Table(t) => t.values().find_map(first),
            _ => None,
        }
    }
    leaves(p)
        .into_iter()
        .find_map(|(name, v)| first(v).map(|f| (name, f)))
}

/// The given leaves of a node: those of `given` (the merged graph params), each marked
/// `defaults` when its top-level name came only from `[defaults.<stage>]`.
pub fn given_sources(given: &Params, from_defaults: &[&str]) -> Vec<(String, SettingSource)> {
    leaves(given)
        .into_iter()
        .map(|(name, _)| {
            let top = name.split('.').next().unwrap_or("");
            let src = if from_defaults.contains(&top) {
                SettingSource::Defaults
            } else {
                SettingSource::Graph
            };
            (name, src)
        })
        .collect()
}

/// Every effective setting with its source.
pub fn with_sources(effective: &Params, sources: &Sources) -> Vec<Setting> {
    leaves(effective)
        .into_iter()
        .map(|(name, value)| {
            // A given leaf, or a given table above it (a table given whole).
            let source = sources
                .iter()
                .find(|(s, _)| within(s, &name))
                .map(|(_, src)| *src)
                .unwrap_or(if within(ENV_CAPTURED, &name) {
                    SettingSource::Environment
                } else {
                    SettingSource::Code
                });
            Setting {
                name,
                value: value.clone(),
                source,
            }
        })
        .collect()
}

/// A given leaf the effective settings do not contain: the stage does not know that name.
pub fn unknown_given(given: &Params, effective: &Params) -> Option<String> {
    let eff: Vec<String> = leaves(effective).into_iter().map(|(n, _)| n).collect();
    leaves(given)
        .into_iter()
        .map(|(n, _)| n)
        .find(|n| !eff.iter().any(|e| within(n, e)))
}

/// Whether dotted `name` is `prefix` itself or a leaf beneath it (`a.b` is within `a`,
/// `ab` is not).
fn within(prefix: &str, name: &str) -> bool {
    name.strip_prefix(prefix)
        .is_some_and(|rest| rest.is_empty() || rest.starts_with('.'))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(src: &str) -> Params {
        let t: toml::Table = toml::from_str(src).unwrap();
        Params(
            t.iter()
                .map(|(k, v)| (k.clone(), ParamValue::from_toml(v)))
                .collect(),
        )
    }

    #[test]
    fn sources_mark_given_leaves_and_leave_the_rest_to_code() {
        let eff = p("a = 1\nb = 2\n[t]\nx = 1.0\ny = 'q'\n");
        let given = p("a = 1\n[t]\nx = 1.0\n");
        let src = given_sources(&given, &["a"]);
        let s = with_sources(&eff, &src);
        let got: Vec<(&str, SettingSource)> =
            s.iter().map(|s| (s.name.as_str(), s.source)).collect();
        assert_eq!(
            got,
            vec![
                ("a", SettingSource::Defaults),
                ("b", SettingSource::Code),
                ("t.x", SettingSource::Graph),
                ("t.y", SettingSource::Code),
            ]
        );
        assert_eq!(unknown_given(&given, &eff), None);
        assert_eq!(unknown_given(&p("zz = 1"), &eff), Some("zz".into()));
        assert_eq!(unknown_given(&p("[t]\nzz = 1"), &eff), Some("t.zz".into()));
    }
}
