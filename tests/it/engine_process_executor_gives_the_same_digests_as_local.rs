//! The executor is not part of a result: the same graph (synthetic `text`/`fold` stages and
//! command stages, inline and blob-sized outputs, a list input) run with `--executor local`
//! and `--executor process` against two stores gives identical output digests per node, and
//! a rerun of either store with the other executor executes nothing.
use crate::common;
use common::Env;
use serde_json::Value;

const GRAPH: &str = r#"
[vars]
d = { range = [0, 4] }

[[node]]
path = "src"
stage = "text"
params = { text = "hello" }

[[node]]
path = "d{d}"
stage = "fold"
for = ["d"]
params = { index = "{d}" }
inputs = { in = "src" }

[[node]]
path = "report"
stage = "command"
params = { run = "cat parts/* > r.txt; yes 0123456789abcdef | head -c 10000 > big.bin", outputs = ["r.txt", "big.bin"] }
inputs = { parts = "d*" }

[[node]]
path = "count"
stage = "command"
params = { run = "wc -c < big | tr -d ' ' > n.txt", outputs = ["n.txt"] }
inputs = { big = "report:big.bin" }

[[node]]
path = "end"
stage = "fold"
inputs = { in = ["count", "report:r.txt"] }
"#;

const NODES: &[&str] = &["src", "d0", "d1", "d2", "d3", "report", "count", "end"];

/// Output digests of every node, in order, from `explain`.
fn digests(env: &Env) -> Vec<(String, Vec<String>)> {
    NODES
        .iter()
        .map(|n| (n.to_string(), env.outputs_and_executor(n).0))
        .collect()
}

fn run(env: &Env, executor: &str) -> Value {
    let (code, v) = env.run_json(&["--executor", executor, "-j", "2"]);
    assert_eq!(code, 0, "{executor}: {v:#}");
    v
}

#[test]
fn process_executor_gives_the_same_digests_as_local() {
    let local = Env::new(GRAPH);
    let process = Env::new(GRAPH);
    assert_eq!(common::executed(&run(&local, "local")).len(), NODES.len());
    assert_eq!(
        common::executed(&run(&process, "process")).len(),
        NODES.len()
    );
    let (a, b) = (digests(&local), digests(&process));
    assert_eq!(a, b);
    // The blob-sized output really went through a blob file written by the worker.
    let report = process.explain("report");
    assert_eq!(report["outputs"][1]["size"], 10000, "{report:#}");
    let hex = report["outputs"][1]["digest"].as_str().unwrap();
    assert!(
        process
            .store
            .join("blobs")
            .join(&hex[..2])
            .join(&hex[2..])
            .is_file()
    );
    assert_eq!(report["executor"], "process");
    assert_eq!(local.explain("report")["executor"], "local");

    // Either store is fresh for the other executor.
    for (env, other) in [(&local, "process"), (&process, "local")] {
        let v = run(env, other);
        assert!(common::executed(&v).is_empty(), "{other}: {v:#}");
        assert_eq!(v["cached"], NODES.len());
    }
    // Job directories are gone once their results are read.
    let jobs = process.store.join("tmp").join("jobs");
    let left = std::fs::read_dir(&jobs).map(|d| d.count()).unwrap_or(0);
    assert_eq!(left, 0, "job directories left in {}", jobs.display());
}
