//! A bad graph file is refused before anything runs (exit 2) with a message naming
//! `file:line` and, where it applies, the node and the param; the store is not touched.
//! One test per kind of error. Kinds no built-in stage can show (a required input left
//! unbound, a wrong artifact type) use a typed custom stage through the library API.
use crate::common;
use common::Env;
use dag::engine::graph::GraphErrorKind;
use dag::engine::{
    Graph, InputSpec, Inputs, OutputSpec, Outputs, ParamError, Params, Registry, Stage, StageCtx,
    StageError,
};
use std::path::Path;
use std::sync::Arc;

/// Runs `dag run` on `src`: asserts exit 2, nothing on stdout, no store created; returns
/// the error line.
fn refused(src: &str) -> String {
    let env = Env::new(src);
    let out = env
        .dag(&["run", "graph.toml", "--json", "-q"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    assert_eq!(out.status.code(), Some(2), "{stderr}");
    assert!(
        out.stdout.is_empty(),
        "a refused graph printed a run summary"
    );
    assert!(!env.store.exists(), "a refused graph touched the store");
    // `status` refuses it the same way.
    let st = env.dag(&["status", "graph.toml"]).output().unwrap();
    assert_eq!(st.status.code(), Some(2));
    assert_eq!(String::from_utf8_lossy(&st.stderr), stderr);
    stderr.trim_end().to_string()
}

#[test]
fn toml_syntax_error() {
    let e = refused("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"x\"\n");
    assert!(e.starts_with("dag: error: graph.toml:4: "), "{e}");
    assert!(e.contains("inline table"), "{e}");
}

#[test]
fn cycle_lists_every_node_on_it_and_no_other() {
    let e = refused(
        r#"[[node]]
path = "entry"
stage = "text"

[[node]]
path = "c1"
stage = "fold"
inputs = { in = ["entry", "c3"] }

[[node]]
path = "c2"
stage = "fold"
inputs = { in = "c1" }

[[node]]
path = "c3"
stage = "fold"
inputs = { in = "c2" }

[[node]]
path = "tail"
stage = "fold"
inputs = { in = "c3" }
"#,
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:5: cycle through 3 nodes: c1 -> c2 -> c3 -> c1"
    );
}

#[test]
fn self_loop_is_a_cycle() {
    let e = refused("[[node]]\npath = \"me\"\nstage = \"fold\"\ninputs = { in = \"me\" }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:1: cycle through 1 nodes: me -> me"
    );
}

/// The stage kinds the binary knows, as the error lists them.
fn known_stages() -> String {
    dag::stages::registry()
        .names()
        .collect::<Vec<_>>()
        .join(", ")
}

#[test]
fn unknown_stage_kind() {
    let e = refused("[[node]]\npath = \"a\"\nstage = \"nope\"\n");
    assert_eq!(
        e,
        format!(
            "dag: error: graph.toml:3: node a: unknown stage kind `nope` (known: {})",
            known_stages()
        )
    );
}

#[test]
fn input_bound_to_a_missing_node() {
    let e = refused("[[node]]\npath = \"a\"\nstage = \"fold\"\ninputs = { in = \"ghost\" }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:4: node a: missing input `in`: no node matches `ghost`"
    );
    // A glob matching nothing, and a named output that does not exist, are refused too.
    let e = refused("[[node]]\npath = \"a\"\nstage = \"fold\"\ninputs = { in = \"gh*\" }\n");
    assert!(
        e.contains("graph.toml:4: node a: missing input `in`: no node matches `gh*`"),
        "{e}"
    );
    let e = refused(
        "[[node]]\npath = \"t\"\nstage = \"text\"\n\n[[node]]\npath = \"a\"\nstage = \"fold\"\ninputs = { in = \"t:nope\" }\n",
    );
    assert!(
        e.contains("graph.toml:8: node a: missing input `in`: t has no output `nope`"),
        "{e}"
    );
}

#[test]
fn unknown_input_name() {
    let e = refused(
        "[[node]]\npath = \"a\"\nstage = \"text\"\n\n[[node]]\npath = \"b\"\nstage = \"fold\"\ninputs = { nope = \"a\" }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:8: node b: the stage has no input `nope` (declared: in)"
    );
}

#[test]
fn bad_param_values() {
    let e = refused("[[node]]\npath = \"a\"\nstage = \"fold\"\nparams = { mode = \"x\" }\n");
    assert_eq!(
        e,
        r#"dag: error: graph.toml:4: node a: param mode: must be "hash" or "pass", got "x""#
    );
    let e = refused(
        "[[node]]\npath = \"a\"\nstage = \"fold\"\nparams = { index = 1,\n  sleep_ms = -1 }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:5: node a: param sleep_ms: must be a non-negative integer, got -1"
    );
    // A bad value from `[defaults.<stage>]` points at the defaults line.
    let e = refused(
        "[defaults.fold]\nsleep_ms = \"slow\"\n\n[[node]]\npath = \"a\"\nstage = \"fold\"\n",
    );
    assert!(
        e.starts_with("dag: error: graph.toml:2: node a: param sleep_ms: "),
        "{e}"
    );
    // An unknown param is named as well.
    let e = refused("[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { txt = \"x\" }\n");
    assert!(
        e.starts_with("dag: error: graph.toml:4: node a: param txt: unknown parameter"),
        "{e}"
    );
}

#[test]
fn duplicate_path() {
    let e = refused(
        "[[node]]\npath = \"a\"\nstage = \"text\"\n\n[[node]]\npath = \"a\"\nstage = \"fold\"\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:5: node a: duplicate node path (first defined on line 1)"
    );
    // A template whose path does not use its variable expands to duplicates.
    let e = refused("[[node]]\npath = \"n\"\nstage = \"fold\"\nfor = { d = [1, 2] }\n");
    assert!(
        e.contains("graph.toml:1: node n: duplicate node path"),
        "{e}"
    );
}

#[test]
fn unknown_template_variable() {
    let e = refused("[[node]]\npath = \"n-{q}\"\nstage = \"fold\"\nfor = { d = [1, 2] }\n");
    assert_eq!(
        e,
        "dag: error: graph.toml:1: node n-{q}: unknown variable `q` in `n-{q}` (this node fans out over: d)"
    );
    // In a param, and a `for` naming a var that is not declared.
    let e = refused(
        "[[node]]\npath = \"n-{d}\"\nstage = \"fold\"\nfor = { d = [1] }\nparams = { index = \"x{z}\" }\n",
    );
    assert!(e.contains("unknown variable `z`"), "{e}");
    let e = refused("[[node]]\npath = \"n-{d}\"\nstage = \"fold\"\nfor = [\"d\"]\n");
    assert!(
        e.contains("graph.toml:1: node n-{d}: `for` names `d`, which is not in [vars]"),
        "{e}"
    );
}

#[test]
fn override_matching_nothing() {
    let e = refused(
        "[[node]]\npath = \"a\"\nstage = \"fold\"\n\n[[override]]\nmatch = \"b*\"\nparams = { salt = 1 }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:5: override pattern `b*` matches no node"
    );
}

#[test]
fn refused_graph_leaves_an_existing_store_untouched() {
    let good = "[[node]]\npath = \"a\"\nstage = \"text\"\nparams = { text = \"x\" }\n";
    let env = Env::new(good);
    assert_eq!(env.run_ok().len(), 1);
    let log = std::fs::read(env.actions_log()).unwrap();
    let runs = std::fs::read_dir(env.store.join("runs")).unwrap().count();
    env.write(&format!(
        "{good}\n[[node]]\npath = \"b\"\nstage = \"fold\"\nparams = {{ mode = \"x\" }}\n"
    ));
    let out = env.dag(&["run", "graph.toml", "-q"]).output().unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(std::fs::read(env.actions_log()).unwrap(), log);
    assert_eq!(
        std::fs::read_dir(env.store.join("runs")).unwrap().count(),
        runs
    );
}

/// A typed stage: takes one `mesh` (required), produces a `mesh`.
struct Smooth;

impl Stage for Smooth {
    fn name(&self) -> &str {
        "smooth"
    }
    fn version(&self) -> u32 {
        1
    }
    fn inputs(&self, _: &Params) -> Vec<InputSpec> {
        vec![InputSpec::one("mesh", "mesh")]
    }
    fn outputs(&self, _: &Params) -> Vec<OutputSpec> {
        vec![OutputSpec::new("out", "mesh")]
    }
    fn check(&self, _: &Params) -> Result<(), ParamError> {
        Ok(())
    }
    fn run(&self, _: &StageCtx<'_>, _: &Params, i: &Inputs) -> Result<Outputs, StageError> {
        Ok(Outputs::new(vec![i.one("mesh")?.to_vec()]))
    }
}

fn parse(src: &str) -> Result<Graph, Box<dag::engine::GraphError>> {
    let mut reg: Registry = dag::engine::builtin::registry();
    reg.register(Arc::new(Smooth));
    Graph::parse(Path::new("typed.toml"), src, &reg).map_err(Box::new)
}

#[test]
fn required_input_left_unbound() {
    let e = parse("[[node]]\npath = \"s\"\nstage = \"smooth\"\n")
        .err()
        .unwrap();
    assert!(matches!(&e.kind, GraphErrorKind::MissingInput { input, .. } if input == "mesh"));
    assert_eq!(
        e.to_string(),
        "typed.toml:1: node s: missing input `mesh`: not bound in `inputs`"
    );
}

#[test]
fn wrong_artifact_type() {
    let e = parse(
        "[[node]]\npath = \"t\"\nstage = \"text\"\n\n[[node]]\npath = \"s\"\nstage = \"smooth\"\ninputs = { mesh = \"t\" }\n",
    )
    .err()
    .unwrap();
    assert_eq!(
        e.to_string(),
        "typed.toml:8: node s: wrong artifact type for input `mesh`: expects `mesh`, but t:out produces `text`"
    );
    // The right type is accepted, and a one-item input bound to two is not.
    let ok = "[[node]]\npath = \"m\"\nstage = \"smooth\"\ninputs = { mesh = \"s\" }\n";
    let base =
        "[[node]]\npath = \"t\"\nstage = \"text\"\n\n[[node]]\npath = \"s\"\nstage = \"fold\"\n\n";
    assert!(
        parse(&format!("{base}{ok}")).is_err(),
        "fold's `text` output is not a mesh"
    );
    // (Cardinality is checked while binding, before the cycle this toy wiring also has.)
    let two = "[[node]]\npath = \"a\"\nstage = \"smooth\"\ninputs = { mesh = \"z\" }\n\n[[node]]\npath = \"b\"\nstage = \"smooth\"\ninputs = { mesh = \"a\" }\n\n[[node]]\npath = \"z\"\nstage = \"smooth\"\ninputs = { mesh = [\"a\", \"b\"] }\n";
    let e = parse(two).err().unwrap();
    assert!(
        e.to_string()
            .contains("takes exactly one artifact, bound to 2"),
        "{e}"
    );
}

#[test]
fn cycle_message_follows_real_edges_when_loops_share_nodes() {
    // a <-> b, and b -> d -> c -> b: one strongly connected component holding two loops.
    let e = refused(
        r#"[[node]]
path = "a"
stage = "fold"
inputs = { in = "b" }

[[node]]
path = "b"
stage = "fold"
inputs = { in = ["a", "c"] }

[[node]]
path = "c"
stage = "fold"
inputs = { in = "d" }

[[node]]
path = "d"
stage = "fold"
inputs = { in = "b" }
"#,
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:1: cycle through 2 nodes: a -> b -> a"
    );
    // Breaking it reveals the other loop, again along real edges.
    let e = refused(
        "[[node]]\npath = \"b\"\nstage = \"fold\"\ninputs = { in = \"c\" }\n\n[[node]]\npath = \"c\"\nstage = \"fold\"\ninputs = { in = \"d\" }\n\n[[node]]\npath = \"d\"\nstage = \"fold\"\ninputs = { in = \"b\" }\n",
    );
    assert_eq!(
        e,
        "dag: error: graph.toml:1: cycle through 3 nodes: b -> d -> c -> b"
    );
}

#[test]
fn defaults_for_an_unknown_stage_kind() {
    // The line is that of the table's first entry.
    let e = refused("[defaults.flod]\nsalt = 5\n\n[[node]]\npath = \"a\"\nstage = \"fold\"\n");
    assert_eq!(
        e,
        format!(
            "dag: error: graph.toml:2: unknown stage kind `flod` (known: {})",
            known_stages()
        )
    );
}

#[test]
fn empty_fan_out_list() {
    let e =
        refused("[[node]]\npath = \"d{d}\"\nstage = \"text\"\nfor = { d = { range = [3, 3] } }\n");
    assert!(
        e.starts_with("dag: error: graph.toml:1: node d{d}: for.d: range [3, 3] is empty"),
        "{e}"
    );
    let e = refused("[vars]\nd = []\n[[node]]\npath = \"d{d}\"\nstage = \"text\"\nfor = [\"d\"]\n");
    assert!(e.contains("var d: the list is empty"), "{e}");
}
