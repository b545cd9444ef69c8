//! The LS-DYNA final-simulation deck, including a placed stand-in seed model (the position
//! stage's `*INCLUDE_TRANSFORM` deck), the booster stage's deck and the routed belt deck with
//! the crash's hysteretic webbing (the real writers), is read by the independent parser
//! `dynars` with every include resolved and no errors; `*MAT_SEATBELT` loads along EA from a
//! 0.1 % yield point and unloads along a curve `webbing_unloading_ratio` times steeper; the pulse curve's points read back as the pulse (zero-padded to
//! the 120 ms end), `*LOAD_BODY_X` takes it with SF = +g (occupant thrown towards -X),
//! gravity is `*LOAD_BODY_Z` on its own constant curve, and the termination time, output
//! requests and history node ids are the input's.
use crate::belt_fixture;
use crate::export_belt_deck_accepted_by_dynars::oracle_errors;
use crate::readers::deck::field;
use dag::booster::export::booster_deck;
use dag::booster::{BenchSettings, BoosterSettings, build_bench, build_meshed};
use dag::crash::{G_MM_PER_MS2, Pulse};
use dag::export::belt_deck::belt_deck;
use dag::export::crash_deck::{CrashDeckInput, CrashDeckSettings, CrashIds, crash_deck};
use dag::export::keyword::Deck;
use dag::occupant::export::transform_deck;
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, catalog, position};
use dag::scene::{CrashSettings, seat_geometry};
use dynars::deck::parse_deck;

/// Landmark nodes of a stand-in seed model: (name, id).
const LANDMARKS: [(&str, u32); 9] = [
    ("head CG", 9_990_201),
    ("H-point left", 9_990_202),
    ("H-point right", 9_990_203),
    ("knee left", 9_990_204),
    ("knee right", 9_990_205),
    ("ASIS left", 9_990_206),
    ("ASIS right", 9_990_207),
    ("T1", 9_990_208),
    ("sternum\n(mid)", 9_990_209),
];

fn stand_in_seed() -> String {
    let mut d = Deck::new("stand-in PIPER seed model");
    for (k, (_, n)) in LANDMARKS.iter().enumerate() {
        d.node(*n, [k as f64 * 10.0, 0.0, 300.0]);
    }
    d.try_finish().unwrap()
}

/// The points of curve `lcid` as dynars reads them (A1, O1 of each data row after LCID).
fn curve(deck: &dynars::deck::Deck, lcid: u32) -> Vec<[f64; 2]> {
    let k = deck
        .curve(lcid.into())
        .unwrap_or_else(|| panic!("no curve {lcid}"));
    k.cards()
        .skip(2) // title, LCID card
        .map(|c| {
            let v = |i: usize| c.at(i).and_then(|f| f.as_f64()).expect("a number");
            [v(0), v(1)]
        })
        .collect()
}

#[test]
fn crash_deck_parses_clean_and_reads_back_the_pulse() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let meshed = build_meshed(
        &dag::testkit::reference_spec(),
        &bench,
        &BoosterSettings::default(),
    )
    .unwrap();
    let booster = meshed.booster.clone();
    let occ = OccupantSettings::default();
    let model = OccupantModel::build(&occ).unwrap();
    let seat = seat_geometry(&booster, &bench, 19.0);
    let placement = position(
        &model,
        &catalog(&occ).unwrap(),
        &seat,
        &PositionSettings::default(),
    )
    .unwrap();

    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, text: &str| std::fs::write(dir.path().join(name), text).unwrap();
    write("piper_seed.k", &stand_in_seed());
    write(
        "placement.transform.k",
        &transform_deck(&placement, "piper_seed.k", "placement").unwrap(),
    );
    write(
        "booster.k",
        &booster_deck(&meshed, &bench, "booster").unwrap(),
    );
    let cs = CrashSettings::default();
    let belt = belt_deck(
        &belt_fixture::routed(),
        &(&cs).into(),
        &belt_fixture::retractor(),
        "belt",
    )
    .unwrap();
    write("belt.k", &belt);

    // a pulse that does not start at 0 and ends non-zero: padded both ends
    let pulse = Pulse::new(
        "measured",
        vec![[2.0, 0.5], [14.0, 23.7], [47.25, 24.1], [80.0, 0.25]],
    )
    .unwrap();
    let input = CrashDeckInput {
        title: "dag crash test".into(),
        model_includes: vec!["placement.transform.k".into(), "booster.k".into()],
        belt_include: "belt.k".into(),
        pulse: pulse.clone(),
        history_nodes: LANDMARKS.iter().map(|(n, i)| (n.to_string(), *i)).collect(),
        settings: CrashDeckSettings::default(),
        ids: CrashIds::default(),
    };
    let text = crash_deck(&input).unwrap();
    write("crash.k", &text);
    let wide: Vec<&str> = text.lines().filter(|l| l.len() > 80).collect();
    assert!(
        wide.is_empty(),
        "lines over 80 columns:\n{}",
        wide.join("\n")
    );

    let deck = parse_deck(&dir.path().join("crash.k")).unwrap();
    let errors = oracle_errors(&deck, &belt);
    assert!(errors.is_empty(), "dynars errors:\n{}", errors.join("\n"));
    let files: Vec<String> = deck
        .files()
        .map(|f| f.path().file_name().unwrap().to_string_lossy().to_string())
        .collect();
    for f in [
        "crash.k",
        "placement.transform.k",
        "piper_seed.k",
        "booster.k",
        "belt.k",
    ] {
        assert!(files.iter().any(|g| g == f), "{f} not read: {files:?}");
    }

    // the webbing: loading curve with its yield point, unloading k times steeper
    let (load, unload) = (
        field(&deck, "MAT_SEATBELT", "LLCID"),
        field(&deck, "MAT_SEATBELT", "ULCID"),
    );
    assert_ne!(
        load, unload,
        "hysteretic webbing unloads along its own curve"
    );
    let ea = cs.webbing_ea_kn;
    let l = curve(&deck, load as u32);
    assert_eq!(l.len(), 3);
    assert!((l[1][0] - 0.001).abs() < 1e-12 && (l[1][1] / (ea * 0.001) - 1.0).abs() < 1e-4);
    assert!(
        (l[2][1] / l[2][0] / ea - 1.0).abs() < 1e-4,
        "loading slope EA"
    );
    let u = curve(&deck, unload as u32);
    let k = cs.webbing_unloading_ratio;
    assert_eq!(u.len(), 2);
    assert!(
        (u[1][1] / u[1][0] / (k * ea) - 1.0).abs() < 1e-4,
        "unloading slope k EA: {u:?}"
    );

    // the pulse: LOAD_BODY_X on the pulse curve with SF = +G, points as given, padded
    let ids = CrashIds::default();
    assert_eq!(field(&deck, "LOAD_BODY_X", "LCID"), ids.pulse_curve as f64);
    assert_eq!(field(&deck, "LOAD_BODY_X", "SF"), G_MM_PER_MS2);
    let mut want = vec![[0.0, 0.0], [2.0 - 1e-3, 0.0]];
    want.extend(&pulse.points);
    want.extend([[80.0 + 1e-3, 0.0], [120.0, 0.0]]);
    assert_eq!(curve(&deck, ids.pulse_curve), want);
    // gravity: +g on LOAD_BODY_Z times its own constant-1 curve over the run
    assert_eq!(
        field(&deck, "LOAD_BODY_Z", "LCID"),
        ids.gravity_curve as f64
    );
    assert_eq!(field(&deck, "LOAD_BODY_Z", "SF"), 9.81e-3);
    assert_eq!(curve(&deck, ids.gravity_curve), [[0.0, 1.0], [120.0, 1.0]]);

    assert_eq!(field(&deck, "CONTROL_TERMINATION", "ENDTIM"), 120.0);
    assert_eq!(field(&deck, "CONTROL_TIMESTEP", "TSSFAC"), 0.9);
    for kw in [
        "DATABASE_NODOUT",
        "DATABASE_SBTOUT",
        "DATABASE_GLSTAT",
        "DATABASE_RCFORC",
    ] {
        assert_eq!(field(&deck, kw, "DT"), 0.1, "{kw}");
    }
    let hist: Vec<i64> = deck
        .keywords("DATABASE_HISTORY_NODE")
        .flat_map(|k| {
            k.cards()
                .flat_map(|c| (0..8).filter_map(move |i| c.at(i).and_then(|f| f.as_i64())))
                .collect::<Vec<_>>()
        })
        .collect();
    let want: Vec<i64> = LANDMARKS.iter().map(|l| l.1 as i64).collect();
    assert_eq!(hist, want);
    assert!(text.contains("$ history node 9990201: head CG\n"));
    assert!(text.contains("$ history node 9990209: sternum (mid)\n"));
    assert!(text.ends_with("*END\n"));
}

#[test]
fn crash_deck_refuses_a_non_positive_end_time() {
    let input = CrashDeckInput {
        title: "t".into(),
        model_includes: vec![],
        belt_include: "belt.k".into(),
        pulse: Pulse::nominal_fmvss213(),
        history_nodes: vec![],
        settings: CrashDeckSettings {
            termination_ms: 0.0,
            ..CrashDeckSettings::default()
        },
        ids: CrashIds::default(),
    };
    let e = crash_deck(&input).unwrap_err();
    assert!(e.to_string().contains("termination_ms"), "{e}");
}
