//! Booster exports through the generic writers of `crate::export`: an LS-DYNA keyword deck of
//! booster and bench, a legacy VTK grid of the meshes, and an SVG drawing of the profile on
//! the bench with the eight Fig. 7 geometry parameters dimensioned.

use thiserror::Error;

use super::bench::Bench;
use super::build::{Booster, Meshed};
use super::materials::{MaterialLaw, Section};
use super::mesh::Mesh;
use crate::export::keyword::{Deck, KeywordError};
use crate::export::svg::{Anchor, Style, Svg};
use crate::export::vtk::{VtkError, VtkGrid};

/// Why an export failed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExportError {
    /// The keyword writer refused a field.
    #[error("booster deck: {0}")]
    Keyword(#[from] KeywordError),
    /// The VTK writer refused the grid.
    #[error("booster vtk: {0}")]
    Vtk(#[from] VtkError),
}

/// Offsets of the auxiliary ids from the booster's `first_part_id` / `first_id`.
const JOINT_OFFSET: u32 = 10;
const ISOFIX_OFFSET: u32 = 11;
const GUIDE_NODES_OFFSET: u32 = 12;
const WIDE_PART_OFFSET: u32 = 20;
const AUX_NODE_OFFSET: u32 = 900_000;

/// Id of the deck's booster-curve (low density foam) and bench-curve load curves.
fn curve_id(material_id: u32) -> u32 {
    material_id
}

/// The LS-DYNA deck of the bench and the booster: nodes, solids, shells, parts, sections,
/// materials with their curves, the fixed bench faces, the cushion-seatback nodal rigid body,
/// the ISOFIX nodal rigid body, the wide guide parts and a node set of the slipring points.
pub fn booster_deck(b: &Meshed, bench: &Bench, title: &str) -> Result<String, ExportError> {
    let mut d = Deck::new(title);
    write_bench(&mut d, bench);
    write_booster(&mut d, &b.booster, &b.mesh);
    Ok(d.try_finish()?)
}

/// Part ids of the deck's wide lap-guide ribbons (rigid shell parts written only when the
/// booster has a rigid material and a shell section), in `guides.wide_parts` order. Other
/// decks that refer to the booster deck's parts (the settling deck's contacts) use this.
pub fn wide_guide_part_ids(b: &Booster) -> Vec<u32> {
    let rigid = b
        .materials
        .materials
        .iter()
        .any(|m| matches!(m.law, MaterialLaw::Rigid { .. }));
    let shell = b
        .materials
        .sections
        .iter()
        .any(|s| matches!(s, Section::Shell { .. }));
    if !(rigid && shell) {
        return Vec::new();
    }
    let base = b.parts.iter().map(|p| p.id).min().unwrap_or(1);
    (0..b.guides.wide_parts.len() as u32)
        .map(|k| base + WIDE_PART_OFFSET + k)
        .collect()
}

fn write_mesh(d: &mut Deck, m: &Mesh) {
    for n in &m.nodes {
        d.node(n.id, n.xyz_mm);
    }
    for s in &m.solids {
        d.solid(s.id, s.part_id, s.nodes);
    }
    for s in &m.shells {
        d.shell(s.id, s.part_id, s.nodes);
    }
    for p in &m.parts {
        d.part(p.id, &p.name, p.section_id, p.material_id);
    }
}

fn write_bench(d: &mut Deck, bench: &Bench) {
    d.comment(
        "FMVSS 213 bench (Appendix C): foam blocks, bottom of cushion and rear of back fixed",
    );
    write_mesh(d, &bench.mesh);
    let mid = bench.foam_material_id;
    d.section_solid(mid, 1);
    let f = &bench.foam;
    let pts: Vec<(f64, f64)> = f.loading_curve.iter().map(|p| (p[0], p[1])).collect();
    d.define_curve(
        curve_id(mid),
        "bench foam nominal stress (GPa) vs strain",
        &pts,
    );
    d.mat_low_density_foam(
        mid,
        "bench foam NHTSA-Woodbridge (estimate)",
        f.density_kg_mm3,
        f.youngs_modulus_gpa,
        curve_id(mid),
        f.hysteresis_unloading,
        f.decay_per_ms,
        f.viscous_damping,
        f.shape_factor,
    );
    d.set_node_list(mid, &bench.fixed_node_ids);
    d.boundary_spc_set(mid, [true; 6]);
}

fn write_booster(d: &mut Deck, b: &Booster, mesh: &Mesh) {
    d.comment("parametric booster (Methods, Simplified Booster Generation)");
    write_mesh(d, mesh);
    for s in &b.materials.sections {
        match s {
            Section::Solid { id, elform } => d.section_solid(*id, *elform),
            Section::Shell {
                id,
                elform,
                thickness_mm,
            } => d.section_shell(*id, *elform, *thickness_mm),
        }
    }
    let cover_section = b.materials.sections.iter().find_map(|s| match s {
        Section::Shell { id, .. } => Some(*id),
        _ => None,
    });
    let mut rigid_mid = None;
    for m in &b.materials.materials {
        match &m.law {
            MaterialLaw::Elastic {
                youngs_modulus_gpa,
                poisson,
            } => d.mat_elastic(
                m.id,
                &m.title,
                m.density_kg_mm3,
                *youngs_modulus_gpa,
                *poisson,
            ),
            MaterialLaw::Rigid {
                youngs_modulus_gpa,
                poisson,
            } => {
                rigid_mid = Some(m.id);
                d.mat_rigid(
                    m.id,
                    &m.title,
                    m.density_kg_mm3,
                    *youngs_modulus_gpa,
                    *poisson,
                )
            }
            MaterialLaw::LowDensityFoam(f) => {
                let pts: Vec<(f64, f64)> = f.loading_curve.iter().map(|p| (p[0], p[1])).collect();
                d.define_curve(
                    curve_id(m.id),
                    "booster foam nominal stress (GPa) vs strain",
                    &pts,
                );
                d.mat_low_density_foam(
                    m.id,
                    &m.title,
                    m.density_kg_mm3,
                    f.youngs_modulus_gpa,
                    curve_id(m.id),
                    f.hysteresis_unloading,
                    f.decay_per_ms,
                    f.viscous_damping,
                    f.shape_factor,
                );
            }
        }
    }
    let base = mesh.parts.iter().map(|p| p.id).min().unwrap_or(1);
    let first_node = mesh.nodes.first().map(|n| n.id).unwrap_or(1);
    if let Some(j) = &b.joint {
        d.comment("cushion-seatback joint: constrained nodal rigid body of the interface nodes");
        d.set_node_list(base + JOINT_OFFSET, &j.node_ids);
        d.constrained_nodal_rigid_body(base + JOINT_OFFSET, base + JOINT_OFFSET);
    }
    if let Some(x) = &b.isofix {
        let a = x.anchors_mm;
        d.comment(&format!(
            "ISOFIX: booster nodes tied to a rigid body; revolute axis along Y through \
             ({:.1}, {:.1}) to ({:.1}, {:.1}) (x, y) at z {:.1}: rotation free, translation fixed \
             (axis nodes are in the set)",
            a[0][0], a[0][1], a[1][0], a[1][1], a[0][2]
        ));
        let (n1, n2) = (
            first_node + AUX_NODE_OFFSET,
            first_node + AUX_NODE_OFFSET + 1,
        );
        d.node(n1, a[0]);
        d.node(n2, a[1]);
        let mut ids = x.node_ids.clone();
        ids.extend([n1, n2]);
        d.set_node_list(base + ISOFIX_OFFSET, &ids);
        d.constrained_nodal_rigid_body(base + ISOFIX_OFFSET, base + ISOFIX_OFFSET);
    }
    // Slipring points (SR1..SR5) as nodes, collected in one set for the belt stage.
    let mut next = first_node + AUX_NODE_OFFSET + 10;
    let mut ring_nodes = Vec::new();
    for r in &b.guides.sliprings {
        d.comment(&format!("slipring {:?} ({:?})", r.name, r.attachment));
        d.node(next, r.point_mm);
        ring_nodes.push(next);
        next += 1;
    }
    d.set_node_list(base + GUIDE_NODES_OFFSET, &ring_nodes);
    // Wide lap guide contact parts: rigid shell ribbons.
    if let (Some(mid), Some(sec)) = (rigid_mid, cover_section) {
        let pids = wide_guide_part_ids(b);
        for (w, &pid) in b.guides.wide_parts.iter().zip(&pids) {
            let n0 = next;
            for p in &w.nodes_mm {
                d.node(next, *p);
                next += 1;
            }
            for (e, q) in w.quads.iter().enumerate() {
                d.shell(n0 + e as u32, pid, q.map(|i| n0 + i));
            }
            d.part(pid, &format!("wide lap guide {:?}", w.name), sec, mid);
        }
    }
}

/// Legacy VTK grid of the booster mesh (hexahedra and cover quads) and, optionally, the
/// bench; cell data `part_id`.
pub fn booster_vtk(b: &Meshed, bench: Option<&Bench>) -> Result<String, ExportError> {
    let mut meshes = vec![&b.mesh];
    if let Some(bench) = bench {
        meshes.push(&bench.mesh);
    }
    meshes_vtk("dag booster mesh (mm)", &meshes)
}

/// VTK of the bench foam mesh alone.
pub fn bench_vtk(bench: &Bench) -> Result<String, ExportError> {
    meshes_vtk("dag FMVSS 213 bench mesh (mm)", &[&bench.mesh])
}

/// The LS-DYNA deck of the bench alone (foam blocks, material, curve, fixed faces).
pub fn bench_deck(bench: &Bench, title: &str) -> Result<String, ExportError> {
    let mut d = Deck::new(title);
    write_bench(&mut d, bench);
    Ok(d.try_finish()?)
}

/// Hexahedra and quads of several meshes in one grid, with the part id per cell.
fn meshes_vtk(title: &str, meshes: &[&Mesh]) -> Result<String, ExportError> {
    let mut g = VtkGrid::new(title);
    let mut part_ids = Vec::new();
    for m in meshes {
        let pts: Vec<[f64; 3]> = m.nodes.iter().map(|n| n.xyz_mm).collect();
        let off = g.add_points(&pts)?;
        let idx = |id: u32| off + m.nodes.binary_search_by_key(&id, |n| n.id).unwrap_or(0) as u32;
        let hexes: Vec<[u32; 8]> = m.solids.iter().map(|s| s.nodes.map(idx)).collect();
        let quads: Vec<[u32; 4]> = m.shells.iter().map(|s| s.nodes.map(idx)).collect();
        g.add_hexahedra(&hexes)?;
        g.add_quads(&quads)?;
        part_ids.extend(m.solids.iter().map(|s| s.part_id as i32));
        part_ids.extend(m.shells.iter().map(|s| s.part_id as i32));
    }
    g.add_cell_int("part_id", &part_ids)?;
    Ok(g.to_string())
}

/// SVG drawing (sagittal plane, global X right = aft, Z up) of the bench (blue), the booster
/// profile (red), its frames (green) and the eight Fig. 7 parameters A-H dimensioned.
pub fn profile_svg(b: &Booster, bench: &Bench) -> String {
    let p = &b.profile;
    let s = &b.spec;
    let mut all: Vec<[f64; 2]> = bench.cushion.corners_mm.to_vec();
    all.extend(bench.back.corners_mm);
    all.extend(&p.cushion_outline_mm);
    all.extend(&p.seatback_outline_mm);
    let lo = all
        .iter()
        .fold([f64::INFINITY; 2], |a, q| [a[0].min(q[0]), a[1].min(q[1])]);
    let hi = all.iter().fold([f64::NEG_INFINITY; 2], |a, q| {
        [a[0].max(q[0]), a[1].max(q[1])]
    });
    let mut g = Svg::new(lo, hi, 60.0);
    g.group("bench");
    let bench_style = Style::line("#1f4fbf", 0.6).with_fill("#dde6f7");
    g.polygon(&bench.cushion.corners_mm, &bench_style);
    g.polygon(&bench.back.corners_mm, &bench_style);
    g.end_group();
    g.group("booster");
    let red = Style::line("#c81e1e", 0.8).with_fill("#f7dddd");
    g.polygon(&p.cushion_outline_mm, &red);
    if !p.seatback_outline_mm.is_empty() {
        g.polygon(&p.seatback_outline_mm, &red);
    }
    for (q, name) in [
        (p.seatback_point_mm, "1"),
        (Some(p.bight_mm), "2"),
        (Some(p.seatpan_inflection_mm), "3"),
        (Some(p.seatpan_end_mm), "4"),
    ] {
        if let Some(q) = q {
            g.circle(q, 2.0, &Style::filled("#c81e1e"));
            g.text(
                [q[0] + 3.0, q[1] + 3.0],
                name,
                &Style::text(1.3 * g.font_mm(), Anchor::Start),
            );
        }
    }
    g.end_group();
    g.group("frames");
    let green = Style::line("#1a9a3a", 0.6);
    for (f, name) in [
        (&p.seatpan_frame, "seatpan"),
        (&p.seatback_frame, "seatback"),
    ] {
        let o = [f.origin_mm[0], f.origin_mm[2]];
        for (ax, lab) in [(f.x_axis, "x"), (f.z_axis, "z")] {
            let e = [o[0] + 50.0 * ax[0], o[1] + 50.0 * ax[2]];
            g.line(o, e, &green);
            g.text(
                e,
                &format!("{name} {lab}"),
                &Style::text(g.font_mm(), Anchor::Start),
            );
        }
    }
    g.end_group();
    g.group("parameters");
    let tb = bench.back.along[0] / bench.back.along[1];
    let kc = bench.cushion.along[1] / bench.cushion.along[0];
    let bight = p.bight_mm;
    if let Some(p1) = p.seatback_point_mm {
        g.dimension(
            [bight[1] * tb, bight[1]],
            bight,
            &format!("A {:.1}", s.seatback_depth_bight_mm),
        );
        g.dimension(
            [p1[1] * tb, p1[1]],
            p1,
            &format!("E {:.1}", s.seatback_depth_300_mm),
        );
    }
    g.dimension_offset(
        bight,
        p.seatpan_end_mm,
        &format!("B {:.1}", s.total_cushion_length_mm),
        45.0,
    );
    g.dimension(
        [bight[0], bight[0] * kc],
        bight,
        &format!("D {:.1}", s.cushion_depth_bight_mm),
    );
    g.dimension_offset(
        bight,
        p.seatpan_inflection_mm,
        &format!("F {:.1}", s.cushion_length_1_mm),
        20.0,
    );
    g.dimension_offset(
        p.seatpan_inflection_mm,
        p.seatpan_end_mm,
        &format!("G {:.1}", s.cushion_length_2_mm),
        20.0,
    );
    // Angles from the upward vertical (world 90 deg) to the forward segment direction.
    g.angle_arc(
        bight,
        90.0,
        90.0 + s.cushion_angle_1_deg,
        35.0,
        &format!("C {:.1}", s.cushion_angle_1_deg),
    );
    g.angle_arc(
        p.seatpan_inflection_mm,
        90.0,
        90.0 + s.cushion_angle_2_deg,
        30.0,
        &format!("H {:.1}", s.cushion_angle_2_deg),
    );
    g.end_group();
    g.legend(
        [lo[0] - 50.0, hi[1] + 50.0],
        &[
            ("bench", Style::line("#1f4fbf", 0.6)),
            ("booster", Style::line("#c81e1e", 0.8)),
            ("frames", green),
        ],
    );
    g.finish()
}
