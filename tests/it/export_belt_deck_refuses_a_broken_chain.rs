//! A routed belt that is not a chain of spans between consecutive points (a span missing, a
//! span whose names do not match its points, a one-point path, a zero-length element) is
//! refused with a named reason, never written as a deck with dangling elements.

use crate::belt_fixture;
use dag::export::belt_deck::{BeltExportError, belt_deck, belt_vtk};

fn refused(r: &dag::scene::Routed) -> String {
    let e = belt_deck(r, &belt_fixture::webbing(), &belt_fixture::retractor(), "t").unwrap_err();
    assert!(belt_vtk(r).is_err());
    match e {
        BeltExportError::Inconsistent(m) => m,
        other => panic!("unexpected {other}"),
    }
}

#[test]
fn broken_chains_are_refused_with_a_reason() {
    let mut r = belt_fixture::routed();
    r.spans.pop();
    assert!(refused(&r).contains("8 points need 7 spans, got 6"));

    let mut r = belt_fixture::routed();
    r.spans[2].to = "SR2".into();
    assert!(refused(&r).contains("span 2 runs SR4 -> SR2, expected SR4 -> SR3"));

    let mut r = belt_fixture::routed();
    r.spans[1].path_mm.truncate(1);
    assert!(refused(&r).contains("span 1 has 1 path points"));

    let mut r = belt_fixture::routed();
    let p = r.spans[5].path_mm[1];
    r.spans[5].path_mm[2] = p;
    assert!(refused(&r).contains("span 5 element 1 has zero length"));

    // the untouched fixture is written
    assert!(belt_vtk(&belt_fixture::routed()).is_ok());
}
