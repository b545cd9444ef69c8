//! Helpers shared by the engine's integration tests: a temp dir holding one graph file and
//! one store, the real `dag` binary pointed at them, and the `--json` answers as sets.
#![allow(dead_code)]
use assert_cmd::Command;
use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

/// One test's world: `graph.toml` and `store/` inside a fresh temp dir.
pub struct Env {
    pub dir: tempfile::TempDir,
    pub graph: PathBuf,
    pub store: PathBuf,
}

impl Env {
    /// A temp dir with `graph.toml` holding `src` (the store is not created yet).
    pub fn new(src: &str) -> Env {
        let dir = tempfile::TempDir::new().expect("temp dir");
        let graph = dir.path().join("graph.toml");
        let store = dir.path().join("store");
        let env = Env { dir, graph, store };
        env.write(src);
        env
    }

    /// Rewrites the graph file.
    pub fn write(&self, src: &str) {
        std::fs::write(&self.graph, src).expect("write graph");
    }

    /// `dag ARGS` with the store selected through `DAG_STORE` (works for every subcommand).
    pub fn dag(&self, args: &[&str]) -> Command {
        let mut c = Command::cargo_bin("dag").expect("dag binary");
        c.env("DAG_STORE", &self.store)
            .current_dir(self.dir.path())
            .args(args);
        c
    }

    /// A plain `std::process::Command` for the binary (to spawn, kill, or pipe by hand).
    pub fn dag_std(&self, args: &[&str]) -> std::process::Command {
        let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_dag"));
        c.env("DAG_STORE", &self.store)
            .current_dir(self.dir.path())
            .args(args);
        c
    }

    /// `dag run GRAPH --json [extra]`: (exit code, parsed JSON).
    pub fn run_json(&self, extra: &[&str]) -> (i32, Value) {
        let g = self.graph.to_str().unwrap().to_string();
        let mut args = vec!["run", g.as_str(), "--json", "-q"];
        args.extend_from_slice(extra);
        json_of(&mut self.dag(&args))
    }

    /// `dag run --json`, asserting exit 0; returns the executed set.
    /// `dag cache export --nodes <pattern> -o <pack>`, run to its end.
    pub fn export_pack(&self, pattern: &str, pack: &Path) -> std::process::Output {
        self.dag(&[
            "cache",
            "export",
            "--nodes",
            pattern,
            "-o",
            pack.to_str().unwrap(),
        ])
        .output()
        .unwrap()
    }

    /// `dag cache import <pack>`: (exit code, stderr).
    pub fn import_pack(&self, pack: &Path) -> (i32, String) {
        let out = self
            .dag(&["cache", "import", pack.to_str().unwrap()])
            .output()
            .unwrap();
        (
            out.status.code().unwrap(),
            String::from_utf8_lossy(&out.stderr).to_string(),
        )
    }

    pub fn run_ok(&self) -> BTreeSet<String> {
        let (code, v) = self.run_json(&[]);
        assert_eq!(code, 0, "dag run failed: {v:#}");
        executed(&v)
    }

    /// `dag status GRAPH --json`.
    pub fn status(&self) -> Value {
        let g = self.graph.to_str().unwrap().to_string();
        let (code, v) = json_of(&mut self.dag(&["status", &g, "--json"]));
        assert_eq!(code, 0, "dag status failed");
        v
    }

    /// `dag explain NODE --json`.
    pub fn explain(&self, node: &str) -> Value {
        let (code, v) = json_of(&mut self.dag(&["explain", node, "--json"]));
        assert_eq!(code, 0, "dag explain {node} failed");
        v
    }

    /// A node's output digests and the executor its record names, from `explain`.
    pub fn outputs_and_executor(&self, node: &str) -> (Vec<String>, String) {
        let x = self.explain(node);
        let ds = x["outputs"]
            .as_array()
            .unwrap_or_else(|| panic!("{node}: no outputs in {x:#}"))
            .iter()
            .map(|o| o["digest"].as_str().unwrap().to_string())
            .collect();
        (ds, x["executor"].as_str().unwrap_or_default().to_string())
    }

    /// The store's `actions.log`.
    pub fn actions_log(&self) -> PathBuf {
        self.store.join("actions.log")
    }
}

/// Runs a command; (exit code, stdout parsed as JSON). Panics with stderr if not JSON.
pub fn json_of(c: &mut Command) -> (i32, Value) {
    let out = c.output().expect("spawn dag");
    let code = out.status.code().expect("exit code (not a signal)");
    let v: Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout is not JSON ({e}); exit {code}\nstdout: {}\nstderr: {}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        )
    });
    (code, v)
}

/// `executed` of a run's JSON as a set.
pub fn executed(v: &Value) -> BTreeSet<String> {
    strings(&v["executed"])
}

/// A JSON array of strings as a set.
pub fn strings(v: &Value) -> BTreeSet<String> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x.as_str().expect("string").to_string())
        .collect()
}

/// A JSON array of objects: the `path` field of each, as a set.
pub fn paths(v: &Value) -> BTreeSet<String> {
    v.as_array()
        .unwrap_or_else(|| panic!("not an array: {v}"))
        .iter()
        .map(|x| x["path"].as_str().expect("path").to_string())
        .collect()
}

/// A set of string literals.
pub fn set(items: &[&str]) -> BTreeSet<String> {
    items.iter().map(|s| s.to_string()).collect()
}

/// Flips the lowest bit of byte `at` of a blob file, or of its last byte when the file is
/// shorter (a compressed blob of a repetitive payload is a few hundred bytes): either way a
/// byte of the envelope's body, which every read must then refuse.
pub fn flip_blob_byte(file: &Path, at: usize) {
    let len = std::fs::metadata(file).expect("blob file").len() as usize;
    assert!(len > 38, "{} is not a blob envelope", file.display());
    flip_byte(file, at.min(len - 1));
}

/// Flips the lowest bit of byte `at` of a file.
pub fn flip_byte(file: &Path, at: usize) {
    let mut b = std::fs::read(file).expect("read for flip");
    assert!(at < b.len(), "flip at {at} beyond {} bytes", b.len());
    b[at] ^= 0x01;
    std::fs::write(file, b).expect("write flipped");
}

/// Waits (up to 20 s) until the store's `actions.log` holds at least one record, i.e. a
/// spawned run has finished its first node.
pub fn wait_for_first_record(env: &Env) {
    let t0 = std::time::Instant::now();
    while std::fs::metadata(env.actions_log())
        .map(|m| m.len())
        .unwrap_or(0)
        == 0
    {
        assert!(
            t0.elapsed() < std::time::Duration::from_secs(20),
            "the run never recorded a node"
        );
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

/// Every file under `dir` (relative path -> contents), to show a command left a store as
/// it was; a missing `dir` is empty.
pub fn tree(dir: &Path) -> std::collections::BTreeMap<String, Vec<u8>> {
    fn walk(root: &Path, d: &Path, out: &mut std::collections::BTreeMap<String, Vec<u8>>) {
        let Ok(rd) = std::fs::read_dir(d) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap().display().to_string();
                out.insert(rel, std::fs::read(&p).expect("read store file"));
            }
        }
    }
    let mut out = std::collections::BTreeMap::new();
    walk(dir, dir, &mut out);
    out
}

/// A file of the repository (`seeds/seed-smoke.dagpack`, `graphs/smoke.toml`).
pub fn repo_file(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)
}

/// The CI regression flow's fixture: a fresh store holding the committed seed pack, with
/// `src` as the graph (the smoke study or an edit of it). Fails, saying to run
/// `scripts/refresh-seed-pack`, if the pack is refused (another KEY_VERSION) or if a node
/// it should cover would run (a stage version or code default changed since it was made).
/// Returns the env and the nodes the run must execute: those downstream of settling.
pub fn seeded_smoke(src: &str) -> (Env, BTreeSet<String>) {
    let env = Env::new(src);
    let pack = repo_file("seeds/seed-smoke.dagpack");
    let (code, err) = env.import_pack(&pack);
    assert_eq!(
        code,
        0,
        "the committed seed pack {} is stale or broken ({err}): run scripts/refresh-seed-pack and commit its output",
        pack.display()
    );
    let g = dag::engine::Graph::load(&env.graph, &dag::stages::registry()).expect("graph");
    let settle: Vec<usize> = (0..g.nodes.len())
        .filter(|&i| g.nodes[i].stage.name() == "settle")
        .collect();
    assert!(!settle.is_empty(), "the graph has no settle node");
    let expected: BTreeSet<String> = g
        .downstream(&settle)
        .into_iter()
        .filter(|i| !settle.contains(i))
        .map(|i| g.nodes[i].path.clone())
        .collect();
    let st = env.status();
    let would_run: BTreeSet<String> = paths(&st["dirty"])
        .union(&paths(&st["pending"]))
        .cloned()
        .collect();
    let stale: Vec<&String> = would_run.difference(&expected).collect();
    assert!(
        stale.is_empty(),
        "the committed seed pack {} is stale: {stale:?} would run again ({:#}); run scripts/refresh-seed-pack and commit its output",
        pack.display(),
        st["dirty"]
    );
    (env, expected)
}

/// `dag regress GRAPH --baseline FILE [extra] --json`: (exit code, parsed JSON).
pub fn regress_json(env: &Env, baseline: &Path, extra: &[&str]) -> (i32, Value) {
    let g = env.graph.to_str().unwrap().to_string();
    let b = baseline.to_str().unwrap().to_string();
    let mut args = vec!["regress", g.as_str(), "--baseline", b.as_str(), "--json"];
    args.extend_from_slice(extra);
    json_of(&mut env.dag(&args))
}

/// `dag regress GRAPH --baseline FILE` (the human report): (exit code, stdout).
pub fn regress_text(env: &Env, baseline: &Path) -> (i32, String) {
    let g = env.graph.to_str().unwrap().to_string();
    let out = env
        .dag(&["regress", &g, "--baseline", baseline.to_str().unwrap()])
        .output()
        .unwrap();
    (
        out.status.code().expect("exit code"),
        String::from_utf8_lossy(&out.stdout).to_string(),
    )
}

/// `graphs/smoke.toml`, with `[defaults.STAGE]` holding `line` when given.
pub fn smoke_graph(defaults: Option<(&str, &str)>) -> String {
    let src = std::fs::read_to_string(repo_file("graphs/smoke.toml")).expect("smoke graph");
    match defaults {
        Some((stage, line)) => src.replacen(
            "[[node]]",
            &format!("[defaults.{stage}]\n{line}\n\n[[node]]"),
            1,
        ),
        None => src,
    }
}
