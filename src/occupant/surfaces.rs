//! Seat surfaces as the positioning sees them: sagittal polylines (global X, Z) extruded over a
//! width centred on Y = 0, with the solid lying on one side.
//!
//! Orientation rule: walking from point `k` to `k+1`, the free (occupant) side is on the normal
//! `(dz, -dx)`; so list a cushion from aft to forward (free side up) and a seatback from the
//! top down (free side forward). Each polyline segment bounds a convex slab of solid of
//! `surface_depth_mm` behind it; the surface's solid is the union of the slabs, and beyond the
//! polyline's ends there is free space.

use serde::{Deserialize, Serialize};

use crate::geom::WorldShape;
use crate::geom::p3::P3;
use crate::occupant::error::PositionError;

/// A seat surface: sagittal polyline and lateral width.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Surface {
    /// Polyline points `[x, z]` (mm, global), ordered per the module's orientation rule.
    pub points_xz_mm: Vec<[f64; 2]>,
    /// Lateral extent (mm), centred on Y = 0.
    pub width_mm: f64,
}

/// Which seat surface a gap refers to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum SurfaceId {
    BenchCushion,
    BenchBack,
    BoosterCushion1,
    BoosterCushion2,
    BoosterSeatback,
}

/// A surface ready for distance queries: one convex slab per polyline segment.
#[derive(Debug, Clone)]
pub(crate) struct Prepared {
    pub id: SurfaceId,
    pub slabs: Vec<(WorldShape, (P3, P3))>,
}

/// Free-side unit normal `(nx, nz)` of the polyline segment `a -> b`.
pub(crate) fn free_normal(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    let (dx, dz) = (b[0] - a[0], b[1] - a[1]);
    let l = (dx * dx + dz * dz).sqrt();
    [dz / l, -dx / l]
}

impl Surface {
    /// Check the polyline (>= 2 finite, distinct consecutive points) and width (> 0).
    pub(crate) fn validate(&self, field: &str) -> Result<(), PositionError> {
        let bad = |reason: String| PositionError::BadSeat {
            field: field.to_string(),
            reason,
        };
        if self.points_xz_mm.len() < 2 {
            return Err(bad(format!(
                "needs at least 2 points, has {}",
                self.points_xz_mm.len()
            )));
        }
        if !(self.width_mm.is_finite() && self.width_mm > 0.0) {
            return Err(bad(format!("width_mm = {} must be > 0", self.width_mm)));
        }
        for (k, w) in self.points_xz_mm.windows(2).enumerate() {
            if !w.iter().flatten().all(|v| v.is_finite()) {
                return Err(bad(format!("point {k} or {} is not finite", k + 1)));
            }
            let l = ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt();
            if l < 1e-6 {
                return Err(bad(format!("points {k} and {} coincide", k + 1)));
            }
        }
        Ok(())
    }

    /// Slabs of solid behind each segment, extruded over the width.
    pub(crate) fn prepare(&self, id: SurfaceId, depth_mm: f64) -> Prepared {
        let hw = self.width_mm / 2.0;
        let slabs = self
            .points_xz_mm
            .windows(2)
            .map(|w| {
                let n = free_normal(w[0], w[1]);
                let quad = [
                    w[0],
                    w[1],
                    [w[1][0] - depth_mm * n[0], w[1][1] - depth_mm * n[1]],
                    [w[0][0] - depth_mm * n[0], w[0][1] - depth_mm * n[1]],
                ];
                let mut verts = Vec::with_capacity(8);
                for p in quad {
                    for y in [-hw, hw] {
                        verts.push([p[0], y, p[1]]);
                    }
                }
                let hull = WorldShape::Hull { verts };
                let bb = hull.aabb();
                (hull, bb)
            })
            .collect();
        Prepared { id, slabs }
    }
}

/// Signed distance (mm) of point `p` (X, Z) to a polyline whose end segments are extended
/// to infinite rays (positive on the free side), and its gradient direction. Used for the
/// PSIS-to-seatback gap, so a PSIS beyond the end of a short seatback still has a gap.
pub(crate) fn signed_distance_2d(points: &[[f64; 2]], p: [f64; 2]) -> (f64, [f64; 2]) {
    let mut best = (f64::INFINITY, 0.0, [0.0, 0.0], 0usize, 0.0f64);
    let last = points.len() - 2;
    for (k, w) in points.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let d = [b[0] - a[0], b[1] - a[1]];
        let l2 = d[0] * d[0] + d[1] * d[1];
        let lo = if k == 0 { f64::NEG_INFINITY } else { 0.0 };
        let hi = if k == last { f64::INFINITY } else { 1.0 };
        let t = (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(lo, hi);
        let c = [a[0] + t * d[0], a[1] + t * d[1]];
        let dist = ((p[0] - c[0]).powi(2) + (p[1] - c[1]).powi(2)).sqrt();
        if dist < best.0 - 1e-12 {
            best = (dist, t, c, k, 0.0);
        }
    }
    let (dist, t, c, k, _) = best;
    let n_k = free_normal(points[k], points[k + 1]);
    // side normal: segment normal inside, pseudo-normal at shared vertices
    let side = if t <= 0.0 && k > 0 {
        let m = free_normal(points[k - 1], points[k]);
        [n_k[0] + m[0], n_k[1] + m[1]]
    } else if t >= 1.0 && k < last {
        let m = free_normal(points[k + 1], points[k + 2]);
        [n_k[0] + m[0], n_k[1] + m[1]]
    } else {
        n_k
    };
    let v = [p[0] - c[0], p[1] - c[1]];
    let s = if v[0] * side[0] + v[1] * side[1] >= 0.0 {
        1.0
    } else {
        -1.0
    };
    let grad = if dist > 1e-9 {
        [s * v[0] / dist, s * v[1] / dist]
    } else {
        n_k
    };
    (s * dist, grad)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cushion_listed_aft_to_forward_has_free_side_up() {
        let pts = [[0.0, 0.0], [-100.0, 0.0]];
        assert_eq!(free_normal(pts[0], pts[1]), [0.0, 1.0]);
        let (d, _) = signed_distance_2d(&pts, [-50.0, 7.0]);
        assert!((d - 7.0).abs() < 1e-12);
        let (d, _) = signed_distance_2d(&pts, [-50.0, -3.0]);
        assert!((d + 3.0).abs() < 1e-12);
        // beyond the end: distance to the extended line
        let (d, _) = signed_distance_2d(&pts, [-300.0, 4.0]);
        assert!((d - 4.0).abs() < 1e-12);
    }

    #[test]
    fn seatback_listed_top_down_has_free_side_forward() {
        let pts = [[0.0, 300.0], [0.0, 0.0]];
        let (d, g) = signed_distance_2d(&pts, [-19.0, 100.0]);
        assert!((d - 19.0).abs() < 1e-12);
        assert!((g[0] + 1.0).abs() < 1e-12);
    }
}
