//! The encoded bytes of a reference value of every artifact type are pinned (by BLAKE3
//! digest) together with the version of the stage that produces it. A change to an
//! artifact's layout or to what its stage computes for the same inputs — which makes a
//! cached result differ from what a clean run would compute — fails here until the stage's
//! `VERSION` is bumped and the pin updated; the failure message gives both.
use dag::booster::{BenchSettings, BoosterSettings, build, build_bench};
use dag::engine::Digest;
use dag::occupant::seeds::{catalog, seed_of};
use dag::occupant::{OccupantModel, OccupantSettings, PositionSettings, position};
use dag::scene::{
    CrashSettings, RouteSettings, SettleSettings, crash, route, seat_geometry, settle,
};
use dag::stages::artifacts::{
    DesignTable, FeasibilityReport, OccupantArtifact, Positioned, StudyTable,
};
use dag::stages::typed::{Artifact, DomainStage};
use dag::stages::verdict::{Rejected, Verdict};
use dag::stages::{
    bench, booster, design, occupant, position as pos, pulse, route as rt, sample, seed,
    settle as st, table,
};
use dag::study::{Design, LapAnchor, Posture, UnitPoint};
use dag::testkit::reference_spec;

/// (artifact type, producing stage, its version when pinned, digest of the reference bytes).
const PINS: &[(&str, &str, u32, &str)] = &[
    (
        "design",
        "design",
        1,
        "9edbcedeebc4f0526d2a87afefa12e4814a70e6388bf895f8ba88a1b55cbf18c",
    ),
    (
        "booster-spec",
        "design",
        1,
        "4533dbf5ba08fc53ee048a5c58b5fbeb77118b14b059898c6e5e75dd1cfbd922",
    ),
    (
        "design-table",
        "sample",
        5,
        "111327e12608d1f9af787abb62c6f15752dcd65ac7c5601ec7e425ff8fa1ae40",
    ),
    (
        "bench",
        "bench",
        3,
        "a5c2c7a99f689fe77ad1a7a312c4b253a770fb3dcd4feac04474e41ea844e78d",
    ),
    (
        "bench-seat",
        "bench-seat",
        4,
        "dc995f946b5cf0ede74c4f05422bdabf6734fef282244cbc1e77f70243cbd877",
    ),
    (
        "booster",
        "booster",
        3,
        "7016d6339104130e7bd8b4c53e19817ccd0ab29278a03d84d2933e154549c2b0",
    ),
    (
        "booster",
        "booster",
        3,
        "6541d6fb163ae1acb6eeef0724901af0da9d7cd6d09ad85ca7b69327cdfb105f",
    ),
    (
        "occupant-model",
        "occupant",
        3,
        "4b914963d84907b1d2ddecc7f794740d18dcf63975d0adef3ad2e47266b508be",
    ),
    (
        "seed",
        "seed",
        2,
        "7c096e6ced55f0bc58eea22834f0af54c0dd033dd55c000185866fa376ba5758",
    ),
    (
        "placement",
        "position",
        3,
        "18b4b8dbfae90024f953d343bcf5e96448a9693ac95208b624ca8bced248bc46",
    ),
    (
        "settled",
        "settle",
        5,
        "ae9bb4bb1f09ab351d4ebe3a1abbadfa0f66e12f98920301087decbdfc85689b",
    ),
    (
        "routed",
        "route",
        11,
        "ff8ca36f8373d64acc2c44edf83a666f5fefc60dcc34b983a136629c83ac7e49",
    ),
    (
        "crashed",
        "crash",
        18,
        "916b22657744126d6e924c9f851f4c2c2fac4680bb155ac5e3952ba58ac53a82",
    ),
    (
        "metrics",
        "metrics",
        16,
        "d5eb7ae978c058baf57bbbacf5016c450bc77713b9717e7796146e92a6e8adeb",
    ),
    (
        "pulse",
        "pulse",
        1,
        "b15f9dd5d4985d09141a687b29f53581ac991510a8813d6087fadab9623238a0",
    ),
    (
        "study-table",
        "study-table",
        6,
        "b9df6a9add6e6563da02a4c56302068bd4a3c748471a9bfb20f41253d10c5950",
    ),
];

fn pinned<S: DomainStage, A: Artifact>(value: &A, got: &mut Vec<(String, String, u32, String)>) {
    got.push((
        A::TYPE.to_string(),
        S::NAME.to_string(),
        S::VERSION,
        Digest::of(&value.encode()).hex(),
    ));
}

#[test]
fn artifact_encodings_are_pinned_to_their_stage_versions() {
    let spec = reference_spec();
    let design = Design {
        index: 7,
        booster: spec.clone(),
        lap_anchor: LapAnchor::Aft,
        posture: Posture::Moderate,
    };
    let table_of_designs = DesignTable {
        points: vec![UnitPoint {
            continuous: vec![0.125, 0.5, 0.875],
            levels: vec![0, 1, 2],
        }],
        designs: vec![design.clone()],
        feasibility: FeasibilityReport {
            constrained: true,
            probe_points: 1000,
            probe_infeasible: 50,
            probe_by_check: vec![("CushionPastBenchEnd".into(), 36), ("Thickness".into(), 14)],
            infeasible_designs: vec![(3, "CushionPastBenchEnd: 512.0 mm > 510.0 mm".into())],
        },
    };
    let bench_v = build_bench(&BenchSettings::default()).expect("bench");
    let booster_v: Verdict<_> =
        Verdict::Ok(build(&spec, &bench_v, &BoosterSettings::default()).expect("booster"));
    let rejected: Verdict<dag::booster::Booster> = Verdict::Rejected(Rejected {
        stage: "booster".into(),
        check: "CushionPastBenchEnd".into(),
        detail: "cushion bottom front at 557.4 mm; the bench cushion ends at 510.0 mm".into(),
    });
    let occ_settings = OccupantSettings::default();
    let model = OccupantModel::build(&occ_settings).expect("occupant");
    let occ = OccupantArtifact {
        settings: occ_settings.clone(),
        model: model.clone(),
    };
    let seed_v = seed_of(&model, 2, 3, &occ_settings).expect("seed");
    let seeds = catalog(&occ_settings).expect("catalog");
    let Verdict::Ok(b) = &booster_v else {
        unreachable!()
    };
    let seat = seat_geometry(b, &bench_v, design.posture.psis_gap_mm());
    let placed: Verdict<Positioned> =
        match position(&model, &seeds, &seat, &PositionSettings::default()) {
            Ok(placement) => Verdict::Ok(Positioned { placement, seat }),
            Err(e) => panic!("the reference design must place: {e}"),
        };
    // settling: a short run (the bytes, not the physics, are what is pinned here)
    let Verdict::Ok(pv) = &placed else {
        unreachable!()
    };
    let short = SettleSettings {
        duration_ms: 60.0,
        ..SettleSettings::default()
    };
    let settled: Verdict<_> = Verdict::Ok(
        settle(&model, &pv.placement, &pv.seat, b, &bench_v.seat(), &short).expect("settles"),
    );
    let Verdict::Ok(sv) = &settled else {
        unreachable!()
    };
    let brief = RouteSettings {
        routing_ms: 5.0,
        ..RouteSettings::default()
    };
    let routed: Verdict<_> = Verdict::Ok(
        route(
            &model,
            sv,
            b,
            &bench_v,
            &bench_v.lap_anchors_forward,
            &brief,
        )
        .expect("routes"),
    );
    let Verdict::Ok(rv) = &routed else {
        unreachable!()
    };
    // a short crash: the encoding of a real record, not its physics
    let brief_crash = CrashSettings {
        duration_ms: 2.0,
        tighten_ms: 1.0,
        ..CrashSettings::default()
    };
    let pulse_curve = dag::sim::Curve::new(
        dag::crash::Pulse::nominal_fmvss213().curve_points(brief_crash.duration_ms),
    )
    .expect("curve");
    let crashed: Verdict<_> = Verdict::Ok(
        crash(&model, sv, rv, b, &bench_v, &pulse_curve, &brief_crash).expect("crashes"),
    );
    let Verdict::Ok(cv) = &crashed else {
        unreachable!()
    };
    let metrics_v: Verdict<_> = Verdict::Ok(
        dag::metrics::metrics(cv, 0.0, 0.0, &dag::metrics::MetricsSettings::default())
            .expect("metrics"),
    );
    let not_run = Verdict::Rejected(match &rejected {
        Verdict::Rejected(r) => r.clone(),
        _ => unreachable!(),
    });
    let study = StudyTable {
        rows: table::rows(
            &[design.clone(), design.clone()],
            &[booster_v.clone(), rejected.clone()],
            &[
                placed.clone(),
                Verdict::Rejected(match &rejected {
                    Verdict::Rejected(r) => r.clone(),
                    _ => unreachable!(),
                }),
            ],
            &[settled.clone(), not_run],
            &[],
            &[],
        ),
    };

    let mut got = Vec::new();
    pinned::<design::DesignStage, _>(&design, &mut got);
    pinned::<design::DesignStage, _>(&spec, &mut got);
    pinned::<sample::Sample, _>(&table_of_designs, &mut got);
    pinned::<bench::BenchStage, _>(&bench_v, &mut got);
    pinned::<bench::BenchSeatStage, _>(&bench_v.seat(), &mut got);
    pinned::<booster::BoosterStage, _>(&booster_v, &mut got);
    pinned::<booster::BoosterStage, _>(&rejected, &mut got);
    pinned::<occupant::OccupantStage, _>(&occ, &mut got);
    pinned::<seed::SeedStage, _>(&seed_v, &mut got);
    pinned::<pos::PositionStage, _>(&placed, &mut got);
    pinned::<st::SettleStage, _>(&settled, &mut got);
    pinned::<rt::RouteStage, _>(&routed, &mut got);
    pinned::<dag::stages::crash::CrashStage, _>(&crashed, &mut got);
    pinned::<dag::stages::metrics::MetricsStage, _>(&metrics_v, &mut got);
    let nominal = dag::crash::Pulse::nominal_fmvss213();
    let pulse_v = pulse::PulseArtifact {
        report: nominal.report(&dag::crash::PulseLimits::default()),
        pulse: nominal,
    };
    pinned::<pulse::PulseStage, _>(&pulse_v, &mut got);
    pinned::<table::TableStage, _>(&study, &mut got);

    let table_text: String = got
        .iter()
        .map(|(t, s, v, d)| format!("    ({t:?}, {s:?}, {v}, {d:?}),\n"))
        .collect();
    assert_eq!(got.len(), PINS.len(), "pins to write:\n{table_text}");
    let mut problems = Vec::new();
    for ((t, s, v, d), (pt, ps, pv, pd)) in got.iter().zip(PINS) {
        assert_eq!(
            (t.as_str(), s.as_str()),
            (*pt, *ps),
            "pins out of order:\n{table_text}"
        );
        if d != pd && v == pv {
            problems.push(format!(
                "artifact `{t}` from stage `{s}` encodes differently but the stage is still v{v}: \
                 bump `{s}`'s VERSION (a cached result is no longer what a clean run computes)"
            ));
        } else if d != pd || v != pv {
            problems.push(format!("stage `{s}` is v{v} now: update its pin"));
        }
    }
    assert!(
        problems.is_empty(),
        "{}\nnew pins:\n{table_text}",
        problems.join("\n")
    );
}
