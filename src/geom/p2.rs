//! Plane vector helpers on plain `[f64; 2]` arrays (the booster module uses them for the
//! sagittal (X, Z) plane).

/// A point or vector of a plane, e.g. `[x_mm, z_mm]` of the sagittal plane.
pub type P2 = [f64; 2];

/// Sum a + b.
pub fn add(a: P2, b: P2) -> P2 {
    [a[0] + b[0], a[1] + b[1]]
}
/// Difference a - b.
pub fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
/// a scaled by s.
pub fn scale(a: P2, s: f64) -> P2 {
    [a[0] * s, a[1] * s]
}
/// Dot product.
pub fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
/// Scalar cross product `a0 b1 - a1 b0` (the out-of-plane component of the 3-D cross
/// product of the two plane vectors).
pub fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
/// Euclidean length.
pub fn norm(a: P2) -> f64 {
    dot(a, a).sqrt()
}
/// Distance between two points.
pub fn dist(a: P2, b: P2) -> f64 {
    norm(sub(a, b))
}
/// Point at parameter t on the segment a -> b (t = 0: a, t = 1: b).
pub fn lerp(a: P2, b: P2, t: f64) -> P2 {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}
/// Intersection of lines p + s*u and q + t*v; `None` when (near) parallel.
pub fn intersect(p: P2, u: P2, q: P2, v: P2) -> Option<P2> {
    let den = cross(u, v);
    if den.abs() < 1e-12 {
        return None;
    }
    let s = cross(sub(q, p), v) / den;
    Some(add(p, scale(u, s)))
}
/// Foot of the perpendicular from `p` onto the line `a + s*u` (`u` unit).
pub fn foot(p: P2, a: P2, u: P2) -> P2 {
    add(a, scale(u, dot(sub(p, a), u)))
}
