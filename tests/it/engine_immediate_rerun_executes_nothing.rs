//! Running the same graph twice: the second run executes nothing and reuses every node.
use crate::common;
use common::Env;

const GRAPH: &str = r#"
[vars]
d = { range = [0, 3] }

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
params = { run = "cat parts/* > r.txt", outputs = ["r.txt"] }
inputs = { parts = "d*" }
"#;

#[test]
fn immediate_rerun_executes_nothing() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok().len(), 5);
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["cached"], 5);
    // And a third time, still nothing (aliases written by the second run change nothing).
    let (_, v) = env.run_json(&[]);
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["cached"], 5);
}
