//! In the crash the head can strike the occupant's own legs (`scene::self_contact`): the
//! reference booster's crash world holds one head contact per leg capsule (two thighs, two
//! lower legs with their feet: six), each clear at the settled posture and with the law of
//! the limb's soft tissue in series with the head's (the shin's thinner layer is stiffer);
//! `head_leg_contact = false` leaves them out. The law itself is checked against its closed
//! form in `sim_proximity_contact_stops_a_sphere_at_the_closed_form_depth`.

use super::crash_fixture::reference_crash_scene;
use dag::scene::CrashSettings;
use dag::sim::Joint;

#[test]
fn the_crash_world_holds_a_head_contact_per_leg_capsule() {
    let (sc, _) = reference_crash_scene(&CrashSettings::default());
    let contacts: Vec<(&str, f64)> = sc
        .world
        .joints
        .iter()
        .filter_map(|e| match &e.joint {
            Joint::Proximity(c) => Some((e.name.as_str(), c.stiffness_kn_per_mm2)),
            _ => None,
        })
        .collect();
    let names: Vec<&str> = contacts.iter().map(|c| c.0).collect();
    assert_eq!(
        names,
        [
            "head-thighl-0",
            "head-thighr-0",
            "head-lowerlegl-0",
            "head-lowerlegl-1",
            "head-lowerlegr-0",
            "head-lowerlegr-1"
        ],
        "{names:?}"
    );
    // thigh: 20 mm at 1 MPa, shin: 10 mm at 1 MPa, each with the head's 8 mm at 5 MPa
    let (thigh, shin) = (contacts[0].1, contacts[2].1);
    assert!(
        (shin / thigh - (20.0 / 1e-3 + 8.0 / 5e-3) / (10.0 / 1e-3 + 8.0 / 5e-3)).abs() < 1e-9,
        "thigh {thigh}, shin {shin} kN/mm^2"
    );

    let off = CrashSettings {
        head_leg_contact: false,
        ..CrashSettings::default()
    };
    let (sc, _) = reference_crash_scene(&off);
    assert!(
        !sc.world
            .joints
            .iter()
            .any(|e| matches!(e.joint, Joint::Proximity(_))),
        "head_leg_contact = false adds none"
    );
}
