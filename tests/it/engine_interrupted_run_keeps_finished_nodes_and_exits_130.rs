//! Ctrl-C (SIGINT) stops a run cleanly: exit 130, `interrupted: true`, the nodes that had
//! finished are recorded (and fresh afterwards), the nodes cut short and those never started
//! are `not_run` — not `failed`, and their dependants not `skipped` — and the next run
//! executes exactly the not-run nodes.
use crate::common;
use common::{Env, strings};
use std::collections::BTreeSet;
use std::time::Duration;

const GRAPH: &str = r#"
[[node]]
path = "n{i}"
stage = "fold"
for = { i = { range = [0, 6] } }
params = { index = "{i}", sleep_ms = 300 }

[[node]]
path = "after"
stage = "fold"
inputs = { in = "n*" }
"#;

#[test]
fn interrupted_run_keeps_finished_nodes_and_exits_130() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    let child = env
        .dag_std(&["run", &g, "-j", "2", "--json", "-q"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // Once the first pair is done, while the second pair runs.
    common::wait_for_first_record(&env);
    std::thread::sleep(Duration::from_millis(100));
    let kill = std::process::Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(130), "{stderr}");
    assert!(stderr.contains("interrupted"), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["interrupted"], true);
    assert_eq!(v["failed"], serde_json::json!([]), "{v:#}");
    assert_eq!(v["skipped"], serde_json::json!([]), "{v:#}");
    let done = common::executed(&v);
    let not_run = strings(&v["not_run"]);
    assert!(!done.is_empty() && done.len() < 6, "{v:#}");
    assert!(not_run.contains("after"));
    let all: BTreeSet<String> = (0..6)
        .map(|i| format!("n{i}"))
        .chain(["after".into()])
        .collect();
    assert_eq!(
        done.union(&not_run).cloned().collect::<BTreeSet<_>>(),
        all,
        "{v:#}"
    );

    let st = env.status();
    assert_eq!(strings(&st["fresh_nodes"]), done);
    assert_eq!(env.run_ok(), not_run);
}

/// A stage that never polls `cancel` (as a long domain computation might not).
struct Stubborn;

impl dag::engine::Stage for Stubborn {
    fn name(&self) -> &str {
        "stubborn"
    }
    fn version(&self) -> u32 {
        1
    }
    fn inputs(&self, _: &dag::engine::Params) -> Vec<dag::engine::InputSpec> {
        Vec::new()
    }
    fn outputs(&self, _: &dag::engine::Params) -> Vec<dag::engine::OutputSpec> {
        vec![dag::engine::OutputSpec::new("out", "text")]
    }
    fn check(&self, _: &dag::engine::Params) -> Result<(), dag::engine::ParamError> {
        Ok(())
    }
    fn run(
        &self,
        ctx: &dag::engine::StageCtx<'_>,
        _: &dag::engine::Params,
        _: &dag::engine::Inputs,
    ) -> Result<dag::engine::Outputs, dag::engine::StageError> {
        std::thread::sleep(Duration::from_millis(200));
        Ok(dag::engine::Outputs::new(vec![
            ctx.node.as_bytes().to_vec(),
        ]))
    }
}

#[test]
fn interrupt_stops_queued_nodes_of_stages_that_do_not_poll_cancel() {
    use dag::engine::{Graph, Quiet, RunOptions, Store};
    use std::sync::atomic::{AtomicBool, Ordering};
    let mut reg = dag::engine::builtin::registry();
    reg.register(std::sync::Arc::new(Stubborn));
    let src = "[[node]]\npath = \"s{i}\"\nstage = \"stubborn\"\nfor = { i = { range = [0, 8] } }\nparams = { i = \"{i}\" }\n";
    let graph = Graph::parse(std::path::Path::new("g.toml"), src, &reg).unwrap();
    let dir = tempfile::TempDir::new().unwrap();
    let mut store = Store::open_writer(dir.path(), false, false).unwrap();
    let cancel = AtomicBool::new(false);
    let t0 = std::time::Instant::now();
    let report = std::thread::scope(|s| {
        s.spawn(|| {
            std::thread::sleep(Duration::from_millis(300));
            cancel.store(true, Ordering::SeqCst);
        });
        let opts = RunOptions {
            jobs: 1,
            force: Vec::new(),
        };
        dag::engine::run(&graph, &mut store, &opts, &cancel, &Quiet)
    });
    let elapsed = t0.elapsed();
    // s0 finished, s1 was (most likely) running at the interrupt and finishes; nothing
    // queued behind them starts.
    let executed = report.executed_paths(&graph);
    assert!((1..=2).contains(&executed.len()), "{executed:?}");
    assert!(report.record.interrupted);
    assert!(
        report.record.failed.is_empty(),
        "{:?}",
        report.record.failed
    );
    assert_eq!(report.record.not_run.len(), 8 - executed.len());
    assert!(elapsed < Duration::from_millis(1000), "{elapsed:?}");
}
