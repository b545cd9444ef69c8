//! Ctrl-C under `--executor process`: the scheduler passes the interrupt to its workers (the
//! cancel file in each job directory), the run exits 130 with the finished nodes recorded and
//! the others `not_run` (not failed), and the next run executes exactly the not-run nodes.
use crate::common;
use common::{Env, strings};
use std::time::Duration;

const GRAPH: &str = r#"
[[node]]
path = "n{i}"
stage = "fold"
for = { i = { range = [0, 6] } }
params = { index = "{i}", sleep_ms = 400 }

[[node]]
path = "after"
stage = "fold"
inputs = { in = "n*" }
"#;

#[test]
fn process_executor_interrupt_stops_workers_and_exits_130() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let child = env
        .dag_std(&[
            "run",
            &g,
            "-j",
            "2",
            "--executor",
            "process",
            "--json",
            "-q",
        ])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    common::wait_for_first_record(&env);
    std::thread::sleep(Duration::from_millis(100));
    let kill = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["interrupted"], true);
    assert_eq!(v["failed"], serde_json::json!([]), "{v:#}");
    assert_eq!(v["skipped"], serde_json::json!([]), "{v:#}");
    let done = common::executed(&v);
    let not_run = strings(&v["not_run"]);
    assert!(!done.is_empty() && done.len() < 6, "{v:#}");
    assert!(not_run.contains("after"));
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), not_run);
}
