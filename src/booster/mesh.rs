//! Plain-data finite-element mesh (nodes, hexahedra, quads, parts) shared by the booster and
//! the bench, with the validity measures used by the tests (Jacobians, edges, volume).

use serde::{Deserialize, Serialize};

/// A mesh node with its LS-DYNA id and global coordinates, mm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshNode {
    /// Node id (unique over booster and bench, see the id bases in the settings).
    pub id: u32,
    /// Global coordinates (Appendix C frame), mm.
    pub xyz_mm: [f64; 3],
}

/// An 8-node hexahedron in LS-DYNA order (n1-n4 one face, n5-n8 the opposite face, positive
/// Jacobian at every corner).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Solid {
    /// Element id.
    pub id: u32,
    /// Owning part id.
    pub part_id: u32,
    /// Node ids.
    pub nodes: [u32; 8],
}

/// A 4-node shell quad whose nodes are solid surface nodes, ordered so that its right-hand
/// normal points out of the solid.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Shell {
    /// Element id.
    pub id: u32,
    /// Owning part id.
    pub part_id: u32,
    /// Node ids.
    pub nodes: [u32; 4],
}

/// What a part is, so exporters and the solver need no name matching.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum PartRole {
    /// Booster cushion hexahedra.
    CushionSolid,
    /// Booster seatback hexahedra.
    SeatbackSolid,
    /// Shell cover on the cushion top (occupant contact).
    CushionUpperShell,
    /// Shell cover on the cushion bottom (bench contact; rigid for high stiffness, Fig. 10).
    CushionLowerShell,
    /// Shell cover on the seatback front (occupant contact).
    SeatbackFrontShell,
    /// Shell cover on the seatback aft face (rigid for high stiffness, Fig. 10 / Table A7).
    SeatbackAftShell,
    /// Bench seat cushion foam.
    BenchCushion,
    /// Bench seatback foam.
    BenchBack,
}

/// One part: id, name, role and the ids of its material and section.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Part {
    /// Part id.
    pub id: u32,
    /// Readable title.
    pub name: String,
    /// Role of the part.
    pub role: PartRole,
    /// Material id (see `materials`).
    pub material_id: u32,
    /// Section id (solid or shell section).
    pub section_id: u32,
}

/// Nodes, solids, shells and parts; ids unique and ascending, deterministic.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Mesh {
    /// Nodes, ascending ids.
    pub nodes: Vec<MeshNode>,
    /// Hexahedra, ascending ids.
    pub solids: Vec<Solid>,
    /// Shell quads, ascending ids.
    pub shells: Vec<Shell>,
    /// Parts, ascending ids.
    pub parts: Vec<Part>,
}

impl Mesh {
    /// Coordinates of node `id` (nodes are stored ascending; binary search).
    pub fn node_xyz(&self, id: u32) -> Option<[f64; 3]> {
        // Fast path: ids are usually consecutive from the first node.
        if let Some(first) = self.nodes.first() {
            let k = id.wrapping_sub(first.id) as usize;
            if let Some(n) = self.nodes.get(k)
                && n.id == id
            {
                return Some(n.xyz_mm);
            }
        }
        self.nodes
            .binary_search_by_key(&id, |n| n.id)
            .ok()
            .map(|i| self.nodes[i].xyz_mm)
    }

    /// The eight corner coordinates of a solid (panics only on a broken mesh invariant).
    pub fn hex_points(&self, solid: &Solid) -> [[f64; 3]; 8] {
        solid
            .nodes
            .map(|n| self.node_xyz(n).expect("solid references a missing node"))
    }

    /// Total volume of the solids of the given parts (all solids if `parts` is empty), mm^3.
    pub fn solid_volume_mm3(&self, parts: &[u32]) -> f64 {
        self.solids
            .iter()
            .filter(|s| parts.is_empty() || parts.contains(&s.part_id))
            .map(|s| hex_volume_mm3(&self.hex_points(s)))
            .sum()
    }
}

/// Sign pattern of the hexahedron corners in the reference cube (LS-DYNA / standard order).
const CORNER_SIGNS: [[i8; 3]; 8] = [
    [-1, -1, -1],
    [1, -1, -1],
    [1, 1, -1],
    [-1, 1, -1],
    [-1, -1, 1],
    [1, -1, 1],
    [1, 1, 1],
    [-1, 1, 1],
];

fn corner_of(signs: [i8; 3]) -> usize {
    CORNER_SIGNS.iter().position(|s| *s == signs).unwrap_or(0)
}

/// Determinant of the corner Jacobian (edge vectors to the three neighbours, oriented along
/// the reference axes) at each of the 8 corners, mm^3. All positive for a valid hexahedron.
pub fn hex_corner_jacobians(p: &[[f64; 3]; 8]) -> [f64; 8] {
    let mut out = [0.0; 8];
    for (c, s) in CORNER_SIGNS.iter().enumerate() {
        let mut cols = [[0.0; 3]; 3];
        for (axis, col) in cols.iter_mut().enumerate() {
            let mut t = *s;
            t[axis] = -t[axis];
            let nb = corner_of(t);
            let sign = -f64::from(s[axis]);
            for d in 0..3 {
                col[d] = (p[nb][d] - p[c][d]) * sign;
            }
        }
        out[c] = det3(cols[0], cols[1], cols[2]);
    }
    out
}

/// The 12 edges of a hexahedron as corner index pairs.
pub const HEX_EDGES: [[usize; 2]; 12] = [
    [0, 1],
    [1, 2],
    [2, 3],
    [3, 0],
    [4, 5],
    [5, 6],
    [6, 7],
    [7, 4],
    [0, 4],
    [1, 5],
    [2, 6],
    [3, 7],
];

/// The 6 faces of a hexahedron as corner indices, right-hand normal pointing outward for a
/// positively oriented element.
pub const HEX_FACES: [[usize; 4]; 6] = [
    [0, 3, 2, 1],
    [4, 5, 6, 7],
    [0, 1, 5, 4],
    [1, 2, 6, 5],
    [2, 3, 7, 6],
    [3, 0, 4, 7],
];

/// Volume of a hexahedron by decomposition into six tetrahedra about the 1-7 diagonal, mm^3:
/// exact for hexahedra with planar faces (all booster and bench elements are extrusions of
/// planar quads).
pub fn hex_volume_mm3(p: &[[f64; 3]; 8]) -> f64 {
    const TETS: [[usize; 3]; 6] = [
        [1, 2, 6],
        [2, 3, 6],
        [3, 7, 6],
        [7, 4, 6],
        [4, 5, 6],
        [5, 1, 6],
    ];
    // Each tet is (n1, a, b, n7) with node indices 0-based (n1 = 0, n7 = 6).
    TETS.iter()
        .map(|[a, b, c]| {
            let o = p[0];
            let u = sub3(p[*a], o);
            let v = sub3(p[*b], o);
            let w = sub3(p[*c], o);
            det3(u, v, w) / 6.0
        })
        .sum()
}

fn sub3(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Determinant of the matrix with columns a, b, c.
pub fn det3(a: [f64; 3], b: [f64; 3], c: [f64; 3]) -> f64 {
    a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1])
        + c[0] * (a[1] * b[2] - a[2] * b[1])
}

/// Edge length range (min, max) over all solids of the mesh, mm.
pub fn edge_range_mm(mesh: &Mesh) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = 0.0f64;
    for s in &mesh.solids {
        let p = mesh.hex_points(s);
        for [a, b] in HEX_EDGES {
            let d = sub3(p[a], p[b]);
            let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            lo = lo.min(l);
            hi = hi.max(l);
        }
    }
    (lo, hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn unit_box(dx: f64, dy: f64, dz: f64) -> [[f64; 3]; 8] {
        CORNER_SIGNS.map(|s| {
            [
                (f64::from(s[0]) + 1.0) * 0.5 * dx,
                (f64::from(s[1]) + 1.0) * 0.5 * dy,
                (f64::from(s[2]) + 1.0) * 0.5 * dz,
            ]
        })
    }

    #[test]
    fn box_volume_and_jacobians_are_exact() {
        let p = unit_box(2.0, 3.0, 5.0);
        assert!((hex_volume_mm3(&p) - 30.0).abs() < 1e-12);
        for j in hex_corner_jacobians(&p) {
            assert!((j - 30.0).abs() < 1e-12);
        }
    }

    #[test]
    fn inverted_box_has_negative_jacobians() {
        let mut p = unit_box(1.0, 1.0, 1.0);
        p.swap(1, 3);
        p.swap(5, 7);
        assert!(hex_corner_jacobians(&p).iter().all(|j| *j < 0.0));
        assert!(hex_volume_mm3(&p) < 0.0);
    }

    #[test]
    fn sheared_prism_volume_is_base_area_times_depth() {
        // Trapezoid base (x, z): (0,0) (10,0) (8,4) (0,6): area (shoelace) = 44; depth 3.
        let base = [[0.0, 0.0], [10.0, 0.0], [8.0, 4.0], [0.0, 6.0]];
        let mut p = [[0.0; 3]; 8];
        for (i, b) in base.iter().enumerate() {
            // CW in (x, z) seen with y increasing -> reverse to get positive orientation.
            p[i] = [b[0], 0.0, b[1]];
            p[i + 4] = [b[0], 3.0, b[1]];
        }
        let v = hex_volume_mm3(&p).abs();
        assert!((v - 44.0 * 3.0).abs() < 1e-9, "{v}");
    }
}
