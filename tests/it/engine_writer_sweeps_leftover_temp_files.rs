//! Temp files and job directories a killed `dag` left in the store's `tmp/` are removed
//! when the next writer opens the store (it holds the lock, so nothing else is using them);
//! a reader (`dag status`) leaves them alone.
use crate::common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "x" }
"#;

#[test]
fn writer_sweeps_leftover_temp_files() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a"]));
    let tmp = env.store.join("tmp");
    let file = tmp.join(".tmpLeftOver");
    let job = tmp.join("jobs").join("dead-job");
    std::fs::write(&file, b"half a blob").unwrap();
    std::fs::create_dir_all(&job).unwrap();
    std::fs::write(job.join("job.bin"), b"x").unwrap();
    env.status();
    assert!(file.exists() && job.exists(), "a reader swept tmp/");
    assert!(env.run_ok().is_empty());
    assert!(!file.exists(), "the leftover temp file is still there");
    assert!(!job.exists(), "the leftover job directory is still there");
    assert!(tmp.is_dir());
}
