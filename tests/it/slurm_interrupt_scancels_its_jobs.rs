//! Ctrl-C (SIGINT) of a Slurm run cancels its jobs: the run exits 130 with the node not run,
//! and Slurm reports the task CANCELLED soon after (well before its 30 s would end).
use crate::slurm_fixture::{Cluster, squeue_state, wait_for};

const GRAPH: &str = r#"
[[node]]
path = "long"
stage = "command"
params = { run = "sleep 30; echo done > out", outputs = ["out"] }
"#;

#[test]
fn slurm_interrupt_scancels_its_jobs() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    let head = c.spawn_head();
    let (_, id) = c.running_array(0);
    let t0 = std::time::Instant::now();
    let kill = std::process::Command::new("kill")
        .args(["-INT", &head.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = head.wait_with_output().unwrap();
    assert_eq!(
        out.status.code(),
        Some(130),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["interrupted"], true, "{v:#}");
    assert!(v["executed"].as_array().unwrap().is_empty(), "{v:#}");
    wait_for(20, "Slurm to report the job cancelled", || {
        squeue_state(id).filter(|s| s.contains("CANCELLED"))
    });
    assert!(
        t0.elapsed().as_secs() < 25,
        "the job was not cancelled, it ran out"
    );
}
