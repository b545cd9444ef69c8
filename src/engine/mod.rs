//! Generic engine.
