//! Routing on the embedded solver for the routing tests: a booster spec built on the
//! default bench, the default occupant placed upright and settled for 100 ms, then routed
//! with the given settings.
#![allow(dead_code)]

use dag::booster::{
    BenchSettings, BoosterSettings, BoosterSpec, BoosterType, LapGuide, ShoulderGuide, build,
    build_bench,
};
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::scene::{
    LapAnchorChoice, RouteSettings, Routed, SettleSettings, Settled, route, seat_geometry, settle,
};
use dag::testkit;

/// The reference booster with the given guides: a full booster for a fixed shoulder guide,
/// a backless one otherwise (Appendix F: full boosters all used the fixed guide).
pub fn spec(lap: LapGuide, shoulder: ShoulderGuide) -> BoosterSpec {
    let mut s = testkit::reference_spec();
    s.lap_guide_type = lap;
    s.shoulder_guide_type = shoulder;
    if shoulder != ShoulderGuide::Fixed {
        s.booster_type = BoosterType::Backless;
        s.seatback_depth_bight_mm = 0.0;
        s.seatback_depth_300_mm = 0.0;
    }
    s
}

/// Build, place, settle and route `spec` for `anchor` with `settings`.
pub fn routed(spec: &BoosterSpec, anchor: LapAnchorChoice, settings: &RouteSettings) -> Routed {
    routed_and_settled(spec, anchor, settings).1
}

/// As [`routed`], with the settled state it was routed on.
pub fn routed_and_settled(
    spec: &BoosterSpec,
    anchor: LapAnchorChoice,
    settings: &RouteSettings,
) -> (Settled, Routed) {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let booster = build(spec, &bench, &BoosterSettings::default()).unwrap();
    let occ = OccupantSettings::default();
    let model = OccupantModel::build(&occ).unwrap();
    let seeds = catalog(&occ).unwrap();
    let seat = seat_geometry(&booster, &bench, 19.0);
    let placement = position(&model, &seeds, &seat, &PositionSettings::default()).unwrap();
    let ss = SettleSettings {
        duration_ms: 100.0,
        ..Default::default()
    };
    let settled = settle(&model, &placement, &seat, &booster, &bench.seat(), &ss).unwrap();
    let anchors = match anchor {
        LapAnchorChoice::Forward => &bench.lap_anchors_forward,
        LapAnchorChoice::Aft => &bench.lap_anchors_aft,
    };
    let s = RouteSettings {
        lap_anchor: anchor,
        ..settings.clone()
    };
    let r = route(&model, &settled, &booster, &bench, anchors, &s).unwrap();
    (settled, r)
}
