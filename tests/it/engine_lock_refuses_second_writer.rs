//! One writer per store: while a run holds the store, a second `dag run --no-wait` exits 3
//! naming the holder's pid; without `--no-wait` it waits for the lock and then succeeds.
use crate::common;
use common::Env;
use std::time::{Duration, Instant};

const GRAPH: &str = r#"
[[node]]
path = "slow"
stage = "fold"
params = { sleep_ms = 1500 }
"#;

#[test]
fn lock_refuses_second_writer() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let mut holder = env
        .dag_std(&["run", &g, "-q"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let pid = holder.id();
    // The holder writes its pid into LOCK once it has the lock.
    let t0 = Instant::now();
    while std::fs::read_to_string(env.store.join("LOCK"))
        .ok()
        .map(|s| s.trim().to_string())
        != Some(pid.to_string())
    {
        assert!(
            t0.elapsed() < Duration::from_secs(10),
            "holder never took the lock"
        );
        std::thread::sleep(Duration::from_millis(10));
    }

    // Readers take no lock: `status` answers while the writer holds the store.
    assert_eq!(
        common::paths(&env.status()["dirty"]),
        common::set(&["slow"])
    );

    let out = env.dag(&["run", &g, "--no-wait", "-q"]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(3), "{stderr}");
    assert!(stderr.contains(&format!("pid {pid}")), "{stderr}");

    // Waiting: blocks until the holder is done, then finds everything cached.
    let out = env.dag(&["run", &g, "--json", "-q"]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains(&format!("is locked by pid {pid}; waiting")),
        "{stderr}"
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(
        holder.try_wait().unwrap().is_some(),
        "the waiter did not wait for the holder"
    );
    assert!(holder.wait().unwrap().success());
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["cached"], 1);
}
