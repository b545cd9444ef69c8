//! The LS-DYNA settling deck, with the position stage's placement deck, the booster stage's
//! deck and a stand-in seed model defining the placeholder PIPER ids, is read by the
//! independent parser `dynars` with no errors (every reference resolves, rigid-body cards
//! name rigid parts, includes present, no duplicate ids), and the damping, gravity curve,
//! termination time and initial velocity it reads back are the settings'.

use crate::readers;
use crate::readers::deck::field;
use crate::settle_fixture::fixture;
use dag::booster::export::booster_deck;
use dag::booster::{BoosterSettings, build_meshed};
use dag::export::keyword::Deck;
use dag::export::settle::*;
use dag::occupant::export::transform_deck;
use dynars::deck::parse_deck;
use dynars::validate::Rule;

/// A stand-in for the user's PIPER seed model: every placeholder node and part, T4 and the
/// arm bones rigid (as the paper's `*CONSTRAINED_RIGID_BODIES` needs).
fn stand_in_seed() -> String {
    let mut d = Deck::new("stand-in PIPER seed model");
    let nodes = PIPER_PSIS_NODES
        .iter()
        .chain(&PIPER_T1_NODES)
        .chain(&PIPER_HEAD_CS_NODES)
        .chain(&PIPER_CONDYLE_NODES);
    for (k, &n) in nodes.enumerate() {
        d.node(n, [k as f64 * 10.0, 0.0, 300.0]);
    }
    d.section_solid(1, 1);
    d.mat_elastic(1, "flesh", 1e-6, 1e-3, 0.45);
    d.mat_rigid(2, "bone", 2e-6, 10.0, 0.3);
    for &p in &PIPER_OTHER_PARTS {
        d.part(p, "flesh", 1, 1);
    }
    for &p in std::iter::once(&PIPER_T4_PART).chain(&PIPER_ARM_PARTS) {
        d.part(p, "bone", 1, 2);
    }
    d.try_finish().unwrap()
}

#[test]
fn settle_deck_parses_clean_and_reads_back_the_settings() {
    let f = fixture();
    let s = &f.settings;
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| std::fs::write(dir.path().join(name), text).unwrap();
    write("piper_seed.k", &stand_in_seed());
    write(
        "placement.transform.k",
        &transform_deck(&f.placement, "piper_seed.k", "placement").unwrap(),
    );
    write(
        "booster.k",
        &booster_deck(
            &build_meshed(&f.booster.spec, &f.bench, &BoosterSettings::default()).unwrap(),
            &f.bench,
            "booster",
        )
        .unwrap(),
    );
    let axis = f.seat.seatback_frame.axis_xz;
    let text = settle_deck(
        &f.settled,
        &f.booster,
        &f.bench.seat(),
        s,
        "placement.transform.k",
        "booster.k",
        axis,
    )
    .unwrap();
    write("settle.k", &text);

    let deck = parse_deck(&dir.path().join("settle.k")).unwrap();
    let mut errors = readers::deck::errors(&deck);
    errors.extend(readers::deck::error_lines(
        &deck.validate([Rule::rigid_context()]),
    ));
    assert!(errors.is_empty(), "dynars errors:\n{}", errors.join("\n"));

    // every keyword the settling needs is there, with the placeholders marked for the user
    for kw in [
        "INCLUDE",
        "LOAD_BODY_Z",
        "DEFINE_CURVE_TITLE",
        "DAMPING_PART_MASS_SET",
        "INITIAL_VELOCITY_GENERATION",
        "DEFINE_COORDINATE_SYSTEM_TITLE",
        "BOUNDARY_SPC_SET",
        "CONSTRAINED_RIGID_BODIES",
        "CONSTRAINED_EXTRA_NODES_SET",
        "ELEMENT_BEAM",
        "SECTION_BEAM_TITLE",
        "CONTACT_AUTOMATIC_SURFACE_TO_SURFACE",
        "CONTROL_TERMINATION",
        "INTERFACE_SPRINGBACK_LSDYNA",
        "DATABASE_GLSTAT",
        "DATABASE_BINARY_D3PLOT",
    ] {
        assert!(
            text.lines().any(|l| l.trim() == format!("*{kw}")),
            "no *{kw} in the deck"
        );
    }
    assert_eq!(text.lines().filter(|l| l.starts_with("$ USER:")).count(), 7);

    // damping: curve (constant 1) x SF = D, only the Z component
    assert_eq!(
        field(&deck, "DAMPING_PART_MASS_SET", "SF"),
        s.vertical_damping_per_ms
    );
    assert_eq!(field(&deck, "DAMPING_PART_MASS_SET", "FLAG"), 1.0);
    assert_eq!(field(&deck, "DAMPING_PART_MASS_SET", "STZ"), 1.0);
    for c in ["STX", "STY", "SRX", "SRY", "SRZ"] {
        assert_eq!(field(&deck, "DAMPING_PART_MASS_SET", c), 0.0, "{c}");
    }
    // gravity: +g on LOAD_BODY_Z times the constant-1 curve over the duration
    assert_eq!(field(&deck, "LOAD_BODY_Z", "SF"), s.gravity_mm_per_ms2);
    let lcid = field(&deck, "LOAD_BODY_Z", "LCID");
    assert_eq!(lcid, field(&deck, "DAMPING_PART_MASS_SET", "LCID"));
    assert!(
        deck.keywords("DEFINE_CURVE_TITLE")
            .any(|k| k.field("LCID").and_then(|f| f.as_f64()) == Some(lcid)),
        "the gravity curve"
    );
    // its points (2E20) by a fixed-column reader: the data lines after the LCID card
    let mut points = Vec::new();
    let mut inside = false;
    for l in text.lines() {
        if l.starts_with('*') {
            inside = l.trim() == "*DEFINE_CURVE_TITLE";
        } else if inside && !l.starts_with('$') {
            points.push(l);
        }
    }
    assert_eq!(points[1].trim().parse::<f64>().unwrap(), lcid);
    let points: Vec<(f64, f64)> = points[2..]
        .iter()
        .map(|l| {
            (
                l[..20].trim().parse().unwrap(),
                l[20..].trim().parse().unwrap(),
            )
        })
        .collect();
    assert_eq!(points, [(0.0, 1.0), (s.duration_ms, 1.0)]);
    assert_eq!(field(&deck, "CONTROL_TERMINATION", "ENDTIM"), s.duration_ms);
    // initial velocity: the settings' speed down the seatback axis, on the occupant part set
    let v = ["VX", "VY", "VZ"].map(|c| field(&deck, "INITIAL_VELOCITY_GENERATION", c));
    let speed = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
    assert!(
        (speed - s.initial_speed_mm_per_ms).abs() < 2e-6,
        "speed {speed}"
    );
    let n = axis[0].hypot(axis[1]);
    assert!((v[0] / speed + axis[0] / n).abs() < 5e-6 && v[1] == 0.0);
    assert!(
        (v[2] / speed + axis[1] / n).abs() < 5e-6,
        "down the seatback axis"
    );
    assert_eq!(
        field(&deck, "INITIAL_VELOCITY_GENERATION", "ID"),
        SETTLE_OCCUPANT_PART_SET as f64
    );
    assert_eq!(field(&deck, "INITIAL_VELOCITY_GENERATION", "STYP"), 1.0);
}
