//! 1,000 designs from the constrained sampler (the booster's geometric checks inside the
//! annealer, as the `sample` stage runs it): at least 99 % build into real boosters on the
//! default bench (any that does not is listed with its check and numbers), every
//! continuous parameter's sampled range lies inside its Table II range and covers most of
//! it (no marginal collapses to a sliver), and the feasible design's maximin quality is
//! reported against the unconstrained one's.
use dag::booster::{BenchSettings, BoosterError, BoosterSettings, build, build_bench, check};
use dag::study::{
    Design, Metric, ParamSpace, Realizer, RuleSettings, SamplerSettings, UnitPoint, min_distance,
    phi_p, sample_designs, sample_designs_with,
};

/// (field, Table II range, applies to the design).
type Marginal = (&'static str, f64, f64, fn(&Design) -> bool);

fn all(_: &Design) -> bool {
    true
}
fn full(d: &Design) -> bool {
    d.booster.booster_type == dag::booster::BoosterType::Full
}
fn angled(d: &Design) -> bool {
    d.booster.lap_guide_type.has_angle()
}

const MARGINALS: [Marginal; 14] = [
    ("seatback_depth_bight_mm", 26.4, 197.0, full),
    ("total_cushion_length_mm", 207.9, 405.7, all),
    ("cushion_angle_1_deg", 55.8, 84.6, all),
    ("cushion_depth_bight_mm", 31.6, 142.8, all),
    ("cushion_breadth_mm", 293.2, 447.9, all),
    ("seatback_depth_300_mm", 48.2, 141.3, full),
    ("cushion_length_1_mm", 107.1, 288.2, all),
    ("cushion_length_2_mm", 34.3, 210.0, all),
    ("cushion_angle_2_deg", 54.7, 105.2, all),
    ("lap_guide_angle_deg", -8.7, 100.6, angled),
    ("lap_guide_x_mm", 20.6, 206.4, all),
    ("lap_guide_z_mm", -3.9, 87.2, all),
    ("shoulder_guide_x_mm", -71.0, 74.2, full),
    ("shoulder_guide_y_mm", 100.7, 264.0, full),
];

/// Smallest share of its Table II width a parameter's sampled range must cover.
const MIN_COVER: f64 = 0.85;

#[test]
fn thousand_constrained_designs_build_and_keep_table_ii_marginals() {
    let (space, rules) = (ParamSpace::default(), RuleSettings::default());
    let settings = SamplerSettings {
        seed: 9,
        ..SamplerSettings::default()
    };
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let bs = BoosterSettings::default();
    let (points, designs) = sample_designs_with(&space, &rules, &settings, 1000, &[], &mut |d| {
        check(&d.booster, &bench, &bs).is_ok()
    })
    .unwrap();

    // Build every booster (mesh and all), not just the checks the sampler ran.
    let mut rejected = Vec::new();
    for d in &designs {
        match build(&d.booster, &bench, &bs) {
            Ok(_) => {}
            Err(BoosterError::Rejected(r)) => rejected.push(format!("design {}: {r}", d.index)),
            Err(e) => panic!("design {}: {e}", d.index),
        }
    }
    eprintln!("{} of 1000 rejected: {rejected:#?}", rejected.len());
    assert!(
        rejected.len() <= 10,
        "more than 1 % rejected: {rejected:#?}"
    );

    // Marginals: inside Table II, covering at least MIN_COVER of its width.
    for (name, lo, hi, applies) in MARGINALS {
        let vals: Vec<f64> = designs
            .iter()
            .filter(|d| applies(d))
            .map(|d| d.to_flat()[name].as_f64().unwrap())
            .collect();
        let min = vals.iter().cloned().fold(f64::INFINITY, f64::min);
        let max = vals.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
        let cover = (max - min) / (hi - lo);
        eprintln!(
            "{name:26} {min:7.1} .. {max:7.1}  (Table II {lo} .. {hi}, {:.0} %)",
            100.0 * cover
        );
        assert!(
            min >= lo - 1e-9 && max <= hi + 1e-9,
            "{name}: {min}..{max} outside {lo}..{hi}"
        );
        assert!(
            cover >= MIN_COVER,
            "{name}: sampled {min:.1}..{max:.1} covers {:.0} % of Table II {lo}..{hi}",
            100.0 * cover
        );
    }

    // Maximin quality of the feasible design against the unconstrained one (same settings).
    let (free, _) = sample_designs(&space, &rules, &settings, 1000, &[]).unwrap();
    let mask = Realizer::new(&space, &rules).unwrap().active_mask();
    let proj = |v: &[UnitPoint], cont_only: bool| {
        v.iter()
            .map(|p| {
                let mut q = mask.project(p);
                if cont_only {
                    q.levels.clear();
                }
                q
            })
            .collect::<Vec<_>>()
    };
    for (label, cont_only) in [("continuous", true), ("mixed", false)] {
        let (a, b) = (proj(&points, cont_only), proj(&free, cont_only));
        let (pa, pb) = (
            phi_p(&a, 50.0, Metric::Euclidean),
            phi_p(&b, 50.0, Metric::Euclidean),
        );
        let (da, db) = (
            min_distance(&a, Metric::Euclidean),
            min_distance(&b, Metric::Euclidean),
        );
        eprintln!(
            "{label}: feasible phi_p {pa:.4} min d {da:.4}; unconstrained phi_p {pb:.4} min d {db:.4}"
        );
        // The constraint costs some spread, never most of it.
        assert!(da >= 0.8 * db, "{label}: min distance {da} vs {db}");
        assert!(pa <= 1.25 * pb, "{label}: phi_p {pa} vs {pb}");
    }
}
