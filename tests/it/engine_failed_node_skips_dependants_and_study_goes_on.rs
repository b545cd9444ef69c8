//! A failing node fails alone: the run exits 1, `failed` holds it with its error, `skipped`
//! is exactly its transitive dependants, and every other node still executes. A command
//! stage exiting non-zero shows its log tail in the error output.
use crate::common;
use common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "root"
stage = "text"
params = { text = "r" }

[[node]]
path = "bad"
stage = "fold"
params = { fail = true }
inputs = { in = "root" }

[[node]]
path = "child"
stage = "fold"
inputs = { in = "bad" }

[[node]]
path = "grandchild"
stage = "fold"
inputs = { in = ["child", "sibling"] }

[[node]]
path = "sibling"
stage = "fold"
inputs = { in = "root" }

[[node]]
path = "sibling2"
stage = "fold"
inputs = { in = "sibling" }

[[node]]
path = "alone"
stage = "text"
params = { text = "a" }
"#;

#[test]
fn failed_node_skips_dependants_and_study_goes_on() {
    let env = Env::new(GRAPH);
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 1, "{v:#}");
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{v:#}");
    assert_eq!(failed[0]["path"], "bad");
    assert_eq!(failed[0]["error"], "bad: failed because param fail = true");
    assert_eq!(
        common::strings(&v["skipped"]),
        set(&["child", "grandchild"])
    );
    assert_eq!(
        common::executed(&v),
        set(&["root", "sibling", "sibling2", "alone"])
    );
    assert!(common::strings(&v["not_run"]).is_empty());
    assert_eq!(v["interrupted"], false);

    // A failure is not cached: the next run tries it again (and skips the same nodes).
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 1);
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["failed"][0]["path"], "bad");
    assert_eq!(
        common::strings(&v["skipped"]),
        set(&["child", "grandchild"])
    );

    // Fixed, the failed node and the skipped ones run; nothing else does.
    env.write(&GRAPH.replace("params = { fail = true }", "params = { fail = false }"));
    assert_eq!(env.run_ok(), set(&["bad", "child", "grandchild"]));
}

const CMD: &str = r#"
[[node]]
path = "tool"
stage = "command"
params = { run = "for i in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25; do echo line-$i; done; echo boom-tail >&2; exit 7", outputs = ["x"] }

[[node]]
path = "after"
stage = "fold"
inputs = { in = "tool" }

[[node]]
path = "ok"
stage = "text"
params = { text = "fine" }
"#;

#[test]
fn failed_command_shows_its_log_tail() {
    let env = Env::new(CMD);
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 1, "{v:#}");
    let f = &v["failed"][0];
    assert_eq!(f["path"], "tool");
    assert_eq!(f["error"], "command exited with 7");
    let tail = f["log_tail"].as_str().unwrap();
    // The last 20 lines: line-6 .. line-25 and the stderr line, not the first lines.
    assert!(tail.ends_with("line-25\nboom-tail"), "{tail}");
    assert_eq!(tail.lines().count(), 20, "{tail}");
    assert!(!tail.contains("line-5\n"), "{tail}");
    assert_eq!(common::strings(&v["skipped"]), set(&["after"]));
    assert_eq!(common::executed(&v), set(&["ok"]));

    // The human summary shows it too.
    let out = env.dag(&["run", "graph.toml"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("FAIL  tool: command exited with 7"), "{text}");
    assert!(text.contains("      | boom-tail"), "{text}");
    assert!(
        text.contains("skip  after (an upstream node failed)"),
        "{text}"
    );

    // `explain` of a failed node reports the failure from the latest run.
    let x = env.explain("tool");
    assert_eq!(x["status"], "failed");
    assert!(x["log_tail"].as_str().unwrap().contains("boom-tail"));
}
