//! Energy accounting of the whole crash system (LS-DYNA's GLSTAT balance): kinetic energy,
//! the energy stored in every joint spring, face contact and belt element and node contact,
//! and what every damper, friction and the flow through the rings took, change together by
//! the work done from outside (gravity, the sled pulse, the retractor), up to the time
//! integration's error. A force without its potential (a wrong lever arm, an unpaired
//! reaction, a contact law that jumps, webbing created by the flow through a ring) shows as
//! a drift of the balance: with the chest zone's edge sharp (`chest_zone_edge_deg` = 0) a
//! belt node pressed 30 mm into the chest whose contact normal turns out of the zone's cone
//! switched to the hard penalty at that depth and was thrown out, and the balance drifts by
//! 228 J of 985 J (23 %); the test asserts that it sees that drift. With the zone's law
//! fading over the 15 degree band, its tangential force included, the drift is gone.
//!
//! Measured on the reference booster (narrow lap guides, fixed shoulder guide, forward
//! anchors) at the crash's own step, with elastic webbing (`webbing_unloading_ratio` = 1):
//! the residual grows to about 45 J by 96 ms and to 96 J of 975 J of external work (9.9 %)
//! by 120 ms, on the rebound, with the belt unloading. Some 10 J of it is the belt node
//! contact (its first-order ellipsoid distance is not exactly a potential's gradient); most
//! of the rest comes with the flow through the rings and the remeshing as the belt
//! slackens, and shrinks with the belt's step (at 96 ms: 58 J at 8 us single-rate steps,
//! 37 J at 4 us). With the default hysteretic webbing (unloading 3 times stiffer; its 102 J
//! are booked) the same error grows with the stiffer elastic line: 75 J at 96 ms, 131 J of
//! 1016 J (12.9 %) at 120 ms. The stated tolerance is 15 % of the external work (a common
//! rule of thumb for explicit crash runs is a total-energy ratio within about 10 %: an
//! estimate, not a cited standard); the hysteresis's own booking closes to 0.5 % in
//! `sim_belt_hysteresis_gives_back_one_over_the_unloading_ratio`.

use super::crash_fixture::reference_crash_scene;
use dag::scene::CrashSettings;
use dag::sim::Energies;

/// The worst energy residual over the run (J, at ms) and the largest external work (J).
fn balance(cs: &CrashSettings) -> ((f64, f64), f64) {
    let (mut sc, p) = reference_crash_scene(cs);
    let w = &mut sc.world;
    // the balance is taken from the end of the first step: the settled contacts enter the
    // run compressed, and a face contact's stored energy is the work done on it in the run
    let mut first: Option<Energies> = None;
    let mut worst = (0.0f64, 0.0);
    let mut largest: f64 = 0.0;
    let mut last = None;
    w.run(&p, |w| {
        if w.time_ms == 0.0 {
            return;
        }
        let e = w.energies();
        let e0 = *first.get_or_insert(e);
        let residual = (e.total_j() - e0.total_j()) - (e.external_work_j - e0.external_work_j);
        if residual.abs() > worst.0.abs() {
            worst = (residual, w.time_ms);
        }
        largest = largest.max((e.external_work_j - e0.external_work_j).abs());
        last = Some(e);
    })
    .expect("runs");
    eprintln!("at the end: {last:?}");
    eprintln!(
        "worst residual {:+.2} J at {:.1} ms against {largest:.1} J of external work",
        worst.0, worst.1
    );
    (worst, largest)
}

#[test]
fn crash_energy_balance_closes_against_the_external_work() {
    let (worst, largest) = balance(&CrashSettings::default());
    // the pulse does about a kilojoule on the occupant and booster in the sled's frame
    assert!(largest > 800.0, "external work {largest} J");
    assert!(
        worst.0.abs() <= 0.15 * largest,
        "energy residual {:+.2} J at {:.1} ms against {largest:.1} J of external work",
        worst.0,
        worst.1
    );
    // and the balance sees a law that is not a potential: the chest zone with a sharp edge
    let sharp = CrashSettings {
        chest_zone_edge_deg: 0.0,
        ..CrashSettings::default()
    };
    let (worst_sharp, largest_sharp) = balance(&sharp);
    assert!(
        worst_sharp.0.abs() > 0.18 * largest_sharp,
        "sharp chest zone edge: residual {:+.2} J against {largest_sharp:.1} J",
        worst_sharp.0
    );
}
