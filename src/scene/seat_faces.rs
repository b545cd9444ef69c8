//! The contact faces of the booster and the bench for the embedded solver, in the global
//! frame: every booster face an occupant can touch (cushion top without the part under the
//! seatback, front, sides, seatback front and top, the wide lap-guide ribbon), the bench
//! cushion and back, each with its layer law and the local thickness that turns the
//! stress-strain law into a force law; and the booster's contact nodes on its bottom and
//! aft faces (what rests on the bench foam).

use serde::{Deserialize, Serialize};

use crate::booster::materials::MaterialLaw;
use crate::booster::{BenchSeat, Booster};
use crate::geom::na::V3;
use crate::geom::p2::P2;
use crate::sim::{Face, Friction, NormalLaw};

/// What a face is (reports, flags and the deck name faces by it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum FaceKind {
    BoosterCushionTop,
    BoosterFront,
    BoosterSide,
    BoosterSeatbackFront,
    BoosterSeatbackTop,
    BoosterWideGuide,
    BenchCushion,
    BenchBack,
}

impl FaceKind {
    /// True for faces of the booster body (the rest are the fixed bench).
    pub fn on_booster(self) -> bool {
        !matches!(self, FaceKind::BenchCushion | FaceKind::BenchBack)
    }
}

/// A face in the global frame (the booster's faces at its initial pose).
#[derive(Debug, Clone)]
pub struct SeatFace {
    pub name: String,
    pub kind: FaceKind,
    /// Polygon, counter-clockwise about the outward normal (mm).
    pub vertices: Vec<V3>,
    /// Layer thickness at the first vertex (mm) and its gradient (mm/mm).
    pub thickness_mm: f64,
    pub thickness_gradient: V3,
    pub law: NormalLaw,
    /// The foam block it bounds ([`crate::sim::Face::block`]; 0: none).
    pub block: u32,
}

/// Solid ids of the bench's two foam blocks.
const CUSHION_BLOCK: u32 = 1;
const BACK_BLOCK: u32 = 2;

impl SeatFace {
    /// Outward unit normal.
    pub fn normal(&self) -> V3 {
        let v = &self.vertices;
        (v[1] - v[0]).cross(&(v[2] - v[0])).normalize()
    }

    /// The solver face on `body` with the given friction, damping and group mask.
    pub fn to_sim(
        &self,
        body: crate::sim::BodyHandle,
        friction: Friction,
        damping_ratio: f64,
        touches: u32,
    ) -> Face {
        Face {
            name: self.name.clone(),
            body,
            vertices_mm: self.vertices.clone(),
            thickness_mm: self.thickness_mm,
            thickness_gradient: self.thickness_gradient,
            law: self.law.clone(),
            friction,
            damping_ratio,
            touches,
            block: self.block,
        }
    }
}

/// Distance (mm) from sagittal point `p` to the line through `a` and `b`.
fn line_distance(p: P2, a: P2, b: P2) -> f64 {
    let (dx, dz) = (b[0] - a[0], b[1] - a[1]);
    ((p[0] - a[0]) * dz - (p[1] - a[1]) * dx).abs() / (dx * dx + dz * dz).sqrt()
}

/// A sagittal segment extruded over `[-w/2, w/2]` with thicknesses `ta` at `a`, `tb` at `b`.
#[allow(clippy::too_many_arguments)]
fn extruded(
    name: String,
    kind: FaceKind,
    a: P2,
    b: P2,
    w: f64,
    ta: f64,
    tb: f64,
    law: &NormalLaw,
) -> SeatFace {
    let vertices = Face::extruded(a, b, -w / 2.0, w / 2.0);
    let d = V3::new(b[0] - a[0], 0.0, b[1] - a[1]);
    SeatFace {
        name,
        kind,
        vertices,
        thickness_mm: ta,
        thickness_gradient: d * ((tb - ta) / d.norm_squared()),
        law: law.clone(),
        block: 0,
    }
}

/// Constant-thickness polygon oriented so its normal points along `outward`.
fn polygon(
    name: String,
    kind: FaceKind,
    mut v: Vec<V3>,
    outward: V3,
    t: f64,
    law: &NormalLaw,
) -> Option<SeatFace> {
    let mut n = V3::zeros();
    for i in 0..v.len() {
        n += v[i].cross(&v[(i + 1) % v.len()]); // Newell
    }
    if n.norm() < 1e-9 {
        return None;
    }
    if n.dot(&outward) < 0.0 {
        v.reverse();
    }
    Some(SeatFace {
        name,
        kind,
        vertices: v,
        thickness_mm: t,
        thickness_gradient: V3::zeros(),
        law: law.clone(),
        block: 0,
    })
}

/// The booster body's layer law: elastic (high stiffness) or its foam (low stiffness).
pub fn booster_law(booster: &Booster) -> NormalLaw {
    match &booster.materials.materials[0].law {
        MaterialLaw::Elastic {
            youngs_modulus_gpa, ..
        }
        | MaterialLaw::Rigid {
            youngs_modulus_gpa, ..
        } => NormalLaw::Linear {
            modulus_gpa: *youngs_modulus_gpa,
        },
        MaterialLaw::LowDensityFoam(f) => foam_law(f),
    }
}

fn foam_law(f: &crate::booster::bench_settings::FoamLaw) -> NormalLaw {
    NormalLaw::foam(
        f.loading_curve.clone(),
        f.hysteresis_unloading,
        f.shape_factor,
    )
    .expect("foam laws are validated when the bench and booster are built")
}

/// The rigid plastic of guides (the booster's rigid cover modulus).
fn guide_law(booster: &Booster) -> NormalLaw {
    booster
        .materials
        .materials
        .iter()
        .find_map(|m| match &m.law {
            MaterialLaw::Rigid {
                youngs_modulus_gpa, ..
            } => Some(NormalLaw::Linear {
                modulus_gpa: *youngs_modulus_gpa,
            }),
            _ => None,
        })
        .unwrap_or_else(|| booster_law(booster))
}

/// Every face of the booster an occupant can touch, and the bench's two, global frame.
pub fn seat_faces(booster: &Booster, bench: &BenchSeat, wall_thickness_mm: f64) -> Vec<SeatFace> {
    let s = &booster.surfaces;
    let p = &booster.profile;
    let law = booster_law(booster);
    let mut out = Vec::new();
    let (b0, b1) = (s.cushion_bottom_mm[0], s.cushion_bottom_mm[1]);
    let full = !s.seatback_front_mm.is_empty();
    // cushion top: skip the part under the seatback (rear top -> bight) of full boosters
    let top = &s.cushion_top_mm[usize::from(full)..];
    for (k, w) in top.windows(2).enumerate() {
        out.push(extruded(
            format!("booster-cushion-top-{}", k + 1),
            FaceKind::BoosterCushionTop,
            w[0],
            w[1],
            s.cushion_width_mm,
            line_distance(w[0], b0, b1),
            line_distance(w[1], b0, b1),
            &law,
        ));
    }
    // front face: seatpan end down to the bottom front, through-depth back to the bight
    let depth = (p.seatpan_end_mm[0] - p.bight_mm[0])
        .abs()
        .max(wall_thickness_mm);
    out.push(extruded(
        "booster-front".into(),
        FaceKind::BoosterFront,
        p.seatpan_end_mm,
        p.cushion_bottom_front_mm,
        s.cushion_width_mm,
        depth,
        depth,
        &law,
    ));
    // sides: the cushion patches at +-w/2, normals outward in Y
    for (k, q) in p.cushion_patches_mm.iter().enumerate() {
        for (side, y) in [
            ("left", -s.cushion_width_mm / 2.0),
            ("right", s.cushion_width_mm / 2.0),
        ] {
            let v: Vec<V3> = q.iter().map(|c| V3::new(c[0], y, c[1])).collect();
            if let Some(f) = polygon(
                format!("booster-side-{side}-{}", k + 1),
                FaceKind::BoosterSide,
                v,
                V3::new(0.0, y.signum(), 0.0),
                s.cushion_width_mm / 2.0,
                &law,
            ) {
                out.push(f);
            }
        }
    }
    if full {
        let (r0, r1) = (s.seatback_rear_mm[0], s.seatback_rear_mm[1]);
        let mut front = s.seatback_front_mm.clone();
        front.reverse(); // top down: free side forward
        for (k, w) in front.windows(2).enumerate() {
            out.push(extruded(
                format!("booster-seatback-front-{}", k + 1),
                FaceKind::BoosterSeatbackFront,
                w[0],
                w[1],
                s.seatback_width_mm,
                line_distance(w[0], r0, r1),
                line_distance(w[1], r0, r1),
                &law,
            ));
        }
        if let Some(q) = &p.seatback_patch_mm {
            let height = ((q[2][0] - q[1][0]).powi(2) + (q[2][1] - q[1][1]).powi(2)).sqrt();
            out.push(extruded(
                "booster-seatback-top".into(),
                FaceKind::BoosterSeatbackTop,
                q[3],
                q[2],
                s.seatback_width_mm,
                height,
                height,
                &law,
            ));
        }
    }
    let glaw = guide_law(booster);
    for part in &booster.guides.wide_parts {
        for (k, quad) in part.quads.iter().enumerate() {
            let v: Vec<V3> = quad
                .iter()
                .map(|&i| {
                    let n = part.nodes_mm[i as usize];
                    V3::new(n[0], n[1], n[2])
                })
                .collect();
            // the ribbon faces the centreline (where the thigh is)
            let inward = V3::new(0.0, -part.centre_mm[1].signum(), 0.0);
            if let Some(f) = polygon(
                format!("booster-{:?}-{}", part.name, k + 1).to_lowercase(),
                FaceKind::BoosterWideGuide,
                v,
                inward,
                wall_thickness_mm,
                &glaw,
            ) {
                out.push(f);
            }
        }
    }
    let bench_law = foam_law(&bench.foam);
    let (c, b) = (&bench.cushion, &bench.back);
    let [cushion_aft, back_low] = bight_corner(c, b);
    let below = |p: P2, n: P2, t: f64| [p[0] - n[0] * t, p[1] - n[1] * t];
    // Each block: its occupant surface and the free face at its far edge (the cushion's
    // front, facing forward; the back's top, facing up), so what hangs over the edge and
    // comes back meets the foam's side instead of entering the surface face at depth. The
    // side's layer thickness is the block's own (the foam behind it is deeper, but an edge
    // load compresses about a thickness of it; an estimate of this model).
    let faces = [
        (
            "bench-cushion",
            FaceKind::BenchCushion,
            CUSHION_BLOCK,
            cushion_aft,
            c.surface_end_mm,
            c,
        ),
        (
            "bench-cushion-front",
            FaceKind::BenchCushion,
            CUSHION_BLOCK,
            c.surface_end_mm,
            below(c.surface_end_mm, c.outward_normal, c.thickness_mm),
            c,
        ),
        (
            "bench-back",
            FaceKind::BenchBack,
            BACK_BLOCK,
            b.surface_end_mm,
            back_low,
            b,
        ),
        (
            "bench-back-top",
            FaceKind::BenchBack,
            BACK_BLOCK,
            below(b.surface_end_mm, b.outward_normal, b.thickness_mm),
            b.surface_end_mm,
            b,
        ),
    ];
    for (name, kind, block, from, to, foam) in faces {
        let mut f = extruded(
            name.into(),
            kind,
            from,
            to,
            foam.width_mm,
            foam.thickness_mm,
            foam.thickness_mm,
            &bench_law,
        );
        f.block = block;
        out.push(f);
    }
    out
}

/// Where the bench faces start so that they cover the corner block of foam at the bight:
/// the cushion's surface line carried aft to the back's rear plane, the back's carried down
/// to the cushion's bottom plane. Ending both at the bight left the corner without contact:
/// a booster's aft-bottom nodes sank into it freely and then entered the cushion's face
/// 98 mm deep when the booster moved forward (seen as runaway penetrations in 5 of the
/// pilot's 60 crashes). A point in the corner is compressed by both faces, as its foam is.
fn bight_corner(c: &crate::booster::FoamBlock, b: &crate::booster::FoamBlock) -> [P2; 2] {
    let dot = |u: P2, v: P2| u[0] * v[0] + u[1] * v[1];
    // along the cushion aft by e, the back's height drops by e (along_c . n_b)
    let e_c = b.thickness_mm / dot(c.along, b.outward_normal).max(1e-3);
    let e_b = c.thickness_mm / dot(b.along, c.outward_normal).max(1e-3);
    [
        [
            c.surface_start_mm[0] - c.along[0] * e_c,
            c.surface_start_mm[1] - c.along[1] * e_c,
        ],
        [
            b.surface_start_mm[0] - b.along[0] * e_b,
            b.surface_start_mm[1] - b.along[1] * e_b,
        ],
    ]
}

/// Booster contact nodes (global, mm) with their tributary areas (mm^2), one set per face:
/// grids over the cushion bottom, the cushion aft face and the seatback aft face at about
/// `spacing_mm`.
pub fn booster_nodes(booster: &Booster, spacing_mm: f64) -> Vec<(&'static str, Vec<V3>, Vec<f64>)> {
    let s = &booster.surfaces;
    let grid = |a: P2, b: P2, w: f64| {
        let mut pts = Vec::new();
        let mut areas = Vec::new();
        let len = ((b[0] - a[0]).powi(2) + (b[1] - a[1]).powi(2)).sqrt();
        let n = ((len / spacing_mm).round() as usize).max(1);
        let m = ((w / spacing_mm).round() as usize).max(1);
        let area = len / n as f64 * w / m as f64;
        for i in 0..n {
            let t = (i as f64 + 0.5) / n as f64;
            let x = a[0] + (b[0] - a[0]) * t;
            let z = a[1] + (b[1] - a[1]) * t;
            for j in 0..m {
                let y = -w / 2.0 + (j as f64 + 0.5) * w / m as f64;
                pts.push(V3::new(x, y, z));
                areas.push(area);
            }
        }
        (pts, areas)
    };
    let mut out = Vec::new();
    let (p, a) = grid(
        s.cushion_bottom_mm[0],
        s.cushion_bottom_mm[1],
        s.cushion_width_mm,
    );
    out.push(("booster-bottom-nodes", p, a));
    let (p, a) = grid(
        s.cushion_rear_mm[0],
        s.cushion_rear_mm[1],
        s.cushion_width_mm,
    );
    out.push(("booster-cushion-aft-nodes", p, a));
    if s.seatback_rear_mm.len() == 2 {
        let (p, a) = grid(
            s.seatback_rear_mm[0],
            s.seatback_rear_mm[1],
            s.seatback_width_mm,
        );
        out.push(("booster-seatback-aft-nodes", p, a));
    }
    out
}
