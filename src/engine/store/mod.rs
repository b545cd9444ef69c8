//! The artifact store (`cache/` by default): blobs, the action log, run records, a lock.
//!
//! ```text
//! cache/LOCK            exclusive writer lock (holds the writer's pid)
//! cache/actions.log     action cache, see [`actions`]
//! cache/blobs/ab/cd…    payloads larger than actions::INLINE_MAX, see [`blobs`]
//! cache/runs/<id>.json  one run record per `dag run`
//! cache/tmp/            temp files and scratch dirs; swept when a writer opens the store
//! cache/tmp/jobs/<id>/  job directories of the process executor (see `exec::worker`)
//! ```
pub mod actions;
pub mod atomic;
pub mod blobs;
pub mod lock;

use crate::engine::digest::Digest;
use crate::engine::record::RunRecord;
use actions::{ActionLog, OutRef};
use blobs::{BlobError, Blobs};
use std::io;
use std::path::{Path, PathBuf};

/// Errors opening or using a store.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("store {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error(
        "store {path} is locked by another dag process (pid {pid}); retry later or drop --no-wait to wait"
    )]
    Locked { path: PathBuf, pid: String },
}

/// An open store.
pub struct Store {
    pub root: PathBuf,
    pub blobs: Blobs,
    pub actions: ActionLog,
    _lock: Option<lock::StoreLock>,
}

impl Store {
    /// Opens for writing: takes the lock (waiting unless `no_wait`), sweeps `tmp/`, loads the log.
    pub fn open_writer(root: &Path, no_wait: bool, durable: bool) -> Result<Store, StoreError> {
        let io_err = |source| StoreError::Io {
            path: root.to_path_buf(),
            source,
        };
        for d in ["blobs", "runs", "tmp"] {
            std::fs::create_dir_all(root.join(d)).map_err(io_err)?;
        }
        let lock = match lock::StoreLock::acquire(root, !no_wait).map_err(io_err)? {
            lock::TryLock::Acquired(l) => l,
            lock::TryLock::Held { pid } => {
                return Err(StoreError::Locked {
                    path: root.to_path_buf(),
                    pid: pid
                        .map(|p| p.to_string())
                        .unwrap_or_else(|| "unknown".into()),
                });
            }
        };
        atomic::sweep(&root.join("tmp")).map_err(io_err)?;
        let actions = ActionLog::open(root, true).map_err(io_err)?;
        Ok(Store {
            root: root.to_path_buf(),
            blobs: Blobs::new(root, durable),
            actions,
            _lock: Some(lock),
        })
    }

    /// Opens read-only (no lock): for `status`, `explain`, `show`, `cache stats`.
    pub fn open_reader(root: &Path) -> Result<Store, StoreError> {
        let actions = ActionLog::open(root, false).map_err(|source| StoreError::Io {
            path: root.to_path_buf(),
            source,
        })?;
        Ok(Store {
            root: root.to_path_buf(),
            blobs: Blobs::read_only(root),
            actions,
            _lock: None,
        })
    }

    /// Reads one output's payload, verified, from inline storage or its blob file.
    pub fn read_output(&self, o: &OutRef) -> Result<Vec<u8>, BlobError> {
        match self.actions.inline(o) {
            Some(Ok(b)) => Ok(b),
            Some(Err(detail)) => Err(BlobError::Corrupt {
                digest: o.digest.hex(),
                detail,
            }),
            None => self.blobs.get(&o.digest),
        }
    }

    /// Reads a blob that is not an output (logs).
    pub fn read_blob(&self, d: &Digest) -> Result<Vec<u8>, BlobError> {
        self.blobs.get(d)
    }

    /// Writes a run record under `runs/`.
    /// Atomic (temp file + rename) but not fsynced: a run record is a summary of what the
    /// action log already holds durably, and two fsyncs per run are most of a no-op rerun.
    pub fn put_run(&self, run: &RunRecord) -> io::Result<()> {
        let bytes = serde_json::to_vec_pretty(run).map_err(io::Error::other)?;
        atomic::write_atomic(
            &self.root.join("tmp"),
            &self.runs_dir().join(format!("{}.json", run.run_id)),
            &bytes,
            false,
        )
    }

    fn runs_dir(&self) -> PathBuf {
        self.root.join("runs")
    }

    /// Run ids, oldest first (ids sort by time).
    pub fn run_ids(&self) -> Vec<String> {
        let mut ids: Vec<String> = std::fs::read_dir(self.runs_dir())
            .map(|rd| {
                rd.flatten()
                    .filter_map(|e| {
                        e.file_name()
                            .to_string_lossy()
                            .strip_suffix(".json")
                            .map(str::to_string)
                    })
                    .collect()
            })
            .unwrap_or_default();
        ids.sort();
        ids
    }

    /// Deletes a run record (for `gc`).
    pub fn remove_run(&self, id: &str) -> io::Result<()> {
        std::fs::remove_file(self.runs_dir().join(format!("{id}.json")))
    }

    /// Loads a run record by id.
    pub fn run(&self, id: &str) -> Option<RunRecord> {
        let bytes = std::fs::read(self.runs_dir().join(format!("{id}.json"))).ok()?;
        serde_json::from_slice(&bytes).ok()
    }

    /// The most recent run record.
    pub fn latest_run(&self) -> Option<RunRecord> {
        self.run(self.run_ids().last()?)
    }
}
