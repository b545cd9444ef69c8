//! When one item of a list input changes, the consumer's dirty reason names the producer of
//! that item, not just "3 producers".
use crate::common;
use common::Env;

fn graph(t1: &str) -> String {
    format!(
        r#"
[[node]]
path = "t0"
stage = "text"
params = {{ text = "a" }}

[[node]]
path = "t1"
stage = "text"
params = {{ text = "{t1}" }}

[[node]]
path = "t2"
stage = "text"
params = {{ text = "c" }}

[[node]]
path = "all"
stage = "fold"
inputs = {{ in = "t*" }}
"#
    )
}

#[test]
fn reason_names_the_changed_producer() {
    let env = Env::new(&graph("b"));
    env.run_ok();
    env.write(&graph("B"));
    env.run_ok();
    let why = env.explain("all")["why"].to_string();
    assert!(
        why.contains("input in changed") && why.contains("(from t1)"),
        "{why}"
    );
    assert!(!why.contains("t0") && !why.contains("t2"), "{why}");
}
