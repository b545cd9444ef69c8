//! A baseline cell moved beyond its tolerance is reported with the metric, both values,
//! the difference and the tolerance, and `dag regress` exits 1; one moved within its
//! tolerance passes; a row missing from the baseline is reported.
use crate::common::{regress_json, regress_text, repo_file, seeded_smoke, smoke_graph};

/// The committed baseline with `f` applied to its text, and its sidecar, in `dir`.
fn tampered(dir: &std::path::Path, f: impl Fn(&str) -> String) -> std::path::PathBuf {
    let csv = std::fs::read_to_string(repo_file("seeds/smoke-baseline.csv")).unwrap();
    let p = dir.join("baseline.csv");
    std::fs::write(&p, f(&csv)).unwrap();
    std::fs::copy(
        repo_file("seeds/smoke-baseline.json"),
        dir.join("baseline.json"),
    )
    .unwrap();
    p
}

/// The index of the baseline's first data row that has a HIC36 (a completed crash).
fn first_with_hic(csv: &str) -> usize {
    let col = csv
        .lines()
        .next()
        .unwrap()
        .split(',')
        .position(|h| h == "hic36");
    let col = col.unwrap();
    (1..)
        .find(|&i| {
            !csv.lines()
                .nth(i)
                .unwrap()
                .split(',')
                .nth(col)
                .unwrap()
                .is_empty()
        })
        .unwrap()
}

/// Replaces the `hic36` cell of the baseline's first completed row with `by(old)`.
fn with_hic(csv: &str, by: impl Fn(f64) -> f64) -> (String, f64) {
    let row = first_with_hic(csv);
    let mut lines: Vec<String> = csv.lines().map(str::to_string).collect();
    let col = lines[0].split(',').position(|h| h == "hic36").unwrap();
    let mut cells: Vec<String> = lines[row].split(',').map(str::to_string).collect();
    let old: f64 = cells[col].parse().unwrap();
    cells[col] = format!("{:.3}", by(old));
    lines[row] = cells.join(",");
    (lines.join("\n") + "\n", old)
}

#[test]
fn tampered_row_is_reported_with_metric_values_and_tolerance() {
    let src = smoke_graph(None);
    let (env, expected) = seeded_smoke(&src);
    assert_eq!(env.run_ok(), expected);
    let csv = std::fs::read_to_string(repo_file("seeds/smoke-baseline.csv")).unwrap();
    let first = csv.lines().nth(first_with_hic(&csv)).unwrap().to_string();
    let (design, anchor) = {
        let mut it = first.split(',');
        (
            it.next().unwrap().to_string(),
            it.next().unwrap().to_string(),
        )
    };

    // Beyond tolerance (default: 5 or 2 %): +100.
    let (_, old) = with_hic(&csv, |x| x);
    let b = tampered(env.dir.path(), |c| with_hic(c, |x| x + 100.0).0);
    let (code, v) = regress_json(&env, &b, &[]);
    assert_eq!(code, 1, "{v:#}");
    let moved = v["comparison"]["moved"].as_array().unwrap();
    assert_eq!(moved.len(), 1, "{v:#}");
    assert_eq!(moved[0]["design"], design.as_str());
    assert_eq!(moved[0]["lap_anchor"], anchor.as_str());
    let m = &moved[0]["moved"][0];
    assert_eq!(m["column"], "hic36");
    assert_eq!(m["baseline"], format!("{:.3}", old + 100.0));
    assert_eq!(m["current"], format!("{old:.3}"));
    assert!((m["delta"].as_f64().unwrap() + 100.0).abs() < 1e-6, "{m:#}");
    assert_eq!(m["tolerance"], "±5 or ±2%");
    // Nothing upstream changed: the report says so rather than blaming a node.
    let (code, text) = regress_text(&env, &b);
    assert_eq!(code, 1);
    assert!(
        text.contains(&format!(
            "hic36 {:.3} → {old:.3} (Δ -100.000, tolerance ±5 or ±2%)",
            old + 100.0
        )) && text.contains("every node upstream has the baseline's key"),
        "{text}"
    );

    // A tolerances file widening hic36 lets the same baseline pass.
    let tol = env.dir.path().join("tol.toml");
    std::fs::write(&tol, "hic36 = { abs = 150.0 }\n").unwrap();
    let (code, v) = regress_json(&env, &b, &["--tolerances", tol.to_str().unwrap()]);
    assert_eq!(code, 0, "{v:#}");

    // Within tolerance: +1.
    let b = tampered(env.dir.path(), |c| with_hic(c, |x| x + 1.0).0);
    assert_eq!(regress_json(&env, &b, &[]).0, 0);

    // A row dropped from the baseline is reported as one the baseline lacks.
    let b = tampered(env.dir.path(), |c| {
        c.lines()
            .filter(|l| *l != first)
            .map(|l| format!("{l}\n"))
            .collect()
    });
    let (code, v) = regress_json(&env, &b, &[]);
    assert_eq!(code, 1);
    assert_eq!(
        v["comparison"]["missing_in_baseline"],
        serde_json::json!([[design, anchor]])
    );
}
