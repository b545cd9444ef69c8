//! The cushion-seatback joint: a constrained nodal rigid body over the interface node set
//! (Methods: "so that it could be freed in future analyses").

use serde::{Deserialize, Serialize};

use super::hex::{Block, Side, side_nodes};
use super::mesh::Mesh;

/// Constrained nodal rigid body joining the seatback bottom to the cushion top under it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Joint {
    /// Id of the node set (and of the rigid body) in the deck.
    pub set_id: u32,
    /// Interface nodes: the seatback bottom face and the cushion top nodes under the
    /// seatback footprint (aft patch, lateral extent of the seatback), ascending.
    pub node_ids: Vec<u32>,
}

/// Interface node set: seatback `JMin` nodes plus cushion top nodes with i <= `rear_cells`
/// and |y| within the seatback half width.
pub fn joint(
    mesh: &Mesh,
    cushion: &Block,
    seatback: &Block,
    rear_cells: usize,
    half_width_mm: f64,
    set_id: u32,
) -> Joint {
    let mut ids = side_nodes(seatback, Side::JMin);
    let [_, nj, nk] = cushion.n;
    for k in 0..=nk {
        for i in 0..=rear_cells {
            let id = cushion.node(i, nj, k);
            if let Some(p) = mesh.node_xyz(id)
                && p[1].abs() <= half_width_mm + 1e-9
            {
                ids.push(id);
            }
        }
    }
    ids.sort_unstable();
    ids.dedup();
    Joint {
        set_id,
        node_ids: ids,
    }
}
