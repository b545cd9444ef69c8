//! A `DAG-STORE` marker that exists but cannot be read (here a directory in its place) is
//! an I/O error naming it (exit 1) for writers and readers alike: it is not taken for a
//! missing marker, which would refuse the store as a foreign directory holding `DAG-STORE`
//! (exit 2).
use crate::common::{Env, set};

#[test]
fn unreadable_marker_is_an_io_error_naming_it() {
    let env = Env::new("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"x\" }\n");
    assert_eq!(env.run_ok(), set(&["a"]));
    let marker = env.store.join("DAG-STORE");
    std::fs::remove_file(&marker).unwrap();
    std::fs::create_dir(&marker).unwrap();
    let g = env.graph.to_str().unwrap();
    for args in [vec!["run", g, "-q"], vec!["status", g]] {
        let out = env.dag(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains(&marker.display().to_string()),
            "{args:?}: {err}"
        );
        assert!(!err.contains("not a dag store"), "{args:?}: {err}");
    }
}
