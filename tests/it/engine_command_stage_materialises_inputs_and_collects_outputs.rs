//! The command stage: an input bound to one artifact is the file `<name>`, one bound to
//! several is the directory `<name>/0000, 0001, …` (in binding order); the declared output
//! files become the node's outputs; a declared output the program did not create fails the
//! node, naming it; params `env` and `argv` reach the program.
use crate::common;
use common::{Env, set};
use serde_json::json;

const GRAPH: &str = r#"
[[node]]
path = "t1"
stage = "text"
params = { text = "one" }

[[node]]
path = "t2"
stage = "text"
params = { text = "two" }

[[node]]
path = "single"
stage = "command"
params = { run = "cat solo > copy.txt; test -f solo && echo file > kind.txt", outputs = ["copy.txt", "kind.txt"] }
inputs = { solo = "t1" }

[[node]]
path = "multi"
stage = "command"
params = { run = "ls many > names.txt; cat many/0000 many/0001 > joined.txt", outputs = ["names.txt", "joined.txt"] }
inputs = { many = ["t2", "t1"] }

[[node]]
path = "chained"
stage = "command"
params = { run = "cat a > out.txt; printf %s \"$GREETING-$DAG_NODE\" >> out.txt", outputs = ["out.txt"], env = { GREETING = "hi" } }
inputs = { a = "single:copy.txt" }

[[node]]
path = "direct"
stage = "command"
params = { argv = ["sh", "-c", "printf %s \"$0\" > argv.txt", "zero"], outputs = ["argv.txt"] }
"#;

fn show(env: &Env, node: &str) -> serde_json::Value {
    let (code, v) = common::json_of(&mut env.dag(&["show", node]));
    assert_eq!(code, 0);
    v
}

#[test]
fn inputs_become_files_and_directories_and_outputs_are_collected() {
    let env = Env::new(GRAPH);
    assert_eq!(
        env.run_ok(),
        set(&["t1", "t2", "single", "multi", "chained", "direct"])
    );
    assert_eq!(
        show(&env, "single"),
        json!({ "copy.txt": "one", "kind.txt": "file\n" })
    );
    assert_eq!(
        show(&env, "multi"),
        json!({ "names.txt": "0000\n0001\n", "joined.txt": "twoone" })
    );
    // `DAG_NODE` is not passed (it is per path, and the key is shared between paths).
    assert_eq!(show(&env, "chained"), json!({ "out.txt": "onehi-" }));
    assert_eq!(show(&env, "direct"), json!({ "argv.txt": "zero" }));
    // Outputs are typed `file`, in declared order.
    let x = env.explain("multi");
    assert_eq!(x["outputs"][0]["name"], "names.txt");
    assert_eq!(x["outputs"][1]["name"], "joined.txt");
    assert_eq!(x["outputs"][0]["type"], "file");
}

#[test]
fn declared_output_missing_fails_naming_it() {
    let env = Env::new(
        r#"
[[node]]
path = "lazy"
stage = "command"
params = { run = "echo made > made.txt; echo working", outputs = ["made.txt", "missing.txt"] }
"#,
    );
    let (code, v) = env.run_json(&[]);
    assert_eq!(code, 1, "{v:#}");
    let f = &v["failed"][0];
    assert_eq!(f["path"], "lazy");
    let err = f["error"].as_str().unwrap();
    assert!(
        err.starts_with("declared output `missing.txt` was not produced"),
        "{err}"
    );
    assert_eq!(f["log_tail"], "working");
}
