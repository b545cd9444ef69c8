//! Every number of the frontal crash simulation (pipeline step 6) in one overridable table:
//! what the paper ("Final Simulation") or facts.md gives carries its source, the rest is
//! marked `estimate` with its reasoning. The graph file's `crash` node params deserialise
//! into it (unknown names refused) and the whole effective table is in the node's key.
//!
//! The seat's contact laws and the occupant's joint penalties are not here: the crash
//! rebuilds the settling scene with the settings the settled state records, so the surfaces
//! are the ones the occupant settled on.

use serde::{Deserialize, Serialize};

/// Frontal crash: duration, output rates, the belt in the crash, the chest, the flags.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CrashSettings {
    /// Simulated time (ms). Paper, "Final Simulation": 120 ms, past the time of maximum
    /// forward head and pelvis excursion.
    pub duration_ms: f64,
    /// Interval of the recorded time histories (ms). SAE J211 asks for a sample rate well
    /// above the CFC 1000 corner (1650 Hz) for head accelerations: 0.1 ms is 10 kHz.
    pub history_interval_ms: f64,
    /// Interval of the kinematic frames kept for pictures and VTK (ms). estimate: 5 ms, so
    /// the Table IV-style 20 ms frames are among them.
    pub frame_interval_ms: f64,
    /// Gravity (mm/ms^2), paper: "a gravity 1 g acceleration vertically downwards".
    pub gravity_mm_per_ms2: f64,
    /// Webbing stiffness EA (kN per unit strain). estimate, as routing: facts.md's common
    /// choice of 6-8 % elongation at 10 kN; 7 % gives 142.9 kN.
    pub webbing_ea_kn: f64,
    /// Webbing hysteresis: the unloading (and reloading) stiffness over the loading `EA`,
    /// from the largest load reached (LS-DYNA `*MAT_SEATBELT`'s unloading curve `ULCID`, as
    /// a line shifted to the loading curve). A webbing loaded and unloaded gives back
    /// `1 / ratio` of the work it took. estimate: 3; the belt models of dummy sled
    /// simulations unload along curves several times steeper than they load (webbing keeps
    /// a set after a crash load); 1 is elastic webbing.
    pub webbing_unloading_ratio: f64,
    /// Webbing mass per length (kg/mm). estimate, as routing: ~60 g/m polyester webbing.
    pub webbing_mass_kg_per_mm: f64,
    /// Webbing width (mm), the section of the exported LS-DYNA belt (`*SECTION_SEATBELT`
    /// AREA, contact only). facts.md: FMVSS 209 asks at least 46 mm where it touches the
    /// occupant; production webbing is about 47 mm (as routing).
    pub webbing_width_mm: f64,
    /// Webbing thickness (mm); nodes contact at half of it. estimate, as routing.
    pub webbing_thickness_mm: f64,
    /// Target belt element length in the crash (mm). estimate: 25 mm, the routed path is
    /// remeshed at it (LS-DYNA belt meshes of child models use 10-25 mm); with the mass scale
    /// it sets the webbing's share of the stable step.
    pub element_length_mm: f64,
    /// Inertia multiplier of the belt nodes (gravity and the pulse act on the true mass).
    /// estimate: 4 halves the step count against 1; the added mass (reported in the result)
    /// is about 0.4 kg, 1.5 % of the occupant and booster (LS-DYNA users accept a few %).
    pub belt_mass_scale: f64,
    /// Element damping, fraction of critical. estimate: light structural damping.
    pub element_damping_ratio: f64,
    /// Belt node contact penalty on the occupant and the booster (kN/mm). estimate: 0.5
    /// kN/mm keeps a lap belt of 4 kN over ten nodes under 1 mm deep on the pelvis.
    pub contact_stiffness_kn_per_mm: f64,
    /// Contact damping, fraction of critical. estimate, as routing.
    pub contact_damping_ratio: f64,
    /// Friction webbing on the occupant, booster, buckle, D-ring and guides. estimate, as
    /// routing (facts.md: 0.2-0.4 on the occupant in common models; rings 0.1-0.3).
    pub friction_occupant: f64,
    pub friction_booster: f64,
    pub friction_d_ring: f64,
    pub friction_buckle: f64,
    pub friction_guides: f64,
    /// Depth behind the bench back and the booster seatback within which webbing is pushed
    /// back in front of them (mm), so a belt drawn toward the D-ring cannot pass behind the
    /// occupant's back. estimate: 5 mm. At 60 mm (the bench foam's thickness) the slab held
    /// the webbing beside a shoulder guide that Table II #19 puts up to 71 mm behind the
    /// seatback's front, and preloaded the shoulder belt to 8.7 kN before the pulse (pilot
    /// design 13).
    pub seatback_depth_mm: f64,
    /// Fastest a guide or the buckle on its strap swings toward the webbing's pull (mm/ms).
    /// estimate: fast against the occupant's forward motion (a few mm/ms).
    pub strap_speed_mm_per_ms: f64,
    /// Belt tightening before the pulse (ms): occupant and booster held at their settled
    /// poses, ring friction off, the retractor pulling `tighten_pull_kn`, the
    /// webbing damped; takes up what the routed belt still holds loose (curls a sweep left
    /// against friction) as a tester works the belt snug. The belt is form-found meanwhile
    /// (every element reset to carry the pull where it lies, `Belt::form_tension_kn`): it
    /// draws taut over the occupant at one tension instead of creeping its slack to the
    /// retractor against its own damping (about 1 mm/ms, which left 48 of 59 pilot crashes
    /// slack after 30 ms). estimate: 40 ms, a few transverse wave transits of the longest
    /// span (sqrt(T / rho) is about 16 mm/ms at 60 N on the scaled webbing); on the pilot
    /// 30 / 40 / 60 ms leave 22 / 14 / 6 of 60 runs still drawing webbing in at the end.
    pub tighten_ms: f64,
    /// Retractor pull while tightening (kN). estimate: 60 N, the order of the lap-belt
    /// installation tension of FMVSS 213 booster tests (unverified; facts.md has no figure).
    pub tighten_pull_kn: f64,
    /// Webbing mass damping while tightening (1/ms). estimate: quasi-static, as routing.
    pub tighten_damping_per_ms: f64,
    /// The last part of tightening whose take-up says whether it finished (ms). estimate:
    /// 5 ms, about the damping time of the webbing's slowest transverse mode.
    pub slack_window_ms: f64,
    /// Webbing still coming in over that window beyond this (mm) starts the crash slack
    /// (flag `belt-slack-at-start`). estimate: 2 mm, a small fraction of the 20-40 mm of
    /// belt stretch of a crash's peak loads.
    pub slack_residual_mm: f64,
    /// Webbing the retractor pays out in the crash before it locks (mm). estimate: it locks
    /// at the pulse's onset (vehicle-sensitive locking; the paper's 50.8 mm of free payout
    /// is the routing step's); 0 leaves out the film-spool effect of a real retractor.
    pub retractor_spool_out_mm: f64,
    /// Chest (upper torso front) stiffness under the shoulder belt, per mm of webbing on
    /// it (kN/mm per mm). estimate: a Hybrid III 6YO chest of about 0.1 kN/mm (25-35 mm of
    /// deflection under the 3-4 kN of a booster's shoulder belt) spread over a belt band of
    /// about 150 mm across the ribcage; no public belt-loading figure was found.
    pub chest_stiffness_kn_per_mm2: f64,
    /// Chest damping per mm of webbing (kN ms/mm per mm). estimate: 0.45 kN ms/mm over the
    /// 150 mm band, about 30 % of critical of the 5.56 kg upper torso on that stiffness.
    pub chest_damping_kn_ms_per_mm2: f64,
    /// Chest deflection at which the sternum bottoms out on its stops (mm); the belt's
    /// contact penalty adds on beyond it. estimate: the Hybrid III 6YO's sternum bump stops
    /// limit deflection (Humanetics); about 50 mm.
    pub chest_stop_mm: f64,
    /// Half angle of the chest zone about the upper torso's forward direction at the start
    /// (deg): contact normals within it load the chest. estimate: the front of the ribcage,
    /// not the top of the shoulder.
    pub chest_zone_half_angle_deg: f64,
    /// Width of the band beyond the half angle over which the chest's compliance fades into
    /// the rigid shoulder and flank (deg). estimate: 15 deg; 0 is a sharp edge, whose jump
    /// of the law at depth is not conservative (the energy balance drifted by 15 % with it).
    pub chest_zone_edge_deg: f64,
    /// Allowed kinetic energy above the passive bound (the solver's energy check) as a
    /// fraction, as in settling.
    pub energy_growth_tolerance: f64,
    /// Kinetic energy (J) the energy check allows above the passive bound at any time: the
    /// run starts preloaded (occupant and booster pressed into the foam by their weight,
    /// the belt taut). estimate: about the elastic energy the settled contacts hold, 26 kg
    /// of weight over some 8 mm of compression, 2 J (against some 2.5 kJ of crash energy).
    pub energy_floor_j: f64,
    /// Time step safety factor on the stable estimate.
    pub dt_safety: f64,
    /// The belt takes substeps of the bodies' step (`IntegrationParameters::subcycle_belts`):
    /// its 25 mm elements limit it to about 9 us, the bodies allow about 30 us. estimate of
    /// the method, not of a number: `false` runs everything at the belt's step.
    pub subcycle_belt: bool,
    /// The booster counts as ejected when its bight moved more than this (mm). estimate: a
    /// booster that travels farther has left its place on the bench.
    pub booster_ejection_mm: f64,
    /// A belt counts as loaded above this tension (kN). estimate: well above the 14 N
    /// retractor pull, well below crash loads.
    pub belt_loaded_kn: f64,
    /// The head counts as struck by the seat above this contact force (kN, flag
    /// `head-struck-seat`). estimate: 1 kN, about 30 times the head's weight (a head
    /// resting on a seatback is not struck), under the 2-5 kN of the blows that give a
    /// HIC36 over 1000 to the 3.5 kg head (facts.md).
    pub head_strike_kn: f64,
    /// The head can strike the occupant's own thighs, knees and shins
    /// (`scene::self_contact`); `false` lets it pass through them as before.
    pub head_leg_contact: bool,
    /// Filter class of the belt loads the flags read (SAE J211: belt loads CFC 60, as the
    /// metrics' peak belt forces).
    pub belt_load_cfc: f64,
}

impl Default for CrashSettings {
    fn default() -> Self {
        Self {
            duration_ms: 120.0,
            history_interval_ms: 0.1,
            frame_interval_ms: 5.0,
            gravity_mm_per_ms2: 9.81e-3,
            webbing_ea_kn: 10.0 / 0.07,
            webbing_unloading_ratio: 3.0,
            webbing_width_mm: 47.0,
            webbing_mass_kg_per_mm: 6.0e-5,
            webbing_thickness_mm: 1.2,
            element_length_mm: 25.0,
            belt_mass_scale: 4.0,
            element_damping_ratio: 0.1,
            contact_stiffness_kn_per_mm: 0.5,
            contact_damping_ratio: 0.5,
            friction_occupant: 0.3,
            friction_booster: 0.3,
            friction_d_ring: 0.15,
            friction_buckle: 0.1,
            friction_guides: 0.1,
            seatback_depth_mm: 5.0,
            strap_speed_mm_per_ms: 10.0,
            tighten_ms: 40.0,
            tighten_pull_kn: 0.06,
            tighten_damping_per_ms: 0.2,
            slack_window_ms: 5.0,
            slack_residual_mm: 2.0,
            retractor_spool_out_mm: 0.0,
            chest_stiffness_kn_per_mm2: 0.1 / 150.0,
            chest_damping_kn_ms_per_mm2: 0.45 / 150.0,
            chest_stop_mm: 50.0,
            chest_zone_half_angle_deg: 60.0,
            chest_zone_edge_deg: 15.0,
            energy_growth_tolerance: 0.05,
            energy_floor_j: 2.0,
            dt_safety: 0.8,
            subcycle_belt: true,
            booster_ejection_mm: 250.0,
            belt_loaded_kn: 0.5,
            belt_load_cfc: 60.0,
            head_strike_kn: 1.0,
            head_leg_contact: true,
        }
    }
}

impl CrashSettings {
    /// Checks every number; returns the name of the first bad field.
    pub fn validate(&self) -> Result<(), (String, f64, &'static str)> {
        let positive = [
            ("duration_ms", self.duration_ms),
            ("history_interval_ms", self.history_interval_ms),
            ("frame_interval_ms", self.frame_interval_ms),
            ("webbing_ea_kn", self.webbing_ea_kn),
            ("webbing_unloading_ratio", self.webbing_unloading_ratio),
            ("webbing_mass_kg_per_mm", self.webbing_mass_kg_per_mm),
            ("webbing_thickness_mm", self.webbing_thickness_mm),
            ("webbing_width_mm", self.webbing_width_mm),
            ("element_length_mm", self.element_length_mm),
            ("belt_mass_scale", self.belt_mass_scale),
            (
                "contact_stiffness_kn_per_mm",
                self.contact_stiffness_kn_per_mm,
            ),
            ("strap_speed_mm_per_ms", self.strap_speed_mm_per_ms),
            ("slack_window_ms", self.slack_window_ms),
            ("seatback_depth_mm", self.seatback_depth_mm),
            (
                "chest_stiffness_kn_per_mm2",
                self.chest_stiffness_kn_per_mm2,
            ),
            ("chest_zone_half_angle_deg", self.chest_zone_half_angle_deg),
            ("chest_stop_mm", self.chest_stop_mm),
            ("energy_growth_tolerance", self.energy_growth_tolerance),
            ("energy_floor_j", self.energy_floor_j),
            ("dt_safety", self.dt_safety),
            ("booster_ejection_mm", self.booster_ejection_mm),
            ("belt_loaded_kn", self.belt_loaded_kn),
            ("belt_load_cfc", self.belt_load_cfc),
            ("head_strike_kn", self.head_strike_kn),
        ];
        let non_negative = [
            ("gravity_mm_per_ms2", self.gravity_mm_per_ms2),
            ("element_damping_ratio", self.element_damping_ratio),
            ("contact_damping_ratio", self.contact_damping_ratio),
            ("friction_occupant", self.friction_occupant),
            ("friction_booster", self.friction_booster),
            ("friction_d_ring", self.friction_d_ring),
            ("friction_buckle", self.friction_buckle),
            ("friction_guides", self.friction_guides),
            ("retractor_spool_out_mm", self.retractor_spool_out_mm),
            ("tighten_ms", self.tighten_ms),
            ("chest_zone_edge_deg", self.chest_zone_edge_deg),
            ("tighten_pull_kn", self.tighten_pull_kn),
            ("tighten_damping_per_ms", self.tighten_damping_per_ms),
            ("slack_residual_mm", self.slack_residual_mm),
            (
                "chest_damping_kn_ms_per_mm2",
                self.chest_damping_kn_ms_per_mm2,
            ),
        ];
        super::number_checks::check_numbers(&positive, &non_negative)?;
        if self.webbing_unloading_ratio < 1.0 {
            return Err((
                "webbing_unloading_ratio".into(),
                self.webbing_unloading_ratio,
                "must be >= 1 (webbing unloads at least as stiffly as it loads)",
            ));
        }
        if self.dt_safety > 1.0 {
            return Err(("dt_safety".into(), self.dt_safety, "must be <= 1"));
        }
        if self.duration_ms > 1000.0 {
            return Err((
                "duration_ms".into(),
                self.duration_ms,
                "must be <= 1000 (a crash, not a drive)",
            ));
        }
        if self.history_interval_ms > self.frame_interval_ms {
            return Err((
                "history_interval_ms".into(),
                self.history_interval_ms,
                "must be <= frame_interval_ms",
            ));
        }
        Ok(())
    }
}
