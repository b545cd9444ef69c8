//! Distance between two convex shapes (GJK on their cores, radii subtracted afterwards).
//!
//! The closest point of the current simplex is found by enumerating its sub-simplices (at most
//! 15 for a tetrahedron) and keeping the affine minimiser with positive barycentric weights and
//! the least norm: simple and robust for a few thousand queries per call.

use super::p3::{P3, add, dot, neg, norm2, scale, sub};
use super::shape::WorldShape;

/// Signed gap (mm) between two world shapes: the exact distance when they are apart; when they
/// overlap, `-(depth)` if the cores are still apart (capsule pairs), else `-UNKNOWN_DEPTH_MM`.
pub fn gap(a: &WorldShape, b: &WorldShape) -> f64 {
    let rsum = a.radius() + b.radius();
    match core_distance(a, b) {
        Some(d) => d - rsum,
        None => -UNKNOWN_DEPTH_MM - rsum,
    }
}

/// Value reported as penetration depth (mm) when the cores intersect and the depth is not
/// computed: small, so only its sign is meaningful.
pub const UNKNOWN_DEPTH_MM: f64 = 1e-3;

/// Distance between the cores, or `None` if the cores intersect.
fn core_distance(a: &WorldShape, b: &WorldShape) -> Option<f64> {
    let sup = |d: P3| sub(a.core_support(d), b.core_support(neg(d)));
    let mut simplex = [[0.0; 3]; 4];
    let mut n = 1;
    let mut v = sup([1.0, 0.0, 0.0]);
    if norm2(v) < 1e-24 {
        return None;
    }
    simplex[0] = v;
    for _ in 0..128 {
        let w = sup(neg(v));
        let vv = norm2(v);
        // |v| is an upper bound of the distance, v.w/|v| a lower bound
        if vv - dot(v, w) <= ABS_TOL_MM * vv.sqrt()
            || simplex[..n].iter().any(|s| norm2(sub(*s, w)) < 1e-20)
        {
            return Some(vv.sqrt());
        }
        simplex[n] = w;
        n += 1;
        let (nv, kept, m) = closest_on_simplex(&simplex[..n]);
        simplex = kept;
        n = m;
        v = nv;
        if n == 4 || norm2(v) < 1e-18 {
            return None;
        }
    }
    Some(norm2(v).sqrt())
}

/// Distance accuracy of the GJK loop (mm).
const ABS_TOL_MM: f64 = 1e-5;

/// Closest point of conv(points) to the origin and the minimal subset supporting it. The
/// last point is the newest support point and always belongs to the subset (GJK property).
fn closest_on_simplex(points: &[P3]) -> (P3, [P3; 4], usize) {
    let n = points.len();
    let last = n - 1;
    let mut best: Option<(f64, P3, u32)> = None;
    for mask in 0u32..(1 << last) {
        let mut idx = [0usize; 4];
        let mut m = 0;
        for i in 0..last {
            if mask & (1 << i) != 0 {
                idx[m] = i;
                m += 1;
            }
        }
        idx[m] = last;
        m += 1;
        if let Some(p) = affine_min(points, &idx[..m]) {
            let d = norm2(p);
            if best.is_none_or(|(bd, _, _)| d < bd) {
                best = Some((d, p, mask));
            }
        }
    }
    let (_, p, mask) = best.unwrap_or((norm2(points[last]), points[last], 0));
    let mut kept = [[0.0; 3]; 4];
    let mut m = 0;
    for (i, pt) in points.iter().enumerate() {
        if i == last || mask & (1 << i) != 0 {
            kept[m] = *pt;
            m += 1;
        }
    }
    (p, kept, m)
}

/// Minimiser of |x| on the affine hull of `points[idx]` if all its weights are positive.
fn affine_min(points: &[P3], idx: &[usize]) -> Option<P3> {
    let y0 = points[idx[0]];
    match idx.len() {
        1 => Some(y0),
        2 => {
            let e = sub(points[idx[1]], y0);
            let ee = norm2(e);
            if ee < 1e-20 {
                return None;
            }
            let mu = -dot(e, y0) / ee;
            (mu > 0.0 && mu < 1.0).then(|| add(y0, scale(e, mu)))
        }
        3 => {
            let e1 = sub(points[idx[1]], y0);
            let e2 = sub(points[idx[2]], y0);
            let (a, b, c) = (norm2(e1), dot(e1, e2), norm2(e2));
            let det = a * c - b * b;
            if det.abs() < 1e-12 * a * c {
                return None;
            }
            let (r1, r2) = (-dot(e1, y0), -dot(e2, y0));
            let m1 = (c * r1 - b * r2) / det;
            let m2 = (a * r2 - b * r1) / det;
            (m1 > 0.0 && m2 > 0.0 && m1 + m2 < 1.0)
                .then(|| add(y0, add(scale(e1, m1), scale(e2, m2))))
        }
        _ => {
            // tetrahedron: the origin inside means overlap; report it as the zero vector
            let e1 = sub(points[idx[1]], y0);
            let e2 = sub(points[idx[2]], y0);
            let e3 = sub(points[idx[3]], y0);
            let g = nalgebra::Matrix3::new(
                e1[0], e2[0], e3[0], e1[1], e2[1], e3[1], e1[2], e2[2], e3[2],
            );
            let scale_ = norm2(e1) * norm2(e2) * norm2(e3);
            if g.determinant().abs() < 1e-9 * scale_.sqrt() {
                return None;
            }
            let mu = g.try_inverse()? * nalgebra::Vector3::new(-y0[0], -y0[1], -y0[2]);
            (mu.iter().all(|&x| x > 0.0) && mu.sum() < 1.0).then_some([0.0; 3])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geom::na::{Q, V3};

    fn sphere(c: [f64; 3], r: f64) -> WorldShape {
        WorldShape::ellipsoid(V3::new(c[0], c[1], c[2]), Q::identity(), V3::new(r, r, r))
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
        let a = WorldShape::capsule(V3::new(-50.0, 0.0, 0.0), V3::new(50.0, 0.0, 0.0), 5.0);
        let b = WorldShape::capsule(V3::new(0.0, -50.0, 12.0), V3::new(0.0, 50.0, 12.0), 4.0);
        assert!((gap(&a, &b) - 3.0).abs() < 1e-9);
        let c = WorldShape::capsule(V3::new(0.0, -50.0, 7.0), V3::new(0.0, 50.0, 7.0), 4.0);
        assert!((gap(&a, &c) + 2.0).abs() < 1e-9);
    }

    #[test]
    fn box_hull_against_ellipsoid() {
        let mut verts = Vec::new();
        for x in [-100.0, 100.0] {
            for y in [-100.0, 100.0] {
                for z in [-50.0, 0.0] {
                    verts.push([x, y, z]);
                }
            }
        }
        let hull = WorldShape::Hull { verts };
        let e = WorldShape::ellipsoid(
            V3::new(10.0, 5.0, 27.0),
            Q::from_axis_angle(&V3::y_axis(), 0.5),
            V3::new(40.0, 30.0, 20.0),
        );
        // lowest point of the rotated ellipsoid: c_z - sqrt((a sin t)^2 + (c cos t)^2)
        let (a, c, t) = (40.0f64, 20.0f64, 0.5f64);
        let low = 27.0 - ((a * t.sin()).powi(2) + (c * t.cos()).powi(2)).sqrt();
        let g = gap(&hull, &e);
        assert!((g - low).abs() < 1e-3, "{g} vs {low}");
    }
}
