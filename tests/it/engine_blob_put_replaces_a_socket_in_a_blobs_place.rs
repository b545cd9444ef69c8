//! Writing a blob whose path holds something that is neither a file nor a directory (a
//! socket, a symlink) removes it and writes the blob: the result is readable afterwards.
use dag::engine::digest::Digest;
use dag::engine::store::blobs::Blobs;

fn blobs() -> (tempfile::TempDir, Blobs) {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
    let blobs = Blobs::new(dir.path(), false);
    (dir, blobs)
}

#[test]
fn blob_put_replaces_a_socket_in_a_blobs_place() {
    let (_dir, blobs) = blobs();
    let d = Digest::of(b"payload");
    let path = blobs.path(&d);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let _socket = std::os::unix::net::UnixListener::bind(&path).unwrap();
    assert!(blobs.get(&d).is_err());
    blobs.put(b"payload", &d).unwrap();
    assert!(std::fs::symlink_metadata(&path).unwrap().is_file());
    assert_eq!(blobs.get(&d).unwrap(), b"payload");
}

#[test]
fn blob_put_replaces_a_symlink_in_a_blobs_place() {
    let (dir, blobs) = blobs();
    let d = Digest::of(b"payload");
    let path = blobs.path(&d);
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let elsewhere = dir.path().join("elsewhere");
    std::fs::write(&elsewhere, b"not a blob").unwrap();
    std::os::unix::fs::symlink(&elsewhere, &path).unwrap();
    blobs.put(b"payload", &d).unwrap();
    assert!(std::fs::symlink_metadata(&path).unwrap().is_file());
    assert_eq!(blobs.get(&d).unwrap(), b"payload");
    assert_eq!(std::fs::read(&elsewhere).unwrap(), b"not a blob");
}
