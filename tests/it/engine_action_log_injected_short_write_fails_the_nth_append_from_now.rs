//! The fault injection the short-write tests rely on counts from when it is asked for:
//! `inject_short_write(n)` on a log that has already appended makes exactly the `n`th append
//! from then on fail (cut back to the last good frame), and the appends before and after it
//! succeed.
use dag::engine::digest::Digest;
use dag::engine::store::actions::{ActionLog, LogError};

#[test]
fn injected_short_write_fails_the_nth_append_from_now() {
    let dir = tempfile::tempdir().unwrap();
    let key = |i: u8| Digest::of(&[i]);
    let mut log = ActionLog::open(dir.path(), true).unwrap();
    for (i, p) in ["a", "b", "c"].iter().enumerate() {
        log.alias(p, &key(i as u8)).unwrap();
    }
    log.inject_short_write(2);
    log.alias("d", &key(3)).unwrap();
    let good = log.bytes() as u64;
    let err = log.alias("e", &key(4)).unwrap_err();
    assert!(
        matches!(err, LogError::WriteFailed { at, .. } if at == good),
        "{err}"
    );
    for (i, p) in ["f", "g", "h", "i"].iter().enumerate() {
        log.alias(p, &key(5 + i as u8)).unwrap();
    }
    drop(log);
    let log = ActionLog::open(dir.path(), false).unwrap();
    assert!(log.load_warnings.is_empty(), "{:?}", log.load_warnings);
    assert_eq!(log.key_for_path("d"), Some(key(3)));
    assert_eq!(log.key_for_path("e"), None);
    assert_eq!(log.key_for_path("i"), Some(key(8)));
}
