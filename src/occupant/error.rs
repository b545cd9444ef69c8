//! Typed errors of the occupant module.

use thiserror::Error;

/// Invalid settings or requests when building the model or a seed.
#[derive(Debug, Error, PartialEq)]
pub enum OccupantError {
    /// A setting is out of its physical range.
    #[error("occupant setting `{name}` = {value} is invalid: {reason}")]
    BadSetting {
        name: &'static str,
        value: f64,
        reason: &'static str,
    },
    /// A seed index is outside the catalog.
    #[error("seed index `{name}` = {value} is outside 0..{count}")]
    SeedIndex {
        name: &'static str,
        value: usize,
        count: usize,
    },
    /// A seed would put a joint past its range stop.
    #[error(
        "seed (recline {recline_index}, extension {extension_index}): joint {joint} rotation {value_deg:.2} deg about axis {axis} is outside its range"
    )]
    JointLimit {
        recline_index: usize,
        extension_index: usize,
        joint: String,
        axis: usize,
        value_deg: f64,
    },
    /// Two non-neighbouring segments of a seed interpenetrate.
    #[error(
        "seed (recline {recline_index}, extension {extension_index}): {a} interpenetrates {b} (gap {gap_mm:.3} mm)"
    )]
    SelfInterpenetration {
        recline_index: usize,
        extension_index: usize,
        a: String,
        b: String,
        gap_mm: f64,
    },
}

/// Why a design could not be positioned (a typed rejection, never a panic).
#[derive(Debug, Error, PartialEq)]
pub enum PositionError {
    /// The seat description is malformed.
    #[error("seat geometry `{field}` is invalid: {reason}")]
    BadSeat { field: String, reason: String },
    /// The seed list is not a full recline x extension grid of one model.
    #[error("seed list is invalid: {reason}")]
    BadSeeds { reason: String },
    /// The PSIS gap target cannot be reached along the seatback normal.
    #[error("PSIS gap target {target_mm} mm cannot be reached (best {reached_mm:.3} mm)")]
    PsisGap { target_mm: f64, reached_mm: f64 },
    /// Step 2b: no rotation within the allowed increments clears the seatback.
    #[error(
        "Table A2 step 2b: every seed still interferes with the seatback after {steps} rotation steps of {step_deg} deg"
    )]
    SeatbackInterference { steps: u32, step_deg: f64 },
    /// A translation search (steps 3-5) found no position within `max_translation_mm`.
    #[error(
        "Table A2 step {step}: no position within {max_mm} mm along the seatback axis reaches a gap of {target_mm} mm to {surface}"
    )]
    NoTranslation {
        step: &'static str,
        surface: String,
        target_mm: f64,
        max_mm: f64,
    },
    /// The final placement still interferes (should not happen; reported, not hidden).
    #[error("final placement: {segment} interferes with {surface} (gap {gap_mm:.3} mm)")]
    FinalInterference {
        segment: String,
        surface: String,
        gap_mm: f64,
    },
}
