//! Engine benches on the synthetic study of DESIGN.md section 6 (facts.md "Peer figures"):
//! 1,000 designs x 7 chained trivial stages + 1 shared root (7,001 nodes).
//!
//! 1. `cold_run_7001`: open a fresh store and run everything (`fold` stages).
//! 2. `noop_rerun_7001`: load the graph file, open the store, run (all cached), write the
//!    run record — what `dag run` does minus process start. Target <= 30 ms.
//! 3. `one_change_7001`: parse the graph with one design's s4 `salt` changed, open, run:
//!    exactly s4..s7 of that design execute (asserted every iteration).
//! 4. `construct_700k` / `noop_plan_700k`: parse + expand + validate 100,000 designs x 7, and
//!    `status::plan` against a store holding the whole study (the cold run is setup, run by
//!    the `dag` binary in its own process). Peak RSS (VmHWM, reset through
//!    /proc/self/clear_refs) is printed. Targets < 3 s, < 1 GB.
//! 5. `command_cold_701`: cold run of the `command` study (`touch out`) scaled to 100
//!    designs; per-node overhead = median / 701 (Snakemake: 57 ms/job).
//! 6. `store/blob_put_*` / `store/blob_get_*`: a blob put (envelope, zstd when it pays,
//!    atomic write without fsync) and a verified get of the reference booster artifact as
//!    stored (no mesh) and of its hexahedral mesh (what the store used to hold per booster);
//!    the on-disk sizes are printed.
use criterion::{Criterion, SamplingMode, criterion_group, criterion_main};
use dag::engine::schedule::{Outcome, Quiet, RunOptions, RunReport};
use dag::engine::status::{counts, plan};
use dag::engine::{Graph, Store};
use std::hint::black_box;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::time::{Duration, Instant};

const FOLD_FILE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/graphs/synthetic-1000x7.toml");
const COMMAND_FILE: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/graphs/synthetic-1000x7-command.toml"
);
/// The design list as written in both graph files.
const RANGE_1000: &str = "d = { range = [0, 1000] }";

fn src(file: &str) -> String {
    std::fs::read_to_string(file).expect("graph file")
}

/// The same study with `designs` designs.
fn scaled(src: &str, designs: usize) -> String {
    assert!(src.contains(RANGE_1000), "graph file lost its design range");
    src.replace(RANGE_1000, &format!("d = {{ range = [0, {designs}] }}"))
}

/// The study with design 500's s4 salt set to `salt` (the default is 1).
fn with_salt(src: &str, salt: i64) -> String {
    format!("{src}\n[[override]]\nmatch = \"design-0500/s4\"\nparams = {{ salt = {salt} }}\n")
}

fn parse(file: &str, text: &str) -> Graph {
    Graph::parse(Path::new(file), text, &dag::stages::registry()).expect("valid graph")
}

fn run(graph: &Graph, store: &mut Store) -> RunReport {
    let opts = RunOptions {
        jobs: 2,
        force: Vec::new(),
    };
    let rep = dag::engine::run(graph, store, &opts, &AtomicBool::new(false), &Quiet);
    assert!(rep.record.failed.is_empty(), "{:?}", rep.record.failed);
    rep
}

fn executed(rep: &RunReport) -> usize {
    rep.outcomes
        .iter()
        .filter(|o| matches!(o, Outcome::Executed { .. }))
        .count()
}

fn tempdir() -> tempfile::TempDir {
    tempfile::Builder::new()
        .prefix("dag-bench-")
        .tempdir()
        .expect("temp dir")
}

/// Peak resident set of this process since the last [`reset_peak_rss`], in MiB.
fn peak_rss_mib() -> f64 {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("VmHWM:"))
        .and_then(|v| v.trim().trim_end_matches("kB").trim().parse::<f64>().ok())
        .map_or(f64::NAN, |kib| kib / 1024.0)
}

/// CPU time of this process's main thread so far, in ms (/proc/self/schedstat): on a shared
/// machine it says what a run costs independent of other load.
fn main_thread_cpu_ms() -> f64 {
    std::fs::read_to_string("/proc/self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<f64>().ok())
        .map_or(f64::NAN, |ns| ns / 1e6)
}

/// Prints the median of per-iteration main-thread CPU times.
fn print_cpu_median(name: &str, mut v: Vec<f64>) {
    if v.is_empty() {
        return;
    }
    v.sort_by(f64::total_cmp);
    println!(
        "{name}: median main-thread CPU {:.1} ms over {} iterations",
        v[v.len() / 2],
        v.len()
    );
}

/// Resets VmHWM to the current RSS (Linux: `5` > /proc/self/clear_refs).
fn reset_peak_rss() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

/// A group for the 7,001-node benches: 10 samples, short measurement.
fn small(c: &mut Criterion) -> criterion::BenchmarkGroup<'_, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group("engine");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3))
        .sampling_mode(SamplingMode::Flat);
    g
}

fn cold_run(c: &mut Criterion) {
    let graph = parse(FOLD_FILE, &src(FOLD_FILE));
    assert_eq!(graph.nodes.len(), 7001);
    let mut g = small(c);
    g.bench_function("cold_run_7001", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let dir = tempdir();
                let t = Instant::now();
                let mut store = Store::open_writer(dir.path(), false, true).expect("store");
                let rep = run(&graph, &mut store);
                total += t.elapsed();
                assert_eq!(executed(&rep), 7001);
            }
            total
        })
    });
    g.finish();
}

fn noop_rerun(c: &mut Criterion) {
    let dir = tempdir();
    {
        let graph = Graph::load(Path::new(FOLD_FILE), &dag::stages::registry()).expect("graph");
        let mut store = Store::open_writer(dir.path(), false, true).expect("store");
        assert_eq!(executed(&run(&graph, &mut store)), 7001);
    }
    let mut g = small(c);
    let mut cpu = Vec::new();
    g.bench_function("noop_rerun_7001", |b| {
        b.iter(|| {
            let c0 = main_thread_cpu_ms();
            let graph = Graph::load(Path::new(FOLD_FILE), &dag::stages::registry()).expect("graph");
            let mut store = Store::open_writer(dir.path(), false, true).expect("store");
            let rep = run(&graph, &mut store);
            store.put_run(&rep.record).expect("run record");
            assert_eq!(rep.record.cached, 7001);
            drop((graph, store));
            cpu.push(main_thread_cpu_ms() - c0);
            black_box(rep.record.elapsed_ms)
        })
    });
    g.finish();
    print_cpu_median("noop_rerun_7001", cpu);
}

fn one_change(c: &mut Criterion) {
    let dir = tempdir();
    let base = src(FOLD_FILE);
    {
        let graph = parse(FOLD_FILE, &base);
        let mut store = Store::open_writer(dir.path(), false, true).expect("store");
        assert_eq!(executed(&run(&graph, &mut store)), 7001);
    }
    // Every iteration uses a salt never seen before, so it is always exactly one change.
    let mut salt = 1i64;
    let mut cpu = Vec::new();
    let mut g = small(c);
    g.bench_function("one_change_7001", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                salt += 1;
                let text = with_salt(&base, salt);
                let t = Instant::now();
                let c0 = main_thread_cpu_ms();
                let graph = parse(FOLD_FILE, &text);
                let mut store = Store::open_writer(dir.path(), false, true).expect("store");
                let rep = run(&graph, &mut store);
                store.put_run(&rep.record).expect("run record");
                total += t.elapsed();
                cpu.push(main_thread_cpu_ms() - c0);
                let want: Vec<String> = (4..=7).map(|s| format!("design-0500/s{s}")).collect();
                assert_eq!(rep.executed_paths(&graph), want, "exactly s4..s7 rerun");
            }
            total
        })
    });
    g.finish();
    print_cpu_median("one_change_7001 (the 4 nodes run on workers)", cpu);
}

/// The 700k-node graph and a store holding its whole study (built on first use only, so a
/// bench filter that skips these benches skips the setup too).
struct Large {
    text: String,
    graph: Graph,
    dir: tempfile::TempDir,
}

fn large_setup() -> Large {
    let text = scaled(&src(FOLD_FILE), 100_000);
    reset_peak_rss();
    let before = peak_rss_mib();
    let t = Instant::now();
    let graph = parse(FOLD_FILE, &text);
    let first = t.elapsed();
    assert_eq!(graph.nodes.len(), 700_001);
    println!(
        "construct_700k: first build {:.2} s, peak RSS {:.0} MiB (before: {:.0} MiB)",
        first.as_secs_f64(),
        peak_rss_mib(),
        before
    );
    // The cold run goes through the `dag` binary, in its own process, so that the memory it
    // frees (and the allocator keeps) does not inflate the peak measured for the check below.
    let dir = tempdir();
    let file = dir.path().join("synthetic-100000x7.toml");
    std::fs::write(&file, &text).expect("graph file");
    let t = Instant::now();
    let ok = std::process::Command::new(env!("CARGO_BIN_EXE_dag"))
        .arg("run")
        .arg(&file)
        .arg("--store")
        .arg(dir.path().join("store"))
        .args(["--no-fsync", "-q"])
        .status()
        .expect("dag run");
    assert!(ok.success(), "cold run of the 700k study failed");
    println!(
        "setup: cold run of 700,001 fold nodes (dag run) took {:.1} s",
        t.elapsed().as_secs_f64()
    );
    reset_peak_rss();
    let before = peak_rss_mib();
    let t = Instant::now();
    let store = Store::open_reader(&dir.path().join("store")).expect("store");
    let st = plan(&graph, &store.actions);
    println!(
        "noop_plan_700k: first check {:.2} s, log {:.0} MiB, peak RSS {:.0} MiB (graph alone: {:.0} MiB)",
        t.elapsed().as_secs_f64(),
        store.actions.bytes() as f64 / (1024.0 * 1024.0),
        peak_rss_mib(),
        before
    );
    assert_eq!(counts(&st).0, 700_001);
    Large { text, graph, dir }
}

fn large(c: &mut Criterion) {
    let mut state: Option<Large> = None;
    let mut g = c.benchmark_group("engine");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(100))
        .measurement_time(Duration::from_secs(5))
        .sampling_mode(SamplingMode::Flat);
    g.bench_function("construct_700k", |b| {
        let l = state.get_or_insert_with(large_setup);
        b.iter(|| black_box(parse(FOLD_FILE, &l.text).nodes.len()))
    });
    g.bench_function("noop_plan_700k", |b| {
        let l = state.get_or_insert_with(large_setup);
        b.iter(|| {
            let store = Store::open_reader(&l.dir.path().join("store")).expect("store");
            let st = plan(&l.graph, &store.actions);
            assert_eq!(counts(&st).0, 700_001);
        })
    });
    g.finish();
}

fn command_cold(c: &mut Criterion) {
    let designs = 100;
    let graph = parse(COMMAND_FILE, &scaled(&src(COMMAND_FILE), designs));
    let n = graph.nodes.len();
    assert_eq!(n, designs * 7 + 1);
    let mut per_node_ms: Vec<f64> = Vec::new();
    let mut g = small(c);
    g.measurement_time(Duration::from_secs(10));
    g.bench_function("command_cold_701", |b| {
        b.iter_custom(|iters| {
            let mut total = Duration::ZERO;
            for _ in 0..iters {
                let dir = tempdir();
                let t = Instant::now();
                let mut store = Store::open_writer(dir.path(), false, true).expect("store");
                let rep = run(&graph, &mut store);
                let el = t.elapsed();
                total += el;
                assert_eq!(executed(&rep), n);
                per_node_ms.push(el.as_secs_f64() * 1e3 / n as f64);
            }
            total
        })
    });
    g.finish();
    if !per_node_ms.is_empty() {
        per_node_ms.sort_by(f64::total_cmp);
        println!(
            "command_cold_701: median {:.2} ms/node over {} runs (Snakemake: 57 ms/job)",
            per_node_ms[per_node_ms.len() / 2],
            per_node_ms.len()
        );
    }
}

/// Blob put and get of two real payloads: the stored booster artifact and its mesh.
fn blobs(c: &mut Criterion) {
    use dag::booster::{BenchSettings, BoosterSettings, build_bench, build_meshed};
    use dag::engine::Digest;
    use dag::engine::store::blobs::{Blobs, Durability};
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let m = build_meshed(
        &dag::testkit::reference_spec(),
        &bench,
        &BoosterSettings::default(),
    )
    .unwrap();
    let payloads = [
        ("booster", dag::engine::codec::encode(&m.booster)),
        ("mesh", dag::engine::codec::encode(&m.mesh)),
    ];
    let dir = tempdir();
    std::fs::create_dir_all(dir.path().join("tmp")).unwrap();
    let b = Blobs::with_durability(dir.path(), Durability::Off);
    let mut g = c.benchmark_group("store");
    g.sample_size(20)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(3));
    for (name, p) in &payloads {
        let d = Digest::of(p);
        b.put(p, &d).unwrap();
        let on_disk = std::fs::metadata(b.path(&d)).unwrap().len();
        eprintln!(
            "store/{name}: payload {} bytes, blob file {on_disk} bytes ({:.1}x)",
            p.len(),
            p.len() as f64 / on_disk as f64
        );
        g.bench_function(format!("blob_put_{name}"), |bn| {
            bn.iter(|| {
                b.remove(&d).unwrap();
                b.put(black_box(p), &d).unwrap();
            })
        });
        g.bench_function(format!("blob_get_{name}"), |bn| {
            bn.iter(|| black_box(b.get(&d).unwrap()))
        });
    }
    g.finish();
}

criterion_group!(
    benches,
    blobs,
    cold_run,
    noop_rerun,
    one_change,
    command_cold,
    large
);
criterion_main!(benches);
