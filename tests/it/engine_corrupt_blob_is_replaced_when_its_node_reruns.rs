//! A corrupt blob is repaired when its node reruns: `--force` rewrites it (a put of an
//! existing name verifies it and replaces it atomically when bad), a directory standing in
//! a blob's place is replaced once instead of making the node execute on every run, and
//! `run` and `status` notice a corrupt result that nothing downstream reads.
use crate::common;
use common::{Env, flip_blob_byte, set};
use std::path::PathBuf;

const GRAPH: &str = r#"
[[node]]
path = "big"
stage = "command"
params = { run = "yes 0123456789abcdef | head -c 10000 > big.bin", outputs = ["big.bin"] }
"#;

fn blob_of(env: &Env) -> PathBuf {
    let x = env.explain("big");
    let hex = x["outputs"][0]["digest"].as_str().unwrap().to_string();
    env.store.join("blobs").join(&hex[..2]).join(&hex[2..])
}

fn verify_code(env: &Env) -> (i32, String) {
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8_lossy(&out.stdout).to_string(),
    )
}

#[test]
fn forced_rerun_replaces_a_corrupt_blob() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["big"]));
    let blob = blob_of(&env);
    flip_blob_byte(&blob, 5000);
    let (code, v) = env.run_json(&["--force", "big"]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), set(&["big"]));
    let (code, text) = verify_code(&env);
    assert_eq!(code, 0, "the forced rerun left the corrupt blob: {text}");
    assert!(text.contains("all intact"), "{text}");
}

#[test]
fn run_and_status_notice_a_corrupt_requested_result() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["big"]));
    let blob = blob_of(&env);
    flip_blob_byte(&blob, 100);
    let st = env.status();
    let dirty = st["dirty"].to_string();
    assert!(
        dirty.contains("\"big\"") && dirty.contains("cache entry corrupt"),
        "{st:#}"
    );
    // status only reads: the corrupt blob is still there.
    assert!(blob.exists());
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), set(&["big"]));
    assert!(
        v["executed_detail"][0]["why"][0]
            .as_str()
            .unwrap()
            .starts_with("cache entry corrupt"),
        "{v:#}"
    );
    assert_eq!(verify_code(&env).0, 0);
    assert!(env.run_ok().is_empty());
}

#[test]
fn a_directory_in_a_blobs_place_is_replaced_once() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["big"]));
    let blob = blob_of(&env);
    std::fs::remove_file(&blob).unwrap();
    std::fs::create_dir_all(blob.join("junk")).unwrap();
    assert_eq!(env.run_ok(), set(&["big"]));
    assert!(blob.is_file(), "the directory is still in the blob's place");
    assert!(env.run_ok().is_empty(), "the node executes on every run");
    assert_eq!(verify_code(&env).0, 0);
}
