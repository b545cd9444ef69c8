//! `dag show NODE`: a node's outputs, rendered by its stage (JSON for domain artifacts).
use super::args::ShowArgs;
use super::output::emit_json;
use super::{CliError, exit};
use crate::engine::Store;
use crate::engine::digest::Digest;
use crate::engine::record::ActionRecord;
use crate::engine::stage::Inputs;
use std::sync::Arc;

/// Named output payloads of a node.
pub(super) type NamedPayloads = Vec<(String, Vec<u8>)>;

/// The record and the verified output payloads of the node at `path`.
pub(super) fn outputs_of(
    store: &Store,
    path: &str,
) -> Result<(ActionRecord, NamedPayloads), CliError> {
    let key = store.actions.key_for_path(path).ok_or_else(|| {
        CliError::Usage(format!(
            "no record for node `{path}` in store {}",
            store.root.display()
        ))
    })?;
    let e = store.actions.get(&key).ok_or_else(|| {
        CliError::Usage(format!(
            "the record for `{path}` was dropped; rerun the graph"
        ))
    })?;
    let rec = store
        .actions
        .record(e)
        .ok_or_else(|| CliError::Usage(format!("undecodable record for `{path}`")))?;
    let mut outs = Vec::new();
    for (o, r) in rec.outputs.iter().zip(e.outputs.iter()) {
        let bytes = store
            .read_output(r)
            .map_err(|e| CliError::Usage(format!("{path}: {e}; rerun the graph")))?;
        outs.push((o.name.clone(), bytes));
    }
    Ok((rec, outs))
}

/// Rebuilds the inputs a record ran with, from the producers' entries in the store.
pub(super) fn inputs_of(store: &Store, rec: &ActionRecord) -> Result<Inputs, CliError> {
    let mut items = Vec::new();
    for i in &rec.inputs {
        let mut v = Vec::new();
        for (p, d) in i.producers.iter().zip(&i.digests) {
            v.push(Arc::new(read_digest(store, p, d)?));
        }
        items.push((i.name.clone(), v));
    }
    Ok(Inputs { items })
}

fn read_digest(store: &Store, producer: &str, d: &Digest) -> Result<Vec<u8>, CliError> {
    let e = store
        .actions
        .key_for_path(producer)
        .and_then(|k| store.actions.get(&k))
        .ok_or_else(|| {
            CliError::Usage(format!(
                "input producer `{producer}` has no record; rerun the graph"
            ))
        })?;
    let r = e.outputs.iter().find(|o| o.digest == *d).ok_or_else(|| {
        CliError::Usage(format!(
            "`{producer}` no longer holds output {}; rerun the graph",
            d.short()
        ))
    })?;
    store
        .read_output(r)
        .map_err(|e| CliError::Usage(format!("{producer}: {e}")))
}

pub fn show(a: ShowArgs) -> Result<i32, CliError> {
    let store = Store::open_reader(&a.store.store)?;
    let (rec, outs) = outputs_of(&store, &a.node)?;
    let registry = crate::stages::registry();
    let stage = registry.get(&rec.stage).ok_or_else(|| {
        CliError::Usage(format!(
            "stage `{}` is not known to this dag build",
            rec.stage
        ))
    })?;
    let mut m = serde_json::Map::new();
    for (name, bytes) in &outs {
        if a.output.as_deref().is_some_and(|o| o != name) {
            continue;
        }
        m.insert(name.clone(), stage.show(name, bytes));
    }
    if m.is_empty()
        && let Some(o) = a.output
    {
        return Err(CliError::Usage(format!(
            "node `{}` has no output `{o}`",
            a.node
        )));
    }
    emit_json(&serde_json::Value::Object(m));
    Ok(exit::OK)
}
