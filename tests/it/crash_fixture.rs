//! A crash on the embedded solver for the crash tests: a booster spec routed with
//! `route_fixture` (default bench and occupant, settled for 100 ms), crashed under the
//! nominal FMVSS 213 pulse with the given settings, and its metrics.
#![allow(dead_code)]

use super::route_fixture::routed_and_settled;
use dag::booster::{Bench, Booster};
use dag::booster::{BenchSettings, BoosterSettings, BoosterSpec, build, build_bench};
use dag::crash::Pulse;
use dag::metrics::{Metrics, MetricsSettings, metrics};
use dag::occupant::{OccupantModel, OccupantSettings};
use dag::scene::{
    CrashScene, CrashSettings, Crashed, LapAnchorChoice, RouteSettings, Routed, Settled, crash,
    crash_parameters, crash_scene,
};
use dag::sim::Curve;
use dag::sim::IntegrationParameters;

/// One crash run with what it was built from.
pub struct Run {
    pub routed: Routed,
    pub crashed: Crashed,
    pub metrics: Metrics,
}

/// What a crash of one routed variant starts from (default bench, booster settings and
/// occupant).
pub struct Inputs {
    pub settled: Settled,
    pub routed: Routed,
    pub bench: Bench,
    pub booster: Booster,
    pub model: OccupantModel,
}

/// Settle and route `spec` for `anchor`.
pub fn inputs(spec: &BoosterSpec, anchor: LapAnchorChoice, rs: &RouteSettings) -> Inputs {
    let (settled, routed) = routed_and_settled(spec, anchor, rs);
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let booster = build(spec, &bench, &BoosterSettings::default()).unwrap();
    let model = OccupantModel::build(&OccupantSettings::default()).unwrap();
    Inputs {
        settled,
        routed,
        bench,
        booster,
        model,
    }
}

/// The reference booster with narrow lap guides and the fixed shoulder guide, settled and
/// routed with the forward anchors.
pub fn reference_inputs() -> Inputs {
    let s = super::route_fixture::spec(
        dag::booster::LapGuide::Narrow,
        dag::booster::ShoulderGuide::Fixed,
    );
    inputs(&s, LapAnchorChoice::Forward, &RouteSettings::default())
}

/// The crash world of the reference booster with narrow lap guides and the fixed shoulder
/// guide, routed with the forward anchors, under the nominal pulse at settings `cs`, before
/// the belt's tightening; with the crash's integration parameters.
pub fn reference_crash_scene(cs: &CrashSettings) -> (CrashScene, IntegrationParameters) {
    let i = reference_inputs();
    let pulse = Curve::new(Pulse::nominal_fmvss213().curve_points(cs.duration_ms)).unwrap();
    let sc = crash_scene(
        &i.model, &i.settled, &i.routed, &i.booster, &i.bench, &pulse, cs,
    )
    .unwrap();
    (sc, crash_parameters(&i.settled, cs))
}

/// Route `spec` for `anchor`, crash it with `cs` and compute its metrics.
pub fn crash_run(
    spec: &BoosterSpec,
    anchor: LapAnchorChoice,
    rs: &RouteSettings,
    cs: &CrashSettings,
) -> Run {
    let Inputs {
        settled,
        routed,
        bench,
        booster,
        model,
    } = inputs(spec, anchor, rs);
    let pulse = Curve::new(Pulse::nominal_fmvss213().curve_points(cs.duration_ms)).unwrap();
    let crashed = crash(&model, &settled, &routed, &booster, &bench, &pulse, cs).expect("crashes");
    let metrics = metrics(
        &crashed,
        bench.seat_reference_point_mm[0],
        bench.point_z_mm[0],
        &MetricsSettings::default(),
    )
    .expect("metrics");
    Run {
        routed,
        crashed,
        metrics,
    }
}
