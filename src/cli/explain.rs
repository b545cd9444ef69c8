//! `dag explain NODE|DIGEST`: the record behind a result, why it ran or was reused, its
//! params, inputs and outputs, and the chain of producers back to the roots.
use super::args::ExplainArgs;
use super::output::{emit, emit_json};
use super::{CliError, exit};
use crate::engine::Store;
use crate::engine::digest::Digest;
use crate::engine::record::{ActionRecord, RunRecord};
use crate::engine::settings::with_sources;
use serde_json::{Value, json};
use std::collections::BTreeSet;

/// Finds the key a target names: a node path, or a (prefix of a) key or output digest.
fn resolve(store: &Store, target: &str) -> Option<Digest> {
    if let Some(k) = store.actions.key_for_path(target) {
        return Some(k);
    }
    let t = target.to_ascii_lowercase();
    if t.len() < 8 || !t.chars().all(|c| c.is_ascii_hexdigit()) {
        return None;
    }
    let mut hits = BTreeSet::new();
    for (k, e) in store.actions.entries() {
        if k.hex().starts_with(&t) || e.outputs.iter().any(|o| o.digest.hex().starts_with(&t)) {
            hits.insert(*k);
        }
    }
    (hits.len() == 1).then(|| *hits.iter().next().unwrap())
}

fn status_in(run: Option<&RunRecord>, path: &str) -> &'static str {
    match run {
        Some(r) if r.executed.iter().any(|e| e.path == path) => "executed",
        Some(r) if r.failed.iter().any(|f| f.path == path) => "failed",
        _ => "cached",
    }
}

fn record_json(store: &Store, run: Option<&RunRecord>, r: &ActionRecord) -> Value {
    json!({
        "node": r.node,
        "stage": r.stage,
        "stage_version": r.stage_version,
        "key": r.key.hex(),
        "status": status_in(run, &r.node),
        "why": r.why.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
        "why_typed": r.why,
        "params": r.params.to_json(),
        "settings": with_sources(&r.params, &r.given).iter().map(|s| json!({
            "name": s.name, "value": s.value.to_json(), "source": s.source.to_string(),
        })).collect::<Vec<_>>(),
        "inputs": r.inputs.iter().flat_map(|i| i.producers.iter().zip(&i.digests).map(move |(p, d)| json!({
            "name": i.name, "producer": p, "digest": d.hex(),
        }))).collect::<Vec<_>>(),
        "outputs": r.outputs.iter().map(|o| json!({
            "name": o.name, "type": o.ty, "digest": o.digest.hex(), "size": o.size,
        })).collect::<Vec<_>>(),
        "timings": { "started_unix_ms": r.started_unix_ms, "duration_ms": r.duration_ms },
        "executor": r.executor,
        "host": r.host,
        "log": r.log.map(|d| d.hex()),
        "run_id": r.run_id,
        "flags": r.flags,
        "store_has_log": r.log.map(|d| store.blobs.path(&d).exists()),
    })
}

/// The upstream chain: each producer's record, recursively, each node printed once.
fn chain(
    store: &Store,
    run: Option<&RunRecord>,
    r: &ActionRecord,
    depth: usize,
    seen: &mut BTreeSet<String>,
) -> Vec<Value> {
    let mut out = Vec::new();
    if depth == 0 {
        return out;
    }
    let producers: BTreeSet<&String> = r.inputs.iter().flat_map(|i| i.producers.iter()).collect();
    for p in producers {
        if !seen.insert(p.clone()) {
            out.push(json!({ "node": p, "see_above": true }));
            continue;
        }
        match store.actions.record_for_path(p) {
            Some(pr) => {
                let mut v = json!({
                    "node": p, "stage": pr.stage, "key": pr.key.hex(),
                    "status": status_in(run, p),
                    "why": pr.why.iter().map(|w| w.to_string()).collect::<Vec<_>>(),
                    "run_id": pr.run_id,
                });
                if pr.node != *p {
                    v["shared_with"] = json!(pr.node);
                }
                v["upstream"] = Value::Array(chain(store, run, &pr, depth - 1, seen));
                out.push(v);
            }
            None => out.push(json!({ "node": p, "missing": true })),
        }
    }
    out
}

fn render_chain(v: &[Value], indent: usize, s: &mut String) {
    for x in v {
        let pad = "  ".repeat(indent);
        let node = x["node"].as_str().unwrap_or("?");
        if x.get("see_above").is_some() {
            s.push_str(&format!("{pad}{node} (see above)\n"));
            continue;
        }
        if x.get("missing").is_some() {
            s.push_str(&format!("{pad}{node} (no record in this store)\n"));
            continue;
        }
        let why: Vec<&str> = x["why"]
            .as_array()
            .map(|a| a.iter().filter_map(|w| w.as_str()).collect())
            .unwrap_or_default();
        s.push_str(&format!(
            "{pad}{node} [{}] {} key {} — ran in {} because: {}\n",
            x["stage"].as_str().unwrap_or(""),
            x["status"].as_str().unwrap_or(""),
            &x["key"].as_str().unwrap_or("")[..12.min(x["key"].as_str().unwrap_or("").len())],
            x["run_id"].as_str().unwrap_or(""),
            why.join("; ")
        ));
        if let Some(up) = x["upstream"].as_array() {
            render_chain(up, indent + 1, s);
        }
    }
}

pub fn explain(a: ExplainArgs) -> Result<i32, CliError> {
    let store = Store::open_reader(&a.store.store)?;
    let run = store.latest_run();
    let depth = a.depth.unwrap_or(usize::MAX);
    let Some(key) = resolve(&store, &a.target) else {
        if let Some(f) = run
            .as_ref()
            .and_then(|r| r.failed.iter().find(|f| f.path == a.target))
        {
            if a.json {
                emit_json(
                    &json!({ "node": f.path, "status": "failed", "error": f.error, "log_tail": f.log_tail }),
                );
            } else {
                emit(&format!(
                    "node     {}\nstatus   failed in run {}\nerror    {}\n{}",
                    f.path,
                    run.as_ref().map(|r| r.run_id.as_str()).unwrap_or(""),
                    f.error,
                    f.log_tail
                        .as_ref()
                        .map(|t| format!("log tail:\n{t}\n"))
                        .unwrap_or_default()
                ));
            }
            return Ok(exit::OK);
        }
        return Err(CliError::Usage(format!(
            "no record for `{}` in store {} (not a node path that has run, nor a unique key/digest prefix)",
            a.target,
            a.store.store.display()
        )));
    };
    let rec = store
        .actions
        .get(&key)
        .and_then(|e| store.actions.record(e))
        .ok_or_else(|| {
            CliError::Usage(format!(
                "the record for {} was dropped (corrupt or collected)",
                a.target
            ))
        })?;
    let mut seen = BTreeSet::new();
    seen.insert(rec.node.clone());
    let mut v = record_json(&store, run.as_ref(), &rec);
    // Two paths doing identical work share one entry: answer for the node asked about, and
    // say whose record it is.
    let asked = store
        .actions
        .key_for_path(&a.target)
        .map(|_| a.target.clone())
        .unwrap_or_else(|| rec.node.clone());
    if asked != rec.node {
        v["node"] = json!(asked);
        v["status"] = json!(status_in(run.as_ref(), &asked));
        v["shared_with"] = json!(rec.node);
    }
    let up = chain(&store, run.as_ref(), &rec, depth, &mut seen);
    if a.json {
        v["upstream"] = Value::Array(up);
        emit_json(&v);
        return Ok(exit::OK);
    }
    let mut s = String::new();
    s.push_str(&format!("node     {asked}\n"));
    if asked != rec.node {
        s.push_str(&format!(
            "         (same key as {}: this is its record)\n",
            rec.node
        ));
    }
    s.push_str(&format!("stage    {} v{}\n", rec.stage, rec.stage_version));
    s.push_str(&format!("key      {}\n", rec.key.hex()));
    s.push_str(&format!(
        "status   {} (latest run {}); this record was made by run {}\n",
        v["status"].as_str().unwrap_or(""),
        run.as_ref().map(|r| r.run_id.as_str()).unwrap_or("-"),
        rec.run_id
    ));
    s.push_str("why      ");
    s.push_str(
        &rec.why
            .iter()
            .map(|w| w.to_string())
            .collect::<Vec<_>>()
            .join("\n         "),
    );
    s.push('\n');
    s.push_str("settings (effective: code defaults merged with the graph; source in brackets)\n");
    for st in with_sources(&rec.params, &rec.given) {
        s.push_str(&format!("  {} = {}  [{}]\n", st.name, st.value, st.source));
    }
    s.push_str("inputs\n");
    for i in &rec.inputs {
        for (p, d) in i.producers.iter().zip(&i.digests) {
            s.push_str(&format!("  {:<12} <- {p}  {}\n", i.name, d.short()));
        }
    }
    s.push_str("outputs\n");
    for o in &rec.outputs {
        s.push_str(&format!(
            "  {:<12} {:<10} {}  {} bytes\n",
            o.name,
            o.ty,
            o.digest.short(),
            o.size
        ));
    }
    s.push_str(&format!(
        "timing   {:.3} ms, started {} on {} ({})\n",
        rec.duration_ms,
        crate::engine::time::utc_stamp(rec.started_unix_ms),
        rec.host,
        rec.executor
    ));
    if !rec.flags.is_empty() {
        s.push_str(&format!("flags    {}\n", rec.flags.join("\n         ")));
    }
    if let Some(l) = rec.log {
        s.push_str(&format!("log      {}\n", l.hex()));
    }
    s.push_str("upstream\n");
    render_chain(&up, 1, &mut s);
    emit(&s);
    Ok(exit::OK)
}
