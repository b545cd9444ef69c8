//! Bumping a stage's code version reruns exactly the nodes of that stage (through the
//! library API: a custom `Stage` registered at v1, then at v2, on one `Store`). Its output is
//! unchanged by the bump, so its dependants are cut off; other stages' nodes stay cached.
use dag::engine::dirty::DirtyReason;
use dag::engine::stage::ANY;
use dag::engine::{
    Graph, InputSpec, Inputs, Outcome, OutputSpec, Outputs, ParamError, Params, Quiet, Registry,
    RunOptions, Stage, StageCtx, StageError, Store,
};
use std::path::Path;
use std::sync::Arc;
use std::sync::atomic::AtomicBool;

/// Upper-cases its input; `version` is whatever the test says.
struct Upper {
    version: u32,
}

impl Stage for Upper {
    fn name(&self) -> &str {
        "upper"
    }
    fn version(&self) -> u32 {
        self.version
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![InputSpec::one("in", ANY)]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("out", "text")]
    }
    fn check(&self, _: &Params) -> Result<(), ParamError> {
        Ok(())
    }
    fn run(&self, _: &StageCtx<'_>, _: &Params, inputs: &Inputs) -> Result<Outputs, StageError> {
        Ok(Outputs::new(vec![inputs.one("in")?.to_ascii_uppercase()]))
    }
}

const GRAPH: &str = r#"
[[node]]
path = "src"
stage = "text"
params = { text = "abc" }

[[node]]
path = "up1"
stage = "upper"
inputs = { in = "src" }

[[node]]
path = "mid"
stage = "fold"
inputs = { in = "up1" }

[[node]]
path = "up2"
stage = "upper"
inputs = { in = "mid" }

[[node]]
path = "leaf"
stage = "fold"
inputs = { in = "up2" }

[[node]]
path = "other"
stage = "fold"
inputs = { in = "src" }
"#;

fn run_with(version: u32, store: &mut Store) -> (Vec<String>, Graph, Vec<Outcome>) {
    let mut reg: Registry = dag::engine::builtin::registry();
    reg.register(Arc::new(Upper { version }));
    let graph = Graph::parse(Path::new("graph.toml"), GRAPH, &reg).expect("graph parses");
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
fn stage_version_bump_reruns_exactly_that_stages_nodes() {
    let dir = tempfile::TempDir::new().unwrap();
    let mut store = Store::open_writer(dir.path(), false, false).unwrap();
    let (first, _, _) = run_with(1, &mut store);
    assert_eq!(first, ["leaf", "mid", "other", "src", "up1", "up2"]);
    let (same, _, _) = run_with(1, &mut store);
    assert!(same.is_empty(), "{same:?}");

    let (bumped, graph, outcomes) = run_with(2, &mut store);
    assert_eq!(bumped, ["up1", "up2"]);
    for p in ["up1", "up2"] {
        let Outcome::Executed { why, .. } = &outcomes[graph.node(p).unwrap()] else {
            panic!("{p} did not execute");
        };
        assert_eq!(why, &[DirtyReason::StageVersionBumped { old: 1, new: 2 }]);
    }
    let (again, _, _) = run_with(2, &mut store);
    assert!(again.is_empty(), "{again:?}");
    // Going back to v1 finds the v1 entries still in the store.
    let (back, _, _) = run_with(1, &mut store);
    assert!(back.is_empty(), "{back:?}");
}
