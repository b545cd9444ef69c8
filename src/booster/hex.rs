//! Structured hexahedral meshing: mapped quad patches in the sagittal plane, joined along
//! shared seams, extruded laterally; boundary faces extracted with outward orientation.

use super::mesh::{HEX_FACES, Mesh, MeshNode, Shell, Solid};
use crate::geom::p2::{P2, cross, lerp, sub};

/// A structured grid of sagittal points, `(ni + 1) x (nj + 1)`, index `i + j * (ni + 1)`.
#[derive(Debug, Clone)]
pub struct Grid2 {
    /// Cells along i.
    pub ni: usize,
    /// Cells along j.
    pub nj: usize,
    /// Points, i fastest.
    pub pts: Vec<P2>,
}

impl Grid2 {
    /// Point (i, j).
    pub fn at(&self, i: usize, j: usize) -> P2 {
        self.pts[i + j * (self.ni + 1)]
    }
}

/// Bilinear (mapped) grid of a quad with corners `c[0]` (0,0), `c[1]` (1,0), `c[2]` (1,1),
/// `c[3]` (0,1); straight edges, so the map is exact on the boundary.
pub fn patch(c: [P2; 4], ni: usize, nj: usize) -> Grid2 {
    let mut pts = Vec::with_capacity((ni + 1) * (nj + 1));
    for j in 0..=nj {
        let v = j as f64 / nj as f64;
        let a = lerp(c[0], c[3], v);
        let b = lerp(c[1], c[2], v);
        for i in 0..=ni {
            pts.push(lerp(a, b, i as f64 / ni as f64));
        }
    }
    Grid2 { ni, nj, pts }
}

/// Joins grids with equal `nj` along i; the last column of one and the first of the next
/// must be the same seam (they are computed from the same end points, so they coincide).
pub fn join_i(grids: &[Grid2]) -> Grid2 {
    let nj = grids[0].nj;
    let ni: usize = grids.iter().map(|g| g.ni).sum();
    let mut pts = Vec::with_capacity((ni + 1) * (nj + 1));
    for j in 0..=nj {
        for (g_idx, g) in grids.iter().enumerate() {
            let start = if g_idx == 0 { 0 } else { 1 };
            for i in start..=g.ni {
                pts.push(g.at(i, j));
            }
        }
    }
    Grid2 { ni, nj, pts }
}

/// Number of cells for a length at a target size: at least `min_cells`, never more cells
/// than keeps each >= `min_mm` (if possible).
pub fn cells_for(length_mm: f64, target_mm: f64, min_mm: f64, min_cells: usize) -> usize {
    let want = (length_mm / target_mm).round().max(1.0) as usize;
    let cap = ((length_mm / min_mm).floor() as usize).max(1);
    want.min(cap).max(min_cells)
}

/// A hexahedral block: extrusion of a `Grid2` over `nk` lateral layers.
#[derive(Debug, Clone)]
pub struct Block {
    /// Cells along i, j, k.
    pub n: [usize; 3],
    /// Node id of grid node (i, j, k) at `i + (ni+1) * (j + (nj+1) * k)`.
    pub node_ids: Vec<u32>,
    /// Solid id of cell (i, j, k) at `i + ni * (j + nj * k)`.
    pub solid_ids: Vec<u32>,
}

impl Block {
    /// Node id at grid (i, j, k).
    pub fn node(&self, i: usize, j: usize, k: usize) -> u32 {
        let [ni, nj, _] = self.n;
        self.node_ids[i + (ni + 1) * (j + (nj + 1) * k)]
    }
}

/// A block side, named by the index that is fixed on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// i = 0.
    IMin,
    /// i = ni.
    IMax,
    /// j = 0.
    JMin,
    /// j = nj.
    JMax,
    /// k = 0.
    KMin,
    /// k = nk.
    KMax,
}

/// Appends the extrusion of `grid` between lateral coordinates `y0_mm` < `y1_mm` (nk layers)
/// to `mesh` as solids of `part_id`, with node ids from `next_node` and solid ids from
/// `next_solid` (both advanced). Every hex gets a positive orientation.
#[allow(clippy::too_many_arguments)]
pub fn extrude(
    mesh: &mut Mesh,
    grid: &Grid2,
    y0_mm: f64,
    y1_mm: f64,
    nk: usize,
    part_id: u32,
    next_node: &mut u32,
    next_solid: &mut u32,
) -> Block {
    let (ni, nj) = (grid.ni, grid.nj);
    let mut node_ids = Vec::with_capacity((ni + 1) * (nj + 1) * (nk + 1));
    for k in 0..=nk {
        let y = y0_mm + (y1_mm - y0_mm) * k as f64 / nk as f64;
        for j in 0..=nj {
            for i in 0..=ni {
                let p = grid.at(i, j);
                mesh.nodes.push(MeshNode {
                    id: *next_node,
                    xyz_mm: [p[0], y, p[1]],
                });
                node_ids.push(*next_node);
                *next_node += 1;
            }
        }
    }
    let block_nodes = Block {
        n: [ni, nj, nk],
        node_ids,
        solid_ids: Vec::new(),
    };
    let mut solid_ids = Vec::with_capacity(ni * nj * nk);
    for k in 0..nk {
        for j in 0..nj {
            for i in 0..ni {
                let q = [
                    grid.at(i, j),
                    grid.at(i + 1, j),
                    grid.at(i + 1, j + 1),
                    grid.at(i, j + 1),
                ];
                // Positive hex with y increasing from n1-n4 to n5-n8 needs the base quad
                // clockwise in (x, z) (see mesh::hex_corner_jacobians).
                let ccw = cross(sub(q[1], q[0]), sub(q[3], q[0])) > 0.0;
                let ij = if ccw {
                    [(i, j), (i, j + 1), (i + 1, j + 1), (i + 1, j)]
                } else {
                    [(i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1)]
                };
                let mut nodes = [0u32; 8];
                for (c, (a, b)) in ij.iter().enumerate() {
                    nodes[c] = block_nodes.node(*a, *b, k);
                    nodes[c + 4] = block_nodes.node(*a, *b, k + 1);
                }
                mesh.solids.push(Solid {
                    id: *next_solid,
                    part_id,
                    nodes,
                });
                solid_ids.push(*next_solid);
                *next_solid += 1;
            }
        }
    }
    Block {
        solid_ids,
        ..block_nodes
    }
}

/// The outward-oriented boundary quads of `block` on `side` (node ids), taken from the hex
/// faces so that shells share the solid's surface nodes and face away from the solid.
pub fn side_quads(mesh: &Mesh, block: &Block, side: Side) -> Vec<[u32; 4]> {
    let [ni, nj, nk] = block.n;
    let first = mesh
        .solids
        .binary_search_by_key(&block.solid_ids[0], |s| s.id)
        .unwrap_or(0);
    // Range of (i, j, k) cells touching the side.
    let (ri, rj, rk) = match side {
        Side::IMin => (0..1, 0..nj, 0..nk),
        Side::IMax => (ni - 1..ni, 0..nj, 0..nk),
        Side::JMin => (0..ni, 0..1, 0..nk),
        Side::JMax => (0..ni, nj - 1..nj, 0..nk),
        Side::KMin => (0..ni, 0..nj, 0..1),
        Side::KMax => (0..ni, 0..nj, nk - 1..nk),
    };
    let mut out = Vec::new();
    for k in rk {
        for j in rj.clone() {
            for i in ri.clone() {
                let solid = &mesh.solids[first + i + ni * (j + nj * k)];
                let wanted = corners_on_side(block, side, i, j, k);
                for f in HEX_FACES {
                    let face = f.map(|c| solid.nodes[c]);
                    if face.iter().all(|n| wanted.contains(n)) {
                        out.push(face);
                    }
                }
            }
        }
    }
    out
}

fn corners_on_side(block: &Block, side: Side, i: usize, j: usize, k: usize) -> [u32; 4] {
    let mut v = [0u32; 4];
    let mut n = 0;
    for dk in 0..2 {
        for dj in 0..2 {
            for di in 0..2 {
                let keep = match side {
                    Side::IMin => di == 0,
                    Side::IMax => di == 1,
                    Side::JMin => dj == 0,
                    Side::JMax => dj == 1,
                    Side::KMin => dk == 0,
                    Side::KMax => dk == 1,
                };
                if keep {
                    v[n] = block.node(i + di, j + dj, k + dk);
                    n += 1;
                }
            }
        }
    }
    v
}

/// Shortest and longest edge of the hexahedra extruded from `grid` over `nk` layers of
/// `dy_mm` (the i and j edges are the grid's, the k edges all `dy_mm`), mm.
pub fn grid_edge_range(grid: &Grid2, dy_mm: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (dy_mm, dy_mm);
    for j in 0..=grid.nj {
        for i in 0..=grid.ni {
            let p = grid.at(i, j);
            if i < grid.ni {
                let l = crate::geom::p2::dist(p, grid.at(i + 1, j));
                lo = lo.min(l);
                hi = hi.max(l);
            }
            if j < grid.nj {
                let l = crate::geom::p2::dist(p, grid.at(i, j + 1));
                lo = lo.min(l);
                hi = hi.max(l);
            }
        }
    }
    (lo, hi)
}

/// Node ids of the grid nodes on `side` of `block`, ascending.
pub fn side_nodes(block: &Block, side: Side) -> Vec<u32> {
    let [ni, nj, nk] = block.n;
    let mut v = Vec::new();
    for k in 0..=nk {
        for j in 0..=nj {
            for i in 0..=ni {
                let on = match side {
                    Side::IMin => i == 0,
                    Side::IMax => i == ni,
                    Side::JMin => j == 0,
                    Side::JMax => j == nj,
                    Side::KMin => k == 0,
                    Side::KMax => k == nk,
                };
                if on {
                    v.push(block.node(i, j, k));
                }
            }
        }
    }
    v.sort_unstable();
    v
}

/// Appends `quads` as shells of `part_id` with ids from `next_shell` (advanced).
pub fn push_shells(mesh: &mut Mesh, quads: &[[u32; 4]], part_id: u32, next_shell: &mut u32) {
    for q in quads {
        mesh.shells.push(Shell {
            id: *next_shell,
            part_id,
            nodes: *q,
        });
        *next_shell += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::booster::mesh::{hex_corner_jacobians, hex_volume_mm3};

    #[test]
    fn extruded_patch_is_positive_and_exact() {
        // Counter-clockwise and clockwise quads must both give positive hexes.
        for c in [
            [[0.0, 0.0], [40.0, 0.0], [40.0, 20.0], [0.0, 30.0]],
            [[0.0, 0.0], [0.0, 30.0], [40.0, 20.0], [40.0, 0.0]],
        ] {
            let g = patch(c, 4, 3);
            let mut m = Mesh::default();
            let (mut n, mut s) = (1, 1);
            let b = extrude(&mut m, &g, -5.0, 5.0, 2, 1, &mut n, &mut s);
            assert_eq!(m.solids.len(), 24);
            assert_eq!(m.nodes.len(), 5 * 4 * 3);
            let mut vol = 0.0;
            for sol in &m.solids {
                let p = m.hex_points(sol);
                assert!(hex_corner_jacobians(&p).iter().all(|j| *j > 0.0));
                vol += hex_volume_mm3(&p);
            }
            // Trapezoid area 40 * (30 + 20) / 2 = 1000, depth 10.
            assert!((vol - 10_000.0).abs() < 1e-6, "{vol}");
            assert_eq!(side_quads(&m, &b, Side::JMax).len(), 8);
            assert_eq!(side_quads(&m, &b, Side::KMin).len(), 12);
        }
    }
}
