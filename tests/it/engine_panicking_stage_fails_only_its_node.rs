//! A stage that panics (a bug in domain code) fails its own node with the panic message;
//! the run finishes, its dependants are skipped and every other node runs.
use dag::engine::{
    Graph, InputSpec, Inputs, OutputSpec, Outputs, ParamError, Params, Quiet, RunOptions, Stage,
    StageCtx, StageError, Store,
};
use std::sync::atomic::AtomicBool;

struct Boom;

impl Stage for Boom {
    fn name(&self) -> &str {
        "boom"
    }
    fn version(&self) -> u32 {
        1
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        Vec::new()
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("out", "text")]
    }
    fn check(&self, _: &Params) -> Result<(), ParamError> {
        Ok(())
    }
    fn run(&self, _: &StageCtx<'_>, _: &Params, _: &Inputs) -> Result<Outputs, StageError> {
        panic!("index out of range in the mesher");
    }
}

#[test]
fn panic_fails_only_its_node() {
    let mut reg = dag::engine::builtin::registry();
    reg.register(std::sync::Arc::new(Boom));
    let src = r#"
[[node]]
path = "bad"
stage = "boom"

[[node]]
path = "after-bad"
stage = "fold"
inputs = { in = "bad" }

[[node]]
path = "good"
stage = "text"
params = { text = "ok" }
"#;
    let graph = Graph::parse(std::path::Path::new("g.toml"), src, &reg).unwrap();
    let dir = tempfile::TempDir::new().unwrap();
    let mut store = Store::open_writer(dir.path(), false, false).unwrap();
    let opts = RunOptions {
        jobs: 2,
        force: Vec::new(),
    };
    let report = dag::engine::run(&graph, &mut store, &opts, &AtomicBool::new(false), &Quiet);
    assert_eq!(report.executed_paths(&graph), vec!["good".to_string()]);
    assert_eq!(report.record.failed.len(), 1);
    assert_eq!(report.record.failed[0].path, "bad");
    assert!(
        report.record.failed[0]
            .error
            .contains("index out of range in the mesher"),
        "{:?}",
        report.record.failed
    );
    assert_eq!(report.record.skipped, vec!["after-bad".to_string()]);
}
