//! With a booster rigid part given, the belt cards tie every booster-held point (SR5, SR2,
//! SR1) and the root of the booster guide's strap (SR4) to that part with
//! `*CONSTRAINED_EXTRA_NODES_NODE` and fix only the bench-held ones (lap anchor, D-ring,
//! retractor, the buckle strap's root) in space; without it the booster points are fixed
//! too and marked `$ USER:`.

use crate::belt_fixture;
use dag::export::belt_deck::{BeltIds, belt_cards, belt_mesh};
use dag::export::keyword::Deck;

fn deck_text(ids: &BeltIds) -> String {
    let mut d = Deck::new("belt in a combined deck");
    belt_cards(
        &mut d,
        &belt_fixture::routed(),
        &belt_fixture::webbing(),
        &belt_fixture::retractor(),
        ids,
    )
    .unwrap();
    d.try_finish().unwrap()
}

fn ints(deck: &dynars::deck::Deck, kw: &str, col: &str) -> Vec<i64> {
    deck.table(kw)
        .map(|t| t.column(col).unwrap().as_int().unwrap().to_vec())
        .unwrap_or_default()
}

#[test]
fn booster_points_go_to_the_rigid_part_and_bench_points_are_fixed() {
    let r = belt_fixture::routed();
    let m = belt_mesh(&r).unwrap();
    let ids = BeltIds {
        booster_rigid_part: Some(812),
        ..BeltIds::default()
    };
    let node = |name: &str| {
        let i = r.points.iter().position(|p| p.name == name).unwrap();
        i64::from(ids.first_node) + m.point_nodes[i] as i64
    };
    // strap bases follow the belt nodes, in point order: SR4's, then SR3's
    let base_sr4 = i64::from(ids.first_node) + m.nodes_mm.len() as i64;
    let base_sr3 = base_sr4 + 1;

    let text = deck_text(&ids);
    let (_dir, deck) = belt_fixture::parsed(&text);
    let mut tied = ints(&deck, "CONSTRAINED_EXTRA_NODES_NODE", "NID");
    tied.sort();
    let mut want = vec![node("SR5"), node("SR2"), node("SR1"), base_sr4];
    want.sort();
    assert_eq!(tied, want);
    assert!(
        ints(&deck, "CONSTRAINED_EXTRA_NODES_NODE", "PID")
            .iter()
            .all(|&p| p == 812)
    );
    let mut fixed = ints(&deck, "BOUNDARY_SPC_NODE", "NID");
    fixed.sort();
    let mut want = vec![
        node("lap-anchor"),
        node("d-ring"),
        node("retractor"),
        base_sr3,
    ];
    want.sort();
    assert_eq!(fixed, want);
    assert!(!text.contains("USER:"));
    // the strap points themselves hang free: neither tied nor fixed
    for n in [node("SR4"), node("SR3")] {
        assert!(!tied.contains(&n) && !fixed.contains(&n));
    }

    // without a rigid part: all held points fixed, the booster ones flagged for the user
    let text = deck_text(&BeltIds::default());
    let (_dir, deck) = belt_fixture::parsed(&text);
    assert!(ints(&deck, "CONSTRAINED_EXTRA_NODES_NODE", "NID").is_empty());
    assert_eq!(ints(&deck, "BOUNDARY_SPC_NODE", "NID").len(), 8);
    // the USER comment lists the four booster-held nodes, one line each
    let lines: Vec<&str> = text.lines().collect();
    let at = lines.iter().position(|l| l.starts_with("$ USER:")).unwrap();
    let listed: Vec<&str> = lines[at + 1..]
        .iter()
        .take_while(|l| l.starts_with("$ "))
        .filter(|l| l.contains(": node "))
        .copied()
        .collect();
    assert_eq!(listed.len(), 4, "{listed:?}");
    for (name, n) in [
        ("SR5", node("SR5")),
        ("SR2", node("SR2")),
        ("SR1", node("SR1")),
        ("SR4 strap base", base_sr4),
    ] {
        assert!(
            listed.contains(&format!("$   {name}: node {n}").as_str()),
            "{name}"
        );
    }
}
