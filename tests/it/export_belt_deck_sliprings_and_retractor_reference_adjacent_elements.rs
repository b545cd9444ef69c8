//! In the belt deck every slipring point (SR1-SR5, D-ring) has exactly one
//! `*ELEMENT_SEATBELT_SLIPRING` block with both of its cards; its SBID1 is the element
//! ending at the ring node, SBID2 the element starting at it, the ring node sits at the
//! point and FC is the point's friction. The retractor references the last belt element and
//! the retractor node, locks after the bench's 50.8 mm of pull-out through a time sensor,
//! and its curve starts at the 14 N spool force.

use std::collections::BTreeMap;

use crate::belt_fixture::{self, POINTS};
use dag::export::belt_deck::belt_deck;

#[test]
fn sliprings_and_retractor_sit_between_the_right_elements() {
    let r = belt_fixture::routed();
    let text = belt_deck(
        &r,
        &belt_fixture::webbing(),
        &belt_fixture::retractor(),
        "belt test",
    )
    .unwrap();
    let (_dir, deck) = belt_fixture::parsed(&text);

    let nodes = deck.table("NODE").unwrap();
    let nid = nodes.column("nid").unwrap().as_int().unwrap();
    let xyz: Vec<&[f64]> = ["x", "y", "z"]
        .iter()
        .map(|c| nodes.column(c).unwrap().as_float().unwrap())
        .collect();
    let at = |n: i64| {
        let i = nid.iter().position(|&x| x == n).expect("node defined");
        [xyz[0][i], xyz[1][i], xyz[2][i]]
    };
    let els = deck.table("ELEMENT_SEATBELT").unwrap();
    let col = |c: &str| els.column(c).unwrap().as_int().unwrap().to_vec();
    let (eid, pid, n1, n2) = (col("EID"), col("PID"), col("N1"), col("N2"));
    let belt_part = pid[0];
    let element: BTreeMap<i64, (i64, i64, i64)> = (0..eid.len())
        .map(|i| (eid[i], (pid[i], n1[i], n2[i])))
        .collect();

    // one block per slipring, each with two data cards
    let rings: Vec<_> = POINTS.iter().filter(|p| p.1 == "slipring").collect();
    assert_eq!(rings.len(), 6);
    let blocks: Vec<_> = deck.keywords("ELEMENT_SEATBELT_SLIPRING").collect();
    assert_eq!(blocks.len(), rings.len());
    let header = text
        .lines()
        .filter(|l| *l == "*ELEMENT_SEATBELT_SLIPRING")
        .count();
    assert_eq!(header, rings.len());
    for (b, ring) in blocks.iter().zip(&rings) {
        assert_eq!(b.cards().count(), 2, "{}: both cards", ring.0);
        let f = |n: &str| b.field(n).unwrap();
        let (sb1, sb2, node) = (
            f("SBID1").as_i64().unwrap(),
            f("SBID2").as_i64().unwrap(),
            f("SBRNID").as_i64().unwrap(),
        );
        let p = at(node);
        assert!(
            p.iter().zip(ring.3).all(|(a, b)| (a - b).abs() <= 1e-3),
            "{} node position",
            ring.0
        );
        let (e1, e2) = (element[&sb1], element[&sb2]);
        assert_eq!(
            (e1.0, e2.0),
            (belt_part, belt_part),
            "{}: belt elements",
            ring.0
        );
        assert_eq!(e1.2, node, "{}: SBID1 ends at the ring", ring.0);
        assert_eq!(e2.1, node, "{}: SBID2 starts at the ring", ring.0);
        assert_eq!(sb2, sb1 + 1, "{}: consecutive along the belt", ring.0);
        assert_eq!(f("FC").as_f64(), Some(ring.5), "{} friction", ring.0);
    }
    // distinct slipring ids
    let mut ids: Vec<i64> = blocks
        .iter()
        .map(|b| b.field("SBSRID").unwrap().as_i64().unwrap())
        .collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), rings.len());

    // retractor: the last belt element, ending at the retractor node
    let ret: Vec<_> = deck.keywords("ELEMENT_SEATBELT_RETRACTOR").collect();
    assert_eq!(ret.len(), 1);
    let f = |n: &str| ret[0].field(n).unwrap();
    let (sbid, node) = (f("SBID").as_i64().unwrap(), f("SBRNID").as_i64().unwrap());
    let last_belt = (0..eid.len())
        .filter(|&i| pid[i] == belt_part)
        .map(|i| eid[i])
        .max()
        .unwrap();
    assert_eq!(sbid, last_belt);
    assert_eq!(element[&sbid].2, node);
    let p = at(node);
    assert!(
        p.iter()
            .zip(POINTS[7].3)
            .all(|(a, b)| (a - b).abs() <= 1e-3)
    );
    assert_eq!(f("PULL").as_f64(), Some(50.8));
    assert_eq!(f("TDEL").as_f64(), Some(0.0));
    // the locking sequence starts from a time sensor at 0 ms
    let sensor = f("SID1").as_i64().unwrap();
    let sensors: Vec<_> = deck.keywords("ELEMENT_SEATBELT_SENSOR").collect();
    assert_eq!(sensors.len(), 1);
    let s = &sensors[0];
    assert_eq!(s.field("SBSID").unwrap().as_i64(), Some(sensor));
    assert_eq!(s.field("SBSTYP").unwrap().as_i64(), Some(3));
    // the retractor curve: first force = the spool's 14 N, rising after the lock
    let llcid = f("LLCID").as_i64().unwrap();
    assert_eq!(f("ULCID").as_i64(), Some(llcid));
    let curve = deck
        .keywords("DEFINE_CURVE")
        .find(|k| k.field("LCID").unwrap().as_i64() == Some(llcid))
        .expect("retractor curve");
    let rows: Vec<(f64, f64)> = curve
        .cards()
        .skip(2) // title, then the LCID card
        .map(|c| {
            let v = |i: usize| c.raw(i).unwrap().parse::<f64>().unwrap();
            (v(0), v(1))
        })
        .collect();
    assert_eq!(rows[0], (0.0, 0.014));
    assert!(rows.len() >= 2 && rows.iter().skip(1).all(|p| p.1 > 0.014));
}
