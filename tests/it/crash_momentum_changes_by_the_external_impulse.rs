//! Momentum balance of the whole crash system: occupant segments, booster and belt nodes
//! change their linear momentum by exactly the impulse from outside them — gravity and the
//! sled pulse on every mass, and the reactions of the bench (seat foam, anchors, D-ring,
//! retractor). Every contact, joint, friction and belt force acts between two parts of the
//! system with its reaction, so nothing else may change it.

use super::crash_fixture::reference_crash_scene;
use dag::scene::CrashSettings;
use dag::sim::IntegrationParameters;

#[test]
fn crash_momentum_changes_by_the_impulse_of_gravity_the_pulse_and_the_bench() {
    let (mut sc, p) = reference_crash_scene(&CrashSettings::default());
    let w = &mut sc.world;
    let p0 = w.momentum();
    let p = IntegrationParameters {
        end_time_ms: 100.0,
        history_interval_ms: 1.0,
        ..p
    };
    let mut worst: f64 = 0.0;
    let mut largest: f64 = 0.0;
    w.run(&p, |w| {
        let residual = w.momentum() - p0 - w.external_impulse;
        worst = worst.max(residual.norm());
        largest = largest.max(w.external_impulse.norm());
    })
    .expect("runs");
    // the occupant and booster take some 26 kg x 13 m/s of impulse from the pulse
    assert!(largest > 100.0, "external impulse {largest} N s");
    // measured: 0.068 N s against 124 N s
    assert!(
        worst <= 2e-3 * largest,
        "momentum residual {worst:.4} N s against an impulse of {largest:.1} N s"
    );
}
