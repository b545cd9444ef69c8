//! A node hitting a foam layer with hysteretic unloading (LS-DYNA low-density-foam form,
//! `sigma_unload = (1 - (1 - HU)(1 - (d/d_max)^S)) sigma_load`) on a linear loading curve
//! `F = k d` gives back the fraction `HU + 2 (1 - HU) / (S + 2)` of the energy it stored:
//! with no gravity and no damping it rebounds at `sqrt` of that fraction of its speed; with
//! HU = 1 (no hysteresis) it rebounds at its full speed.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Collider, ColliderShape, Face, Friction, IntegrationParameters, MassProperties, NormalLaw,
    RigidBody, World,
};

const M: f64 = 2.0; // kg
const AREA: f64 = 400.0; // mm^2
const H_LAYER: f64 = 40.0; // mm
const E: f64 = 0.01; // GPa: k = E A / h = 0.1 kN/mm
const V0: f64 = 0.5; // mm/ms toward the face

fn rebound_speed(hu: f64, shape: f64) -> f64 {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut b = RigidBody::new(
        "mass",
        MassProperties::spherical(M, V3::zeros(), 1.0),
        V3::new(0.0, 0.0, 1.0),
        Q::identity(),
    );
    b.rotation_locked = true;
    b.velocity = V3::new(0.0, 0.0, -V0);
    let body = w.add_body(b);
    let l = 100.0;
    w.add_face(Face {
        name: "foam".into(),
        body: ground,
        vertices_mm: vec![
            V3::new(-l, -l, 0.0),
            V3::new(l, -l, 0.0),
            V3::new(l, l, 0.0),
            V3::new(-l, l, 0.0),
        ],
        thickness_mm: H_LAYER,
        thickness_gradient: V3::zeros(),
        // a linear loading curve in strain: sigma = E eps up to eps = 1
        law: NormalLaw::foam(vec![[0.0, 0.0], [1.0, E]], hu, shape).unwrap(),
        friction: Friction::none(),
        damping_ratio: 0.0,
        touches: 1,
        block: 0,
    });
    w.add_collider(Collider {
        name: "node".into(),
        body,
        shape: ColliderShape::Nodes {
            points_mm: vec![V3::zeros()],
            areas_mm2: vec![AREA],
        },
        soft_layer: None,
        groups: 1,
    });
    let p = IntegrationParameters {
        end_time_ms: 60.0, // contact lasts ~ pi sqrt(m/k) = 14 ms
        dt_ms: Some(0.005),
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 1.0,
        ..IntegrationParameters::default()
    };
    w.run(&p, |_| {}).expect("runs");
    let v = w.bodies.iter().nth(1).unwrap().1.velocity.z;
    assert!(v > 0.0, "it rebounds");
    v
}

#[test]
fn foam_unloading_returns_the_closed_form_energy_fraction() {
    // no hysteresis: elastic, full speed back (semi-implicit Euler, dt 0.005 ms: ~1e-4)
    let elastic = rebound_speed(1.0, 2.0);
    assert!((elastic / V0 - 1.0).abs() < 2e-3, "{elastic}");
    for (hu, shape) in [(0.2, 2.0), (0.5, 5.0), (0.05, 1.0)] {
        let fraction: f64 = hu + 2.0 * (1.0 - hu) / (shape + 2.0);
        let v = rebound_speed(hu, shape);
        let expected = V0 * fraction.sqrt();
        assert!(
            (v / expected - 1.0).abs() < 0.01,
            "HU {hu}, SHAPE {shape}: rebound {v} mm/ms, closed form {expected}"
        );
    }
}
