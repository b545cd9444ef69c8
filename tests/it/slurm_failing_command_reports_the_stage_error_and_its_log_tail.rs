//! A command that fails inside its Slurm task fails its node with the stage's own error and
//! the command's log tail (not just a Slurm state), names the Slurm task, and leaves no job
//! directory behind; the unrelated node of the same array still completes.
use crate::common;
use crate::slurm_fixture::Cluster;

const GRAPH: &str = r#"
[[node]]
path = "bad"
stage = "command"
params = { run = "echo about to fail; echo the reason >&2; exit 3", outputs = ["out"] }

[[node]]
path = "good"
stage = "command"
params = { run = "echo fine > out", outputs = ["out"] }
"#;

#[test]
fn slurm_failing_command_reports_the_stage_error_and_its_log_tail() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    let (code, v) = c.run();
    assert_eq!(code, 1, "{v:#}");
    assert_eq!(common::executed(&v), common::set(&["good"]), "{v:#}");
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{v:#}");
    assert_eq!(failed[0]["path"], "bad");
    let error = failed[0]["error"].as_str().unwrap();
    assert!(
        error.starts_with("Slurm job ") && error.contains("_"),
        "{error}"
    );
    assert!(error.contains('3'), "the exit status is named: {error}");
    let tail = failed[0]["log_tail"].as_str().unwrap_or_default();
    assert!(tail.contains("the reason"), "{v:#}");
    assert_eq!(c.calls().len(), 1, "one array for both");
    let left = std::fs::read_dir(c.jobs_dir())
        .map(|d| d.count())
        .unwrap_or(0);
    assert_eq!(left, 0, "job directories left");
}
