//! A log opened read-only (a reader of an existing `actions.log`) refuses every kind of
//! append with `ReadOnly`, naming the file, before touching it: not a failed write that
//! poisons the log. The file stays byte for byte as it was and still loads whole.
use dag::engine::digest::Digest;
use dag::engine::store::actions::{ActionLog, LogError};

#[test]
fn action_log_opened_read_only_refuses_appends_and_is_left_untouched() {
    let dir = tempfile::tempdir().unwrap();
    let log_path = dir.path().join("actions.log");
    let key = |i: u8| Digest::of(&[i]);
    let mut writer = ActionLog::open(dir.path(), true).unwrap();
    writer.alias("a", &key(1)).unwrap();
    drop(writer);
    let before = std::fs::read(&log_path).unwrap();
    let mut reader = ActionLog::open(dir.path(), false).unwrap();
    for _ in 0..2 {
        let err = reader.alias("b", &key(2)).unwrap_err();
        assert!(matches!(err, LogError::ReadOnly { .. }), "{err}");
        assert!(err.to_string().contains("actions.log"), "{err}");
        let err = reader.tombstone(&key(1)).unwrap_err();
        assert!(matches!(err, LogError::ReadOnly { .. }), "{err}");
    }
    assert_eq!(reader.key_for_path("a"), Some(key(1)));
    assert_eq!(reader.key_for_path("b"), None);
    drop(reader);
    assert_eq!(std::fs::read(&log_path).unwrap(), before);
    let again = ActionLog::open(dir.path(), false).unwrap();
    assert!(again.load_warnings.is_empty(), "{:?}", again.load_warnings);
    assert_eq!(again.key_for_path("a"), Some(key(1)));
}
