//! `dag gc` keeps the latest action of every node path and the blobs they reference, and
//! drops superseded actions and unreferenced blobs: after it, the graph is still fully
//! cached and verifies clean, while reverting an edit has to recompute.
use crate::common;
use common::{Env, set};

fn graph(v: &str) -> String {
    format!(
        r#"
[[node]]
path = "big"
stage = "command"
params = {{ run = "yes $V | head -c 10000 > big.bin", outputs = ["big.bin"], env = {{ V = "{v}" }} }}

[[node]]
path = "use"
stage = "command"
params = {{ run = "head -c 3 big > head.txt", outputs = ["head.txt"] }}
inputs = {{ big = "big" }}

[[node]]
path = "fixed"
stage = "text"
params = {{ text = "f" }}
"#
    )
}

fn stats(env: &Env) -> serde_json::Value {
    let (code, v) = common::json_of(&mut env.dag(&["cache", "stats", "--json"]));
    assert_eq!(code, 0);
    v
}

#[test]
fn gc_keeps_latest_results_and_drops_superseded() {
    let env = Env::new(&graph("a"));
    assert_eq!(env.run_ok().len(), 3);
    env.write(&graph("b"));
    assert_eq!(env.run_ok(), set(&["big", "use"]));
    let before = stats(&env);
    assert_eq!(before["actions"], 5);
    assert_eq!(before["blobs"], 2);

    let dry = env.dag(&["gc", "--dry-run"]).output().unwrap();
    assert!(
        String::from_utf8_lossy(&dry.stdout).contains("would drop 2 superseded actions, 1 blobs"),
        "{}",
        String::from_utf8_lossy(&dry.stdout)
    );
    assert_eq!(stats(&env)["actions"], 5, "dry run changed nothing");

    assert!(env.dag(&["gc"]).output().unwrap().status.success());
    let after = stats(&env);
    assert_eq!(after["actions"], 3);
    assert_eq!(after["node_paths"], 3);
    assert_eq!(after["blobs"], 1);
    assert!(after["actions_log_bytes"].as_u64() < before["actions_log_bytes"].as_u64());

    assert!(env.run_ok().is_empty());
    let v = env.dag(&["cache", "verify"]).output().unwrap();
    assert_eq!(v.status.code(), Some(0));
    let (_, shown) = common::json_of(&mut env.dag(&["show", "use"]));
    assert_eq!(shown, serde_json::json!({ "head.txt": "b\nb" }));

    env.write(&graph("a"));
    assert_eq!(env.run_ok(), set(&["big", "use"]));
}

#[test]
fn gc_keeps_only_the_newest_run_records() {
    let env = Env::new(&graph("1"));
    for _ in 0..3 {
        env.run_ok();
    }
    let runs = || std::fs::read_dir(env.store.join("runs")).unwrap().count();
    assert_eq!(runs(), 3);
    let out = env.dag(&["gc", "--keep-runs", "1"]).output().unwrap();
    assert!(String::from_utf8_lossy(&out.stdout).contains("2 old run records"));
    assert_eq!(runs(), 1);
    // explain still knows the newest run, and nothing was lost.
    assert_eq!(env.explain("big")["status"], "cached");
    assert!(env.run_ok().is_empty());
}
