//! A store that cannot be used because of an I/O failure (its `LOCK` is a directory) fails
//! the command with exit 1, naming the file; refusing a store (a path that is a file, not
//! a directory) is a usage error, exit 2.
use crate::common::{Env, set};

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "x" }
"#;

#[test]
fn store_io_failure_exits_1_and_a_refusal_exits_2() {
    let mut env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a"]));
    let g = env.graph.to_str().unwrap().to_string();
    let lock = env.store.join("LOCK");
    std::fs::remove_file(&lock).unwrap();
    std::fs::create_dir(&lock).unwrap();
    let out = env.dag(&["run", &g, "-q"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains(&lock.display().to_string()), "{err}");

    env.store = env.dir.path().join("afile");
    std::fs::write(&env.store, "x").unwrap();
    let out = env.dag(&["run", &g, "-q"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
}
