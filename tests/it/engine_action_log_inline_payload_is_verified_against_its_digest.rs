//! Small outputs live inline in their action frame and are verified against their digest
//! when read, like blobs: bytes that do not hash to the recorded digest read as corrupt (so
//! the engine recomputes the producer) even though the frame's own checksum is intact.
use dag::engine::digest::Digest;
use dag::engine::params::Params;
use dag::engine::record::{ActionRecord, OutputRecord};
use dag::engine::store::Store;
use dag::engine::store::blobs::BlobError;

fn record(digest: Digest) -> ActionRecord {
    ActionRecord {
        key: Digest::of(b"key"),
        node: "node".into(),
        stage: "text".into(),
        stage_version: 1,
        params: Params(Default::default()),
        given: Vec::new(),
        inputs: Vec::new(),
        outputs: vec![OutputRecord {
            name: "out".into(),
            ty: "text".into(),
            digest,
            size: 5,
        }],
        started_unix_ms: 0,
        duration_ms: 0.0,
        executor: "local".into(),
        host: "h".into(),
        log: None,
        why: Vec::new(),
        run_id: "r1".into(),
        flags: Vec::new(),
    }
}

#[test]
fn action_log_inline_payload_is_verified_against_its_digest() {
    let dir = tempfile::tempdir().unwrap();
    let mut store = Store::open_writer(dir.path(), true, false).unwrap();
    // Recorded as the digest of "right", stored inline as "wrong".
    let rec = record(Digest::of(b"right"));
    store.actions.put(&rec, &[Some(b"wrong")]).unwrap();
    let out = store.actions.get(&rec.key).unwrap().outputs[0];
    assert_eq!(
        store.actions.inline(&out),
        Some(Err("inline payload does not match its digest".to_string()))
    );
    assert!(matches!(
        store.read_output(&out),
        Err(BlobError::Corrupt { .. })
    ));
    assert!(store.verify_outputs(&[out]).is_err());
    drop(store);
    let store = Store::open_reader(dir.path()).unwrap();
    let out = store.actions.get(&rec.key).unwrap().outputs[0];
    assert!(matches!(
        store.read_output(&out),
        Err(BlobError::Corrupt { .. })
    ));
}
