//! Local executor: a pool of worker threads in this process taking jobs from the scheduler.
//!
//! A worker thread reads the job's blob inputs (verifying them), runs the stage, hashes the
//! outputs and writes the large ones as blob files; the scheduler thread owns the action log.
//! The threads start with the first submitted job, so a run that is all cache hits spawns
//! none, and are joined when the executor is dropped.
use super::{ExecError, Executor, InputError, Job, JobResult, StageRun, load_inputs, run_stage};
use crate::engine::store::blobs::Blobs;
use crate::engine::time::host_name;
use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, mpsc};
use std::thread::JoinHandle;
use std::time::Duration;

/// What every worker thread shares.
struct Shared {
    blobs: Blobs,
    scratch: PathBuf,
    cancel: AtomicBool,
    host: String,
}

/// The running threads.
struct Pool {
    jobs: Option<mpsc::Sender<Job>>,
    results: mpsc::Receiver<JobResult>,
    threads: Vec<JoinHandle<()>>,
}

/// Runs jobs on `n` threads of this process (`dag run --executor local`, the default).
pub struct LocalExecutor {
    n: usize,
    blobs: Blobs,
    scratch: PathBuf,
    shared: Option<Arc<Shared>>,
    pool: Option<Pool>,
}

impl LocalExecutor {
    /// `n` worker threads reading and writing `blobs`, with stage scratch dirs under `scratch`.
    pub fn new(n: usize, blobs: Blobs, scratch: PathBuf) -> LocalExecutor {
        LocalExecutor {
            n: n.max(1),
            blobs,
            scratch,
            shared: None,
            pool: None,
        }
    }

    fn pool(&mut self) -> &mut Pool {
        if self.pool.is_none() {
            let shared = Arc::new(Shared {
                blobs: self.blobs.clone(),
                scratch: self.scratch.clone(),
                cancel: AtomicBool::new(false),
                host: host_name(),
            });
            let (jtx, jrx) = mpsc::channel::<Job>();
            let (rtx, rrx) = mpsc::channel::<JobResult>();
            let jrx = Arc::new(Mutex::new(jrx));
            let threads = (0..self.n)
                .map(|_| {
                    let (jrx, rtx, shared) = (jrx.clone(), rtx.clone(), shared.clone());
                    std::thread::spawn(move || {
                        loop {
                            let job = match jrx.lock() {
                                Ok(rx) => rx.recv(),
                                Err(_) => return,
                            };
                            let Ok(job) = job else { return };
                            if rtx.send(execute(&shared, job)).is_err() {
                                return;
                            }
                        }
                    })
                })
                .collect();
            self.shared = Some(shared);
            self.pool = Some(Pool {
                jobs: Some(jtx),
                results: rrx,
                threads,
            });
        }
        self.pool.as_mut().expect("just spawned")
    }
}

impl Executor for LocalExecutor {
    fn name(&self) -> &str {
        "local"
    }

    fn submit(&mut self, job: Job) {
        if let Some(tx) = &self.pool().jobs {
            // Cannot fail while the pool lives: the receiver is held by the threads, and a
            // thread only leaves its loop when the sender is gone.
            let _ = tx.send(job);
        }
    }

    fn next(&mut self, timeout: Duration) -> Result<Option<JobResult>, ExecError> {
        let Some(pool) = &self.pool else {
            return Ok(None);
        };
        match pool.results.recv_timeout(timeout) {
            Ok(r) => Ok(Some(r)),
            Err(mpsc::RecvTimeoutError::Timeout) => Ok(None),
            Err(mpsc::RecvTimeoutError::Disconnected) => Err(ExecError {
                executor: "local".into(),
                reason: "every worker thread has exited".into(),
            }),
        }
    }

    fn cancel(&mut self) {
        if let Some(s) = &self.shared {
            s.cancel.store(true, Ordering::Relaxed);
        }
    }
}

impl Drop for LocalExecutor {
    fn drop(&mut self) {
        if let Some(mut pool) = self.pool.take() {
            pool.jobs = None;
            for t in pool.threads {
                let _ = t.join();
            }
        }
    }
}

/// Executes one job on a worker thread.
fn execute(shared: &Shared, job: Job) -> JobResult {
    if shared.cancel.load(Ordering::Relaxed) {
        // Queued before an interrupt: do not start it (the scheduler reports it not run).
        return JobResult::Failed {
            job,
            error: "interrupted before it started".into(),
            log_tail: None,
        };
    }
    let inputs = match load_inputs(&job.inputs, &shared.blobs) {
        Ok(i) => i,
        Err(InputError::Corrupt { digest, detail }) => {
            return JobResult::InputCorrupt {
                job,
                digest,
                detail,
            };
        }
        Err(InputError::Other(error)) => {
            return JobResult::Failed {
                job,
                error,
                log_tail: None,
            };
        }
    };
    let run = StageRun {
        path: &job.path,
        stage: &*job.stage,
        params_bytes: &job.params_bytes,
        n_outputs: job.n_outputs,
        scratch: &shared.scratch,
        cancel: &shared.cancel,
        resources: &job.resources,
    };
    match run_stage(&run, &inputs, &shared.blobs) {
        Ok(ran) => JobResult::Done {
            done: ran.on("local", &shared.host),
            job,
        },
        Err(e) => JobResult::Failed {
            job,
            error: e.message,
            log_tail: e.log_tail,
        },
    }
}
