//! A Slurm run rerun unchanged submits no job at all (no `sbatch` call, every node a cache
//! hit), and after one parameter edit exactly the edited node runs, in one `sbatch` call of one
//! task, with its record naming the Slurm task.
use crate::common;
use crate::slurm_fixture::Cluster;

const GRAPH: &str = r#"
[vars]
d = { range = [0, 3] }

[[node]]
path = "src"
stage = "text"
params = { text = "hello" }

[[node]]
path = "d{d}"
stage = "command"
for = ["d"]
params = { run = "cat in > out; echo {d} >> out", outputs = ["out"] }
inputs = { in = "src" }

[[node]]
path = "end"
stage = "command"
params = { run = "cat parts/* > r.txt", outputs = ["r.txt"] }
inputs = { parts = "d*:out" }
"#;

#[test]
fn slurm_rerun_submits_no_job() {
    let Some(c) = Cluster::new(GRAPH) else {
        return;
    };
    let (code, v) = c.run();
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v).len(), 5, "{v:#}");
    let first = c.calls();
    // three waves: src, the three d's together, end
    assert_eq!(first.len(), 3, "{first:#?}");
    assert_eq!(first[1].job_dirs.len(), 3, "{first:#?}");

    let (code, v) = c.run();
    assert_eq!(code, 0, "{v:#}");
    assert!(common::executed(&v).is_empty(), "{v:#}");
    assert_eq!(v["cached"], 5);
    assert_eq!(c.calls().len(), first.len(), "the rerun called sbatch");
    assert_eq!(v["submissions"]["batches"], 0, "{v:#}");
    assert_eq!(v["submissions"]["tasks"], 0, "{v:#}");

    // One edit: one node, one call, one task.
    c.env.write(&GRAPH.replace(
        "cat parts/* > r.txt\"",
        "cat parts/* > r.txt; echo >> r.txt\"",
    ));
    let (code, v) = c.run();
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::executed(&v), common::set(&["end"]), "{v:#}");
    let calls = c.calls();
    assert_eq!(calls.len(), first.len() + 1);
    assert_eq!(calls.last().unwrap().job_dirs.len(), 1);
    let key = c.key_of("end");
    assert!(calls.last().unwrap().job_dirs[0].ends_with(&key));
    let ex = c.env.explain("end")["executor"]
        .as_str()
        .unwrap()
        .to_string();
    assert!(ex.starts_with("slurm:") && ex.ends_with("_0"), "{ex}");
}
