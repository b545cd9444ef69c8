//! A span between two anchors: stretched by 1 % it carries EA x 1 % at rest; pushed slack
//! it carries nothing (tension-only); hanging under gravity between level anchors its
//! mid-span sag is the parabolic cable's `w L^2 / (8 H)` for the horizontal tension H it
//! carries.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, BodyStatus, Curve, IntegrationParameters, PointKind, RigidBody,
    WebbingLaw, World,
};

const EA: f64 = 100.0;
const RHO: f64 = 6e-5;

fn params() -> BeltParams {
    BeltParams {
        law: WebbingLaw::Linear { ea_kn: EA },
        backbone: None,
        mass_per_length_kg_per_mm: RHO,
        mass_scale: 100.0,
        element_length_mm: 10.0,
        damping_ratio: 0.5,
        mass_damping_per_ms: 0.05,
        mass_damping_along: 1.0,
        contact_stiffness_kn_per_mm: 1.0,
        contact_damping_ratio: 0.2,
        contact_radius_mm: 0.5,
        strap_speed_mm_per_ms: 1.0,
    }
}

/// Move the right anchor by `dx` over 10 ms, hold, run to 300 ms; the belt and the world.
fn span(dx: f64, gravity: bool) -> World {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut mover = RigidBody::fixed("mover", V3::zeros(), Q::identity());
    mover.status = BodyStatus::Prescribed {
        axis: V3::x(),
        velocity: Curve::new(vec![[0.0, dx / 10.0], [10.0, dx / 10.0], [10.0001, 0.0]]).unwrap(),
    };
    let mover = w.add_body(mover);
    let points = vec![
        BeltPoint::new("left", PointKind::Anchor, ground, V3::zeros()),
        BeltPoint::new("right", PointKind::Anchor, mover, V3::new(400.0, 0.0, 0.0)),
    ];
    let belt = Belt::new("b", params(), points, &[], vec![], &w.bodies).unwrap();
    w.add_belt(belt);
    let p = IntegrationParameters {
        end_time_ms: 300.0,
        gravity_mm_ms2: if gravity {
            V3::new(0.0, 0.0, -9.81e-3)
        } else {
            V3::zeros()
        },
        ..IntegrationParameters::default()
    };
    w.run(&p, |_| {}).unwrap();
    w
}

#[test]
fn stretched_span_carries_ea_times_strain() {
    let w = span(4.0, false);
    let b = &w.belts[0];
    let want = EA * 4.0 / 400.0;
    for t in &b.spans[0].tension {
        assert!((t - want).abs() < 1e-3 * want, "{t} vs {want}");
    }
    // the anchor carries it
    assert!((b.points[1].force_kn.norm() - want).abs() < 1e-3 * want);
}

#[test]
fn slack_span_carries_nothing() {
    let w = span(-20.0, false);
    let b = &w.belts[0];
    assert!(b.spans[0].tension.iter().all(|t| *t == 0.0));
    assert_eq!(b.points[0].force_kn.norm(), 0.0);
}

#[test]
fn hanging_span_sags_like_a_parabolic_cable() {
    let w = span(0.4, true);
    let b = &w.belts[0];
    let h = b.points[0].force_kn.x; // horizontal tension at the left anchor
    let path = b.span_path(0);
    let mid = path
        .iter()
        .min_by(|a, c| (a.x - 200.0).abs().total_cmp(&(c.x - 200.0).abs()))
        .unwrap();
    let wpl = RHO * 9.81e-3; // weight per length, kN/mm (gravity on the physical mass)
    let want = wpl * 400.0 * 400.0 / (8.0 * h);
    assert!(want > 0.05, "a measurable sag: {want} mm");
    assert!(
        (-mid.z - want).abs() < 0.03 * want,
        "sag {} vs {want}",
        -mid.z
    );
}
