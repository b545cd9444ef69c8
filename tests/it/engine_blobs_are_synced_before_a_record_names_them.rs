//! Batched durability: workers write blobs without fsync and the scheduler syncs the blobs of
//! a group of finished nodes once, before it appends their records, so a record in the
//! action log never names a blob that a power cut could lose. The store traces both events
//! (testkit builds, `DAG_TRACE_DURABILITY`); every blob a record names must have been
//! synced before that record, under both executors and for a cache-pack import.
use crate::common::Env;
use dag::engine::store::blobs::TRACE_ENV;
use std::collections::HashSet;
use std::path::Path;

/// Twelve nodes whose outputs are blobs (over the 4,096-byte inline limit), distinct.
fn graph() -> String {
    let large = "0123456789abcdef".repeat(400);
    format!(
        r#"
[[node]]
path = "t{{i:02}}"
stage = "text"
for = {{ i = {{ range = [0, 12] }} }}
params = {{ text = "{large}{{i}}" }}
"#
    )
}

/// Checks the trace: every `record` line's blobs appear in an earlier `synced` line.
/// Returns (records naming blobs, sync calls).
fn check_order(trace: &Path) -> (usize, usize) {
    let text = std::fs::read_to_string(trace).unwrap();
    let mut synced: HashSet<&str> = HashSet::new();
    let (mut records, mut syncs) = (0, 0);
    for line in text.lines() {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("synced") => {
                syncs += 1;
                synced.extend(words);
            }
            Some("record") => {
                let key = words.next().expect("a key");
                let blobs: Vec<&str> = words.collect();
                for b in &blobs {
                    assert!(
                        synced.contains(b),
                        "record {key} names blob {b} before it was synced:\n{text}"
                    );
                }
                records += usize::from(!blobs.is_empty());
            }
            other => panic!("unexpected trace line {other:?}"),
        }
    }
    (records, syncs)
}

#[test]
fn every_blob_is_synced_before_the_record_that_names_it() {
    for executor in ["local", "process"] {
        let env = Env::new(&graph());
        let trace = env.dir.path().join("trace.txt");
        let g = env.graph.to_str().unwrap().to_string();
        env.dag(&["run", &g, "-q", "-j", "2", "--executor", executor])
            .env(TRACE_ENV, &trace)
            .assert()
            .success();
        let (records, syncs) = check_order(&trace);
        assert_eq!(
            records, 12,
            "{executor}: every node's record names its blob"
        );
        assert!(
            (1..=12).contains(&syncs),
            "{executor}: {syncs} syncs for 12 records"
        );
        // A no-op rerun records nothing new and syncs nothing.
        std::fs::remove_file(&trace).unwrap();
        env.dag(&["run", &g, "-q"])
            .env(TRACE_ENV, &trace)
            .assert()
            .success();
        assert!(!trace.exists() || check_order(&trace) == (0, 0));
    }
}

#[test]
fn a_pack_import_syncs_its_blobs_before_its_records() {
    let env = Env::new(&graph());
    env.run_ok();
    let pack = env.dir.path().join("t.pack");
    assert!(env.export_pack("t*", &pack).status.success());
    let other = Env::new(&graph());
    let trace = other.dir.path().join("trace.txt");
    other
        .dag(&["cache", "import", pack.to_str().unwrap()])
        .env(TRACE_ENV, &trace)
        .assert()
        .success();
    assert_eq!(check_order(&trace), (12, 1), "one sync for the whole pack");
}

#[test]
fn no_fsync_syncs_nothing() {
    let env = Env::new(&graph());
    let trace = env.dir.path().join("trace.txt");
    let g = env.graph.to_str().unwrap().to_string();
    env.dag(&["run", &g, "-q", "--no-fsync"])
        .env(TRACE_ENV, &trace)
        .assert()
        .success();
    let text = std::fs::read_to_string(&trace).unwrap();
    assert!(!text.contains("synced"), "{text}");
    assert_eq!(text.lines().filter(|l| l.starts_with("record")).count(), 12);
}
