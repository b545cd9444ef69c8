//! Node keys: what decides whether a node's cached outputs may be reused.
//!
//! A key is BLAKE3 in derive-key mode with the context string [`KEY_CONTEXT`] over exactly
//! these inputs, in this order:
//!
//! | # | input | encoding | why |
//! |---|---|---|---|
//! | 1 | [`KEY_VERSION`] | u32 LE | change it whenever this table changes |
//! | 2 | stage name | u32 LE length + UTF-8 | two stages never share entries |
//! | 3 | stage version | u32 LE | bumping a stage's version reruns its nodes |
//! | 4 | effective settings | u32 LE length + canonical postcard of the resolved `BTreeMap` ([`Stage::resolve`](super::stage::Stage::resolve): code defaults merged with the graph's values; [`Params::canonical_bytes`]) | any setting change reruns the node, a changed code default included; restating a default in the graph changes nothing |
//! | 5 | input count | u32 LE | |
//! | 6 | per input, in declared order: input name, item count, each item's **output digest** | length-prefixed name, u32 LE, 32 bytes each | keying on the *digests* of inputs, not their keys, gives early cutoff |
//!
//! ## What is not in the key, and why that is safe
//!
//! | not keyed | why it cannot change an output |
//! |---|---|
//! | the node path | stages never see it: a command gets no `DAG_NODE`, a domain stage gets only its settings and inputs, so two paths doing the same work share one entry |
//! | the producing node of an input | only the input's bytes reach the stage, and their digest is keyed (row 6) |
//! | the graph's *text* of a setting | the effective value is keyed (row 4): `x = 1` written or defaulted, `[defaults]` or node params, all give one key |
//! | run resources (`resources = { timeout_s, cpus, memory_mb, time, partition, account, slurm_flags, retries }`) | they decide whether, where and how often a node runs; a node that hits its timeout or memory limit fails and caches nothing |
//! | `dag`'s own environment | a command starts with an empty environment plus its keyed allow-list ([`crate::engine::builtin::command`]: fixed `PATH`, `env`, `pass_env` values captured into `env_captured`) |
//! | timestamps, host, executor (local, process, Slurm job id) | recorded as provenance only; stages must be deterministic, which the process-executor test checks (same digests as local) |
//! | `--jobs`, `--force`, `-v` | scheduling and reporting only |
//!
//! Not covered, and the user's responsibility: a command's program itself (bump the
//! node's `version` param when the tool changes) and files it reads outside its inputs.
//!
//! Rule (sccache's): **change `KEY_VERSION` when you change the key inputs or their
//! encoding.** Old entries then simply stop matching.
use super::digest::Digest;
use super::params::Params;

/// Version of the key schema above; hashed first.
pub const KEY_VERSION: u32 = 2;

/// BLAKE3 derive-key context string; versioned with the schema.
pub const KEY_CONTEXT: &str = "dag booster-study engine 2026-12 node key v2";

/// Everything a key is computed from, borrowed.
pub struct KeyInputs<'a> {
    pub stage: &'a str,
    pub stage_version: u32,
    /// Canonical params bytes ([`Params::canonical_bytes`]), precomputed once per node.
    pub params_bytes: &'a [u8],
    /// (input name, digests of the artifacts bound to it), in declared order.
    pub inputs: &'a [(&'a str, Vec<Digest>)],
}

/// Computes a node key per the table in the module docs.
pub fn node_key(k: &KeyInputs<'_>) -> Digest {
    let mut b = KeyBuilder::new(k.stage, k.stage_version, k.params_bytes, k.inputs.len());
    for (name, digests) in k.inputs {
        b.input(name, digests.iter().copied());
    }
    b.finish()
}

/// The same key as [`node_key`], fed one input at a time, so a caller that already holds
/// the digests elsewhere (a no-op check of 700k nodes) collects nothing.
pub struct KeyBuilder(blake3::Hasher);

impl KeyBuilder {
    /// Starts a key: rows 1-5 of the table.
    pub fn new(stage: &str, stage_version: u32, params_bytes: &[u8], inputs: usize) -> Self {
        // The derive-key hasher for KEY_CONTEXT, built once (it hashes the context string).
        static BASE: std::sync::LazyLock<blake3::Hasher> =
            std::sync::LazyLock::new(|| blake3::Hasher::new_derive_key(KEY_CONTEXT));
        let mut h = BASE.clone();
        h.update(&KEY_VERSION.to_le_bytes());
        put_str(&mut h, stage);
        h.update(&stage_version.to_le_bytes());
        h.update(&(params_bytes.len() as u32).to_le_bytes());
        h.update(params_bytes);
        h.update(&(inputs as u32).to_le_bytes());
        KeyBuilder(h)
    }

    /// Row 6 for one input, in declared order.
    pub fn input(&mut self, name: &str, digests: impl ExactSizeIterator<Item = Digest>) {
        put_str(&mut self.0, name);
        self.0.update(&(digests.len() as u32).to_le_bytes());
        for d in digests {
            self.0.update(&d.0);
        }
    }

    pub fn finish(self) -> Digest {
        Digest(*self.0.finalize().as_bytes())
    }
}

fn put_str(h: &mut blake3::Hasher, s: &str) {
    h.update(&(s.len() as u32).to_le_bytes());
    h.update(s.as_bytes());
}

/// Convenience for tests and callers holding owned params.
pub fn key_of(
    stage: &str,
    version: u32,
    params: &Params,
    inputs: &[(&str, Vec<Digest>)],
) -> Digest {
    node_key(&KeyInputs {
        stage,
        stage_version: version,
        params_bytes: &params.canonical_bytes(),
        inputs,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::engine::params::ParamValue;

    fn p(x: i64) -> Params {
        let mut p = Params::default();
        p.0.insert("x".into(), ParamValue::Int(x));
        p
    }

    #[test]
    fn every_key_input_changes_the_key() {
        let d1 = Digest::of(b"one");
        let d2 = Digest::of(b"two");
        let base = key_of("s", 1, &p(1), &[("a", vec![d1])]);
        assert_eq!(base, key_of("s", 1, &p(1), &[("a", vec![d1])]));
        assert_ne!(base, key_of("t", 1, &p(1), &[("a", vec![d1])]));
        assert_ne!(base, key_of("s", 2, &p(1), &[("a", vec![d1])]));
        assert_ne!(base, key_of("s", 1, &p(2), &[("a", vec![d1])]));
        assert_ne!(base, key_of("s", 1, &p(1), &[("a", vec![d2])]));
        assert_ne!(base, key_of("s", 1, &p(1), &[("b", vec![d1])]));
        assert_ne!(base, key_of("s", 1, &p(1), &[("a", vec![d1, d1])]));
        // Length prefixes keep boundaries: ("ab","c") differs from ("a","bc").
        assert_ne!(
            key_of("s", 1, &p(1), &[("ab", vec![]), ("c", vec![])]),
            key_of("s", 1, &p(1), &[("a", vec![]), ("bc", vec![])])
        );
    }
}
