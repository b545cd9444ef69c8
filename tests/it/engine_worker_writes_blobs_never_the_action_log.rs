//! `dag worker JOB_DIR` runs one job without the store's lock and without the action log:
//! while this test holds the writer lock, a worker given a job file (an inline input that
//! lives only in the action log travels in the job file, a blob input by digest) reads its
//! inputs, writes its output blobs and a result file naming the executor and host, and leaves
//! `actions.log` byte-identical. Run through `dag run --executor process`, the same node's
//! record says it ran on `process` on this host.
use crate::common;
use common::Env;
use dag::engine::exec::worker::{self, JobFile, JobItem, WorkerResult};
use dag::engine::{Digest, Graph, Store};
use std::time::Duration;

const BASE: &str = r#"
[[node]]
path = "small"
stage = "text"
params = { text = "hello" }

[[node]]
path = "large"
stage = "text"
params = { text = "LARGE" }
"#;

const JOB_NODE: &str = r#"
[[node]]
path = "job"
stage = "command"
params = { run = "cat small large > cat.txt; yes ab | head -c 10000 > big.bin", outputs = ["cat.txt", "big.bin"] }
inputs = { small = "small", large = "large" }
"#;

fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .unwrap()
        .trim()
        .to_string()
}

#[test]
fn worker_writes_blobs_never_the_action_log() {
    // `large` is over the inline limit (4096 bytes), so it is a blob; `small` is inline.
    let large = "0123456789abcdef".repeat(320);
    let base = BASE.replace("LARGE", &large);
    let env = Env::new(&base);
    assert_eq!(env.run_ok().len(), 2);
    let full = format!("{base}{JOB_NODE}");
    env.write(&full);
    let graph = Graph::load(&env.graph, &dag::stages::registry()).unwrap();
    let node = &graph.nodes[graph.node("job").unwrap()];

    // The test is the store's writer now: a worker that took the lock would hang.
    let store = Store::open_writer(&env.store, true, false).unwrap();
    let inputs = node
        .inputs
        .iter()
        .map(|b| {
            let items = b
                .sources
                .iter()
                .map(|&(p, o)| {
                    let key = store.actions.key_for_path(&graph.nodes[p].path).unwrap();
                    let r = store.actions.get(&key).unwrap().outputs[o];
                    JobItem {
                        digest: r.digest,
                        inline: store.actions.inline(&r).map(|b| b.unwrap()),
                    }
                })
                .collect();
            (b.name.clone(), items)
        })
        .collect::<Vec<(String, Vec<JobItem>)>>();
    let item = |name: &str| &inputs.iter().find(|(n, _)| n == name).unwrap().1[0];
    assert!(item("small").inline.is_some(), "small should be inline");
    assert!(item("large").inline.is_none(), "large should be a blob");
    let job = JobFile {
        store: env.store.clone(),
        durable: false,
        executor: "process".into(),
        node: node.path.clone(),
        stage: node.stage.name().to_string(),
        stage_version: node.stage.version(),
        params: node.params_bytes.to_vec(),
        key: Digest::of(b"any key: the worker does not recompute it"),
        n_outputs: node.outputs.len(),
        resources: Default::default(),
        inputs,
    };
    let dir = env.dir.path().join("job-dir");
    worker::write_job(&dir, &job).unwrap();
    let log_before = std::fs::read(env.actions_log()).unwrap();
    let cat = format!("hello{large}");
    let cat_blob = store.blobs.path(&Digest::of(cat.as_bytes()));
    assert!(!cat_blob.exists());

    let out = env
        .dag(&["worker", dir.to_str().unwrap()])
        .timeout(Duration::from_secs(30))
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "worker: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert_eq!(std::fs::read(env.actions_log()).unwrap(), log_before);
    let WorkerResult::Done(done) = worker::read_result(&dir).unwrap() else {
        panic!("worker did not succeed")
    };
    assert_eq!(done.executor, "process");
    assert_eq!(done.host, host());
    assert_eq!(done.outputs.len(), 2);
    // Both outputs are over the inline limit: blob files, verified by reading them back.
    assert_eq!(done.outputs[0].digest, Digest::of(cat.as_bytes()));
    assert_eq!(done.outputs[1].size, 10000);
    for p in &done.outputs {
        assert!(p.inline.is_none());
        assert_eq!(store.blobs.get(&p.digest).unwrap().len() as u64, p.size);
    }
    drop(store);

    // Through the scheduler: the record comes from the scheduler, the executor and host
    // from the worker that ran the job.
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), common::set(&["job"]));
    let x = env.explain("job");
    assert_eq!(x["executor"], "process", "{x:#}");
    assert_eq!(x["host"], host(), "{x:#}");
    assert_eq!(x["outputs"][0]["digest"], done.outputs[0].digest.hex());
}

#[test]
fn worker_refuses_a_job_directory_without_a_job_file() {
    let env = Env::new(BASE);
    let dir = env.dir.path().join("empty");
    std::fs::create_dir_all(&dir).unwrap();
    let out = env
        .dag(&["worker", dir.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("empty/job"), "{err}");
    assert!(!env.actions_log().exists());
}
