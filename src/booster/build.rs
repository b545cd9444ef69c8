//! `build`: the entry point from a spec to the plain-data `Booster` (profile, frames,
//! materials, joint, ISOFIX, guides, mass and mass moments, contact surfaces for the embedded
//! solver) and, through [`build_meshed`], the hexahedral mesh it was computed from.
//!
//! The mesh (2-3 MB per booster) is not part of [`Booster`]: every later stage reads the
//! summaries kept here (parts, mass moments, the nodes the guides are tied to), and the
//! exports that write the mesh regenerate it from the spec and settings with
//! [`build_meshed`] (deterministic, about 4 ms), which gives the same `Booster` again.

use serde::{Deserialize, Serialize};

use super::bench::{Bench, SeatBlocks};
use super::body::{MeshStats, check_element_count, mesh_body, part_id};
use super::checks::check_fit;
use super::error::BoosterError;
use super::estimates::BoosterSettings;
use super::guides::{Guides, guides};
use super::isofix::{Isofix, isofix};
use super::joint::{Joint, joint};
use super::materials::{MaterialSet, booster_materials};
use super::mesh::{Mesh, MeshNode, Part, PartRole};
use super::profile::{Profile, build_profile};
use super::spec::{BoosterSpec, Stiffness};
use crate::geom::hexahedra_moments;
use crate::geom::na::v3;
use crate::geom::p2::P2;

/// Booster surfaces for the embedded solver: sagittal polylines (global `[x_mm, z_mm]`)
/// extruded over a width centred on Y = 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactSurfaces {
    /// Cushion top, aft to front (rear top, bight, inflection, end; backless from the bight).
    pub cushion_top_mm: Vec<P2>,
    /// Cushion bottom, aft to front (rests on the bench cushion).
    pub cushion_bottom_mm: Vec<P2>,
    /// Cushion aft face, bottom to top (faces the bench back).
    pub cushion_rear_mm: Vec<P2>,
    /// Cushion width, mm.
    pub cushion_width_mm: f64,
    /// Seatback front, bottom to top (empty for backless).
    pub seatback_front_mm: Vec<P2>,
    /// Seatback aft face, bottom to top (empty for backless).
    pub seatback_rear_mm: Vec<P2>,
    /// Seatback width, mm (0 for backless).
    pub seatback_width_mm: f64,
    /// Surface material behaviour.
    pub stiffness: Stiffness,
}

/// Volume moments of the hexahedral body (six tetrahedra per hexahedron, see
/// [`hexahedra_moments`]): what the embedded solver's rigid booster needs of the mesh.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BodyMoments {
    /// Volume, mm^3 (the tetrahedra sum; equals `Booster::volume_mm3` to rounding).
    pub volume_mm3: f64,
    /// Centroid, global, mm.
    pub centroid_mm: [f64; 3],
    /// Second moment about the centroid (integral of r r^T dV), mm^5, rows.
    pub second_moment_mm5: [[f64; 3]; 3],
}

/// Sizes of the booster mesh (the mesh itself is regenerated where it is written).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MeshCounts {
    /// Nodes.
    pub nodes: u32,
    /// Hexahedra.
    pub solids: u32,
    /// Shell quads.
    pub shells: u32,
    /// Id of the first node (the deck numbers its auxiliary nodes from it).
    pub first_node_id: u32,
}

/// A generated booster: everything downstream stages need, as plain data. The hexahedral
/// mesh is not in it: see [`build_meshed`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Booster {
    /// The design it was built from.
    pub spec: BoosterSpec,
    /// Placed profile with the Fig. 4 frames.
    pub profile: Profile,
    /// Parts of the mesh (solids and shell covers).
    pub parts: Vec<Part>,
    /// Mesh sizes.
    pub mesh_counts: MeshCounts,
    /// Mesh statistics.
    pub mesh_stats: MeshStats,
    /// Volume moments of the mesh (mass properties of the rigid booster).
    pub moments: BodyMoments,
    /// The mesh nodes the guide attachments name (`Attachment::Nodes` and straps), ascending
    /// ids: where a guide is tied to the booster.
    pub guide_nodes: Vec<MeshNode>,
    /// Materials and sections.
    pub materials: MaterialSet,
    /// Cushion-seatback joint (full boosters).
    pub joint: Option<Joint>,
    /// ISOFIX fixture (when `spec.isofix`).
    pub isofix: Option<Isofix>,
    /// Belt guides (Table A6).
    pub guides: Guides,
    /// Solid volume, mm^3 (exact hexahedron volumes).
    pub volume_mm3: f64,
    /// Mass = volume x density (paper: 2.34e-7 kg/mm^3), kg.
    pub mass_kg: f64,
    /// Contact surfaces for the embedded solver.
    pub surfaces: ContactSurfaces,
}

/// The geometric checks of [`build`] without meshing or equipping: spec and settings
/// validity, profile, fit on the bench and meshable thickness (`check_fit`). Cheap (no mesh):
/// the study sampler's feasibility constraint.
pub fn check<B: SeatBlocks + ?Sized>(
    spec: &BoosterSpec,
    bench: &B,
    settings: &BoosterSettings,
) -> Result<(), BoosterError> {
    spec.validate()?;
    settings.validate()?;
    check_fit(&build_profile(spec, bench, settings), bench, settings)?;
    Ok(())
}

/// A booster with the hexahedral mesh it was computed from (for the exports that write it
/// and the mesh tests).
#[derive(Debug, Clone, PartialEq)]
pub struct Meshed {
    pub booster: Booster,
    /// Hexahedral body, shell covers and parts.
    pub mesh: Mesh,
}

/// Builds a booster on a bench: validates, places, checks the fit, meshes and equips it;
/// [`build_meshed`] without the mesh.
pub fn build(
    spec: &BoosterSpec,
    bench: &Bench,
    settings: &BoosterSettings,
) -> Result<Booster, BoosterError> {
    build_meshed(spec, bench, settings).map(|m| m.booster)
}

/// Builds a booster and keeps its mesh. Deterministic: the same spec, bench and settings
/// give the same mesh and the same [`Booster`] as [`build`].
pub fn build_meshed(
    spec: &BoosterSpec,
    bench: &Bench,
    settings: &BoosterSettings,
) -> Result<Meshed, BoosterError> {
    spec.validate()?;
    settings.validate()?;
    let profile = build_profile(spec, bench, settings);
    check_fit(&profile, bench, settings)?;
    check_element_count(&profile, settings)?;
    let body = mesh_body(&profile, spec.cushion_stiffness, settings)?;
    let joint = body.seatback.as_ref().map(|sb| {
        joint(
            &body.mesh,
            &body.cushion,
            sb,
            body.rear_cells,
            profile.seatback_width_mm * 0.5,
            settings.first_part_id,
        )
    });
    let isofix = spec.isofix.then(|| {
        isofix(
            &body.mesh,
            &body.cushion,
            spec.cushion_stiffness,
            part_id(PartRole::CushionLowerShell, settings),
            settings,
        )
    });
    let guides = guides(spec, &profile, &body, bench, settings);
    let volume_mm3 = body.mesh.solid_volume_mm3(&[]);
    let mass_kg = volume_mm3 * settings.density_kg_mm3;
    let surfaces = surfaces(&profile, spec.cushion_stiffness);
    let mesh = body.mesh;
    let booster = Booster {
        spec: spec.clone(),
        materials: booster_materials(spec, settings),
        mesh_stats: body.stats,
        parts: mesh.parts.clone(),
        mesh_counts: MeshCounts {
            nodes: mesh.nodes.len() as u32,
            solids: mesh.solids.len() as u32,
            shells: mesh.shells.len() as u32,
            first_node_id: mesh.nodes.first().map_or(0, |n| n.id),
        },
        moments: moments(&mesh),
        guide_nodes: guide_nodes(&mesh, &guides),
        profile,
        joint,
        isofix,
        guides,
        volume_mm3,
        mass_kg,
        surfaces,
    };
    Ok(Meshed { booster, mesh })
}

/// The volume moments of the mesh's hexahedra.
fn moments(mesh: &Mesh) -> BodyMoments {
    let hexes = mesh.solids.iter().map(|e| {
        e.nodes
            .map(|id| v3(mesh.node_xyz(id).expect("mesh solids name mesh nodes")))
    });
    let (volume_mm3, c, second) = hexahedra_moments(hexes);
    BodyMoments {
        volume_mm3,
        centroid_mm: [c.x, c.y, c.z],
        second_moment_mm5: std::array::from_fn(|r| std::array::from_fn(|k| second[(r, k)])),
    }
}

/// The mesh nodes the guides' attachments name, ascending ids, each once.
fn guide_nodes(mesh: &Mesh, guides: &Guides) -> Vec<MeshNode> {
    use super::guides::Attachment;
    let attachments = guides
        .sliprings
        .iter()
        .map(|r| &r.attachment)
        .chain(guides.wide_parts.iter().map(|w| &w.attachment));
    let mut ids: Vec<u32> = attachments
        .flat_map(|a| match a {
            Attachment::Nodes { node_ids } | Attachment::Strap { node_ids, .. } => {
                node_ids.as_slice()
            }
            Attachment::Bench | Attachment::RigidPart { .. } => &[],
        })
        .copied()
        .collect();
    ids.sort_unstable();
    ids.dedup();
    ids.into_iter()
        .filter_map(|id| mesh.node_xyz(id).map(|xyz_mm| MeshNode { id, xyz_mm }))
        .collect()
}

fn surfaces(p: &Profile, stiffness: Stiffness) -> ContactSurfaces {
    let mut top = Vec::new();
    if p.seatback_patch_mm.is_some() {
        top.push(p.cushion_rear_top_mm);
    }
    top.extend([p.bight_mm, p.seatpan_inflection_mm, p.seatpan_end_mm]);
    let (front, rear) = match &p.seatback_patch_mm {
        Some(q) => (vec![q[1], q[2]], vec![q[0], q[3]]),
        None => (Vec::new(), Vec::new()),
    };
    ContactSurfaces {
        cushion_top_mm: top,
        cushion_bottom_mm: vec![p.cushion_bottom_rear_mm, p.cushion_bottom_front_mm],
        cushion_rear_mm: vec![p.cushion_bottom_rear_mm, p.cushion_rear_top_mm],
        cushion_width_mm: p.cushion_width_mm,
        seatback_front_mm: front,
        seatback_rear_mm: rear,
        seatback_width_mm: p.seatback_width_mm,
        stiffness,
    }
}
