//! The world: bodies, joints, colliders and faces, and the explicit integrator
//! (semi-implicit Euler: velocities from forces, then positions from the new velocities;
//! angular momentum integrated and the orientation advanced by the exponential map).
//!
//! Checks each step: every state finite; kinetic energy within the passive bound (initial
//! kinetic energy + work of gravity + work of prescribed bodies: joints start at their
//! stress-free angles and contacts unloaded, so any excess is numerical energy growth);
//! compression within each face's thickness; and every active contact's current tangent
//! stiffness still stable at the time step.

use nalgebra::{Matrix3, UnitQuaternion};

use super::belt::Belt;
use super::body::{BodyStatus, RigidBody};
use super::body_set::{BodyHandle, BodySet};
use super::contact::{
    Cap, Collider, ColliderShape, ContactPair, Face, collider_aabb, pair_forces, place_face,
};
use super::curve::Curve;
use super::error::SimError;
use super::integration_parameters::IntegrationParameters;
use super::joint::{Joint, JointSet};
use crate::geom::na::V3;

/// The world's energy account (J), see [`World::energies`]. Stored energies are what the
/// springs hold now (joints' penalties and rotational springs; belt webbing and node
/// contacts); a face contact's is the work its elastic force did on the compression,
/// hysteresis included. Dissipated energies are integrated from the dampers' and friction's
/// power. `total - external_work_j` stays constant up to the time integration's error.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Energies {
    pub kinetic_j: f64,
    /// Stored in the joints' penalties and rotational springs.
    pub joints_j: f64,
    /// Stored in the face contacts (the work their elastic forces did, hysteresis included).
    pub contacts_j: f64,
    /// Stored in the belts' stretched webbing and node contacts.
    pub belts_j: f64,
    /// Taken by the dissipative forces on the bodies (joint dampers, mass damping, contact
    /// damping and friction, the belts' reactions).
    pub dissipated_bodies_j: f64,
    /// Taken by the dissipative forces on the belt nodes.
    pub dissipated_belt_nodes_j: f64,
    /// Taken by the flow through rings and retractors (capstan friction, remeshing).
    pub dissipated_belt_flow_j: f64,
    /// Taken by the webbing's hysteresis (yield onto its loading curve).
    pub dissipated_belt_hysteresis_j: f64,
    /// Gravity and body loads, prescribed bodies, the retractors.
    pub external_work_j: f64,
}

impl Energies {
    /// Kinetic plus stored plus dissipated (J).
    pub fn total_j(&self) -> f64 {
        self.kinetic_j
            + self.joints_j
            + self.contacts_j
            + self.belts_j
            + self.dissipated_bodies_j
            + self.dissipated_belt_nodes_j
            + self.dissipated_belt_flow_j
            + self.dissipated_belt_hysteresis_j
    }
}

/// The stable time step estimate and the element that limits it.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeStep {
    pub stable_ms: f64,
    pub limited_by: String,
}

/// What a run did: steps, time step, energies and when the system came to rest.
#[derive(Debug, Clone, PartialEq)]
pub struct RunSummary {
    pub steps: u64,
    pub dt_ms: f64,
    pub stable: TimeStep,
    pub end_time_ms: f64,
    pub final_kinetic_j: f64,
    pub peak_kinetic_j: f64,
    /// Time after which kinetic energy stayed below the rest threshold (`None`: it did not).
    pub rest_time_ms: Option<f64>,
    /// `(t ms, kinetic energy J)` every history interval.
    pub history: Vec<[f64; 2]>,
}

/// Stable step of a belt (ms): its stiffest node oscillator and its mass damping, and
/// which of the two limits it.
fn belt_stable(belt: &Belt) -> (f64, &'static str) {
    let (k, m, c) = belt.stable_oscillator();
    let webbing = critical(k, m, c);
    let d = belt.params.mass_damping_per_ms;
    let damping = if d > 0.0 { 2.0 / d } else { f64::INFINITY };
    if damping < webbing {
        (damping, "mass damping")
    } else {
        (webbing, "webbing")
    }
}

/// Critical time step of an oscillator `k/m` with damping `c` (ms).
fn critical(k: f64, m: f64, c: f64) -> f64 {
    if k <= 0.0 || m <= 0.0 || !m.is_finite() {
        return f64::INFINITY;
    }
    let w = (k / m).sqrt();
    let z = c / (2.0 * (k * m).sqrt());
    2.0 / w * ((1.0 + z * z).sqrt() - z)
}

/// A uniform acceleration field `direction * curve(t)` (mm/ms^2) on every dynamic body: the
/// inertial load of a moving reference frame. Its work counts in the energy bound like
/// gravity's.
#[derive(Debug, Clone, PartialEq)]
pub struct BodyLoad {
    /// Acceleration per unit of the curve (mm/ms^2).
    pub direction_mm_ms2: V3,
    /// Multiplier over time (ms).
    pub curve: Curve,
}

/// The multibody world.
#[derive(Debug, Clone)]
pub struct World {
    pub bodies: BodySet,
    pub joints: JointSet,
    pub colliders: Vec<Collider>,
    pub faces: Vec<Face>,
    pub pairs: Vec<ContactPair>,
    pub belts: Vec<Belt>,
    /// Gravity multiplier over time (a `*LOAD_BODY_Z` curve).
    pub gravity_scale: Curve,
    /// Time-varying body loads added to gravity on every dynamic body and belt node (a
    /// `*LOAD_BODY_X` sled pulse in the frame of a decelerating vehicle, say).
    pub body_loads: Vec<BodyLoad>,
    pub time_ms: f64,
    /// Work done on the system by gravity and by prescribed bodies so far (J).
    pub gravity_work_j: f64,
    pub prescribed_work_j: f64,
    /// Impulse (kg mm/ms) on the dynamic bodies and belt nodes from outside them so far:
    /// gravity, body loads and mass damping, and the reactions of fixed and prescribed
    /// bodies. The system's linear momentum ([`World::momentum`]) changes by exactly this
    /// when every internal force has its reaction.
    pub external_impulse: V3,
    /// Energy (J) the dissipative forces on the bodies took so far (joint dampers, mass
    /// damping, contact damping and friction, the belts' damping and friction reactions),
    /// integrated over each step at the bodies' mean velocities (what their kinetic energy
    /// lost to them); the belts keep their nodes' share.
    pub dissipated_bodies_j: f64,
    initial_kinetic_j: f64,
    /// Force on each body from the rest of the system at the last step (kN): the reaction
    /// on fixed and prescribed bodies.
    pub last_force_kn: Vec<V3>,
    prepared: bool,
    /// The bodies carried forward to a belt substep (scratch of [`World::step`]).
    predicted: BodySet,
}

impl Default for World {
    fn default() -> Self {
        Self::new()
    }
}

impl World {
    /// An empty world with constant gravity scale 1.
    pub fn new() -> Self {
        Self {
            bodies: BodySet::default(),
            joints: JointSet::default(),
            colliders: Vec::new(),
            faces: Vec::new(),
            pairs: Vec::new(),
            belts: Vec::new(),
            gravity_scale: Curve::constant(1.0),
            body_loads: Vec::new(),
            time_ms: 0.0,
            gravity_work_j: 0.0,
            prescribed_work_j: 0.0,
            external_impulse: V3::zeros(),
            dissipated_bodies_j: 0.0,
            initial_kinetic_j: 0.0,
            last_force_kn: Vec::new(),
            prepared: false,
            predicted: BodySet::default(),
        }
    }

    /// Add a body.
    pub fn add_body(&mut self, b: RigidBody) -> BodyHandle {
        self.prepared = false;
        self.bodies.insert(b)
    }

    /// Add a joint; spherical and revolute joints take their current angle as neutral.
    pub fn add_joint(&mut self, name: impl Into<String>, mut j: Joint) {
        j.set_neutral_from(&self.bodies);
        self.joints.insert(name, j);
    }

    /// Add a collider.
    pub fn add_collider(&mut self, c: Collider) {
        self.prepared = false;
        self.colliders.push(c);
    }

    /// Add a face.
    pub fn add_face(&mut self, f: Face) {
        self.prepared = false;
        self.faces.push(f);
    }

    /// Add a belt.
    pub fn add_belt(&mut self, b: Belt) {
        self.prepared = false;
        self.belts.push(b);
    }

    /// Start a new run from the current state: time and work back to zero, contact pairs
    /// and the passive energy bound rebuilt at the next step (after a preparatory phase,
    /// say, with some bodies held fixed).
    pub fn restart(&mut self) {
        self.time_ms = 0.0;
        self.gravity_work_j = 0.0;
        self.prescribed_work_j = 0.0;
        self.external_impulse = V3::zeros();
        self.dissipated_bodies_j = 0.0;
        for b in &mut self.belts {
            b.retractor_work_j = 0.0;
            b.dissipated_nodes_j = 0.0;
            b.dissipated_flow_j = 0.0;
            b.dissipated_hysteresis_j = 0.0;
        }
        self.prepared = false;
    }

    /// Build the contact pairs (every collider with every face it touches on another body,
    /// one of the two dynamic) and record the initial kinetic energy.
    pub fn prepare(&mut self) {
        if self.prepared {
            return;
        }
        self.pairs.clear();
        for (ci, c) in self.colliders.iter().enumerate() {
            for (fi, f) in self.faces.iter().enumerate() {
                if c.groups & f.touches == 0 || c.body == f.body {
                    continue;
                }
                if !self.bodies[c.body].is_dynamic() && !self.bodies[f.body].is_dynamic() {
                    continue;
                }
                let siblings = (0..self.faces.len())
                    .filter(|&j| {
                        j != fi
                            && f.block != 0
                            && self.faces[j].block == f.block
                            && self.faces[j].body == f.body
                    })
                    .collect();
                self.pairs
                    .push(ContactPair::new(ci, fi, siblings, c.shape.point_count()));
            }
        }
        // the passive bound starts from the kinetic energy and what belts store in contact
        // and in their stretch
        self.initial_kinetic_j = self.kinetic_energy_j()
            + self
                .belts
                .iter()
                .map(|b| b.stored_contact_energy_j(&self.bodies) + b.stored_elastic_energy_j())
                .sum::<f64>();
        self.last_force_kn = vec![V3::zeros(); self.bodies.len()];
        self.prepared = true;
    }

    /// Acceleration field at time `t_ms` (mm/ms^2): gravity times its scale plus the body
    /// loads.
    pub fn field_mm_ms2(&self, p: &IntegrationParameters, t_ms: f64) -> V3 {
        p.gravity_mm_ms2 * self.gravity_scale.at(t_ms)
            + self
                .body_loads
                .iter()
                .map(|l| l.direction_mm_ms2 * l.curve.at(t_ms))
                .sum::<V3>()
    }

    /// Total kinetic energy of the dynamic bodies and the belts' nodes (J).
    pub fn kinetic_energy_j(&self) -> f64 {
        self.bodies
            .iter()
            .filter(|(_, b)| b.is_dynamic())
            .map(|(_, b)| b.kinetic_energy_j())
            .sum::<f64>()
            + self.belts.iter().map(Belt::kinetic_energy_j).sum::<f64>()
    }

    fn min_inertia(b: &RigidBody) -> f64 {
        if b.is_dynamic() && !b.rotation_locked {
            b.mass.min_principal_kg_mm2()
        } else {
            f64::INFINITY
        }
    }

    fn mass_of(b: &RigidBody) -> f64 {
        if b.is_dynamic() {
            b.mass.mass_kg
        } else {
            f64::INFINITY
        }
    }

    /// Largest translational compliance (1/kg) of body `b` at the point `local_mm` of its
    /// reference frame: `1/m + max over unit n of (r x n)^T I^-1 (r x n)` (`r` from the
    /// centre of mass), the largest eigenvalue of `[r]x^T I^-1 [r]x`; 0 for a fixed or
    /// prescribed body.
    fn point_compliance(b: &RigidBody, local_mm: &V3) -> f64 {
        if !b.is_dynamic() {
            return 0.0;
        }
        let r = b.world_point(local_mm) - b.com_mm;
        let rx = r.cross_matrix();
        let a = rx.transpose() * b.inv_inertia_world() * rx;
        let rot = a.symmetric_eigenvalues().max().max(0.0);
        1.0 / b.mass.mass_kg + rot
    }

    /// Stable time step: the smallest critical step of every joint (translational penalty
    /// on the effective mass at its anchors, rotational law on the reduced smallest
    /// principal inertia),
    /// every contact pair at half its allowed compression, and the mass damping.
    pub fn stable_time_step(&mut self, p: &IntegrationParameters) -> TimeStep {
        self.prepare();
        let mut best = TimeStep {
            stable_ms: f64::INFINITY,
            limited_by: "nothing".into(),
        };
        let mut consider = |dt: f64, what: String| {
            if dt < best.stable_ms {
                best = TimeStep {
                    stable_ms: dt,
                    limited_by: what,
                };
            }
        };
        let reduced = |a: f64, b: f64| 1.0 / (1.0 / a + 1.0 / b);
        for e in self.joints.iter() {
            let (kt, ct, kr, cr, b1, b2) = e.joint.stiffness();
            let (a1, a2) = e.joint.anchors();
            let i1 = Self::min_inertia(&self.bodies[b1]);
            let i2 = b2.map_or(f64::INFINITY, |h| Self::min_inertia(&self.bodies[h]));
            // the penalty acts at the anchors: the mass it moves is the effective mass there
            let c1 = Self::point_compliance(&self.bodies[b1], &a1);
            let c2 = b2.map_or(0.0, |h| {
                Self::point_compliance(&self.bodies[h], &a2.unwrap_or_default())
            });
            consider(
                critical(kt, 1.0 / (c1 + c2), ct),
                format!("joint {} (translation)", e.name),
            );
            consider(
                critical(kr, reduced(i1, i2), cr),
                format!("joint {} (rotation)", e.name),
            );
        }
        for pair in &self.pairs {
            let c = &self.colliders[pair.collider];
            let f = &self.faces[pair.face];
            let m = reduced(
                Self::mass_of(&self.bodies[c.body]),
                Self::mass_of(&self.bodies[f.body]),
            );
            let k = contact_stiffness_bound(c, f, p.max_compression_fraction * 0.5);
            let cc = 2.0 * f.damping_ratio * (k * m).sqrt();
            consider(
                critical(k, m, cc),
                format!("contact {} on {}", c.name, f.name),
            );
        }
        // subcycled belts take their own substeps
        for belt in self.belts.iter().filter(|_| !p.subcycle_belts) {
            let (dt, what) = belt_stable(belt);
            consider(dt, format!("belt {} ({what})", belt.name));
        }
        for (_, b) in self.bodies.iter() {
            let d = b.mass_damping_per_ms.max();
            if d > 0.0 {
                consider(2.0 / d, format!("mass damping of {}", b.name));
            }
        }
        best
    }

    /// Advance one step of `dt` ms.
    pub fn step(&mut self, dt: f64, p: &IntegrationParameters) -> Result<(), SimError> {
        self.prepare();
        let t = self.time_ms;
        let g = self.field_mm_ms2(p, t);
        let mut external = V3::zeros();
        for b in self.bodies.iter_mut() {
            b.force = V3::zeros();
            b.torque = V3::zeros();
            b.dissipative_force = V3::zeros();
            b.dissipative_torque = V3::zeros();
            if b.is_dynamic() {
                let m = b.mass.mass_kg;
                let drag = b.mass_damping_per_ms.component_mul(&b.velocity) * m;
                let drag_torque = b.mass_damping_torque();
                b.force += g * m - drag;
                external += b.force;
                b.torque += drag_torque;
                b.dissipative_force -= drag;
                b.dissipative_torque += drag_torque;
            }
        }
        for e in self.joints.iter_mut() {
            let w = e.joint.wrenches(&self.bodies);
            // a contact joint apart applies nothing
            e.last_force_kn = w.first().map_or(V3::zeros(), |x| x.force);
            for x in w {
                let b = &mut self.bodies[x.body];
                b.apply_force_at(&x.force, &x.at);
                b.apply_torque(&x.torque);
                b.record_dissipative_at(&x.damping_force, &x.at);
                b.dissipative_torque += x.damping_torque;
            }
        }
        let placed: Vec<_> = self
            .faces
            .iter()
            .map(|f| place_face(f, &self.bodies))
            .collect();
        let boxes: Vec<(V3, V3)> = self
            .colliders
            .iter()
            .map(|c| collider_aabb(c, &self.bodies))
            .collect();
        let mut scratch = Vec::new();
        let mut out = Vec::new();
        for pair in &mut self.pairs {
            let c = &self.colliders[pair.collider];
            let f = &self.faces[pair.face];
            out.clear();
            pair_forces(
                pair,
                c,
                f,
                &placed,
                &self.bodies,
                dt,
                p,
                t,
                &boxes[pair.collider],
                &mut scratch,
                &mut out,
            )?;
            for (force, dissipative, at) in &out {
                self.bodies[c.body].apply_force_at(force, at);
                self.bodies[f.body].apply_force_at(&-force, at);
                self.bodies[c.body].record_dissipative_at(dissipative, at);
                self.bodies[f.body].record_dissipative_at(&-dissipative, at);
            }
        }
        // subcycled belts: (external force, gravity power) averaged over their substeps
        let mut subcycled: Vec<Option<(V3, f64)>> = Vec::with_capacity(self.belts.len());
        for bi in 0..self.belts.len() {
            let n = if p.subcycle_belts {
                (dt / (p.dt_safety * belt_stable(&self.belts[bi]).0)).ceil()
            } else {
                1.0
            };
            if n > 1.0 && n.is_finite() {
                subcycled.push(Some(self.subcycle_belt(bi, n as usize, dt, p)?));
            } else {
                let belt = &mut self.belts[bi];
                belt.update_points(&self.bodies, dt);
                belt.flow(&self.bodies);
                belt.forces(&mut self.bodies, g, dt, t)?;
                subcycled.push(None);
            }
        }
        // integrate
        let mut gravity_power = 0.0;
        let mut prescribed_power = 0.0;
        let mut dissipated_power = 0.0;
        for (i, b) in self.bodies.iter_mut().enumerate() {
            self.last_force_kn[i] = b.force;
            match &b.status {
                BodyStatus::Dynamic => {
                    let v_old = b.velocity;
                    let w_old = b.angular_velocity;
                    b.velocity += b.force * (dt / b.mass.mass_kg);
                    gravity_power += b.mass.mass_kg * g.dot(&(v_old + b.velocity)) * 0.5;
                    if !b.rotation_locked {
                        let iw = world_inertia(b);
                        let l = iw * b.angular_velocity + b.torque * dt;
                        let w_mid = b.inv_inertia_world() * l;
                        b.rotation = UnitQuaternion::from_scaled_axis(w_mid * dt) * b.rotation;
                        b.rotation.renormalize();
                        b.angular_velocity = b.inv_inertia_world() * l;
                    } else {
                        b.angular_velocity = V3::zeros();
                    }
                    dissipated_power -= 0.5
                        * (b.dissipative_force.dot(&(v_old + b.velocity))
                            + b.dissipative_torque.dot(&(w_old + b.angular_velocity)));
                    b.com_mm += b.velocity * dt;
                }
                BodyStatus::Fixed => {
                    external -= b.force;
                    b.velocity = V3::zeros();
                    b.angular_velocity = V3::zeros();
                }
                BodyStatus::Prescribed { axis, velocity } => {
                    external -= b.force;
                    let v_old = b.velocity;
                    b.velocity = axis * velocity.at(t + dt);
                    b.angular_velocity = V3::zeros();
                    prescribed_power -= b.force.dot(&(v_old + b.velocity)) * 0.5;
                    b.com_mm += b.velocity * dt;
                }
            }
        }
        for (belt, sub) in self.belts.iter_mut().zip(subcycled) {
            match sub {
                Some((force, power)) => {
                    external += force;
                    gravity_power += power;
                }
                None => {
                    external += belt.external_force_kn;
                    gravity_power += belt.integrate(dt, g);
                }
            }
        }
        self.external_impulse += external * dt;
        self.gravity_work_j += gravity_power * dt;
        self.prescribed_work_j += prescribed_power * dt;
        self.dissipated_bodies_j += dissipated_power * dt;
        self.time_ms = t + dt;
        self.check(dt, p)
    }

    /// Belt `bi` through `n` substeps of the step `dt`: at substep `j` the bodies stand
    /// where their velocities carry them in `j dt / n` (the field at that time), the belt's
    /// reactions on them are accumulated as their mean over the substeps and added to the
    /// bodies' forces. Returns the belt's mean external force (kN) and the mean power of the
    /// field on its nodes (kN mm/ms), both to be multiplied by `dt` like a body's.
    fn subcycle_belt(
        &mut self,
        bi: usize,
        n: usize,
        dt: f64,
        p: &IntegrationParameters,
    ) -> Result<(V3, f64), SimError> {
        let h = dt / n as f64;
        let w = 1.0 / n as f64;
        if self.predicted.len() != self.bodies.len() {
            self.predicted = self.bodies.clone();
        }
        // what a body is (status, mass) may have changed since the last step
        for ((_, b), q) in self.bodies.iter().zip(self.predicted.iter_mut()) {
            if q.status != b.status {
                q.status = b.status.clone();
            }
            q.mass.clone_from(&b.mass);
            q.inv_inertia_local = b.inv_inertia_local;
            q.rotation_locked = b.rotation_locked;
        }
        let mut force = V3::zeros();
        let mut power = 0.0;
        for j in 0..n {
            let tau = j as f64 * h;
            for ((_, b), q) in self.bodies.iter().zip(self.predicted.iter_mut()) {
                q.com_mm = b.com_mm + b.velocity * tau;
                q.rotation =
                    UnitQuaternion::from_scaled_axis(b.angular_velocity * tau) * b.rotation;
                q.velocity = b.velocity;
                q.angular_velocity = b.angular_velocity;
                q.force = V3::zeros();
                q.torque = V3::zeros();
                q.dissipative_force = V3::zeros();
                q.dissipative_torque = V3::zeros();
            }
            let t = self.time_ms + tau;
            let g = self.field_mm_ms2(p, t);
            let belt = &mut self.belts[bi];
            belt.update_points(&self.predicted, h);
            belt.flow(&self.predicted);
            belt.forces(&mut self.predicted, g, h, t)?;
            force += belt.external_force_kn * w;
            power += belt.integrate(h, g) * w;
            for (b, (_, q)) in self.bodies.iter_mut().zip(self.predicted.iter()) {
                b.force += q.force * w;
                b.torque += q.torque * w;
                b.dissipative_force += q.dissipative_force * w;
                b.dissipative_torque += q.dissipative_torque * w;
            }
        }
        Ok((force, power))
    }

    fn check(&self, dt: f64, p: &IntegrationParameters) -> Result<(), SimError> {
        let t = self.time_ms;
        let mut ke = 0.0;
        let mut most = (0.0, "");
        for (_, b) in self.bodies.iter() {
            let finite = b
                .com_mm
                .iter()
                .chain(b.velocity.iter())
                .chain(b.angular_velocity.iter())
                .all(|v| v.is_finite())
                && b.rotation.coords.iter().all(|v| v.is_finite());
            if !finite {
                return Err(SimError::NotFinite {
                    time_ms: t,
                    body: b.name.clone(),
                });
            }
            if b.is_dynamic() {
                let k = b.kinetic_energy_j();
                ke += k;
                if k > most.0 {
                    most = (k, &b.name);
                }
            }
        }
        // every active contact still stable at this step (checked before the energy bound:
        // an unstable step is the cause of the growth it produces)
        for pair in &self.pairs {
            if pair.active_points == 0 || pair.max_depth_mm <= 0.0 {
                continue;
            }
            let c = &self.colliders[pair.collider];
            let f = &self.faces[pair.face];
            let m1 = Self::mass_of(&self.bodies[c.body]);
            let m2 = Self::mass_of(&self.bodies[f.body]);
            let m = 1.0 / (1.0 / m1 + 1.0 / m2);
            let k = pair.stiffness_kn_per_mm;
            let stable = critical(k, m, 2.0 * f.damping_ratio * (k * m).sqrt());
            if dt > stable {
                return Err(SimError::UnstableTimeStep {
                    time_ms: t,
                    dt_ms: dt,
                    stable_ms: stable,
                    element: format!("contact {} on {}", c.name, f.name),
                });
            }
        }
        for belt in &self.belts {
            let k = belt.kinetic_energy_j();
            ke += k;
            if k > most.0 {
                most = (k, &belt.name);
            }
        }
        let bound = self.initial_kinetic_j + self.external_work_j();
        if ke > bound * (1.0 + p.energy_growth_tolerance) + p.energy_floor_j {
            return Err(SimError::EnergyGrowth {
                time_ms: t,
                kinetic_j: ke,
                bound_j: bound,
                body: most.1.to_string(),
            });
        }
        Ok(())
    }

    /// Linear momentum of the dynamic bodies and the belt nodes (kg mm/ms, i.e. N s).
    pub fn momentum(&self) -> V3 {
        let bodies: V3 = self
            .bodies
            .iter()
            .filter(|(_, b)| b.is_dynamic())
            .map(|(_, b)| b.velocity * b.mass.mass_kg)
            .sum();
        bodies + self.belts.iter().map(Belt::momentum).sum::<V3>()
    }

    /// The energy account now (LS-DYNA's GLSTAT): kinetic, stored in every spring and
    /// contact, taken by every damper and by friction, and the work done from outside.
    pub fn energies(&self) -> Energies {
        Energies {
            kinetic_j: self.kinetic_energy_j(),
            joints_j: self
                .joints
                .iter()
                .map(|e| e.joint.energy(&self.bodies))
                .sum(),
            contacts_j: self.pairs.iter().map(ContactPair::stored_energy_j).sum(),
            belts_j: self
                .belts
                .iter()
                .map(|b| b.stored_elastic_energy_j() + b.stored_contact_energy_j(&self.bodies))
                .sum(),
            dissipated_bodies_j: self.dissipated_bodies_j,
            dissipated_belt_nodes_j: self.belts.iter().map(|b| b.dissipated_nodes_j).sum(),
            dissipated_belt_flow_j: self.belts.iter().map(|b| b.dissipated_flow_j).sum(),
            dissipated_belt_hysteresis_j: self
                .belts
                .iter()
                .map(|b| b.dissipated_hysteresis_j)
                .sum(),
            external_work_j: self.external_work_j(),
        }
    }

    /// Work done on the system from outside since the run started (J): gravity and body
    /// loads, prescribed bodies, the retractors (and strap swings).
    pub fn external_work_j(&self) -> f64 {
        self.gravity_work_j
            + self.prescribed_work_j
            + self.belts.iter().map(|b| b.retractor_work_j).sum::<f64>()
    }

    /// Run to `p.end_time_ms`, calling `observe` every history interval (and at the end).
    pub fn run(
        &mut self,
        p: &IntegrationParameters,
        mut observe: impl FnMut(&World),
    ) -> Result<RunSummary, SimError> {
        let stable = self.stable_time_step(p);
        let dt = match p.dt_ms {
            Some(dt) if dt > stable.stable_ms => {
                return Err(SimError::UnstableTimeStep {
                    time_ms: self.time_ms,
                    dt_ms: dt,
                    stable_ms: stable.stable_ms,
                    element: stable.limited_by,
                });
            }
            Some(dt) => dt,
            None => (p.dt_safety * stable.stable_ms).min(p.history_interval_ms),
        };
        if !(dt.is_finite() && dt > 0.0) {
            return Err(SimError::BadModel(format!(
                "time step {dt} ms is not usable"
            )));
        }
        let mut steps = ((p.end_time_ms - self.time_ms) / dt).ceil().max(0.0) as u64;
        let start_ms = self.time_ms;
        let every = ((p.history_interval_ms / dt).round() as u64).max(1);
        let mut history = vec![[self.time_ms, self.kinetic_energy_j()]];
        observe(self);
        let mut peak = history[0][1];
        let mut last_above: Option<f64> =
            (history[0][1] > p.rest_kinetic_energy_j).then_some(self.time_ms);
        let mut ever_above = last_above.is_some();
        for s in 1..=steps {
            self.step(dt, p)?;
            let ke = self.kinetic_energy_j();
            peak = peak.max(ke);
            if ke > p.rest_kinetic_energy_j {
                last_above = Some(self.time_ms);
                ever_above = true;
            }
            let resting = p.stop_at_rest_after_ms.is_some_and(|w| {
                ke <= p.rest_kinetic_energy_j && self.time_ms - last_above.unwrap_or(start_ms) >= w
            });
            if s % every == 0 || s == steps || resting {
                history.push([self.time_ms, ke]);
                observe(self);
            }
            if resting {
                steps = s;
                break;
            }
        }
        let final_ke = self.kinetic_energy_j();
        let rest_time_ms = if final_ke > p.rest_kinetic_energy_j {
            None
        } else if ever_above {
            last_above
        } else {
            Some(0.0)
        };
        Ok(RunSummary {
            steps,
            dt_ms: dt,
            stable,
            end_time_ms: self.time_ms,
            final_kinetic_j: final_ke,
            peak_kinetic_j: peak,
            rest_time_ms,
            history,
        })
    }
}

fn world_inertia(b: &RigidBody) -> Matrix3<f64> {
    let r = b.rotation.to_rotation_matrix();
    r.matrix() * b.mass.inertia_kg_mm2 * r.matrix().transpose()
}

/// Upper bound of a pair's tangent stiffness (kN/mm) at compression `strain` of the face's
/// largest thickness, every node in contact.
fn contact_stiffness_bound(c: &Collider, f: &Face, strain: f64) -> f64 {
    let h = f.thickness_mm.max(
        f.thickness_mm
            + f.vertices_mm
                .iter()
                .map(|v| f.thickness_gradient.dot(&(v - f.vertices_mm[0])))
                .fold(0.0, f64::max),
    );
    let knots = super::contact::knots_for(f, h, c.soft_layer);
    let delta = strain * h;
    match &c.shape {
        ColliderShape::Ellipsoid { semi_axes_mm, .. } => {
            let r = semi_axes_mm.max();
            let cap = Cap::Ellipsoid {
                abc: semi_axes_mm.x * semi_axes_mm.y * semi_axes_mm.z,
                r_n: semi_axes_mm.min(),
            };
            knots.force(&cap, delta.min(r)).1
        }
        ColliderShape::Capsule {
            p0_mm,
            p1_mm,
            radius_mm,
        } => {
            let strip = Cap::Strip {
                length: (p1_mm - p0_mm).norm(),
                radius: *radius_mm,
            };
            let ends = Cap::Ellipsoid {
                abc: radius_mm.powi(3),
                r_n: *radius_mm,
            };
            let d = delta.min(*radius_mm);
            knots.force(&strip, d).1 + knots.force(&ends, d).1
        }
        ColliderShape::Nodes { areas_mm2, .. } => {
            let area: f64 = areas_mm2.iter().sum();
            knots.force(&Cap::Column { area }, delta).1
        }
    }
}
