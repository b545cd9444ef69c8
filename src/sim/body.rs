//! Rigid bodies: mass properties about the centre of mass, a unit-quaternion orientation,
//! linear and angular velocity, and how the body may move (dynamic, fixed, prescribed).
//!
//! A body has a *reference frame* chosen by whoever builds it (for example a segment frame
//! with its origin at a joint centre); mass properties, anchors and shapes are given in that
//! frame. The state integrates the centre of mass and the frame orientation.

use nalgebra::Matrix3;

use super::curve::Curve;
use crate::geom::na::{Q, V3};

/// Mass (kg), centre of mass in the body reference frame (mm) and inertia tensor about the
/// centre of mass in reference-frame axes (kg mm^2).
#[derive(Debug, Clone, PartialEq)]
pub struct MassProperties {
    pub mass_kg: f64,
    pub com_local_mm: V3,
    pub inertia_kg_mm2: Matrix3<f64>,
}

impl MassProperties {
    /// A point-like mass with a spherical inertia `i` (kg mm^2) about its centre.
    pub fn spherical(mass_kg: f64, com_local_mm: V3, i: f64) -> Self {
        Self {
            mass_kg,
            com_local_mm,
            inertia_kg_mm2: Matrix3::identity() * i,
        }
    }

    /// Several parts merged into one rigid body (LS-DYNA `*CONSTRAINED_RIGID_BODIES`): each
    /// part's properties are given in its own frame, placed in the merged frame by
    /// `(rotation, translation)`; parallel-axis theorem about the merged centre of mass.
    pub fn merged(parts: &[(MassProperties, Q, V3)]) -> Self {
        let mass: f64 = parts.iter().map(|(p, _, _)| p.mass_kg).sum();
        let com = parts.iter().fold(V3::zeros(), |acc, (p, r, t)| {
            acc + (r.transform_vector(&p.com_local_mm) + t) * p.mass_kg
        }) / mass;
        let mut inertia = Matrix3::zeros();
        for (p, r, t) in parts {
            let rm = r.to_rotation_matrix();
            let d = r.transform_vector(&p.com_local_mm) + t - com;
            inertia += rm.matrix() * p.inertia_kg_mm2 * rm.matrix().transpose()
                + p.mass_kg * (Matrix3::identity() * d.norm_squared() - d * d.transpose());
        }
        Self {
            mass_kg: mass,
            com_local_mm: com,
            inertia_kg_mm2: (inertia + inertia.transpose()) / 2.0,
        }
    }

    /// Smallest principal moment (kg mm^2), for time-step estimates.
    pub fn min_principal_kg_mm2(&self) -> f64 {
        self.inertia_kg_mm2
            .symmetric_eigenvalues()
            .iter()
            .copied()
            .fold(f64::INFINITY, f64::min)
    }
}

/// How a body moves.
#[derive(Debug, Clone, PartialEq)]
pub enum BodyStatus {
    /// Integrated from the forces on it.
    Dynamic,
    /// Never moves (infinite mass); reaction forces on it are recorded.
    Fixed,
    /// Translates with a prescribed velocity `axis * curve(t)` (mm/ms), does not rotate
    /// (a sled or a fixture driven by a pulse); reaction forces on it are recorded.
    Prescribed { axis: V3, velocity: Curve },
}

/// A rigid body and its state.
#[derive(Debug, Clone)]
pub struct RigidBody {
    /// Name for reports and errors.
    pub name: String,
    pub mass: MassProperties,
    pub status: BodyStatus,
    /// Rotation is held fixed (the body only translates).
    pub rotation_locked: bool,
    /// Fraction-of-velocity damping per world direction (1/ms): every mass element `dm`
    /// gets `-d_k v_k dm` (LS-DYNA `*DAMPING_PART_MASS` with direction flags on every node).
    /// Integrated over the rigid body: a force `-d_k M v_k` at the centre of mass and a torque
    /// `-d_k [e_k]x^T C [e_k]x w` (`C` the second moment of mass about the centre of mass),
    /// see [`RigidBody::mass_damping_torque`].
    pub mass_damping_per_ms: V3,
    /// Centre of mass, world (mm).
    pub com_mm: V3,
    /// Orientation of the reference frame in the world.
    pub rotation: Q,
    /// Centre-of-mass velocity (mm/ms).
    pub velocity: V3,
    /// Angular velocity, world axes (rad/ms).
    pub angular_velocity: V3,
    /// Inverse inertia in reference-frame axes (zero if rotation is locked or not dynamic).
    pub(crate) inv_inertia_local: Matrix3<f64>,
    /// Accumulated force (kN) and torque about the COM (kN mm), world axes.
    pub(crate) force: V3,
    pub(crate) torque: V3,
    /// The dissipative share of `force` and `torque` (dampers, friction), for the energy
    /// account.
    pub(crate) dissipative_force: V3,
    pub(crate) dissipative_torque: V3,
}

impl RigidBody {
    /// A dynamic body whose reference frame sits at `origin_mm` with `rotation`.
    pub fn new(name: impl Into<String>, mass: MassProperties, origin_mm: V3, rotation: Q) -> Self {
        let com = origin_mm + rotation.transform_vector(&mass.com_local_mm);
        let inv = mass
            .inertia_kg_mm2
            .try_inverse()
            .unwrap_or_else(Matrix3::zeros);
        Self {
            name: name.into(),
            mass,
            status: BodyStatus::Dynamic,
            rotation_locked: false,
            mass_damping_per_ms: V3::zeros(),
            com_mm: com,
            rotation,
            velocity: V3::zeros(),
            angular_velocity: V3::zeros(),
            inv_inertia_local: inv,
            force: V3::zeros(),
            torque: V3::zeros(),
            dissipative_force: V3::zeros(),
            dissipative_torque: V3::zeros(),
        }
    }

    /// A fixed body (ground, fixture) with its reference frame at `origin_mm`.
    pub fn fixed(name: impl Into<String>, origin_mm: V3, rotation: Q) -> Self {
        let mut b = Self::new(
            name,
            MassProperties::spherical(1.0, V3::zeros(), 1.0),
            origin_mm,
            rotation,
        );
        b.status = BodyStatus::Fixed;
        b
    }

    /// True if forces move the body.
    pub fn is_dynamic(&self) -> bool {
        self.status == BodyStatus::Dynamic
    }

    /// Inverse mass (0 for fixed and prescribed bodies).
    pub fn inv_mass(&self) -> f64 {
        if self.is_dynamic() {
            1.0 / self.mass.mass_kg
        } else {
            0.0
        }
    }

    /// Reference-frame origin in the world (mm).
    pub fn origin_mm(&self) -> V3 {
        self.com_mm - self.rotation.transform_vector(&self.mass.com_local_mm)
    }

    /// World position of a point given in the reference frame.
    pub fn world_point(&self, local_mm: &V3) -> V3 {
        self.com_mm
            + self
                .rotation
                .transform_vector(&(local_mm - self.mass.com_local_mm))
    }

    /// World velocity (mm/ms) of the material point at world position `p`.
    pub fn point_velocity(&self, p: &V3) -> V3 {
        self.velocity + self.angular_velocity.cross(&(p - self.com_mm))
    }

    /// Inverse world inertia (zero when rotation cannot change).
    pub fn inv_inertia_world(&self) -> Matrix3<f64> {
        if !self.is_dynamic() || self.rotation_locked {
            return Matrix3::zeros();
        }
        let r = self.rotation.to_rotation_matrix();
        r.matrix() * self.inv_inertia_local * r.matrix().transpose()
    }

    /// Kinetic energy (J = kg mm^2/ms^2): translation plus rotation.
    pub fn kinetic_energy_j(&self) -> f64 {
        let r = self.rotation.to_rotation_matrix();
        let iw = r.matrix() * self.mass.inertia_kg_mm2 * r.matrix().transpose();
        let rot = if self.rotation_locked {
            0.0
        } else {
            0.5 * self.angular_velocity.dot(&(iw * self.angular_velocity))
        };
        0.5 * self.mass.mass_kg * self.velocity.norm_squared() + rot
    }

    /// Torque (kN mm) of the per-direction mass damping from the rotation: for direction
    /// `e_k`, `sum over dm of r x (-d_k e_k (e_k . (w x r)))` = `-d_k [e_k]x^T C [e_k]x w`,
    /// with `C = tr(I)/2 1 - I` the second moment of mass about the centre of mass.
    pub fn mass_damping_torque(&self) -> V3 {
        let d = self.mass_damping_per_ms;
        if d == V3::zeros() || self.rotation_locked {
            return V3::zeros();
        }
        let r = self.rotation.to_rotation_matrix();
        let i = r.matrix() * self.mass.inertia_kg_mm2 * r.matrix().transpose();
        let c = Matrix3::identity() * (i.trace() / 2.0) - i;
        let mut t = V3::zeros();
        for (k, e) in [V3::x(), V3::y(), V3::z()].iter().enumerate() {
            if d[k] != 0.0 {
                let ex = e.cross_matrix();
                t -= (ex.transpose() * c * ex) * self.angular_velocity * d[k];
            }
        }
        t
    }

    /// Apply force `f` (kN) at world point `p` (mm).
    pub fn apply_force_at(&mut self, f: &V3, p: &V3) {
        self.force += f;
        self.torque += (p - self.com_mm).cross(f);
    }

    /// Record that `f` (kN) of a force applied at world point `p` (mm) is dissipative.
    pub(crate) fn record_dissipative_at(&mut self, f: &V3, p: &V3) {
        self.dissipative_force += f;
        self.dissipative_torque += (p - self.com_mm).cross(f);
    }

    /// Apply a pure torque (kN mm, world axes).
    pub fn apply_torque(&mut self, t: &V3) {
        self.torque += t;
    }
}
