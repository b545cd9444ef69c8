//! Deterministic fixtures for tests and benches; not part of the library's API (compiled only
//! with the `testkit` feature, which the crate's own dev-dependency on itself enables, and
//! in the crate's unit tests).
//!
//! - [`reference_spec`], [`demo_specs`]: a mid-range booster and generated booster specs;
//! - [`sample_seat`]: generated seat geometries (bench + booster) for positioning.
//!
//! Every generator draws from [`crate::rng`]'s splitmix64 stream.

mod boosters;
mod seats;

pub use boosters::{demo_specs, reference_spec};
pub use seats::{
    BENCH_BACK_DEG, BENCH_BACK_MM, BENCH_PAN_DEG, BENCH_PAN_MM, BENCH_WIDTH_MM,
    BOOSTER_BACK_TOP_MM, BOOSTER_WING_HEIGHT_MM, BOOSTER_WING_MAX_DEG, SeatSample, sample_seat,
};
