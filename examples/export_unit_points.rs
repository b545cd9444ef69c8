//! Write the sampler's unit points for the benchmark script: the active coordinates of a
//! constrained default-settings sample of `n` designs, one row per design (continuous
//! columns `c*` in [0, 1], then level indices `l*`), plus a `#levels` comment line with each
//! level column's number of levels.
//!
//! `cargo run --release --example export_unit_points -- N SEED OUT.csv [free]`
//! Optional environment overrides for experiments: `MIXED_WEIGHT`, `DISCREPANCY_WEIGHT`,
//! `MOVES_PER_POINT`, `MAX_PAIR_UPDATES`.
use dag::booster::{BenchSettings, BoosterSettings, build_bench, check};
use dag::study::{ParamSpace, Realizer, RuleSettings, SamplerSettings, sample_designs_with};
use std::fmt::Write as _;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args[1].parse().expect("N");
    let seed: u64 = args[2].parse().expect("SEED");
    let out = &args[3];
    let constrained = args.get(4).map(|s| s != "free").unwrap_or(true);
    let mut settings = SamplerSettings {
        seed,
        ..SamplerSettings::default()
    };
    if let Ok(v) = std::env::var("MIXED_WEIGHT") {
        settings.mixed_weight = v.parse().expect("MIXED_WEIGHT");
    }
    if let Ok(v) = std::env::var("DISCREPANCY_WEIGHT") {
        settings.discrepancy_weight = v.parse().expect("DISCREPANCY_WEIGHT");
    }
    if let Ok(v) = std::env::var("MAX_PAIR_UPDATES") {
        settings.max_pair_updates = v.parse().expect("MAX_PAIR_UPDATES");
    }
    if let Ok(v) = std::env::var("MOVES_PER_POINT") {
        settings.moves_per_point = v.parse().expect("MOVES_PER_POINT");
    }
    let (space, rules) = (ParamSpace::default(), RuleSettings::default());
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let bs = BoosterSettings::default();
    let t = std::time::Instant::now();
    let (points, _) = sample_designs_with(&space, &rules, &settings, n, &[], &mut |d| {
        !constrained || check(&d.booster, &bench, &bs).is_ok()
    })
    .unwrap();
    eprintln!("sampled {n} in {:.2} s", t.elapsed().as_secs_f64());
    let realizer = Realizer::new(&space, &rules).unwrap();
    let mask = realizer.active_mask();
    let counts = realizer.level_counts();
    let proj: Vec<_> = points.iter().map(|p| mask.project(p)).collect();
    let (dc, dl) = (proj[0].continuous.len(), proj[0].levels.len());
    let mut s = String::new();
    let active_counts: Vec<String> = counts
        .iter()
        .zip(&mask.levels)
        .filter(|(_, a)| **a)
        .map(|(k, _)| k.to_string())
        .collect();
    writeln!(s, "#levels {}", active_counts.join(" ")).unwrap();
    let head: Vec<String> = (0..dc)
        .map(|i| format!("c{i}"))
        .chain((0..dl).map(|i| format!("l{i}")))
        .collect();
    writeln!(s, "{}", head.join(",")).unwrap();
    for p in &proj {
        let row: Vec<String> = p
            .continuous
            .iter()
            .map(|x| format!("{x:.17}"))
            .chain(p.levels.iter().map(|l| l.to_string()))
            .collect();
        writeln!(s, "{}", row.join(",")).unwrap();
    }
    std::fs::write(out, s).unwrap();
}
