//! Distance between two convex shapes (GJK on their cores, radii subtracted afterwards).
//!
//! The closest point of the current simplex is found by enumerating its sub-simplices (at most
//! 15 for a tetrahedron) and keeping the affine minimiser with positive barycentric weights and
//! the least norm: simple and robust for the few thousand queries positioning needs.

use crate::occupant::math::V3;
use crate::occupant::shape::WorldShape;

/// Signed gap (mm) between two world shapes: the exact distance when they are apart; when they
/// overlap, `-(depth)` if the cores are still apart (capsule pairs), else `-UNKNOWN_DEPTH_MM`.
pub(crate) fn gap(a: &WorldShape, b: &WorldShape) -> f64 {
    let rsum = a.radius() + b.radius();
    match core_distance(a, b) {
        Some(d) => d - rsum,
        None => -UNKNOWN_DEPTH_MM - rsum,
    }
}

/// Value reported as penetration depth (mm) when the cores intersect and the depth is not
/// computed: small, so only its sign is meaningful.
pub(crate) const UNKNOWN_DEPTH_MM: f64 = 1e-3;

/// Distance between the cores, or `None` if the cores intersect.
fn core_distance(a: &WorldShape, b: &WorldShape) -> Option<f64> {
    let sup = |d: &V3| a.core_support(d) - b.core_support(&-d);
    let mut simplex: Vec<V3> = Vec::with_capacity(4);
    let mut v = sup(&V3::x());
    if v.norm_squared() < 1e-24 {
        return None;
    }
    simplex.push(v);
    for _ in 0..96 {
        let w = sup(&-v);
        let vv = v.norm_squared();
        // upper bound |v|, lower bound v.w/|v|
        if vv - v.dot(&w) <= 1e-10 * vv.max(1e-6)
            || simplex.iter().any(|s| (s - w).norm_squared() < 1e-20)
        {
            return Some(vv.sqrt());
        }
        simplex.push(w);
        let (nv, kept) = closest_on_simplex(&simplex);
        simplex = kept;
        v = nv;
        if simplex.len() == 4 || v.norm_squared() < 1e-18 {
            return None;
        }
    }
    Some(v.norm())
}

/// Closest point of conv(points) to the origin and the minimal subset supporting it.
fn closest_on_simplex(points: &[V3]) -> (V3, Vec<V3>) {
    let n = points.len();
    let mut best: Option<(f64, V3, u32)> = None;
    for mask in 1u32..(1 << n) {
        let idx: Vec<usize> = (0..n).filter(|i| mask & (1 << i) != 0).collect();
        if let Some((p, ok)) = affine_min(points, &idx)
            && ok
        {
            let d = p.norm_squared();
            if best.as_ref().is_none_or(|(bd, _, _)| d < *bd - 1e-18) {
                best = Some((d, p, mask));
            }
        }
    }
    let (_, p, mask) = best.unwrap_or((points[0].norm_squared(), points[0], 1));
    let kept = (0..n)
        .filter(|i| mask & (1 << i) != 0)
        .map(|i| points[i])
        .collect();
    (p, kept)
}

/// Minimiser of |x| on the affine hull of `points[idx]`; `ok` if all weights are positive.
fn affine_min(points: &[V3], idx: &[usize]) -> Option<(V3, bool)> {
    let y0 = points[idx[0]];
    let m = idx.len() - 1;
    if m == 0 {
        return Some((y0, true));
    }
    let e: Vec<V3> = idx[1..].iter().map(|&i| points[i] - y0).collect();
    let mut g = nalgebra::DMatrix::<f64>::zeros(m, m);
    let mut rhs = nalgebra::DVector::<f64>::zeros(m);
    for i in 0..m {
        for j in 0..m {
            g[(i, j)] = e[i].dot(&e[j]);
        }
        rhs[i] = -e[i].dot(&y0);
    }
    let scale = g.diagonal().max().max(1e-30);
    let chol = g.clone().cholesky()?;
    let mu = chol.solve(&rhs);
    // reject near-degenerate sub-simplices
    if g.determinant().abs() < 1e-14 * scale.powi(m as i32) {
        return None;
    }
    let l0 = 1.0 - mu.sum();
    let ok = l0 > 0.0 && mu.iter().all(|&x| x > 0.0);
    let mut p = y0;
    for i in 0..m {
        p += e[i] * mu[i];
    }
    Some((p, ok))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::occupant::math::Q;

    fn sphere(c: [f64; 3], r: f64) -> WorldShape {
        WorldShape::Ellipsoid {
            centre: V3::new(c[0], c[1], c[2]),
            rot: Q::identity(),
            semi: V3::new(r, r, r),
        }
    }

    #[test]
    fn sphere_gap_is_centre_distance_minus_radii() {
        let g = gap(
            &sphere([0.0, 0.0, 0.0], 10.0),
            &sphere([30.0, 40.0, 0.0], 15.0),
        );
        assert!((g - 25.0).abs() < 1e-4, "{g}");
    }

    #[test]
    fn crossed_capsules_gap_and_depth_are_exact() {
        let a = WorldShape::Capsule {
            p0: V3::new(-50.0, 0.0, 0.0),
            p1: V3::new(50.0, 0.0, 0.0),
            radius: 5.0,
        };
        let b = WorldShape::Capsule {
            p0: V3::new(0.0, -50.0, 12.0),
            p1: V3::new(0.0, 50.0, 12.0),
            radius: 4.0,
        };
        assert!((gap(&a, &b) - 3.0).abs() < 1e-9);
        let c = WorldShape::Capsule {
            p0: V3::new(0.0, -50.0, 7.0),
            p1: V3::new(0.0, 50.0, 7.0),
            radius: 4.0,
        };
        assert!((gap(&a, &c) + 2.0).abs() < 1e-9);
    }

    #[test]
    fn box_hull_against_ellipsoid() {
        let mut verts = Vec::new();
        for x in [-100.0, 100.0] {
            for y in [-100.0, 100.0] {
                for z in [-50.0, 0.0] {
                    verts.push(V3::new(x, y, z));
                }
            }
        }
        let hull = WorldShape::Hull { verts };
        let e = WorldShape::Ellipsoid {
            centre: V3::new(10.0, 5.0, 27.0),
            rot: Q::from_axis_angle(&V3::y_axis(), 0.5),
            semi: V3::new(40.0, 30.0, 20.0),
        };
        // lowest point of the rotated ellipsoid: c_z - sqrt((a sin t)^2 + (c cos t)^2)
        let (a, c, t) = (40.0f64, 20.0f64, 0.5f64);
        let low = 27.0 - ((a * t.sin()).powi(2) + (c * t.cos()).powi(2)).sqrt();
        let g = gap(&hull, &e);
        assert!((g - low).abs() < 1e-3, "{g} vs {low}");
    }
}
