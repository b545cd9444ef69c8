//! Pipeline step 4, settling: the positioned occupant and the booster under gravity on the
//! bench (paper, "Settling Simulation"; Table A3 constraints), run on the embedded solver
//! until the end time, then measured: settled poses, contact forces per pair, residual
//! kinetic energy, when it came to rest, how far pelvis and booster sank, how much of the
//! weight the bench and fixture carry, and the paper's irregularity flags.

use serde::{Deserialize, Serialize};

use crate::booster::{BenchSeat, Booster};
use crate::geom::inertia_from_second_moment;
use crate::geom::na::{Q, V3, quat_arr, v3};
use crate::occupant::landmarks::LandmarkId;
use crate::occupant::position::RigidTransform;
use crate::occupant::{LandmarkPoint, OccupantModel, Placement, Pose, SeatGeometry, SegmentId};
use crate::scene::occupant_bodies::{OCCUPANT_GROUP, OccupantBodies, add_occupant};
use crate::scene::pelvis_seating::{Seating, seat_pelvis};
use crate::scene::seat_faces::{FaceKind, SeatFace, booster_nodes, seat_faces};
use crate::scene::settle_settings::{FrictionSettings, SettleSettings};
use crate::sim::{
    BodyHandle, Collider, ColliderShape, Friction, IntegrationParameters, Joint, MassProperties,
    Penalty, RevoluteJoint, RigidBody, RotationalSpring, SimError, World,
};
use nalgebra::Matrix3;

/// Collider group bit of the booster's contact nodes.
pub const BOOSTER_GROUP: u32 = 2;

/// An irregularity of a settling run (the paper's "potential issues", plus ours).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SettleFlag {
    /// Kinetic energy still above the rest threshold at the end.
    NotSettled,
    /// The booster moved out from under the occupant (paper).
    BoosterSlidOut,
    /// The buttocks carry no load on the booster cushion at the end.
    PelvisNotSeated,
    /// The seating step needed more hip flexion than allowed.
    HipFlexionCapped,
}

impl SettleFlag {
    /// Kebab-case name (table and flags column).
    pub fn name(self) -> &'static str {
        match self {
            SettleFlag::NotSettled => "not-settled",
            SettleFlag::BoosterSlidOut => "booster-slid-out",
            SettleFlag::PelvisNotSeated => "pelvis-not-seated",
            SettleFlag::HipFlexionCapped => "hip-flexion-capped",
        }
    }
}

/// Force of one collider on one face at the end (kN on the collider, global).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactForce {
    pub collider: String,
    pub face: String,
    pub face_kind: FaceKind,
    pub force_kn: [f64; 3],
    pub normal_kn: f64,
    pub depth_mm: f64,
    pub strain: f64,
    pub peak_depth_mm: f64,
}

/// The settled state and what it came to.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Settled {
    /// Occupant segment poses at the start of the run (after seating) and at the end.
    pub initial_poses: Vec<Pose>,
    pub poses: Vec<Pose>,
    /// Landmarks at the end.
    pub landmarks: Vec<LandmarkPoint>,
    /// Booster motion: initial (built) pose to settled pose.
    pub booster_transform: RigidTransform,
    /// Booster mass properties used (kg; COM mm; inertia about COM kg mm^2).
    pub booster_mass_kg: f64,
    pub booster_com_mm: [f64; 3],
    pub booster_inertia_kg_mm2: [[f64; 3]; 3],
    /// The seating step before the run.
    pub seating: Seating,
    /// Every contact carrying load at the end.
    pub contacts: Vec<ContactForce>,
    /// Residual kinetic energy (mJ) and the time after which it stayed below the threshold.
    pub residual_ke_mj: f64,
    pub settle_time_ms: Option<f64>,
    /// H-point drop (mm) over the run, and settled H-point height above the bench bight (mm).
    pub pelvis_sink_mm: f64,
    pub h_point_z_mm: f64,
    /// Booster bight drop (mm) over the run.
    pub booster_sink_mm: f64,
    /// Vertical force on bench and fixture over the weight of occupant and booster, mean
    /// over the last `force_window_ms` (filters the residual vibration).
    pub vertical_force_ratio: f64,
    /// Vertical force of the Table A3 point constraints over the same weight (same mean).
    pub constraint_force_ratio: f64,
    /// Vertical force of the z mass damping over the same weight (same mean): the share of
    /// parts still creeping; the three ratios sum to 1 when accelerations have died out.
    pub damping_force_ratio: f64,
    /// PSIS midpoint travel along the seatback normal (mm): the slouch gap change.
    pub psis_gap_change_mm: f64,
    /// Flags (empty: settled cleanly).
    pub flags: Vec<SettleFlag>,
    /// Solver time step (ms), steps and what limits the step.
    pub dt_ms: f64,
    pub steps: u64,
    pub dt_limited_by: String,
    /// `[t ms, kinetic energy mJ, H-point z mm, booster bight z mm]` every history interval.
    pub history: Vec<[f64; 4]>,
    /// The settings of the run: the seat's contact laws and the occupant's joint penalties
    /// that later steps (the crash) rebuild the same scene with.
    pub settings: SettleSettings,
}

impl Settled {
    /// A landmark's settled global position (mm), if the model has it.
    pub fn landmark(&self, id: LandmarkId) -> Option<V3> {
        self.landmarks
            .iter()
            .find(|l| l.id == id)
            .map(|l| v3(l.position_mm))
    }
}

/// Why settling could not run or finish.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SettleError {
    #[error("settle setting {name} = {value}: {reason}")]
    BadSetting {
        name: String,
        value: f64,
        reason: &'static str,
    },
    #[error("{0}")]
    Solver(#[from] SimError),
}

fn friction(f: &FrictionSettings, s: &SettleSettings) -> Friction {
    Friction {
        static_coef: f.static_coef,
        dynamic_coef: f.dynamic_coef,
        tangential_stiffness_ratio: s.tangential_stiffness_ratio,
    }
}

/// The booster's mass properties from its hexahedral mesh's volume moments, scaled to its
/// mass.
fn booster_mass(booster: &Booster) -> MassProperties {
    let m = &booster.moments;
    let second = Matrix3::from_fn(|r, c| m.second_moment_mm5[r][c]);
    let density = booster.mass_kg / m.volume_mm3;
    MassProperties {
        mass_kg: booster.mass_kg,
        com_local_mm: v3(m.centroid_mm),
        inertia_kg_mm2: inertia_from_second_moment(&second, density),
    }
}

/// The world of a settling run, with the handles the measurements need.
pub struct SettleScene {
    pub world: World,
    pub occupant: OccupantBodies,
    pub booster: BodyHandle,
    pub ground: BodyHandle,
    pub fixture: Option<BodyHandle>,
    pub faces: Vec<SeatFace>,
    /// Kind of each world face, indexed like `world.faces`.
    pub face_kinds: Vec<FaceKind>,
    pub seating: Seating,
    pub initial_poses: Vec<Pose>,
    pub seatback_axis: V3,
}

/// Build the settling world: bench (fixed), booster (free on the foam, or on its ISOFIX
/// hinge), occupant at the placement after the seating step.
pub fn settle_scene(
    model: &OccupantModel,
    placement: &Placement,
    seat: &SeatGeometry,
    booster: &Booster,
    bench: &BenchSeat,
    s: &SettleSettings,
) -> Result<SettleScene, SettleError> {
    s.validate()
        .map_err(|(name, value, reason)| SettleError::BadSetting {
            name,
            value,
            reason,
        })?;
    let a = seat.seatback_frame.axis_xz;
    let seatback_axis = V3::new(a[0], 0.0, a[1]).normalize();
    let mut sw = seat_world(booster, bench, s);
    let (poses, seating) = seat_pelvis(model, &placement.state.poses, &sw.faces, seatback_axis, s);
    let occupant = add_occupant(&mut sw.world, model, &poses, seatback_axis, s);
    Ok(SettleScene {
        world: sw.world,
        occupant,
        booster: sw.booster,
        ground: sw.ground,
        fixture: sw.fixture,
        faces: sw.faces,
        face_kinds: sw.face_kinds,
        seating,
        initial_poses: poses,
        seatback_axis,
    })
}

/// The bench and the booster in a world, without the occupant.
pub struct SeatWorld {
    pub world: World,
    pub booster: BodyHandle,
    pub ground: BodyHandle,
    pub fixture: Option<BodyHandle>,
    pub faces: Vec<SeatFace>,
    /// Kind of each world face, indexed like `world.faces`.
    pub face_kinds: Vec<FaceKind>,
}

/// Bench (fixed) and booster (free on the foam, or on its ISOFIX hinge) at its built pose,
/// with the seat faces the occupant and the booster press into and the booster's contact
/// nodes.
pub fn seat_world(booster: &Booster, bench: &BenchSeat, s: &SettleSettings) -> SeatWorld {
    let faces = seat_faces(booster, bench, s.wall_thickness_mm);
    let mut world = World::new();
    let ground = world.add_body(RigidBody::fixed("bench", V3::zeros(), Q::identity()));
    let bmass = booster_mass(booster);
    let booster_h = world.add_body(RigidBody::new("booster", bmass, V3::zeros(), Q::identity()));
    let fixture = booster.isofix.as_ref().map(|iso| {
        let axis = v3(iso.axis_point_mm);
        let dir = v3(iso.axis_dir).normalize();
        let frame = Q::rotation_between(&V3::y(), &dir).unwrap_or_else(Q::identity);
        let fx = world.add_body(RigidBody::fixed("isofix-fixture", axis, Q::identity()));
        world.add_joint(
            "isofix",
            Joint::Revolute(RevoluteJoint {
                body1: fx,
                body2: booster_h,
                anchor1_mm: V3::zeros(),
                anchor2_mm: axis,
                frame1: frame,
                frame2: frame,
                penalty: Penalty {
                    stiffness_kn_per_mm: s.joint_penalty_kn_per_mm,
                    damping_kn_ms_per_mm: s.joint_penalty_damping_kn_ms_per_mm,
                },
                hinge: RotationalSpring::free(),
                lock_stiffness: s.revolute_lock_knmm_per_rad,
                lock_damping: s.revolute_lock_damping_knmm_ms_per_rad,
            }),
        );
        fx
    });
    let occ_friction_booster = friction(&s.occupant_on_booster, s);
    let occ_friction_bench = friction(&s.occupant_on_bench, s);
    let booster_friction_bench = friction(&s.booster_on_bench, s);
    let mut face_kinds = Vec::new();
    for f in &faces {
        face_kinds.push(f.kind);
        if f.kind.on_booster() {
            world.add_face(f.to_sim(
                booster_h,
                occ_friction_booster,
                s.contact_damping_ratio,
                OCCUPANT_GROUP,
            ));
        } else {
            world.add_face(f.to_sim(
                ground,
                occ_friction_bench,
                s.contact_damping_ratio,
                OCCUPANT_GROUP,
            ));
            let mut fb = f.to_sim(
                ground,
                booster_friction_bench,
                s.contact_damping_ratio,
                BOOSTER_GROUP,
            );
            fb.name = format!("{}-under-booster", f.name);
            world.add_face(fb);
            face_kinds.push(f.kind);
        }
    }
    for (name, points, areas) in booster_nodes(booster, s.booster_node_spacing_mm) {
        world.add_collider(Collider {
            name: name.into(),
            body: booster_h,
            shape: ColliderShape::Nodes {
                points_mm: points,
                areas_mm2: areas,
            },
            soft_layer: None,
            groups: BOOSTER_GROUP,
        });
    }
    SeatWorld {
        world,
        booster: booster_h,
        ground,
        fixture,
        faces,
        face_kinds,
    }
}

/// Vertical force (kN) the bench and the fixture carry, the Table A3 point constraints, and
/// the z mass damping (what carries the weight of parts still creeping).
fn vertical_support(w: &World, ground: BodyHandle, fixture: Option<BodyHandle>) -> (f64, f64, f64) {
    let mut support = -w.last_force_kn[ground.index()].z;
    if let Some(fx) = fixture {
        support -= w.last_force_kn[fx.index()].z;
    }
    let constraint = w
        .joints
        .iter()
        .filter(|e| matches!(e.joint, Joint::AxisLock(_)))
        .map(|e| e.last_force_kn.z)
        .sum();
    let damping: f64 = w
        .bodies
        .iter()
        .filter(|(_, b)| b.is_dynamic())
        .map(|(_, b)| -b.mass_damping_per_ms.z * b.mass.mass_kg * b.velocity.z)
        .sum();
    (support, constraint, damping)
}

fn h_point(model: &OccupantModel, poses: &[Pose]) -> V3 {
    let lm = model.landmark_points(poses);
    let get = |id| {
        v3(lm
            .iter()
            .find(|l| l.id == id)
            .expect("landmark")
            .position_mm)
    };
    (get(LandmarkId::HPointL) + get(LandmarkId::HPointR)) / 2.0
}

fn psis_mid(model: &OccupantModel, poses: &[Pose]) -> V3 {
    let lm = model.landmark_points(poses);
    let get = |id| {
        v3(lm
            .iter()
            .find(|l| l.id == id)
            .expect("landmark")
            .position_mm)
    };
    (get(LandmarkId::PsisL) + get(LandmarkId::PsisR)) / 2.0
}

/// Settle one design: build the scene, run it, measure. A solver failure is an error
/// naming the time and the part (the stage records it as the design's rejection).
pub fn settle(
    model: &OccupantModel,
    placement: &Placement,
    seat: &SeatGeometry,
    booster: &Booster,
    bench: &BenchSeat,
    s: &SettleSettings,
) -> Result<Settled, SettleError> {
    let mut sc = settle_scene(model, placement, seat, booster, bench, s)?;
    let params = IntegrationParameters {
        end_time_ms: s.duration_ms,
        dt_ms: None,
        dt_safety: s.dt_safety,
        gravity_mm_ms2: V3::new(0.0, 0.0, -s.gravity_mm_per_ms2),
        energy_growth_tolerance: s.energy_growth_tolerance,
        energy_floor_j: IntegrationParameters::default().energy_floor_j,
        max_compression_fraction: s.max_compression_fraction,
        history_interval_ms: s.history_interval_ms,
        rest_kinetic_energy_j: s.rest_kinetic_energy_mj * 1e-3,
        stop_at_rest_after_ms: None,
        subcycle_belts: false,
        side_entry_strain: s.side_entry_strain,
    };
    let bight = V3::new(
        booster.profile.bight_mm[0],
        0.0,
        booster.profile.bight_mm[1],
    );
    let h0 = h_point(model, &sc.initial_poses);
    let psis0 = psis_mid(model, &sc.initial_poses);
    let mut history = Vec::new();
    let mut forces: Vec<[f64; 4]> = Vec::new(); // t, support, constraints, damping (kN)
    let occ = sc.occupant.clone();
    let bh = sc.booster;
    let (ground, fixture) = (sc.ground, sc.fixture);
    let summary = sc.world.run(&params, |w| {
        let poses = occ.poses(w);
        let h = h_point(model, &poses);
        history.push([
            w.time_ms,
            w.kinetic_energy_j() * 1e3,
            h.z,
            w.bodies[bh].world_point(&bight).z,
        ]);
        let (support, constraint, damping) = vertical_support(w, ground, fixture);
        forces.push([w.time_ms, support, constraint, damping]);
    })?;
    let w = &sc.world;
    let poses = sc.occupant.poses(w);
    let h1 = h_point(model, &poses);
    let psis1 = psis_mid(model, &poses);
    let b = &w.bodies[sc.booster];
    let occupant_mass: f64 = model.total_mass_kg();
    let weight = (occupant_mass + booster.mass_kg) * s.gravity_mm_per_ms2;
    let from = summary.end_time_ms - s.force_window_ms;
    let window: Vec<&[f64; 4]> = forces.iter().filter(|f| f[0] >= from).collect();
    let mean = |k: usize| window.iter().map(|f| f[k]).sum::<f64>() / window.len().max(1) as f64;
    let (support, constraint, damping) = (mean(1), mean(2), mean(3));
    let mut contacts = Vec::new();
    for p in &w.pairs {
        if p.active_points == 0 {
            continue;
        }
        let c = &w.colliders[p.collider];
        let f = &w.faces[p.face];
        contacts.push(ContactForce {
            collider: c.name.clone(),
            face: f.name.clone(),
            face_kind: sc.face_kinds[p.face],
            force_kn: [p.force_kn.x, p.force_kn.y, p.force_kn.z],
            normal_kn: p.normal_kn,
            depth_mm: p.max_depth_mm,
            strain: p.max_strain,
            peak_depth_mm: p.peak_depth_mm,
        });
    }
    let mut flags = Vec::new();
    if summary.rest_time_ms.is_none() {
        flags.push(SettleFlag::NotSettled);
    }
    let booster_shift = b.world_point(&bight) - bight;
    let pelvis_shift = h1 - h0;
    let end_x = booster.profile.seatpan_end_mm[0] + booster_shift.x;
    if (booster_shift.x - pelvis_shift.x).abs() > s.slide_out_mm || h1.x < end_x {
        flags.push(SettleFlag::BoosterSlidOut);
    }
    let pelvis_name = format!("{:?}", SegmentId::Pelvis);
    let seated = contacts.iter().any(|c| {
        c.collider == pelvis_name && c.face_kind == FaceKind::BoosterCushionTop && c.normal_kn > 0.0
    });
    if !seated {
        flags.push(SettleFlag::PelvisNotSeated);
    }
    if sc.seating.capped {
        flags.push(SettleFlag::HipFlexionCapped);
    }
    let normal = V3::new(sc.seatback_axis.z, 0.0, -sc.seatback_axis.x).normalize();
    let inertia = b.mass.inertia_kg_mm2;
    Ok(Settled {
        initial_poses: sc.initial_poses.clone(),
        landmarks: model.landmark_points(&poses),
        poses,
        booster_transform: RigidTransform {
            rotation_wxyz: quat_arr(&b.rotation),
            translation_mm: {
                let t = b.origin_mm();
                [t.x, t.y, t.z]
            },
        },
        booster_mass_kg: b.mass.mass_kg,
        booster_com_mm: {
            let c = b.mass.com_local_mm;
            [c.x, c.y, c.z]
        },
        booster_inertia_kg_mm2: std::array::from_fn(|r| std::array::from_fn(|c| inertia[(r, c)])),
        seating: sc.seating.clone(),
        contacts,
        residual_ke_mj: summary.final_kinetic_j * 1e3,
        settle_time_ms: summary.rest_time_ms,
        pelvis_sink_mm: h0.z - h1.z,
        h_point_z_mm: h1.z,
        booster_sink_mm: -booster_shift.z,
        vertical_force_ratio: support / weight,
        constraint_force_ratio: constraint / weight,
        damping_force_ratio: damping / weight,
        psis_gap_change_mm: (psis1 - psis0).dot(&normal).abs(),
        flags,
        dt_ms: summary.dt_ms,
        steps: summary.steps,
        dt_limited_by: summary.stable.limited_by,
        history,
        settings: s.clone(),
    })
}
