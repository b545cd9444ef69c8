//! The LS-DYNA final-simulation deck of pipeline step 6 (paper, "Final Simulation": the
//! FMVSS 213 frontal pulse plus gravity, 120 ms), for users who run the crash themselves.
//!
//! Unlike the rest of `export` this module knows the domain (the crash [`Pulse`]).
//!
//! # What the deck holds
//!
//! It defines no model of its own: it `*INCLUDE`s the model in its settled state
//! ([`CrashDeckInput::model_includes`], in order: typically the settling run's springback
//! file `dynain` with the part, section and material decks it re-meshes, i.e. the position
//! stage's placement deck and the booster stage's deck), then the routed belt's cards with
//! the crash's webbing (its hysteresis as `*MAT_SEATBELT`'s unloading curve) that the crash
//! node writes beside it ([`CrashDeckInput::belt_include`], `<node>.belt.k`, the belt deck
//! exporter's cards). Its own cards: the sled pulse and gravity as body loads, the
//! controls, the output requests and the history nodes of the metric landmarks.
//!
//! # The pulse's sign
//!
//! `*LOAD_BODY_X` gives the acceleration of the reference frame, and the body force on every
//! node acts opposite to it (LS-DYNA manual, `*LOAD_BODY`; the settling deck's gravity uses
//! the same reading). A pulse value `a_g > 0` is a deceleration of the vehicle, which
//! travels forward (global -X, X aft): the sled frame accelerates towards +X at
//! `a_g * G`, so the curve is the pulse in g with SF = +G ([`G_MM_PER_MS2`], mm/ms^2) and the
//! body force throws the occupant forward, towards -X (crash::pulse module doc). Gravity is
//! `*LOAD_BODY_Z` with SF = +g on a constant-1 curve: the frame accelerates up, the body
//! force pulls down (-Z).
//!
//! The pulse curve is [`Pulse::curve_points`] to the termination time: the pulse's points,
//! zero-padded so that LS-DYNA's extrapolation past the last point stays at zero.
//!
//! # Ids
//!
//! [`CrashIds`]: the deck's own ids are 97xxxxx (two curves), clear of the settling deck's
//! 98xxxxx and its PIPER placeholders 99900xx / 99901xx, of the booster deck's 8xx / 9xx
//! parts, sets and curves and 8000001+ / 9000001+ nodes and elements, and of the belt
//! deck's 700+ parts and curves and 7000001+ nodes and elements (settle and belt_deck module
//! docs). The history nodes are nodes of the included model (PIPER landmark nodes): the
//! caller names them.
use crate::crash::{G_MM_PER_MS2, Pulse};
use crate::export::keyword::{Deck, KeywordError};
use serde::{Deserialize, Serialize};

/// Ids of the crash deck's own definitions (module doc).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CrashIds {
    /// `*DEFINE_CURVE` of the sled pulse (g against ms).
    pub pulse_curve: u32,
    /// `*DEFINE_CURVE` constant 1 (gravity, scaled by g).
    pub gravity_curve: u32,
}

impl Default for CrashIds {
    fn default() -> Self {
        CrashIds {
            pulse_curve: 9_700_001,
            gravity_curve: 9_700_002,
        }
    }
}

/// Run controls and output rates of the crash deck: the one place of their values, each a
/// setting a crash stage can expose.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CrashDeckSettings {
    /// Gravity (mm/ms^2): standard gravity, as the settling and routing runs use.
    pub gravity_mm_per_ms2: f64,
    /// ENDTIM (ms): the paper's crash runs 120 ms (DESIGN.md step 6).
    pub termination_ms: f64,
    /// DT (ms) of NODOUT, SBTOUT, GLSTAT, RCFORC. estimate: 0.1 ms (10 kHz), the usual
    /// sampling of sled-test channels.
    pub output_interval_ms: f64,
    /// DT (ms) of the d3plot states. estimate: 1 ms (121 states).
    pub d3plot_interval_ms: f64,
    /// TSSFAC: LS-DYNA's default time-step scale factor 0.9 (keyword manual).
    pub tssfac: f64,
    /// DT2MS (ms): 0 = no mass scaling (a negative value scales to keep |DT2MS|).
    pub dt2ms_ms: f64,
}

impl Default for CrashDeckSettings {
    fn default() -> Self {
        CrashDeckSettings {
            gravity_mm_per_ms2: 9.81e-3,
            termination_ms: 120.0,
            output_interval_ms: 0.1,
            d3plot_interval_ms: 1.0,
            tssfac: 0.9,
            dt2ms_ms: 0.0,
        }
    }
}

/// Everything the crash deck is written from.
#[derive(Debug, Clone, PartialEq)]
pub struct CrashDeckInput {
    /// `*TITLE` (one line, sanitised).
    pub title: String,
    /// The model in its settled state, `*INCLUDE`d in this order (module doc).
    pub model_includes: Vec<String>,
    /// The routed belt's cards (the crash node's `<node>.belt.k`).
    pub belt_include: String,
    /// The sled pulse.
    pub pulse: Pulse,
    /// `(name, node id)` of each metric landmark node of the included model (head CG,
    /// H-point, knees...), written to NODOUT by `*DATABASE_HISTORY_NODE` in this order.
    pub history_nodes: Vec<(String, u32)>,
    pub settings: CrashDeckSettings,
    pub ids: CrashIds,
}

fn refused(field: &str, value: String, reason: &'static str) -> KeywordError {
    KeywordError::Refused {
        keyword: "crash deck".into(),
        field: field.into(),
        value,
        reason,
    }
}

/// The final-simulation deck (module doc). Refused: a termination time or output interval
/// that is not a positive finite number, an include name that does not fit its card, any
/// value a card cannot hold.
pub fn crash_deck(input: &CrashDeckInput) -> Result<String, KeywordError> {
    let s = &input.settings;
    for (field, v) in [
        ("termination_ms", s.termination_ms),
        ("output_interval_ms", s.output_interval_ms),
        ("d3plot_interval_ms", s.d3plot_interval_ms),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err(refused(
                field,
                v.to_string(),
                "must be a positive finite time",
            ));
        }
    }
    let t_end = s.termination_ms;
    let ids = &input.ids;
    let mut d = Deck::new(&input.title);
    d.comment(
        "Pipeline step 6 (paper: Final Simulation): FMVSS 213 frontal sled pulse plus\n\
         gravity, for LS-DYNA. Units mm, ms, kg, kN (GPa). dag's own ids are 97000xx.",
    );
    let report = (
        input.pulse.delta_v_km_h(),
        input.pulse.peak_g(),
        input.pulse.duration_ms(),
    );
    d.comment(&format!(
        "pulse: {}\n  delta-V {:.2} km/h, peak {:.2} g, duration {:.2} ms",
        input.pulse.name, report.0, report.1, report.2
    ));

    // -- the model and the belt
    d.comment("the model in its settled state (settling springback and the decks it needs)");
    for f in &input.model_includes {
        d.include(f);
    }
    d.comment("the routed belt (route stage export)");
    d.include(&input.belt_include);

    // -- loads
    d.comment(
        "sled pulse: a_g > 0 decelerates the vehicle (travelling -X). *LOAD_BODY_X\n\
         gives the frame's acceleration (+X at a_g g) and the body force acts opposite\n\
         to it: the occupant is thrown forward, -X. Curve in g, SF = g (9.80665e-3\n\
         mm/ms^2, standard gravity), zero-padded to the termination time.",
    );
    let curve: Vec<(f64, f64)> = input
        .pulse
        .curve_points(t_end)
        .iter()
        .map(|p| (p[0], p[1]))
        .collect();
    d.define_curve(ids.pulse_curve, "sled pulse (g)", &curve);
    d.load_body_x(ids.pulse_curve, G_MM_PER_MS2);
    d.comment(
        "gravity: +g on *LOAD_BODY_Z (frame accelerating up) pulls every node down, -Z;\n\
         constant 1 over the run",
    );
    d.define_curve(
        ids.gravity_curve,
        "constant 1 (gravity)",
        &[(0.0, 1.0), (t_end, 1.0)],
    );
    d.load_body_z(ids.gravity_curve, s.gravity_mm_per_ms2);

    // -- controls
    d.control_termination(t_end);
    d.control_timestep(0.0, s.tssfac, s.dt2ms_ms);
    d.control_energy();

    // -- output
    let dt = s.output_interval_ms;
    for which in ["NODOUT", "SBTOUT", "GLSTAT", "RCFORC"] {
        d.database_ascii(which, dt, 3);
    }
    d.database_binary_d3plot(s.d3plot_interval_ms);
    if !input.history_nodes.is_empty() {
        let names: String = input
            .history_nodes
            .iter()
            .map(|(name, id)| {
                // one printable-ASCII comment line each
                let name: String = name
                    .chars()
                    .map(|c| if c.is_ascii_graphic() { c } else { ' ' })
                    .take(60)
                    .collect();
                format!("history node {id}: {name}\n")
            })
            .collect();
        d.comment(&names);
        let nodes: Vec<u32> = input.history_nodes.iter().map(|h| h.1).collect();
        d.database_history_node(&nodes);
    }
    d.try_finish()
}
