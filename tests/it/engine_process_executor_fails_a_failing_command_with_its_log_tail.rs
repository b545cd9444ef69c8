//! Under `--executor process` a failing command is a failed node like under the local pool:
//! its error and log tail come back through the worker's result file, its dependants are
//! skipped, the rest of the graph runs, the run exits 1, and no job directory is left.
use crate::common;
use common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "tool"
stage = "command"
params = { run = "for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25; do echo line-$i; done; echo boom-tail >&2; exit 7", outputs = ["x"] }

[[node]]
path = "after"
stage = "fold"
inputs = { in = "tool" }

[[node]]
path = "later"
stage = "fold"
inputs = { in = "after" }

[[node]]
path = "ok"
stage = "text"
params = { text = "fine" }

[[node]]
path = "ok2"
stage = "fold"
inputs = { in = "ok" }
"#;

#[test]
fn process_executor_fails_a_failing_command_with_its_log_tail() {
    let env = Env::new(GRAPH);
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 1, "{v:#}");
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{v:#}");
    assert_eq!(failed[0]["path"], "tool");
    assert_eq!(failed[0]["error"], "command exited with 7");
    let tail = failed[0]["log_tail"].as_str().unwrap();
    assert!(tail.ends_with("line-25\nboom-tail"), "{tail}");
    assert_eq!(tail.lines().count(), 20, "{tail}");
    assert_eq!(common::strings(&v["skipped"]), set(&["after", "later"]));
    assert_eq!(common::executed(&v), set(&["ok", "ok2"]));
    let jobs = env.store.join("tmp").join("jobs");
    let left = std::fs::read_dir(&jobs).map(|d| d.count()).unwrap_or(0);
    assert_eq!(left, 0, "job directories left in {}", jobs.display());

    // Not cached: the next run tries it again, and only it.
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 1, "{v:#}");
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["failed"][0]["path"], "tool");
    assert!(
        v["failed"][0]["log_tail"]
            .as_str()
            .unwrap()
            .ends_with("boom-tail")
    );
}
