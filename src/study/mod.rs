//! Study stage domain: the booster parameter space (paper Table II + lap anchor, posture),
//! the Appendix B dependency rules and the maximin sampler.
//!
//! Mechanism: the sampler works in a unit hypercube over *independent* coordinates
//! (`UnitPoint`: 13 continuous in [0, 1], 7 categorical level indices; `unit.rs`). It starts
//! from a random Latin hypercube and runs simulated annealing on Morris & Mitchell's phi_p
//! of the continuous coordinates, phi_p of all coordinates (a categorical mismatch counts
//! as distance 1) and the centred L2 discrepancy (`phi_p.rs`, `sampler.rs`), swapping two points' values
//! in one column so the LHS property and the level balance survive. `Realizer::realize` then maps
//! every point to a `Design` obeying every rule (`rules.rs`): a dependent parameter's own unit
//! coordinate is mapped into the band its independents allow (fit line +/- band, clipped to
//! the space), and the independents' ranges are narrowed in advance so every band is
//! non-empty. Estimated numbers (the unpublished Figs. A1-A7) live in `estimates.rs`
//! (`RuleSettings`). Growing a study keeps the old points bit-identical and anneals only the
//! new ones against the whole set. A caller-supplied feasibility test (the booster's
//! geometric checks, passed in by the `sample` stage; this module knows no booster geometry
//! beyond the spec) constrains the annealer, so every sampled design is buildable.

mod error;
mod estimates;
mod lhs;
mod params;
mod phi_p;
mod rules;
mod sampler;
mod unit;
mod window;

pub use error::StudyError;
pub use estimates::{LinearFit, RuleSettings, ShoulderWindow};
pub use lhs::{latin_hypercube, random_lhs};
pub use params::{Design, Interval, LapAnchor, ParamSpace, Posture, table_ii};
pub use phi_p::{Metric, centred_l2_discrepancy, distance, min_distance, phi_p};
pub use rules::{Realizer, realize};
pub use sampler::{SamplerSettings, resample, sample, sample_with};
pub use unit::{ActiveMask, ContinuousCoord, LevelCoord, UnitPoint};
pub use window::{LapRegion, LapWindow, ResolvedWindow};

/// Sample `n` points (keeping `existing` as the first ones) and realise each as a `Design`
/// numbered by its position; unconstrained (see [`sample_designs_with`]).
pub fn sample_designs(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
    existing: &[UnitPoint],
) -> Result<(Vec<UnitPoint>, Vec<Design>), StudyError> {
    sample_designs_with(space, rules, settings, n, existing, &mut |_| true)
}

/// The study stage's entry point: [`sample_designs`] with a feasibility constraint on the
/// realised designs (`feasible`; see [`sample_with`]).
pub fn sample_designs_with(
    space: &ParamSpace,
    rules: &RuleSettings,
    settings: &SamplerSettings,
    n: usize,
    existing: &[UnitPoint],
    feasible: &mut dyn FnMut(&Design) -> bool,
) -> Result<(Vec<UnitPoint>, Vec<Design>), StudyError> {
    let points = sample_with(space, rules, settings, n, existing, feasible)?;
    let realizer = Realizer::new(space, rules)?;
    let designs = points
        .iter()
        .enumerate()
        .map(|(i, p)| realizer.realize(i as u32, p))
        .collect::<Result<Vec<_>, _>>()?;
    Ok((points, designs))
}
