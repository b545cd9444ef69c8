//! The Slurm commands the executor runs: `sbatch --parsable`, one poll per interval
//! (`sacct` where accounting works, `squeue` otherwise), `scancel`, and the parsing of their
//! output. Each command is found on `PATH`.
use std::collections::HashMap;
use std::fmt;
use std::io;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

/// A Slurm command that could not be run or did not do what was asked.
#[derive(Debug, thiserror::Error)]
pub enum SlurmError {
    #[error(
        "cannot run `{cmd}`: {source} (is Slurm installed and on PATH? scripts/slurm-local-start starts a one-node cluster here)"
    )]
    Spawn { cmd: String, source: io::Error },
    #[error("`{cmd}` failed ({status}): {stderr}")]
    Failed {
        cmd: String,
        status: String,
        stderr: String,
    },
    #[error("`{cmd}` printed {out:?}, not a job id")]
    BadJobId { cmd: String, out: String },
    #[error("{path}: {source}")]
    Io { path: PathBuf, source: io::Error },
    #[error(transparent)]
    JobDir(#[from] crate::engine::exec::worker::JobDirError),
}

/// One array task: `ARRAY_TASK` as Slurm prints it (`1234_7`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct TaskId {
    pub array: u64,
    pub index: u32,
}

impl fmt::Display for TaskId {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}_{}", self.array, self.index)
    }
}

/// What a poll says of one task.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum State {
    /// Pending, running, completing, suspended, requeued…: keep waiting.
    Active,
    /// `COMPLETED`: the worker exited 0, so its result file must exist.
    Completed,
    /// `FAILED`: the worker exited non-zero; it normally wrote a result (the stage's error).
    Failed,
    /// Killed from outside (`CANCELLED`, `TIMEOUT`, `OUT_OF_MEMORY`, `NODE_FAIL`,
    /// `PREEMPTED`, `BOOT_FAIL`, `DEADLINE`): no result is coming. Holds the state's name.
    Killed(String),
}

impl State {
    /// Classifies a state name as `squeue %T` or `sacct State` prints it (`CANCELLED by 0`
    /// counts as `CANCELLED`). A state this table does not know is taken as still active:
    /// a task whose result appears is collected anyway, and one that vanishes is caught by
    /// the grace period.
    pub fn of(s: &str) -> State {
        let name = s
            .split_whitespace()
            .next()
            .unwrap_or("")
            .trim_end_matches('+');
        match name {
            "COMPLETED" => State::Completed,
            "FAILED" => State::Failed,
            "CANCELLED" | "TIMEOUT" | "OUT_OF_MEMORY" | "NODE_FAIL" | "PREEMPTED" | "BOOT_FAIL"
            | "DEADLINE" | "REVOKED" => State::Killed(name.to_string()),
            _ => State::Active,
        }
    }
}

fn run(cmd: &mut Command) -> Result<String, SlurmError> {
    let shown = shown(cmd);
    let out = cmd
        .stdin(Stdio::null())
        .output()
        .map_err(|source| SlurmError::Spawn {
            cmd: shown.clone(),
            source,
        })?;
    if !out.status.success() {
        return Err(SlurmError::Failed {
            cmd: shown,
            status: out.status.to_string(),
            stderr: String::from_utf8_lossy(&out.stderr).trim().to_string(),
        });
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The command line, for messages (long argument lists cut short).
fn shown(cmd: &Command) -> String {
    let mut s = cmd.get_program().to_string_lossy().into_owned();
    for (i, a) in cmd.get_args().enumerate() {
        if i == 12 {
            s.push_str(" …");
            break;
        }
        s.push(' ');
        s.push_str(&a.to_string_lossy());
    }
    s
}

/// `sbatch --parsable ARGS SCRIPT`: the array's job id.
pub fn sbatch(args: &[String], script: &Path) -> Result<u64, SlurmError> {
    let mut cmd = Command::new("sbatch");
    cmd.arg("--parsable").args(args).arg(script);
    let out = run(&mut cmd)?;
    // `--parsable` prints `jobid` or `jobid;cluster`.
    let first = out.trim().split(';').next().unwrap_or("");
    first.parse().map_err(|_| SlurmError::BadJobId {
        cmd: shown(&cmd),
        out: out.trim().to_string(),
    })
}

/// `scancel ID…` (one command for all of them).
pub fn scancel(arrays: &[u64]) -> Result<(), SlurmError> {
    if arrays.is_empty() {
        return Ok(());
    }
    let mut cmd = Command::new("scancel");
    cmd.args(arrays.iter().map(|a| a.to_string()));
    run(&mut cmd).map(|_| ())
}

/// Whether `sacct` answers (accounting through slurmdbd is configured); asked once.
pub fn sacct_works() -> bool {
    Command::new("sacct")
        .args(["-n", "-X", "-P", "-o", "JobID", "-j", "1"])
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map(|s| s.success())
        .unwrap_or(false)
}

/// How the executor polls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Poller {
    /// `sacct -n -X -P -o JobID,State -j ARRAYS`.
    Sacct,
    /// `squeue -h -r -t all --name NAME -o %F|%K|%T`: every task of this store's jobs still
    /// in the controller's memory, finished ones included (for `MinJobAge`, 300 s by
    /// default); a task gone from it is judged by its result file.
    Squeue,
}

impl Poller {
    /// Detects once whether accounting works.
    pub fn detect() -> Poller {
        if sacct_works() {
            Poller::Sacct
        } else {
            Poller::Squeue
        }
    }

    /// One poll for all the jobs: task -> state.
    pub fn poll(self, name: &str, arrays: &[u64]) -> Result<HashMap<TaskId, State>, SlurmError> {
        match self {
            Poller::Squeue => {
                let out = run(Command::new("squeue")
                    .args(["-h", "-r", "-t", "all", "--name", name, "-o", "%F|%K|%T"]))?;
                Ok(parse_squeue(&out))
            }
            Poller::Sacct => {
                if arrays.is_empty() {
                    return Ok(HashMap::new());
                }
                let ids: Vec<String> = arrays.iter().map(|a| a.to_string()).collect();
                let out = run(Command::new("sacct").args([
                    "-n",
                    "-X",
                    "-P",
                    "-o",
                    "JobID,State",
                    "-j",
                    &ids.join(","),
                ]))?;
                Ok(parse_sacct(&out))
            }
        }
    }
}

/// Lines `ARRAY|TASK|STATE` (`squeue -r -o %F|%K|%T`).
pub fn parse_squeue(out: &str) -> HashMap<TaskId, State> {
    let mut m = HashMap::new();
    for line in out.lines() {
        let mut f = line.trim().split('|');
        let (Some(a), Some(k), Some(s)) = (f.next(), f.next(), f.next()) else {
            continue;
        };
        if let (Ok(array), Ok(index)) = (a.parse(), k.parse()) {
            m.insert(TaskId { array, index }, State::of(s));
        }
    }
    m
}

/// Lines `JOBID|STATE` of `sacct -X -P`, where JOBID is `123_4` for a task or
/// `123_[5-9,12%4]` for tasks still pending as one record.
pub fn parse_sacct(out: &str) -> HashMap<TaskId, State> {
    let mut m = HashMap::new();
    for line in out.lines() {
        let Some((id, state)) = line.trim().split_once('|') else {
            continue;
        };
        let Some((a, tasks)) = id.split_once('_') else {
            continue;
        };
        let Ok(array) = a.parse::<u64>() else {
            continue;
        };
        let st = State::of(state);
        for index in expand(tasks) {
            m.insert(TaskId { array, index }, st.clone());
        }
    }
    m
}

/// `7`, or `[5-9,12%4]` (the `%N` throttle ignored) -> the indices.
fn expand(tasks: &str) -> Vec<u32> {
    let inner = tasks.trim_start_matches('[').trim_end_matches(']');
    let inner = inner.split('%').next().unwrap_or("");
    let mut v = Vec::new();
    for part in inner.split(',') {
        match part.split_once('-') {
            Some((lo, hi)) => {
                if let (Ok(lo), Ok(hi)) = (lo.parse::<u32>(), hi.parse::<u32>()) {
                    v.extend(lo..=hi);
                }
            }
            None => v.extend(part.parse::<u32>().ok()),
        }
    }
    v
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn squeue_lines_become_task_states() {
        let m = parse_squeue("12|0|COMPLETED\n12|1|RUNNING\n12|2|CANCELLED\nbad line\n");
        assert_eq!(m.len(), 3);
        let t = |index| TaskId { array: 12, index };
        assert_eq!(m[&t(0)], State::Completed);
        assert_eq!(m[&t(1)], State::Active);
        assert_eq!(m[&t(2)], State::Killed("CANCELLED".into()));
    }

    #[test]
    fn sacct_expands_pending_ranges_and_reads_cancelled_by() {
        let m =
            parse_sacct("7_0|CANCELLED by 0\n7_[1-3,5%2]|PENDING\n7_4|OUT_OF_MEMORY\n8|FAILED\n");
        let t = |index| TaskId { array: 7, index };
        assert_eq!(m[&t(0)], State::Killed("CANCELLED".into()));
        for i in [1, 2, 3, 5] {
            assert_eq!(m[&t(i)], State::Active, "task {i}");
        }
        assert_eq!(m[&t(4)], State::Killed("OUT_OF_MEMORY".into()));
        assert_eq!(m.len(), 6, "a job that is not an array task is not ours");
    }

    #[test]
    fn every_failure_state_is_terminal() {
        for s in [
            "CANCELLED",
            "TIMEOUT",
            "OUT_OF_MEMORY",
            "NODE_FAIL",
            "PREEMPTED",
            "BOOT_FAIL",
        ] {
            assert_eq!(State::of(s), State::Killed(s.into()));
        }
        assert_eq!(State::of("FAILED"), State::Failed);
        assert_eq!(State::of("PENDING"), State::Active);
        assert_eq!(State::of("COMPLETING"), State::Active);
    }
}
