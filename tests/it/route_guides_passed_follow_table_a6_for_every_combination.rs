//! Every lap guide (wide, narrow, flexible, fixed) with every shoulder guide (free,
//! flexible, fixed) routes through exactly the guides Table A6 lists: sliprings SR1-SR5 as
//! rings, the wide guide as the contact parts WC1/WC2 with the webbing lying in their
//! channels. The check is on the threading, so the run is cut after 20 ms of tightening
//! (the routing run's own behaviour is the subject of the other routing tests). The check is on the threading, so the run is cut after 20 ms of tightening
//! (the routing run's own behaviour is the subject of the other routing tests).

use super::route_fixture::{routed, spec};
use dag::booster::{LapGuide, ShoulderGuide};
use dag::scene::{LapAnchorChoice, RouteSettings};

/// Table A6, row by lap guide, column by shoulder guide.
fn table_a6(lap: LapGuide, shoulder: ShoulderGuide) -> Vec<&'static str> {
    let mut v: Vec<&str> = match lap {
        LapGuide::Wide => vec!["SR3", "WC1", "WC2"],
        LapGuide::Narrow => vec!["SR2", "SR3", "SR4", "SR5"],
        LapGuide::Flexible | LapGuide::Fixed => vec!["SR3", "SR4", "SR5"],
    };
    if shoulder != ShoulderGuide::Free {
        v.push("SR1");
    }
    v.sort();
    v
}

#[test]
fn twelve_guide_combinations_pass_the_table_a6_guides() {
    let mut wrong = Vec::new();
    for lap in [
        LapGuide::Wide,
        LapGuide::Narrow,
        LapGuide::Flexible,
        LapGuide::Fixed,
    ] {
        for shoulder in [
            ShoulderGuide::Free,
            ShoulderGuide::Flexible,
            ShoulderGuide::Fixed,
        ] {
            let short = RouteSettings {
                routing_ms: 20.0,
                ..RouteSettings::default()
            };
            let r = routed(&spec(lap, shoulder), LapAnchorChoice::Forward, &short);
            let want = table_a6(lap, shoulder);
            if r.sliprings != want {
                wrong.push(format!(
                    "{lap:?} x {shoulder:?}: {:?}, Table A6 {want:?}",
                    r.sliprings
                ));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}
