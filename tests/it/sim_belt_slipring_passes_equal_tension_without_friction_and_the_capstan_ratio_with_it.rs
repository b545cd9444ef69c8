//! Webbing pulled through a slipring against a retractor's spool force: without friction
//! both sides carry the spool force; with friction mu over a wrap angle theta the pulled
//! side carries `F exp(mu theta)` (the capstan equation). The webbing between the anchor
//! and the retractor grows by exactly what the retractor paid out.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, BodyStatus, Curve, IntegrationParameters, PointKind, RigidBody,
    WebbingLaw, World,
};

const F: f64 = 0.05; // spool force, kN

/// A 100 kN EA webbing in 10 mm elements, undamped by mass (other belt tests share it).
pub(crate) fn params() -> BeltParams {
    BeltParams {
        law: WebbingLaw::Linear { ea_kn: 100.0 },
        backbone: None,
        mass_per_length_kg_per_mm: 6e-5,
        mass_scale: 1.0,
        element_length_mm: 10.0,
        damping_ratio: 0.2,
        mass_damping_per_ms: 0.0,
        mass_damping_along: 1.0,
        contact_stiffness_kn_per_mm: 1.0,
        contact_damping_ratio: 0.2,
        contact_radius_mm: 0.5,
        strap_speed_mm_per_ms: 1.0,
    }
}

/// Pull the anchor end away at 0.5 mm/ms for 80 ms; (pulled-side tension, retractor-side
/// tension, growth of the webbing, retractor payout), tensions as the end points' pulls
/// averaged over the last 40 ms.
fn pull(friction: f64) -> (f64, f64, f64, f64) {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut puller = RigidBody::fixed("puller", V3::zeros(), Q::identity());
    puller.status = BodyStatus::Prescribed {
        axis: -V3::x(),
        velocity: Curve::new(vec![[0.0, 0.0], [10.0, 0.5]]).unwrap(),
    };
    let puller = w.add_body(puller);
    let points = vec![
        BeltPoint::new(
            "anchor",
            PointKind::Anchor,
            puller,
            V3::new(-300.0, 0.0, 0.0),
        ),
        BeltPoint::new(
            "ring",
            PointKind::Slipring { friction },
            ground,
            V3::zeros(),
        ),
        BeltPoint::new(
            "retractor",
            PointKind::Retractor {
                spool_force_kn: F,
                lock_payout_mm: None,
            },
            ground,
            V3::new(0.0, 0.0, -300.0),
        ),
    ];
    let belt = Belt::new("b", params(), points, &[], vec![], &w.bodies).unwrap();
    let start = belt.webbing_mm();
    w.add_belt(belt);
    let p = IntegrationParameters {
        end_time_ms: 80.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.1,
        ..IntegrationParameters::default()
    };
    let mut sums = [0.0; 3];
    w.run(&p, |w| {
        if w.time_ms > 40.0 {
            let b = &w.belts[0];
            sums[0] += b.points[0].force_kn.norm();
            sums[1] += b.points[2].force_kn.norm();
            sums[2] += 1.0;
        }
    })
    .unwrap();
    let b = &w.belts[0];
    let mean = |k: usize| sums[k] / sums[2];
    // the wrap angle is the right angle of the layout
    assert!((b.points[1].wrap_rad - std::f64::consts::FRAC_PI_2).abs() < 0.01);
    (
        mean(0),
        mean(1),
        b.webbing_mm() - start,
        b.points[2].payout_mm,
    )
}

#[test]
fn frictionless_slipring_passes_the_spool_force_unchanged() {
    let (pulled, spool, growth, payout) = pull(0.0);
    assert!((spool - F).abs() < 0.01 * F, "retractor side {spool}");
    assert!((pulled - F).abs() < 0.02 * F, "pulled side {pulled}");
    assert!(payout > 30.0, "the retractor paid out {payout} mm");
    assert!(
        (growth - payout).abs() < 1e-9 * payout.max(1.0),
        "{growth} vs {payout}"
    );
}

#[test]
fn slipring_friction_gives_the_capstan_ratio() {
    let mu = 0.3;
    let (pulled, spool, growth, payout) = pull(mu);
    let want = (mu * std::f64::consts::FRAC_PI_2).exp();
    assert!(
        (pulled / spool - want).abs() < 0.02 * want,
        "ratio {} vs exp(mu theta) {want}",
        pulled / spool
    );
    assert!((growth - payout).abs() < 1e-9 * payout.max(1.0));
}
