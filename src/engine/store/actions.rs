//! The action cache: an append-only log `actions.log` of checksummed frames, key -> record.
//!
//! Why a log and not one file per key: a no-op rerun of a 7,000-node study must cost tens of
//! milliseconds, and opening 7,000 small files costs more than that; one sequential read of
//! the log (streamed in chunks, never held whole) building an in-memory index does not.
//! Records and inline payloads stay in the file and are read with positioned reads. Atomicity is per frame instead of per file:
//!
//! `b"DAGA"` · kind u8 · body length u32 LE · body · first 16 bytes of BLAKE3(kind ‖ body)
//!
//! A frame is written with one `write` call, so a SIGKILL loses nothing that was reported
//! complete; a torn or corrupt frame fails its checksum, is reported and skipped (the scan
//! resynchronises on the next valid frame) and a torn tail is truncated by the next writer.
//! Kinds: 1 = action (key, node path, outputs with small payloads inline, postcard
//! [`ActionRecord`]), 2 = tombstone (key dropped), 3 = alias (a node path resolved to an
//! existing key). Outputs of at most [`INLINE_MAX`] bytes live inline in the frame and are
//! verified against their digest when read, like blobs.
//!
//! A failed append (a short write on a full disk, an I/O error) truncates the file back to the
//! end of the last good frame, so the index's offsets always match the file; if even that
//! fails the log refuses every later write of this process ([`LogError::Poisoned`]). A
//! corrupt frame in the middle of the log is named (the node, if its path still decodes, and
//! the byte offset) and counted in [`ActionLog::corrupt_frames`]; the next writer rewrites
//! the log without it (see [`super::Store::open_writer`]).
use crate::engine::digest::Digest;
use crate::engine::fasthash::FastMap;
use crate::engine::record::ActionRecord;
use serde::{Deserialize, Serialize};
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};

/// Why an append to the log failed.
#[derive(Debug, thiserror::Error)]
pub enum LogError {
    #[error("writing {path} at byte {at} failed ({source}); truncated back to the last good frame")]
    WriteFailed {
        path: PathBuf,
        at: u64,
        source: io::Error,
    },
    #[error(
        "writing {path} at byte {at} failed ({source}) and truncating it back failed too ({truncate}); no more writes to it in this run"
    )]
    Poisoned {
        path: PathBuf,
        at: u64,
        source: io::Error,
        truncate: io::Error,
    },
    #[error("{path} refuses writes after an earlier failed write could not be undone")]
    Unusable { path: PathBuf },
    #[error("{path} is opened read-only")]
    ReadOnly { path: PathBuf },
    #[error("encoding a frame for {path}: {detail}")]
    Encode { path: PathBuf, detail: String },
}

/// Whether `path` is empty or starts like an action log (a store from before the marker).
pub fn looks_like_log(path: &Path) -> bool {
    let Ok(f) = File::open(path) else {
        return false;
    };
    let mut head = [0u8; 4];
    match f.read_at(&mut head, 0) {
        Ok(0) => true,
        Ok(4) => head == *MAGIC,
        _ => false,
    }
}

/// Payloads up to this size are stored inline in the action frame instead of a blob file.
pub const INLINE_MAX: usize = 4096;
const MAGIC: &[u8; 4] = b"DAGA";
const HEADER: usize = 4 + 1 + 4;
const SUM: usize = 16;
const KIND_ACTION: u8 = 1;
const KIND_TOMBSTONE: u8 = 2;
const KIND_ALIAS: u8 = 3;

#[derive(Serialize, Deserialize)]
struct OutFrame<'a> {
    digest: Digest,
    #[serde(borrow)]
    inline: Option<&'a [u8]>,
}

#[derive(Serialize, Deserialize)]
struct ActionFrame<'a> {
    key: Digest,
    path: &'a str,
    #[serde(borrow)]
    outputs: Vec<OutFrame<'a>>,
    record: &'a [u8],
}

#[derive(Serialize, Deserialize)]
struct AliasFrame<'a> {
    key: Digest,
    path: &'a str,
}

/// Where one output's bytes are.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OutRef {
    pub digest: Digest,
    /// (offset, length) of the inline payload inside the log file, or `None` for a blob file.
    pub inline: Option<(usize, usize)>,
}

/// An indexed action.
#[derive(Debug, Clone)]
pub struct Entry {
    pub outputs: Box<[OutRef]>,
    /// (offset, length) of the postcard record inside the log file.
    record: (u64, u32),
}

/// The loaded log: an index over the file, which stays on disk (records and inline payloads
/// are read with positioned reads when needed; at 700k nodes the file is 263 MB).
pub struct ActionLog {
    path: PathBuf,
    /// The log file (appending when writable); `None` for a reader of a store without one.
    file: Option<File>,
    writable: bool,
    /// Length of the log: end of the last valid frame, plus appended frames.
    len: u64,
    index: FastMap<Digest, Entry>,
    by_path: FastMap<Box<str>, Digest>,
    /// Frames appended since the last [`ActionLog::sync`].
    unsynced: bool,
    /// Human-readable notes about frames skipped while loading.
    pub load_warnings: Vec<String>,
    /// Corrupt frames found (and skipped) before the end of the log while loading.
    pub corrupt_frames: usize,
    /// Set when a failed append could not be truncated back: no more writes.
    poisoned: bool,
    /// Test-only fault injection: the append with this number (1-based, counting from open)
    /// writes half its frame and fails with "no space left".
    #[cfg(any(test, feature = "testkit"))]
    short_write_at: Option<u64>,
    #[cfg(any(test, feature = "testkit"))]
    appends: u64,
}

/// Environment variable (testkit builds only) that makes the Nth append of a writer a short
/// write, as on a full disk: see [`ActionLog::inject_short_write`].
#[cfg(any(test, feature = "testkit"))]
pub const FAULT_ENV: &str = "DAG_FAULT_ACTIONS_SHORT_WRITE";

fn checksum(kind: u8, body: &[u8]) -> [u8; SUM] {
    let mut h = blake3::Hasher::new();
    h.update(&[kind]);
    h.update(body);
    let mut out = [0u8; SUM];
    out.copy_from_slice(&h.finalize().as_bytes()[..SUM]);
    out
}

fn frame(kind: u8, body: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + body.len() + SUM);
    out.extend_from_slice(MAGIC);
    out.push(kind);
    out.extend_from_slice(&(body.len() as u32).to_le_bytes());
    out.extend_from_slice(body);
    out.extend_from_slice(&checksum(kind, body));
    out
}

/// Offset of `inner` inside `outer` (both borrowed from the same buffer).
fn offset_in(outer: &[u8], inner: &[u8]) -> usize {
    inner.as_ptr() as usize - outer.as_ptr() as usize
}

/// Bytes read from the log per refill while loading.
const CHUNK: usize = 4 << 20;

/// A sliding window over the log file, so loading never holds the whole file.
struct Window<'f> {
    file: &'f File,
    file_len: u64,
    /// File offset of `buf[0]`.
    base: u64,
    buf: Vec<u8>,
}

impl Window<'_> {
    /// Makes bytes `[pos, pos + len)` available (dropping those before `pos`); `false` if
    /// they run past the end of the file.
    fn fill(&mut self, pos: u64, len: usize) -> io::Result<bool> {
        let Some(end) = pos.checked_add(len as u64).filter(|&e| e <= self.file_len) else {
            return Ok(false);
        };
        let have = self.base + self.buf.len() as u64;
        if pos >= self.base && end <= have {
            return Ok(true);
        }
        if pos < self.base {
            // Back before the window (naming a damaged frame the scan has moved past).
            self.buf.clear();
            self.base = pos;
        } else if pos > self.base {
            let drop = ((pos - self.base) as usize).min(self.buf.len());
            self.buf.drain(..drop);
            self.base += drop as u64;
        }
        let have = self.base + self.buf.len() as u64;
        let want = ((end - have) as usize)
            .max(CHUNK)
            .min((self.file_len - have) as usize);
        let old = self.buf.len();
        self.buf.resize(old + want, 0);
        self.file.read_exact_at(&mut self.buf[old..], have)?;
        Ok(true)
    }

    /// Bytes `[pos, pos + len)`, made available by [`Window::fill`].
    fn get(&self, pos: u64, len: usize) -> &[u8] {
        let s = (pos - self.base) as usize;
        &self.buf[s..s + len]
    }
}

impl ActionLog {
    /// Loads `root/actions.log`; `writable` opens it for appending and truncates a torn tail.
    pub fn open(root: &Path, writable: bool) -> io::Result<ActionLog> {
        let path = root.join("actions.log");
        let file = if writable {
            Some(
                OpenOptions::new()
                    .create(true)
                    .append(true)
                    .read(true)
                    .open(&path)?,
            )
        } else {
            match File::open(&path) {
                Ok(f) => Some(f),
                Err(e) if e.kind() == io::ErrorKind::NotFound => None,
                Err(e) => return Err(e),
            }
        };
        let file_len = match &file {
            Some(f) => f.metadata()?.len(),
            None => 0,
        };
        // Frames are a few hundred bytes: size the maps once instead of rehashing as they grow.
        let expect = (file_len / 384) as usize;
        let mut log = ActionLog {
            path,
            file: None,
            writable,
            len: 0,
            index: FastMap::with_capacity_and_hasher(expect, Default::default()),
            by_path: FastMap::with_capacity_and_hasher(expect, Default::default()),
            unsynced: false,
            load_warnings: Vec::new(),
            corrupt_frames: 0,
            poisoned: false,
            #[cfg(any(test, feature = "testkit"))]
            short_write_at: std::env::var(FAULT_ENV).ok().and_then(|v| v.parse().ok()),
            #[cfg(any(test, feature = "testkit"))]
            appends: 0,
        };
        if let Some(f) = &file {
            let (good_end, tail_node) = log.scan(f, file_len)?;
            log.len = good_end;
            if writable && good_end < file_len {
                let node = tail_node
                    .map(|p| format!(", a frame of node `{p}`"))
                    .unwrap_or_default();
                log.load_warnings.push(format!(
                    "actions.log: torn tail of {} bytes truncated (at byte {good_end}{node})",
                    file_len - good_end
                ));
                f.set_len(good_end)?;
            }
        }
        log.file = file;
        Ok(log)
    }

    /// Indexes every valid frame, streaming the file; returns the end of the last valid frame
    /// and, when a torn tail follows it, the node path that tail names (if it decodes).
    fn scan(&mut self, file: &File, file_len: u64) -> io::Result<(u64, Option<String>)> {
        let mut w = Window {
            file,
            file_len,
            base: 0,
            buf: Vec::new(),
        };
        let min = (HEADER + SUM) as u64;
        let mut pos = 0u64;
        let mut good_end = 0u64;
        while pos + min <= file_len {
            match Self::parse_frame(&mut w, pos)? {
                Some((kind, len, next)) => {
                    let body = w.get(pos + HEADER as u64, len);
                    self.apply(kind, body, pos + HEADER as u64);
                    pos = next;
                    good_end = next;
                }
                None => {
                    // Resynchronise on the next magic that starts a valid frame.
                    let start = pos;
                    pos += 1;
                    while pos + min <= file_len {
                        w.fill(pos, 4)?;
                        if w.get(pos, 4) == MAGIC && Self::parse_frame(&mut w, pos)?.is_some() {
                            break;
                        }
                        pos += 1;
                    }
                    if pos + min <= file_len {
                        self.corrupt_frames += 1;
                        let node = Self::damaged_path(&mut w, start)?
                            .map(|p| format!("of node `{p}` "))
                            .unwrap_or_default();
                        self.load_warnings.push(format!(
                            "actions.log: corrupt frame {node}at byte {start} ({} bytes) skipped; its node will be recomputed",
                            pos - start
                        ));
                    }
                }
            }
        }
        let tail_node = if good_end < file_len {
            Self::damaged_path(&mut w, good_end)?
        } else {
            None
        };
        Ok((good_end, tail_node))
    }

    /// The node path a damaged frame at `pos` names, if its header and body still decode.
    fn damaged_path(w: &mut Window<'_>, pos: u64) -> io::Result<Option<String>> {
        if !w.fill(pos, HEADER)? || w.get(pos, 4) != MAGIC {
            return Ok(None);
        }
        let head = w.get(pos, HEADER);
        let kind = head[4];
        let len = u32::from_le_bytes(head[5..9].try_into().expect("4 bytes")) as usize;
        if !w.fill(pos, HEADER + len)? {
            return Ok(None);
        }
        let body = w.get(pos + HEADER as u64, len);
        Ok(match kind {
            KIND_ACTION => postcard::from_bytes::<ActionFrame>(body)
                .ok()
                .map(|f| f.path.to_string()),
            KIND_ALIAS => postcard::from_bytes::<AliasFrame>(body)
                .ok()
                .map(|f| f.path.to_string()),
            _ => None,
        })
    }

    /// A valid frame at `pos`: (kind, body length, end offset), checksum verified.
    fn parse_frame(w: &mut Window<'_>, pos: u64) -> io::Result<Option<(u8, usize, u64)>> {
        if !w.fill(pos, HEADER)? {
            return Ok(None);
        }
        let head = w.get(pos, HEADER);
        if head[..4] != *MAGIC {
            return Ok(None);
        }
        let kind = head[4];
        let len = u32::from_le_bytes(head[5..9].try_into().expect("4 bytes")) as usize;
        if !w.fill(pos, HEADER + len + SUM)? {
            return Ok(None);
        }
        let body = w.get(pos + HEADER as u64, len);
        let sum = w.get(pos + (HEADER + len) as u64, SUM);
        if checksum(kind, body)[..] != *sum {
            return Ok(None);
        }
        Ok(Some((kind, len, pos + (HEADER + len + SUM) as u64)))
    }

    /// Indexes one frame body that starts at file offset `at`.
    fn apply(&mut self, kind: u8, body: &[u8], at: u64) {
        match kind {
            KIND_ACTION => {
                let Ok(f) = postcard::from_bytes::<ActionFrame>(body) else {
                    self.load_warnings
                        .push(format!("actions.log: undecodable action at byte {at}"));
                    return;
                };
                let off = |s: &[u8]| at as usize + offset_in(body, s);
                let outputs = f
                    .outputs
                    .iter()
                    .map(|o| OutRef {
                        digest: o.digest,
                        inline: o.inline.map(|s| (off(s), s.len())),
                    })
                    .collect();
                let record = (off(f.record) as u64, f.record.len() as u32);
                self.by_path.insert(f.path.into(), f.key);
                self.index.insert(f.key, Entry { outputs, record });
            }
            KIND_TOMBSTONE => {
                if let Ok(key) = postcard::from_bytes::<Digest>(body) {
                    self.index.remove(&key);
                }
            }
            KIND_ALIAS => {
                if let Ok(a) = postcard::from_bytes::<AliasFrame>(body) {
                    self.by_path.insert(a.path.into(), a.key);
                }
            }
            _ => self.load_warnings.push(format!(
                "actions.log: unknown frame kind {kind} at byte {at}"
            )),
        }
    }

    /// Makes the `n`th append from now (1 = the next) a short write that fails with "no
    /// space left", as on a full disk (test builds only; [`FAULT_ENV`] does the same for a
    /// `dag` process).
    #[cfg(any(test, feature = "testkit"))]
    pub fn inject_short_write(&mut self, n: u64) {
        self.short_write_at = Some(self.appends + n);
    }

    /// Writes one whole frame at the end of the file.
    fn write_frame(&mut self, bytes: &[u8]) -> io::Result<()> {
        #[cfg(any(test, feature = "testkit"))]
        {
            self.appends += 1;
            if self.short_write_at == Some(self.appends) {
                if let Some(f) = &mut self.file {
                    f.write_all(&bytes[..bytes.len() / 2])?;
                }
                return Err(io::Error::new(
                    io::ErrorKind::StorageFull,
                    "no space left on device (injected short write)",
                ));
            }
        }
        match &mut self.file {
            Some(f) => f.write_all(bytes),
            None => Err(io::Error::other("no action log file")),
        }
    }

    fn append(&mut self, kind: u8, body: &[u8]) -> Result<(), LogError> {
        if !self.writable || self.file.is_none() {
            return Err(LogError::ReadOnly {
                path: self.path.clone(),
            });
        }
        if self.poisoned {
            return Err(LogError::Unusable {
                path: self.path.clone(),
            });
        }
        let bytes = frame(kind, body);
        let at = self.len;
        if let Err(source) = self.write_frame(&bytes) {
            // Part of the frame may be on disk: cut back to the last good frame so the
            // file and the index agree (the append-mode file then writes at `at` again).
            let cut = self.file.as_ref().map(|f| f.set_len(at));
            return Err(match cut {
                Some(Ok(())) => LogError::WriteFailed {
                    path: self.path.clone(),
                    at,
                    source,
                },
                Some(Err(truncate)) => {
                    self.poisoned = true;
                    LogError::Poisoned {
                        path: self.path.clone(),
                        at,
                        source,
                        truncate,
                    }
                }
                None => LogError::ReadOnly {
                    path: self.path.clone(),
                },
            });
        }
        self.unsynced = true;
        self.len += bytes.len() as u64;
        self.apply(kind, body, at + HEADER as u64);
        Ok(())
    }

    fn encode_err(&self) -> impl Fn(postcard::Error) -> LogError + '_ {
        |e| LogError::Encode {
            path: self.path.clone(),
            detail: e.to_string(),
        }
    }

    /// Reads `len` bytes at `off` from the log file.
    fn read_at(&self, off: u64, len: usize) -> io::Result<Vec<u8>> {
        let f = self
            .file
            .as_ref()
            .ok_or_else(|| io::Error::other("no action log file"))?;
        let mut v = vec![0u8; len];
        f.read_exact_at(&mut v, off)?;
        Ok(v)
    }

    /// Records an executed action; payloads given as `Some` are stored inline.
    pub fn put(&mut self, record: &ActionRecord, inline: &[Option<&[u8]>]) -> Result<(), LogError> {
        let rec = postcard::to_allocvec(record).map_err(self.encode_err())?;
        let outputs = record
            .outputs
            .iter()
            .zip(inline)
            .map(|(o, i)| OutFrame {
                digest: o.digest,
                inline: *i,
            })
            .collect();
        let body = postcard::to_allocvec(&ActionFrame {
            key: record.key,
            path: &record.node,
            outputs,
            record: &rec,
        })
        .map_err(self.encode_err())?;
        self.append(KIND_ACTION, &body)?;
        #[cfg(any(test, feature = "testkit"))]
        super::blobs::trace(|| {
            let mut line = format!("record {}", record.key.hex());
            let blobs = record
                .outputs
                .iter()
                .zip(inline)
                .filter(|(_, i)| i.is_none());
            for d in blobs.map(|(o, _)| o.digest).chain(record.log) {
                line.push(' ');
                line.push_str(&d.hex());
            }
            line
        });
        Ok(())
    }

    /// Drops a key (its entry or outputs were found corrupt).
    pub fn tombstone(&mut self, key: &Digest) -> Result<(), LogError> {
        let body = postcard::to_allocvec(key).map_err(self.encode_err())?;
        self.append(KIND_TOMBSTONE, &body)
    }

    /// Remembers that `path` now resolves to `key` (a cache hit under a new path).
    pub fn alias(&mut self, path: &str, key: &Digest) -> Result<(), LogError> {
        if self.by_path.get(path) == Some(key) {
            return Ok(());
        }
        let body =
            postcard::to_allocvec(&AliasFrame { key: *key, path }).map_err(self.encode_err())?;
        self.append(KIND_ALIAS, &body)
    }

    /// Flushes appended frames to stable storage (nothing to do when none were appended).
    pub fn sync(&mut self) -> io::Result<()> {
        match &self.file {
            Some(f) if self.unsynced => {
                f.sync_data()?;
                self.unsynced = false;
                Ok(())
            }
            _ => Ok(()),
        }
    }

    pub fn get(&self, key: &Digest) -> Option<&Entry> {
        self.index.get(key)
    }

    /// Decodes the full record of an entry (read from the log file).
    pub fn record(&self, e: &Entry) -> Option<ActionRecord> {
        let bytes = self.read_at(e.record.0, e.record.1 as usize).ok()?;
        postcard::from_bytes(&bytes).ok()
    }

    /// The key a node path last resolved to.
    pub fn key_for_path(&self, path: &str) -> Option<Digest> {
        self.by_path.get(path).copied()
    }

    /// The latest record for a node path (its key may have been dropped since).
    pub fn record_for_path(&self, path: &str) -> Option<ActionRecord> {
        self.get(&self.key_for_path(path)?)
            .and_then(|e| self.record(e))
    }

    /// The inline payload of an output, read and verified; `None` if it lives in a blob file.
    pub fn inline(&self, o: &OutRef) -> Option<Result<Vec<u8>, String>> {
        let (off, len) = o.inline?;
        Some(match self.read_at(off as u64, len) {
            Ok(bytes) if Digest::of(&bytes) == o.digest => Ok(bytes),
            Ok(_) => Err("inline payload does not match its digest".to_string()),
            Err(e) => Err(format!("inline payload unreadable: {e}")),
        })
    }

    /// Number of live actions.
    pub fn len(&self) -> usize {
        self.index.len()
    }

    pub fn is_empty(&self) -> bool {
        self.index.is_empty()
    }

    /// Bytes in the log.
    pub fn bytes(&self) -> usize {
        self.len as usize
    }

    /// All live keys with entries.
    pub fn entries(&self) -> impl Iterator<Item = (&Digest, &Entry)> {
        self.index.iter()
    }

    /// All node paths with the key they last resolved to.
    pub fn paths(&self) -> impl Iterator<Item = (&str, &Digest)> {
        self.by_path.iter().map(|(p, k)| (&**p, k))
    }

    /// Rewrites the log keeping only `keep` (for `gc`): atomic replace, then reload.
    pub fn compact(
        &mut self,
        root: &Path,
        keep: &dyn Fn(&Digest) -> bool,
    ) -> io::Result<(usize, usize)> {
        let mut out = Vec::new();
        let mut kept = 0;
        let mut dropped = 0;
        let mut keys: Vec<_> = self.index.keys().copied().collect();
        keys.sort();
        // The node each kept action frame names itself (no alias frame needed for it).
        let mut own_path: std::collections::HashMap<Digest, String> =
            std::collections::HashMap::new();
        for key in keys {
            let e = &self.index[&key];
            if !keep(&key) {
                dropped += 1;
                continue;
            }
            let Some(rec) = self.record(e) else { continue };
            let inl_owned: Vec<Option<Vec<u8>>> = e
                .outputs
                .iter()
                .map(|o| {
                    o.inline
                        .map(|(off, len)| self.read_at(off as u64, len))
                        .transpose()
                })
                .collect::<io::Result<_>>()?;
            let inl: Vec<Option<&[u8]>> = inl_owned.iter().map(|o| o.as_deref()).collect();
            let recb = postcard::to_allocvec(&rec).map_err(io::Error::other)?;
            let outputs = rec
                .outputs
                .iter()
                .zip(&inl)
                .map(|(o, i)| OutFrame {
                    digest: o.digest,
                    inline: *i,
                })
                .collect();
            let body = postcard::to_allocvec(&ActionFrame {
                key,
                path: &rec.node,
                outputs,
                record: &recb,
            })
            .map_err(io::Error::other)?;
            out.extend_from_slice(&frame(KIND_ACTION, &body));
            own_path.insert(key, rec.node.clone());
            kept += 1;
        }
        for (path, key) in &self.by_path {
            if own_path.get(key).is_some_and(|p| p.as_str() != &**path) {
                let body = postcard::to_allocvec(&AliasFrame { key: *key, path })
                    .map_err(io::Error::other)?;
                out.extend_from_slice(&frame(KIND_ALIAS, &body));
            }
        }
        super::atomic::write_atomic(&root.join("tmp"), &self.path, &out, true)?;
        *self = ActionLog::open(root, true)?;
        Ok((kept, dropped))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(n: u8) -> Digest {
        Digest::of(&[n])
    }

    /// A short write (disk full) is cut back: the file ends at the last good frame, the next
    /// append lands where the index says, and a reload sees no torn or corrupt frame.
    #[test]
    fn short_write_is_truncated_back_to_the_last_good_frame() {
        let dir = tempfile::tempdir().unwrap();
        let mut log = ActionLog::open(dir.path(), true).unwrap();
        log.alias("a", &key(1)).unwrap();
        let good = log.bytes() as u64;
        log.inject_short_write(1);
        let err = log.alias("b", &key(2)).unwrap_err();
        assert!(
            matches!(err, LogError::WriteFailed { at, .. } if at == good),
            "{err}"
        );
        assert!(err.to_string().contains("actions.log"), "{err}");
        let on_disk = std::fs::metadata(dir.path().join("actions.log"))
            .unwrap()
            .len();
        assert_eq!(on_disk, good, "the half frame was left in the file");
        log.alias("c", &key(3)).unwrap();
        assert_eq!(
            std::fs::metadata(dir.path().join("actions.log"))
                .unwrap()
                .len(),
            log.bytes() as u64
        );
        drop(log);
        let log = ActionLog::open(dir.path(), true).unwrap();
        assert!(log.load_warnings.is_empty(), "{:?}", log.load_warnings);
        assert_eq!(log.key_for_path("a"), Some(key(1)));
        assert_eq!(log.key_for_path("b"), None);
        assert_eq!(log.key_for_path("c"), Some(key(3)));
    }

    /// A read-only log refuses appends with an error naming the file.
    #[test]
    fn read_only_log_refuses_appends() {
        let dir = tempfile::tempdir().unwrap();
        ActionLog::open(dir.path(), true).unwrap();
        let mut log = ActionLog::open(dir.path(), false).unwrap();
        let err = log.alias("a", &key(1)).unwrap_err();
        assert!(matches!(err, LogError::ReadOnly { .. }), "{err}");
    }

    #[test]
    fn looks_like_log_accepts_empty_and_framed_files_only() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("actions.log");
        std::fs::write(&p, b"").unwrap();
        assert!(looks_like_log(&p));
        std::fs::write(&p, b"hello").unwrap();
        assert!(!looks_like_log(&p));
        std::fs::write(&p, frame(KIND_TOMBSTONE, b"x")).unwrap();
        assert!(looks_like_log(&p));
    }
}
