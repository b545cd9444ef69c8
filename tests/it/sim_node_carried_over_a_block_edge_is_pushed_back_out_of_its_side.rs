//! A node that comes into a block through its front face, 40 mm below the top, is a contact
//! of the front only (`IntegrationParameters::side_entry_strain`): it rebounds off the
//! front as off a linear spring (`k = E A / h`, out at the speed it came in after half a
//! period `pi / omega`) and the top, which it is 40 % of a thickness below, never pushes
//! it up. Without the rule the top throws it up at 40 mm of compression at once.

use std::f64::consts::PI;

use dag::geom::na::{Q, V3};
use dag::sim::{Collider, ColliderShape, IntegrationParameters, MassProperties, RigidBody};

use crate::block_fixture::block_world;

const E: f64 = 1e-3; // GPa
const H: f64 = 100.0; // mm, both faces
const AREA: f64 = 100.0; // mm^2, the node's
const M: f64 = 1.0; // kg

#[test]
fn node_carried_over_a_block_edge_is_pushed_back_out_of_its_side() {
    let (mut w, _) = block_world(E, H, 0.0, 1);
    let z0 = -40.0;
    let mut b = RigidBody::new(
        "carrier",
        MassProperties::spherical(M, V3::zeros(), 10.0),
        V3::new(-5.0, 0.0, z0),
        Q::identity(),
    );
    b.rotation_locked = true;
    b.velocity = V3::new(1.0, 0.0, 0.0);
    let body = w.add_body(b);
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
        end_time_ms: 150.0,
        dt_ms: Some(0.01),
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.05,
        ..IntegrationParameters::default()
    };
    let mut exit_ms = None;
    w.run(&p, |w| {
        let x = w.bodies[body].com_mm.x;
        if exit_ms.is_none() && x < 0.0 && w.bodies[body].velocity.x < 0.0 {
            exit_ms = Some(w.time_ms);
        }
    })
    .expect("no runaway: the top leaves the node alone");
    let c = &w.bodies[body];
    let omega = (E * AREA / H / M).sqrt(); // rad/ms
    // it enters at x = 0 after 5 ms and leaves after half a period
    let expected_exit = 5.0 + PI / omega;
    let exit = exit_ms.expect("it came back out");
    eprintln!(
        "out at {exit:.2} ms (closed form {expected_exit:.2}), v {:.5} mm/ms, z moved {:.2e} mm",
        c.velocity.x,
        c.com_mm.z - z0
    );
    assert!(
        (c.velocity.x + 1.0).abs() < 1e-3,
        "rebound speed {}",
        c.velocity.x
    );
    assert!((exit - expected_exit).abs() < 0.1, "out at {exit} ms");
    assert!(
        (c.com_mm.z - z0).abs() < 1e-9,
        "the top pushed it: z {}",
        c.com_mm.z
    );
}
