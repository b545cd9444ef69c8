//! Typed errors of the booster module: bad inputs (`SpecError`, `SettingsError`) and designs
//! that fail a fit or meshing check (`Rejection`), all gathered in `BoosterError`.

use serde::{Deserialize, Serialize};
use thiserror::Error;

/// A `BoosterSpec` field that is not usable; the message names the field and the value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpecError {
    /// NaN or infinite value.
    #[error("booster spec: {field} = {value} is not a finite number")]
    NotFinite { field: &'static str, value: f64 },
    /// Value outside the physically meaningful interval.
    #[error("booster spec: {field} = {value} is outside ({min}, {max})")]
    OutOfRange {
        field: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    /// Value that contradicts another field or the booster type.
    #[error("booster spec: {field} = {value}: {reason}")]
    Inconsistent {
        field: &'static str,
        value: f64,
        reason: String,
    },
}

/// A settings value (bench or booster) that cannot be used; names the setting.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("booster settings: {field} = {value}: {reason}")]
pub struct SettingsError {
    /// Setting name as written in the graph file.
    pub field: &'static str,
    /// Offending value.
    pub value: f64,
    /// Why it is refused.
    pub reason: String,
}

/// Which Results-section (or meshing) check a design failed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Check {
    /// The booster cushion extends past the front end of the bench cushion (Results).
    CushionPastBenchEnd,
    /// The booster intersects the bench cushion (Results).
    BenchCushionInterference,
    /// The booster intersects the bench seatback (Results).
    BenchBackInterference,
    /// A profile region is too thin or degenerate for >= 3 elements of >= 4 mm (Methods).
    MeshableThickness,
    /// The booster is wider than the bench.
    BenchWidth,
}

impl std::fmt::Display for Check {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Check::CushionPastBenchEnd => "cushion_past_bench_end",
            Check::BenchCushionInterference => "bench_cushion_interference",
            Check::BenchBackInterference => "bench_back_interference",
            Check::MeshableThickness => "meshable_thickness",
            Check::BenchWidth => "bench_width",
        })
    }
}

/// A design that fails a check: a clear rejection with the numbers, never a panic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Error)]
#[error("booster rejected by check {check}: {detail}")]
pub struct Rejection {
    /// The failed check.
    pub check: Check,
    /// Human-readable detail with the measured and allowed values.
    pub detail: String,
}

/// Everything `booster::build` can refuse.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum BoosterError {
    /// Bad spec field.
    #[error(transparent)]
    Spec(#[from] SpecError),
    /// Bad settings value.
    #[error(transparent)]
    Settings(#[from] SettingsError),
    /// The design fails a fit or meshing check.
    #[error(transparent)]
    Rejected(#[from] Rejection),
}
