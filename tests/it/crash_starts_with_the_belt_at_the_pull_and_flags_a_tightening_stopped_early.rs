//! The crash starts from the belt as tightening left it, and says when that was slack.
//! Tightening form-finds the belt at the retractor's pull, so the reference booster's belt,
//! tightened for the default time, starts the crash carrying the pull in every span (within
//! what a step of gravity changes) with next to nothing still coming in, and is not flagged.
//! The same belt routed loose, its lap webbing lifted into a 40 mm arch above the lap,
//! tightens onto the lap as snug; stopped after 0.2 ms it has taken in only part of that
//! slack, its webbing is still coming in, and the run is flagged `belt-slack-at-start`.

use super::crash_fixture::inputs;
use super::route_fixture::spec;
use dag::booster::{LapGuide, ShoulderGuide};
use dag::scene::{CrashFlag, CrashSettings, LapAnchorChoice, RouteSettings, crash};
use dag::sim::Curve;

#[test]
fn a_belt_tightened_to_the_pull_is_not_flagged_and_one_stopped_early_is() {
    let mut i = inputs(
        &spec(LapGuide::Narrow, ShoulderGuide::Fixed),
        LapAnchorChoice::Forward,
        &RouteSettings::default(),
    );
    let snug_routed = i.routed.clone();
    // the longest lap span (before the buckle) lifted into an arch: up to 40 mm above
    // where routing laid it
    let mut loose = i.routed.clone();
    let length = |p: &[[f64; 3]]| -> f64 {
        p.windows(2)
            .map(|w| {
                (0..3)
                    .map(|c| (w[1][c] - w[0][c]).powi(2))
                    .sum::<f64>()
                    .sqrt()
            })
            .sum()
    };
    let buckle = loose.spans.iter().position(|s| s.from == "SR3").unwrap();
    let longest = (0..buckle)
        .max_by(|&a, &b| {
            length(&loose.spans[a].path_mm).total_cmp(&length(&loose.spans[b].path_mm))
        })
        .unwrap();
    let lap = &mut loose.spans[longest].path_mm;
    let n = lap.len() - 1;
    for (k, p) in lap.iter_mut().enumerate() {
        p[2] += 40.0 * (std::f64::consts::PI * k as f64 / n as f64).sin();
    }
    // the start state is what is tested: 1 ms of gravity after tightening
    let none = Curve::constant(0.0);
    let mut run = |routed: &dag::scene::Routed, tighten_ms: f64| {
        i.routed = routed.clone();
        let cs = CrashSettings {
            duration_ms: 1.0,
            tighten_ms,
            ..CrashSettings::default()
        };
        let c = crash(
            &i.model, &i.settled, &i.routed, &i.booster, &i.bench, &none, &cs,
        )
        .unwrap();
        (c, cs)
    };

    let full = CrashSettings::default().tighten_ms;
    let (snug, cs) = run(&snug_routed, full);
    let pull = cs.tighten_pull_kn;
    for name in &snug.spans {
        let f = snug.channel(&format!("belt_kn:{name}")).unwrap()[0] as f64;
        assert!(
            (f - pull).abs() < 0.1 * pull,
            "span {name} starts at {:.1} N against the pull {:.0} N",
            f * 1e3,
            pull * 1e3
        );
    }
    assert!(
        snug.tighten_residual_mm < cs.slack_residual_mm,
        "{:.2} mm still coming in",
        snug.tighten_residual_mm
    );
    assert!(
        !snug.flags.contains(&CrashFlag::BeltSlackAtStart),
        "{:?}",
        snug.flags
    );

    let (tightened, _) = run(&loose, full);
    assert!(
        tightened.tighten_takeup_mm > snug.tighten_takeup_mm + 10.0,
        "the arch gave {:.1} mm to take in, the routed belt {:.1} mm",
        tightened.tighten_takeup_mm,
        snug.tighten_takeup_mm
    );
    assert!(
        !tightened.flags.contains(&CrashFlag::BeltSlackAtStart),
        "{:.2} mm still coming in: {:?}",
        tightened.tighten_residual_mm,
        tightened.flags
    );
    let (early, cs) = run(&loose, 0.2);
    assert!(
        early.tighten_takeup_mm < 0.5 * tightened.tighten_takeup_mm,
        "0.2 ms took in {:.1} of the {:.1} mm a full tightening takes",
        early.tighten_takeup_mm,
        tightened.tighten_takeup_mm
    );
    assert!(
        early.tighten_residual_mm > cs.slack_residual_mm,
        "{:.2} mm coming in",
        early.tighten_residual_mm
    );
    assert!(
        early.flags.contains(&CrashFlag::BeltSlackAtStart),
        "{:?}",
        early.flags
    );
}
