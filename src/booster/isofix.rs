//! ISOFIX fixture (Methods, DESIGN.md section 5): a rigid fixture posterior to the bench
//! whose axis runs along Y; the booster may rotate about it but not translate.

use serde::{Deserialize, Serialize};

use super::estimates::BoosterSettings;
use super::hex::{Block, Side, side_nodes};
use super::mesh::Mesh;
use super::spec::Stiffness;

/// How the booster is tied to the fixture.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum IsofixAttachment {
    /// High stiffness: the whole rigid bottom cover (part id) is tied to the fixture.
    RigidBottom { part_id: u32 },
    /// Low stiffness: a group of cushion nodes at each end of the fixture (left, right).
    NodeGroups { left: Vec<u32>, right: Vec<u32> },
}

/// The fixture: revolute axis (rotation free about Y, translation fixed) and attachment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Isofix {
    /// A point on the revolute axis, global, mm.
    pub axis_point_mm: [f64; 3],
    /// Unit axis direction (global +Y).
    pub axis_dir: [f64; 3],
    /// Anchor points (left, right) on the axis, mm.
    pub anchors_mm: [[f64; 3]; 2],
    /// Attachment of the booster to the fixture.
    pub attachment: IsofixAttachment,
    /// Every booster node tied to the fixture, ascending.
    pub node_ids: Vec<u32>,
}

/// Builds the fixture for an ISOFIX booster.
pub fn isofix(
    mesh: &Mesh,
    cushion: &Block,
    stiffness: Stiffness,
    lower_part_id: u32,
    s: &BoosterSettings,
) -> Isofix {
    let [x, z] = s.isofix_axis_xz_mm;
    let half = s.isofix_spacing_mm * 0.5;
    let anchors = [[x, -half, z], [x, half, z]];
    let bottom = side_nodes(cushion, Side::JMin);
    let (attachment, node_ids) = match stiffness {
        Stiffness::High => (
            IsofixAttachment::RigidBottom {
                part_id: lower_part_id,
            },
            bottom,
        ),
        Stiffness::Low => {
            let n = s.isofix_group_nodes as usize;
            let left = closest(mesh, &bottom, anchors[0], n);
            let right = closest(mesh, &bottom, anchors[1], n);
            let mut all: Vec<u32> = left.iter().chain(&right).copied().collect();
            all.sort_unstable();
            all.dedup();
            (IsofixAttachment::NodeGroups { left, right }, all)
        }
    };
    Isofix {
        axis_point_mm: [x, 0.0, z],
        axis_dir: [0.0, 1.0, 0.0],
        anchors_mm: anchors,
        attachment,
        node_ids,
    }
}

/// The `n` nodes of `candidates` closest to `p` (ties by id), returned ascending.
pub fn closest(mesh: &Mesh, candidates: &[u32], p: [f64; 3], n: usize) -> Vec<u32> {
    let mut d: Vec<(f64, u32)> = candidates
        .iter()
        .filter_map(|id| {
            mesh.node_xyz(*id).map(|q| {
                (
                    (q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2) + (q[2] - p[2]).powi(2),
                    *id,
                )
            })
        })
        .collect();
    d.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut out: Vec<u32> = d.into_iter().take(n).map(|(_, id)| id).collect();
    out.sort_unstable();
    out
}
