//! Interference checks between contact shapes: pairwise within the occupant (self
//! interpenetration, jointed neighbours excluded) — seat surfaces are in `surfaces.rs`.

use crate::geom;
use crate::occupant::model::{OccupantModel, OccupantState};
use crate::occupant::segments::SegmentId;

/// The closest pair of non-neighbouring segments of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SelfClearance {
    /// First segment.
    pub a: SegmentId,
    /// Second segment.
    pub b: SegmentId,
    /// Gap between their contact shapes (mm, negative = interpenetrating).
    pub gap_mm: f64,
}

/// Smallest gap between contact shapes of segments that are not joined by a joint.
pub fn self_clearance(model: &OccupantModel, state: &OccupantState) -> SelfClearance {
    let shapes = model.world_shapes(&state.poses);
    let neighbours = |i: usize, j: usize| {
        let (si, sj) = (SegmentId::ALL[i], SegmentId::ALL[j]);
        si.parent() == Some(sj) || sj.parent() == Some(si)
    };
    let mut best = SelfClearance {
        a: SegmentId::Pelvis,
        b: SegmentId::Pelvis,
        gap_mm: f64::INFINITY,
    };
    for (x, (i, _, sa)) in shapes.iter().enumerate() {
        let (alo, ahi) = sa.aabb();
        for (j, _, sb) in &shapes[x + 1..] {
            if i == j || neighbours(*i, *j) {
                continue;
            }
            let (blo, bhi) = sb.aabb();
            // box separation is a lower bound of the gap
            let mut lb: f64 = 0.0;
            for k in 0..3 {
                lb = lb.max(blo[k] - ahi[k]).max(alo[k] - bhi[k]);
            }
            if lb >= best.gap_mm {
                continue;
            }
            let g = geom::gap(sa, sb);
            if g < best.gap_mm {
                best = SelfClearance {
                    a: SegmentId::ALL[*i],
                    b: SegmentId::ALL[*j],
                    gap_mm: g,
                };
            }
        }
    }
    best
}
