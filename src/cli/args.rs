//! Command-line arguments (clap derive).
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser)]
#[command(
    name = "dag",
    version,
    about = "Content-hashed DAG runner for parametric booster-seat crash studies"
)]
pub struct Cli {
    #[command(subcommand)]
    pub cmd: Cmd,
}

#[derive(Subcommand)]
pub enum Cmd {
    /// Run a graph: cache hits are reused, dirty nodes run in parallel.
    Run(RunArgs),
    /// What is fresh and what would run and why, without running.
    Status(StatusArgs),
    /// Where a node's result came from: record, why it ran, inputs, the chain to the roots.
    Explain(ExplainArgs),
    /// Print the graph as Graphviz dot or Mermaid.
    Graph(GraphArgs),
    /// Print a node's output artifact(s).
    Show(ShowArgs),
    /// Write a node's exchange files (keyword decks, VTK, CSV, SVG).
    Export(ExportArgs),
    /// Drop superseded action records and unreferenced blobs.
    Gc(GcArgs),
    /// Store maintenance: verify, stats, export and import of cache packs.
    Cache(CacheArgs),
    /// Compare the study table's metrics with a committed baseline, within tolerances;
    /// say what moved and why (exit 1 if anything regressed).
    Regress(RegressArgs),
    /// List the stage kinds graph files may use.
    Stages,
    /// Run one job directory written by a process or cluster executor (not for humans).
    #[command(hide = true)]
    Worker(WorkerArgs),
}

/// Where `dag run` executes dirty nodes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum ExecutorKind {
    /// Worker threads in this process.
    Local,
    /// One child `dag worker` process per node (the job-directory protocol).
    Process,
    /// Slurm job arrays, one task (`dag worker`) per node; the store must be on a
    /// filesystem the compute nodes share. See the `--slurm-*` options.
    Slurm,
}

/// Defaults for `--executor slurm`; a node's graph-file `resources` override them. None of
/// them is in any key.
#[derive(Args, Clone, Debug)]
#[command(next_help_heading = "Slurm (--executor slurm)")]
pub struct SlurmArgs {
    /// Partition (`sbatch --partition`) for nodes whose resources name none.
    #[arg(long, value_name = "NAME")]
    pub slurm_partition: Option<String>,
    /// Account (`sbatch --account`).
    #[arg(long, value_name = "NAME")]
    pub slurm_account: Option<String>,
    /// Time limit (`sbatch --time`, e.g. 04:00:00) for nodes without `time` or `timeout_s`.
    #[arg(long, value_name = "TIME")]
    pub slurm_time: Option<String>,
    /// CPUs per task (`sbatch --cpus-per-task`).
    #[arg(long, value_name = "N")]
    pub slurm_cpus: Option<u32>,
    /// Memory per task in MB (`sbatch --mem`).
    #[arg(long, value_name = "MB")]
    pub slurm_mem_mb: Option<u64>,
    /// An extra `sbatch` flag, verbatim (repeatable), e.g. --slurm-flag=--qos=short.
    #[arg(long, value_name = "FLAG", allow_hyphen_values = true)]
    pub slurm_flag: Vec<String>,
    /// Milliseconds between polls of Slurm (one squeue or sacct for all jobs).
    #[arg(long, value_name = "MS", default_value_t = 1000)]
    pub slurm_poll_ms: u64,
    /// Seconds to keep looking for a task's result file after Slurm says it ended (NFS
    /// attribute caching can hide it for a while).
    #[arg(long, value_name = "S", default_value_t = 30)]
    pub slurm_grace_s: u64,
}

#[derive(Args)]
pub struct WorkerArgs {
    /// The job directory (holds the `job` file; receives the `result` file).
    pub job_dir: PathBuf,
}

#[derive(Args, Clone)]
pub struct StoreArg {
    /// Artifact store directory.
    #[arg(long, env = "DAG_STORE", default_value = "cache")]
    pub store: PathBuf,
}

#[derive(Args)]
pub struct RunArgs {
    pub graph: PathBuf,
    #[command(flatten)]
    pub store: StoreArg,
    /// Nodes run at once: worker threads or processes (default: the number of CPUs; Slurm
    /// decides for itself under --executor slurm).
    #[arg(short, long)]
    pub jobs: Option<usize>,
    /// Where dirty nodes run.
    #[arg(long, value_enum, default_value_t = ExecutorKind::Local)]
    pub executor: ExecutorKind,
    /// Fail at once if another dag process holds the store, instead of waiting.
    #[arg(long)]
    pub no_wait: bool,
    /// Print each executed node with its dirty reasons.
    #[arg(short, long)]
    pub verbose: bool,
    /// Print the run summary as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Rerun nodes matching this glob even when fresh (repeatable).
    #[arg(long)]
    pub force: Vec<String>,
    /// Skip fsync of blob files (faster; a power cut may lose the newest results).
    #[arg(long)]
    pub no_fsync: bool,
    /// No progress bar.
    #[arg(short, long)]
    pub quiet: bool,
    /// Plan and report what would run; write nothing (works on a read-only store).
    #[arg(long)]
    pub dry_run: bool,
    #[command(flatten)]
    pub slurm: SlurmArgs,
}

#[derive(Args)]
pub struct StatusArgs {
    pub graph: PathBuf,
    #[command(flatten)]
    pub store: StoreArg,
    #[arg(long)]
    pub json: bool,
    /// List fresh nodes too.
    #[arg(short, long)]
    pub verbose: bool,
}

#[derive(Args)]
pub struct ExplainArgs {
    /// A node path, or a key / output digest (full hex or a unique prefix of 8+ digits).
    pub target: String,
    #[command(flatten)]
    pub store: StoreArg,
    #[arg(long)]
    pub json: bool,
    /// How many levels of the upstream chain to print (default: all).
    #[arg(long)]
    pub depth: Option<usize>,
}

#[derive(Args)]
#[command(group(clap::ArgGroup::new("mode").required(true).args(["baseline", "write_baseline"])))]
pub struct RegressArgs {
    pub graph: PathBuf,
    /// The baseline `metrics.csv` to compare with (its sidecar: the same name, `.json`).
    #[arg(long)]
    pub baseline: Option<PathBuf>,
    /// Write the study's metrics as a baseline to this file, and its `.json` sidecar.
    #[arg(long)]
    pub write_baseline: Option<PathBuf>,
    /// TOML file overriding per-metric tolerances (`hic36 = { abs = 10.0, rel = 0.05 }`).
    #[arg(long, conflicts_with = "write_baseline")]
    pub tolerances: Option<PathBuf>,
    #[command(flatten)]
    pub store: StoreArg,
    #[arg(long)]
    pub json: bool,
}

#[derive(Args)]
pub struct GraphArgs {
    pub graph: PathBuf,
    #[arg(long, conflicts_with = "mermaid")]
    pub dot: bool,
    #[arg(long)]
    pub mermaid: bool,
}

#[derive(Args)]
pub struct ShowArgs {
    pub node: String,
    #[command(flatten)]
    pub store: StoreArg,
    /// Only this output.
    #[arg(long)]
    pub output: Option<String>,
}

#[derive(Args)]
pub struct ExportArgs {
    pub node: String,
    #[command(flatten)]
    pub store: StoreArg,
    /// Directory to write into (created).
    #[arg(long)]
    pub to: PathBuf,
}

#[derive(Args)]
pub struct GcArgs {
    #[command(flatten)]
    pub store: StoreArg,
    /// Only report what would be removed.
    #[arg(long)]
    pub dry_run: bool,
    /// Run records to keep (the newest), so `explain` still knows recent runs.
    #[arg(long, default_value_t = 100)]
    pub keep_runs: usize,
}

#[derive(Args)]
pub struct CacheArgs {
    #[command(subcommand)]
    pub cmd: CacheCmd,
}

#[derive(Subcommand)]
pub enum CacheCmd {
    /// Check every entry and blob against its digest; drop what is corrupt.
    Verify {
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        store: StoreArg,
    },
    /// Entry and blob counts and sizes.
    Stats {
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        store: StoreArg,
    },
    /// Write the current results of the matching nodes, with their blobs, to a pack file.
    Export {
        /// Node path glob (as `--force` takes it); repeatable, each must match a result.
        #[arg(long, required = true)]
        nodes: Vec<String>,
        /// The pack file to write (replaced atomically).
        #[arg(short, long)]
        output: PathBuf,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        store: StoreArg,
    },
    /// Verify a pack file whole, then add its results to the store as cache hits.
    Import {
        /// A pack file written by `dag cache export`.
        file: PathBuf,
        /// Fail at once if another dag process holds the store, instead of waiting.
        #[arg(long)]
        no_wait: bool,
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        store: StoreArg,
    },
}
