//! Store errors name the file at fault (`LOCK`, `tmp`, `actions.log`); a store that is a file
//! or is not writable exits 2; a read-only store still serves `status`, `show`, `explain`
//! and a `run --dry-run` that writes nothing; a corrupt action-log frame is named (node and
//! byte offset), and `cache verify` says "all intact" only when it exits 0.
use crate::common;
use common::{Env, set};
use std::process::{Command, Stdio};

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "hello" }

[[node]]
path = "b"
stage = "fold"
inputs = { in = "a" }
"#;

fn stderr_of(env: &Env, args: &[&str]) -> (i32, String) {
    let out = env.dag(args).output().unwrap();
    (
        out.status.code().unwrap(),
        String::from_utf8_lossy(&out.stderr).to_string(),
    )
}

#[test]
fn store_errors_name_the_file() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a", "b"]));
    let g = env.graph.to_str().unwrap();
    for (name, make_dir) in [("LOCK", true), ("tmp", false), ("actions.log", true)] {
        let p = env.store.join(name);
        let saved = env.dir.path().join(format!("saved-{name}"));
        std::fs::rename(&p, &saved).unwrap();
        if make_dir {
            std::fs::create_dir(&p).unwrap();
        } else {
            std::fs::write(&p, "x").unwrap();
        }
        let (code, err) = stderr_of(&env, &["run", g, "-q"]);
        assert_ne!(code, 0, "{name}: {err}");
        assert!(
            err.contains(&env.store.join(name).display().to_string()),
            "{name}: {err}"
        );
        if make_dir {
            std::fs::remove_dir(&p).unwrap();
        } else {
            std::fs::remove_file(&p).unwrap();
        }
        std::fs::rename(&saved, &p).unwrap();
    }
    assert!(env.run_ok().is_empty());

    // A store that is a file: exit 2, for writers and readers.
    let file = env.dir.path().join("afile");
    std::fs::write(&file, "x").unwrap();
    let f = file.to_str().unwrap();
    for args in [
        vec!["run", g, "--store", f],
        vec!["status", g, "--store", f],
    ] {
        let (code, err) = stderr_of(&env, &args);
        assert_eq!(code, 2, "{args:?}: {err}");
        assert!(err.contains("is not a directory"), "{err}");
    }
}

#[test]
fn corrupt_frame_is_named_and_verify_says_intact_only_with_exit_0() {
    let env = Env::new(GRAPH);
    assert_eq!(env.run_ok(), set(&["a", "b"]));
    let log = std::fs::read(env.actions_log()).unwrap();
    // Flip a byte of `a`'s record (its stage name) in the first frame, leaving its path
    // readable; `b`'s frame after it is intact.
    let at = log.windows(4).position(|w| w == b"text").unwrap();
    assert_eq!(&log[..4], b"DAGA");
    common::flip_byte(&env.actions_log(), at);
    let frame_at = 0;
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(1), "{text}");
    assert!(
        text.contains(&format!("corrupt frame of node `a` at byte {frame_at}")),
        "{text}"
    );
    assert!(!text.contains("all intact"), "{text}");
    // verify, a writer, repaired the log: the next verify is clean and b reruns once.
    let out = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&out.stdout);
    assert_eq!(out.status.code(), Some(0), "{text}");
    assert!(text.contains("all intact"), "{text}");
    // a reruns, reproduces its bytes, and b is cut off.
    assert_eq!(env.run_ok(), set(&["a"]));
    assert!(env.run_ok().is_empty());
}

fn sh(args: &[&str]) -> bool {
    Command::new(args[0])
        .args(&args[1..])
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

#[test]
fn read_only_store_still_serves_readers_and_dry_run() {
    let mut env = Env::new(GRAPH);
    let mnt = env.dir.path().join("mnt");
    std::fs::create_dir(&mnt).unwrap();
    let m = mnt.to_str().unwrap().to_string();
    if !sh(&["mount", "-t", "tmpfs", "-o", "size=4m", "tmpfs", &m]) {
        eprintln!("note: skipping the read-only store check: cannot mount a tmpfs here");
        return;
    }
    struct Unmount(String);
    impl Drop for Unmount {
        fn drop(&mut self) {
            let _ = Command::new("umount").arg(&self.0).status();
        }
    }
    let _guard = Unmount(m.clone());
    env.store = mnt.join("store");
    assert_eq!(env.run_ok(), set(&["a", "b"]));
    assert!(sh(&["mount", "-o", "remount,ro", &m]));
    let g = env.graph.to_str().unwrap();

    let (code, err) = stderr_of(&env, &["run", g, "-q"]);
    assert_eq!(code, 2, "{err}");
    assert!(
        err.contains("not writable") && err.contains("LOCK"),
        "{err}"
    );

    let st = env.status();
    assert_eq!(st["fresh"], 2, "{st:#}");
    let out = env.dag(&["show", "a"]).output().unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("hello"));
    assert_eq!(env.explain("b")["node"], "b");
    let (code, v) = common::json_of(&mut env.dag(&["run", g, "--dry-run", "--json"]));
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(v["would_run"], serde_json::json!([]), "{v:#}");
    assert_eq!(v["cached"], 2);
    // With a change, the dry run names what would run, and still writes nothing.
    env.write(&GRAPH.replace("hello", "bye"));
    let (code, v) = common::json_of(&mut env.dag(&["run", g, "--dry-run", "--json"]));
    assert_eq!(code, 0, "{v:#}");
    assert_eq!(common::paths(&v["would_run"]), set(&["a"]), "{v:#}");
    assert_eq!(common::paths(&v["pending"]), set(&["b"]), "{v:#}");
}
