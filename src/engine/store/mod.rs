//! The artifact store (`cache/` by default): blobs, the action log, run records, a lock.
//!
//! ```text
//! cache/DAG-STORE       marker: "dag-store format 1"; a directory without it is not a store
//! cache/LOCK            exclusive writer lock (holds the writer's pid)
//! cache/actions.log     action cache, see [`actions`]
//! cache/blobs/ab/cd…    payloads larger than actions::INLINE_MAX, plain or zstd, see [`blobs`]
//! cache/runs/<id>.json  one run record per `dag run`; ids `r<seq>-<utc stamp>-<pid>`
//! cache/tmp/            temp files and scratch dirs; swept when a writer opens the store
//! cache/tmp/jobs/<id>/  job directories of the process executor (see `exec::worker`)
//! ```
//!
//! A writer opens only an empty or missing directory (and makes it a store), a directory
//! holding the marker, or a store made before the marker existed (nothing but the names
//! above, and an `actions.log` in the log format); any other directory is refused untouched.
//! Run records are ordered by a run sequence number taken under the lock, never by wall
//! time, so a clock going backwards cannot make an older run the latest.
pub mod actions;
pub mod atomic;
pub mod blobs;
pub mod lock;
pub mod pack;

use crate::engine::digest::Digest;
use crate::engine::record::RunRecord;
use actions::{ActionLog, OutRef};
use blobs::{BlobError, Blobs, Durability};
use std::io;
use std::path::{Path, PathBuf};

/// Name of the marker file that makes a directory a store.
pub const MARKER: &str = "DAG-STORE";
/// Store format version written into the marker.
pub const FORMAT_VERSION: u32 = 1;
/// The names a store directory holds (besides the marker).
const STORE_NAMES: [&str; 6] = ["LOCK", "actions.log", "blobs", "runs", "slurm", "tmp"];

/// Errors opening or using a store. Each names the file at fault.
#[derive(Debug, thiserror::Error)]
pub enum StoreError {
    #[error("store file {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error(
        "store {path} is locked by another dag process (pid {pid}); retry later or drop --no-wait to wait"
    )]
    Locked { path: PathBuf, pid: String },
    #[error("store {path} does not exist (check --store / DAG_STORE)")]
    Missing { path: PathBuf },
    #[error("store {path} is not a directory")]
    NotADirectory { path: PathBuf },
    #[error(
        "{path} is not a dag store (no {MARKER} marker; it holds {found}); refusing to touch it: give --store an empty or new directory"
    )]
    NotAStore { path: PathBuf, found: String },
    #[error("store {path} has format {found:?}, this dag reads format {FORMAT_VERSION}")]
    UnknownFormat { path: PathBuf, found: String },
    #[error("store file {path} is not writable ({source}); read-only commands still work")]
    Unwritable { path: PathBuf, source: io::Error },
}

impl StoreError {
    /// Whether this is a refusal (wrong place, wrong kind of directory, not writable) rather
    /// than a failure while using a store: the CLI exits 2 for these.
    pub fn is_refusal(&self) -> bool {
        !matches!(self, StoreError::Io { .. } | StoreError::Locked { .. })
    }
}

/// Maps an I/O error on `path` of a store opened for writing (permission and read-only
/// file system errors are [`StoreError::Unwritable`]).
fn write_err(path: PathBuf) -> impl FnOnce(io::Error) -> StoreError {
    move |source| match source.kind() {
        io::ErrorKind::PermissionDenied | io::ErrorKind::ReadOnlyFilesystem => {
            StoreError::Unwritable { path, source }
        }
        _ => StoreError::Io { path, source },
    }
}

fn marker_text() -> String {
    format!("dag-store format {FORMAT_VERSION}\n")
}

/// Checks that `root` is a store (see the module docs). `create` (a writer) makes a missing
/// or empty directory, or a store from before the marker, a store by writing the marker;
/// without it a missing directory is [`StoreError::Missing`].
fn check_root(root: &Path, create: bool) -> Result<(), StoreError> {
    match std::fs::metadata(root) {
        Err(e) if e.kind() == io::ErrorKind::NotFound => {
            if !create {
                return Err(StoreError::Missing {
                    path: root.to_path_buf(),
                });
            }
            std::fs::create_dir_all(root).map_err(write_err(root.to_path_buf()))?;
            return write_marker(root);
        }
        Err(source) => {
            return Err(StoreError::Io {
                path: root.to_path_buf(),
                source,
            });
        }
        Ok(m) if !m.is_dir() => {
            return Err(StoreError::NotADirectory {
                path: root.to_path_buf(),
            });
        }
        Ok(_) => {}
    }
    let marker = root.join(MARKER);
    match std::fs::read_to_string(&marker) {
        Ok(s) if s == marker_text() => return Ok(()),
        Ok(s) => {
            return Err(StoreError::UnknownFormat {
                path: root.to_path_buf(),
                found: s.trim().to_string(),
            });
        }
        Err(e) if e.kind() == io::ErrorKind::NotFound => {}
        Err(source) => {
            return Err(StoreError::Io {
                path: marker,
                source,
            });
        }
    }
    let entries = std::fs::read_dir(root).map_err(|source| StoreError::Io {
        path: root.to_path_buf(),
        source,
    })?;
    let mut foreign = Vec::new();
    for e in entries.flatten() {
        let name = e.file_name().to_string_lossy().to_string();
        // `.gitkeep`/`.gitignore` keep an empty default store in a repository.
        if !STORE_NAMES.contains(&name.as_str()) && !KEEP_FILES.contains(&name.as_str()) {
            foreign.push(name);
        }
    }
    if !foreign.is_empty() {
        foreign.sort();
        let more = foreign.len().saturating_sub(3);
        foreign.truncate(3);
        let mut found = foreign.join(", ");
        if more > 0 {
            found.push_str(&format!(" and {more} more"));
        }
        return Err(StoreError::NotAStore {
            path: root.to_path_buf(),
            found,
        });
    }
    let log = root.join("actions.log");
    if log.exists() && !actions::looks_like_log(&log) {
        return Err(StoreError::NotAStore {
            path: root.to_path_buf(),
            found: "an actions.log that is not a dag action log".into(),
        });
    }
    if create { write_marker(root) } else { Ok(()) }
}

fn write_marker(root: &Path) -> Result<(), StoreError> {
    let marker = root.join(MARKER);
    let tmp = root.join(format!(".{MARKER}.{}", std::process::id()));
    std::fs::write(&tmp, marker_text()).map_err(write_err(marker.clone()))?;
    std::fs::rename(&tmp, &marker).map_err(write_err(marker))
}

/// Files a repository may keep in an otherwise empty store directory.
const KEEP_FILES: &[&str] = &[".gitkeep", ".gitignore"];

/// The sequence number of a run id (`r<seq>-…`); ids from before sequence numbers have none.
pub fn run_seq(id: &str) -> Option<u64> {
    id.strip_prefix('r')?.split('-').next()?.parse().ok()
}

/// An open store.
pub struct Store {
    pub root: PathBuf,
    pub blobs: Blobs,
    pub actions: ActionLog,
    /// Sequence number of the next run (one more than the newest run record's).
    pub next_run_seq: u64,
    _lock: Option<lock::StoreLock>,
}

impl Store {
    /// Opens for writing: checks the directory is a store (making a missing or empty one
    /// one), takes the lock (waiting unless `no_wait`), sweeps `tmp/`, loads the log, and
    /// rewrites the log without corrupt frames if the load found any.
    pub fn open_writer(root: &Path, no_wait: bool, durable: bool) -> Result<Store, StoreError> {
        check_root(root, true)?;
        for d in ["blobs", "runs", "tmp"] {
            std::fs::create_dir_all(root.join(d)).map_err(write_err(root.join(d)))?;
        }
        let lock =
            match lock::StoreLock::acquire(root, !no_wait).map_err(write_err(root.join("LOCK")))? {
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
        atomic::sweep(&root.join("tmp")).map_err(write_err(root.join("tmp")))?;
        let log_path = root.join("actions.log");
        let mut actions = ActionLog::open(root, true).map_err(write_err(log_path.clone()))?;
        if actions.corrupt_frames > 0 {
            // Repair: keep every valid action, drop the damaged frames for good.
            let mut warnings = std::mem::take(&mut actions.load_warnings);
            let n = actions.corrupt_frames;
            actions
                .compact(root, &|_| true)
                .map_err(write_err(log_path.clone()))?;
            warnings.push(format!(
                "actions.log: repaired (rewritten without the {n} corrupt frame{})",
                if n == 1 { "" } else { "s" }
            ));
            warnings.append(&mut actions.load_warnings);
            actions.load_warnings = warnings;
        }
        let mut store = Store {
            root: root.to_path_buf(),
            blobs: Blobs::with_durability(
                root,
                if durable {
                    Durability::Batched
                } else {
                    Durability::Off
                },
            ),
            actions,
            next_run_seq: 1,
            _lock: Some(lock),
        };
        store.next_run_seq = store
            .run_ids()
            .iter()
            .filter_map(|i| run_seq(i))
            .max()
            .unwrap_or(0)
            + 1;
        Ok(store)
    }

    /// Opens read-only (no lock, nothing written): for `status`, `explain`, `show`, `cache
    /// stats`. A missing directory is [`StoreError::Missing`].
    pub fn open_reader(root: &Path) -> Result<Store, StoreError> {
        check_root(root, false)?;
        let actions = ActionLog::open(root, false).map_err(|source| StoreError::Io {
            path: root.join("actions.log"),
            source,
        })?;
        Ok(Store {
            root: root.to_path_buf(),
            blobs: Blobs::read_only(root),
            actions,
            next_run_seq: 0,
            _lock: None,
        })
    }

    /// [`Store::open_reader`], but a missing directory reads as an empty store; the flag
    /// says it was missing (so the caller can warn).
    pub fn open_reader_or_empty(root: &Path) -> Result<(Store, bool), StoreError> {
        match Store::open_reader(root) {
            Err(StoreError::Missing { .. }) => {
                let actions = ActionLog::open(root, false).map_err(|source| StoreError::Io {
                    path: root.join("actions.log"),
                    source,
                })?;
                Ok((
                    Store {
                        root: root.to_path_buf(),
                        blobs: Blobs::read_only(root),
                        actions,
                        next_run_seq: 0,
                        _lock: None,
                    },
                    true,
                ))
            }
            r => r.map(|s| (s, false)),
        }
    }

    /// Checks that every output in `outs` reads back intact (inline or blob); the first
    /// failure, described. Used on the requested outputs, which no consumer verifies.
    pub fn verify_outputs(&self, outs: &[OutRef]) -> Result<(), String> {
        for o in outs {
            self.read_output(o).map_err(|e| e.to_string())?;
        }
        Ok(())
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

    /// Run ids, oldest first: by run sequence number (ids from before sequence numbers
    /// first, by their time stamp), never by wall time.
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
        ids.sort_by(|a, b| (run_seq(a), a).cmp(&(run_seq(b), b)));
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
