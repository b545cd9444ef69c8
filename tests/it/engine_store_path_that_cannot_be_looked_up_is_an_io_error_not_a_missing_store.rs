//! A store path that exists but cannot be looked up (here a symlink loop) fails read-only
//! commands with an I/O error naming it (exit 1): it is not taken for a missing store, which
//! `explain` and `cache stats` would refuse as "does not exist" (exit 2) and `status` would
//! warn about and read as empty.
use crate::common::Env;

#[test]
fn symlink_loop_as_the_store_is_an_io_error_not_a_missing_store() {
    let mut env = Env::new("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"x\" }\n");
    env.store = env.dir.path().join("loop");
    std::os::unix::fs::symlink(&env.store, &env.store).unwrap();
    for args in [vec!["explain", "a"], vec!["cache", "stats"]] {
        let out = env.dag(&args).output().unwrap();
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(1), "{args:?}: {err}");
        assert!(
            err.contains(&env.store.display().to_string()),
            "{args:?}: {err}"
        );
        assert!(!err.contains("does not exist"), "{args:?}: {err}");
    }
}
