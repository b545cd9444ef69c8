//! A proximity contact (`sim::ProximityContact`: sphere against capsule, force `c d^2`)
//! stops a 3.5 kg sphere driven at 6 mm/ms onto a fixed capsule at the depth the energy
//! balance gives, `d = (3 m v^2 / (2 c))^(1/3)`, and throws it back at its speed when
//! undamped (the law is a potential's: energy closes to 0.5 %, 0.2 % measured); damped, it comes back
//! slower and the damper's share closes the balance. A sphere that misses the capsule by a
//! millimetre feels nothing.

use dag::geom::na::{Q, V3};
use dag::sim::{IntegrationParameters, Joint, MassProperties, ProximityContact, RigidBody, World};

const M: f64 = 3.5; // kg
const V0: f64 = 6.0; // mm/ms
const C: f64 = 0.02; // kN/mm^2
const R_SPHERE: f64 = 80.0;
const R_CAPSULE: f64 = 45.0;

/// Deepest overlap (mm), final velocity (mm/ms), worst energy residual (J).
fn drop(damping: f64, miss_mm: f64) -> (f64, V3, f64) {
    let mut w = World::new();
    let g = w.add_body(RigidBody::fixed("leg", V3::zeros(), Q::identity()));
    // the sphere starts 10 mm above the capsule, moving down onto it; a miss starts
    // beside the capsule's end cap, clear of it by `miss_mm`, moving down past it
    let start = if miss_mm > 0.0 {
        V3::new(150.0 + R_SPHERE + R_CAPSULE + miss_mm, 0.0, 0.0)
    } else {
        V3::new(0.0, 0.0, R_SPHERE + R_CAPSULE + 10.0)
    };
    let mut s = RigidBody::new(
        "head",
        MassProperties::spherical(M, V3::zeros(), 0.4 * M * R_SPHERE * R_SPHERE),
        start,
        Q::identity(),
    );
    s.velocity = V3::new(0.0, 0.0, -V0);
    let h = w.add_body(s);
    w.add_joint(
        "head-leg",
        Joint::Proximity(ProximityContact {
            body1: h,
            centre_mm: V3::zeros(),
            sphere_radius_mm: R_SPHERE,
            body2: g,
            p0_mm: V3::new(-150.0, 0.0, 0.0),
            p1_mm: V3::new(150.0, 0.0, 0.0),
            capsule_radius_mm: R_CAPSULE,
            stiffness_kn_per_mm2: C,
            damping_kn_ms_per_mm: damping,
            max_overlap_mm: 40.0,
        }),
    );
    let p = IntegrationParameters {
        end_time_ms: 12.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.01,
        ..IntegrationParameters::default()
    };
    let (mut first, mut worst, mut deepest) = (None, 0.0f64, 0.0f64);
    w.run(&p, |w| {
        let e = w.energies();
        let e0 = *first.get_or_insert(e);
        worst = worst
            .max(((e.total_j() - e0.total_j()) - (e.external_work_j - e0.external_work_j)).abs());
        let z = w.bodies[h].com_mm.z;
        deepest = deepest.max(R_SPHERE + R_CAPSULE - z);
    })
    .unwrap();
    (deepest, w.bodies[h].velocity, worst)
}

#[test]
fn proximity_contact_stops_a_sphere_at_the_energy_depth_and_returns_it() {
    let ke = 0.5 * M * V0 * V0; // J
    let want = (3.0 * ke / C).cbrt();
    let (d, v, worst) = drop(0.0, 0.0);
    assert!(
        (d / want - 1.0).abs() < 0.01,
        "depth {d:.2} mm, closed form {want:.2}"
    );
    assert!((v.z / V0 - 1.0).abs() < 0.005, "rebound {v:?}");
    assert!(worst < 5e-3 * ke, "undamped residual {worst} J");

    let (dd, vd, worst_d) = drop(0.05, 0.0);
    assert!(
        dd < d && vd.z > 0.0 && vd.z < 0.95 * V0,
        "damped: depth {dd}, rebound {vd:?}"
    );
    assert!(worst_d < 5e-3 * ke, "damped residual {worst_d} J");

    let (_, vm, _) = drop(0.0, 1.0);
    assert_eq!(vm, V3::new(0.0, 0.0, -V0), "a miss is untouched");
}
