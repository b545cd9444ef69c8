//! A damaged frame whose bytes contain the frame magic `DAGA` (a node path, or an inline
//! payload, may hold any bytes) is one corrupt frame: loading resynchronises on the next
//! frame that verifies, not on the first magic, so it reports one frame, named, and keeps
//! every frame after it.
use dag::engine::digest::Digest;
use dag::engine::store::actions::ActionLog;

#[test]
fn action_log_damaged_frame_holding_the_magic_is_one_corrupt_frame() {
    let dir = tempfile::tempdir().unwrap();
    let key = |i: u8| Digest::of(&[i]);
    let mut log = ActionLog::open(dir.path(), true).unwrap();
    log.alias("before", &key(1)).unwrap();
    let start = log.bytes();
    log.alias("a/DAGA/DAGA-node", &key(2)).unwrap();
    let end = log.bytes();
    log.alias("after", &key(3)).unwrap();
    drop(log);
    // Flip the last checksum byte of the middle frame: its body still decodes.
    let log_path = dir.path().join("actions.log");
    let mut bytes = std::fs::read(&log_path).unwrap();
    bytes[end - 1] ^= 1;
    std::fs::write(&log_path, &bytes).unwrap();
    let log = ActionLog::open(dir.path(), false).unwrap();
    assert_eq!(log.corrupt_frames, 1, "{:?}", log.load_warnings);
    assert_eq!(
        log.load_warnings,
        [format!(
            "actions.log: corrupt frame of node `a/DAGA/DAGA-node` at byte {start} ({} bytes) skipped; its node will be recomputed",
            end - start
        )]
    );
    assert_eq!(log.key_for_path("before"), Some(key(1)));
    assert_eq!(log.key_for_path("a/DAGA/DAGA-node"), None);
    assert_eq!(log.key_for_path("after"), Some(key(3)));
}
