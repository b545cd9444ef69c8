//! Slurm executor (`dag run GRAPH --executor slurm`): dirty nodes run as Slurm **job
//! arrays**, each task running `dag worker JOB_DIR` through the job-directory protocol of
//! [`super::worker`], against the store's blob directory on a shared filesystem.
//!
//! # What it does
//! - **Batching.** Jobs the scheduler submits between two waits (the nodes that became ready
//!   together) are grouped by their `sbatch` resource arguments and each group goes to Slurm
//!   as one array (`sbatch --parsable --array=0-(N-1)`, at most 1,000 tasks per array). Task
//!   `$SLURM_ARRAY_TASK_ID` runs the job directory on line `ID+1` of the array's list file.
//!   So a wave of 1,000 ready nodes costs one `sbatch` call, not 1,000.
//! - **Resources.** Partition, account, time, cpus and memory come from the node's
//!   [`Resources`] (graph file `resources`), else from the command-line defaults
//!   (`--slurm-partition` …); extra flags are the defaults' then the node's, verbatim. A node
//!   with a `timeout_s` and no `time` asks for the timeout rounded up to minutes plus one.
//!   None of this is in any key (see [`crate::engine::resources`]).
//! - **Polling.** One command per interval for all of its jobs: `sacct` when it works
//!   (detected once, at start), otherwise `squeue -t all` filtered by the store's job name
//!   (`dag-<hash of the store path>`), which lists finished tasks too while the controller
//!   keeps them (`MinJobAge`). Between polls the executor looks for result files (a stat per
//!   running task every 100 ms), which is how a finished task is usually seen first.
//! - **Failures.** A task killed from outside (`CANCELLED`, `TIMEOUT`, `OUT_OF_MEMORY`,
//!   `NODE_FAIL`, `PREEMPTED`, `BOOT_FAIL`, `DEADLINE`) fails its node at once with the state as
//!   the reason (`Slurm job 123_4 TIMEOUT`) and the tails of the worker's log and Slurm's
//!   output file (a failed worker result is held until a poll names the task's state). A
//!   task that failed inside (the stage's error, Slurm state `FAILED`) reports the worker's
//!   error.
//!   `COMPLETED` or `FAILED` without a result file, or a task Slurm no longer knows, fails
//!   after the grace period (see below). The scheduler has no retry policy; a failed node is
//!   run again by the next `dag run`, like any node without a result.
//! - **Interrupt.** The run's cancel flag (Ctrl-C) makes it `scancel` all of its arrays in
//!   one command and write each job's cancel file; the jobs come back as not run.
//!
//! # Protocol and restart adoption
//! Job directories live under `<store>/slurm/jobs/<key hex>/` (layout in [`layout`]), not
//! under `tmp/`, which a writer opening the store sweeps. Workers write blobs and their
//! `result` file only; **only the scheduler writes the action log** (the head turns a result
//! into the record, as for every executor). A head killed mid-run leaves the job directories
//! behind, and the rerun, submitting the same dirty nodes, first looks in the directory of
//! each key:
//! - a `Done` result whose outputs check out (inline payloads hash to their digests, blob files
//!   read back verified) is **adopted**: recorded as executed by its Slurm job, nothing
//!   submitted;
//! - no result, but an array that was submitted (`array` pointer and the array's `jobid`):
//!   the task is **waited for**, not resubmitted; if it turns out to have ended without a result
//!   (killed, purged from the controller), it is submitted afresh;
//! - anything else (a failed or interrupted result, a job never submitted) is removed and the
//!   node submitted again.
//!
//! A node forced (`--force`) or rerun because its cache entry is corrupt never adopts. A job
//! directory is removed once its result is recorded (or reported failed); an array directory
//! once no job directory points at it. The one window left: a head killed between `sbatch`
//! returning and writing the array's `jobid` file submits that array's nodes again on the
//! rerun (both copies write the same blobs; harmless but wasted).
//!
//! # Shared filesystems
//! The store (its `blobs/` and `slurm/` directories) and the `dag` binary must be on a
//! filesystem every compute node mounts at the same path.
//! - **Locking.** The store's writer lock (`LOCK`, `File::lock`) is taken by the head only;
//!   workers take no lock. Nothing relies on `flock` working across nodes (on NFS it may not),
//!   but two heads on one store from two login nodes are only kept apart if it does: run one
//!   head per store.
//! - **Rename atomicity.** Blobs and result files are written to a temp file in the same
//!   directory and renamed into place. `rename` within one directory is atomic on NFS and on
//!   Lustre as seen from one client; another client may briefly see the old name missing. A
//!   blob is named by its digest and verified on every read, so a partial or stale view is
//!   caught, never used.
//! - **Visibility delays.** NFS close-to-open consistency and attribute caching (`actimeo`,
//!   default up to 60 s for directories) can keep a worker's result file invisible on the
//!   head for a while after Slurm reports the task `COMPLETED`. The head therefore keeps
//!   looking for the result file for a grace period (`--slurm-grace-s`, 30 s by default) after
//!   `COMPLETED`/`FAILED`, or after the task vanishes from Slurm, before failing the node;
//!   raise it on a slow filesystem. Killed states need no grace: no result is coming.
//! - **Durability.** `--no-fsync` is passed on to workers; with it a compute node's crash can
//!   lose blobs the head already recorded (they are then reported corrupt and recomputed).
pub mod commands;
pub mod layout;

pub use commands::{Poller, SlurmError, State, TaskId};
pub use layout::{Layout, SLURM_DIR};

use super::worker::{self, CANCEL_FILE, JobFile, LOG_FILE, RESULT_FILE, WorkerResult};
use super::{ExecError, Executor, Job, JobResult, Submissions, check_report, interrupted};
use crate::engine::builtin::command::tail;
use crate::engine::digest::Digest;
use crate::engine::dirty::DirtyReason;
use crate::engine::resources::Resources;
use crate::engine::store::Store;
use crate::engine::store::blobs::Blobs;
use crate::engine::time::unix_ms;
use std::collections::{BTreeMap, VecDeque};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Array tasks fsync every blob they write: a task may run on another host, whose writes
/// the head's one `syncfs` per group of results (`Blobs::sync_batch`) does not reach.
const WORKER_FSYNC: bool = true;
/// The executor's name; records say `slurm:<array>_<task>`.
pub const NAME: &str = "slurm";
/// Most tasks in one array (Slurm's default `MaxArraySize` is 1001).
pub const MAX_ARRAY: usize = 1000;
/// Lines of each log reported with a failure.
const TAIL_LINES: usize = 20;
/// How often running tasks' result files are looked for.
const SCAN: Duration = Duration::from_millis(100);
/// How long a ready job waits for others to join its array while jobs are running (the
/// results of one scan make their dependants ready together).
const LINGER: Duration = Duration::from_millis(100);
/// How long polls may keep failing (controller restarting, network) before the run gives up.
const POLL_OUTAGE: Duration = Duration::from_secs(120);

/// How to submit and watch jobs.
#[derive(Debug, Clone)]
pub struct SlurmConfig {
    /// Defaults for nodes whose `resources` leave a field out (`slurm_flags` come first,
    /// then the node's).
    pub defaults: Resources,
    /// Interval between polls of Slurm.
    pub poll: Duration,
    /// How long to wait for a result file after Slurm says a task ended.
    pub grace: Duration,
    /// The `dag` binary the tasks run (must be visible on the compute nodes).
    pub exe: PathBuf,
}

impl SlurmConfig {
    /// Defaults: no resource defaults, a poll every second, 30 s of grace.
    pub fn new(exe: PathBuf) -> SlurmConfig {
        SlurmConfig {
            defaults: Resources::default(),
            poll: Duration::from_secs(1),
            grace: Duration::from_secs(30),
            exe,
        }
    }
}

/// The `sbatch` resource arguments of a node: its own resources over the defaults.
pub fn sbatch_args(defaults: &Resources, node: &Resources) -> Vec<String> {
    let mut a = Vec::new();
    if let Some(p) = node.partition.as_ref().or(defaults.partition.as_ref()) {
        a.push(format!("--partition={p}"));
    }
    if let Some(x) = node.account.as_ref().or(defaults.account.as_ref()) {
        a.push(format!("--account={x}"));
    }
    let time = node.time.clone().or_else(|| {
        node.timeout_ms
            .map(|ms| (ms.div_ceil(60_000) + 1).to_string())
            .or_else(|| defaults.time.clone())
    });
    if let Some(t) = time {
        a.push(format!("--time={t}"));
    }
    if let Some(c) = node.cpus.or(defaults.cpus) {
        a.push(format!("--cpus-per-task={c}"));
    }
    if let Some(m) = node.memory_mb.or(defaults.memory_mb) {
        a.push(format!("--mem={m}M"));
    }
    a.extend(defaults.slurm_flags.iter().cloned());
    a.extend(node.slurm_flags.iter().cloned());
    a
}

/// How a task ended without its result being seen yet.
#[derive(Debug, Clone, PartialEq)]
enum End {
    Slurm(State),
    /// Slurm does not list it (purged after `MinJobAge`, or not yet in `sacct`).
    Gone,
}

/// A submitted (or adopted) task.
struct Task {
    job: Job,
    dir: PathBuf,
    id: TaskId,
    array_dir: PathBuf,
    /// Submitted by an earlier head; waited for.
    adopted: bool,
    /// First poll that saw it ended (or missing), and how.
    ended: Option<(Instant, End)>,
    /// When an interrupted worker's result was first seen (held for Slurm's state).
    held: Option<Instant>,
}

/// Runs jobs as Slurm array tasks.
pub struct SlurmExecutor {
    cfg: SlurmConfig,
    store: PathBuf,
    blobs: Blobs,
    layout: Layout,
    /// `--job-name` of this store's jobs.
    job_name: String,
    poller: Poller,
    pending: Vec<Job>,
    /// When the oldest pending job was queued.
    pending_since: Option<Instant>,
    running: Vec<Task>,
    ready: VecDeque<JobResult>,
    /// Job directories whose results were handed to the scheduler (recorded by the time
    /// `next` is called again): removed then.
    delivered: Vec<PathBuf>,
    next_scan: Instant,
    next_poll: Instant,
    poll_failing_since: Option<Instant>,
    seq: u64,
    cancelled: bool,
    stats: Submissions,
}

impl SlurmExecutor {
    /// An executor for `store`'s jobs. Detects once whether `sacct` works, and fails at once
    /// (naming the command) when Slurm does not answer a poll.
    pub fn new(store: &Store, cfg: SlurmConfig) -> Result<SlurmExecutor, SlurmError> {
        let root = std::path::absolute(&store.root).map_err(|source| SlurmError::Io {
            path: store.root.clone(),
            source,
        })?;
        let job_name = format!(
            "dag-{}",
            &Digest::of(root.as_os_str().as_encoded_bytes()).hex()[..8]
        );
        let poller = Poller::detect();
        poller.poll(&job_name, &[])?;
        let now = Instant::now();
        Ok(SlurmExecutor {
            layout: Layout::new(&root),
            blobs: store.blobs.clone(),
            store: root,
            job_name,
            poller,
            cfg,
            pending: Vec::new(),
            pending_since: None,
            running: Vec::new(),
            ready: VecDeque::new(),
            delivered: Vec::new(),
            next_scan: now,
            next_poll: now,
            poll_failing_since: None,
            seq: 0,
            cancelled: false,
            stats: Submissions::default(),
        })
    }

    /// Queues a job for the next array.
    fn queue(&mut self, job: Job) {
        self.pending_since.get_or_insert_with(Instant::now);
        self.pending.push(job);
    }

    /// The job name this store's jobs carry (`squeue --name`).
    pub fn job_name(&self) -> &str {
        &self.job_name
    }

    /// Looks in the key's job directory for an earlier head's work: a result to adopt or a
    /// task to wait for; otherwise queues the job for submission.
    fn adopt_or_queue(&mut self, job: Job) {
        let dir = self.layout.job_dir(&job.key);
        let fresh = job
            .why
            .iter()
            .any(|w| matches!(w, DirtyReason::Forced | DirtyReason::CacheCorrupt { .. }));
        if fresh || !dir.is_dir() {
            let _ = std::fs::remove_dir_all(&dir);
            self.queue(job);
            return;
        }
        let task = layout::submitted_task(&dir);
        if dir.join(RESULT_FILE).exists() {
            if let Ok(WorkerResult::Done(mut done)) = worker::read_result(&dir) {
                // (no task id: the earlier head died before recording the array's id)
                if let Some((id, _)) = &task {
                    done.executor = format!("{NAME}:{id}");
                }
                if check_report(&job, &done, &self.blobs, true).is_ok() {
                    self.stats.adopted_results += 1;
                    self.delivered.push(dir);
                    self.ready.push_back(JobResult::Done { job, done });
                    return;
                }
            }
        } else if let Some((id, array_dir)) = task {
            self.stats.adopted_running += 1;
            self.running.push(Task {
                job,
                dir,
                id,
                array_dir,
                adopted: true,
                ended: None,
                held: None,
            });
            return;
        }
        let _ = std::fs::remove_dir_all(&dir);
        self.queue(job);
    }

    /// Submits the queued jobs once the oldest has waited [`LINGER`] (at once when nothing
    /// runs that could make more nodes ready).
    fn flush_when_due(&mut self) {
        let due = match self.pending_since {
            Some(t) => self.running.is_empty() || t.elapsed() >= LINGER,
            None => false,
        };
        if due {
            self.flush();
        }
    }

    /// Submits the queued jobs: one array per distinct resource set (and per 1,000 tasks).
    fn flush(&mut self) {
        self.pending_since = None;
        if self.pending.is_empty() {
            return;
        }
        let mut groups: BTreeMap<Vec<String>, Vec<Job>> = BTreeMap::new();
        for job in std::mem::take(&mut self.pending) {
            let args = sbatch_args(&self.cfg.defaults, &job.resources);
            groups.entry(args).or_default().push(job);
        }
        for (args, mut jobs) in groups {
            while !jobs.is_empty() {
                let rest = jobs.split_off(jobs.len().min(MAX_ARRAY));
                let chunk = std::mem::replace(&mut jobs, rest);
                self.submit_array(&args, chunk);
            }
        }
    }

    /// Writes the job directories and the array's files, then calls `sbatch` once.
    fn submit_array(&mut self, args: &[String], jobs: Vec<Job>) {
        self.seq += 1;
        let tag = format!("{}-{}-{}", unix_ms(), std::process::id(), self.seq);
        let mut dirs = Vec::with_capacity(jobs.len());
        let mut array_dir = None;
        let submitted = (|| {
            let adir = self.layout.new_array_dir(&tag)?;
            array_dir = Some(adir.clone());
            for (i, job) in jobs.iter().enumerate() {
                let dir = self.layout.job_dir(&job.key);
                let _ = std::fs::remove_dir_all(&dir);
                dirs.push(dir.clone());
                let file = JobFile::of(job, &self.store, WORKER_FSYNC, NAME);
                worker::write_job(&dir, &file)?;
                layout::write_pointer(&dir, &adir, i as u32)?;
            }
            let script = layout::write_array(&adir, &self.cfg.exe, &dirs)?;
            let mut full = vec![
                format!("--job-name={}", self.job_name),
                format!("--array=0-{}", jobs.len() - 1),
                format!("--output={}/%a.out", adir.display()),
                format!("--chdir={}", adir.display()),
            ];
            full.extend(args.iter().cloned());
            let id = commands::sbatch(&full, &script)?;
            layout::write_jobid(&adir, id)?;
            Ok::<_, SlurmError>((adir, id))
        })();
        match submitted {
            Ok((adir, array)) => {
                self.stats.batches += 1;
                self.stats.tasks += jobs.len() as u64;
                for ((index, job), dir) in jobs.into_iter().enumerate().zip(dirs) {
                    self.running.push(Task {
                        job,
                        dir,
                        id: TaskId {
                            array,
                            index: index as u32,
                        },
                        array_dir: adir.clone(),
                        adopted: false,
                        ended: None,
                        held: None,
                    });
                }
            }
            Err(e) => {
                for d in &dirs {
                    let _ = std::fs::remove_dir_all(d);
                }
                if let Some(a) = array_dir {
                    let _ = std::fs::remove_dir_all(a);
                }
                for job in jobs {
                    self.ready.push_back(JobResult::Failed {
                        job,
                        error: format!("could not submit it to Slurm: {e}"),
                        log_tail: None,
                    });
                }
            }
        }
    }

    /// Collects the tasks whose result files have appeared. A failed result is held until a
    /// poll says the task ended and in which state (a signal from `scancel`, a time limit or
    /// preemption kills the stage's command too, and the worker reports just that), or for
    /// the grace period, so a killed task's failure names the Slurm state.
    fn scan(&mut self) {
        let now = Instant::now();
        let mut i = 0;
        while i < self.running.len() {
            let t = &mut self.running[i];
            if t.dir.join(RESULT_FILE).exists()
                && let Ok(r) = worker::read_result(&t.dir)
            {
                // Any failure waits for Slurm's word: a signal from `scancel` reaches the
                // stage's command and the worker alike, so the worker cannot tell.
                let failed = matches!(r, WorkerResult::Failed { .. });
                let held = *t.held.get_or_insert(now);
                let state_known = t.ended.is_some();
                if !failed || t.adopted || state_known || now - held >= self.cfg.grace {
                    let t = self.running.swap_remove(i);
                    self.deliver(t, r);
                    continue;
                }
            }
            i += 1;
        }
    }

    /// Hands a task's result to the scheduler.
    fn deliver(&mut self, t: Task, r: WorkerResult) {
        let Task {
            job,
            dir,
            id,
            adopted,
            ended,
            ..
        } = t;
        match r {
            WorkerResult::Done(mut done) => {
                done.executor = format!("{NAME}:{id}");
                match check_report(&job, &done, &self.blobs, adopted) {
                    Ok(()) => {
                        self.delivered.push(dir);
                        self.ready.push_back(JobResult::Done { job, done });
                    }
                    Err(e) => {
                        let _ = std::fs::remove_dir_all(&dir);
                        self.ready.push_back(JobResult::Failed {
                            job,
                            error: format!("Slurm job {id}: {e}"),
                            log_tail: None,
                        });
                    }
                }
            }
            WorkerResult::Failed {
                interrupted: true, ..
            } if adopted => {
                // An earlier head's interrupted job: this run does the work.
                let _ = std::fs::remove_dir_all(&dir);
                self.queue(job);
            }
            WorkerResult::Failed {
                error, log_tail, ..
            } => {
                let _ = std::fs::remove_dir_all(&dir);
                let error = match ended {
                    Some((_, End::Slurm(State::Killed(s)))) => {
                        format!("Slurm job {id} {s} (the worker: {error})")
                    }
                    _ => format!("Slurm job {id}: {error}"),
                };
                self.ready.push_back(JobResult::Failed {
                    job,
                    error,
                    log_tail,
                });
            }
            WorkerResult::InputCorrupt { digest, detail } => {
                let _ = std::fs::remove_dir_all(&dir);
                self.ready.push_back(JobResult::InputCorrupt {
                    job,
                    digest,
                    detail,
                });
            }
        }
    }

    /// One poll of Slurm for every running task; fails the ones that ended without a result.
    fn poll(&mut self) -> Result<(), ExecError> {
        if self.running.is_empty() {
            return Ok(());
        }
        let mut arrays: Vec<u64> = self.running.iter().map(|t| t.id.array).collect();
        arrays.sort_unstable();
        arrays.dedup();
        let now = Instant::now();
        let states = match self.poller.poll(&self.job_name, &arrays) {
            Ok(s) => {
                self.poll_failing_since = None;
                s
            }
            Err(e) => {
                let since = *self.poll_failing_since.get_or_insert(now);
                if now.duration_since(since) > POLL_OUTAGE {
                    return Err(ExecError {
                        executor: NAME.into(),
                        reason: format!(
                            "Slurm has not answered a poll for {} s: {e}",
                            POLL_OUTAGE.as_secs()
                        ),
                    });
                }
                return Ok(());
            }
        };
        let mut i = 0;
        while i < self.running.len() {
            let t = &mut self.running[i];
            let end = match states.get(&t.id) {
                Some(State::Active) => {
                    t.ended = None;
                    i += 1;
                    continue;
                }
                Some(s) => End::Slurm(s.clone()),
                None => End::Gone,
            };
            let (at, end) = t.ended.get_or_insert((now, end)).clone();
            let at_once = matches!(end, End::Slurm(State::Killed(_)));
            if (!at_once && now.duration_since(at) < self.cfg.grace)
                || t.dir.join(RESULT_FILE).exists()
            {
                i += 1;
                continue;
            }
            let t = self.running.swap_remove(i);
            self.lost(t, end);
        }
        Ok(())
    }

    /// A task ended without a result: its node fails (an adopted one is submitted again).
    fn lost(&mut self, t: Task, end: End) {
        if t.adopted {
            let _ = std::fs::remove_dir_all(&t.dir);
            self.queue(t.job);
            return;
        }
        let grace = self.cfg.grace.as_secs_f64();
        let reason = match end {
            End::Slurm(State::Killed(s)) => s,
            End::Slurm(State::Completed) => format!(
                "COMPLETED but its result file did not appear within {grace:.0} s (is the store on a filesystem the compute node shares? see --slurm-grace-s)"
            ),
            End::Slurm(State::Failed) => {
                format!("FAILED without writing a result within {grace:.0} s")
            }
            End::Slurm(State::Active) | End::Gone => {
                format!("is no longer known to Slurm and wrote no result within {grace:.0} s")
            }
        };
        let log_tail = log_tail(&t.dir, &t.array_dir, t.id.index);
        let _ = std::fs::remove_dir_all(&t.dir);
        self.ready.push_back(JobResult::Failed {
            job: t.job,
            error: format!("Slurm job {} {reason}", t.id),
            log_tail,
        });
    }

    /// Removes the job directories of results the scheduler has recorded.
    fn cleanup_delivered(&mut self) {
        for d in self.delivered.drain(..) {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}

/// The tails of the worker's log and of Slurm's output file of the task.
fn log_tail(dir: &Path, array_dir: &Path, index: u32) -> Option<String> {
    let mut parts = Vec::new();
    for (label, path) in [
        ("worker", dir.join(LOG_FILE)),
        ("slurm", layout::task_out(array_dir, index)),
    ] {
        if let Ok(b) = std::fs::read(&path) {
            let t = tail(&b, TAIL_LINES);
            if !t.trim().is_empty() {
                parts.push(format!("[{label}: {}]\n{t}", path.display()));
            }
        }
    }
    (!parts.is_empty()).then(|| parts.join("\n"))
}

impl Executor for SlurmExecutor {
    fn name(&self) -> &str {
        NAME
    }

    fn submit(&mut self, job: Job) {
        match self.cancelled {
            true => self.ready.push_back(interrupted(job)),
            false => self.adopt_or_queue(job),
        }
    }

    fn next(&mut self, timeout: Duration) -> Result<Option<JobResult>, ExecError> {
        self.cleanup_delivered();
        // Results first: each may make more nodes ready, and those go in the same array.
        if let Some(r) = self.ready.pop_front() {
            return Ok(Some(r));
        }
        self.flush_when_due();
        if let Some(r) = self.ready.pop_front() {
            return Ok(Some(r));
        }
        if self.running.is_empty() && self.pending.is_empty() {
            return Err(ExecError {
                executor: NAME.into(),
                reason: "asked for a result with no job in flight".into(),
            });
        }
        let deadline = Instant::now() + timeout;
        loop {
            let now = Instant::now();
            if now >= self.next_scan {
                self.scan();
                self.next_scan = now + SCAN;
            }
            if self.ready.is_empty() && now >= self.next_poll {
                self.poll()?;
                self.next_poll = now + self.cfg.poll;
            }
            if self.ready.is_empty() {
                self.flush_when_due();
            }
            if let Some(r) = self.ready.pop_front() {
                return Ok(Some(r));
            }
            if now >= deadline {
                return Ok(None);
            }
            let wake = match self.pending_since {
                Some(t) => self.next_scan.min(t + LINGER),
                None => self.next_scan,
            };
            std::thread::sleep(deadline.min(wake).saturating_duration_since(now));
        }
    }

    fn cancel(&mut self) {
        self.cancelled = true;
        self.pending_since = None;
        for job in std::mem::take(&mut self.pending) {
            self.ready.push_back(interrupted(job));
        }
        let mut arrays: Vec<u64> = self.running.iter().map(|t| t.id.array).collect();
        arrays.sort_unstable();
        arrays.dedup();
        for t in &self.running {
            let _ = std::fs::write(t.dir.join(CANCEL_FILE), b"");
        }
        let how = match commands::scancel(&arrays) {
            Ok(()) => "cancelled (scancel)".to_string(),
            Err(e) => format!("could not be cancelled: {e}"),
        };
        // Their directories stay: a task that still finishes is adopted by the next run.
        for t in std::mem::take(&mut self.running) {
            self.ready.push_back(JobResult::Failed {
                job: t.job,
                error: format!("interrupted: Slurm job {} {how}", t.id),
                log_tail: None,
            });
        }
    }

    fn submissions(&self) -> Option<Submissions> {
        Some(self.stats.clone())
    }
}

impl Drop for SlurmExecutor {
    /// Jobs still in flight (the scheduler stopped early) are cancelled; recorded results'
    /// job directories and arrays nothing points at any more are removed.
    fn drop(&mut self) {
        if !self.running.is_empty() {
            self.cancel();
        }
        self.cleanup_delivered();
        for a in self.layout.orphan_arrays() {
            let _ = std::fs::remove_dir_all(a);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn node_resources_override_the_defaults_and_flags_add_up() {
        let defaults = Resources {
            partition: Some("batch".into()),
            time: Some("01:00:00".into()),
            cpus: Some(1),
            slurm_flags: vec!["--qos=low".into()],
            ..Resources::default()
        };
        let node = Resources {
            cpus: Some(8),
            memory_mb: Some(16000),
            account: Some("crash".into()),
            slurm_flags: vec!["--exclusive".into()],
            ..Resources::default()
        };
        assert_eq!(
            sbatch_args(&defaults, &node),
            [
                "--partition=batch",
                "--account=crash",
                "--time=01:00:00",
                "--cpus-per-task=8",
                "--mem=16000M",
                "--qos=low",
                "--exclusive"
            ]
        );
        assert!(sbatch_args(&Resources::default(), &Resources::default()).is_empty());
    }

    #[test]
    fn a_timeout_without_a_time_asks_for_its_minutes_plus_one() {
        let node = Resources {
            timeout_ms: Some(90_000),
            ..Resources::default()
        };
        let defaults = Resources {
            time: Some("10".into()),
            ..Resources::default()
        };
        assert_eq!(sbatch_args(&defaults, &node), ["--time=3"]);
        assert_eq!(sbatch_args(&defaults, &Resources::default()), ["--time=10"]);
    }
}
