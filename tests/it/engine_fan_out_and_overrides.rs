//! Templates: a `for` over two lists expands to their cross product with `{d:04}`-padded
//! paths; a lone `"{d}"` param keeps the integer type; glob inputs bind every matching path
//! in sorted order; `[defaults.<stage>]` sits beneath node params; `[[override]]` changes
//! exactly the nodes it matches (and so reruns them and their dependants, nothing else).
use crate::common;
use common::{Env, set, strings};
use serde_json::json;

const BASE: &str = r#"
[vars]
d = { range = [0, 3] }
anchor = ["forward", "aft"]

[defaults.fold]
salt = 1

[[node]]
path = "bench"
stage = "text"
params = { text = "b" }

[[node]]
path = "design-{d:04}/{anchor}/s1"
stage = "fold"
for = ["d", "anchor"]
params = { index = "{d}", value = "{anchor}-{d}" }
inputs = { in = "bench" }

[[node]]
path = "collect-forward"
stage = "fold"
params = { salt = 9 }
inputs = { in = "design-*/forward/s1" }

[[node]]
path = "wide-{w:02}"
stage = "text"
for = { w = { range = [8, 11] } }
params = { text = "w{w}" }
"#;

#[test]
fn cross_product_paths_types_and_globs() {
    let env = Env::new(BASE);
    let executed = env.run_ok();
    let mut want = set(&["bench", "collect-forward", "wide-08", "wide-09", "wide-10"]);
    for d in 0..3 {
        for a in ["forward", "aft"] {
            want.insert(format!("design-{d:04}/{a}/s1"));
        }
    }
    assert_eq!(executed, want);
    assert_eq!(env.status()["nodes"], 2 + 6 + 3);

    let x = env.explain("design-0002/aft/s1");
    assert_eq!(
        x["params"],
        json!({ "index": 2, "salt": 1, "value": "aft-2" }),
        "defaults beneath, integer kept"
    );
    // Node params win over defaults.
    assert_eq!(env.explain("collect-forward")["params"]["salt"], 9);
    // The glob bound the three forward nodes, in sorted path order.
    let ins: Vec<String> = env.explain("collect-forward")["inputs"]
        .as_array()
        .unwrap()
        .iter()
        .map(|i| i["producer"].as_str().unwrap().to_string())
        .collect();
    assert_eq!(
        ins,
        [
            "design-0000/forward/s1",
            "design-0001/forward/s1",
            "design-0002/forward/s1"
        ]
    );
    // A range var used as an interpolated string (not a lone placeholder) is text.
    let (_, shown) = common::json_of(&mut env.dag(&["show", "wide-09"]));
    assert_eq!(shown, json!({ "out": "w9" }));
}

#[test]
fn override_changes_exactly_the_matched_nodes() {
    let env = Env::new(BASE);
    env.run_ok();
    env.write(&format!(
        "{BASE}\n[[override]]\nmatch = \"design-0001/*/s1\"\nparams = {{ salt = 2 }}\n"
    ));
    let st = env.status();
    assert_eq!(
        common::paths(&st["dirty"]),
        set(&["design-0001/aft/s1", "design-0001/forward/s1"])
    );
    for d in st["dirty"].as_array().unwrap() {
        assert_eq!(d["why"], json!(["param salt changed 1 -> 2"]));
    }
    assert_eq!(common::paths(&st["pending"]), set(&["collect-forward"]));
    assert_eq!(
        env.run_ok(),
        set(&[
            "design-0001/aft/s1",
            "design-0001/forward/s1",
            "collect-forward"
        ])
    );
    assert_eq!(env.explain("design-0001/aft/s1")["params"]["salt"], 2);
    assert_eq!(env.explain("design-0000/aft/s1")["params"]["salt"], 1);

    // An exact-path override (no `*`) hits just that node.
    env.write(&format!(
        "{BASE}\n[[override]]\nmatch = \"design-0001/*/s1\"\nparams = {{ salt = 2 }}\n\n[[override]]\nmatch = \"design-0002/aft/s1\"\nparams = {{ value = \"z\" }}\n"
    ));
    assert_eq!(env.run_ok(), set(&["design-0002/aft/s1"]));
}

#[test]
fn defaults_apply_to_every_node_of_the_stage() {
    let env = Env::new(BASE);
    env.run_ok();
    env.write(&BASE.replace("[defaults.fold]\nsalt = 1", "[defaults.fold]\nsalt = 3"));
    let st = env.status();
    // Every fold node that does not set salt itself is dirty; text nodes and the node that
    // sets its own salt are not (the latter is pending on its inputs).
    let dirty = common::paths(&st["dirty"]);
    assert_eq!(dirty.len(), 6, "{st:#}");
    assert!(dirty.iter().all(|p| p.ends_with("/s1")));
    assert_eq!(strings(&st["fresh_nodes"]).len(), 4); // bench + 3 wide
    assert_eq!(env.run_ok().len(), 7);
}
