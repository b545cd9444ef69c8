//! A worker process that finds its input blob corrupt reports it (exit 4, an `InputCorrupt`
//! result) instead of running on bad bytes: the scheduler drops the producer's entry, reruns
//! the producer, then the consumer, as with the local pool.
use crate::common;
use common::{Env, flip_blob_byte, set};

fn graph(tag: &str) -> String {
    format!(
        r#"
[[node]]
path = "big"
stage = "command"
params = {{ run = "yes 0123456789abcdef | head -c 10000 > big.bin", outputs = ["big.bin"] }}

[[node]]
path = "count"
stage = "command"
params = {{ run = "wc -c < big | tr -d ' ' > n.txt", outputs = ["n.txt"], env = {{ TAG = "{tag}" }} }}
inputs = {{ big = "big" }}
"#
    )
}

#[test]
fn process_executor_recomputes_the_producer_of_a_corrupt_input() {
    let env = Env::new(&graph("1"));
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 0, "{v:#}");
    let x = env.explain("big");
    let hex = x["outputs"][0]["digest"].as_str().unwrap().to_string();
    let blob = env.store.join("blobs").join(&hex[..2]).join(&hex[2..]);
    let intact = std::fs::read(&blob).unwrap();
    flip_blob_byte(&blob, 9999);
    env.write(&graph("2"));
    let (code, v) = env.run_json(&["--executor", "process"]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), set(&["big", "count"]));
    let why_big = v["executed_detail"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["path"] == "big")
        .unwrap()["why"][0]
        .as_str()
        .unwrap()
        .to_string();
    assert!(why_big.starts_with("cache entry corrupt"), "{why_big}");
    assert_eq!(std::fs::read(&blob).unwrap(), intact);
    assert!(
        env.dag(&["cache", "verify"])
            .output()
            .unwrap()
            .status
            .success()
    );
    let (_, v) = env.run_json(&["--executor", "process"]);
    assert!(common::executed(&v).is_empty(), "{v:#}");
}
