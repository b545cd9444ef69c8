//! Early cutoff: a node whose key changed but whose output bytes did not reruns alone; its
//! dependants are keyed on its output digest, so they stay cached.
use crate::common;
use common::{Env, set};

fn graph(salt: i64, text: &str) -> String {
    format!(
        r#"
[[node]]
path = "src"
stage = "text"
params = {{ text = "{text}" }}

[[node]]
path = "pass"
stage = "fold"
params = {{ mode = "pass", salt = {salt} }}
inputs = {{ in = "src" }}

[[node]]
path = "c1"
stage = "fold"
inputs = {{ in = "pass" }}

[[node]]
path = "c2"
stage = "fold"
inputs = {{ in = "c1" }}

[[node]]
path = "cmd"
stage = "command"
params = {{ run = "cat x > y", outputs = ["y"] }}
inputs = {{ x = "pass" }}
"#
    )
}

#[test]
fn early_cutoff_stops_propagation_when_output_unchanged() {
    let env = Env::new(&graph(1, "same"));
    assert_eq!(env.run_ok().len(), 5);

    // Salt changes the pass node's key, not its output.
    env.write(&graph(2, "same"));
    let st = env.status();
    assert_eq!(common::paths(&st["dirty"]), set(&["pass"]));
    assert_eq!(common::paths(&st["pending"]), set(&["c1", "c2", "cmd"]));
    assert_eq!(env.run_ok(), set(&["pass"]));
    assert_eq!(env.status()["fresh"], 5);

    // Control: when the bytes do change, the change propagates all the way.
    env.write(&graph(2, "different"));
    assert_eq!(env.run_ok(), set(&["src", "pass", "c1", "c2", "cmd"]));
}
