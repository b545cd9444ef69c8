//! A short write to `actions.log` (a full disk) is cut back to the last good frame and stops
//! the run with an error naming the log; it never leaves frames at offsets the index does not
//! know, so nothing is recomputed in a loop. The next run (with space again) executes only
//! what was not recorded, and the store verifies intact. Shown with an injected short write
//! and with a real 2 MB tmpfs filling up (skipped with a note where mounting is not allowed).
use crate::common;
use common::Env;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// A chain with inline results, so misplaced frames would make consumers read wrong bytes.
fn chain(n: usize, text: &str) -> String {
    let mut s =
        format!("[[node]]\npath = \"c00\"\nstage = \"text\"\nparams = {{ text = \"{text}\" }}\n");
    for i in 1..n {
        s.push_str(&format!(
            "\n[[node]]\npath = \"c{i:02}\"\nstage = \"fold\"\nparams = {{ mode = \"pass\", salt = {i} }}\ninputs = {{ in = \"c{:02}\" }}\n",
            i - 1
        ));
    }
    s
}

/// Runs to completion within `limit` (else kills it and panics: the run loops).
fn run_bounded(mut c: Command, limit: Duration) -> (i32, String, String) {
    let child = c
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let pid = child.id();
    let t0 = Instant::now();
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(child.wait_with_output());
    });
    match rx.recv_timeout(limit) {
        Ok(out) => {
            let out = out.unwrap();
            (
                out.status.code().unwrap_or(-1),
                String::from_utf8_lossy(&out.stdout).to_string(),
                String::from_utf8_lossy(&out.stderr).to_string(),
            )
        }
        Err(_) => {
            let _ = Command::new("kill").args(["-9", &pid.to_string()]).status();
            panic!(
                "dag run did not finish in {:?}: it loops after a failed log write",
                t0.elapsed()
            );
        }
    }
}

#[test]
fn injected_short_write_is_cut_back_and_the_run_stops() {
    let env = Env::new(&chain(8, "x"));
    let g = env.graph.to_str().unwrap().to_string();
    let mut c = env.dag_std(&["run", &g, "--json", "-q", "-j", "1"]);
    // The 4th frame appended (c03's action) is half written, then "no space left".
    c.env("DAG_FAULT_ACTIONS_SHORT_WRITE", "4");
    let (code, out, err) = run_bounded(c, Duration::from_secs(60));
    assert_eq!(code, 1, "{out}\n{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    let failed = v["failed"].to_string();
    assert!(
        failed.contains("c03") && failed.contains("actions.log"),
        "{v:#}"
    );
    assert!(failed.contains("truncated back"), "{v:#}");
    assert_eq!(
        common::executed(&v),
        common::set(&["c00", "c01", "c02"]),
        "{v:#}"
    );
    // No torn or corrupt frame is left behind.
    let ver = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&ver.stdout);
    assert_eq!(ver.status.code(), Some(0), "{text}");
    assert!(text.contains("all intact"), "{text}");
    let rest: Vec<String> = (3..8).map(|i| format!("c{i:02}")).collect();
    let rest: Vec<&str> = rest.iter().map(|s| s.as_str()).collect();
    assert_eq!(env.run_ok(), common::set(&rest));
    assert!(env.run_ok().is_empty());
}

/// Mounts a tmpfs of `size` at `dir`; false (with a note) where that is not permitted.
fn mount_tmpfs(dir: &std::path::Path, size: &str) -> bool {
    let ok = Command::new("mount")
        .args(["-t", "tmpfs", "-o", &format!("size={size}"), "tmpfs"])
        .arg(dir)
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !ok {
        eprintln!("note: skipping the full-filesystem check: cannot mount a tmpfs here");
    }
    ok
}

struct Unmount(std::path::PathBuf);
impl Drop for Unmount {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
    }
}

#[test]
fn full_filesystem_stops_the_run_and_loses_nothing_recorded() {
    // 900 inline results of ~3.5 KB: about 3.2 MB of log, on a 2 MB file system.
    let payload = "p".repeat(3500);
    let src = format!(
        "[[node]]\npath = \"t{{i}}\"\nstage = \"text\"\nfor = {{ i = {{ range = [0, 900] }} }}\nparams = {{ text = \"{{i}}{payload}\" }}\n\n[[node]]\npath = \"f{{i}}\"\nstage = \"fold\"\nfor = {{ i = {{ range = [0, 900] }} }}\nparams = {{ mode = \"pass\" }}\ninputs = {{ in = \"t{{i}}\" }}\n"
    );
    let mut env = Env::new(&src);
    let mnt = env.dir.path().join("mnt");
    std::fs::create_dir(&mnt).unwrap();
    if !mount_tmpfs(&mnt, "2m") {
        return;
    }
    let _guard = Unmount(mnt.clone());
    env.store = mnt.join("store");
    let g = env.graph.to_str().unwrap().to_string();
    let c = env.dag_std(&["run", &g, "--json", "-q", "-j", "2"]);
    let (code, out, err) = run_bounded(c, Duration::from_secs(120));
    assert_eq!(code, 1, "{out}\n{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(v["failed"].to_string().contains("actions.log"), "{v:#}");
    let done = common::executed(&v).len();
    assert!(done > 0 && done < 1800, "{done} executed");
    // Space again: the store verifies intact and the rest runs once.
    assert!(
        Command::new("mount")
            .args(["-o", "remount,size=16m"])
            .arg(&mnt)
            .status()
            .unwrap()
            .success()
    );
    let ver = env.dag(&["cache", "verify"]).output().unwrap();
    let text = String::from_utf8_lossy(&ver.stdout);
    assert_eq!(ver.status.code(), Some(0), "{text}");
    let second = env.run_ok();
    assert_eq!(second.len() + done, 1800, "{} + {done}", second.len());
    assert!(env.run_ok().is_empty());
}
