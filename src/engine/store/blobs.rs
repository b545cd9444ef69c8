//! Content-addressed blob files, sharded `blobs/ab/cdef…` by payload digest, in the envelope
//! of [`crate::engine::codec`]. Every read verifies; a corrupt blob is reported, and removed
//! when the reader holds the store lock.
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

    /// Stores a payload (no-op if a blob with this digest already exists).
    pub fn put(&self, payload: &[u8], d: &Digest) -> io::Result<()> {
        let path = self.path(d);
        if path.exists() {
            return Ok(());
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
