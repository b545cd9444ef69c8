//! Small vector/quaternion helpers: nalgebra inside the module, plain arrays at the boundary.
//!
//! Quaternions cross the boundary as `[w, x, y, z]` unit arrays with `w >= 0` (canonical sign),
//! so the same rotation always serialises to the same bytes.

use nalgebra::{Quaternion, Unit, UnitQuaternion, Vector3};

/// 3-vector in mm (or unitless direction).
pub type V3 = Vector3<f64>;
/// Unit quaternion (rotation).
pub type Q = UnitQuaternion<f64>;

/// Array `[x, y, z]` to vector.
pub fn v3(a: [f64; 3]) -> V3 {
    V3::new(a[0], a[1], a[2])
}

/// Vector to array `[x, y, z]`.
pub fn arr3(v: &V3) -> [f64; 3] {
    [v.x, v.y, v.z]
}

/// Array `[w, x, y, z]` to unit quaternion (normalised).
pub fn quat(a: [f64; 4]) -> Q {
    UnitQuaternion::from_quaternion(Quaternion::new(a[0], a[1], a[2], a[3]))
}

/// Unit quaternion to canonical `[w, x, y, z]` (w >= 0).
pub fn quat_arr(q: &Q) -> [f64; 4] {
    let s = if q.w < 0.0 { -1.0 } else { 1.0 };
    [s * q.w, s * q.i, s * q.j, s * q.k]
}

/// Rotation about the global/local +Y axis by `deg` degrees (positive tips +Z toward +X).
pub fn rot_y_deg(deg: f64) -> Q {
    UnitQuaternion::from_axis_angle(&Vector3::y_axis(), deg.to_radians())
}

/// Rotation taking the local +Z axis onto `dir` (any non-zero direction).
pub fn z_onto(dir: &V3) -> Q {
    let d = dir.normalize();
    UnitQuaternion::rotation_between(&Vector3::z(), &d).unwrap_or_else(|| {
        // antiparallel: half turn about X
        UnitQuaternion::from_axis_angle(&Unit::new_normalize(Vector3::x()), std::f64::consts::PI)
    })
}

/// Rotation vector (axis * angle, rad) of `q`, angle in [0, pi].
pub fn rotation_vector(q: &Q) -> V3 {
    let c = quat(quat_arr(q));
    c.scaled_axis()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rot_y_tips_z_toward_x() {
        let v = rot_y_deg(90.0) * V3::z();
        assert!((v - V3::x()).norm() < 1e-12);
    }

    #[test]
    fn quat_round_trip_is_canonical() {
        let q = rot_y_deg(200.0);
        let a = quat_arr(&q);
        assert!(a[0] >= 0.0);
        let back = quat(a);
        assert!(q.angle_to(&back) < 1e-12);
    }
}
