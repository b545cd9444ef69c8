//! `dag gc` says how many actions it kept and dropped, and keeps every node path's link to
//! its result, including a node that reuses another node's result (identical work, one
//! cache entry): after gc that node is still known by its own path and a rerun executes
//! nothing.
use crate::common::{Env, set};

fn graph(c: &str) -> String {
    format!(
        r#"
[[node]]
path = "src"
stage = "text"
params = {{ text = "s" }}

[[node]]
path = "a"
stage = "fold"
inputs = {{ in = "src" }}

[[node]]
path = "b"
stage = "fold"
inputs = {{ in = "src" }}

[[node]]
path = "c"
stage = "text"
params = {{ text = "{c}" }}
"#
    )
}

fn node_paths(env: &Env) -> serde_json::Value {
    let (code, v) = crate::common::json_of(&mut env.dag(&["cache", "stats", "--json"]));
    assert_eq!(code, 0);
    v["node_paths"].clone()
}

#[test]
fn gc_says_what_it_kept_and_keeps_shared_results_named() {
    let env = Env::new(&graph("one"));
    let first = env.run_ok();
    assert_eq!(first.len(), 3, "a and b share one result: {first:?}");
    env.write(&graph("two"));
    assert_eq!(env.run_ok(), set(&["c"]));
    assert_eq!(node_paths(&env), 4);

    let out = env.dag(&["gc"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(out.status.success(), "{text}");
    assert!(text.contains("kept 3 actions, dropped 1;"), "{text}");
    assert_eq!(node_paths(&env), 4);
    for node in ["a", "b"] {
        let x = env.explain(node);
        assert_eq!(x["node"], node, "{x:#}");
    }
    assert!(env.run_ok().is_empty());
}
