//! Refusing a directory that is not a store names what it holds: every foreign entry when
//! there are at most three, else the first three (sorted) and how many more.
use crate::common::Env;

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "x" }
"#;

fn refusal(env: &Env, names: &[&str]) -> String {
    std::fs::create_dir_all(&env.store).unwrap();
    for n in names {
        std::fs::write(env.store.join(n), "mine").unwrap();
    }
    let g = env.graph.to_str().unwrap();
    let out = env.dag(&["run", g, "-q"]).output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{err}");
    for n in names {
        assert_eq!(std::fs::read_to_string(env.store.join(n)).unwrap(), "mine");
    }
    err
}

#[test]
fn store_refusal_names_at_most_three_foreign_entries() {
    let env = Env::new(GRAPH);
    let err = refusal(&env, &["notes.txt", "data.csv"]);
    assert!(err.contains("it holds data.csv, notes.txt);"), "{err}");

    let env = Env::new(GRAPH);
    let err = refusal(&env, &["c3", "a1", "e5", "b2", "d4"]);
    assert!(err.contains("it holds a1, b2, c3 and 2 more);"), "{err}");

    let env = Env::new(GRAPH);
    let err = refusal(&env, &["c3", "a1", "b2"]);
    assert!(err.contains("it holds a1, b2, c3);"), "{err}");
}
