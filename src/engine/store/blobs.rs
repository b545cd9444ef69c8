//! Content-addressed blob files, sharded `blobs/ab/cdef…` by payload digest, in the envelope
//! of [`crate::engine::codec`]. Every read verifies; a corrupt blob is reported, and removed
//! when the reader holds the store lock. Writing a blob that already exists verifies the
//! existing file and atomically replaces it when it is corrupt (or something else, such as
//! a directory, stands in its place), so a recomputed result always repairs its blob.
use super::atomic::write_atomic;
use crate::engine::codec::{envelope, open_envelope};
use crate::engine::digest::Digest;
use std::io;
use std::path::{Path, PathBuf};

/// Why a blob could not be read.
#[derive(Debug, thiserror::Error)]
pub enum BlobError {
    #[error("blob {digest} is missing")]
    Missing { digest: String },
    #[error(
        "blob {digest} is corrupt ({detail}); `dag cache verify`, or the next run that reads it, drops it and recomputes its producer"
    )]
    Corrupt { digest: String, detail: String },
    #[error("blob {digest}: {source}")]
    Io { digest: String, source: io::Error },
}

/// The blob directory of a store (cheap to clone: paths and flags).
#[derive(Debug, Clone)]
pub struct Blobs {
    dir: PathBuf,
    tmp: PathBuf,
    durable: bool,
    /// Only the lock holder removes a corrupt blob; readers (`show`, `export`) just report it.
    writer: bool,
}

impl Blobs {
    /// The blobs of a store opened by its writer (corrupt blobs are removed when read).
    pub fn new(root: &Path, durable: bool) -> Blobs {
        Blobs {
            dir: root.join("blobs"),
            tmp: root.join("tmp"),
            durable,
            writer: true,
        }
    }

    /// The blobs of a store opened without the lock: reads verify but never delete.
    pub fn read_only(root: &Path) -> Blobs {
        Blobs {
            writer: false,
            ..Blobs::new(root, false)
        }
    }

    /// Whether blob writes are fsynced.
    pub fn durable(&self) -> bool {
        self.durable
    }

    /// Path of the blob holding `d`.
    pub fn path(&self, d: &Digest) -> PathBuf {
        let h = d.hex();
        self.dir.join(&h[..2]).join(&h[2..])
    }

    /// Stores a payload. Nothing is written when an intact blob with this digest exists; a
    /// corrupt one is replaced atomically, a directory or other non-file in its place removed.
    pub fn put(&self, payload: &[u8], d: &Digest) -> io::Result<()> {
        let path = self.path(d);
        match std::fs::symlink_metadata(&path) {
            Ok(m) if m.is_file() => {
                if std::fs::read(&path).is_ok_and(|b| open_envelope(&b, d).is_ok()) {
                    return Ok(());
                }
                // Corrupt: the rename below replaces it in one step.
            }
            Ok(m) if m.is_dir() => std::fs::remove_dir_all(&path)?,
            Ok(_) => std::fs::remove_file(&path)?,
            Err(e) if e.kind() == io::ErrorKind::NotFound => {}
            Err(e) => return Err(e),
        }
        write_atomic(&self.tmp, &path, &envelope(payload, d), self.durable)
    }

    /// Reads and verifies a payload; removes the file when it is corrupt.
    pub fn get(&self, d: &Digest) -> Result<Vec<u8>, BlobError> {
        let path = self.path(d);
        let bytes = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) if e.kind() == io::ErrorKind::NotFound => {
                return Err(BlobError::Missing { digest: d.hex() });
            }
            Err(_) if path.is_dir() => {
                return Err(BlobError::Corrupt {
                    digest: d.hex(),
                    detail: "a directory stands where its file should be".into(),
                });
            }
            Err(e) => {
                return Err(BlobError::Io {
                    digest: d.hex(),
                    source: e,
                });
            }
        };
        open_envelope(&bytes, d).map_err(|detail| {
            if self.writer {
                let _ = std::fs::remove_file(&path);
            }
            BlobError::Corrupt {
                digest: d.hex(),
                detail,
            }
        })
    }

    /// Every blob digest on disk (for `cache verify`, `gc`, `stats`), with sizes.
    pub fn list(&self) -> Vec<(Digest, u64)> {
        let mut out = Vec::new();
        let Ok(shards) = std::fs::read_dir(&self.dir) else {
            return out;
        };
        for shard in shards.flatten() {
            let prefix = shard.file_name().to_string_lossy().to_string();
            let Ok(files) = std::fs::read_dir(shard.path()) else {
                continue;
            };
            for f in files.flatten() {
                let name = format!("{prefix}{}", f.file_name().to_string_lossy());
                if let Some(d) = Digest::parse_hex(&name) {
                    out.push((d, f.metadata().map(|m| m.len()).unwrap_or(0)));
                }
            }
        }
        out.sort();
        out
    }

    /// Deletes a blob file.
    pub fn remove(&self, d: &Digest) -> io::Result<()> {
        std::fs::remove_file(self.path(d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn store() -> (tempfile::TempDir, Blobs) {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
        let b = Blobs::new(dir.path(), false);
        (dir, b)
    }

    #[test]
    fn get_of_an_absent_blob_is_missing_and_of_a_present_one_is_its_payload() {
        let (_dir, b) = store();
        let d = Digest::of(b"payload");
        assert!(matches!(b.get(&d), Err(BlobError::Missing { digest }) if digest == d.hex()));
        b.put(b"payload", &d).unwrap();
        assert_eq!(b.get(&d).unwrap(), b"payload");
        b.remove(&d).unwrap();
        assert!(matches!(b.get(&d), Err(BlobError::Missing { .. })));
    }

    #[test]
    fn put_replaces_a_corrupt_blob_and_a_directory_in_its_place() {
        let (_dir, b) = store();
        let d = Digest::of(b"payload");
        b.put(b"payload", &d).unwrap();
        let mut bytes = std::fs::read(b.path(&d)).unwrap();
        let last = bytes.len() - 1;
        bytes[last] ^= 1;
        std::fs::write(b.path(&d), &bytes).unwrap();
        assert!(matches!(b.get(&d), Err(BlobError::Corrupt { .. })));
        // The writer removed it on read; corrupt it again and put over it.
        std::fs::write(b.path(&d), &bytes).unwrap();
        b.put(b"payload", &d).unwrap();
        assert_eq!(b.get(&d).unwrap(), b"payload");
        std::fs::remove_file(b.path(&d)).unwrap();
        std::fs::create_dir_all(b.path(&d).join("x")).unwrap();
        assert!(matches!(b.get(&d), Err(BlobError::Corrupt { .. })));
        b.put(b"payload", &d).unwrap();
        assert_eq!(b.get(&d).unwrap(), b"payload");
        // An intact blob is left alone (same inode).
        let before = std::fs::metadata(b.path(&d)).unwrap();
        b.put(b"payload", &d).unwrap();
        let after = std::fs::metadata(b.path(&d)).unwrap();
        use std::os::unix::fs::MetadataExt;
        assert_eq!(before.ino(), after.ino());
    }

    #[test]
    fn a_reader_reports_a_corrupt_blob_without_removing_it() {
        let (dir, b) = store();
        let d = Digest::of(b"payload");
        b.put(b"payload", &d).unwrap();
        std::fs::write(b.path(&d), b"junk").unwrap();
        let r = Blobs::read_only(dir.path());
        assert!(matches!(r.get(&d), Err(BlobError::Corrupt { .. })));
        assert!(b.path(&d).exists());
        assert_eq!(b.list().len(), 1);
    }
}
