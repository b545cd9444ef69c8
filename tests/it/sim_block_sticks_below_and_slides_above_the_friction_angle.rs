//! A rotation-locked block on four surface nodes on a fixed inclined face with Coulomb
//! friction: 2 deg below the friction angle `atan(mu_s)` it stays (only the stick spring
//! stretches); above it, it slides down with `a = g (sin theta - mu_d cos theta)`.
//!
//! Gravity is ramped in over 50 ms (a `gravity_scale` curve) so that the block is loaded
//! quasi-statically: dropped at full gravity, the impact transient would overshoot the
//! static friction limit, and since `tan theta > mu_d` a block that once slips never sticks
//! again, which is the right physics but not this test's question.

use dag::geom::na::{Q, V3, rot_y_deg};
use dag::sim::{
    Collider, ColliderShape, Curve, Face, Friction, IntegrationParameters, MassProperties,
    NormalLaw, RigidBody, World,
};

const G: f64 = 9.81e-3;
const M: f64 = 2.0;
const MU_S: f64 = 0.5;
const MU_D: f64 = 0.4;
const NODE_AREA: f64 = 2500.0; // four 50 mm x 50 mm tributary areas
const H_LAYER: f64 = 20.0;
const E: f64 = 0.002; // GPa: k = 4 E A / h = 1 kN/mm normal, as much tangential
const K_TOTAL: f64 = 4.0 * E * NODE_AREA / H_LAYER;

/// The ground and the block both turned `deg` about y (the face's normal tilts toward +x,
/// so down the slope is the body-frame +x direction). Returns the world and the block's
/// down-slope unit vector.
fn incline(deg: f64) -> (World, V3) {
    let rot: Q = rot_y_deg(deg);
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("slope", V3::zeros(), rot));
    let mut b = RigidBody::new(
        "block",
        MassProperties::spherical(M, V3::new(0.0, 0.0, 20.0), 1000.0),
        V3::zeros(),
        rot,
    );
    b.rotation_locked = true;
    let block = w.add_body(b);
    let l = 2000.0;
    w.add_face(Face {
        name: "slope face".into(),
        body: ground,
        vertices_mm: vec![
            V3::new(-l, -l, 0.0),
            V3::new(l, -l, 0.0),
            V3::new(l, l, 0.0),
            V3::new(-l, l, 0.0),
        ],
        thickness_mm: H_LAYER,
        thickness_gradient: V3::zeros(),
        law: NormalLaw::Linear { modulus_gpa: E },
        friction: Friction {
            static_coef: MU_S,
            dynamic_coef: MU_D,
            tangential_stiffness_ratio: 1.0,
        },
        damping_ratio: 0.5,
        touches: 1,
        block: 0,
    });
    let a = 50.0;
    w.add_collider(Collider {
        name: "feet".into(),
        body: block,
        shape: ColliderShape::Nodes {
            points_mm: vec![
                V3::new(-a, -a, 0.0),
                V3::new(a, -a, 0.0),
                V3::new(a, a, 0.0),
                V3::new(-a, a, 0.0),
            ],
            areas_mm2: vec![NODE_AREA; 4],
        },
        soft_layer: None,
        groups: 1,
    });
    w.gravity_scale = Curve::new(vec![[0.0, 0.0], [50.0, 1.0]]).unwrap();
    let down = rot.transform_vector(&V3::x());
    assert!(down.z < 0.0);
    (w, down)
}

/// Run 400 ms; `(t, displacement along the slope)` every 0.5 ms.
fn run(deg: f64) -> Vec<(f64, f64)> {
    let (mut w, down) = incline(deg);
    let start = w.bodies.iter().nth(1).unwrap().1.com_mm;
    let p = IntegrationParameters {
        end_time_ms: 400.0,
        dt_ms: Some(0.01),
        history_interval_ms: 0.5,
        ..IntegrationParameters::default()
    };
    let mut s = Vec::new();
    w.run(&p, |w| {
        let b = w.bodies.iter().nth(1).unwrap().1;
        s.push((w.time_ms, (b.com_mm - start).dot(&down)));
    })
    .expect("runs");
    s
}

#[test]
fn block_two_degrees_below_the_friction_angle_stays_put() {
    let deg = MU_S.atan().to_degrees() - 2.0; // 24.57 deg: tan = 0.457, between mu_d and mu_s
    let s = run(deg);
    let moved = s.last().unwrap().1;
    // Stuck, the block only stretches the stick springs: m g sin(theta) / k_t = 0.008 mm.
    // Bound 0.05 mm: six times that, while sliding at mu_d from the start would cover
    // g (sin - mu_d cos) t^2 / 2 = 40 mm in 400 ms.
    let stretch = M * G * deg.to_radians().sin() / K_TOTAL;
    let largest = s.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
    assert!(largest < 0.05, "moved {largest} mm along the slope");
    assert!(
        ((moved - stretch) / stretch).abs() < 0.05,
        "rest stretch {moved} vs {stretch}"
    );
    eprintln!(
        "stick at {deg:.2} deg: displacement {moved:.5} mm (stick-spring stretch {stretch:.5} mm), \
         largest {largest:.5} mm"
    );
}

#[test]
fn block_above_the_friction_angle_slides_at_g_sin_minus_mu_d_cos() {
    let deg: f64 = 35.0;
    let th = deg.to_radians();
    let expected = G * (th.sin() - MU_D * th.cos()); // 2.41e-3 mm/ms^2
    let s = run(deg);
    // Least-squares quadratic s = c0 + c1 t + c2 t^2 over the last 200 ms (gravity constant
    // since 50 ms, the normal transient decayed by e^{-zeta w t} = e^{-35}): a = 2 c2.
    let pts: Vec<(f64, f64)> = s.into_iter().filter(|p| p.0 >= 200.0).collect();
    let a = 2.0 * quadratic_fit(&pts)[2];
    let err = (a - expected) / expected;
    // Tolerance 2 %: the fit is exact for a constant acceleration, the normal force is the
    // static m g cos(theta) once the transient has gone, and the slip force is exactly
    // mu_d N; static friction (mu_s) instead of dynamic would be 37 % slower.
    assert!(err.abs() < 0.02, "acceleration {a} vs {expected}");
    eprintln!(
        "slide at {deg} deg: acceleration {a:.9e} vs {expected:.9e} mm/ms^2 ({:.2e} %)",
        err * 100.0
    );
}

/// Coefficients `[c0, c1, c2]` of the least-squares quadratic through `(t, y)`.
fn quadratic_fit(p: &[(f64, f64)]) -> [f64; 3] {
    let t_mid = p.iter().map(|x| x.0).sum::<f64>() / p.len() as f64;
    let mut a = [[0.0f64; 4]; 3];
    for &(t, y) in p {
        let u = t - t_mid;
        let basis = [1.0, u, u * u];
        for i in 0..3 {
            for j in 0..3 {
                a[i][j] += basis[i] * basis[j];
            }
            a[i][3] += basis[i] * y;
        }
    }
    // Gauss elimination (the 3x3 normal equations are well conditioned around t_mid)
    for i in 0..3 {
        for r in i + 1..3 {
            let f = a[r][i] / a[i][i];
            let pivot = a[i];
            for (c, v) in a[r].iter_mut().enumerate().skip(i) {
                *v -= f * pivot[c];
            }
        }
    }
    let mut x = [0.0; 3];
    for i in (0..3).rev() {
        x[i] = (a[i][3] - (i + 1..3).map(|j| a[i][j] * x[j]).sum::<f64>()) / a[i][i];
    }
    // c2 is the same about t_mid as about 0
    x
}
