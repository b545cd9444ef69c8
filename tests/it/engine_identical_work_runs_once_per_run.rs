//! Two node paths doing identical work (same stage, params and input bytes) share one key:
//! in one run the work executes once, even when both become ready together on two workers,
//! and the other path reuses the result (it is reported cached and holds the same outputs).
use crate::common;
use common::Env;

const GRAPH: &str = r#"
[[node]]
path = "root"
stage = "text"
params = { text = "r" }

[[node]]
path = "variant-a/settle"
stage = "fold"
params = { sleep_ms = 300, salt = 1 }
inputs = { in = "root" }

[[node]]
path = "variant-b/settle"
stage = "fold"
params = { sleep_ms = 300, salt = 1 }
inputs = { in = "root" }

[[node]]
path = "variant-a/crash"
stage = "fold"
params = { salt = "a" }
inputs = { in = "variant-a/settle" }

[[node]]
path = "variant-b/crash"
stage = "fold"
params = { salt = "b" }
inputs = { in = "variant-b/settle" }
"#;

#[test]
fn identical_work_executes_once() {
    let env = Env::new(GRAPH);
    let (code, v) = env.run_json(&["-j", "2"]);
    assert_eq!(code, 0, "{v}");
    let executed = common::executed(&v);
    let settles: Vec<&String> = executed.iter().filter(|p| p.ends_with("/settle")).collect();
    assert_eq!(settles.len(), 1, "the shared work ran once: {executed:?}");
    assert_eq!(v["cached"], 1);
    assert!(executed.contains("variant-a/crash") && executed.contains("variant-b/crash"));
    let a = env.explain("variant-a/settle");
    let b = env.explain("variant-b/settle");
    assert_eq!(a["outputs"], b["outputs"]);
    assert_eq!(a["key"], b["key"]);
    assert!(env.run_ok().is_empty());
}
