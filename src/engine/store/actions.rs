//! The action cache: an append-only log `actions.log` of checksummed frames, key -> record.
//!
//! Why a log and not one file per key: a no-op rerun of a 7,000-node study must cost tens of
//! milliseconds, and opening 7,000 small files costs more than that; one sequential read of
//! the log plus an in-memory index does not. Atomicity is per frame instead of per file:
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
use crate::engine::digest::Digest;
use crate::engine::fasthash::FastMap;
use crate::engine::record::ActionRecord;
use serde::{Deserialize, Serialize};
use std::fs::{File, OpenOptions};
use std::io::{self, Write};
use std::path::{Path, PathBuf};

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
    /// (offset, length) of the inline payload inside the log, or `None` for a blob file.
    pub inline: Option<(usize, usize)>,
}

/// An indexed action.
#[derive(Debug, Clone)]
pub struct Entry {
    pub outputs: Box<[OutRef]>,
    record: (usize, usize),
}

/// The loaded log: its bytes and the index over them.
pub struct ActionLog {
    path: PathBuf,
    buf: Vec<u8>,
    index: FastMap<Digest, Entry>,
    by_path: FastMap<Box<str>, Digest>,
    /// Frames appended since the last [`ActionLog::sync`].
    unsynced: bool,
    file: Option<File>,
    /// Human-readable notes about frames skipped while loading.
    pub load_warnings: Vec<String>,
}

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

impl ActionLog {
    /// Loads `root/actions.log`; `writable` opens it for appending and truncates a torn tail.
    pub fn open(root: &Path, writable: bool) -> io::Result<ActionLog> {
        let path = root.join("actions.log");
        let buf = match std::fs::read(&path) {
            Ok(b) => b,
            Err(e) if e.kind() == io::ErrorKind::NotFound => Vec::new(),
            Err(e) => return Err(e),
        };
        // Frames are a few hundred bytes: size the maps once instead of rehashing as they grow.
        let expect = buf.len() / 256;
        let mut log = ActionLog {
            path,
            buf,
            index: FastMap::with_capacity_and_hasher(expect, Default::default()),
            by_path: FastMap::with_capacity_and_hasher(expect, Default::default()),
            unsynced: false,
            file: None,
            load_warnings: Vec::new(),
        };
        let good_end = log.scan();
        if writable {
            let file = OpenOptions::new()
                .create(true)
                .append(true)
                .read(true)
                .open(&log.path)?;
            if good_end < log.buf.len() {
                log.load_warnings.push(format!(
                    "actions.log: torn tail of {} bytes truncated",
                    log.buf.len() - good_end
                ));
                file.set_len(good_end as u64)?;
                log.buf.truncate(good_end);
            }
            log.file = Some(file);
        }
        Ok(log)
    }

    /// Indexes every valid frame; returns the end offset of the last valid frame.
    fn scan(&mut self) -> usize {
        let mut pos = 0;
        let mut good_end = 0;
        let buf = std::mem::take(&mut self.buf);
        while pos + HEADER + SUM <= buf.len() {
            match Self::parse_frame(&buf, pos) {
                Some((kind, body_range, next)) => {
                    self.apply(&buf, kind, body_range);
                    pos = next;
                    good_end = next;
                }
                None => {
                    // Resynchronise on the next magic that starts a valid frame.
                    let start = pos;
                    pos += 1;
                    while pos + HEADER + SUM <= buf.len()
                        && !(buf[pos..pos + 4] == *MAGIC && Self::parse_frame(&buf, pos).is_some())
                    {
                        pos += 1;
                    }
                    if pos + HEADER + SUM <= buf.len() {
                        self.load_warnings.push(format!(
                            "actions.log: corrupt frame at byte {start} ({} bytes) skipped; its node will be recomputed",
                            pos - start
                        ));
                    }
                }
            }
        }
        self.buf = buf;
        good_end
    }

    fn parse_frame(buf: &[u8], pos: usize) -> Option<(u8, (usize, usize), usize)> {
        if buf[pos..pos + 4] != *MAGIC {
            return None;
        }
        let kind = buf[pos + 4];
        let len = u32::from_le_bytes(buf[pos + 5..pos + 9].try_into().ok()?) as usize;
        let body_start = pos + HEADER;
        let end = body_start.checked_add(len)?.checked_add(SUM)?;
        if end > buf.len() {
            return None;
        }
        let body = &buf[body_start..body_start + len];
        if checksum(kind, body)[..] != buf[body_start + len..end] {
            return None;
        }
        Some((kind, (body_start, len), end))
    }

    fn apply(&mut self, buf: &[u8], kind: u8, (start, len): (usize, usize)) {
        let body = &buf[start..start + len];
        match kind {
            KIND_ACTION => {
                let Ok(f) = postcard::from_bytes::<ActionFrame>(body) else {
                    self.load_warnings
                        .push(format!("actions.log: undecodable action at byte {start}"));
                    return;
                };
                let outputs = f
                    .outputs
                    .iter()
                    .map(|o| OutRef {
                        digest: o.digest,
                        inline: o.inline.map(|s| (offset_in(buf, s), s.len())),
                    })
                    .collect();
                let record = (offset_in(buf, f.record), f.record.len());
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
                "actions.log: unknown frame kind {kind} at byte {start}"
            )),
        }
    }

    fn append(&mut self, kind: u8, body: &[u8]) -> io::Result<()> {
        let bytes = frame(kind, body);
        let file = self
            .file
            .as_mut()
            .ok_or_else(|| io::Error::other("action log opened read-only"))?;
        file.write_all(&bytes)?;
        self.unsynced = true;
        let base = self.buf.len();
        self.buf.extend_from_slice(&bytes);
        self.apply_appended(kind, base + HEADER, body.len());
        Ok(())
    }

    fn apply_appended(&mut self, kind: u8, start: usize, len: usize) {
        let buf = std::mem::take(&mut self.buf);
        self.apply(&buf, kind, (start, len));
        self.buf = buf;
    }

    /// Records an executed action; payloads given as `Some` are stored inline.
    pub fn put(&mut self, record: &ActionRecord, inline: &[Option<&[u8]>]) -> io::Result<()> {
        let rec = postcard::to_allocvec(record).map_err(io::Error::other)?;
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
        .map_err(io::Error::other)?;
        self.append(KIND_ACTION, &body)
    }

    /// Drops a key (its entry or outputs were found corrupt).
    pub fn tombstone(&mut self, key: &Digest) -> io::Result<()> {
        let body = postcard::to_allocvec(key).map_err(io::Error::other)?;
        self.append(KIND_TOMBSTONE, &body)
    }

    /// Remembers that `path` now resolves to `key` (a cache hit under a new path).
    pub fn alias(&mut self, path: &str, key: &Digest) -> io::Result<()> {
        if self.by_path.get(path) == Some(key) {
            return Ok(());
        }
        let body =
            postcard::to_allocvec(&AliasFrame { key: *key, path }).map_err(io::Error::other)?;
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

    /// Decodes the full record of an entry.
    pub fn record(&self, e: &Entry) -> Option<ActionRecord> {
        postcard::from_bytes(&self.buf[e.record.0..e.record.0 + e.record.1]).ok()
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

    /// The inline payload of an output, verified; `None` if it lives in a blob file.
    pub fn inline(&self, o: &OutRef) -> Option<Result<Vec<u8>, String>> {
        let (off, len) = o.inline?;
        let bytes = &self.buf[off..off + len];
        Some(if Digest::of(bytes) == o.digest {
            Ok(bytes.to_vec())
        } else {
            Err("inline payload does not match its digest".to_string())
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
        self.buf.len()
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
        for key in keys {
            let e = &self.index[&key];
            if !keep(&key) {
                dropped += 1;
                continue;
            }
            let Some(rec) = self.record(e) else { continue };
            let inl: Vec<Option<&[u8]>> = e
                .outputs
                .iter()
                .map(|o| o.inline.map(|(off, len)| &self.buf[off..off + len]))
                .collect();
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
            kept += 1;
        }
        for (path, key) in &self.by_path {
            if self.index.contains_key(key) && keep(key) {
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
