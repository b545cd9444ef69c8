//! Ellipsoid and capsule inertia formulas agree with a direct numerical integration of
//! r^2 - x_k^2 over a fine grid of the solid (an independent computation).

use dag::geom::{
    capsule_principal_inertia_kg_mm2, ellipsoid_principal_inertia_kg_mm2, ellipsoid_volume_mm3,
};

/// Integrate density * (r^2 - x_k^2) over the solid given by `inside`, in box [-l, l].
fn integrate(inside: impl Fn(f64, f64, f64) -> bool, l: [f64; 3], mass: f64) -> [f64; 3] {
    let n = 120;
    let h = [
        2.0 * l[0] / n as f64,
        2.0 * l[1] / n as f64,
        2.0 * l[2] / n as f64,
    ];
    let mut count = 0usize;
    let mut acc = [0.0f64; 3];
    for i in 0..n {
        let x = -l[0] + (i as f64 + 0.5) * h[0];
        for j in 0..n {
            let y = -l[1] + (j as f64 + 0.5) * h[1];
            for k in 0..n {
                let z = -l[2] + (k as f64 + 0.5) * h[2];
                if inside(x, y, z) {
                    count += 1;
                    acc[0] += y * y + z * z;
                    acc[1] += x * x + z * z;
                    acc[2] += x * x + y * y;
                }
            }
        }
    }
    acc.map(|a| a * mass / count as f64)
}

#[test]
fn ellipsoid_inertia_matches_numerical_integration() {
    let (a, b, c, m) = (40.0, 25.0, 60.0, 2.0);
    let num = integrate(
        |x, y, z| (x / a).powi(2) + (y / b).powi(2) + (z / c).powi(2) <= 1.0,
        [a, b, c],
        m,
    );
    let closed = ellipsoid_principal_inertia_kg_mm2([a, b, c], m);
    for k in 0..3 {
        assert!(
            (num[k] - closed[k]).abs() / closed[k] < 5e-3,
            "axis {k}: {} vs {}",
            num[k],
            closed[k]
        );
    }
    let v = ellipsoid_volume_mm3([a, b, c]);
    assert!((v - 4.0 / 3.0 * std::f64::consts::PI * a * b * c).abs() < 1e-6);
}

#[test]
fn capsule_inertia_matches_numerical_integration() {
    let (h, r, m) = (50.0, 20.0, 1.5);
    let num = integrate(
        |x, y, z| {
            let zc = z.clamp(-h, h);
            x * x + y * y + (z - zc).powi(2) <= r * r
        },
        [r, r, h + r],
        m,
    );
    let closed = capsule_principal_inertia_kg_mm2(h, r, m);
    for k in 0..3 {
        assert!(
            (num[k] - closed[k]).abs() / closed[k] < 5e-3,
            "axis {k}: {} vs {}",
            num[k],
            closed[k]
        );
    }
}
