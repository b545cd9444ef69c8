//! Pipeline step 6, the frontal crash (paper: "Final Simulation"): the settled occupant,
//! booster and the routed belt start from their settled state with the settling
//! constraints released (Table A3's merges, PSIS, T1 and knee constraints gone: every
//! segment on its own joint, neutral at the settled posture); the sled pulse acts from 0 ms
//! as a body load in the bench's frame plus gravity, for 120 ms; the belt slides through
//! its sliprings with capstan friction, the retractor pays out at its spool force until it
//! locks, the chest yields under the shoulder belt. The run records time histories of the
//! metric landmarks at the stated rate, the belt's forces and the energies; the metrics
//! stage computes the injury and excursion values from them.
//!
//! Frame: the bench's (global X aft, Y right, Z up). The vehicle decelerates at `a(t)`
//! g toward +X (it was moving toward -X), so every mass carries the inertial load
//! `-a(t) g` along X (LS-DYNA `*LOAD_BODY_X`); accelerations an instrument on the occupant
//! reads are the frame's plus the relative ones (the `acc_*` channels are inertial).
//!
//! | channel | unit | what |
//! |---|---|---|
//! | `head_x/y/z`, `t1_x/z`, `hpoint_x/y/z` | mm | head CG, T1, mid H-point |
//! | `head_front_x` | mm | most forward point of the head's surface |
//! | `knee_l_x`, `knee_r_x` | mm | knee pivots |
//! | `head_v*`, `chest_v*`, `pelvis_v*` | mm/ms | velocities relative to the bench |
//! | `chest_deflection_mm` | mm | deepest shoulder-belt node in the chest zone |
//! | `lap_asis_l_mm`, `lap_asis_r_mm` | mm | lap belt centreline above each ASIS in the pelvis frame (NaN: not crossing) |
//! | `belt_kn:<from>-<to>` | kN | largest element tension of each belt span |
//! | `booster_x/z`, `booster_pitch_deg` | mm, deg | booster bight and pitch change |
//! | `torso_angle_deg` | deg | side-view angle of H-point to T1 from the vertical, forward positive |
//! | `kinetic_j`, `external_work_j` | J | kinetic energy, work of gravity, pulse and retractor |
//! | `shoulder_on_torso`, `lap_on_pelvis` | nodes | belt nodes touching the upper torso; the pelvis, abdomen or thighs |
//! | `retractor_payout_mm` | mm | webbing paid out of the retractor |
//! | `head_contact_kn` | kN | resultant contact force of the bench and the booster on the head (what a HIC spike struck) |
//! | `sled_g` | g | the pulse: the bench frame's deceleration |

use serde::{Deserialize, Serialize};

use super::crash_settings::CrashSettings;
use super::occupant_bodies::{OccupantBodies, add_segments};
use super::route::{
    ROUTING_SEGMENTS, Routed, RoutedPoint, belt_shapes, cushion_top_obstacles, seatback_obstacles,
    shape_obstacle, wide_guide_walls,
};
use super::self_contact::add_head_leg_contacts;
use super::settle::{Settled, seat_world};
use crate::booster::{Bench, Booster};
use crate::crash::G_MM_PER_MS2;
use crate::geom::WorldShape;
use crate::geom::na::{Q, V3, arr3, quat, v3};
use crate::occupant::{LandmarkId, OccupantModel, Pose, SegmentId};
use crate::sim::{
    Belt, BeltParams, BeltPoint, BodyHandle, BodyLoad, BodyStatus, Curve, IntegrationParameters,
    PointKind, SimError, SoftZone, WebbingLaw, World,
};

/// An irregularity of a finished crash run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum CrashFlag {
    /// The booster's bight moved more than `booster_ejection_mm`.
    BoosterEjected,
    /// The loaded shoulder belt lost all contact with the upper torso.
    ShoulderBeltOffTorso,
    /// The loaded lap belt lost all contact with the pelvis, thighs and abdomen.
    LapBeltOffPelvis,
    /// The lap belt never carried `belt_loaded_kn`: it restrained nothing (routed under the
    /// occupant, say), and the flags that need a loaded belt cannot fire.
    LapBeltNeverLoaded,
    /// The shoulder belt never carried `belt_loaded_kn`.
    ShoulderBeltNeverLoaded,
    /// The bench or the booster struck the head with more than `head_strike_kn`: its HIC
    /// and accelerations are a blow's, not the belt's.
    HeadStruckSeat,
    /// Tightening was still drawing webbing in when it ended: more than `slack_residual_mm`
    /// over its last `slack_window_ms`, so the crash starts with slack still coming out.
    BeltSlackAtStart,
}

impl CrashFlag {
    /// Kebab-case name (table and flags column).
    pub fn name(self) -> &'static str {
        match self {
            CrashFlag::BoosterEjected => "booster-ejected",
            CrashFlag::ShoulderBeltOffTorso => "shoulder-belt-off-torso",
            CrashFlag::LapBeltOffPelvis => "lap-belt-off-pelvis",
            CrashFlag::LapBeltNeverLoaded => "lap-belt-never-loaded",
            CrashFlag::ShoulderBeltNeverLoaded => "shoulder-belt-never-loaded",
            CrashFlag::BeltSlackAtStart => "belt-slack-at-start",
            CrashFlag::HeadStruckSeat => "head-struck-seat",
        }
    }
}

/// One recorded signal.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Channel {
    pub name: String,
    pub unit: String,
    /// One value per sample time (f32: instrument precision, half the store).
    pub values: Vec<f32>,
}

/// The occupant, booster and belt at one instant (pictures, VTK).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CrashFrame {
    pub time_ms: f64,
    pub poses: Vec<Pose>,
    /// Booster pose: rotation (w, x, y, z) and translation of its built frame (mm).
    pub booster_rotation_wxyz: [f64; 4],
    pub booster_translation_mm: [f64; 3],
    /// Belt path, all spans (mm).
    pub belt_mm: Vec<[f64; 3]>,
}

/// The crash run of one routed variant.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Crashed {
    pub lap_anchor: String,
    /// Sample times (ms).
    pub time_ms: Vec<f64>,
    pub channels: Vec<Channel>,
    pub frames: Vec<CrashFrame>,
    /// Names of the belt spans in order (`<from>-<to>`), and which are lap and shoulder.
    pub spans: Vec<String>,
    pub lap_spans: Vec<usize>,
    pub shoulder_spans: Vec<usize>,
    /// Start state of the references the metrics use (mm, global).
    pub head_front_x0_mm: f64,
    pub flags: Vec<CrashFlag>,
    /// Webbing the tightening took in (mm): the slack routing left and the stretch of the
    /// pull.
    pub tighten_takeup_mm: f64,
    /// Of it, what came in over the tightening's last `slack_window_ms` (mm; at the rate of
    /// a shorter tightening, over that time): slack still coming out when the pulse starts.
    pub tighten_residual_mm: f64,
    /// Webbing paid out of the retractor and whether it locked.
    pub retractor_payout_mm: f64,
    pub retractor_locked: bool,
    /// Mass added by the belt's inertia scale (kg).
    pub added_belt_mass_kg: f64,
    /// Energy balance at the end (J): kinetic, external work (gravity, pulse, retractor).
    pub final_kinetic_j: f64,
    pub external_work_j: f64,
    pub dt_ms: f64,
    pub steps: u64,
    pub dt_limited_by: String,
}

impl Crashed {
    /// A channel by name.
    pub fn channel(&self, name: &str) -> Option<&[f32]> {
        self.channels
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.values.as_slice())
    }
}

/// Why a crash run could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CrashError {
    #[error("setting {name} = {value}: {reason}")]
    BadSetting {
        name: String,
        value: f64,
        reason: &'static str,
    },
    #[error("routed belt: {0}")]
    BadBelt(String),
    #[error("solver: {0}")]
    Solver(#[from] SimError),
}

/// The world of a crash run with the handles the recording needs.
pub struct CrashScene {
    pub world: World,
    pub occupant: OccupantBodies,
    pub booster: BodyHandle,
    pub ground: BodyHandle,
    /// Obstacles of the upper torso (chest zone) and of the lap belt's supports.
    pub chest_obstacles: Vec<usize>,
    pub pelvis_obstacles: Vec<usize>,
    pub lap_spans: Vec<usize>,
    pub shoulder_spans: Vec<usize>,
    pub added_belt_mass_kg: f64,
}

/// Build the crash world from the settled state and the routed belt.
pub fn crash_scene(
    model: &OccupantModel,
    settled: &Settled,
    routed: &Routed,
    booster: &Booster,
    bench: &Bench,
    pulse_g: &Curve,
    s: &CrashSettings,
) -> Result<CrashScene, CrashError> {
    s.validate()
        .map_err(|(name, value, reason)| CrashError::BadSetting {
            name,
            value,
            reason,
        })?;
    let ss = &settled.settings;
    let sw = seat_world(booster, &bench.seat(), ss);
    let mut world = sw.world;
    // the booster at its settled pose (its body frame is the built frame)
    let bt = &settled.booster_transform;
    let (b_origin, b_rot) = (v3(bt.translation_mm), quat(bt.rotation_wxyz));
    {
        let b = &mut world.bodies[sw.booster];
        b.rotation = b_rot;
        b.com_mm = b_origin + b_rot.transform_vector(&b.mass.com_local_mm);
    }
    let to_booster = |p: V3| b_rot.inverse_transform_vector(&(p - b_origin));
    // every segment on its own body, neutral at the settled posture, at rest
    let occupant = add_segments(&mut world, model, &settled.poses, |id| id, ss);
    if s.head_leg_contact {
        add_head_leg_contacts(&mut world, model, &occupant);
    }

    // obstacles: every occupant shape, the chest zone on the upper torso's front
    let mut obstacles = Vec::new();
    let mut chest_obstacles = Vec::new();
    let mut pelvis_obstacles = Vec::new();
    let ut = &settled.poses[SegmentId::UpperTorso.index()];
    let forward_local = quat(ut.orientation_wxyz).inverse_transform_vector(&-V3::x());
    // the segments routing wraps the belt on (not the outboard arm, whose shapes the routed
    // shoulder belt may cross, nor the lower legs)
    for id in ROUTING_SEGMENTS {
        for (k, shape) in belt_shapes(model, id, routed.crease_fill)
            .iter()
            .enumerate()
        {
            // the segment's own body, whose reference frame is the segment frame
            let body = occupant.segment_body[id.index()].0;
            let name = format!("{id:?}-{k}").to_lowercase();
            let mut o = shape_obstacle(name, body, shape, s.friction_occupant);
            if id == SegmentId::UpperTorso {
                o.zone = Some(SoftZone {
                    axis_local: forward_local,
                    min_cos: s.chest_zone_half_angle_deg.to_radians().cos(),
                    edge_cos: (s.chest_zone_half_angle_deg + s.chest_zone_edge_deg)
                        .min(180.0)
                        .to_radians()
                        .cos(),
                    stiffness_kn_per_mm2: s.chest_stiffness_kn_per_mm2,
                    damping_kn_ms_per_mm2: s.chest_damping_kn_ms_per_mm2,
                    stop_depth_mm: s.chest_stop_mm,
                });
                chest_obstacles.push(obstacles.len());
            }
            if matches!(
                id,
                SegmentId::Pelvis | SegmentId::Abdomen | SegmentId::ThighL | SegmentId::ThighR
            ) {
                pelvis_obstacles.push(obstacles.len());
            }
            obstacles.push(o);
        }
    }
    obstacles.extend(cushion_top_obstacles(
        booster,
        bench,
        sw.booster,
        s.friction_booster,
    ));
    for part in &booster.guides.wide_parts {
        obstacles.extend(wide_guide_walls(part, sw.booster, s.friction_booster));
    }
    obstacles.extend(seatback_obstacles(
        booster,
        bench,
        sw.booster,
        sw.ground,
        s.seatback_depth_mm,
        s.friction_booster,
    ));

    // the belt's points where routing left them
    let ground = sw.ground;
    let mut points = Vec::new();
    let mut straps = Vec::new();
    for rp in &routed.points {
        let at = v3(rp.position_mm);
        let kind = point_kind(rp, bench, s)?;
        let on_booster = matches!(rp.held_by.as_str(), "booster" | "strap");
        let (body, local) = if on_booster {
            (sw.booster, to_booster(at))
        } else {
            (ground, at)
        };
        points.push(BeltPoint::new(rp.name.clone(), kind, body, local));
        // a strap's base: a guide's, on the booster (its built frame)
        straps.push(match (rp.base_mm, rp.strap_mm) {
            (Some(b), Some(l)) if rp.held_by == "strap" => Some((v3(b), l)),
            _ => None,
        });
    }
    let via: Vec<Vec<V3>> = routed
        .spans
        .iter()
        .map(|sp| {
            let n = sp.path_mm.len();
            sp.path_mm
                .iter()
                .skip(1)
                .take(n.saturating_sub(2))
                .map(|p| v3(*p))
                .collect()
        })
        .collect();
    if via.len() + 1 != points.len() {
        return Err(CrashError::BadBelt(format!(
            "{} points but {} spans",
            points.len(),
            via.len()
        )));
    }
    // hysteresis: loading along EA, unloading and reloading `webbing_unloading_ratio`
    // times stiffer from the largest load reached
    let params = BeltParams {
        law: WebbingLaw::Linear {
            ea_kn: s.webbing_ea_kn * s.webbing_unloading_ratio,
        },
        backbone: (s.webbing_unloading_ratio > 1.0).then_some(WebbingLaw::Linear {
            ea_kn: s.webbing_ea_kn,
        }),
        mass_per_length_kg_per_mm: s.webbing_mass_kg_per_mm,
        mass_scale: s.belt_mass_scale,
        element_length_mm: s.element_length_mm,
        damping_ratio: s.element_damping_ratio,
        mass_damping_per_ms: 0.0,
        mass_damping_along: 0.0,
        contact_stiffness_kn_per_mm: s.contact_stiffness_kn_per_mm,
        contact_damping_ratio: s.contact_damping_ratio,
        contact_radius_mm: 0.5 * s.webbing_thickness_mm,
        strap_speed_mm_per_ms: s.strap_speed_mm_per_ms,
    };
    let mut belt = Belt::new("belt", params, points, &via, obstacles, &world.bodies)?;
    // straps hang from their bases from here on, at the routed positions
    for (p, strap) in belt.points.iter_mut().zip(&straps) {
        if let Some((base, l)) = strap {
            p.local_mm = *base;
            p.strap_mm = Some(*l);
        }
    }
    // paper Fig. A15: the excess webbing is left in the retractor; every span is trimmed to
    // its routed path at the retractor's pretension (a routed span may still hold slack
    // its sliprings' friction kept from the retractor)
    let strain0 = belt.params.law.strain_at(routed.pretension_kn);
    for sp in &mut belt.spans {
        for l in &mut sp.l0 {
            *l /= 1.0 + strain0;
        }
    }
    belt.virgin_on_backbone();
    let added_belt_mass_kg =
        belt.webbing_mm() * s.webbing_mass_kg_per_mm * (s.belt_mass_scale - 1.0);
    let names: Vec<&str> = routed.points.iter().map(|p| p.name.as_str()).collect();
    let sr3 = names
        .iter()
        .position(|n| *n == "SR3")
        .ok_or_else(|| CrashError::BadBelt("the routed belt has no buckle (SR3)".into()))?;
    let d_ring = names
        .iter()
        .position(|n| *n == "d-ring")
        .ok_or_else(|| CrashError::BadBelt("the routed belt has no d-ring".into()))?;
    world.add_belt(belt);
    world.body_loads.push(BodyLoad {
        direction_mm_ms2: V3::new(-G_MM_PER_MS2, 0.0, 0.0),
        curve: pulse_g.clone(),
    });
    Ok(CrashScene {
        world,
        occupant,
        booster: sw.booster,
        ground,
        chest_obstacles,
        pelvis_obstacles,
        lap_spans: (0..sr3).collect(),
        shoulder_spans: (sr3..d_ring).collect(),
        added_belt_mass_kg,
    })
}

/// The belt point kind of a routed point in the crash.
fn point_kind(rp: &RoutedPoint, bench: &Bench, s: &CrashSettings) -> Result<PointKind, CrashError> {
    Ok(match rp.kind.as_str() {
        "anchor" => PointKind::Anchor,
        "slipring" => PointKind::Slipring {
            friction: match rp.name.as_str() {
                "d-ring" => s.friction_d_ring,
                "SR3" => s.friction_buckle,
                _ => s.friction_guides,
            },
        },
        // the bench's spool force (paper: 14 N) until `retractor_spool_out_mm` more is
        // paid out, then locked
        "retractor" => PointKind::Retractor {
            spool_force_kn: bench.retractor.force_kn,
            lock_payout_mm: Some(s.retractor_spool_out_mm),
        },
        other => {
            return Err(CrashError::BadBelt(format!(
                "point {} has unknown kind {other}",
                rp.name
            )));
        }
    })
}

/// Most forward (least X) point of the head's surface (mm).
fn head_front_x(model: &OccupantModel, poses: &[Pose]) -> f64 {
    let p = &poses[SegmentId::Head.index()];
    let (c, q) = (v3(p.position_mm), quat(p.orientation_wxyz));
    model.segments[SegmentId::Head.index()]
        .shapes
        .iter()
        .map(|s| {
            let w: WorldShape = s.placed(&c, &q);
            w.core_support([-1.0, 0.0, 0.0])[0] - w.radius()
        })
        .fold(f64::INFINITY, f64::min)
}

/// Lap belt centreline above the ASIS (mm) in the pelvis frame (the global axes at the
/// start, turned with the pelvis), where the belt crosses the ASIS's lateral position;
/// NaN when it does not.
fn lap_above_asis(path: &[V3], asis: V3, rot: &Q) -> f64 {
    let local: Vec<V3> = path
        .iter()
        .map(|p| rot.inverse_transform_vector(&(p - asis)))
        .collect();
    let mut best: Option<(f64, f64)> = None; // (distance fore-aft, height)
    for w in local.windows(2) {
        let (a, b) = (w[0], w[1]);
        if (a.y <= 0.0) != (b.y <= 0.0) {
            let t = a.y / (a.y - b.y);
            let p = a + (b - a) * t;
            if best.is_none_or(|(d, _)| p.x.abs() < d) {
                best = Some((p.x.abs(), p.z));
            }
        }
    }
    best.map_or(f64::NAN, |(_, z)| z)
}

/// The tightening phase before the pulse (`CrashSettings::tighten_ms`), then the belt's
/// crash state back: ring friction on, the retractor at its spool force with its lock, the
/// occupant and the booster free, time and work at zero.
///
/// The belt is form-found at the pull ([`crate::sim::Belt::form_tension_kn`]): every element
/// carries it where it lies, the webbing draws taut over the occupant and the booster,
/// whose contact friction holds it where routing laid it as a tester's hands do, and the
/// crash starts at one tension everywhere. Returns the webbing taken in (mm) and the part
/// of it taken in over the last `slack_window_ms` (at the rate of the whole run when that
/// was shorter).
fn tighten(sc: &mut CrashScene, s: &CrashSettings) -> Result<(f64, f64), CrashError> {
    if s.tighten_ms <= 0.0 {
        return Ok((0.0, 0.0));
    }
    let w = &mut sc.world;
    let held: Vec<BodyHandle> = w
        .bodies
        .iter()
        .filter(|(_, b)| b.is_dynamic())
        .map(|(h, _)| h)
        .collect();
    for &h in &held {
        w.bodies[h].status = BodyStatus::Fixed;
    }
    let loads = std::mem::take(&mut w.body_loads);
    let belt = &mut w.belts[0];
    let (saved_points, saved_params) = (belt.points.clone(), belt.params.clone());
    for p in &mut belt.points {
        p.kind = match p.kind {
            PointKind::Slipring { .. } => PointKind::Slipring { friction: 0.0 },
            PointKind::Retractor { .. } => PointKind::Retractor {
                spool_force_kn: s.tighten_pull_kn,
                lock_payout_mm: None,
            },
            PointKind::Anchor => PointKind::Anchor,
        };
    }
    belt.params.mass_damping_per_ms = s.tighten_damping_per_ms;
    belt.params.mass_damping_along = 1.0;
    belt.form_tension_kn = Some(s.tighten_pull_kn);
    let webbing0 = belt.webbing_mm();
    let window_start = (s.tighten_ms - s.slack_window_ms).max(0.0);
    let mut p = IntegrationParameters {
        end_time_ms: window_start,
        dt_safety: s.dt_safety,
        gravity_mm_ms2: V3::new(0.0, 0.0, -s.gravity_mm_per_ms2),
        energy_growth_tolerance: s.energy_growth_tolerance,
        energy_floor_j: s.energy_floor_j,
        history_interval_ms: s.tighten_ms,
        ..IntegrationParameters::default()
    };
    if window_start > 0.0 {
        w.run(&p, |_| {})?;
    }
    let webbing1 = w.belts[0].webbing_mm();
    p.end_time_ms = s.tighten_ms;
    w.run(&p, |_| {})?;
    let w = &mut sc.world;
    let belt = &mut w.belts[0];
    let webbing2 = belt.webbing_mm();
    belt.form_tension_kn = None;
    for (p, q) in belt.points.iter_mut().zip(&saved_points) {
        p.kind = q.kind.clone();
        p.payout_mm = 0.0;
        p.locked = false;
    }
    belt.params = saved_params;
    for sp in &mut belt.spans {
        for v in &mut sp.velocities {
            *v = V3::zeros();
        }
    }
    for &h in &held {
        w.bodies[h].status = BodyStatus::Dynamic;
    }
    w.body_loads = loads;
    w.restart();
    // at the window's rate when tightening was shorter than the window
    let window = s.tighten_ms - window_start;
    Ok((
        webbing0 - webbing2,
        (webbing1 - webbing2) * s.slack_window_ms / window,
    ))
}

/// The crash run's integration parameters (the step is chosen from the stable estimate).
pub fn crash_parameters(settled: &Settled, s: &CrashSettings) -> IntegrationParameters {
    IntegrationParameters {
        end_time_ms: s.duration_ms,
        dt_ms: None,
        dt_safety: s.dt_safety,
        gravity_mm_ms2: V3::new(0.0, 0.0, -s.gravity_mm_per_ms2),
        energy_growth_tolerance: s.energy_growth_tolerance,
        energy_floor_j: s.energy_floor_j,
        max_compression_fraction: settled.settings.max_compression_fraction,
        history_interval_ms: s.history_interval_ms,
        rest_kinetic_energy_j: 0.0,
        stop_at_rest_after_ms: None,
        subcycle_belts: s.subcycle_belt,
        side_entry_strain: settled.settings.side_entry_strain,
    }
}

/// Run the crash of one routed variant and record it.
pub fn crash(
    model: &OccupantModel,
    settled: &Settled,
    routed: &Routed,
    booster: &Booster,
    bench: &Bench,
    pulse_g: &Curve,
    s: &CrashSettings,
) -> Result<Crashed, CrashError> {
    let mut sc = crash_scene(model, settled, routed, booster, bench, pulse_g, s)?;
    let (tighten_takeup_mm, tighten_residual_mm) = tighten(&mut sc, s)?;
    let mut p = crash_parameters(settled, s);
    // the largest step under the safe one that divides the history interval: the
    // channels are sampled at exactly their stated rate
    let stable = sc.world.stable_time_step(&p).stable_ms;
    let h = s.history_interval_ms;
    p.dt_ms = Some(h / (h / (s.dt_safety * stable)).ceil().max(1.0));
    let ob = sc.occupant.clone();
    let lm = |id| ob.landmark(model, id);
    let (head_h, head_p) = lm(LandmarkId::HeadCg);
    let (t1_h, t1_p) = lm(LandmarkId::T1);
    let (hl_h, hl_p) = lm(LandmarkId::HPointL);
    let (hr_h, hr_p) = lm(LandmarkId::HPointR);
    let (kl_h, kl_p) = lm(LandmarkId::KneeL);
    let (kr_h, kr_p) = lm(LandmarkId::KneeR);
    let (al_h, al_p) = lm(LandmarkId::AsisL);
    let (ar_h, ar_p) = lm(LandmarkId::AsisR);
    let chest_h = ob.segment_body[SegmentId::UpperTorso.index()].0;
    let pelvis_h = ob.segment_body[SegmentId::Pelvis.index()].0;
    let pelvis_q0 = sc.world.bodies[pelvis_h].rotation;
    let bight = V3::new(
        booster.profile.bight_mm[0],
        0.0,
        booster.profile.bight_mm[1],
    );
    let booster_h = sc.booster;
    let booster_q0 = sc.world.bodies[booster_h].rotation;
    let bight0 = sc.world.bodies[booster_h].world_point(&bight);
    let spans: Vec<String> = {
        let b = &sc.world.belts[0];
        (0..b.spans.len())
            .map(|k| format!("{}-{}", b.points[k].name, b.points[k + 1].name))
            .collect()
    };
    let mut names: Vec<(String, &str)> = [
        ("head_x", "mm"),
        ("head_y", "mm"),
        ("head_z", "mm"),
        ("head_front_x", "mm"),
        ("t1_x", "mm"),
        ("t1_z", "mm"),
        ("hpoint_x", "mm"),
        ("hpoint_y", "mm"),
        ("hpoint_z", "mm"),
        ("knee_l_x", "mm"),
        ("knee_r_x", "mm"),
        ("head_vx", "mm/ms"),
        ("head_vy", "mm/ms"),
        ("head_vz", "mm/ms"),
        ("chest_vx", "mm/ms"),
        ("chest_vy", "mm/ms"),
        ("chest_vz", "mm/ms"),
        ("pelvis_vx", "mm/ms"),
        ("pelvis_vy", "mm/ms"),
        ("pelvis_vz", "mm/ms"),
        ("chest_deflection_mm", "mm"),
        ("lap_asis_l_mm", "mm"),
        ("lap_asis_r_mm", "mm"),
        ("booster_x", "mm"),
        ("booster_z", "mm"),
        ("booster_pitch_deg", "deg"),
        ("torso_angle_deg", "deg"),
        ("kinetic_j", "J"),
        ("external_work_j", "J"),
        ("shoulder_on_torso", "nodes"),
        ("lap_on_pelvis", "nodes"),
        ("retractor_payout_mm", "mm"),
        ("sled_g", "g"),
        ("head_contact_kn", "kN"),
    ]
    .iter()
    .map(|(n, u)| (n.to_string(), *u))
    .collect();
    let fixed = names.len();
    for sp in &spans {
        names.push((format!("belt_kn:{sp}"), "kN"));
    }
    let mut data: Vec<Vec<f32>> = vec![Vec::new(); names.len()];
    let mut times = Vec::new();
    let mut frames = Vec::new();
    let frame_every = (s.frame_interval_ms / s.history_interval_ms)
        .round()
        .max(1.0) as usize;
    let (chest_obs, pelvis_obs) = (sc.chest_obstacles.clone(), sc.pelvis_obstacles.clone());
    let (lap_spans, shoulder_spans) = (sc.lap_spans.clone(), sc.shoulder_spans.clone());
    // the head's colliders (every face of the crash world is the bench's or the booster's)
    let head_colliders = {
        let i = SegmentId::Head.index();
        let first = ob.first_collider[i];
        first..first + model.segments[i].shapes.len()
    };
    let run = sc.world.run(&p, |w| {
        let pt = |h: BodyHandle, q: &V3| w.bodies[h].world_point(q);
        let vel = |h: BodyHandle, q: &V3| {
            let b = &w.bodies[h];
            b.point_velocity(&b.world_point(q))
        };
        let poses = ob.poses(w);
        let head = pt(head_h, &head_p);
        let t1 = pt(t1_h, &t1_p);
        let hp = (pt(hl_h, &hl_p) + pt(hr_h, &hr_p)) / 2.0;
        let hv = vel(head_h, &head_p);
        let cb = &w.bodies[chest_h];
        let cv = cb.velocity;
        let pv = w.bodies[pelvis_h].velocity;
        let belt = &w.belts[0];
        let chest = chest_obs
            .iter()
            .map(|&i| belt.zone_depth_mm[i])
            .fold(0.0, f64::max);
        let rel = w.bodies[pelvis_h].rotation * pelvis_q0.inverse();
        let lap_path: Vec<V3> = lap_spans.iter().flat_map(|&k| belt.span_path(k)).collect();
        let lap_l = lap_above_asis(&lap_path, pt(al_h, &al_p), &rel);
        let lap_r = lap_above_asis(&lap_path, pt(ar_h, &ar_p), &rel);
        let bb = &w.bodies[booster_h];
        let bpos = bb.world_point(&bight);
        let pitch = {
            let d = bb.rotation * booster_q0.inverse();
            let a = d.scaled_axis();
            a.y.to_degrees()
        };
        let torso = {
            let d = t1 - hp;
            (-d.x).atan2(d.z).to_degrees()
        };
        let count = |spans: &[usize], obs: &[usize]| {
            spans
                .iter()
                .flat_map(|&k| belt.spans[k].contact.iter())
                .filter(|c| c.is_some_and(|(o, _)| obs.contains(&o)))
                .count() as f64
        };
        let retractor = belt.points.last().expect("retractor");
        let work = w.external_work_j();
        let row = [
            head.x,
            head.y,
            head.z,
            head_front_x(model, &poses),
            t1.x,
            t1.z,
            hp.x,
            hp.y,
            hp.z,
            pt(kl_h, &kl_p).x,
            pt(kr_h, &kr_p).x,
            hv.x,
            hv.y,
            hv.z,
            cv.x,
            cv.y,
            cv.z,
            pv.x,
            pv.y,
            pv.z,
            chest,
            lap_l,
            lap_r,
            bpos.x,
            bpos.z,
            pitch,
            torso,
            w.kinetic_energy_j(),
            work,
            count(&shoulder_spans, &chest_obs),
            count(&lap_spans, &pelvis_obs),
            retractor.payout_mm,
            pulse_g.at(w.time_ms),
            w.pairs
                .iter()
                .filter(|pr| head_colliders.contains(&pr.collider))
                .map(|pr| pr.force_kn)
                .sum::<V3>()
                .norm(),
        ];
        for (k, v) in row.iter().enumerate() {
            data[k].push(*v as f32);
        }
        for (k, sp) in belt.spans.iter().enumerate() {
            data[fixed + k].push(sp.tension.iter().copied().fold(0.0, f64::max) as f32);
        }
        if times.len() % frame_every == 0 {
            frames.push(CrashFrame {
                time_ms: w.time_ms,
                poses,
                booster_rotation_wxyz: crate::geom::na::quat_arr(&bb.rotation),
                booster_translation_mm: arr3(&bb.origin_mm()),
                belt_mm: belt.path().iter().map(arr3).collect(),
            });
        }
        times.push(w.time_ms);
    })?;
    let w = &sc.world;
    let channels: Vec<Channel> = names
        .into_iter()
        .zip(data)
        .map(|((name, unit), values)| Channel {
            name,
            unit: unit.into(),
            values,
        })
        .collect();
    let get = |n: &str| -> &[f32] {
        channels
            .iter()
            .find(|c| c.name == n)
            .map(|c| c.values.as_slice())
            .unwrap_or(&[])
    };
    // flags
    let mut flags = Vec::new();
    let bx = get("booster_x");
    let bz = get("booster_z");
    let moved = bx
        .iter()
        .zip(bz)
        .map(|(x, z)| ((*x as f64 - bight0.x).powi(2) + (*z as f64 - bight0.z).powi(2)).sqrt())
        .fold(0.0, f64::max);
    if moved > s.booster_ejection_mm {
        flags.push(CrashFlag::BoosterEjected);
    }
    // belt loads as measured (SAE J211 filter class), not a one-sample spike
    let belt_kn: Vec<Vec<f64>> = channels[fixed..fixed + spans.len()]
        .iter()
        .map(|c| {
            let raw: Vec<f64> = c.values.iter().map(|v| *v as f64).collect();
            crate::metrics::cfc_filter(&raw, s.history_interval_ms, s.belt_load_cfc)
        })
        .collect();
    let loaded = |spans: &[usize], k: usize| {
        spans
            .iter()
            .any(|&sp| belt_kn[sp].get(k).copied().unwrap_or(0.0) > s.belt_loaded_kn)
    };
    let on_torso = get("shoulder_on_torso");
    let on_pelvis = get("lap_on_pelvis");
    if (0..times.len()).any(|k| loaded(&sc.shoulder_spans, k) && on_torso[k] == 0.0) {
        flags.push(CrashFlag::ShoulderBeltOffTorso);
    }
    if (0..times.len()).any(|k| loaded(&sc.lap_spans, k) && on_pelvis[k] == 0.0) {
        flags.push(CrashFlag::LapBeltOffPelvis);
    }
    if !(0..times.len()).any(|k| loaded(&sc.lap_spans, k)) {
        flags.push(CrashFlag::LapBeltNeverLoaded);
    }
    if !(0..times.len()).any(|k| loaded(&sc.shoulder_spans, k)) {
        flags.push(CrashFlag::ShoulderBeltNeverLoaded);
    }
    if get("head_contact_kn")
        .iter()
        .any(|&f| f as f64 > s.head_strike_kn)
    {
        flags.push(CrashFlag::HeadStruckSeat);
    }
    if tighten_residual_mm > s.slack_residual_mm {
        flags.push(CrashFlag::BeltSlackAtStart);
    }
    let retractor = w.belts[0].points.last().expect("retractor");
    let external = w.external_work_j();
    Ok(Crashed {
        lap_anchor: routed.lap_anchor.clone(),
        head_front_x0_mm: head_front_x(model, &settled.poses),
        time_ms: times,
        channels,
        frames,
        spans,
        lap_spans: sc.lap_spans.clone(),
        shoulder_spans: sc.shoulder_spans.clone(),
        flags,
        tighten_takeup_mm,
        tighten_residual_mm,
        retractor_payout_mm: retractor.payout_mm,
        retractor_locked: retractor.locked,
        added_belt_mass_kg: sc.added_belt_mass_kg,
        final_kinetic_j: run.final_kinetic_j,
        external_work_j: external,
        dt_ms: run.dt_ms,
        steps: run.steps,
        dt_limited_by: run.stable.limited_by,
    })
}
