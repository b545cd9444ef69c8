//! Executors: where a dirty node's stage actually runs.
pub mod local;
