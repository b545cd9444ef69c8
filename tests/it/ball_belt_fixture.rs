//! A 20 kg sphere (radius 80 mm) at x = 100 mm driven at 10 mm/ms toward a belt between two
//! anchors 400 mm apart on the fixed ground along y (a 6-year-old's mass at the crash's
//! delta-V order), for the belt-stopping tests.
#![allow(dead_code)]

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, BodyHandle, MassProperties, Obstacle, ObstacleShape, PointKind,
    RigidBody, WebbingLaw, World,
};

/// The world and the sphere's handle; webbing elements `le` mm long.
pub fn ball_and_belt(le: f64) -> (World, BodyHandle) {
    let mut w = World::new();
    let g = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut ball = RigidBody::new(
        "ball",
        MassProperties::spherical(20.0, V3::zeros(), 0.4 * 20.0 * 80.0 * 80.0),
        V3::new(100.0, 0.0, 0.0),
        Q::identity(),
    );
    ball.velocity = V3::new(-10.0, 0.0, 0.0);
    let b = w.add_body(ball);
    let params = BeltParams {
        law: WebbingLaw::Linear { ea_kn: 142.9 },
        backbone: None,
        mass_per_length_kg_per_mm: 6e-5,
        mass_scale: 4.0,
        element_length_mm: le,
        damping_ratio: 0.1,
        mass_damping_per_ms: 0.0,
        mass_damping_along: 0.0,
        contact_stiffness_kn_per_mm: 0.5,
        contact_damping_ratio: 0.5,
        contact_radius_mm: 0.6,
        strap_speed_mm_per_ms: 10.0,
    };
    let points = vec![
        BeltPoint::new("a", PointKind::Anchor, g, V3::new(0.0, -200.0, 0.0)),
        BeltPoint::new("b", PointKind::Anchor, g, V3::new(0.0, 200.0, 0.0)),
    ];
    let sphere = Obstacle {
        name: "ball".into(),
        body: b,
        shape: ObstacleShape::Ellipsoid {
            centre_mm: V3::zeros(),
            rotation: Q::identity(),
            semi_axes_mm: V3::new(80.0, 80.0, 80.0),
        },
        friction: 0.3,
        zone: None,
    };
    let belt = Belt::new(
        "belt",
        params,
        points,
        &[Vec::new()],
        vec![sphere],
        &w.bodies,
    )
    .unwrap();
    w.add_belt(belt);
    (w, b)
}
