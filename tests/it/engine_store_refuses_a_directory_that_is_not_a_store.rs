//! `--store` on a directory that is not a store is refused (exit 2) and left untouched, by
//! `run` and `cache verify` alike; a store carries a `DAG-STORE` marker with its format
//! version. A missing store on a read-only command is named: `status` warns and reports
//! every node as never run, `explain`, `show`, `cache verify` and `cache stats` exit 2, and
//! none of them creates it.
use crate::common;
use common::Env;

const GRAPH: &str = r#"
[[node]]
path = "a"
stage = "text"
params = { text = "hello" }
"#;

#[test]
fn a_directory_that_is_not_a_store_is_refused_untouched() {
    let env = Env::new(GRAPH);
    let other = env.dir.path().join("photos");
    std::fs::create_dir_all(other.join("tmp")).unwrap();
    std::fs::write(other.join("tmp").join("keep.txt"), "mine").unwrap();
    std::fs::write(other.join("actions.log"), "my own notes").unwrap();
    std::fs::write(other.join("holiday.jpg"), "jpeg").unwrap();
    let g = env.graph.to_str().unwrap();
    let o = other.to_str().unwrap();
    for args in [
        vec!["run", g, "--store", o],
        vec!["cache", "verify", "--store", o],
        vec!["gc", "--store", o],
        vec!["status", g, "--store", o],
    ] {
        let out = env.dag(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("is not a dag store"), "{args:?}: {err}");
        assert!(err.contains("holiday.jpg"), "{args:?}: {err}");
    }
    assert_eq!(
        std::fs::read_to_string(other.join("tmp/keep.txt")).unwrap(),
        "mine"
    );
    assert_eq!(
        std::fs::read_to_string(other.join("actions.log")).unwrap(),
        "my own notes"
    );
    assert!(!other.join("DAG-STORE").exists() && !other.join("LOCK").exists());

    // Only store names, but an actions.log that is not a log: refused too.
    let fake = env.dir.path().join("fake");
    std::fs::create_dir_all(fake.join("tmp")).unwrap();
    std::fs::write(fake.join("tmp").join("x"), "x").unwrap();
    std::fs::write(fake.join("actions.log"), "not a log").unwrap();
    let out = env
        .dag(&["run", g, "--store", fake.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(fake.join("tmp").join("x").exists());
    assert_eq!(
        std::fs::read(fake.join("actions.log")).unwrap(),
        b"not a log"
    );

    // An empty directory becomes a store, with the marker.
    let empty = env.dir.path().join("empty");
    std::fs::create_dir(&empty).unwrap();
    let out = env
        .dag(&["run", g, "--store", empty.to_str().unwrap(), "-q"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(
        std::fs::read_to_string(empty.join("DAG-STORE")).unwrap(),
        "dag-store format 1\n"
    );
    // A marker of another format is refused.
    std::fs::write(empty.join("DAG-STORE"), "dag-store format 99\n").unwrap();
    let out = env
        .dag(&["status", g, "--store", empty.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("format"));
}

#[test]
fn a_missing_store_is_named_by_read_only_commands_and_not_created() {
    let env = Env::new(GRAPH);
    let g = env.graph.to_str().unwrap();
    let out = env
        .dag(&["status", g, "--store", "typo", "--json"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    assert!(err.contains("warning: store typo does not exist"), "{err}");
    for args in [
        vec!["explain", "a", "--store", "typo"],
        vec!["show", "a", "--store", "typo"],
        vec!["cache", "verify", "--store", "typo"],
        vec!["cache", "stats", "--store", "typo"],
    ] {
        let out = env.dag(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains("store typo does not exist"), "{args:?}: {err}");
    }
    assert!(!env.dir.path().join("typo").exists());
}

/// A repository's empty default store (`cache/` holding only `.gitkeep`) is a new store.
#[test]
fn a_directory_holding_only_a_gitkeep_becomes_a_store() {
    let env = Env::new("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"x\" }\n");
    std::fs::create_dir_all(&env.store).unwrap();
    std::fs::write(env.store.join(".gitkeep"), "").unwrap();
    assert_eq!(env.run_ok().len(), 1);
    assert!(env.store.join(".gitkeep").exists());
}
