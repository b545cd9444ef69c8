//! Growing a study from 30 to 40 designs keeps the first 30 points (and designs)
//! bit-identical, is deterministic, and the 40-point set still beats random LHS.

use dag::study::{
    Metric, ParamSpace, Realizer, RuleSettings, SamplerSettings, UnitPoint, min_distance, phi_p,
    random_lhs, sample, sample_designs,
};

#[test]
fn grow_30_to_40_keeps_the_first_30_and_still_beats_random_lhs() {
    let space = ParamSpace::default();
    let rules = RuleSettings::default();
    let settings = SamplerSettings::default();
    let (first, first_designs) = sample_designs(&space, &rules, &settings, 30, &[]).unwrap();
    let (grown, grown_designs) = sample_designs(&space, &rules, &settings, 40, &first).unwrap();
    assert_eq!(grown.len(), 40);
    for (a, b) in first.iter().zip(&grown) {
        let bits = |p: &UnitPoint| p.continuous.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(a), bits(b));
        assert_eq!(a.levels, b.levels);
    }
    assert_eq!(&grown_designs[..30], &first_designs[..]);

    // Deterministic given (seed, existing, n).
    let again = sample(&space, &rules, &settings, 40, &first).unwrap();
    assert_eq!(again, grown);

    // The new points are not copies of old ones and the whole set is space-filling.
    let mask = Realizer::new(&space, &rules).unwrap().active_mask();
    let proj = |v: &[UnitPoint]| v.iter().map(|p| mask.project(p)).collect::<Vec<_>>();
    let ours = proj(&grown);
    let (mut best_phi, mut best_min) = (f64::INFINITY, 0.0f64);
    for k in 0..20 {
        let lhs = proj(&random_lhs(&space, &rules, 40, 500 + k).unwrap());
        best_phi = best_phi.min(phi_p(&lhs, 50.0, Metric::Euclidean));
        best_min = best_min.max(min_distance(&lhs, Metric::Euclidean));
    }
    let (phi, dmin) = (
        phi_p(&ours, 50.0, Metric::Euclidean),
        min_distance(&ours, Metric::Euclidean),
    );
    eprintln!("grown: phi_p {phi:.4} vs best LHS {best_phi:.4}; min d {dmin:.4} vs {best_min:.4}");
    assert!(phi < best_phi && dmin > best_min);
}

#[test]
fn asking_for_fewer_than_existing_is_an_error() {
    let space = ParamSpace::default();
    let rules = RuleSettings::default();
    let settings = SamplerSettings {
        iterations: 100,
        ..SamplerSettings::default()
    };
    let pts = sample(&space, &rules, &settings, 5, &[]).unwrap();
    assert!(sample(&space, &rules, &settings, 4, &pts).is_err());
}
