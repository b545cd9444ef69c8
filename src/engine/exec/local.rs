//! Local executor: a pool of worker threads taking jobs from the scheduler.
//!
//! A worker reads the job's blob inputs (verifying them), runs the stage, hashes the
//! outputs and writes the large ones as blob files; the scheduler thread owns the action log.
use crate::engine::digest::Digest;
use crate::engine::dirty::DirtyReason;
use crate::engine::graph::{Graph, NodeId};
use crate::engine::stage::{Inputs, StageCtx};
use crate::engine::store::actions::INLINE_MAX;
use crate::engine::store::blobs::{BlobError, Blobs};
use crate::engine::time::unix_ms;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::{Arc, Mutex, mpsc};
use std::time::Instant;

/// Where an input's bytes come from.
pub enum InputSrc {
    /// Already in memory (inline in the action log).
    Bytes(Arc<Vec<u8>>),
    /// In a blob file, produced by `producer`.
    Blob { digest: Digest, producer: NodeId },
}

/// One node to execute.
pub struct Job {
    pub node: NodeId,
    pub key: Digest,
    pub why: Vec<DirtyReason>,
    pub inputs: Vec<(String, Vec<InputSrc>)>,
}

/// One produced output.
pub struct Produced {
    pub digest: Digest,
    pub size: u64,
    /// The payload when small enough to be stored inline in the action log.
    pub inline: Option<Vec<u8>>,
}

/// What a job came back with.
pub enum JobResult {
    Done {
        job: Job,
        outputs: Vec<Produced>,
        log: Option<Digest>,
        flags: Vec<String>,
        started_unix_ms: u64,
        duration_ms: f64,
    },
    Failed {
        job: Job,
        error: String,
        log_tail: Option<String>,
    },
    /// An input blob was missing or corrupt: its producer must be recomputed first.
    InputCorrupt {
        job: Job,
        producer: NodeId,
        detail: String,
    },
}

/// Executes one job (called on a worker thread).
pub fn execute(
    graph: &Graph,
    blobs: &Blobs,
    scratch: &Path,
    cancel: &AtomicBool,
    job: Job,
) -> JobResult {
    let node = &graph.nodes[job.node];
    if cancel.load(std::sync::atomic::Ordering::Relaxed) {
        // Queued before an interrupt: do not start it (the scheduler reports it not run).
        return JobResult::Failed {
            job,
            error: "interrupted before it started".into(),
            log_tail: None,
        };
    }
    let mut items = Vec::with_capacity(job.inputs.len());
    for (name, srcs) in &job.inputs {
        let mut v = Vec::with_capacity(srcs.len());
        for s in srcs {
            match s {
                InputSrc::Bytes(b) => v.push(b.clone()),
                InputSrc::Blob { digest, producer } => match blobs.get(digest) {
                    Ok(b) => v.push(Arc::new(b)),
                    Err(e @ (BlobError::Missing { .. } | BlobError::Corrupt { .. })) => {
                        let producer = *producer;
                        return JobResult::InputCorrupt {
                            job,
                            producer,
                            detail: e.to_string(),
                        };
                    }
                    Err(e) => {
                        return JobResult::Failed {
                            job,
                            error: e.to_string(),
                            log_tail: None,
                        };
                    }
                },
            }
        }
        items.push((name.clone(), v));
    }
    let inputs = Inputs { items };
    let ctx = StageCtx {
        node: &node.path,
        scratch_root: scratch,
        cancel,
        resources: &node.resources,
    };
    let started_unix_ms = unix_ms();
    let t0 = Instant::now();
    // A panicking stage fails its node (with the panic message) instead of taking the
    // worker thread, and with it the whole run, down.
    let params = node.params();
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        node.stage.run(&ctx, &params, &inputs)
    }))
    .unwrap_or_else(|panic| {
        let msg = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic payload".into());
        Err(crate::engine::stage::StageError::msg(format!(
            "stage {} panicked: {msg} (a bug: please report it with this node's inputs)",
            node.stage.name()
        )))
    });
    let duration_ms = t0.elapsed().as_secs_f64() * 1e3;
    let out = match result {
        Ok(o) => o,
        Err(e) => {
            return JobResult::Failed {
                job,
                error: e.message,
                log_tail: e.log_tail,
            };
        }
    };
    if out.payloads.len() != node.outputs.len() {
        let error = format!(
            "stage {} returned {} outputs but declares {}",
            node.stage.name(),
            out.payloads.len(),
            node.outputs.len()
        );
        return JobResult::Failed {
            job,
            error,
            log_tail: None,
        };
    }
    let mut produced = Vec::with_capacity(out.payloads.len());
    for p in out.payloads {
        let digest = Digest::of(&p);
        let size = p.len() as u64;
        if p.len() <= INLINE_MAX {
            produced.push(Produced {
                digest,
                size,
                inline: Some(p),
            });
        } else {
            if let Err(e) = blobs.put(&p, &digest) {
                return JobResult::Failed {
                    job,
                    error: format!("writing output blob: {e}"),
                    log_tail: None,
                };
            }
            produced.push(Produced {
                digest,
                size,
                inline: None,
            });
        }
    }
    let log = match out.log {
        Some(l) => {
            let d = Digest::of(&l);
            if let Err(e) = blobs.put(&l, &d) {
                return JobResult::Failed {
                    job,
                    error: format!("writing log blob: {e}"),
                    log_tail: None,
                };
            }
            Some(d)
        }
        None => None,
    };
    JobResult::Done {
        job,
        outputs: produced,
        log,
        flags: out.flags,
        started_unix_ms,
        duration_ms,
    }
}

/// A fixed pool of worker threads inside a `std::thread::scope`.
pub struct Pool {
    pub jobs: mpsc::Sender<Job>,
    pub results: mpsc::Receiver<JobResult>,
}

impl Pool {
    /// Spawns `n` workers on `scope`.
    pub fn spawn<'scope, 'env: 'scope>(
        scope: &'scope std::thread::Scope<'scope, 'env>,
        n: usize,
        graph: &'env Graph,
        blobs: &'env Blobs,
        scratch: &'env Path,
        cancel: &'env AtomicBool,
    ) -> Pool {
        let (jtx, jrx) = mpsc::channel::<Job>();
        let (rtx, rrx) = mpsc::channel::<JobResult>();
        let jrx = Arc::new(Mutex::new(jrx));
        for _ in 0..n.max(1) {
            let jrx = jrx.clone();
            let rtx = rtx.clone();
            scope.spawn(move || {
                loop {
                    let job = match jrx.lock() {
                        Ok(rx) => rx.recv(),
                        Err(_) => return,
                    };
                    let Ok(job) = job else { return };
                    if rtx
                        .send(execute(graph, blobs, scratch, cancel, job))
                        .is_err()
                    {
                        return;
                    }
                }
            });
        }
        Pool {
            jobs: jtx,
            results: rrx,
        }
    }
}
