//! Pipeline stages: adapters that join the generic engine to the domain modules.
//!
//! Each stage is one file: its settings type, input and output [`typed::Artifact`] types
//! and its domain function, turned into an engine stage by [`typed::Typed`]. Artifact
//! types are declared once in [`artifacts`]. [`registry`] is what the CLI resolves graph
//! files against: the engine's built-in stages (`command`, and the synthetic `text` and
//! `fold`) plus every domain stage.
pub mod artifacts;
pub mod bench;
pub mod booster;
pub mod crash;
pub mod design;
mod files;
pub mod metrics;
pub mod occupant;
pub mod position;
pub mod pulse;
pub mod regress;
pub mod route;
pub mod sample;
pub mod seed;
pub mod settle;
pub mod table;
pub mod typed;
pub mod verdict;

use crate::engine::stage::Registry;
use std::sync::Arc;
use typed::Typed;

/// Every stage kind a graph file may name.
pub fn registry() -> Registry {
    let mut r = crate::engine::builtin::registry();
    r.register(Arc::new(Typed(sample::Sample)));
    r.register(Arc::new(Typed(design::DesignStage)));
    r.register(Arc::new(Typed(bench::BenchStage)));
    r.register(Arc::new(Typed(bench::BenchSeatStage)));
    r.register(Arc::new(Typed(booster::BoosterStage)));
    r.register(Arc::new(Typed(occupant::OccupantStage)));
    r.register(Arc::new(Typed(seed::SeedStage)));
    r.register(Arc::new(Typed(position::PositionStage)));
    r.register(Arc::new(Typed(settle::SettleStage)));
    r.register(Arc::new(Typed(route::RouteStage)));
    r.register(Arc::new(Typed(crash::CrashStage)));
    r.register(Arc::new(Typed(metrics::MetricsStage)));
    r.register(Arc::new(Typed(pulse::PulseStage)));
    r.register(Arc::new(Typed(table::TableStage)));
    r
}
