//! No node is computed forever: an executor whose blob writes are lost (as with
//! `Blobs::put` made a no-op) makes the producer fail with the reason once its fresh result
//! fails verification, instead of the scheduler recomputing it and its consumer in a loop;
//! a requested node (nothing reads it) whose blob is missing right after its write fails too.
use dag::engine::digest::Digest;
use dag::engine::exec::{ExecError, Executor, Finished, InputSrc, Job, JobResult, Produced};
use dag::engine::schedule::{Outcome, Quiet, RunOptions, run_with};
use dag::engine::store::blobs::Blobs;
use dag::engine::{Graph, Store};
use std::collections::VecDeque;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::Duration;

/// Reports every job done with one blob output it never writes; a job whose input blob is
/// missing comes back as `InputCorrupt`, as a real worker's would.
struct LosesBlobs {
    blobs: Blobs,
    done: VecDeque<JobResult>,
    submitted: usize,
}

impl Executor for LosesBlobs {
    fn name(&self) -> &str {
        "loses-blobs"
    }
    fn submit(&mut self, job: Job) {
        self.submitted += 1;
        let missing = job
            .inputs
            .iter()
            .flat_map(|(_, s)| s)
            .find_map(|s| match s {
                InputSrc::Blob { digest, .. } => self.blobs.get(digest).err().map(|e| (*digest, e)),
                InputSrc::Bytes(_) => None,
            });
        let r = match missing {
            Some((digest, e)) => JobResult::InputCorrupt {
                job,
                digest,
                detail: e.to_string(),
            },
            None => {
                let digest = Digest::of(format!("never written: {}", job.path).as_bytes());
                JobResult::Done {
                    job,
                    done: Finished {
                        outputs: vec![Produced {
                            digest,
                            size: 10_000,
                            inline: None,
                        }],
                        log: None,
                        flags: Vec::new(),
                        started_unix_ms: 0,
                        duration_ms: 0.0,
                        executor: "loses-blobs".into(),
                        host: "test".into(),
                    },
                }
            }
        };
        self.done.push_back(r);
    }
    fn next(&mut self, _: Duration) -> Result<Option<JobResult>, ExecError> {
        Ok(self.done.pop_front())
    }
    fn cancel(&mut self) {}
}

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "fold"
params = { salt = 1 }

[[node]]
path = "b"
stage = "fold"
inputs = { in = "a" }

[[node]]
path = "alone"
stage = "fold"
params = { salt = 2 }
"#;

#[test]
fn result_failing_verification_after_its_write_fails_the_node_instead_of_looping() {
    let (tx, rx) = std::sync::mpsc::channel();
    // In a thread: before the fix this run never ends.
    std::thread::spawn(move || {
        let dir = tempfile::tempdir().unwrap();
        let reg = dag::engine::builtin::registry();
        let graph = Graph::parse(Path::new("g.toml"), GRAPH, &reg).unwrap();
        let mut store = Store::open_writer(dir.path(), false, false).unwrap();
        let mut exec = LosesBlobs {
            blobs: store.blobs.clone(),
            done: VecDeque::new(),
            submitted: 0,
        };
        let opts = RunOptions {
            jobs: 1,
            force: Vec::new(),
        };
        let rep = run_with(
            &graph,
            &mut store,
            &opts,
            &AtomicBool::new(false),
            &Quiet,
            &mut exec,
        );
        let by_path: Vec<(String, Outcome)> = graph
            .nodes
            .iter()
            .map(|n| n.path.clone())
            .zip(rep.outcomes)
            .collect();
        let _ = tx.send((by_path, exec.submitted));
    });
    let (outcomes, submitted) = rx
        .recv_timeout(Duration::from_secs(60))
        .expect("the run did not finish: it recomputes a node whose result cannot be kept");
    let get = |p: &str| outcomes.iter().find(|(q, _)| q == p).unwrap().1.clone();
    match get("a") {
        Outcome::Failed { error, .. } => {
            assert!(
                error.contains("failed verification right after it was written")
                    && error.contains("missing"),
                "{error}"
            )
        }
        o => panic!("a: {o:?}"),
    }
    assert!(
        matches!(get("b"), Outcome::Skipped { .. }),
        "{:?}",
        get("b")
    );
    match get("alone") {
        Outcome::Failed { error, .. } => {
            assert!(error.contains("right after it was written"), "{error}")
        }
        o => panic!("alone: {o:?}"),
    }
    // a once, b once, a recomputed once, alone once: bounded.
    assert!(submitted <= 4, "{submitted} jobs submitted");
}
