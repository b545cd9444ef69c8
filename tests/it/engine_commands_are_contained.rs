//! A command is contained: SIGTERM stops a run like Ctrl-C (run record kept, exit 143); a
//! SIGKILLed `dag` takes its command down with it (parent-death signal); background
//! children a command leaves behind die when it ends; it runs in a scratch dir outside the
//! store; a declared output that is a symlink is refused.
use crate::common::{self, Env};
use std::time::Duration;

#[test]
fn sigterm_stops_the_run_like_ctrl_c_and_exits_143() {
    let env = Env::new(
        r#"
[[node]]
path = "n{i}"
stage = "fold"
for = { i = { range = [0, 6] } }
params = { index = "{i}", sleep_ms = 300 }
"#,
    );
    let g = env.graph.to_str().unwrap().to_string();
    let child = env
        .dag_std(&["run", &g, "-j", "2", "--json", "-q"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    common::wait_for_first_record(&env);
    let kill = std::process::Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(143), "{stderr}");
    assert!(stderr.contains("SIGTERM"), "{stderr}");
    // The message says what happens.
    assert!(stderr.contains("running commands are killed"), "{stderr}");
    assert!(stderr.contains("nothing new starts"), "{stderr}");
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["interrupted"], true);
    assert!(!common::executed(&v).is_empty(), "{v:#}");
    // The run record was written.
    let runs = std::fs::read_dir(env.store.join("runs")).unwrap().count();
    assert!(runs >= 1);
}

#[test]
fn sigkilled_dag_takes_its_command_down() {
    let env = Env::new("");
    let mark = env.dir.path().join("survived");
    let started = env.dir.path().join("started");
    env.write(&format!(
        r#"
[[node]]
path = "slow"
stage = "command"
params = {{ run = "touch \"$STARTED\"; sleep 1.2; touch \"$MARK\"; echo x > o", outputs = ["o"], env = {{ MARK = "{}", STARTED = "{}" }} }}
"#,
        mark.display(),
        started.display()
    ));
    let g = env.graph.to_str().unwrap().to_string();
    let mut child = env
        .dag_std(&["run", &g, "-q"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let t0 = std::time::Instant::now();
    while !started.exists() {
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "the command never started"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    child.kill().unwrap(); // SIGKILL: no handler runs
    child.wait().unwrap();
    std::thread::sleep(Duration::from_millis(1800));
    assert!(!mark.exists(), "the command outlived a SIGKILLed dag");
}

#[test]
fn background_children_die_with_their_command() {
    let env = Env::new("");
    let mark = env.dir.path().join("bg-survived");
    env.write(&format!(
        r#"
[[node]]
path = "bg"
stage = "command"
params = {{ run = "(sleep 0.8; touch \"$MARK\") & echo x > o", outputs = ["o"], env = {{ MARK = "{}" }} }}
"#,
        mark.display()
    ));
    assert_eq!(env.run_ok().len(), 1);
    std::thread::sleep(Duration::from_millis(1300));
    assert!(!mark.exists(), "a background child outlived its command");
}

#[test]
fn commands_run_outside_the_store_and_symlink_outputs_are_refused() {
    let env = Env::new(
        r#"
[[node]]
path = "where"
stage = "command"
params = { run = "pwd > o", outputs = ["o"] }

[[node]]
path = "link"
stage = "command"
params = { run = "ln -s /etc/hostname o", outputs = ["o"] }
"#,
    );
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 1, "{v:#}");
    assert_eq!(v["failed"][0]["path"], "link");
    let err = v["failed"][0]["error"].as_str().unwrap();
    assert!(err.contains("symlink"), "{err}");
    let (_, shown) = common::json_of(&mut env.dag(&["show", "where"]));
    let cwd = std::path::PathBuf::from(shown["o"].as_str().unwrap().trim());
    let store = std::fs::canonicalize(&env.store).unwrap();
    assert!(
        !cwd.starts_with(&store),
        "{} is inside the store",
        cwd.display()
    );
    assert!(
        !cwd.exists(),
        "the scratch dir {} was not removed",
        cwd.display()
    );
}
