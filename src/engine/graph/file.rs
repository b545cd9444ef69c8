//! The graph file's TOML shape (see the `graph` module docs for the format).
use serde::Deserialize;
use std::collections::BTreeMap;
use toml::Spanned;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraphFile {
    #[serde(default)]
    pub graph: GraphMeta,
    /// Named fan-out lists.
    #[serde(default)]
    pub vars: BTreeMap<String, Spanned<ListDecl>>,
    /// Params merged beneath every node of a stage kind: `[defaults.<stage>]`.
    #[serde(default)]
    pub defaults: BTreeMap<String, BTreeMap<String, Spanned<toml::Value>>>,
    #[serde(default)]
    pub node: Vec<Spanned<NodeDecl>>,
    #[serde(default, rename = "override")]
    pub overrides: Vec<Spanned<OverrideDecl>>,
    /// Run resources beneath every node of a stage kind: `[resources.<stage>]` (not keyed).
    #[serde(default)]
    pub resources: BTreeMap<String, Spanned<toml::Table>>,
}

#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GraphMeta {
    #[serde(default)]
    pub name: Option<String>,
    #[serde(default)]
    pub description: Option<String>,
    /// Most nodes the graph may expand to (and longest fan-out list), checked before
    /// anything is allocated; default [`DEFAULT_MAX_NODES`].
    #[serde(default)]
    pub max_nodes: Option<u64>,
}

/// Default `[graph] max_nodes`: 2,000,000 (the 700k-node benchmark study fits almost three
/// times; a typo such as `range = [0, 10000000]` is refused instead of exhausting memory).
pub const DEFAULT_MAX_NODES: u64 = 2_000_000;

/// A list of values: literal, or `{ range = [start, end] }` (end exclusive).
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ListDecl {
    Range { range: [i64; 2] },
    Values(Vec<toml::Value>),
}

/// `for = ["a", "b"]` (named vars, cross product) or `for = { a = [...], b = { range = … } }`.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum ForDecl {
    Names(Vec<String>),
    Inline(BTreeMap<String, ListDecl>),
}

/// An input binding: one reference, or a list of references.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum InputDecl {
    One(String),
    Many(Vec<String>),
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NodeDecl {
    pub path: Spanned<String>,
    pub stage: Spanned<String>,
    #[serde(default, rename = "for")]
    pub for_: Option<Spanned<ForDecl>>,
    #[serde(default)]
    pub params: BTreeMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    pub inputs: BTreeMap<String, Spanned<InputDecl>>,
    /// Run resources of this node (not keyed).
    #[serde(default)]
    pub resources: Option<Spanned<toml::Table>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OverrideDecl {
    #[serde(rename = "match")]
    pub pattern: String,
    #[serde(default)]
    pub params: BTreeMap<String, Spanned<toml::Value>>,
    /// Run resources for the matched nodes (not keyed).
    #[serde(default)]
    pub resources: Option<Spanned<toml::Table>>,
}
