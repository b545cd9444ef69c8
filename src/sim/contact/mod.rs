//! Penalty contact between colliders (shapes on bodies) and faces (layers on bodies):
//! detection against each face's plane inside its polygon, Winkler-layer normal force from
//! the face law (`law.rs`) and the shape's cap (`cap.rs`), unloading hysteresis, damping as
//! a fraction of critical, and Coulomb friction through a stick spring that slips at
//! `mu N` (static coefficient while stuck, dynamic while sliding).

mod cap;
mod collider;
mod face;
mod law;

pub use cap::Cap;
pub use collider::{Collider, ColliderShape};
pub use face::Face;
pub use law::{Friction, NormalLaw, SoftLayer};

use face::PlacedFace;
pub(crate) use law::Knots;
use law::unloading_factor;

/// The law of face `f` at local thickness `h` (mm) in series with a soft layer.
pub(crate) fn knots_for(f: &Face, h: f64, soft: Option<SoftLayer>) -> Knots {
    Knots::new(&f.law, h, soft)
}

use super::body_set::BodySet;
use super::error::SimError;
use super::integration_parameters::IntegrationParameters;
use crate::geom::na::V3;

/// Gauss-Legendre points and weights on [-1, 1] (4 points) for capsule strips.
const GAUSS4: [(f64, f64); 4] = [
    (-0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
    (-0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.339_981_043_584_856_3, 0.652_145_154_862_546_1),
    (0.861_136_311_594_052_6, 0.347_854_845_137_453_9),
];

/// History of one contact point: deepest compression so far (hysteresis), stick-spring
/// extension (mm, world) and whether it is sliding.
#[derive(Debug, Clone, Default)]
struct PointState {
    delta_max: f64,
    stick_mm: V3,
    sliding: bool,
    /// Elastic energy stored (J), integrated along the path of the loading force.
    energy_j: f64,
    last_delta: f64,
    last_force: f64,
    /// In contact at this step (points that lift off lose their stick spring).
    active: bool,
}

impl PointState {
    /// Out of contact: no stick spring, no sliding; the deepest compression is kept (the
    /// layer's hysteresis remembers it).
    fn lift_off(&mut self) {
        self.stick_mm = V3::zeros();
        self.sliding = false;
        self.last_delta = 0.0;
        self.last_force = 0.0;
    }
}

/// One collider-face pair with its contact points' history and its last forces.
#[derive(Debug, Clone)]
pub struct ContactPair {
    pub collider: usize,
    pub face: usize,
    /// The other faces of the face's solid ([`Face::block`]).
    pub(crate) siblings: Vec<usize>,
    points: Vec<PointState>,
    /// Force on the collider's body at the last step (kN, world).
    pub force_kn: V3,
    /// Sum of normal forces (kN).
    pub normal_kn: f64,
    /// Deepest compression (mm) and largest compression / local thickness at the last step.
    pub max_depth_mm: f64,
    pub max_strain: f64,
    /// Points in contact at the last step.
    pub active_points: usize,
    /// Deepest compression over the whole run (mm).
    pub peak_depth_mm: f64,
    /// Tangent normal stiffness at the last step (kN/mm), for the stability check.
    pub stiffness_kn_per_mm: f64,
    /// Evaluated at least once since it was built (what touches at its first step is in
    /// contact, however deep: a run starting preloaded).
    evaluated: bool,
}

impl ContactPair {
    pub(crate) fn new(collider: usize, face: usize, siblings: Vec<usize>, n_points: usize) -> Self {
        Self {
            collider,
            face,
            siblings,
            points: vec![PointState::default(); n_points],
            force_kn: V3::zeros(),
            normal_kn: 0.0,
            max_depth_mm: 0.0,
            max_strain: 0.0,
            active_points: 0,
            peak_depth_mm: 0.0,
            stiffness_kn_per_mm: 0.0,
            evaluated: false,
        }
    }

    /// Elastic energy stored in the pair's compression (J), path-integrated.
    pub fn stored_energy_j(&self) -> f64 {
        self.points.iter().map(|p| p.energy_j).sum()
    }
}

/// A piece of a shape sunk into a face: where the force acts, how deep, what cap, which
/// contact point's history it uses.
pub(crate) struct Patch {
    point: V3,
    delta: f64,
    cap: Cap,
    state: usize,
}

pub(crate) fn place_face(f: &Face, bodies: &BodySet) -> PlacedFace {
    let b = &bodies[f.body];
    let vertices: Vec<V3> = f.vertices_mm.iter().map(|v| b.world_point(v)).collect();
    let normal = b.rotation.transform_vector(&f.normal_local());
    let mut lo = vertices[0];
    let mut hi = vertices[0];
    for v in &vertices {
        lo = lo.inf(v);
        hi = hi.sup(v);
    }
    let deepest = f.thickness_mm.max(1.0) * 2.0;
    let ext = normal.abs() * deepest;
    PlacedFace {
        thickness_origin: vertices[0],
        vertices,
        normal,
        thickness_mm: f.thickness_mm,
        thickness_gradient: b.rotation.transform_vector(&f.thickness_gradient),
        aabb: (lo - ext, hi + ext),
    }
}

fn overlaps(a: &(V3, V3), b: &(V3, V3)) -> bool {
    (0..3).all(|k| a.0[k] <= b.1[k] && b.0[k] <= a.1[k])
}

/// An ellipsoid collider's world centre and its matrix `R diag(a^2) R^T` (the support
/// radius along a unit `n` is `sqrt(n . M n)`).
fn ellipsoid_in_world(
    b: &super::body::RigidBody,
    centre_mm: &V3,
    rotation: &crate::geom::na::Q,
    semi_axes_mm: &V3,
) -> (V3, nalgebra::Matrix3<f64>) {
    let rot = (b.rotation * rotation).to_rotation_matrix();
    let m = rot.matrix()
        * nalgebra::Matrix3::from_diagonal(&semi_axes_mm.component_mul(semi_axes_mm))
        * rot.matrix().transpose();
    (b.world_point(centre_mm), m)
}

/// World bounding box of a collider at its body's pose: the box `patches` tests each face
/// against, computed once per step for all the collider's pairs.
pub(crate) fn collider_aabb(c: &Collider, bodies: &BodySet) -> (V3, V3) {
    let b = &bodies[c.body];
    match &c.shape {
        ColliderShape::Ellipsoid {
            centre_mm,
            rotation,
            semi_axes_mm,
        } => {
            let (centre, m) = ellipsoid_in_world(b, centre_mm, rotation, semi_axes_mm);
            let r_ext = V3::new(m[(0, 0)].sqrt(), m[(1, 1)].sqrt(), m[(2, 2)].sqrt());
            (centre - r_ext, centre + r_ext)
        }
        ColliderShape::Capsule {
            p0_mm,
            p1_mm,
            radius_mm,
        } => {
            let (p0, p1) = (b.world_point(p0_mm), b.world_point(p1_mm));
            let rv = V3::repeat(*radius_mm);
            (p0.inf(&p1) - rv, p0.sup(&p1) + rv)
        }
        ColliderShape::Nodes { points_mm, .. } => {
            let r = b.rotation.to_rotation_matrix();
            let base = b.com_mm - r * b.mass.com_local_mm;
            let mut lo = V3::repeat(f64::INFINITY);
            let mut hi = V3::repeat(f64::NEG_INFINITY);
            for p in points_mm {
                let w = base + r * p;
                lo = lo.inf(&w);
                hi = hi.sup(&w);
            }
            (lo, hi)
        }
    }
}

/// Patches of a collider against a placed face (whose box its own box overlaps: the caller
/// tests [`collider_aabb`] once per step). `siblings`, the other faces of the face's solid,
/// take a shape that sinks less deep into one of them: inside a solid only the shallowest of
/// its faces pushes a shape out (a pelvis sunk below the cushion front's top edge is held up
/// by the top, not thrown forward out of the front at its whole depth behind it).
fn patches(
    c: &Collider,
    pf: &PlacedFace,
    placed: &[PlacedFace],
    siblings: &[usize],
    bodies: &BodySet,
    out: &mut Vec<Patch>,
) {
    let start = out.len();
    shape_patches(c, pf, bodies, out);
    // nodes have their own rule (`IntegrationParameters::side_entry_strain`)
    if siblings.is_empty() || out.len() == start || matches!(c.shape, ColliderShape::Nodes { .. }) {
        return;
    }
    let depth = |ps: &[Patch]| ps.iter().map(|p| p.delta).fold(0.0, f64::max);
    let mine = depth(&out[start..]);
    let mut other = Vec::new();
    for &j in siblings {
        other.clear();
        shape_patches(c, &placed[j], bodies, &mut other);
        let d = depth(&other);
        if d > 0.0 && d < mine {
            out.truncate(start);
            return;
        }
    }
}

/// How deep a node at world point `w` is in a face's layer, if it is in it: behind the
/// plane, within twice the local thickness, over the polygon.
fn node_depth(pf: &PlacedFace, w: &V3) -> Option<f64> {
    let d = pf.height(w);
    (d < 0.0 && -d <= 2.0 * pf.thickness_at(w) && pf.contains(&(w - pf.normal * d))).then_some(-d)
}

/// The patches of a collider's shape against one face.
fn shape_patches(c: &Collider, pf: &PlacedFace, bodies: &BodySet, out: &mut Vec<Patch>) {
    let b = &bodies[c.body];
    let n = pf.normal;
    match &c.shape {
        ColliderShape::Ellipsoid {
            centre_mm,
            rotation,
            semi_axes_mm,
        } => {
            let (centre, m) = ellipsoid_in_world(b, centre_mm, rotation, semi_axes_mm);
            let mn = m * n;
            let r_n = n.dot(&mn).sqrt();
            let deepest = centre - mn / r_n;
            let delta = -pf.height(&deepest);
            if delta <= 0.0 || delta >= 2.0 * r_n {
                return;
            }
            let on_plane = deepest + n * delta;
            if !pf.contains(&on_plane) {
                return;
            }
            out.push(Patch {
                point: deepest + (centre - deepest) * (delta / (3.0 * r_n)),
                delta,
                cap: Cap::Ellipsoid {
                    abc: semi_axes_mm.x * semi_axes_mm.y * semi_axes_mm.z,
                    r_n,
                },
                state: 0,
            });
        }
        ColliderShape::Capsule {
            p0_mm,
            p1_mm,
            radius_mm,
        } => {
            let r = *radius_mm;
            let (p0, p1) = (b.world_point(p0_mm), b.world_point(p1_mm));
            let (d0, d1) = (pf.height(&p0), pf.height(&p1));
            for (p, d) in [(p0, d0), (p1, d1)] {
                let delta = r - d;
                if delta > 0.0 && delta < 2.0 * r && pf.contains(&(p - n * d)) {
                    out.push(Patch {
                        point: p - n * r,
                        delta,
                        cap: Cap::HalfSphere { radius: r },
                        state: 0,
                    });
                }
            }
            // wetted part of the core: depth r - d(l) > 0, l in [0, 1]
            let (mut la, mut lb) = (0.0, 1.0);
            let slope = d1 - d0;
            if slope.abs() < 1e-12 {
                if r - d0 <= 0.0 {
                    return;
                }
            } else {
                let l_star = (r - d0) / slope; // depth zero
                if slope > 0.0 {
                    lb = l_star.min(1.0);
                } else {
                    la = l_star.max(0.0);
                }
                if lb <= la {
                    return;
                }
            }
            let len = (p1 - p0).norm();
            for (x, w) in GAUSS4 {
                let l = la + (lb - la) * (x + 1.0) / 2.0;
                let q = p0 + (p1 - p0) * l;
                let d = d0 + slope * l;
                let delta = r - d;
                if delta <= 0.0 || delta >= 2.0 * r || !pf.contains(&(q - n * d)) {
                    continue;
                }
                out.push(Patch {
                    point: q - n * r,
                    delta,
                    cap: Cap::Strip {
                        length: w / 2.0 * (lb - la) * len,
                        radius: r,
                    },
                    state: 0,
                });
            }
        }
        ColliderShape::Nodes {
            points_mm,
            areas_mm2,
        } => {
            let r = b.rotation.to_rotation_matrix();
            let base = b.com_mm - r * b.mass.com_local_mm;
            let (lo, hi) = pf.aabb;
            for (i, (p, a)) in points_mm.iter().zip(areas_mm2).enumerate() {
                let w = base + r * p;
                if (0..3).any(|k| w[k] < lo[k] || w[k] > hi[k]) {
                    continue;
                }
                let Some(depth) = node_depth(pf, &w) else {
                    continue;
                };
                out.push(Patch {
                    point: w + n * depth,
                    delta: depth,
                    cap: Cap::Column { area: *a },
                    state: i,
                });
            }
        }
    }
}

/// Forces of one pair; returns (force on the collider body, its dissipative share, world
/// point) pieces.
#[allow(clippy::too_many_arguments)]
pub(crate) fn pair_forces(
    pair: &mut ContactPair,
    c: &Collider,
    f: &Face,
    placed: &[PlacedFace],
    bodies: &BodySet,
    dt: f64,
    params: &IntegrationParameters,
    time_ms: f64,
    collider_box: &(V3, V3),
    scratch: &mut Vec<Patch>,
    out: &mut Vec<(V3, V3, V3)>,
) -> Result<(), SimError> {
    scratch.clear();
    pair.force_kn = V3::zeros();
    pair.normal_kn = 0.0;
    pair.max_depth_mm = 0.0;
    pair.max_strain = 0.0;
    pair.active_points = 0;
    pair.stiffness_kn_per_mm = 0.0;
    let pf = &placed[pair.face];
    if overlaps(collider_box, &pf.aabb) {
        patches(c, pf, placed, &pair.siblings, bodies, scratch);
    }
    if scratch.is_empty() {
        pair.points.iter_mut().for_each(PointState::lift_off);
        pair.evaluated = true;
        return Ok(());
    }
    for s in &mut pair.points {
        s.active = false;
    }
    let bc = &bodies[c.body];
    let bf = &bodies[f.body];
    let inv = bc.inv_mass() + bf.inv_mass();
    let m_eff = if inv > 0.0 { 1.0 / inv } else { 0.0 };
    let n = pf.normal;
    // A node clear of the face at the last step and now deep in it came in over the layer's
    // edge: the face it crossed holds it, this one leaves it alone. At a run's start (what
    // touches is preloaded) a node inside a solid belongs to the face it is least deep in.
    if matches!(c.shape, ColliderShape::Nodes { .. }) {
        let points = &pair.points;
        if pair.evaluated {
            scratch.retain(|p| {
                if points[p.state].last_delta > 0.0 {
                    return true;
                }
                let closing = (bf.point_velocity(&p.point) - bc.point_velocity(&p.point)).dot(&n);
                let limit = params.side_entry_strain * pf.thickness_at(&p.point)
                    + 2.0 * closing.max(0.0) * dt;
                p.delta <= limit
            });
        } else if !pair.siblings.is_empty() {
            scratch.retain(|p| {
                let w = p.point - n * p.delta;
                !pair
                    .siblings
                    .iter()
                    .any(|&j| node_depth(&placed[j], &w).is_some_and(|d| d < p.delta))
            });
        }
    }
    pair.evaluated = true;
    // Elastic forces per patch, grouped by contact point.
    let mut groups: Vec<(usize, f64, f64, f64, V3)> = Vec::new(); // state, F, K, depth, F-weighted point
    let mut k_all = 0.0;
    let mut knots: Option<(f64, Knots)> = None;
    for p in scratch.iter() {
        let h = pf.thickness_at(&p.point);
        if knots.as_ref().is_none_or(|(hk, _)| *hk != h) {
            knots = Some((h, Knots::new(&f.law, h, c.soft_layer)));
        }
        let knots_h = &knots.as_ref().expect("set above").1;
        // the face layer's own share of the compression (a shape's soft layer takes the rest)
        let strain = knots_h.layer_strain(p.delta, h);
        if strain > params.max_compression_fraction {
            return Err(SimError::RunawayPenetration {
                time_ms,
                collider: c.name.clone(),
                face: f.name.clone(),
                depth_mm: p.delta,
                thickness_mm: h,
            });
        }
        pair.max_depth_mm = pair.max_depth_mm.max(p.delta);
        pair.max_strain = pair.max_strain.max(strain);
        let (fe, ke) = knots_h.force(&p.cap, p.delta);
        k_all += ke;
        // a contact point's patches come out of `patches` one after the other
        match groups.last_mut().filter(|g| g.0 == p.state) {
            Some(g) => {
                g.1 += fe;
                g.2 += ke;
                g.3 = g.3.max(p.delta);
                g.4 += p.point * fe;
            }
            None => groups.push((p.state, fe, ke, p.delta, p.point * fe)),
        }
    }
    pair.peak_depth_mm = pair.peak_depth_mm.max(pair.max_depth_mm);
    pair.stiffness_kn_per_mm = k_all;
    // a softening foam (a falling stress) can make the tangent stiffness negative: no damping
    let c_total = 2.0 * f.damping_ratio * (k_all * m_eff).max(0.0).sqrt();
    for (state, fe, ke, depth, weighted) in groups {
        let point = if fe > 0.0 {
            weighted / fe
        } else {
            scratch
                .iter()
                .find(|p| p.state == state)
                .map_or(V3::zeros(), |p| p.point)
        };
        let s = &mut pair.points[state];
        s.active = true;
        s.delta_max = s.delta_max.max(depth);
        let fe = fe * unloading_factor(&f.law, depth, s.delta_max);
        s.energy_j += 0.5 * (fe + s.last_force) * (depth - s.last_delta);
        s.last_delta = depth;
        s.last_force = fe;
        let v_rel = bc.point_velocity(&point) - bf.point_velocity(&point);
        let closing = -v_rel.dot(&n);
        let c_here = if k_all > 0.0 {
            c_total * ke / k_all
        } else {
            0.0
        };
        let fn_ = (fe + c_here * closing).max(0.0);
        let mut force = n * fn_;
        // beyond the elastic force, the normal force and the friction dissipate
        let mut dissipative = n * (fn_ - fe);
        // friction: stick spring in the tangent plane, slipping at mu N
        let fr = &f.friction;
        if fr.static_coef > 0.0 && fn_ > 0.0 {
            let v_t = v_rel - n * v_rel.dot(&n);
            let mut stick = s.stick_mm - n * s.stick_mm.dot(&n) + v_t * dt;
            let k_t = fr.tangential_stiffness_ratio * ke;
            // the pair's critical damping in shear, shared by the points like their stiffness
            let c_t = 2.0
                * f.damping_ratio
                * (fr.tangential_stiffness_ratio * k_all * m_eff)
                    .max(0.0)
                    .sqrt()
                * if k_all > 0.0 { ke / k_all } else { 0.0 };
            let trial = -(stick * k_t) - v_t * c_t;
            let mu = if s.sliding {
                fr.dynamic_coef
            } else {
                fr.static_coef
            };
            let ft = if trial.norm() > mu * fn_ {
                let dir = trial / trial.norm();
                s.sliding = true;
                let ft = dir * (fr.dynamic_coef * fn_);
                if k_t > 0.0 {
                    stick = -ft / k_t;
                }
                ft
            } else {
                s.sliding = false;
                trial
            };
            s.stick_mm = stick;
            dissipative += ft;
            force += ft;
        }
        pair.force_kn += force;
        pair.normal_kn += fn_;
        pair.active_points += 1;
        out.push((force, dissipative, point));
    }
    for s in pair.points.iter_mut().filter(|s| !s.active) {
        s.lift_off();
    }
    Ok(())
}
