//! Corruption is detected, never served: a flipped byte in an output blob (outputs over 4096
//! bytes live in `store/blobs/ab/…`) is found by `dag cache verify` and by a consumer reading
//! it, and the producer is recomputed; a flipped byte in `actions.log` is reported at load
//! (naming the node and the offset), the next writer repairs the log, and only the node
//! whose frame it hit is recomputed.
use crate::common;
use common::{Env, flip_blob_byte, flip_byte, set};
use std::path::PathBuf;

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

[[node]]
path = "after"
stage = "fold"
inputs = {{ in = "count" }}
"#
    )
}

/// The blob file of a node's only output, checked to be a blob (not inline).
fn blob_of(env: &Env, node: &str) -> PathBuf {
    let x = env.explain(node);
    let out = &x["outputs"][0];
    assert_eq!(out["size"], 10000, "{x:#}");
    let hex = out["digest"].as_str().unwrap();
    let p = env.store.join("blobs").join(&hex[..2]).join(&hex[2..]);
    assert!(p.exists(), "blob {} missing", p.display());
    p
}

#[test]
fn flipped_blob_byte_is_found_by_verify_and_only_its_node_reruns() {
    let env = Env::new(&graph("1"));
    assert_eq!(env.run_ok(), set(&["big", "count", "after"]));
    let n = env.dag(&["show", "count"]).output().unwrap();
    assert!(String::from_utf8_lossy(&n.stdout).contains("10000"));

    // (a) Flip a payload byte: verify names the node, exits 1, and drops the entry.
    let blob = blob_of(&env, "big");
    let intact = std::fs::read(&blob).unwrap();
    flip_blob_byte(&blob, 5000);
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(text.contains("corrupt: big "), "{text}");
    assert!(text.contains("CORRUPTION FOUND"), "{text}");
    // The dropped entry is reported as a cache miss of a known node, not as a new node.
    let st = env.status();
    assert_eq!(
        st["dirty"],
        serde_json::json!([{ "path": "big", "why": [
            "no cache entry for an unchanged node (collected or new store)"
        ] }])
    );
    // Reproduced bytes are identical, so the dependants are cut off.
    assert_eq!(env.run_ok(), set(&["big"]));
    let ok = env.dag(&["cache", "verify"]).output().unwrap();
    assert_eq!(
        ok.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ok.stdout)
    );

    // (b) Flip again, without verify, and make the consumer rerun: reading the blob fails
    // its digest, so the producer is recomputed first, then the consumer executes.
    let blob = blob_of(&env, "big");
    flip_blob_byte(&blob, 9999);
    env.write(&graph("2"));
    let (code, v) = env.run_json(&[]);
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
    // The recomputed blob is intact again.
    assert_eq!(std::fs::read(blob_of(&env, "big")).unwrap(), intact);
    assert!(env.run_ok().is_empty());
}

const LOG_GRAPH: &str = r#"
[[node]]
path = "root"
stage = "text"
params = { text = "r" }

[[node]]
path = "node-mid"
stage = "fold"
params = { mode = "pass", salt = 1 }
inputs = { in = "root" }

[[node]]
path = "leaf"
stage = "fold"
inputs = { in = "node-mid" }

# A salt of its own: without it `other` does exactly `leaf`'s work (`node-mid` passes
# `root` through) and would share its key, racing for who runs first.
[[node]]
path = "other"
stage = "fold"
params = { salt = 2 }
inputs = { in = "root" }
"#;

#[test]
fn flipped_actions_log_byte_is_reported_and_only_that_node_recomputed() {
    let env = Env::new(LOG_GRAPH);
    assert_eq!(env.run_ok().len(), 4);
    // The first mention of `node-mid` is the path in its own action frame (its consumer's
    // frame, which also names it, is written later).
    let log = std::fs::read(env.actions_log()).unwrap();
    let at = log
        .windows(8)
        .position(|w| w == b"node-mid")
        .expect("path in log");
    flip_byte(&env.actions_log(), at + 2);

    let st = env.status();
    assert_eq!(common::paths(&st["dirty"]), set(&["node-mid"]), "{st:#}");

    let out = env
        .dag(&["run", env.graph.to_str().unwrap(), "--json", "-q"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    // Named by the path it still holds (damaged by the flip) and its offset.
    let frame_at = log[..at].windows(4).rposition(|w| w == b"DAGA").unwrap();
    assert!(
        stderr.contains(&format!(
            "actions.log: corrupt frame of node `noee-mid` at byte {frame_at}"
        )),
        "{stderr}"
    );
    assert!(stderr.contains("actions.log: repaired"), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(common::executed(&v), set(&["node-mid"]));
    assert_eq!(v["cached"], 3);
    assert!(env.run_ok().is_empty());
    // The writer rewrote the log without the damaged frame: verify is clean at once.
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert!(text.contains("all intact"), "{text}");
    assert!(env.dag(&["gc"]).output().unwrap().status.success());
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stdout)
    );
    assert!(env.run_ok().is_empty());
}
