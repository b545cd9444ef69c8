//! Editing a stage's code default (here: a rebuilt binary whose `factor` default is 2.0
//! instead of 1.0) reruns exactly the nodes of that stage that do not set `factor` in the
//! graph, and their dependants; the dirty reason names the setting with old and new value.
//! Restating the default in the graph file changes no key.
use dag::engine::dirty::DirtyReason;
use dag::engine::stage::StageCtx;
use dag::engine::{Graph, Outcome, ParamValue, Quiet, Registry, RunOptions, StageError, Store};
use dag::stages::typed::{Artifact, DomainStage, Produced, Settings, Typed};
use serde::{Deserialize, Serialize};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// The code default of `factor`, as the "binary" was built (f64 bits).
static DEFAULT_FACTOR: AtomicU64 = AtomicU64::new(0);

#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct ScaleSettings {
    factor: f64,
    offset: f64,
}

impl Default for ScaleSettings {
    fn default() -> Self {
        ScaleSettings {
            factor: f64::from_bits(DEFAULT_FACTOR.load(Ordering::SeqCst)),
            offset: 0.5,
        }
    }
}
impl Settings for ScaleSettings {}

#[derive(Serialize, Deserialize)]
struct Number(f64);
impl Artifact for Number {
    const TYPE: &'static str = "number";
}

struct Scale;
impl DomainStage for Scale {
    const NAME: &'static str = "scale";
    const VERSION: u32 = 1;
    const DESCRIBE: &'static str = "test: factor * 10 + offset";
    const INPUTS: &'static [&'static str] = &[];
    const OUTPUTS: &'static [&'static str] = &["out"];
    type Settings = ScaleSettings;
    type In = ();
    type Out = Number;
    fn run(
        &self,
        s: &ScaleSettings,
        _: (),
        _: &StageCtx<'_>,
    ) -> Result<Produced<Number>, StageError> {
        Ok(Number(s.factor * 10.0 + s.offset).into())
    }
}

const GRAPH: &str = r#"
[[node]]
path = "scale-default"
stage = "scale"

[[node]]
path = "scale-given"
stage = "scale"
params = { factor = 3.0 }

[[node]]
path = "mid"
stage = "fold"
inputs = { in = "scale-default" }

[[node]]
path = "leaf"
stage = "fold"
inputs = { in = "mid" }

[[node]]
path = "given-leaf"
stage = "fold"
inputs = { in = "scale-given" }

[[node]]
path = "src"
stage = "text"
params = { text = "abc" }

[[node]]
path = "other"
stage = "fold"
inputs = { in = "src" }
"#;

fn run_with(default: f64, src: &str, store: &mut Store) -> (Vec<String>, Graph, Vec<Outcome>) {
    DEFAULT_FACTOR.store(default.to_bits(), Ordering::SeqCst);
    let mut reg: Registry = dag::engine::builtin::registry();
    reg.register(Arc::new(Typed(Scale)));
    let graph = Graph::parse(Path::new("graph.toml"), src, &reg).expect("graph parses");
    let opts = RunOptions {
        jobs: 2,
        force: Vec::new(),
    };
    let report = dag::engine::run(&graph, store, &opts, &AtomicBool::new(false), &Quiet);
    assert!(
        report.record.failed.is_empty(),
        "{:?}",
        report.record.failed
    );
    (report.executed_paths(&graph), graph, report.outcomes)
}

#[test]
fn changed_code_default_reruns_exactly_its_nodes_and_dependants() {
    let dir = tempfile::TempDir::new().unwrap();
    let mut store = Store::open_writer(dir.path(), false, false).unwrap();
    let (first, _, _) = run_with(1.0, GRAPH, &mut store);
    assert_eq!(first.len(), 7, "{first:?}");
    let (same, _, _) = run_with(1.0, GRAPH, &mut store);
    assert!(same.is_empty(), "{same:?}");

    // "Rebuild" with a new default: only the node that relies on it, and its dependants.
    let (changed, graph, outcomes) = run_with(2.0, GRAPH, &mut store);
    assert_eq!(changed, ["leaf", "mid", "scale-default"]);
    let Outcome::Executed { why, .. } = &outcomes[graph.node("scale-default").unwrap()] else {
        panic!("scale-default did not execute");
    };
    assert_eq!(
        why,
        &[DirtyReason::ParamChanged {
            name: "factor".into(),
            old: Some(ParamValue::Float(1.0)),
            new: Some(ParamValue::Float(2.0)),
        }]
    );
    assert_eq!(why[0].to_string(), "param factor changed 1.0 -> 2.0");

    // Writing the default it already has, in the node or in [defaults], changes no key;
    // an integer for a float setting is the same setting.
    let restated = GRAPH.replace(
        "path = \"scale-default\"\nstage = \"scale\"\n",
        "path = \"scale-default\"\nstage = \"scale\"\nparams = { factor = 2, offset = 0.5 }\n",
    );
    assert_ne!(restated, GRAPH);
    let (none, _, _) = run_with(2.0, &restated, &mut store);
    assert!(none.is_empty(), "{none:?}");
    let with_defaults = format!("[defaults.scale]\noffset = 0.5\n{GRAPH}");
    let (none, _, _) = run_with(2.0, &with_defaults, &mut store);
    assert!(none.is_empty(), "{none:?}");

    // Back to the old build: its entries are still in the store.
    let (back, _, _) = run_with(1.0, GRAPH, &mut store);
    assert!(back.is_empty(), "{back:?}");
}

#[test]
fn unknown_setting_is_refused_with_its_name() {
    let mut reg: Registry = dag::engine::builtin::registry();
    reg.register(Arc::new(Typed(Scale)));
    let src = "[[node]]\npath = \"s\"\nstage = \"scale\"\nparams = { factr = 2.0 }\n";
    let err = Graph::parse(Path::new("graph.toml"), src, &reg)
        .err()
        .expect("refused");
    let msg = err.to_string();
    assert!(msg.contains("graph.toml:4"), "{msg}");
    assert!(msg.contains("factr"), "{msg}");
}
