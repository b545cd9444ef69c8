//! The CI regression flow: the committed seed pack imported into a fresh store, the smoke
//! study run, and `dag regress` against the committed baseline. No node the pack covers
//! executes (exactly the nodes downstream of settling run: routes, crashes, metrics and
//! the table) and the metrics hold (exit 0).
use crate::common::{regress_json, repo_file, seeded_smoke, smoke_graph};

#[test]
fn ci_flow_runs_only_what_follows_settling_and_holds_the_baseline() {
    let src = smoke_graph(None);
    let (env, expected) = seeded_smoke(&src);
    assert!(expected.iter().any(|p| p.ends_with("/crash-aft")));
    assert!(expected.contains("study-table"));
    let executed = env.run_ok();
    assert_eq!(
        executed, expected,
        "the run executed other nodes than those downstream of settling; if seed nodes ran, run scripts/refresh-seed-pack"
    );
    let baseline = repo_file("seeds/smoke-baseline.csv");
    let (code, v) = regress_json(&env, &baseline, &[]);
    assert_eq!(
        code, 0,
        "the smoke study moved from the committed baseline (if intended, run scripts/refresh-seed-pack): {v:#}"
    );
    assert_eq!(v["ok"], true);
    assert_eq!(v["comparison"]["rows_compared"], 8);
}
