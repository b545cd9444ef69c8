//! Dropping a key (its entry or outputs were found corrupt) writes a tombstone: the key is
//! gone at once and after the log is loaded again, while other keys stay.
use dag::engine::digest::Digest;
use dag::engine::params::Params;
use dag::engine::record::ActionRecord;
use dag::engine::record::OutputRecord;
use dag::engine::store::actions::ActionLog;

fn record(i: u8, payload: &[u8]) -> ActionRecord {
    ActionRecord {
        key: Digest::of(&[i]),
        node: format!("node-{i}"),
        stage: "text".into(),
        stage_version: 1,
        params: Params(Default::default()),
        given: Vec::new(),
        inputs: Vec::new(),
        outputs: vec![OutputRecord {
            name: "out".into(),
            ty: "text".into(),
            digest: Digest::of(payload),
            size: payload.len() as u64,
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
fn action_log_tombstoned_key_stays_dropped() {
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (record(1, b"one"), record(2, b"two"));
    let mut log = ActionLog::open(dir.path(), true).unwrap();
    assert!(log.is_empty());
    log.put(&a, &[Some(b"one")]).unwrap();
    log.put(&b, &[Some(b"two")]).unwrap();
    assert_eq!(log.len(), 2);
    assert!(!log.is_empty());
    log.tombstone(&a.key).unwrap();
    assert!(log.get(&a.key).is_none());
    assert_eq!(log.len(), 1);
    drop(log);
    for writable in [false, true] {
        let log = ActionLog::open(dir.path(), writable).unwrap();
        assert!(
            log.get(&a.key).is_none(),
            "the dropped key came back on load"
        );
        assert_eq!(log.len(), 1);
        let e = log.get(&b.key).expect("the other key stays");
        assert_eq!(log.record(e).as_ref(), Some(&b));
        assert_eq!(log.inline(&e.outputs[0]), Some(Ok(b"two".to_vec())));
    }
}
