//! Provenance: the action record kept for every executed node, and the run record of a run.
use super::digest::Digest;
use super::dirty::DirtyReason;
use super::params::Params;
use super::settings::SettingSource;
use serde::{Deserialize, Serialize};

/// One input as it was bound when the node ran.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct InputRecord {
    pub name: String,
    /// Producing node path of each item, in order.
    pub producers: Vec<String>,
    pub digests: Vec<Digest>,
}

/// One output the node produced.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OutputRecord {
    pub name: String,
    pub ty: String,
    pub digest: Digest,
    pub size: u64,
}

/// What ran, on what, producing what, and why (stored in the action cache under its key).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ActionRecord {
    pub key: Digest,
    pub node: String,
    pub stage: String,
    pub stage_version: u32,
    /// Effective settings (code defaults merged with the graph's values), as keyed.
    pub params: Params,
    /// The settings the graph file gave, dotted, with where (every other leaf of `params`
    /// is a code default); see [`crate::engine::settings`].
    pub given: Vec<(String, SettingSource)>,
    pub inputs: Vec<InputRecord>,
    pub outputs: Vec<OutputRecord>,
    /// Unix time, ms.
    pub started_unix_ms: u64,
    pub duration_ms: f64,
    /// The executor that ran it: `local`, `process` or `slurm:<jobid>`.
    pub executor: String,
    pub host: String,
    /// Digest of the stdout/stderr log blob, when the stage produced one.
    pub log: Option<Digest>,
    pub why: Vec<DirtyReason>,
    pub run_id: String,
    /// Irregularity flags the stage raised (see `Outputs::flags`).
    pub flags: Vec<String>,
}

/// A node that failed in a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct FailedNode {
    pub path: String,
    pub error: String,
    pub log_tail: Option<String>,
}

/// A node that ran in a run, with why.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ExecutedNode {
    pub path: String,
    pub why: Vec<String>,
    pub duration_ms: f64,
    /// Irregularity flags raised by the stage.
    pub flags: Vec<String>,
}

/// Summary of one `dag run` (written as JSON under `runs/`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRecord {
    pub run_id: String,
    pub graph: String,
    pub started_unix_ms: u64,
    pub elapsed_ms: f64,
    pub executed: Vec<ExecutedNode>,
    pub cached: usize,
    pub failed: Vec<FailedNode>,
    /// Dependants of failed nodes, not run.
    pub skipped: Vec<String>,
    /// True when Ctrl-C stopped the run early.
    pub interrupted: bool,
    /// Nodes not reached because the run was interrupted.
    pub not_run: Vec<String>,
}
