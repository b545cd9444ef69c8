//! Over the same 200 sampled designs, Table A2 step 2b (rotation) and step 5b (upward
//! translation) each act for some design, and positioning is deterministic (same bytes).

use std::collections::BTreeMap;

use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::testkit::sample_seat;

#[test]
fn rotation_and_leg_raise_steps_both_occur() {
    let st = OccupantSettings::default();
    let model = OccupantModel::build(&st).unwrap();
    let seeds = catalog(&st).unwrap();
    let cfg = PositionSettings::default();
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for i in 0..200u64 {
        let p = position(&model, &seeds, &sample_seat(i).seat, &cfg).unwrap();
        for s in &p.steps_acted {
            *counts.entry(s.table_a2_id()).or_default() += 1;
        }
        assert_eq!(p.steps_acted[0].table_a2_id(), "1");
    }
    assert!(counts.get("2b").copied().unwrap_or(0) > 0, "{counts:?}");
    assert!(counts.get("5b").copied().unwrap_or(0) > 0, "{counts:?}");
    assert_eq!(counts["1"], 200);
    assert_eq!(
        counts.get("2a").copied().unwrap_or(0) + counts["2b"],
        200,
        "{counts:?}"
    );

    let seat = sample_seat(7).seat;
    let a = postcard::to_allocvec(&position(&model, &seeds, &seat, &cfg).unwrap()).unwrap();
    let b = postcard::to_allocvec(&position(&model, &seeds, &seat, &cfg).unwrap()).unwrap();
    assert_eq!(a, b);
}
