//! Every exported booster + bench deck (full and backless, high and low stiffness, ISOFIX,
//! every lap guide type) is read by the independent parser `dynars` with no validation
//! errors (references resolve, no duplicate ids), and it reads back every node and element.

use crate::readers;
use dag::booster::export::booster_deck;
use dag::booster::*;
use dag::testkit;
use dynars::deck::parse_deck;

fn variants() -> Vec<BoosterSpec> {
    let r = testkit::reference_spec();
    let mut v = vec![r.clone()];
    v.push(BoosterSpec {
        cushion_stiffness: Stiffness::Low,
        isofix: true,
        lap_guide_type: LapGuide::Narrow,
        ..r.clone()
    });
    v.push(BoosterSpec {
        isofix: true,
        lap_guide_type: LapGuide::Fixed,
        lap_guide_angle_deg: 0.0,
        ..r.clone()
    });
    v.push(BoosterSpec {
        booster_type: BoosterType::Backless,
        seatback_depth_bight_mm: 0.0,
        seatback_depth_300_mm: 0.0,
        shoulder_guide_type: ShoulderGuide::Flexible,
        cushion_stiffness: Stiffness::Low,
        lap_guide_type: LapGuide::Flexible,
        lap_guide_angle_deg: 0.0,
        ..r
    });
    v
}

#[test]
fn booster_and_bench_decks_parse_clean() {
    let bench = build_bench(&BenchSettings::default()).unwrap();
    let s = BoosterSettings::default();
    let dir = tempfile::tempdir().unwrap();
    for (k, spec) in variants().iter().enumerate() {
        let m = build_meshed(spec, &bench, &s).unwrap();
        let b = &m.booster;
        let text = booster_deck(&m, &bench, "booster test").unwrap();
        let path = dir.path().join(format!("booster{k}.k"));
        std::fs::write(&path, &text).unwrap();
        let deck = parse_deck(&path).unwrap();
        let errors: Vec<String> = readers::deck::errors(&deck).into_iter().take(10).collect();
        assert!(
            errors.is_empty(),
            "variant {k}: dynars errors:\n{}",
            errors.join("\n")
        );
        let nodes = deck
            .table("NODE")
            .unwrap()
            .column("nid")
            .unwrap()
            .as_int()
            .unwrap()
            .len();
        let guide_nodes: usize = b
            .guides
            .wide_parts
            .iter()
            .map(|w| w.nodes_mm.len())
            .sum::<usize>()
            + b.guides.sliprings.len()
            + if b.isofix.is_some() { 2 } else { 0 };
        assert_eq!(
            nodes,
            m.mesh.nodes.len() + bench.mesh.nodes.len() + guide_nodes,
            "variant {k}"
        );
        let solids = deck
            .table("ELEMENT_SOLID")
            .unwrap()
            .column("EID")
            .unwrap()
            .as_int()
            .unwrap()
            .len();
        assert_eq!(solids, m.mesh.solids.len() + bench.mesh.solids.len());
    }
}
