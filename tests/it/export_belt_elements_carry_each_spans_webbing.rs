//! The belt elements of each span share exactly the span's unstretched webbing (in
//! proportion to their chords); in the deck a slack span's elements carry its slack as SLEN
//! (chord + SLEN sums to the webbing) while a taut span's start stress-free (SLEN 0), each
//! span's state is stated in a comment, and `*MAT_SEATBELT` carries the webbing's mass per
//! length and a load curve with the settings' EA as its slope.

use crate::belt_fixture::{self, SLACK_MM, SLACK_SPAN};
use dag::export::belt_deck::{CURVE_MAX_STRAIN, belt_deck, belt_mesh};

#[test]
fn each_span_keeps_its_webbing() {
    let r = belt_fixture::routed();
    let m = belt_mesh(&r).unwrap();
    for (k, sp) in r.spans.iter().enumerate() {
        let els: Vec<_> = m.elements.iter().filter(|e| e.span == k).collect();
        assert_eq!(els.len(), sp.path_mm.len() - 1);
        let l0: f64 = els.iter().map(|e| e.unstretched_mm).sum();
        assert!(
            (l0 - sp.webbing_mm).abs() < 1e-9,
            "span {k}: {l0} vs {}",
            sp.webbing_mm
        );
        // in proportion to the chords: one strain over the span
        let strain0 = els[0].length_mm / els[0].unstretched_mm;
        assert!(
            els.iter()
                .all(|e| (e.length_mm / e.unstretched_mm - strain0).abs() < 1e-12)
        );
        // the chords differ (the fixture's path is bowed), so an even split would be wrong
        assert!((els[0].length_mm - els[1].length_mm).abs() > 0.1);
    }

    let s = belt_fixture::webbing();
    let text = belt_deck(&r, &s, &belt_fixture::retractor(), "belt test").unwrap();
    let (_dir, deck) = belt_fixture::parsed(&text);
    let els = deck.table("ELEMENT_SEATBELT").unwrap();
    let slen = els.column("SLEN").unwrap().as_float().unwrap();
    for (k, sp) in r.spans.iter().enumerate() {
        let idx: Vec<usize> = (0..m.elements.len())
            .filter(|&i| m.elements[i].span == k)
            .collect();
        let total: f64 = idx.iter().map(|&i| m.elements[i].length_mm + slen[i]).sum();
        if k == SLACK_SPAN {
            assert!((total - sp.webbing_mm).abs() < 1e-6, "slack span: {total}");
            let slack: f64 = idx.iter().map(|&i| slen[i]).sum();
            assert!((slack - SLACK_MM).abs() < 1e-6);
        } else {
            assert!(idx.iter().all(|&i| slen[i] == 0.0), "taut span {k}");
        }
    }
    let comments = text
        .lines()
        .filter(|l| l.starts_with("$ span ") && l.contains(" elements, mean tension "))
        .count();
    assert_eq!(comments, r.spans.len());
    assert!(text.contains(&format!("$   slack by {SLACK_MM:.4} mm, carried by SLEN")));

    // material: mass per length, load curve slope EA, unloading on the same curve
    let mat = deck.keywords("MAT_SEATBELT").next().unwrap();
    let f = |n: &str| mat.field(n).unwrap();
    assert_eq!(f("MPUL").as_f64(), Some(s.mass_kg_per_mm));
    let lc = f("LLCID").as_i64().unwrap();
    assert_eq!(f("ULCID").as_i64(), Some(lc));
    let curve = deck
        .keywords("DEFINE_CURVE")
        .find(|k| k.field("LCID").unwrap().as_i64() == Some(lc))
        .unwrap();
    let pts: Vec<(f64, f64)> = curve
        .cards()
        .skip(2)
        .map(|c| {
            let v = |i: usize| c.raw(i).unwrap().parse::<f64>().unwrap();
            (v(0), v(1))
        })
        .collect();
    assert_eq!(pts[0], (0.0, 0.0));
    let (e, t) = pts[pts.len() - 1];
    assert_eq!(e, CURVE_MAX_STRAIN);
    assert!((t / e - s.ea_kn).abs() < 1e-6 * s.ea_kn);
}
