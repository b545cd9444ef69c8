//! Where the Slurm executor keeps its files, under `<store>/slurm/` (not `tmp/`, which a
//! writer opening the store sweeps: a restarted head must find what its jobs finished).
//!
//! ```text
//! slurm/jobs/<key hex>/job         the job file (worker protocol), written before sbatch
//! slurm/jobs/<key hex>/array       "<array dir>\n<task index>\n": which array runs it
//! slurm/jobs/<key hex>/result      written by the worker as its last act
//! slurm/jobs/<key hex>/worker.log  the worker's stdout and stderr
//! slurm/arrays/<tag>/tasks         one job directory per line; task i runs line i+1
//! slurm/arrays/<tag>/run.sh        the batch script
//! slurm/arrays/<tag>/jobid         the array's Slurm job id, written once sbatch returns
//! slurm/arrays/<tag>/<i>.out       Slurm's own output of task i (its kill messages)
//! ```
//! A job directory is named by the node's key, so a restarted head finds the work of a key
//! wherever it stood: a result to adopt, or a task still queued or running to wait for.
use super::commands::{SlurmError, TaskId};
use crate::engine::digest::Digest;
use crate::engine::store::atomic::write_atomic;
use std::path::{Path, PathBuf};

/// The executor's directory inside a store.
pub const SLURM_DIR: &str = "slurm";
const ARRAY_FILE: &str = "array";
const TASKS_FILE: &str = "tasks";
const SCRIPT_FILE: &str = "run.sh";
const JOBID_FILE: &str = "jobid";

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> SlurmError + '_ {
    move |source| SlurmError::Io {
        path: path.to_path_buf(),
        source,
    }
}

/// The directories of one store's Slurm work.
#[derive(Debug, Clone)]
pub struct Layout {
    pub root: PathBuf,
}

impl Layout {
    pub fn new(store: &Path) -> Layout {
        Layout {
            root: store.join(SLURM_DIR),
        }
    }

    /// The job directory of a key.
    pub fn job_dir(&self, key: &Digest) -> PathBuf {
        self.root.join("jobs").join(key.hex())
    }

    /// A new array directory.
    pub fn new_array_dir(&self, tag: &str) -> Result<PathBuf, SlurmError> {
        let d = self.root.join("arrays").join(tag);
        std::fs::create_dir_all(&d).map_err(io(&d))?;
        Ok(d)
    }

    /// Array directories no job directory points at any more (their tasks are all
    /// delivered), to remove at the end of a run.
    pub fn orphan_arrays(&self) -> Vec<PathBuf> {
        let mut used = std::collections::HashSet::new();
        if let Ok(rd) = std::fs::read_dir(self.root.join("jobs")) {
            for e in rd.flatten() {
                if let Some((dir, _)) = read_pointer(&e.path()) {
                    used.insert(dir);
                }
            }
        }
        let Ok(rd) = std::fs::read_dir(self.root.join("arrays")) else {
            return Vec::new();
        };
        rd.flatten()
            .map(|e| e.path())
            .filter(|p| !used.contains(p))
            .collect()
    }
}

/// Writes the job directory's pointer to its array task.
pub fn write_pointer(job_dir: &Path, array_dir: &Path, index: u32) -> Result<(), SlurmError> {
    let p = job_dir.join(ARRAY_FILE);
    let text = format!("{}\n{index}\n", array_dir.display());
    write_atomic(job_dir, &p, text.as_bytes(), false).map_err(io(&p))
}

/// The array directory and task index a job directory points at.
pub fn read_pointer(job_dir: &Path) -> Option<(PathBuf, u32)> {
    let text = std::fs::read_to_string(job_dir.join(ARRAY_FILE)).ok()?;
    let mut l = text.lines();
    let dir = PathBuf::from(l.next()?);
    let index = l.next()?.trim().parse().ok()?;
    Some((dir, index))
}

/// The Slurm task a job directory's work was submitted as, once its array's sbatch
/// returned; `None` when it was never submitted (or the head died before recording it).
pub fn submitted_task(job_dir: &Path) -> Option<(TaskId, PathBuf)> {
    let (dir, index) = read_pointer(job_dir)?;
    let array = std::fs::read_to_string(dir.join(JOBID_FILE))
        .ok()?
        .trim()
        .parse()
        .ok()?;
    Some((TaskId { array, index }, dir))
}

/// Records an array's Slurm job id.
pub fn write_jobid(array_dir: &Path, id: u64) -> Result<(), SlurmError> {
    let p = array_dir.join(JOBID_FILE);
    write_atomic(array_dir, &p, format!("{id}\n").as_bytes(), false).map_err(io(&p))
}

/// Slurm's output file of task `index` (`--output=<dir>/%a.out`).
pub fn task_out(array_dir: &Path, index: u32) -> PathBuf {
    array_dir.join(format!("{index}.out"))
}

/// `'…'` for sh, quotes inside escaped.
fn sh_quote(p: &Path) -> String {
    format!("'{}'", p.display().to_string().replace('\'', r"'\''"))
}

/// Writes the task list and the batch script of an array; returns the script's path.
/// Task `$SLURM_ARRAY_TASK_ID` runs `EXE worker` on line `ID+1` of the list, its output
/// going to that job directory's `worker.log`.
pub fn write_array(
    array_dir: &Path,
    exe: &Path,
    job_dirs: &[PathBuf],
) -> Result<PathBuf, SlurmError> {
    let mut list = String::new();
    for d in job_dirs {
        list.push_str(&d.display().to_string());
        list.push('\n');
    }
    let tasks = array_dir.join(TASKS_FILE);
    write_atomic(array_dir, &tasks, list.as_bytes(), false).map_err(io(&tasks))?;
    let script = format!(
        "#!/bin/sh\n\
         # Written by dag (Slurm executor): array task N runs the job directory on line N+1.\n\
         dir=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" {tasks})\n\
         if [ -z \"$dir\" ]; then echo \"dag: no job directory for task $SLURM_ARRAY_TASK_ID\" >&2; exit 3; fi\n\
         exec {exe} worker \"$dir\" >\"$dir/worker.log\" 2>&1\n",
        tasks = sh_quote(&tasks),
        exe = sh_quote(exe),
    );
    let path = array_dir.join(SCRIPT_FILE);
    write_atomic(array_dir, &path, script.as_bytes(), false).map_err(io(&path))?;
    Ok(path)
}
