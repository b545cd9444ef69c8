//! Sample `n` designs with the default settings (seed from the second argument; a third
//! argument `free` drops the feasibility constraint), build each booster on the default
//! bench and print the rejections by check and every continuous parameter's sampled range.
//!
//! `cargo run --release --example sample_report -- 1000 1`
use dag::booster::{BenchSettings, BoosterError, BoosterSettings, build, build_bench, check};
use dag::study::{ParamSpace, RuleSettings, SamplerSettings, sample_designs_with};
use std::collections::BTreeMap;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).map(|s| s.parse().unwrap()).unwrap_or(200);
    let seed: u64 = args.get(2).map(|s| s.parse().unwrap()).unwrap_or(1);
    let settings = SamplerSettings {
        seed,
        ..SamplerSettings::default()
    };
    let constrained = args.get(3).map(|s| s != "free").unwrap_or(true);
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let bs = BoosterSettings::default();
    let t = std::time::Instant::now();
    let (_, designs) = sample_designs_with(
        &ParamSpace::default(),
        &RuleSettings::default(),
        &settings,
        n,
        &[],
        &mut |d| !constrained || check(&d.booster, &bench, &bs).is_ok(),
    )
    .unwrap();
    let took = t.elapsed();
    let mut by_check: BTreeMap<String, usize> = BTreeMap::new();
    for d in &designs {
        match build(&d.booster, &bench, &BoosterSettings::default()) {
            Ok(_) => {}
            Err(BoosterError::Rejected(r)) => {
                *by_check.entry(r.check.to_string()).or_default() += 1
            }
            Err(e) => panic!("design {}: {e}", d.index),
        }
    }
    let rejected: usize = by_check.values().sum();
    println!(
        "n {n} seed {seed} constrained {constrained}: sampled in {:.2} s; rejected {rejected} ({:.1} %) {by_check:?}",
        took.as_secs_f64(),
        100.0 * rejected as f64 / n as f64
    );
    let flat: Vec<_> = designs.iter().map(|d| d.to_flat()).collect();
    let mut names: Vec<String> = flat[0]
        .iter()
        .filter(|(_, v)| v.is_f64())
        .map(|(k, _)| k.clone())
        .collect();
    names.sort();
    for name in names {
        let vals: Vec<f64> = flat
            .iter()
            .filter(|f| {
                // seatback and shoulder-guide values only where the design uses them
                let full = f["booster_type"] == "full";
                let angled = f["lap_guide_type"] == "wide" || f["lap_guide_type"] == "narrow";
                !((name.starts_with("seatback") || name.starts_with("shoulder")) && !full)
                    && (name != "lap_guide_angle_deg" || angled)
            })
            .map(|f| f[&name].as_f64().unwrap())
            .collect();
        let lo = vals.iter().cloned().fold(f64::INFINITY, f64::min);
        let hi = vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        println!("  {name:28} {lo:8.1} .. {hi:8.1}");
    }
}
