//! The 30-seed pre-settling catalog (paper, "HBM Positioning", Fig. 11): the whole model
//! rotated to five recline angles about the H-point Y axis, the legs returned to their
//! original orientation, then the knees extended in six steps toward full extension.

use serde::{Deserialize, Serialize};

use crate::geom::na::{quat_arr, rot_y_deg, v3};
use crate::occupant::anthropometry::OccupantSettings;
use crate::occupant::error::OccupantError;
use crate::occupant::interference::self_clearance;
use crate::occupant::joints::JointId;
use crate::occupant::landmarks::LandmarkId;
use crate::occupant::model::{OccupantModel, OccupantState};
use crate::occupant::segments::Pose;

/// Number of recline angles in the catalog.
pub const RECLINE_COUNT: usize = 5;
/// Number of knee extension steps in the catalog.
pub const EXTENSION_COUNT: usize = 6;

/// One pre-settling posture: its catalog indices, the angles that define it, and the
/// resulting segment poses and landmarks in the global frame.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Seed {
    /// Recline index, 0 = most upright.
    pub recline_index: usize,
    /// Knee extension index, 0 = reference (legs hanging).
    pub extension_index: usize,
    /// Whole-model recline about the H-point Y axis (deg, positive = head aft).
    pub recline_deg: f64,
    /// Knee flexion of both legs (deg, 0 = straight).
    pub knee_flexion_deg: f64,
    /// Joint rotations `[w,x,y,z]` used (one per joint, model joint order).
    pub joint_rotations_wxyz: Vec<[f64; 4]>,
    /// Segment poses and landmarks.
    pub state: OccupantState,
}

/// Knee flexion (deg) of the reference posture: angle between thigh and shank axes.
pub fn reference_knee_flexion_deg(model: &OccupantModel) -> f64 {
    let p = |id| v3(model.reference.landmark(id).expect("landmark"));
    let thigh = p(LandmarkId::KneeL) - p(LandmarkId::HPointL);
    let shank = p(LandmarkId::AnkleL) - p(LandmarkId::KneeL);
    thigh.angle(&shank).to_degrees()
}

/// Compute one seed alone (each seed is its own cached node).
pub fn seed(
    recline_index: usize,
    extension_index: usize,
    settings: &OccupantSettings,
) -> Result<Seed, OccupantError> {
    let model = OccupantModel::build(settings)?;
    seed_of(&model, recline_index, extension_index, settings)
}

/// All 30 seeds, ordered by recline index then extension index.
pub fn catalog(settings: &OccupantSettings) -> Result<Vec<Seed>, OccupantError> {
    let model = OccupantModel::build(settings)?;
    let mut out = Vec::with_capacity(RECLINE_COUNT * EXTENSION_COUNT);
    for r in 0..RECLINE_COUNT {
        for e in 0..EXTENSION_COUNT {
            out.push(seed_of(&model, r, e, settings)?);
        }
    }
    Ok(out)
}

/// One seed for an already built model (checks joint limits and self-interpenetration).
pub fn seed_of(
    model: &OccupantModel,
    recline_index: usize,
    extension_index: usize,
    settings: &OccupantSettings,
) -> Result<Seed, OccupantError> {
    let s = &settings.seeds;
    if recline_index >= RECLINE_COUNT {
        return Err(OccupantError::SeedIndex {
            name: "recline_index",
            value: recline_index,
            count: RECLINE_COUNT,
        });
    }
    if extension_index >= EXTENSION_COUNT {
        return Err(OccupantError::SeedIndex {
            name: "extension_index",
            value: extension_index,
            count: EXTENSION_COUNT,
        });
    }
    let recline = s.recline_deg[recline_index];
    let ref_flex = reference_knee_flexion_deg(model);
    let frac = s.extension_fraction[extension_index];
    let flexion = ref_flex + frac * (s.full_extension_knee_flexion_deg - ref_flex);
    let knee = quat_arr(&rot_y_deg(ref_flex - flexion));
    let hip = quat_arr(&rot_y_deg(-recline));
    let mut rots = vec![[1.0, 0.0, 0.0, 0.0]; model.joints.len()];
    for (j, joint) in model.joints.iter().enumerate() {
        match joint.id {
            JointId::HipL | JointId::HipR => rots[j] = hip,
            JointId::KneeL | JointId::KneeR => rots[j] = knee,
            _ => {}
        }
    }
    let root = Pose {
        position_mm: model.reference.poses[0].position_mm,
        orientation_wxyz: quat_arr(&rot_y_deg(recline)),
    };
    let state = model.state_from_joints(root, &rots);
    let rv = model.joint_rotation_vectors_rad(&state);
    for (joint, r) in model.joints.iter().zip(&rv) {
        if !joint.within_range(*r, 1e-9) {
            let axis = (0..3)
                .find(|&k| r[k] < joint.range_min_rad[k] || r[k] > joint.range_max_rad[k])
                .unwrap_or(0);
            return Err(OccupantError::JointLimit {
                recline_index,
                extension_index,
                joint: format!("{:?}", joint.id),
                axis,
                value_deg: r[axis].to_degrees(),
            });
        }
    }
    let c = self_clearance(model, &state);
    if c.gap_mm < 0.0 {
        return Err(OccupantError::SelfInterpenetration {
            recline_index,
            extension_index,
            a: format!("{:?}", c.a),
            b: format!("{:?}", c.b),
            gap_mm: c.gap_mm,
        });
    }
    Ok(Seed {
        recline_index,
        extension_index,
        recline_deg: recline,
        knee_flexion_deg: flexion,
        joint_rotations_wxyz: rots,
        state,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reference_knee_flexion_is_ninety_for_horizontal_thighs() {
        let m = OccupantModel::build(&OccupantSettings::default()).unwrap();
        assert!((reference_knee_flexion_deg(&m) - 90.0).abs() < 1e-9);
    }
}
