//! Stages the engine ships: the generic command stage and two synthetic stages used by the
//! engine's own tests and benches (domain-free).
pub mod command;
pub mod synthetic;

use super::stage::Registry;
use std::sync::Arc;

/// A registry holding only the engine's built-in stages.
pub fn registry() -> Registry {
    let mut r = Registry::new();
    r.register(Arc::new(command::Command));
    r.register(Arc::new(synthetic::Text));
    r.register(Arc::new(synthetic::Fold));
    r
}
