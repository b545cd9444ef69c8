//! `dag explain --json` lists every effective setting of a node (code defaults included)
//! as `{name, value, source}`, with dotted names for nested fields and the source `graph`,
//! `defaults` or `code`; the text form lists them too.
use crate::common::Env;
use std::collections::BTreeMap;

const GRAPH: &str = r#"
[defaults.bench]
back_angle_deg = 21.0

[[node]]
path = "bench"
stage = "bench"
params = { cushion_angle_deg = 14.0 }
"#;

#[test]
fn explain_lists_every_effective_setting_with_its_source() {
    let env = Env::new(GRAPH);
    env.run_ok();
    let v = env.explain("bench");
    let settings = v["settings"].as_array().expect("settings list");
    let by_name: BTreeMap<&str, (&serde_json::Value, &str)> = settings
        .iter()
        .map(|s| {
            (
                s["name"].as_str().unwrap(),
                (&s["value"], s["source"].as_str().unwrap()),
            )
        })
        .collect();
    assert_eq!(by_name["cushion_angle_deg"].1, "graph");
    assert_eq!(by_name["cushion_angle_deg"].0, 14.0);
    assert_eq!(by_name["back_angle_deg"].1, "defaults");
    // Everything else is a code default, nested fields by dotted name.
    let code: Vec<&&str> = by_name
        .iter()
        .filter(|(_, (_, s))| *s == "code")
        .map(|(n, _)| n)
        .collect();
    assert!(code.len() > 10, "{code:?}");
    assert!(
        code.iter().any(|n| n.contains('.')),
        "no nested field: {code:?}"
    );
    assert_eq!(by_name.len(), settings.len(), "names are unique");
    // The effective params are the same tree.
    assert_eq!(v["params"]["cushion_angle_deg"], 14.0);

    let out = env.dag(&["explain", "bench"]).assert().success();
    let text = String::from_utf8_lossy(&out.get_output().stdout).to_string();
    assert!(text.contains("cushion_angle_deg = 14.0  [graph]"), "{text}");
    assert!(text.contains("back_angle_deg = 21.0  [defaults]"), "{text}");
    assert!(text.contains("[code]"), "{text}");
}
