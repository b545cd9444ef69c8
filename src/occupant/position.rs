//! Appendix D (Table A2) positioning of a seed against a plain-data seat description.
//!
//! Placement of a candidate = seed + optional extra rotation about the seed's H-point Y axis
//! (step 2b) + translation `s` along the seatback axis + the offset along the seatback normal
//! that makes the PSIS gap equal the posture target (re-solved at every `s`, so steps 3-5
//! "maintain the appropriate distance between pelvis and seatback").
//!
//! Readings of Table A2 where it is silent (documented choices):
//! - step 2 checks every contact shape against the seatback set (booster seatback if any,
//!   and the bench back); "interferes" means a gap below 0;
//! - step 2b rotates the least reclined seed forward (the paper); when the seatback is more
//!   reclined than every seed, it is the most reclined seed that has to rotate further back,
//!   so both are tried, fewest increments first, forward before back;
//! - steps 3-4 use every segment but the lower legs (the legs are step 5's business); step 3
//!   puts the model 2 mm above segment 1 (up or down); step 4 raises it if segment 2 is closer
//!   than 2 mm, and does not lower it (that would break segment 1's 2 mm): so at the end the
//!   nearer of the two segments is 2 mm away;
//! - step 5 checks every shape (the lower legs move, the thighs may reach over the bench)
//!   against the booster cushion segments and the bench cushion with `leg_clearance_mm`
//!   (less the gap tolerance, so the 2 mm left by steps 3-4 counts as clear);
//! - a final check of every shape against every surface; if the seatback interferes at the
//!   final height (seatbacks that are not straight), steps 2-5 are run again from there.

use serde::{Deserialize, Serialize};

use crate::geom;
use crate::geom::WorldShape;
use crate::geom::na::{Q, V3, arr3, quat, quat_arr, rot_y_deg, v3};
use crate::occupant::anthropometry::PositionSettings;
use crate::occupant::error::PositionError;
use crate::occupant::landmarks::LandmarkId;
use crate::occupant::model::{OccupantModel, OccupantState};
use crate::occupant::seeds::Seed;
use crate::occupant::segments::{Pose, SegmentId};
use crate::occupant::surfaces::{Prepared, Surface, SurfaceId, signed_distance_2d};

/// A frame in the sagittal plane: origin (X, Z) and unit axis pointing up the seatback.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SagittalFrame {
    /// Origin `[x, z]` (mm, global).
    pub origin_xz_mm: [f64; 2],
    /// Axis `[x, z]` up along the seatback (normalised on use; must point upward).
    pub axis_xz: [f64; 2],
}

/// The seat as positioning needs it (filled by the main session from the booster module).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SeatGeometry {
    /// Bench seat cushion top surface, aft to forward.
    pub bench_cushion: Surface,
    /// Bench seatback front surface, top down.
    pub bench_back: Surface,
    /// Booster cushion segment 1 (from the booster bight), aft to forward.
    pub booster_cushion_1: Surface,
    /// Booster cushion segment 2 (may include the front face), aft to forward.
    pub booster_cushion_2: Surface,
    /// Booster seatback front surface, top down; `None` for a backless booster.
    pub booster_seatback: Option<Surface>,
    /// Booster seatback frame (for a backless booster: the frame along the bench back).
    pub seatback_frame: SagittalFrame,
    /// Posture target: PSIS-to-seatback gap (mm) - booster seatback for full boosters, bench
    /// seatback for backless (19 mm upright, +25 / +50 mm slouched; paper, Fig. 8).
    pub psis_gap_target_mm: f64,
}

/// Rotation and translation applied to a seed's global coordinates: `x' = R x + t`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RigidTransform {
    /// Rotation `[w,x,y,z]`.
    pub rotation_wxyz: [f64; 4],
    /// Translation (mm).
    pub translation_mm: [f64; 3],
}

/// Gap between one contact shape and one seat surface.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ContactGap {
    /// Segment of the shape.
    pub segment: SegmentId,
    /// Index of the shape within the segment.
    pub shape_index: u32,
    /// Seat surface.
    pub surface: SurfaceId,
    /// Distance (mm; negative = interference).
    pub gap_mm: f64,
}

/// An algorithm step of Table A2 that acted, with its numbers.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Step {
    /// 1: translated along the seatback normal to the PSIS gap target.
    TranslateToPsisGap {
        along_normal_mm: f64,
        psis_gap_mm: f64,
    },
    /// 2a: the most reclined seed clear of the seatback.
    SelectBackAngle {
        recline_index: usize,
        recline_deg: f64,
    },
    /// 2b: every seed interfered; rotated in increments about the H-point Y axis.
    RotateModel {
        recline_index: usize,
        rotation_deg: f64,
        increments: u32,
    },
    /// 3b / 4b: raised along the seatback axis to the clearance above a cushion segment.
    RaiseAboveCushion { segment: u8, along_axis_mm: f64 },
    /// 3c: lowered along the seatback axis to the clearance above cushion segment 1.
    LowerToCushion { segment: u8, along_axis_mm: f64 },
    /// 5a: least knee extension clear of the booster and bench cushions.
    SelectLegExtension {
        extension_index: usize,
        knee_flexion_deg: f64,
    },
    /// 5b: the most extended legs still interfered; raised along the seatback axis.
    RaiseForLegs { along_axis_mm: f64 },
}

impl Step {
    /// Table A2 step number ("1", "2a", ... "5b").
    pub fn table_a2_id(&self) -> &'static str {
        match self {
            Step::TranslateToPsisGap { .. } => "1",
            Step::SelectBackAngle { .. } => "2a",
            Step::RotateModel { .. } => "2b",
            Step::RaiseAboveCushion { segment: 1, .. } => "3b",
            Step::RaiseAboveCushion { .. } => "4b",
            Step::LowerToCushion { .. } => "3c",
            Step::SelectLegExtension { .. } => "5a",
            Step::RaiseForLegs { .. } => "5b",
        }
    }
}

/// Result of positioning one design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Placement {
    /// Chosen seed's recline index.
    pub recline_index: usize,
    /// Chosen seed's knee extension index.
    pub extension_index: usize,
    /// Step 2b rotation added to the seed (deg, positive = head aft; 0 if none).
    pub extra_rotation_deg: f64,
    /// Transform from the seed's coordinates to the placed ones.
    pub transform: RigidTransform,
    /// Placed segment poses and landmarks.
    pub state: OccupantState,
    /// PSIS midpoint to the posture seatback (mm).
    pub psis_gap_mm: f64,
    /// Gap of every contact shape to every seat surface.
    pub gaps: Vec<ContactGap>,
    /// Table A2 steps that acted, in order (of the last pass).
    pub steps_acted: Vec<Step>,
    /// Passes of steps 2-5 (1 unless a non-straight seatback needed a re-run).
    pub passes: u32,
}

/// Which shapes a gap query considers.
#[derive(Clone, Copy)]
enum Filter {
    All,
    NotLowerLegs,
}

impl Filter {
    fn keeps(self, seg: usize) -> bool {
        match self {
            Filter::All => true,
            Filter::NotLowerLegs => !SegmentId::ALL[seg].is_lower_leg(),
        }
    }
}

/// A candidate placement.
#[derive(Clone, Copy)]
struct Cand<'a> {
    seed: &'a Seed,
    rot_deg: f64,
    s: f64,
}

struct Ctx<'a> {
    model: &'a OccupantModel,
    cfg: &'a PositionSettings,
    axis: V3,
    normal: V3,
    psis_ref: Vec<[f64; 2]>,
    target: f64,
    surfaces: Vec<Prepared>,
}

/// A candidate evaluated: transform and world shapes.
struct Placed {
    rot: Q,
    t: V3,
    shapes: Vec<(usize, usize, WorldShape)>,
}

fn mid(state: &OccupantState, a: LandmarkId, b: LandmarkId) -> V3 {
    let pa = v3(state.landmark(a).expect("landmark"));
    let pb = v3(state.landmark(b).expect("landmark"));
    (pa + pb) / 2.0
}

impl<'a> Ctx<'a> {
    fn surface(&self, id: SurfaceId) -> Option<&Prepared> {
        self.surfaces.iter().find(|p| p.id == id)
    }

    fn psis_gap(&self, p: &V3) -> (f64, [f64; 2]) {
        signed_distance_2d(&self.psis_ref, [p.x, p.z])
    }

    /// Offset along the seatback normal giving the PSIS gap target for a PSIS at `p0`.
    fn solve_normal_offset(&self, p0: &V3) -> Result<f64, PositionError> {
        let mut u = 0.0;
        let mut err = 0.0;
        for _ in 0..60 {
            let (g, grad) = self.psis_gap(&(p0 + self.normal * u));
            err = g - self.target;
            if err.abs() < 1e-7 {
                return Ok(u);
            }
            let slope = grad[0] * self.normal.x + grad[1] * self.normal.z;
            let slope = if slope.abs() < 0.2 {
                0.2_f64.copysign(slope)
            } else {
                slope
            };
            u -= err / slope;
        }
        Err(PositionError::PsisGap {
            target_mm: self.target,
            reached_mm: self.target + err,
        })
    }

    fn place(&self, c: &Cand) -> Result<Placed, PositionError> {
        let h = mid(&c.seed.state, LandmarkId::HPointL, LandmarkId::HPointR);
        let rot = rot_y_deg(c.rot_deg);
        let psis = mid(&c.seed.state, LandmarkId::PsisL, LandmarkId::PsisR);
        let base = h - rot.transform_vector(&h) + self.axis * c.s;
        let p0 = rot.transform_vector(&psis) + base;
        let u = self.solve_normal_offset(&p0)?;
        let t = base + self.normal * u;
        let poses = transformed_poses(&c.seed.state.poses, &rot, &t);
        Ok(Placed {
            rot,
            t,
            shapes: self.model.world_shapes(&poses),
        })
    }

    /// Least gap (mm) of the kept shapes to the listed surfaces. Box separations bound the
    /// gaps from below, so only pairs that may beat the best so far run GJK.
    fn min_gap(&self, p: &Placed, filter: Filter, ids: &[SurfaceId]) -> f64 {
        let mut pairs: Vec<(f64, &WorldShape, &WorldShape)> = Vec::new();
        for (seg, _, shape) in &p.shapes {
            if !filter.keeps(*seg) {
                continue;
            }
            let (lo, hi) = shape.aabb();
            for surf in ids.iter().filter_map(|id| self.surface(*id)) {
                for (slab, (blo, bhi)) in &surf.slabs {
                    let mut lb: f64 = 0.0;
                    for a in 0..3 {
                        lb = lb.max(blo[a] - hi[a]).max(lo[a] - bhi[a]);
                    }
                    pairs.push((lb, shape, slab));
                }
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best = f64::INFINITY;
        for (lb, shape, slab) in pairs {
            if lb >= best {
                break;
            }
            best = best.min(geom::gap(shape, slab));
        }
        best
    }

    /// Find `s` (starting at `s0`, where `f(s0) = f0`) with `0 <= f(s) <= tol`, assuming `f`
    /// grows with `s`. `Ok(None)` if `f0` already meets it.
    fn find_level(
        &self,
        mut f: impl FnMut(f64) -> Result<f64, PositionError>,
        s0: f64,
        f0: f64,
        up_only: bool,
        err: impl Fn() -> PositionError,
    ) -> Result<Option<f64>, PositionError> {
        let tol = self.cfg.tolerance_mm;
        if (0.0..=tol).contains(&f0) || (up_only && f0 >= 0.0) {
            return Ok(None);
        }
        let step = self.cfg.search_step_mm;
        let (mut lo, mut flo, mut hi, mut fhi);
        if f0 < 0.0 {
            (lo, flo) = (s0, f0);
            let mut s = s0;
            loop {
                s += step;
                if s - s0 > self.cfg.max_translation_mm {
                    return Err(err());
                }
                let v = f(s)?;
                if v >= 0.0 {
                    (hi, fhi) = (s, v);
                    break;
                }
                (lo, flo) = (s, v);
            }
        } else {
            (hi, fhi) = (s0, f0);
            let mut s = s0;
            loop {
                s -= step;
                if s0 - s > self.cfg.max_translation_mm {
                    return Err(err());
                }
                let v = f(s)?;
                if v < 0.0 {
                    (lo, flo) = (s, v);
                    break;
                }
                (hi, fhi) = (s, v);
            }
        }
        for it in 0..80 {
            if fhi <= tol || hi - lo < 1e-7 {
                break;
            }
            let w = hi - lo;
            let m = if it % 3 == 2 {
                lo + w / 2.0
            } else {
                (lo - flo * w / (fhi - flo)).clamp(lo + 0.05 * w, hi - 0.05 * w)
            };
            let v = f(m)?;
            if v >= 0.0 {
                (hi, fhi) = (m, v);
            } else {
                (lo, flo) = (m, v);
            }
        }
        Ok(Some(hi))
    }
}

fn transformed_poses(poses: &[Pose], rot: &Q, t: &V3) -> Vec<Pose> {
    poses
        .iter()
        .map(|p| Pose {
            position_mm: arr3(&(rot.transform_vector(&v3(p.position_mm)) + t)),
            orientation_wxyz: quat_arr(&(rot * quat(p.orientation_wxyz))),
        })
        .collect()
}

fn validate(seat: &SeatGeometry) -> Result<(), PositionError> {
    seat.bench_cushion.validate("bench_cushion")?;
    seat.bench_back.validate("bench_back")?;
    seat.booster_cushion_1.validate("booster_cushion_1")?;
    seat.booster_cushion_2.validate("booster_cushion_2")?;
    if let Some(b) = &seat.booster_seatback {
        b.validate("booster_seatback")?;
    }
    let a = seat.seatback_frame.axis_xz;
    let l = (a[0] * a[0] + a[1] * a[1]).sqrt();
    if !(l.is_finite() && l > 1e-9 && a[1] / l > 0.1) {
        return Err(PositionError::BadSeat {
            field: "seatback_frame.axis_xz".into(),
            reason: format!("{a:?} must be a finite direction pointing upward"),
        });
    }
    let t = seat.psis_gap_target_mm;
    if !(t.is_finite() && t >= 0.0) {
        return Err(PositionError::BadSeat {
            field: "psis_gap_target_mm".into(),
            reason: format!("{t} must be finite and >= 0"),
        });
    }
    Ok(())
}

/// Position the occupant for one design per Table A2, choosing among `seeds` (a full recline
/// x extension grid of one model).
pub fn position(
    model: &OccupantModel,
    seeds: &[Seed],
    seat: &SeatGeometry,
    cfg: &PositionSettings,
) -> Result<Placement, PositionError> {
    validate(seat)?;
    let mut reclines: Vec<usize> = seeds.iter().map(|s| s.recline_index).collect();
    reclines.sort_unstable();
    reclines.dedup();
    let mut exts: Vec<usize> = seeds.iter().map(|s| s.extension_index).collect();
    exts.sort_unstable();
    exts.dedup();
    if seeds.is_empty() || reclines.len() * exts.len() != seeds.len() {
        return Err(PositionError::BadSeeds {
            reason: format!(
                "{} seeds are not a full grid of {} reclines x {} extensions",
                seeds.len(),
                reclines.len(),
                exts.len()
            ),
        });
    }
    let find = |r: usize, e: usize| -> Result<&Seed, PositionError> {
        seeds
            .iter()
            .find(|s| s.recline_index == r && s.extension_index == e)
            .ok_or_else(|| PositionError::BadSeeds {
                reason: format!("seed (recline {r}, extension {e}) is missing"),
            })
    };
    for s in seeds {
        if s.state.poses.len() != model.segments.len() {
            return Err(PositionError::BadSeeds {
                reason: format!(
                    "seed (recline {}, extension {}) has {} poses, the model {} segments",
                    s.recline_index,
                    s.extension_index,
                    s.state.poses.len(),
                    model.segments.len()
                ),
            });
        }
    }
    let a = seat.seatback_frame.axis_xz;
    let axis = V3::new(a[0], 0.0, a[1]).normalize();
    let normal = V3::new(-axis.z, 0.0, axis.x);
    let psis_ref = seat
        .booster_seatback
        .as_ref()
        .unwrap_or(&seat.bench_back)
        .points_xz_mm
        .clone();
    let d = cfg.surface_depth_mm;
    let mut surfaces = vec![
        seat.bench_cushion.prepare(SurfaceId::BenchCushion, d),
        seat.bench_back.prepare(SurfaceId::BenchBack, d),
        seat.booster_cushion_1
            .prepare(SurfaceId::BoosterCushion1, d),
        seat.booster_cushion_2
            .prepare(SurfaceId::BoosterCushion2, d),
    ];
    if let Some(b) = &seat.booster_seatback {
        surfaces.push(b.prepare(SurfaceId::BoosterSeatback, d));
    }
    let ctx = Ctx {
        model,
        cfg,
        axis,
        normal,
        psis_ref,
        target: seat.psis_gap_target_mm,
        surfaces,
    };

    let mut s_start = 0.0;
    let mut passes = 0;
    loop {
        passes += 1;
        let (cand, steps) = run_pass(&ctx, &reclines, &exts, &find, s_start)?;
        let placed = ctx.place(&cand)?;
        let back_ids = [SurfaceId::BoosterSeatback, SurfaceId::BenchBack];
        let back_gap = ctx.min_gap(&placed, Filter::All, &back_ids);
        if back_gap < 0.0 && passes < 3 {
            s_start = cand.s;
            continue;
        }
        return finish(&ctx, cand, placed, steps, passes);
    }
}

type Finder<'f> = dyn Fn(usize, usize) -> Result<&'f Seed, PositionError> + 'f;

/// Steps 1-5 from the height `s_start`; returns the final candidate and the steps that acted.
fn run_pass<'a>(
    ctx: &Ctx<'a>,
    reclines: &[usize],
    exts: &[usize],
    find: &Finder<'a>,
    s_start: f64,
) -> Result<(Cand<'a>, Vec<Step>), PositionError> {
    let cfg = ctx.cfg;
    let back_ids = [SurfaceId::BoosterSeatback, SurfaceId::BenchBack];
    let e0 = exts[0];
    // Steps 1-2: most reclined seed clear of the seatback.
    let mut chosen: Option<(Cand, Step)> = None;
    for &r in reclines.iter().rev() {
        let seed = find(r, e0)?;
        let c = Cand {
            seed,
            rot_deg: 0.0,
            s: s_start,
        };
        if ctx.min_gap(&ctx.place(&c)?, Filter::All, &back_ids) >= 0.0 {
            let st = Step::SelectBackAngle {
                recline_index: r,
                recline_deg: seed.recline_deg,
            };
            chosen = Some((c, st));
            break;
        }
    }
    if chosen.is_none() {
        let (r_min, r_max) = (reclines[0], *reclines.last().expect("non-empty"));
        'outer: for k in 1..=cfg.max_rotation_steps {
            for (r, sign) in [(r_min, -1.0), (r_max, 1.0)] {
                let seed = find(r, e0)?;
                let c = Cand {
                    seed,
                    rot_deg: sign * k as f64 * cfg.rotation_step_deg,
                    s: s_start,
                };
                if ctx.min_gap(&ctx.place(&c)?, Filter::All, &back_ids) >= 0.0 {
                    let st = Step::RotateModel {
                        recline_index: r,
                        rotation_deg: c.rot_deg,
                        increments: k,
                    };
                    chosen = Some((c, st));
                    break 'outer;
                }
            }
        }
    }
    let Some((mut cand, step2)) = chosen else {
        return Err(PositionError::SeatbackInterference {
            steps: cfg.max_rotation_steps,
            step_deg: cfg.rotation_step_deg,
        });
    };
    let mut steps = Vec::new();
    {
        let h = mid(&cand.seed.state, LandmarkId::PsisL, LandmarkId::PsisR);
        let rot = rot_y_deg(cand.rot_deg);
        let hp = mid(&cand.seed.state, LandmarkId::HPointL, LandmarkId::HPointR);
        let p0 = rot.transform_vector(&(h - hp)) + hp + ctx.axis * cand.s;
        let u = ctx.solve_normal_offset(&p0)?;
        steps.push(Step::TranslateToPsisGap {
            along_normal_mm: u,
            psis_gap_mm: ctx.target,
        });
    }
    steps.push(step2);

    // Steps 3-4: cushion segments 1 and 2.
    let clear = cfg.cushion_clearance_mm;
    for (segment, id, up_only) in [
        (1u8, SurfaceId::BoosterCushion1, false),
        (2u8, SurfaceId::BoosterCushion2, true),
    ] {
        let f = |s: f64| -> Result<f64, PositionError> {
            let p = ctx.place(&Cand { s, ..cand })?;
            Ok(ctx.min_gap(&p, Filter::NotLowerLegs, &[id]) - clear)
        };
        let f0 = f(cand.s)?;
        let step = if segment == 1 { "3" } else { "4" };
        let found = ctx.find_level(f, cand.s, f0, up_only, || PositionError::NoTranslation {
            step,
            surface: format!("{id:?}"),
            target_mm: clear,
            max_mm: cfg.max_translation_mm,
        })?;
        if let Some(s) = found {
            let along = s - cand.s;
            steps.push(if along > 0.0 {
                Step::RaiseAboveCushion {
                    segment,
                    along_axis_mm: along,
                }
            } else {
                Step::LowerToCushion {
                    segment,
                    along_axis_mm: along,
                }
            });
            cand.s = s;
        }
    }

    // Step 5: least leg extension clear of the booster and bench cushions.
    let leg_ids = [
        SurfaceId::BoosterCushion1,
        SurfaceId::BoosterCushion2,
        SurfaceId::BenchCushion,
    ];
    let lc = cfg.leg_clearance_mm;
    let r = cand.seed.recline_index;
    let mut picked = None;
    for &e in exts {
        let c = Cand {
            seed: find(r, e)?,
            ..cand
        };
        if ctx.min_gap(&ctx.place(&c)?, Filter::All, &leg_ids) >= lc - cfg.tolerance_mm {
            picked = Some(c);
            break;
        }
    }
    match picked {
        Some(c) => {
            steps.push(Step::SelectLegExtension {
                extension_index: c.seed.extension_index,
                knee_flexion_deg: c.seed.knee_flexion_deg,
            });
            cand = c;
        }
        None => {
            let last = *exts.last().expect("non-empty");
            cand.seed = find(r, last)?;
            let base = cand;
            let f = |s: f64| -> Result<f64, PositionError> {
                let p = ctx.place(&Cand { s, ..base })?;
                Ok(ctx.min_gap(&p, Filter::All, &leg_ids) - lc)
            };
            let f0 = f(cand.s)?;
            let found = ctx.find_level(f, cand.s, f0, true, || PositionError::NoTranslation {
                step: "5b",
                surface: "booster and bench cushions".into(),
                target_mm: lc,
                max_mm: cfg.max_translation_mm,
            })?;
            if let Some(s) = found {
                steps.push(Step::RaiseForLegs {
                    along_axis_mm: s - cand.s,
                });
                cand.s = s;
            }
        }
    }
    Ok((cand, steps))
}

fn finish(
    ctx: &Ctx,
    cand: Cand,
    placed: Placed,
    steps: Vec<Step>,
    passes: u32,
) -> Result<Placement, PositionError> {
    let mut gaps = Vec::with_capacity(placed.shapes.len() * ctx.surfaces.len());
    for (seg, k, shape) in &placed.shapes {
        for surf in &ctx.surfaces {
            let g = surf
                .slabs
                .iter()
                .map(|(slab, _)| geom::gap(shape, slab))
                .fold(f64::INFINITY, f64::min);
            gaps.push(ContactGap {
                segment: SegmentId::ALL[*seg],
                shape_index: *k as u32,
                surface: surf.id,
                gap_mm: g,
            });
        }
    }
    if let Some(worst) = gaps
        .iter()
        .filter(|g| g.gap_mm < 0.0)
        .min_by(|a, b| a.gap_mm.total_cmp(&b.gap_mm))
    {
        return Err(PositionError::FinalInterference {
            segment: format!("{:?}", worst.segment),
            surface: format!("{:?}", worst.surface),
            gap_mm: worst.gap_mm,
        });
    }
    let poses = transformed_poses(&cand.seed.state.poses, &placed.rot, &placed.t);
    let landmarks = ctx.model.landmark_points(&poses);
    let state = OccupantState { poses, landmarks };
    let psis = mid(&state, LandmarkId::PsisL, LandmarkId::PsisR);
    Ok(Placement {
        recline_index: cand.seed.recline_index,
        extension_index: cand.seed.extension_index,
        extra_rotation_deg: cand.rot_deg,
        transform: RigidTransform {
            rotation_wxyz: quat_arr(&placed.rot),
            translation_mm: arr3(&placed.t),
        },
        state,
        psis_gap_mm: ctx.psis_gap(&psis).0,
        gaps,
        steps_acted: steps,
        passes,
    })
}
