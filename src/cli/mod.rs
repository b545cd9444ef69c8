//! The `dag` command line: one file per command; `main.rs` only calls [`main`].
//!
//! Exit codes: 0 success · 1 a node failed (or `cache verify` found corruption, or
//! `regress` found regressions) · 2 bad
//! usage, a refused graph file, a refused store (missing for a read-only command, not a
//! store, a file, not writable), or a refused cache pack (no match, another version, corrupt) · 3 the store is locked (`--no-wait`) · 130 interrupted.
//! `dag worker` adds 2 for an unusable job directory or a stage this binary lacks, and 4
//! for a missing or corrupt input blob (see [`crate::engine::exec::worker::WorkerExit`]).
mod args;
mod cache;
mod explain;
mod export;
mod gc;
mod graph;
mod output;
mod regress;
mod run;
mod show;
mod signals;
mod status;
mod worker;

use args::{Cli, Cmd};
use clap::Parser;

/// Exit codes.
pub mod exit {
    pub const OK: i32 = 0;
    pub const FAILED: i32 = 1;
    pub const USAGE: i32 = 2;
    pub const LOCKED: i32 = 3;
    pub const INTERRUPTED: i32 = 130;
}

/// Errors at the top of a command, mapped to exit codes.
#[derive(Debug, thiserror::Error)]
pub enum CliError {
    #[error(transparent)]
    Graph(Box<crate::engine::GraphError>),
    #[error(transparent)]
    Store(#[from] crate::engine::store::StoreError),
    #[error(transparent)]
    Pack(#[from] crate::engine::store::pack::PackError),
    #[error(transparent)]
    Regress(#[from] crate::stages::regress::RegressError),
    #[error("{0}")]
    Usage(String),
    #[error(transparent)]
    Other(#[from] anyhow::Error),
}

impl From<crate::engine::GraphError> for CliError {
    fn from(e: crate::engine::GraphError) -> Self {
        CliError::Graph(Box::new(e))
    }
}

impl CliError {
    fn code(&self) -> i32 {
        match self {
            CliError::Graph(_) | CliError::Usage(_) | CliError::Regress(_) => exit::USAGE,
            CliError::Store(crate::engine::store::StoreError::Locked { .. }) => exit::LOCKED,
            CliError::Store(e) if e.is_refusal() => exit::USAGE,
            CliError::Pack(e) if e.is_refusal() => exit::USAGE,
            _ => exit::FAILED,
        }
    }
}

/// Leaves `big` (a 700k-node graph, a loaded action log) to the OS instead of freeing it:
/// `main` exits right after the command's output is written, and freeing millions of small
/// allocations one by one cost 1.6 s at 700k nodes. Only for values whose drop has no effect
/// beyond memory (the store lock is a `flock`, released when the process exits).
pub(crate) fn skip_drop<T>(big: T) {
    std::mem::forget(big);
}

/// Loads and validates the graph while another thread opens the store: the two are
/// independent and each took about a second at 700k nodes. A refused graph file is reported
/// first, as if the store had not been opened (the opener is left to the process exit).
#[allow(clippy::result_large_err)]
pub(crate) fn graph_and_store<S: Send + 'static>(
    graph: &std::path::Path,
    open: impl FnOnce() -> Result<S, crate::engine::store::StoreError> + Send + 'static,
) -> Result<(crate::engine::Graph, S), CliError> {
    let opener = std::thread::spawn(open);
    let g = crate::engine::Graph::load(graph, &crate::stages::registry())?;
    let s = opener
        .join()
        .map_err(|_| anyhow::anyhow!("the thread opening the store panicked"))??;
    Ok((g, s))
}

/// Parses arguments, runs the command, returns the exit code.
pub fn main() -> i32 {
    let cli = match Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() {
                exit::USAGE
            } else {
                exit::OK
            };
            let _ = e.print();
            return code;
        }
    };
    let result = match cli.cmd {
        Cmd::Run(a) => run::run(a),
        Cmd::Status(a) => status::status(a),
        Cmd::Explain(a) => explain::explain(a),
        Cmd::Graph(a) => graph::graph(a),
        Cmd::Show(a) => show::show(a),
        Cmd::Export(a) => export::export(a),
        Cmd::Gc(a) => gc::gc(a),
        Cmd::Cache(a) => cache::cache(a),
        Cmd::Regress(a) => regress::regress(a),
        Cmd::Stages => graph::stages(),
        Cmd::Worker(a) => worker::worker(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("dag: error: {e}");
            e.code()
        }
    }
}
