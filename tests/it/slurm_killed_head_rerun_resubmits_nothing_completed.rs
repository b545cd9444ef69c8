//! A head (`dag run --executor slurm`) killed with SIGKILL mid-run loses nothing its jobs
//! do: the rerun submits no job again. Tasks still running are waited for (their records
//! name the first run's Slurm tasks); tasks that finished while no head was watching have
//! their results adopted without running anything; nodes recorded before the kill are cache
//! hits. Both reruns give the nodes' right outputs.
use crate::common;
use crate::slurm_fixture::{Call, Cluster, array_id, wait_for};

/// Three fast nodes, a gate reading them all, and three slow nodes behind the gate: the
/// slow ones become ready together (one array), after the fast ones and the gate are
/// recorded.
const GRAPH: &str = r#"
[vars]
d = { range = [0, 3] }

[[node]]
path = "fast-{d}"
stage = "command"
for = ["d"]
params = { run = "echo {d} > out", outputs = ["out"] }

[[node]]
path = "gate"
stage = "command"
params = { run = "cat parts/* > out", outputs = ["out"] }
inputs = { parts = "fast-*" }

[[node]]
path = "slow-{d}"
stage = "command"
for = ["d"]
params = { run = "sleep 5; cat in > out", outputs = ["out"] }
inputs = { in = "fast-{d}", gate = "gate" }
"#;

const SLOW: [&str; 3] = ["slow-0", "slow-1", "slow-2"];

/// Starts a head, waits until the slow array is submitted (its job id recorded), kills the
/// head with SIGKILL; returns the sbatch calls made and the slow array's id.
fn kill_head_once_slow_nodes_are_submitted(c: &Cluster) -> (Vec<Call>, u64) {
    let mut head = c.spawn_head();
    let slow_dirs = wait_for(90, "the slow array's sbatch call", || {
        c.calls().get(2).map(|call| call.job_dirs.clone())
    });
    let id = wait_for(30, "the slow array's job id", || array_id(&slow_dirs[0]));
    head.kill().unwrap();
    head.wait().unwrap();
    let calls = c.calls();
    assert_eq!(calls.len(), 3, "{calls:#?}");
    assert_eq!(calls[0].job_dirs.len(), 3, "the fast nodes go together");
    assert!(calls[0].args.contains("--array=0-2"), "{}", calls[0].args);
    assert_eq!(calls[2].job_dirs.len(), 3, "the slow nodes go together");
    (calls, id)
}

/// The records of the slow nodes name distinct tasks of the first run's slow array.
fn slow_nodes_ran_as_tasks_of(c: &Cluster, id: u64) {
    let mut tasks = std::collections::BTreeSet::new();
    for n in SLOW {
        let ex = c.env.explain(n)["executor"].as_str().unwrap().to_string();
        assert!(ex.starts_with(&format!("slurm:{id}_")), "{n} ran as {ex}");
        tasks.insert(ex);
    }
    assert_eq!(tasks.len(), SLOW.len(), "{tasks:?}");
}

fn rerun_submits_nothing(c: &Cluster, before: usize) -> serde_json::Value {
    let (code, v) = c.run();
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(
        c.calls().len(),
        before,
        "the rerun called sbatch: {:#?}",
        c.calls()
    );
    assert_eq!(v["submissions"]["tasks"], 0, "{v:#}");
    assert_eq!(common::executed(&v), common::set(&SLOW), "{v:#}");
    assert_eq!(
        v["cached"], 4,
        "the fast nodes and the gate were recorded: {v:#}"
    );
    for (d, n) in SLOW.iter().enumerate() {
        let out = c.dag(&["show", n]).output().unwrap();
        let shown: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        assert_eq!(shown["out"], format!("{d}\n"), "{n}");
    }
    v
}

#[test]
fn slurm_killed_head_rerun_waits_for_running_jobs() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    let (calls, id) = kill_head_once_slow_nodes_are_submitted(&c);
    for d in &calls[2].job_dirs {
        assert!(!d.join("result").exists(), "a slow task finished already");
    }
    let v = rerun_submits_nothing(&c, calls.len());
    assert_eq!(v["submissions"]["adopted_running"], 3, "{v:#}");
    slow_nodes_ran_as_tasks_of(&c, id);
}

#[test]
fn slurm_killed_head_rerun_adopts_finished_results() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    let (calls, id) = kill_head_once_slow_nodes_are_submitted(&c);
    // No head is watching while the slow tasks finish.
    for d in &calls[2].job_dirs {
        wait_for(90, "a slow task's result", || {
            d.join("result").is_file().then_some(())
        });
    }
    let v = rerun_submits_nothing(&c, calls.len());
    assert_eq!(v["submissions"]["adopted_results"], 3, "{v:#}");
    slow_nodes_ran_as_tasks_of(&c, id);
    // The adopted results' job directories are gone once recorded.
    let left = std::fs::read_dir(c.jobs_dir())
        .map(|d| d.count())
        .unwrap_or(0);
    assert_eq!(left, 0);
}
