//! A failed node goes again as often as its `resources.retries` says, then fails: a command
//! that succeeds on its third attempt completes with `retries = 2` (three attempts counted),
//! fails after two attempts with `retries = 1`, and after one without retries.
use crate::common;
use common::Env;

/// Runs a command that counts its attempts and succeeds from attempt 3 on, with
/// `retries`; returns the run's exit code, its JSON and the attempts counted.
fn flaky(retries: Option<u32>) -> (i32, serde_json::Value, u32) {
    let env = Env::new("");
    let count = env.dir.path().join("attempts");
    let res = retries.map_or(String::new(), |r| {
        format!("resources = {{ retries = {r} }}")
    });
    env.write(&format!(
        r#"
[[node]]
path = "flaky"
stage = "command"
params = {{ run = "n=$(cat \"$COUNT\" 2>/dev/null || echo 0); n=$((n + 1)); echo $n > \"$COUNT\"; echo attempt $n; [ $n -ge 3 ] && echo ok > x", outputs = ["x"], env = {{ COUNT = "{}" }} }}
{res}
"#,
        count.display()
    ));
    let (code, v) = env.run_json(&[]);
    let n = std::fs::read_to_string(&count)
        .unwrap()
        .trim()
        .parse()
        .unwrap();
    (code, v, n)
}

#[test]
fn a_node_retried_twice_completes_on_its_third_attempt() {
    let (code, v, n) = flaky(Some(2));
    assert_eq!((code, n), (0, 3), "{v:#}");
    assert_eq!(common::executed(&v), common::set(&["flaky"]));
}

#[test]
fn a_node_retried_once_fails_after_two_attempts() {
    let (code, v, n) = flaky(Some(1));
    assert_eq!((code, n), (1, 2), "{v:#}");
    assert_eq!(v["failed"][0]["path"], "flaky");
    assert_eq!(v["failed"][0]["log_tail"], "attempt 2");
}

#[test]
fn a_node_without_retries_fails_after_one_attempt() {
    let (code, v, n) = flaky(None);
    assert_eq!((code, n), (1, 1), "{v:#}");
}
