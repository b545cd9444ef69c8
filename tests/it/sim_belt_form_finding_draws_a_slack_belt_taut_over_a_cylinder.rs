//! Form finding (`Belt::form_tension_kn`): a belt laid in a loose loop high over a fixed,
//! frictionless cylinder between two anchors draws taut at the form tension. It ends on the
//! closed-form taut path (two tangents and the arc between them), every element carries the
//! form tension, and the energy account closes: the resets' pull is booked as retractor work.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, IntegrationParameters, Obstacle, ObstacleShape, PointKind,
    RigidBody, WebbingLaw, World,
};

const T: f64 = 0.05;
const R: f64 = 50.0;
const RC: f64 = 0.5;

/// The taut length from (-150, -100) over the top of the circle of radius `r` at the
/// origin to (150, -100) (x, z): two tangents and the arc between their tangent points.
fn taut_length(r: f64) -> f64 {
    let (x, z) = (-150.0_f64, -100.0_f64);
    let d = x.hypot(z);
    let tangent = (d * d - r * r).sqrt();
    // the tangent point is the anchor's direction turned by acos(r / d) toward the top
    let t_angle = z.atan2(x).rem_euclid(std::f64::consts::TAU) - (r / d).acos();
    let arc = 2.0 * (t_angle - std::f64::consts::FRAC_PI_2);
    2.0 * tangent + r * arc
}

#[test]
fn form_finding_draws_a_slack_belt_taut_over_a_cylinder() {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let points = vec![
        BeltPoint::new("a", PointKind::Anchor, ground, V3::new(-150.0, 0.0, -100.0)),
        BeltPoint::new("b", PointKind::Anchor, ground, V3::new(150.0, 0.0, -100.0)),
    ];
    // a loose loop: up to 250 mm, twice the cylinder's height above its axis
    let via = vec![
        V3::new(-120.0, 0.0, 150.0),
        V3::new(0.0, 0.0, 250.0),
        V3::new(120.0, 0.0, 150.0),
    ];
    let cylinder = Obstacle {
        name: "cylinder".into(),
        body: ground,
        shape: ObstacleShape::Capsule {
            p0_mm: V3::new(0.0, -100.0, 0.0),
            p1_mm: V3::new(0.0, 100.0, 0.0),
            radius_mm: R,
        },
        friction: 0.0,
        zone: None,
    };
    let params = BeltParams {
        law: WebbingLaw::Linear { ea_kn: 100.0 },
        backbone: None,
        mass_per_length_kg_per_mm: 6e-5,
        mass_scale: 4.0,
        element_length_mm: 5.0,
        damping_ratio: 0.1,
        mass_damping_per_ms: 0.2,
        mass_damping_along: 1.0,
        contact_stiffness_kn_per_mm: 2.0,
        contact_damping_ratio: 0.5,
        contact_radius_mm: RC,
        strap_speed_mm_per_ms: 1.0,
    };
    let mut belt = Belt::new("b", params, points, &[via], vec![cylinder], &w.bodies).unwrap();
    let loose = belt.webbing_mm();
    belt.form_tension_kn = Some(T);
    w.add_belt(belt);
    let p = IntegrationParameters {
        end_time_ms: 80.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 1.0,
        ..IntegrationParameters::default()
    };
    let e0 = w.energies();
    w.run(&p, |_| {}).unwrap();
    let e1 = w.energies();

    let b = &w.belts[0];
    let path: f64 = b.path().windows(2).map(|s| (s[1] - s[0]).norm()).sum();
    // nodes ride the cylinder at its radius plus theirs, less the penalty's small depth
    let want = taut_length(R + RC);
    assert!(
        loose > want + 150.0,
        "the stock loop is loose: {loose:.1} mm of webbing over a {want:.1} mm taut path"
    );
    assert!(
        (path - want).abs() < 0.005 * want,
        "taut path {path:.2} mm vs the closed form {want:.2} mm"
    );
    for (k, s) in b.spans.iter().enumerate() {
        for (j, t) in s.tension.iter().enumerate() {
            assert!(
                (t - T).abs() < 0.02 * T,
                "span {k} element {j} carries {:.2} N, not the form tension {:.0} N",
                t * 1e3,
                T * 1e3
            );
        }
    }
    // the webbing given up is what the pull booked: total minus external work is constant
    let drift = (e1.total_j() - e1.external_work_j) - (e0.total_j() - e0.external_work_j);
    let work = e1.external_work_j - e0.external_work_j;
    assert!(
        work > 0.9 * T * (loose - want),
        "the resets' pull did {work:.3} J taking in {:.1} mm",
        loose - want
    );
    assert!(
        drift.abs() < 0.02 * work,
        "energy account drifts {drift:.4} J of {work:.3} J of work"
    );
}
