//! `dag explain X | head -1`: when the reader of stdout goes away, `dag` stops quietly with
//! exit 0 (no panic, no "Broken pipe" error, not killed by SIGPIPE).
use crate::common;
use common::Env;
use std::io::{BufRead, BufReader};
use std::process::Stdio;

/// 3000 nodes: `status` prints ~90 kB, more than a pipe buffer holds.
const GRAPH: &str = r#"
[[node]]
path = "node-{i:05}"
stage = "text"
for = { i = { range = [0, 3000] } }
params = { text = "t{i}" }
"#;

fn check(env: &Env, args: &[&str], read_one_line: bool) {
    let (reader, writer) = std::io::pipe().unwrap();
    let mut cmd = env.dag_std(args);
    cmd.stdout(writer).stderr(Stdio::piped());
    let mut reader = Some(reader);
    if !read_one_line {
        drop(reader.take()); // closed before the first write
    }
    let child = cmd.spawn().unwrap();
    drop(cmd); // our copy of the write end
    if let Some(r) = reader.take() {
        let mut line = String::new();
        BufReader::new(r).read_line(&mut line).unwrap();
        assert!(!line.is_empty());
        // the reader (like `head -1`) is dropped here, mid-output
    }
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {:?} {stderr}",
        out.status
    );
    assert!(stderr.is_empty(), "{args:?}: {stderr}");
}

#[test]
fn broken_pipe_is_not_an_error() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap().to_string();
    // An empty store: `status` on a missing one warns on stderr (it may be a typo).
    std::fs::create_dir(&env.store).unwrap();
    check(&env, &["status", &g], true);
    check(&env, &["status", &g, "--json"], false);
    check(&env, &["graph", &g, "--dot"], true);
    assert_eq!(env.run_ok().len(), 3000);
    check(&env, &["explain", "node-00007"], true);
    check(&env, &["explain", "node-00007", "--json"], false);
    check(&env, &["run", &g, "-q"], false);
    check(&env, &["stages"], false);
}
