//! Keys exclude the node path, so two nodes doing identical work share one cache entry.
//! `dag explain B` must still answer for B (its status in the latest run, its path) and say
//! whose record it is (`shared_with`), in the top record and in upstream chains alike.
use crate::common;
use common::{Env, set};

fn graph(b_params: &str) -> String {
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
params = {{ {b_params} }}
inputs = {{ in = "src" }}

[[node]]
path = "after-b"
stage = "fold"
params = {{ salt = 1 }}
inputs = {{ in = "b" }}
"#
    )
}

#[test]
fn explain_names_the_asked_node_when_its_result_is_shared() {
    let env = Env::new(&graph("sleep_ms = 50"));
    assert_eq!(env.run_ok().len(), 4);
    // Now b does exactly what a does: a cache hit on a's entry; and after-b reruns for its
    // own param edit, so the latest run executed it while b was cached.
    env.write(&graph("").replace("salt = 1", "salt = 2"));
    assert_eq!(env.run_ok(), set(&["after-b"]));

    let x = env.explain("b");
    assert_eq!(x["node"], "b");
    assert_eq!(x["shared_with"], "a");
    assert_eq!(x["status"], "cached");
    let leaf = env.explain("after-b");
    assert_eq!(leaf["status"], "executed");
    let up = &leaf["upstream"][0];
    assert_eq!(up["node"], "b");
    assert_eq!(up["shared_with"], "a");
    // A node with its own record has no `shared_with`.
    assert!(env.explain("a").get("shared_with").is_none());

    let out = env.dag(&["explain", "b"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.starts_with("node     b\n         (same key as a"),
        "{text}"
    );
}
