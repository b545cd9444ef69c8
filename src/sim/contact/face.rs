//! Faces: planar convex polygons fixed to a body, the surfaces shapes press into. Each face
//! is a layer of the given local thickness (linear over the face) with its normal law,
//! friction and contact damping; its outward normal points to the free side.

use super::law::{Friction, NormalLaw};
use crate::geom::na::V3;
use crate::sim::body_set::BodyHandle;

/// A face on a body, vertices counter-clockwise seen from the free side.
#[derive(Debug, Clone, PartialEq)]
pub struct Face {
    pub name: String,
    pub body: BodyHandle,
    /// Polygon vertices in the body reference frame (mm), planar and convex.
    pub vertices_mm: Vec<V3>,
    /// Layer thickness at the first vertex (mm) and its gradient in the body frame (mm/mm).
    pub thickness_mm: f64,
    pub thickness_gradient: V3,
    pub law: NormalLaw,
    pub friction: Friction,
    /// Contact damping as a fraction of critical (of the pair's reduced mass and tangent
    /// stiffness).
    pub damping_ratio: f64,
    /// Collider groups this face touches (bit mask against `Collider::groups`).
    pub touches: u32,
    /// Convex solid the face bounds on its body (0: none). A shape inside the solid is
    /// pushed out through the face it sinks least into only: a pelvis sunk below the top
    /// edge of a cushion's front face is held up by the top, not also thrown forward out
    /// of the front at its whole depth behind it. (Nodes follow
    /// `IntegrationParameters::side_entry_strain` instead.)
    pub block: u32,
}

impl Face {
    /// Outward unit normal in the body frame (from the first three vertices).
    pub fn normal_local(&self) -> V3 {
        let v = &self.vertices_mm;
        (v[1] - v[0]).cross(&(v[2] - v[0])).normalize()
    }

    /// A rectangle-like face from a sagittal segment `a -> b` (`[x, z]`, mm) extruded over
    /// `y_lo..y_hi`; free side on the normal `(dz, -dx)` of the segment (a cushion listed
    /// aft to front faces up, a seatback listed top down faces forward).
    pub fn extruded(a: [f64; 2], b: [f64; 2], y_lo: f64, y_hi: f64) -> Vec<V3> {
        // Counter-clockwise about the normal (dz, 0, -dx): with d = b - a,
        // d x (-Y) = (dz, 0, -dx), so a(hi), b(hi), b(lo), a(lo).
        vec![
            V3::new(a[0], y_hi, a[1]),
            V3::new(b[0], y_hi, b[1]),
            V3::new(b[0], y_lo, b[1]),
            V3::new(a[0], y_lo, a[1]),
        ]
    }
}

/// World-frame geometry of a face at the current body pose.
#[derive(Debug, Clone)]
pub(crate) struct PlacedFace {
    pub vertices: Vec<V3>,
    pub normal: V3,
    pub thickness_origin: V3,
    pub thickness_mm: f64,
    pub thickness_gradient: V3,
    pub aabb: (V3, V3),
}

impl PlacedFace {
    /// True if the projection of `p` on the plane lies inside the polygon.
    pub fn contains(&self, p: &V3) -> bool {
        let n = self.vertices.len();
        (0..n).all(|i| {
            let a = self.vertices[i];
            let b = self.vertices[(i + 1) % n];
            (b - a).cross(&(p - a)).dot(&self.normal) >= -1e-9
        })
    }

    /// Signed height of `p` above the plane along the outward normal (mm).
    pub fn height(&self, p: &V3) -> f64 {
        (p - self.vertices[0]).dot(&self.normal)
    }

    /// Layer thickness at world point `p` (mm), at least 1e-3 mm.
    pub fn thickness_at(&self, p: &V3) -> f64 {
        (self.thickness_mm + self.thickness_gradient.dot(&(p - self.thickness_origin))).max(1e-3)
    }
}
