//! The seed catalog holds 30 distinct postures ordered by recline then knee extension; none
//! puts a joint past its range stop or interpenetrates itself; each seed computed alone equals
//! its catalog entry.

use dag::occupant::interference::self_clearance;
use dag::occupant::{LandmarkId, OccupantModel, OccupantSettings, catalog, seed};

#[test]
fn thirty_ordered_distinct_valid_seeds() {
    let st = OccupantSettings::default();
    let model = OccupantModel::build(&st).unwrap();
    let seeds = catalog(&st).unwrap();
    assert_eq!(seeds.len(), 30);
    for (k, s) in seeds.iter().enumerate() {
        assert_eq!((s.recline_index, s.extension_index), (k / 6, k % 6));
        // ordered: recline grows with the recline index, knee flexion falls with extension
        if s.extension_index > 0 {
            let prev = &seeds[k - 1];
            assert!(s.knee_flexion_deg < prev.knee_flexion_deg);
            assert_eq!(s.recline_deg, prev.recline_deg);
        } else if k > 0 {
            assert!(s.recline_deg > seeds[k - 6].recline_deg);
        }
        // joints within their stops
        let rv = model.joint_rotation_vectors_rad(&s.state);
        for (j, r) in model.joints.iter().zip(&rv) {
            assert!(j.within_range(*r, 1e-9), "seed {k}: {:?} at {r:?}", j.id);
        }
        // no self-interpenetration of non-neighbouring segments
        let c = self_clearance(&model, &s.state);
        assert!(c.gap_mm > 0.0, "seed {k}: {:?}", c);
    }
    // the legs keep their reference orientation under recline: the knee-ankle line of the
    // reference extension is the same for every recline
    let shank = |s: &dag::occupant::Seed| {
        let k = s.state.landmark(LandmarkId::KneeL).unwrap();
        let a = s.state.landmark(LandmarkId::AnkleL).unwrap();
        [a[0] - k[0], a[2] - k[2]]
    };
    for r in 1..5 {
        let (a, b) = (shank(&seeds[0]), shank(&seeds[r * 6]));
        assert!((a[0] - b[0]).abs() < 1e-9 && (a[1] - b[1]).abs() < 1e-9);
    }
    // 30 distinct postures
    for i in 0..30 {
        for j in i + 1..30 {
            assert_ne!(seeds[i].state, seeds[j].state, "seeds {i} and {j} coincide");
        }
    }
    // one seed alone is its catalog entry, bit for bit
    let alone = seed(3, 4, &st).unwrap();
    assert_eq!(
        postcard::to_allocvec(&alone).unwrap(),
        postcard::to_allocvec(&seeds[22]).unwrap()
    );
}
