//! Stages: named, versioned, deterministic functions `(params, inputs) -> outputs`, and the
//! registry that maps a graph file's `stage = "..."` to one.
use super::params::Params;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Artifact type accepted by an input that takes anything (e.g. a command stage's files).
pub const ANY: &str = "any";

/// A declared input slot.
#[derive(Debug, Clone, PartialEq)]
pub struct InputSpec {
    pub name: String,
    /// Artifact type expected, or [`ANY`].
    pub ty: String,
    /// Takes a list of artifacts (bound to a glob or a list of node paths).
    pub many: bool,
    /// May be left unbound.
    pub optional: bool,
}

impl InputSpec {
    pub fn one(name: &str, ty: &str) -> InputSpec {
        InputSpec {
            name: name.into(),
            ty: ty.into(),
            many: false,
            optional: false,
        }
    }
    pub fn many(name: &str, ty: &str) -> InputSpec {
        InputSpec {
            name: name.into(),
            ty: ty.into(),
            many: true,
            optional: false,
        }
    }
}

/// A declared output.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct OutputSpec {
    pub name: String,
    pub ty: String,
}

impl OutputSpec {
    pub fn new(name: &str, ty: &str) -> OutputSpec {
        OutputSpec {
            name: name.into(),
            ty: ty.into(),
        }
    }
}

/// Input payloads handed to a stage, by input name, each a list (one item unless `many`).
pub struct Inputs {
    pub items: Vec<(String, Vec<Arc<Vec<u8>>>)>,
}

impl Inputs {
    /// The single payload of a one-item input.
    pub fn one(&self, name: &str) -> Result<&[u8], StageError> {
        self.list(name)?
            .first()
            .map(|b| b.as_slice())
            .ok_or_else(|| StageError::msg(format!("input {name} is empty")))
    }

    /// All payloads bound to an input.
    pub fn list(&self, name: &str) -> Result<&[Arc<Vec<u8>>], StageError> {
        self.items
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
            .ok_or_else(|| StageError::msg(format!("input {name} is not bound")))
    }

    /// Whether an optional input is bound.
    pub fn has(&self, name: &str) -> bool {
        self.items.iter().any(|(n, v)| n == name && !v.is_empty())
    }
}

/// Stage outputs, in the order of `Stage::outputs`, plus an optional log (stdout/stderr)
/// and irregularity flags (a rejected design, an unsettled occupant…): results, cached like
/// any output, reported by `run` and `explain`.
#[derive(Default)]
pub struct Outputs {
    pub payloads: Vec<Vec<u8>>,
    pub log: Option<Vec<u8>>,
    pub flags: Vec<String>,
}

impl Outputs {
    /// Outputs without log or flags.
    pub fn new(payloads: Vec<Vec<u8>>) -> Outputs {
        Outputs {
            payloads,
            log: None,
            flags: Vec::new(),
        }
    }
}

/// What a running stage may see besides its inputs.
pub struct StageCtx<'a> {
    pub node: &'a str,
    /// A directory the stage may use for scratch files (removed afterwards).
    pub scratch_root: &'a Path,
    /// Set when the run is being interrupted; long stages should poll it.
    pub cancel: &'a AtomicBool,
    /// The node's run resources (timeout, cpus…): how to run, never what to compute.
    pub resources: &'a super::resources::Resources,
}

/// A stage failure (the node fails; the study goes on).
#[derive(Debug, Clone, thiserror::Error)]
#[error("{message}")]
pub struct StageError {
    pub message: String,
    /// Last lines of the stage's log, when it has one.
    pub log_tail: Option<String>,
}

impl StageError {
    pub fn msg(m: impl Into<String>) -> StageError {
        StageError {
            message: m.into(),
            log_tail: None,
        }
    }
}

/// A parameter problem found before anything runs.
#[derive(Debug, Clone, thiserror::Error)]
#[error("param {param}: {reason}")]
pub struct ParamError {
    /// Dotted parameter name, or empty when the problem is not one parameter's.
    pub param: String,
    pub reason: String,
}

impl ParamError {
    pub fn new(param: impl Into<String>, reason: impl Into<String>) -> ParamError {
        ParamError {
            param: param.into(),
            reason: reason.into(),
        }
    }

    /// Maps a serde message ("unknown field `x`", "invalid type ... for key `a.b`") to the param it names.
    pub fn from_serde(msg: String) -> ParamError {
        let param = msg
            .split('`')
            .nth(1)
            .filter(|_| msg.contains('`'))
            .unwrap_or("")
            .to_string();
        ParamError { param, reason: msg }
    }
}

/// A pipeline stage. Implementations must be deterministic: same params and input bytes,
/// same output bytes (that is what makes caching and early cutoff sound).
pub trait Stage: Send + Sync {
    /// Registry name, as written in graph files.
    fn name(&self) -> &str;
    /// Code version; bump it when the stage's output for the same inputs changes.
    fn version(&self) -> u32;
    /// One line for `dag stages`.
    fn describe(&self) -> &str {
        ""
    }
    /// Declared inputs (may depend on params, e.g. a command stage's files).
    fn inputs(&self, params: &Params) -> Vec<InputSpec>;
    /// Accepts inputs under any names the graph binds (each typed [`ANY`], a list).
    fn open_inputs(&self) -> bool {
        false
    }
    /// Declared outputs (may depend on params).
    fn outputs(&self, params: &Params) -> Vec<OutputSpec>;
    /// Validates params before anything runs, for a stage without code defaults (the
    /// default [`Stage::resolve`] calls it); a stage that overrides `resolve` validates there.
    fn check(&self, _params: &Params) -> Result<(), ParamError> {
        Ok(())
    }
    /// The node's **effective settings**: the stage's code defaults merged with the graph's
    /// `given` values, validated, in one canonical form. This, not `given`, is hashed into
    /// the key and handed to [`Stage::run`], so a changed code default reruns what it shapes
    /// and a setting written with the value it already has changes no key. Must be
    /// idempotent (`resolve(resolve(p)) == resolve(p)`). Default: `given` as written, for
    /// stages without code defaults.
    fn resolve(&self, given: &Params) -> Result<Params, ParamError> {
        self.check(given)?;
        Ok(given.clone())
    }
    /// Runs the stage.
    fn run(
        &self,
        ctx: &StageCtx<'_>,
        params: &Params,
        inputs: &Inputs,
    ) -> Result<Outputs, StageError>;
    /// Human/JSON rendering of one output for `dag show` (default: UTF-8 text or a size).
    fn show(&self, _output: &str, payload: &[u8]) -> serde_json::Value {
        match std::str::from_utf8(payload) {
            Ok(s) => serde_json::Value::String(s.to_string()),
            Err(_) => serde_json::json!({ "bytes": payload.len() }),
        }
    }
    /// Writes exchange files (decks, VTK, CSV, SVG) for `dag export`; default: each output
    /// as the JSON that `show` renders (`<node>.<output>.json`).
    fn export(
        &self,
        node: &str,
        params: &Params,
        outputs: &[(String, Vec<u8>)],
        inputs: &Inputs,
        dir: &Path,
    ) -> Result<Vec<PathBuf>, StageError> {
        let _ = (params, inputs);
        export_json(self, node, outputs, dir)
    }
}

/// The default export: each output as the JSON that [`Stage::show`] renders
/// (`<node>.<output>.json`).
pub fn export_json<S: Stage + ?Sized>(
    stage: &S,
    node: &str,
    outputs: &[(String, Vec<u8>)],
    dir: &Path,
) -> Result<Vec<PathBuf>, StageError> {
    outputs
        .iter()
        .map(|(name, bytes)| {
            let text = serde_json::to_string_pretty(&stage.show(name, bytes)).unwrap_or_default();
            write_export(
                dir,
                &format!("{}.{name}.json", export_stem(node)),
                (text + "\n").as_bytes(),
            )
        })
        .collect()
}

/// File-name stem of a node's exports: `design-0007/booster` -> `design-0007_booster`.
pub fn export_stem(node: &str) -> String {
    node.replace('/', "_")
}

/// Writes one export file `dir/name` (parent directories created); the error names the path.
/// `name` must stay inside `dir` (no absolute path, no `..` or `.` component).
pub fn write_export(dir: &Path, name: &str, bytes: &[u8]) -> Result<PathBuf, StageError> {
    let rel = Path::new(name);
    if name.is_empty()
        || !rel
            .components()
            .all(|c| matches!(c, std::path::Component::Normal(_)))
    {
        return Err(StageError::msg(format!(
            "export file name {name:?} is not a plain relative path inside {}",
            dir.display()
        )));
    }
    let p = dir.join(name);
    let err = |e: std::io::Error, at: &Path| StageError::msg(format!("{}: {e}", at.display()));
    if let Some(parent) = p.parent() {
        std::fs::create_dir_all(parent).map_err(|e| err(e, parent))?;
    }
    std::fs::write(&p, bytes).map_err(|e| err(e, &p))?;
    Ok(p)
}

/// Stage kinds by name.
#[derive(Default, Clone)]
pub struct Registry {
    stages: BTreeMap<String, Arc<dyn Stage>>,
}

impl Registry {
    pub fn new() -> Registry {
        Registry::default()
    }

    /// Adds (or replaces) a stage kind.
    pub fn register(&mut self, stage: Arc<dyn Stage>) {
        self.stages.insert(stage.name().to_string(), stage);
    }

    pub fn get(&self, name: &str) -> Option<&Arc<dyn Stage>> {
        self.stages.get(name)
    }

    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.stages.keys().map(|s| s.as_str())
    }

    pub fn iter(&self) -> impl Iterator<Item = &Arc<dyn Stage>> {
        self.stages.values()
    }
}
