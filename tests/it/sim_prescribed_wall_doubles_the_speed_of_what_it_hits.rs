//! A wall with prescribed velocity `v` (a sled driven by a pulse) hitting a resting free
//! body through an elastic, undamped contact sends it off at `2 v` (infinite-mass wall), and
//! the work the world books for the prescribed body equals the kinetic energy it gave,
//! `2 m v^2`: the passive energy bound of the integrator counts prescribed work.

use dag::geom::na::{Q, V3};
use dag::sim::{
    BodyStatus, Collider, ColliderShape, Curve, Face, Friction, IntegrationParameters,
    MassProperties, NormalLaw, RigidBody, World,
};

#[test]
fn prescribed_wall_doubles_the_speed_of_what_it_hits() {
    let (m, v) = (3.0, 0.4);
    let mut w = World::new();
    let mut wall = RigidBody::fixed("sled", V3::zeros(), Q::identity());
    wall.status = BodyStatus::Prescribed {
        axis: V3::x(),
        velocity: Curve::constant(v),
    };
    let wall = w.add_body(wall);
    let mut b = RigidBody::new(
        "block",
        MassProperties::spherical(m, V3::zeros(), 1.0),
        V3::new(5.0, 0.0, 0.0),
        Q::identity(),
    );
    b.rotation_locked = true;
    let block = w.add_body(b);
    let l = 50.0;
    // the wall's face looks +X (toward the block)
    w.add_face(Face {
        name: "sled-face".into(),
        body: wall,
        vertices_mm: vec![
            V3::new(0.0, -l, -l),
            V3::new(0.0, l, -l),
            V3::new(0.0, l, l),
            V3::new(0.0, -l, l),
        ],
        thickness_mm: 20.0,
        thickness_gradient: V3::zeros(),
        law: NormalLaw::Linear { modulus_gpa: 0.005 },
        friction: Friction::none(),
        damping_ratio: 0.0,
        touches: 1,
        block: 0,
    });
    w.add_collider(Collider {
        name: "block-node".into(),
        body: block,
        shape: ColliderShape::Nodes {
            points_mm: vec![V3::zeros()],
            areas_mm2: vec![400.0],
        },
        soft_layer: None,
        groups: 1,
    });
    let p = IntegrationParameters {
        end_time_ms: 80.0,
        dt_ms: Some(0.005),
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 1.0,
        ..IntegrationParameters::default()
    };
    w.run(&p, |_| {}).expect("runs");
    let b = &w.bodies[block];
    assert!(
        (b.velocity.x / (2.0 * v) - 1.0).abs() < 2e-3,
        "{}",
        b.velocity.x
    );
    let ke = b.kinetic_energy_j();
    assert!((ke / (2.0 * m * v * v) - 1.0).abs() < 4e-3, "{ke}");
    assert!(
        (w.prescribed_work_j / ke - 1.0).abs() < 4e-3,
        "{} vs {ke}",
        w.prescribed_work_j
    );
}
