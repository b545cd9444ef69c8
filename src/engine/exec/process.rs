//! Process executor: every job runs as a child `dag worker JOB_DIR` through the
//! job-directory protocol of [`super::worker`] (`dag run --executor process`).
//!
//! It proves the executor seam end to end on one host: the child shares nothing with the
//! scheduler but the store's blob directory and its job directory, as a Slurm array task on
//! another node will. Job directories live under the store's `tmp/jobs/` (swept when a writer
//! opens the store, so a killed run leaves nothing behind) and are removed once the result is
//! read. At most `n` children run at once; the rest wait in a queue.
use super::worker::{self, CANCEL_FILE, JobFile, LOG_FILE, WorkerResult};
use super::{ExecError, Executor, Job, JobResult, check_report, interrupted};
use crate::engine::builtin::command::tail;
use crate::engine::store::Store;
use crate::engine::store::blobs::Blobs;
use std::collections::{HashMap, VecDeque};
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Command, ExitStatus, Stdio};
use std::sync::mpsc;
use std::time::Duration;

/// The executor's name, also the `executor` field of the records of the jobs it runs.
pub const NAME: &str = "process";
/// Lines of `worker.log` reported when a worker dies without a result.
const TAIL_LINES: usize = 20;

/// A started child.
struct Running {
    job: Job,
    dir: PathBuf,
}

/// Runs jobs as `exe worker JOB_DIR` child processes, `n` at a time.
pub struct ProcessExecutor {
    n: usize,
    exe: PathBuf,
    store: PathBuf,
    blobs: Blobs,
    jobs_dir: PathBuf,
    queue: VecDeque<Job>,
    running: HashMap<u64, Running>,
    exited_tx: mpsc::Sender<(u64, io::Result<ExitStatus>)>,
    exited: mpsc::Receiver<(u64, io::Result<ExitStatus>)>,
    /// Results known without waiting (a child that could not start, a cancelled queue).
    ready: VecDeque<JobResult>,
    seq: u64,
    cancelled: bool,
}

impl ProcessExecutor {
    /// Runs `n` children at a time of the `dag` binary `exe` (`std::env::current_exe()` for
    /// `dag run`) on `store`'s blobs.
    pub fn new(n: usize, store: &Store, exe: PathBuf) -> io::Result<ProcessExecutor> {
        let root = std::path::absolute(&store.root)?;
        let (exited_tx, exited) = mpsc::channel();
        Ok(ProcessExecutor {
            n: n.max(1),
            exe,
            blobs: store.blobs.clone(),
            jobs_dir: root.join("tmp").join("jobs"),
            store: root,
            queue: VecDeque::new(),
            running: HashMap::new(),
            exited_tx,
            exited,
            ready: VecDeque::new(),
            seq: 0,
            cancelled: false,
        })
    }

    /// Starts queued jobs while fewer than `n` run.
    fn start_queued(&mut self) {
        while self.running.len() < self.n
            && let Some(job) = self.queue.pop_front()
        {
            self.seq += 1;
            let id = self.seq;
            let dir = self
                .jobs_dir
                .join(format!("{}-{id:06}", std::process::id()));
            match self.spawn(&dir, &job, id) {
                Ok(()) => {
                    self.running.insert(id, Running { job, dir });
                }
                Err(error) => {
                    let _ = std::fs::remove_dir_all(&dir);
                    self.ready.push_back(JobResult::Failed {
                        job,
                        error,
                        log_tail: None,
                    });
                }
            }
        }
    }

    /// Writes the job directory and starts its worker; a thread waits for it.
    fn spawn(&self, dir: &Path, job: &Job, id: u64) -> Result<(), String> {
        worker::write_job(
            dir,
            &JobFile::of(job, &self.store, self.blobs.durable(), NAME),
        )
        .map_err(|e| format!("job directory: {e}"))?;
        let log_path = dir.join(LOG_FILE);
        let log =
            std::fs::File::create(&log_path).map_err(|e| format!("{}: {e}", log_path.display()))?;
        let log2 = log
            .try_clone()
            .map_err(|e| format!("{}: {e}", log_path.display()))?;
        let mut child = Command::new(&self.exe)
            .arg("worker")
            .arg(dir)
            .stdin(Stdio::null())
            .stdout(log)
            .stderr(log2)
            .spawn()
            .map_err(|e| format!("cannot start {} worker: {e}", self.exe.display()))?;
        let tx = self.exited_tx.clone();
        std::thread::spawn(move || {
            let _ = tx.send((id, child.wait()));
        });
        Ok(())
    }

    /// Turns an exited child's job directory into its result, then removes the directory.
    fn collect(&mut self, id: u64, status: io::Result<ExitStatus>) -> Option<JobResult> {
        let Running { job, dir } = self.running.remove(&id)?;
        let result = match worker::read_result(&dir) {
            Ok(WorkerResult::Done(done)) => match check_report(&job, &done, &self.blobs, false) {
                Ok(()) => JobResult::Done { job, done },
                Err(error) => JobResult::Failed {
                    job,
                    error,
                    log_tail: None,
                },
            },
            Ok(WorkerResult::Failed {
                error, log_tail, ..
            }) => JobResult::Failed {
                job,
                error,
                log_tail,
            },
            Ok(WorkerResult::InputCorrupt { digest, detail }) => JobResult::InputCorrupt {
                job,
                digest,
                detail,
            },
            Err(e) => {
                let how = match status {
                    Ok(s) => s.to_string(),
                    Err(e) => format!("an unknown status ({e})"),
                };
                let log = std::fs::read(dir.join(LOG_FILE)).unwrap_or_default();
                JobResult::Failed {
                    job,
                    error: format!("dag worker {how} without a result ({e})"),
                    log_tail: Some(tail(&log, TAIL_LINES)).filter(|t| !t.is_empty()),
                }
            }
        };
        let _ = std::fs::remove_dir_all(&dir);
        Some(result)
    }
}

impl Executor for ProcessExecutor {
    fn name(&self) -> &str {
        NAME
    }

    fn submit(&mut self, job: Job) {
        if self.cancelled {
            self.ready.push_back(interrupted(job));
            return;
        }
        self.queue.push_back(job);
        self.start_queued();
    }

    fn next(&mut self, timeout: Duration) -> Result<Option<JobResult>, ExecError> {
        self.start_queued();
        if let Some(r) = self.ready.pop_front() {
            return Ok(Some(r));
        }
        if self.running.is_empty() {
            return Err(ExecError {
                executor: NAME.into(),
                reason: "asked for a result with no job in flight".into(),
            });
        }
        match self.exited.recv_timeout(timeout) {
            Ok((id, status)) => {
                let r = self.collect(id, status);
                self.start_queued();
                Ok(r.or_else(|| self.ready.pop_front()))
            }
            Err(mpsc::RecvTimeoutError::Timeout) => Ok(None),
            Err(mpsc::RecvTimeoutError::Disconnected) => Err(ExecError {
                executor: NAME.into(),
                reason: "lost the channel of exited workers".into(),
            }),
        }
    }

    fn cancel(&mut self) {
        self.cancelled = true;
        for r in self.running.values() {
            let _ = std::fs::write(r.dir.join(CANCEL_FILE), b"");
        }
        while let Some(job) = self.queue.pop_front() {
            self.ready.push_back(interrupted(job));
        }
    }
}

impl Drop for ProcessExecutor {
    /// Children still running (the scheduler stopped early) are asked to stop; their job
    /// directories are swept by the next writer of the store.
    fn drop(&mut self) {
        if !self.running.is_empty() {
            self.cancel();
        }
    }
}
