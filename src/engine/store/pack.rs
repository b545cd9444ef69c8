//! Cache packs: the current results of chosen node paths, with every blob they reference, in
//! one file that another store imports as cache hits (`dag cache export` / `dag cache import`).
//!
//! | offset | size | field |
//! |---|---|---|
//! | 0 | 8 | magic `DAGPACK\0` |
//! | 8 | 4 | pack format version, u32 LE ([`PACK_VERSION`]) |
//! | 12 | 4 | [`KEY_VERSION`] of the writer, u32 LE |
//! | 16 | 8 | `I`: index section length, u64 LE |
//! | 24 | `I` | index section: entries, each `body length u32 LE · postcard body · BLAKE3(body)` (32 bytes) |
//! | 24 + `I` | 32 | BLAKE3 of the index section |
//! | 56 + `I` | 8 | `B`: blob section length, u64 LE |
//! | 64 + `I` | `B` | blob section: the blob payloads back to back, in blob-table order |
//! | 64 + `I` + `B` | 32 | BLAKE3 of the blob section; the file ends here |
//!
//! The first index entry is the blob table (postcard `Vec<PackBlob>`: digest and length of
//! each payload, so payload *n* starts after the lengths of payloads 0..n); every further
//! entry is one node ([`PackNode`]): its path, its current [`ActionRecord`] (key, outputs
//! with their digests) and, per output, the payload when the store keeps it inline (at most
//! [`INLINE_MAX`](super::actions::INLINE_MAX) bytes) or nothing when it is a blob. Blobs are
//! raw payloads (not the store's envelope, so never compressed: the importing store applies
//! its own compression rule when it writes them), each the target of the outputs (and logs)
//! of the packed records, once however many records share it.
//!
//! Import verifies the whole pack before it writes anything: the magic, both versions (a pack
//! of another `KEY_VERSION` is refused: its keys can never match this dag's), every index
//! entry's checksum and decode, the section checksums, every inline payload and blob payload
//! against its BLAKE3 digest, and that every blob output is in the blob table. A failure names
//! the entry (node path or blob digest) and its byte offset in the pack. Only then does it
//! take the store's writer lock and write, blobs first (through [`super::blobs::Blobs::put`],
//! made durable by one [`super::blobs::Blobs::sync_batch`]), then the records (through [`super::actions::ActionLog::put`] and `alias`), so a later run
//! finds them by key like results it computed itself. A pack is written to a temp file next
//! to its destination and renamed into place.
use super::Store;
use super::actions::LogError;
use crate::engine::digest::Digest;
use crate::engine::graph::template::Glob;
use crate::engine::key::KEY_VERSION;
use crate::engine::record::ActionRecord;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BTreeSet};
use std::fs::File;
use std::io;
use std::os::unix::fs::FileExt;
use std::path::{Path, PathBuf};

/// The first 8 bytes of every pack.
pub const MAGIC: &[u8; 8] = b"DAGPACK\0";
/// Version of the layout in the module docs; bump it when the layout or an entry changes.
pub const PACK_VERSION: u32 = 1;
/// Bytes of magic and the two versions.
const HEAD: u64 = 16;
const SUM: usize = 32;

/// Why a pack could not be written or read, or an import failed.
#[derive(Debug, thiserror::Error)]
pub enum PackError {
    #[error("pack {path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error("no node in the store matches --nodes {pattern:?}")]
    NoMatch { pattern: String },
    #[error("cannot pack node `{node}`: {detail}")]
    Unreadable { node: String, detail: String },
    #[error("{path} is not a dag cache pack (it does not start with DAGPACK)")]
    NotAPack { path: PathBuf },
    #[error(
        "pack {path} has pack format version {found}, this dag reads pack format version {expected}; refusing it"
    )]
    PackVersion {
        path: PathBuf,
        found: u32,
        expected: u32,
    },
    #[error(
        "pack {path} was written with KEY_VERSION {found}, this dag uses KEY_VERSION {expected}: its keys can never match here; refusing it (nothing imported)"
    )]
    KeyVersion {
        path: PathBuf,
        found: u32,
        expected: u32,
    },
    #[error("pack {path} is corrupt: {entry} at byte {offset}: {detail}; nothing was imported")]
    Corrupt {
        path: PathBuf,
        entry: String,
        offset: u64,
        detail: String,
    },
    #[error(
        "pack {path} changed while it was imported: blob {digest} at byte {offset} no longer matches its digest; the records were not written"
    )]
    Changed {
        path: PathBuf,
        digest: String,
        offset: u64,
    },
    #[error("importing into the store: {0}")]
    Log(#[from] LogError),
    #[error("importing into the store: syncing {path}: {source}")]
    Sync { path: PathBuf, source: io::Error },
    #[error("importing into the store: blob {digest}: {source}")]
    BlobWrite { digest: String, source: io::Error },
}

impl PackError {
    /// Whether this is a refusal (no match, a missing or foreign pack file, another version,
    /// a corrupt pack) rather than a failure reading or writing files: the CLI exits 2.
    pub fn is_refusal(&self) -> bool {
        if let PackError::Io { source, .. } = self {
            return source.kind() == io::ErrorKind::NotFound;
        }
        !matches!(
            self,
            PackError::Changed { .. }
                | PackError::Log(_)
                | PackError::Sync { .. }
                | PackError::BlobWrite { .. }
        )
    }
}

/// One blob of the blob table.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PackBlob {
    pub digest: Digest,
    pub len: u64,
}

/// One node of the index: path, current record, inline payloads.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct PackNode {
    /// The node path (the record's `node` differs when the result is shared with another path).
    pub path: String,
    pub record: ActionRecord,
    /// Per output of `record`, in order: the payload if it is kept inline, else `None` (a blob).
    pub inline: Vec<Option<Vec<u8>>>,
}

/// What [`export`] wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportSummary {
    /// The packed node paths, sorted.
    pub nodes: Vec<String>,
    pub blobs: usize,
    /// Size of the pack file.
    pub bytes: u64,
}

/// A pack read and verified by [`verify`], ready for [`import`].
#[derive(Debug)]
pub struct VerifiedPack {
    path: PathBuf,
    pub nodes: Vec<PackNode>,
    pub blobs: Vec<PackBlob>,
    /// File offset of the first blob payload.
    blob_start: u64,
}

/// What [`import`] did.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ImportSummary {
    pub nodes: usize,
    /// Nodes whose path had no result in the store.
    pub new: usize,
    /// Nodes whose path already resolved to the same key (nothing written for them).
    pub present: usize,
    /// Nodes whose path resolved to another key before.
    pub replaced: usize,
    pub blobs: usize,
    pub blob_bytes: u64,
}

fn io_err(path: &Path) -> impl FnOnce(io::Error) -> PackError + '_ {
    move |source| PackError::Io {
        path: path.to_path_buf(),
        source,
    }
}

fn encode(v: &impl Serialize) -> Vec<u8> {
    postcard::to_allocvec(v).expect("postcard encodes pack entries")
}

fn put_entry(out: &mut Vec<u8>, body: &[u8]) {
    out.extend_from_slice(&(body.len() as u32).to_le_bytes());
    out.extend_from_slice(body);
    out.extend_from_slice(blake3::hash(body).as_bytes());
}

/// Writes a pack of every node path in `store` matching one of `patterns` (globs as
/// [`Glob`] defines them) to `dest`, atomically. Each pattern must match at least one path
/// with a live result; every output is read (and so verified) from the store.
pub fn export(store: &Store, patterns: &[String], dest: &Path) -> Result<ExportSummary, PackError> {
    let globs: Vec<Glob> = patterns.iter().map(|p| Glob::new(p)).collect();
    let mut hit = vec![false; globs.len()];
    let mut chosen: BTreeMap<String, Digest> = BTreeMap::new();
    for (path, key) in store.actions.paths() {
        if store.actions.get(key).is_none() {
            continue; // its result was dropped: nothing current to pack
        }
        let mut any = false;
        for (g, h) in globs.iter().zip(&mut hit) {
            if g.matches(path) {
                *h = true;
                any = true;
            }
        }
        if any {
            chosen.insert(path.to_string(), *key);
        }
    }
    if let Some(i) = hit.iter().position(|h| !h) {
        return Err(PackError::NoMatch {
            pattern: patterns[i].clone(),
        });
    }
    let mut nodes = Vec::with_capacity(chosen.len());
    let mut blobs: BTreeMap<Digest, u64> = BTreeMap::new();
    for (path, key) in &chosen {
        let unreadable = |detail: String| PackError::Unreadable {
            node: path.clone(),
            detail,
        };
        let entry = store.actions.get(key).expect("live key");
        let record = store
            .actions
            .record(entry)
            .ok_or_else(|| unreadable("its action record does not decode".into()))?;
        if record.outputs.len() != entry.outputs.len() {
            return Err(unreadable("its record and its index entry disagree".into()));
        }
        let mut inline = Vec::with_capacity(entry.outputs.len());
        for o in entry.outputs.iter() {
            match store.actions.inline(o) {
                Some(Ok(bytes)) => inline.push(Some(bytes)),
                Some(Err(detail)) => return Err(unreadable(detail)),
                None => {
                    if let std::collections::btree_map::Entry::Vacant(slot) = blobs.entry(o.digest)
                    {
                        let b = store
                            .read_blob(&o.digest)
                            .map_err(|e| unreadable(e.to_string()))?;
                        slot.insert(b.len() as u64);
                    }
                    inline.push(None);
                }
            }
        }
        // The log travels when the store still has it intact (it is provenance, not a result).
        if let Some(log) = record.log
            && !blobs.contains_key(&log)
            && let Ok(b) = store.read_blob(&log)
        {
            blobs.insert(log, b.len() as u64);
        }
        nodes.push(PackNode {
            path: path.clone(),
            record,
            inline,
        });
    }
    let table: Vec<PackBlob> = blobs
        .iter()
        .map(|(d, len)| PackBlob {
            digest: *d,
            len: *len,
        })
        .collect();
    let mut index = Vec::new();
    put_entry(&mut index, &encode(&table));
    for n in &nodes {
        put_entry(&mut index, &encode(n));
    }
    let blob_len: u64 = table.iter().map(|b| b.len).sum();
    let dir = match dest.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let dest_err = |source| PackError::Io {
        path: dest.to_path_buf(),
        source,
    };
    super::atomic::write_atomic_with(dir, dest, true, dest_err, |w| {
        let io = io_err(dest);
        let mut head = Vec::with_capacity(24);
        head.extend_from_slice(MAGIC);
        head.extend_from_slice(&PACK_VERSION.to_le_bytes());
        head.extend_from_slice(&KEY_VERSION.to_le_bytes());
        head.extend_from_slice(&(index.len() as u64).to_le_bytes());
        let r = (|| {
            w.write_all(&head)?;
            w.write_all(&index)?;
            w.write_all(blake3::hash(&index).as_bytes())?;
            w.write_all(&blob_len.to_le_bytes())
        })();
        r.map_err(io)?;
        let mut sum = blake3::Hasher::new();
        for b in &table {
            // Read again (verified again) rather than holding every blob in memory.
            let bytes = store
                .read_blob(&b.digest)
                .map_err(|e| PackError::Unreadable {
                    node: owner(&nodes, &b.digest),
                    detail: e.to_string(),
                })?;
            if bytes.len() as u64 != b.len {
                return Err(PackError::Unreadable {
                    node: owner(&nodes, &b.digest),
                    detail: format!("blob {} changed while packing", b.digest.hex()),
                });
            }
            sum.update(&bytes);
            w.write_all(&bytes).map_err(io_err(dest))?;
        }
        w.write_all(sum.finalize().as_bytes()).map_err(io_err(dest))
    })?;
    let bytes = std::fs::metadata(dest).map_err(io_err(dest))?.len();
    Ok(ExportSummary {
        nodes: chosen.into_keys().collect(),
        blobs: table.len(),
        bytes,
    })
}

/// The node paths (comma-separated) whose outputs or log are blob `d`.
fn owner(nodes: &[PackNode], d: &Digest) -> String {
    let names: Vec<&str> = nodes
        .iter()
        .filter(|n| n.record.log == Some(*d) || n.record.outputs.iter().any(|o| o.digest == *d))
        .map(|n| n.path.as_str())
        .collect();
    if names.is_empty() {
        "?".into()
    } else {
        names.join(", ")
    }
}

/// Reads the pack at `path` and verifies all of it (see the module docs); writes nothing.
pub fn verify(path: &Path) -> Result<VerifiedPack, PackError> {
    let file = File::open(path).map_err(io_err(path))?;
    let file_len = file.metadata().map_err(io_err(path))?.len();
    let corrupt = |entry: &str, offset: u64, detail: String| PackError::Corrupt {
        path: path.to_path_buf(),
        entry: entry.to_string(),
        offset,
        detail,
    };
    // Bytes [at, at + len) of the file, or a corrupt-pack error naming `what`.
    let read = |at: u64, len: u64, what: &str| -> Result<Vec<u8>, PackError> {
        if at.checked_add(len).is_none_or(|end| end > file_len) {
            return Err(corrupt(
                what,
                at,
                format!(
                    "{len} bytes wanted, the file ends at byte {file_len} (truncated or a damaged length)"
                ),
            ));
        }
        let mut v = vec![0u8; len as usize];
        file.read_exact_at(&mut v, at).map_err(io_err(path))?;
        Ok(v)
    };
    if file_len < MAGIC.len() as u64 || read(0, 8, "magic")? != MAGIC {
        return Err(PackError::NotAPack {
            path: path.to_path_buf(),
        });
    }
    let head = read(8, HEAD - 8, "header")?;
    let u32_at = |b: &[u8], i: usize| u32::from_le_bytes(b[i..i + 4].try_into().expect("4 bytes"));
    let u64_of = |b: &[u8]| u64::from_le_bytes(b[..8].try_into().expect("8 bytes"));
    let pack_version = u32_at(&head, 0);
    if pack_version != PACK_VERSION {
        return Err(PackError::PackVersion {
            path: path.to_path_buf(),
            found: pack_version,
            expected: PACK_VERSION,
        });
    }
    let key_version = u32_at(&head, 4);
    if key_version != KEY_VERSION {
        return Err(PackError::KeyVersion {
            path: path.to_path_buf(),
            found: key_version,
            expected: KEY_VERSION,
        });
    }
    let index_len = u64_of(&read(HEAD, 8, "index section length")?);
    let index_at = HEAD + 8;
    let index = read(index_at, index_len, "index section")?;
    // Entries first, so a damaged one is named; then the section checksum catches the rest.
    let mut pos = 0usize;
    let mut table: Option<Vec<PackBlob>> = None;
    let mut nodes: Vec<PackNode> = Vec::new();
    while pos < index.len() {
        let at = index_at + pos as u64;
        let n = nodes.len();
        let what = if table.is_none() {
            "the blob table".to_string()
        } else {
            format!("index entry {}", n + 1)
        };
        if index.len() - pos < 4 {
            return Err(corrupt(&what, at, "length cut off".into()));
        }
        let len = u32_at(&index, pos) as usize;
        let Some(body) = index.get(pos + 4..pos + 4 + len) else {
            return Err(corrupt(&what, at, "its length runs past the index".into()));
        };
        let Some(sum) = index.get(pos + 4 + len..pos + 4 + len + SUM) else {
            return Err(corrupt(
                &what,
                at,
                "its checksum runs past the index".into(),
            ));
        };
        let intact = blake3::hash(body).as_bytes() == sum;
        if table.is_none() {
            let t = postcard::from_bytes::<Vec<PackBlob>>(body)
                .ok()
                .filter(|_| intact);
            table =
                Some(t.ok_or_else(|| {
                    corrupt(&what, at, "checksum mismatch or undecodable".into())
                })?);
        } else {
            match postcard::from_bytes::<PackNode>(body) {
                Ok(node) if intact => nodes.push(node),
                Ok(node) => {
                    return Err(corrupt(
                        &format!("the record of node `{}`", node.path),
                        at,
                        "checksum mismatch".into(),
                    ));
                }
                Err(e) => {
                    let detail = if intact {
                        format!("does not decode ({e})")
                    } else {
                        "checksum mismatch".into()
                    };
                    return Err(corrupt(&what, at, detail));
                }
            }
        }
        pos += 4 + len + SUM;
    }
    let index_sum_at = index_at + index_len;
    if read(index_sum_at, SUM as u64, "index checksum")? != blake3::hash(&index).as_bytes() {
        return Err(corrupt(
            "index section",
            index_at,
            "section checksum mismatch".into(),
        ));
    }
    let Some(blobs) = table else {
        return Err(corrupt("the blob table", index_at, "missing".into()));
    };
    let blob_len_at = index_sum_at + SUM as u64;
    let blob_len = u64_of(&read(blob_len_at, 8, "blob section length")?);
    let blob_start = blob_len_at + 8;
    // Cross-checks of the index against itself.
    let in_table: BTreeSet<Digest> = blobs.iter().map(|b| b.digest).collect();
    let mut seen: BTreeSet<&str> = BTreeSet::new();
    for n in &nodes {
        let entry = format!("node `{}`", n.path);
        let bad = |detail: String| corrupt(&entry, index_at, detail);
        if !seen.insert(&n.path) {
            return Err(bad("listed twice".into()));
        }
        if n.inline.len() != n.record.outputs.len() {
            return Err(bad(format!(
                "{} inline slots for {} outputs",
                n.inline.len(),
                n.record.outputs.len()
            )));
        }
        for (o, i) in n.record.outputs.iter().zip(&n.inline) {
            match i {
                Some(p) if Digest::of(p) != o.digest => {
                    return Err(bad(format!(
                        "inline payload of output `{}` does not match its digest {}",
                        o.name,
                        o.digest.hex()
                    )));
                }
                None if !in_table.contains(&o.digest) => {
                    return Err(bad(format!(
                        "output `{}` is blob {}, which the pack does not hold",
                        o.name,
                        o.digest.hex()
                    )));
                }
                _ => {}
            }
        }
    }
    let total = blobs
        .iter()
        .try_fold(0u64, |s, b| s.checked_add(b.len))
        .filter(|&t| t == blob_len);
    if total.is_none() {
        return Err(corrupt(
            "blob section",
            blob_len_at,
            format!("its length {blob_len} is not the sum of the blob table's lengths"),
        ));
    }
    let mut sum = blake3::Hasher::new();
    let mut at = blob_start;
    for b in &blobs {
        let bytes = read(at, b.len, &format!("blob {}", b.digest.hex()))?;
        if Digest::of(&bytes) != b.digest {
            return Err(corrupt(
                &format!(
                    "blob {} (of node {})",
                    b.digest.hex(),
                    owner(&nodes, &b.digest)
                ),
                at,
                "its content does not match its digest".into(),
            ));
        }
        sum.update(&bytes);
        at += b.len;
    }
    if read(at, SUM as u64, "blob checksum")? != sum.finalize().as_bytes() {
        return Err(corrupt(
            "blob section",
            blob_start,
            "section checksum mismatch".into(),
        ));
    }
    if at + SUM as u64 != file_len {
        return Err(corrupt(
            "end of pack",
            at + SUM as u64,
            format!(
                "{} bytes after the last section",
                file_len - at - SUM as u64
            ),
        ));
    }
    Ok(VerifiedPack {
        path: path.to_path_buf(),
        nodes,
        blobs,
        blob_start,
    })
}

/// Writes a verified pack into `store` (opened by its writer): blobs, then records. A node
/// whose path already resolves to the same live key is counted as present and not written.
pub fn import(store: &mut Store, pack: &VerifiedPack) -> Result<ImportSummary, PackError> {
    let file = File::open(&pack.path).map_err(io_err(&pack.path))?;
    let mut s = ImportSummary {
        nodes: pack.nodes.len(),
        ..Default::default()
    };
    let mut at = pack.blob_start;
    for b in &pack.blobs {
        let mut bytes = vec![0u8; b.len as usize];
        file.read_exact_at(&mut bytes, at)
            .map_err(io_err(&pack.path))?;
        // Hashed again: the file could have changed since it was verified.
        if Digest::of(&bytes) != b.digest {
            return Err(PackError::Changed {
                path: pack.path.clone(),
                digest: b.digest.hex(),
                offset: at,
            });
        }
        store
            .blobs
            .put(&bytes, &b.digest)
            .map_err(|source| PackError::BlobWrite {
                digest: b.digest.hex(),
                source,
            })?;
        s.blobs += 1;
        s.blob_bytes += b.len;
        at += b.len;
    }
    // The blobs are durable before any record names them (one sync for the whole pack).
    let digests: Vec<Digest> = pack.blobs.iter().map(|b| b.digest).collect();
    store
        .blobs
        .sync_batch(&digests)
        .map_err(|source| PackError::Sync {
            path: store.root.join("blobs"),
            source,
        })?;
    for n in &pack.nodes {
        let key = n.record.key;
        let before = store.actions.key_for_path(&n.path);
        let live = store.actions.get(&key).is_some();
        match before {
            Some(k) if k == key && live => {
                s.present += 1;
                continue;
            }
            Some(k) if k != key => s.replaced += 1,
            _ => s.new += 1,
        }
        if !live {
            // `put` points the record's own node at the key; keep what that path had.
            let own = store.actions.key_for_path(&n.record.node);
            let inline: Vec<Option<&[u8]>> = n.inline.iter().map(|i| i.as_deref()).collect();
            store.actions.put(&n.record, &inline)?;
            if n.record.node != n.path
                && let Some(k) = own
                && k != key
            {
                store.actions.alias(&n.record.node, &k)?;
            }
        }
        store.actions.alias(&n.path, &key)?;
    }
    store.actions.sync().map_err(|source| PackError::Sync {
        path: store.root.join("actions.log"),
        source,
    })?;
    Ok(s)
}
