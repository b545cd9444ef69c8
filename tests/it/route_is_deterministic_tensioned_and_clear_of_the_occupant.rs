//! A routed belt is a function of its inputs (the same run twice gives the same path to the
//! bit), ends pulled by the retractor's spool force, and does not penetrate the occupant.

use super::route_fixture::{routed, spec};
use dag::booster::{LapGuide, ShoulderGuide};
use dag::scene::{BeltFlag, LapAnchorChoice, RouteSettings};

#[test]
fn same_inputs_give_the_same_belt() {
    let s = spec(LapGuide::Narrow, ShoulderGuide::Fixed);
    let a = routed(&s, LapAnchorChoice::Forward, &RouteSettings::default());
    let b = routed(&s, LapAnchorChoice::Forward, &RouteSettings::default());
    assert_eq!(a, b);
}

#[test]
fn retractor_pretensions_the_belt_and_it_stays_out_of_the_occupant() {
    let s = spec(LapGuide::Narrow, ShoulderGuide::Fixed);
    let r = routed(&s, LapAnchorChoice::Forward, &RouteSettings::default());
    // the retractor holds its element at the spool force (paper: 14 N)
    assert!(
        (r.pretension_kn - 0.014).abs() < 1e-9,
        "{}",
        r.pretension_kn
    );
    assert!(
        !r.flags.contains(&BeltFlag::PenetratesOccupant),
        "{:?}",
        r.flags
    );
    // the shoulder belt is tensioned: some pull reaches the chest
    let chest = r
        .spans
        .iter()
        .find(|s| s.to == "SR1")
        .expect("shoulder span");
    assert!(chest.tension_kn > 0.0, "{chest:?}");
}
