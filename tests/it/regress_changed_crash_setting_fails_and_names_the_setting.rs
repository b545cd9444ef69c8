//! A crash setting changed in a copy of the smoke graph moves the metrics: `dag regress`
//! exits 1 and names the changed setting, on the crash node, as the cause of every moved
//! row; the seed pack still covers everything up to settling.
use crate::common::{regress_json, regress_text, repo_file, seeded_smoke, smoke_graph};

#[test]
fn changed_crash_setting_fails_and_is_named_as_the_cause() {
    let edited = smoke_graph(Some(("crash", "tighten_ms = 20.0")));
    let want = format!(
        "setting tighten_ms {:.1} → 20.0 (defaults)",
        dag::scene::CrashSettings::default().tighten_ms
    );
    let (env, expected) = seeded_smoke(&edited);
    assert_eq!(env.run_ok(), expected);
    let (code, v) = regress_json(&env, &repo_file("seeds/smoke-baseline.csv"), &[]);
    assert_eq!(code, 1, "regress should find the change: {v:#}");
    let moved = v["comparison"]["moved"].as_array().unwrap();
    assert!(!moved.is_empty(), "{v:#}");
    for r in moved {
        let variant = format!(
            "{}/{}",
            r["design"].as_str().unwrap(),
            r["lap_anchor"].as_str().unwrap()
        );
        let causes = v["causes"][&variant].as_array().unwrap();
        assert_eq!(causes.len(), 1, "{variant}: {causes:#?}");
        let c = &causes[0];
        let d: u32 = r["design"].as_str().unwrap().parse().unwrap();
        assert_eq!(
            c["node"],
            format!("design-{d:04}/crash-{}", r["lap_anchor"].as_str().unwrap())
        );
        assert_eq!(c["changes"][0], want.as_str(), "{c:#}");
    }
    // The human report says the same.
    let (code, text) = regress_text(&env, &repo_file("seeds/smoke-baseline.csv"));
    assert_eq!(code, 1);
    assert!(
        text.contains("why: design-0000/crash-") && text.contains(&want),
        "{text}"
    );
}
