//! Contact/mass shapes of the occupant segments (ellipsoids and capsules) in segment frames,
//! their closed-form mass properties and world-frame support mappings.

pub mod capsule;
pub mod ellipsoid;

use serde::{Deserialize, Serialize};

use crate::occupant::math::{Q, V3, quat, v3};

/// Kind and size of a contact shape (plain data).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ShapeKind {
    /// Solid ellipsoid with semi-axes (mm) along the shape's local x, y, z.
    Ellipsoid { semi_axes_mm: [f64; 3] },
    /// Capsule: segment of length `2 * half_length_mm` along local z swept by `radius_mm`.
    Capsule { half_length_mm: f64, radius_mm: f64 },
}

/// A contact surface attached to a segment: kind, centre (mm) and orientation `[w,x,y,z]` of
/// the shape's local axes, both in the segment frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactShape {
    /// Ellipsoid or capsule and its dimensions.
    pub kind: ShapeKind,
    /// Shape centre in the segment frame (mm).
    pub centre_mm: [f64; 3],
    /// Orientation of the shape axes in the segment frame, unit quaternion `[w,x,y,z]`.
    pub orientation_wxyz: [f64; 4],
}

impl ContactShape {
    /// Solid volume (mm^3).
    pub fn volume_mm3(&self) -> f64 {
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => ellipsoid::volume_mm3(semi_axes_mm),
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => capsule::volume_mm3(half_length_mm, radius_mm),
        }
    }

    /// Principal moments (kg mm^2) about the shape centre along the shape axes.
    pub fn principal_inertia_kg_mm2(&self, mass_kg: f64) -> [f64; 3] {
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => {
                ellipsoid::principal_inertia_kg_mm2(semi_axes_mm, mass_kg)
            }
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => capsule::principal_inertia_kg_mm2(half_length_mm, radius_mm, mass_kg),
        }
    }

    /// The shape placed in the world by its segment's pose (`seg_pos` mm, `seg_rot`).
    pub(crate) fn placed(&self, seg_pos: &V3, seg_rot: &Q) -> WorldShape {
        let c = seg_pos + seg_rot.transform_vector(&v3(self.centre_mm));
        let r = seg_rot * quat(self.orientation_wxyz);
        match self.kind {
            ShapeKind::Ellipsoid { semi_axes_mm } => WorldShape::Ellipsoid {
                centre: c,
                rot: r,
                semi: v3(semi_axes_mm),
            },
            ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } => {
                let axis = r.transform_vector(&V3::z()) * half_length_mm;
                WorldShape::Capsule {
                    p0: c - axis,
                    p1: c + axis,
                    radius: radius_mm,
                }
            }
        }
    }
}

/// A convex shape in world coordinates, ready for distance queries.
#[derive(Debug, Clone)]
pub(crate) enum WorldShape {
    Ellipsoid { centre: V3, rot: Q, semi: V3 },
    Capsule { p0: V3, p1: V3, radius: f64 },
    Hull { verts: Vec<V3> },
}

impl WorldShape {
    /// Support point of the shape's core (capsule: its segment) along `dir`.
    pub(crate) fn core_support(&self, dir: &V3) -> V3 {
        match self {
            WorldShape::Ellipsoid { centre, rot, semi } => {
                ellipsoid::support(centre, rot, semi, dir)
            }
            WorldShape::Capsule { p0, p1, .. } => {
                if p0.dot(dir) >= p1.dot(dir) {
                    *p0
                } else {
                    *p1
                }
            }
            WorldShape::Hull { verts } => {
                let mut best = verts[0];
                let mut bd = best.dot(dir);
                for v in &verts[1..] {
                    let d = v.dot(dir);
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
    pub(crate) fn radius(&self) -> f64 {
        match self {
            WorldShape::Capsule { radius, .. } => *radius,
            _ => 0.0,
        }
    }

    /// Axis-aligned bounding box `(min, max)`.
    pub(crate) fn aabb(&self) -> (V3, V3) {
        let mut lo = V3::zeros();
        let mut hi = V3::zeros();
        for k in 0..3 {
            let mut e = V3::zeros();
            e[k] = 1.0;
            hi[k] = self.core_support(&e)[k] + self.radius();
            lo[k] = self.core_support(&-e)[k] - self.radius();
        }
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn capsule_aabb_includes_radius() {
        let s = WorldShape::Capsule {
            p0: V3::new(0.0, 0.0, -5.0),
            p1: V3::new(0.0, 0.0, 5.0),
            radius: 2.0,
        };
        let (lo, hi) = s.aabb();
        assert!((lo - V3::new(-2.0, -2.0, -7.0)).norm() < 1e-12);
        assert!((hi - V3::new(2.0, 2.0, 7.0)).norm() < 1e-12);
    }
}
