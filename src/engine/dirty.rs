//! Why a node (re)ran: one typed enum with old and new values, rendered in one place.
//!
//! Used by `run -v`, `status` and `explain`; stored in every action record so that
//! `explain` can print the causal chain (buck2 DICE style) long after the run.
use super::digest::Digest;
use super::params::ParamValue;
use serde::{Deserialize, Serialize};
use std::fmt;

/// One reason a node is dirty. A node may have several.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum DirtyReason {
    /// No earlier record exists for this node path.
    NewNode,
    /// The node's stage kind changed.
    StageChanged { old: String, new: String },
    /// The stage's code version was bumped.
    StageVersionBumped { old: u32, new: u32 },
    /// A parameter changed; `None` means absent on that side.
    ParamChanged {
        name: String,
        old: Option<ParamValue>,
        new: Option<ParamValue>,
    },
    /// An input's bytes changed; `producer` is the node that produced the new bytes.
    InputChanged {
        input: String,
        producer: String,
        old: Vec<Digest>,
        new: Vec<Digest>,
    },
    /// The input wiring changed (inputs added, removed or re-bound).
    InputsRewired { old: Vec<String>, new: Vec<String> },
    /// Key matches an earlier record but its entry or an output blob was corrupt or missing.
    CacheCorrupt { detail: String },
    /// Same inputs as a known record but the entry is gone (gc, other store).
    CacheMiss,
    /// The user forced it (`run --force`).
    Forced,
}

impl fmt::Display for DirtyReason {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            DirtyReason::NewNode => write!(f, "new node"),
            DirtyReason::StageChanged { old, new } => write!(f, "stage changed {old} -> {new}"),
            DirtyReason::StageVersionBumped { old, new } => {
                write!(f, "stage version bumped {old} -> {new}")
            }
            DirtyReason::ParamChanged { name, old, new } => {
                let show = |v: &Option<ParamValue>| match v {
                    Some(v) => v.to_string(),
                    None => "(unset)".to_string(),
                };
                write!(f, "param {name} changed {} -> {}", show(old), show(new))
            }
            DirtyReason::InputChanged {
                input,
                producer,
                old,
                new,
            } => {
                let show = |v: &Vec<Digest>| match v.as_slice() {
                    [one] => one.short(),
                    many => format!("{} items", many.len()),
                };
                write!(
                    f,
                    "input {input} changed {} -> {} (from {producer})",
                    show(old),
                    show(new)
                )
            }
            DirtyReason::InputsRewired { old, new } => {
                write!(
                    f,
                    "inputs rewired [{}] -> [{}]",
                    old.join(", "),
                    new.join(", ")
                )
            }
            DirtyReason::CacheCorrupt { detail } => write!(f, "cache entry corrupt: {detail}"),
            DirtyReason::CacheMiss => write!(
                f,
                "no cache entry for an unchanged node (collected or new store)"
            ),
            DirtyReason::Forced => write!(f, "forced"),
        }
    }
}

/// Renders a list of reasons on one line.
pub fn render(reasons: &[DirtyReason]) -> String {
    reasons
        .iter()
        .map(|r| r.to_string())
        .collect::<Vec<_>>()
        .join("; ")
}
