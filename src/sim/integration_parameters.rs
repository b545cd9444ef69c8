//! The one struct of time-stepping settings: time step, end time, gravity, checks.

use crate::geom::na::V3;

/// Time step, duration, gravity and the tolerances of the stability checks.
#[derive(Debug, Clone, PartialEq)]
pub struct IntegrationParameters {
    /// End time (ms).
    pub end_time_ms: f64,
    /// Time step (ms); `None` = `dt_safety` times the stable estimate.
    pub dt_ms: Option<f64>,
    /// Fraction of the stable time step estimate used when `dt_ms` is `None`.
    pub dt_safety: f64,
    /// Gravity (mm/ms^2), applied to every dynamic body, scaled by `gravity_scale(t)`.
    pub gravity_mm_ms2: V3,
    /// Allowed kinetic energy above the passive bound (initial kinetic energy plus gravity
    /// potential released plus work of prescribed bodies), as a fraction of that bound.
    pub energy_growth_tolerance: f64,
    /// Kinetic energy (J) always allowed above the passive bound: what a run that starts
    /// preloaded (contacts compressed, webbing taut) may release.
    pub energy_floor_j: f64,
    /// Compression beyond this fraction of a face's local thickness is a runaway
    /// penetration (the shape went through the layer).
    pub max_compression_fraction: f64,
    /// Interval (ms) of the recorded time history.
    pub history_interval_ms: f64,
    /// Kinetic energy (J) under which the system counts as at rest.
    pub rest_kinetic_energy_j: f64,
    /// End the run early once the kinetic energy has stayed under `rest_kinetic_energy_j`
    /// for this long (ms); `None` runs to `end_time_ms`.
    pub stop_at_rest_after_ms: Option<f64>,
    /// Subcycle the belts: each belt takes as many substeps of a step as its own stable step
    /// needs (`dt_safety` of it), against the bodies' poses carried forward over the step at
    /// their velocities, and the bodies get its reactions averaged over the substeps (their
    /// impulse is exact, so momentum still balances). The step is then set by the bodies
    /// alone: light, stiff webbing no longer drags every rigid contact down to its step.
    pub subcycle_belts: bool,
    /// A contact node that was clear of a face at the last step and is now deeper in it
    /// than this fraction of its thickness (plus twice what it closed in the step) came in
    /// through the layer's side, over an edge: it is left to the face it crossed until it
    /// leaves, not thrown out of this one at its full depth.
    pub side_entry_strain: f64,
}

impl Default for IntegrationParameters {
    fn default() -> Self {
        Self {
            end_time_ms: 100.0,
            dt_ms: None,
            dt_safety: 0.5,
            gravity_mm_ms2: V3::new(0.0, 0.0, -9.81e-3),
            energy_growth_tolerance: 0.05,
            energy_floor_j: 1e-6,
            max_compression_fraction: 0.98,
            history_interval_ms: 5.0,
            rest_kinetic_energy_j: 1e-3,
            stop_at_rest_after_ms: None,
            subcycle_belts: false,
            side_entry_strain: 0.1,
        }
    }
}
