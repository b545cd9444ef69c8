//! Editing one node's param reruns that node and its (transitive) dependants, and nothing
//! else; `explain` names the param with its old and new value and says the node executed.
use crate::common;
use common::{Env, set};

fn graph(salt: i64) -> String {
    format!(
        r#"
[[node]]
path = "root"
stage = "text"
params = {{ text = "r" }}

[[node]]
path = "a"
stage = "fold"
inputs = {{ in = "root" }}

[[node]]
path = "b"
stage = "fold"
params = {{ index = 1, salt = {salt} }}
inputs = {{ in = "a" }}

[[node]]
path = "c"
stage = "fold"
inputs = {{ in = "b" }}

[[node]]
path = "d"
stage = "fold"
inputs = {{ in = ["c", "a"] }}

[[node]]
path = "side"
stage = "fold"
inputs = {{ in = "a" }}

[[node]]
path = "alone"
stage = "text"
params = {{ text = "x" }}
"#
    )
}

#[test]
fn param_edit_reruns_exactly_the_node_and_its_dependants() {
    let env = Env::new(&graph(1));
    assert_eq!(env.run_ok().len(), 7);

    env.write(&graph(2));
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), set(&["b", "c", "d"]));
    assert_eq!(v["cached"], 4);

    let x = env.explain("b");
    assert_eq!(x["status"], "executed");
    assert_eq!(x["why"], serde_json::json!(["param salt changed 1 -> 2"]));
    let typed = &x["why_typed"][0]["ParamChanged"];
    assert_eq!(typed["name"], "salt");
    assert_eq!(typed["old"], serde_json::json!({ "Int": 1 }));
    assert_eq!(typed["new"], serde_json::json!({ "Int": 2 }));
    assert_eq!(x["params"]["salt"], 2);

    // A dependant reran because its input changed, not because of a param.
    let c = env.explain("c");
    assert_eq!(c["status"], "executed");
    let why = c["why"][0].as_str().unwrap();
    assert!(
        why.starts_with("input in changed") && why.ends_with("(from b)"),
        "{why}"
    );
    // An untouched node is reported as cached relative to the latest run.
    assert_eq!(env.explain("side")["status"], "cached");

    // Removing the param is an edit too: (unset) on the new side.
    // (b keeps `index`, so it does not collide with `side`, which does the same work as a
    // param-less fold of `a` and would legitimately be a cache hit: keys exclude the path.)
    env.write(&graph(2).replace(", salt = 2", ""));
    assert_eq!(env.run_ok(), set(&["b", "c", "d"]));
    assert_eq!(
        env.explain("b")["why"],
        serde_json::json!(["param salt changed 2 -> (unset)"])
    );

    // Reverting to the original value finds every original entry still in the store.
    env.write(&graph(1));
    assert!(env.run_ok().is_empty());
    assert_eq!(env.status()["fresh"], 7);
}
