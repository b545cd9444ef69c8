//! Without damping or friction the solver conserves energy: a sphere bouncing on a linear
//! elastic face (kinetic + gravity potential + the pair's stored layer energy) and a
//! two-body chain on spherical joints with rotational springs (kinetic + potential +
//! penalty and rotational spring energy) stay within 1 % of their initial total over 400 ms.
//! Two free bodies colliding through a face on one of them conserve linear and angular
//! momentum to rounding (equal and opposite forces at one point).

use dag::geom::na::{Q, V3, rotation_vector};
use dag::sim::{
    Collider, ColliderShape, Face, Friction, IntegrationParameters, Joint, MassProperties,
    NormalLaw, Penalty, RigidBody, RotationalSpring, SphericalJoint, World,
};
use nalgebra::Matrix3;

const G: f64 = 9.81e-3;

fn params(dt: f64) -> IntegrationParameters {
    IntegrationParameters {
        end_time_ms: 400.0,
        dt_ms: Some(dt),
        history_interval_ms: dt,
        ..IntegrationParameters::default()
    }
}

fn square_face(
    name: &str,
    body: dag::sim::BodyHandle,
    e: f64,
    h: f64,
    zeta: f64,
    fr: Friction,
) -> Face {
    let l = 300.0;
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

#[test]
fn sphere_bouncing_on_an_elastic_face_keeps_its_energy() {
    let (m, r, drop) = (1.0, 50.0, 20.0);
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let ball = w.add_body(RigidBody::new(
        "ball",
        MassProperties::spherical(m, V3::zeros(), 0.4 * m * r * r),
        V3::new(0.0, 0.0, r + drop),
        Q::identity(),
    ));
    w.add_face(square_face(
        "floor",
        ground,
        3.5e-4,
        50.0,
        0.0,
        Friction::none(),
    ));
    w.add_collider(Collider {
        name: "ball".into(),
        body: ball,
        shape: ColliderShape::Ellipsoid {
            centre_mm: V3::zeros(),
            rotation: Q::identity(),
            semi_axes_mm: V3::repeat(r),
        },
        soft_layer: None,
        groups: 1,
    });
    // potential measured from the touching height: the initial total is m g H = 0.196 J
    let total = |w: &World| {
        let b = &w.bodies[ball];
        b.kinetic_energy_j() + m * G * (b.com_mm.z - r) + w.pairs[0].stored_energy_j()
    };
    let e0 = m * G * drop;
    let mut worst = 0.0f64;
    let mut contacts = 0;
    let mut was_in = false;
    let mut deepest = 0.0f64;
    w.run(&params(0.02), |w| {
        worst = worst.max(((total(w) - e0) / e0).abs());
        let inside = w.pairs[0].active_points > 0;
        contacts += (inside && !was_in) as usize;
        was_in = inside;
        deepest = deepest.max(w.pairs[0].max_depth_mm);
    })
    .expect("bounces");
    // at least three impacts (each one 8 mm deep) in 400 ms
    assert!(contacts >= 3, "{contacts} contacts");
    // Tolerance 1 %: semi-implicit Euler keeps a shadow energy within O(w dt) = 1e-3 of
    // the true one here (w = 0.13 rad/ms at the deepest point, dt = 0.02 ms) and the
    // trapezoid path integral of the stored energy is second order; a lossy or energy-making
    // contact law, or a stored energy that disagrees with the force, would break it.
    // (Measured: the error swings by +-0.17 % during each contact, the shadow-energy offset
    // F v dt / 2 of semi-implicit Euler, and returns to under 0.05 % after it.)
    assert!(worst < 0.01, "energy drift {:.4} %", worst * 100.0);
    eprintln!(
        "bouncing sphere: {contacts} impacts, deepest {deepest:.3} mm, largest energy drift {:.4} %",
        worst * 100.0
    );
}

#[test]
fn two_body_chain_on_spherical_joints_with_rotational_springs_keeps_its_energy() {
    let (m, l) = (1.0, 200.0);
    let k_rot = 100.0; // kN mm/rad, isotropic, neutral at the start (hanging straight)
    let k_pen = 100.0; // kN/mm
    let inertia = Matrix3::from_diagonal(&V3::new(3000.0, 2000.0, 1000.0));
    let mut w = World::new();
    let base = w.add_body(RigidBody::fixed("base", V3::zeros(), Q::identity()));
    let mass = MassProperties {
        mass_kg: m,
        com_local_mm: V3::new(0.0, 0.0, -l / 2.0),
        inertia_kg_mm2: inertia,
    };
    let upper = w.add_body(RigidBody::new(
        "upper",
        mass.clone(),
        V3::zeros(),
        Q::identity(),
    ));
    let lower = w.add_body(RigidBody::new(
        "lower",
        mass,
        V3::new(0.0, 0.0, -l),
        Q::identity(),
    ));
    // spin both links in 3D; velocities consistent with the joints (anchors move together)
    let (w1, w2) = (V3::new(0.008, -0.012, 0.006), V3::new(-0.01, 0.016, -0.004));
    {
        let b = &mut w.bodies[upper];
        b.angular_velocity = w1;
        b.velocity = w1.cross(&b.com_mm);
    }
    {
        let knee_v = w1.cross(&V3::new(0.0, 0.0, -l));
        let b = &mut w.bodies[lower];
        b.angular_velocity = w2;
        b.velocity = knee_v + w2.cross(&(b.com_mm - V3::new(0.0, 0.0, -l)));
    }
    let joints = [
        (base, upper, V3::zeros()),
        (upper, lower, V3::new(0.0, 0.0, -l)),
    ];
    for (i, (b1, b2, a1)) in joints.iter().enumerate() {
        w.add_joint(
            format!("joint {i}"),
            Joint::Spherical(SphericalJoint {
                body1: *b1,
                body2: *b2,
                anchor1_mm: *a1,
                anchor2_mm: V3::zeros(),
                frame1: Q::identity(),
                frame2: Q::identity(),
                penalty: Penalty {
                    stiffness_kn_per_mm: k_pen,
                    damping_kn_ms_per_mm: 0.0,
                },
                spring: RotationalSpring::isotropic(
                    k_rot,
                    0.0,
                    0.0,
                    [f64::NEG_INFINITY; 3],
                    [f64::INFINITY; 3],
                ),
            }),
        );
    }
    let total = |w: &World| {
        let mut e = 0.0;
        for h in [upper, lower] {
            let b = &w.bodies[h];
            e += b.kinetic_energy_j() + m * G * b.com_mm.z;
        }
        for (b1, b2, a1) in &joints {
            let (p, c) = (&w.bodies[*b1], &w.bodies[*b2]);
            let gap = c.world_point(&V3::zeros()) - p.world_point(a1);
            // U = k |r|^2 / 2 for the rotation vector r of child relative to parent
            let r = rotation_vector(&(p.rotation.inverse() * c.rotation));
            e += 0.5 * k_pen * gap.norm_squared() + 0.5 * k_rot * r.norm_squared();
        }
        e
    };
    let e0 = total(&w);
    let p0 = e0 - w.kinetic_energy_j();
    let ke0 = w.kinetic_energy_j();
    let mut worst = 0.0f64;
    let mut largest_angle = 0.0f64;
    w.run(&params(0.01), |w| {
        // relative to the energy that moves: the initial kinetic energy
        worst = worst.max(((total(w) - e0) / ke0).abs());
        let r = rotation_vector(&w.bodies[upper].rotation);
        largest_angle = largest_angle.max(r.norm());
    })
    .expect("chain runs");
    assert!(
        largest_angle > 0.05,
        "the chain hardly moved: {largest_angle} rad"
    );
    // Tolerance 1 % of the initial kinetic energy (the potential's zero is arbitrary): the
    // rotation-vector spring law is conservative (the torque is -k r about the rotation
    // axis), the integrator symplectic-like to O(w dt) ~ 1e-3; a torque applied about the
    // wrong axis or a lost reaction torque on the parent would pump or drain energy.
    assert!(worst < 0.01, "energy drift {:.4} % of KE0", worst * 100.0);
    eprintln!(
        "spring chain: KE0 {ke0:.4} J (potential {p0:.4} J), largest angle {largest_angle:.3} rad, \
         largest energy drift {:.4} % of KE0",
        worst * 100.0
    );
}

#[test]
fn two_free_bodies_colliding_through_a_face_conserve_linear_and_angular_momentum() {
    let mut w = World::new();
    // a plate with a face on its +x side, and a ball thrown at it obliquely with spin;
    // contact damping and friction on: momentum does not care
    let plate = w.add_body(RigidBody::new(
        "plate",
        MassProperties {
            mass_kg: 3.0,
            com_local_mm: V3::new(10.0, 5.0, -3.0),
            inertia_kg_mm2: Matrix3::new(
                9000.0, 300.0, -200.0, 300.0, 7000.0, 100.0, -200.0, 100.0, 5000.0,
            ),
        },
        V3::zeros(),
        Q::from_axis_angle(&V3::z_axis(), 0.1),
    ));
    w.bodies[plate].velocity = V3::new(0.05, 0.0, -0.02);
    w.bodies[plate].angular_velocity = V3::new(0.0, 0.001, 0.0);
    let ball = w.add_body(RigidBody::new(
        "ball",
        MassProperties::spherical(1.0, V3::zeros(), 360.0),
        V3::new(120.0, 15.0, 10.0),
        Q::identity(),
    ));
    w.bodies[ball].velocity = V3::new(-0.6, 0.1, 0.05);
    w.bodies[ball].angular_velocity = V3::new(0.01, -0.02, 0.03);
    let fr = Friction {
        static_coef: 0.3,
        dynamic_coef: 0.25,
        tangential_stiffness_ratio: 0.5,
    };
    let l = 200.0;
    let mut face = square_face("plate face", plate, 0.01, 20.0, 0.2, fr);
    face.vertices_mm = vec![
        V3::new(50.0, -l, -l),
        V3::new(50.0, l, -l),
        V3::new(50.0, l, l),
        V3::new(50.0, -l, l),
    ];
    w.add_face(face);
    w.add_collider(Collider {
        name: "ball".into(),
        body: ball,
        shape: ColliderShape::Ellipsoid {
            centre_mm: V3::zeros(),
            rotation: Q::identity(),
            semi_axes_mm: V3::repeat(30.0),
        },
        soft_layer: None,
        groups: 1,
    });
    let momentum = |w: &World| {
        let (mut p, mut l) = (V3::zeros(), V3::zeros());
        for (_, b) in w.bodies.iter() {
            let r = b.rotation.to_rotation_matrix();
            let iw = r.matrix() * b.mass.inertia_kg_mm2 * r.matrix().transpose();
            p += b.velocity * b.mass.mass_kg;
            l += b.com_mm.cross(&(b.velocity * b.mass.mass_kg)) + iw * b.angular_velocity;
        }
        (p, l)
    };
    let (p0, l0) = momentum(&w);
    let (mut worst_p, mut worst_l) = (0.0f64, 0.0f64);
    let mut touched = false;
    let mut p = params(0.01);
    p.gravity_mm_ms2 = V3::zeros();
    p.end_time_ms = 200.0;
    w.run(&p, |w| {
        let (pn, ln) = momentum(w);
        worst_p = worst_p.max((pn - p0).norm() / p0.norm());
        worst_l = worst_l.max((ln - l0).norm() / l0.norm());
        touched |= w.pairs[0].active_points > 0;
    })
    .expect("collision runs");
    assert!(touched);
    // the ball bounced: its x velocity reversed relative to the plate
    let rel = w.bodies[ball].velocity - w.bodies[plate].velocity;
    assert!(rel.x > 0.1, "no rebound: {rel:?}");
    // Tolerance 1e-9 relative: forces are applied equal and opposite at the same point, and
    // semi-implicit Euler then changes total momentum by exactly zero up to rounding
    // (1e-16 per step, 2e4 steps).
    assert!(worst_p < 1e-9, "linear momentum drift {worst_p:e}");
    assert!(worst_l < 1e-9, "angular momentum drift {worst_l:e}");
    eprintln!(
        "collision: linear momentum drift {worst_p:.2e}, angular momentum drift {worst_l:.2e} \
         (relative), |P0| {:.3} kg mm/ms",
        p0.norm()
    );
}
