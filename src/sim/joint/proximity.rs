//! A one-sided penalty contact between a sphere on one body and a capsule on another (two
//! bodies that may touch but are not jointed: a head and a knee): when they overlap by `d`
//! the force `c d^2` (the Winkler cap of a sphere of radius `R` pressed `d` into a layer of
//! compliance `C`: `pi R d^2 / C`) plus a damper pushes them apart along the line from the
//! capsule's core to the sphere's centre; frictionless, nothing while apart.

use crate::geom::na::V3;
use crate::sim::body_set::BodyHandle;

/// Sphere (centre `centre_mm` on `body1`, radius) against capsule (core `p0_mm -> p1_mm` on
/// `body2`, radius), reference frames.
#[derive(Debug, Clone, PartialEq)]
pub struct ProximityContact {
    pub body1: BodyHandle,
    pub centre_mm: V3,
    pub sphere_radius_mm: f64,
    pub body2: BodyHandle,
    pub p0_mm: V3,
    pub p1_mm: V3,
    pub capsule_radius_mm: f64,
    /// Elastic force per square of overlap (kN/mm^2).
    pub stiffness_kn_per_mm2: f64,
    /// Damping (kN ms/mm) while they overlap; the total force never pulls.
    pub damping_kn_ms_per_mm: f64,
    /// Overlap (mm) up to which the stable time step estimate takes the tangent stiffness.
    pub max_overlap_mm: f64,
}

/// Where a proximity contact stands now: overlap (mm, negative apart), the unit normal on
/// the sphere (world, from the capsule), the contact points on each surface (world).
pub(crate) struct Overlap {
    pub depth: f64,
    pub normal: V3,
    pub on_sphere: V3,
    pub on_capsule: V3,
}

impl ProximityContact {
    /// The sphere's overlap with the capsule at the bodies' current poses.
    pub(crate) fn overlap(&self, c: V3, a: V3, b: V3) -> Overlap {
        let ab = b - a;
        let t = if ab.norm_squared() > 1e-12 {
            ((c - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let q = a + ab * t;
        let d = c - q;
        let dist = d.norm();
        let normal = if dist > 1e-9 { d / dist } else { V3::z() };
        Overlap {
            depth: self.sphere_radius_mm + self.capsule_radius_mm - dist,
            normal,
            on_sphere: c - normal * self.sphere_radius_mm,
            on_capsule: q + normal * self.capsule_radius_mm,
        }
    }

    /// Overlap (mm; negative apart) of a sphere centred at `c` with the capsule `a -> b`
    /// (world points).
    pub fn overlap_depth(&self, c: V3, a: V3, b: V3) -> f64 {
        self.overlap(c, a, b).depth
    }

    /// Elastic energy (J) at overlap `d` (mm): `c d^3 / 3`.
    pub(crate) fn energy_at(&self, d: f64) -> f64 {
        if d > 0.0 {
            self.stiffness_kn_per_mm2 * d.powi(3) / 3.0
        } else {
            0.0
        }
    }

    /// The largest tangent stiffness (kN/mm) the stable step must hold: `2 c d_max`.
    pub(crate) fn max_tangent_kn_per_mm(&self) -> f64 {
        2.0 * self.stiffness_kn_per_mm2 * self.max_overlap_mm
    }
}
