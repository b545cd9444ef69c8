//! The real smoke study (`graphs/smoke.toml`: 4 designs through all seven steps, the shared
//! bench, pulse and 30-seed catalog) run under Slurm gives, node for node, the same output
//! digests as a local run; every node it executed was a Slurm array task (its record says
//! `slurm:<array>_<task>`), and far fewer `sbatch` calls were made than nodes ran.
use crate::common::{self, Env};
use crate::slurm_fixture::Cluster;
use std::collections::BTreeMap;

const SMOKE: &str = include_str!("../../graphs/smoke.toml");

/// Node -> (output digests, the executor its record names).
fn digests(env: &Env, nodes: &[String]) -> BTreeMap<String, (Vec<String>, String)> {
    nodes
        .iter()
        .map(|n| (n.clone(), env.outputs_and_executor(n)))
        .collect()
}

#[test]
fn slurm_smoke_gives_the_same_digests_as_a_local_run() {
    let Some(slurm) = Cluster::new(SMOKE) else {
        return;
    };
    let (code, v) = slurm.run();
    assert_eq!(code, 0, "slurm run failed: {v:#}");
    let ran: Vec<String> = common::executed(&v).into_iter().collect();
    assert!(ran.len() > 60, "the smoke study runs every node: {v:#}");

    let local = Env::new(SMOKE);
    let (code, lv) = local.run_json(&["--executor", "local"]);
    assert_eq!(code, 0, "local run failed: {lv:#}");
    assert_eq!(common::executed(&lv), common::executed(&v));

    let (a, b) = (digests(&local, &ran), digests(&slurm.env, &ran));
    for n in &ran {
        assert_eq!(a[n].0, b[n].0, "{n}: local and Slurm outputs differ");
        assert_eq!(a[n].1, "local", "{n}");
        assert!(b[n].1.starts_with("slurm:"), "{n} ran on {}", b[n].1);
    }
    // Ready nodes go together: one call per wave, not per node.
    let calls = slurm.calls();
    let tasks: usize = calls.iter().map(|c| c.job_dirs.len()).sum();
    assert_eq!(tasks, ran.len(), "one array task per executed node");
    assert_eq!(v["submissions"]["tasks"], ran.len());
    assert_eq!(v["submissions"]["batches"], calls.len());
    assert!(
        calls.len() * 2 < ran.len(),
        "{} sbatch calls for {} nodes",
        calls.len(),
        ran.len()
    );
    // Recorded results leave no job directory behind.
    let left = std::fs::read_dir(slurm.jobs_dir())
        .map(|d| d.count())
        .unwrap_or(0);
    assert_eq!(
        left,
        0,
        "job directories left in {}",
        slurm.jobs_dir().display()
    );
}
