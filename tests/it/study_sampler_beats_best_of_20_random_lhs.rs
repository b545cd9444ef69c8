//! The annealed design of 30 points beats the best of 20 random Latin hypercubes of the same
//! size on phi_p AND on the minimum distance, over every study coordinate (the mixed
//! criterion) and over the continuous coordinates alone, and on the centred L2 discrepancy;
//! every active continuous column stays Latin (one point per stratum).

use dag::study::{
    Metric, ParamSpace, Realizer, RuleSettings, SamplerSettings, UnitPoint, centred_l2_discrepancy,
    min_distance, phi_p, random_lhs, sample,
};

#[test]
fn annealed_30_point_design_beats_best_of_20_random_lhs() {
    let space = ParamSpace::default();
    let rules = RuleSettings::default();
    let mask = Realizer::new(&space, &rules).unwrap().active_mask();
    // Every coordinate the default space and rules can vary: 11 continuous (cushion length 1
    // has its own coordinate in the A6 band) + 7 categorical.
    assert_eq!(mask.count(), 18);
    let proj = |v: &[UnitPoint], levels: bool| {
        v.iter()
            .map(|p| {
                let mut q = mask.project(p);
                if !levels {
                    q.levels.clear();
                }
                q
            })
            .collect::<Vec<_>>()
    };
    let p = 50.0;
    for seed in [1u64, 2, 3] {
        let settings = SamplerSettings {
            seed,
            ..SamplerSettings::default()
        };
        let ours = sample(&space, &rules, &settings, 30, &[]).unwrap();
        let lhs: Vec<_> = (0..20)
            .map(|k| random_lhs(&space, &rules, 30, 1000 + 20 * seed + k).unwrap())
            .collect();
        for (label, levels) in [("mixed", true), ("continuous", false)] {
            let (mut best_phi, mut best_min) = (f64::INFINITY, 0.0f64);
            for l in &lhs {
                let l = proj(l, levels);
                best_phi = best_phi.min(phi_p(&l, p, Metric::Euclidean));
                best_min = best_min.max(min_distance(&l, Metric::Euclidean));
            }
            let o = proj(&ours, levels);
            let (phi, dmin) = (
                phi_p(&o, p, Metric::Euclidean),
                min_distance(&o, Metric::Euclidean),
            );
            eprintln!(
                "seed {seed} {label}: phi_p {phi:.4} vs best LHS {best_phi:.4}; min d {dmin:.4} vs {best_min:.4}"
            );
            assert!(
                phi < best_phi,
                "seed {seed} {label}: phi_p {phi} not below {best_phi}"
            );
            assert!(
                dmin > best_min,
                "seed {seed} {label}: min d {dmin} not above {best_min}"
            );
        }
        let cd = centred_l2_discrepancy(&proj(&ours, false));
        let best_cd = lhs
            .iter()
            .map(|l| centred_l2_discrepancy(&proj(l, false)))
            .fold(f64::INFINITY, f64::min);
        eprintln!("seed {seed}: CD2 {cd:.5} vs best LHS {best_cd:.5}");
        assert!(cd < best_cd, "seed {seed}: CD2 {cd} not below {best_cd}");
        // Swaps keep every active continuous column Latin.
        let o = proj(&ours, false);
        for k in 0..o[0].continuous.len() {
            let mut strata: Vec<usize> = o
                .iter()
                .map(|q| ((q.continuous[k] * 30.0) as usize).min(29))
                .collect();
            strata.sort();
            assert_eq!(
                strata,
                (0..30).collect::<Vec<_>>(),
                "seed {seed} column {k}"
            );
        }
    }
}
