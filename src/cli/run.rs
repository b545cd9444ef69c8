//! `dag run`: load and validate the graph, lock the store, run, write the run record.
use super::args::{ExecutorKind, RunArgs, SlurmArgs};
use super::output::{emit, emit_json};
use super::{CliError, exit};
use crate::engine::dirty::{DirtyReason, render};
use crate::engine::exec::slurm::{SlurmConfig, SlurmExecutor};
use crate::engine::exec::{Executor, LocalExecutor, ProcessExecutor};
use crate::engine::resources::Resources;
use crate::engine::schedule::{Observer, Outcome, RunOptions, run_with};
use crate::engine::{Graph, Store};
use crate::stages::artifacts::StudyTable;
use crate::stages::table::Summary;
use crate::stages::typed::Artifact;
use crate::stages::verdict::FlagKind;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::atomic::AtomicBool;

static CANCEL: AtomicBool = AtomicBool::new(false);

/// Progress bar plus `-v` lines, printed through the bar so they do not tear it.
struct Progress {
    bar: ProgressBar,
    verbose: bool,
}

impl Observer for Progress {
    fn planned(&self, total: usize) {
        self.bar.set_length(total as u64);
    }
    fn cached(&self, _: &str) {
        self.bar.inc(1);
    }
    fn started(&self, path: &str, why: &[DirtyReason]) {
        if self.verbose {
            self.bar.println(format!("run   {path}: {}", render(why)));
        }
        self.bar.set_message(path.to_string());
    }
    fn finished(&self, path: &str, outcome: &Outcome) {
        self.bar.inc(1);
        if let Outcome::Failed { error, log_tail } = outcome {
            let mut msg = format!("FAIL  {path}: {error}");
            if let Some(t) = log_tail.as_ref().filter(|t| !t.is_empty()) {
                msg.push_str("\n      log tail:\n");
                for l in t.lines() {
                    msg.push_str("      | ");
                    msg.push_str(l);
                    msg.push('\n');
                }
            }
            self.bar.println(msg.trim_end());
        }
    }
    fn retrying(&self, path: &str, attempt: u32, error: &str) {
        self.bar
            .println(format!("RETRY {path} (attempt {attempt}): {error}"));
    }
}

/// Most parallel jobs one run starts (a typo such as `-j 100000` would otherwise spawn
/// that many threads or processes).
pub const MAX_JOBS: usize = 256;

/// For each study-table node with a result (fresh or cached): what the study came to and
/// the commands that show it.
fn study_summary(graph: &Graph, store: &Store) -> String {
    let mut s = String::new();
    for n in graph
        .nodes
        .iter()
        .filter(|n| n.stage.name() == "study-table")
    {
        let Ok((_, outs)) = super::show::outputs_of(store, &n.path) else {
            continue;
        };
        let Some(t) = outs.first().and_then(|(_, b)| StudyTable::decode(b).ok()) else {
            continue;
        };
        let sum = Summary::of(&t);
        // the furthest step of the first design that got there
        let example = t
            .rows
            .iter()
            .find(|r| r.metrics.is_some())
            .map(|r| format!("design-{:04}/metrics-{}", r.design, r.lap_anchor))
            .or_else(|| {
                t.rows
                    .iter()
                    .find(|r| r.routed == "routed")
                    .map(|r| format!("design-{:04}/route-{}", r.design, r.lap_anchor))
            })
            .or_else(|| {
                t.rows
                    .iter()
                    .find(|r| r.settled.is_some())
                    .map(|r| format!("design-{:04}/settle", r.design))
            })
            .or_else(|| {
                t.rows
                    .iter()
                    .find(|r| r.position == "placed")
                    .map(|r| format!("design-{:04}/position", r.design))
            })
            .unwrap_or_else(|| n.path.clone());
        let per = if sum.variants > 0 {
            "one row per design and lap-anchor variant"
        } else {
            "one row per design"
        };
        let store_arg = if store.root == std::path::Path::new("cache") {
            String::new()
        } else {
            format!(" --store {}", store.root.display())
        };
        let files = if sum.crashes > 0 {
            format!(
                "CSV, {per}; metrics.csv, metrics-summary.txt and metrics.<metric>.svg against every parameter"
            )
        } else {
            format!("CSV, {per}")
        };
        let crash_pictures = t
            .rows
            .iter()
            .find(|r| r.metrics.is_some())
            .map(|r| {
                format!(
                    "         dag export design-{:04}/crash-{}{store_arg} --to results/   (kinematics every 20 ms, time histories, channels CSV, LS-DYNA deck)\n",
                    r.design, r.lap_anchor
                )
            })
            .unwrap_or_default();
        s.push_str(&format!(
            "{}: {}\nresults: dag export {}{store_arg} --to results/   ({files})\n{crash_pictures}         dag explain {example}{store_arg}   (where its numbers came from)\n",
            n.path,
            sum.line(),
            n.path,
        ));
    }
    s
}

/// The Slurm executor for `--executor slurm`, its defaults checked as graph resources are.
fn slurm_executor(a: &SlurmArgs, store: &Store) -> Result<SlurmExecutor, CliError> {
    let exe = std::env::current_exe()
        .map_err(|e| anyhow::anyhow!("cannot find the dag binary to run workers: {e}"))?;
    let mut cfg = SlurmConfig::new(exe);
    cfg.defaults = Resources {
        partition: a.slurm_partition.clone(),
        account: a.slurm_account.clone(),
        time: a.slurm_time.clone(),
        cpus: a.slurm_cpus,
        memory_mb: a.slurm_mem_mb,
        slurm_flags: a.slurm_flag.clone(),
        timeout_ms: None,
        retries: None,
    };
    if let Err((field, why)) = cfg.defaults.validate() {
        let flag = match field.as_str() {
            "memory_mb" => "slurm-mem-mb".to_string(),
            f => format!("slurm-{f}"),
        };
        return Err(CliError::Usage(format!("--{flag}: {why}")));
    }
    cfg.poll = std::time::Duration::from_millis(a.slurm_poll_ms.max(10));
    cfg.grace = std::time::Duration::from_secs(a.slurm_grace_s);
    Ok(SlurmExecutor::new(store, cfg).map_err(|e| anyhow::anyhow!("--executor slurm: {e}"))?)
}

pub fn run(a: RunArgs) -> Result<i32, CliError> {
    if a.dry_run {
        return super::status::dry_run(&a.graph, &a.store.store, a.json, a.verbose);
    }
    // A store that does not exist yet is created only once the graph file is accepted.
    let (graph, mut store) = if a.store.store.is_dir() {
        let (root, no_wait, durable) = (a.store.store.clone(), a.no_wait, !a.no_fsync);
        super::graph_and_store(&a.graph, move || {
            Store::open_writer(&root, no_wait, durable)
        })?
    } else {
        let graph = Graph::load(&a.graph, &crate::stages::registry())?;
        let store = Store::open_writer(&a.store.store, a.no_wait, !a.no_fsync)?;
        (graph, store)
    };
    for w in &store.actions.load_warnings {
        eprintln!("dag: warning: {w}");
    }
    super::signals::install(
        &CANCEL,
        "interrupted: nothing new starts, running commands are killed (their process groups), \
         other running nodes finish and are kept; signal again to exit at once",
    );
    let show_bar = !a.quiet && !a.json && std::io::stderr().is_terminal();
    let bar = ProgressBar::with_draw_target(
        Some(0),
        if show_bar {
            ProgressDrawTarget::stderr()
        } else {
            ProgressDrawTarget::hidden()
        },
    );
    bar.set_style(
        ProgressStyle::with_template("{elapsed_precise} [{bar:30}] {pos}/{len} {wide_msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    let obs = Progress {
        bar,
        verbose: a.verbose && !a.json,
    };
    let mut opts = RunOptions {
        force: a.force.clone(),
        ..RunOptions::default()
    };
    if let Some(j) = a.jobs {
        opts.jobs = j.max(1);
        if opts.jobs > MAX_JOBS {
            eprintln!("dag: warning: --jobs {j} is capped to {MAX_JOBS}");
            opts.jobs = MAX_JOBS;
        }
    }
    // Stage scratch dirs live outside the store (a command cannot `rm -rf` its way into it).
    let scratch = crate::engine::exec::scratch_root().map_err(|e| {
        anyhow::anyhow!(
            "cannot create a scratch dir in {}: {e}",
            std::env::temp_dir().display()
        )
    })?;
    let mut exec: Box<dyn Executor> = match a.executor {
        ExecutorKind::Local => Box::new(LocalExecutor::new(
            opts.jobs,
            store.blobs.clone(),
            scratch.path().to_path_buf(),
        )),
        ExecutorKind::Process => {
            let exe = std::env::current_exe()
                .map_err(|e| anyhow::anyhow!("cannot find the dag binary to run workers: {e}"))?;
            let exec = ProcessExecutor::new(opts.jobs, &store, exe)
                .map_err(|e| anyhow::anyhow!("{}: {e}", store.root.display()))?;
            Box::new(exec)
        }
        ExecutorKind::Slurm => Box::new(slurm_executor(&a.slurm, &store)?),
    };
    let report = run_with(&graph, &mut store, &opts, &CANCEL, &obs, &mut *exec);
    let submissions = exec.submissions();
    drop(exec);
    obs.bar.finish_and_clear();
    let rec = &report.record;
    if let Err(e) = store.put_run(rec) {
        eprintln!("dag: warning: cannot write the run record: {e}");
    }
    if a.json {
        emit_json(&serde_json::json!({
            "run_id": rec.run_id,
            "graph": rec.graph,
            "executed": rec.executed.iter().map(|e| e.path.clone()).collect::<Vec<_>>(),
            "executed_detail": rec.executed,
            "flagged": rec.executed.iter().filter(|e| !e.flags.is_empty()).map(|e| serde_json::json!({"path": e.path, "flags": e.flags})).collect::<Vec<_>>(),
            "cached": rec.cached,
            "failed": rec.failed,
            "skipped": rec.skipped,
            "not_run": rec.not_run,
            "interrupted": rec.interrupted,
            "elapsed_ms": rec.elapsed_ms,
            "submissions": submissions,
        }));
    } else {
        let mut s = String::new();
        if a.verbose && !show_bar {
            for e in &rec.executed {
                s.push_str(&format!("run   {}: {}\n", e.path, e.why.join("; ")));
            }
        }
        if !show_bar {
            for f in &rec.failed {
                s.push_str(&format!("FAIL  {}: {}\n", f.path, f.error));
                if let Some(t) = f.log_tail.as_ref().filter(|t| !t.is_empty()) {
                    for l in t.lines() {
                        s.push_str(&format!("      | {l}\n"));
                    }
                }
            }
        }
        let mut passed_on = 0usize;
        for e in rec.executed.iter().filter(|e| !e.flags.is_empty()) {
            for f in &e.flags {
                match FlagKind::of(f) {
                    FlagKind::Rejected => s.push_str(&format!("reject {}: {f}\n", e.path)),
                    FlagKind::Warning => s.push_str(&format!("warn   {}: {f}\n", e.path)),
                    FlagKind::PassedOn => {}
                }
            }
            if e.flags
                .iter()
                .any(|f| FlagKind::of(f) == FlagKind::PassedOn)
            {
                passed_on += 1;
            }
        }
        for p in rec.skipped.iter().take(20) {
            s.push_str(&format!("skip  {p} (an upstream node failed)\n"));
        }
        if rec.skipped.len() > 20 {
            s.push_str(&format!("skip  ... and {} more\n", rec.skipped.len() - 20));
        }
        s.push_str(&format!(
            "{}: {} executed{}, {} cached, {} failed, {} skipped{} in {:.1} ms (run {})\n",
            graph.name,
            rec.executed.len() - passed_on,
            if passed_on > 0 {
                format!(" (+{passed_on} not run: their design was rejected upstream)")
            } else {
                String::new()
            },
            rec.cached,
            rec.failed.len(),
            rec.skipped.len(),
            if rec.interrupted {
                format!(", {} not run (interrupted)", rec.not_run.len())
            } else {
                String::new()
            },
            rec.elapsed_ms,
            rec.run_id
        ));
        if let Some(n) = &submissions {
            s.push_str(&format!(
                "submitted {} jobs in {} batches; adopted {} finished and {} running jobs of an earlier run\n",
                n.tasks, n.batches, n.adopted_results, n.adopted_running
            ));
        }
        s.push_str(&study_summary(&graph, &store));
        emit(&s);
    }
    let code = if rec.interrupted {
        super::signals::exit_code()
    } else if !rec.failed.is_empty() {
        exit::FAILED
    } else {
        exit::OK
    };
    super::skip_drop((graph, store, report));
    Ok(code)
}
