//! Shared by the `slurm_*` tests: whether a Slurm cluster answers here (and whether one is
//! required), and a test world whose `dag` finds a logging `sbatch` wrapper first on PATH,
//! so a test counts the submissions and sees which job directories each one carried.
//!
//! Without a cluster the tests print `skipped: no cluster; run scripts/slurm-local-start`
//! and pass; with `DAG_TEST_SLURM=required` (set by `scripts/test`, which starts the local
//! cluster) a missing cluster fails them, so CI can never pass them vacuously.
use crate::common::{Env, json_of};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

/// Set to `required` to make a missing cluster a test failure.
pub const REQUIRED_VAR: &str = "DAG_TEST_SLURM";

/// The real `sbatch` when a cluster answers (`sinfo` lists a node); otherwise `None` after
/// printing why (or a panic when [`REQUIRED_VAR`] is `required`).
fn real_sbatch() -> Option<PathBuf> {
    let required = std::env::var(REQUIRED_VAR).is_ok_and(|v| v == "required");
    let which = Command::new("sh")
        .args(["-c", "command -v sbatch"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()));
    let answers = which.is_some()
        && Command::new("sinfo")
            .args(["-h", "-N", "-o", "%N"])
            .output()
            .is_ok_and(|o| o.status.success() && !o.stdout.is_empty());
    if answers {
        return which;
    }
    let why = if which.is_none() {
        "no sbatch on PATH"
    } else {
        "sinfo lists no node"
    };
    if required {
        panic!(
            "{REQUIRED_VAR}=required but no Slurm cluster here ({why}): run scripts/slurm-local-start"
        );
    }
    eprintln!("skipped: no cluster ({why}); run scripts/slurm-local-start");
    None
}

/// One Slurm test's world: an [`Env`] plus `bin/sbatch`, a wrapper that appends each call
/// (`CALL args…`) and its array's job directories (`TASK dir`) to `sbatch.log`.
pub struct Cluster {
    pub env: Env,
    bin: PathBuf,
    log: PathBuf,
}

/// One logged `sbatch` call.
#[derive(Debug)]
pub struct Call {
    pub args: String,
    /// The job directories of its tasks (`<store>/slurm/jobs/<key hex>`).
    pub job_dirs: Vec<PathBuf>,
}

impl Cluster {
    /// `None` (the test returns) when there is no cluster and none is required.
    pub fn new(graph: &str) -> Option<Cluster> {
        let real = real_sbatch()?;
        let env = Env::new(graph);
        let bin = env.dir.path().join("bin");
        std::fs::create_dir_all(&bin).unwrap();
        let log = env.dir.path().join("sbatch.log");
        let wrapper = format!(
            "#!/bin/sh\n\
             for a in \"$@\"; do last=$a; done\n\
             {{ echo \"CALL $*\"; sed 's/^/TASK /' \"$(dirname \"$last\")/tasks\"; echo END; }} >>'{log}'\n\
             exec '{real}' \"$@\"\n",
            log = log.display(),
            real = real.display()
        );
        let sb = bin.join("sbatch");
        std::fs::write(&sb, wrapper).unwrap();
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(&sb, std::fs::Permissions::from_mode(0o755)).unwrap();
        Some(Cluster { env, bin, log })
    }

    fn path_var(&self) -> String {
        format!(
            "{}:{}",
            self.bin.display(),
            std::env::var("PATH").unwrap_or_default()
        )
    }

    /// `dag ARGS` with the wrapper first on PATH.
    pub fn dag(&self, args: &[&str]) -> assert_cmd::Command {
        let mut c = self.env.dag(args);
        c.env("PATH", self.path_var());
        c
    }

    /// The same as a `std::process::Command` (to spawn and kill).
    pub fn dag_std(&self, args: &[&str]) -> std::process::Command {
        let mut c = self.env.dag_std(args);
        c.env("PATH", self.path_var());
        c
    }

    /// The `dag run` arguments of a Slurm run of the test's graph.
    pub fn run_args(&self) -> Vec<String> {
        [
            "run",
            self.env.graph.to_str().unwrap(),
            "--json",
            "-q",
            "--executor",
            "slurm",
            "--slurm-poll-ms",
            "200",
            "--slurm-grace-s",
            "5",
        ]
        .map(String::from)
        .to_vec()
    }

    /// Starts `dag run --executor slurm --json` in the background (output piped).
    pub fn spawn_head(&self) -> std::process::Child {
        let args = self.run_args();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        self.dag_std(&args)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawn dag run")
    }

    /// Waits for `sbatch` call `n` (from 0) to be made and its array to be running (its job
    /// id recorded, `squeue` saying RUNNING); its job directories and array id.
    pub fn running_array(&self, n: usize) -> (Vec<PathBuf>, u64) {
        let dirs = wait_for(90, &format!("sbatch call {n}"), || {
            self.calls().get(n).map(|call| call.job_dirs.clone())
        });
        let id = wait_for(30, "the array's job id", || array_id(&dirs[0]));
        wait_for(60, "the array to run", || {
            squeue_state(id).filter(|s| s.contains("RUNNING"))
        });
        (dirs, id)
    }

    /// `dag run --executor slurm --json`: (exit code, JSON).
    pub fn run(&self) -> (i32, Value) {
        let args = self.run_args();
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        json_of(&mut self.dag(&args))
    }

    /// Every `sbatch` call so far (whose log entry is complete).
    pub fn calls(&self) -> Vec<Call> {
        let text = std::fs::read_to_string(&self.log).unwrap_or_default();
        let mut calls: Vec<Call> = Vec::new();
        let mut open: Option<Call> = None;
        for line in text.lines() {
            if let Some(a) = line.strip_prefix("CALL ") {
                open = Some(Call {
                    args: a.to_string(),
                    job_dirs: Vec::new(),
                });
            } else if let Some(d) = line.strip_prefix("TASK ") {
                let call = open.as_mut().expect("TASK before CALL");
                call.job_dirs.push(PathBuf::from(d));
            } else if line == "END" {
                calls.extend(open.take());
            }
        }
        calls
    }

    /// The key (hex) of a node's current result, from `explain`.
    pub fn key_of(&self, node: &str) -> String {
        self.env.explain(node)["key"]
            .as_str()
            .unwrap_or_else(|| panic!("no key for {node}"))
            .to_string()
    }

    /// The store's Slurm job directories.
    pub fn jobs_dir(&self) -> PathBuf {
        self.env.store.join("slurm").join("jobs")
    }
}

/// The Slurm array id a job directory's task was submitted as (its `array` pointer and the
/// array's `jobid` file), once known.
pub fn array_id(job_dir: &Path) -> Option<u64> {
    let ptr = std::fs::read_to_string(job_dir.join("array")).ok()?;
    let array_dir = PathBuf::from(ptr.lines().next()?);
    std::fs::read_to_string(array_dir.join("jobid"))
        .ok()?
        .trim()
        .parse()
        .ok()
}

/// `squeue`'s state of a job (`RUNNING`, …), or `None` when it lists none.
pub fn squeue_state(id: u64) -> Option<String> {
    let out = Command::new("squeue")
        .args(["-h", "-t", "all", "-j", &id.to_string(), "-o", "%T"])
        .output()
        .ok()?;
    let s = String::from_utf8_lossy(&out.stdout).trim().to_string();
    (!s.is_empty()).then_some(s)
}

/// Polls `f` every 50 ms until it gives `Some`, failing the test after `secs` seconds.
pub fn wait_for<T>(secs: u64, what: &str, mut f: impl FnMut() -> Option<T>) -> T {
    let t0 = Instant::now();
    loop {
        if let Some(x) = f() {
            return x;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(secs),
            "gave up after {secs} s waiting for {what}"
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}
