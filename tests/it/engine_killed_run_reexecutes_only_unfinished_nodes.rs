//! A `dag run` killed with SIGKILL mid-study loses nothing it had finished: `status` counts
//! the finished nodes as fresh, and the next run executes exactly the others.
use crate::common;
use common::{Env, strings};
use std::collections::BTreeSet;
use std::time::Duration;

const N: usize = 20;

const GRAPH: &str = r#"
[[node]]
path = "n{i:02}"
stage = "fold"
for = { i = { range = [0, 20] } }
params = { index = "{i}", sleep_ms = 150 }
"#;

#[test]
fn killed_run_reexecutes_only_unfinished_nodes() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let mut child = env
        .dag_std(&["run", &g, "-j", "1", "-q"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    // A few nodes in: after the first is recorded (so startup time does not matter).
    common::wait_for_first_record(&env);
    std::thread::sleep(Duration::from_millis(400));
    child.kill().unwrap(); // SIGKILL
    let status = child.wait().unwrap();
    assert!(!status.success(), "the run finished before it was killed");

    let st = env.status();
    let k = st["fresh"].as_u64().unwrap() as usize;
    assert!(
        0 < k && k < N,
        "fresh = {k}: kill came too early or too late"
    );
    let fresh = strings(&st["fresh_nodes"]);
    assert_eq!(fresh.len(), k);
    let dirty = common::paths(&st["dirty"]);
    assert_eq!(dirty.len(), N - k);
    assert!(fresh.is_disjoint(&dirty));

    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    let executed: BTreeSet<String> = common::executed(&v);
    assert_eq!(executed, dirty);
    assert_eq!(v["cached"].as_u64().unwrap() as usize, k);
}

#[test]
fn torn_tail_left_by_a_killed_writer_is_truncated_and_nothing_lost() {
    let env = Env::new(GRAPH.replace("sleep_ms = 150", "sleep_ms = 0").as_str());
    assert_eq!(env.run_ok().len(), N);
    let log = env.actions_log();
    let good = std::fs::read(&log).unwrap();
    // Half a frame at the end, as a write cut short would leave.
    let mut torn = good.clone();
    torn.extend_from_slice(&good[..40]);
    std::fs::write(&log, &torn).unwrap();
    assert_eq!(
        env.status()["fresh"],
        N as u64,
        "a reader ignores the torn tail"
    );

    let out = env
        .dag(&["run", "graph.toml", "--json", "-q"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("actions.log: torn tail of 40 bytes truncated"),
        "{stderr}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(std::fs::read(&log).unwrap(), good);
}
