//! The job-directory protocol: one job, run by `dag worker JOB_DIR` in another process (the
//! [`process`](super::process) executor) or on another host (a Slurm array task), so a remote
//! executor only has to start that command.
//!
//! ```text
//! JOB_DIR/job          written by the scheduler side before the worker starts ([`JobFile`])
//! JOB_DIR/result       written by the worker, atomically, as its last act ([`WorkerResult`])
//! JOB_DIR/cancel       created by the scheduler side to ask a running worker to stop
//! JOB_DIR/worker.log   the worker process's stdout and stderr (the process executor)
//! (scratch)           the stage's scratch root: a fresh dir outside the store (`scratch_root`)
//! ```
//!
//! Both files are framed the same way: magic (`DAGJ` job, `DAGR` result) · format u16 LE ·
//! postcard body · BLAKE3 of the body (32 bytes), so a torn or foreign file is refused, not
//! misread. The job file holds the node path, stage name and version, the node's params bytes
//! as the graph holds them, its key, the declared output count, the store directory and each
//! input by digest; inputs small enough to live inline in the action log (which a worker never
//! reads) travel in the job file with their digest, and are verified like blobs.
//!
//! The worker reads input blobs from the store (verifying digests), runs the stage, writes
//! output and log blobs, and reports digests, sizes, the small payloads, flags, timings, the
//! executor name and host, or the failure with its log tail. It takes no lock (the scheduler
//! that wrote the job holds the store's writer lock, and the worker works on its behalf) and
//! never opens the action log. A corrupt input blob it finds is dropped, as the local pool
//! does, so the producer's rerun can write it again.
use super::{Finished, InputError, InputSrc, Job, StageRun, read_blob, run_stage};
use crate::engine::digest::Digest;
use crate::engine::stage::{Inputs, Registry};
use crate::engine::store::atomic::write_atomic;
use crate::engine::store::blobs::Blobs;
use crate::engine::time::host_name;
use serde::{Deserialize, Serialize, de::DeserializeOwned};
use std::io;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Duration;

/// The job file's name inside a job directory.
pub const JOB_FILE: &str = "job";
/// The result file's name.
pub const RESULT_FILE: &str = "result";
/// Present when the worker should stop.
pub const CANCEL_FILE: &str = "cancel";
/// The worker process's output.
pub const LOG_FILE: &str = "worker.log";
const JOB_MAGIC: &[u8; 4] = b"DAGJ";
const RESULT_MAGIC: &[u8; 4] = b"DAGR";
/// Version of both files' layout; bump it when [`JobFile`] or [`WorkerResult`] change.
pub const FORMAT: u16 = 1;
/// How often a running worker looks for the cancel file.
const CANCEL_POLL: Duration = Duration::from_millis(20);

/// One input item of a job.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobItem {
    pub digest: Digest,
    /// The payload itself when it lives inline in the action log; otherwise it is a blob.
    pub inline: Option<Vec<u8>>,
}

/// One job, as the scheduler side writes it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct JobFile {
    /// The store directory (absolute): blobs are read from and written to `store/blobs`.
    pub store: PathBuf,
    /// Whether blob writes are fsynced.
    pub durable: bool,
    /// What the result's `executor` field says (`process`, `slurm:<jobid>`, …).
    pub executor: String,
    pub node: String,
    pub stage: String,
    pub stage_version: u32,
    /// The node's canonical params bytes, as the graph holds them.
    pub params: Vec<u8>,
    pub key: Digest,
    /// How many outputs the node declares.
    pub n_outputs: usize,
    /// Run resources (the worker enforces the timeout).
    pub resources: crate::engine::resources::Resources,
    /// Bound inputs in declared order: name, items.
    pub inputs: Vec<(String, Vec<JobItem>)>,
}

impl JobFile {
    /// The job file of `job`: inline inputs travel in it, blob inputs by digest; blobs live
    /// in `store` (absolute), and the result's `executor` field says `executor`.
    pub fn of(job: &Job, store: &Path, durable: bool, executor: &str) -> JobFile {
        JobFile {
            store: store.to_path_buf(),
            durable,
            executor: executor.into(),
            node: job.path.clone(),
            stage: job.stage.name().to_string(),
            stage_version: job.stage.version(),
            params: job.params_bytes.to_vec(),
            key: job.key,
            n_outputs: job.n_outputs,
            resources: (*job.resources).clone(),
            inputs: job
                .inputs
                .iter()
                .map(|(name, srcs)| {
                    let items = srcs
                        .iter()
                        .map(|s| JobItem {
                            digest: s.digest(),
                            inline: match s {
                                InputSrc::Bytes(b) => Some(b.to_vec()),
                                InputSrc::Blob { .. } => None,
                            },
                        })
                        .collect();
                    (name.clone(), items)
                })
                .collect(),
        }
    }
}

/// What the worker reports.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum WorkerResult {
    Done(Finished),
    Failed {
        error: String,
        log_tail: Option<String>,
        /// True when it stopped because it was asked to (cancel file or a signal).
        interrupted: bool,
    },
    /// An input blob was missing or corrupt.
    InputCorrupt {
        digest: Digest,
        detail: String,
    },
}

/// How `dag worker` ended; [`WorkerExit::code`] is its exit code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WorkerExit {
    /// The stage ran; outputs are written (exit 0).
    Done,
    /// The stage failed (exit 1).
    Failed,
    /// The job names a stage (or version) this binary does not have (exit 2).
    Refused,
    /// An input blob was missing or corrupt (exit 4).
    InputCorrupt,
    /// Stopped by the cancel file or a signal (exit 130).
    Interrupted,
}

impl WorkerExit {
    /// The process exit code.
    pub fn code(self) -> i32 {
        match self {
            WorkerExit::Done => 0,
            WorkerExit::Failed => 1,
            WorkerExit::Refused => 2,
            WorkerExit::InputCorrupt => 4,
            WorkerExit::Interrupted => 130,
        }
    }
}

/// A job directory that cannot be used.
#[derive(Debug, thiserror::Error)]
pub enum JobDirError {
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error("{path}: {reason}")]
    Bad { path: PathBuf, reason: String },
}

fn io_err(path: &Path) -> impl FnOnce(io::Error) -> JobDirError + '_ {
    move |source| JobDirError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn frame<T: Serialize>(magic: &[u8; 4], value: &T) -> Vec<u8> {
    let body = postcard::to_allocvec(value).expect("job file encode");
    let mut out = Vec::with_capacity(4 + 2 + body.len() + 32);
    out.extend_from_slice(magic);
    out.extend_from_slice(&FORMAT.to_le_bytes());
    out.extend_from_slice(&body);
    out.extend_from_slice(&Digest::of(&body).0);
    out
}

fn unframe<T: DeserializeOwned>(magic: &[u8; 4], path: &Path) -> Result<T, JobDirError> {
    let bytes = std::fs::read(path).map_err(io_err(path))?;
    let bad = |reason: String| JobDirError::Bad {
        path: path.to_path_buf(),
        reason,
    };
    if bytes.len() < 4 + 2 + 32 || &bytes[..4] != magic {
        return Err(bad(
            "not a dag job-directory file (bad magic or truncated)".into()
        ));
    }
    let format = u16::from_le_bytes([bytes[4], bytes[5]]);
    if format != FORMAT {
        return Err(bad(format!(
            "format {format}, this dag reads format {FORMAT} (scheduler and worker binaries differ)"
        )));
    }
    let (body, sum) = bytes[6..].split_at(bytes.len() - 6 - 32);
    if Digest::of(body).0[..] != *sum {
        return Err(bad("checksum mismatch (torn or corrupt)".into()));
    }
    postcard::from_bytes(body).map_err(|e| bad(format!("does not decode: {e}")))
}

/// Creates `dir` and writes its job file.
pub fn write_job(dir: &Path, job: &JobFile) -> Result<(), JobDirError> {
    std::fs::create_dir_all(dir).map_err(io_err(dir))?;
    let path = dir.join(JOB_FILE);
    write_atomic(dir, &path, &frame(JOB_MAGIC, job), false).map_err(io_err(&path))
}

/// Reads a job directory's job file.
pub fn read_job(dir: &Path) -> Result<JobFile, JobDirError> {
    unframe(JOB_MAGIC, &dir.join(JOB_FILE))
}

/// Writes the result file (atomically: the scheduler side never sees half of one).
pub fn write_result(dir: &Path, result: &WorkerResult) -> Result<(), JobDirError> {
    let path = dir.join(RESULT_FILE);
    write_atomic(dir, &path, &frame(RESULT_MAGIC, result), false).map_err(io_err(&path))
}

/// Reads a job directory's result file.
pub fn read_result(dir: &Path) -> Result<WorkerResult, JobDirError> {
    unframe(RESULT_MAGIC, &dir.join(RESULT_FILE))
}

/// Runs the job in `dir` (the body of `dag worker`): resolves its stage in `registry`, runs
/// it, writes blobs and the result file. `cancel` is set by a signal handler; the cancel file
/// is watched too. `Err` only when the job file is unusable or the result cannot be written.
pub fn run_job_dir(
    dir: &Path,
    registry: &Registry,
    cancel: &AtomicBool,
) -> Result<WorkerExit, JobDirError> {
    let job = read_job(dir)?;
    let stop = AtomicBool::new(false);
    let finished = AtomicBool::new(false);
    let (result, exit) = std::thread::scope(|scope| {
        scope.spawn(|| {
            let flag = dir.join(CANCEL_FILE);
            while !finished.load(Ordering::Relaxed) {
                if cancel.load(Ordering::Relaxed) || flag.exists() {
                    stop.store(true, Ordering::Relaxed);
                    return;
                }
                std::thread::sleep(CANCEL_POLL);
            }
        });
        let r = run_job(&job, registry, &stop);
        finished.store(true, Ordering::Relaxed);
        r
    });
    write_result(dir, &result)?;
    Ok(exit)
}

fn failed(error: String, log_tail: Option<String>, exit: WorkerExit) -> (WorkerResult, WorkerExit) {
    let result = WorkerResult::Failed {
        error,
        log_tail,
        interrupted: exit == WorkerExit::Interrupted,
    };
    (result, exit)
}

fn run_job(job: &JobFile, registry: &Registry, stop: &AtomicBool) -> (WorkerResult, WorkerExit) {
    let Some(stage) = registry.get(&job.stage) else {
        let error = format!(
            "this dag binary has no stage {:?} (node {}); scheduler and worker binaries differ",
            job.stage, job.node
        );
        return failed(error, None, WorkerExit::Refused);
    };
    if stage.version() != job.stage_version {
        let error = format!(
            "stage {} is version {} in this dag binary, the job asks for version {}",
            job.stage,
            stage.version(),
            job.stage_version
        );
        return failed(error, None, WorkerExit::Refused);
    }
    let blobs = Blobs::new(&job.store, job.durable);
    let mut items = Vec::with_capacity(job.inputs.len());
    for (name, srcs) in &job.inputs {
        let mut v = Vec::with_capacity(srcs.len());
        for s in srcs {
            let bytes = match &s.inline {
                Some(b) if Digest::of(b) == s.digest => b.clone(),
                Some(_) => {
                    let error = format!(
                        "inline input {name} ({}) in the job file does not match its digest",
                        s.digest.short()
                    );
                    return failed(error, None, WorkerExit::Failed);
                }
                None => match read_blob(&blobs, &s.digest) {
                    Ok(b) => b,
                    Err(InputError::Corrupt { digest, detail }) => {
                        let result = WorkerResult::InputCorrupt { digest, detail };
                        return (result, WorkerExit::InputCorrupt);
                    }
                    Err(InputError::Other(e)) => return failed(e, None, WorkerExit::Failed),
                },
            };
            v.push(Arc::new(bytes));
        }
        items.push((name.clone(), v));
    }
    let scratch_dir = match super::scratch_root() {
        Ok(d) => d,
        Err(e) => {
            let error = format!("scratch dir in {}: {e}", std::env::temp_dir().display());
            return failed(error, None, WorkerExit::Failed);
        }
    };
    let scratch = scratch_dir.path().to_path_buf();
    let run = StageRun {
        path: &job.node,
        stage: &**stage,
        params_bytes: &job.params,
        n_outputs: job.n_outputs,
        scratch: &scratch,
        cancel: stop,
        resources: &job.resources,
    };
    match run_stage(&run, &Inputs { items }, &blobs) {
        Ok(ran) => (
            WorkerResult::Done(ran.on(&job.executor, &host_name())),
            WorkerExit::Done,
        ),
        Err(e) if stop.load(Ordering::Relaxed) => {
            failed(e.message, e.log_tail, WorkerExit::Interrupted)
        }
        Err(e) => failed(e.message, e.log_tail, WorkerExit::Failed),
    }
}
