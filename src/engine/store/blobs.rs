//! Content-addressed blob files, sharded by payload digest, in the envelope of
//! [`crate::engine::codec`] (plain or zstd, self-describing).
//!
//! | on disk | what |
//! |---|---|
//! | `blobs/ab/cdef…` | one blob: the envelope of the payload whose BLAKE3 digest is `abcdef…` (hex) |
//! | … format 1 (plain) | `DAGB` · 1 · digest · payload: payloads under 4 KiB ([`COMPRESS_MIN`]; none reach a blob file, smaller ones are inline in the log), or when zstd saves under 10 % |
//! | … format 2 (zstd) | `DAGB` · 2 · digest · payload length · zstd frame (level 3): payloads of 4 KiB or more that zstd shrinks by 10 % or more (header included) |
//! | `tmp/…` | a blob being written (renamed into place; swept when a writer opens the store) |
//!
//! The digest is that of the uncompressed payload in both formats, so compression changes no
//! key, record or pack; every read verifies it after decompressing. A corrupt blob is
//! reported, and removed when the reader holds the store lock. Writing a blob that already
//! exists verifies the existing file and atomically replaces it when it is corrupt (or
//! something else, such as a directory, stands in its place), so a recomputed result always
//! repairs its blob.
//!
//! **Durability** ([`Durability`]): a record in the action log must never name a blob that is
//! not on stable storage. A writer's store is [`Durability::Batched`]: blobs are written
//! without fsync (by pool threads or `dag worker` processes on this host) and the scheduler,
//! before it appends the records of a group of finished nodes, makes the group's blobs
//! durable with one [`Blobs::sync_batch`] (Linux: one `syncfs(2)` of the store's file system,
//! which also makes the log frames appended before it durable). [`Durability::PerBlob`]
//! (fsync of file and directory per blob) is for a writer that cannot count on that sync, such
//! as a worker on another host; `--no-fsync` is [`Durability::Off`].
use super::atomic::write_atomic;
#[cfg(doc)]
use crate::engine::codec::COMPRESS_MIN;
use crate::engine::codec::{blob_envelope, open_envelope};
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

/// When blob writes reach stable storage (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Durability {
    /// Each put fsyncs its file and its directory before it returns.
    PerBlob,
    /// Puts do not fsync; [`Blobs::sync_batch`] makes a group of blobs durable at once.
    Batched,
    /// Nothing is fsynced (`--no-fsync`).
    Off,
}

/// The blob directory of a store (cheap to clone: paths and flags).
#[derive(Debug, Clone)]
pub struct Blobs {
    dir: PathBuf,
    tmp: PathBuf,
    durability: Durability,
    /// Only the lock holder removes a corrupt blob; readers (`show`, `export`) just report it.
    writer: bool,
}

/// Environment variable (testkit builds only): a file to which the store appends one line
/// per durability event, `synced <digest>…` for a [`Blobs::sync_batch`] and `record <key>
/// <output and log digests>…` for an appended action (see `ActionLog::put`), so a test can
/// check the order.
#[cfg(any(test, feature = "testkit"))]
pub const TRACE_ENV: &str = "DAG_TRACE_DURABILITY";

/// Appends `line` to the [`TRACE_ENV`] file, if one is set (testkit builds only).
#[cfg(any(test, feature = "testkit"))]
pub(crate) fn trace(line: impl FnOnce() -> String) {
    if let Some(path) = std::env::var_os(TRACE_ENV) {
        use std::io::Write;
        if let Ok(mut f) = std::fs::OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
        {
            let _ = writeln!(f, "{}", line());
        }
    }
}

impl Blobs {
    /// The blobs of a store opened by its writer (corrupt blobs are removed when read);
    /// `durable` fsyncs every put ([`Durability::PerBlob`]), as a worker that cannot count
    /// on the scheduler's batch sync needs.
    pub fn new(root: &Path, durable: bool) -> Blobs {
        let durability = if durable {
            Durability::PerBlob
        } else {
            Durability::Off
        };
        Blobs::with_durability(root, durability)
    }

    /// The blobs of a store opened by its writer, with the given durability.
    pub fn with_durability(root: &Path, durability: Durability) -> Blobs {
        Blobs {
            dir: root.join("blobs"),
            tmp: root.join("tmp"),
            durability,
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

    /// Whether each put fsyncs its blob ([`Durability::PerBlob`]): what a worker writing
    /// into this store must do itself. False for a [`Durability::Batched`] store, whose
    /// scheduler syncs the blobs of its workers on this host with [`Blobs::sync_batch`].
    pub fn durable(&self) -> bool {
        self.durability == Durability::PerBlob
    }

    /// The durability of this store's blob writes.
    pub fn durability(&self) -> Durability {
        self.durability
    }

    /// Makes the blobs `digests` durable before records naming them are appended: nothing
    /// for [`Durability::PerBlob`] (each put did) and [`Durability::Off`]; for
    /// [`Durability::Batched`] one `syncfs(2)` of the store's file system on Linux, an
    /// fsync of each blob file and each of their directories elsewhere. A blob that is
    /// missing is skipped (the record's verification reports it).
    pub fn sync_batch(&self, digests: &[Digest]) -> io::Result<()> {
        if self.durability != Durability::Batched || digests.is_empty() {
            return Ok(());
        }
        #[cfg(any(test, feature = "testkit"))]
        trace(|| {
            let mut line = "synced".to_string();
            for d in digests {
                line.push(' ');
                line.push_str(&d.hex());
            }
            line
        });
        #[cfg(target_os = "linux")]
        {
            syncfs(&self.dir)
        }
        #[cfg(not(target_os = "linux"))]
        {
            self.sync_files(digests)
        }
    }

    /// fsync of each blob file of `digests` and of each of their shard directories once.
    #[cfg_attr(target_os = "linux", allow(dead_code))]
    fn sync_files(&self, digests: &[Digest]) -> io::Result<()> {
        let mut dirs = std::collections::BTreeSet::new();
        for d in digests {
            let path = self.path(d);
            match std::fs::File::open(&path) {
                Ok(f) => f.sync_all()?,
                Err(e) if e.kind() == io::ErrorKind::NotFound => continue,
                Err(e) => return Err(e),
            }
            if let Some(parent) = path.parent() {
                dirs.insert(parent.to_path_buf());
            }
        }
        for dir in dirs {
            std::fs::File::open(dir)?.sync_all()?;
        }
        Ok(())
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
        let bytes = blob_envelope(payload, d);
        write_atomic(
            &self.tmp,
            &path,
            &bytes,
            self.durability == Durability::PerBlob,
        )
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

/// `syncfs(2)` of the file system holding `dir`: every dirty file and directory on it,
/// the blob files, their renames and the log frames written so far, in one call.
#[cfg(target_os = "linux")]
fn syncfs(dir: &Path) -> io::Result<()> {
    use std::os::fd::AsRawFd;
    let d = std::fs::File::open(dir)?;
    // SAFETY: `d` is an open descriptor for the duration of the call.
    if unsafe { libc::syncfs(d.as_raw_fd()) } == 0 {
        Ok(())
    } else {
        Err(io::Error::last_os_error())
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

    /// The batch sync of each mode: a no-op for per-blob and off; for batched the portable
    /// path (fsync of each file and directory) skips a missing blob, and the syncfs path
    /// fails on a store whose directory is gone.
    #[test]
    fn sync_batch_syncs_only_a_batched_store() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
        let d = Digest::of(b"payload");
        let gone = Digest::of(b"never written");
        for mode in [Durability::PerBlob, Durability::Batched, Durability::Off] {
            let b = Blobs::with_durability(dir.path(), mode);
            b.put(b"payload", &d).unwrap();
            b.sync_batch(&[d, gone]).unwrap();
            b.sync_files(&[d, gone]).unwrap();
            assert_eq!(b.durable(), mode == Durability::PerBlob);
        }
        let elsewhere = tempfile::tempdir().unwrap();
        let moved = Blobs::with_durability(&elsewhere.path().join("no-store"), Durability::Batched);
        #[cfg(target_os = "linux")]
        assert!(moved.sync_batch(&[d]).is_err(), "syncfs of a missing store");
        assert!(
            moved.sync_batch(&[]).is_ok(),
            "an empty batch syncs nothing"
        );
    }

    /// A blob of 4 KiB or more that compresses is stored as zstd and reads back; the file
    /// is smaller than the payload.
    #[test]
    fn a_large_compressible_blob_is_stored_compressed() {
        let (_dir, b) = store();
        let payload: Vec<u8> = (0..100_000u32)
            .flat_map(|i| (i / 10).to_le_bytes())
            .collect();
        let d = Digest::of(&payload);
        b.put(&payload, &d).unwrap();
        let on_disk = std::fs::metadata(b.path(&d)).unwrap().len() as usize;
        assert!(on_disk < payload.len() / 2, "{on_disk} bytes on disk");
        assert_eq!(b.get(&d).unwrap(), payload);
        assert_eq!(b.list(), vec![(d, on_disk as u64)]);
    }
}
