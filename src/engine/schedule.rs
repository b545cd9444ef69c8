//! The dynamic scheduler: resolves cache hits without running anything, hands dirty nodes to
//! an [`Executor`] as soon as their inputs' digests are known, keeps going past failures,
//! stops cleanly on interrupt, and records every completed node before reporting it.
//!
//! Durability: the results that have come back when the scheduler looks form a group; one
//! [`Blobs::sync_batch`] makes the group's blobs durable, and only then are their records
//! appended (so a record never names a blob a power cut could lose; a SIGKILL loses
//! nothing that was appended). The slower the sync, the more results wait for the next one,
//! so the number of syncs adapts to what the disk can take.
//!
//! It is the only writer of the action log: executors report what a job produced (outputs,
//! log, timings, where it ran) and the scheduler turns that into the [`ActionRecord`].
//!
//! No node is computed forever: a result is verified right after it is recorded (inline
//! payloads always, blob outputs of the requested nodes — those nothing downstream reads),
//! and a producer whose output fails verification after it already executed in this run
//! fails with the reason instead of being recomputed again. The requested nodes' outputs
//! are verified on a cache hit too, so a corrupt final result is recomputed. A failed write
//! to the action log stops the run: nothing more is started, and the error is reported.
use super::digest::Digest;
use super::dirty::DirtyReason;
use super::exec::{Executor, Finished, InputSrc, Job, JobInputs, JobResult, LocalExecutor};
use super::graph::{Graph, NodeId};
use super::key::{KeyInputs, node_key};
use super::record::{ActionRecord, ExecutedNode, FailedNode, InputRecord, OutputRecord, RunRecord};
use super::store::Store;
use super::store::actions::{ActionLog, OutRef};
use super::store::blobs::Blobs;
use super::time::{unix_ms, utc_stamp};
use std::collections::{HashMap, VecDeque};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

/// How to run.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Worker threads.
    pub jobs: usize,
    /// Glob patterns of node paths to rerun even when fresh.
    pub force: Vec<String>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            jobs: std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1),
            force: Vec::new(),
        }
    }
}

/// Final state of one node in a run.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    Cached,
    Executed {
        why: Vec<DirtyReason>,
        duration_ms: f64,
        flags: Vec<String>,
    },
    Failed {
        error: String,
        log_tail: Option<String>,
    },
    /// Not run because an upstream node failed.
    Skipped {
        failed_upstream: String,
    },
    /// Not reached before an interrupt.
    NotRun,
}

/// Events for progress display and `-v` output.
pub trait Observer: Sync {
    fn planned(&self, _total: usize) {}
    fn cached(&self, _path: &str) {}
    fn started(&self, _path: &str, _why: &[DirtyReason]) {}
    fn finished(&self, _path: &str, _outcome: &Outcome) {}
    /// A failed node goes again (`resources.retries`): `attempt` is the one starting now.
    fn retrying(&self, _path: &str, _attempt: u32, _error: &str) {}
}

/// An observer that ignores everything.
pub struct Quiet;
impl Observer for Quiet {}

/// The result of a run.
pub struct RunReport {
    pub record: RunRecord,
    pub outcomes: Vec<Outcome>,
}

impl RunReport {
    /// Paths of executed nodes, sorted.
    pub fn executed_paths(&self, graph: &Graph) -> Vec<String> {
        let mut v: Vec<String> = self
            .outcomes
            .iter()
            .enumerate()
            .filter(|(_, o)| matches!(o, Outcome::Executed { .. }))
            .map(|(i, _)| graph.nodes[i].path.clone())
            .collect();
        v.sort();
        v
    }
}

/// Key of node `i` given its producers' output refs, with its inputs' digests (by input).
fn key_of<'g>(
    graph: &'g Graph,
    outs: &[Option<Box<[OutRef]>>],
    i: NodeId,
) -> (Digest, Vec<(&'g str, Vec<Digest>)>) {
    let n = &graph.nodes[i];
    let named: Vec<(&str, Vec<Digest>)> = n
        .inputs
        .iter()
        .map(|b| {
            let d = b
                .sources
                .iter()
                .map(|&(p, o)| outs[p].as_ref().expect("producer resolved")[o].digest)
                .collect();
            (b.name.as_str(), d)
        })
        .collect();
    let key = node_key(&KeyInputs {
        stage: n.stage.name(),
        stage_version: n.stage.version(),
        params_bytes: &n.params_bytes,
        inputs: &named,
    });
    (key, named)
}

/// Why node `i` with `key` is dirty, compared with the last record for its path.
pub fn dirty_reasons(
    graph: &Graph,
    actions: &ActionLog,
    i: NodeId,
    key: &Digest,
    digests: &[Vec<Digest>],
) -> Vec<DirtyReason> {
    let n = &graph.nodes[i];
    let Some(prev) = actions.record_for_path(&n.path) else {
        // The path resolved to this very key before, but its entry was dropped (cache
        // verify, a corrupt input): not a new node.
        if actions.key_for_path(&n.path) == Some(*key) {
            return vec![DirtyReason::CacheMiss];
        }
        return vec![DirtyReason::NewNode];
    };
    if prev.key == *key {
        return vec![DirtyReason::CacheMiss];
    }
    let mut why = Vec::new();
    if prev.stage != n.stage.name() {
        why.push(DirtyReason::StageChanged {
            old: prev.stage.clone(),
            new: n.stage.name().to_string(),
        });
    } else if prev.stage_version != n.stage.version() {
        why.push(DirtyReason::StageVersionBumped {
            old: prev.stage_version,
            new: n.stage.version(),
        });
    }
    for (name, old, new) in prev.params.diff(&n.params()) {
        why.push(DirtyReason::ParamChanged { name, old, new });
    }
    let old_names: Vec<String> = prev.inputs.iter().map(|r| r.name.clone()).collect();
    let new_names: Vec<String> = n.inputs.iter().map(|b| b.name.clone()).collect();
    if old_names != new_names {
        why.push(DirtyReason::InputsRewired {
            old: old_names,
            new: new_names,
        });
    } else {
        for ((b, d), old) in n.inputs.iter().zip(digests).zip(&prev.inputs) {
            if *d != old.digests {
                let producers: Vec<&str> = b
                    .sources
                    .iter()
                    .map(|&(p, _)| graph.nodes[p].path.as_str())
                    .collect();
                // Name the producers whose item changed (all of them if the list changed length).
                let changed: Vec<&str> = if d.len() == old.digests.len() {
                    producers
                        .iter()
                        .zip(d.iter().zip(&old.digests))
                        .filter(|(_, (a, b))| a != b)
                        .map(|(p, _)| *p)
                        .collect()
                } else {
                    producers.clone()
                };
                let producer = match changed.as_slice() {
                    [one] => one.to_string(),
                    [first, rest @ ..] => format!("{first} and {} more", rest.len()),
                    [] => format!("{} producers", producers.len()),
                };
                why.push(DirtyReason::InputChanged {
                    input: b.name.clone(),
                    producer,
                    old: old.digests.clone(),
                    new: d.clone(),
                });
            }
        }
    }
    if why.is_empty() {
        why.push(DirtyReason::CacheMiss);
    }
    why
}

fn forced(graph: &Graph, i: NodeId, force: &[String]) -> bool {
    force
        .iter()
        .any(|p| super::graph::template::glob_match(p, &graph.nodes[i].path))
}

/// How long the scheduler waits for a result before it looks at the interrupt flag again.
const POLL: Duration = Duration::from_millis(25);

/// Runs the graph against the store on the local thread pool (`opts.jobs` threads).
pub fn run(
    graph: &Graph,
    store: &mut Store,
    opts: &RunOptions,
    cancel: &AtomicBool,
    obs: &dyn Observer,
) -> RunReport {
    let mut exec = LocalExecutor::new(opts.jobs, store.blobs.clone(), store.root.join("tmp"));
    run_with(graph, store, opts, cancel, obs, &mut exec)
}

/// Runs the graph against the store, executing dirty nodes on `exec`.
pub fn run_with(
    graph: &Graph,
    store: &mut Store,
    opts: &RunOptions,
    cancel: &AtomicBool,
    obs: &dyn Observer,
    exec: &mut dyn Executor,
) -> RunReport {
    let seq = store.next_run_seq;
    store.next_run_seq += 1;
    let blobs = store.blobs.clone();
    let mut s = Scheduler::new(graph, &mut store.actions, opts, cancel, obs, exec);
    s.blobs = Some(blobs);
    s.run_id = format!("r{seq:06}-{}", s.run_id);
    s.drive();
    s.finish()
}

/// What a cache lookup found.
enum Lookup {
    Hit,
    Miss,
    /// The entry exists but a requested output fails verification (entry dropped).
    Corrupt(String),
}

/// The state of one run: what each node waits for, what it resolved to, what is running.
struct Scheduler<'a> {
    graph: &'a Graph,
    actions: &'a mut ActionLog,
    opts: &'a RunOptions,
    cancel: &'a AtomicBool,
    obs: &'a dyn Observer,
    exec: &'a mut dyn Executor,
    t0: Instant,
    started_unix_ms: u64,
    run_id: String,
    /// Producers each node still waits for.
    waiting: Vec<u32>,
    /// Output refs of resolved nodes.
    outs: Vec<Option<Box<[OutRef]>>>,
    outcomes: Vec<Option<Outcome>>,
    /// Failed attempts so far, per node (retried while below `resources.retries`).
    failed_attempts: Vec<u32>,
    /// Whether a node's dependants have been told it is done.
    notified: Vec<bool>,
    /// Nodes waiting for a producer that reruns because their input was unreadable.
    rerun_waiters: HashMap<NodeId, Vec<NodeId>>,
    /// Keys being computed, with the nodes that need the same work and wait for it (two
    /// nodes with one key, e.g. variants sharing a settled state, run the work once).
    in_flight: HashMap<Digest, Vec<NodeId>>,
    corrupt_reason: HashMap<NodeId, String>,
    ready: VecDeque<NodeId>,
    /// Jobs submitted and not yet back.
    running: usize,
    /// Whether the interrupt has been passed on to the executor.
    cancel_sent: bool,
    log_errors: Vec<String>,
    /// The blobs, to verify the requested nodes' outputs (`None`: inline ones only).
    blobs: Option<Blobs>,
    /// Set when a write to the action log failed: nothing more is started.
    store_broken: bool,
}

impl<'a> Scheduler<'a> {
    fn new(
        graph: &'a Graph,
        actions: &'a mut ActionLog,
        opts: &'a RunOptions,
        cancel: &'a AtomicBool,
        obs: &'a dyn Observer,
        exec: &'a mut dyn Executor,
    ) -> Scheduler<'a> {
        let started_unix_ms = unix_ms();
        let n = graph.nodes.len();
        obs.planned(n);
        let waiting: Vec<u32> = graph
            .nodes
            .iter()
            .map(|nd| {
                let mut srcs = nd.inputs.iter().flat_map(|b| b.sources.iter().map(|s| s.0));
                match (srcs.next(), srcs.next()) {
                    (None, _) => 0,
                    (Some(_), None) => 1,
                    (Some(a), Some(b)) => {
                        let mut ps: Vec<NodeId> = [a, b].into_iter().chain(srcs).collect();
                        ps.sort_unstable();
                        ps.dedup();
                        ps.len() as u32
                    }
                }
            })
            .collect();
        let ready = (0..n).filter(|&i| waiting[i] == 0).collect();
        Scheduler {
            graph,
            actions,
            opts,
            cancel,
            obs,
            exec,
            t0: Instant::now(),
            started_unix_ms,
            run_id: format!("{}-{}", utc_stamp(started_unix_ms), std::process::id()),
            waiting,
            outs: vec![None; n],
            outcomes: vec![None; n],
            failed_attempts: vec![0; n],
            notified: vec![false; n],
            rerun_waiters: HashMap::new(),
            in_flight: HashMap::new(),
            corrupt_reason: HashMap::new(),
            ready,
            running: 0,
            cancel_sent: false,
            log_errors: Vec::new(),
            blobs: None,
            store_broken: false,
        }
    }

    /// Resolves what is ready, waits for results, repeats until nothing runs. The results
    /// that are in when one arrives form a group: their blobs are made durable with one sync
    /// before any of their records is appended (see [`Scheduler::sync_group`]).
    fn drive(&mut self) {
        loop {
            self.resolve_ready();
            if self.running == 0 {
                break;
            }
            let Some(first) = self.wait() else { break };
            let mut group = vec![first];
            let mut exec_lost = false;
            // Only while jobs are out: an executor is never asked for more than it holds.
            while group.len() < self.running {
                match self.exec.next(Duration::ZERO) {
                    Ok(Some(r)) => group.push(r),
                    Ok(None) => break,
                    Err(e) => {
                        self.log_errors.push(e.to_string());
                        exec_lost = true;
                        break;
                    }
                }
            }
            self.running -= group.len();
            let synced = self.sync_group(&group);
            for res in group {
                self.on_result(res, &synced);
            }
            if exec_lost {
                break;
            }
        }
    }

    /// Makes the blobs of a group of results durable (one [`Blobs::sync_batch`]); `Err`
    /// is the failure, which fails every finished job of the group (no record may name a
    /// blob that is not durable) and stops the run.
    fn sync_group(&mut self, group: &[JobResult]) -> Result<(), String> {
        let Some(b) = &self.blobs else {
            return Ok(());
        };
        let digests: Vec<Digest> = group
            .iter()
            .filter_map(|r| match r {
                JobResult::Done { done, .. } => Some(done),
                _ => None,
            })
            .flat_map(|d| {
                let blobs = d.outputs.iter().filter(|p| p.inline.is_none());
                blobs.map(|p| p.digest).chain(d.log)
            })
            .collect();
        b.sync_batch(&digests).map_err(|e| {
            let e = format!("cannot make its result durable (sync of the store's blobs): {e}");
            self.log_errors.push(e.clone());
            self.store_broken = true;
            e
        })
    }

    /// One result of a group whose blobs were synced (or failed to be).
    fn on_result(&mut self, res: JobResult, synced: &Result<(), String>) {
        match res {
            JobResult::Done { job, done } => match synced {
                Ok(()) => self.on_done(job, done),
                Err(e) => self.fail_with_parked(job, e.clone()),
            },
            JobResult::Failed {
                job,
                error,
                log_tail,
            } => self.on_failed(job, error, log_tail),
            JobResult::InputCorrupt {
                job,
                digest,
                detail,
            } => self.on_input_corrupt(job, digest, detail),
        }
    }

    /// Resolves everything that is ready: hits here, misses to the executor.
    fn resolve_ready(&mut self) {
        while let Some(i) = self.ready.pop_front() {
            if self.cancel.load(Ordering::Relaxed) || self.store_broken {
                break;
            }
            self.resolve(i);
        }
    }

    /// One ready node: a cache hit, a duplicate of work in flight, or a job to submit.
    fn resolve(&mut self, i: NodeId) {
        let graph = self.graph;
        let (key, named) = key_of(graph, &self.outs, i);
        let force = forced(graph, i, &self.opts.force);
        let mut corrupt = self.corrupt_reason.remove(&i);
        if !force && corrupt.is_none() {
            match self.cache_hit(i, &key) {
                Lookup::Hit => return,
                Lookup::Miss => {}
                Lookup::Corrupt(detail) => corrupt = Some(detail),
            }
        }
        let why = if force {
            vec![DirtyReason::Forced]
        } else if let Some(detail) = corrupt {
            vec![DirtyReason::CacheCorrupt { detail }]
        } else {
            let digests: Vec<Vec<Digest>> = named.into_iter().map(|(_, d)| d).collect();
            dirty_reasons(graph, self.actions, i, &key, &digests)
        };
        let inputs = match self.inputs_of(i) {
            Ok(inputs) => inputs,
            Err((p, detail)) => {
                self.recompute(p, i, detail);
                return;
            }
        };
        if let Some(parked) = self.in_flight.get_mut(&key) {
            parked.push(i);
            return;
        }
        self.in_flight.insert(key, Vec::new());
        self.submit(i, key, why, inputs);
    }

    /// Whether node `i` is requested: nothing in the graph reads its outputs, so no consumer
    /// verifies them and the scheduler does.
    fn requested(&self, i: NodeId) -> bool {
        self.graph.dependants[i].is_empty()
    }

    /// Verifies outputs: inline payloads always, blob files when `blobs_too`.
    fn verify(&self, outs: &[OutRef], blobs_too: bool) -> Result<(), String> {
        for o in outs {
            match self.actions.inline(o) {
                Some(Ok(_)) => {}
                Some(Err(detail)) => {
                    return Err(format!("output {}: {detail}", o.digest.short()));
                }
                None if blobs_too => {
                    if let Some(b) = &self.blobs {
                        b.get(&o.digest).map_err(|e| e.to_string())?;
                    }
                }
                None => {}
            }
        }
        Ok(())
    }

    /// Resolves `i` from the action cache if `key` is there (a requested node's outputs are
    /// verified first; a corrupt entry is dropped).
    fn cache_hit(&mut self, i: NodeId, key: &Digest) -> Lookup {
        let Some(e) = self.actions.get(key) else {
            return Lookup::Miss;
        };
        if self.requested(i) {
            let outs = e.outputs.clone();
            if let Err(detail) = self.verify(&outs, true) {
                self.drop_entry(key);
                return Lookup::Corrupt(detail);
            }
        }
        let Some(e) = self.actions.get(key) else {
            return Lookup::Miss;
        };
        self.outs[i] = Some(e.outputs.clone());
        self.outcomes[i] = Some(Outcome::Cached);
        self.alias(i, key);
        self.obs.cached(&self.graph.nodes[i].path);
        self.complete(i);
        Lookup::Hit
    }

    /// A write to the action log failed: report it and start nothing more.
    fn log_failed(&mut self, e: impl std::fmt::Display) {
        self.log_errors.push(e.to_string());
        self.store_broken = true;
    }

    /// Drops an entry whose outputs are corrupt.
    fn drop_entry(&mut self, key: &Digest) {
        if let Err(e) = self.actions.tombstone(key) {
            self.log_failed(e);
        }
    }

    /// Records that node `i` resolved to `key` (an existing result).
    fn alias(&mut self, i: NodeId, key: &Digest) {
        if let Err(e) = self.actions.alias(&self.graph.nodes[i].path, key) {
            self.log_failed(e);
        }
    }

    /// Node `i`'s inputs: inline payloads now (the log is ours), blob files on the worker.
    /// `Err` names a producer whose inline payload is corrupt.
    fn inputs_of(&self, i: NodeId) -> Result<JobInputs, (NodeId, String)> {
        let mut inputs = Vec::with_capacity(self.graph.nodes[i].inputs.len());
        let mut bad = None;
        for b in &self.graph.nodes[i].inputs {
            let mut srcs = Vec::with_capacity(b.sources.len());
            for &(p, o) in &b.sources {
                let r = self.outs[p].as_ref().expect("resolved")[o];
                match self.actions.inline(&r) {
                    Some(Ok(bytes)) => srcs.push(InputSrc::Bytes(Arc::new(bytes))),
                    Some(Err(d)) => bad = Some((p, d)),
                    None => srcs.push(InputSrc::Blob {
                        digest: r.digest,
                        producer: p,
                    }),
                }
            }
            inputs.push((b.name.clone(), srcs));
        }
        match bad {
            Some(b) => Err(b),
            None => Ok(inputs),
        }
    }

    /// Hands node `i` to the executor.
    fn submit(&mut self, i: NodeId, key: Digest, why: Vec<DirtyReason>, inputs: JobInputs) {
        let nd = &self.graph.nodes[i];
        self.obs.started(&nd.path, &why);
        self.running += 1;
        self.exec.submit(Job {
            node: i,
            path: nd.path.clone(),
            stage: nd.stage.clone(),
            params_bytes: nd.params_bytes.clone(),
            n_outputs: nd.outputs.len(),
            resources: nd.resources.clone(),
            key,
            why,
            inputs,
        });
    }

    /// The next result, passing an interrupt on to the executor while waiting. `None` when
    /// the executor can deliver no more.
    fn wait(&mut self) -> Option<JobResult> {
        loop {
            if !self.cancel_sent && self.cancel.load(Ordering::Relaxed) {
                self.exec.cancel();
                self.cancel_sent = true;
            }
            match self.exec.next(POLL) {
                Ok(Some(r)) => return Some(r),
                Ok(None) => {}
                Err(e) => {
                    self.log_errors.push(e.to_string());
                    return None;
                }
            }
        }
    }

    /// The provenance record of a finished job.
    fn action_record(&self, job: &Job, done: &Finished) -> ActionRecord {
        let graph = self.graph;
        let outs = &self.outs;
        let i = job.node;
        let nd = &graph.nodes[i];
        let outputs = &done.outputs;
        ActionRecord {
            key: job.key,
            node: nd.path.clone(),
            stage: nd.stage.name().to_string(),
            stage_version: nd.stage.version(),
            params: nd.params(),
            given: nd.sources.to_vec(),
            inputs: nd
                .inputs
                .iter()
                .map(|b| InputRecord {
                    name: b.name.clone(),
                    producers: b
                        .sources
                        .iter()
                        .map(|&(p, _)| graph.nodes[p].path.clone())
                        .collect(),
                    digests: b
                        .sources
                        .iter()
                        .map(|&(p, o)| outs[p].as_ref().expect("resolved")[o].digest)
                        .collect(),
                })
                .collect(),
            outputs: nd
                .outputs
                .iter()
                .zip(outputs)
                .map(|(s, p)| OutputRecord {
                    name: s.name.clone(),
                    ty: s.ty.clone(),
                    digest: p.digest,
                    size: p.size,
                })
                .collect(),
            started_unix_ms: done.started_unix_ms,
            duration_ms: done.duration_ms,
            executor: done.executor.clone(),
            host: done.host.clone(),
            log: done.log,
            why: job.why.clone(),
            run_id: self.run_id.clone(),
            flags: done.flags.clone(),
        }
    }

    /// A job ran: record it, then resolve it and the nodes parked on the same key.
    fn on_done(&mut self, job: Job, done: Finished) {
        let graph = self.graph;
        let i = job.node;
        let rec = self.action_record(&job, &done);
        let inline: Vec<Option<&[u8]>> = done.outputs.iter().map(|p| p.inline.as_deref()).collect();
        if let Err(e) = self.actions.put(&rec, &inline) {
            self.store_broken = true;
            return self.fail_with_parked(job, format!("cannot record the result: {e}"));
        }
        let entry_outputs = self
            .actions
            .get(&job.key)
            .expect("just written")
            .outputs
            .clone();
        if let Err(detail) = self.verify(&entry_outputs, self.requested(i)) {
            self.drop_entry(&job.key);
            return self.fail_with_parked(
                job,
                format!("its result failed verification right after it was written: {detail}"),
            );
        }
        self.outs[i] = Some(entry_outputs.clone());
        for p in self.in_flight.remove(&job.key).unwrap_or_default() {
            self.outs[p] = Some(entry_outputs.clone());
            self.outcomes[p] = Some(Outcome::Cached);
            self.alias(p, &job.key);
            self.obs.cached(&graph.nodes[p].path);
            self.complete(p);
        }
        let oc = Outcome::Executed {
            why: job.why,
            duration_ms: done.duration_ms,
            flags: done.flags,
        };
        self.obs.finished(&graph.nodes[i].path, &oc);
        self.outcomes[i] = Some(oc);
        self.complete(i);
    }

    /// Node `job.node` and the nodes parked on its key fail with `error`.
    fn fail_with_parked(&mut self, job: Job, error: String) {
        let graph = self.graph;
        for p in self.in_flight.remove(&job.key).unwrap_or_default() {
            let oc = Outcome::Failed {
                error: format!("same work as {}: {error}", graph.nodes[job.node].path),
                log_tail: None,
            };
            self.obs.finished(&graph.nodes[p].path, &oc);
            self.outcomes[p] = Some(oc);
        }
        let oc = Outcome::Failed {
            error,
            log_tail: None,
        };
        self.obs.finished(&graph.nodes[job.node].path, &oc);
        self.outcomes[job.node] = Some(oc);
    }

    /// A job failed: it and the nodes parked on the same key fail (not run if interrupted).
    fn on_failed(&mut self, job: Job, error: String, log_tail: Option<String>) {
        let graph = self.graph;
        if self.cancel.load(Ordering::Relaxed) {
            // Stopped by the interrupt (stages abort on `cancel`): not run, not failed, so
            // its dependants are not run either rather than skipped.
            self.obs
                .finished(&graph.nodes[job.node].path, &Outcome::NotRun);
            return;
        }
        let failed = &mut self.failed_attempts[job.node];
        if *failed < job.resources.retries.unwrap_or(0) && !self.store_broken {
            *failed += 1;
            let attempt = *failed + 1;
            self.obs
                .retrying(&graph.nodes[job.node].path, attempt, &error);
            self.running += 1;
            self.exec.submit(job);
            return;
        }
        for p in self.in_flight.remove(&job.key).unwrap_or_default() {
            let oc = Outcome::Failed {
                error: format!(
                    "same work as {}, which failed: {error}",
                    graph.nodes[job.node].path
                ),
                log_tail: log_tail.clone(),
            };
            self.obs.finished(&graph.nodes[p].path, &oc);
            self.outcomes[p] = Some(oc);
        }
        let oc = Outcome::Failed { error, log_tail };
        self.obs.finished(&graph.nodes[job.node].path, &oc);
        self.outcomes[job.node] = Some(oc);
    }

    /// A job's input blob was unreadable: rerun its producer, then the job.
    fn on_input_corrupt(&mut self, job: Job, digest: Digest, detail: String) {
        let Some(producer) = job.producer_of(&digest) else {
            let error = format!("input {} is unreadable: {detail}", digest.short());
            return self.on_failed(job, error, None);
        };
        self.recompute(producer, job.node, detail);
        // The parked duplicates wait for the producer too, then come back ready.
        let parked = self.in_flight.remove(&job.key).unwrap_or_default();
        self.rerun_waiters
            .entry(producer)
            .or_default()
            .extend(parked);
    }

    /// Marks `i` done and readies dependants (or, after a corrupt-input rerun, the waiters).
    fn complete(&mut self, i: NodeId) {
        if let Some(ws) = self.rerun_waiters.remove(&i) {
            self.ready.extend(ws);
        }
        if std::mem::replace(&mut self.notified[i], true) {
            return;
        }
        for &d in &self.graph.dependants[i] {
            self.waiting[d] -= 1;
            if self.waiting[d] == 0 {
                self.ready.push_back(d);
            }
        }
    }

    /// An input of `consumer` produced by `producer` was unreadable: drop the producer's
    /// entry, rerun it, and make `consumer` wait for it.
    /// A producer that already executed in this run is not run again: its fresh output
    /// failing verification means the store cannot keep it, so it fails with the reason
    /// (and `consumer` is skipped) instead of looping.
    fn recompute(&mut self, producer: NodeId, consumer: NodeId, detail: String) {
        let (key, _) = key_of(self.graph, &self.outs, producer);
        self.drop_entry(&key);
        if matches!(self.outcomes[producer], Some(Outcome::Executed { .. })) {
            let oc = Outcome::Failed {
                error: format!(
                    "its result failed verification right after it was written (read by {}): {detail}",
                    self.graph.nodes[consumer].path
                ),
                log_tail: None,
            };
            self.obs.finished(&self.graph.nodes[producer].path, &oc);
            self.outcomes[producer] = Some(oc);
            return;
        }
        let waiters = self.rerun_waiters.entry(producer).or_default();
        let first = waiters.is_empty();
        waiters.push(consumer);
        if first {
            self.corrupt_reason.insert(producer, detail);
            self.ready.push_back(producer);
        }
    }

    /// Dependants of failed nodes are skipped.
    fn skip_dependants(&mut self) {
        let graph = self.graph;
        let failed: Vec<NodeId> = (0..graph.nodes.len())
            .filter(|&i| matches!(self.outcomes[i], Some(Outcome::Failed { .. })))
            .collect();
        for &f in &failed {
            for d in graph.downstream(&[f]) {
                if self.outcomes[d].is_none() {
                    self.outcomes[d] = Some(Outcome::Skipped {
                        failed_upstream: graph.nodes[f].path.clone(),
                    });
                }
            }
        }
    }

    /// Syncs the log and builds the report (anything unresolved was not run).
    fn finish(mut self) -> RunReport {
        if let Err(e) = self.actions.sync() {
            self.log_errors.push(format!("fsync actions.log: {e}"));
        }
        self.skip_dependants();
        let graph = self.graph;
        let outcomes: Vec<Outcome> = std::mem::take(&mut self.outcomes)
            .into_iter()
            .map(|o| o.unwrap_or(Outcome::NotRun))
            .collect();
        let mut record = RunRecord {
            run_id: self.run_id,
            graph: graph.file.display().to_string(),
            started_unix_ms: self.started_unix_ms,
            elapsed_ms: 0.0,
            executed: Vec::new(),
            cached: 0,
            failed: Vec::new(),
            skipped: Vec::new(),
            interrupted: self.cancel.load(Ordering::Relaxed),
            not_run: Vec::new(),
        };
        for (i, o) in outcomes.iter().enumerate() {
            if let Outcome::Cached = o {
                record.cached += 1;
                continue;
            }
            let path = graph.nodes[i].path.clone();
            match o {
                Outcome::Cached => {}
                Outcome::Executed {
                    why,
                    duration_ms,
                    flags,
                } => record.executed.push(ExecutedNode {
                    path,
                    why: why.iter().map(|w| w.to_string()).collect(),
                    duration_ms: *duration_ms,
                    flags: flags.clone(),
                }),
                Outcome::Failed { error, log_tail } => record.failed.push(FailedNode {
                    path,
                    error: error.clone(),
                    log_tail: log_tail.clone(),
                }),
                Outcome::Skipped { .. } => record.skipped.push(path),
                Outcome::NotRun => record.not_run.push(path),
            }
        }
        for e in self.log_errors {
            record.failed.push(FailedNode {
                path: "(store)".into(),
                error: e,
                log_tail: None,
            });
        }
        record.elapsed_ms = self.t0.elapsed().as_secs_f64() * 1e3;
        RunReport { record, outcomes }
    }
}
