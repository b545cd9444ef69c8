//! `dag run --force GLOB` reruns the matching nodes even though they are fresh (reason
//! "forced"); reproducing the same bytes, their dependants stay cached.
use crate::common;
use common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "src"
stage = "text"
params = { text = "s" }

[[node]]
path = "step/{i}"
stage = "fold"
for = { i = [1, 2, 3] }
params = { index = "{i}" }
inputs = { in = "src" }

[[node]]
path = "sum"
stage = "fold"
inputs = { in = "step/*" }
"#;

#[test]
fn force_reruns_matched_nodes_and_cutoff_still_applies() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok().len(), 5);
    let (code, v) = env.run_json(&["--force", "step/*"]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), set(&["step/1", "step/2", "step/3"]));
    for d in v["executed_detail"].as_array().unwrap() {
        assert_eq!(d["why"], serde_json::json!(["forced"]));
    }
    let (_, v) = env.run_json(&["--force", "src", "--force", "sum"]);
    assert_eq!(common::executed(&v), set(&["src", "sum"]));
    assert!(env.run_ok().is_empty());
}
