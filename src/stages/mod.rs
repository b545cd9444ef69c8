//! Pipeline stages: adapters that join the generic engine to the domain modules.
//!
//! [`registry`] is what the CLI resolves graph files against: the engine's built-in stages
//! (`command`, and the synthetic `text` and `fold`) plus every domain stage.
use crate::engine::stage::Registry;

/// Every stage kind a graph file may name.
pub fn registry() -> Registry {
    crate::engine::builtin::registry()
}
