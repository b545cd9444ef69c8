//! A store made before the `DAG-STORE` marker existed (store names only, and an
//! `actions.log` in the log format, empty or not) is adopted, not refused: a writer keeps
//! its cached results and writes the marker, and a reader serves it without writing.
use crate::common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "hello" }
"#;

#[test]
fn store_without_the_marker_keeps_its_cache_and_gets_the_marker() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a"]));
    let marker = env.store.join("DAG-STORE");
    std::fs::remove_file(&marker).unwrap();
    let status = env.status();
    assert_eq!(status["fresh"], 1, "{status:#}");
    assert!(!marker.exists(), "a reader wrote the marker");
    assert!(env.run_ok().is_empty(), "the cached result was lost");
    assert_eq!(
        std::fs::read_to_string(&marker).unwrap(),
        "dag-store format 1\n"
    );
}

#[test]
fn store_without_the_marker_and_an_empty_log_is_adopted() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a"]));
    std::fs::remove_file(env.store.join("DAG-STORE")).unwrap();
    std::fs::write(env.actions_log(), b"").unwrap();
    assert_eq!(env.run_ok(), set(&["a"]));
    assert!(env.store.join("DAG-STORE").exists());
}
