//! Run resources (`resources = { timeout_s, cpus, memory_mb, time, ... }` on a node, an
//! override or `[resources.<stage>]`) are not in the key: changing them reruns nothing.
//! A bad resource is refused before anything runs, naming the line and the field; the old
//! `timeout_s` param is refused with the way to say it now.
use crate::common::Env;

fn graph(resources: &str) -> String {
    format!(
        r#"
[resources.command]
cpus = 1

[[node]]
path = "c"
stage = "command"
params = {{ run = "echo hi > o", outputs = ["o"] }}
{resources}

[[node]]
path = "f"
stage = "fold"
inputs = {{ in = "c" }}
"#
    )
}

#[test]
fn resources_are_not_in_the_key() {
    let env = Env::new(&graph("resources = { timeout_s = 30 }"));
    assert_eq!(env.run_ok().len(), 2);
    for r in [
        "resources = { timeout_s = 60 }",
        "resources = { timeout_s = 0.5, cpus = 4, memory_mb = 2000, time = \"01:00:00\" }",
        "",
    ] {
        env.write(&graph(r));
        let ran = env.run_ok();
        assert!(ran.is_empty(), "{r}: {ran:?}");
    }
    env.write(&format!(
        "{}\n[[override]]\nmatch = \"c\"\nresources = {{ partition = \"long\" }}\n",
        graph("")
    ));
    assert!(env.run_ok().is_empty());
}

#[test]
fn bad_resources_and_the_old_timeout_param_are_refused_with_their_location() {
    let env = Env::new(&graph("resources = { timeout_s = -1 }"));
    let out = env
        .dag(&["run", env.graph.to_str().unwrap()])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("graph.toml:9"), "{err}");
    assert!(err.contains("resources.timeout_s"), "{err}");

    env.write(&graph("resources = { cores = 2 }"));
    let out = env
        .dag(&["status", env.graph.to_str().unwrap()])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(err.contains("cores"), "{err}");

    env.write(&graph("").replace("outputs = [\"o\"] }", "outputs = [\"o\"], timeout_s = 5 }"));
    let out = env
        .dag(&["status", env.graph.to_str().unwrap()])
        .assert()
        .code(2);
    let err = String::from_utf8_lossy(&out.get_output().stderr).to_string();
    assert!(
        err.contains("timeout_s") && err.contains("resources"),
        "{err}"
    );
}
