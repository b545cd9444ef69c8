//! `dag status` says exactly what `dag run` would execute when a blob nobody will read is
//! corrupt: a corrupt output of a node whose consumers are all cached is not read by a run
//! (the consumers' results are reused), so status reports every node fresh and the run
//! executes nothing.
use crate::common::{Env, executed, flip_blob_byte, set};

const GRAPH: &str = r#"
[[node]]
path = "big"
stage = "command"
params = { run = "yes 0123456789abcdef | head -c 10000 > big.bin", outputs = ["big.bin"] }

[[node]]
path = "count"
stage = "command"
params = { run = "wc -c < big | tr -d ' ' > n.txt", outputs = ["n.txt"] }
inputs = { big = "big" }
"#;

fn blob_of(env: &Env, node: &str) -> std::path::PathBuf {
    let x = env.explain(node);
    let hex = x["outputs"][0]["digest"].as_str().unwrap().to_string();
    env.store.join("blobs").join(&hex[..2]).join(&hex[2..])
}

#[test]
fn status_predicts_the_run_when_an_unread_blob_is_corrupt() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["big", "count"]));
    flip_blob_byte(&blob_of(&env, "big"), 5000);
    let st = env.status();
    assert_eq!(st["dirty"], serde_json::json!([]), "{st:#}");
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    assert!(executed(&v).is_empty(), "{v:#}");
}
