//! The routed shoulder belt lies across the front of the chest: at mid-sternum height it is
//! ahead of the chest's mid-depth (the torso was pushed into it from behind, paper Appendix
//! F), for a full booster with a fixed guide, a backless one with a flexible guide and one
//! with none. (Before the stock belt was carried in front of the torso, the straight line
//! from the buckle to the upper guide ran along the flank and behind the torso.)

use super::route_fixture::{routed_and_settled, spec};
use dag::booster::{LapGuide, ShoulderGuide};
use dag::geom::na::v3;
use dag::occupant::LandmarkId;
use dag::scene::{BeltFlag, LapAnchorChoice, RouteSettings};

#[test]
fn shoulder_belt_crosses_the_chest_ahead_of_its_mid_depth() {
    for (lap, shoulder) in [
        (LapGuide::Fixed, ShoulderGuide::Fixed),
        (LapGuide::Narrow, ShoulderGuide::Flexible),
        (LapGuide::Wide, ShoulderGuide::Free),
    ] {
        let s = spec(lap, shoulder);
        let (settled, r) =
            routed_and_settled(&s, LapAnchorChoice::Forward, &RouteSettings::default());
        let lm = |id| {
            v3(settled
                .landmarks
                .iter()
                .find(|l| l.id == id)
                .unwrap()
                .position_mm)
        };
        let (sternum, t4) = (lm(LandmarkId::Sternum), lm(LandmarkId::T4));
        let fwd = (sternum - t4).normalize();
        // the shoulder belt from the buckle to the D-ring, where it crosses the sternum's
        // height
        let from = r.spans.iter().position(|sp| sp.from == "SR3").unwrap();
        let path: Vec<_> = r.spans[from..]
            .iter()
            .flat_map(|sp| sp.path_mm.iter().map(|p| v3(*p)))
            .collect();
        let at = path
            .windows(2)
            .find_map(|w| {
                let (a, b) = (w[0], w[1]);
                ((a.z - sternum.z) * (b.z - sternum.z) <= 0.0 && a.z != b.z)
                    .then(|| a + (b - a) * ((sternum.z - a.z) / (b.z - a.z)))
            })
            .expect("the shoulder belt reaches the sternum's height");
        let ahead = (at - sternum).dot(&fwd);
        let half_depth = 0.5 * (sternum - t4).norm();
        assert!(
            ahead > -half_depth,
            "{lap:?}/{shoulder:?}: the shoulder belt is {ahead:.0} mm ahead of the sternum, \
             behind the chest's mid-depth ({half_depth:.0} mm back)"
        );
        assert!(
            !r.flags.contains(&BeltFlag::BehindTorso),
            "{lap:?}/{shoulder:?}: {:?}",
            r.flags
        );
        // and across the chest, not beside it
        assert!(
            r.fit.shoulder_belt_midsternum_mm.abs() < 100.0,
            "{lap:?}/{shoulder:?}: {:.0} mm from the centreline at mid-sternum",
            r.fit.shoulder_belt_midsternum_mm
        );
    }
}
