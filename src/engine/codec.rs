//! The artifact codec: postcard inside a small envelope. Kept in one module so it can change.
//!
//! Envelopes (blob files), self-describing by their format version:
//!
//! | format | layout | written when |
//! |---|---|---|
//! | 1, plain | `b"DAGB"` · 1 u16 LE · payload digest (32 bytes) · payload | below [`COMPRESS_MIN`], or when zstd saves less than [`COMPRESS_SAVING_PCT`] % |
//! | 2, zstd | `b"DAGB"` · 2 u16 LE · payload digest (32 bytes) · payload length u64 LE · one zstd frame of the payload | payloads of at least [`COMPRESS_MIN`] bytes that zstd level [`COMPRESS_LEVEL`] shrinks by at least [`COMPRESS_SAVING_PCT`] % (header included) |
//!
//! The digest is always that of the *uncompressed* payload (the blob's name, the output digest
//! in records and keys), so compression changes no key and no record; every read of either
//! format decompresses (at most the declared length) and verifies that digest.
//! The payload of a domain artifact is `postcard` of a plain-data struct.
use super::digest::Digest;
use serde::{Serialize, de::DeserializeOwned};

/// Magic bytes of a blob envelope.
pub const BLOB_MAGIC: &[u8; 4] = b"DAGB";
/// Envelope format of a plain payload.
pub const BLOB_FORMAT: u16 = 1;
/// Envelope format of a zstd-compressed payload.
pub const BLOB_FORMAT_ZSTD: u16 = 2;
/// Header size: magic + version + digest.
pub const HEADER_LEN: usize = 4 + 2 + 32;
/// Payloads shorter than this are stored plain (compressing them saves little and costs a
/// call per blob). Equal to the action log's inline limit, so every blob file is a
/// candidate: a 6 KB booster artifact shrinks by about a third.
pub const COMPRESS_MIN: usize = 4 << 10;
/// A compressed envelope is kept only if it is at least this many percent smaller than the
/// plain one.
pub const COMPRESS_SAVING_PCT: usize = 10;
/// zstd level: 3 (zstd's default); a whole put of the reference booster artifact (4.8 KB to
/// a 3.0 KB file) takes about 0.1 ms (`benches/engine.rs`, `store/blob_put_booster`).
pub const COMPRESS_LEVEL: i32 = 3;
/// Largest payload length a compressed envelope may declare (a damaged length field must
/// not make a reader allocate the address space).
const MAX_PAYLOAD: u64 = 1 << 34;

/// Encodes a domain artifact as postcard bytes (the payload).
pub fn encode<T: Serialize>(value: &T) -> Vec<u8> {
    postcard::to_allocvec(value).expect("artifact encode")
}

/// Decodes a payload into a domain artifact.
pub fn decode<T: DeserializeOwned>(bytes: &[u8]) -> Result<T, String> {
    postcard::from_bytes(bytes).map_err(|e| format!("artifact decode: {e}"))
}

/// Wraps a payload in the plain envelope (format 1).
pub fn envelope(payload: &[u8], digest: &Digest) -> Vec<u8> {
    let mut out = header(BLOB_FORMAT, digest, payload.len());
    out.extend_from_slice(payload);
    out
}

fn header(format: u16, digest: &Digest, capacity: usize) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER_LEN + 8 + capacity);
    out.extend_from_slice(BLOB_MAGIC);
    out.extend_from_slice(&format.to_le_bytes());
    out.extend_from_slice(&digest.0);
    out
}

/// The envelope a blob file holds: zstd (format 2) when the payload is at least
/// [`COMPRESS_MIN`] bytes and that saves at least [`COMPRESS_SAVING_PCT`] %, else plain.
pub fn blob_envelope(payload: &[u8], digest: &Digest) -> Vec<u8> {
    if payload.len() >= COMPRESS_MIN
        && let Ok(frame) = zstd::bulk::compress(payload, COMPRESS_LEVEL)
    {
        let plain = HEADER_LEN + payload.len();
        let packed = HEADER_LEN + 8 + frame.len();
        if packed * 100 <= plain * (100 - COMPRESS_SAVING_PCT) {
            let mut out = header(BLOB_FORMAT_ZSTD, digest, 0);
            out.reserve_exact(8 + frame.len());
            out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
            out.extend_from_slice(&frame);
            return out;
        }
    }
    envelope(payload, digest)
}

/// The format of an envelope, if `bytes` starts like one.
pub fn envelope_format(bytes: &[u8]) -> Option<u16> {
    (bytes.len() >= HEADER_LEN && &bytes[..4] == BLOB_MAGIC)
        .then(|| u16::from_le_bytes([bytes[4], bytes[5]]))
}

/// Opens an envelope of either format and verifies the payload against `expected`; `Err`
/// says what is wrong.
pub fn open_envelope(bytes: &[u8], expected: &Digest) -> Result<Vec<u8>, String> {
    let Some(ver) = envelope_format(bytes) else {
        return Err("bad magic or truncated header".into());
    };
    if ver != BLOB_FORMAT && ver != BLOB_FORMAT_ZSTD {
        return Err(format!(
            "envelope format {ver}, expected {BLOB_FORMAT} or {BLOB_FORMAT_ZSTD}"
        ));
    }
    if bytes[6..HEADER_LEN] != expected.0 {
        return Err("header digest does not match the blob name".into());
    }
    let body = &bytes[HEADER_LEN..];
    let payload = if ver == BLOB_FORMAT {
        body.to_vec()
    } else {
        let Some((len, frame)) = body.split_first_chunk::<8>() else {
            return Err("compressed envelope without its payload length".into());
        };
        let len = u64::from_le_bytes(*len);
        if len > MAX_PAYLOAD {
            return Err(format!("compressed envelope declares {len} bytes"));
        }
        let out = zstd::bulk::decompress(frame, len as usize)
            .map_err(|e| format!("zstd frame does not decompress: {e}"))?;
        if out.len() as u64 != len {
            return Err(format!(
                "zstd frame gives {} bytes, the header says {len}",
                out.len()
            ));
        }
        out
    };
    let actual = Digest::of(&payload);
    if actual != *expected {
        return Err(format!(
            "payload hashes to {}, expected {}",
            actual.short(),
            expected.short()
        ));
    }
    Ok(payload)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// 64 KiB of BLAKE3 output: no redundancy for zstd to find.
    fn noise() -> Vec<u8> {
        let mut v = vec![0u8; 64 << 10];
        blake3::Hasher::new().finalize_xof().fill(&mut v);
        v
    }

    /// The digest and envelope of `payload`, checked to be the compressed format.
    fn compressed(payload: &[u8]) -> (Digest, Vec<u8>) {
        let d = Digest::of(payload);
        let e = blob_envelope(payload, &d);
        assert_eq!(envelope_format(&e), Some(BLOB_FORMAT_ZSTD));
        (d, e)
    }

    /// Compressible, above the threshold: stored zstd, smaller, and reads back.
    #[test]
    fn a_large_compressible_payload_is_compressed_and_reads_back() {
        let payload: Vec<u8> = (0..64 << 10).map(|i| (i % 7) as u8).collect();
        let (d, e) = compressed(&payload);
        assert!(e.len() < payload.len() / 10, "{} bytes", e.len());
        assert_eq!(open_envelope(&e, &d).unwrap(), payload);
    }

    /// Below the threshold, or incompressible: stored plain, byte for byte format 1.
    #[test]
    fn small_or_incompressible_payloads_stay_plain() {
        let small: Vec<u8> = vec![0; COMPRESS_MIN - 1];
        let d = Digest::of(&small);
        assert_eq!(blob_envelope(&small, &d), envelope(&small, &d));
        let noise = noise();
        let d = Digest::of(&noise);
        let e = blob_envelope(&noise, &d);
        assert_eq!(envelope_format(&e), Some(BLOB_FORMAT));
        assert_eq!(open_envelope(&e, &d).unwrap(), noise);
    }

    /// Exactly at the threshold a compressible payload is compressed; a saving of less
    /// than 10 % is not kept.
    #[test]
    fn the_threshold_and_the_saving_rule_hold_at_their_edges() {
        compressed(&vec![7; COMPRESS_MIN]);
        // Noise with a run of zeros: zstd saves something, but under 10 %.
        let mut v = noise();
        v[..(64 << 10) / 20].fill(0); // 5 % zeros
        let d = Digest::of(&v);
        let frame = zstd::bulk::compress(&v, COMPRESS_LEVEL).unwrap();
        assert!(frame.len() < v.len(), "zstd saves something");
        assert_eq!(envelope_format(&blob_envelope(&v, &d)), Some(BLOB_FORMAT));
    }

    /// Damage anywhere in a compressed envelope is an error, never a wrong payload.
    #[test]
    fn a_damaged_compressed_envelope_is_refused() {
        let payload: Vec<u8> = (0..32 << 10).map(|i| (i % 251) as u8).collect();
        let (d, e) = compressed(&payload);
        for at in [
            HEADER_LEN,
            HEADER_LEN + 3,
            HEADER_LEN + 8,
            e.len() / 2,
            e.len() - 1,
        ] {
            let mut bad = e.clone();
            bad[at] ^= 0x40;
            assert!(open_envelope(&bad, &d).is_err(), "flip at {at} accepted");
        }
        assert!(open_envelope(&e[..e.len() - 1], &d).is_err());
        assert!(open_envelope(&e[..HEADER_LEN + 4], &d).is_err());
        let mut huge = e.clone();
        huge[HEADER_LEN..HEADER_LEN + 8].copy_from_slice(&u64::MAX.to_le_bytes());
        assert!(open_envelope(&huge, &d).is_err());
    }
}
