//! A head the seat strikes is flagged `head-struck-seat`, and a head the belt holds is not:
//! the reference booster under a sustained 40 g rear pulse throws the occupant back, and
//! the seat strikes its head harder than the head's own inertial load `m a` (1.36 kN; a
//! blow across a gap, not a press), channel `head_contact_kn`; under the nominal FMVSS 213
//! frontal pulse the belted head stays under the strike threshold and has no flag.

use super::crash_fixture::{Inputs, reference_inputs};
use dag::crash::{G_MM_PER_MS2, Pulse};
use dag::occupant::OccupantSettings;
use dag::scene::{CrashFlag, CrashSettings, crash};
use dag::sim::Curve;

fn peak(c: &dag::scene::Crashed) -> f64 {
    c.channel("head_contact_kn")
        .expect("head contact channel")
        .iter()
        .fold(0.0_f64, |m, &v| m.max(v as f64))
}

#[test]
fn a_head_struck_by_the_seatback_is_flagged_and_a_belted_one_is_not() {
    let Inputs {
        settled,
        routed,
        bench,
        booster,
        model,
    } = reference_inputs();

    // rear impact: the sled accelerates the occupant back into the seat (negative g)
    let rear = CrashSettings {
        duration_ms: 60.0,
        ..CrashSettings::default()
    };
    let pulse = Curve::new(vec![[0.0, 0.0], [5.0, -40.0], [60.0, -40.0]]).unwrap();
    let c = crash(&model, &settled, &routed, &booster, &bench, &pulse, &rear).unwrap();
    let p = peak(&c);
    let head_kg = OccupantSettings::default().body.head_kg;
    let m_a = head_kg * 40.0 * G_MM_PER_MS2;
    assert!(
        c.flags.contains(&CrashFlag::HeadStruckSeat),
        "rear pulse: head contact peaks at {p:.2} kN, flags {:?}",
        c.flags
    );
    assert!(
        p > m_a && p > rear.head_strike_kn,
        "rear pulse: head contact {p:.2} kN, m a = {m_a:.2} kN"
    );

    let cs = CrashSettings::default();
    let pulse = Curve::new(Pulse::nominal_fmvss213().curve_points(cs.duration_ms)).unwrap();
    let c = crash(&model, &settled, &routed, &booster, &bench, &pulse, &cs).unwrap();
    let p = peak(&c);
    assert!(
        !c.flags.contains(&CrashFlag::HeadStruckSeat),
        "frontal pulse: head contact peaks at {p:.2} kN, flags {:?}",
        c.flags
    );
    assert!(
        p < cs.head_strike_kn,
        "frontal pulse: head contact {p:.2} kN"
    );
}
