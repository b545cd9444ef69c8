//! The occupant's head against its own legs in the crash: when the torso jackknifes over a
//! belt that left it, the head lands on the thighs, knees and shins instead of passing
//! through them (pilot design 16: the head went through both thighs and struck the bench's
//! front edge at 490 g). One [`ProximityContact`] per leg capsule:
//!
//! | what | value |
//! |---|---|
//! | sphere | the head's first shape (its ellipsoid) as a sphere of its mean semi-axis (estimate: the crown and the face are within 12 mm of it), on the head's body |
//! | capsules | every capsule of the thighs and lower legs (leg and foot), on their bodies |
//! | law | `F = pi R d^2 / C`: the Winkler cap of that sphere pressed `d` into the limb's soft tissue in series with the head's (`C = h / E` of `contact.thigh` or `contact.lower_leg` plus `contact.head`) |
//! | damping | the limb tissue's damping ratio of critical, on the head and limb masses, at the tangent stiffness of an overlap of the limb layer's thickness |
//! | left out | a pair already overlapping at the settled posture (its force would start from a jump) |
//!
//! Frictionless; the chest against the thighs and the arms are left out.

use crate::geom::ShapeKind;
use crate::geom::na::{V3, quat, v3};
use crate::occupant::{OccupantModel, Pose, SegmentId};
use crate::sim::{Joint, ProximityContact, World};

use super::occupant_bodies::OccupantBodies;

/// Leg segments whose capsules the head may strike.
const LEGS: [SegmentId; 4] = [
    SegmentId::ThighL,
    SegmentId::ThighR,
    SegmentId::LowerLegL,
    SegmentId::LowerLegR,
];

/// Add the head-against-legs contacts; returns how many pairs were left out because they
/// overlap at `poses`.
pub(super) fn add_head_leg_contacts(
    world: &mut World,
    model: &OccupantModel,
    ob: &OccupantBodies,
    poses: &[Pose],
) -> usize {
    let head = SegmentId::Head.index();
    let Some(shape) = model.segments[head].shapes.first() else {
        return 0;
    };
    let ShapeKind::Ellipsoid { semi_axes_mm } = shape.kind else {
        return 0;
    };
    let radius = semi_axes_mm.iter().sum::<f64>() / 3.0;
    let (hb, hr, ht) = ob.segment_body[head];
    let centre = hr.transform_vector(&v3(shape.centre_mm)) + ht;
    let head_c = model.contact[head].thickness_mm / model.contact[head].modulus_gpa;
    let place = |i: usize, p: V3| {
        let pose = &poses[i];
        quat(pose.orientation_wxyz).transform_vector(&p) + v3(pose.position_mm)
    };
    let head_world = place(head, v3(shape.centre_mm));
    let head_kg = model.segments[head].mass_kg;
    let mut skipped = 0;
    for id in LEGS {
        let i = id.index();
        let tissue = model.contact[i];
        let compliance = tissue.thickness_mm / tissue.modulus_gpa + head_c;
        let c = std::f64::consts::PI * radius / compliance;
        let (lb, lr, lt) = ob.segment_body[i];
        let m = head_kg * model.segments[i].mass_kg / (head_kg + model.segments[i].mass_kg);
        let k_ref = 2.0 * c * tissue.thickness_mm;
        let damping = 2.0 * tissue.damping_ratio * (k_ref * m).sqrt();
        for (k, s) in model.segments[i].shapes.iter().enumerate() {
            let ShapeKind::Capsule {
                half_length_mm,
                radius_mm,
            } = s.kind
            else {
                continue;
            };
            let axis = quat(s.orientation_wxyz).transform_vector(&V3::z()) * half_length_mm;
            let (a, b) = (v3(s.centre_mm) - axis, v3(s.centre_mm) + axis);
            let contact = ProximityContact {
                body1: hb,
                centre_mm: centre,
                sphere_radius_mm: radius,
                body2: lb,
                p0_mm: lr.transform_vector(&a) + lt,
                p1_mm: lr.transform_vector(&b) + lt,
                capsule_radius_mm: radius_mm,
                stiffness_kn_per_mm2: c,
                damping_kn_ms_per_mm: damping,
                max_overlap_mm: tissue.thickness_mm + model.contact[head].thickness_mm,
            };
            let start = contact.overlap_depth(head_world, place(i, a), place(i, b));
            if start > 0.0 {
                skipped += 1;
                continue;
            }
            world.add_joint(
                format!("head-{id:?}-{k}").to_lowercase(),
                Joint::Proximity(contact),
            );
        }
    }
    skipped
}
