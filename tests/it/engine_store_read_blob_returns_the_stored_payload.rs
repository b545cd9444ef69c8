//! `Store::read_blob` (blobs that are not outputs, such as logs) returns the payload stored
//! under a digest, byte for byte, and a digest with no blob is missing, not an empty payload.
use dag::engine::digest::Digest;
use dag::engine::store::Store;
use dag::engine::store::blobs::BlobError;

#[test]
fn store_read_blob_returns_the_stored_payload() {
    let dir = tempfile::tempdir().unwrap();
    let store = Store::open_writer(dir.path(), true, false).unwrap();
    let log = b"line 1\nline 2\n".repeat(500);
    let d = Digest::of(&log);
    store.blobs.put(&log, &d).unwrap();
    assert_eq!(store.read_blob(&d).unwrap(), log);
    let absent = Digest::of(b"never stored");
    assert!(matches!(
        store.read_blob(&absent),
        Err(BlobError::Missing { .. })
    ));
}
