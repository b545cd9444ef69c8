//! `Verdict<T>`: a domain result or a recorded rejection of the design.
//!
//! A design that fails a check (cushion past the bench end, an unsettled occupant…) is a
//! *result*, not an engine failure: it is cached like any artifact, flagged in the run
//! summary, and every downstream stage passes the rejection on instead of running, so the
//! study table can list each design with its reason and the rest of the study goes on.
use serde::{Deserialize, Serialize};

/// Why a design left the pipeline, and where.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rejected {
    /// The stage kind that rejected it (`booster`, `position`, …).
    pub stage: String,
    /// The check that failed.
    pub check: String,
    /// Measured and allowed values.
    pub detail: String,
}

/// A stage result for one design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Verdict<T> {
    Ok(T),
    Rejected(Rejected),
}

impl<T> Verdict<T> {
    /// The value, or the rejection to pass on.
    pub fn ok(self) -> Result<T, Rejected> {
        match self {
            Verdict::Ok(v) => Ok(v),
            Verdict::Rejected(r) => Err(r),
        }
    }
}

/// Prefix of the flag a rejecting node raises; [`FlagKind::of`] reads it back.
const REJECTED: &str = "rejected by ";
/// Prefix of the flag a node raises when it passes an upstream rejection on.
const PASSED_ON: &str = "not run: ";
/// Prefix of a warning flag (the result is kept).
const WARNING: &str = "warning: ";

impl Rejected {
    /// The flag raised by the node whose check rejected the design.
    pub fn flag(&self) -> String {
        format!(
            "{REJECTED}{} check {}: {}",
            self.stage, self.check, self.detail
        )
    }

    /// The flag raised by a stage that passes an upstream rejection on.
    pub fn passed_on_flag(&self) -> String {
        format!(
            "{PASSED_ON}design rejected upstream by {} ({})",
            self.stage, self.check
        )
    }
}

/// A warning flag: the result is kept.
pub fn warning_flag(text: &str) -> String {
    format!("{WARNING}{text}")
}

/// What kind of irregularity flag a stage raised (by the fixed prefixes the stages write).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlagKind {
    /// The design was rejected by this node's check (`rejected by ...`).
    Rejected,
    /// The node passed an upstream rejection on without running (`not run: ...`).
    PassedOn,
    /// A warning; the result is kept (`warning: ...`, or anything else).
    Warning,
}

impl FlagKind {
    pub fn of(flag: &str) -> FlagKind {
        if flag.starts_with(REJECTED) {
            FlagKind::Rejected
        } else if flag.starts_with(PASSED_ON) {
            FlagKind::PassedOn
        } else {
            FlagKind::Warning
        }
    }
}
