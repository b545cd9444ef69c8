//! Webbing hysteresis (`BeltParams::backbone`, LS-DYNA `*MAT_SEATBELT` with an unloading
//! curve): webbing that loads along EA and unloads `k` times stiffer gives back the triangle
//! under its unloading line over the one under its loading line, `1 / k` at small strain and
//! `(1 + e) / (k + e)` when loaded to engineering strain `e` of its virgin length (the
//! unloading line is `k EA` on the longer, set length). A 20 kg mass pulling a 400 mm strap
//! from a fixed anchor at 6 mm/ms is stopped and thrown back with that share of its kinetic
//! energy (elastic webbing: all of it), for k = 2 and 3; the hysteresis booked is the rest
//! and the energy balance closes; the strap keeps its set.

use dag::geom::na::{Q, V3};
use dag::sim::{
    Belt, BeltParams, BeltPoint, IntegrationParameters, MassProperties, PointKind, RigidBody,
    WebbingLaw, World,
};

const EA: f64 = 142.9; // kN
const V0: f64 = 6.0; // mm/ms
const MASS: f64 = 20.0; // kg
const LENGTH: f64 = 400.0; // mm

struct Rebound {
    kinetic_j: f64,
    peak_kn: f64,
    hysteresis_j: f64,
    worst_residual_j: f64,
    webbing_mm: f64,
}

fn rebound(k: f64) -> Rebound {
    let mut w = World::new();
    let g = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut m = RigidBody::new(
        "mass",
        MassProperties::spherical(MASS, V3::zeros(), 0.4 * MASS * 80.0 * 80.0),
        V3::new(LENGTH, 0.0, 0.0),
        Q::identity(),
    );
    m.velocity = V3::new(V0, 0.0, 0.0);
    let b = w.add_body(m);
    let params = BeltParams {
        law: WebbingLaw::Linear { ea_kn: EA * k },
        backbone: (k > 1.0).then_some(WebbingLaw::Linear { ea_kn: EA }),
        mass_per_length_kg_per_mm: 6e-5,
        mass_scale: 1.0,
        element_length_mm: 25.0,
        damping_ratio: 0.0,
        mass_damping_per_ms: 0.0,
        mass_damping_along: 0.0,
        contact_stiffness_kn_per_mm: 0.5,
        contact_damping_ratio: 0.5,
        contact_radius_mm: 0.6,
        strap_speed_mm_per_ms: 10.0,
    };
    let points = vec![
        BeltPoint::new("anchor", PointKind::Anchor, g, V3::zeros()),
        BeltPoint::new("mass", PointKind::Anchor, b, V3::zeros()),
    ];
    let belt = Belt::new("strap", params, points, &[Vec::new()], vec![], &w.bodies).unwrap();
    w.add_belt(belt);
    let p = IntegrationParameters {
        end_time_ms: 60.0,
        gravity_mm_ms2: V3::zeros(),
        history_interval_ms: 0.5,
        ..IntegrationParameters::default()
    };
    let (mut first, mut worst, mut peak) = (None, 0.0f64, 0.0f64);
    w.run(&p, |w| {
        let e = w.energies();
        let e0 = *first.get_or_insert(e);
        let r = (e.total_j() - e0.total_j()) - (e.external_work_j - e0.external_work_j);
        worst = worst.max(r.abs());
        for s in &w.belts[0].spans {
            peak = s.tension.iter().fold(peak, |m, &t| m.max(t));
        }
    })
    .unwrap();
    let v = w.bodies[b].velocity;
    assert!(v.x < 0.0, "k {k}: the mass was not thrown back ({v:?})");
    Rebound {
        kinetic_j: 0.5 * MASS * v.norm_squared(),
        peak_kn: peak,
        hysteresis_j: w.energies().dissipated_belt_hysteresis_j,
        worst_residual_j: worst,
        webbing_mm: w.belts[0].webbing_mm(),
    }
}

#[test]
fn hysteretic_webbing_gives_back_the_unloading_triangle() {
    let ke0 = 0.5 * MASS * V0 * V0; // 360 J
    let elastic = rebound(1.0);
    assert!(
        (elastic.kinetic_j / ke0 - 1.0).abs() < 0.01,
        "elastic webbing gives back {:.1} of {ke0} J",
        elastic.kinetic_j
    );
    assert_eq!(elastic.hysteresis_j, 0.0);
    assert!((elastic.webbing_mm - LENGTH).abs() < 1e-9);
    for k in [2.0, 3.0] {
        let r = rebound(k);
        let e = r.peak_kn / EA;
        let want = (1.0 + e) / (k + e);
        let share = r.kinetic_j / ke0;
        assert!(
            (share / want - 1.0).abs() < 0.01,
            "k {k}: {share:.4} of the energy back at strain {e:.4}, closed form {want:.4}"
        );
        assert!(
            (r.hysteresis_j - (ke0 - r.kinetic_j)).abs() < 0.01 * ke0,
            "k {k}: hysteresis {:.1} J against the {:.1} J not given back",
            r.hysteresis_j,
            ke0 - r.kinetic_j
        );
        assert!(
            r.worst_residual_j < 0.005 * ke0,
            "k {k}: residual {:.2} J",
            r.worst_residual_j
        );
        // the set: the loaded length less what the unloading line takes back
        let set = LENGTH * (1.0 + e) / (1.0 + e / k);
        assert!(
            (r.webbing_mm / set - 1.0).abs() < 0.01,
            "k {k}: webbing {:.1} mm, set length {set:.1} mm",
            r.webbing_mm
        );
    }
}
