//! Pipeline stages: adapters that join the generic engine to the domain modules.
//!
//! [`registry`] is what the CLI resolves graph files against: the engine's built-in stages
//! (`command`, and the synthetic `text` and `fold`) plus every domain stage.
pub mod adapt;
pub mod booster;
mod files;
pub mod occupant;
pub mod study;
pub mod table;
pub mod verdict;

use crate::engine::stage::Registry;
use std::sync::Arc;

/// Every stage kind a graph file may name.
pub fn registry() -> Registry {
    let mut r = crate::engine::builtin::registry();
    r.register(Arc::new(study::Sample));
    r.register(Arc::new(study::DesignStage));
    r.register(Arc::new(booster::BenchStage));
    r.register(Arc::new(booster::BoosterStage));
    r.register(Arc::new(occupant::OccupantStage));
    r.register(Arc::new(occupant::SeedStage));
    r.register(Arc::new(occupant::PositionStage));
    r.register(Arc::new(table::TableStage));
    r
}
