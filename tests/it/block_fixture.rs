//! A foam block on a fixed ground body for the solid-face tests: x in [0, 200], y in
//! [-100, 100], z in [-100, 0], its top (normal +z) and its front (normal -x) as two faces
//! of one solid (`block` 1) or unrelated (`block` 0).

use dag::geom::na::{Q, V3};
use dag::sim::{
    BodyHandle, Collider, ColliderShape, Face, Friction, MassProperties, NormalLaw, RigidBody,
    SoftLayer, World,
};

/// A world with the ground and the block's two faces (linear law `e` GPa over `h` mm,
/// damping ratio `zeta`, no friction); returns the world and the ground.
pub fn block_world(e: f64, h: f64, zeta: f64, block: u32) -> (World, BodyHandle) {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let face = |name: &str, vertices_mm: Vec<V3>| Face {
        name: name.into(),
        body: ground,
        vertices_mm,
        thickness_mm: h,
        thickness_gradient: V3::zeros(),
        law: NormalLaw::Linear { modulus_gpa: e },
        friction: Friction::none(),
        damping_ratio: zeta,
        touches: 1,
        block,
    };
    w.add_face(face(
        "top",
        vec![
            V3::new(0.0, -100.0, 0.0),
            V3::new(200.0, -100.0, 0.0),
            V3::new(200.0, 100.0, 0.0),
            V3::new(0.0, 100.0, 0.0),
        ],
    ));
    w.add_face(face(
        "front",
        vec![
            V3::new(0.0, -100.0, 0.0),
            V3::new(0.0, 100.0, 0.0),
            V3::new(0.0, 100.0, -100.0),
            V3::new(0.0, -100.0, -100.0),
        ],
    ));
    (w, ground)
}

/// A free sphere of mass `m` kg and radius `r` mm centred at `at`, colliding in group 1
/// with an optional soft layer.
pub fn add_sphere(w: &mut World, m: f64, r: f64, at: V3, soft: Option<SoftLayer>) -> BodyHandle {
    let body = w.add_body(RigidBody::new(
        "sphere",
        MassProperties::spherical(m, V3::zeros(), r),
        at,
        Q::identity(),
    ));
    w.add_collider(Collider {
        name: "sphere".into(),
        body,
        shape: ColliderShape::Ellipsoid {
            centre_mm: V3::zeros(),
            rotation: Q::identity(),
            semi_axes_mm: V3::repeat(r),
        },
        soft_layer: soft,
        groups: 1,
    });
    body
}
