//! The booster's 3-D body: cushion (breadth #6) and seatback (width from the shoulder guide
//! spacing) as structured hexahedral blocks, 10 mm target edge, 4 mm minimum, >= 3 elements
//! through every depth, with the shell covers of the Methods (6 parts full, 3 backless).

use serde::{Deserialize, Serialize};

use super::error::{BoosterError, Check, Rejection, SettingsError};
use super::estimates::BoosterSettings;
use super::hex::{
    Block, Side, cells_for, extrude, grid_edge_range, join_i, patch, push_shells, side_quads,
};
use super::materials::part_material;
use super::mesh::{Mesh, Part, PartRole};
use super::profile::Profile;
use super::spec::Stiffness;
use crate::geom::p2::dist;

/// Counts and edge range of a booster mesh (for reports and the tests' bounds).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshStats {
    /// Elements through the cushion thickness.
    pub cushion_layers: u32,
    /// Elements through the seatback depth (0 backless).
    pub seatback_layers: u32,
    /// Shortest hexahedron edge, mm.
    pub min_edge_mm: f64,
    /// Longest hexahedron edge, mm.
    pub max_edge_mm: f64,
}

/// The meshed body plus the block structure other builders need (joint, guides, isofix).
#[derive(Debug, Clone)]
pub struct Body {
    /// The mesh (nodes, solids, shells, parts).
    pub mesh: Mesh,
    /// Cushion hexahedral block (i aft to front, j bottom to top, k right... lateral).
    pub cushion: Block,
    /// Seatback block (i rear to front, j bottom to top, k lateral), full boosters only.
    pub seatback: Option<Block>,
    /// Cells along i of the cushion's aft patch (under the seatback), 0 for backless.
    pub rear_cells: usize,
    /// Statistics.
    pub stats: MeshStats,
}

/// Part id of a role: `first_part_id` + a fixed offset, so ids are stable across types.
pub fn part_id(role: PartRole, s: &BoosterSettings) -> u32 {
    s.first_part_id
        + match role {
            PartRole::CushionSolid => 0,
            PartRole::SeatbackSolid => 1,
            PartRole::CushionUpperShell => 2,
            PartRole::CushionLowerShell => 3,
            PartRole::SeatbackFrontShell => 4,
            PartRole::SeatbackAftShell => 5,
            PartRole::BenchCushion | PartRole::BenchBack => 99,
        }
}

/// Layers through a depth that varies between `t_min` and `t_max`: as close to the target
/// edge at the thickest point as the minimum edge at the thinnest point allows, and at least
/// `min_layers` (the checks guarantee `t_min >= min_layers * min_edge`).
fn layers(t_min: f64, t_max: f64, s: &BoosterSettings) -> Result<usize, Rejection> {
    let min_layers = s.min_elements_through as usize;
    let cap = (t_min / s.min_edge_mm + 1e-9).floor() as usize;
    if cap < min_layers {
        return Err(Rejection {
            check: Check::MeshableThickness,
            detail: format!(
                "depth {t_min:.2} mm takes fewer than {min_layers} elements of {} mm",
                s.min_edge_mm
            ),
        });
    }
    let want = (t_max / s.target_edge_mm).round() as usize;
    Ok(want.clamp(min_layers, cap))
}

/// Solid elements the mesher will make for this profile (the same cell counts as
/// [`mesh_body`], no allocation), in floating point.
fn element_count(p: &Profile, s: &BoosterSettings) -> Result<f64, Rejection> {
    let (h, hmin) = (s.target_edge_mm, s.min_edge_mm);
    let thick: Vec<f64> = p
        .cushion_patches_mm
        .iter()
        .flat_map(|q| [dist(q[0], q[3]), dist(q[1], q[2])])
        .collect();
    let t_min = thick.iter().cloned().fold(f64::INFINITY, f64::min);
    let t_max = thick.iter().cloned().fold(0.0, f64::max);
    let nj = layers(t_min, t_max, s)? as f64;
    let ni: f64 = p
        .cushion_patches_mm
        .iter()
        .map(|q| cells_for(dist(q[0], q[1]).max(dist(q[3], q[2])), h, hmin, 1) as f64)
        .sum();
    let mut n = ni * nj * cells_for(p.cushion_width_mm, h, hmin, 1) as f64;
    if let Some(q) = &p.seatback_patch_mm {
        let ni = layers(
            dist(q[0], q[1]).min(dist(q[3], q[2])),
            dist(q[0], q[1]).max(dist(q[3], q[2])),
            s,
        )? as f64;
        let nj = cells_for(dist(q[0], q[3]).max(dist(q[1], q[2])), h, hmin, 1) as f64;
        n += ni * nj * cells_for(p.seatback_width_mm, h, hmin, 1) as f64;
    }
    Ok(n)
}

/// Refuses a mesh of more than `max_mesh_elements` solids before allocating it.
pub fn check_element_count(p: &Profile, s: &BoosterSettings) -> Result<(), BoosterError> {
    let n = element_count(p, s)?;
    if n > s.max_mesh_elements as f64 {
        return Err(BoosterError::Settings(SettingsError {
            field: "max_mesh_elements",
            value: s.max_mesh_elements as f64,
            reason: format!(
                "this design would mesh into {n:.0} elements (target_edge_mm = {}); raise \
                 target_edge_mm or the cap",
                s.target_edge_mm
            ),
        }));
    }
    Ok(())
}

/// Meshes the placed profile.
pub fn mesh_body(
    p: &Profile,
    stiffness: Stiffness,
    s: &BoosterSettings,
) -> Result<Body, Rejection> {
    let mut mesh = Mesh::default();
    let (mut next_node, mut next_elem) = (s.first_id, s.first_id);
    let (h, hmin) = (s.target_edge_mm, s.min_edge_mm);
    let full = p.seatback_patch_mm.is_some();

    let mut roles = vec![PartRole::CushionSolid];
    if full {
        roles.push(PartRole::SeatbackSolid);
    }
    roles.extend([PartRole::CushionUpperShell, PartRole::CushionLowerShell]);
    if full {
        roles.extend([PartRole::SeatbackFrontShell, PartRole::SeatbackAftShell]);
    }
    for role in roles {
        let (material_id, section_id) = part_material(role, stiffness, s);
        mesh.parts.push(Part {
            id: part_id(role, s),
            name: format!("booster {}", role_name(role)),
            role,
            material_id,
            section_id,
        });
    }

    // Cushion: patches joined along i with one layer count through the thickness.
    let thick: Vec<f64> = p
        .cushion_patches_mm
        .iter()
        .flat_map(|q| [dist(q[0], q[3]), dist(q[1], q[2])])
        .collect();
    let t_min = thick.iter().cloned().fold(f64::INFINITY, f64::min);
    let t_max = thick.iter().cloned().fold(0.0, f64::max);
    let nj = layers(t_min, t_max, s)?;
    let grids: Vec<_> = p
        .cushion_patches_mm
        .iter()
        .map(|q| {
            let len = dist(q[0], q[1]).max(dist(q[3], q[2]));
            patch(*q, cells_for(len, h, hmin, 1), nj)
        })
        .collect();
    let rear_cells = if full { grids[0].ni } else { 0 };
    let cgrid = join_i(&grids);
    let half = p.cushion_width_mm * 0.5;
    let nk = cells_for(p.cushion_width_mm, h, hmin, 1);
    let cpid = part_id(PartRole::CushionSolid, s);
    let cushion = extrude(
        &mut mesh,
        &cgrid,
        -half,
        half,
        nk,
        cpid,
        &mut next_node,
        &mut next_elem,
    );
    let (mut min_edge_mm, mut max_edge_mm) =
        grid_edge_range(&cgrid, p.cushion_width_mm / nk as f64);

    let mut seatback = None;
    let mut sb_layers = 0;
    if let Some(q) = &p.seatback_patch_mm {
        let ni = layers(
            dist(q[0], q[1]).min(dist(q[3], q[2])),
            dist(q[0], q[1]).max(dist(q[3], q[2])),
            s,
        )?;
        let nj = cells_for(dist(q[0], q[3]).max(dist(q[1], q[2])), h, hmin, 1);
        let g = patch(*q, ni, nj);
        let half = p.seatback_width_mm * 0.5;
        let nk = cells_for(p.seatback_width_mm, h, hmin, 1);
        let spid = part_id(PartRole::SeatbackSolid, s);
        seatback = Some(extrude(
            &mut mesh,
            &g,
            -half,
            half,
            nk,
            spid,
            &mut next_node,
            &mut next_elem,
        ));
        let (lo, hi) = grid_edge_range(&g, p.seatback_width_mm / nk as f64);
        min_edge_mm = min_edge_mm.min(lo);
        max_edge_mm = max_edge_mm.max(hi);
        sb_layers = ni as u32;
    }

    // Shell covers share the solids' surface nodes.
    let covers = [
        (PartRole::CushionUpperShell, Some(&cushion), Side::JMax),
        (PartRole::CushionLowerShell, Some(&cushion), Side::JMin),
        (PartRole::SeatbackFrontShell, seatback.as_ref(), Side::IMax),
        (PartRole::SeatbackAftShell, seatback.as_ref(), Side::IMin),
    ];
    for (role, block, side) in covers {
        if let Some(b) = block {
            let quads = side_quads(&mesh, b, side);
            push_shells(&mut mesh, &quads, part_id(role, s), &mut next_elem);
        }
    }
    Ok(Body {
        mesh,
        cushion,
        seatback,
        rear_cells,
        stats: MeshStats {
            cushion_layers: nj as u32,
            seatback_layers: sb_layers,
            min_edge_mm,
            max_edge_mm,
        },
    })
}

fn role_name(role: PartRole) -> &'static str {
    match role {
        PartRole::CushionSolid => "cushion solid",
        PartRole::SeatbackSolid => "seatback solid",
        PartRole::CushionUpperShell => "cushion upper cover",
        PartRole::CushionLowerShell => "cushion lower cover",
        PartRole::SeatbackFrontShell => "seatback front cover",
        PartRole::SeatbackAftShell => "seatback aft cover",
        PartRole::BenchCushion => "bench cushion",
        PartRole::BenchBack => "bench back",
    }
}
