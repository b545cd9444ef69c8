//! Webbing dragged over a fixed cylinder (a capsule obstacle) with friction mu through a
//! half turn: the tension ratio between the pulled end and the held end approaches the
//! capstan value `exp(mu pi)`; without friction the two ends carry the same force.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, BodyStatus, Curve, IntegrationParameters, Obstacle, ObstacleShape,
    PointKind, RigidBody, WebbingLaw, World,
};

const F: f64 = 0.05;

fn drag(mu: f64) -> f64 {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut puller = RigidBody::fixed("puller", V3::zeros(), Q::identity());
    puller.status = BodyStatus::Prescribed {
        axis: -V3::z(),
        velocity: Curve::new(vec![[0.0, 0.0], [10.0, 0.5]]).unwrap(),
    };
    let puller = w.add_body(puller);
    let points = vec![
        BeltPoint::new(
            "pulled",
            PointKind::Anchor,
            puller,
            V3::new(-50.5, 0.0, -200.0),
        ),
        BeltPoint::new(
            "held",
            PointKind::Retractor {
                spool_force_kn: F,
                lock_payout_mm: None,
            },
            ground,
            V3::new(50.5, 0.0, -200.0),
        ),
    ];
    // stock path over the top of the cylinder
    let via: Vec<V3> = (0..=12)
        .map(|i| {
            let a = std::f64::consts::PI * (1.0 - i as f64 / 12.0);
            V3::new(51.0 * a.cos(), 0.0, 51.0 * a.sin())
        })
        .collect();
    let cylinder = Obstacle {
        name: "cylinder".into(),
        body: ground,
        shape: ObstacleShape::Capsule {
            p0_mm: V3::new(0.0, -100.0, 0.0),
            p1_mm: V3::new(0.0, 100.0, 0.0),
            radius_mm: 50.0,
        },
        friction: mu,
        zone: None,
    };
    let params = BeltParams {
        law: WebbingLaw::Linear { ea_kn: 100.0 },
        backbone: None,
        mass_per_length_kg_per_mm: 6e-5,
        mass_scale: 1.0,
        element_length_mm: 5.0,
        damping_ratio: 0.3,
        mass_damping_per_ms: 0.0,
        mass_damping_along: 1.0,
        contact_stiffness_kn_per_mm: 2.0,
        contact_damping_ratio: 0.5,
        contact_radius_mm: 0.5,
        strap_speed_mm_per_ms: 1.0,
    };
    let belt = Belt::new("b", params, points, &[via], vec![cylinder], &w.bodies).unwrap();
    w.add_belt(belt);
    let p = IntegrationParameters {
        end_time_ms: 70.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.1,
        ..IntegrationParameters::default()
    };
    // pulls on the two ends, averaged over the last 40 ms
    let mut sums = [0.0; 2];
    w.run(&p, |w| {
        if w.time_ms > 30.0 {
            let b = &w.belts[0];
            sums[0] += b.points[0].force_kn.norm();
            sums[1] += b.points[1].force_kn.norm();
        }
    })
    .unwrap();
    assert!(w.belts[0].points[1].payout_mm > 20.0, "the webbing slid");
    sums[0] / sums[1]
}

#[test]
fn frictionless_cylinder_passes_the_tension() {
    let r = drag(0.0);
    assert!((r - 1.0).abs() < 0.02, "ratio {r}");
}

#[test]
fn friction_over_a_half_turn_gives_the_capstan_ratio() {
    let mu = 0.3;
    let r = drag(mu);
    let want = (mu * std::f64::consts::PI).exp();
    // nodes every 5 mm on a 50 mm radius: the discrete wrap is within a few percent
    assert!((r - want).abs() < 0.05 * want, "ratio {r} vs {want}");
}
