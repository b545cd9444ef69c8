//! Solver failures are typed and say when and where: a time step above the stable estimate
//! names the limiting element (before the run, or during it when a contact stiffens past
//! the estimate), a NaN state names the body, a shape driven through a thin layer names
//! collider and face; and identical inputs give bit-identical states.

use dag::geom::na::{Q, V3, rot_y_deg};
use dag::sim::{
    BodyHandle, Collider, ColliderShape, Face, Friction, IntegrationParameters, Joint,
    MassProperties, NormalLaw, Penalty, RigidBody, RotationalSpring, SimError, SphericalJoint,
    World,
};

fn floor(body: BodyHandle, name: &str, e: f64, h: f64, zeta: f64, fr: Friction) -> Face {
    let l = 500.0;
    Face {
        name: name.into(),
        body,
        vertices_mm: vec![
            V3::new(-l, -l, 0.0),
            V3::new(l, -l, 0.0),
            V3::new(l, l, 0.0),
            V3::new(-l, l, 0.0),
        ],
        thickness_mm: h,
        thickness_gradient: V3::zeros(),
        law: NormalLaw::Linear { modulus_gpa: e },
        friction: fr,
        damping_ratio: zeta,
        touches: 1,
        block: 0,
    }
}

fn sphere(name: &str, body: BodyHandle, r: f64) -> Collider {
    Collider {
        name: name.into(),
        body,
        shape: ColliderShape::Ellipsoid {
            centre_mm: V3::zeros(),
            rotation: Q::identity(),
            semi_axes_mm: V3::repeat(r),
        },
        soft_layer: None,
        groups: 1,
    }
}

fn ball(name: &str, m: f64, r: f64, at: V3) -> RigidBody {
    RigidBody::new(
        name,
        MassProperties::spherical(m, V3::zeros(), 0.4 * m * r * r),
        at,
        Q::identity(),
    )
}

/// A 1 kg ball (I = 1000 kg mm^2) hanging 100 mm below a fixed pivot on a 100 kN/mm
/// undamped penalty joint `neck`: the effective mass at the anchor is
/// 1 / (1/m + r^2 / I) = 1/11 kg, the critical step 2 sqrt(m_eff / k) = 0.060 ms.
fn hanging() -> World {
    let mut w = World::new();
    let pivot = w.add_body(RigidBody::fixed("pivot", V3::zeros(), Q::identity()));
    let head = w.add_body(ball("head", 1.0, 50.0, V3::new(0.0, 0.0, -100.0)));
    w.add_joint(
        "neck",
        Joint::Spherical(SphericalJoint {
            body1: pivot,
            body2: head,
            anchor1_mm: V3::zeros(),
            anchor2_mm: V3::new(0.0, 0.0, 100.0),
            frame1: Q::identity(),
            frame2: Q::identity(),
            penalty: Penalty {
                stiffness_kn_per_mm: 100.0,
                damping_kn_ms_per_mm: 0.0,
            },
            spring: RotationalSpring::free(),
        }),
    );
    w
}

#[test]
fn explicit_time_step_above_the_stable_estimate_names_the_limiting_joint() {
    let mut w = hanging();
    let mut p = IntegrationParameters::default();
    let est = w.stable_time_step(&p);
    assert_eq!(est.limited_by, "joint neck (translation)");
    // closed form of the undamped oscillator: dt_crit = 2 / w = 2 sqrt(m_eff / k)
    let m_eff = 1.0 / (1.0 + 100.0f64.powi(2) / 1000.0);
    assert!(
        (est.stable_ms - 2.0 * (m_eff / 100.0).sqrt()).abs() < 1e-12,
        "{est:?}"
    );
    p.dt_ms = Some(est.stable_ms * 1.01);
    match w.run(&p, |_| {}) {
        Err(SimError::UnstableTimeStep {
            time_ms,
            dt_ms,
            stable_ms,
            element,
        }) => {
            assert_eq!(time_ms, 0.0);
            assert_eq!(dt_ms, est.stable_ms * 1.01);
            assert_eq!(stable_ms, est.stable_ms);
            assert_eq!(element, "joint neck (translation)");
        }
        other => panic!("expected UnstableTimeStep, got {other:?}"),
    }
    // and at the default safety factor (half the limit) it runs
    p.dt_ms = Some(est.stable_ms * 0.5);
    p.end_time_ms = 10.0;
    w.run(&p, |_| {}).expect("runs at half the limit");
}

#[test]
fn the_joint_estimate_uses_the_effective_mass_at_an_offset_anchor() {
    // A 1 kg ball (I = 1000 kg mm^2) held at a point 100 mm from its centre: a force there
    // also turns it, so the point moves as a mass 1 / (1/m + r^2 / I) = 1/11 kg, and the
    // penalty's critical step is 2 sqrt(m_eff / k), not 2 sqrt(m / k) (3.3 times longer).
    let (m, i, r, k) = (1.0, 1000.0, 100.0, 100.0);
    let mut w = World::new();
    let pivot = w.add_body(RigidBody::fixed("pivot", V3::zeros(), Q::identity()));
    let b = w.add_body(RigidBody::new(
        "ball",
        MassProperties::spherical(m, V3::zeros(), i),
        V3::new(r, 0.0, 0.0),
        Q::identity(),
    ));
    w.bodies[b].angular_velocity = V3::new(0.0, 0.0, 0.01);
    w.bodies[b].velocity = V3::new(0.0, 0.01 * r, 0.0);
    w.add_joint(
        "offset",
        Joint::Spherical(SphericalJoint {
            body1: pivot,
            body2: b,
            anchor1_mm: V3::zeros(),
            anchor2_mm: V3::new(-r, 0.0, 0.0),
            frame1: Q::identity(),
            frame2: Q::identity(),
            penalty: Penalty {
                stiffness_kn_per_mm: k,
                damping_kn_ms_per_mm: 0.0,
            },
            spring: RotationalSpring::free(),
        }),
    );
    let p = IntegrationParameters {
        end_time_ms: 200.0,
        gravity_mm_ms2: V3::zeros(),
        ..IntegrationParameters::default()
    };
    let est = w.stable_time_step(&p);
    let m_eff = 1.0 / (1.0 / m + r * r / i);
    let expected = 2.0 * (m_eff / k).sqrt();
    assert!(
        ((est.stable_ms - expected) / expected).abs() < 1e-12,
        "estimate {} ms vs 2 sqrt(m_eff / k) = {expected} ms",
        est.stable_ms
    );
    // and the default run (half the estimate) is stable: the ball keeps circling the pivot
    let s = w.run(&p, |_| {}).expect("stable at half the estimate");
    assert!(
        (w.bodies[b].com_mm.norm() - r).abs() < 0.5,
        "{:?}",
        w.bodies[b].com_mm
    );
    assert!(s.final_kinetic_j < 1.01 * s.history[0][1]);
}

#[test]
fn contact_stiffening_past_the_estimate_fails_during_the_run_naming_the_contact() {
    // The estimate takes each contact at half its allowed compression (strain 0.49). A foam
    // that densifies at strain 0.6 (tangent modulus 0.01 -> 0.3 GPa, 30 times) is far
    // stiffer there: at a fifth of the estimate (stable up to 25 times the stiffness) a node
    // driven past strain 0.6 (2.4 J: reaches 6.5 mm of the 10 mm layer) fails in the run,
    // at the step the contact got too stiff, before it could go through.
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut body = RigidBody::new(
        "foot",
        MassProperties::spherical(1.0, V3::zeros(), 100.0),
        V3::zeros(),
        Q::identity(),
    );
    body.rotation_locked = true;
    body.velocity = V3::new(0.0, 0.0, -2.2);
    let b = w.add_body(body);
    let mut face = floor(ground, "foam", 0.0, 10.0, 0.0, Friction::none());
    face.law = NormalLaw::foam(vec![[0.0, 0.0], [0.6, 0.006], [0.7, 0.036]], 1.0, 1.0).unwrap();
    w.add_face(face);
    w.add_collider(Collider {
        name: "heel".into(),
        body: b,
        shape: ColliderShape::Nodes {
            points_mm: vec![V3::zeros()],
            areas_mm2: vec![100.0],
        },
        soft_layer: None,
        groups: 1,
    });
    let mut p = IntegrationParameters {
        end_time_ms: 50.0,
        ..IntegrationParameters::default()
    };
    let est = w.stable_time_step(&p);
    assert_eq!(est.limited_by, "contact heel on foam");
    // k = E A / h = 0.1 kN/mm at strain 0.49: 2 sqrt(m / k) = 6.32 ms
    assert!(
        (est.stable_ms - 2.0 * 10.0f64.sqrt()).abs() < 1e-9,
        "{est:?}"
    );
    p.dt_ms = Some(0.2 * est.stable_ms);
    match w.run(&p, |_| {}) {
        Err(SimError::UnstableTimeStep {
            time_ms,
            element,
            stable_ms,
            ..
        }) => {
            assert!(time_ms > 0.0, "failed at {time_ms}");
            assert_eq!(time_ms, w.time_ms);
            assert_eq!(element, "contact heel on foam");
            // the stiffness it failed at is the densified one: 30 times, sqrt(30) shorter
            assert!(
                (stable_ms - est.stable_ms / 30.0f64.sqrt()).abs() < 1e-9,
                "{stable_ms}"
            );
            let depth = w.pairs[0].max_depth_mm;
            assert!(depth > 6.0 && depth < 9.8, "failed at depth {depth} mm");
        }
        other => panic!("expected UnstableTimeStep in the run, got {other:?}"),
    }
}

#[test]
fn nan_velocity_fails_at_the_first_step_naming_the_body() {
    let mut w = hanging();
    let other = w.add_body(ball("tumbler", 1.0, 20.0, V3::new(500.0, 0.0, 0.0)));
    w.bodies[other].velocity = V3::new(f64::NAN, 0.0, 0.0);
    let p = IntegrationParameters {
        dt_ms: Some(0.05),
        ..IntegrationParameters::default()
    };
    match w.run(&p, |_| {}) {
        Err(e @ SimError::NotFinite { .. }) => {
            let SimError::NotFinite { time_ms, ref body } = e else {
                unreachable!()
            };
            assert_eq!(time_ms, 0.05);
            assert_eq!(body, "tumbler");
            assert!(e.to_string().contains("tumbler"), "{e}");
        }
        other => panic!("expected NotFinite, got {other:?}"),
    }
}

#[test]
fn shape_driven_through_a_thin_layer_is_a_runaway_penetration_naming_collider_and_face() {
    // 10 kg at 2 mm/ms (20 J) onto a 5 mm soft layer that can absorb 0.12 J at 98 %
    // compression: it goes through.
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let b = w.add_body(ball("pelvis", 10.0, 50.0, V3::new(0.0, 0.0, 60.0)));
    w.bodies[b].velocity = V3::new(0.0, 0.0, -2.0);
    w.add_face(floor(ground, "thin pad", 1e-4, 5.0, 0.1, Friction::none()));
    w.add_collider(sphere("pelvis shell", b, 50.0));
    let p = IntegrationParameters {
        dt_ms: Some(0.01),
        end_time_ms: 50.0,
        ..IntegrationParameters::default()
    };
    match w.run(&p, |_| {}) {
        Err(SimError::RunawayPenetration {
            time_ms,
            collider,
            face,
            depth_mm,
            thickness_mm,
        }) => {
            assert_eq!(collider, "pelvis shell");
            assert_eq!(face, "thin pad");
            assert_eq!(thickness_mm, 5.0);
            assert!(depth_mm > 0.98 * 5.0 && depth_mm < 0.98 * 5.0 + 2.0 * 0.01 + 1e-9);
            // Free flight from 10 mm above at 2 mm/ms under gravity reaches 4.9 mm deep at
            // 10 + 4.9 = 2 t + g t^2 / 2 (7.34 ms; the pad's 0.1 kN hardly slows 10 kg):
            // within 0.05 ms of that.
            let g: f64 = 9.81e-3;
            let t = (-2.0 + (4.0 + 2.0 * g * 14.9).sqrt()) / g;
            assert!(
                (time_ms - t).abs() < 0.05,
                "failed at {time_ms} ms, free flight {t} ms"
            );
        }
        other => panic!("expected RunawayPenetration, got {other:?}"),
    }
}

/// A chain hitting an inclined face with friction and a four-node block sliding on it:
/// joints, ellipsoid and node contact, stick-slip, damping, rotation.
fn busy_world() -> World {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), rot_y_deg(20.0)));
    let pivot = w.add_body(RigidBody::fixed(
        "pivot",
        V3::new(0.0, 0.0, 300.0),
        Q::identity(),
    ));
    let upper = w.add_body(ball("upper", 2.0, 40.0, V3::new(80.0, 0.0, 300.0)));
    let lower = w.add_body(ball("lower", 1.5, 35.0, V3::new(240.0, 10.0, 300.0)));
    for (name, b1, b2, a1, a2) in [
        (
            "shoulder",
            pivot,
            upper,
            V3::zeros(),
            V3::new(-80.0, 0.0, 0.0),
        ),
        (
            "elbow",
            upper,
            lower,
            V3::new(80.0, 0.0, 0.0),
            V3::new(-80.0, -10.0, 0.0),
        ),
    ] {
        w.add_joint(
            name,
            Joint::Spherical(SphericalJoint {
                body1: b1,
                body2: b2,
                anchor1_mm: a1,
                anchor2_mm: a2,
                frame1: Q::identity(),
                frame2: Q::identity(),
                penalty: Penalty {
                    stiffness_kn_per_mm: 50.0,
                    damping_kn_ms_per_mm: 0.5,
                },
                spring: RotationalSpring::isotropic(20.0, 2.0, 200.0, [-0.5; 3], [0.5; 3]),
            }),
        );
    }
    let mut block = RigidBody::new(
        "block",
        MassProperties::spherical(3.0, V3::new(0.0, 0.0, 20.0), 2000.0),
        V3::new(-100.0, 0.0, 40.0),
        rot_y_deg(20.0),
    );
    block.velocity = V3::new(0.1, 0.05, 0.0);
    let block = w.add_body(block);
    let fr = Friction {
        static_coef: 0.4,
        dynamic_coef: 0.3,
        tangential_stiffness_ratio: 0.8,
    };
    w.add_face(floor(ground, "slope", 0.002, 30.0, 0.3, fr));
    w.add_collider(sphere("lower shell", lower, 35.0));
    w.add_collider(sphere("upper shell", upper, 40.0));
    w.add_collider(Collider {
        name: "block feet".into(),
        body: block,
        shape: ColliderShape::Nodes {
            points_mm: vec![
                V3::new(-40.0, -40.0, 0.0),
                V3::new(40.0, -40.0, 0.0),
                V3::new(40.0, 40.0, 0.0),
                V3::new(-40.0, 40.0, 0.0),
            ],
            areas_mm2: vec![1600.0; 4],
        },
        soft_layer: None,
        groups: 1,
    });
    w
}

#[test]
fn identical_inputs_give_bit_identical_final_states() {
    let p = IntegrationParameters {
        end_time_ms: 400.0,
        ..IntegrationParameters::default()
    };
    let run = || {
        let mut w = busy_world();
        let s = w.run(&p, |_| {}).expect("busy world runs");
        (w, s)
    };
    let (a, sa) = run();
    let (b, sb) = run();
    // the run did something: contacts were made
    assert!(a.pairs.iter().any(|pr| pr.peak_depth_mm > 0.0));
    assert!(sa.steps > 100);
    let bits = |v: &V3| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    for ((_, x), (_, y)) in a.bodies.iter().zip(b.bodies.iter()) {
        assert_eq!(bits(&x.com_mm), bits(&y.com_mm), "{}", x.name);
        assert_eq!(bits(&x.velocity), bits(&y.velocity), "{}", x.name);
        assert_eq!(
            bits(&x.angular_velocity),
            bits(&y.angular_velocity),
            "{}",
            x.name
        );
        let q = |r: &Q| r.coords.iter().map(|c| c.to_bits()).collect::<Vec<_>>();
        assert_eq!(q(&x.rotation), q(&y.rotation), "{}", x.name);
    }
    assert_eq!(sa, sb);
    eprintln!(
        "determinism: {} steps of {:.4} ms, final kinetic {:.4e} J, bit-identical",
        sa.steps, sa.dt_ms, sa.final_kinetic_j
    );
}
