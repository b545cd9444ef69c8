//! Writing a blob that already exists intact writes nothing: the file stays the same file
//! (a hard link made to it before still names it), so a cache hit never rewrites a result
//! another process may be reading.
use dag::engine::digest::Digest;
use dag::engine::store::blobs::Blobs;
use std::os::unix::fs::MetadataExt;

#[test]
fn blob_put_leaves_an_intact_blob_in_place() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
    let blobs = Blobs::new(dir.path(), false);
    let d = Digest::of(b"payload");
    blobs.put(b"payload", &d).unwrap();
    // The link keeps the original inode allocated, so a rewrite cannot reuse its number.
    let link = dir.path().join("link");
    std::fs::hard_link(blobs.path(&d), &link).unwrap();
    blobs.put(b"payload", &d).unwrap();
    let blob = std::fs::metadata(blobs.path(&d)).unwrap();
    let linked = std::fs::metadata(&link).unwrap();
    assert_eq!(blob.ino(), linked.ino(), "put replaced an intact blob");
    assert_eq!(blob.nlink(), 2);
    assert_eq!(blobs.get(&d).unwrap(), b"payload");
}
