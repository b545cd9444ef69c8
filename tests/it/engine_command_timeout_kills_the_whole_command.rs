//! A command stage past its `resources.timeout_s` fails the node ("timed out", with the log tail), and
//! the whole command is killed — not just the `sh` running it, but the programs it started
//! (a solver left running after a timeout or Ctrl-C would keep burning the machine).
use crate::common;
use common::Env;
use std::time::{Duration, Instant};

#[test]
fn command_timeout_kills_the_whole_command() {
    let env = Env::new("");
    let mark = env.dir.path().join("still-running");
    env.write(&format!(
        r#"
[[node]]
path = "slow"
stage = "command"
params = {{ run = "echo started; sh -c 'sleep 1.5; touch \"$MARK\"'; echo done > x", outputs = ["x"], env = {{ MARK = "{}" }} }}
resources = {{ timeout_s = 0.3 }}

[[node]]
path = "after"
stage = "fold"
inputs = {{ in = "slow" }}
"#,
        mark.display()
    ));
    let t0 = Instant::now();
    let (code, v) = env.run_json(&[]);
    assert!(
        t0.elapsed() < Duration::from_millis(1400),
        "{:?}",
        t0.elapsed()
    );
    assert_eq!(code, 1, "{v:#}");
    let f = &v["failed"][0];
    assert_eq!(f["path"], "slow");
    assert_eq!(f["error"], "command timed out after 300ms");
    assert_eq!(f["log_tail"], "started");
    assert_eq!(v["skipped"], serde_json::json!(["after"]));
    // The inner `sh` stands for a solver started by the command line; had it survived the
    // outer shell, it would touch the mark at ~1.5 s.
    std::thread::sleep(Duration::from_millis(2000).saturating_sub(t0.elapsed()));
    assert!(!mark.exists(), "the command's child outlived the timeout");
}
