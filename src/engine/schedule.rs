//! The dynamic scheduler: resolves cache hits without running anything, runs dirty nodes on
//! a worker pool as soon as their inputs' digests are known, keeps going past failures, stops
//! cleanly on interrupt, and records every completed node before reporting it.
use super::digest::Digest;
use super::dirty::DirtyReason;
use super::exec::local::{InputSrc, Job, JobResult, Pool};
use super::graph::{Graph, NodeId};
use super::key::{KeyInputs, node_key};
use super::record::{ActionRecord, ExecutedNode, FailedNode, InputRecord, OutputRecord, RunRecord};
use super::store::Store;
use super::store::actions::{ActionLog, OutRef};
use super::time::{host_name, unix_ms, utc_stamp};
use std::collections::{HashMap, VecDeque};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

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

/// Runs the graph against the store.
pub fn run(
    graph: &Graph,
    store: &mut Store,
    opts: &RunOptions,
    cancel: &AtomicBool,
    obs: &dyn Observer,
) -> RunReport {
    let t0 = Instant::now();
    let started_unix_ms = unix_ms();
    let run_id = format!("{}-{}", utc_stamp(started_unix_ms), std::process::id());
    let host = host_name();
    let n = graph.nodes.len();
    obs.planned(n);

    let mut waiting: Vec<u32> = graph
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
    let mut outs: Vec<Option<Box<[OutRef]>>> = vec![None; n];
    let mut outcomes: Vec<Option<Outcome>> = vec![None; n];
    let mut notified = vec![false; n];
    let mut rerun_waiters: HashMap<NodeId, Vec<NodeId>> = HashMap::new();
    // Keys being computed, with the nodes that need the same work and wait for it (two
    // nodes with one key, e.g. variants sharing a settled state, run the work once).
    let mut in_flight: HashMap<Digest, Vec<NodeId>> = HashMap::new();
    let mut corrupt_reason: HashMap<NodeId, String> = HashMap::new();
    let mut ready: VecDeque<NodeId> = (0..n).filter(|&i| waiting[i] == 0).collect();
    let mut running = 0usize;
    let mut log_errors: Vec<String> = Vec::new();
    let scratch = store.root.join("tmp");

    let Store { blobs, actions, .. } = store;
    let blobs = &*blobs;
    std::thread::scope(|scope| {
        // Workers start with the first dirty node: a no-op rerun spawns no threads.
        let mut pool: Option<Pool> = None;
        loop {
            // Resolve everything that is ready: hits inline, misses to the pool.
            while let Some(i) = ready.pop_front() {
                if cancel.load(Ordering::Relaxed) {
                    break;
                }
                let (key, named) = key_of(graph, &outs, i);
                let force = forced(graph, i, &opts.force);
                let corrupt = corrupt_reason.remove(&i);
                if !force
                    && corrupt.is_none()
                    && let Some(e) = actions.get(&key)
                {
                    outs[i] = Some(e.outputs.clone());
                    outcomes[i] = Some(Outcome::Cached);
                    if let Err(e) = actions.alias(&graph.nodes[i].path, &key) {
                        log_errors.push(e.to_string());
                    }
                    obs.cached(&graph.nodes[i].path);
                    complete(
                        graph,
                        i,
                        &mut waiting,
                        &mut notified,
                        &mut rerun_waiters,
                        &mut ready,
                    );
                    continue;
                }
                let why = if force {
                    vec![DirtyReason::Forced]
                } else if let Some(detail) = corrupt {
                    vec![DirtyReason::CacheCorrupt { detail }]
                } else {
                    let digests: Vec<Vec<Digest>> = named.into_iter().map(|(_, d)| d).collect();
                    dirty_reasons(graph, actions, i, &key, &digests)
                };
                // Inputs: inline payloads now (the log is ours), blob files on the worker.
                let mut inputs = Vec::with_capacity(graph.nodes[i].inputs.len());
                let mut bad: Option<(NodeId, String)> = None;
                for b in &graph.nodes[i].inputs {
                    let mut srcs = Vec::with_capacity(b.sources.len());
                    for &(p, o) in &b.sources {
                        let r = outs[p].as_ref().expect("resolved")[o];
                        match actions.inline(&r) {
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
                if let Some((p, detail)) = bad {
                    recompute(
                        graph,
                        actions,
                        &outs,
                        p,
                        i,
                        detail,
                        &mut rerun_waiters,
                        &mut corrupt_reason,
                        &mut ready,
                        &mut log_errors,
                    );
                    continue;
                }
                if let Some(parked) = in_flight.get_mut(&key) {
                    parked.push(i);
                    continue;
                }
                in_flight.insert(key, Vec::new());
                obs.started(&graph.nodes[i].path, &why);
                running += 1;
                let pool = pool.get_or_insert_with(|| {
                    Pool::spawn(scope, opts.jobs, graph, blobs, &scratch, cancel)
                });
                let _ = pool.jobs.send(Job {
                    node: i,
                    key,
                    why,
                    inputs,
                });
            }
            if running == 0 {
                break;
            }
            let Some(Ok(res)) = pool.as_ref().map(|p| p.results.recv()) else {
                break;
            };
            running -= 1;
            match res {
                JobResult::Done {
                    job,
                    outputs,
                    log,
                    flags,
                    started_unix_ms,
                    duration_ms,
                } => {
                    let i = job.node;
                    let nd = &graph.nodes[i];
                    let rec = ActionRecord {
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
                            .zip(&outputs)
                            .map(|(s, p)| OutputRecord {
                                name: s.name.clone(),
                                ty: s.ty.clone(),
                                digest: p.digest,
                                size: p.size,
                            })
                            .collect(),
                        started_unix_ms,
                        duration_ms,
                        executor: "local".into(),
                        host: host.clone(),
                        log,
                        why: job.why.clone(),
                        run_id: run_id.clone(),
                        flags: flags.clone(),
                    };
                    let inline: Vec<Option<&[u8]>> =
                        outputs.iter().map(|p| p.inline.as_deref()).collect();
                    if let Err(e) = actions.put(&rec, &inline) {
                        for p in in_flight.remove(&job.key).unwrap_or_default() {
                            outcomes[p] = Some(Outcome::Failed {
                                error: format!("cannot record the result: {e}"),
                                log_tail: None,
                            });
                        }
                        outcomes[i] = Some(Outcome::Failed {
                            error: format!("cannot record the result: {e}"),
                            log_tail: None,
                        });
                        obs.finished(&nd.path, outcomes[i].as_ref().unwrap());
                        continue;
                    }
                    let entry_outputs =
                        actions.get(&job.key).expect("just written").outputs.clone();
                    outs[i] = Some(entry_outputs.clone());
                    for p in in_flight.remove(&job.key).unwrap_or_default() {
                        outs[p] = Some(entry_outputs.clone());
                        outcomes[p] = Some(Outcome::Cached);
                        if let Err(e) = actions.alias(&graph.nodes[p].path, &job.key) {
                            log_errors.push(e.to_string());
                        }
                        obs.cached(&graph.nodes[p].path);
                        complete(
                            graph,
                            p,
                            &mut waiting,
                            &mut notified,
                            &mut rerun_waiters,
                            &mut ready,
                        );
                    }
                    let oc = Outcome::Executed {
                        why: job.why,
                        duration_ms,
                        flags,
                    };
                    obs.finished(&nd.path, &oc);
                    outcomes[i] = Some(oc);
                    complete(
                        graph,
                        i,
                        &mut waiting,
                        &mut notified,
                        &mut rerun_waiters,
                        &mut ready,
                    );
                }
                JobResult::Failed {
                    job,
                    error,
                    log_tail,
                } => {
                    if cancel.load(Ordering::Relaxed) {
                        // Stopped by the interrupt (stages abort on `cancel`): not run, not
                        // failed, so its dependants are not run either rather than skipped.
                        obs.finished(&graph.nodes[job.node].path, &Outcome::NotRun);
                        continue;
                    }
                    for p in in_flight.remove(&job.key).unwrap_or_default() {
                        let oc = Outcome::Failed {
                            error: format!(
                                "same work as {}, which failed: {error}",
                                graph.nodes[job.node].path
                            ),
                            log_tail: log_tail.clone(),
                        };
                        obs.finished(&graph.nodes[p].path, &oc);
                        outcomes[p] = Some(oc);
                    }
                    let oc = Outcome::Failed { error, log_tail };
                    obs.finished(&graph.nodes[job.node].path, &oc);
                    outcomes[job.node] = Some(oc);
                }
                JobResult::InputCorrupt {
                    job,
                    producer,
                    detail,
                } => {
                    recompute(
                        graph,
                        actions,
                        &outs,
                        producer,
                        job.node,
                        detail,
                        &mut rerun_waiters,
                        &mut corrupt_reason,
                        &mut ready,
                        &mut log_errors,
                    );
                    // The parked duplicates wait for the producer too, then come back ready.
                    let parked = in_flight.remove(&job.key).unwrap_or_default();
                    rerun_waiters.entry(producer).or_default().extend(parked);
                }
            }
        }
        drop(pool);
    });
    if let Err(e) = actions.sync() {
        log_errors.push(format!("fsync actions.log: {e}"));
    }

    // Skipped = downstream of failures; NotRun = anything else unresolved.
    let failed: Vec<NodeId> = (0..n)
        .filter(|&i| matches!(outcomes[i], Some(Outcome::Failed { .. })))
        .collect();
    for &f in &failed {
        for d in graph.downstream(&[f]) {
            if outcomes[d].is_none() {
                outcomes[d] = Some(Outcome::Skipped {
                    failed_upstream: graph.nodes[f].path.clone(),
                });
            }
        }
    }
    let outcomes: Vec<Outcome> = outcomes
        .into_iter()
        .map(|o| o.unwrap_or(Outcome::NotRun))
        .collect();
    let mut record = RunRecord {
        run_id,
        graph: graph.file.display().to_string(),
        started_unix_ms,
        elapsed_ms: 0.0,
        executed: Vec::new(),
        cached: 0,
        failed: Vec::new(),
        skipped: Vec::new(),
        interrupted: cancel.load(Ordering::Relaxed),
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
    for e in log_errors {
        record.failed.push(FailedNode {
            path: "(store)".into(),
            error: e,
            log_tail: None,
        });
    }
    record.elapsed_ms = t0.elapsed().as_secs_f64() * 1e3;
    RunReport { record, outcomes }
}

/// Marks `i` done and readies dependants (or, after a corrupt-input rerun, the waiters).
fn complete(
    graph: &Graph,
    i: NodeId,
    waiting: &mut [u32],
    notified: &mut [bool],
    rerun_waiters: &mut HashMap<NodeId, Vec<NodeId>>,
    ready: &mut VecDeque<NodeId>,
) {
    if let Some(ws) = rerun_waiters.remove(&i) {
        ready.extend(ws);
    }
    if std::mem::replace(&mut notified[i], true) {
        return;
    }
    for &d in &graph.dependants[i] {
        waiting[d] -= 1;
        if waiting[d] == 0 {
            ready.push_back(d);
        }
    }
}

/// An input of `consumer` produced by `producer` was unreadable: drop the producer's entry,
/// rerun it, and make `consumer` wait for it.
#[allow(clippy::too_many_arguments)]
fn recompute(
    graph: &Graph,
    actions: &mut ActionLog,
    outs: &[Option<Box<[OutRef]>>],
    producer: NodeId,
    consumer: NodeId,
    detail: String,
    rerun_waiters: &mut HashMap<NodeId, Vec<NodeId>>,
    corrupt_reason: &mut HashMap<NodeId, String>,
    ready: &mut VecDeque<NodeId>,
    log_errors: &mut Vec<String>,
) {
    let (key, _) = key_of(graph, outs, producer);
    if let Err(e) = actions.tombstone(&key) {
        log_errors.push(e.to_string());
    }
    let waiters = rerun_waiters.entry(producer).or_default();
    let first = waiters.is_empty();
    waiters.push(consumer);
    if first {
        corrupt_reason.insert(producer, detail);
        ready.push_back(producer);
    }
}
