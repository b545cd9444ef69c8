//! Runs are ordered by a run sequence number taken under the store lock, not by wall time:
//! with the clock set back a day for the second run, `explain` still calls the second run
//! the latest and `gc --keep-runs 1` keeps its record, not the older one.
use crate::common;
use common::Env;

const DAY_MS: u64 = 86_400_000;
const NOW_MS: u64 = 1_797_061_205_000;

fn graph(text: &str) -> String {
    format!("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = {{ text = \"{text}\" }}\n")
}

fn run_at(env: &Env, ms: u64) -> serde_json::Value {
    let g = env.graph.to_str().unwrap().to_string();
    let mut c = env.dag(&["run", &g, "--json", "-q"]);
    c.env("DAG_FAKE_CLOCK_MS", ms.to_string());
    let (code, v) = common::json_of(&mut c);
    assert_eq!(code, 0, "{v:#}");
    v
}

#[test]
fn a_clock_going_backwards_does_not_reorder_runs() {
    let env = Env::new(&graph("one"));
    let first = run_at(&env, NOW_MS);
    env.write(&graph("two"));
    let second = run_at(&env, NOW_MS - DAY_MS);
    let (id1, id2) = (
        first["run_id"].as_str().unwrap().to_string(),
        second["run_id"].as_str().unwrap().to_string(),
    );
    // The fake clock took effect (the second id carries the earlier stamp).
    assert!(
        id1.contains("20261212T") && id2.contains("20261211T"),
        "{id1} {id2}"
    );

    let x = env.explain("a");
    assert_eq!(x["run_id"], id2.as_str(), "{x:#}");
    assert_eq!(
        x["status"], "executed",
        "explain took {id1} as the latest run: {x:#}"
    );
    let text =
        String::from_utf8_lossy(&env.dag(&["explain", "a"]).output().unwrap().stdout).to_string();
    assert!(text.contains(&format!("latest run {id2}")), "{text}");

    let out = env.dag(&["gc", "--keep-runs", "1"]).output().unwrap();
    assert!(out.status.success());
    let runs: Vec<String> = std::fs::read_dir(env.store.join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    assert_eq!(
        runs,
        vec![format!("{id2}.json")],
        "gc kept the wrong run record"
    );
}
