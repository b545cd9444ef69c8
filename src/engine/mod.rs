//! The generic engine: content-hashed DAG of stages with cached artifacts.
//!
//! It knows nothing about boosters. A graph file ([`graph`]) names stage kinds from a
//! [`stage::Registry`]; each node's [`key`] is computed from its stage, params and the
//! digests of its inputs; the [`store`] maps keys to [`record::ActionRecord`]s and holds the
//! artifacts; the [`schedule`]r runs what is dirty, in parallel, and [`dirty`] says why.
pub mod builtin;
pub mod codec;
pub mod digest;
pub mod dirty;
pub mod exec;
pub mod fasthash;
// A refused graph file builds one GraphError per run; boxing it would only move the size.
#[allow(clippy::result_large_err)]
pub mod graph;
pub mod key;
pub mod params;
pub mod record;
pub mod resources;
pub mod schedule;
pub mod settings;
pub mod stage;
pub mod status;
pub mod store;
pub mod time;

pub use digest::Digest;
pub use graph::{Graph, GraphError, NodeId};
pub use params::{ParamValue, Params};
pub use schedule::{Observer, Outcome, Quiet, RunOptions, RunReport, run};
pub use stage::{
    InputSpec, Inputs, OutputSpec, Outputs, ParamError, Registry, Stage, StageCtx, StageError,
};
pub use store::Store;
