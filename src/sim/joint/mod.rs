//! Joints and constraints, one file per kind, all penalty-based (explicit dynamics): the
//! joint set addresses them by handle and turns each into forces and torques on its bodies.

mod anchor;
mod axis_lock;
mod distance;
mod proximity;
mod revolute;
mod rotational_spring;
mod spherical;

pub use anchor::Penalty;
pub use axis_lock::AxisLock;
pub use distance::DistanceLink;
pub use proximity::ProximityContact;
pub use revolute::RevoluteJoint;
pub use rotational_spring::RotationalSpring;
pub use spherical::SphericalJoint;

use super::body_set::{BodyHandle, BodySet};
use crate::geom::na::{Q, V3, rotation_vector};

/// Any joint or constraint.
#[derive(Debug, Clone, PartialEq)]
pub enum Joint {
    Spherical(SphericalJoint),
    Revolute(RevoluteJoint),
    AxisLock(AxisLock),
    Distance(DistanceLink),
    Proximity(ProximityContact),
}

/// Handle of a joint in a [`JointSet`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct JointHandle(u32);

/// A named joint and the force it last applied to its first body (kN, world), for
/// reaction reports.
#[derive(Debug, Clone)]
pub struct JointEntry {
    pub name: String,
    pub joint: Joint,
    pub last_force_kn: V3,
}

/// Joints in insertion order.
#[derive(Debug, Clone, Default)]
pub struct JointSet {
    entries: Vec<JointEntry>,
}

impl JointSet {
    /// Add a joint.
    pub fn insert(&mut self, name: impl Into<String>, joint: Joint) -> JointHandle {
        self.entries.push(JointEntry {
            name: name.into(),
            joint,
            last_force_kn: V3::zeros(),
        });
        JointHandle(self.entries.len() as u32 - 1)
    }

    /// All joints.
    pub fn iter(&self) -> impl Iterator<Item = &JointEntry> {
        self.entries.iter()
    }

    /// One joint.
    pub fn get(&self, h: JointHandle) -> &JointEntry {
        &self.entries[h.0 as usize]
    }

    pub(crate) fn iter_mut(&mut self) -> impl Iterator<Item = &mut JointEntry> {
        self.entries.iter_mut()
    }
}

/// What a joint applies to one body: a force at a world point and a torque, and their
/// dampers' share (for the energy account).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Wrench {
    pub body: BodyHandle,
    pub force: V3,
    pub at: V3,
    pub torque: V3,
    pub damping_force: V3,
    pub damping_torque: V3,
}

/// Forces on the two bodies of a joint.
pub(crate) type Wrenches = [Wrench; 2];

/// A force `f` (its damper's share `fd`) at world point `p` on `body`, no torque.
fn point_wrench(body: BodyHandle, f: V3, fd: V3, p: V3) -> Wrench {
    Wrench {
        body,
        force: f,
        at: p,
        torque: V3::zeros(),
        damping_force: fd,
        damping_torque: V3::zeros(),
    }
}

/// A proximity contact's overlap at the bodies' current poses.
fn proximity_overlap(bodies: &BodySet, c: &ProximityContact) -> proximity::Overlap {
    c.overlap(
        bodies[c.body1].world_point(&c.centre_mm),
        bodies[c.body2].world_point(&c.p0_mm),
        bodies[c.body2].world_point(&c.p1_mm),
    )
}

/// Joint angle (rotation vector, parent joint-frame axes) and rate of two bodies.
fn joint_angle(bodies: &BodySet, b1: BodyHandle, b2: BodyHandle, f1: &Q, f2: &Q) -> (Q, V3, V3) {
    let j1 = bodies[b1].rotation * f1;
    let j2 = bodies[b2].rotation * f2;
    let r = rotation_vector(&(j1.inverse() * j2));
    let w =
        j1.inverse_transform_vector(&(bodies[b2].angular_velocity - bodies[b1].angular_velocity));
    (j1, r, w)
}

/// What the translational penalty and the rotational law of a spherical or revolute joint
/// act between.
struct TwoBody<'a> {
    b1: BodyHandle,
    b2: BodyHandle,
    a1: &'a V3,
    a2: &'a V3,
    f1: &'a Q,
    f2: &'a Q,
    pen: &'a Penalty,
    spring: std::borrow::Cow<'a, RotationalSpring>,
}

fn two_body(bodies: &BodySet, j: &TwoBody) -> Wrenches {
    let TwoBody {
        b1,
        b2,
        a1,
        a2,
        f1,
        f2,
        pen,
        ref spring,
    } = *j;
    let p1 = bodies[b1].world_point(a1);
    let p2 = bodies[b2].world_point(a2);
    let v1 = bodies[b1].point_velocity(&p1);
    let v2 = bodies[b2].point_velocity(&p2);
    let fd = (v2 - v1) * pen.damping_kn_ms_per_mm;
    let f = (p2 - p1) * pen.stiffness_kn_per_mm + fd;
    let (j1, r, w) = joint_angle(bodies, b1, b2, f1, f2);
    let t = j1.transform_vector(&spring.torque(&r, &w));
    let td = j1.transform_vector(&spring.damping_torque(&w));
    [
        Wrench {
            body: b1,
            force: f,
            at: p1,
            torque: -t,
            damping_force: fd,
            damping_torque: -td,
        },
        Wrench {
            body: b2,
            force: -f,
            at: p2,
            torque: t,
            damping_force: -fd,
            damping_torque: td,
        },
    ]
}

/// Elastic energy (J) of a two-body joint (see [`Joint::energy`]).
fn two_body_energy(bodies: &BodySet, j: &TwoBody) -> f64 {
    let d = bodies[j.b2].world_point(j.a2) - bodies[j.b1].world_point(j.a1);
    let (_, r, _) = joint_angle(bodies, j.b1, j.b2, j.f1, j.f2);
    0.5 * j.pen.stiffness_kn_per_mm * d.norm_squared() + j.spring.energy(&r)
}

impl Joint {
    /// The two bodies, anchors, frames and laws of a spherical or revolute joint.
    fn two_body(&self) -> Option<TwoBody<'_>> {
        match self {
            Joint::Spherical(j) => Some(TwoBody {
                b1: j.body1,
                b2: j.body2,
                a1: &j.anchor1_mm,
                a2: &j.anchor2_mm,
                f1: &j.frame1,
                f2: &j.frame2,
                pen: &j.penalty,
                spring: std::borrow::Cow::Borrowed(&j.spring),
            }),
            Joint::Revolute(j) => Some(TwoBody {
                b1: j.body1,
                b2: j.body2,
                a1: &j.anchor1_mm,
                a2: &j.anchor2_mm,
                f1: &j.frame1,
                f2: &j.frame2,
                pen: &j.penalty,
                spring: std::borrow::Cow::Owned(j.spring(j.hinge.neutral_rad)),
            }),
            _ => None,
        }
    }

    /// Elastic energy stored in the joint now (J): the energy of each spring the forces of
    /// [`Joint::wrenches`] come from.
    pub(crate) fn energy(&self, bodies: &BodySet) -> f64 {
        if let Some(j) = self.two_body() {
            return two_body_energy(bodies, &j);
        }
        match self {
            Joint::Spherical(_) | Joint::Revolute(_) => unreachable!("two-body joints above"),
            Joint::AxisLock(l) => {
                let p = bodies[l.body].world_point(&l.point_mm);
                l.directions
                    .iter()
                    .map(|d| 0.5 * l.stiffness_kn_per_mm * (p - l.anchor_mm).dot(d).powi(2))
                    .sum()
            }
            Joint::Distance(l) => {
                let p1 = bodies[l.body1].world_point(&l.point1_mm);
                let p2 = bodies[l.body2].world_point(&l.point2_mm);
                let x = (p2 - p1).norm() - l.rest_length_mm;
                0.5 * l.stiffness_kn_per_mm * x * x
            }
            Joint::Proximity(c) => c.energy_at(proximity_overlap(bodies, c).depth),
        }
    }

    /// The joint's initial angle becomes its stress-free angle (spherical and revolute).
    pub fn set_neutral_from(&mut self, bodies: &BodySet) {
        match self {
            Joint::Spherical(j) => {
                let (_, r, _) = joint_angle(bodies, j.body1, j.body2, &j.frame1, &j.frame2);
                j.spring.neutral_rad = [r.x, r.y, r.z];
            }
            Joint::Revolute(j) => {
                let (_, r, _) = joint_angle(bodies, j.body1, j.body2, &j.frame1, &j.frame2);
                j.hinge.neutral_rad = [r.x, r.y, r.z];
            }
            _ => {}
        }
    }

    /// Forces and torques the joint applies now.
    pub(crate) fn wrenches(&self, bodies: &BodySet) -> Vec<Wrench> {
        if let Some(j) = self.two_body() {
            return two_body(bodies, &j).to_vec();
        }
        match self {
            Joint::Spherical(_) | Joint::Revolute(_) => unreachable!("two-body joints above"),
            Joint::AxisLock(l) => {
                let b = &bodies[l.body];
                let p = b.world_point(&l.point_mm);
                let v = b.point_velocity(&p);
                let mut f = V3::zeros();
                let mut fd = V3::zeros();
                for d in &l.directions {
                    let damping = l.damping_kn_ms_per_mm * v.dot(d);
                    f -= d * (l.stiffness_kn_per_mm * (p - l.anchor_mm).dot(d) + damping);
                    fd -= d * damping;
                }
                vec![Wrench {
                    body: l.body,
                    force: f,
                    at: p,
                    torque: V3::zeros(),
                    damping_force: fd,
                    damping_torque: V3::zeros(),
                }]
            }
            Joint::Distance(l) => {
                let p1 = bodies[l.body1].world_point(&l.point1_mm);
                let p2 = bodies[l.body2].world_point(&l.point2_mm);
                let d = p2 - p1;
                let len = d.norm().max(1e-9);
                let e = d / len;
                let rate = (bodies[l.body2].point_velocity(&p2)
                    - bodies[l.body1].point_velocity(&p1))
                .dot(&e);
                let fd = e * (l.damping_kn_ms_per_mm * rate);
                let f = e * (l.stiffness_kn_per_mm * (len - l.rest_length_mm)) + fd;
                vec![
                    point_wrench(l.body1, f, fd, p1),
                    point_wrench(l.body2, -f, -fd, p2),
                ]
            }
            Joint::Proximity(c) => {
                let o = proximity_overlap(bodies, c);
                if o.depth <= 0.0 {
                    return Vec::new();
                }
                let (b1, b2) = (&bodies[c.body1], &bodies[c.body2]);
                // closing speed: the capsule's surface point toward the sphere's
                let rate = (b2.point_velocity(&o.on_capsule) - b1.point_velocity(&o.on_sphere))
                    .dot(&o.normal);
                let elastic = c.stiffness_kn_per_mm2 * o.depth * o.depth;
                let total = (elastic + c.damping_kn_ms_per_mm * rate).max(0.0);
                let (f, fd) = (o.normal * total, o.normal * (total - elastic));
                vec![
                    point_wrench(c.body1, f, fd, o.on_sphere),
                    point_wrench(c.body2, -f, -fd, o.on_capsule),
                ]
            }
        }
    }

    /// The points (body reference frames) where the translational penalty acts on the first
    /// and second body, for the effective mass in the stable time step estimate.
    pub(crate) fn anchors(&self) -> (V3, Option<V3>) {
        match self {
            Joint::Spherical(j) => (j.anchor1_mm, Some(j.anchor2_mm)),
            Joint::Revolute(j) => (j.anchor1_mm, Some(j.anchor2_mm)),
            Joint::AxisLock(l) => (l.point_mm, None),
            Joint::Distance(l) => (l.point1_mm, Some(l.point2_mm)),
            Joint::Proximity(c) => (c.centre_mm, Some((c.p0_mm + c.p1_mm) / 2.0)),
        }
    }

    /// (translational stiffness kN/mm, damping kN ms/mm, rotational stiffness kN mm/rad,
    /// rotational damping) and the bodies, for the stable time step estimate.
    pub(crate) fn stiffness(&self) -> (f64, f64, f64, f64, BodyHandle, Option<BodyHandle>) {
        match self {
            Joint::Spherical(j) => (
                j.penalty.stiffness_kn_per_mm,
                j.penalty.damping_kn_ms_per_mm,
                j.spring.max_stiffness(),
                j.spring.max_damping(),
                j.body1,
                Some(j.body2),
            ),
            Joint::Revolute(j) => (
                j.penalty.stiffness_kn_per_mm,
                j.penalty.damping_kn_ms_per_mm,
                j.lock_stiffness.max(j.hinge.max_stiffness()),
                j.lock_damping.max(j.hinge.max_damping()),
                j.body1,
                Some(j.body2),
            ),
            Joint::AxisLock(l) => (
                l.stiffness_kn_per_mm,
                l.damping_kn_ms_per_mm,
                0.0,
                0.0,
                l.body,
                None,
            ),
            Joint::Distance(l) => (
                l.stiffness_kn_per_mm,
                l.damping_kn_ms_per_mm,
                0.0,
                0.0,
                l.body1,
                Some(l.body2),
            ),
            Joint::Proximity(c) => (
                c.max_tangent_kn_per_mm(),
                c.damping_kn_ms_per_mm,
                0.0,
                0.0,
                c.body1,
                Some(c.body2),
            ),
        }
    }
}
