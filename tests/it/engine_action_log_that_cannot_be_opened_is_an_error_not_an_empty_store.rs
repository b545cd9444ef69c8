//! An `actions.log` that exists but cannot be opened (here a symlink loop in its place) is
//! an error naming it, on the read-only commands too: never read as an empty store, which
//! would make `status` call every cached node new.
use crate::common;
use common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "hello" }
"#;

#[test]
fn symlink_loop_in_place_of_the_action_log_fails_status_naming_it() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a"]));
    let log = env.store.join("actions.log");
    std::fs::remove_file(&log).unwrap();
    std::os::unix::fs::symlink(&log, &log).unwrap();
    let g = env.graph.to_str().unwrap();
    let out = env.dag(&["status", g]).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_ne!(out.status.code(), Some(0), "status must fail: {stderr}");
    assert!(stderr.contains("actions.log"), "{stderr}");
}
