//! The lap belt's geometry answers to the restraint geometry: the forward lap anchor gives
//! a steeper lap belt (side view) than the aft one; a lower lap guide puts the lap belt
//! lower against the ASIS.

use super::route_fixture::{routed, spec};
use dag::booster::{LapGuide, ShoulderGuide};
use dag::scene::{LapAnchorChoice, RouteSettings};

#[test]
fn forward_anchor_gives_a_steeper_lap_belt_than_aft() {
    let s = spec(LapGuide::Fixed, ShoulderGuide::Fixed);
    let f = routed(&s, LapAnchorChoice::Forward, &RouteSettings::default());
    let a = routed(&s, LapAnchorChoice::Aft, &RouteSettings::default());
    assert!(
        f.fit.lap_belt_angle_deg > a.fit.lap_belt_angle_deg + 5.0,
        "forward {:.1} deg, aft {:.1} deg",
        f.fit.lap_belt_angle_deg,
        a.fit.lap_belt_angle_deg
    );
}

#[test]
fn lower_lap_guide_moves_the_lap_belt_lower_on_the_pelvis() {
    let mut high = spec(LapGuide::Fixed, ShoulderGuide::Fixed);
    high.lap_guide_z_mm = 80.0;
    let mut low = high.clone();
    low.lap_guide_z_mm = 0.0;
    let s = RouteSettings {
        routing_ms: 30.0,
        ..RouteSettings::default()
    };
    let h = routed(&high, LapAnchorChoice::Forward, &s);
    let l = routed(&low, LapAnchorChoice::Forward, &s);
    assert!(
        l.fit.lap_belt_to_asis_mm < h.fit.lap_belt_to_asis_mm,
        "low guide {:.1} mm, high guide {:.1} mm from the ASIS",
        l.fit.lap_belt_to_asis_mm,
        h.fit.lap_belt_to_asis_mm
    );
}
