//! `dag status` and `dag run --dry-run` end with how many nodes are fresh, dirty (will run)
//! and pending (run unless their dirty upstream reproduces its output), and the counts
//! match the nodes listed: after editing the head of a chain, the head is dirty, the rest of
//! the chain pending, and an unrelated node fresh.
use crate::common::{Env, set};

fn graph(head: &str) -> String {
    format!(
        r#"
[[node]]
path = "a"
stage = "text"
params = {{ text = "{head}" }}

[[node]]
path = "b"
stage = "fold"
params = {{ mode = "pass", salt = 1 }}
inputs = {{ in = "a" }}

[[node]]
path = "c"
stage = "fold"
params = {{ mode = "pass", salt = 2 }}
inputs = {{ in = "b" }}

[[node]]
path = "d"
stage = "text"
params = {{ text = "unrelated" }}
"#
    )
}

fn stdout_of(env: &Env, args: &[&str]) -> String {
    let out = env.dag(args).output().unwrap();
    assert_eq!(out.status.code(), Some(0), "{args:?}");
    String::from_utf8(out.stdout).unwrap()
}

#[test]
fn status_and_dry_run_count_fresh_dirty_and_pending_nodes() {
    let env = Env::new(&graph("x"));
    assert_eq!(env.run_ok(), set(&["a", "b", "c", "d"]));
    env.write(&graph("y"));
    let g = env.graph.to_str().unwrap();
    let st = stdout_of(&env, &["status", g]);
    assert!(st.contains("dirty    a: "), "{st}");
    assert!(st.contains("pending  b (after a)"), "{st}");
    assert!(st.contains("pending  c (after a)"), "{st}");
    assert!(
        st.trim_end()
            .ends_with(": 4 nodes, 1 fresh, 1 dirty, 2 pending"),
        "{st}"
    );
    let dry = stdout_of(&env, &["run", g, "--dry-run"]);
    assert!(
        dry.trim_end()
            .ends_with(": dry run, nothing written: 1 would run, 2 more may run, 1 cached"),
        "{dry}"
    );
}
