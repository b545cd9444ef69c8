//! The standalone belt deck of a hand-built routed belt is read by the independent parser
//! `dynars` with no validation errors (references resolve with connectivity, no duplicate
//! ids), no line is wider than 80 columns, every belt node reads back at its routed position (1e-3 mm), and there is one
//! `*ELEMENT_SEATBELT` block per element, as many elements as path segments plus one strap
//! element per strap point.

use crate::belt_fixture::{self, POINTS};
use crate::readers;
use dag::export::belt_deck::{BeltIds, belt_deck};

/// dynars' error findings, less one known misreading: dynars 1.1 treats every `ELEMENT_*`
/// keyword as one entity per data line (`keywords::DEF_RULES`, `ELEMENT_` prefix, per_line)
/// and reads *every* line of `*ELEMENT_SEATBELT_RETRACTOR` with its first card's layout, so
/// card 2's PULL (50.8 mm, columns 11-20) comes out as an SBRNID "Node 50". That one finding
/// is dropped only if it names the retractor block and its card 2 has PULL = 50.8 there.
pub fn oracle_errors(deck: &dynars::deck::Deck, text: &str) -> Vec<String> {
    let lines: Vec<&str> = text.lines().collect();
    readers::deck::errors(deck)
        .into_iter()
        .filter(|e| {
            let misread = e.contains("ELEMENT_SEATBELT_RETRACTOR.SBRNID references Node 50 ");
            let line: usize = e
                .split_whitespace()
                .next()
                .and_then(|loc| loc.rsplit(':').next())
                .and_then(|n| n.parse().ok())
                .unwrap_or(0);
            // the block holding the finding's line (dynars counts from the keyword line)
            let start = lines[..line.min(lines.len())]
                .iter()
                .rposition(|l| l.starts_with('*'))
                .unwrap_or(0);
            let block = lines[start] == "*ELEMENT_SEATBELT_RETRACTOR";
            let card2 = lines[start + 1..]
                .iter()
                .take_while(|l| !l.starts_with('*'))
                .filter(|l| !l.starts_with('$'))
                .nth(1)
                .and_then(|l| l.get(10..20))
                .map(str::trim);
            let card2 = block && card2 == Some("50.8");
            !(misread && card2)
        })
        .collect()
}

#[test]
fn belt_deck_parses_clean_and_reads_back_nodes_and_elements() {
    let r = belt_fixture::routed();
    let text = belt_deck(
        &r,
        &belt_fixture::webbing(),
        &belt_fixture::retractor(),
        "belt test",
    )
    .unwrap();
    assert!(text.starts_with("*KEYWORD\n") && text.ends_with("*END\n"));
    // fixed format: every line, comments included, within 80 columns
    let wide: Vec<&str> = text.lines().filter(|l| l.len() > 80).collect();
    assert!(
        wide.is_empty(),
        "lines over 80 columns:\n{}",
        wide.join("\n")
    );
    let (_dir, deck) = belt_fixture::parsed(&text);
    let errors = oracle_errors(&deck, &text);
    assert!(
        errors.is_empty(),
        "dynars errors:\n{}\n\n{text}",
        errors.join("\n")
    );

    // nodes: the belt in order from the default first id, then the two strap bases
    let want = belt_fixture::expected_nodes(&r);
    let first = BeltIds::default().first_node as i64;
    let nodes = deck.table("NODE").unwrap();
    let nid = nodes.column("nid").unwrap().as_int().unwrap().to_vec();
    let xyz: Vec<Vec<f64>> = ["x", "y", "z"]
        .iter()
        .map(|c| nodes.column(c).unwrap().as_float().unwrap().to_vec())
        .collect();
    let straps: Vec<[f64; 3]> = POINTS.iter().filter_map(|p| p.4).collect();
    assert_eq!(straps.len(), 2);
    assert_eq!(nid.len(), want.len() + straps.len());
    for (i, p) in want.iter().chain(&straps).enumerate() {
        assert_eq!(nid[i], first + i as i64);
        for a in 0..3 {
            assert!(
                (xyz[a][i] - p[a]).abs() <= 1e-3,
                "node {} axis {a}: wrote {} read {}",
                nid[i],
                p[a],
                xyz[a][i]
            );
        }
    }
    // a shared node at each slipring: 8 points, 7 spans of interior nodes
    let interior: usize = belt_fixture::INTERIOR.iter().sum();
    assert_eq!(want.len(), 8 + interior);

    // elements: path segments of every span, plus the two straps; one block each
    let segments: usize = r.spans.iter().map(|s| s.path_mm.len() - 1).sum();
    let els = deck.table("ELEMENT_SEATBELT").unwrap();
    let eid = els.column("EID").unwrap().as_int().unwrap();
    assert_eq!(eid.len(), segments + straps.len());
    let blocks = text.lines().filter(|l| *l == "*ELEMENT_SEATBELT").count();
    assert_eq!(blocks, eid.len(), "one *ELEMENT_SEATBELT block per element");
    // belt element i joins belt nodes i and i + 1
    let (n1, n2) = (
        els.column("N1").unwrap().as_int().unwrap(),
        els.column("N2").unwrap().as_int().unwrap(),
    );
    for i in 0..segments {
        assert_eq!((n1[i], n2[i]), (first + i as i64, first + i as i64 + 1));
    }
}
