//! Shapes on a linear Winkler layer (`sigma = E u / h`) come to rest where the layer force
//! `(E / h) V(delta)` equals their weight, `V` the volume of the shape below the face
//! plane: a sphere cap `pi delta^2 (R - delta / 3)`, an ellipsoid (affine image of the
//! sphere cap about its support radius along the normal) and a capsule lying flat (its core
//! length times the circular segment area plus the two half-sphere ends, one sphere cap).
//! Sunk past its equator a sphere goes on compressing the layer under its whole silhouette:
//! `V` is then the shadow volume `pi R^3 (2/3 + delta/R - 1)`, not the shrinking volume
//! below the plane. The pair reports the weight as its normal force.

use std::f64::consts::PI;

use dag::geom::na::{Q, V3};
use dag::sim::{
    Collider, ColliderShape, Face, Friction, IntegrationParameters, MassProperties, NormalLaw,
    RigidBody, World,
};

const G: f64 = 9.81e-3;
const M: f64 = 1.0;
const H_LAYER: f64 = 50.0;
const E: f64 = 3.5e-4; // GPa (0.35 MPa): sinks of 1 to 4 mm for 1 kg

/// A fixed 400 mm square face at z = 0 with damping ratio 0.5, and the body `b` carrying
/// `shape`, which starts touching the face at rest (the caller places it).
fn settle(shape: ColliderShape, b: RigidBody, e: f64) -> (f64, f64, f64) {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let body = w.add_body(b);
    let l = 200.0;
    w.add_face(Face {
        name: "layer".into(),
        body: ground,
        vertices_mm: vec![
            V3::new(-l, -l, 0.0),
            V3::new(l, -l, 0.0),
            V3::new(l, l, 0.0),
            V3::new(-l, l, 0.0),
        ],
        thickness_mm: H_LAYER,
        thickness_gradient: V3::zeros(),
        law: NormalLaw::Linear { modulus_gpa: e },
        friction: Friction::none(),
        damping_ratio: 0.5,
        touches: 1,
        block: 0,
    });
    w.add_collider(Collider {
        name: "shape".into(),
        body,
        shape,
        soft_layer: None,
        groups: 1,
    });
    let p = IntegrationParameters {
        end_time_ms: 600.0,
        dt_ms: Some(0.05),
        ..IntegrationParameters::default()
    };
    let s = w.run(&p, |_| {}).expect("settles");
    // Settled: the slowest of the three (the sphere, w = 0.08 rad/ms at its sink) has decayed
    // by e^{-zeta w t} = e^{-24} from a first amplitude of a few mm.
    assert!(
        s.final_kinetic_j < 1e-12,
        "still moving: {}",
        s.final_kinetic_j
    );
    let pair = &w.pairs[0];
    (pair.max_depth_mm, pair.normal_kn, pair.force_kn.z)
}

/// Root of an increasing `f` on `[0, hi]` by bisection.
fn root(f: impl Fn(f64) -> f64, hi: f64) -> f64 {
    let (mut a, mut b) = (0.0, hi);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if f(m) > 0.0 { b = m } else { a = m }
    }
    0.5 * (a + b)
}

fn body(name: &str, z: f64, locked: bool) -> RigidBody {
    let mut b = RigidBody::new(
        name,
        MassProperties::spherical(M, V3::zeros(), 1000.0),
        V3::new(0.0, 0.0, z),
        Q::identity(),
    );
    b.rotation_locked = locked;
    b
}

/// Asserts depth and force against the closed-form sink `expected`; returns the errors.
fn check(what: &str, (depth, normal, fz): (f64, f64, f64), expected: f64) -> (f64, f64) {
    let sink_err = (depth - expected) / expected;
    let force_err = (normal - M * G) / (M * G);
    // Static equilibrium does not depend on the time step: once settled, the only errors
    // are the leftover motion (e^-24) and rounding, so 0.1 % on the sink is generous and a
    // wrong cap volume (a missing end cap is 8 % of the capsule's) fails it. The reported
    // normal force must be the weight within 0.5 % (the damping term has died out).
    assert!(
        sink_err.abs() < 1e-3,
        "{what}: sink {depth} mm vs {expected} mm"
    );
    assert!(
        force_err.abs() < 5e-3,
        "{what}: normal force {normal} kN vs m g"
    );
    assert!(
        ((fz - M * G) / (M * G)).abs() < 5e-3,
        "{what}: vertical force {fz} kN"
    );
    eprintln!(
        "{what}: sink {depth:.5} mm vs closed form {expected:.5} mm ({:.2e} %), normal force \
         error {:.2e} %",
        sink_err * 100.0,
        force_err * 100.0
    );
    (sink_err, force_err)
}

#[test]
fn sphere_rests_where_e_over_h_times_the_cap_volume_is_its_weight() {
    let r = 50.0;
    let expected = root(|d| E / H_LAYER * PI * d * d * (r - d / 3.0) - M * G, r);
    // free to rotate: the layer force acts on the line through the centre
    let shape = ColliderShape::Ellipsoid {
        centre_mm: V3::zeros(),
        rotation: Q::identity(),
        semi_axes_mm: V3::repeat(r),
    };
    check(
        "sphere",
        settle(shape, body("sphere", r, false), E),
        expected,
    );
}

#[test]
fn ellipsoid_rests_at_the_cap_of_its_support_radius_along_the_normal() {
    // semi-axes 60, 40, 30 turned 90 deg about x: the 40 mm axis stands vertical
    let (a, b, c) = (60.0, 40.0, 30.0);
    let rot = Q::from_axis_angle(&V3::x_axis(), PI / 2.0);
    let r_n = b;
    let expected = root(
        |d| {
            let t = d / r_n;
            E / H_LAYER * PI * a * b * c * t * t * (1.0 - t / 3.0) - M * G
        },
        r_n,
    );
    let shape = ColliderShape::Ellipsoid {
        centre_mm: V3::zeros(),
        rotation: rot,
        semi_axes_mm: V3::new(a, b, c),
    };
    // rotation locked: resting on its middle axis is a rigid-body unstable equilibrium
    // (curvature radius c^2 / b < b), which this test is not about
    check(
        "ellipsoid",
        settle(shape, body("ellipsoid", r_n, true), E),
        expected,
    );
}

#[test]
fn capsule_lying_flat_rests_at_the_segment_plus_end_caps_sink() {
    let (len, r) = (120.0, 30.0);
    let volume = |d: f64| {
        let c = r - d;
        let segment = r * r * (c / r).acos() - c * (2.0 * r * d - d * d).sqrt();
        len * segment + PI * d * d * (r - d / 3.0)
    };
    let expected = root(|d| E / H_LAYER * volume(d) - M * G, r);
    let shape = ColliderShape::Capsule {
        p0_mm: V3::new(-len / 2.0, 0.0, 0.0),
        p1_mm: V3::new(len / 2.0, 0.0, 0.0),
        radius_mm: r,
    };
    // rotation locked: the capsule's roll about its axis is neutral
    let (sink_err, _) = check(
        "capsule",
        settle(shape, body("capsule", r, true), E),
        expected,
    );
    // the end caps matter: without them the sink would be deeper by more than 5 %
    let no_caps = root(
        |d| {
            let c = r - d;
            E / H_LAYER * len * (r * r * (c / r).acos() - c * (2.0 * r * d - d * d).sqrt()) - M * G
        },
        r,
    );
    assert!((no_caps - expected) / expected > 0.05 && sink_err.abs() < 1e-3);
}

#[test]
fn sphere_sunk_past_its_equator_rests_at_the_shadow_volume_sink() {
    // a 2.5 mm sphere (small: it settles within the run) on a layer soft enough to take it
    // 1.5 radii down
    let r = 2.5;
    let shadow = |d: f64| {
        if d <= r {
            PI * d * d * (r - d / 3.0)
        } else {
            PI * r.powi(3) * (2.0 / 3.0 + d / r - 1.0)
        }
    };
    let e = M * G * H_LAYER / shadow(1.5 * r);
    let expected = root(|d| e / H_LAYER * shadow(d) - M * G, 2.0 * r);
    assert!((expected - 1.5 * r).abs() < 1e-9);
    // the volume below the plane would leave it 0.15 mm (4 %) deeper (fails the 0.1 % check)
    let below_plane = root(
        |d| e / H_LAYER * PI * d * d * (r - d / 3.0) - M * G,
        2.0 * r,
    );
    assert!((below_plane - expected) / expected > 0.03);
    let shape = ColliderShape::Ellipsoid {
        centre_mm: V3::zeros(),
        rotation: Q::identity(),
        semi_axes_mm: V3::repeat(r),
    };
    check(
        "sphere past its equator",
        settle(shape, body("sphere", r, false), e),
        expected,
    );
}
