//! Every run takes the next sequence number (one more than the newest run record's), so run
//! ids are `r000001-…`, `r000002-…`, `r000003-…` in the order the runs happened, even with
//! the clock set back before each run, and the last run is the latest.
use crate::common;
use common::Env;

const DAY_MS: u64 = 86_400_000;
const NOW_MS: u64 = 1_797_061_205_000;

fn graph(text: &str) -> String {
    format!("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = {{ text = \"{text}\" }}\n")
}

#[test]
fn run_sequence_number_grows_with_every_run() {
    let env = Env::new(&graph("0"));
    let mut ids = Vec::new();
    for n in 0..3u64 {
        env.write(&graph(&n.to_string()));
        let g = env.graph.to_str().unwrap().to_string();
        let mut c = env.dag(&["run", &g, "--json", "-q"]);
        c.env("DAG_FAKE_CLOCK_MS", (NOW_MS - n * DAY_MS).to_string());
        let (code, v) = common::json_of(&mut c);
        assert_eq!(code, 0, "{v:#}");
        let id = v["run_id"].as_str().unwrap().to_string();
        assert!(id.starts_with(&format!("r{:06}-", n + 1)), "run {n}: {id}");
        ids.push(id);
    }
    let x = env.explain("a");
    assert_eq!(x["run_id"], ids[2].as_str(), "{x:#}");
    assert_eq!(x["status"], "executed", "{x:#}");
}
