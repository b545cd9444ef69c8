//! A rotation-locked body carrying one surface node of area `A` on a fixed linear layer of
//! modulus `E` and thickness `h` is a mass on a spring `k = E A / h`: with the face's damping
//! ratio `zeta` it sinks to `m g / k` with the damped period `2 pi / (w sqrt(1 - zeta^2))`
//! and the log decrement `2 pi zeta / sqrt(1 - zeta^2)`; without damping, dropped from `H`,
//! it bounces with the closed-form period (flight plus contact) and peak depth `d` with
//! `m g (H + d) = k d^2 / 2`.

use std::f64::consts::PI;

use dag::geom::na::{Q, V3};
use dag::sim::{
    Collider, ColliderShape, Face, Friction, IntegrationParameters, MassProperties, NormalLaw,
    RigidBody, World,
};

const G: f64 = 9.81e-3;
const M: f64 = 1.0; // kg
const AREA: f64 = 100.0; // mm^2
const H_LAYER: f64 = 50.0; // mm
const E: f64 = 0.05; // GPa
const K: f64 = E * AREA / H_LAYER; // 0.1 kN/mm: w = 0.316 rad/ms, T = 19.9 ms
const DT: f64 = 0.01; // ms: w dt = 3e-3, Euler phase error (w dt)^2 / 24 = 4e-7

/// The node starts at height `z0` above the face, at rest. Returns the world.
fn world(z0: f64, zeta: f64) -> World {
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("ground", V3::zeros(), Q::identity()));
    let mut b = RigidBody::new(
        "mass",
        MassProperties::spherical(M, V3::zeros(), 1.0),
        V3::new(0.0, 0.0, z0),
        Q::identity(),
    );
    b.rotation_locked = true;
    let body = w.add_body(b);
    let l = 100.0;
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
        law: NormalLaw::Linear { modulus_gpa: E },
        friction: Friction::none(),
        damping_ratio: zeta,
        touches: 1,
        block: 0,
    });
    w.add_collider(Collider {
        name: "node".into(),
        body,
        shape: ColliderShape::Nodes {
            points_mm: vec![V3::zeros()],
            areas_mm2: vec![AREA],
        },
        soft_layer: None,
        groups: 1,
    });
    w
}

/// Run and sample `(t, z)` every step.
fn trace(w: &mut World, end: f64) -> Vec<(f64, f64)> {
    let p = IntegrationParameters {
        end_time_ms: end,
        dt_ms: Some(DT),
        history_interval_ms: DT,
        ..IntegrationParameters::default()
    };
    let mut out = Vec::new();
    w.run(&p, |w| {
        out.push((w.time_ms, w.bodies.iter().nth(1).unwrap().1.com_mm.z))
    })
    .expect("runs");
    out
}

/// Local maxima of `y` refined by a parabola through the three samples: `(t, y)`.
fn maxima(s: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for i in 1..s.len() - 1 {
        let (y0, y1, y2) = (s[i - 1].1, s[i].1, s[i + 1].1);
        if y1 > y0 && y1 >= y2 {
            let den = y0 - 2.0 * y1 + y2;
            let p = if den != 0.0 {
                0.5 * (y0 - y2) / den
            } else {
                0.0
            };
            out.push((s[i].0 + p * DT, y1 - 0.25 * (y0 - y2) * p));
        }
    }
    out
}

#[test]
fn damped_node_sinks_to_mg_over_k_with_the_damped_period_and_log_decrement() {
    let zeta = 0.1;
    let mut w = world(0.0, zeta);
    let s = trace(&mut w, 400.0);
    let sink = M * G / K;
    let omega = (K / M).sqrt();
    let td = 2.0 * PI / (omega * (1.0 - zeta * zeta).sqrt());
    let log_dec = 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt();
    // depth below the face, minus the static sink: a decaying cosine
    let dev: Vec<(f64, f64)> = s.iter().map(|&(t, z)| (t, -z - sink)).collect();
    let peaks = maxima(&dev);
    assert!(peaks.len() >= 5, "{peaks:?}");
    let mut worst_period = 0.0f64;
    let mut worst_dec = 0.0f64;
    for k in 0..4 {
        let (a, b) = (peaks[k], peaks[k + 1]);
        let period_err = ((b.0 - a.0) - td) / td;
        let dec_err = ((a.1 / b.1).ln() - log_dec) / log_dec;
        worst_period = worst_period.max(period_err.abs());
        worst_dec = worst_dec.max(dec_err.abs());
    }
    // Tolerances: the period and decrement of the discrete oscillator differ from the
    // continuous ones by O(w dt) = 3e-3 relative at most (damping uses the start-of-step
    // velocity); 0.5 % is well above that and far below a wrong k (a factor) or a wrong
    // damping split (zeta enters the decrement linearly).
    assert!(worst_period < 5e-3, "damped period error {worst_period:e}");
    assert!(worst_dec < 5e-3, "log decrement error {worst_dec:e}");
    // After 400 ms the amplitude is sink * e^{-zeta w 400} = 3e-6 sink.
    let z_end = s.last().unwrap().1;
    let sink_err = (-z_end - sink) / sink;
    assert!(sink_err.abs() < 1e-4, "sink {} vs {sink}", -z_end);
    let pair = &w.pairs[0];
    let force_err = (pair.normal_kn - M * G) / (M * G);
    assert!(
        force_err.abs() < 1e-4,
        "normal force {} vs m g",
        pair.normal_kn
    );
    eprintln!(
        "damped node: period error {:.4} %, log decrement error {:.4} %, sink error {:.2e} %, \
         force error {:.2e} %",
        worst_period * 100.0,
        worst_dec * 100.0,
        sink_err * 100.0,
        force_err * 100.0
    );
}

#[test]
fn undamped_drop_bounces_with_the_closed_form_period_and_peak_depth() {
    let drop = 10.0; // mm
    let mut w = world(drop, 0.0);
    let s = trace(&mut w, 400.0);
    let sink = M * G / K;
    let omega = (K / M).sqrt();
    let v = (2.0 * G * drop).sqrt();
    // Peak depth from energy: m g (H + d) = k d^2 / 2.
    let depth = (M * G + ((M * G).powi(2) + 2.0 * K * M * G * drop).sqrt()) / K;
    // Period: flight 2 v / g, plus the contact arc of the oscillation about the sink with
    // amplitude a = sqrt(sink^2 + (v / w)^2), entered and left at depth 0.
    let amp = (sink * sink + (v / omega).powi(2)).sqrt();
    assert!((sink + amp - depth).abs() < 1e-12);
    let period = 2.0 * v / G + (PI + 2.0 * (sink / amp).asin()) / omega;
    // apexes (maxima of z) and deepest points (maxima of -z)
    let apex = maxima(&s);
    let low: Vec<(f64, f64)> = maxima(&s.iter().map(|&(t, z)| (t, -z)).collect::<Vec<_>>());
    assert!(apex.len() >= 3 && low.len() >= 4, "{apex:?} {low:?}");
    let mut worst_period = 0.0f64;
    for p in apex.windows(2) {
        worst_period = worst_period.max((((p[1].0 - p[0].0) - period) / period).abs());
    }
    let mut worst_depth = 0.0f64;
    for l in &low {
        worst_depth = worst_depth.max(((l.1 - depth) / depth).abs());
    }
    let mut worst_apex = 0.0f64;
    for a in &apex {
        worst_apex = worst_apex.max(((a.1 - drop) / drop).abs());
    }
    // Tolerance 0.2 %: semi-implicit Euler keeps the energy of this piecewise-linear
    // oscillator to O(dt) per contact entry and exit (the spring switches on mid-step,
    // an error of k (v dt)^2 / 2 ~ 1e-6 J against m g H = 0.1 J); the period and depth of a
    // wrong stiffness or a lossy contact would be off by far more.
    assert!(worst_period < 2e-3, "bounce period error {worst_period:e}");
    assert!(worst_depth < 2e-3, "peak depth error {worst_depth:e}");
    assert!(worst_apex < 2e-3, "apex height error {worst_apex:e}");
    eprintln!(
        "undamped bounce: period {period:.3} ms error {:.4} %, peak depth {depth:.4} mm error \
         {:.4} %, apex error {:.4} %",
        worst_period * 100.0,
        worst_depth * 100.0,
        worst_apex * 100.0
    );
}
