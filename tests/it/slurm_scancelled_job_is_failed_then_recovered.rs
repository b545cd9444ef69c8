//! A running array task killed with `scancel` fails its node with the Slurm state
//! (`Slurm job <array>_<task> CANCELLED`), its dependant is skipped, the rest of the run
//! goes on; the next run submits it again and recovers the whole graph.
use crate::common;
use crate::slurm_fixture::Cluster;

const GRAPH: &str = r#"
[[node]]
path = "slow"
stage = "command"
params = { run = "sleep 4; echo slow > out", outputs = ["out"] }

[[node]]
path = "after"
stage = "command"
params = { run = "cat in > out", outputs = ["out"] }
inputs = { in = "slow" }

[[node]]
path = "other"
stage = "command"
params = { run = "echo other > out", outputs = ["out"] }
"#;

#[test]
fn slurm_scancelled_job_is_failed_then_recovered() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    // `slow` and `other` are ready together: one array of two tasks.
    let head = c.spawn_head();
    let (slow_dir, id) = c.running_array(0);
    assert_eq!(slow_dir.len(), 2, "{slow_dir:?}");
    // Cancel only the task of `slow` (whichever index it got).
    let slow_key_dir = slow_dir
        .iter()
        .position(|d| {
            std::fs::read(d.join("job")).is_ok_and(|b| b.windows(4).any(|w| w == b"slow"))
        })
        .expect("slow's job directory");
    let task = format!("{id}_{slow_key_dir}");
    let st = std::process::Command::new("scancel")
        .arg(&task)
        .status()
        .unwrap();
    assert!(st.success());

    let out = head.wait_with_output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap_or_else(|e| {
        panic!("{e}: {}", String::from_utf8_lossy(&out.stderr));
    });
    assert_eq!(out.status.code(), Some(1), "{v:#}");
    let failed = v["failed"].as_array().unwrap();
    assert_eq!(failed.len(), 1, "{v:#}");
    assert_eq!(failed[0]["path"], "slow");
    let error = failed[0]["error"].as_str().unwrap();
    assert!(
        error.contains(&format!("Slurm job {task} CANCELLED")),
        "{error}"
    );
    assert_eq!(common::strings(&v["skipped"]), common::set(&["after"]));
    assert_eq!(common::executed(&v), common::set(&["other"]));

    let (code, v) = c.run();
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(
        common::executed(&v),
        common::set(&["slow", "after"]),
        "{v:#}"
    );
    assert_eq!(v["submissions"]["tasks"], 2, "{v:#}");
    let ex = c.env.explain("slow")["executor"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(
        ex.starts_with("slurm:") && ex != format!("slurm:{task}"),
        "{ex}"
    );
}
