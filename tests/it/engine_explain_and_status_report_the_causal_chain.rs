//! The causal chain: after a root param edit, `status` lists the root dirty with the param
//! reason and its dependants pending on it; after the run, `explain LEAF` walks `upstream`
//! back to the root, each step saying why it ran.
use crate::common;
use common::{Env, set};
use serde_json::{Value, json};

fn graph(text: &str) -> String {
    format!(
        r#"
[[node]]
path = "root"
stage = "text"
params = {{ text = "{text}" }}

[[node]]
path = "mid"
stage = "fold"
inputs = {{ in = "root" }}

[[node]]
path = "other"
stage = "text"
params = {{ text = "o" }}

[[node]]
path = "leaf"
stage = "fold"
inputs = {{ in = ["mid", "other"] }}
"#
    )
}

#[test]
fn explain_and_status_report_the_causal_chain() {
    let env = Env::new(&graph("a"));
    env.run_ok();
    env.write(&graph("b"));

    let st = env.status();
    assert_eq!(st["fresh"], 1);
    assert_eq!(st["fresh_nodes"], json!(["other"]));
    assert_eq!(
        st["dirty"],
        json!([{ "path": "root", "why": ["param text changed \"a\" -> \"b\""] }])
    );
    assert_eq!(
        st["pending"],
        json!([
            { "path": "mid", "upstream": "root" },
            { "path": "leaf", "upstream": "root" }
        ])
    );

    assert_eq!(env.run_ok(), set(&["root", "mid", "leaf"]));
    let x = env.explain("leaf");
    assert_eq!(x["status"], "executed");
    let why = x["why"][0].as_str().unwrap();
    assert!(
        why == "input in changed 2 items -> 2 items (from mid)",
        "{why}"
    );
    let up = x["upstream"].as_array().unwrap();
    let mid = find(up, "mid");
    assert_eq!(mid["status"], "executed");
    assert!(
        mid["why"][0].as_str().unwrap().ends_with("(from root)"),
        "{mid}"
    );
    let root = find(mid["upstream"].as_array().unwrap(), "root");
    assert_eq!(root["status"], "executed");
    assert_eq!(root["why"], json!(["param text changed \"a\" -> \"b\""]));
    assert_eq!(root["upstream"], json!([]));
    // The untouched producer is in the chain too, as cached, with its original reason.
    let other = find(up, "other");
    assert_eq!(other["status"], "cached");
    assert_eq!(other["why"], json!(["new node"]));

    // `--depth 1` stops after the direct producers.
    let (_, d1) = common::json_of(&mut env.dag(&["explain", "leaf", "--json", "--depth", "1"]));
    assert_eq!(
        find(d1["upstream"].as_array().unwrap(), "mid")["upstream"],
        json!([])
    );
    // The text form shows the same chain, indented.
    let out = env.dag(&["explain", "leaf"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("\n  mid [fold] executed"), "{text}");
    assert!(text.contains("\n    root [text] executed"), "{text}");
    assert!(
        text.contains("because: param text changed \"a\" -> \"b\""),
        "{text}"
    );
}

fn find<'a>(list: &'a [Value], node: &str) -> &'a Value {
    list.iter()
        .find(|v| v["node"] == node)
        .unwrap_or_else(|| panic!("{node} not in {list:?}"))
}
