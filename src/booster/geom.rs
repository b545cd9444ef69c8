//! Small sagittal-plane (X, Z) vector helpers; private to the booster module.

/// A point or vector in the sagittal plane: `[x_mm, z_mm]` of the global frame.
pub type P2 = [f64; 2];

pub fn add(a: P2, b: P2) -> P2 {
    [a[0] + b[0], a[1] + b[1]]
}
pub fn sub(a: P2, b: P2) -> P2 {
    [a[0] - b[0], a[1] - b[1]]
}
pub fn scale(a: P2, s: f64) -> P2 {
    [a[0] * s, a[1] * s]
}
pub fn dot(a: P2, b: P2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
/// z-component of the 3-D cross product (a, 0) x (b, 0) taken in the (x, z) plane order.
pub fn cross(a: P2, b: P2) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
pub fn norm(a: P2) -> f64 {
    dot(a, a).sqrt()
}
pub fn dist(a: P2, b: P2) -> f64 {
    norm(sub(a, b))
}
pub fn lerp(a: P2, b: P2, t: f64) -> P2 {
    [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t]
}
/// Unit direction pointing forward (global -X) at `angle_deg` from the upward vertical:
/// 90 deg is level, below 90 rises forward (DESIGN.md section 4 cushion-angle convention).
pub fn forward_dir_from_vertical(angle_deg: f64) -> P2 {
    let a = angle_deg.to_radians();
    [-a.sin(), a.cos()]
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
