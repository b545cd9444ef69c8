//! Typed errors of the study module; every message names the parameter and the value.

use thiserror::Error;

/// Why a parameter space, rule set, sampler setting or unit point was refused.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum StudyError {
    /// A bound is NaN or infinite.
    #[error("study parameter `{parameter}`: value {value} is not finite")]
    NonFinite {
        /// Field name.
        parameter: String,
        /// The offending value.
        value: f64,
    },
    /// `min > max`.
    #[error("study parameter `{parameter}`: min {min} is greater than max {max}")]
    InvertedRange {
        /// Field name.
        parameter: String,
        /// Given min.
        min: f64,
        /// Given max.
        max: f64,
    },
    /// A range outside physically sensible limits.
    #[error(
        "study parameter `{parameter}`: range [{min}, {max}] is outside the sane limits [{limit_min}, {limit_max}]"
    )]
    OutsideSanity {
        /// Field name.
        parameter: String,
        /// Given min.
        min: f64,
        /// Given max.
        max: f64,
        /// Sanity lower limit.
        limit_min: f64,
        /// Sanity upper limit.
        limit_max: f64,
    },
    /// A categorical parameter with no level.
    #[error("study parameter `{parameter}`: the level list is empty")]
    EmptyLevels {
        /// Field name.
        parameter: String,
    },
    /// A level listed twice.
    #[error("study parameter `{parameter}`: level `{level}` is listed twice")]
    DuplicateLevel {
        /// Field name.
        parameter: String,
        /// The repeated level.
        level: String,
    },
    /// A level not allowed for this parameter.
    #[error("study parameter `{parameter}`: level `{level}` is not allowed: {reason}")]
    InvalidLevel {
        /// Field name.
        parameter: String,
        /// The level.
        level: String,
        /// Why.
        reason: String,
    },
    /// A rule setting out of its domain (negative band, non-finite slope, ...).
    #[error("rule setting `{parameter}`: value {value} is invalid: {reason}")]
    BadRule {
        /// Field name in `RuleSettings`.
        parameter: String,
        /// The offending value.
        value: f64,
        /// Why.
        reason: String,
    },
    /// The space and the rules admit no value for a parameter.
    #[error("study parameter `{parameter}`: no admissible value: {reason}")]
    Infeasible {
        /// Field name.
        parameter: String,
        /// Which constraints collide.
        reason: String,
    },
    /// A sampler setting out of its domain.
    #[error("sampler setting `{parameter}`: value {value} is invalid: {reason}")]
    BadSampler {
        /// Field name in `SamplerSettings`.
        parameter: String,
        /// The offending value.
        value: f64,
        /// Why.
        reason: String,
    },
    /// A unit point with the wrong number of coordinates.
    #[error("unit point {index}: expected {expected} {kind} coordinates, found {found}")]
    PointShape {
        /// Index of the point.
        index: usize,
        /// "continuous" or "level".
        kind: &'static str,
        /// Expected count.
        expected: usize,
        /// Found count.
        found: usize,
    },
    /// A unit coordinate outside [0, 1] or a level index outside the level list.
    #[error("unit point {index}: coordinate `{coordinate}` has invalid value {value}")]
    PointValue {
        /// Index of the point.
        index: usize,
        /// Coordinate name.
        coordinate: &'static str,
        /// The value (level indices as f64).
        value: f64,
    },
    /// Fewer designs asked for than already exist.
    #[error("sample size n = {n} is smaller than the {existing} existing points")]
    TooFewDesigns {
        /// Requested total.
        n: usize,
        /// Existing points.
        existing: usize,
    },
}
