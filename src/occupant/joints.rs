//! Joints of the occupant tree: kind, anchors in both segment frames, stiffness, damping and
//! per-axis range stops; and the joint-angle convention used to check them.

use serde::{Deserialize, Serialize};

use crate::geom::na::{Q, V3, quat, rotation_vector};

/// The 12 joints; joint `k` connects segment `k + 1` (its child) to that segment's parent.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum JointId {
    Lumbar,
    Thoracolumbar,
    LowerNeck,
    UpperNeck,
    ShoulderL,
    ElbowL,
    ShoulderR,
    ElbowR,
    HipL,
    KneeL,
    HipR,
    KneeR,
}

impl JointId {
    /// All joints in order (joint `k` has child segment `k + 1`).
    pub const ALL: [JointId; 12] = [
        JointId::Lumbar,
        JointId::Thoracolumbar,
        JointId::LowerNeck,
        JointId::UpperNeck,
        JointId::ShoulderL,
        JointId::ElbowL,
        JointId::ShoulderR,
        JointId::ElbowR,
        JointId::HipL,
        JointId::KneeL,
        JointId::HipR,
        JointId::KneeR,
    ];
}

/// Spherical (three rotations) or revolute (one axis in the joint frame).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum JointKind {
    Spherical,
    Revolute { axis: [f64; 3] },
}

/// A joint between two segments. The joint frame is fixed in the parent at
/// `anchor_parent_mm` / `frame_parent_wxyz` and in the child at `anchor_child_mm` /
/// `frame_child_wxyz`; the joint rotation is the child joint frame relative to the parent one.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    /// Which joint.
    pub id: JointId,
    /// Spherical or revolute.
    pub kind: JointKind,
    /// Parent body index.
    pub parent: u32,
    /// Child body index.
    pub child: u32,
    /// Joint centre in the parent segment frame (mm).
    pub anchor_parent_mm: [f64; 3],
    /// Joint centre in the child segment frame (mm).
    pub anchor_child_mm: [f64; 3],
    /// Joint frame orientation in the parent frame `[w,x,y,z]`.
    pub frame_parent_wxyz: [f64; 4],
    /// Joint frame orientation in the child frame `[w,x,y,z]`.
    pub frame_child_wxyz: [f64; 4],
    /// Rotational stiffness inside the range (kN mm / rad).
    pub stiffness_knmm_per_rad: f64,
    /// Rotational damping (kN mm ms / rad).
    pub damping_knmm_ms_per_rad: f64,
    /// Stiffness added beyond a range stop (kN mm / rad).
    pub stop_stiffness_knmm_per_rad: f64,
    /// Lower stops of the rotation-vector components about the joint axes (rad).
    pub range_min_rad: [f64; 3],
    /// Upper stops (rad).
    pub range_max_rad: [f64; 3],
}

impl Joint {
    /// Joint rotation vector (rad, joint-frame axes) for parent/child orientations.
    pub fn rotation_vector_rad(&self, parent_wxyz: [f64; 4], child_wxyz: [f64; 4]) -> [f64; 3] {
        let qp: Q = quat(parent_wxyz) * quat(self.frame_parent_wxyz);
        let qc: Q = quat(child_wxyz) * quat(self.frame_child_wxyz);
        let r: V3 = rotation_vector(&(qp.inverse() * qc));
        [r.x, r.y, r.z]
    }

    /// True if every component of `rv` (rad) lies within the stops (with `tol_rad` slack).
    pub fn within_range(&self, rv: [f64; 3], tol_rad: f64) -> bool {
        (0..3).all(|k| {
            rv[k] >= self.range_min_rad[k] - tol_rad && rv[k] <= self.range_max_rad[k] + tol_rad
        })
    }
}
