//! A read-only command (`dag show`, `dag export`) that meets a corrupt blob reports it and
//! leaves the file alone (it does not hold the store lock); `dag cache verify` drops it and
//! the next run recomputes exactly its producer.
use crate::common;
use common::{Env, flip_blob_byte, set};

const GRAPH: &str = r#"
[[node]]
path = "big"
stage = "command"
params = { run = "yes 0123456789abcdef | head -c 10000 > big.bin", outputs = ["big.bin"] }
"#;

#[test]
fn show_reports_but_keeps_a_corrupt_blob() {
    let env = Env::new(GRAPH);
    env.run_ok();
    let hex = env.explain("big")["outputs"][0]["digest"]
        .as_str()
        .unwrap()
        .to_string();
    let blob = env.store.join("blobs").join(&hex[..2]).join(&hex[2..]);
    flip_blob_byte(&blob, 5000);
    let out = env.dag(&["show", "big"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("corrupt"),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(blob.exists(), "a reader must not delete store files");
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(!blob.exists(), "verify (the writer) drops the corrupt blob");
    assert_eq!(env.run_ok(), set(&["big"]));
    assert!(blob.exists());
}
