//! The occupant's head against its own legs in the crash: when the torso jackknifes over a
//! belt that left it, the head lands on the thighs, knees and shins instead of passing
//! through them (pilot design 16: the head went through both thighs and struck the bench's
//! front edge at 490 g). One [`ProximityContact`] per leg capsule:
//!
//! | what | value |
//! |---|---|
//! | sphere | the head's first shape (its ellipsoid) as a sphere of its mean semi-axis, 84 mm (estimate: every semi-axis is within 14 mm of it), on the head's body |
//! | capsules | every capsule of the thighs and lower legs (leg and foot), on their bodies |
//! | law | `F = pi R d^2 / C`: the Winkler cap of that sphere pressed `d` into the limb's soft tissue in series with the head's (`C = h / E` of `contact.thigh` or `contact.lower_leg` plus `contact.head`) |
//! | damping | the limb tissue's damping ratio of critical, on the head and limb masses, at the tangent stiffness of an overlap of the limb layer's thickness |
//! | left out | a pair already overlapping at the settled posture (its force would start from a jump) |
//!
//! Frictionless; the chest against the thighs and the arms are left out.

use crate::occupant::{OccupantModel, SegmentId};
use crate::sim::{ColliderShape, Joint, ProximityContact, World};

use super::occupant_bodies::OccupantBodies;

/// Leg segments whose capsules the head may strike.
const LEGS: [SegmentId; 4] = [
    SegmentId::ThighL,
    SegmentId::ThighR,
    SegmentId::LowerLegL,
    SegmentId::LowerLegR,
];

/// Add the head-against-legs contacts between the occupant's bodies where they stand now
/// (the settled posture), from the colliders the occupant's shapes already are.
pub(super) fn add_head_leg_contacts(world: &mut World, model: &OccupantModel, ob: &OccupantBodies) {
    let colliders = |id: SegmentId| {
        let first = ob.first_collider[id.index()];
        first..first + model.segments[id.index()].shapes.len()
    };
    let head = SegmentId::Head.index();
    let Some(c) = world.colliders.get(colliders(SegmentId::Head).start) else {
        return;
    };
    let ColliderShape::Ellipsoid {
        centre_mm,
        semi_axes_mm,
        ..
    } = c.shape
    else {
        return;
    };
    let (hb, radius) = (c.body, semi_axes_mm.sum() / 3.0);
    let head_c = model.contact[head].thickness_mm / model.contact[head].modulus_gpa;
    let head_world = world.bodies[hb].world_point(&centre_mm);
    let head_kg = model.segments[head].mass_kg;
    let mut contacts = Vec::new();
    for id in LEGS {
        let i = id.index();
        let tissue = model.contact[i];
        let compliance = tissue.thickness_mm / tissue.modulus_gpa + head_c;
        let c = std::f64::consts::PI * radius / compliance;
        let m = head_kg * model.segments[i].mass_kg / (head_kg + model.segments[i].mass_kg);
        let k_ref = 2.0 * c * tissue.thickness_mm;
        let damping = 2.0 * tissue.damping_ratio * (k_ref * m).sqrt();
        for (k, ci) in colliders(id).enumerate() {
            let leg = &world.colliders[ci];
            let ColliderShape::Capsule {
                p0_mm,
                p1_mm,
                radius_mm,
            } = leg.shape
            else {
                continue;
            };
            let contact = ProximityContact {
                body1: hb,
                centre_mm,
                sphere_radius_mm: radius,
                body2: leg.body,
                p0_mm,
                p1_mm,
                capsule_radius_mm: radius_mm,
                stiffness_kn_per_mm2: c,
                damping_kn_ms_per_mm: damping,
                max_overlap_mm: tissue.thickness_mm + model.contact[head].thickness_mm,
            };
            let b = &world.bodies[leg.body];
            let start =
                contact.overlap_depth(head_world, b.world_point(&p0_mm), b.world_point(&p1_mm));
            if start <= 0.0 {
                contacts.push((format!("head-{id:?}-{k}").to_lowercase(), contact));
            }
        }
    }
    for (name, contact) in contacts {
        world.add_joint(name, Joint::Proximity(contact));
    }
}
