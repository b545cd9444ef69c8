//! Exchange files of pipeline step 4, settling: a sagittal drawing of the settled state over
//! the initial one and a kinetic-energy history chart (SVG), the settled occupant surface
//! (VTK), and the LS-DYNA settling deck of the paper ("Settling Simulation", Appendix E
//! Table A3) for users who run the deformable PIPER model themselves.
//!
//! Unlike the rest of `export` this module knows the domain (the scene's [`Settled`], the
//! booster, the occupant): it is the settling step's exporter, built on the generic writers.
//!
//! # Ids of the settling deck
//!
//! The deck includes the position stage's placement deck (which places the user's PIPER seed
//! model with `*INCLUDE_TRANSFORM`, id offsets 0) and the booster stage's deck (booster and
//! bench). Its own definitions use the `SETTLE_*` ids below (98xxxxx, clear of the booster
//! deck's 8xx / 9xx parts, sets and curves and its 8000001+ / 9000001+ nodes and elements).
//!
//! The PIPER node and part ids are not known here: the `PIPER_*` constants are placeholders
//! (99900xx / 99901xx) written into the deck's `*SET_NODE_LIST` / `*SET_PART_LIST` cards,
//! `*CONSTRAINED_RIGID_BODIES` and `*ELEMENT_BEAM`, each marked by a `$ USER:` comment line.
//! A user replaces them with the ids of their seed model; with the placeholders LS-DYNA stops
//! on an undefined part or node instead of running a wrong model.

use crate::booster::export::wide_guide_part_ids;
use crate::booster::{BenchSeat, Booster};
use crate::export::keyword::{Contact, Deck, KeywordError, Value};
use crate::export::plot::{Series, line_chart};
use crate::export::svg::{Anchor, Style, Svg};
use crate::export::vtk::VtkError;
use crate::occupant::export::{sagittal_outlines, vtk};
use crate::occupant::landmarks::LandmarkId;
use crate::occupant::position::RigidTransform;
use crate::occupant::{LandmarkPoint, OccupantModel, OccupantState, Pose};
use crate::scene::{SettleSettings, Settled};
use Value::{Int, Real, Text};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};

// ---- placeholders: ids a user must fill from their PIPER seed model ----

/// Every PIPER part not listed below (flesh, skin, the other bones...). Placeholder: one id.
pub const PIPER_OTHER_PARTS: [u32; 1] = [9_990_001];
/// The T4 vertebra (a rigid part): arms and head are merged to it (Table A3).
pub const PIPER_T4_PART: u32 = 9_990_010;
/// Hand bones, radius and ulna of each arm (rigid parts), left then right: merged to T4
/// with `*CONSTRAINED_RIGID_BODIES` (Table A3 "Arms").
pub const PIPER_ARM_PARTS: [u32; 6] = [
    9_990_011, 9_990_012, 9_990_013, 9_990_014, 9_990_015, 9_990_016,
];
/// Left and right PSIS nodes (Table A3 "Pelvis", the two Boundary SPC rows).
pub const PIPER_PSIS_NODES: [u32; 2] = [9_990_101, 9_990_102];
/// Nodes of T1 (Table A3 "T1": held in global Y).
pub const PIPER_T1_NODES: [u32; 1] = [9_990_103];
/// Nodes of the head coordinate system: merged to T4 with `*CONSTRAINED_EXTRA_NODES_SET`
/// (Table A3 "Head").
pub const PIPER_HEAD_CS_NODES: [u32; 3] = [9_990_104, 9_990_105, 9_990_106];
/// Left and right medial femoral condyle nodes: the ends of the Table A3 "Femurs" beam.
pub const PIPER_CONDYLE_NODES: [u32; 2] = [9_990_107, 9_990_108];

// ---- the settling deck's own ids ----

/// Part set of the occupant (every PIPER part): damping, initial velocity, contacts.
pub const SETTLE_OCCUPANT_PART_SET: u32 = 9_800_001;
/// Part set of the booster deck's booster parts (mesh and wide lap guides).
pub const SETTLE_BOOSTER_PART_SET: u32 = 9_800_002;
/// Part set of the bench foam parts.
pub const SETTLE_BENCH_PART_SET: u32 = 9_800_003;
/// Part set written to the springback (dynain) file: occupant, booster and bench.
pub const SETTLE_OUTPUT_PART_SET: u32 = 9_800_004;
/// Node set of the two PSIS nodes.
pub const SETTLE_PSIS_NODE_SET: u32 = 9_800_011;
/// Node set of T1.
pub const SETTLE_T1_NODE_SET: u32 = 9_800_012;
/// Node set of the head coordinate system nodes.
pub const SETTLE_HEAD_NODE_SET: u32 = 9_800_013;
/// The constant-1 curve: gravity (scaled by g) and damping (scaled by the constant).
pub const SETTLE_CONSTANT_CURVE: u32 = 9_800_021;
/// The seatback coordinate system of the PSIS constraints.
pub const SETTLE_SEATBACK_CS: u32 = 9_800_031;
/// Part, section, material and element id of the femoral-condyle beam.
pub const SETTLE_KNEE_BEAM: u32 = 9_800_041;

/// Cross-section area (mm^2) of the femoral-condyle truss; its modulus is chosen so that the
/// axial stiffness `E A / L` is the settings' `knee_link_kn_per_mm`.
const KNEE_BEAM_AREA_MM2: f64 = 100.0;
/// Density (kg/mm^3) of the condyle truss: light (0.015 kg over 150 mm), its own time step
/// far above the flesh's.
const KNEE_BEAM_DENSITY: f64 = 1.0e-6;

fn uq(wxyz: [f64; 4]) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(Quaternion::new(wxyz[0], wxyz[1], wxyz[2], wxyz[3]))
}

/// `x' = R x + t` of a sagittal point (y = 0), projected back to X-Z.
fn move_xz(t: &RigidTransform, p: [f64; 2]) -> [f64; 2] {
    let q = uq(t.rotation_wxyz) * Vector3::new(p[0], 0.0, p[1]);
    [q.x + t.translation_mm[0], q.z + t.translation_mm[2]]
}

fn landmark(points: &[LandmarkPoint], id: LandmarkId) -> Option<[f64; 3]> {
    points.iter().find(|l| l.id == id).map(|l| l.position_mm)
}

fn h_point_xz(points: &[LandmarkPoint]) -> Option<[f64; 2]> {
    let l = landmark(points, LandmarkId::HPointL)?;
    let r = landmark(points, LandmarkId::HPointR)?;
    Some([(l[0] + r[0]) / 2.0, (l[2] + r[2]) / 2.0])
}

fn state(model: &OccupantModel, poses: &[Pose]) -> OccupantState {
    OccupantState {
        poses: poses.to_vec(),
        landmarks: model.landmark_points(poses),
    }
}

/// One caption line of what settling came to.
fn summary(settled: &Settled) -> String {
    let rest = match settled.settle_time_ms {
        Some(t) => format!("at rest from {t:.0} ms"),
        None => "not at rest".to_string(),
    };
    let flags = if settled.flags.is_empty() {
        "none".to_string()
    } else {
        settled
            .flags
            .iter()
            .map(|f| f.name())
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "pelvis sink {:.1} mm, booster sink {:.1} mm, residual KE {:.2} mJ, {rest}; flags: {flags}",
        settled.pelvis_sink_mm, settled.booster_sink_mm, settled.residual_ke_mj
    )
}

/// Sagittal (X-Z, X aft to the right) drawing of the settled state over the initial one:
/// bench cushion and back, the booster at its built pose (dashed) and moved by
/// `settled.booster_transform` (solid), the occupant's shape outlines at the start of the
/// run (dashed) and settled (solid), the H-point before and after, a legend and a caption
/// with the sinks, the residual kinetic energy, the rest time and the flags.
pub fn settle_svg(
    model: &OccupantModel,
    settled: &Settled,
    booster: &Booster,
    bench: &BenchSeat,
    title: &str,
) -> String {
    let initial = state(model, &settled.initial_poses);
    let fin = OccupantState {
        poses: settled.poses.clone(),
        landmarks: settled.landmarks.clone(),
    };
    let before = sagittal_outlines(model, &initial);
    let after = sagittal_outlines(model, &fin);
    let booster_outlines: Vec<&Vec<[f64; 2]>> = [
        &booster.profile.cushion_outline_mm,
        &booster.profile.seatback_outline_mm,
    ]
    .into_iter()
    .filter(|o| o.len() >= 3)
    .collect();
    let moved: Vec<Vec<[f64; 2]>> = booster_outlines
        .iter()
        .map(|o| {
            o.iter()
                .map(|&p| move_xz(&settled.booster_transform, p))
                .collect()
        })
        .collect();
    let bench_outlines = [
        bench.cushion.corners_mm.to_vec(),
        bench.back.corners_mm.to_vec(),
    ];

    let mut lo = [f64::MAX; 2];
    let mut hi = [f64::MIN; 2];
    let all = before
        .iter()
        .chain(&after)
        .map(|(_, o)| o)
        .chain(booster_outlines.iter().copied())
        .chain(&moved)
        .chain(&bench_outlines);
    for p in all.flatten() {
        lo = [lo[0].min(p[0]), lo[1].min(p[1])];
        hi = [hi[0].max(p[0]), hi[1].max(p[1])];
    }
    if lo[0] > hi[0] {
        (lo, hi) = ([0.0; 2], [1.0; 2]);
    }
    let mut svg = Svg::new(lo, hi, 60.0);
    let f = svg.font_mm();
    let bench_style = Style::line("#1f77b4", 0.15 * f).with_fill("#dbe9f6");
    let booster_before = Style::line("#d62728", 0.1 * f).dashed("6 3");
    let booster_after = Style::line("#d62728", 0.15 * f).with_fill("rgba(214,39,40,0.12)");
    let occ_before = Style::line("#7fbf7f", 0.08 * f).dashed("4 2");
    let occ_after = Style::line("#2ca02c", 0.12 * f).with_fill("rgba(44,160,44,0.15)");

    svg.group("bench");
    for o in &bench_outlines {
        svg.polygon(o, &bench_style);
    }
    svg.end_group();
    svg.group("booster initial");
    for o in &booster_outlines {
        svg.polygon(o, &booster_before);
    }
    svg.end_group();
    svg.group("booster settled");
    for o in &moved {
        svg.polygon(o, &booster_after);
    }
    svg.end_group();
    svg.group("occupant initial");
    for (_, o) in &before {
        svg.polygon(o, &occ_before);
    }
    svg.end_group();
    svg.group("occupant settled");
    for (_, o) in &after {
        svg.polygon(o, &occ_after);
    }
    svg.end_group();
    svg.group("h-point");
    let h0 = h_point_xz(&initial.landmarks);
    let h1 = h_point_xz(&settled.landmarks);
    if let (Some(a), Some(b)) = (h0, h1) {
        svg.line(a, b, &Style::line("black", 0.06 * f));
    }
    if let Some(a) = h0 {
        svg.circle(
            a,
            0.5 * f,
            &Style::line("black", 0.1 * f).with_fill("white"),
        );
    }
    if let Some(b) = h1 {
        svg.circle(b, 0.5 * f, &Style::filled("black"));
        svg.text(
            [b[0] + 0.8 * f, b[1] - 0.4 * f],
            &format!("H-point z {:.1}", settled.h_point_z_mm),
            &Style::text(f, Anchor::Start),
        );
    }
    svg.end_group();
    // top left: in front of the torso and above the legs, where the side view is empty
    svg.legend(
        [lo[0], hi[1] - 0.5 * f],
        &[
            ("bench", bench_style.clone()),
            ("booster, initial", booster_before.clone()),
            ("booster, settled", booster_after.clone()),
            ("occupant, initial", occ_before.clone()),
            ("occupant, settled", occ_after.clone()),
            ("H-point path", Style::line("black", 0.1 * f)),
        ],
    );
    let caption = Style::text(f, Anchor::Start);
    svg.text(
        [lo[0], hi[1] + 3.0 * f],
        &format!("{title}: settled (solid) over initial (dashed)"),
        &Style::text(1.3 * f, Anchor::Start),
    );
    svg.text([lo[0], hi[1] + 1.4 * f], &summary(settled), &caption);
    svg.text(
        [lo[0], lo[1] - 2.0 * f],
        &format!(
            "seating step: pelvis lowered {:.1} mm, hip flexion {:.1}/{:.1} deg, torso recline \
             {:.1} deg; force ratio {:.2}, PSIS gap change {:.1} mm; {} steps of {:.3} ms",
            settled.seating.lowered_mm,
            settled.seating.hip_flexion_deg[0],
            settled.seating.hip_flexion_deg[1],
            settled.seating.torso_recline_deg,
            settled.vertical_force_ratio,
            settled.psis_gap_change_mm,
            settled.steps,
            settled.dt_ms
        ),
        &caption,
    );
    svg.finish()
}

/// Chart of `settled.history`: kinetic energy (mJ, log10 axis) against time (ms).
pub fn settle_history_svg(settled: &Settled, title: &str) -> String {
    // log10 of the energy, floored at 1 uJ (a resting model's zero has no logarithm)
    let ke: Vec<(f64, f64)> = settled
        .history
        .iter()
        .map(|h| (h[0], h[1].max(1e-3).log10()))
        .collect();
    line_chart(
        &[Series::line("kinetic energy", ke)],
        "time (ms)",
        "log10 kinetic energy (mJ)",
        title,
    )
}

/// VTK of the settled occupant's contact surfaces (quads, cell data `segment`).
pub fn settle_vtk(
    model: &OccupantModel,
    settled: &Settled,
    title: &str,
) -> Result<String, VtkError> {
    let st = OccupantState {
        poses: settled.poses.clone(),
        landmarks: settled.landmarks.clone(),
    };
    vtk(model, &st, title)
}

/// The LS-DYNA settling deck (paper, "Settling Simulation"; Appendix E Table A3).
///
/// - `placement_deck`: file name of the position stage's `*INCLUDE_TRANSFORM` deck
///   (`<node>.transform.k`) that places the user's PIPER seed model;
/// - `booster_deck`: file name of the booster stage's deck (`<node>.k`: booster and bench,
///   the bench's fixed faces included);
/// - `seatback_axis_xz`: the seatback axis `[x, z]` (up the seatback; the seat geometry's
///   `seatback_frame.axis_xz`, what the placement and `settle` used): the initial velocity
///   points down it and the PSIS constraints are in its frame.
///
/// The deck is written for the embedded run's booster and bench (`booster`, `bench` give the
/// part ids of the contacts); `settled` only adds comment lines with the embedded solver's
/// result, for comparison. `settings` gives the duration, the initial speed, the damping
/// constant, gravity, friction and contact damping, and the condyle beam stiffness.
pub fn settle_deck(
    settled: &Settled,
    booster: &Booster,
    bench: &BenchSeat,
    settings: &SettleSettings,
    placement_deck: &str,
    booster_deck: &str,
    seatback_axis_xz: [f64; 2],
) -> Result<String, KeywordError> {
    let s = settings;
    let mut d = Deck::new("dag settling: PIPER occupant on the booster and bench under gravity");
    d.comment(
        "Pipeline step 4 (paper: Settling Simulation; Appendix E Table A3), for LS-DYNA.\n\
         Units mm, ms, kg, kN (GPa).\n\
         Lines marked USER hold placeholder PIPER ids (99900xx / 99901xx): replace them with the\n\
         ids of your seed model before running. dag's own ids are 98000xx.",
    );
    d.comment(&format!(
        "embedded solver result for comparison: {}; H-point z {:.1} mm; force ratio {:.3}",
        summary(settled),
        settled.h_point_z_mm,
        settled.vertical_force_ratio
    ));
    d.comment(&format!(
        "not in this deck: the embedded run's pre-settle seating step (pelvis lowered {:.1} mm, \
         hip flexion {:.1}/{:.1} deg, torso recline {:.1} deg);\n\
         the deformable model settles from the placement pose itself.",
        settled.seating.lowered_mm,
        settled.seating.hip_flexion_deg[0],
        settled.seating.hip_flexion_deg[1],
        settled.seating.torso_recline_deg
    ));

    // -- models
    d.comment("PIPER seed model placed by the position stage (*INCLUDE_TRANSFORM, offsets 0)");
    d.include(placement_deck);
    d.comment("booster and bench (booster stage deck; bench bottom and back rear fixed)");
    d.include(booster_deck);

    // -- PIPER sets (placeholders)
    let mut occupant_parts: Vec<u32> = PIPER_OTHER_PARTS.to_vec();
    occupant_parts.push(PIPER_T4_PART);
    occupant_parts.extend(PIPER_ARM_PARTS);
    d.comment("USER: every part of the PIPER seed model (placeholders)");
    d.set_part_list(SETTLE_OCCUPANT_PART_SET, &occupant_parts);
    d.comment("USER: left and right PSIS nodes of the seed model");
    d.set_node_list(SETTLE_PSIS_NODE_SET, &PIPER_PSIS_NODES);
    d.comment("USER: nodes of T1");
    d.set_node_list(SETTLE_T1_NODE_SET, &PIPER_T1_NODES);
    d.comment("USER: nodes of the head coordinate system");
    d.set_node_list(SETTLE_HEAD_NODE_SET, &PIPER_HEAD_CS_NODES);

    // -- booster and bench sets (from the booster deck)
    let mut booster_parts: Vec<u32> = booster.parts.iter().map(|p| p.id).collect();
    booster_parts.extend(wide_guide_part_ids(booster));
    let bench_parts: Vec<u32> = bench.part_ids.clone();
    d.comment("booster parts (mesh and wide lap guides) and bench parts of the booster deck");
    d.set_part_list(SETTLE_BOOSTER_PART_SET, &booster_parts);
    d.set_part_list(SETTLE_BENCH_PART_SET, &bench_parts);
    let mut output_parts = occupant_parts.clone();
    output_parts.extend(&booster_parts);
    output_parts.extend(&bench_parts);
    d.set_part_list(SETTLE_OUTPUT_PART_SET, &output_parts);

    // -- loads
    d.comment(&format!(
        "constant 1 over the {} ms run: gravity (SF = g) and the damping constant (SF = D)",
        s.duration_ms
    ));
    d.define_curve(
        SETTLE_CONSTANT_CURVE,
        "constant 1",
        &[(0.0, 1.0), (s.duration_ms, 1.0)],
    );
    d.comment(
        "gravity: *LOAD_BODY gives the acceleration of the reference frame, and the body\n\
         force acts opposite to it (LS-DYNA manual, *LOAD_BODY; the reference\n\
         lsdyna-cards.txt gives only the layout): +g on LOAD_BODY_Z pulls every node\n\
         towards -Z, down, as the embedded run's gravity (0, 0, -g).",
    );
    d.load_body_z(SETTLE_CONSTANT_CURVE, s.gravity_mm_per_ms2);
    d.comment(&format!(
        "paper: translational damping in global Z on every PIPER node, constant 0.15 in the\n\
         model's mm-kg-ms units: f_z = -D m v_z, D = {} /ms (settle_settings module doc);\n\
         curve (constant 1) x SF = D, FLAG = 1 with only STZ = 1",
        s.vertical_damping_per_ms
    ));
    d.block(
        "DAMPING_PART_MASS_SET",
        &[
            &[
                ("psid", Int(SETTLE_OCCUPANT_PART_SET.into())),
                ("lcid", Int(SETTLE_CONSTANT_CURVE.into())),
                ("sf", Real(s.vertical_damping_per_ms)),
                ("flag", Int(1)),
            ],
            &[
                ("stx", Real(0.0)),
                ("sty", Real(0.0)),
                ("stz", Real(1.0)),
                ("srx", Real(0.0)),
                ("sry", Real(0.0)),
                ("srz", Real(0.0)),
            ],
        ],
    )?;
    let n = seatback_axis_xz[0].hypot(seatback_axis_xz[1]);
    // Directions and the velocity rounded to 1e-6 (mm/ms): exact in 9 columns, so each
    // fixed-format field keeps a separating blank (as the placement deck does).
    let round = |x: f64| (x * 1e6).round() / 1e6;
    let ax = if n > 0.0 && n.is_finite() {
        [seatback_axis_xz[0] / n, seatback_axis_xz[1] / n]
    } else {
        return Err(KeywordError::Refused {
            keyword: "INITIAL_VELOCITY_GENERATION".into(),
            field: "seatback_axis_xz".into(),
            value: format!("{seatback_axis_xz:?}"),
            reason: "the seatback axis must be a finite non-zero direction",
        });
    };
    let v = s.initial_speed_mm_per_ms;
    d.comment(&format!(
        "paper: initial velocity {v} mm/ms (m/s) of the occupant down the seatback axis \
         ({:.6}, 0, {:.6}); IRIGID = 1: rigid bones too",
        ax[0], ax[1]
    ));
    d.initial_velocity_generation(
        SETTLE_OCCUPANT_PART_SET,
        1,
        [round(-ax[0] * v), 0.0, round(-ax[1] * v)],
        1,
    );

    // -- Table A3
    d.comment(
        "Table A3 Pelvis: seatback coordinate system, x up the seatback, y global Y\n\
         (medial/lateral), z = x cross y fore/aft (normal to the seatback, forward)",
    );
    d.block(
        "DEFINE_COORDINATE_SYSTEM_TITLE",
        &[
            &[("title", Text("seatback frame".into()))],
            &[
                ("cid", Int(SETTLE_SEATBACK_CS.into())),
                ("xo", Real(0.0)),
                ("yo", Real(0.0)),
                ("zo", Real(0.0)),
                ("xl", Real(round(ax[0]))),
                ("yl", Real(0.0)),
                ("zl", Real(round(ax[1]))),
                ("cidl", Int(0)),
            ],
            &[("xp", Real(0.0)), ("yp", Real(1.0)), ("zp", Real(0.0))],
        ],
    )?;
    d.comment("Table A3 Pelvis: PSIS nodes held in seatback-frame Y and Z (pelvis may rotate)");
    d.block(
        "BOUNDARY_SPC_SET",
        &[&[
            ("nsid", Int(SETTLE_PSIS_NODE_SET.into())),
            ("cid", Int(SETTLE_SEATBACK_CS.into())),
            ("dofx", Int(0)),
            ("dofy", Int(1)),
            ("dofz", Int(1)),
            ("dofrx", Int(0)),
            ("dofry", Int(0)),
            ("dofrz", Int(0)),
        ]],
    )?;
    d.comment(
        "Table A3 T1: held in global Y. The paper did it in T1's material definition; LS-DYNA\n\
         ignores nodal SPCs on rigid-body nodes, so if T1 is a rigid part of the seed model set\n\
         CMO = 1, CON1 = 2 (Y) on its *MAT_RIGID instead of this card.",
    );
    d.boundary_spc_set(
        SETTLE_T1_NODE_SET,
        [false, true, false, false, false, false],
    );
    d.comment("Table A3 Arms: hand bones, radius and ulna (left, right) merged to T4");
    d.comment("USER: the T4 part (PIDL) and the six arm bone parts (PIDC), all rigid");
    let rows: Vec<[(&str, Value); 2]> = PIPER_ARM_PARTS
        .iter()
        .map(|&p| [("pidl", Int(PIPER_T4_PART.into())), ("pidc", Int(p.into()))])
        .collect();
    let cards: Vec<&[(&str, Value)]> = rows.iter().map(|r| r.as_slice()).collect();
    d.block("CONSTRAINED_RIGID_BODIES", &cards)?;
    d.comment("Table A3 Head: the head coordinate system nodes merged to T4");
    d.comment("USER: the T4 part (PID)");
    d.block(
        "CONSTRAINED_EXTRA_NODES_SET",
        &[&[
            ("pid", Int(PIPER_T4_PART.into())),
            ("nsid", Int(SETTLE_HEAD_NODE_SET.into())),
        ]],
    )?;
    let knee = match (
        landmark(&settled.landmarks, LandmarkId::KneeL),
        landmark(&settled.landmarks, LandmarkId::KneeR),
    ) {
        (Some(l), Some(r)) => {
            ((l[0] - r[0]).powi(2) + (l[1] - r[1]).powi(2) + (l[2] - r[2]).powi(2)).sqrt()
        }
        _ => 0.0,
    };
    let length = if knee > 1.0 { knee } else { 150.0 };
    // E A / L = k: the truss has the embedded run's knee-link stiffness at this length.
    let e_gpa = s.knee_link_kn_per_mm * length / KNEE_BEAM_AREA_MM2;
    d.comment(&format!(
        "Table A3 Femurs: a truss between the medial femoral condyles, E A / L = {} kN/mm at\n\
         L = {length:.1} mm (the embedded run's knee distance), A = {KNEE_BEAM_AREA_MM2} mm^2.\n\
         USER: the two condyle nodes on the *ELEMENT_BEAM line",
        s.knee_link_kn_per_mm
    ));
    d.block(
        "SECTION_BEAM_TITLE",
        &[
            &[("title", Text("femoral condyle truss".into()))],
            &[("secid", Int(SETTLE_KNEE_BEAM.into())), ("elform", Int(3))],
            &[("a", Real(KNEE_BEAM_AREA_MM2))],
        ],
    )?;
    d.mat_elastic(
        SETTLE_KNEE_BEAM,
        "femoral condyle truss",
        KNEE_BEAM_DENSITY,
        e_gpa,
        0.3,
    );
    d.part(
        SETTLE_KNEE_BEAM,
        "femoral condyle beam (Table A3)",
        SETTLE_KNEE_BEAM,
        SETTLE_KNEE_BEAM,
    );
    d.block(
        "ELEMENT_BEAM",
        &[&[
            ("eid", Int(SETTLE_KNEE_BEAM.into())),
            ("pid", Int(SETTLE_KNEE_BEAM.into())),
            ("n1", Int(PIPER_CONDYLE_NODES[0].into())),
            ("n2", Int(PIPER_CONDYLE_NODES[1].into())),
        ]],
    )?;

    // -- contacts
    // Contacts are written without the `_ID` option: dynars 1.1 reads an `_ID` card as the
    // first data card (its title offset only knows `_TITLE`), so the heading is a comment.
    d.comment(&format!(
        "contacts: friction as the embedded run, viscous damping {} % of critical, SOFT = 2",
        100.0 * s.contact_damping_ratio
    ));
    for (heading, a, b, fr) in [
        (
            "occupant on booster",
            SETTLE_OCCUPANT_PART_SET,
            SETTLE_BOOSTER_PART_SET,
            &s.occupant_on_booster,
        ),
        (
            "occupant on bench",
            SETTLE_OCCUPANT_PART_SET,
            SETTLE_BENCH_PART_SET,
            &s.occupant_on_bench,
        ),
        (
            "booster on bench",
            SETTLE_BOOSTER_PART_SET,
            SETTLE_BENCH_PART_SET,
            &s.booster_on_bench,
        ),
    ] {
        d.comment(&format!("contact: {heading}"));
        d.contact_automatic_surface_to_surface(&Contact {
            surfa: a,
            surfb: b,
            surfatyp: 2,
            surfbtyp: 2,
            fs: fr.static_coef,
            fd: fr.dynamic_coef,
            vdc: 100.0 * s.contact_damping_ratio,
            soft: Some(2),
            ..Contact::default()
        });
    }

    // -- run and output
    d.control_termination(s.duration_ms);
    d.control_energy();
    d.comment("the settled state of occupant, booster and bench (dynain) at the end time");
    d.block(
        "INTERFACE_SPRINGBACK_LSDYNA",
        &[&[
            ("psid", Int(SETTLE_OUTPUT_PART_SET.into())),
            ("nshv", Int(999)),
            ("ftype", Int(0)),
        ]],
    )?;
    let dt = s.history_interval_ms;
    for which in ["GLSTAT", "MATSUM", "RCFORC", "NODOUT"] {
        d.database_ascii(which, dt, 3);
    }
    d.block(
        "DATABASE_SPCFORC",
        &[&[("dt", Real(dt)), ("binary", Int(3))]],
    )?;
    d.block(
        "DATABASE_HISTORY_NODE_SET",
        &[&[
            ("id1", Int(SETTLE_PSIS_NODE_SET.into())),
            ("id2", Int(SETTLE_T1_NODE_SET.into())),
        ]],
    )?;
    d.database_binary_d3plot((s.duration_ms / 40.0).max(dt));
    d.try_finish()
}
