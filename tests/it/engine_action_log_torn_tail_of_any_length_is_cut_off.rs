//! A write that stopped part-way leaves a torn last frame of any length: a few bytes of its
//! header, its body without the checksum, all but one checksum byte. Loading indexes every
//! frame before it; a reader leaves the file alone and a writer cuts it back to the last
//! whole frame, so the next append lands where the index says.
use dag::engine::digest::Digest;
use dag::engine::store::actions::ActionLog;

#[test]
fn action_log_torn_tail_of_any_length_is_cut_off() {
    let dir = tempfile::tempdir().unwrap();
    let log_path = dir.path().join("actions.log");
    let key = |i: u8| Digest::of(&[i]);
    let mut log = ActionLog::open(dir.path(), true).unwrap();
    log.alias("first", &key(1)).unwrap();
    log.alias("second", &key(2)).unwrap();
    let good = log.bytes() as u64;
    log.alias("third", &key(3)).unwrap();
    let whole = log.bytes() as u64;
    drop(log);
    let bytes = std::fs::read(&log_path).unwrap();
    for cut in good + 1..whole {
        std::fs::write(&log_path, &bytes[..cut as usize]).unwrap();
        let reader = ActionLog::open(dir.path(), false).unwrap();
        assert_eq!(reader.bytes() as u64, good, "cut at {cut}");
        assert_eq!(reader.key_for_path("second"), Some(key(2)), "cut at {cut}");
        assert_eq!(reader.key_for_path("third"), None, "cut at {cut}");
        assert_eq!(reader.corrupt_frames, 0, "cut at {cut}");
        assert!(
            reader.load_warnings.is_empty(),
            "cut at {cut}: {:?}",
            reader.load_warnings
        );
        assert_eq!(std::fs::metadata(&log_path).unwrap().len(), cut);
        let mut writer = ActionLog::open(dir.path(), true).unwrap();
        assert_eq!(writer.corrupt_frames, 0, "cut at {cut}");
        assert_eq!(writer.load_warnings.len(), 1, "cut at {cut}");
        assert!(
            writer.load_warnings[0].contains(&format!(
                "torn tail of {} bytes truncated (at byte {good}",
                cut - good
            )),
            "cut at {cut}: {:?}",
            writer.load_warnings
        );
        assert_eq!(std::fs::metadata(&log_path).unwrap().len(), good);
        writer.alias("fourth", &key(4)).unwrap();
        drop(writer);
        let again = ActionLog::open(dir.path(), false).unwrap();
        assert!(
            again.load_warnings.is_empty(),
            "cut at {cut}: {:?}",
            again.load_warnings
        );
        assert_eq!(again.key_for_path("first"), Some(key(1)));
        assert_eq!(again.key_for_path("fourth"), Some(key(4)), "cut at {cut}");
    }
}
