//! Rotational spring-damper with range stops about the three axes of a joint frame: the
//! torque law shared by the spherical and revolute joints.
//!
//! The joint angle is the rotation vector of the child joint frame relative to the parent
//! one (rad, parent joint-frame axes). Per axis `k`: `tau_k = -K_k (r_k - neutral_k) -
//! C_k w_k - K_stop,k * (excess beyond [min_k, max_k])`, where `w` is the relative angular
//! velocity in the same axes. `neutral` is the stress-free angle (a posture that was set by
//! positioning carries no pre-stress, as in the paper's seeds).

use crate::geom::na::V3;

/// Per-axis stiffness (kN mm/rad), damping (kN mm ms/rad), stops (rad) and their stiffness.
#[derive(Debug, Clone, PartialEq)]
pub struct RotationalSpring {
    pub stiffness: [f64; 3],
    pub damping: [f64; 3],
    pub stop_stiffness: [f64; 3],
    pub min_rad: [f64; 3],
    pub max_rad: [f64; 3],
    pub neutral_rad: [f64; 3],
}

impl RotationalSpring {
    /// Same law about all three axes.
    pub fn isotropic(k: f64, c: f64, k_stop: f64, min: [f64; 3], max: [f64; 3]) -> Self {
        Self {
            stiffness: [k; 3],
            damping: [c; 3],
            stop_stiffness: [k_stop; 3],
            min_rad: min,
            max_rad: max,
            neutral_rad: [0.0; 3],
        }
    }

    /// No stiffness, no damping, no stops (a free hinge axis).
    pub fn free() -> Self {
        Self {
            stiffness: [0.0; 3],
            damping: [0.0; 3],
            stop_stiffness: [0.0; 3],
            min_rad: [f64::NEG_INFINITY; 3],
            max_rad: [f64::INFINITY; 3],
            neutral_rad: [0.0; 3],
        }
    }

    /// Torque on the child (kN mm, joint-frame axes) for angle `r` and rate `w`.
    pub fn torque(&self, r: &V3, w: &V3) -> V3 {
        let mut t = V3::zeros();
        for k in 0..3 {
            let mut tk = -self.stiffness[k] * (r[k] - self.neutral_rad[k]) - self.damping[k] * w[k];
            if r[k] > self.max_rad[k] {
                tk -= self.stop_stiffness[k] * (r[k] - self.max_rad[k]);
            } else if r[k] < self.min_rad[k] {
                tk -= self.stop_stiffness[k] * (r[k] - self.min_rad[k]);
            }
            t[k] = tk;
        }
        t
    }

    /// The damping share of [`RotationalSpring::torque`] at rate `w`: `-C_k w_k`.
    pub fn damping_torque(&self, w: &V3) -> V3 {
        V3::new(
            -self.damping[0] * w[0],
            -self.damping[1] * w[1],
            -self.damping[2] * w[2],
        )
    }

    /// Elastic energy (J) at angle `r`: `sum over k of K_k (r_k - neutral_k)^2 / 2 +
    /// K_stop,k excess_k^2 / 2`. (The torque is `-K (r - neutral)` in the rotation-vector
    /// components, not the gradient of this energy in the rotation itself: the two differ at
    /// second order in the angle, a difference the world's energy balance shows.)
    pub fn energy(&self, r: &V3) -> f64 {
        let mut stored = 0.0;
        for k in 0..3 {
            let d = r[k] - self.neutral_rad[k];
            let excess = if r[k] > self.max_rad[k] {
                r[k] - self.max_rad[k]
            } else if r[k] < self.min_rad[k] {
                r[k] - self.min_rad[k]
            } else {
                0.0
            };
            stored +=
                0.5 * self.stiffness[k] * d * d + 0.5 * self.stop_stiffness[k] * excess * excess;
        }
        stored
    }

    /// Largest rotational stiffness (kN mm/rad) the law can show (stops engaged).
    pub fn max_stiffness(&self) -> f64 {
        (0..3)
            .map(|k| self.stiffness[k] + self.stop_stiffness[k])
            .fold(0.0, f64::max)
    }

    /// Largest damping (kN mm ms/rad).
    pub fn max_damping(&self) -> f64 {
        self.damping.iter().copied().fold(0.0, f64::max)
    }
}
