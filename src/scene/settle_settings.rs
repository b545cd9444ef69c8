//! Every number of the settling simulation (pipeline step 4) in one overridable table: what
//! the paper gives carries its source, the rest is marked `estimate` with its reasoning.
//! The graph file's `settle` node params deserialise into it (unknown names are refused),
//! and the whole effective table is in the node's key.
//!
//! The paper's "damping constant of 0.15", in our units. The paper applied "translational
//! damping forces in the global z direction ... to all nodes belonging to the PIPER model"
//! (LS-DYNA `*DAMPING_PART_MASS` / `*DAMPING_GLOBAL` with only the Z flag): each node gets
//! `f_z = -D m v_z`, `D` in 1/time of the model. The PIPER child model runs in mm-kg-ms (the
//! paper's density 2.34e-7 kg/mm^3 is in that set, whose time unit is the ms), so
//! `D = 0.15 /ms` — the same number in our mm-ms-kg-kN units. A mass `m` on a spring
//! `m w^2` is critically damped by `f = -D m v` at `D = 2 w`: 0.15 /ms is critical at
//! `w = 0.075 rad/ms` (11.9 Hz), and 1.0-2.0 times critical for the 6-12 Hz vertical modes
//! of a seated child on foam and plastic boosters: "near-critical" across designs as the
//! paper aimed. A rigid body integrates the nodal forces exactly: `-D M v_z` at its centre
//! of mass and the torque `-D [z]x^T C [z]x w` of its rotation (`sim::RigidBody`), so a
//! limb swinging or the torso pitching is damped as the paper's nodes are.

use serde::{Deserialize, Serialize};

/// Friction coefficients of one surface pair.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FrictionSettings {
    /// Static coefficient.
    pub static_coef: f64,
    /// Dynamic coefficient (<= static).
    pub dynamic_coef: f64,
}

impl Default for FrictionSettings {
    fn default() -> Self {
        // estimate: fabric/skin on foam or plastic, the common 0.3-0.5 range.
        Self {
            static_coef: 0.4,
            dynamic_coef: 0.3,
        }
    }
}

/// Settling: Table A3 constraints, paper's loads and time, and the solver's estimates.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SettleSettings {
    /// Simulated time (ms). The paper settled its deformable PIPER model for 400 ms, a
    /// length it "determined ... using a test of 30 boosters". The same test on this rigid
    /// model (the 30-design pilot, `examples/settle_probe`, at rest = kinetic energy below
    /// `rest_kinetic_energy_mj`, these defaults) leaves 13 of 30 at rest at 400 ms, 26 at
    /// 600 ms, 29 at 800 ms and 30 at 1000 ms: the slow parts are the legs swinging and the
    /// torso leaning onto the seatback on soft joints, overdamped by the paper's z damping,
    /// and the creep into the bench foam's plateau. estimate: 1000 ms by the paper's own
    /// procedure; set 400 for the paper's number.
    pub duration_ms: f64,
    /// Initial occupant speed down the seatback axis (mm/ms). Paper: 0.65 m/s.
    pub initial_speed_mm_per_ms: f64,
    /// Occupant mass damping in global Z (1/ms). Paper: 0.15 (module doc: the units).
    pub vertical_damping_per_ms: f64,
    /// Gravity (mm/ms^2). Standard gravity 9.80665 m/s^2, rounded as LS-DYNA decks do.
    pub gravity_mm_per_ms2: f64,

    /// Joint anchor penalty (kN/mm). estimate: 0.15 mm of joint separation under the
    /// occupant's whole weight (0.23 kN), and a stable step near 0.7 ms on the legs.
    pub joint_penalty_kn_per_mm: f64,
    /// Joint anchor damping (kN ms/mm). estimate: ~20 % of critical on a thigh.
    pub joint_penalty_damping_kn_ms_per_mm: f64,
    /// Least rotational damping of each occupant joint during settling, as a fraction of
    /// critical for the joint's stiffness and the child body's inertia about the joint.
    /// estimate: the table's joint damping leaves the torso pitch at ~1 % of critical (a
    /// rigid torso on two spine joints rocks for seconds); a Hybrid III's joints carry
    /// friction and the paper's deformable model damps through its flesh, so settling
    /// raises every joint to 20 % of critical (more slows the torso's lean onto the
    /// seatback: it is an overdamped creep then). With the z damping's rotational part
    /// (module doc) this matters little: the pilot's rest count is the same within one.
    pub joint_damping_ratio_min: f64,
    /// Rotational lock of the off-axis rotations of revolute joints (kN mm/rad).
    /// estimate: 1 deg of off-axis play under 10 kN mm.
    pub revolute_lock_knmm_per_rad: f64,
    /// Rotational lock damping (kN mm ms/rad). estimate.
    pub revolute_lock_damping_knmm_ms_per_rad: f64,

    /// Table A3 "Pelvis, Boundary SPC": PSIS held in seatback-frame Y and Z (fore/aft);
    /// penalty (kN/mm). estimate: 0.1 mm under the pelvis' share of the seatback load.
    pub psis_lock_kn_per_mm: f64,
    /// PSIS lock damping (kN ms/mm). estimate.
    pub psis_lock_damping_kn_ms_per_mm: f64,
    /// Table A3 "T1": held in global Y; penalty (kN/mm). estimate.
    pub t1_lock_kn_per_mm: f64,
    /// Table A3 "Femurs, Beam Element" between the femoral condyles (kN/mm, axial).
    /// estimate: a stiff beam, 0.1 mm under a 0.1 kN lateral knee load.
    pub knee_link_kn_per_mm: f64,
    /// Knee link damping (kN ms/mm). estimate.
    pub knee_link_damping_kn_ms_per_mm: f64,

    /// Occupant on the booster surfaces.
    pub occupant_on_booster: FrictionSettings,
    /// Occupant on the bench foam.
    pub occupant_on_bench: FrictionSettings,
    /// Booster on the bench foam. estimate: plastic or fabric on seat fabric.
    pub booster_on_bench: FrictionSettings,
    /// Stick-spring stiffness as a fraction of the normal tangent stiffness. estimate: the
    /// 2/3 of a Mindlin contact rounded down.
    pub tangential_stiffness_ratio: f64,
    /// Contact damping, fraction of critical (LS-DYNA's VDC is in percent). estimate: 50 %:
    /// the occupant's flesh and the foams are well damped; at 20 % (and no joint damping
    /// floor) two pilot designs still rock on the seatback at 1000 ms (28 of 30 at rest).
    pub contact_damping_ratio: f64,

    /// Spacing (mm) of the booster's contact nodes on its bottom and aft faces. estimate:
    /// 2.5 x the 10 mm target mesh edge (the nodes only carry the booster on the foam).
    pub booster_node_spacing_mm: f64,
    /// Layer thickness (mm) of faces with no through-thickness of their own (cushion sides,
    /// front face, seatback top, wide lap-guide ribbon). estimate: a plastic wall.
    pub wall_thickness_mm: f64,

    /// Pre-settle pelvis seating: the largest pelvis gap (mm) to the booster cushion left
    /// by positioning before hip flexion lowers the pelvis. estimate: what 400 ms of the
    /// paper's damping lets gravity close (a few mm).
    pub pelvis_gap_max_mm: f64,
    /// Gap (mm) the seating step leaves under pelvis and thighs. Appendix D step 3c: 2 mm.
    pub seating_clearance_mm: f64,
    /// Largest hip flexion (deg) the seating step may add. estimate: within the hip's range.
    pub max_hip_flexion_deg: f64,
    /// Gap (mm) the seating step leaves between the upper body and the seatback. estimate:
    /// just touching, so the seatback takes the torso's lean from the first step (a rigid
    /// torso on soft spine joints is an inverted pendulum that would otherwise tip back
    /// from rest, slowly).
    pub seatback_clearance_mm: f64,
    /// Largest spine recline (deg) the seating step may add to meet the seatback.
    /// estimate: about two seed recline steps, inside the lumbar range (25 deg).
    pub max_torso_recline_deg: f64,

    /// Kinetic energy (mJ) under which the system is at rest. estimate: 5 mJ is a 23 kg
    /// child moving at 20 mm/s.
    pub rest_kinetic_energy_mj: f64,
    /// Booster travel relative to the pelvis (mm, sagittal) beyond which it slid out from
    /// under the occupant. estimate: half the 50 mm ASIS-to-cushion-front margin.
    pub slide_out_mm: f64,
    /// Fraction of the stable time step used. estimate: 0.5 (damped contacts).
    pub dt_safety: f64,
    /// Time history interval (ms).
    pub history_interval_ms: f64,
    /// Window (ms) at the end over which the support forces are averaged. estimate: a few
    /// periods of the booster's bounce on the bench foam (~20 ms).
    pub force_window_ms: f64,
    /// Runaway penetration: compression beyond this fraction of a layer's thickness.
    pub max_compression_fraction: f64,
    /// A booster node first met deeper than this fraction of a bench layer's thickness came
    /// in over the layer's edge (`IntegrationParameters::side_entry_strain`). estimate: 10 %,
    /// five times what a node closes in one step at 20 m/s; a booster corner hanging over
    /// the cushion's front entered its top 98 mm deep on the way back.
    pub side_entry_strain: f64,
    /// Allowed kinetic energy above the passive bound (fraction).
    pub energy_growth_tolerance: f64,
}

impl Default for SettleSettings {
    fn default() -> Self {
        Self {
            duration_ms: 1000.0, // estimate (the paper's procedure, 400 ms in the paper)
            initial_speed_mm_per_ms: 0.65, // paper: 0.65 m/s
            vertical_damping_per_ms: 0.15, // paper (module doc)
            gravity_mm_per_ms2: 9.81e-3, // standard gravity
            joint_penalty_kn_per_mm: 1.5, // estimate
            joint_penalty_damping_kn_ms_per_mm: 0.02, // estimate
            joint_damping_ratio_min: 0.2, // estimate
            revolute_lock_knmm_per_rad: 600.0, // estimate
            revolute_lock_damping_knmm_ms_per_rad: 10.0, // estimate
            psis_lock_kn_per_mm: 2.0, // estimate
            psis_lock_damping_kn_ms_per_mm: 0.02, // estimate
            t1_lock_kn_per_mm: 1.0, // estimate
            knee_link_kn_per_mm: 1.0, // estimate
            knee_link_damping_kn_ms_per_mm: 0.01, // estimate
            occupant_on_booster: FrictionSettings::default(),
            occupant_on_bench: FrictionSettings::default(),
            booster_on_bench: FrictionSettings {
                static_coef: 0.5,
                dynamic_coef: 0.4,
            },
            tangential_stiffness_ratio: 0.5, // estimate
            contact_damping_ratio: 0.5,      // estimate
            booster_node_spacing_mm: 25.0,   // estimate
            wall_thickness_mm: 20.0,         // estimate
            pelvis_gap_max_mm: 3.0,          // estimate
            seating_clearance_mm: 2.0,       // Appendix D step 3c
            max_hip_flexion_deg: 30.0,       // estimate
            max_torso_recline_deg: 16.0,     // estimate
            seatback_clearance_mm: 0.2,      // estimate
            rest_kinetic_energy_mj: 5.0,     // estimate
            slide_out_mm: 25.0,              // estimate
            dt_safety: 0.5,                  // estimate
            history_interval_ms: 5.0,
            force_window_ms: 100.0, // estimate
            max_compression_fraction: 0.98,
            side_entry_strain: 0.1, // estimate
            energy_growth_tolerance: 0.05,
        }
    }
}

impl SettleSettings {
    /// Checks every number: finite; positive where a zero breaks the model; friction
    /// dynamic <= static. Returns the dotted name of the first bad field.
    pub fn validate(&self) -> Result<(), (String, f64, &'static str)> {
        let positive = [
            ("duration_ms", self.duration_ms),
            ("gravity_mm_per_ms2", self.gravity_mm_per_ms2),
            ("joint_penalty_kn_per_mm", self.joint_penalty_kn_per_mm),
            (
                "revolute_lock_knmm_per_rad",
                self.revolute_lock_knmm_per_rad,
            ),
            ("psis_lock_kn_per_mm", self.psis_lock_kn_per_mm),
            ("t1_lock_kn_per_mm", self.t1_lock_kn_per_mm),
            ("knee_link_kn_per_mm", self.knee_link_kn_per_mm),
            ("booster_node_spacing_mm", self.booster_node_spacing_mm),
            ("wall_thickness_mm", self.wall_thickness_mm),
            ("rest_kinetic_energy_mj", self.rest_kinetic_energy_mj),
            ("slide_out_mm", self.slide_out_mm),
            ("dt_safety", self.dt_safety),
            ("history_interval_ms", self.history_interval_ms),
            ("force_window_ms", self.force_window_ms),
            ("max_compression_fraction", self.max_compression_fraction),
            ("side_entry_strain", self.side_entry_strain),
        ];
        for (n, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err((n.into(), v, "must be finite and > 0"));
            }
        }
        let non_negative = [
            ("initial_speed_mm_per_ms", self.initial_speed_mm_per_ms),
            ("vertical_damping_per_ms", self.vertical_damping_per_ms),
            (
                "joint_penalty_damping_kn_ms_per_mm",
                self.joint_penalty_damping_kn_ms_per_mm,
            ),
            (
                "revolute_lock_damping_knmm_ms_per_rad",
                self.revolute_lock_damping_knmm_ms_per_rad,
            ),
            (
                "psis_lock_damping_kn_ms_per_mm",
                self.psis_lock_damping_kn_ms_per_mm,
            ),
            (
                "knee_link_damping_kn_ms_per_mm",
                self.knee_link_damping_kn_ms_per_mm,
            ),
            (
                "tangential_stiffness_ratio",
                self.tangential_stiffness_ratio,
            ),
            ("contact_damping_ratio", self.contact_damping_ratio),
            ("joint_damping_ratio_min", self.joint_damping_ratio_min),
            ("pelvis_gap_max_mm", self.pelvis_gap_max_mm),
            ("seating_clearance_mm", self.seating_clearance_mm),
            ("max_hip_flexion_deg", self.max_hip_flexion_deg),
            ("max_torso_recline_deg", self.max_torso_recline_deg),
            ("seatback_clearance_mm", self.seatback_clearance_mm),
            ("energy_growth_tolerance", self.energy_growth_tolerance),
        ];
        for (n, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err((n.into(), v, "must be finite and >= 0"));
            }
        }
        if self.dt_safety > 1.0 {
            return Err(("dt_safety".into(), self.dt_safety, "must be <= 1"));
        }
        for (n, f) in [
            ("occupant_on_booster", &self.occupant_on_booster),
            ("occupant_on_bench", &self.occupant_on_bench),
            ("booster_on_bench", &self.booster_on_bench),
        ] {
            if !(f.static_coef.is_finite() && f.static_coef >= 0.0) {
                return Err((format!("{n}.static_coef"), f.static_coef, "must be >= 0"));
            }
            if !(f.dynamic_coef.is_finite() && f.dynamic_coef >= 0.0)
                || f.dynamic_coef > f.static_coef
            {
                return Err((
                    format!("{n}.dynamic_coef"),
                    f.dynamic_coef,
                    "must lie in [0, static_coef]",
                ));
            }
        }
        Ok(())
    }
}
