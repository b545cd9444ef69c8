//! Convex shapes: ellipsoids and capsules posed in a body frame (their mass properties are
//! in `mass_properties/`) and world-frame shapes with support mappings.

use serde::{Deserialize, Serialize};

use super::mass_properties::{
    capsule_principal_inertia_kg_mm2, capsule_volume_mm3, ellipsoid_principal_inertia_kg_mm2,
    ellipsoid_volume_mm3,
};
use super::na::{Q, V3, quat, v3};
use super::p3::{P3, add, dot, neg, norm2, scale};

/// Kind and size of a contact shape (plain data).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ShapeKind {
    /// Solid ellipsoid with semi-axes (mm) along the shape's local x, y, z.
    Ellipsoid { semi_axes_mm: [f64; 3] },
    /// Capsule: segment of length `2 * half_length_mm` along local z swept by `radius_mm`.
    Capsule { half_length_mm: f64, radius_mm: f64 },
}

/// A contact surface attached to a body: kind, centre (mm) and orientation `[w,x,y,z]` of
/// the shape's local axes, both in the body frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactShape {
    /// Ellipsoid or capsule and its dimensions.
    pub kind: ShapeKind,
    /// Shape centre in the body frame (mm).
    pub centre_mm: [f64; 3],
    /// Orientation of the shape axes in the body frame, unit quaternion `[w,x,y,z]`.
    pub orientation_wxyz: [f64; 4],
}

impl ContactShape {
    /// Solid volume (mm^3).
    pub fn volume_mm3(&self) -> f64 {
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => ellipsoid_volume_mm3(semi_axes_mm),
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => capsule_volume_mm3(half_length_mm, radius_mm),
        }
    }

    /// Principal moments (kg mm^2) about the shape centre along the shape axes.
    pub fn principal_inertia_kg_mm2(&self, mass_kg: f64) -> [f64; 3] {
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => {
                ellipsoid_principal_inertia_kg_mm2(semi_axes_mm, mass_kg)
            }
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => capsule_principal_inertia_kg_mm2(half_length_mm, radius_mm, mass_kg),
        }
    }

    /// The shape placed in the world by its body's pose (`seg_pos` mm, `seg_rot`).
    pub fn placed(&self, seg_pos: &V3, seg_rot: &Q) -> WorldShape {
        let c = seg_pos + seg_rot.transform_vector(&v3(self.centre_mm));
        let r = seg_rot * quat(self.orientation_wxyz);
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => WorldShape::ellipsoid(c, r, v3(semi_axes_mm)),
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => {
                let axis = r.transform_vector(&V3::z()) * half_length_mm;
                WorldShape::capsule(c - axis, c + axis, radius_mm)
            }
        }
    }
}

/// A convex shape in world coordinates, ready for distance queries (plain arrays: the
/// support mapping is the hot loop of distance queries).
#[derive(Debug, Clone)]
pub enum WorldShape {
    /// Centre, world directions of the local axes, semi-axes.
    Ellipsoid { centre: P3, axes: [P3; 3], semi: P3 },
    /// Core segment and radius.
    Capsule { p0: P3, p1: P3, radius: f64 },
    /// Convex hull of points.
    Hull { verts: Vec<P3> },
}

impl WorldShape {
    /// Ellipsoid from nalgebra centre, rotation and semi-axes.
    pub fn ellipsoid(centre: V3, rot: Q, semi: V3) -> Self {
        let m = rot.to_rotation_matrix();
        let col = |k: usize| [m[(0, k)], m[(1, k)], m[(2, k)]];
        WorldShape::Ellipsoid {
            centre: [centre.x, centre.y, centre.z],
            axes: [col(0), col(1), col(2)],
            semi: [semi.x, semi.y, semi.z],
        }
    }

    /// Capsule from its core segment ends and radius.
    pub fn capsule(p0: V3, p1: V3, radius: f64) -> Self {
        WorldShape::Capsule {
            p0: [p0.x, p0.y, p0.z],
            p1: [p1.x, p1.y, p1.z],
            radius,
        }
    }

    /// Support point of the shape's core (capsule: its segment) along `dir`.
    #[inline]
    pub fn core_support(&self, dir: P3) -> P3 {
        match self {
            WorldShape::Ellipsoid { centre, axes, semi } => {
                let sd = [
                    semi[0] * dot(axes[0], dir),
                    semi[1] * dot(axes[1], dir),
                    semi[2] * dot(axes[2], dir),
                ];
                let n = norm2(sd).sqrt();
                if n < 1e-300 {
                    return *centre;
                }
                let mut p = *centre;
                for k in 0..3 {
                    p = add(p, scale(axes[k], semi[k] * sd[k] / n));
                }
                p
            }
            WorldShape::Capsule { p0, p1, .. } => {
                if dot(*p0, dir) >= dot(*p1, dir) {
                    *p0
                } else {
                    *p1
                }
            }
            WorldShape::Hull { verts } => {
                let mut best = verts[0];
                let mut bd = dot(best, dir);
                for v in &verts[1..] {
                    let d = dot(*v, dir);
                    if d > bd {
                        bd = d;
                        best = *v;
                    }
                }
                best
            }
        }
    }

    /// Radius swept around the core (capsule radius, else 0).
    pub fn radius(&self) -> f64 {
        match self {
            WorldShape::Capsule { radius, .. } => *radius,
            _ => 0.0,
        }
    }

    /// Axis-aligned bounding box `(min, max)`.
    pub fn aabb(&self) -> (P3, P3) {
        let mut lo = [0.0; 3];
        let mut hi = [0.0; 3];
        for k in 0..3 {
            let mut e = [0.0; 3];
            e[k] = 1.0;
            hi[k] = self.core_support(e)[k] + self.radius();
            lo[k] = self.core_support(neg(e))[k] - self.radius();
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capsule_aabb_includes_radius() {
        let s = WorldShape::capsule(V3::new(0.0, 0.0, -5.0), V3::new(0.0, 0.0, 5.0), 2.0);
        let (lo, hi) = s.aabb();
        assert_eq!(lo, [-2.0, -2.0, -7.0]);
        assert_eq!(hi, [2.0, 2.0, 7.0]);
    }
}
