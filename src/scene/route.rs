//! Pipeline step 5, belt routing (paper: "Seatbelt Routing Simulation", Appendix F, Table
//! A4), on the embedded solver: the settled occupant and the booster's cushion top as rigid
//! surfaces, the webbing threaded through the design's guides (Table A6), tightened by the
//! retractor while the occupant returns into it from 220 mm aft and 300 mm down, the
//! buckle-side arm and the cushion top return at the end, the anchors travel from their
//! stock to their final positions; then a hold to rest and the paper's post-processing
//! (Fig. A15: nodes redistributed along each span, excess webbing left in the retractor).
//!
//! Points along the belt, outboard lap anchor first: SR5, SR4 (non-wide lap guides; a wide
//! guide is the contact parts WC2, WC1 with the stock lap belt threaded through them), the
//! buckle SR3 (a slipring on a rigid stalk from the inboard lap anchor, beside the booster:
//! on a stalk free to swing along the pull it was drawn under the occupant's thigh), SR2
//! (narrow guides), SR1 (unless the shoulder guide is free), the D-ring, the retractor.
//! SR1 of a full booster is the adjustable guide of real high-back boosters: its height
//! along the seatback is set `sr1_above_shoulder_mm` above the settled outboard
//! mid-clavicle, its fore-aft and lateral offsets are Table II #19/#20; a flexible shoulder
//! guide's leash is adjusted to reach that point from its base. Table A7 decides how each
//! ring is held: rigid on the booster, or on a strap (the 20 mm fabric of a flexible lap
//! guide, the leash) hanging along the webbing's pull.

use serde::{Deserialize, Serialize};

use super::belt_fit::{BeltFit, BeltFlag, measure};
use super::route_settings::RouteSettings;
use super::seat_faces::{FaceKind, seat_faces};
use super::settle::Settled;
use crate::booster::{AnchorPair, Attachment, Bench, Booster, GuideName};
use crate::geom::ShapeKind;
use crate::geom::na::{Q, V3, arr3, quat, v3};
use crate::occupant::{OccupantModel, SegmentId};
use crate::sim::{
    Belt, BeltParams, BeltPoint, BodyHandle, IntegrationParameters, Obstacle, ObstacleShape,
    PointKind, RigidBody, SimError, WebbingLaw, World,
};

/// Occupant segments the routing uses (paper Appendix F: torso, thighs, the buckle-side
/// arm, head and neck; not the outboard arm nor the lower legs).
pub const ROUTING_SEGMENTS: [SegmentId; 9] = [
    SegmentId::Pelvis,
    SegmentId::Abdomen,
    SegmentId::UpperTorso,
    SegmentId::Neck,
    SegmentId::Head,
    SegmentId::ThighL,
    SegmentId::ThighR,
    SegmentId::UpperArmR,
    SegmentId::LowerArmR,
];

/// One point of the routed belt.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoutedPoint {
    /// `lap-anchor`, Table A5 names (`SR1`...), `d-ring`, `retractor`.
    pub name: String,
    /// `anchor`, `slipring` or `retractor`.
    pub kind: String,
    /// What holds it: `bench`, `booster` or `strap` (hanging from `base_mm`).
    pub held_by: String,
    pub position_mm: [f64; 3],
    /// Strap base and length (mm) for a point on a strap.
    pub base_mm: Option<[f64; 3]>,
    pub strap_mm: Option<f64>,
    /// Slipring friction coefficient.
    pub friction: f64,
    /// Angle the webbing turns through here (deg).
    pub wrap_deg: f64,
}

/// One span of the routed belt, between two consecutive points.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RoutedSpan {
    pub from: String,
    pub to: String,
    /// Smoothed node path including both end points (mm).
    pub path_mm: Vec<[f64; 3]>,
    /// Unstretched webbing in the span (mm).
    pub webbing_mm: f64,
    /// Mean and largest element tension at rest (kN).
    pub tension_kn: f64,
    pub max_tension_kn: f64,
}

/// The belt at one instant of the routing run (for the Fig. 13 picture).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RouteFrame {
    pub time_ms: f64,
    /// Offset of the returning occupant from its settled position (mm).
    pub occupant_offset_mm: [f64; 3],
    /// Belt path, all spans (mm).
    pub belt_mm: Vec<[f64; 3]>,
}

/// The routed belt of one settled design and lap-anchor variant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Routed {
    /// The lap-anchor variant (`forward` or `aft`).
    pub lap_anchor: String,
    pub points: Vec<RoutedPoint>,
    pub spans: Vec<RoutedSpan>,
    /// Table A6 guides the belt passes (rings always; WC1/WC2 when the webbing lies in
    /// their channel), sorted.
    pub sliprings: Vec<String>,
    pub fit: BeltFit,
    pub flags: Vec<BeltFlag>,
    /// Webbing between the outboard lap anchor and the retractor (mm).
    pub webbing_mm: f64,
    /// Webbing paid out of (positive) or reeled into the retractor over the run (mm).
    pub retractor_payout_mm: f64,
    /// Tension at the retractor at rest (kN).
    pub pretension_kn: f64,
    /// Kinetic energy of the webbing at its physical mass at the end (mJ).
    pub residual_ke_mj: f64,
    pub dt_ms: f64,
    pub steps: u64,
    pub dt_limited_by: String,
    pub frames: Vec<RouteFrame>,
    /// The abdomen's crease fillers the webbing met (`RouteSettings::crease_fill`): the
    /// crash puts the belt back against the same surfaces.
    pub crease_fill: [f64; 3],
}

/// Why a routing run could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RouteError {
    #[error("setting {name} = {value}: {reason}")]
    BadSetting {
        name: String,
        value: f64,
        reason: &'static str,
    },
    #[error("solver: {0}")]
    Solver(#[from] SimError),
}

/// The obstacle of a segment's contact shape, in the segment frame.
pub(super) fn shape_obstacle(
    name: String,
    body: BodyHandle,
    s: &crate::geom::ContactShape,
    mu: f64,
) -> Obstacle {
    let c = v3(s.centre_mm);
    let r = quat(s.orientation_wxyz);
    let shape = match s.kind {
        ShapeKind::Ellipsoid { semi_axes_mm } => ObstacleShape::Ellipsoid {
            centre_mm: c,
            rotation: r,
            semi_axes_mm: v3(semi_axes_mm),
        },
        ShapeKind::Capsule {
            half_length_mm,
            radius_mm,
        } => {
            let a = r.transform_vector(&V3::z()) * half_length_mm;
            ObstacleShape::Capsule {
                p0_mm: c - a,
                p1_mm: c + a,
                radius_mm,
            }
        }
    };
    Obstacle {
        name,
        body,
        shape,
        friction: mu,
        zone: None,
    }
}

/// The shapes webbing meets on segment `id`: its contact shapes and, on the abdomen, two
/// ellipsoids closing the creases where its ellipsoid only touches the pelvis's below and
/// the chest's above (a node-based belt slid through those slits in the crash, over the
/// pelvis and off the occupant). Each sits at one end of the abdomen's ellipsoid along its
/// z axis, its semi-axes the abdomen's times `fill`: webbing pressing them loads the
/// abdomen (a submarining lap belt) or the chest's lower edge, as on a continuous trunk.
pub(super) fn belt_shapes(
    model: &OccupantModel,
    id: SegmentId,
    fill: [f64; 3],
) -> Vec<crate::geom::ContactShape> {
    let mut shapes = model.segments[id.index()].shapes.clone();
    if id == SegmentId::Abdomen
        && let Some(a) = shapes.first().cloned()
        && let ShapeKind::Ellipsoid { semi_axes_mm } = a.kind
    {
        let axis = quat(a.orientation_wxyz).transform_vector(&V3::z()) * semi_axes_mm[2];
        for sign in [-1.0, 1.0] {
            let c = v3(a.centre_mm) + axis * sign;
            shapes.push(crate::geom::ContactShape {
                centre_mm: arr3(&c),
                kind: ShapeKind::Ellipsoid {
                    semi_axes_mm: [0, 1, 2].map(|k| semi_axes_mm[k] * fill[k]),
                },
                ..a.clone()
            });
        }
    }
    shapes
}

/// The booster's cushion top as thin polygon obstacles on `body` (booster built frame):
/// thin, as the guides' rings sit at the cushion's edges at or under its top surface, and
/// webbing leaving a ring must not be thrown out of the foam.
pub(super) fn cushion_top_obstacles(
    booster: &Booster,
    bench: &Bench,
    body: BodyHandle,
    mu: f64,
) -> Vec<Obstacle> {
    seat_faces(booster, &bench.seat(), 1.0)
        .into_iter()
        .filter(|f| f.kind == FaceKind::BoosterCushionTop)
        .map(|f| Obstacle {
            name: f.name.clone(),
            body,
            shape: ObstacleShape::Polygon {
                vertices_mm: f.vertices.clone(),
                depth_mm: 3.0,
            },
            friction: mu,
            zone: None,
        })
        .collect()
}

/// The seatbacks the webbing rests against as polygon obstacles: the bench back (on
/// `ground`) and a full booster's seatback front (on `booster_body`, built frame), `depth_mm`
/// deep so webbing drawn toward a D-ring behind the seat stays in front of them.
pub(super) fn seatback_obstacles(
    booster: &Booster,
    bench: &Bench,
    booster_body: BodyHandle,
    ground: BodyHandle,
    depth_mm: f64,
    mu: f64,
) -> Vec<Obstacle> {
    seat_faces(booster, &bench.seat(), 1.0)
        .into_iter()
        .filter(|f| matches!(f.kind, FaceKind::BenchBack | FaceKind::BoosterSeatbackFront))
        .map(|f| Obstacle {
            name: f.name.clone(),
            body: if f.kind.on_booster() {
                booster_body
            } else {
                ground
            },
            shape: ObstacleShape::Polygon {
                vertices_mm: f.vertices.clone(),
                depth_mm,
            },
            friction: mu,
            zone: None,
        })
        .collect()
}

/// A wide lap guide's channel walls as polygon obstacles on `body`, each facing into the
/// channel.
pub(super) fn wide_guide_walls(
    part: &crate::booster::WideGuidePart,
    body: BodyHandle,
    mu: f64,
) -> Vec<Obstacle> {
    let c = v3(part.centre_mm);
    part.quads
        .iter()
        .enumerate()
        .map(|(qi, q)| {
            let mut v: Vec<V3> = q.iter().map(|&i| v3(part.nodes_mm[i as usize])).collect();
            let n = (v[1] - v[0]).cross(&(v[2] - v[0]));
            let mid = v.iter().sum::<V3>() / 4.0;
            if n.dot(&(c - mid)) < 0.0 {
                v.reverse();
            }
            Obstacle {
                name: format!("{:?}-wall-{}", part.name, qi + 1).to_lowercase(),
                body,
                shape: ObstacleShape::Polygon {
                    vertices_mm: v,
                    depth_mm: 5.0,
                },
                friction: mu,
                zone: None,
            }
        })
        .collect()
}

/// Routes the belt of one design and lap-anchor pair. A solver failure is an error naming
/// the time and the part (the stage records it as the variant's rejection).
pub fn route(
    model: &OccupantModel,
    settled: &Settled,
    booster: &Booster,
    bench: &Bench,
    anchors: &AnchorPair,
    s: &RouteSettings,
) -> Result<Routed, RouteError> {
    s.validate()
        .map_err(|(name, value, reason)| RouteError::BadSetting {
            name,
            value,
            reason,
        })?;
    let mut w = World::new();
    let ground = w.add_body(RigidBody::fixed("bench", V3::zeros(), Q::identity()));
    let bt = &settled.booster_transform;
    let (b_origin, b_rot) = (v3(bt.translation_mm), quat(bt.rotation_wxyz));
    let booster_h = w.add_body(RigidBody::fixed("booster", b_origin, b_rot));
    let to_world = |p: V3| b_origin + b_rot.transform_vector(&p);
    let to_booster = |p: V3| b_rot.inverse_transform_vector(&(p - b_origin));
    let occ_off = v3(s.occupant_offset_mm);
    let surface = booster_h;

    let mut obstacles = Vec::new();
    let mut obstacle_segment = Vec::new();
    for id in ROUTING_SEGMENTS {
        let pose = &settled.poses[id.index()];
        let h = w.add_body(RigidBody::fixed(
            format!("{id:?}").to_lowercase(),
            v3(pose.position_mm),
            quat(pose.orientation_wxyz),
        ));
        for (k, shape) in belt_shapes(model, id, s.crease_fill).iter().enumerate() {
            obstacle_segment.push(Some(id));
            obstacles.push(shape_obstacle(
                format!("{id:?}-{k}").to_lowercase(),
                h,
                shape,
                s.friction_occupant,
            ));
        }
    }
    // booster cushion top
    for o in cushion_top_obstacles(booster, bench, surface, s.friction_booster) {
        obstacle_segment.push(None);
        obstacles.push(o);
    }
    // wide lap guide channels (fixed with the booster): each wall faces into the channel
    let mut wide = Vec::new();
    for part in &booster.guides.wide_parts {
        let first = obstacles.len();
        for o in wide_guide_walls(part, booster_h, s.friction_booster) {
            obstacle_segment.push(None);
            obstacles.push(o);
        }
        let c = v3(part.centre_mm);
        wide.push((part.name, first..obstacles.len(), part.nodes_mm.clone(), c));
    }

    // anchors on the bench
    let (lap_h, dring_h) = (ground, ground);
    let dring_final = v3(bench.shoulder_anchor_mm);
    let outboard = v3(anchors.outboard_mm);
    let inboard = v3(anchors.inboard_mm);

    // points, outboard lap anchor first
    let mut points = vec![BeltPoint::new(
        "lap-anchor",
        PointKind::Anchor,
        lap_h,
        outboard,
    )];
    let mut held = vec![("bench", None)];
    let ring = |name: GuideName| booster.guides.sliprings.iter().find(|r| r.name == name);
    let guide_point = |r: &crate::booster::Slipring,
                       base_default: V3|
     -> (BeltPoint, (&'static str, Option<V3>)) {
        let kind = PointKind::Slipring {
            friction: s.friction_guides,
        };
        let name = format!("{:?}", r.name);
        match &r.attachment {
            Attachment::Strap {
                length_mm,
                node_ids,
                ..
            } => {
                let base = centroid(booster, node_ids).unwrap_or(base_default);
                (
                    BeltPoint::new(name, kind, booster_h, base).on_strap(*length_mm),
                    ("strap", Some(base)),
                )
            }
            _ => (
                BeltPoint::new(name, kind, booster_h, v3(r.point_mm)),
                ("booster", None),
            ),
        }
    };
    let seatpan_z = v3(booster.profile.seatpan_frame.z_axis);
    let mut via: Vec<Vec<V3>> = Vec::new();
    if !wide.is_empty() {
        // stock lap belt threaded along Y through the open lateral ends of WC2 (left) then
        // WC1 (right), at each channel's centre
        let mut v: Vec<(GuideName, V3, f64)> = wide
            .iter()
            .map(|w| {
                let half = 0.5 * (v3(w.2[4]) - v3(w.2[0])).norm() + 10.0;
                (w.0, to_world(w.3), half)
            })
            .collect();
        v.sort_by_key(|(n, ..)| std::cmp::Reverse(*n));
        let mut thread = Vec::new();
        for (_, c, half) in v {
            let out = V3::new(0.0, c.y.signum() * half, 0.0);
            if c.y < 0.0 {
                thread.extend([c + out, c]);
            } else {
                thread.extend([c, c + out]);
            }
        }
        via.push(thread);
    } else {
        for name in [GuideName::SR5, GuideName::SR4] {
            if let Some(r) = ring(name) {
                let (p, h) = guide_point(r, v3(r.point_mm) - seatpan_z * attachment_strap(r));
                points.push(p);
                held.push(h);
                via.push(Vec::new());
            }
        }
    }
    // the buckle on its rigid stalk from the inboard anchor: where the bench puts it for the
    // forward anchors, moved with this variant's inboard anchor
    let buckle = inboard + v3(bench.buckle_mm) - v3(bench.lap_anchors_forward.inboard_mm);
    points.push(BeltPoint::new(
        "SR3",
        PointKind::Slipring {
            friction: s.friction_buckle,
        },
        lap_h,
        buckle,
    ));
    held.push(("bench", None));
    via.push(Vec::new());
    if let Some(r) = ring(GuideName::SR2) {
        let (p, h) = guide_point(r, v3(r.point_mm));
        points.push(p);
        held.push(h);
        via.push(Vec::new());
    }
    // SR1 at the settled shoulder
    let clavicle = settled
        .landmark(crate::occupant::LandmarkId::MidClavicleL)
        .unwrap_or_default();
    if let Some(r) = ring(GuideName::SR1) {
        let sb = &booster.profile.seatback_frame;
        let (o, a) = (v3(sb.origin_mm), v3(sb.x_axis));
        let nominal = v3(r.point_mm);
        let h_now = (nominal - o).dot(&a);
        let h_want = (to_booster(clavicle) - o).dot(&a) + s.sr1_above_shoulder_mm;
        let target = nominal + a * (h_want - h_now);
        let kind = PointKind::Slipring {
            friction: s.friction_guides,
        };
        match &r.attachment {
            Attachment::Strap { node_ids, .. } => {
                let rear = booster.profile.cushion_bottom_rear_mm;
                let base =
                    centroid(booster, node_ids).unwrap_or(V3::new(rear[0], target.y, rear[1]));
                points.push(
                    BeltPoint::new("SR1", kind, booster_h, base).on_strap((target - base).norm()),
                );
                held.push(("strap", Some(base)));
            }
            _ => {
                points.push(BeltPoint::new("SR1", kind, booster_h, target));
                held.push(("booster", None));
            }
        }
        via.push(Vec::new());
    }
    points.push(BeltPoint::new(
        "d-ring",
        PointKind::Slipring {
            friction: s.friction_d_ring,
        },
        dring_h,
        dring_final,
    ));
    held.push(("bench", None));
    via.push(Vec::new());
    points.push(BeltPoint::new(
        "retractor",
        PointKind::Retractor {
            spool_force_kn: s.tightening_force_kn,
            lock_payout_mm: None,
        },
        ground,
        v3(bench.retractor.location_mm),
    ));
    held.push(("bench", None));
    let params = BeltParams {
        law: WebbingLaw::Linear {
            ea_kn: s.webbing_ea_kn,
        },
        backbone: None,
        mass_per_length_kg_per_mm: s.webbing_mass_kg_per_mm,
        mass_scale: s.mass_scale,
        element_length_mm: s.element_length_mm,
        damping_ratio: s.element_damping_ratio,
        mass_damping_per_ms: s.mass_damping_per_ms,
        mass_damping_along: s.mass_damping_along,
        contact_stiffness_kn_per_mm: s.contact_stiffness_kn_per_mm,
        contact_damping_ratio: s.contact_damping_ratio,
        contact_radius_mm: 0.5 * s.webbing_thickness_mm,
        strap_speed_mm_per_ms: s.strap_speed_mm_per_ms,
    };
    let mut belt = Belt::new("belt", params, points, &via, obstacles, &w.bodies)?;
    // Table A4 steps 4-7: the occupant returning into the stock belt from its offset
    // carries the webbing with it; its kinematic image is each node swept out of the
    // surfaces along the return direction
    let clearance = 0.5 * s.webbing_thickness_mm + 0.2;
    let mut frames = vec![RouteFrame {
        time_ms: 0.0,
        occupant_offset_mm: arr3(&occ_off),
        belt_mm: belt.path().iter().map(arr3).collect(),
    }];
    // the stock shoulder belt lies in front of the torso (paper Appendix F: the torso is
    // pushed into the belt from behind): from the buckle to the upper shoulder guide (or
    // the D-ring), webbing that has the torso, neck or head ahead of it starts beyond their
    // front, along the chest's forward direction (T4 to the sternum)
    // obstacle masks: the shapes of these segments
    let on = |segs: &'static [SegmentId]| {
        let obstacle_segment = &obstacle_segment;
        move |i: usize| obstacle_segment[i].is_some_and(|id| segs.contains(&id))
    };
    let sr3 = belt.points.iter().position(|p| p.name == "SR3");
    let last_shoulder = belt
        .points
        .iter()
        .position(|p| p.name == "SR1")
        .or_else(|| belt.points.iter().position(|p| p.name == "d-ring"));
    let forward = match (
        settled.landmark(crate::occupant::LandmarkId::T4),
        settled.landmark(crate::occupant::LandmarkId::Sternum),
    ) {
        (Some(t4), Some(st)) => (st - t4).try_normalize(1e-9),
        _ => None,
    };
    if let (Some(a), Some(b), Some(fwd)) = (sr3, last_shoulder, forward) {
        use SegmentId::*;
        let torso = on(&[Pelvis, Abdomen, UpperTorso, Neck, Head]);
        belt.sweep_past(
            &w.bodies,
            a..b,
            torso,
            |_| false,
            fwd,
            clearance,
            s.torso_depth_reach_mm,
        );
    }
    let channels: Vec<Vec<[f64; 3]>> = wide.iter().map(|w| w.2.clone()).collect();
    let in_a_channel = |x: &V3| channels.iter().any(|c| in_channel(&to_booster(*x), c));
    // the stock lap belt crosses the lap in front of the pelvis: webbing between the lap
    // guides that has the pelvis or the abdomen ahead of it (a guide or a wide guide's
    // channel set behind the hip joint puts the straight stock line behind them) starts
    // beyond their front, forward (-X); webbing in a channel stays in it
    if let Some(a) = sr3 {
        let trunk = on(&[SegmentId::Pelvis, SegmentId::Abdomen]);
        belt.sweep_past(
            &w.bodies,
            0..a,
            trunk,
            in_a_channel,
            -V3::x(),
            clearance,
            s.torso_depth_reach_mm,
        );
    }
    let dir = (-occ_off).try_normalize(1e-9).unwrap_or(V3::z());
    // the stock belt taut over what the returning occupant carries (webbing between the
    // thighs bridges them; webbing threaded through a wide guide's channel stays in it),
    // swept out of the surfaces and remeshed; then the buckle-side arm returns last (Table
    // A4 step 8) and pushes the webbing in its way toward the centre and down
    let arm = on(&[SegmentId::UpperArmR, SegmentId::LowerArmR]);
    let spans = belt.spans.len();
    let reach = occ_off.norm() + 200.0;
    // the lap belt over the thighs along the cushion's normal, so it lies where the lap
    // guides put it fore and aft (the pelvis sweeps it up its front only as far as the
    // guides' height lets it: a lower guide, a lower belt); the shoulder belt along the
    // occupant's return
    let lap_dir = b_rot.transform_vector(&seatpan_z);
    let first_shoulder = sr3.unwrap_or(0);
    let seat = on(&[SegmentId::ThighL, SegmentId::ThighR]);
    belt.drape(
        &w.bodies,
        0..first_shoulder,
        seat,
        in_a_channel,
        lap_dir,
        clearance,
        reach,
    );
    belt.drape(
        &w.bodies,
        first_shoulder..spans,
        |i| !arm(i),
        in_a_channel,
        dir,
        clearance,
        reach,
    );
    belt.sweep_out(&w.bodies, |i| !arm(i), dir, clearance, reach);
    let arm_return = (-v3(s.arm_offset_mm))
        .try_normalize(1e-9)
        .unwrap_or(-V3::z());
    belt.sweep_out(&w.bodies, arm, arm_return, clearance, reach);
    belt.pretension(s.stock_tension_kn);
    w.add_belt(belt);

    // tighten: the retractor takes the slack up through the guides, the webbing slides
    // to its natural path; run until at rest or the time is up
    let p = IntegrationParameters {
        end_time_ms: s.routing_ms,
        dt_safety: s.dt_safety,
        gravity_mm_ms2: V3::new(0.0, 0.0, -9.81e-3),
        history_interval_ms: s.routing_ms / 4.0,
        // at rest: the webbing's physical kinetic energy (the scaled one over mass_scale)
        rest_kinetic_energy_j: s.rest_kinetic_energy_mj * 1e-3 * s.mass_scale,
        energy_growth_tolerance: s.energy_growth_tolerance,
        ..IntegrationParameters::default()
    };
    let mut observe = |w: &World| {
        if frames.last().is_some_and(|f| f.time_ms >= w.time_ms) {
            return;
        }
        frames.push(RouteFrame {
            time_ms: w.time_ms,
            occupant_offset_mm: [0.0; 3],
            belt_mm: w.belts[0].path().iter().map(arr3).collect(),
        });
    };
    let tighten = w.run(&p, &mut observe)?;
    // hold: the bench retractor's own pull, the webbing relaxed to rest where friction
    // holds it
    if let Some(PointKind::Retractor { spool_force_kn, .. }) =
        w.belts[0].points.last_mut().map(|p| &mut p.kind)
    {
        *spool_force_kn = bench.retractor.force_kn;
    }
    w.belts[0].params.mass_damping_per_ms = s.hold_damping_per_ms;
    w.belts[0].params.mass_damping_along = 1.0;
    let hold = IntegrationParameters {
        end_time_ms: s.routing_ms + s.hold_ms,
        history_interval_ms: s.hold_ms.max(1e-3),
        stop_at_rest_after_ms: Some(s.rest_window_ms),
        ..p.clone()
    };
    let run = w.run(&hold, &mut observe)?;
    let residual_ke_mj = w.kinetic_energy_j() * 1e3 / s.mass_scale;

    let belt = &mut w.belts[0];
    let contacts: Vec<Vec<Option<(usize, f64)>>> =
        belt.spans.iter().map(|sp| sp.contact.clone()).collect();
    let tensions: Vec<Vec<f64>> = belt.spans.iter().map(|sp| sp.tension.clone()).collect();
    let raw_paths: Vec<Vec<V3>> = (0..belt.spans.len()).map(|k| belt.span_path(k)).collect();
    belt.smooth();
    let belt = &w.belts[0];
    let routed_points: Vec<RoutedPoint> = belt
        .points
        .iter()
        .zip(&held)
        .map(|(pt, (by, base))| RoutedPoint {
            name: pt.name.clone(),
            kind: match pt.kind {
                PointKind::Anchor => "anchor",
                PointKind::Slipring { .. } => "slipring",
                PointKind::Retractor { .. } => "retractor",
            }
            .into(),
            held_by: (*by).into(),
            position_mm: arr3(&pt.position_mm),
            base_mm: base.map(|b| arr3(&b)),
            strap_mm: pt.strap_mm,
            friction: pt.friction(),
            wrap_deg: pt.wrap_rad.to_degrees(),
        })
        .collect();
    let spans: Vec<RoutedSpan> = (0..belt.spans.len())
        .map(|k| {
            let t = &tensions[k];
            RoutedSpan {
                from: belt.points[k].name.clone(),
                to: belt.points[k + 1].name.clone(),
                path_mm: belt.span_path(k).iter().map(arr3).collect(),
                webbing_mm: belt.spans[k].webbing_mm(),
                tension_kn: t.iter().sum::<f64>() / t.len().max(1) as f64,
                max_tension_kn: t.iter().copied().fold(0.0, f64::max),
            }
        })
        .collect();
    let mut sliprings: Vec<String> = belt
        .points
        .iter()
        .filter(|p| p.name.starts_with("SR"))
        .map(|p| p.name.clone())
        .collect();
    for (name, _, nodes, _) in &wide {
        let inside = raw_paths
            .iter()
            .flatten()
            .any(|x| in_channel(&to_booster(*x), nodes));
        if inside {
            sliprings.push(format!("{name:?}"));
        }
    }
    sliprings.sort();
    let retractor = belt.points.last().expect("retractor");
    let (fit, mut flags) = measure(
        model,
        settled,
        &routed_points,
        &spans,
        &raw_paths,
        &contacts,
        &obstacle_segment,
        &wide.iter().flat_map(|w| w.1.clone()).collect::<Vec<_>>(),
        s,
    );
    for (name, ..) in &wide {
        if !sliprings.contains(&format!("{name:?}")) {
            flags.push(BeltFlag::OutOfWideGuide);
        }
    }
    if residual_ke_mj > s.rest_kinetic_energy_mj {
        flags.push(BeltFlag::NotAtRest);
    }
    flags.sort();
    flags.dedup();
    Ok(Routed {
        lap_anchor: s.lap_anchor.name().into(),
        points: routed_points,
        webbing_mm: belt.webbing_mm(),
        retractor_payout_mm: retractor.payout_mm,
        pretension_kn: retractor.force_kn.norm(),
        spans,
        sliprings,
        fit,
        flags,
        residual_ke_mj,
        dt_ms: run.dt_ms,
        steps: tighten.steps + run.steps,
        dt_limited_by: run.stable.limited_by,
        frames,
        crease_fill: s.crease_fill,
    })
}

/// Length of a ring's strap (0 when rigid).
fn attachment_strap(r: &crate::booster::Slipring) -> f64 {
    match r.attachment {
        Attachment::Strap { length_mm, .. } => length_mm,
        _ => 0.0,
    }
}

/// Centroid of booster mesh nodes by id (built frame), if any: the nodes a guide is tied
/// to, kept in `Booster::guide_nodes`.
fn centroid(b: &Booster, ids: &[u32]) -> Option<V3> {
    if ids.is_empty() {
        return None;
    }
    let mut sum = V3::zeros();
    let mut n = 0.0;
    for id in ids {
        let k = b.guide_nodes.binary_search_by_key(id, |nd| nd.id).ok()?;
        sum += v3(b.guide_nodes[k].xyz_mm);
        n += 1.0;
    }
    Some(sum / n)
}

/// True if a point (booster frame) lies in the box a wide guide's channel spans.
fn in_channel(p: &V3, nodes: &[[f64; 3]]) -> bool {
    if nodes.len() < 8 {
        return false;
    }
    let n = |i: usize| v3(nodes[i]);
    let corner = n(2);
    let axes = [n(0) - n(1), n(1) - n(2), n(4) - n(0)];
    let d = p - corner;
    let along_first = (p - n(1)).dot(&axes[0]) / axes[0].norm_squared();
    let b = d.dot(&axes[1]) / axes[1].norm_squared();
    let c = (p - n(0)).dot(&axes[2]) / axes[2].norm_squared();
    (0.0..=1.0).contains(&along_first) && (0.0..=1.0).contains(&b) && (0.0..=1.0).contains(&c)
}
