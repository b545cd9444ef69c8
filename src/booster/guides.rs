//! Belt guide geometry in the global frame (Appendix F, Tables A5-A7): sliprings SR1, SR2,
//! SR4, SR5 from the routing parameters in their booster frames, the buckle SR3 from the
//! bench, and the wide lap guide as contact parts WC1/WC2.
//!
//! Sides: the shoulder belt crosses the occupant's left shoulder (the paper moves PIPER's
//! left arm out of the belt's way, Table A4), so SR1 is on the left (global -Y) and the
//! buckle on the right; SR4 / WC1 right (Y = +breadth/2), SR5 / WC2 left (Table A5).

use serde::{Deserialize, Serialize};

use super::bench::Bench;
use super::body::{Body, part_id};
use super::estimates::BoosterSettings;
use super::hex::{Side, side_nodes};
use super::isofix::closest;
use super::mesh::PartRole;
use super::profile::Profile;
use super::spec::{BoosterSpec, BoosterType, LapGuide, ShoulderGuide, Stiffness};

/// Guide names of Table A5.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub enum GuideName {
    /// Upper shoulder belt slipring.
    SR1,
    /// Lower shoulder belt slipring.
    SR2,
    /// Seatbelt buckle.
    SR3,
    /// Right lap belt slipring.
    SR4,
    /// Left lap belt slipring.
    SR5,
    /// Right wide lap belt guide part.
    WC1,
    /// Left wide lap belt guide part.
    WC2,
}

/// How a guide is held (Table A7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Attachment {
    /// Fixed to the bench (the buckle).
    Bench,
    /// Rigidly fixed to a rigid booster cover part (high stiffness).
    RigidPart { part_id: u32 },
    /// Rigidly fixed to a set of booster nodes (low stiffness).
    Nodes { node_ids: Vec<u32> },
    /// On a strap (fabric or leash) of a length whose other end is on a part or nodes.
    Strap {
        length_mm: f64,
        part_id: Option<u32>,
        node_ids: Vec<u32>,
    },
}

/// One slipring: name, position and attachment.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Slipring {
    /// Table A5 name.
    pub name: GuideName,
    /// Position, global, mm.
    pub point_mm: [f64; 3],
    /// Attachment.
    pub attachment: Attachment,
}

/// The wide lap guide contact part: a C-shaped ribbon (shell quads) around the belt path.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct WideGuidePart {
    /// WC1 (right) or WC2 (left).
    pub name: GuideName,
    /// Ribbon nodes, global, mm: the profile polyline at the inner then the outer lateral edge.
    pub nodes_mm: Vec<[f64; 3]>,
    /// Quads as indices into `nodes_mm`.
    pub quads: Vec<[u32; 4]>,
    /// Guide centre (the sampled position), global, mm.
    pub centre_mm: [f64; 3],
    /// Attachment (Table A7).
    pub attachment: Attachment,
}

/// Every belt guide of a design, matching the Table A6 use matrix.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Guides {
    /// Sliprings, in Table A5 order.
    pub sliprings: Vec<Slipring>,
    /// Wide guide parts (empty unless the lap guide is wide).
    pub wide_parts: Vec<WideGuidePart>,
}

impl Guides {
    /// Names of every guide present, in Table A5 order (compare with Table A6).
    pub fn names(&self) -> Vec<GuideName> {
        let mut v: Vec<GuideName> = self.sliprings.iter().map(|s| s.name).collect();
        v.extend(self.wide_parts.iter().map(|w| w.name));
        v.sort();
        v
    }
}

/// Builds the guides of a design.
pub fn guides(
    spec: &BoosterSpec,
    p: &Profile,
    body: &Body,
    bench: &Bench,
    s: &BoosterSettings,
) -> Guides {
    let high = spec.cushion_stiffness == Stiffness::High;
    let lower = part_id(PartRole::CushionLowerShell, s);
    let aft = part_id(PartRole::SeatbackAftShell, s);
    let mesh = &body.mesh;
    let bottom_nodes = side_nodes(&body.cushion, Side::JMin);
    let half_b = spec.cushion_breadth_mm * 0.5;
    let sp = &p.seatpan_frame;
    // Seatpan frame y is global -Y: local y = -Y.
    let lap_point = |right: bool, dz: f64| {
        sp.to_global([
            spec.lap_guide_x_mm,
            if right { -half_b } else { half_b },
            spec.lap_guide_z_mm + dz,
        ])
    };
    let aft_bottom = |right: bool| {
        let r = p.cushion_bottom_rear_mm;
        let y = if right { half_b } else { -half_b };
        closest(
            mesh,
            &bottom_nodes,
            [r[0], y, r[1]],
            s.aft_bottom_attach_nodes as usize,
        )
    };
    let side_set = |right: bool, at: [f64; 3]| {
        let side = if right { Side::KMax } else { Side::KMin };
        closest(
            mesh,
            &side_nodes(&body.cushion, side),
            at,
            s.closest_attach_nodes as usize,
        )
    };
    let mut rings = Vec::new();
    // SR1, upper shoulder slipring.
    if spec.shoulder_guide_type != ShoulderGuide::Free {
        // Table II #20 is the distance between the two guides: this one sits half of it
        // outboard of the centreline
        let y = 0.5
            * if spec.booster_type == BoosterType::Backless && spec.shoulder_guide_y_mm <= 0.0 {
                s.backless_shoulder_guide_y_mm
            } else {
                spec.shoulder_guide_y_mm
            };
        let at =
            p.seatback_frame
                .to_global([s.shoulder_guide_height_mm, -y, spec.shoulder_guide_x_mm]);
        let attachment = match spec.shoulder_guide_type {
            ShoulderGuide::Fixed => match (&body.seatback, high) {
                (Some(_), true) => Attachment::RigidPart { part_id: aft },
                (Some(sb), false) => Attachment::Nodes {
                    node_ids: closest(
                        mesh,
                        &side_nodes(sb, Side::IMin),
                        at,
                        s.closest_attach_nodes as usize,
                    ),
                },
                (None, _) => Attachment::Nodes {
                    node_ids: Vec::new(),
                },
            },
            _ => Attachment::Strap {
                length_mm: s.flexible_shoulder_leash_mm,
                part_id: high.then_some(lower),
                node_ids: if high { Vec::new() } else { aft_bottom(false) },
            },
        };
        rings.push(Slipring {
            name: GuideName::SR1,
            point_mm: at,
            attachment,
        });
    }
    // SR3, the buckle (bench).
    rings.push(Slipring {
        name: GuideName::SR3,
        point_mm: bench.buckle_mm,
        attachment: Attachment::Bench,
    });
    let mut wide_parts = Vec::new();
    match spec.lap_guide_type {
        LapGuide::Wide => {
            for (right, name) in [(true, GuideName::WC1), (false, GuideName::WC2)] {
                let attachment = if high {
                    Attachment::RigidPart { part_id: lower }
                } else {
                    Attachment::Nodes {
                        node_ids: aft_bottom(right),
                    }
                };
                wide_parts.push(wide_part(spec, p, s, right, name, attachment));
            }
        }
        lap => {
            for (right, name) in [(true, GuideName::SR4), (false, GuideName::SR5)] {
                let at = lap_point(right, 0.0);
                let attachment = match (lap, high) {
                    (LapGuide::Narrow, true) | (LapGuide::Fixed, true) => {
                        Attachment::RigidPart { part_id: lower }
                    }
                    (LapGuide::Narrow, false) => Attachment::Nodes {
                        node_ids: aft_bottom(right),
                    },
                    (LapGuide::Fixed, false) => Attachment::Nodes {
                        node_ids: side_set(right, at),
                    },
                    (_, true) => Attachment::Strap {
                        length_mm: s.flexible_lap_fabric_mm,
                        part_id: Some(lower),
                        node_ids: Vec::new(),
                    },
                    (_, false) => Attachment::Strap {
                        length_mm: s.flexible_lap_fabric_mm,
                        part_id: None,
                        node_ids: side_set(right, at),
                    },
                };
                rings.push(Slipring {
                    name,
                    point_mm: at,
                    attachment,
                });
            }
            if lap == LapGuide::Narrow {
                // SR2: the lower shoulder belt passes the buckle-side (right) narrow guide.
                let attachment = if high {
                    Attachment::RigidPart { part_id: lower }
                } else {
                    Attachment::Nodes {
                        node_ids: aft_bottom(true),
                    }
                };
                rings.push(Slipring {
                    name: GuideName::SR2,
                    point_mm: lap_point(true, s.sr2_offset_mm),
                    attachment,
                });
            }
        }
    }
    rings.sort_by_key(|r| r.name);
    Guides {
        sliprings: rings,
        wide_parts,
    }
}

/// The wide guide ribbon. Fig. A13 is not in the text (estimate): a C-shaped channel in the
/// seatpan x-z plane, primary axis of length L at the sampled angle from seatpan x toward z,
/// opening W across it: upper wall along the full length, closed at the -L/2 end, lower lip
/// of half length, leaving the belt a wide opening; the sampled (x, z) is the channel centre.
fn wide_part(
    spec: &BoosterSpec,
    p: &Profile,
    s: &BoosterSettings,
    right: bool,
    name: GuideName,
    attachment: Attachment,
) -> WideGuidePart {
    let (l, w) = (s.wide_guide_length_mm * 0.5, s.wide_guide_opening_mm * 0.5);
    let local = [[l, w], [-l, w], [-l, -w], [0.0, -w]];
    let th = spec.lap_guide_angle_deg.to_radians();
    let (c, sn) = (th.cos(), th.sin());
    let half_b = spec.cushion_breadth_mm * 0.5;
    let y_sign = if right { -1.0 } else { 1.0 }; // seatpan y = global -Y
    let e = s.wide_guide_extent_mm * 0.5;
    let mut nodes = Vec::new();
    for dy in [-e, e] {
        for [a, b] in local {
            let x = spec.lap_guide_x_mm + a * c - b * sn;
            let z = spec.lap_guide_z_mm + a * sn + b * c;
            nodes.push(p.seatpan_frame.to_global([x, y_sign * half_b + dy, z]));
        }
    }
    let n = local.len() as u32;
    let quads = (0..n - 1).map(|i| [i, i + 1, n + i + 1, n + i]).collect();
    let centre =
        p.seatpan_frame
            .to_global([spec.lap_guide_x_mm, y_sign * half_b, spec.lap_guide_z_mm]);
    WideGuidePart {
        name,
        nodes_mm: nodes,
        quads,
        centre_mm: centre,
        attachment,
    }
}
