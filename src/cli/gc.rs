//! `dag gc`: keep the latest action of every node path; drop superseded actions and every
//! blob no kept action references.
use super::args::GcArgs;
use super::output::emit;
use super::{CliError, exit};
use crate::engine::Store;
use crate::engine::digest::Digest;
use std::collections::HashSet;

pub fn gc(a: GcArgs) -> Result<i32, CliError> {
    let mut store = Store::open_writer(&a.store.store, false, true)?;
    let keep: HashSet<Digest> = store.actions.paths().map(|(_, k)| *k).collect();
    let mut referenced: HashSet<Digest> = HashSet::new();
    for (k, e) in store.actions.entries() {
        if !keep.contains(k) {
            continue;
        }
        referenced.extend(
            e.outputs
                .iter()
                .filter(|o| o.inline.is_none())
                .map(|o| o.digest),
        );
        if let Some(l) = store.actions.record(e).and_then(|r| r.log) {
            referenced.insert(l);
        }
    }
    let blobs = store.blobs.list();
    let dead: Vec<&(Digest, u64)> = blobs
        .iter()
        .filter(|(d, _)| !referenced.contains(d))
        .collect();
    let dead_bytes: u64 = dead.iter().map(|(_, s)| s).sum();
    let stale = store.actions.len()
        - store
            .actions
            .entries()
            .filter(|(k, _)| keep.contains(k))
            .count();
    let runs = store.run_ids();
    let old_runs = &runs[..runs.len().saturating_sub(a.keep_runs)];
    if a.dry_run {
        emit(&format!(
            "would drop {stale} superseded actions, {} blobs ({dead_bytes} bytes) and {} old run records\n",
            dead.len(),
            old_runs.len()
        ));
        return Ok(exit::OK);
    }
    let mut runs_removed = 0;
    for id in old_runs {
        if store.remove_run(id).is_ok() {
            runs_removed += 1;
        }
    }
    let before = store.actions.bytes();
    let root = store.root.clone();
    let (kept, dropped) = store
        .actions
        .compact(&root, &|k| keep.contains(k))
        .map_err(|e| CliError::Other(anyhow::anyhow!("compacting actions.log: {e}")))?;
    let mut removed = 0;
    for (d, _) in dead {
        if store.blobs.remove(d).is_ok() {
            removed += 1;
        }
    }
    emit(&format!(
        "kept {kept} actions, dropped {dropped}; actions.log {before} -> {} bytes; removed {removed} blobs ({dead_bytes} bytes) and {runs_removed} old run records\n",
        store.actions.bytes()
    ));
    Ok(exit::OK)
}
