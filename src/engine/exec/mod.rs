//! Executors: where a dirty node's stage actually runs.
//!
//! The scheduler hands each dirty node to an [`Executor`] as a [`Job`] and takes a
//! [`JobResult`] back; it never knows whether the stage ran on a thread of this process
//! ([`local`]), in a child `dag worker` process ([`process`]) or on a cluster node. A cache
//! hit never reaches an executor.
//!
//! **Only the scheduler writes the action log; workers write blobs.** A worker (a pool
//! thread, a `dag worker` process) reads its inputs (verifying their digests), runs the
//! stage, writes the outputs larger than [`INLINE_MAX`] and the stage's log as blob files,
//! and reports digests, sizes, the small payloads themselves, flags and timings. The
//! scheduler, which holds the store's writer lock, turns that report into the
//! [`ActionRecord`](crate::engine::record::ActionRecord) it appends to `actions.log`. So a
//! worker needs no lock and no view of the log: a blob is named by its digest, so writing
//! one twice, or from two hosts, is harmless; a record is what makes it a result.
//!
//! [`worker`] is the job-directory protocol a process-based executor uses to run one job
//! elsewhere, and the entry point of `dag worker`; [`process`] runs it as child processes,
//! [`slurm`] as Slurm array tasks.
pub mod local;
pub mod process;
pub mod slurm;
pub mod worker;

use crate::engine::digest::Digest;
use crate::engine::dirty::DirtyReason;
use crate::engine::graph::NodeId;
use crate::engine::stage::{Inputs, Stage, StageCtx, StageError};
use crate::engine::store::actions::INLINE_MAX;
use crate::engine::store::blobs::{BlobError, Blobs};
use crate::engine::time::unix_ms;
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

pub use local::LocalExecutor;
pub use process::ProcessExecutor;
pub use slurm::SlurmExecutor;

/// Where an input's bytes come from.
pub enum InputSrc {
    /// Already in memory (inline in the action log).
    Bytes(Arc<Vec<u8>>),
    /// In a blob file, produced by `producer`.
    Blob { digest: Digest, producer: NodeId },
}

impl InputSrc {
    /// The digest of these bytes (hashed for inline ones).
    pub fn digest(&self) -> Digest {
        match self {
            InputSrc::Bytes(b) => Digest::of(b),
            InputSrc::Blob { digest, .. } => *digest,
        }
    }
}

/// A job's bound inputs in declared order: input name, its items.
pub type JobInputs = Vec<(String, Vec<InputSrc>)>;

/// One node to execute: everything a worker needs, owned, so it can cross threads or be
/// written to a job file.
pub struct Job {
    pub node: NodeId,
    /// The node's path (for messages and the stage context).
    pub path: String,
    pub stage: Arc<dyn Stage>,
    /// The node's canonical params bytes, as the graph holds them.
    pub params_bytes: Box<[u8]>,
    /// How many outputs the node declares (a stage returning another count fails).
    pub n_outputs: usize,
    /// Run resources (timeout, cpus…): how to run it, not in the key.
    pub resources: Arc<crate::engine::resources::Resources>,
    pub key: Digest,
    pub why: Vec<DirtyReason>,
    pub inputs: JobInputs,
}

impl Job {
    /// The producer of the blob input `digest`, if the job has one.
    pub fn producer_of(&self, digest: &Digest) -> Option<NodeId> {
        self.inputs
            .iter()
            .flat_map(|(_, srcs)| srcs)
            .find_map(|s| match s {
                InputSrc::Blob {
                    digest: d,
                    producer,
                } if d == digest => Some(*producer),
                _ => None,
            })
    }
}

/// One produced output.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Produced {
    pub digest: Digest,
    pub size: u64,
    /// The payload when small enough to be stored inline in the action log (otherwise the
    /// worker has written it as a blob file).
    pub inline: Option<Vec<u8>>,
}

/// What a successful job produced, and where and when it ran.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Finished {
    pub outputs: Vec<Produced>,
    /// Digest of the stage's log blob, when it produced one.
    pub log: Option<Digest>,
    pub flags: Vec<String>,
    pub started_unix_ms: u64,
    pub duration_ms: f64,
    /// The executor that ran it (`local`, `process`, `slurm:<jobid>`): the record's
    /// `executor` field.
    pub executor: String,
    /// The host it ran on: the record's `host` field.
    pub host: String,
}

/// What a job came back with.
pub enum JobResult {
    Done {
        job: Job,
        done: Finished,
    },
    Failed {
        job: Job,
        error: String,
        log_tail: Option<String>,
    },
    /// The input blob `digest` was missing or corrupt: its producer must be recomputed first.
    InputCorrupt {
        job: Job,
        digest: Digest,
        detail: String,
    },
}

/// An executor that can no longer deliver results.
#[derive(Debug, thiserror::Error)]
#[error("executor {executor}: {reason}")]
pub struct ExecError {
    pub executor: String,
    pub reason: String,
}

/// Runs jobs somewhere. The scheduler submits a job once its inputs are known, then waits for
/// results; every submitted job comes back exactly once from [`Executor::next`] (a job that
/// could not even be started comes back as [`JobResult::Failed`]).
pub trait Executor {
    /// Short name (`local`, `process`, …), for messages.
    fn name(&self) -> &str;
    /// Hands over a job (starts it now or queues it). Must not block for long.
    fn submit(&mut self, job: Job);
    /// The next finished job, waiting up to `timeout`; `Ok(None)` when none finished in time.
    fn next(&mut self, timeout: Duration) -> Result<Option<JobResult>, ExecError>;
    /// The run is being interrupted: ask running jobs to stop and do not start queued ones
    /// (both still come back from `next`, as failures).
    fn cancel(&mut self);
    /// What a batch executor submitted (`None` for executors that submit nothing).
    fn submissions(&self) -> Option<Submissions> {
        None
    }
}

/// What a batch executor handed to its scheduler (the run's `--json` `submissions`).
#[derive(Debug, Clone, Default, PartialEq, Eq, Serialize)]
pub struct Submissions {
    /// Batch submissions (`sbatch` calls, one per array).
    pub batches: u64,
    /// Jobs in them (array tasks).
    pub tasks: u64,
    /// Finished results of an earlier run's jobs, taken over without submitting anything.
    pub adopted_results: u64,
    /// Jobs of an earlier run still queued or running, waited for instead of resubmitted.
    pub adopted_running: u64,
}

/// A job that never started because the run was interrupted.
pub fn interrupted(job: Job) -> JobResult {
    JobResult::Failed {
        job,
        error: "interrupted before it started".into(),
        log_tail: None,
    }
}

/// A worker's report must match its job: one output per declared output, inline payloads
/// that hash to their digest, blob files that exist (and, with `read_blobs`, read back
/// verified: for results an earlier run left behind).
pub fn check_report(
    job: &Job,
    done: &Finished,
    blobs: &Blobs,
    read_blobs: bool,
) -> Result<(), String> {
    if done.outputs.len() != job.n_outputs {
        return Err(format!(
            "the worker reported {} outputs, the node declares {}",
            done.outputs.len(),
            job.n_outputs
        ));
    }
    for p in &done.outputs {
        let ok = match &p.inline {
            Some(b) => Digest::of(b) == p.digest && b.len() as u64 == p.size,
            None if read_blobs => blobs.get(&p.digest).is_ok(),
            None => blobs.path(&p.digest).is_file(),
        };
        if !ok {
            return Err(format!(
                "the worker reported output {} but its bytes do not match",
                p.digest.short()
            ));
        }
    }
    Ok(())
}

/// Why a job's inputs could not be read.
pub enum InputError {
    /// The input blob `digest` is missing or corrupt: its producer must run again.
    Corrupt { digest: Digest, detail: String },
    /// Any other read failure (the job fails).
    Other(String),
}

/// Reads a job's inputs: inline bytes as they are, blob files verified against their digest.
pub fn load_inputs(srcs: &[(String, Vec<InputSrc>)], blobs: &Blobs) -> Result<Inputs, InputError> {
    let mut items = Vec::with_capacity(srcs.len());
    for (name, srcs) in srcs {
        let mut v = Vec::with_capacity(srcs.len());
        for s in srcs {
            match s {
                InputSrc::Bytes(b) => v.push(b.clone()),
                InputSrc::Blob { digest, .. } => v.push(Arc::new(read_blob(blobs, digest)?)),
            }
        }
        items.push((name.clone(), v));
    }
    Ok(Inputs { items })
}

/// Reads one input blob, verified.
pub fn read_blob(blobs: &Blobs, digest: &Digest) -> Result<Vec<u8>, InputError> {
    blobs.get(digest).map_err(|e| match e {
        BlobError::Missing { .. } | BlobError::Corrupt { .. } => InputError::Corrupt {
            digest: *digest,
            detail: e.to_string(),
        },
        BlobError::Io { .. } => InputError::Other(e.to_string()),
    })
}

/// One stage invocation, wherever it runs.
pub struct StageRun<'a> {
    pub path: &'a str,
    pub stage: &'a dyn Stage,
    pub params_bytes: &'a [u8],
    pub n_outputs: usize,
    pub scratch: &'a Path,
    pub cancel: &'a AtomicBool,
    pub resources: &'a crate::engine::resources::Resources,
}

/// Timing and products of a stage run, before the executor adds its name and host.
pub struct Ran {
    pub outputs: Vec<Produced>,
    pub log: Option<Digest>,
    pub flags: Vec<String>,
    pub started_unix_ms: u64,
    pub duration_ms: f64,
}

impl Ran {
    /// Adds where it ran.
    pub fn on(self, executor: &str, host: &str) -> Finished {
        Finished {
            outputs: self.outputs,
            log: self.log,
            flags: self.flags,
            started_unix_ms: self.started_unix_ms,
            duration_ms: self.duration_ms,
            executor: executor.to_string(),
            host: host.to_string(),
        }
    }
}

/// Runs the stage on loaded inputs, hashes its outputs and writes the large ones and its log
/// as blobs. A panicking stage fails (with the panic message) instead of taking its worker
/// down.
pub fn run_stage(r: &StageRun<'_>, inputs: &Inputs, blobs: &Blobs) -> Result<Ran, StageError> {
    let ctx = StageCtx {
        node: r.path,
        scratch_root: r.scratch,
        cancel: r.cancel,
        resources: r.resources,
    };
    // Decoded as `Node::params` does: the bytes are the graph's canonical encoding.
    let params = postcard::from_bytes(r.params_bytes)
        .map_err(|e| StageError::msg(format!("params bytes do not decode: {e}")))?;
    let started_unix_ms = unix_ms();
    let t0 = Instant::now();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        r.stage.run(&ctx, &params, inputs)
    }))
    .unwrap_or_else(|panic| {
        let msg = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic payload".into());
        Err(StageError::msg(format!(
            "stage {} panicked: {msg} (a bug: please report it with this node's inputs)",
            r.stage.name()
        )))
    });
    let duration_ms = t0.elapsed().as_secs_f64() * 1e3;
    let out = result?;
    if out.payloads.len() != r.n_outputs {
        return Err(StageError::msg(format!(
            "stage {} returned {} outputs but declares {}",
            r.stage.name(),
            out.payloads.len(),
            r.n_outputs
        )));
    }
    let mut produced = Vec::with_capacity(out.payloads.len());
    for p in out.payloads {
        let digest = Digest::of(&p);
        let size = p.len() as u64;
        let inline = if p.len() <= INLINE_MAX {
            Some(p)
        } else {
            blobs
                .put(&p, &digest)
                .map_err(|e| StageError::msg(format!("writing output blob: {e}")))?;
            None
        };
        produced.push(Produced {
            digest,
            size,
            inline,
        });
    }
    let log = match out.log {
        Some(l) => {
            let d = Digest::of(&l);
            blobs
                .put(&l, &d)
                .map_err(|e| StageError::msg(format!("writing log blob: {e}")))?;
            Some(d)
        }
        None => None,
    };
    Ok(Ran {
        outputs: produced,
        log,
        flags: out.flags,
        started_unix_ms,
        duration_ms,
    })
}

/// Prefix of scratch roots: `dag-scratch-<pid>-<random>` under the system temp dir.
const SCRATCH_PREFIX: &str = "dag-scratch-";

/// A fresh scratch root for stages, **outside the store** (under the system temp dir, or
/// `TMPDIR`), so a command that deletes `../..` of its working directory cannot reach the
/// cache. Removed when dropped; roots left by a killed process (its pid no longer running)
/// are swept first, as the store sweeps its `tmp/`.
pub fn scratch_root() -> std::io::Result<tempfile::TempDir> {
    let tmp = std::env::temp_dir();
    sweep_dead_scratch(&tmp);
    tempfile::Builder::new()
        .prefix(&format!("{SCRATCH_PREFIX}{}-", std::process::id()))
        .tempdir_in(tmp)
}

/// Removes `dag-scratch-<pid>-*` dirs whose process is gone (Linux: no `/proc/<pid>`).
fn sweep_dead_scratch(tmp: &Path) {
    if !Path::new("/proc/self").exists() {
        return; // cannot tell live from dead here: leave them
    }
    let Ok(entries) = std::fs::read_dir(tmp) else {
        return;
    };
    for e in entries.flatten() {
        let name = e.file_name();
        let Some(rest) = name.to_str().and_then(|n| n.strip_prefix(SCRATCH_PREFIX)) else {
            continue;
        };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        if !Path::new(&format!("/proc/{pid}")).exists() {
            let _ = std::fs::remove_dir_all(e.path());
        }
    }
}
