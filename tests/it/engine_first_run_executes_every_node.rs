//! On an empty store, `dag run` executes every node of the graph exactly once, caches none,
//! and afterwards `status` says every node is fresh.
use crate::common;
use common::{Env, set, strings};

const GRAPH: &str = r#"
[vars]
d = { range = [0, 2] }

[[node]]
path = "src"
stage = "text"
params = { text = "hello" }

[[node]]
path = "d{d}/a"
stage = "fold"
for = ["d"]
params = { index = "{d}" }
inputs = { in = "src" }

[[node]]
path = "d{d}/b"
stage = "fold"
for = ["d"]
params = { mode = "pass" }
inputs = { in = "d{d}/a" }

[[node]]
path = "join"
stage = "command"
params = { run = "cat parts/* > all.txt", outputs = ["all.txt"] }
inputs = { parts = ["d0/b", "d1/b"] }
"#;

#[test]
fn first_run_executes_every_node() {
    let env = Env::new(GRAPH);
    let all = set(&["src", "d0/a", "d1/a", "d0/b", "d1/b", "join"]);
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), all);
    assert_eq!(v["cached"], 0);
    assert_eq!(v["failed"].as_array().unwrap().len(), 0);
    assert_eq!(v["skipped"].as_array().unwrap().len(), 0);
    // Each node ran once, with the reason "new node".
    let detail = v["executed_detail"].as_array().unwrap();
    assert_eq!(detail.len(), all.len());
    for d in detail {
        assert_eq!(d["why"], serde_json::json!(["new node"]), "{d}");
    }
    let st = env.status();
    assert_eq!(st["nodes"], 6);
    assert_eq!(st["fresh"], 6);
    assert_eq!(strings(&st["fresh_nodes"]), all);
}
