//! The annealed maximin design of 30 points over every study coordinate beats the best of 20
//! random Latin hypercubes of the same size on phi_p AND on the minimum distance.

use dag::study::{
    Metric, ParamSpace, Realizer, RuleSettings, SamplerSettings, UnitPoint, min_distance, phi_p,
    random_lhs, sample,
};

#[test]
fn annealed_30_point_design_beats_best_of_20_random_lhs() {
    let space = ParamSpace::default();
    let rules = RuleSettings::default();
    let mask = Realizer::new(&space, &rules).unwrap().active_mask();
    // Every coordinate the default space and rules can vary: 11 continuous (cushion length 1
    // has its own coordinate in the A6 band) + 7 categorical.
    assert_eq!(mask.count(), 18);
    let proj = |v: &[UnitPoint]| v.iter().map(|p| mask.project(p)).collect::<Vec<_>>();
    let p = 50.0;
    for seed in [1u64, 2, 3] {
        let settings = SamplerSettings {
            seed,
            ..SamplerSettings::default()
        };
        let ours = proj(&sample(&space, &rules, &settings, 30, &[]).unwrap());
        let (mut best_phi, mut best_min) = (f64::INFINITY, 0.0f64);
        for k in 0..20 {
            let lhs = proj(&random_lhs(&space, &rules, 30, 1000 + 20 * seed + k).unwrap());
            best_phi = best_phi.min(phi_p(&lhs, p, Metric::Euclidean));
            best_min = best_min.max(min_distance(&lhs, Metric::Euclidean));
        }
        let (phi, dmin) = (
            phi_p(&ours, p, Metric::Euclidean),
            min_distance(&ours, Metric::Euclidean),
        );
        eprintln!(
            "seed {seed}: phi_p {phi:.4} vs best LHS {best_phi:.4}; min d {dmin:.4} vs {best_min:.4}"
        );
        assert!(
            phi < best_phi,
            "seed {seed}: phi_p {phi} not below {best_phi}"
        );
        assert!(
            dmin > best_min,
            "seed {seed}: min distance {dmin} not above {best_min}"
        );
    }
}
