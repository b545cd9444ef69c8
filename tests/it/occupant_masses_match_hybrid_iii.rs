//! The occupant's segment masses are the Hybrid III 6-year-old's (facts.md, NHTSA data):
//! total 23.41 kg within rounding, each published group exactly.

use dag::occupant::{OccupantModel, OccupantSettings, SegmentId};

#[test]
fn masses_sum_to_23_41_kg_and_match_each_group() {
    let m = OccupantModel::build(&OccupantSettings::default()).unwrap();
    let mass =
        |ids: &[SegmentId]| -> f64 { ids.iter().map(|i| m.segments[i.index()].mass_kg).sum() };
    use SegmentId::*;
    // facts.md total 23.41 kg; the published parts add to 23.407 kg
    assert!(
        (m.total_mass_kg() - 23.41).abs() < 0.005,
        "{}",
        m.total_mass_kg()
    );
    let groups: [(&[SegmentId], f64); 8] = [
        (&[Head], 3.475),
        (&[Neck], 0.544),
        (&[UpperTorso], 5.557),
        (&[Abdomen, Pelvis], 6.237),
        (&[UpperArmL, UpperArmR], 0.953),
        (&[LowerArmL, LowerArmR], 1.243),
        (&[ThighL, ThighR], 2.903),
        (&[LowerLegL, LowerLegR], 2.495),
    ];
    for (ids, kg) in groups {
        assert!(
            (mass(ids) - kg).abs() < 1e-12,
            "{ids:?}: {} vs {kg}",
            mass(ids)
        );
    }
    // left/right halves are equal, and the body list is in SegmentId order
    assert_eq!(
        m.segments[ThighL.index()].mass_kg,
        m.segments[ThighR.index()].mass_kg
    );
    for (i, s) in m.segments.iter().enumerate() {
        assert_eq!(s.id.index(), i);
        if let Some(p) = s.parent {
            assert!((p as usize) < i, "parents come before children");
        }
    }
}
