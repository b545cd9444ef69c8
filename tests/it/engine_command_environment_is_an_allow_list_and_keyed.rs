//! A command sees only the environment its node declares, and all of it is keyed: a
//! variable of `dag`'s environment reaches it only through `pass_env`, whose captured value
//! is in the key (WHO=alice then WHO=bob reruns the node and gives bob); nothing per path
//! (no `DAG_NODE`) is passed, so two paths doing the same work share one result.
use crate::common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "open"
stage = "command"
params = { run = "printf '%s|%s|%s' \"$WHO\" \"$DAG_NODE\" \"$PATH\" > o", outputs = ["o"] }

[[node]]
path = "passed"
stage = "command"
params = { run = "printf %s \"$WHO\" > o", outputs = ["o"], pass_env = ["WHO"] }

[[node]]
path = "twin"
stage = "command"
params = { run = "printf %s \"$WHO\" > o", outputs = ["o"], pass_env = ["WHO"] }
"#;

fn out(env: &Env, node: &str, who: &str) -> String {
    let (code, v) = crate::common::json_of(env.dag(&["show", node]).env("WHO", who));
    assert_eq!(code, 0, "{v}");
    v["o"].as_str().unwrap().to_string()
}

fn run(env: &Env, who: &str) -> std::collections::BTreeSet<String> {
    let g = env.graph.to_str().unwrap().to_string();
    let (code, v) = crate::common::json_of(env.dag(&["run", &g, "--json", "-q"]).env("WHO", who));
    assert_eq!(code, 0, "{v:#}");
    crate::common::executed(&v)
}

#[test]
fn command_environment_is_an_allow_list_and_keyed() {
    let env = Env::new(GRAPH);
    // `twin` does the same work as `passed`: one of them runs, the other reuses it.
    let first = run(&env, "alice");
    assert_eq!(first.len(), 2, "{first:?}");
    assert!(first.contains("open"));
    // Undeclared: WHO and DAG_NODE are not seen; PATH is the fixed default.
    assert_eq!(out(&env, "open", "alice"), "||/usr/local/bin:/usr/bin:/bin");
    assert_eq!(out(&env, "passed", "alice"), "alice");
    assert_eq!(out(&env, "twin", "alice"), "alice");

    // Same environment: nothing runs. Another value of a passed variable: exactly the nodes
    // that pass it rerun (once for the two identical ones), and give the new value.
    assert!(run(&env, "alice").is_empty());
    let bob = run(&env, "bob");
    assert_eq!(bob.len(), 1, "{bob:?}");
    assert!(bob.is_subset(&set(&["passed", "twin"])), "{bob:?}");
    assert_eq!(out(&env, "passed", "bob"), "bob");
    assert_eq!(out(&env, "twin", "bob"), "bob");

    // `explain` says where the value came from.
    let (_, x) =
        crate::common::json_of(env.dag(&["explain", "passed", "--json"]).env("WHO", "bob"));
    let who = x["settings"]
        .as_array()
        .unwrap()
        .iter()
        .find(|s| s["name"] == "env_captured.WHO")
        .expect("captured value listed")
        .clone();
    assert_eq!(who["value"], "bob");
    assert_eq!(who["source"], "environment");
}
