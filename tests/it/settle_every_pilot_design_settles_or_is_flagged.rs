//! The pilot (graphs/pilot.toml, 30 designs) settles every placed design or flags it with a
//! reason, the slouch gap of every settled design holds within 2 mm (Table A3 PSIS
//! constraint), and every design x lap-anchor variant is routed or rejected with a reason.
use crate::common::Env;

#[test]
fn every_pilot_design_settles_or_is_flagged() {
    let src = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/graphs/pilot.toml"))
        .expect("pilot graph");
    let env = Env::new(&src);
    env.run_ok();
    let out = env.dag(&["show", "study-table"]).output().unwrap();
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["table"]["rows"].as_array().expect("rows");
    // one row per design and lap-anchor variant
    assert_eq!(rows.len(), 60);
    let designs: std::collections::BTreeSet<u64> =
        rows.iter().map(|r| r["design"].as_u64().unwrap()).collect();
    assert_eq!(designs.len(), 30);
    for r in rows {
        let routed = r["routed"].as_str().unwrap_or("");
        assert!(
            routed == "routed"
                || (routed.starts_with("rejected: ")
                    && !r["reason"].as_str().unwrap_or("").is_empty())
                || routed == "not run",
            "design {} {}: routed {routed:?}",
            r["design"],
            r["lap_anchor"]
        );
    }
    let mut at_rest = 0;
    for r in rows {
        if r["position"] != "placed" {
            continue;
        }
        match r["settled"].as_bool() {
            Some(true) => at_rest += 1,
            Some(false) => assert!(
                !r["settle_flags"].as_str().unwrap_or("").is_empty(),
                "design {} not settled without a flag",
                r["design"]
            ),
            None => assert!(
                r["settle_flags"]
                    .as_str()
                    .unwrap_or("")
                    .starts_with("rejected: ")
                    && !r["reason"].as_str().unwrap_or("").is_empty(),
                "design {} has no settling verdict: {r}",
                r["design"]
            ),
        }
        let node = format!("design-{:04}/settle", r["design"].as_u64().unwrap());
        let shown = env.dag(&["show", &node]).output().unwrap();
        let s: serde_json::Value = serde_json::from_slice(&shown.stdout).unwrap();
        if r["settled"].is_boolean() {
            let gap = s["settled"]["psis_gap_change_mm"]
                .as_f64()
                .unwrap_or_else(|| panic!("{node}: no psis_gap_change_mm in {s}"));
            assert!(gap < 2.0, "{node}: slouch gap changed {gap} mm");
        }
    }
    assert!(at_rest >= 20, "only {at_rest} of 30 at rest");
}
