//! A blob that cannot be read for a reason other than its absence or a directory in its
//! place (here a symlink loop) is an I/O error, not corruption: only corruption tells the
//! engine to drop the blob and recompute its producer.
use dag::engine::digest::Digest;
use dag::engine::store::blobs::{BlobError, Blobs};

#[test]
fn blob_read_error_is_an_io_error_not_corruption() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
    let blobs = Blobs::new(dir.path(), false);
    let d = Digest::of(b"payload");
    let path = blobs.path(&d);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::os::unix::fs::symlink(&path, &path).unwrap();
    let err = blobs.get(&d).unwrap_err();
    assert!(matches!(err, BlobError::Io { .. }), "{err}");
    assert!(err.to_string().contains(&d.hex()), "{err}");
}
