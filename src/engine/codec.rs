//! The artifact codec: postcard inside a small envelope. Kept in one module so it can change.
//!
//! Envelope (blob files): `b"DAGB"`, format version u16 LE, payload digest (32 bytes), payload.
//! The payload of a domain artifact is `postcard` of a plain-data struct.
use super::digest::Digest;
use serde::{Serialize, de::DeserializeOwned};

/// Magic bytes of a blob envelope.
pub const BLOB_MAGIC: &[u8; 4] = b"DAGB";
/// Envelope format version; change it when the envelope layout changes.
pub const BLOB_FORMAT: u16 = 1;
/// Header size: magic + version + digest.
pub const HEADER_LEN: usize = 4 + 2 + 32;

/// Encodes a domain artifact as postcard bytes (the payload).
pub fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    postcard::to_allocvec(value).expect("artifact encode")
}

/// Decodes a payload into a domain artifact.
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    postcard::from_bytes(bytes).map_err(|e| format!("artifact decode: {e}"))
}

/// Wraps a payload in the envelope.
pub fn envelope(payload: &[u8], digest: &Digest) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER_LEN + payload.len());
    out.extend_from_slice(BLOB_MAGIC);
    out.extend_from_slice(&BLOB_FORMAT.to_le_bytes());
    out.extend_from_slice(&digest.0);
    out.extend_from_slice(payload);
    out
}

/// Opens an envelope and verifies the payload against `expected`; `Err` says what is wrong.
pub fn open_envelope(bytes: &[u8], expected: &Digest) -> Result<Vec<u8>, String> {
    if bytes.len() < HEADER_LEN || &bytes[..4] != BLOB_MAGIC {
        return Err("bad magic or truncated header".into());
    }
    let ver = u16::from_le_bytes([bytes[4], bytes[5]]);
    if ver != BLOB_FORMAT {
        return Err(format!("envelope format {ver}, expected {BLOB_FORMAT}"));
    }
    if bytes[6..HEADER_LEN] != expected.0 {
        return Err("header digest does not match the blob name".into());
    }
    let payload = &bytes[HEADER_LEN..];
    let actual = Digest::of(payload);
    if actual != *expected {
        return Err(format!(
            "payload hashes to {}, expected {}",
            actual.short(),
            expected.short()
        ));
    }
    Ok(payload.to_vec())
}
